#include "deck/mission/mission.hpp"

#include <algorithm>
#include <cmath>

#include "deck/core/status.hpp"

namespace deck {
namespace {

bool Fail(std::string* why, const char* m) {
  if (why) *why = m;
  return false;
}
bool Pos(double x) { return std::isfinite(x) && x > 0; }
bool NonNeg(double x) { return std::isfinite(x) && x >= 0; }
bool Finite3(const std::array<double, 3>& v) {
  return std::isfinite(v[0]) && std::isfinite(v[1]) && std::isfinite(v[2]);
}

}  // namespace

const char* ToString(MissionState s) {
  switch (s) {
    case MissionState::kHover:
      return "HOVER";
    case MissionState::kTriggered:
      return "TRIGGERED";
    case MissionState::kCatchUp:
      return "CATCH_UP";
    case MissionState::kServo:
      return "SERVO";
    case MissionState::kBlind:
      return "BLIND";
    case MissionState::kTouchdown:
      return "TOUCHDOWN";
    case MissionState::kDone:
      return "DONE";
    case MissionState::kAbort:
      return "ABORT";
  }
  return "?";
}

const char* ToString(AbortReason r) {
  switch (r) {
    case AbortReason::kNone:
      return "none";
    case AbortReason::kTargetLost:
      return "target lost";
    case AbortReason::kBlindTimeout:
      return "blind timeout";
    case AbortReason::kCatchUpTimeout:
      return "catch-up timeout";
    case AbortReason::kUnsafeHeight:
      return "unsafe height";
    case AbortReason::kDivergence:
      return "servo divergence";
    case AbortReason::kCommanded:
      return "commanded";
    case AbortReason::kTooManyAttempts:
      return "too many attempts";
    case AbortReason::kTimeBudget:
      return "time budget";
  }
  return "?";
}

const char* ToString(CommandSource s) {
  switch (s) {
    case CommandSource::kHover:
      return "hover";
    case CommandSource::kCatchUp:
      return "catch-up";
    case CommandSource::kServo:
      return "servo";
    case CommandSource::kHoldVehicle:
      return "hold-vehicle";
    case CommandSource::kTouchdown:
      return "touchdown";
    case CommandSource::kMotorsOff:
      return "motors-off";
    case CommandSource::kAbortClimb:
      return "abort-climb";
  }
  return "?";
}

bool MissionParams::IsValid(std::string* why) const {
  if (vision_trigger_frames < 1)
    return Fail(why, "MissionParams.vision_trigger_frames must be >= 1");
  if (!Pos(catch_up_extra_speed_m_s))
    return Fail(why, "MissionParams.catch_up_extra_speed_m_s must be > 0");
  if (!NonNeg(sensing_delay_s)) return Fail(why, "MissionParams.sensing_delay_s must be >= 0");
  if (!NonNeg(command_delay_s)) return Fail(why, "MissionParams.command_delay_s must be >= 0");
  if (!Pos(accel_m_s2)) return Fail(why, "MissionParams.accel_m_s2 must be > 0");
  if (!std::isfinite(deck_ahead_at_trigger_m))
    return Fail(why, "MissionParams.deck_ahead_at_trigger_m must be finite");
  if (!NonNeg(t_a_margin_s)) return Fail(why, "MissionParams.t_a_margin_s must be >= 0");
  if (redetect_frames < 1) return Fail(why, "MissionParams.redetect_frames must be >= 1");
  if (!NonNeg(redetect_max_gain_m))
    return Fail(why, "MissionParams.redetect_max_gain_m must be >= 0");
  if (!Pos(max_catch_up_s)) return Fail(why, "MissionParams.max_catch_up_s must be > 0");
  if (!Pos(loss_timeout_s)) return Fail(why, "MissionParams.loss_timeout_s must be > 0");
  if (!Pos(blind_height_m)) return Fail(why, "MissionParams.blind_height_m must be > 0");
  if (blind_periods < 1) return Fail(why, "MissionParams.blind_periods must be >= 1");
  if (!(std::isfinite(divergence_ratio) && divergence_ratio > 1))
    return Fail(why, "MissionParams.divergence_ratio must be > 1");
  if (!NonNeg(divergence_min_error))
    return Fail(why, "MissionParams.divergence_min_error must be >= 0");
  if (divergence_frames < 1) return Fail(why, "MissionParams.divergence_frames must be >= 1");
  if (!Pos(touchdown_height_m)) return Fail(why, "MissionParams.touchdown_height_m must be > 0");
  if (!Pos(touchdown_descent_m_s))
    return Fail(why, "MissionParams.touchdown_descent_m_s must be > 0");
  if (!(NonNeg(contact_height_m) && contact_height_m < touchdown_height_m))
    return Fail(why, "MissionParams.contact_height_m must be >= 0 and < touchdown_height_m");
  if (!Pos(touchdown_max_s)) return Fail(why, "MissionParams.touchdown_max_s must be > 0");
  if (!(std::isfinite(min_altitude_m) && std::isfinite(max_altitude_m) &&
        min_altitude_m < max_altitude_m))
    return Fail(why, "MissionParams.min_altitude_m must be < max_altitude_m (finite)");
  if (!Pos(abort_climb_m_s)) return Fail(why, "MissionParams.abort_climb_m_s must be > 0");
  if (!Pos(max_horizontal_m_s)) return Fail(why, "MissionParams.max_horizontal_m_s must be > 0");
  if (!Pos(max_vertical_m_s)) return Fail(why, "MissionParams.max_vertical_m_s must be > 0");
  if (!Pos(max_yaw_rate_rad_s)) return Fail(why, "MissionParams.max_yaw_rate_rad_s must be > 0");
  if (abort_climb_m_s > max_vertical_m_s)
    return Fail(why, "MissionParams.abort_climb_m_s must be <= max_vertical_m_s");
  return true;
}

double ComputeCatchUpHold(const MissionParams& p, double v_t) {
  if (!Pos(v_t)) return 0.0;
  const double x0 = p.deck_ahead_at_trigger_m + v_t * p.sensing_delay_s;  // deck at trigger
  // Starting to move at t_m, the UAV reaches v_t after v_t / a, having flown v_t^2 / (2 a);
  // the deck is then at x0 + v_t (t_m + v_t / a). Level: t_m = (-x0 - v_t^2 / (2 a)) / v_t.
  const double t_move = (-x0 - 0.5 * v_t * v_t / p.accel_m_s2) / v_t;
  return std::max(0.0, t_move - p.command_delay_s);
}

double ComputeCatchUpTime(const MissionParams& p, double v_t) {
  if (!NonNeg(v_t)) return -1.0;
  // The catch-up speed is limited like every command; too fast a vehicle cannot be caught.
  const double v_c = std::min(v_t + p.catch_up_extra_speed_m_s, p.max_horizontal_m_s);
  if (!(v_c > v_t)) return -1.0;
  const double a = p.accel_m_s2;
  const double d_cmd = p.command_delay_s;
  const double hold = ComputeCatchUpHold(p, v_t);
  // With a hold, the UAV reaches v_t level with the deck by construction (ComputeCatchUpHold).
  if (hold > 0.0) return hold + d_cmd + v_t / a + p.t_a_margin_s;
  const double x0 = p.deck_ahead_at_trigger_m + v_t * p.sensing_delay_s;  // deck at trigger
  const double tau_acc = v_c / a;
  // Cruise phase: v_c (t - d_cmd - tau_acc / 2) = x0 + v_t t.
  double t = (x0 + v_c * (d_cmd + 0.5 * tau_acc)) / (v_c - v_t);
  if (t < d_cmd + tau_acc) {
    // Level during the acceleration: a tau^2 / 2 = x0 + v_t (tau + d_cmd); the larger root is
    // the UAV passing the deck (with the deck behind at first, it may overtake the UAV before
    // the UAV is fast enough; the last crossing is the one that matters).
    const double c = x0 + v_t * d_cmd;
    const double disc = v_t * v_t + 2.0 * a * c;
    const double tau = disc < 0.0 ? 0.0 : (v_t + std::sqrt(disc)) / a;
    t = tau > 1e-12 ? d_cmd + tau : 0.0;  // tau = 0: the UAV is never behind the deck
  }
  return std::max(0.0, t) + p.t_a_margin_s;
}

double ComputeCatchUpSpeedTime(const MissionParams& p, double v_t) {
  if (!NonNeg(v_t)) return -1.0;
  const double v_c = std::min(v_t + p.catch_up_extra_speed_m_s, p.max_horizontal_m_s);
  const double v_arm = std::min(v_t - std::sqrt(2.0 * p.accel_m_s2 * p.redetect_max_gain_m), v_c);
  if (!(v_arm > 0.0)) return 0.0;  // nothing to build up: armed at the trigger
  return ComputeCatchUpHold(p, v_t) + p.command_delay_s + v_arm / p.accel_m_s2;
}

CommandSource SourceFor(MissionState s, bool servo_ok) {
  switch (s) {
    case MissionState::kHover:
      return CommandSource::kHover;
    case MissionState::kTriggered:
    case MissionState::kCatchUp:
      return CommandSource::kCatchUp;
    case MissionState::kServo:
      return servo_ok ? CommandSource::kServo : CommandSource::kHoldVehicle;
    case MissionState::kBlind:
      return CommandSource::kHoldVehicle;
    case MissionState::kTouchdown:
      return CommandSource::kTouchdown;
    case MissionState::kDone:
      return CommandSource::kMotorsOff;
    case MissionState::kAbort:
      return CommandSource::kAbortClimb;
  }
  return CommandSource::kHover;
}

void Multiplex(const MissionParams& p, CommandSource source, const CommandCandidates& c,
               MissionOutput* out) {
  std::array<double, 3> v{0.0, 0.0, 0.0};
  double w = 0.0;
  const std::array<double, 3>& veh = c.v_vehicle_body_m_s;
  switch (source) {
    case CommandSource::kHover:
    case CommandSource::kMotorsOff:
      break;
    case CommandSource::kCatchUp: {
      const double sp = std::hypot(veh[0], veh[1]);
      if (sp > 1e-9) {
        const double k = (sp + p.catch_up_extra_speed_m_s) / sp;
        v = {veh[0] * k, veh[1] * k, 0.0};
      }
      break;
    }
    case CommandSource::kServo:
      v = c.servo_v_body_m_s;
      w = c.servo_yaw_rate_rad_s;
      break;
    case CommandSource::kHoldVehicle:
      v = {veh[0], veh[1], c.blind_vz_m_s};
      break;
    case CommandSource::kTouchdown:
      v = {veh[0], veh[1], veh[2] + p.touchdown_descent_m_s};
      break;
    case CommandSource::kAbortClimb:
      v = {0.0, 0.0, -p.abort_climb_m_s};
      break;
  }
  for (double& x : v)
    if (!std::isfinite(x)) x = 0.0;
  if (!std::isfinite(w)) w = 0.0;
  const double h = std::hypot(v[0], v[1]);
  if (h > p.max_horizontal_m_s) {
    v[0] *= p.max_horizontal_m_s / h;
    v[1] *= p.max_horizontal_m_s / h;
  }
  v[2] = std::clamp(v[2], -p.max_vertical_m_s, p.max_vertical_m_s);
  w = std::clamp(w, -p.max_yaw_rate_rad_s, p.max_yaw_rate_rad_s);
  out->source = source;
  out->v_body_m_s = v;
  out->yaw_rate_rad_s = w;
  out->motors_off = source == CommandSource::kMotorsOff;
}

Mission::Mission(const MissionParams& params) : p_(params) {
  DECK_ENSURE(params.IsValid(nullptr), "Mission: invalid MissionParams");
}

void Mission::Reset() {
  const MissionParams p = p_;
  *this = Mission(p);
}

void Mission::Enter(MissionState s, double t_s) {
  out_.state = s;
  t_enter_s_ = t_s;
  if (s == MissionState::kServo) {
    diverge_run_ = 0;
    best_error_ = std::numeric_limits<double>::infinity();
  }
  if (s == MissionState::kBlind) blind_frames_ = 0;
}

MissionOutput Mission::Step(const MissionInput& in) {
  const MissionState before = out_.state;
  out_.previous = before;
  out_.transitioned = false;
  out_.input_rejected = false;
  if (!std::isfinite(in.t_s) || (started_ && in.t_s < last_t_s_) ||
      !Finite3(in.v_vehicle_body_m_s)) {
    out_.input_rejected = true;  // keep the previous command and state
    return out_;
  }
  if (!started_) {
    started_ = true;
    t_enter_s_ = in.t_s;
  }
  last_t_s_ = in.t_s;
  const double t = in.t_s;
  const bool nadir_ok = std::isfinite(in.nadir_range_m) && in.nadir_range_m >= 0;
  const bool servo_ok = in.servo_ok && Finite3(in.servo_v_body_m_s) &&
                        std::isfinite(in.servo_yaw_rate_rad_s) &&
                        std::isfinite(in.servo_error_norm);
  if (servo_ok) {
    t_last_servo_ok_s_ = t;
    last_servo_vz_m_s_ = in.servo_v_body_m_s[2];
  }
  auto abort = [this, t](AbortReason r) {
    out_.abort_reason = r;
    Enter(MissionState::kAbort, t);
  };
  const MissionState s = out_.state;
  const bool active = s != MissionState::kDone && s != MissionState::kAbort;
  const bool height_checked = active && s != MissionState::kTouchdown;
  if (active && abort_requested_) {
    abort(AbortReason::kCommanded);
  } else if (height_checked && std::isfinite(in.altitude_m) &&
             (in.altitude_m < p_.min_altitude_m || in.altitude_m > p_.max_altitude_m)) {
    abort(AbortReason::kUnsafeHeight);
  } else {
    switch (s) {
      case MissionState::kHover: {
        detect_run_ = in.deck_detected ? detect_run_ + 1 : 0;
        TriggerSource trig = TriggerSource::kNone;
        if (p_.laser_trigger && in.laser_triggered) {
          trig = TriggerSource::kLaser;
        } else if (p_.vision_trigger && detect_run_ >= p_.vision_trigger_frames) {
          trig = TriggerSource::kVision;
        }
        if (trig != TriggerSource::kNone) {
          out_.trigger = trig;
          out_.t_trigger_s = t;
          // A negative t_a (vehicle too fast to catch) disables the timed switch.
          const double v_t = std::hypot(in.v_vehicle_body_m_s[0], in.v_vehicle_body_m_s[1]);
          out_.t_a_s = ComputeCatchUpTime(p_, v_t);
          out_.t_hold_s = ComputeCatchUpHold(p_, v_t);
          out_.t_redetect_armed_s = -1.0;
          t_speed_s_ = ComputeCatchUpSpeedTime(p_, v_t);
          Enter(MissionState::kTriggered, t);
        }
        break;
      }
      case MissionState::kTriggered:
        servo_run_ = 0;
        Enter(MissionState::kCatchUp, t);
        break;
      case MissionState::kCatchUp: {
        const double since = t - out_.t_trigger_s;
        // Re-detection counts only once the UAV has built up the vehicle's speed: before, the
        // deck in view is the pass itself, leaving a UAV that is still (nearly) at rest.
        if (out_.t_redetect_armed_s < 0.0) {
          const std::array<double, 3>& vv = in.v_vehicle_body_m_s;
          const double v_t = std::hypot(vv[0], vv[1]);
          bool armed = false;
          if (Finite3(in.v_uav_body_m_s)) {
            const double along =
                v_t > 1e-9 ? (in.v_uav_body_m_s[0] * vv[0] + in.v_uav_body_m_s[1] * vv[1]) / v_t
                           : 0.0;
            const double lag = std::max(0.0, v_t - along);  // the deck still gains on the UAV
            armed =
                since >= out_.t_hold_s && lag * lag <= 2.0 * p_.accel_m_s2 * p_.redetect_max_gain_m;
          } else {
            armed = t_speed_s_ >= 0.0 && since >= t_speed_s_;
          }
          if (armed) out_.t_redetect_armed_s = since;
        }
        const bool armed = out_.t_redetect_armed_s >= 0.0;
        servo_run_ = armed && servo_ok ? servo_run_ + 1 : 0;
        const bool by_vision =
            p_.catch_up_switch != CatchUpSwitch::kTimed && servo_run_ >= p_.redetect_frames;
        const bool by_time =
            p_.catch_up_switch != CatchUpSwitch::kVision && out_.t_a_s >= 0 && since >= out_.t_a_s;
        if (by_vision || by_time) {
          Enter(MissionState::kServo, t);
          t_last_servo_ok_s_ = t;  // the loss clock starts at the hand-over
        } else if (since > p_.max_catch_up_s) {
          abort(AbortReason::kCatchUpTimeout);
        }
        break;
      }
      case MissionState::kServo: {
        if (nadir_ok && in.nadir_range_m < p_.touchdown_height_m) {
          Enter(MissionState::kTouchdown, t);
        } else if (servo_ok) {
          best_error_ = std::min(best_error_, in.servo_error_norm);
          const bool diverging = in.servo_error_norm > p_.divergence_ratio * best_error_ &&
                                 in.servo_error_norm > p_.divergence_min_error;
          diverge_run_ = diverging ? diverge_run_ + 1 : 0;
          if (diverge_run_ >= p_.divergence_frames) abort(AbortReason::kDivergence);
        } else if (nadir_ok && in.nadir_range_m < p_.blind_height_m) {
          Enter(MissionState::kBlind, t);
        } else if (t - t_last_servo_ok_s_ > p_.loss_timeout_s) {
          abort(AbortReason::kTargetLost);
        }
        break;
      }
      case MissionState::kBlind: {
        if (nadir_ok && in.nadir_range_m < p_.touchdown_height_m) {
          Enter(MissionState::kTouchdown, t);
        } else if (servo_ok) {
          Enter(MissionState::kServo, t);
        } else if (++blind_frames_ > p_.blind_periods) {
          abort(AbortReason::kBlindTimeout);
        }
        break;
      }
      case MissionState::kTouchdown: {
        if ((nadir_ok && in.nadir_range_m <= p_.contact_height_m) ||
            t - t_enter_s_ >= p_.touchdown_max_s) {
          Enter(MissionState::kDone, t);
        }
        break;
      }
      case MissionState::kDone:
      case MissionState::kAbort:
        break;
    }
  }
  out_.transitioned = out_.state != before;
  out_.time_in_state_s = t - t_enter_s_;
  CommandCandidates c;
  c.servo_v_body_m_s = in.servo_v_body_m_s;
  c.servo_yaw_rate_rad_s = in.servo_yaw_rate_rad_s;
  c.v_vehicle_body_m_s = in.v_vehicle_body_m_s;
  c.blind_vz_m_s = out_.state == MissionState::kBlind ? last_servo_vz_m_s_ : 0.0;
  CommandSource source = SourceFor(out_.state, servo_ok);
  const bool catching_up =
      out_.state == MissionState::kTriggered || out_.state == MissionState::kCatchUp;
  if (catching_up && t - out_.t_trigger_s < out_.t_hold_s) source = CommandSource::kHover;
  Multiplex(p_, source, c, &out_);
  return out_;
}

}  // namespace deck
