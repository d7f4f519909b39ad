// Helpers shared by the deckbench subcommands: messages, progress, outputs (files or standard
// output), JSON of results fields, readable option ranges, pictures (overlays, contact sheets).
#pragma once

#include <CLI/CLI.hpp>
#include <cstdio>
#include <nlohmann/json.hpp>
#include <opencv2/core.hpp>
#include <string>
#include <vector>

#include "deck/core/ellipse.hpp"
#include "deck/detector.hpp"
#include "deck/eval/metrics.hpp"
#include "deck/io/results.hpp"

namespace deckbench {

/// "deckbench CMD: message" on stderr (every message of a subcommand starts with its name).
void Error(const std::string& cmd, const std::string& message);
/// "deckbench CMD: warning: message" on stderr.
void Warn(const std::string& cmd, const std::string& message);

/// A progress bar on stderr when it is a terminal; silent otherwise.
class Progress {
 public:
  Progress(std::string label, size_t total);
  void Step(size_t done);
  void Finish();

 private:
  std::string label_;
  size_t total_;
  bool enabled_;
  int last_percent_ = -1;
};

/// A results field list as a JSON object: names with a dot nest ("latency_ms.median"), a
/// field without a value (or a NaN) is null.
nlohmann::json FieldsToJson(const deck::FieldList& fields);
/// Metrics as the JSON object documented in the README (deck::MetricsFields).
nlohmann::json MetricsToJson(const deck::Metrics& m);
/// The detector's parameters as a JSON object.
nlohmann::json ParamsToJson(const deck::DeckDetectorParams& p);

/// "-" as an output path: standard output.
inline bool IsStdout(const std::string& path) { return path == "-"; }
/// Writes text to a file, or to standard output for "-"; the error names the file.
bool WriteTextFile(const std::string& path, const std::string& text, std::string* error);
/// Creates a folder (and parents); the error names it.
bool MakeDirs(const std::string& path, std::string* error);
/// Checks up-front that a file can be created at `path` (parent exists and is writable); "-"
/// (standard output) always can.
bool CheckWritable(const std::string& path, std::string* error);

/// Names for inputs (folders, videos), unique within a run: each one's own name (its last path
/// component), with parent folders prefixed ("flightA_seq1", "flightB_seq1") until inputs that
/// share a name differ, and "_2", "_3" for the same path given twice. Used for overlay folders,
/// the `sequence` column and JSON keys, so that no input's outputs overwrite another's.
std::vector<std::string> UniqueNames(const std::vector<std::string>& paths);

/// A CLI11 check for a closed range whose message reads "--jobs: 0 is not in [1, 256]"; the
/// option's help text carries the range (see `RangeText`), not CLI11's "INT:INT in [1 - 256]".
CLI::Validator InRange(double lo, double hi);
/// " [lo, hi]" with %g numbers, to end an option's help text.
std::string RangeText(double lo, double hi);

/// Draws an ellipse (annotation convention) on a BGR image.
void DrawEllipse(cv::Mat* bgr, const deck::Ellipse& e, const cv::Scalar& color, int thickness);
/// Draws an ellipse as dots (one every `spacing_px` along the outline): the truth, drawn so
/// that it does not hide a detection or a track drawn on the same line.
void DrawDottedEllipse(cv::Mat* bgr, const deck::Ellipse& e, const cv::Scalar& color,
                       double spacing_px = 7.0);
/// Text with a dark outline, readable on any background.
void OutlinedText(cv::Mat* bgr, const std::string& text, cv::Point at, double scale,
                  const cv::Scalar& color);

/// `text` (Hershey simplex at `scale`) split at spaces into lines at most `width_px` wide, at
/// most `max_lines` of them (the last one cut with "...").
std::vector<std::string> WrapText(const std::string& text, double scale, int width_px,
                                  int max_lines);

/// One tile of a contact sheet: a thumbnail, its frame colour and its caption (frame name).
struct SheetTile {
  cv::Mat thumb;
  cv::Scalar color;
  std::string caption;
};
/// One entry of a contact sheet's legend: a colour swatch and what it means; `ring` draws it
/// as an ellipse outline (a colour inside the tiles) rather than a filled frame colour.
struct LegendEntry {
  cv::Scalar color;
  std::string text;
  bool ring = false;
};
/// A contact sheet of tiles (row-major, `columns` wide), each framed in its colour with its
/// caption below it, a title, and a legend band at the top saying what the colours mean.
cv::Mat ContactSheet(const std::string& title, const std::vector<SheetTile>& tiles,
                     const std::vector<LegendEntry>& legend, int columns);

/// Colours used consistently by every picture.
const cv::Scalar kTruthColor(0, 200, 0);      // green
const cv::Scalar kDetectionColor(0, 0, 255);  // red
const cv::Scalar kTrackColor(255, 160, 0);    // blue-ish
// Contact-sheet frames.
const cv::Scalar kCorrectFrame(0, 160, 0);        // green: TP or TN
const cv::Scalar kWrongFrame(0, 0, 255);          // red: FN, FP or FP+FN
const cv::Scalar kUnannotatedFrame(200, 120, 0);  // blue: never annotated
const cv::Scalar kUnreadableFrame(90, 90, 90);    // grey: could not be read

}  // namespace deckbench
