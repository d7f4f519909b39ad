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

// Centre-only update: the 2x2 Kalman gain on the centre is P / (P + r^2) per axis (the
// centre's prior covariance is diagonal right after Init), the axes do not move (no
// correlation yet), and the centre's variance shrinks to P r^2 / (P + r^2).
TEST(EllipseFilter, CenterOnlyUpdateMatchesTheScalarKalmanGain) {
  EllipseFilter f;
  f.Init(0.0, Ellipse{300, 200, 60, 40, 0.3});
  const EllipseCovariance before = f.covariance();
  const double p = before[0], r = 3.0;
  ASSERT_GT(p, 0.0);
  const double d2 = f.CenterMahalanobisSq(310, 196, r);
  EXPECT_NEAR(d2, (100.0 + 16.0) / (p + r * r), 1e-9);
  f.CorrectCenter(310, 196, r);
  const Ellipse e = f.ellipse_raw();
  const double k = p / (p + r * r);
  EXPECT_NEAR(e.cx, 300 + 10 * k, 1e-9);
  EXPECT_NEAR(e.cy, 200 - 4 * k, 1e-9);
  EXPECT_NEAR(e.a, 60, 1e-9);
  EXPECT_NEAR(e.b, 40, 1e-9);
  const EllipseCovariance after = f.covariance();
  EXPECT_NEAR(after[0], p * r * r / (p + r * r), 1e-9);
  EXPECT_NEAR(after[12], before[12], 1e-9);  // a's variance untouched
  // Bad inputs change nothing and gate out.
  f.CorrectCenter(std::nan(""), 0, 1);
  f.CorrectCenter(0, 0, 0.0);
  EXPECT_EQ(f.ellipse_raw().cx, e.cx);
  EXPECT_GT(f.CenterMahalanobisSq(0, 0, -1), 1e100);
}

// After a track builds velocity, a centre update also corrects the centre rate.
TEST(EllipseFilter, CenterUpdatesMoveTheRate) {
  EllipseFilter f;
  f.Init(0.0, Ellipse{100, 100, 50, 30, 0.0});
  for (int k = 1; k <= 10; ++k) {
    f.Predict(0.1 * k);
    f.Correct(Ellipse{100.0 + 5 * k, 100, 50, 30, 0.0});
  }
  const double v0 = f.center_rate_px_s()[0];
  EXPECT_NEAR(v0, 50.0, 5.0);
  for (int k = 11; k <= 20; ++k) {  // ring out of view, the cross says it stopped
    f.Predict(0.1 * k);
    f.CorrectCenter(150.0, 100.0, 1.0);
  }
  EXPECT_LT(std::abs(f.center_rate_px_s()[0]), 0.3 * v0);
  EXPECT_NEAR(f.ellipse().cx, 150.0, 3.0);
}

// Scaling the measurement noise up makes the same innovation less surprising and the update
// smaller; factors below 1 or not finite count as 1.
TEST(EllipseFilter, MeasurementNoiseScaleWeakensTheUpdate) {
  const Ellipse start{300, 200, 60, 40, 0.3}, meas{306, 204, 70, 44, 0.35};
  EllipseFilter nominal, cut, clamped;
  for (EllipseFilter* f : {&nominal, &cut, &clamped}) {
    f->Init(0.0, start);
    f->Predict(0.1);
  }
  MeasurementNoiseScale k;
  k.center = k.axes = k.angle = 4.0;
  MeasurementNoiseScale below;
  below.center = 0.1;
  below.axes = std::nan("");
  EXPECT_LT(cut.MahalanobisSq(meas, k), nominal.MahalanobisSq(meas));
  EXPECT_DOUBLE_EQ(clamped.MahalanobisSq(meas, below), nominal.MahalanobisSq(meas));
  nominal.Correct(meas);
  cut.Correct(meas, k);
  clamped.Correct(meas, below);
  EXPECT_LT(std::abs(cut.ellipse_raw().cx - start.cx),
            std::abs(nominal.ellipse_raw().cx - start.cx));
  EXPECT_LT(std::abs(cut.ellipse_raw().a - start.a), std::abs(nominal.ellipse_raw().a - start.a));
  EXPECT_DOUBLE_EQ(clamped.ellipse_raw().cx, nominal.ellipse_raw().cx);
}

}  // namespace
}  // namespace deck
