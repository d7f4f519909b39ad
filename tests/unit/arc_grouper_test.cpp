// Grouping: pairs from one ellipse are proposed, inconsistent pairs are not, cost is bounded.
#include "deck/arcs/arc_grouper.hpp"

#include <gtest/gtest.h>

namespace deck {
namespace {

Arc MakeArc(const Ellipse& e, double t0, double t1, int polarity) {
  Arc a;
  a.begin = 0;
  a.end = 10;
  const auto p0 = e.PointAt(t0), pm = e.PointAt(0.5 * (t0 + t1)), p1 = e.PointAt(t1);
  a.first = {static_cast<float>(p0[0]), static_cast<float>(p0[1])};
  a.middle = {static_cast<float>(pm[0]), static_cast<float>(pm[1])};
  a.last = {static_cast<float>(p1[0]), static_cast<float>(p1[1])};
  a.length_px = static_cast<float>(std::abs(t1 - t0) * 0.5 * (e.a + e.b));
  a.total_turn_rad = static_cast<float>(std::abs(t1 - t0));
  a.polarity = polarity;
  return a;
}

bool HasPair(const ArcGrouper& g, int i, int j) {
  for (const ArcGroup& x : g.groups())
    if (x.count == 2 && ((x.arc[0] == i && x.arc[1] == j) || (x.arc[0] == j && x.arc[1] == i)))
      return true;
  return false;
}

TEST(ArcGrouper, PairsArcsOfOneEllipseOnly) {
  const Ellipse e{200, 150, 80, 50, 0.2};
  const Ellipse other{500, 150, 40, 40, 0};
  std::vector<Arc> arcs = {MakeArc(e, 0.1, 1.2, kDarkInside), MakeArc(e, 2.5, 3.8, kDarkInside),
                           MakeArc(e, 4.0, 5.0, kBrightInside),
                           MakeArc(other, 3.5, 4.5, kDarkInside)};
  ArcGrouper g;
  g.Group(arcs, kDarkInside);
  EXPECT_TRUE(HasPair(g, 0, 1));
  EXPECT_FALSE(HasPair(g, 0, 2));  // polarity filtered
  // Arc 3 lies outside the chord side of arc 0? Its bulge faces away: the chord test rejects.
  EXPECT_FALSE(HasPair(g, 1, 3));
}

TEST(ArcGrouper, BoundedOnClutter) {
  std::vector<Arc> arcs;
  for (int i = 0; i < 500; ++i) {
    const Ellipse e{100.0 + (i % 25) * 20, 100.0 + (i / 25) * 10, 30, 20, 0};
    arcs.push_back(MakeArc(e, 0.2 * (i % 7), 0.2 * (i % 7) + 1.3, kDarkInside));
  }
  GroupParams p;
  ArcGrouper g(p);
  GroupStats st;
  g.Group(arcs, kDarkInside, &st);
  EXPECT_LE(st.groups, p.max_groups);
}

TEST(GroupParams, Validation) {
  GroupParams p;
  std::string why;
  EXPECT_TRUE(p.IsValid(&why));
  p.max_arcs = 1;
  EXPECT_FALSE(p.IsValid(&why));
  EXPECT_NE(why.find("max_arcs"), std::string::npos);
}

}  // namespace
}  // namespace deck
