/// \file
/// \brief The deck ring seen from a virtual *level* camera: the tracked ellipse de-rotated by
/// the full camera attitude (gimbal angles composed with the body roll, pitch and yaw), and the
/// deck centre's position relative to the camera that follows from it, with its covariance.
///
/// The virtual camera sits at the real camera's centre with its optical axis along world +z
/// (straight down) and its image axes along world x and y; only the attitude differs from the
/// real camera, so its image is the real one warped by the rotation homography
/// K R_w_cam K^-1, and a conic C (pixels) becomes C_w = R_w_cam K^T C K R_w_cam^T (normalised
/// level coordinates m = (X/Z, Y/Z, 1), world axes). A level deck ring of radius r is parallel
/// to that image plane, so it images as a *circle*: centre (X/Z, Y/Z) = the ring centre's
/// projection, radius r/Z. The ring centre relative to the camera is then exactly
/// (x, y, 1) r / radius in world axes, whatever the gimbal pitch and the body attitude: this is
/// the gimbal-independent measurement used by deck::DeckEstimator and by the level-feature law
/// (deck/guidance/level_servo.hpp). It is the "virtual level camera" of UAV IBVS (Bourquardez,
/// Mahony, Guenard, Chaumette, Hamel, Eck, IEEE T-RO 2009; Tahri and Chaumette's normalised
/// moments x_n = a_n x, y_n = a_n y, a_n = Z* sqrt(a*/a) are (X, Y, Z) / Z* here).
///
/// Frames: `w` is the odometry's local frame, x and y horizontal, z down (NED-like, as the
/// simulator's road frame); `body` is FRD attached to the airframe (it rolls and pitches),
/// `cam` the optical frame (deck/servo/frames.hpp). `R_w_cam` maps camera vectors to `w`.
///
/// \code
///   const Eigen::Matrix3d R_w_body = deck::BodyAttitude(roll, pitch, yaw);     // IMU
///   const Eigen::Matrix3d R_w_cam = deck::CameraAttitude(R_w_body, gimbal_joint_angles);
///   deck::EllipseNoiseParams noise;                                             // pixel noise
///   deck::DeckFix fix;
///   if (deck::DeckFixFromEllipse(tracked.detection.ellipse,
///                                deck::EllipseNoiseCovariance(e, noise, visible_fraction), K,
///                                R_w_cam, Eigen::Vector3d::Constant(0.01), 0.525, &fix)) {
///     // fix.p_cam_deck_w_m: deck centre - camera centre (world axes, m); fix.cov_m2: 3x3
///   }
/// \endcode
///
/// Every function is allocation-free and never throws.
#pragma once

#include <string>

#include <Eigen/Core>

#include "deck/core/camera.hpp"
#include "deck/core/ellipse.hpp"
#include "deck/servo/frames.hpp"

