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
/// Frame times must increase: a frame whose `t_s` is NaN, infinite, or not after the last
/// accepted frame's (a repeated or out-of-order stamp) is not processed. The track is left
/// as it was, and the output repeats the last accepted frame's state (status, ellipse,
/// covariance, centre) with `input` saying why and no detection; `counters().rejected` counts
/// such frames. No exception, no change of state: the caller decides (the Python binding
/// raises ValueError).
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
#include "deck/track/close_range.hpp"
#include "deck/track/ellipse_filter.hpp"

namespace deck {

/// Where the tracker gets its detections. The default is a `DeckDetector`; tests and other
/// detectors plug in here. `roi == nullptr` asks for a full-frame search.
class DeckDetectionSource {
 public:
  virtual ~DeckDetectionSource() = default;
  virtual DeckDetection Detect(const ImageView& image, const RectI* roi) noexcept = 0;
};

/// Resolution: the size-like params below (roi_margin_px, probe_band_min_px, fast_max_rms_px,
/// refine_max_shift_px) are px of the detector's reference frame
/// (`detector.reference_size_px`) and are scaled by s = max(width, height) / that size, as the
/// detector's own sizes are; fractions and Mahalanobis gates need no scaling.
struct DeckTrackerParams {
  /// Detector used by the default source.
  DeckDetectorParams detector;
  /// Motion model and noise levels.
  EllipseFilterParams filter;
  /// Gate on the squared Mahalanobis distance of the innovation (5 dof), > 0. 20.5 is the
  /// chi-square 0.999 quantile; raise it when the motion model is poor.
  double gate_mahalanobis_sq = 20.5;
  /// A candidate whose semi-axes differ from the prediction's by more than this factor
  /// (either way, major to major and minor to minor) fails the gate too, >= 1 (0: off). The
  /// 5-dof gate weighs axis errors in px, which lets a half-size ellipse of the deck's own
  /// pattern through when the axis covariance has grown; a real deck does not change scale by
  /// 1.5x between frames, and a persistent one is re-acquired from the full frame anyway.
  double gate_max_axis_ratio = 1.5;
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
  /// Fast path: before any detector call, search the ring's outer edge (dark inside, bright
  /// outside) along `probe_normals` normals of the prediction and fit an ellipse to it. The
  /// fit is accepted as this frame's detection when it covers `fast_min_support` of the
  /// normals that lie in the image, fits them within `fast_max_rms_px` and passes the gate.
  /// Turn off to always run the detector on the ROI.
  bool fast_path = true;
  int probe_normals = 96;          ///< [16, 256]
  double probe_min_step = 24.0;    ///< smallest intensity rise across 2 px, grey levels, > 0
  double probe_band_min_px = 3.0;  ///< search band half-width lower bound, px, > 0
  /// Band half-width = clamp(3 sigma + 2, probe_band_min_px, this * semi-minor), (0, 0.5]:
  /// past about 0.3 of the radius the band reaches the cross's ends.
  double probe_band_max_fraction = 0.25;
  double fast_min_support = 0.7;  ///< (0, 1]
  double fast_max_rms_px = 1.0;   ///< > 0
  /// The fast path runs only when this fraction of the prediction's normals lie in the image,
  /// [0, 1]: fits of short border-cut arcs are left to the detector.
  double fast_min_inside_fraction = 0.9;
  /// Coasting needs evidence: the predicted ring must show its edge on at least this fraction
  /// of its in-image normals, [0, 1] (0: coast blindly), and keep at least
  /// `coast_min_inside_fraction` of its normals in the image, [0, 1]. Otherwise the track is
  /// lost at once (the deck left the view), which avoids predictions on empty frames.
  double coast_min_support = 0.5;
  double coast_min_inside_fraction = 0.25;
  /// On a detected frame, report the (refined) measurement itself rather than the filter's
  /// posterior. On sparse or jumpy frame sequences the constant-velocity posterior lags behind
  /// a good measurement (axis changes mostly); the filter still uses it for the prediction.
  bool output_measurement = true;
  /// Close range: run `CloseRangeEstimator` (cross, ring arcs, optional AprilTag) when the
  /// track is lost, or its ellipse is cut by the border or larger than
  /// `close_range_min_axis_fraction` of the image height (semi-major axis), [0, 10]. The
  /// deck centre it finds is reported in `TrackedDeck::center_*`.
  bool close_range = true;
  double close_range_min_axis_fraction = 0.3;
  CloseRangeParams close_range_params;
  /// Feed the close-range centre (cross, square, tag; not the ring's own centre) into the
  /// filter as a centre-only measurement weighted by its `center_std_px`, when it passes the
  /// gate on its squared Mahalanobis distance (2 dof, > 0; 13.8 is chi2 0.999). A frame
  /// carried by such a centre is not a blind one: the track stays `kPredicted` while they keep
  /// coming (the ring is out of view, the deck is not), the missing ring edge does not end it,
  /// and only `max_coast_frames` consecutive frames with neither a ring nor a centre do, or
  /// more than `close_range_max_frames` carried frames since the last ring, [0, 100000].
  bool close_range_update = true;
  double close_range_gate_mahalanobis_sq = 13.8;
  int close_range_max_frames = 300;
  /// A ring cut by the image border constrains its shape and centre poorly. Its measurement
  /// noise is scaled by 1 + cut_noise_gain * (1 - f) / f, f = the fraction of its outline in
  /// the image (>= 0; 0 turns it off), and on such frames the tracker reports the filter's
  /// posterior (prediction fused with the cut measurement) instead of the raw measurement.
  double cut_noise_gain = 2.0;
  /// Refine each accepted detection with `EllipseRefiner::RefineOnImage` before the update.
  bool refine = false;
  EllipseRefinerParams refiner;
  /// Largest centre shift the refiner may apply, px (> 0); larger shifts are discarded.
  double refine_max_shift_px = 4.0;

