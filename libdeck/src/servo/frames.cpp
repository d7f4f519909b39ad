#include "deck/servo/frames.hpp"

#include <Eigen/Geometry>
#include <cmath>

namespace deck {

bool GimbalAngles::IsFinite() const {
  return std::isfinite(roll_rad) && std::isfinite(pitch_rad) && std::isfinite(yaw_rad);
}

std::array<double, 9> BodyFromCameraRotation(const GimbalAngles& g) {
  using Eigen::AngleAxisd;
  using Eigen::Vector3d;
  const Eigen::Matrix3d R_body_gimbal =
      (AngleAxisd(g.yaw_rad, Vector3d::UnitZ()) * AngleAxisd(g.pitch_rad, Vector3d::UnitY()) *
       AngleAxisd(g.roll_rad, Vector3d::UnitX()))
          .toRotationMatrix();
  // Camera axes in the gimbal frame: x_cam = y_gimbal, y_cam = z_gimbal, z_cam = x_gimbal.
  Eigen::Matrix3d R_gimbal_cam;
  R_gimbal_cam << 0, 0, 1,  //
      1, 0, 0,              //
      0, 1, 0;
  const Eigen::Matrix3d R = R_body_gimbal * R_gimbal_cam;
  std::array<double, 9> out{};
  for (int r = 0; r < 3; ++r)
    for (int c = 0; c < 3; ++c) out[3 * r + c] = R(r, c);
  return out;
}

Pose3 BodyFromCamera(const GimbalAngles& g, const std::array<double, 3>& t_body_cam_m) {
  Pose3 T;
  T.R = BodyFromCameraRotation(g);
  T.t = t_body_cam_m;
  return T;
}

std::array<double, 36> CameraFromBodyTwist(const Pose3& T_body_cam) {
  // T_cam_body = inverse(T_body_cam): R_cb = R_bc^T, t_cb = -R_bc^T t_bc.
  Eigen::Matrix3d R_bc;
  for (int r = 0; r < 3; ++r)
    for (int c = 0; c < 3; ++c) R_bc(r, c) = T_body_cam.R[3 * r + c];
  const Eigen::Vector3d t_bc(T_body_cam.t[0], T_body_cam.t[1], T_body_cam.t[2]);
  const Eigen::Matrix3d R_cb = R_bc.transpose();
  const Eigen::Vector3d t_cb = -R_cb * t_bc;
  Eigen::Matrix3d skew;
  skew << 0, -t_cb.z(), t_cb.y(),  //
      t_cb.z(), 0, -t_cb.x(),      //
      -t_cb.y(), t_cb.x(), 0;
  Eigen::Matrix<double, 6, 6> V = Eigen::Matrix<double, 6, 6>::Zero();
  V.topLeftCorner<3, 3>() = R_cb;
  V.topRightCorner<3, 3>() = skew * R_cb;
  V.bottomRightCorner<3, 3>() = R_cb;
  std::array<double, 36> out{};
  for (int r = 0; r < 6; ++r)
    for (int c = 0; c < 6; ++c) out[6 * r + c] = V(r, c);
  return out;
}

}  // namespace deck
