// Pictures for `deckbench eval --track --overlays`: the tracker's result drawn on a frame, and
// a per-sequence timeline (truth, outcome, track status, search, latency per frame).
#pragma once

#include <opencv2/core.hpp>
#include <string>
#include <vector>

#include "deck/eval/metrics.hpp"
#include "deck/io/dataset.hpp"
#include "deck/track/deck_tracker.hpp"

namespace deckbench {

/// Colour of a track status, the same on the frames and on the timeline (BGR):
/// detected magenta, predicted (coasting) orange, lost grey.
cv::Scalar TrackStatusColor(deck::TrackStatus s);

/// How the tracker searched on a frame: "fast path", "ROI", "full frame", "ROI+full frame" or
/// "no search".
std::string SearchLabel(const deck::TrackedDeck& t);

/// The tracker's result drawn on a copy of a BGR frame (the truth already drawn by the caller,
/// as dots: `DrawDottedEllipse`, so that it never hides the track),
/// with a legend band added below it so that nothing in the frame is hidden: the ROI searched (cyan
/// rectangle), the tracked ellipse in its status colour (dashed when predicted), the deck-centre
/// marker (white diamond) labelled with its source, the close-range cross arms and AprilTag when
/// found, and a legend (status, age, missed frames, squared Mahalanobis distance, search, time,
/// centre, close range). `header` is the legend's first line (frame name and outcome). The frame is
/// the top `frame_bgr.rows` rows of the result.
/// `truth` (optional) is drawn last, as sparse green dots, so that neither hides the other.
cv::Mat DrawTrackOverlay(const cv::Mat& frame_bgr, const deck::TrackedDeck& t,
                         const std::string& header, const deck::Ellipse* truth = nullptr);

/// What the timeline shows of one frame.
struct TimelineFrame {
  deck::Truth truth = deck::Truth::kNone;
  deck::OutcomeKind outcome = deck::OutcomeKind::kUnscored;
  /// The outcome of the detector alone on the same frame (per-frame detection).
  deck::OutcomeKind outcome_per_frame = deck::OutcomeKind::kUnscored;
  bool failed = false;  ///< the frame could not be read
  deck::TrackStatus status = deck::TrackStatus::kLost;
  bool fast_path = false, roi_searched = false, full_frame_searched = false;
  bool reacquired = false;
  double time_ms = 0.0;
};

/// The timeline of one sequence, x = frame index: rows truth, outcome of the detector alone,
/// outcome of what was scored (the track), track status, search, then the latency per frame (log
/// scale, bars coloured by search, with the median as a dashed line) and a colour legend.
/// `outcome_label` names the outcome row.
cv::Mat TrackTimeline(const std::string& title, const std::string& outcome_label,
                      const std::vector<TimelineFrame>& frames);

}  // namespace deckbench
