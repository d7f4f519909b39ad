// Bindings of deck/sim: the seeded closed-loop truck-pass simulator (params, one run with an
// optional trace recorded in C++ and returned as numpy arrays, Monte Carlo, summary).
#include <pybind11/numpy.h>
#include <pybind11/pybind11.h>
#include <pybind11/stl.h>

#include <array>
#include <cstdint>
#include <string>
#include <utility>
#include <vector>

#include "bind_util.hpp"
#include "deck/sim/truck_pass.hpp"

namespace deck::py_bind {

namespace {

using namespace deck::sim;

// Trace of one run, recorded by a C++ RunObserver (no Python call per sample).
struct PyTrace {
  // Physics samples (true states, world frame).
  std::vector<double> t_s;
  std::vector<std::array<double, 3>> uav_w, deck_w;
  std::vector<int> state;
  // Processed frames.
  std::vector<double> frame_t_s, gimbal_pitch_rad, height_above_deck_m;
  std::vector<std::array<double, 3>> uav_in_deck_m, v_rel_w_m_s;
  std::vector<int> track_status, mission_state;
  std::vector<std::uint8_t> servo_ok;
};

py::array_t<double> Vec(const std::vector<double>& v) {
  py::array_t<double> out(static_cast<py::ssize_t>(v.size()));
  std::copy(v.begin(), v.end(), out.mutable_data());
  return out;
}

py::array_t<double> Vec3(const std::vector<std::array<double, 3>>& v) {
  py::array_t<double> out({static_cast<py::ssize_t>(v.size()), py::ssize_t{3}});
  double* d = out.mutable_data();
  for (const auto& a : v) d = std::copy(a.begin(), a.end(), d);
  return out;
}

template <class T>
py::array_t<T> VecT(const std::vector<T>& v) {
  py::array_t<T> out(static_cast<py::ssize_t>(v.size()));
  std::copy(v.begin(), v.end(), out.mutable_data());
  return out;
}

const std::vector<std::string> kTraceArrays = {"t_s",
                                               "uav_w",
                                               "deck_w",
                                               "state",
                                               "frame_t_s",
                                               "gimbal_pitch_rad",
                                               "height_above_deck_m",
                                               "uav_in_deck_m",
                                               "v_rel_w_m_s",
                                               "track_status",
                                               "mission_state",
                                               "servo_ok"};

py::array TraceArray(const PyTrace& t, const std::string& name) {
  if (name == "t_s") return Vec(t.t_s);
  if (name == "uav_w") return Vec3(t.uav_w);
  if (name == "deck_w") return Vec3(t.deck_w);
  if (name == "state") return VecT(t.state);
  if (name == "frame_t_s") return Vec(t.frame_t_s);
  if (name == "gimbal_pitch_rad") return Vec(t.gimbal_pitch_rad);
  if (name == "height_above_deck_m") return Vec(t.height_above_deck_m);
  if (name == "uav_in_deck_m") return Vec3(t.uav_in_deck_m);
  if (name == "v_rel_w_m_s") return Vec3(t.v_rel_w_m_s);
  if (name == "track_status") return VecT(t.track_status);
  if (name == "mission_state") return VecT(t.mission_state);
  if (name == "servo_ok") return VecT(t.servo_ok).attr("astype")("bool").cast<py::array>();
  throw py::key_error(name);
}

void RequireRunArgs(const ScenarioParams& p) { RequireValid(p, "ScenarioParams"); }

}  // namespace

void BindSim(py::module_& m) {
  {
    using P = RoadParams;
    auto c = StructBinder<P>(m, "RoadParams", "The road: straight or a constant-curvature arc.")
                 .field("width_m", &P::width_m, "asphalt width, m, > 0")
                 .field("curvature_1_m", &P::curvature_1_m,
                        "centreline curvature, 1/m, |k| <= 0.02 (positive turns right)")
                 .done();
    AddValidity(c);
  }
  {
    using P = TruckParams;
    auto c =
        StructBinder<P>(m, "TruckParams", "The truck carrying the deck on its rear.")
            .field("speed_kmh", &P::speed_kmh, "nominal speed, known to the UAV, km/h, (0, 100]")
            .field("speed_bias", &P::speed_bias, "per-run mean offset, +- fraction, [0, 0.5)")
            .field("speed_variation", &P::speed_variation,
                   "Ornstein-Uhlenbeck std-dev, fraction, [0, 0.5)")
            .field("speed_variation_tau_s", &P::speed_variation_tau_s, "correlation time, s, > 0")
            .field("length_m", &P::length_m, "body length, m")
            .field("width_m", &P::width_m, "body width, m")
            .field("height_m", &P::height_m, "deck height above the ground, m")
            .field("deck_from_front_m", &P::deck_from_front_m,
                   "deck centre behind the front of the body, m, (0, length_m)")
            .field("lateral_offset_max_m", &P::lateral_offset_max_m, "lane offset, +-, m, >= 0")
            .field("lead_time_s", &P::lead_time_s,
                   "front passes under the hover point after this, s, > 0")
            .field("lead_time_jitter_s", &P::lead_time_jitter_s, "+- this, s, [0, lead_time_s)")
            .done();
    AddValidity(c);
  }
  {
    using P = UavParams;
    auto c =
        StructBinder<P>(m, "UavParams", "Velocity-controlled quadrotor and its odometry.")
            .field("tau_xy_s", &P::tau_xy_s, "horizontal velocity response, s, > 0")
            .field("tau_z_s", &P::tau_z_s, "vertical, s, > 0")
            .field("tau_yaw_s", &P::tau_yaw_s, "yaw rate, s, > 0")
            .field("max_accel_m_s2", &P::max_accel_m_s2, "horizontal acceleration limit, m/s^2")
            .field("command_latency_s", &P::command_latency_s, "command to actuation, s, >= 0")
            .field("command_latency_jitter_s", &P::command_latency_jitter_s,
                   "+ uniform [0, this), s")
            .field("limits", &P::limits, "servo.VelocityLimits of the flight controller")
            .field("hover_altitude_m", &P::hover_altitude_m, "above ground, m")
            .field("hover_altitude_jitter_m", &P::hover_altitude_jitter_m, "uniform +-, m")
            .field("hover_lateral_max_m", &P::hover_lateral_max_m, "off the road centre, +-, m")
            .field("yaw_offset_max_rad", &P::yaw_offset_max_rad, "initial yaw offset, +-, rad")
            .field("legs_below_body_m", &P::legs_below_body_m, "legs below the body origin, m")
            .field("odom_pos_noise_m", &P::odom_pos_noise_m, "white position noise, m")
            .field("odom_pos_walk_m_sqrt_s", &P::odom_pos_walk_m_sqrt_s,
                   "position bias random walk, m/sqrt(s)")
            .field("odom_yaw_noise_rad", &P::odom_yaw_noise_rad, "white yaw noise, rad")
            .field("odom_yaw_bias_max_rad", &P::odom_yaw_bias_max_rad, "constant yaw bias, +-, rad")
            .done();
    AddValidity(c);
  }
  {
    using P = GimbalSimParams;
    auto c = StructBinder<P>(m, "GimbalSimParams", "Stabilised pitch gimbal.")
                 .field("max_rate_rad_s", &P::max_rate_rad_s, "pitch slew-rate limit, rad/s, > 0")
                 .field("hover_pitch_rad", &P::hover_pitch_rad, "pitch while hovering, rad")
                 .field("encoder_noise_rad", &P::encoder_noise_rad, "reported angle noise, rad")
                 .field("t_body_cam_m", &P::t_body_cam_m, "camera centre in the body frame, m")
                 .done();
    AddValidity(c);
  }
  {
    using P = LaserSimParams;
    auto c =
        StructBinder<P>(m, "LaserSimParams", "Three point lasers (nadir and +-side angle).")
            .field("rate_hz", &P::rate_hz, "sample rate, Hz, (0, 1000]")
            .field("side_angle_rad", &P::side_angle_rad, "outward skew of the side lasers, rad")
            .field("noise_m", &P::noise_m, "range noise std-dev, m")
            .field("dropout_probability", &P::dropout_probability, "[0, 1)")
            .field("max_range_m", &P::max_range_m, "no return beyond, m")
            .done();
    AddValidity(c);
  }
  {
    using P = CameraSimParams;
    auto c =
        StructBinder<P>(m, "CameraSimParams", "Onboard camera and image effects.")
            .field("K", &P::K, "CameraIntrinsics (640x360 by default)")
            .field("fps", &P::fps, "frame rate, Hz, (0, 240]")
            .field("exposure_s", &P::exposure_s, "exposure for motion blur, s (0 = none)")
            .field("noise_sigma_min", &P::noise_sigma_min, "grey levels")
            .field("noise_sigma_max", &P::noise_sigma_max, "grey levels, >= min")
            .field("illumination_min", &P::illumination_min, "global gain range, > 0")
            .field("illumination_max", &P::illumination_max, "")
            .field("illumination_drift", &P::illumination_drift, "[0, 0.5]")
            .field("glare_probability", &P::glare_probability, "glossy deck probability")
            .field("glare_max_level", &P::glare_max_level, "grey levels")
            .field("shadow", &P::shadow, "draw the UAV's shadow")
            .field("jpeg_quality", &P::jpeg_quality, "[1, 100]; 0 = no JPEG round trip")
            .field("deck_supersample", &P::deck_supersample, "[1, 8]")
            .field("apriltag_placeholder", &P::apriltag_placeholder, "grey square in the centre")
            .done();
    AddValidity(c);
  }
  py::enum_<GimbalMode>(m, "GimbalMode", "How the gimbal is driven during the servo phase.")
      .value("TRACK_ALWAYS", GimbalMode::kTrackAlways, "pitch law keeps the deck centred")
      .value("FIXED_IN_SERVO", GimbalMode::kFixedInServo,
             "fixed landing pitch once over the vehicle in SERVO");
  {
    using P = PipelineParams;
    auto c =
        StructBinder<P>(m, "PipelineParams", "The pipeline under test and its timing model.")
            .field("gimbal_mode", &P::gimbal_mode, "GimbalMode")
            .field("gimbal_fix_above_ground_m", &P::gimbal_fix_above_ground_m, "m, > 0")
            .field("use_tracker", &P::use_tracker, "DeckTracker (True) or DeckDetector per frame")
            .field("tracker", &P::tracker, "DeckTrackerParams")
            .field("ibvs", &P::ibvs, "servo.IbvsParams (radius and camera offset overwritten)")
            .field("gimbal", &P::gimbal, "servo.GimbalParams")
            .field("mission", &P::mission, "mission.MissionParams")
            .field("lasers", &P::lasers, "mission.LaserParams")
            .field("servo_on_prediction", &P::servo_on_prediction,
                   "servo on the tracker's coasted predictions too")
            .field("processing_delay_s", &P::processing_delay_s,
                   "modelled per-frame delay, s, [0, 1)")
            .field("processing_delay_jitter_s", &P::processing_delay_jitter_s, "+ uniform, s")
            .field("use_measured_delay", &P::use_measured_delay,
                   "measured wall time instead (non-deterministic)")
            .done();
    AddValidity(c);
  }
  {
    using P = ScenarioParams;
    auto c = StructBinder<P>(m, "ScenarioParams",
                             "A truck-pass scenario. The plain constructor gives the C++ field "
                             "defaults; ScenarioParams.default() the tuned set-up.")
                 .field("road", &P::road, "RoadParams")
                 .field("truck", &P::truck, "TruckParams (speed_kmh sets the speed)")
                 .field("uav", &P::uav, "UavParams")
                 .field("gimbal", &P::gimbal, "GimbalSimParams")
                 .field("lasers", &P::lasers, "LaserSimParams")
                 .field("camera", &P::camera, "CameraSimParams")
                 .field("deck", &P::deck, "synth.DeckPatternSpec")
                 .field("pipeline", &P::pipeline, "PipelineParams")
                 .field("physics_dt_s", &P::physics_dt_s, "integration step, s, (0, 0.01]")
                 .field("max_time_s", &P::max_time_s, "run time-out, s, > 0")
                 .field("randomize", &P::randomize, "randomise the ranges from the seed")
                 .done();
    AddValidity(c);
    c.def_static("default", &ScenarioParams::Default,
                 "The paper's set-up with the sim's tuned pipeline (15 km/h).");
    c.def_static("for_speed", &ScenarioParams::ForSpeed, py::arg("speed_kmh"),
                 "default() at speed_kmh with the suggested trigger (lasers from 10 km/h up, "
                 "the camera below).");
  }

  py::enum_<Outcome>(m, "Outcome", "How a run ended.")
      .value("LANDED", Outcome::kLanded, "legs touched the deck square")
      .value("ABORTED", Outcome::kAborted, "the mission aborted (see abort_reason)")
      .value("MISSED", Outcome::kMissed, "contact elsewhere (roof, side, ground)")
      .value("TIMEOUT", Outcome::kTimeout, "nothing happened before max_time_s");

  {
    using R = RunResult;
    auto c = StructBinder<R>(m, "RunResult", "Score of one run (ground truth used here only).")
                 .field("seed", &R::seed, "")
                 .field("outcome", &R::outcome, "Outcome")
                 .field("abort_reason", &R::abort_reason, "mission.AbortReason")
                 .field("detail", &R::detail, "e.g. 'deck', 'truck roof', 'ground', abort reason")
                 .field("final_state", &R::final_state, "mission.MissionState")
                 .field("trigger", &R::trigger, "mission.TriggerSource")
                 .field("t_trigger_s", &R::t_trigger_s, "s (-1: none)")
                 .field("t_first_detection_s", &R::t_first_detection_s, "s (-1: none)")
                 .field("t_end_s", &R::t_end_s, "contact, abort or time-out, s")
                 .field("time_to_land_s", &R::time_to_land_s,
                        "first detection to touchdown (landed only, else -1), s")
                 .field("touchdown_dx_m", &R::touchdown_dx_m, "body origin in the deck frame, m")
                 .field("touchdown_dy_m", &R::touchdown_dy_m, "")
                 .field("touchdown_error_m", &R::touchdown_error_m,
                        "horizontal distance, m (contact only, else -1)")
                 .field("v_rel_horizontal_m_s", &R::v_rel_horizontal_m_s,
                        "UAV minus truck velocity at contact, horizontal norm, m/s")
                 .field("v_rel_vertical_m_s", &R::v_rel_vertical_m_s, "vertical (down +), m/s")
                 .field("frames", &R::frames, "frames processed")
                 .field("frames_skipped", &R::frames_skipped, "dropped while busy")
                 .field("frames_deck_visible", &R::frames_deck_visible, "")
                 .field("frames_detected", &R::frames_detected, "")
                 .field("detection_rate", &R::detection_rate, "detected / visible")
                 .field("truck_speed_mean_m_s", &R::truck_speed_mean_m_s, "")
                 .field("mean_pipeline_ms", &R::mean_pipeline_ms,
                        "measured wall time per frame (not deterministic)")
                 .done();
    c.def("landed", [](const R& r) { return r.outcome == Outcome::kLanded; });
  }
  {
    auto c = StructBinder<Quantiles>(m, "Quantiles", "Quantiles of a sample.")
                 .field("n", &Quantiles::n, "")
                 .field("median", &Quantiles::median, "")
                 .field("p95", &Quantiles::p95, "")
                 .field("mean", &Quantiles::mean, "")
                 .field("max", &Quantiles::max, "")
                 .done();
    (void)c;
    using S = MonteCarloSummary;
    auto s = StructBinder<S>(m, "MonteCarloSummary", "Summary of Monte Carlo runs.")
                 .field("runs", &S::runs, "")
                 .field("landed", &S::landed, "")
                 .field("aborted", &S::aborted, "")
                 .field("missed", &S::missed, "")
                 .field("timeout", &S::timeout, "")
                 .field("landed_rate", &S::landed_rate, "")
                 .field("time_to_land_s", &S::time_to_land_s, "landed runs")
                 .field("touchdown_error_m", &S::touchdown_error_m, "landed runs")
                 .field("v_rel_horizontal_m_s", &S::v_rel_horizontal_m_s, "landed runs")
                 .field("v_rel_vertical_m_s", &S::v_rel_vertical_m_s, "landed runs")
                 .field("detection_rate", &S::detection_rate, "runs with a visible deck")
                 .field("by_detail", &S::by_detail, "(\"outcome: detail\", count), sorted")
                 .done();
    (void)s;
  }

  py::class_<PyTrace> tr(
      m, "Trace",
      "Trace of one run as numpy arrays. Physics samples (true states, world "
      "frame x forward, y right, z down, m): t_s (N,), uav_w (N, 3), deck_w "
      "(N, 3), state (N,) int MissionState. Processed frames: frame_t_s (M,), "
      "gimbal_pitch_rad, height_above_deck_m, uav_in_deck_m (M, 3), "
      "v_rel_w_m_s (M, 3), track_status / mission_state (int), servo_ok (bool).");
  for (const std::string& name : kTraceArrays) {
    tr.def_property_readonly(name.c_str(),
                             [name](const PyTrace& t) { return TraceArray(t, name); });
  }
  tr.def(
      "to_dict",
      [](const PyTrace& t) {
        py::dict d;
        for (const std::string& name : kTraceArrays) d[py::str(name)] = TraceArray(t, name);
        return d;
      },
      "The arrays as a dict of numpy arrays.");
  tr.def("__len__", [](const PyTrace& t) { return t.t_s.size(); });
  tr.def("__repr__", [](const PyTrace& t) {
    return "Trace(samples=" + std::to_string(t.t_s.size()) +
           ", frames=" + std::to_string(t.frame_t_s.size()) + ")";
  });

  m.def(
      "run_truck_pass",
      [](const ScenarioParams& p, std::uint64_t seed) {
        RequireRunArgs(p);
        py::gil_scoped_release release;
        return RunTruckPass(p, seed);
      },
      py::arg("params"), py::arg("seed"),
      "Runs one seeded truck pass; the result depends only on (params, seed). Raises "
      "ValueError naming the field for invalid params.");
  m.def(
      "run_truck_pass_traced",
      [](const ScenarioParams& p, std::uint64_t seed, int sample_every) {
        RequireRunArgs(p);
        if (sample_every < 1) {
          throw py::value_error("sample_every must be >= 1, got " + std::to_string(sample_every));
        }
        PyTrace trace;
        RunResult r;
        {
          py::gil_scoped_release release;
          RunObserver obs;
          obs.sample_every = sample_every;
          obs.on_sample = [&trace](const TraceSample& s) {
            trace.t_s.push_back(s.t_s);
            trace.uav_w.push_back(s.uav_w);
            trace.deck_w.push_back(s.deck_w);
            trace.state.push_back(static_cast<int>(s.state));
          };
          obs.on_frame = [&trace](const FrameRecord& f) {
            trace.frame_t_s.push_back(f.t_s);
            trace.gimbal_pitch_rad.push_back(f.gimbal_pitch_rad);
            trace.height_above_deck_m.push_back(f.height_above_deck_m);
            trace.uav_in_deck_m.push_back(f.uav_in_deck_m);
            trace.v_rel_w_m_s.push_back(f.v_rel_w_m_s);
            trace.track_status.push_back(static_cast<int>(f.track.status));
            trace.mission_state.push_back(static_cast<int>(f.mission.state));
            trace.servo_ok.push_back(f.servo_ok ? 1 : 0);
          };
          r = RunTruckPass(p, seed, &obs);
        }
        return std::make_pair(std::move(r), std::move(trace));
      },
      py::arg("params"), py::arg("seed"), py::arg("sample_every") = 10,
      "run_truck_pass that also records a Trace (a physics sample every `sample_every` steps "
      "of physics_dt_s, and every processed frame); returns (RunResult, Trace).");
  m.def(
      "run_monte_carlo",
      [](const ScenarioParams& p, std::uint64_t first_seed, int runs, int jobs) {
        RequireRunArgs(p);
        if (runs < 1) throw py::value_error("runs must be >= 1, got " + std::to_string(runs));
        if (jobs < 1) throw py::value_error("jobs must be >= 1, got " + std::to_string(jobs));
        py::gil_scoped_release release;
        return RunMonteCarlo(p, first_seed, runs, jobs);
      },
      py::arg("params"), py::arg("first_seed"), py::arg("runs"), py::arg("jobs") = 1,
      "Runs seeds first_seed .. first_seed + runs - 1 on `jobs` threads; results in seed "
      "order, identical for any `jobs`.");
  m.def(
      "summarize",
      [](const std::vector<RunResult>& results) {
        py::gil_scoped_release release;
        return Summarize(results);
      },
      py::arg("results"), "MonteCarloSummary of a list of RunResult.");
}

}  // namespace deck::py_bind
