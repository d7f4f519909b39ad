/// \file
/// \brief `EllipseFilter`: constant-velocity Kalman filter over an image ellipse.
///
/// State (10): centre x, y, semi-axes a, b, angle theta and their rates; measurement (5):
/// cx, cy, a, b, theta. Built on `cv::KalmanFilter` (OpenCV video module). The filter handles
/// the two ambiguities of an ellipse measurement before each update: the angle has period pi
/// (theta is unwrapped next to the prediction) and (a, b, theta) is the same ellipse as
/// (b, a, theta + pi/2) (the axis order closest to the prediction is chosen). The angle's
/// measurement noise grows as the ellipse becomes a circle, where theta is undefined.
///
/// \code
///   deck::EllipseFilter f;                       // default noise levels
///   f.Init(t0_s, first_ellipse);
///   f.Predict(t1_s);                             // state at t1, covariance grown
///   double d2 = f.MahalanobisSq(measured);       // innovation gate
///   if (d2 < 25.0) f.Correct(measured);
///   deck::Ellipse e = f.ellipse();               // canonical (a >= b, theta in [0, pi))
/// \endcode
///
/// After Init, Predict / MahalanobisSq / Correct / CorrectCenter allocate nothing and throw nothing
/// (OpenCV's Kalman filter works in matrices it holds; the gate uses fixed-size `cv::Matx`).
#pragma once

#include <array>
#include <memory>
#include <string>

#include "deck/core/ellipse.hpp"

namespace deck {

/// Noise levels of the constant-velocity model. Process noise is a white acceleration of
/// spectral density q (units^2 / s^3); measurement noise a standard deviation.
struct EllipseFilterParams {
  /// Acceleration noise of the centre, px/s^2 (sqrt of the spectral density), > 0. Raise it
  /// for a shaky camera or a fast vehicle.
  double center_accel_px_s2 = 400.0;
  /// Acceleration noise of each semi-axis, px/s^2, > 0 (approach and climb speed changes).
  double axis_accel_px_s2 = 150.0;
  /// Angular acceleration noise, rad/s^2, > 0.
  double angle_accel_rad_s2 = 3.0;
  /// Measurement noise of the centre, px, > 0.
  double center_sigma_px = 2.0;
  /// Measurement noise of each semi-axis, px, > 0.
  double axis_sigma_px = 2.0;
  /// Measurement noise of the angle for a clearly elongated ellipse, rad, > 0.
  double angle_sigma_rad = 0.05;
  /// Angle noise added for round ellipses: sigma += this / max(a - b, 0.5), rad*px, >= 0.
  double angle_roundness_rad_px = 2.0;
  /// Standard deviation of the initial rates (centre and axes), px/s, > 0.
  double init_rate_sigma_px_s = 300.0;
  /// Standard deviation of the initial angle rate, rad/s, > 0.
  double init_angle_rate_sigma_rad_s = 2.0;
  /// Longest prediction step, s, > 0. Larger gaps are predicted with this step (keeps the
  /// covariance finite when the timestamps jump).
  double max_dt_s = 2.0;

  bool IsValid(std::string* why) const;
};

/// 5x5 covariance over (cx, cy, a, b, theta), row-major; px^2, px*rad, rad^2.
using EllipseCovariance = std::array<double, 25>;

/// Factors (>= 1) on the measurement noise standard deviations of one measurement. A ring cut
/// by the image border constrains its centre and shape less than a whole one: the tracker
/// scales them up by how much of the ring is out of view.
struct MeasurementNoiseScale {
  double center = 1.0;
  double axes = 1.0;
  double angle = 1.0;
};

class EllipseFilter {
 public:
  /// Params must be valid (DECK_ENSURE).
  explicit EllipseFilter(const EllipseFilterParams& params = EllipseFilterParams());
  ~EllipseFilter();
  EllipseFilter(EllipseFilter&&) noexcept;
  EllipseFilter& operator=(EllipseFilter&&) noexcept;
  EllipseFilter(const EllipseFilter&) = delete;
  EllipseFilter& operator=(const EllipseFilter&) = delete;

  /// Starts the filter on a measured ellipse at time t_s, with zero rates.
  void Init(double t_s, const Ellipse& measured) noexcept;
  bool initialized() const noexcept;
  /// Propagates the state to t_s (no-op when t_s is not after the last time).
  void Predict(double t_s) noexcept;
  /// Squared Mahalanobis distance of a measurement from the prediction, using the innovation
  /// covariance H P H^T + R (5 degrees of freedom: chi2 0.999 is about 20.5).
  double MahalanobisSq(const Ellipse& measured,
                       const MeasurementNoiseScale& scale = MeasurementNoiseScale()) const noexcept;
  /// Kalman update with a measurement (after Predict).
  void Correct(const Ellipse& measured,
               const MeasurementNoiseScale& scale = MeasurementNoiseScale()) noexcept;
  /// Centre-only measurement (e.g. the cross or an AprilTag at the deck centre when the ring
  /// is out of view), isotropic 1-sigma `std_px` (> 0): squared Mahalanobis distance of its
  /// innovation (2 dof: chi2 0.999 is about 13.8) and the Kalman update. The update moves the
  /// axes and angle only through their correlation with the centre.
  double CenterMahalanobisSq(double x_px, double y_px, double std_px) const noexcept;
  void CorrectCenter(double x_px, double y_px, double std_px) noexcept;

  /// Current estimate, canonical form.
  Ellipse ellipse() const noexcept;
  /// Covariance of (cx, cy, a, b, theta) in the filter's own axis order (see `ellipse_raw`).
  EllipseCovariance covariance() const noexcept;
  /// Estimate in the filter's axis order (a, b, theta continuous; theta not wrapped).
  Ellipse ellipse_raw() const noexcept;
  /// Centre rate, px/s.
  std::array<double, 2> center_rate_px_s() const noexcept;
  double last_time_s() const noexcept;

  const EllipseFilterParams& params() const noexcept;

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

}  // namespace deck
