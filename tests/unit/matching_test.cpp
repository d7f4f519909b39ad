#include "deck/eval/matching.hpp"

#include <gtest/gtest.h>

namespace deck {
namespace {

const AnnotatedEllipse kTruth{300, 200, 80, 100, 30};

TEST(Matching, ExactDetectionMatches) {
  const MatchResult m = MatchEllipses(kTruth, kTruth);
  EXPECT_TRUE(m.match);
  EXPECT_DOUBLE_EQ(m.center_error_px, 0);
  EXPECT_DOUBLE_EQ(m.axis_error_pct, 0);
}

TEST(Matching, CentreToleranceIsTenPercentOfTheMinorAxis) {
  // min(W, H) = 80 -> 8 px.
  EXPECT_TRUE(MatchEllipses({308, 200, 80, 100, 30}, kTruth).match);
  EXPECT_FALSE(MatchEllipses({308.01, 200, 80, 100, 30}, kTruth).match);
  EXPECT_TRUE(MatchEllipses({300 + 4.79, 200 + 6.39, 80, 100, 30}, kTruth).match);  // 7.98 px
  EXPECT_FALSE(MatchEllipses({300 + 4.9, 200 + 6.4, 80, 100, 30}, kTruth).match);
}

TEST(Matching, AxisToleranceIsTenPercentOfEachAxis) {
  EXPECT_TRUE(MatchEllipses({300, 200, 88, 100, 30}, kTruth).match);
  EXPECT_TRUE(MatchEllipses({300, 200, 72, 100, 30}, kTruth).match);
  EXPECT_FALSE(MatchEllipses({300, 200, 88.1, 100, 30}, kTruth).match);
  EXPECT_TRUE(MatchEllipses({300, 200, 80, 110, 30}, kTruth).match);
  EXPECT_FALSE(MatchEllipses({300, 200, 80, 110.1, 30}, kTruth).match);
  EXPECT_FALSE(MatchEllipses({300, 200, 80, 89.9, 30}, kTruth).match);
}

TEST(Matching, AxisOrderOfTheDetectionDoesNotMatter) {
  // Same ellipse given with width > height and the angle turned by 90 degrees.
  const MatchResult m = MatchEllipses({300, 200, 100, 80, 120}, kTruth);
  EXPECT_TRUE(m.match);
  EXPECT_NEAR(m.axis_error_pct, 0, 1e-12);
  // And a truth given the other way round.
  EXPECT_TRUE(MatchEllipses(kTruth, {300, 200, 100, 80, -60}).match);
}

TEST(Matching, AngleIsNotPartOfTheRule) {
  EXPECT_TRUE(MatchEllipses({300, 200, 80, 100, 75}, kTruth).match);
}

TEST(Matching, WrongSizeFailsEvenWithTheRightCentre) {
  EXPECT_FALSE(MatchEllipses({300, 200, 40, 50, 30}, kTruth).match);  // inner ring size
  EXPECT_FALSE(MatchEllipses({300, 200, 65, 81, 30}, kTruth).match);  // ring inner edge ~0.81
}

TEST(Matching, DegenerateTruthNeverMatches) {
  EXPECT_FALSE(MatchEllipses(kTruth, {300, 200, 0, 0, 0}).match);
}

}  // namespace
}  // namespace deck
