// The level-feature servo: de-rotated ring, interaction matrix -I, exponential decoupled decay.
#include "deck/guidance/level_servo.hpp"

#include <Eigen/Geometry>
#include <algorithm>
#include <cmath>

#include "deck/estimate/level_view.hpp"

namespace deck {

bool LevelServoParams::IsValid(std::string* why) const {
  auto fail = [why](const char* m) {
    if (why) *why = m;
    return false;
  };
  if (!(std::isfinite(ring_radius_m) && ring_radius_m > 0))
    return fail("LevelServoParams.ring_radius_m must be > 0");
  if (!t_body_cam_m.allFinite()) return fail("LevelServoParams.t_body_cam_m must be finite");
  if (!(std::isfinite(lambda_1_s) && lambda_1_s > 0))
    return fail("LevelServoParams.lambda_1_s must be > 0");
  if (!(std::isfinite(landing_height_m) && landing_height_m > 0))
    return fail("LevelServoParams.landing_height_m must be > 0");
  if (!(std::isfinite(max_horizontal_m_s) && max_horizontal_m_s > 0 &&
        std::isfinite(max_vertical_m_s) && max_vertical_m_s > 0))
    return fail("LevelServoParams.max_* limits must be > 0");
  return true;
}

LevelServoCommand ComputeLevelServo(const LevelServoParams& p, const CameraIntrinsics& K,
                                    const LevelServoInput& in) noexcept {
  LevelServoCommand c;
  if (!in.R_w_body.allFinite() || !in.v_ff_body_m_s.allFinite()) return c;
  LevelCircle lc;
  if (!DerotateEllipse(in.deck_px, K, in.R_w_cam, &lc)) return c;
  const Eigen::Vector3d p_cam_deck_w =
      Eigen::Vector3d(lc.x, lc.y, 1.0) * (p.ring_radius_m / lc.radius);
  const Eigen::Vector3d p_rel_w = p_cam_deck_w + in.R_w_body * p.t_body_cam_m;
  const double yaw = std::atan2(in.R_w_body(1, 0), in.R_w_body(0, 0));
  const Eigen::Matrix3d Rz = Eigen::AngleAxisd(yaw, Eigen::Vector3d::UnitZ()).toRotationMatrix();
  c.features_m = Rz.transpose() * p_rel_w;
  c.error_m = c.features_m - Eigen::Vector3d(0.0, 0.0, p.landing_height_m);
  Eigen::Vector3d v = in.v_ff_body_m_s + p.lambda_1_s * c.error_m;
  const double h = v.head<2>().norm();
  if (h > p.max_horizontal_m_s) {
    v.head<2>() *= p.max_horizontal_m_s / h;
    c.saturated = true;
  }
  if (std::abs(v.z()) > p.max_vertical_m_s) {
    v.z() = std::clamp(v.z(), -p.max_vertical_m_s, p.max_vertical_m_s);
    c.saturated = true;
  }
  c.v_body_m_s = v;
  c.ok = v.allFinite();
  return c;
}

}  // namespace deck