  bool IsValid(std::string* why) const;
};

/// Whether `Track` processed the frame (see the file comment).
enum class FrameInput {
  kAccepted,           ///< processed
  kTimeNotFinite,      ///< t_s is NaN or infinite: not processed
  kTimeNotIncreasing,  ///< t_s is not after the last accepted frame's: not processed
};
const char* ToString(FrameInput f);

enum class TrackStatus {
  kDetected,   ///< a gated detection updated the track this frame
  kPredicted,  ///< no accepted detection: the ellipse is the prediction (coasting)
  kLost,       ///< no track (before the first detection, or after too many misses)
};
const char* ToString(TrackStatus s);

/// Per-frame result.
struct TrackedDeck {
  /// kAccepted, or why this frame was not processed (then the rest repeats the last state).
  FrameInput input = FrameInput::kAccepted;
  TrackStatus status = TrackStatus::kLost;
  /// Estimated outer ring ellipse, canonical; valid unless status == kLost.
  Ellipse ellipse;
  /// The ring in undistorted px (a tracker built with a distorting CameraModel): on a detected
  /// frame `ellipse` measured again on the frame and fitted in undistorted px, as
  /// `DeckDetection::ellipse_undistorted`; on a predicted one `ellipse`'s outline mapped. Equal
  /// to `ellipse` without a lens. Valid when `undistorted_valid` (unless lost, and the outline
  /// could be mapped: not past the lens's fold).
  bool undistorted_valid = false;
  Ellipse ellipse_undistorted;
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
  /// Fraction of the accepted ellipse's outline inside the image (1 when not border-cut).
  double visible_fraction = 1.0;
  /// The close-range centre updated the filter this frame (`close_range_update`).
  bool close_range_updated = false;
  bool refined = false;    ///< the refiner's result was used
  bool fast_path = false;  ///< the detection came from the ring-edge fast path
  RectI roi;               ///< the ROI searched (when roi_searched)
  /// The deck centre, px: the close-range estimate when it ran and found one, else the centre
  /// of the tracked ellipse (when not lost). Close to the deck it exists without an ellipse.
  bool center_valid = false;
  double center_x_px = 0.0, center_y_px = 0.0;
  CenterSource center_source = CenterSource::kNone;
  bool close_range_ran = false;
  CloseRangeEstimate close_range;  ///< details, when close_range_ran
  double time_ms = 0.0;            ///< wall time of this Track call, ms
};

/// Counters since construction / Reset.
struct TrackerCounters {
  int frames = 0, detected = 0, predicted = 0, lost = 0;
  int fast_hits = 0, roi_searches = 0, full_searches = 0;
  int gate_rejections = 0;
  int track_losses = 0;         ///< transitions to kLost after coasting out
  int acquisitions = 0;         ///< track starts (first and re-acquisitions)
  int close_range_runs = 0;     ///< frames on which the close-range estimator ran
  int close_range_updates = 0;  ///< frames whose close-range centre updated the filter
  int rejected = 0;  ///< frames not processed for their time stamp (not counted in `frames`)
};

class DeckTracker {
 public:
  /// Params must be valid (DECK_ENSURE). Uses its own DeckDetector.
  explicit DeckTracker(const DeckTrackerParams& params = DeckTrackerParams());
  /// Tracking on frames of a calibrated camera (frames must have its size): the detector sees
  /// through its distortion (`DeckDetector(params.detector, camera)`). The filter, the ROI, the
  /// fast path and the close-range centre work in frame px, where the deck moves smoothly;
  /// each output also carries the ring in undistorted px (`TrackedDeck::ellipse_undistorted`).
  /// `camera` must be valid (DECK_ENSURE).
  DeckTracker(const DeckTrackerParams& params, const CameraModel& camera);
  /// Uses `source` (not owned, must outlive the tracker) instead of a DeckDetector.
  DeckTracker(const DeckTrackerParams& params, DeckDetectionSource* source);
  ~DeckTracker();
  DeckTracker(DeckTracker&&) noexcept;
  DeckTracker& operator=(DeckTracker&&) noexcept;
  DeckTracker(const DeckTracker&) = delete;
  DeckTracker& operator=(const DeckTracker&) = delete;

  /// Processes the next frame, taken at t_s (seconds, strictly increasing; see the file
  /// comment for a stamp that is not).
  TrackedDeck Track(const ImageView& image, double t_s) noexcept;
  /// Forgets the track, the counters and the last time stamp.
  void Reset() noexcept;
  /// Time of the last accepted frame, s (NaN before the first one).
  double last_time_s() const noexcept;

  const TrackerCounters& counters() const noexcept;
  const DeckTrackerParams& params() const noexcept;

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

}  // namespace deck
