/// \file
/// \brief A dense look-up table from original (distorted) pixels to undistorted pixels, for
/// mapping many points per frame without Newton iterations.
///
/// Built once per camera (one Newton solve per pixel, a few ms for 640x360); `Map` then costs
/// one bilinear interpolation. The table holds pixel centres from -1 to width (and -1 to height),
/// so sub-pixel positions anywhere on the frame interpolate. Interpolation error is at most a
/// few thousandths of a pixel for the models of `deck::CameraModel` within their valid domain.
///
/// \code
///   deck::UndistortMap map;
///   std::string why;
///   if (!map.Build(camera, &why)) { /* report why */ }
///   float uu, vu;
///   if (map.Map(412.3f, 17.8f, &uu, &vu)) { /* undistorted px */ }
/// \endcode
#pragma once

#include <string>
#include <vector>

#include "deck/core/camera_model.hpp"

namespace deck {

class UndistortMap {
 public:
  /// Tabulates `camera` over its frame (camera.K.width x camera.K.height). Returns false with a
  /// reason when the camera is not valid.
  bool Build(const CameraModel& camera, std::string* why);
  bool empty() const { return table_.empty(); }
  const CameraModel& camera() const { return camera_; }
  /// Square of 0.999 CameraModel::MaxUndistortedRadius() (normalised units).
  double max_radius2() const { return max_r2_; }

  /// Original px -> undistorted px (pixel centres at integers). False outside [-1, width] x
  /// [-1, height] or where the model has no inverse.
  bool Map(double u, double v, double* uu, double* vu) const noexcept {
    const double gx = u + 1.0, gy = v + 1.0;
    if (!(gx >= 0 && gy >= 0 && gx <= tw_ - 1 && gy <= th_ - 1)) return false;
    int xi = static_cast<int>(gx), yi = static_cast<int>(gy);
    if (xi >= tw_ - 1) xi = tw_ - 2;
    if (yi >= th_ - 1) yi = th_ - 2;
    const double fx = gx - xi, fy = gy - yi;
    const float* p = &table_[2 * (static_cast<size_t>(yi) * tw_ + xi)];
    const float* q = p + 2 * tw_;
    const double a0 = p[0] + fx * (p[2] - p[0]), a1 = q[0] + fx * (q[2] - q[0]);
    const double b0 = p[1] + fx * (p[3] - p[1]), b1 = q[1] + fx * (q[3] - q[1]);
    *uu = base_u_ + a0 + fy * (a1 - a0);
    *vu = base_v_ + b0 + fy * (b1 - b0);
    return *uu == *uu && *vu == *vu;  // NaN where the model has no inverse
  }

  /// Map, plus the table's Jacobian d(uu, vu) / d(u, v) (row-major) at that point.
  bool Map(double u, double v, double* uu, double* vu, double J[4]) const noexcept {
    const double gx = u + 1.0, gy = v + 1.0;
    if (!(gx >= 0 && gy >= 0 && gx <= tw_ - 1 && gy <= th_ - 1)) return false;
    int xi = static_cast<int>(gx), yi = static_cast<int>(gy);
    if (xi >= tw_ - 1) xi = tw_ - 2;
    if (yi >= th_ - 1) yi = th_ - 2;
    const double fx = gx - xi, fy = gy - yi;
    const float* p = &table_[2 * (static_cast<size_t>(yi) * tw_ + xi)];
    const float* q = p + 2 * tw_;
    const double a0 = p[0] + fx * (p[2] - p[0]), a1 = q[0] + fx * (q[2] - q[0]);
    const double b0 = p[1] + fx * (p[3] - p[1]), b1 = q[1] + fx * (q[3] - q[1]);
    *uu = base_u_ + a0 + fy * (a1 - a0);
    *vu = base_v_ + b0 + fy * (b1 - b0);
    J[0] = (1 - fy) * (p[2] - p[0]) + fy * (q[2] - q[0]);
    J[1] = a1 - a0;
    J[2] = (1 - fy) * (p[3] - p[1]) + fy * (q[3] - q[1]);
    J[3] = b1 - b0;
    return *uu == *uu && *vu == *vu && J[0] == J[0] && J[3] == J[3];
  }

 private:
  CameraModel camera_;
  int tw_ = 0, th_ = 0;
  double max_r2_ = 1e18;
  double base_u_ = 0, base_v_ = 0;  // table holds offsets from these (float precision)
  std::vector<float> table_;        // (uu, vu) - base per table pixel
};

}  // namespace deck
