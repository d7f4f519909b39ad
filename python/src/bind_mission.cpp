// Bindings of deck/mission (submodule deck.mission): laser trigger and landing state machine.
#include <pybind11/pybind11.h>
#include <pybind11/stl.h>

#include "bind_util.hpp"
#include "deck/mission/lasers.hpp"
#include "deck/mission/mission.hpp"

namespace deck::py_bind {

void BindMission(py::module_& m) {
  m.attr("NUM_LASERS") = kNumLasers;
  m.attr("NADIR_LASER") = kNadirLaser;

  auto lp = StructBinder<LaserParams>(m, "LaserParams", "Passing-vehicle laser detector.")
                .field("drop_threshold_m", &LaserParams::drop_threshold_m, "range drop, m")
                .field("window_s", &LaserParams::window_s, "look-back window, s")
                .field("min_range_m", &LaserParams::min_range_m, "")
                .field("max_range_m", &LaserParams::max_range_m, "")
                .field("confirm_samples", &LaserParams::confirm_samples, "")
                .field("capacity", &LaserParams::capacity, "samples kept per laser")
                .done();
  AddValidity(lp);
  auto lr = StructBinder<LaserReading>(m, "LaserReading",
                                       "Ranges of the three lasers (left, nadir, right), m.")
                .field("t_s", &LaserReading::t_s, "monotonic time, s")
                .field("range_m", &LaserReading::range_m, "[left, nadir, right], m (NaN: none)")
                .done();
  (void)lr;
  auto le = StructBinder<LaserEvent>(m, "LaserEvent", "Output of the laser detector.")
                .field("triggered", &LaserEvent::triggered, "latched")
                .field("laser", &LaserEvent::laser, "-1 if none")
                .field("drop_m", &LaserEvent::drop_m, "")
                .field("t_s", &LaserEvent::t_s, "")
                .field("valid_mask", &LaserEvent::valid_mask, "")
                .done();
  (void)le;
  py::class_<PassingVehicleDetector>(m, "PassingVehicleDetector",
                                     "Triggers when a vehicle passes below the lasers.")
      .def(py::init([](const LaserParams& p) {
             RequireValid(p, "LaserParams");
             return PassingVehicleDetector(p);
           }),
           py::arg_v("params", LaserParams(), "LaserParams()"))
      .def("update", &PassingVehicleDetector::Update, py::arg("reading"))
      .def("reset", &PassingVehicleDetector::Reset)
      .def_property_readonly("last", &PassingVehicleDetector::last)
      .def("is_valid_range", &PassingVehicleDetector::IsValidRange, py::arg("range_m"));

  py::enum_<MissionState>(m, "MissionState")
      .value("HOVER", MissionState::kHover)
      .value("TRIGGERED", MissionState::kTriggered)
      .value("CATCH_UP", MissionState::kCatchUp)
      .value("SERVO", MissionState::kServo)
      .value("BLIND", MissionState::kBlind)
      .value("TOUCHDOWN", MissionState::kTouchdown)
      .value("DONE", MissionState::kDone)
      .value("ABORT", MissionState::kAbort);
  py::enum_<TriggerSource>(m, "TriggerSource")
      .value("NONE", TriggerSource::kNone)
      .value("LASER", TriggerSource::kLaser)
      .value("VISION", TriggerSource::kVision);
  py::enum_<AbortReason>(m, "AbortReason")
      .value("NONE", AbortReason::kNone)
      .value("TARGET_LOST", AbortReason::kTargetLost)
      .value("BLIND_TIMEOUT", AbortReason::kBlindTimeout)
      .value("CATCH_UP_TIMEOUT", AbortReason::kCatchUpTimeout)
      .value("UNSAFE_HEIGHT", AbortReason::kUnsafeHeight)
      .value("DIVERGENCE", AbortReason::kDivergence)
      .value("COMMANDED", AbortReason::kCommanded)
      .value("TOO_MANY_ATTEMPTS", AbortReason::kTooManyAttempts)
      .value("TIME_BUDGET", AbortReason::kTimeBudget);
  py::enum_<CommandSource>(m, "CommandSource")
      .value("HOVER", CommandSource::kHover)
      .value("CATCH_UP", CommandSource::kCatchUp)
      .value("SERVO", CommandSource::kServo)
      .value("HOLD_VEHICLE", CommandSource::kHoldVehicle)
      .value("TOUCHDOWN", CommandSource::kTouchdown)
      .value("MOTORS_OFF", CommandSource::kMotorsOff)
      .value("ABORT_CLIMB", CommandSource::kAbortClimb);
  py::enum_<CatchUpSwitch>(m, "CatchUpSwitch")
      .value("VISION", CatchUpSwitch::kVision)
      .value("TIMED", CatchUpSwitch::kTimed)
      .value("FIRST", CatchUpSwitch::kFirst);

  using P = MissionParams;
  auto mp = StructBinder<P>(m, "MissionParams", "Landing mission parameters (see mission.hpp).")
                .field("laser_trigger", &P::laser_trigger, "")
                .field("vision_trigger", &P::vision_trigger, "")
                .field("vision_trigger_frames", &P::vision_trigger_frames, "")
                .field("catch_up_switch", &P::catch_up_switch, "CatchUpSwitch")
                .field("catch_up_extra_speed_m_s", &P::catch_up_extra_speed_m_s, "")
                .field("sensing_delay_s", &P::sensing_delay_s, "")
                .field("command_delay_s", &P::command_delay_s, "")
                .field("accel_m_s2", &P::accel_m_s2, "")
                .field("deck_ahead_at_trigger_m", &P::deck_ahead_at_trigger_m, "")
                .field("t_a_margin_s", &P::t_a_margin_s, "")
                .field("redetect_frames", &P::redetect_frames, "")
                .field("redetect_max_gain_m", &P::redetect_max_gain_m,
                       "vision hand-over armed once the deck can gain at most this on the UAV, m")
                .field("max_catch_up_s", &P::max_catch_up_s, "")
                .field("loss_timeout_s", &P::loss_timeout_s, "")
                .field("blind_height_m", &P::blind_height_m, "")
                .field("blind_periods", &P::blind_periods, "")
                .field("divergence_ratio", &P::divergence_ratio, "")
                .field("divergence_min_error", &P::divergence_min_error, "")
                .field("divergence_frames", &P::divergence_frames, "")
                .field("touchdown_height_m", &P::touchdown_height_m, "")
                .field("touchdown_descent_m_s", &P::touchdown_descent_m_s, "")
                .field("contact_height_m", &P::contact_height_m, "")
                .field("touchdown_max_s", &P::touchdown_max_s, "")
                .field("min_altitude_m", &P::min_altitude_m, "")
                .field("max_altitude_m", &P::max_altitude_m, "")
                .field("abort_climb_m_s", &P::abort_climb_m_s, "")
                .field("max_horizontal_m_s", &P::max_horizontal_m_s, "")
                .field("max_vertical_m_s", &P::max_vertical_m_s, "")
                .field("max_yaw_rate_rad_s", &P::max_yaw_rate_rad_s, "")
                .done();
  AddValidity(mp);

  auto mi = StructBinder<MissionInput>(m, "MissionInput", "One step of mission input.")
                .field("t_s", &MissionInput::t_s, "")
                .field("laser_triggered", &MissionInput::laser_triggered, "")
                .field("nadir_range_m", &MissionInput::nadir_range_m, "NaN: missing")
                .field("altitude_m", &MissionInput::altitude_m, "NaN: missing")
                .field("deck_detected", &MissionInput::deck_detected, "")
                .field("servo_ok", &MissionInput::servo_ok, "")
                .field("servo_v_body_m_s", &MissionInput::servo_v_body_m_s, "")
                .field("servo_yaw_rate_rad_s", &MissionInput::servo_yaw_rate_rad_s, "")
                .field("servo_error_norm", &MissionInput::servo_error_norm, "")
                .field("v_vehicle_body_m_s", &MissionInput::v_vehicle_body_m_s, "")
                .field("v_uav_body_m_s", &MissionInput::v_uav_body_m_s,
                       "UAV odometry velocity, body frame, m/s (NaN: not measured)")
                .done();
  (void)mi;
  auto mo = StructBinder<MissionOutput>(m, "MissionOutput", "One step of mission output.")
                .field("state", &MissionOutput::state, "")
                .field("previous", &MissionOutput::previous, "")
                .field("transitioned", &MissionOutput::transitioned, "")
                .field("input_rejected", &MissionOutput::input_rejected, "")
                .field("source", &MissionOutput::source, "")
                .field("v_body_m_s", &MissionOutput::v_body_m_s, "")
                .field("yaw_rate_rad_s", &MissionOutput::yaw_rate_rad_s, "")
                .field("motors_off", &MissionOutput::motors_off, "")
                .field("abort_reason", &MissionOutput::abort_reason, "")
                .field("trigger", &MissionOutput::trigger, "")
                .field("t_trigger_s", &MissionOutput::t_trigger_s, "")
                .field("t_a_s", &MissionOutput::t_a_s, "")
                .field("t_hold_s", &MissionOutput::t_hold_s, "catch-up hold at the trigger, s")
                .field("t_redetect_armed_s", &MissionOutput::t_redetect_armed_s,
                       "when the vision hand-over was armed, s after the trigger (-1: not yet)")
                .field("time_in_state_s", &MissionOutput::time_in_state_s, "")
                .done();
  (void)mo;
  auto cc = StructBinder<CommandCandidates>(m, "CommandCandidates", "One command per source.")
                .field("servo_v_body_m_s", &CommandCandidates::servo_v_body_m_s, "")
                .field("servo_yaw_rate_rad_s", &CommandCandidates::servo_yaw_rate_rad_s, "")
                .field("v_vehicle_body_m_s", &CommandCandidates::v_vehicle_body_m_s, "")
                .field("blind_vz_m_s", &CommandCandidates::blind_vz_m_s, "")
                .done();
  (void)cc;

  m.def("compute_catch_up_time", &ComputeCatchUpTime, py::arg("params"),
        py::arg("vehicle_speed_m_s"), "t_a after the trigger, s (negative on invalid input).");
  m.def("compute_catch_up_hold", &ComputeCatchUpHold, py::arg("params"),
        py::arg("vehicle_speed_m_s"),
        "hover before the catch-up command starts (deck still behind a slow vehicle), s");
  m.def("source_for", &SourceFor, py::arg("state"), py::arg("servo_ok"));
  m.def(
      "multiplex",
      [](const MissionParams& p, CommandSource s, const CommandCandidates& c) {
        MissionOutput out;
        Multiplex(p, s, c, &out);
        return out;
      },
      py::arg("params"), py::arg("source"), py::arg("candidates"));

  py::class_<Mission>(m, "Mission", "The landing state machine (time injected each step).")
      .def(py::init([](const MissionParams& p) {
             RequireValid(p, "MissionParams");
             return Mission(p);
           }),
           py::arg_v("params", MissionParams(), "MissionParams()"))
      .def("step", &Mission::Step, py::arg("input"))
      .def("request_abort", &Mission::RequestAbort)
      .def("reset", &Mission::Reset)
      .def_property_readonly("state", &Mission::state)
      .def_property_readonly("last", &Mission::last)
      .def_property_readonly("params", &Mission::params);
}

}  // namespace deck::py_bind
