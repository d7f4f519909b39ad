// The world: Dryden turbulence statistics against the specified spectra, the MIL-F-8785C
// scales, gusts, the truck's driver events and its pose.
#include "deck/sim/world.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <random>
#include <string>
#include <vector>

namespace {

using deck::sim::DrydenFilter;
using deck::sim::DrydenScales;

// Autocorrelation (normalised by the variance) of x at lag k.
double Acf(const std::vector<double>& x, double mean, double var, int k) {
  double s = 0.0;
  const size_t n = x.size() - static_cast<size_t>(k);
  for (size_t i = 0; i < n; ++i) s += (x[i] - mean) * (x[i + static_cast<size_t>(k)] - mean);
  return s / static_cast<double>(n) / var;
}

// Least-squares scale length of an empirical ACF against the model rho(xi / L).
template <class Rho>
double FitLength(const std::vector<double>& x, double dxi, double L0, Rho rho) {
  double mean = 0.0;
  for (double v : x) mean += v;
  mean /= static_cast<double>(x.size());
  double var = 0.0;
  for (double v : x) var += (v - mean) * (v - mean);
  var /= static_cast<double>(x.size());
  const int kmax = static_cast<int>(2.0 * L0 / dxi);
  const int stride = std::max(1, kmax / 40);
  std::vector<std::pair<double, double>> pts;
  for (int k = 0; k <= kmax; k += stride) pts.emplace_back(k * dxi, Acf(x, mean, var, k));
  double best = L0, best_cost = 1e300;
  for (double L = 0.5 * L0; L <= 2.0 * L0; L *= 1.002) {
    double c = 0.0;
    for (const auto& p : pts) c += std::pow(p.second - rho(p.first / L), 2);
    if (c < best_cost) best_cost = c, best = L;
  }
  return best;
}

TEST(Dryden, LowAltitudeScalesFollowMilF8785C) {
  // h = 20 ft: L_w = 20 ft, L_u = 20 / (0.177 + 0.01646)^1.2 ft, sigma_w = 0.1 W20.
  const DrydenScales s = deck::sim::LowAltitudeDryden(20 * 0.3048, deck::sim::kW20ModerateMps);
  EXPECT_NEAR(s.L_w_m, 20 * 0.3048, 1e-9);
  EXPECT_NEAR(s.L_u_m, 20.0 / std::pow(0.19346, 1.2) * 0.3048, 1e-6);
  EXPECT_DOUBLE_EQ(s.L_u_m, s.L_v_m);
  EXPECT_NEAR(s.sigma_w_m_s, 0.1 * 30 * 0.514444, 1e-9);
  EXPECT_NEAR(s.sigma_u_m_s, s.sigma_w_m_s / std::pow(0.19346, 0.4), 1e-9);
  EXPECT_DOUBLE_EQ(deck::sim::W20Of(deck::sim::Turbulence::kOff), 0.0);
}

// Over a long run at constant airspeed, each component's variance and scale length are
// within 10% of the specified spectra (u: exp(-xi/L); v, w: (1 - xi/2L) exp(-xi/L)).
TEST(Dryden, VarianceAndCorrelationLengthMatchTheSpectra) {
  DrydenScales s;
  s.sigma_u_m_s = 2.0, s.sigma_v_m_s = 1.5, s.sigma_w_m_s = 0.8;
  s.L_u_m = 30.0, s.L_v_m = 30.0, s.L_w_m = 6.0;
  const double V = 10.0, dt = 0.02;
  const int n = 1'000'000;  // 20000 s, ~6700 u-correlation times
  std::mt19937_64 eng(12345);
  std::normal_distribution<double> N(0.0, 1.0);
  DrydenFilter f;
  std::vector<double> u(n), v(n), w(n);
  for (int i = 0; i < n; ++i) {
    std::array<double, DrydenFilter::kNormalsPerStep> z{};
    for (double& x : z) x = N(eng);
    const Eigen::Vector3d g = f.Step(s, V, dt, z);
    u[static_cast<size_t>(i)] = g[0], v[static_cast<size_t>(i)] = g[1],
    w[static_cast<size_t>(i)] = g[2];
  }
  auto var_of = [](const std::vector<double>& x) {
    double m = 0.0, q = 0.0;
    for (double e : x) m += e;
    m /= static_cast<double>(x.size());
    for (double e : x) q += (e - m) * (e - m);
    return q / static_cast<double>(x.size());
  };
  EXPECT_NEAR(var_of(u) / (s.sigma_u_m_s * s.sigma_u_m_s), 1.0, 0.10);
  EXPECT_NEAR(var_of(v) / (s.sigma_v_m_s * s.sigma_v_m_s), 1.0, 0.10);
  EXPECT_NEAR(var_of(w) / (s.sigma_w_m_s * s.sigma_w_m_s), 1.0, 0.10);
  const double dxi = V * dt;
  auto rho_u = [](double r) { return std::exp(-r); };
  auto rho_v = [](double r) { return (1.0 - 0.5 * r) * std::exp(-r); };
  EXPECT_NEAR(FitLength(u, dxi, s.L_u_m, rho_u) / s.L_u_m, 1.0, 0.10);
  EXPECT_NEAR(FitLength(v, dxi, s.L_v_m, rho_v) / s.L_v_m, 1.0, 0.10);
  EXPECT_NEAR(FitLength(w, dxi, s.L_w_m, rho_v) / s.L_w_m, 1.0, 0.10);
}

// The exact discretisation: the statistics do not depend on the step.
TEST(Dryden, StatisticsIndependentOfTheStep) {
  DrydenScales s;
  s.sigma_u_m_s = s.sigma_v_m_s = s.sigma_w_m_s = 1.0;
  s.L_u_m = s.L_v_m = s.L_w_m = 5.0;
  for (double dt : {0.001, 0.05}) {
    std::mt19937_64 eng(7);
    std::normal_distribution<double> N(0.0, 1.0);
    DrydenFilter f;
    double q = 0.0;
    const int n = 400000;
    for (int i = 0; i < n; ++i) {
      std::array<double, DrydenFilter::kNormalsPerStep> z{};
      for (double& x : z) x = N(eng);
      q += std::pow(f.Step(s, 5.0 * 0.05 / dt, dt, z)[1], 2);  // same distance per step
    }
    EXPECT_NEAR(q / n, 1.0, 0.08) << "dt " << dt;
  }
}

TEST(Gust, OneMinusCosineShape) {
  deck::sim::Gust g;
  g.t_start_s = 2.0;
  g.length_s = 2.0;
  g.peak_w_m_s = {3.0, 0.0, 0.0};
  EXPECT_EQ(g.At(1.9).norm(), 0.0);
  EXPECT_NEAR(g.At(3.0).x(), 3.0, 1e-12);
  EXPECT_NEAR(g.At(2.5).x(), 1.5, 1e-12);
  EXPECT_EQ(g.At(4.1).norm(), 0.0);
}

TEST(WindDraw, MeanWithinTheDocumentedRange) {
  deck::sim::WindParams p;
  p.mean_m_s = 5.0;
  std::mt19937_64 eng(3);
  std::uniform_real_distribution<double> U(0.0, 1.0);
  for (int i = 0; i < 100; ++i) {
    const deck::sim::WindDraw w = deck::sim::DrawWind(
        p, 30.0, [&] { return U(eng); }, true);
    EXPECT_GE(w.speed_m_s, 4.0 - 1e-12);
    EXPECT_LE(w.speed_m_s, 6.0 + 1e-12);
    EXPECT_NEAR(w.mean_w_m_s.norm(), w.speed_m_s, 1e-12);
    EXPECT_TRUE(w.gusts.empty());
  }
  p.gusts = true;
  p.gust_rate_per_s = 1.0;
  const deck::sim::WindDraw w = deck::sim::DrawWind(
      p, 100.0, [&] { return U(eng); }, true);
  EXPECT_GT(w.gusts.size(), 60u);
  EXPECT_LT(w.gusts.size(), 140u);
}

TEST(TruckEvents, SpeedProfileAndBounds) {
  deck::sim::TruckEvent e;
  e.kind = deck::sim::TruckEventKind::kBrake;
  e.t_start_s = 1.0;
  e.accel_m_s2 = 2.0;
  e.speed_change_m_s = -3.0;
  e.hold_s = 1.0;
  EXPECT_DOUBLE_EQ(e.SpeedOffset(0.5), 0.0);
  EXPECT_NEAR(e.SpeedOffset(1.5), -1.0, 1e-12);
  EXPECT_NEAR(e.SpeedOffset(3.0), -3.0, 1e-12);  // ramp 1.5 s, hold until 3.5 s
  EXPECT_NEAR(e.SpeedOffset(4.0), -2.0, 1e-12);
  EXPECT_DOUBLE_EQ(e.SpeedOffset(6.0), 0.0);
  deck::sim::TruckParams tp;
  tp.speed_kmh = 50.0;
  tp.events.enabled = true;
  tp.events.events_per_run = 10;
  std::string why;
  ASSERT_TRUE(tp.IsValid(&why)) << why;
  std::mt19937_64 eng(5);
  std::uniform_real_distribution<double> U(0.0, 1.0);
  const auto events = deck::sim::DrawTruckEvents(
      tp, [&] { return U(eng); }, true);
  ASSERT_EQ(events.size(), 10u);
  for (const auto& ev : events) {
    EXPECT_LE(ev.accel_m_s2, 3.0);
    EXPECT_GE(ev.t_start_s, tp.events.window_start_s);
    EXPECT_LE(ev.t_start_s, tp.events.window_end_s);
    if (ev.kind == deck::sim::TruckEventKind::kBrake) {
      EXPECT_LT(ev.speed_change_m_s, 0.0);
    }
    if (ev.kind == deck::sim::TruckEventKind::kLaneChange) {
      EXPECT_DOUBLE_EQ(std::abs(ev.lateral_m), tp.events.lane_change_m);
    }
  }
  tp.events.max_accel_m_s2 = 4.0;  // beyond the 3 m/s^2
  EXPECT_FALSE(tp.IsValid(&why));
  EXPECT_NE(why.find("max_accel_m_s2"), std::string::npos) << why;
}

// A lane change moves the truck sideways by its amount, with the heading turned along.
TEST(Truck, LaneChangeMovesAndTurnsTheTruck) {
  deck::sim::TruckParams tp;
  deck::sim::TruckEvent lc;
  lc.kind = deck::sim::TruckEventKind::kLaneChange;
  lc.t_start_s = 0.0;
  lc.lateral_m = 3.0;
  lc.duration_s = 4.0;
  deck::sim::Truck truck(tp, deck::sim::Road{}, 0.0, 0.0, 0.0, {lc});
  Eigen::Matrix3d R;
  Eigen::Vector3d t;
  double max_heading = 0.0;
  for (int i = 0; i < 300 * 6; ++i) {
    truck.Step(i / 300.0, 1.0 / 300.0, 0.0);
    max_heading = std::max(max_heading, truck.Heading());
  }
  truck.Pose(&R, &t);
  EXPECT_NEAR(t.y(), 3.0, 1e-9);
  EXPECT_NEAR(truck.Heading(), 0.0, 1e-12);
  const double v = tp.speed_kmh / 3.6;
  EXPECT_NEAR(max_heading, std::atan2(3.0 * M_PI / 8.0, v), 0.01);
}

}  // namespace
