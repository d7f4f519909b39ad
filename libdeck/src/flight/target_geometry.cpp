#include "flight/target_geometry.hpp"

#include <cmath>

namespace deck::flight {

TargetEstimate EstimateTarget(const Ellipse& e, const CameraIntrinsics& K, double radius_m,
                              const GimbalAngles& gimbal, const std::array<double, 3>& t_body_cam,
                              const std::array<double, 3>& p_local, double roll, double pitch,
                              double yaw) {
  TargetEstimate t;
  const double a = std::max(e.a, e.b);
  if (!(std::isfinite(e.cx) && std::isfinite(e.cy) && std::isfinite(a) && a > 0.5)) return t;
  const double f = std::sqrt(K.fx * K.fy);
  const double x = (e.cx - K.cx) / K.fx, y = (e.cy - K.cy) / K.fy;
  const double n = std::sqrt(x * x + y * y + 1.0);
  const double range = f * radius_m / a;
  t.p_cam_m = {range * x / n, range * y / n, range / n};
  t.size_rad = 2.0 * std::atan(a / f);
  // Camera -> levelled body (the gimbal angles are relative to it) -> body FRD and local NED.
  const Pose3 T_body_cam = BodyFromCamera(gimbal, t_body_cam);
  std::array<double, 3> pb{};
  for (int r = 0; r < 3; ++r)
    pb[r] = T_body_cam.R[3 * r] * t.p_cam_m[0] + T_body_cam.R[3 * r + 1] * t.p_cam_m[1] +
            T_body_cam.R[3 * r + 2] * t.p_cam_m[2] + T_body_cam.t[r];
  const double cy = std::cos(yaw), sy = std::sin(yaw);
  t.p_local_m = {p_local[0] + cy * pb[0] - sy * pb[1], p_local[1] + sy * pb[0] + cy * pb[1],
                 p_local[2] + pb[2]};
  // Levelled -> tilted body: v_frd = Rx(roll)^T Ry(pitch)^T v_level.
  const double cp = std::cos(pitch), sp = std::sin(pitch), cr = std::cos(roll), sr = std::sin(roll);
  const double x1 = cp * pb[0] - sp * pb[2], z1 = sp * pb[0] + cp * pb[2];
  const double y1 = pb[1];
  t.p_frd_m = {x1, cr * y1 + sr * z1, -sr * y1 + cr * z1};
  // ArduPilot's angle form: body (x, y, z) ~ (-tan angle_y, tan angle_x, 1).
  t.angle_x_rad = std::atan2(t.p_frd_m[1], t.p_frd_m[2]);
  t.angle_y_rad = std::atan2(-t.p_frd_m[0], t.p_frd_m[2]);
  t.valid = std::isfinite(t.p_local_m[0]) && std::isfinite(t.p_local_m[1]) &&
            std::isfinite(t.p_local_m[2]) && t.p_frd_m[2] > 0.0;
  return t;
}

}  // namespace deck::flight
