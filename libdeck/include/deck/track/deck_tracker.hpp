/// \file
/// \brief `DeckTracker`: temporal tracking of the deck's image ellipse over a frame sequence.
///
/// Per frame, in time order: predict the ellipse (constant-velocity Kalman filter,
/// `EllipseFilter`), search a region of interest around the prediction, and fall back to the
/// full frame only when the ROI gives nothing acceptable. A detection is gated by the squared
/// Mahalanobis distance of its innovation; an accepted one updates the filter (optionally after
/// `EllipseRefiner` polishing). Without an accepted detection the track coasts on its
/// prediction (`kPredicted`, covariance growing) for up to `max_coast_frames`, then is lost.
/// A detection that fails the gate is not trusted at once, but when the full-frame detector
/// keeps seeing the deck elsewhere (large motion between sparse frames) the track re-acquires
/// there, so tracking never does worse than per-frame detection for long.
///
/// \code
///   deck::DeckTrackerParams params;                 // detector defaults, 30 px ROI margin...
///   deck::DeckTracker tracker(params);
///   for (frame : sequence) {                        // in time order
///     deck::TrackedDeck t = tracker.Track(view, frame.t_s);
///     if (t.status != deck::TrackStatus::kLost) use(t.ellipse, t.covariance);
///   }
/// \endcode
///
/// `Track` is noexcept, deterministic (the same frames give the same output; only the
/// `*_ms` timings vary), and allocates nothing per frame once warm, apart from what the
/// detector and (when enabled) the Ceres refiner do internally. One tracker per thread.
#pragma once

#include <memory>
#include <string>

#include "deck/core/ellipse.hpp"
#include "deck/core/image_view.hpp"
#include "deck/detector.hpp"
#include "deck/refine/ellipse_refiner.hpp"
#include "deck/track/ellipse_filter.hpp"

namespace deck {

/// Where the tracker gets its detections. The default is a `DeckDetector`; tests and other
/// detectors plug in here. `roi == nullptr` asks for a full-frame search.
class DeckDetectionSource {
 public:
  virtual ~DeckDetectionSource() = default;
  virtual DeckDetection Detect(const ImageView& image, const RectI* roi) noexcept = 0;
};

struct DeckTrackerParams {
  /// Detector used by the default source.
  DeckDetectorParams detector;
  /// Motion model and noise levels.
  EllipseFilterParams filter;
  /// Gate on the squared Mahalanobis distance of the innovation (5 dof), > 0. 20.5 is the
  /// chi-square 0.999 quantile; raise it when the motion model is poor.
  double gate_mahalanobis_sq = 20.5;
  /// Missed frames coasted on the prediction before the track is lost, [0, 1000].
  int max_coast_frames = 5;
  /// Consecutive out-of-gate full-frame detections rejected before the track jumps to them,
  /// [0, 100]. 0 re-acquires on the first one (best for sparse, jumpy frame sequences).
  int reacquire_after_outliers = 0;
  /// ROI half-size = (max semi-axis of the prediction) * roi_scale + roi_margin_px
  /// + roi_sigmas * (centre standard deviation). roi_scale >= 1.
  double roi_scale = 1.3;
  double roi_margin_px = 16.0;  ///< >= 0
  double roi_sigmas = 3.0;      ///< >= 0
  /// When the ROI would cover more than this fraction of the image, search the full frame
  /// directly, (0, 1].
  double roi_max_area_fraction = 0.6;
  /// Refine each accepted detection with `EllipseRefiner::RefineOnImage` before the update.
  bool refine = false;
  EllipseRefinerParams refiner;
  /// Largest centre shift the refiner may apply, px (> 0); larger shifts are discarded.
  double refine_max_shift_px = 4.0;

  bool IsValid(std::string* why) const;
};

enum class TrackStatus {
  kDetected,   ///< a gated detection updated the track this frame
  kPredicted,  ///< no accepted detection: the ellipse is the prediction (coasting)
  kLost,       ///< no track (before the first detection, or after too many misses)
};
const char* ToString(TrackStatus s);

/// Per-frame result.
struct TrackedDeck {
  TrackStatus status = TrackStatus::kLost;
  /// Estimated outer ring ellipse, canonical; valid unless status == kLost.
  Ellipse ellipse;
  /// Covariance of (cx, cy, a, b, theta) of the filter state (its own axis order), px^2/rad^2.
  EllipseCovariance covariance{};
  /// Frames since the track was (re)acquired, counting this one; 0 when lost.
  int age_frames = 0;
  /// Consecutive frames without an accepted detection.
  int missed_frames = 0;
  /// The raw detection that was accepted (found == false otherwise).
  DeckDetection detection;
  /// Squared Mahalanobis distance of the last detection tested against the gate (0 if none).
  double innovation_mahalanobis_sq = 0.0;
  bool roi_searched = false;         ///< an ROI search was run
  bool full_frame_searched = false;  ///< a full-frame search was run
  bool reacquired = false;           ///< the track (re)started on this frame
  bool refined = false;              ///< the refiner's result was used
  RectI roi;                         ///< the ROI searched (when roi_searched)
  double time_ms = 0.0;              ///< wall time of this Track call, ms
};

/// Counters since construction / Reset.
struct TrackerCounters {
  int frames = 0, detected = 0, predicted = 0, lost = 0;
  int roi_searches = 0, full_searches = 0;
  int gate_rejections = 0;
  int track_losses = 0;  ///< transitions to kLost after coasting out
  int acquisitions = 0;  ///< track starts (first and re-acquisitions)
};

class DeckTracker {
 public:
  /// Params must be valid (DECK_ENSURE). Uses its own DeckDetector.
  explicit DeckTracker(const DeckTrackerParams& params = DeckTrackerParams());
  /// Uses `source` (not owned, must outlive the tracker) instead of a DeckDetector.
  DeckTracker(const DeckTrackerParams& params, DeckDetectionSource* source);
  ~DeckTracker();
  DeckTracker(DeckTracker&&) noexcept;
  DeckTracker& operator=(DeckTracker&&) noexcept;
  DeckTracker(const DeckTracker&) = delete;
  DeckTracker& operator=(const DeckTracker&) = delete;

  /// Processes the next frame, taken at t_s (seconds, increasing).
  TrackedDeck Track(const ImageView& image, double t_s) noexcept;
  /// Forgets the track and the counters.
  void Reset() noexcept;

  const TrackerCounters& counters() const noexcept;
  const DeckTrackerParams& params() const noexcept;

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

}  // namespace deck
