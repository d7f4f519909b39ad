/// \file
/// \brief Edge stage: Sobel gradient, non-maximum suppression, hysteresis, and edge chains
/// with sub-pixel positions and gradient directions.
///
/// The extractor owns its buffers; after the first frame of a given size `Extract` performs no
/// heap allocation. Coordinates of points are full-image pixels (pixel centres at integers),
/// the ROI origin is added for you.
///
/// \code
///   deck::EdgeExtractor edges;                       // default EdgeParams
///   edges.Extract(view, deck::RectI{0, 0, view.width, view.height});
///   for (const deck::EdgeChain& c : edges.chains())
///     for (int i = c.begin; i < c.end; ++i) use(edges.points()[i]);  // x, y, gx, gy
/// \endcode
#pragma once

#include <cstdint>
#include <string>
#include <vector>

#include "deck/core/image_view.hpp"

namespace deck {

/// Parameters of the edge stage.
struct EdgeParams {
  /// Hysteresis low threshold on the L1 Sobel magnitude |gx|+|gy| (3x3 kernel, range 0..2040).
  /// Pixels above it are kept when connected to a strong pixel. Lower it for low-contrast
  /// scenes (more clutter, slower).
  int low_threshold = 60;
  /// Hysteresis high threshold (same units): seeds of the edge chains. Must be >= low.
  int high_threshold = 140;
  /// Binomial 3x3 smoothing before the gradient: suppresses texture (grass, asphalt) and JPEG
  /// noise, which cuts the edge count and the cost of every later stage.
  bool presmooth = true;
  /// Chains shorter than this (pixels) are dropped. Range >= 2.
  int min_chain_pixels = 8;

  bool IsValid(std::string* why) const;
};

/// One edge pixel of a chain: sub-pixel position (refined across the edge along the gradient)
/// and the Sobel gradient (pointing from dark to bright).
struct EdgePoint {
  float x = 0.f, y = 0.f;    ///< full-image px
  float gx = 0.f, gy = 0.f;  ///< Sobel gradient, grey levels x 8 per px
};

/// A chain of 8-connected edge pixels, in order: points [begin, end) of `EdgeExtractor::points()`.
struct EdgeChain {
  int begin = 0;
  int end = 0;
  int size() const { return end - begin; }
};

/// Per-frame counts and time of the edge stage.
struct EdgeStats {
  int edge_pixels = 0;  ///< pixels kept by hysteresis
  int chains = 0;       ///< chains of at least min_chain_pixels
  double ms = 0.0;
};

class EdgeExtractor {
 public:
  /// Params must be valid (DECK_ENSURE).
  explicit EdgeExtractor(const EdgeParams& params = EdgeParams());

  /// Runs the stage on `roi` of `image` (clipped to the image). Never throws.
  void Extract(const ImageView& image, const RectI& roi, EdgeStats* stats = nullptr) noexcept;

  const std::vector<EdgePoint>& points() const { return points_; }
  const std::vector<EdgeChain>& chains() const { return chains_; }

  /// Region actually processed (full-image px).
  const RectI& roi() const { return roi_; }
  /// True when full-image pixel (x, y) is an edge pixel kept by hysteresis.
  bool IsEdge(int x, int y) const {
    const int lx = x - roi_.x, ly = y - roi_.y;
    if (lx < 0 || ly < 0 || lx >= roi_.width || ly >= roi_.height) return false;
    return edge_[static_cast<size_t>(ly) * roi_.width + lx] >= kEdge;
  }
  /// Sobel gradient at full-image pixel (x, y) (inside roi()).
  void Gradient(int x, int y, float* gx, float* gy) const {
    const size_t i = static_cast<size_t>(y - roi_.y) * roi_.width + (x - roi_.x);
    *gx = dx_[i];
    *gy = dy_[i];
  }
  /// Sub-pixel edge location of edge pixel (x, y) along its gradient (full-image px).
  void SubPixel(int x, int y, float* sx, float* sy) const;

  const EdgeParams& params() const { return params_; }

 private:
  static constexpr std::uint8_t kEdge = 2;

  void Smooth(const ImageView& image);
  void Gradients(const ImageView& image);
  void Suppress();
  void Hysteresis();
  void Trace();
  int Walk(int start, std::vector<int>* out);

  EdgeParams params_;
  RectI roi_;
  std::vector<std::int16_t> dx_, dy_;
  std::vector<std::uint16_t> mag_;
  std::vector<std::uint8_t> smooth_;
  std::vector<std::uint16_t> tmp_;
  std::vector<std::uint8_t> edge_;  // 0 none, 1 weak, 2 edge, 3 edge already traced
  std::vector<int> stack_;
  std::vector<int> walk_a_, walk_b_;
  std::vector<EdgePoint> points_;
  std::vector<EdgeChain> chains_;
  int edge_pixels_ = 0;
};

}  // namespace deck
