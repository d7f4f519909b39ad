/// \file
/// \brief Pinhole camera intrinsics shared by the stages that need metric geometry.
///
/// \code
///   deck::CameraIntrinsics K{380.0, 380.0, 320.0, 180.0, 640, 360};
///   std::string why;
///   if (!K.IsValid(&why)) { /* report why */ }
///   double x = (u - K.cx) / K.fx;   // normalised image coordinate
/// \endcode
#pragma once

#include <cmath>
#include <string>

namespace deck {

/// Pinhole intrinsics of an undistorted image (pixels; x right, y down, origin at the
/// top-left pixel's corner as for `deck::Ellipse`). Distortion must be removed upstream.
struct CameraIntrinsics {
  double fx = 0.0;  ///< focal length along x, px (> 0)
  double fy = 0.0;  ///< focal length along y, px (> 0)
  double cx = 0.0;  ///< principal point x, px
  double cy = 0.0;  ///< principal point y, px
  int width = 0;    ///< image width, px (> 0)
  int height = 0;   ///< image height, px (> 0)

  /// True when focal lengths and image size are positive and everything is finite.
  bool IsValid(std::string* why) const {
    auto fail = [why](const char* m) {
      if (why) *why = m;
      return false;
    };
    if (!(std::isfinite(fx) && fx > 0.0)) return fail("CameraIntrinsics.fx must be finite and > 0");
    if (!(std::isfinite(fy) && fy > 0.0)) return fail("CameraIntrinsics.fy must be finite and > 0");
    if (!std::isfinite(cx)) return fail("CameraIntrinsics.cx must be finite");
    if (!std::isfinite(cy)) return fail("CameraIntrinsics.cy must be finite");
    if (width <= 0) return fail("CameraIntrinsics.width must be > 0");
    if (height <= 0) return fail("CameraIntrinsics.height must be > 0");
    return true;
  }
};

}  // namespace deck
