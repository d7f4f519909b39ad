/// \file
/// \brief Camera model with lens distortion: pinhole intrinsics plus one of the distortion
/// models that OpenCV and ROS calibrate (plumb_bob, rational polynomial, equidistant fisheye).
///
/// Two pixel spaces appear wherever a distorted camera is used:
/// - *original* (distorted) pixels: the frame as the camera delivers it;
/// - *undistorted* pixels: the ideal pinhole image with the same intrinsics `K` (fx, fy, cx,
///   cy), where a circle on a plane projects to an exact ellipse. For a wide lens it extends
///   beyond the frame (a fisheye ray 75 deg off axis lands at 3.7 fx from the principal point).
///
/// Both use OpenCV's convention: x right, y down, pixel centres at integer coordinates. The
/// distortion maps normalised undistorted coordinates (x, y) = ((u - cx) / fx, (v - cy) / fy)
/// to normalised distorted ones exactly as `cv::projectPoints` (plumb_bob, rational) and
/// `cv::fisheye::projectPoints` (equidistant) do; `Undistort` inverts it by Newton's method.
///
/// \code
///   deck::CameraModel cam;
///   cam.K = {420.0, 420.0, 319.5, 179.5, 640, 360};
///   cam.model = deck::DistortionModel::kPlumbBob;
///   cam.coeffs = {-0.3, 0.0, 0.0, 0.0, 0.0};        // k1 k2 p1 p2 k3
///   std::string why;
///   if (!cam.IsValid(&why)) { /* report why */ }
///   double uu, vu;
///   if (cam.UndistortPixel(600.0, 20.0, &uu, &vu)) { /* ideal pinhole pixel */ }
/// \endcode
#pragma once

#include <array>
#include <string>

#include "deck/core/camera.hpp"

namespace deck {

/// Lens distortion models (names as in ROS `sensor_msgs/CameraInfo.distortion_model`).
enum class DistortionModel {
  kNone,                ///< ideal pinhole, no coefficients
  kPlumbBob,            ///< radial-tangential: k1 k2 p1 p2 k3 (OpenCV's 5 coefficients)
  kRationalPolynomial,  ///< k1 k2 p1 p2 k3 k4 k5 k6 (OpenCV's 8 coefficients)
  kEquidistant,         ///< fisheye, theta_d = theta (1 + k1 t^2 + k2 t^4 + k3 t^6 + k4 t^8)
};

/// "none", "plumb_bob", "rational_polynomial", "equidistant".
const char* DistortionModelName(DistortionModel m);
/// Parses a model name; accepts the ROS names above plus "fisheye" and "radtan" (OpenCV /
/// Kalibr spellings) and "pinhole" for kNone. Returns false for anything else.
bool ParseDistortionModel(const std::string& name, DistortionModel* out);
/// Number of coefficients a model takes (0, 5, 8, 4).
int DistortionCoefficientCount(DistortionModel m);

/// Intrinsics and distortion of one camera.
struct CameraModel {
  CameraIntrinsics K;  ///< fx, fy, cx, cy (px) and the frame size
  DistortionModel model = DistortionModel::kNone;
  std::array<double, 8> coeffs{};  ///< in the model's order; unused entries are 0

  /// A pinhole camera without distortion.
  static CameraModel Pinhole(const CameraIntrinsics& K);

  bool HasDistortion() const;
  /// Intrinsics valid, coefficients finite, unused coefficients zero, and the distortion
  /// usable over the whole frame: every border pixel undistorts, and the mapping is one-to-one
  /// (radially increasing) out to the frame's corners. On failure *why names the field.
  bool IsValid(std::string* why) const;

  /// Normalised undistorted (x, y) -> normalised distorted (xd, yd). For kEquidistant the ray
  /// (x, y, 1) must point forwards (always true for finite x, y).
  void Distort(double x, double y, double* xd, double* yd) const noexcept;
  /// Same, with the 2x2 Jacobian d(xd, yd) / d(x, y), row-major, in `J`.
  void Distort(double x, double y, double* xd, double* yd, double J[4]) const noexcept;
  /// Inverse of Distort by Newton's method. Returns false when it does not converge (a point
  /// outside the model's valid domain, e.g. past the fold of a strong barrel distortion).
  bool Undistort(double xd, double yd, double* x, double* y) const noexcept;

  /// Largest normalised undistorted radius sqrt(x^2 + y^2) up to which the radial distortion
  /// is one-to-one (where a strong barrel distortion folds back; 1e9 when it never does
  /// within reach). Points beyond it have no image through the lens: outlines are cut there.
  double MaxUndistortedRadius() const noexcept;

  /// Undistorted px -> original (distorted) px.
  void DistortPixel(double uu, double vu, double* u, double* v) const noexcept;
  /// Original px -> undistorted px; false as for Undistort.
  bool UndistortPixel(double u, double v, double* uu, double* vu) const noexcept;
};

}  // namespace deck
