// Gimbal pitch law (Eq. 3): sign, offset, saturation, invalid input.
#include "deck/servo/gimbal.hpp"

#include <gtest/gtest.h>

#include <cmath>

namespace {

const deck::CameraIntrinsics kK{400.0, 400.0, 320.0, 180.0, 640, 360};

TEST(Gimbal, DeckBelowDesiredPitchesDown) {
  deck::GimbalParams p;
  deck::GimbalController g(p, kK);
  const deck::GimbalCommand c = g.Compute({320, 220, 30, 30, 0}, -1.0, 0.1);
  ASSERT_TRUE(c.ok);
  EXPECT_NEAR(c.pitch_rate_rad_s, -p.k_1_s * 40.0 / 400.0, 1e-12);
  EXPECT_NEAR(c.pitch_setpoint_rad, -1.0 + 0.1 * c.pitch_rate_rad_s, 1e-12);
  const deck::GimbalCommand up = g.Compute({320, 140, 30, 30, 0}, -1.0, 0.1);
  EXPECT_GT(up.pitch_rate_rad_s, 0.0);
  const deck::GimbalCommand centred = g.Compute({500, 180, 30, 30, 0}, -1.0, 0.1);
  EXPECT_EQ(centred.pitch_rate_rad_s, 0.0);  // horizontal error: pitch cannot help
}

TEST(Gimbal, DesiredCentreOffset) {
  deck::GimbalParams p;
  p.desired_offset_y_px = 50;
  deck::GimbalController g(p, kK);
  EXPECT_EQ(g.desired_v_px(), 230.0);
  EXPECT_NEAR(g.Compute({320, 230, 30, 30, 0}, -1.0, 0.1).pitch_rate_rad_s, 0.0, 1e-15);
  g.SetDesiredCenterPx(320, 100);
  EXPECT_LT(g.Compute({320, 230, 30, 30, 0}, -1.0, 0.1).pitch_rate_rad_s, 0.0);
}

TEST(Gimbal, PaperNormLaw) {
  deck::GimbalParams p;
  p.law = deck::GimbalLaw::kPaperNorm;
  deck::GimbalController g(p, kK);
  const deck::GimbalCommand c = g.Compute({320 + 30, 180 + 40, 30, 30, 0}, -1.0, 0.1);
  EXPECT_NEAR(c.pitch_rate_rad_s, -p.k_1_s * 50.0 / 400.0, 1e-12);
}

TEST(Gimbal, SaturatesRateAndRange) {
  deck::GimbalParams p;
  p.max_pitch_rate_rad_s = 0.5;
  deck::GimbalController g(p, kK);
  deck::GimbalCommand c = g.Compute({320, 359, 30, 30, 0}, -1.0, 0.1);
  EXPECT_EQ(c.pitch_rate_rad_s, -0.5);
  EXPECT_TRUE(c.saturated);
  c = g.Compute({320, 359, 30, 30, 0}, p.min_pitch_rad, 0.1);
  EXPECT_EQ(c.pitch_setpoint_rad, p.min_pitch_rad);
}

TEST(Gimbal, InvalidInputHolds) {
  deck::GimbalController g(deck::GimbalParams{}, kK);
  EXPECT_FALSE(g.Compute({320, 180, 0, 30, 0}, -1.0, 0.1).ok);
  EXPECT_FALSE(g.Compute({320, 180, 30, 30, 0}, NAN, 0.1).ok);
  const deck::GimbalCommand c = g.Compute({320, 180, 30, 30, 0}, -1.0, 0.0);
  EXPECT_FALSE(c.ok);
  EXPECT_EQ(c.pitch_setpoint_rad, -1.0);
  EXPECT_EQ(c.pitch_rate_rad_s, 0.0);
}

TEST(Gimbal, ParamsNameTheField) {
  deck::GimbalParams p;
  std::string why;
  EXPECT_TRUE(p.IsValid(&why));
  p.min_pitch_rad = 1.0;
  EXPECT_FALSE(p.IsValid(&why));
  EXPECT_NE(why.find("min_pitch_rad"), std::string::npos);
  p = deck::GimbalParams{};
  p.k_1_s = 0;
  EXPECT_FALSE(p.IsValid(&why));
  EXPECT_NE(why.find("k_1_s"), std::string::npos);
}

}  // namespace
