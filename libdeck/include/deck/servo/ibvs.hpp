/// \file
/// \brief Image-based visual servoing on the tracked deck ellipse (paper Eq. 4-7), on ViSP.
///
/// The deck ellipse is turned into image features, compared with the features the deck
/// would have at the landing pose (s*), and mapped to a body-frame command
/// [vx, vy, vz, yaw rate] by  v = -lambda (L(s*, Z*) cVb bJb)^+ (s - s*) + v_ff,
/// then saturated to the platform limits. ViSP builds the interaction matrix L(s*, Z*) of the
/// features once, in `Create`; `Compute` is vpServo's computeControlLaw() for
/// EYEINHAND_L_cVe_eJe with a DESIRED interaction matrix and its pseudo-inverse (same rank rule,
/// same adaptive gain), in fixed-size algebra: once created, a call allocates nothing and
/// throws nothing (tests/unit/alloc_servo_test.cpp; cost: bench/bench_servo.cpp). No ViSP type
/// appears here (PIMPL). Linking deck::servo links ViSP, which is GPL-2.0-or-later.
///
/// Features (`IbvsFeatures::kFivePoints`, the paper's choice): the ellipse centre and the
/// four corners of the ellipse's *image-axis-aligned* bounding rectangle, in normalised
/// coordinates. The image-aligned rectangle is used rather than the one aligned with the
/// ellipse axes because the deck ring images as a near-circle near the landing pose, where
/// the ellipse orientation is undefined and jumps between frames; the image-aligned box is a
/// continuous function of the ellipse (its half-sizes are sqrt(a^2 cos^2 + b^2 sin^2) and
/// sqrt(a^2 sin^2 + b^2 cos^2)), so the error never jumps. Order: centre, (x0,y0), (x1,y0),
/// (x1,y1), (x0,y1). `kEllipseMoments` uses ViSP's vpFeatureEllipse (centre + normalised
/// centred moments n20, n11, n02) instead.
///
/// \code
///   deck::IbvsParams p;                       // defaults: landing 0.5 m above the deck
///   deck::CameraIntrinsics K{380, 380, 320, 180, 640, 360};
///   std::string why;
///   auto ibvs = deck::Ibvs::Create(p, K, &why);   // nullptr + why on bad params
///   deck::IbvsInput in;
///   in.deck_px = tracked_ellipse;  in.gimbal = gimbal_angles;  in.v_ff_body_m_s = v_truck_body;
///   deck::ServoCommand cmd = ibvs->Compute(in);  // never throws
///   if (cmd.ok()) send(cmd.v_body_m_s, cmd.yaw_rate_rad_s); else log(ToString(cmd.status));
/// \endcode
#pragma once

#include <array>
#include <memory>
#include <string>

#include "deck/core/camera.hpp"
#include "deck/core/ellipse.hpp"
#include "deck/servo/frames.hpp"

