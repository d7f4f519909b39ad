/// \file
/// \brief Readers for annotated sequences (MBZIRC format) and plain folders of frames.
///
/// Layout: `<sequence>/frameNNNN.jpg` + optional `<sequence>/ground_truth.txt`, tab-separated
/// with one header line and the columns
/// `Filename HasTarget TargetCenterX TargetCenterY TargetWidth TargetHeight TargetAngle`.
/// The ellipse is an OpenCV RotatedRect (full axes, degrees, outer edge of the black ring; see
/// datasets/README.md). Rows whose numbers are all -1 were never annotated and are kept apart
/// (`Truth::kUnannotated`); HasTarget=0 rows are negatives; centres may lie outside the image.
///
/// A path given to `LoadDataset` may be one sequence (a folder with images) or a folder of
/// sequences (its sub-folders with images, in natural order). Problems in a file (a bad row,
/// an image without a row, ...) are collected with file and line and the rest is loaded.
///
/// \code
///   deck::Dataset data;
///   deck::Status s = deck::LoadDataset({"/data/mbzirc"}, &data);
///   for (const auto& p : data.problems) std::cerr << p.ToString() << "\n";
///   for (const auto& seq : data.sequences) for (const auto& f : seq.frames) ...
/// \endcode
#pragma once

#include <string>
#include <vector>

#include "deck/core/ellipse.hpp"
#include "deck/core/status.hpp"

namespace deck {

/// What the annotations say about a frame.
enum class Truth {
  kNone,         ///< the sequence has no annotations
  kPositive,     ///< HasTarget=1 with an ellipse
  kNegative,     ///< HasTarget=0
  kUnannotated,  ///< HasTarget=1 but never annotated (all -1): excluded from metrics
};
const char* ToString(Truth t);

struct FrameEntry {
  std::string path;  ///< full path of the image file
  std::string name;  ///< file name inside the sequence folder
  Truth truth = Truth::kNone;
  AnnotatedEllipse ellipse;  ///< truth in the annotation convention, for kPositive
  int line = 0;              ///< 1-based line in ground_truth.txt, 0 when not annotated
};

/// A problem found while reading, with the file and (when it applies) the 1-based line.
struct Problem {
  std::string file;
  int line = 0;
  std::string message;
  std::string ToString() const;
};

struct Sequence {
  std::string name;  ///< folder name
  std::string dir;   ///< folder path
  bool annotated = false;
  std::vector<FrameEntry> frames;  ///< in natural order of names
  std::vector<Problem> problems;   ///< problems met reading this folder and its annotations
};

struct Dataset {
  std::vector<Sequence> sequences;
  std::vector<Problem> problems;
};

/// Name of the annotation file inside a sequence folder.
constexpr const char* kAnnotationFile = "ground_truth.txt";

/// True for the image extensions deck reads (.jpg .jpeg .png .bmp .tif .tiff .pgm .ppm).
bool IsImageFile(const std::string& path);

/// Parses annotation text (the content of a ground_truth.txt; `file` names it in problems).
/// Returns one entry per valid row (paths left empty); bad rows become problems.
std::vector<FrameEntry> ParseAnnotations(const std::string& text, const std::string& file,
                                         std::vector<Problem>* problems);
/// Reads and parses an annotation file; fails only when the file cannot be read.
Status ReadAnnotations(const std::string& path, std::vector<FrameEntry>* rows,
                       std::vector<Problem>* problems);

/// How folders are read.
struct LoadOptions {
  /// Read ground_truth.txt when present: frames are the annotated images (what `eval`
  /// scores). Off: every image of a folder is a frame, in natural order, and annotation files
  /// are not read at all (what `run` processes).
  bool annotations = true;
};

/// Loads one sequence folder (images, and annotations when ground_truth.txt is present and
/// `options.annotations`). Problems go to `out->problems` and, when given, to `*problems`.
Status LoadSequence(const std::string& dir, Sequence* out, std::vector<Problem>* problems,
                    const LoadOptions& options = LoadOptions());
/// Loads each path as a sequence or a folder of sequences. Fails when a path does not exist,
/// cannot be read, or holds no images at all. `out->problems` holds every problem (those of
/// each sequence too).
Status LoadDataset(const std::vector<std::string>& paths, Dataset* out,
                   const LoadOptions& options = LoadOptions());

/// The dataset location setting: $DECK_DATASET_DIR when set, else `fallback`.
std::string DatasetDirFromEnv(const std::string& fallback);

}  // namespace deck
