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
          .field("max_coast_frames", &P::max_coast_frames, "missed frames coasted, [0, 1000]")
          .field("reacquire_after_outliers", &P::reacquire_after_outliers, "[0, 100]")
          .field("roi_scale", &P::roi_scale, ">= 1")
          .field("roi_margin_px", &P::roi_margin_px, ">= 0")
          .field("roi_sigmas", &P::roi_sigmas, ">= 0")
          .field("roi_max_area_fraction", &P::roi_max_area_fraction, "(0, 1]")
          .field("fast_path", &P::fast_path, "ring-edge probe before any detector call")
          .field("refine", &P::refine, "refine accepted detections with EllipseRefiner")
          .field("refiner", &P::refiner, "EllipseRefinerParams")
          .done();
  AddValidity(tp);

  py::enum_<TrackStatus>(m, "TrackStatus")
      .value("DETECTED", TrackStatus::kDetected, "a gated detection updated the track")
      .value("PREDICTED", TrackStatus::kPredicted, "coasting on the prediction")
      .value("LOST", TrackStatus::kLost, "no track");

  using T = TrackedDeck;
  auto td =
      StructBinder<T>(m, "TrackedDeck", "Per-frame tracker output.")
          .field("status", &T::status, "TrackStatus")
          .field("ellipse", &T::ellipse, "outer ring ellipse, canonical (unless LOST)")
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
                .done();
  (void)tc;

  py::class_<PyTracker>(m, "DeckTracker",
                        "Temporal tracking of the deck ellipse: feed frames in time order.")
      .def(py::init([](const std::optional<P>& p) {
             P params = p.value_or(P());
             RequireValid(params, "DeckTrackerParams");
             return std::make_unique<PyTracker>(params);
           }),
           py::arg("params") = py::none())
      .def(
          "track",
          [](PyTracker& t, const py::handle& image, double t_s) {
            GrayInput in(image, "image");
            py::gil_scoped_release release;
            std::lock_guard<std::mutex> lock(t.mu);
            return t.tracker.Track(in.view(), t_s);
          },
          py::arg("image"), py::arg("t_s"), "Next frame, taken at t_s (seconds, increasing).")
      .def("reset", [](PyTracker& t) { t.tracker.Reset(); })
      .def_property_readonly("counters", [](PyTracker& t) { return t.tracker.counters(); })
      .def_property_readonly("params", [](PyTracker& t) { return t.tracker.params(); });
}

}  // namespace deck::py_bind
