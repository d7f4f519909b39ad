// Grouping stage: single long arcs, and pairs passing polarity and mutual-chord tests.
#include "deck/arcs/arc_grouper.hpp"

#include <algorithm>
#include <chrono>
#include <cmath>

#include "deck/core/status.hpp"

namespace deck {

bool GroupParams::IsValid(std::string* why) const {
  auto fail = [why](const char* m) {
    if (why) *why = m;
    return false;
  };
  if (!(max_arcs >= 2)) return fail("GroupParams.max_arcs must be >= 2");
  if (!(max_groups >= 1)) return fail("GroupParams.max_groups must be >= 1");
  if (!(single_arc_min_turn_rad >= 0 && single_arc_min_turn_rad <= 6.3))
    return fail("GroupParams.single_arc_min_turn_rad must be in [0, 2 pi]");
  if (!(chord_tolerance_px >= 0)) return fail("GroupParams.chord_tolerance_px must be >= 0");
  if (!(max_pair_distance_px > 0)) return fail("GroupParams.max_pair_distance_px must be > 0");
  return true;
}

ArcGrouper::ArcGrouper(const GroupParams& params) : params_(params) {
  std::string why;
  DECK_ENSURE(params.IsValid(&why), why.c_str());
  order_.reserve(1024);
  pairs_.reserve(static_cast<size_t>(params.max_arcs) * params.max_arcs / 2 + 1);
  groups_.reserve(static_cast<size_t>(params.max_groups));
}

namespace {

// Signed distance of q from the chord of arc a, positive on the side of a's middle (its bulge).
inline float BulgeSide(const Arc& a, const Point2f& q) {
  const float lx = a.last.x - a.first.x, ly = a.last.y - a.first.y;
  const float l = std::sqrt(lx * lx + ly * ly);
  if (l < 1e-3f) return 0.f;  // closed arc: no chord
  const float sm = (lx * (a.middle.y - a.first.y) - ly * (a.middle.x - a.first.x)) / l;
  const float sq = (lx * (q.y - a.first.y) - ly * (q.x - a.first.x)) / l;
  return sm >= 0 ? sq : -sq;
}

inline bool OnInnerSide(const Arc& a, const Arc& b, float tol) {
  return BulgeSide(a, b.first) <= tol && BulgeSide(a, b.middle) <= tol &&
         BulgeSide(a, b.last) <= tol;
}

}  // namespace

void ArcGrouper::Group(const std::vector<Arc>& arcs, int polarity, GroupStats* stats) noexcept {
  try {
    Run(arcs, polarity, stats);
  } catch (...) {  // std::bad_alloc only: propose nothing
    groups_.clear();
    if (stats) *stats = GroupStats();
  }
}

void ArcGrouper::Run(const std::vector<Arc>& arcs, int polarity, GroupStats* stats) {
  const auto t0 = std::chrono::steady_clock::now();
  groups_.clear();
  pairs_.clear();
  order_.clear();
  for (int i = 0; i < static_cast<int>(arcs.size()); ++i)
    if (polarity == kAnyPolarity || arcs[i].polarity == polarity) order_.push_back(i);
  const int keep = std::min(static_cast<int>(order_.size()), params_.max_arcs);
  auto longer = [&arcs](int i, int j) {
    if (arcs[i].length_px != arcs[j].length_px) return arcs[i].length_px > arcs[j].length_px;
    return i < j;
  };
  std::partial_sort(order_.begin(), order_.begin() + keep, order_.end(), longer);
  const int max_groups = params_.max_groups;
  // Singles: every arc that turns enough, longest first.
  for (int r = 0; r < keep && static_cast<int>(groups_.size()) < max_groups; ++r) {
    const Arc& a = arcs[order_[r]];
    if (a.total_turn_rad >= params_.single_arc_min_turn_rad) {
      ArcGroup g;
      g.arc[0] = order_[r];
      g.count = 1;
      groups_.push_back(g);
    }
  }
  // Pairs among the longest arcs.
  const float tol = static_cast<float>(params_.chord_tolerance_px);
  const float dmax2 =
      static_cast<float>(params_.max_pair_distance_px * params_.max_pair_distance_px);
  for (int r = 0; r < keep; ++r) {
    const Arc& a = arcs[order_[r]];
    for (int s = r + 1; s < keep; ++s) {
      const Arc& b = arcs[order_[s]];
      if (a.polarity != b.polarity) continue;
      const float dx = a.middle.x - b.middle.x, dy = a.middle.y - b.middle.y;
      if (dx * dx + dy * dy > dmax2) continue;
      if (!OnInnerSide(a, b, tol) || !OnInnerSide(b, a, tol)) continue;
      ArcGroup g;
      g.arc[0] = order_[r];
      g.arc[1] = order_[s];
      g.count = 2;
      pairs_.push_back({a.length_px + b.length_px, g});
    }
  }
  const int room = max_groups - static_cast<int>(groups_.size());
  if (room > 0 && !pairs_.empty()) {
    const int np = std::min(room, static_cast<int>(pairs_.size()));
    std::partial_sort(pairs_.begin(), pairs_.begin() + np, pairs_.end(),
                      [](const std::pair<float, ArcGroup>& x, const std::pair<float, ArcGroup>& y) {
                        if (x.first != y.first) return x.first > y.first;
                        if (x.second.arc[0] != y.second.arc[0])
                          return x.second.arc[0] < y.second.arc[0];
                        return x.second.arc[1] < y.second.arc[1];
                      });
    for (int k = 0; k < np; ++k) groups_.push_back(pairs_[k].second);
  }
  if (stats) {
    stats->groups = static_cast<int>(groups_.size());
    stats->ms =
        std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - t0).count();
  }
}

}  // namespace deck
