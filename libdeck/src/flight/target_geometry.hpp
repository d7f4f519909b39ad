// Internal: the deck's position from its tracked ellipse, for LANDING_TARGET.
#pragma once

#include <array>

#include "deck/core/camera.hpp"
#include "deck/core/ellipse.hpp"
#include "deck/servo/frames.hpp"

namespace deck::flight {

struct TargetEstimate {
  bool valid = false;
  std::array<double, 3> p_cam_m{0, 0, 0};    ///< deck centre, camera frame
  std::array<double, 3> p_frd_m{0, 0, 0};    ///< relative to the body origin, body FRD (tilted)
  std::array<double, 3> p_local_m{0, 0, 0};  ///< absolute, local NED
  double angle_x_rad = 0, angle_y_rad = 0;   ///< as a downward camera would see it (ArduPilot)
  double size_rad = 0;                       ///< angular diameter of the ring
};

/// Range from the ring's apparent size (distance = f r / a, a the semi-major axis, exact to
/// first order in the ring's angular size) along the ray through the ellipse centre. A metric
/// circle pose (issue #16) can replace this without changing the callers.
TargetEstimate EstimateTarget(const Ellipse& deck_px, const CameraIntrinsics& K, double radius_m,
                              const GimbalAngles& gimbal, const std::array<double, 3>& t_body_cam_m,
                              const std::array<double, 3>& p_local_m, double roll, double pitch,
                              double yaw);

}  // namespace deck::flight
