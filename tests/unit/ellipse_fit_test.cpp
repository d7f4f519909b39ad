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

// Points of the deck-plane circle of `radius` between angles t0 and t1, imaged by the
// homography H (row-major, plane metres -> px), with Gaussian noise.
std::vector<Point2f> ImagedCircle(const double H[9], double radius, double t0, double t1, int n,
                                  double noise, std::mt19937* rng) {
  std::normal_distribution<double> g(0.0, noise);
  std::vector<Point2f> pts;
  for (int i = 0; i < n; ++i) {
    const double t = t0 + (t1 - t0) * i / (n - 1);
    const double x = radius * std::cos(t), y = radius * std::sin(t);
    const double w = H[6] * x + H[7] * y + H[8];
    const double u = (H[0] * x + H[1] * y + H[2]) / w, v = (H[3] * x + H[4] * y + H[5]) / w;
    pts.push_back({static_cast<float>(u + (noise > 0 ? g(*rng) : 0)),
                   static_cast<float>(v + (noise > 0 ? g(*rng) : 0))});
  }
  return pts;
}

// A strongly tilted close view (K [r1 r2 t], f = 400 px): the images of concentric circles are
// neither concentric nor similar.
void TiltedHomography(double H[9]) {
  const double f = 400, cx = 320, cy = 180, tilt = 1.0;  // rad
  const double r1[3] = {1, 0, 0}, r2[3] = {0, std::cos(tilt), std::sin(tilt)};
  const double t[3] = {-0.1, 0.05, 1.0};
  const double K[9] = {f, 0, cx, 0, f, cy, 0, 0, 1};
  const double M[9] = {r1[0], r2[0], t[0], r1[1], r2[1], t[1], r1[2], r2[2], t[2]};
  for (int i = 0; i < 3; ++i)
    for (int j = 0; j < 3; ++j) {
      H[3 * i + j] = 0;
      for (int k = 0; k < 3; ++k) H[3 * i + j] += K[3 * i + k] * M[3 * k + j];
    }
}

TEST(FitConcentricCircleImages, ExactOnShortArcsUnderPerspective) {
  double H[9];
  TiltedHomography(H);
  const double R = 0.5, k = 0.81;
  std::mt19937 rng(5);
  Ellipse want_o, want_i;  // exact images, from the whole circles
  const auto full_o = ImagedCircle(H, R, 0, 2 * M_PI, 400, 0, &rng);
  const auto full_i = ImagedCircle(H, k * R, 0, 2 * M_PI, 400, 0, &rng);
  ASSERT_TRUE(FitEllipse(full_o.data(), 400, &want_o));
  ASSERT_TRUE(FitEllipse(full_i.data(), 400, &want_i));
  ASSERT_GT(std::hypot(want_o.cx - want_i.cx, want_o.cy - want_i.cy), 2.0);  // not concentric
  // 110 degrees of each edge (a deck mostly out of view).
  const auto po = ImagedCircle(H, R, 0.2, 0.2 + 1.92, 120, 0, &rng);
  const auto pi = ImagedCircle(H, k * R, 0.2, 0.2 + 1.92, 100, 0, &rng);
  Ellipse cs;
  double ratio = 0;
  ASSERT_TRUE(FitConcentricEllipses(po.data(), 120, pi.data(), 100, &cs, &ratio));
  Ellipse got_o, got_i;
  ASSERT_TRUE(
      FitConcentricCircleImages(po.data(), 120, pi.data(), 100, cs, ratio, &got_o, &got_i, 50));
  ExpectNear(got_o, want_o, 0.05, 0.01);
  ExpectNear(got_i, want_i, 0.05, 0.01);
  // The similar-concentric model cannot represent this pair.
  EXPECT_GT(std::abs(cs.Canonical().a - want_o.a) + std::abs(cs.Canonical().b - want_o.b), 0.5);
}

TEST(FitConcentricCircleImages, LessBiasedThanAlgebraicFitsOnNoisyShortArcs) {
  double H[9];
  TiltedHomography(H);
  const double R = 0.5, k = 0.81;
  std::mt19937 rng(11);
  Ellipse want;
  const auto full = ImagedCircle(H, R, 0, 2 * M_PI, 400, 0, &rng);
  ASSERT_TRUE(FitEllipse(full.data(), 400, &want));
  double err_alg = 0, err_geo = 0;
  const int trials = 30;
  for (int n = 0; n < trials; ++n) {
    const double t0 = 0.7 * n;
    const auto po = ImagedCircle(H, R, t0, t0 + 1.6, 100, 0.4, &rng);
    const auto pi = ImagedCircle(H, k * R, t0, t0 + 1.6, 80, 0.4, &rng);
    Ellipse cs, got;
    double ratio = 0;
    ASSERT_TRUE(FitConcentricEllipses(po.data(), 100, pi.data(), 80, &cs, &ratio));
    ASSERT_TRUE(FitConcentricCircleImages(po.data(), 100, pi.data(), 80, cs, ratio, &got));
    const Ellipse c = cs.Canonical();
    err_alg += std::abs(c.a - want.a) / want.a + std::abs(c.b - want.b) / want.b;
    err_geo += std::abs(got.a - want.a) / want.a + std::abs(got.b - want.b) / want.b;
  }
  // Measured: mean |da|/a + |db|/b of 0.77 (algebraic, similar-concentric) vs 0.135.
  EXPECT_LT(err_geo, 0.35 * err_alg);
  EXPECT_LT(err_geo / trials, 0.25) << err_alg / trials;
}

TEST(FitConcentricCircleImages, OuterOnlyAndBadInput) {
  std::mt19937 rng(2);
  const Ellipse e{300, 200, 80, 50, 0.4};
  const auto pts = Sample(e, 0.3, 0.3 + 0.6 * M_PI, 60, 0.0, &rng);
  Ellipse got;
  const Ellipse start{305, 195, 70, 45, 0.5};
  ASSERT_TRUE(FitConcentricCircleImages(pts.data(), 60, nullptr, 0, start, 0.8, &got, nullptr, 50));
  ExpectNear(got, e, 0.05, 0.01);
  EXPECT_FALSE(FitConcentricCircleImages(pts.data(), 4, nullptr, 0, start, 0.8, &got));
  EXPECT_FALSE(FitConcentricCircleImages(pts.data(), 60, nullptr, 0, start, 1.2, &got));
  EXPECT_FALSE(FitConcentricCircleImages(pts.data(), 60, nullptr, 0, Ellipse{}, 0.8, &got));
  EXPECT_FALSE(FitConcentricCircleImages(nullptr, 60, nullptr, 0, start, 0.8, &got));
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