namespace deck {

/// Which image features drive the servo.
enum class IbvsFeatures {
  kFivePoints,      ///< centre + 4 corners of the image-aligned bounding box (paper), 10 rows
  kEllipseMoments,  ///< vpFeatureEllipse: xc, yc, n20, n11, n02, 5 rows
};

/// Why a command was withheld (status of `ServoCommand`).
enum class ServoStatus {
  kOk = 0,
  kInvalidEllipse,      ///< ellipse not finite / non-positive axes
  kInvalidGimbal,       ///< gimbal angles not finite
  kInvalidFeedForward,  ///< feed-forward velocity not finite
  kNonFiniteOutput,     ///< the control law produced NaN/inf (ill-conditioned task)
  kVispError,           ///< ViSP threw; the exception was caught at the boundary (kept for API
               ///< compatibility: since ViSP is used only in Create, Compute no longer meets it)
};
const char* ToString(ServoStatus s);

/// Platform limits applied to every command (paper Table 1, DJI Matrice 100).
struct VelocityLimits {
  /// Max norm of (vx, vy), m/s, > 0. Table 1: 17 m/s. Lower it for indoor tests.
  double max_horizontal_m_s = 17.0;
  /// Max |vz|, m/s, > 0. Table 1: 4 m/s.
  double max_vertical_m_s = 4.0;
  /// Max |yaw rate|, rad/s, > 0. Not in Table 1; 100 deg/s is a conservative M100 value.
  double max_yaw_rate_rad_s = 1.7453292519943295;
  bool IsValid(std::string* why) const;
};

/// A body-frame velocity command.
struct BodyVelocity {
  std::array<double, 3> v_body_m_s{0.0, 0.0, 0.0};  ///< body control frame (FRD), m/s
  double yaw_rate_rad_s = 0.0;                      ///< about body z (down), rad/s
};

/// Saturates `in`: horizontal norm scaled down (direction kept), vz and yaw rate clipped.
/// Non-finite components become 0. Returns true when anything was changed.
bool Saturate(const VelocityLimits& lim, BodyVelocity* v);

struct IbvsParams {
  IbvsFeatures features = IbvsFeatures::kFivePoints;
  /// Constant gain lambda, 1/s, > 0 (used when `adaptive_gain` is false).
  double lambda = 0.8;
  /// Use ViSP's vpAdaptiveGain: lambda(|e|) from gain_at_zero to gain_at_infinity.
  bool adaptive_gain = false;
  double gain_at_zero = 1.5;      ///< 1/s, > 0, gain for a small error
  double gain_at_infinity = 0.4;  ///< 1/s, > 0, gain for a large error
  double slope_at_zero = 10.0;    ///< > 0, d lambda / d|e| at |e| = 0
  /// Radius of the circle whose image is the tracked ellipse (outer edge of the black
  /// ring), m, > 0. Measure your deck; the paper does not give it.
  double deck_radius_m = 0.6;
  /// Landing pose: body origin this far above the deck centre, m, > 0 (paper: about 0.5).
  double landing_height_m = 0.5;
  /// Gimbal angles at the landing pose (s* is computed with them). Default: looking down.
  GimbalAngles landing_gimbal{0.0, -1.5707963267948966, 0.0};
  /// Camera centre in the body frame, m (constant lever arm of the gimbal). Default: 10 cm
  /// forward, 10 cm below the body origin. The camera must stay above the deck at landing.
  std::array<double, 3> t_body_cam_m{0.10, 0.0, 0.10};
  /// Command the yaw rate (4th column of bJb). When false the column is zeroed and the
  /// yaw rate is always 0 (the ring gives no yaw information; the cross is not used).
  bool control_yaw = true;
  /// Platform limits on the output.
  VelocityLimits limits;
  bool IsValid(std::string* why) const;
};

/// One frame of input. All fields must be finite.
struct IbvsInput {
  Ellipse deck_px;      ///< tracked deck ellipse, px (must satisfy Ellipse::IsValid)
  GimbalAngles gimbal;  ///< current gimbal angles (for cVb)
  /// Feed-forward: the ground vehicle's velocity expressed in the body control frame, m/s.
  std::array<double, 3> v_ff_body_m_s{0.0, 0.0, 0.0};
  double yaw_rate_ff_rad_s = 0.0;  ///< feed-forward yaw rate, rad/s (0 on a straight road)
};

/// Result of one `Ibvs::Compute`. When `status != kOk` the velocities are zero and must not
/// be sent: the caller (mission multiplexer) chooses a fallback.
struct ServoCommand {
  ServoStatus status = ServoStatus::kOk;
  BodyVelocity cmd;         ///< saturated command to send (feedback + feed-forward)
  BodyVelocity feedback;    ///< -lambda J^+ e before feed-forward and saturation
  bool saturated = false;   ///< a limit was hit
  double error_norm = 0.0;  ///< |s - s*| (normalised image units)
  double lambda = 0.0;      ///< gain used this frame, 1/s
  bool ok() const { return status == ServoStatus::kOk; }
};

/// Five-point features of an ellipse in normalised coordinates (see file comment), order
/// x_c, y_c, x_00, y_00, x_10, y_10, x_11, y_11, x_01, y_01.
std::array<double, 10> FivePointFeatures(const Ellipse& e_px, const CameraIntrinsics& K);
/// Ellipse-moment features (xc, yc, n20, n11, n02) in normalised coordinates, with the
/// convention of vpFeatureEllipse (n_ij = mu_ij / area; n20 = (a^2 cos^2 + b^2 sin^2) / 4).
std::array<double, 5> EllipseMomentFeatures(const Ellipse& e_px, const CameraIntrinsics& K);

/// Image (px) of a circle of radius r_m centred at the origin of the deck frame and lying
/// in its x-y plane, seen from pose `T_cam_deck`. Returns false if part of the circle is
/// behind the camera or it is seen edge-on. Used for s* and by simulations.
bool ProjectCircle(const CameraIntrinsics& K, const Pose3& T_cam_deck, double r_m, Ellipse* out_px);

/// The IBVS controller. Not thread-safe; one instance per control loop. Movable.
class Ibvs {
 public:
  /// Returns nullptr and fills `why` when params or intrinsics are invalid or when the
  /// landing pose does not image the deck.
  static std::unique_ptr<Ibvs> Create(const IbvsParams& params, const CameraIntrinsics& K,
                                      std::string* why);
  ~Ibvs();
  Ibvs(Ibvs&&) noexcept;
  Ibvs& operator=(Ibvs&&) noexcept;
  Ibvs(const Ibvs&) = delete;
  Ibvs& operator=(const Ibvs&) = delete;

  /// One control step. Never throws; see `ServoCommand::status`.
  ServoCommand Compute(const IbvsInput& in) noexcept;

  /// The deck ellipse at the landing pose, px (may extend beyond the image: s* is virtual).
  const Ellipse& DesiredEllipse() const;
  /// Depth of the deck centre at the landing pose, m (Z* of Eq. 6).
  double DesiredDepthM() const;
  /// Number of feature rows (10 for five points, 5 for ellipse moments).
  int FeatureDim() const;
  /// s* (FeatureDim() values).
  const double* DesiredFeatures() const;
  const IbvsParams& params() const;
  const CameraIntrinsics& intrinsics() const;

 private:
  struct Impl;
  explicit Ibvs(std::unique_ptr<Impl> impl);
  std::unique_ptr<Impl> impl_;
};

}  // namespace deck
