#include "deck/track/ellipse_filter.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <random>

namespace deck {
namespace {

constexpr double kPi = 3.14159265358979323846;

TEST(EllipseFilterParams, DefaultsValidAndBadFieldNamed) {
  std::string why;
  EXPECT_TRUE(EllipseFilterParams().IsValid(&why)) << why;
  EllipseFilterParams p;
  p.center_sigma_px = 0.0;
  EXPECT_FALSE(p.IsValid(&why));
  EXPECT_NE(why.find("center_sigma_px"), std::string::npos);
  p = EllipseFilterParams();
  p.max_dt_s = std::nan("");
  EXPECT_FALSE(p.IsValid(&why));
  EXPECT_NE(why.find("max_dt_s"), std::string::npos);
}

// A deck moving at constant velocity, measured with noise: after warming up the one-step
// prediction is close to the true next ellipse, and the rate estimate to the true rate.
TEST(EllipseFilter, PredictsConstantVelocityTrack) {
  EllipseFilterParams fp;  // the track really is constant-velocity: little process noise
  fp.center_accel_px_s2 = 20.0;
  fp.axis_accel_px_s2 = 20.0;
  fp.angle_accel_rad_s2 = 0.5;
  fp.center_sigma_px = 1.0;
  fp.axis_sigma_px = 1.0;
  EllipseFilter f(fp);
  std::mt19937 rng(3);
  std::normal_distribution<double> n(0.0, 1.0);
  const double dt = 1.0 / 30.0, vx = 120.0, vy = -60.0, va = 15.0;
  auto truth = [&](int k) {
    const double t = k * dt;
    return Ellipse{100 + vx * t, 250 + vy * t, 60 + va * t, 40 + 0.5 * va * t, 0.3};
  };
  for (int k = 0; k < 60; ++k) {
    Ellipse z = truth(k);
    z.cx += n(rng);
    z.cy += n(rng);
    z.a += n(rng);
    z.b += n(rng);
    z.theta_rad += 0.01 * n(rng);
    if (k == 0) {
      f.Init(0.0, z);
    } else {
      f.Predict(k * dt);
      f.Correct(z);
    }
  }
  f.Predict(60 * dt);
  const Ellipse p = f.ellipse();
  const Ellipse t = truth(60).Canonical();
  EXPECT_NEAR(p.cx, t.cx, 2.0);
  EXPECT_NEAR(p.cy, t.cy, 2.0);
  EXPECT_NEAR(p.a, t.a, 2.0);
  EXPECT_NEAR(p.b, t.b, 2.0);
  EXPECT_NEAR(f.center_rate_px_s()[0], vx, 25.0);
  EXPECT_NEAR(f.center_rate_px_s()[1], vy, 25.0);
  // A plausible next measurement passes a 0.999 gate; a jump of 40 px does not.
  EXPECT_LT(f.MahalanobisSq(t), 20.5);
  Ellipse far = t;
  far.cx += 40.0;
  EXPECT_GT(f.MahalanobisSq(far), 20.5);
}

// The same ellipse measured as (b, a, theta + pi/2) or theta + pi is the same measurement.
TEST(EllipseFilter, AxisSymmetryAndAngleWrap) {
  EllipseFilter f;
  const Ellipse e{200, 150, 50, 30, 3.10};  // near the pi wrap
  f.Init(0.0, e);
  f.Predict(0.1);
  const Ellipse swapped{200, 150, 30, 50, 3.10 + kPi / 2};
  const Ellipse wrapped{200, 150, 50, 30, 3.10 - kPi};
  EXPECT_LT(f.MahalanobisSq(swapped), 1e-6);
  EXPECT_LT(f.MahalanobisSq(wrapped), 1e-6);
  // Across the wrap: a measured angle of 0.02 rad is 0.06 rad away from 3.10 - pi + ...
  const Ellipse across{200, 150, 50, 30, 0.02};
  EXPECT_LT(f.MahalanobisSq(across), 5.0);
  f.Correct(across);
  const Ellipse out = f.ellipse();
  // Canonical angle lies on one side of the wrap or the other, close to both inputs.
  const double d = std::fabs(std::remainder(out.theta_rad - 0.0, kPi));
  EXPECT_LT(d, 0.06);
  EXPECT_NEAR(out.a, 50, 0.5);
  EXPECT_NEAR(out.b, 30, 0.5);
}

TEST(EllipseFilter, CovarianceGrowsWhileCoasting) {
  EllipseFilter f;
  f.Init(0.0, Ellipse{100, 100, 40, 30, 0.5});
  double last = f.covariance()[0];
  for (int k = 1; k <= 5; ++k) {
    f.Predict(k * 0.1);
    const double v = f.covariance()[0];
    EXPECT_GT(v, last);
    last = v;
  }
}

TEST(EllipseFilter, Deterministic) {
  auto run = []() {
    EllipseFilter f;
    f.Init(0.0, Ellipse{10, 20, 30, 20, 0.1});
    for (int k = 1; k < 20; ++k) {
      f.Predict(k * 0.05);
      f.Correct(Ellipse{10.0 + k, 20.0 - 0.5 * k, 30.0 + 0.1 * k, 20, 0.1 + 0.01 * k});
    }
    return f.ellipse();
  };
  const Ellipse a = run(), b = run();
  EXPECT_EQ(a.cx, b.cx);
  EXPECT_EQ(a.cy, b.cy);
  EXPECT_EQ(a.a, b.a);
  EXPECT_EQ(a.b, b.b);
  EXPECT_EQ(a.theta_rad, b.theta_rad);
}

}  // namespace
}  // namespace deck
