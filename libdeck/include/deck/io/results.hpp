/// \file
/// \brief The results files of `deckbench run` and `deckbench eval` (and of the Python `deck`
/// command): the one definition of their CSV columns and JSON keys.
///
/// Each record (a frame of `run`, a frame of `eval`, the run summary, a set of metrics) is
/// turned into an ordered list of named fields. The CSV header is the list of names, a CSV row
/// the values, and the JSON object of a record has the same names and values: a writer, in C++
/// or in Python through the bindings, uses these functions and its files have the documented
/// columns and keys (README, "Results files"). A field without a value is an empty CSV cell and
/// JSON `null`; a name with a dot (`latency_ms.median`) is a nested JSON object.
///
/// `run` columns: `file,found,cx,cy,width,height,angle_deg,confidence,ms,error,sequence,frame,
/// t_s,track_status,error_message` (ellipse in the annotation convention, see
/// deck/core/ellipse.hpp). `error` is one of the `FrameError` names: empty (read cleanly),
/// `unreadable`, `unsupported` (no pixels: nothing detected), `truncated`, `corrupt` (the
/// decoder recovered: detection ran on what it decoded); `error_message` says what the decoder
/// said, naming the file. Then, with a camera (`--camera`, a bag's camera_info; empty without):
/// `stamp_ns` (a bag message's header stamp, ns), the ring in undistorted px
/// `cx_undist,cy_undist,width_undist,height_undist,angle_deg_undist` and the deck in metres
/// `x_m,y_m,z_m,normal_x,normal_y,normal_z,position_std_m,pose_ambiguity` (camera frame, OpenCV's
/// optical frame: x right, y down, z forward along the optical axis, origin at the centre of
/// projection; the normal is the unit normal from the deck towards the camera; docs/camera.md).
/// The `eval` columns end with the same block.
///
/// \code
///   std::string csv = deck::CsvHeader(deck::RunColumns());
///   for (const deck::RunRecord& r : records) csv += deck::CsvRow(deck::RunFields(r));
/// \endcode
#pragma once

#include <array>
#include <cmath>
#include <string>
#include <variant>
#include <vector>

#include "deck/core/ellipse.hpp"
#include "deck/eval/metrics.hpp"
#include "deck/io/dataset.hpp"
#include "deck/io/image_io.hpp"

namespace deck {

/// A field's value: none (empty cell, JSON null), a flag (CSV 0/1), an integer, a real (NaN
/// counts as none) or text.
using FieldValue = std::variant<std::monostate, bool, long long, double, std::string>;

struct Field {
  std::string name;
  FieldValue value;
  int digits = 3;  ///< decimals of a real in CSV (JSON keeps full precision)
};
using FieldList = std::vector<Field>;

/// One CSV line (with '\n') of the names; cells quoted as RFC 4180 wants when needed.
std::string CsvHeader(const std::vector<std::string>& columns);
/// One CSV line (with '\n') of the values, in order.
std::string CsvRow(const FieldList& fields);
/// The names of a field list, in order.
std::vector<std::string> FieldNames(const FieldList& fields);

/// With a camera: the ring in undistorted px and the deck in metres, in the camera frame (x
/// right, y down, z forward; see the file comment). The columns of both `run` and `eval`.
struct MetricRecord {
  long long stamp_ns = -1;               ///< a bag message's header stamp, ns; -1: none
  bool undistorted = false;              ///< ellipse_undistorted is set
  AnnotatedEllipse ellipse_undistorted;  ///< the ring in undistorted px (annotation convention)
  bool pose = false;                     ///< the pose fields below are set
  std::array<double, 3> p_cam_deck_m{};  ///< deck centre, m
  std::array<double, 3> n_cam_deck{};    ///< unit deck normal towards the camera
  double position_std_m = NAN;           ///< sqrt of the largest eigenvalue of its covariance, m
  std::string pose_ambiguity;            ///< unique | cross | gravity | unresolved
};

/// One frame of `deckbench run`.
struct RunRecord {
  std::string file;  ///< image path, or "<video path>#<frame index>"
  bool found = false;
  AnnotatedEllipse ellipse;  ///< when found (annotation convention)
  double confidence = 0.0;   ///< when found, [0, 1]
  double ms = 0.0;           ///< wall time of the detection (or tracking) call, ms
  FrameError error = FrameError::kNone;
  std::string sequence;       ///< the input the frame belongs to (unique name within the run)
  int frame = 0;              ///< 0-based index of the frame in its sequence or video
  double t_s = NAN;           ///< frame time, s (video stamps, or the --track clock); NaN: none
  std::string track_status;   ///< with --track: detected | predicted | lost; else empty
  std::string error_message;  ///< what the decoder or reader said, naming the file
  MetricRecord metric;        ///< with a camera, and the stamp of a bag message
  /// Found, and the ring's ellipse completed from the planar pattern fit (too little ring in
  /// view; `DeckDetection::completed_from_pattern`).
  bool completed_from_pattern = false;
};
/// The `run` columns, in order.
const std::vector<std::string>& RunColumns();
FieldList RunFields(const RunRecord& r);

/// Counts over the frames of a `run`.
struct RunSummary {
  int inputs = 0;           ///< paths given
  int inputs_unusable = 0;  ///< paths that gave no frame at all (missing, not a video, ...)
  int frames = 0;           ///< records
  int found = 0;            ///< frames with a deck (with --track: detected or predicted)
  int unreadable = 0, unsupported = 0, truncated = 0, corrupt = 0;  ///< by `error`
  int decoder_warnings = 0;  ///< warnings of the decoders (libjpeg, FFmpeg), all frames
  std::vector<double> ms;    ///< per frame with pixels (for the latency figures)
  void Add(const RunRecord& r, int warnings);
  /// Frames that had pixels to detect on.
  int usable() const { return frames - unreadable - unsupported; }
};
FieldList RunSummaryFields(const RunSummary& s);

/// One frame of `deckbench eval`.
struct EvalRecord {
  std::string sequence, file;
  Truth truth = Truth::kNone;
  bool border_cut = false;
  bool found = false;
  AnnotatedEllipse ellipse;  ///< when found
  double confidence = 0.0;
  OutcomeKind outcome = OutcomeKind::kUnscored;
  bool scored_match = false;  ///< found on a positive frame: the two errors below are set
  double center_error_px = 0.0, axis_error_pct = 0.0;
  double ms = 0.0;
  std::string track_status;  ///< with --track
  std::string reason;        ///< why a wrong frame is wrong (ExplainOutcome)
  FrameError error = FrameError::kNone;
  std::string error_message;
  MetricRecord metric;                  ///< with a camera, and the stamp of a bag message
  bool completed_from_pattern = false;  ///< as RunRecord's
};
/// The `eval` per-frame columns, in order.
const std::vector<std::string>& EvalColumns();
FieldList EvalFields(const EvalRecord& r);

/// Metrics as the `overall` / `sequences.<name>` objects of `eval` JSON: the `Metrics` fields
/// by name (`latency_ms.median`, ... nested), ratios without a value as null.
FieldList MetricsFields(const Metrics& m);

}  // namespace deck
