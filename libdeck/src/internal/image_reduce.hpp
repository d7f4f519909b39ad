// Integer box reduction of an image region (private to the detector): the working image of a
// frame larger than the reference size. Output pixel (x, y) is the mean of the k x k input
// pixels [roi.x + k x, roi.x + k x + k) x [roi.y + k y, ...), so its centre sits at full-image
// px (roi.x + k x + (k - 1) / 2, roi.y + k y + (k - 1) / 2): `ReducedToFull` maps back.
#pragma once

#include <cstdint>
#include <vector>

#include "deck/core/ellipse.hpp"
#include "deck/core/image_view.hpp"

namespace deck::internal {

struct ReduceBuffers {
  std::vector<std::uint8_t> out;
  std::vector<std::uint16_t> acc;
};

/// Reduces `roi` (inside the image) by `factor` in [1, 16]; returns a view of buf->out
/// (roi.width / factor x roi.height / factor; empty when smaller than 1 px). Allocates only
/// when the output grows.
ImageView BoxReduce(const ImageView& image, const RectI& roi, int factor, ReduceBuffers* buf);

/// The mapping of a reduced image back to full-image px: full = origin + factor * reduced.
struct ReducedFrame {
  double factor = 1.0;
  double origin_x = 0.0, origin_y = 0.0;
  static ReducedFrame Of(const RectI& roi, int factor) {
    return {static_cast<double>(factor), roi.x + 0.5 * (factor - 1), roi.y + 0.5 * (factor - 1)};
  }
  Ellipse ToFull(const Ellipse& e) const {
    return {origin_x + factor * e.cx, origin_y + factor * e.cy, factor * e.a, factor * e.b,
            e.theta_rad};
  }
  Ellipse ToReduced(const Ellipse& e) const {
    return {(e.cx - origin_x) / factor, (e.cy - origin_y) / factor, e.a / factor, e.b / factor,
            e.theta_rad};
  }
};

}  // namespace deck::internal
