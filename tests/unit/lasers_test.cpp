// Passing-vehicle detector (Algorithm 1) on synthetic laser traces.
#include "deck/mission/lasers.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <functional>
#include <random>

namespace {

constexpr double kRate = 50.0;  // Hz

// Ground 4 m below; the two side beams are 30 deg off nadir, so they read 4 / cos(30 deg).
struct Trace {
  double ground_m = 4.0;
  double noise_m = 0.03;
  double dropout_prob = 0.0;
  unsigned seed = 1;
  // Surface height under laser i at time t (0 = ground level), m.
  std::function<double(int, double)> surface = [](int, double) { return 0.0; };
  std::function<double(double)> ground_offset = [](double) { return 0.0; };
};

// Runs the detector over [0, T) and returns the first event (or an empty one).
deck::LaserEvent RunTrace(const Trace& tr, double T, const deck::LaserParams& p = {}) {
  deck::PassingVehicleDetector det(p);
  std::mt19937 rng(tr.seed);
  std::normal_distribution<double> N(0.0, tr.noise_m);
  std::uniform_real_distribution<double> U(0.0, 1.0);
  const double kCos30 = std::cos(30.0 * 3.14159265358979 / 180.0);
  const double bad[] = {NAN, 0.0, INFINITY, 150.0, -1.0};
  for (int k = 0; k < static_cast<int>(T * kRate); ++k) {
    const double t = k / kRate;
    deck::LaserReading r;
    r.t_s = t;
    for (int i = 0; i < deck::kNumLasers; ++i) {
      const double h = tr.ground_m + tr.ground_offset(t) - tr.surface(i, t);
      r.range_m[i] = (i == deck::kNadirLaser ? h : h / kCos30) + N(rng);
      if (U(rng) < tr.dropout_prob) r.range_m[i] = bad[k % 5];
    }
    const deck::LaserEvent ev = det.Update(r);
    if (ev.triggered) return ev;
  }
  return {};
}

// A 1.5 m high vehicle under laser `which` during [t0, t0 + dur).
std::function<double(int, double)> Vehicle(int which, double t0, double dur) {
  return [=](int i, double t) { return (i == which && t >= t0 && t < t0 + dur) ? 1.5 : 0.0; };
}

TEST(Lasers, VehicleUnderNadirTriggersPromptly) {
  Trace tr;
  tr.surface = Vehicle(deck::kNadirLaser, 5.0, 0.5);
  const deck::LaserEvent ev = RunTrace(tr, 10.0);
  ASSERT_TRUE(ev.triggered);
  EXPECT_EQ(ev.laser, deck::kNadirLaser);
  EXPECT_GE(ev.t_s, 5.0);
  EXPECT_LE(ev.t_s, 5.0 + 2.0 / kRate + 1e-9);  // confirm_samples = 2
  EXPECT_NEAR(ev.drop_m, 1.5, 0.2);
}

TEST(Lasers, NoiseAloneNeverTriggers) {
  for (unsigned seed = 1; seed <= 5; ++seed) {
    Trace tr;
    tr.noise_m = 0.1;
    tr.seed = seed;
    EXPECT_FALSE(RunTrace(tr, 60.0).triggered) << seed;
  }
}

TEST(Lasers, DropoutsAndOutOfRangeReadingsAreIgnored) {
  Trace tr;
  tr.dropout_prob = 0.2;  // NaN, 0, inf, beyond max range, negative
  EXPECT_FALSE(RunTrace(tr, 60.0).triggered);
  tr.surface = Vehicle(deck::kNadirLaser, 5.0, 0.5);
  const deck::LaserEvent ev = RunTrace(tr, 10.0);
  ASSERT_TRUE(ev.triggered);
  EXPECT_NEAR(ev.t_s, 5.0, 0.2);
}

TEST(Lasers, SlowTerrainChangesDoNotTrigger) {
  Trace tr;
  // The ground rises by 2 m over 10 s (a slope under a hovering UAV that drifts), then
  // falls back, then a 0.5 m kerb-like step (less than the threshold).
  tr.ground_offset = [](double t) {
    if (t < 10) return -0.2 * t;
    if (t < 20) return -2.0 + 0.2 * (t - 10);
    return t < 25 ? 0.0 : -0.5;
  };
  EXPECT_FALSE(RunTrace(tr, 30.0).triggered);
}

TEST(Lasers, VehicleMissedByOneLaserIsSeenByAnother) {
  Trace tr;
  tr.surface = Vehicle(0, 3.0, 0.4);  // only the left beam hits the vehicle
  const deck::LaserEvent ev = RunTrace(tr, 6.0);
  ASSERT_TRUE(ev.triggered);
  EXPECT_EQ(ev.laser, 0);
  tr.surface = Vehicle(2, 3.0, 0.4);
  EXPECT_EQ(RunTrace(tr, 6.0).laser, 2);
}

TEST(Lasers, SingleSampleSpikeNeedsConfirmation) {
  Trace tr;
  tr.noise_m = 0.0;
  tr.surface = Vehicle(deck::kNadirLaser, 2.0, 1.0 / kRate);  // one low sample
  EXPECT_FALSE(RunTrace(tr, 4.0).triggered);
  deck::LaserParams p;
  p.confirm_samples = 1;  // Algorithm 1 as printed: one sample is enough
  EXPECT_TRUE(RunTrace(tr, 4.0, p).triggered);
}

TEST(Lasers, DropMustHappenWithinTheWindow) {
  // A 1.5 m drop spread over 2 s is a slope, not a vehicle edge.
  Trace tr;
  tr.noise_m = 0.0;
  tr.ground_offset = [](double t) { return t < 2 ? 0.0 : (t < 4 ? -0.75 * (t - 2) : -1.5); };
  EXPECT_FALSE(RunTrace(tr, 6.0).triggered);
}

TEST(Lasers, LatchesUntilResetAndRejectsBadTime) {
  deck::PassingVehicleDetector det(deck::LaserParams{});
  auto feed = [&det](double t, double r) {
    return det.Update(deck::LaserReading{t, {NAN, r, NAN}});
  };
  feed(0.00, 4.0);
  feed(0.02, 4.0);
  EXPECT_FALSE(feed(0.04, 2.5).triggered);
  EXPECT_TRUE(feed(0.06, 2.5).triggered);
  EXPECT_TRUE(feed(0.08, 4.0).triggered);  // latched
  det.Reset();
  EXPECT_FALSE(det.last().triggered);
  feed(1.00, 4.0);
  EXPECT_FALSE(feed(0.50, 2.0).triggered);  // time went backwards: ignored
  EXPECT_FALSE(feed(NAN, 2.0).triggered);
  EXPECT_EQ(feed(1.02, 4.0).valid_mask, 1 << deck::kNadirLaser);
}

TEST(Lasers, ParamsNameTheField) {
  deck::LaserParams p;
  std::string why;
  EXPECT_TRUE(p.IsValid(&why));
  p.drop_threshold_m = 0;
  EXPECT_FALSE(p.IsValid(&why));
  EXPECT_NE(why.find("drop_threshold_m"), std::string::npos);
  p = deck::LaserParams{};
  p.min_range_m = 200;
  EXPECT_FALSE(p.IsValid(&why));
  EXPECT_NE(why.find("min_range_m"), std::string::npos);
  p = deck::LaserParams{};
  p.confirm_samples = 0;
  EXPECT_FALSE(p.IsValid(&why));
  EXPECT_NE(why.find("confirm_samples"), std::string::npos);
}

}  // namespace
