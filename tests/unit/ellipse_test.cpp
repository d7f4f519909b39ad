#include "deck/core/ellipse.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <random>

namespace deck {
namespace {
constexpr double kPi = 3.14159265358979323846;

TEST(Ellipse, CanonicalOrdersAxesAndWrapsAngle) {
  const Ellipse e = Ellipse{10, 20, 3, 5, -0.25}.Canonical();
  EXPECT_DOUBLE_EQ(e.a, 5);
  EXPECT_DOUBLE_EQ(e.b, 3);
  EXPECT_NEAR(e.theta_rad, kPi / 2 - 0.25, 1e-12);
}

TEST(Ellipse, AnnotationRoundTripKeepsTheSameCurve) {
  std::mt19937 rng(7);
  std::uniform_real_distribution<double> u(0, 1);
  for (int i = 0; i < 200; ++i) {
    const Ellipse e{u(rng) * 640, u(rng) * 360, 5 + u(rng) * 200, 5 + u(rng) * 200,
                    (u(rng) * 4 - 2) * kPi};
    const AnnotatedEllipse a = ToAnnotation(e);
    EXPECT_LE(a.width, a.height);
    EXPECT_GE(a.angle_deg, 0);
    EXPECT_LT(a.angle_deg, 180);
    const Ellipse back = FromAnnotation(a);
    for (double t = 0; t < 2 * kPi; t += 0.5) {
      const auto p = e.PointAt(t);
      EXPECT_NEAR(NormalizedRadius(back, p[0], p[1]), 1.0, 1e-9);
    }
  }
}

TEST(Ellipse, ConicRoundTrip) {
  std::mt19937 rng(11);
  std::uniform_real_distribution<double> u(0, 1);
  for (int i = 0; i < 200; ++i) {
    const Ellipse e =
        Ellipse{u(rng) * 640, u(rng) * 360, 5 + u(rng) * 100, 5 + u(rng) * 100, u(rng) * kPi}
            .Canonical();
    const Conic q = ToConic(e);
    // Points of the ellipse satisfy the conic.
    for (double t = 0; t < 2 * kPi; t += 0.7) {
      const auto p = e.PointAt(t);
      const double v =
          q.A * p[0] * p[0] + q.B * p[0] * p[1] + q.C * p[1] * p[1] + q.D * p[0] + q.E * p[1] + q.F;
      EXPECT_NEAR(v, 0.0, 1e-7);
    }
    Ellipse back;
    ASSERT_TRUE(FromConic(q, &back));
    EXPECT_NEAR(back.cx, e.cx, 1e-6);
    EXPECT_NEAR(back.cy, e.cy, 1e-6);
    EXPECT_NEAR(back.a, e.a, 1e-6);
    EXPECT_NEAR(back.b, e.b, 1e-6);
    if (e.a - e.b > 1e-3) {
      const double d = std::remainder(back.theta_rad - e.theta_rad, kPi);
      EXPECT_NEAR(d, 0.0, 1e-6);
    }
    // Scaling the conic by any non-zero factor describes the same ellipse.
    const Conic neg{-q.A, -q.B, -q.C, -q.D, -q.E, -q.F};
    ASSERT_TRUE(FromConic(neg, &back));
    EXPECT_NEAR(back.a, e.a, 1e-6);
  }
}

TEST(Ellipse, FromConicRejectsNonEllipses) {
  Ellipse out;
  EXPECT_FALSE(FromConic(Conic{1, 0, -1, 0, 0, -1}, &out));  // hyperbola
  EXPECT_FALSE(FromConic(Conic{1, 0, 1, 0, 0, 1}, &out));    // imaginary
  EXPECT_FALSE(FromConic(Conic{1, 2, 1, 0, 0, -1}, &out));   // parabola / degenerate
  EXPECT_FALSE(FromConic(Conic{NAN, 0, 1, 0, 0, -1}, &out));
}

TEST(Ellipse, BoundingBoxAndInsideImage) {
  const Ellipse e{100, 50, 40, 10, kPi / 2};
  const Box b = BoundingBox(e);
  EXPECT_NEAR(b.x0, 90, 1e-9);
  EXPECT_NEAR(b.x1, 110, 1e-9);
  EXPECT_NEAR(b.y0, 10, 1e-9);
  EXPECT_NEAR(b.y1, 90, 1e-9);
  EXPECT_TRUE(InsideImage(e, 640, 360));
  EXPECT_FALSE(InsideImage(Ellipse{100, 30, 40, 10, kPi / 2}, 640, 360));
  EXPECT_FALSE(InsideImage(Ellipse{630, 100, 20, 20, 0}, 640, 360));
}

TEST(Ellipse, ValidityChecks) {
  EXPECT_TRUE((Ellipse{0, 0, 1, 1, 0}).IsValid());
  EXPECT_FALSE((Ellipse{0, 0, 0, 1, 0}).IsValid());
  EXPECT_FALSE((Ellipse{NAN, 0, 1, 1, 0}).IsValid());
  EXPECT_FALSE((Ellipse{0, 0, INFINITY, 1, 0}).IsValid());
}

}  // namespace
}  // namespace deck
