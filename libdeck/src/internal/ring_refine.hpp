// Ring-aware refit of a deck's outer ellipse (private to the detector): the outer edge of the
// black ring and its inner edge are concentric, similar ellipses. When only a short arc of the
// outer edge is visible (border-cut decks) its fit extrapolates poorly; fitting both edges
// jointly shares the centre and shape and steadies it.
#pragma once

#include <vector>

#include "deck/core/ellipse.hpp"
#include "deck/core/image_view.hpp"
#include "deck/ellipses/ellipse_fit.hpp"

namespace deck::internal {

struct RingRefineBuffers {
  std::vector<Point2f> outer, inner;
  std::vector<float> inner_r;
  std::vector<float> sorted;
};

/// Refits `e` (outer edge, dark inside) jointly with the ring's inner edge, searched radially
/// between `r_min` and `r_max` (fractions of the outer ellipse). Returns false and leaves `e`
/// unchanged when there is too little evidence. The radial profiles are sampled every 0.5 px
/// of `im`, one ray per 2 * `ray_scale` px of perimeter (ray_scale: the working factor, so
/// that the cost does not grow with the resolution). Never allocates once the buffers are
/// warm.
bool RingRefine(const ImageView& im, Ellipse* e, double r_min, double r_max, RingRefineBuffers* buf,
                double px_scale = 1.0) noexcept;

}  // namespace deck::internal
