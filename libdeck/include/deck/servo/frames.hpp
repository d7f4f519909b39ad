/// \file
/// \brief Frames of the control stage: body control frame, gimbal, camera (no ViSP types).
///
/// - Body control frame `body`: origin at the vehicle's reference point, x forward, y right,
///   z down (FRD), levelled: it turns with the vehicle's yaw but not with its roll/pitch,
///   which is the frame velocity commands of common flight stacks are given in.
/// - Gimbal frame `gimbal`: the body frame rotated by the gimbal angles, yaw about z, then
///   pitch about the new y, then roll about the new x (R = Rz(yaw) Ry(pitch) Rx(roll)).
///   Positive pitch raises the optical axis; pitch = -pi/2 looks straight down.
///   The angles are those a stabilised gimbal reports relative to the levelled body frame.
/// - Camera frame `cam`: the usual optical frame, x right, y down, z along the optical axis;
///   at zero gimbal angles the optical axis is body +x.
///
/// \code
///   deck::GimbalAngles g{0.0, -1.5707963, 0.0};              // looking down
///   deck::Pose3 T_body_cam = deck::BodyFromCamera(g, {0.1, 0.0, 0.1});
///   // T_body_cam.R (row-major) maps camera-frame vectors to body-frame vectors.
/// \endcode
#pragma once

#include <array>

namespace deck {

/// Gimbal angles relative to the levelled body frame, rad. See the file comment.
struct GimbalAngles {
  double roll_rad = 0.0;
  double pitch_rad = 0.0;
  double yaw_rad = 0.0;
  bool IsFinite() const;
};

/// A rigid transform `T_a_b`: p_a = R * p_b + t. R row-major.
struct Pose3 {
  std::array<double, 9> R{1, 0, 0, 0, 1, 0, 0, 0, 1};
  std::array<double, 3> t{0, 0, 0};
};

/// Rotation from the camera frame to the body frame for the given gimbal angles.
std::array<double, 9> BodyFromCameraRotation(const GimbalAngles& g);

/// `T_body_cam` from gimbal angles and the camera centre in the body frame (m, constant
/// lever arm `t_body_cam_m`).
Pose3 BodyFromCamera(const GimbalAngles& g, const std::array<double, 3>& t_body_cam_m);

/// The 6x6 velocity twist matrix `cVb` (paper Eq. 7), row-major: maps a body twist
/// [v; w] (body frame, at the body origin) to the camera twist [v; w] (camera frame).
std::array<double, 36> CameraFromBodyTwist(const Pose3& T_body_cam);

}  // namespace deck
