// Bindings of deck/track: the temporal deck tracker (the commonly tuned fields of its params).
#include <pybind11/numpy.h>
#include <pybind11/pybind11.h>
#include <pybind11/stl.h>

#include <memory>
#include <mutex>
#include <optional>

#include "bind_util.hpp"
#include "deck/track/deck_tracker.hpp"
#include "deck/track/ellipse_filter.hpp"

namespace deck::py_bind {

namespace {

struct PyTracker {
  explicit PyTracker(const DeckTrackerParams& p) : tracker(p) {}
  PyTracker(const DeckTrackerParams& p, const CameraModel& camera) : tracker(p, camera) {}
  DeckTracker tracker;
  std::mutex mu;
};

}  // namespace

void BindTrack(py::module_& m) {
  using F = EllipseFilterParams;
  auto fp = StructBinder<F>(m, "EllipseFilterParams",
                            "Constant-velocity Kalman filter on (cx, cy, a, b, theta).")
                .field("center_accel_px_s2", &F::center_accel_px_s2, "process noise, px/s^2")
                .field("axis_accel_px_s2", &F::axis_accel_px_s2, "process noise, px/s^2")
                .field("angle_accel_rad_s2", &F::angle_accel_rad_s2, "process noise, rad/s^2")
                .field("center_sigma_px", &F::center_sigma_px, "measurement noise, px")
                .field("axis_sigma_px", &F::axis_sigma_px, "measurement noise, px")
                .field("angle_sigma_rad", &F::angle_sigma_rad, "measurement noise, rad")
                .field("angle_roundness_rad_px", &F::angle_roundness_rad_px,
                       "angle noise growth for near-circles")
                .field("init_rate_sigma_px_s", &F::init_rate_sigma_px_s, "")
                .field("init_angle_rate_sigma_rad_s", &F::init_angle_rate_sigma_rad_s, "")
                .field("max_dt_s", &F::max_dt_s, "longest prediction step, s (larger gaps use it)")
                .done();
  AddValidity(fp);

  using P = DeckTrackerParams;
  auto tp =
      StructBinder<P>(m, "DeckTrackerParams",
                      "Tracker parameters (the commonly tuned fields are bound; the others keep "
                      "their C++ defaults, see deck/track/deck_tracker.hpp).")
          .field("detector", &P::detector, "DeckDetectorParams of the default source")
          .field("filter", &P::filter, "EllipseFilterParams")
          .field("gate_mahalanobis_sq", &P::gate_mahalanobis_sq,
                 "gate on the squared Mahalanobis innovation (5 dof), > 0")
          .field("gate_max_axis_ratio", &P::gate_max_axis_ratio,
                 "a candidate whose semi-axes differ from the prediction's by more than this "
                 "factor fails the gate, >= 1 (0: off)")
          .field("max_coast_frames", &P::max_coast_frames, "missed frames coasted, [0, 1000]")
          .field("reacquire_after_outliers", &P::reacquire_after_outliers, "[0, 100]")
          .field("roi_scale", &P::roi_scale, ">= 1")
          .field("roi_margin_px", &P::roi_margin_px, ">= 0")
          .field("roi_sigmas", &P::roi_sigmas, ">= 0")
          .field("roi_max_area_fraction", &P::roi_max_area_fraction, "(0, 1]")
          .field("fast_path", &P::fast_path, "ring-edge probe before any detector call")
          .field("close_range", &P::close_range,
                 "run the close-range estimator (cross, square, tag) when the ring is big, cut "
                 "or lost")
          .field("close_range_update", &P::close_range_update,
                 "feed close-range centres into the filter; they carry the track while the ring "
                 "is out of view")
          .field("close_range_gate_mahalanobis_sq", &P::close_range_gate_mahalanobis_sq,
                 "gate on the close-range centre (2 dof), > 0")
          .field("close_range_max_frames", &P::close_range_max_frames,
                 "frames carried by close-range centres since the last ring, [0, 100000]")
          .field("cut_noise_gain", &P::cut_noise_gain,
                 "noise factor growth for border-cut rings, >= 0 (0: off)")
          .field("refine", &P::refine, "refine accepted detections with EllipseRefiner")
          .field("refiner", &P::refiner, "EllipseRefinerParams")
          .done();
  AddValidity(tp);

  py::enum_<FrameInput>(m, "FrameInput", "Whether DeckTracker processed a frame.")
      .value("ACCEPTED", FrameInput::kAccepted, "processed")
      .value("TIME_NOT_FINITE", FrameInput::kTimeNotFinite, "t_s is NaN or infinite")
      .value("TIME_NOT_INCREASING", FrameInput::kTimeNotIncreasing,
             "t_s is not after the last accepted frame's");

  py::enum_<TrackStatus>(m, "TrackStatus")
      .value("DETECTED", TrackStatus::kDetected, "a gated detection updated the track")
      .value("PREDICTED", TrackStatus::kPredicted, "coasting on the prediction")
      .value("LOST", TrackStatus::kLost, "no track");

  py::enum_<CenterSource>(m, "CenterSource")
      .value("NONE", CenterSource::kNone)
      .value("CROSS", CenterSource::kCross)
      .value("RING", CenterSource::kRing)
      .value("APRILTAG", CenterSource::kAprilTag)
      .value("SQUARE", CenterSource::kSquare);

  auto cc = StructBinder<CenterCandidate>(m, "CenterCandidate", "One close-range source's centre.")
                .field("available", &CenterCandidate::available, "")
                .field("x_px", &CenterCandidate::x_px, "")
                .field("y_px", &CenterCandidate::y_px, "")
                .field("std_px", &CenterCandidate::std_px, "1-sigma, px")
                .done();
  (void)cc;

  using E = CloseRangeEstimate;
  auto ce =
      StructBinder<E>(m, "CloseRangeEstimate",
                      "The deck centre found close to the deck (cross, square, ring, tag).")
          .field("found", &E::found, "")
          .field("center_x_px", &E::center_x_px, "")
          .field("center_y_px", &E::center_y_px, "")
          .field("center_std_px", &E::center_std_px, "1-sigma of the centre, px")
          .field("source", &E::source, "CenterSource with the largest weight")
          .field("cross_found", &E::cross_found, "")
          .field("cross_x_px", &E::cross_x_px, "")
          .field("cross_y_px", &E::cross_y_px, "")
          .field("cross_arms", &E::cross_arms, "")
          .field("square_sides", &E::square_sides, "")
          .field("square_corners", &E::square_corners, "")
          .field("sources_used", &E::sources_used, "bit (1 << CenterSource) per source fused")
          .field("sources_rejected", &E::sources_rejected, "bit per source dropped as inconsistent")
          .field("time_ms", &E::time_ms, "")
          .done();
  ce.def(
      "candidate", [](const E& e, CenterSource s) { return e.by_source[static_cast<int>(s)]; },
      py::arg("source"), "The centre this source gave on its own (CenterCandidate).");
  ce.def(
      "used", [](const E& e, CenterSource s) { return e.used(s); }, py::arg("source"),
      "This source was fused.");

  using T = TrackedDeck;
  auto td =
      StructBinder<T>(m, "TrackedDeck", "Per-frame tracker output.")
          .field("input", &T::input, "FrameInput: ACCEPTED, or why the frame was not processed")
          .field("status", &T::status, "TrackStatus")
          .field("ellipse", &T::ellipse, "outer ring ellipse, canonical (unless LOST)")
          .field("undistorted_valid", &T::undistorted_valid,
                 "ellipse_undistorted is set (not LOST, and the outline could be mapped)")
          .field("ellipse_undistorted", &T::ellipse_undistorted,
                 "the ring in undistorted px (tracker with a distorting camera: a detected frame "
                 "measured again and fitted in undistorted px, a prediction mapped); equal to "
                 "ellipse without a lens")
          .field("covariance", &T::covariance,
                 "25 values, row-major 5x5 covariance of (cx, cy, a, b, theta)")
          .field("age_frames", &T::age_frames, "")
          .field("missed_frames", &T::missed_frames, "")
          .field("detection", &T::detection, "accepted raw DeckDetection (found=False if none)")
          .field("innovation_mahalanobis_sq", &T::innovation_mahalanobis_sq, "")
          .field("roi_searched", &T::roi_searched, "")
          .field("full_frame_searched", &T::full_frame_searched, "")
          .field("reacquired", &T::reacquired, "")
          .field("refined", &T::refined, "")
          .field("fast_path", &T::fast_path, "")
          .field("roi", &T::roi, "RectI searched")
          .field("center_valid", &T::center_valid, "deck centre estimate available")
          .field("center_x_px", &T::center_x_px, "")
          .field("center_y_px", &T::center_y_px, "")
          .field("center_source", &T::center_source, "CenterSource of the centre")
          .field("visible_fraction", &T::visible_fraction,
                 "fraction of the accepted ellipse's outline inside the image")
          .field("close_range_ran", &T::close_range_ran, "")
          .field("close_range_updated", &T::close_range_updated,
                 "the close-range centre updated the filter this frame")
          .field("close_range", &T::close_range, "CloseRangeEstimate (when close_range_ran)")
          .field("time_ms", &T::time_ms, "wall time of this call, ms")
          .done();
  td.def(
      "covariance_matrix",
      [](const T& t) {
        py::array_t<double> out({py::ssize_t{5}, py::ssize_t{5}});
        std::copy(t.covariance.begin(), t.covariance.end(), out.mutable_data());
        return out;
      },
      "The covariance as a 5x5 array.");

  auto tc = StructBinder<TrackerCounters>(m, "TrackerCounters", "Counters since reset.")
                .field("frames", &TrackerCounters::frames, "")
                .field("detected", &TrackerCounters::detected, "")
                .field("predicted", &TrackerCounters::predicted, "")
                .field("lost", &TrackerCounters::lost, "")
                .field("fast_hits", &TrackerCounters::fast_hits, "")
                .field("roi_searches", &TrackerCounters::roi_searches, "")
                .field("full_searches", &TrackerCounters::full_searches, "")
                .field("gate_rejections", &TrackerCounters::gate_rejections, "")
                .field("track_losses", &TrackerCounters::track_losses, "")
                .field("acquisitions", &TrackerCounters::acquisitions, "")
                .field("close_range_runs", &TrackerCounters::close_range_runs, "")
                .field("close_range_updates", &TrackerCounters::close_range_updates, "")
                .field("rejected", &TrackerCounters::rejected,
                       "frames not processed for their time stamp (C++ callers)")
                .done();
  (void)tc;

  py::class_<PyTracker>(m, "DeckTracker",
                        "Temporal tracking of the deck ellipse: feed frames in time order.")
      .def(py::init([](const std::optional<P>& p, const std::optional<CameraModel>& camera) {
             P params = p.value_or(P());
             RequireValid(params, "DeckTrackerParams");
             if (!camera) return std::make_unique<PyTracker>(params);
             RequireValid(*camera, "CameraModel");
             return std::make_unique<PyTracker>(params, *camera);
           }),
           py::arg("params") = py::none(), py::arg("camera") = py::none(),
           "Raises ValueError naming the field when the params (or the camera) are invalid. "
           "With `camera` (a CameraModel) the detector works through its distortion (frames "
           "must have its size); the track stays in frame px and each TrackedDeck also carries "
           "ellipse_undistorted.")
      .def(
          "track",
          [](PyTracker& t, const py::handle& image, double t_s) {
            GrayInput in(image, "image");
            TrackedDeck out;
            double last = 0.0;
            {
              py::gil_scoped_release release;
              std::lock_guard<std::mutex> lock(t.mu);
              last = t.tracker.last_time_s();
              out = t.tracker.Track(in.view(), t_s);
            }
            // The C++ tracker leaves such a frame unprocessed and says why (no exception on the
            // per-frame path); here the caller gets an error it cannot overlook.
            if (out.input == FrameInput::kTimeNotFinite)
              throw py::value_error(
                  "DeckTracker.track: t_s must be a finite time in seconds, got " +
                  py::repr(py::float_(t_s)).cast<std::string>() + "; the frame was not processed");
            if (out.input == FrameInput::kTimeNotIncreasing)
              throw py::value_error(
                  "DeckTracker.track: t_s=" + py::repr(py::float_(t_s)).cast<std::string>() +
                  " is not after the previous frame's t_s=" +
                  py::repr(py::float_(last)).cast<std::string>() +
                  " (times must increase; a repeated or out-of-order frame is not processed, "
                  "call reset() to start again)");
            return out;
          },
          py::arg("image"), py::arg("t_s"),
          "Next frame, taken at t_s (seconds, strictly increasing). Raises ValueError for a "
          "NaN/infinite t_s or one not after the previous frame's; the track is then unchanged.")
      .def(
          "reset", [](PyTracker& t) { t.tracker.Reset(); },
          "Forgets the track, the counters and the last time stamp.")
      .def_property_readonly(
          "last_time_s", [](PyTracker& t) { return t.tracker.last_time_s(); },
          "time of the last accepted frame, s (nan before the first)")
      .def_property_readonly("counters", [](PyTracker& t) { return t.tracker.counters(); })
      .def_property_readonly("params", [](PyTracker& t) { return t.tracker.params(); });
}

}  // namespace deck::py_bind
