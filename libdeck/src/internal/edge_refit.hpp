// Refit of an ellipse on the image's own intensity steps (private to the detector): along the
// outward normal at evenly spaced samples, the position of the strongest step of the expected
// polarity (sub-pixel), then a direct fit; two passes, the second with half the search band.
// Used by EllipseDetector (full-image accuracy after a reduced-image detection) and by
// DeckDetector (the winner refined on the full-resolution frame after a search on a reduced
// working image).
#pragma once

#include <vector>

#include "deck/core/ellipse.hpp"
#include "deck/core/image_view.hpp"
#include "deck/ellipses/ellipse_fit.hpp"

namespace deck::internal {

struct EdgeRefitParams {
  /// Half-width of the first pass's search across the curve, px of `im` (the second pass uses
  /// half of it).
  double search_px = 3.0;
  /// Spacing of the normals along the curve, px of `im`. 1.5 at the reference resolution; k
  /// times that on a frame k times larger keeps the cost (the profiles are still sampled every
  /// 0.5 px of `im`, the step measured over 1 px, so positions are k times finer than on the
  /// reduced image).
  double normal_spacing_px = 1.5;
  /// Fewest edge points of a fit (and at least a fifth of the normals).
  int min_points = 8;
  /// Smallest step accepted, grey levels over px_scale px.
  double min_step = 8.0;
  /// kDarkInside (1) or kBrightInside (-1); anything else is taken as kDarkInside.
  int polarity = 1;
};

/// Refits e0 inside `roi` (clipped image region) of `im`; returns e0 unchanged when a pass
/// finds too few points or its fit moves too far (centre by a quarter of the minor axis, an
/// axis by 20%). Never throws once `pts` has reached its working capacity.
Ellipse RefitOnEdges(const ImageView& im, const RectI& roi, const Ellipse& e0,
                     const EdgeRefitParams& p, std::vector<Point2f>* pts);

}  // namespace deck::internal
