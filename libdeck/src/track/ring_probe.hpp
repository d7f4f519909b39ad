// Internal to deck::track: searches the outer edge of the deck's black ring along the normals
// of a predicted ellipse (dark inside, bright outside) and fits an ellipse to what it finds.
// The tracker's fast path and its coasting check. All buffers are held by the object.
#pragma once

#include <vector>

#include "deck/core/ellipse.hpp"
#include "deck/core/image_view.hpp"
#include "deck/ellipses/ellipse_fit.hpp"

namespace deck::track_internal {

struct ProbeResult {
  int normals = 0;         // normals sampled
  int normals_inside = 0;  // normals whose search segment lies in the image
  int edges = 0;           // normals with a dark-to-bright edge in the band
  int inliers = 0;         // edges within the residual limit of the refit
  double support = 0.0;    // inliers / normals_inside (0 when none inside)
  double rms_px = 0.0;     // RMS Sampson residual of the inliers
  bool fitted = false;     // `ellipse` holds a fit
  Ellipse ellipse;
};

class RingProbe {
 public:
  explicit RingProbe(int max_normals = 256);

  /// Samples `normals` normals of `e`, each over [-band_px, +band_px]; `min_step` is the
  /// smallest intensity rise across 2 px accepted as an edge. When `fit` is true, fits an
  /// ellipse to the edge points (two rounds, dropping far points).
  ProbeResult Probe(const ImageView& img, const Ellipse& e, double band_px, int normals,
                    double min_step, bool fit) noexcept;

 private:
  std::vector<Point2f> pts_, inl_;
  std::vector<float> profile_;
};

}  // namespace deck::track_internal
