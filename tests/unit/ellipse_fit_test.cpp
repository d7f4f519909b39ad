// Property tests of the direct least-squares ellipse fit.
#include "deck/ellipses/ellipse_fit.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <random>
#include <vector>

namespace deck {
namespace {

std::vector<Point2f> Sample(const Ellipse& e, double t0, double t1, int n, double noise,
                            std::mt19937* rng) {
  std::normal_distribution<double> g(0.0, noise);
  std::vector<Point2f> pts;
  for (int i = 0; i < n; ++i) {
    const double t = t0 + (t1 - t0) * i / (n - 1);
    const auto p = e.PointAt(t);
    pts.push_back({static_cast<float>(p[0] + (noise > 0 ? g(*rng) : 0)),
                   static_cast<float>(p[1] + (noise > 0 ? g(*rng) : 0))});
  }
  return pts;
}

void ExpectNear(const Ellipse& got, const Ellipse& want, double tol_px, double tol_rad) {
  const Ellipse g = got.Canonical(), w = want.Canonical();
  EXPECT_NEAR(g.cx, w.cx, tol_px);
  EXPECT_NEAR(g.cy, w.cy, tol_px);
  EXPECT_NEAR(g.a, w.a, tol_px);
  EXPECT_NEAR(g.b, w.b, tol_px);
  if (w.a - w.b > 1.0) {  // orientation is defined
    double d = std::fmod(std::abs(g.theta_rad - w.theta_rad), M_PI);
    d = std::min(d, M_PI - d);
    EXPECT_LT(d, tol_rad);
  }
}

TEST(EllipseFit, RecoversRandomEllipsesFromExactPoints) {
  std::mt19937 rng(42);
  std::uniform_real_distribution<double> U(0.0, 1.0);
  for (int trial = 0; trial < 200; ++trial) {
    const Ellipse e{U(rng) * 640, U(rng) * 360, 10 + U(rng) * 200, 0, U(rng) * M_PI};
    Ellipse t = e;
    t.b = t.a * (0.2 + 0.8 * U(rng));
    const auto pts = Sample(t, 0, 2 * M_PI, 60, 0.0, &rng);
    Ellipse f;
    ASSERT_TRUE(FitEllipse(pts.data(), static_cast<int>(pts.size()), &f)) << trial;
    ExpectNear(f, t, 1e-3 * t.a + 1e-3, 1e-3);
    EXPECT_LT(RmsResidual(f, pts.data(), static_cast<int>(pts.size())), 1e-3);
  }
}

TEST(EllipseFit, PartialArcsWithNoise) {
  std::mt19937 rng(7);
  const Ellipse e{300, 200, 80, 50, 0.4};
  for (double span : {M_PI, 1.5 * M_PI, 2 * M_PI}) {
    const auto pts = Sample(e, 0.3, 0.3 + span, 150, 0.3, &rng);
    Ellipse f;
    ASSERT_TRUE(FitEllipse(pts.data(), static_cast<int>(pts.size()), &f));
    ExpectNear(f, e, span >= 1.5 * M_PI ? 0.6 : 2.5, 0.05);
  }
  // Half of a circle, exact: still exact.
  const Ellipse c{100, 100, 40, 40, 0};
  const auto half = Sample(c, 0, M_PI, 40, 0.0, &rng);
  Ellipse f;
  ASSERT_TRUE(FitEllipse(half.data(), static_cast<int>(half.size()), &f));
  ExpectNear(f, c, 1e-3, 1.0);
}

TEST(EllipseFit, InvariantToTranslationThanksToNormalisation) {
  std::mt19937 rng(3);
  const Ellipse e{0, 0, 30, 12, 1.0};
  auto pts = Sample(e, 0, 2 * M_PI, 80, 0.0, &rng);
  for (double off : {0.0, 1e3, 1e5}) {
    std::vector<Point2f> moved = pts;
    for (auto& p : moved) {
      p.x = static_cast<float>(p.x + off);
      p.y = static_cast<float>(p.y - off);
    }
    Ellipse f;
    ASSERT_TRUE(FitEllipse(moved.data(), static_cast<int>(moved.size()), &f)) << off;
    // float coordinates at 1e5 carry ~0.01 px of rounding
    ExpectNear(f, Ellipse{off, -off, 30, 12, 1.0}, off > 1e4 ? 0.1 : 1e-3, 0.01);
  }
}

TEST(EllipseFit, RejectsDegenerateInput) {
  Ellipse f;
  std::vector<Point2f> line;
  for (int i = 0; i < 20; ++i) line.push_back({static_cast<float>(i), static_cast<float>(2 * i)});
  EXPECT_FALSE(FitEllipse(line.data(), static_cast<int>(line.size()), &f));
  const Point2f four[4] = {{0, 0}, {1, 0}, {0, 1}, {1, 1}};
  EXPECT_FALSE(FitEllipse(four, 4, &f));
  EXPECT_FALSE(FitEllipse(nullptr, 0, &f));
}

TEST(EllipseFit, SampsonDistanceApproximatesGeometricDistance) {
  const Ellipse e{0, 0, 50, 50, 0};
  const Conic q = ToConic(e);
  EXPECT_NEAR(SampsonDistance(q, 52, 0), 2.0, 0.05);
  EXPECT_NEAR(SampsonDistance(q, 0, -49), 1.0, 0.05);
}

TEST(FitParams, Validation) {
  FitParams p;
  std::string why;
  EXPECT_TRUE(p.IsValid(&why));
  p.min_points = 3;
  EXPECT_FALSE(p.IsValid(&why));
  EXPECT_NE(why.find("min_points"), std::string::npos);
}

}  // namespace
}  // namespace deck
