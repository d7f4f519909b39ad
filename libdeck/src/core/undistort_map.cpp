#include "deck/core/undistort_map.hpp"

#include <limits>

namespace deck {

bool UndistortMap::Build(const CameraModel& camera, std::string* why) {
  if (!camera.IsValid(why)) return false;
  camera_ = camera;
  const double rmax = 0.999 * camera.MaxUndistortedRadius();
  max_r2_ = rmax * rmax;
  tw_ = camera.K.width + 2;
  th_ = camera.K.height + 2;
  // Offsets are stored relative to the principal point: floats keep ~1e-4 px over +-4000 px.
  base_u_ = camera.K.cx;
  base_v_ = camera.K.cy;
  table_.assign(2 * static_cast<size_t>(tw_) * th_, std::numeric_limits<float>::quiet_NaN());
  for (int y = 0; y < th_; ++y) {
    for (int x = 0; x < tw_; ++x) {
      double uu, vu;
      if (!camera.UndistortPixel(x - 1.0, y - 1.0, &uu, &vu)) continue;
      float* p = &table_[2 * (static_cast<size_t>(y) * tw_ + x)];
      p[0] = static_cast<float>(uu - base_u_);
      p[1] = static_cast<float>(vu - base_v_);
    }
  }
  return true;
}

}  // namespace deck
