// Rendezvous and landing guidance: square-root closing law, cone-gated soft descent.
#include "deck/guidance/rendezvous.hpp"

#include <algorithm>
#include <cmath>

namespace deck {
namespace {

constexpr double kPi = 3.14159265358979323846;

bool Fail(std::string* why, const char* m) {
  if (why) *why = m;
  return false;
}
bool Pos(double x) { return std::isfinite(x) && x > 0; }
bool NonNeg(double x) { return std::isfinite(x) && x >= 0; }

double WrapPi(double a) {
  a = std::fmod(a + kPi, 2.0 * kPi);
  if (a < 0) a += 2.0 * kPi;
  return a - kPi;
}

}  // namespace

const char* ToString(GuidancePhase p) {
  switch (p) {
    case GuidancePhase::kApproach:
      return "approach";
    case GuidancePhase::kDescend:
      return "descend";
    case GuidancePhase::kGoAround:
      return "go-around";
  }
  return "?";
}

bool RendezvousParams::IsValid(std::string* why) const {
  if (!Pos(position_gain_1_s)) return Fail(why, "RendezvousParams.position_gain_1_s must be > 0");
  if (!Pos(brake_accel_m_s2)) return Fail(why, "RendezvousParams.brake_accel_m_s2 must be > 0");
  if (!Pos(max_closing_speed_m_s))
    return Fail(why, "RendezvousParams.max_closing_speed_m_s must be > 0");
  if (!NonNeg(response_lag_s)) return Fail(why, "RendezvousParams.response_lag_s must be >= 0");
  if (!NonNeg(approach_behind_m))
    return Fail(why, "RendezvousParams.approach_behind_m must be >= 0");
  if (!NonNeg(integral_gain_1_s2) || !NonNeg(max_integral_m_s) || !Pos(integral_radius_m))
    return Fail(why,
                "RendezvousParams.integral_gain_1_s2 and max_integral_m_s must be >= 0, "
                "integral_radius_m > 0");
  if (!NonNeg(align_speed_slope_1_s))
    return Fail(why, "RendezvousParams.align_speed_slope_1_s must be >= 0");
  if (!NonNeg(descent_lead_s)) return Fail(why, "RendezvousParams.descent_lead_s must be >= 0");
  if (!NonNeg(commit_height_m)) return Fail(why, "RendezvousParams.commit_height_m must be >= 0");
  if (!Pos(integral_leak_s)) return Fail(why, "RendezvousParams.integral_leak_s must be > 0");
  if (!NonNeg(cone_slowdown_above_m))
    return Fail(why, "RendezvousParams.cone_slowdown_above_m must be >= 0");
  if (!NonNeg(accel_feedforward_s))
    return Fail(why, "RendezvousParams.accel_feedforward_s must be >= 0");
  if (!target_offset_m.allFinite())
    return Fail(why, "RendezvousParams.target_offset_m must be finite");
  if (!Pos(contact_height_m)) return Fail(why, "RendezvousParams.contact_height_m must be > 0");
  if (!(std::isfinite(approach_height_m) && approach_height_m > contact_height_m))
    return Fail(why, "RendezvousParams.approach_height_m must be > contact_height_m");
  if (!(NonNeg(view_elevation_rad) && view_elevation_rad < 1.2))
    return Fail(why, "RendezvousParams.view_elevation_rad must be in [0, 1.2)");
  if (!(std::isfinite(max_approach_height_m) && max_approach_height_m >= approach_height_m))
    return Fail(why, "RendezvousParams.max_approach_height_m must be >= approach_height_m");
  if (!Pos(height_gain_1_s)) return Fail(why, "RendezvousParams.height_gain_1_s must be > 0");
  if (!Pos(climb_speed_m_s)) return Fail(why, "RendezvousParams.climb_speed_m_s must be > 0");
  if (!Pos(cone_radius_m)) return Fail(why, "RendezvousParams.cone_radius_m must be > 0");
  if (!NonNeg(cone_slope)) return Fail(why, "RendezvousParams.cone_slope must be >= 0");
  if (!Pos(align_speed_m_s)) return Fail(why, "RendezvousParams.align_speed_m_s must be > 0");
  if (!Pos(descent_speed_m_s)) return Fail(why, "RendezvousParams.descent_speed_m_s must be > 0");
  if (!(Pos(contact_speed_m_s) && contact_speed_m_s <= descent_speed_m_s))
    return Fail(why, "RendezvousParams.contact_speed_m_s must be in (0, descent_speed_m_s]");
  if (!Pos(flare_gain_1_s)) return Fail(why, "RendezvousParams.flare_gain_1_s must be > 0");
  if (!NonNeg(yaw_gain_1_s)) return Fail(why, "RendezvousParams.yaw_gain_1_s must be >= 0");
  if (!Pos(max_horizontal_m_s) || !Pos(max_vertical_m_s) || !Pos(max_yaw_rate_rad_s))
    return Fail(why, "RendezvousParams.max_* limits must be > 0");
  return true;
}

Eigen::Vector2d ClosingVelocity(const RendezvousParams& p, const Eigen::Vector2d& e) {
  const double d = e.norm();
  if (!(d > 1e-9) || !std::isfinite(d)) return Eigen::Vector2d::Zero();
  const double k = p.position_gain_1_s, a = p.brake_accel_m_s2, at = a * p.response_lag_s;
  // Braking with a lag: s tau + s^2 / (2 a) = d.
  const double s_brake = -at + std::sqrt(at * at + 2.0 * a * d);
  return e / d * std::min({k * d, s_brake, p.max_closing_speed_m_s});
}

Eigen::Vector2d TargetOffset(const RendezvousParams& p, double h, const Eigen::Vector2d& v) {
  Eigen::Vector2d off = p.target_offset_m;
  const double vn = v.norm();
  if (p.approach_behind_m > 0.0 && vn > 1.0 && std::isfinite(h)) {
    const double f =
        std::clamp((h - p.contact_height_m) / (p.approach_height_m - p.contact_height_m), 0.0, 1.0);
    off -= v / vn * (p.approach_behind_m * f);
  }
  return off;
}

double DescentSpeed(const RendezvousParams& p, double h) {
  const double v = p.contact_speed_m_s + p.flare_gain_1_s * (h - p.contact_height_m);
  return std::clamp(v, p.contact_speed_m_s, p.descent_speed_m_s);
}

double ApproachHeight(const RendezvousParams& p, double d) {
  const double h = std::isfinite(d) ? d * std::tan(p.view_elevation_rad) : p.approach_height_m;
  return std::clamp(h, p.approach_height_m, p.max_approach_height_m);
}

GuidanceCommand ComputeGuidance(const RendezvousParams& p, GuidancePhase phase,
                                const GuidanceInput& in) {
  GuidanceCommand c;
  const DeckEstimate& s = in.estimate;
  if (!s.initialized || !s.p_rel_w_m.allFinite() || !s.v_deck_w_m_s.allFinite() ||
      !s.a_deck_w_m_s2.allFinite() || !in.v_uav_w_m_s.allFinite() || !std::isfinite(in.yaw_rad))
    return c;
  // Horizontal: match the deck, close the offset with braking.
  const double h = s.p_rel_w_m.z();
  const Eigen::Vector2d e = s.p_rel_w_m.head<2>() + TargetOffset(p, h, s.v_deck_w_m_s.head<2>());
  const double d = e.norm();
  Eigen::Vector3d v = Eigen::Vector3d::Zero();
  Eigen::Vector2d vi =
      in.v_integral_w_m_s.allFinite() ? in.v_integral_w_m_s : Eigen::Vector2d::Zero();
  if (vi.norm() > p.max_integral_m_s) vi *= p.max_integral_m_s / vi.norm();
  v.head<2>() = s.v_deck_w_m_s.head<2>() + p.accel_feedforward_s * s.a_deck_w_m_s2.head<2>() +
                ClosingVelocity(p, e) + vi;
  // Vertical (z down: a positive command descends). Follow the deck's vertical motion too.
  const double rel_speed = (in.v_uav_w_m_s.head<2>() - s.v_deck_w_m_s.head<2>()).norm();
  const double hp = std::max(0.0, h);
  const double cone = p.cone_radius_m + p.cone_slope * hp;
  const bool in_cone = d <= cone && rel_speed <= p.align_speed_m_s + p.align_speed_slope_1_s * hp;
  double vz = s.v_deck_w_m_s.z();
  double h_target = h;
  switch (phase) {
    case GuidancePhase::kApproach:
    case GuidancePhase::kGoAround: {
      h_target = ApproachHeight(p, d);
      vz += std::clamp(p.height_gain_1_s * (h - h_target), -p.climb_speed_m_s, p.descent_speed_m_s);
      break;
    }
    case GuidancePhase::kDescend: {
      if (in_cone || h < p.commit_height_m) {
        // Lead the velocity loop: the profile at the height reached when the command acts.
        const double v_now = std::max(0.0, in.v_uav_w_m_s.z() - s.v_deck_w_m_s.z());
        const double h_lead = h - v_now * p.descent_lead_s;
        const double q = d / cone;
        const double slow = h > p.cone_slowdown_above_m ? std::max(0.0, 1.0 - q * q) : 1.0;
        h_target = p.contact_height_m;
        vz += DescentSpeed(p, h_lead) * slow;
      }  // else hold the height until back inside the cone
      break;
    }
  }
  v.z() = vz;
  // Yaw towards the deck's direction of travel.
  double yaw_rate = 0.0;
  const double vd = s.v_deck_w_m_s.head<2>().norm();
  if (p.yaw_gain_1_s > 0.0 && vd > 1.0) {
    const double err = WrapPi(std::atan2(s.v_deck_w_m_s.y(), s.v_deck_w_m_s.x()) - in.yaw_rad);
    yaw_rate = std::clamp(p.yaw_gain_1_s * err, -p.max_yaw_rate_rad_s, p.max_yaw_rate_rad_s);
  }
  // Limits: horizontal norm scaled (direction kept), vertical clipped.
  const double hn = v.head<2>().norm();
  if (hn > p.max_horizontal_m_s) {
    v.head<2>() *= p.max_horizontal_m_s / hn;
    c.saturated = true;
  }
  if (std::abs(v.z()) > p.max_vertical_m_s) {
    v.z() = std::clamp(v.z(), -p.max_vertical_m_s, p.max_vertical_m_s);
    c.saturated = true;
  }
  const double cy = std::cos(in.yaw_rad), sy = std::sin(in.yaw_rad);
  c.v_w_m_s = v;
  c.v_body_m_s = Eigen::Vector3d(cy * v.x() + sy * v.y(), -sy * v.x() + cy * v.y(), v.z());
  c.yaw_rate_rad_s = yaw_rate;
  c.error_w_m = e;
  c.horizontal_error_m = d;
  c.height_above_deck_m = h;
  c.relative_speed_m_s = rel_speed;
  c.cone_radius_m = cone;
  c.in_cone = in_cone;
  c.target_height_m = h_target;
  c.ok = c.v_w_m_s.allFinite();
  return c;
}

double GimbalAimPitch(const Eigen::Vector3d& p_rel_w_m, double yaw_rad,
                      const Eigen::Vector3d& t_body_cam_m, double min_pitch_rad,
                      double max_pitch_rad) {
  const double cy = std::cos(yaw_rad), sy = std::sin(yaw_rad);
  const Eigen::Vector3d q_level(cy * p_rel_w_m.x() + sy * p_rel_w_m.y(),
                                -sy * p_rel_w_m.x() + cy * p_rel_w_m.y(), p_rel_w_m.z());
  const Eigen::Vector3d q = q_level - t_body_cam_m;
  if (!q.allFinite()) return min_pitch_rad;
  return std::clamp(std::atan2(-q.z(), q.x()), min_pitch_rad, max_pitch_rad);
}

}  // namespace deck
