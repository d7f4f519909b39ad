/// \file
/// \brief The deck in metres: position and plane normal of the deck in the camera frame from
/// the ring's ellipse, the camera model and the known ring size, with a covariance.
///
/// The image of a circle of known radius determines its supporting plane up to a two-fold
/// ambiguity (two planes cut the viewing cone in a circle). `SolveCirclePose` returns both;
/// `EstimateDeckPose` picks one with, in this order:
/// 1. the cross: the deck's cross is point-symmetric about the deck centre. Each solution
///    predicts where the deck plane's points land in the image; sampling the disc inside the
///    ring through each solution, the true one finds a pattern symmetric about its centre,
///    the wrong one a sheared, off-centre one (`PoseAmbiguity::kCross`);
/// 2. gravity, when given (gimbal or IMU) and the deck is level: the solution whose normal
///    is nearest to "up" (`kGravity`);
/// otherwise the cross's better guess is kept and flagged `kUnresolved`. When the two solutions
/// agree (a view along the deck normal) there is nothing to resolve (`kUnique`).
///
/// Camera frame (OpenCV's, as `deck::CameraModel`): x right, y down, z forward along the
/// optical axis, metres, origin at the centre of projection. `p_cam_deck_m` is the deck centre
/// (centre of the ring), `n_cam_deck` the unit normal of the deck plane pointing from the deck
/// towards the camera (its painted side).
///
/// Covariance: edge positions along the visible part of the ring are taken as independent with
/// standard deviation `edge_noise_px` (original pixels); that gives the ellipse's 5x5
/// covariance (least-squares information of its normal distances), which is propagated through
/// the pose by a numerical Jacobian.
///
/// \code
///   deck::DeckPoseParams pp;                               // MBZIRC ring, 0.525 m
///   deck::DeckPose pose = deck::EstimateDeckPose(view, d.ellipse_undistorted, camera, pp);
///   if (pose.valid) fly_to(pose.p_cam_deck_m);             // x right, y down, z forward
/// \endcode
#pragma once

#include <array>
#include <string>

#include "deck/core/camera_model.hpp"
#include "deck/core/ellipse.hpp"
#include "deck/core/image_view.hpp"

namespace deck {

using Vec3d = std::array<double, 3>;
using Mat3d = std::array<double, 9>;  ///< row-major 3x3

/// One plane solution of the circle-pose problem.
struct CirclePoseSolution {
  Vec3d p_cam_m{};  ///< circle centre in the camera frame, m
  Vec3d n_cam{};    ///< unit plane normal, pointing towards the camera
};

/// Both solutions for the image `undistorted` (undistorted px of intrinsics K) of a circle of
/// radius `radius_m`. Returns the number of solutions (0 when the ellipse is degenerate, else
/// 2; the two coincide for a view along the normal).
int SolveCirclePose(const Ellipse& undistorted, const CameraIntrinsics& K, double radius_m,
                    CirclePoseSolution out[2]);

/// How the two-fold ambiguity was settled.
enum class PoseAmbiguity {
  kUnique,      ///< both solutions agree within `unique_angle_deg`
  kCross,       ///< by the cross's point symmetry
  kGravity,     ///< by the gravity direction (level deck)
  kUnresolved,  ///< neither test was decisive: the cross's better guess, flagged
};
const char* PoseAmbiguityName(PoseAmbiguity a);

struct DeckPoseParams {
  /// Outer radius of the black ring (the detector's ellipse), m. MBZIRC: 0.525 (0.70 of the
  /// 1.5 m square's side over 2).
  double ring_outer_radius_m = 0.525;
  /// Inner radius / outer radius of the ring; the cross test samples inside the inner edge.
  /// Range (0, 1).
  double ring_inner_ratio = 0.81;
  /// Standard deviation of one edge position, original px, for the covariance. Range > 0.
  double edge_noise_px = 0.5;
  /// Solutions whose normals differ by less than this are one (kUnique), deg. Range >= 0.
  double unique_angle_deg = 1.0;
  /// The cross decides when the worse solution's asymmetry exceeds the better one's by at
  /// least this (fraction of the ring contrast). Range >= 0.
  double cross_min_margin = 0.02;
  /// Samples across the disc inside the ring, per axis, for the cross test. Range [8, 128].
  int cross_samples = 40;

  bool IsValid(std::string* why) const;
};

struct DeckPose {
  bool valid = false;
  Vec3d p_cam_deck_m{};      ///< deck centre, camera frame, m
  Vec3d n_cam_deck{};        ///< unit deck normal towards the camera
  Mat3d cov_p_m2{};          ///< covariance of p_cam_deck_m, m^2
  Mat3d cov_n{};             ///< covariance of n_cam_deck (unitless; rank 2)
  CirclePoseSolution other;  ///< the solution not chosen
  PoseAmbiguity resolved_by = PoseAmbiguity::kUnresolved;
  /// Cross asymmetry of the chosen and the other solution (fraction of the ring contrast;
  /// -1 when the cross test could not run, e.g. the disc is out of view).
  double cross_asymmetry = -1.0, cross_asymmetry_other = -1.0;
  /// Range to the deck centre, m.
  double range_m = 0.0;
  /// sqrt of the largest eigenvalue of cov_p_m2, m: a one-number uncertainty.
  double position_std_m = 0.0;
};

/// The deck's pose from its ring. `image` is the original (distorted) frame the ellipse was
/// found in (for the cross test; an empty view skips it); `ring_undistorted` the ring's outer
/// ellipse in undistorted px; `gravity_cam` (optional) the direction of gravity in the camera
/// frame (any length > 0). Never throws; `valid` is false on a degenerate ellipse.
DeckPose EstimateDeckPose(const ImageView& image, const Ellipse& ring_undistorted,
                          const CameraModel& camera, const DeckPoseParams& params,
                          const Vec3d* gravity_cam = nullptr) noexcept;

/// The ellipse's 5x5 covariance (cx, cy, a, b, theta; px, px, px, px, rad), row-major, from
/// edge noise `edge_noise_px` (original px) on the part of its outline that lands inside the
/// camera's frame. Returns false when too little is visible.
bool RingEllipseCovariance(const Ellipse& undistorted, const CameraModel& camera,
                           double edge_noise_px, std::array<double, 25>* cov) noexcept;

}  // namespace deck
