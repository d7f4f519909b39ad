// The estimator-driven landing mission: search, approach, descend, go-around, landed, abort.
#include "deck/guidance/landing_mission.hpp"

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

}  // namespace

const char* ToString(LandingState s) {
  switch (s) {
    case LandingState::kSearch:
      return "SEARCH";
    case LandingState::kApproach:
      return "APPROACH";
    case LandingState::kDescend:
      return "DESCEND";
    case LandingState::kGoAround:
      return "GO_AROUND";
    case LandingState::kLanded:
      return "LANDED";
    case LandingState::kAbort:
      return "ABORT";
  }
  return "?";
}

const char* ToString(GoAroundReason r) {
  switch (r) {
    case GoAroundReason::kNone:
      return "none";
    case GoAroundReason::kLost:
      return "deck lost";
    case GoAroundReason::kOffCone:
      return "off the descent cone";
    case GoAroundReason::kUnsafeHeight:
      return "unsafe height";
    case GoAroundReason::kBlindTooLong:
      return "blind too long";
  }
  return "?";
}

const char* ToString(LandingAbortReason r) {
  switch (r) {
    case LandingAbortReason::kNone:
      return "none";
    case LandingAbortReason::kTooManyAttempts:
      return "too many attempts";
    case LandingAbortReason::kTimeBudget:
      return "time budget";
    case LandingAbortReason::kCommanded:
      return "commanded";
  }
  return "?";
}

bool RendezvousMissionParams::IsValid(std::string* why) const {
  std::string w;
  if (!guidance.IsValid(&w)) {
    if (why) *why = "RendezvousMissionParams." + w;
    return false;
  }
  if (!NonNeg(min_track_s)) return Fail(why, "RendezvousMissionParams.min_track_s must be >= 0");
  if (!Pos(deck_behind_at_trigger_m))
    return Fail(why, "RendezvousMissionParams.deck_behind_at_trigger_m must be > 0");
  if (!Pos(laser_start_accel_m_s2))
    return Fail(why, "RendezvousMissionParams.laser_start_accel_m_s2 must be > 0");
  if (!NonNeg(align_hold_s)) return Fail(why, "RendezvousMissionParams.align_hold_s must be >= 0");
  if (!(std::isfinite(go_around_cone_factor) && go_around_cone_factor > 1))
    return Fail(why, "RendezvousMissionParams.go_around_cone_factor must be > 1");
  if (!Pos(go_around_check_height_m))
    return Fail(why, "RendezvousMissionParams.go_around_check_height_m must be > 0");
  if (!Pos(lost_goaround_s))
    return Fail(why, "RendezvousMissionParams.lost_goaround_s must be > 0");
  if (!Pos(max_blind_s)) return Fail(why, "RendezvousMissionParams.max_blind_s must be > 0");
  if (!Pos(lost_search_s)) return Fail(why, "RendezvousMissionParams.lost_search_s must be > 0");
  if (max_attempts < 1) return Fail(why, "RendezvousMissionParams.max_attempts must be >= 1");
  if (!Pos(max_mission_s)) return Fail(why, "RendezvousMissionParams.max_mission_s must be > 0");
  if (!Pos(contact_range_m))
    return Fail(why, "RendezvousMissionParams.contact_range_m must be > 0");
  if (contact_confirm < 1) return Fail(why, "RendezvousMissionParams.contact_confirm must be >= 1");
  if (!NonNeg(look_down_error_m))
    return Fail(why, "RendezvousMissionParams.look_down_error_m must be >= 0");
  if (!NonNeg(look_down_height_m))
    return Fail(why, "RendezvousMissionParams.look_down_height_m must be >= 0");
  if (!NonNeg(contact_estimate_margin_m))
    return Fail(why, "RendezvousMissionParams.contact_estimate_margin_m must be >= 0");
  if (!NonNeg(min_altitude_m))
    return Fail(why, "RendezvousMissionParams.min_altitude_m must be >= 0");
  if (!(std::isfinite(ground_margin_m) && ground_margin_m > 0))
    return Fail(why, "RendezvousMissionParams.ground_margin_m must be > 0");
  if (!Pos(abort_climb_m_s))
    return Fail(why, "RendezvousMissionParams.abort_climb_m_s must be > 0");
  if (!NonNeg(hold_gain_1_s))
    return Fail(why, "RendezvousMissionParams.hold_gain_1_s must be >= 0");
  if (!Pos(hold_max_speed_m_s))
    return Fail(why, "RendezvousMissionParams.hold_max_speed_m_s must be > 0");
  if (!(std::isfinite(min_pitch_rad) && std::isfinite(max_pitch_rad) &&
        min_pitch_rad < max_pitch_rad))
    return Fail(why, "RendezvousMissionParams.min_pitch_rad must be < max_pitch_rad");
  if (!(std::isfinite(search_pitch_rad) && search_pitch_rad >= min_pitch_rad &&
        search_pitch_rad <= max_pitch_rad))
    return Fail(why, "RendezvousMissionParams.search_pitch_rad must be in [min, max]_pitch_rad");
  if (!t_body_cam_m.allFinite())
    return Fail(why, "RendezvousMissionParams.t_body_cam_m must be finite");
  return true;
}

