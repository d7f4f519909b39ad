// Gating and inverse-variance fusion of deck-centre measurements (libdeck/src/track).
#include "track/fusion_center.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <limits>

namespace deck::track_internal {
namespace {

TEST(FusionCenter, InverseVarianceWeightsAndStd) {
  const CenterMeasurement m[2] = {{true, 100.0, 50.0, 1.0}, {true, 102.0, 52.0, 2.0}};
  FusedCenter f;
  ASSERT_TRUE(FuseCenters(m, 2, 3.0, &f));
  // Weights 1 and 1/4: (100 + 102/4) / 1.25 = 100.4.
  EXPECT_NEAR(f.x_px, 100.4, 1e-12);
  EXPECT_NEAR(f.y_px, 50.4, 1e-12);
  EXPECT_NEAR(f.std_px, 1.0 / std::sqrt(1.25), 1e-12);
  EXPECT_EQ(f.used, 3u);
  EXPECT_EQ(f.rejected, 0u);
  EXPECT_EQ(f.best, 0);
}

TEST(FusionCenter, NothingAvailableOrUnusable) {
  FusedCenter f;
  EXPECT_FALSE(FuseCenters(nullptr, 0, 3.0, &f));
  const CenterMeasurement m[3] = {
      {false, 1, 1, 1}, {true, 2, 2, 0.0}, {true, std::numeric_limits<double>::quiet_NaN(), 2, 1}};
  EXPECT_FALSE(FuseCenters(m, 3, 3.0, &f));
  EXPECT_FALSE(f.found);
  EXPECT_EQ(f.used, 0u);
}

TEST(FusionCenter, OutlierRejectedAgainstTheMostCertain) {
  // Two disagreeing sources: the more certain one is the reference.
  const CenterMeasurement two[2] = {{true, 100, 100, 0.5}, {true, 130, 100, 2.0}};
  FusedCenter f;
  ASSERT_TRUE(FuseCenters(two, 2, 3.0, &f));
  EXPECT_EQ(f.used, 1u);
  EXPECT_EQ(f.rejected, 2u);
  EXPECT_DOUBLE_EQ(f.x_px, 100);
  // Within the gate (3 * sqrt(0.25 + 4) = 6.2 px): both used.
  const CenterMeasurement near[2] = {{true, 100, 100, 0.5}, {true, 106, 100, 2.0}};
  ASSERT_TRUE(FuseCenters(near, 2, 3.0, &f));
  EXPECT_EQ(f.used, 3u);
}

TEST(FusionCenter, MajorityBeatsAConfidentOutlier) {
  // A wrong but confident source against two agreeing ones: the agreeing pair wins.
  const CenterMeasurement m[3] = {{true, 40, 40, 0.1}, {true, 10, 10, 1.0}, {true, 10.5, 10, 1.5}};
  FusedCenter f;
  ASSERT_TRUE(FuseCenters(m, 3, 3.0, &f));
  EXPECT_EQ(f.rejected, 1u);
  EXPECT_EQ(f.used, 6u);
  EXPECT_EQ(f.best, 1);
  EXPECT_NEAR(f.x_px, (10 / 1.0 + 10.5 / 2.25) / (1 + 1 / 2.25), 1e-12);
}

TEST(FusionCenter, Deterministic) {
  const CenterMeasurement m[4] = {
      {false, 0, 0, 1}, {true, 5, 6, 0.3}, {true, 5.2, 6.1, 1.0}, {true, 4.9, 5.8, 0.7}};
  FusedCenter a, b;
  ASSERT_TRUE(FuseCenters(m, 4, 3.0, &a));
  ASSERT_TRUE(FuseCenters(m, 4, 3.0, &b));
  EXPECT_EQ(a.x_px, b.x_px);
  EXPECT_EQ(a.y_px, b.y_px);
  EXPECT_EQ(a.used, 14u);
}

}  // namespace
}  // namespace deck::track_internal
