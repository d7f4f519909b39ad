/// \file
/// \brief Grouping stage: proposes sets of arcs that may belong to one ellipse.
///
/// Long arcs that turn enough are proposed alone; pairs of arcs are proposed when they have
/// the same polarity and each lies on the inner side of the other's chord (as two pieces of one
/// convex curve must). Only the `max_arcs` longest arcs are paired and at most `max_groups`
/// groups are proposed, so the cost is bounded on cluttered frames.
///
/// \code
///   deck::ArcGrouper grouper;
///   grouper.Group(arcs.arcs(), deck::kDarkInside);
///   for (const deck::ArcGroup& g : grouper.groups()) fit(g.arc[0], g.count == 2 ? g.arc[1] : -1);
/// \endcode
#pragma once

#include <string>
#include <vector>

#include "deck/arcs/arc_extractor.hpp"

namespace deck {

/// Parameters of the grouping stage.
struct GroupParams {
  /// Arcs (longest first) considered for pairing. Range >= 2. Cost grows as its square.
  int max_arcs = 40;
  /// Most groups proposed per frame (singles first, then pairs by total length).
  int max_groups = 160;
  /// An arc turning at least this much (rad) is also proposed alone. Range [0, 2 pi].
  double single_arc_min_turn_rad = 1.2;
  /// Tolerance of the chord test, px (the other arc may bulge this far past the chord).
  double chord_tolerance_px = 2.0;
  /// Largest distance between the middles of two paired arcs, px.
  double max_pair_distance_px = 700.0;

  bool IsValid(std::string* why) const;
};

/// Indices (into the arc list) of one proposal: one or two arcs.
struct ArcGroup {
  int arc[2] = {-1, -1};
  int count = 0;
};

struct GroupStats {
  int groups = 0;
  double ms = 0.0;
};

class ArcGrouper {
 public:
  explicit ArcGrouper(const GroupParams& params = GroupParams());
  /// Proposes groups of arcs of the given polarity (kAnyPolarity: any, but pairs share one).
  void Group(const std::vector<Arc>& arcs, int polarity, GroupStats* stats = nullptr) noexcept;
  const std::vector<ArcGroup>& groups() const { return groups_; }
  const GroupParams& params() const { return params_; }

 private:
  void Run(const std::vector<Arc>& arcs, int polarity, GroupStats* stats);
  GroupParams params_;
  std::vector<int> order_;
  std::vector<std::pair<float, ArcGroup>> pairs_;
  std::vector<ArcGroup> groups_;
};

}  // namespace deck
