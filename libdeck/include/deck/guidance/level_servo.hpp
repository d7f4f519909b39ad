/// \file
/// \brief Visual servoing on gimbal-independent features: the deck ring de-rotated into a
/// virtual level camera (deck/estimate/level_view.hpp), with the matching interaction matrix.
///
/// Features: s = the deck centre relative to the body origin in the levelled body frame (x
/// forward, y right, z down), from the level circle: s = Rz(yaw)^T ((x, y, 1) r / radius +
/// R_w_body t_body_cam). These are Tahri and Chaumette's normalised perspective moments in a
/// level camera (x_n = a_n x, y_n = a_n y, a_n = Z* sqrt(a* / a)) scaled by Z*, the features
/// of Bourquardez et al. (IEEE T-RO 2009) for quadrotor IBVS: their interaction matrix for the
/// levelled body's translation is -I, whatever the gimbal pitch and the body attitude, and
/// the rotation about the vertical adds [s]x e_z. So with s* = (0, 0, landing_height) the law
///     v = v_ff + lambda (s - s*)      (levelled body frame)
/// gives e' = -lambda e exactly (no constant-L approximation, no coupling to the gimbal), where
/// the paper's five points with L(s*) fixed at the landing pitch hold only near that pitch.
/// This is a per-frame law (no filter): deck::RendezvousMission adds the estimator, braking
/// and the descent cone on top of the same measurement.
///
/// \code
///   deck::LevelServoParams p;  p.ring_radius_m = 0.525;
///   deck::LevelServoInput in;
///   in.deck_px = track.ellipse;  in.R_w_cam = R_w_cam;  in.R_w_body = R_w_body;
///   in.v_ff_body_m_s = v_truck_body;
///   deck::LevelServoCommand c = deck::ComputeLevelServo(p, K, in);
///   if (c.ok) send(c.v_body_m_s);
/// \endcode
///
/// No allocation, no exceptions.
#pragma once

#include <string>

#include <Eigen/Core>

#include "deck/core/camera.hpp"
#include "deck/core/ellipse.hpp"

namespace deck {

struct LevelServoParams {
  double ring_radius_m = 0.6;                     ///< radius the ellipse is the image of, m, > 0
  Eigen::Vector3d t_body_cam_m{0.10, 0.0, 0.10};  ///< camera centre in the body frame, m
  double lambda_1_s = 1.5;                        ///< gain, 1/s, > 0 (e decays as exp(-lambda t))
  double landing_height_m = 0.5;     ///< s*: body origin this far above the deck centre, m, > 0
  double max_horizontal_m_s = 17.0;  ///< output limits, m/s, > 0
  double max_vertical_m_s = 4.0;
  bool IsValid(std::string* why) const;
};

struct LevelServoInput {
  Ellipse deck_px;                                          ///< the ring's ellipse, px
  Eigen::Matrix3d R_w_cam = Eigen::Matrix3d::Identity();    ///< full camera attitude
  Eigen::Matrix3d R_w_body = Eigen::Matrix3d::Identity();   ///< body attitude (yaw, lever arm)
  Eigen::Vector3d v_ff_body_m_s = Eigen::Vector3d::Zero();  ///< deck velocity, levelled body
};

struct LevelServoCommand {
  bool ok = false;  ///< false: the ring could not be de-rotated or an input is not finite
  Eigen::Vector3d v_body_m_s = Eigen::Vector3d::Zero();  ///< levelled body frame, saturated
  Eigen::Vector3d features_m = Eigen::Vector3d::Zero();  ///< s (levelled body frame), m
  Eigen::Vector3d error_m = Eigen::Vector3d::Zero();     ///< s - s*, m
  bool saturated = false;
};

LevelServoCommand ComputeLevelServo(const LevelServoParams& p, const CameraIntrinsics& K,
                                    const LevelServoInput& in) noexcept;

}  // namespace deck