RendezvousMission::RendezvousMission(const RendezvousMissionParams& params) : p_(params) {
  std::string why;
  DECK_ENSURE(p_.IsValid(&why), "RendezvousMission: invalid params (check IsValid)");
  out_.gimbal_pitch_rad = p_.search_pitch_rad;
}

void RendezvousMission::Reset() noexcept {
  const RendezvousMissionParams p = p_;
  *this = RendezvousMission(p);
}

void RendezvousMission::Enter(LandingState s, double t_s) {
  if (s == out_.state) return;
  out_.state = s;
  out_.transitioned = true;
  t_enter_s_ = t_s;
  t_in_cone_s_ = -1.0;
  contact_run_ = 0;
  hold_set_ = false;  // a new SEARCH holds where it starts
  if (s == LandingState::kDescend) ++out_.attempts;
}

const RendezvousMissionOutput& RendezvousMission::Step(const RendezvousMissionInput& in) noexcept {
  if (!std::isfinite(in.t_s) || (started_ && in.t_s < last_t_s_) || !in.v_uav_w_m_s.allFinite() ||
      !std::isfinite(in.yaw_rad)) {
    out_.input_rejected = true;
    out_.transitioned = false;
    return out_;
  }
  out_.input_rejected = false;
  out_.transitioned = false;
  out_.previous = out_.state;
  const double dt = started_ ? std::min(in.t_s - last_t_s_, 0.2) : 0.0;
  if (!started_) {
    started_ = true;
    t_enter_s_ = in.t_s;
  }
  last_t_s_ = in.t_s;
  const double t = in.t_s;
  const DeckEstimate& e = in.estimate;
  const bool terminal = out_.state == LandingState::kLanded || out_.state == LandingState::kAbort;
  const bool seen = e.initialized && e.valid;
  const double h = e.p_rel_w_m.z();

  // Guidance for the current state (its in-cone flag drives the transitions).
  GuidanceInput gi;
  gi.estimate = e;
  gi.v_uav_w_m_s = in.v_uav_w_m_s;
  gi.yaw_rad = in.yaw_rad;
  gi.v_integral_w_m_s = integral_m_s_;
  auto guide = [&](LandingState s) {
    const GuidancePhase ph = s == LandingState::kDescend    ? GuidancePhase::kDescend
                             : s == LandingState::kGoAround ? GuidancePhase::kGoAround
                                                            : GuidancePhase::kApproach;
    return ComputeGuidance(p_.guidance, ph, gi);
  };
  GuidanceCommand g = guide(out_.state);
  // The nadir laser sees the ground (not the vehicle) below the UAV.
  const bool over_ground = std::isfinite(in.nadir_range_m) && std::isfinite(in.altitude_m) &&
                           in.nadir_range_m > in.altitude_m - p_.ground_margin_m;
  auto away_from_deck = [&](const GuidanceCommand& gc) {
    return over_ground || !(gc.ok && gc.horizontal_error_m < 1.0);
  };
  const bool in_cone_now = g.ok && g.in_cone && seen && e.since_vision_s <= p_.lost_goaround_s;
  if (in_cone_now) {
    if (t_in_cone_s_ < 0) t_in_cone_s_ = t;
  } else {
    t_in_cone_s_ = -1.0;
  }
  const bool aligned = t_in_cone_s_ >= 0 && t - t_in_cone_s_ >= p_.align_hold_s;

  if (!terminal) {
    auto go_around = [&](GoAroundReason r) {
      out_.last_go_around = r;
      ++out_.go_arounds;
      if (out_.attempts >= p_.max_attempts) {
        out_.abort_reason = LandingAbortReason::kTooManyAttempts;
        Enter(LandingState::kAbort, t);
      } else {
        Enter(LandingState::kGoAround, t);
      }
    };
    if (abort_requested_) {
      out_.abort_reason = LandingAbortReason::kCommanded;
      Enter(LandingState::kAbort, t);
    } else if (out_.t_first_track_s >= 0 && t - out_.t_first_track_s > p_.max_mission_s) {
      out_.abort_reason = LandingAbortReason::kTimeBudget;
      Enter(LandingState::kAbort, t);
    } else {
      switch (out_.state) {
        case LandingState::kSearch:
          if (seen && e.tracked_s >= p_.min_track_s) {
            if (out_.t_first_track_s < 0) out_.t_first_track_s = t;
            Enter(LandingState::kApproach, t);
          }
          break;
        case LandingState::kApproach:
          if (!e.initialized || e.since_vision_s > p_.lost_search_s) {
            Enter(LandingState::kSearch, t);
          } else if (aligned) {
            Enter(LandingState::kDescend, t);
          }
          break;
        case LandingState::kDescend: {
          const bool laser = std::isfinite(in.nadir_range_m);
          const bool contact = laser ? in.nadir_range_m <= p_.contact_range_m
                                     : (e.initialized && h <= p_.guidance.contact_height_m +
                                                                  p_.contact_estimate_margin_m);
          contact_run_ = contact ? contact_run_ + 1 : 0;
          if (contact_run_ >= p_.contact_confirm) {
            Enter(LandingState::kLanded, t);
          } else if (!e.initialized) {
            go_around(GoAroundReason::kLost);
          } else if (h > p_.guidance.commit_height_m) {
            if (e.since_vision_s > p_.lost_goaround_s) {
              go_around(GoAroundReason::kLost);
            } else if (h < p_.go_around_check_height_m &&
                       g.horizontal_error_m > p_.go_around_cone_factor * g.cone_radius_m) {
              go_around(GoAroundReason::kOffCone);
            } else if (std::isfinite(in.altitude_m) && in.altitude_m < p_.min_altitude_m &&
                       away_from_deck(g)) {
              go_around(GoAroundReason::kUnsafeHeight);
            }
          } else if (e.since_vision_s > p_.max_blind_s) {
            go_around(GoAroundReason::kBlindTooLong);
          }
          break;
        }
        case LandingState::kGoAround:
          if (!e.initialized || e.since_vision_s > p_.lost_search_s) {
            Enter(LandingState::kSearch, t);
          } else if (aligned && h >= p_.guidance.approach_height_m - 0.3) {
            Enter(LandingState::kDescend, t);
          }
          break;
        case LandingState::kLanded:
        case LandingState::kAbort:
          break;
      }
    }
  }
  if (out_.transitioned) g = guide(out_.state);

  // The horizontal integrator: near the target, while the deck is seen, in the guided states.
  const bool guided = out_.state == LandingState::kApproach ||
                      out_.state == LandingState::kDescend || out_.state == LandingState::kGoAround;
  if (!guided || !g.ok) {
    integral_m_s_.setZero();
  } else if (dt > 0.0) {
    integral_m_s_ *= std::exp(-dt / p_.guidance.integral_leak_s);
    if (seen && g.horizontal_error_m < p_.guidance.integral_radius_m)
      integral_m_s_ += p_.guidance.integral_gain_1_s2 * dt * g.error_w_m;
    const double n = integral_m_s_.norm();
    if (n > p_.guidance.max_integral_m_s) integral_m_s_ *= p_.guidance.max_integral_m_s / n;
  }
  // The command of the (new) state.
  out_.motors_off = false;
  out_.yaw_rate_rad_s = 0.0;
  out_.v_body_m_s.setZero();
  out_.guidance = g;
  switch (out_.state) {
    case LandingState::kSearch: {
      // Hover, or the laser hand-off: accelerate along the prior so that the deck, still
      // behind, arrives under the UAV as the UAV reaches the prior speed.
      // With an odometry position, hold the point where SEARCH began (all of it while
      // hovering, the cross-track part during the hand-off).
      const Eigen::Vector3d& vp = in.v_prior_w_m_s;
      Eigen::Vector2d hold = Eigen::Vector2d::Zero();
      if (p_.hold_gain_1_s > 0.0 && in.p_uav_w_m.head<2>().allFinite()) {
        if (!hold_set_) {
          hold_set_ = true;
          hold_w_m_ = in.p_uav_w_m.head<2>();
        }
        hold = -p_.hold_gain_1_s * (in.p_uav_w_m.head<2>() - hold_w_m_);
      }
      Eigen::Vector2d vw = Eigen::Vector2d::Zero();
      if (p_.laser_start && in.laser_triggered && vp.allFinite() && vp.head<2>().norm() > 0.5 &&
          out_.t_first_track_s < 0) {
        if (out_.t_laser_start_s < 0) out_.t_laser_start_s = t;
        const double v = vp.head<2>().norm();
        const Eigen::Vector2d dir = vp.head<2>() / v;
        const double a =
            std::min(p_.laser_start_accel_m_s2, v * v / (2.0 * p_.deck_behind_at_trigger_m));
        const double s = std::min(v, a * (t - out_.t_laser_start_s));
        vw = dir * s + (hold - dir * dir.dot(hold));
      } else {
        vw = hold;
      }
      const double n = vw.norm();
      const double cap =
          out_.t_laser_start_s >= 0 ? p_.guidance.max_horizontal_m_s : p_.hold_max_speed_m_s;
      if (n > cap) vw *= cap / n;
      const double cy = std::cos(in.yaw_rad), sy = std::sin(in.yaw_rad);
      out_.v_body_m_s = Eigen::Vector3d(cy * vw.x() + sy * vw.y(), -sy * vw.x() + cy * vw.y(), 0.0);
      break;
    }
    case LandingState::kApproach:
    case LandingState::kDescend:
    case LandingState::kGoAround:
      if (g.ok) {
        out_.v_body_m_s = g.v_body_m_s;
        out_.yaw_rate_rad_s = g.yaw_rate_rad_s;
      }
      // Away from the deck, never below the altitude floor (climb back to it).
      if (std::isfinite(in.altitude_m) && in.altitude_m < p_.min_altitude_m && away_from_deck(g)) {
        out_.v_body_m_s.z() = std::min(out_.v_body_m_s.z(), -0.5 * p_.abort_climb_m_s);
      }
      break;
    case LandingState::kLanded:
      out_.motors_off = true;
      break;
    case LandingState::kAbort:
      out_.v_body_m_s = Eigen::Vector3d(0.0, 0.0, -p_.abort_climb_m_s);
      break;
  }
  if (!e.initialized || !e.p_rel_w_m.allFinite()) {
    out_.gimbal_pitch_rad = p_.search_pitch_rad;
  } else if (h - p_.t_body_cam_m.z() < p_.look_down_height_m &&
             g.horizontal_error_m < p_.look_down_error_m) {
    out_.gimbal_pitch_rad = p_.min_pitch_rad;
  } else {
    out_.gimbal_pitch_rad = GimbalAimPitch(e.p_rel_w_m, in.yaw_rad, p_.t_body_cam_m,
                                           p_.min_pitch_rad, p_.max_pitch_rad);
  }
  out_.time_in_state_s = t - t_enter_s_;
  return out_;
}

}  // namespace deck