namespace deck {

/// R_w_body of an FRD body from z-y-x Euler angles (yaw, then pitch, then roll), rad.
Eigen::Matrix3d BodyAttitude(double roll_rad, double pitch_rad, double yaw_rad);

/// R_w_cam for a gimbal whose angles are *joint* angles relative to the airframe (a pitch-only
/// gimbal on a quadrotor: the camera rolls with the body): R_w_body * R_body_cam(joint).
/// For a gimbal that reports its angles relative to the levelled body frame (the convention of
/// deck::Ibvs), pass R_w_body = BodyAttitude(0, 0, yaw).
Eigen::Matrix3d CameraAttitude(const Eigen::Matrix3d& R_w_body, const GimbalAngles& joint);

/// The ring in the virtual level camera (normalised coordinates, world x/y axes).
struct LevelCircle {
  double x = 0.0;       ///< centre X/Z
  double y = 0.0;       ///< centre Y/Z
  double radius = 0.0;  ///< area-equivalent radius sqrt(a b) of the de-rotated conic, r/Z
  /// Minor / major axis of the de-rotated conic: 1 for a level ring and exact attitude; a
  /// lower value means a tilted deck, a wrong attitude or a poor ellipse.
  double axis_ratio = 1.0;
};

/// De-rotates the pixel ellipse into the level camera. False when the ellipse is invalid or
/// its de-rotated conic is not a real ellipse in front of the level camera (e.g. the deck
/// seen above the horizon).
bool DerotateEllipse(const Ellipse& e_px, const CameraIntrinsics& K, const Eigen::Matrix3d& R_w_cam,
                     LevelCircle* out) noexcept;

/// 5x5 covariance of an ellipse measurement over (cx, cy, a, b, theta), px^2, px rad, rad^2.
using EllipseCov = Eigen::Matrix<double, 5, 5>;

/// Pixel noise of a detected ring ellipse (independent components). The defaults are those
/// of deck::EllipseFilterParams' measurement noise halved (the refined detector is sub-pixel
/// on the real frames); calibrate them on your detector (docs/control.md).
struct EllipseNoiseParams {
  double center_sigma_px = 1.0;   ///< centre, px, > 0
  double axis_sigma_px = 1.0;     ///< each semi-axis, px, > 0
  double angle_sigma_rad = 0.03;  ///< orientation of a clearly elongated ellipse, rad, > 0
  /// Orientation noise added for round ellipses: sigma += this / max(a - b, 0.5), rad px, >= 0.
  double angle_roundness_rad_px = 1.0;
  /// A ring partly out of view: the standard deviations are multiplied by
  /// 1 + this * (1 - visible_fraction), >= 0.
  double border_cut_gain = 3.0;
  bool IsValid(std::string* why) const;
};

/// The diagonal covariance of the noise model for ellipse `e_px` with `visible_fraction` of
/// its outline in view (deck::VisibleFraction; 1 when whole).
EllipseCov EllipseNoiseCovariance(const Ellipse& e_px, const EllipseNoiseParams& p,
                                  double visible_fraction = 1.0) noexcept;

/// Image (px) of a level circle of radius r_m whose centre is at p_cam_circle_w_m from the camera
/// centre (world axes), seen with attitude R_w_cam. False when the circle is not wholly in front
/// of the camera. The inverse of the level view; used by the fit and by simulations.
bool ProjectLevelCircle(const Eigen::Vector3d& p_cam_circle_w_m, double r_m,
                        const CameraIntrinsics& K, const Eigen::Matrix3d& R_w_cam,
                        Ellipse* out_px) noexcept;

/// How a ring image becomes a position.
enum class DeckFixMethod {
  /// Closed form: the de-rotated conic's centre and area-equivalent radius sqrt(a b). Simple,
  /// but at grazing views the foreshortened minor axis (a few px) dominates the range noise.
  kAreaRadius,
  /// Weighted least squares: the level circle (3 unknowns) whose image best fits the five
  /// measured ellipse parameters under their covariance (centre and shape matrix, so that a
  /// round ellipse's undefined angle carries no weight), Gauss-Newton from the closed form. The
  /// precise major axis then sets the range; the 2 spare dof test the level-deck assumption.
  kLevelCircleFit,
};

/// The deck centre relative to the camera centre, from one ring image.
struct DeckFix {
  bool ok = false;
  Eigen::Vector3d p_cam_deck_w_m = Eigen::Vector3d::Zero();  ///< deck - camera, world axes, m
  /// Covariance of p_cam_deck_w_m, m^2: the ellipse covariance and the attitude noise
  /// propagated to first order (kLevelCircleFit: the inverse normal matrix of the fit).
  Eigen::Matrix3d cov_m2 = Eigen::Matrix3d::Zero();
  /// Sensitivity of p_cam_deck_w_m to a small world rotation of the camera (about x, y, z),
  /// m/rad: how a slowly varying attitude error moves the fix (deck::DeckEstimator estimates
  /// such a bias instead of treating it as white noise).
  Eigen::Matrix3d d_p_d_attitude = Eigen::Matrix3d::Zero();
  LevelCircle level;      ///< the de-rotated ring (closed form)
  double fit_chi2 = 0.0;  ///< kLevelCircleFit: weighted residual, chi-square with 2 dof
  int iterations = 0;     ///< kLevelCircleFit: Gauss-Newton iterations
};

/// One fix. `cov_px`: the ellipse's covariance over (cx, cy, a, b, theta) in the ellipse's own
/// axis order; `attitude_sigma_rad`: standard deviations of the camera attitude error as small
/// rotations about world x, y (tilt) and z (heading), rad; `ring_radius_m` > 0: radius of the
/// circle the ellipse is the image of. False (out->ok false) when the ring cannot be
/// de-rotated (e.g. seen above the horizon) or an input is not finite.
bool DeckFixFromEllipse(const Ellipse& e_px, const EllipseCov& cov_px, const CameraIntrinsics& K,
                        const Eigen::Matrix3d& R_w_cam, const Eigen::Vector3d& attitude_sigma_rad,
                        double ring_radius_m, DeckFix* out,
                        DeckFixMethod method = DeckFixMethod::kLevelCircleFit) noexcept;

}  // namespace deck
