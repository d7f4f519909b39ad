/// \file
/// \brief Arc stage: splits edge chains into smooth convex arcs.
///
/// Each chain is approximated by a polyline (Douglas-Peucker); the polyline is cut at corners
/// (a turn too sharp for a smooth curve through the neighbouring segments), at inflections (the
/// turning direction changes) and where the gradient side flips. Straight pieces are dropped.
/// Each kept arc knows its convexity (turning sign) and its polarity (whether the inside of the
/// curve is darker or brighter than the outside).
///
/// \code
///   deck::ArcExtractor arcs;
///   arcs.Extract(edges.points(), edges.chains());
///   for (const deck::Arc& a : arcs.arcs()) if (a.polarity == deck::kDarkInside) use(a);
/// \endcode
#pragma once

#include <string>
#include <vector>

#include "deck/edges/edge_extractor.hpp"
#include "deck/ellipses/ellipse_fit.hpp"

namespace deck {

/// Which side of a curve is darker.
enum Polarity : int {
  kBrightInside = -1,  ///< gradient points towards the centre of curvature
  kAnyPolarity = 0,
  kDarkInside = 1,  ///< gradient points away from the centre (e.g. outer edge of the black ring)
};

/// Parameters of the arc stage.
struct ArcParams {
  /// Douglas-Peucker tolerance, px. Range (0, 5]. Larger = fewer, longer segments.
  double polyline_tolerance_px = 1.0;
  /// A vertex turning more than this is always a corner, rad. Range (0, pi). Must exceed the
  /// turn between segments on the smallest ellipse of interest (~1.1 rad at 7 px radius).
  double max_turn_rad = 1.35;
  /// Corner test for long segments: a vertex is a corner when max(len_in, len_out) * |turn| / 8
  /// (the sagitta a smooth curve through it would have) exceeds this many polyline tolerances.
  double corner_sagitta_factor = 2.5;
  /// ... but only for turns above this, rad: the flat flank of an eccentric ellipse meets its
  /// curved tip with a long segment and a moderate turn, which is not a corner.
  double min_corner_turn_rad = 0.6;
  /// Turns smaller than this (rad) do not count as a change of turning direction (noise on
  /// nearly straight pieces). Range [0, 0.5].
  double inflection_min_turn_rad = 0.06;
  /// Shortest kept arc, px along the curve.
  double min_length_px = 10.0;
  /// Smallest total turning of a kept arc, rad: pieces below are "straight" and dropped.
  double min_total_turn_rad = 0.15;
  /// Pieces whose polyline stays within this distance of their chord are straight, px.
  double min_sagitta_px = 1.2;
  /// ... or within this fraction of the chord length (a 1-px kink at the end of a long side is
  /// not curvature). 0.02 keeps arcs of circles up to ~6x their length in radius.
  double min_sagitta_ratio = 0.02;
  /// Smallest mean |cos| between the gradient and the polyline normal over an arc. Range [0, 1].
  double min_gradient_consistency = 0.75;

  bool IsValid(std::string* why) const;
};

/// A smooth convex arc: points [begin, end) of the edge points, in chain order.
struct Arc {
  int begin = 0;
  int end = 0;
  float length_px = 0.f;
  float total_turn_rad = 0.f;   ///< sum of |turn| at the polyline vertices
  int polarity = kAnyPolarity;  ///< kDarkInside or kBrightInside
  Point2f first, middle, last;  ///< end points and middle point of the arc
  int size() const { return end - begin; }
};

struct ArcStats {
  int arcs = 0;
  double ms = 0.0;
};

class ArcExtractor {
 public:
  explicit ArcExtractor(const ArcParams& params = ArcParams());
  /// Splits every chain into arcs; results in arcs(). No allocation once warmed up.
  void Extract(const std::vector<EdgePoint>& points, const std::vector<EdgeChain>& chains,
               ArcStats* stats = nullptr) noexcept;
  const std::vector<Arc>& arcs() const { return arcs_; }
  const ArcParams& params() const { return params_; }

 private:
  void SplitChain(const std::vector<EdgePoint>& pts, const EdgeChain& c);
  void EmitPiece(const std::vector<EdgePoint>& pts, int v_first, int v_last);

  ArcParams params_;
  std::vector<int> vertices_;  // polyline vertex indices (into points) of one chain
  std::vector<std::pair<int, int>> dp_stack_;
  std::vector<unsigned char> keep_;
  std::vector<float> seg_len_, seg_dx_, seg_dy_, turn_;
  std::vector<float> keep_cos_;  // per segment: mean cos(gradient, left normal)
  int chain_begin_ = 0;
  std::vector<Arc> arcs_;
};

}  // namespace deck
