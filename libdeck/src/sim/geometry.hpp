// Rotations and poses of the simulator (Eigen). Elementary rotations are written out (not via
// AngleAxis) so that a zero angle gives an exact identity and Rz(yaw) the exact cos/sin
// matrix: the kinematic model's results stay bit-identical to the first simulator's.
#pragma once

#include <cmath>

#include <Eigen/Core>
#include <Eigen/Geometry>

#include "deck/servo/frames.hpp"

namespace deck::sim::internal {

inline Eigen::Matrix3d RotZ(double a) {
  const double c = std::cos(a), s = std::sin(a);
  return (Eigen::Matrix3d() << c, -s, 0.0, s, c, 0.0, 0.0, 0.0, 1.0).finished();
}
inline Eigen::Matrix3d RotY(double a) {
  const double c = std::cos(a), s = std::sin(a);
  return (Eigen::Matrix3d() << c, 0.0, s, 0.0, 1.0, 0.0, -s, 0.0, c).finished();
}
inline Eigen::Matrix3d RotX(double a) {
  const double c = std::cos(a), s = std::sin(a);
  return (Eigen::Matrix3d() << 1.0, 0.0, 0.0, 0.0, c, -s, 0.0, s, c).finished();
}
/// R = Rz(yaw) Ry(pitch) Rx(roll).
inline Eigen::Matrix3d RotZYX(double yaw, double pitch, double roll) {
  return RotZ(yaw) * (RotY(pitch) * RotX(roll));
}

/// A rigid transform T_a_b: p_a = R_a_b p_b + t_a_b.
struct Pose {
  Eigen::Matrix3d R = Eigen::Matrix3d::Identity();
  Eigen::Vector3d t = Eigen::Vector3d::Zero();
  /// T_a_b * p_b.
  Eigen::Vector3d operator*(const Eigen::Vector3d& p_b) const { return R * p_b + t; }
  /// T_a_b * T_b_c.
  Pose operator*(const Pose& T_b_c) const {
    Pose out;
    out.R = R * T_b_c.R;
    out.t = R * T_b_c.t + t;
    return out;
  }
  /// T_a_b^-1 * p_a = p_b.
  Eigen::Vector3d InverseTimes(const Eigen::Vector3d& p_a) const {
    return R.transpose() * (p_a - t);
  }
};

inline Pose FromPose3(const Pose3& P) {
  Pose out;
  for (int r = 0; r < 3; ++r)
    for (int c = 0; c < 3; ++c) out.R(r, c) = P.R[3 * r + c];
  out.t = {P.t[0], P.t[1], P.t[2]};
  return out;
}

}  // namespace deck::sim::internal
