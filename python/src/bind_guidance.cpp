// Bindings of deck/guidance (submodule deck.guidance): rendezvous guidance, level-feature servo,
// the estimator-driven landing mission. Eigen vectors are numpy arrays (pybind11/eigen.h).
#include <pybind11/eigen.h>
#include <pybind11/pybind11.h>
#include <pybind11/stl.h>

#include "bind_util.hpp"
#include "deck/guidance/landing_mission.hpp"
#include "deck/guidance/level_servo.hpp"
#include "deck/guidance/rendezvous.hpp"

namespace deck::py_bind {

void BindGuidance(py::module_& m) {
  using RP = RendezvousParams;
  auto rp = StructBinder<RP>(m, "RendezvousParams", "Rendezvous and landing guidance settings.")
                .field("position_gain_1_s", &RP::position_gain_1_s, "1/s")
                .field("brake_accel_m_s2", &RP::brake_accel_m_s2, "m/s^2")
                .field("response_lag_s", &RP::response_lag_s, "s")
                .field("max_closing_speed_m_s", &RP::max_closing_speed_m_s, "m/s")
                .field("accel_feedforward_s", &RP::accel_feedforward_s, "s")
                .field("target_offset_m", &RP::target_offset_m, "from the deck centre, m")
                .field("approach_behind_m", &RP::approach_behind_m, "m")
                .field("integral_gain_1_s2", &RP::integral_gain_1_s2, "1/s^2")
                .field("max_integral_m_s", &RP::max_integral_m_s, "m/s")
                .field("integral_radius_m", &RP::integral_radius_m, "m")
                .field("integral_leak_s", &RP::integral_leak_s, "s")
                .field("approach_height_m", &RP::approach_height_m, "m")
                .field("view_elevation_rad", &RP::view_elevation_rad, "rad")
                .field("max_approach_height_m", &RP::max_approach_height_m, "m")
                .field("height_gain_1_s", &RP::height_gain_1_s, "1/s")
                .field("climb_speed_m_s", &RP::climb_speed_m_s, "m/s")
                .field("cone_radius_m", &RP::cone_radius_m, "m")
                .field("cone_slope", &RP::cone_slope, "")
                .field("cone_slowdown_above_m", &RP::cone_slowdown_above_m, "m")
                .field("commit_height_m", &RP::commit_height_m, "m")
                .field("align_speed_m_s", &RP::align_speed_m_s, "m/s")
                .field("align_speed_slope_1_s", &RP::align_speed_slope_1_s, "1/s")
                .field("descent_speed_m_s", &RP::descent_speed_m_s, "m/s")
                .field("contact_speed_m_s", &RP::contact_speed_m_s, "m/s")
                .field("flare_gain_1_s", &RP::flare_gain_1_s, "1/s")
                .field("descent_lead_s", &RP::descent_lead_s, "s")
                .field("contact_height_m", &RP::contact_height_m, "m")
                .field("yaw_gain_1_s", &RP::yaw_gain_1_s, "1/s")
                .field("max_horizontal_m_s", &RP::max_horizontal_m_s, "m/s")
                .field("max_vertical_m_s", &RP::max_vertical_m_s, "m/s")
                .field("max_yaw_rate_rad_s", &RP::max_yaw_rate_rad_s, "rad/s")
                .done();
  AddValidity(rp);
  py::enum_<GuidancePhase>(m, "GuidancePhase")
      .value("APPROACH", GuidancePhase::kApproach)
      .value("DESCEND", GuidancePhase::kDescend)
      .value("GO_AROUND", GuidancePhase::kGoAround);
  auto gi = StructBinder<GuidanceInput>(m, "GuidanceInput", "One guidance step's input.")
                .field("estimate", &GuidanceInput::estimate, "deck.estimate.DeckEstimate")
                .field("v_uav_w_m_s", &GuidanceInput::v_uav_w_m_s, "odometry, world, m/s")
                .field("yaw_rad", &GuidanceInput::yaw_rad, "odometry yaw")
                .field("v_integral_w_m_s", &GuidanceInput::v_integral_w_m_s, "m/s")
                .done();
  (void)gi;
  auto gc = StructBinder<GuidanceCommand>(m, "GuidanceCommand", "One guidance step's output.")
                .field("ok", &GuidanceCommand::ok, "")
                .field("v_w_m_s", &GuidanceCommand::v_w_m_s, "world, m/s")
                .field("v_body_m_s", &GuidanceCommand::v_body_m_s, "levelled body, m/s")
                .field("yaw_rate_rad_s", &GuidanceCommand::yaw_rate_rad_s, "")
                .field("error_w_m", &GuidanceCommand::error_w_m, "target - UAV, m")
                .field("horizontal_error_m", &GuidanceCommand::horizontal_error_m, "m")
                .field("height_above_deck_m", &GuidanceCommand::height_above_deck_m, "m")
                .field("relative_speed_m_s", &GuidanceCommand::relative_speed_m_s, "m/s")
                .field("cone_radius_m", &GuidanceCommand::cone_radius_m, "m")
                .field("in_cone", &GuidanceCommand::in_cone, "")
                .field("target_height_m", &GuidanceCommand::target_height_m, "m")
                .field("saturated", &GuidanceCommand::saturated, "")
                .done();
  (void)gc;
  m.def("closing_velocity", &ClosingVelocity, py::arg("params"), py::arg("error_m"));
  m.def("descent_speed", &DescentSpeed, py::arg("params"), py::arg("height_m"));
  m.def("approach_height", &ApproachHeight, py::arg("params"), py::arg("distance_m"));
  m.def("target_offset", &TargetOffset, py::arg("params"), py::arg("height_m"),
        py::arg("v_deck_m_s"));
  m.def("compute_guidance", &ComputeGuidance, py::arg("params"), py::arg("phase"),
        py::arg("input"));
  m.def("gimbal_aim_pitch", &GimbalAimPitch, py::arg("p_rel_w_m"), py::arg("yaw_rad"),
        py::arg("t_body_cam_m"), py::arg("min_pitch_rad"), py::arg("max_pitch_rad"));

  auto lp = StructBinder<LevelServoParams>(m, "LevelServoParams", "Level-feature servo.")
                .field("ring_radius_m", &LevelServoParams::ring_radius_m, "m")
                .field("t_body_cam_m", &LevelServoParams::t_body_cam_m, "m")
                .field("lambda_1_s", &LevelServoParams::lambda_1_s, "gain, 1/s")
                .field("landing_height_m", &LevelServoParams::landing_height_m, "m")
                .field("max_horizontal_m_s", &LevelServoParams::max_horizontal_m_s, "m/s")
                .field("max_vertical_m_s", &LevelServoParams::max_vertical_m_s, "m/s")
                .done();
  AddValidity(lp);
  auto li = StructBinder<LevelServoInput>(m, "LevelServoInput", "")
                .field("deck_px", &LevelServoInput::deck_px, "ring ellipse, px")
                .field("R_w_cam", &LevelServoInput::R_w_cam, "3x3")
                .field("R_w_body", &LevelServoInput::R_w_body, "3x3")
                .field("v_ff_body_m_s", &LevelServoInput::v_ff_body_m_s, "m/s")
                .done();
  (void)li;
  auto lc = StructBinder<LevelServoCommand>(m, "LevelServoCommand", "")
                .field("ok", &LevelServoCommand::ok, "")
                .field("v_body_m_s", &LevelServoCommand::v_body_m_s, "m/s")
                .field("features_m", &LevelServoCommand::features_m, "s, m")
                .field("error_m", &LevelServoCommand::error_m, "s - s*, m")
                .field("saturated", &LevelServoCommand::saturated, "")
                .done();
  (void)lc;
  m.def("compute_level_servo", &ComputeLevelServo, py::arg("params"), py::arg("K"),
        py::arg("input"));

  py::enum_<LandingState>(m, "LandingState")
      .value("SEARCH", LandingState::kSearch)
      .value("APPROACH", LandingState::kApproach)
      .value("DESCEND", LandingState::kDescend)
      .value("GO_AROUND", LandingState::kGoAround)
      .value("LANDED", LandingState::kLanded)
      .value("ABORT", LandingState::kAbort);
  py::enum_<GoAroundReason>(m, "GoAroundReason")
      .value("NONE", GoAroundReason::kNone)
      .value("LOST", GoAroundReason::kLost)
      .value("OFF_CONE", GoAroundReason::kOffCone)
      .value("UNSAFE_HEIGHT", GoAroundReason::kUnsafeHeight)
      .value("BLIND_TOO_LONG", GoAroundReason::kBlindTooLong);
  py::enum_<LandingAbortReason>(m, "LandingAbortReason")
      .value("NONE", LandingAbortReason::kNone)
      .value("TOO_MANY_ATTEMPTS", LandingAbortReason::kTooManyAttempts)
      .value("TIME_BUDGET", LandingAbortReason::kTimeBudget)
      .value("COMMANDED", LandingAbortReason::kCommanded);
  using MP = RendezvousMissionParams;
  auto mp = StructBinder<MP>(m, "RendezvousMissionParams", "The estimator-driven landing mission.")
                .field("guidance", &MP::guidance, "RendezvousParams")
                .field("laser_start", &MP::laser_start, "laser hand-off with a prior speed")
                .field("deck_behind_at_trigger_m", &MP::deck_behind_at_trigger_m, "m")
                .field("laser_start_accel_m_s2", &MP::laser_start_accel_m_s2, "m/s^2")
                .field("min_track_s", &MP::min_track_s, "s")
                .field("align_hold_s", &MP::align_hold_s, "s")
                .field("go_around_cone_factor", &MP::go_around_cone_factor, "")
                .field("go_around_check_height_m", &MP::go_around_check_height_m, "m")
                .field("lost_goaround_s", &MP::lost_goaround_s, "s")
                .field("max_blind_s", &MP::max_blind_s, "s")
                .field("lost_search_s", &MP::lost_search_s, "s")
                .field("max_attempts", &MP::max_attempts, "")
                .field("max_mission_s", &MP::max_mission_s, "s")
                .field("contact_range_m", &MP::contact_range_m, "m")
                .field("contact_confirm", &MP::contact_confirm, "")
                .field("contact_estimate_margin_m", &MP::contact_estimate_margin_m, "m")
                .field("min_altitude_m", &MP::min_altitude_m, "m")
                .field("abort_climb_m_s", &MP::abort_climb_m_s, "m/s")
                .field("hold_gain_1_s", &MP::hold_gain_1_s,
                       "position hold while waiting, 1/s (0: off, a zero-velocity hover)")
                .field("hold_max_speed_m_s", &MP::hold_max_speed_m_s, "m/s")
                .field("search_pitch_rad", &MP::search_pitch_rad, "rad")
                .field("look_down_height_m", &MP::look_down_height_m, "m")
                .field("look_down_error_m", &MP::look_down_error_m, "m")
                .field("min_pitch_rad", &MP::min_pitch_rad, "rad")
                .field("max_pitch_rad", &MP::max_pitch_rad, "rad")
                .field("t_body_cam_m", &MP::t_body_cam_m, "m")
                .done();
  AddValidity(mp);
  using MI = RendezvousMissionInput;
  auto mi = StructBinder<MI>(m, "RendezvousMissionInput", "One step of the mission's input.")
                .field("t_s", &MI::t_s, "s")
                .field("estimate", &MI::estimate, "predicted to the actuation time")
                .field("v_uav_w_m_s", &MI::v_uav_w_m_s, "odometry, world, m/s")
                .field("yaw_rad", &MI::yaw_rad, "odometry yaw")
                .field("altitude_m", &MI::altitude_m, "above ground; NaN: none")
                .field("nadir_range_m", &MI::nadir_range_m, "NaN: none")
                .field("laser_triggered", &MI::laser_triggered, "")
                .field("v_prior_w_m_s", &MI::v_prior_w_m_s, "NaN: none")
                .field("p_uav_w_m", &MI::p_uav_w_m, "odometry, world, m (for the hold); NaN: none")
                .done();
  (void)mi;
  using MO = RendezvousMissionOutput;
  auto mo = StructBinder<MO>(m, "RendezvousMissionOutput", "One step of the mission's output.")
                .field("state", &MO::state, "")
                .field("previous", &MO::previous, "")
                .field("transitioned", &MO::transitioned, "")
                .field("input_rejected", &MO::input_rejected, "")
                .field("v_body_m_s", &MO::v_body_m_s, "levelled body, m/s")
                .field("yaw_rate_rad_s", &MO::yaw_rate_rad_s, "")
                .field("motors_off", &MO::motors_off, "")
                .field("gimbal_pitch_rad", &MO::gimbal_pitch_rad, "set-point")
                .field("guidance", &MO::guidance, "")
                .field("attempts", &MO::attempts, "")
                .field("go_arounds", &MO::go_arounds, "")
                .field("last_go_around", &MO::last_go_around, "")
                .field("abort_reason", &MO::abort_reason, "")
                .field("time_in_state_s", &MO::time_in_state_s, "")
                .field("t_first_track_s", &MO::t_first_track_s, "")
                .field("t_laser_start_s", &MO::t_laser_start_s, "")
                .done();
  (void)mo;
  py::class_<RendezvousMission>(m, "RendezvousMission",
                                "Search, rendezvous, soft descent, go-around, contact.")
      .def(py::init([](const MP& p) {
             RequireValid(p, "RendezvousMissionParams");
             return RendezvousMission(p);
           }),
           py::arg_v("params", MP(), "RendezvousMissionParams()"))
      .def(
          "step", [](RendezvousMission& s, const MI& in) { return s.Step(in); }, py::arg("input"),
          "One step; returns a copy of the output.")
      .def("request_abort", &RendezvousMission::RequestAbort)
      .def("reset", &RendezvousMission::Reset)
      .def_property_readonly("state", &RendezvousMission::state)
      .def_property_readonly("last", &RendezvousMission::last)
      .def_property_readonly("params", &RendezvousMission::params);
}

}  // namespace deck::py_bind
