#include "deck/servo/gimbal.hpp"

#include <algorithm>
#include <cmath>

#include "deck/core/status.hpp"

namespace deck {
namespace {
bool Fail(std::string* why, const char* m) {
  if (why) *why = m;
  return false;
}
}  // namespace

bool GimbalParams::IsValid(std::string* why) const {
  if (!(std::isfinite(k_1_s) && k_1_s > 0)) return Fail(why, "GimbalParams.k_1_s must be > 0");
  if (!(std::isfinite(max_pitch_rate_rad_s) && max_pitch_rate_rad_s > 0))
    return Fail(why, "GimbalParams.max_pitch_rate_rad_s must be > 0");
  if (!(std::isfinite(min_pitch_rad) && std::isfinite(max_pitch_rad) &&
        min_pitch_rad < max_pitch_rad))
    return Fail(why, "GimbalParams.min_pitch_rad must be < max_pitch_rad (finite)");
  if (!(std::isfinite(desired_offset_x_px) && std::isfinite(desired_offset_y_px)))
    return Fail(why, "GimbalParams.desired_offset_*_px must be finite");
  return true;
}

GimbalController::GimbalController(const GimbalParams& params, const CameraIntrinsics& K)
    : p_(params), K_(K) {
  DECK_ENSURE(params.IsValid(nullptr), "GimbalController: invalid GimbalParams");
  DECK_ENSURE(K.IsValid(nullptr), "GimbalController: invalid CameraIntrinsics");
  u_star_ = K.cx + params.desired_offset_x_px;
  v_star_ = K.cy + params.desired_offset_y_px;
}

void GimbalController::SetDesiredCenterPx(double u, double v) {
  if (std::isfinite(u) && std::isfinite(v)) {
    u_star_ = u;
    v_star_ = v;
  }
}

GimbalCommand GimbalController::Compute(const Ellipse& deck_px, double current_pitch_rad,
                                        double dt_s) const {
  GimbalCommand out;
  out.pitch_setpoint_rad = current_pitch_rad;
  if (!deck_px.IsValid() || !std::isfinite(current_pitch_rad) || !(dt_s > 0) ||
      !std::isfinite(dt_s)) {
    return out;
  }
  const double ex = (deck_px.cx - u_star_) / K_.fx;
  const double ey = (deck_px.cy - v_star_) / K_.fy;
  out.error_y_norm = ey;
  double mag = std::abs(ey);
  if (p_.law == GimbalLaw::kPaperNorm) mag = std::hypot(ex, ey);
  double rate = -p_.k_1_s * (ey >= 0 ? mag : -mag);
  if (std::abs(rate) > p_.max_pitch_rate_rad_s) {
    rate = std::copysign(p_.max_pitch_rate_rad_s, rate);
    out.saturated = true;
  }
  double sp = current_pitch_rad + rate * dt_s;
  if (sp > p_.max_pitch_rad || sp < p_.min_pitch_rad) {
    sp = std::clamp(sp, p_.min_pitch_rad, p_.max_pitch_rad);
    out.saturated = true;
  }
  out.pitch_rate_rad_s = rate;
  out.pitch_setpoint_rad = sp;
  out.ok = true;
  return out;
}

}  // namespace deck
