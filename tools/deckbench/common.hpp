// Helpers shared by the deckbench subcommands: progress, tables, JSON, overlays, outputs.
#pragma once

#include <cstdio>
#include <nlohmann/json.hpp>
#include <opencv2/core.hpp>
#include <string>
#include <vector>

#include "deck/core/ellipse.hpp"
#include "deck/detector.hpp"
#include "deck/eval/metrics.hpp"

namespace deckbench {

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

/// Metrics as the JSON object documented in `deckbench eval --help`.
nlohmann::json MetricsToJson(const deck::Metrics& m);
/// The detector's parameters as a JSON object.
nlohmann::json ParamsToJson(const deck::DeckDetectorParams& p);

/// Writes text to a file; the error names the file.
bool WriteTextFile(const std::string& path, const std::string& text, std::string* error);
/// Creates a folder (and parents); the error names it.
bool MakeDirs(const std::string& path, std::string* error);
/// Checks up-front that a file can be created at `path` (parent exists and is writable).
bool CheckWritable(const std::string& path, std::string* error);

/// Draws an ellipse (annotation convention) on a BGR image.
void DrawEllipse(cv::Mat* bgr, const deck::Ellipse& e, const cv::Scalar& color, int thickness);
/// A contact sheet of thumbnails (row-major, `columns` wide), each framed in its colour.
cv::Mat ContactSheet(const std::vector<cv::Mat>& thumbs, const std::vector<cv::Scalar>& colors,
                     int columns);

/// Colours used consistently by every picture.
const cv::Scalar kTruthColor(0, 200, 0);      // green
const cv::Scalar kDetectionColor(0, 0, 255);  // red
const cv::Scalar kTrackColor(255, 160, 0);    // blue-ish

}  // namespace deckbench
