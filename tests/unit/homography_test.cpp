// Plane-to-image homographies: inverse and product agree, points behind the camera are refused,
// and the image of a circle is the ellipse through the projected circle points.
#include "deck/core/homography.hpp"

#include <gtest/gtest.h>

#include <cmath>

namespace deck {
namespace {

// K [r1 r2 t] for a camera looking down at a tilted plane: fx = fy = 500 px, centre (320, 180),
// the plane rotated by `tilt_rad` about its x axis, `depth` m in front.
Homography PlaneToImage(double tilt_rad, double depth, double shift_x = 0.1) {
  const double c = std::cos(tilt_rad), s = std::sin(tilt_rad);
  // Columns r1 = (1, 0, 0), r2 = (0, c, s), t = (shift_x, 0, depth); H = K [r1 r2 t].
  const double K[9] = {500, 0, 320, 0, 500, 180, 0, 0, 1};
  const double M[9] = {1, 0, shift_x, 0, c, 0, 0, s, depth};
  Homography H{};
  for (int i = 0; i < 3; ++i)
    for (int j = 0; j < 3; ++j)
      for (int k = 0; k < 3; ++k) H[3 * i + j] += K[3 * i + k] * M[3 * k + j];
  return H;
}

TEST(Homography, InverseTimesHomographyIsIdentity) {
  const Homography H = PlaneToImage(0.5, 3.0);
  Homography Hi;
  ASSERT_TRUE(InvertHomography(H, &Hi));
  const Homography I = MultiplyHomography(Hi, H);
  for (int i = 0; i < 3; ++i)
    for (int j = 0; j < 3; ++j) EXPECT_NEAR(I[3 * i + j], i == j ? 1.0 : 0.0, 1e-12);
  EXPECT_FALSE(InvertHomography(Homography{1, 2, 3, 2, 4, 6, 0, 0, 1}, &Hi));  // singular
}

TEST(Homography, ApplyRefusesPointsBehindTheCamera) {
  double u = 0, v = 0;
  const Homography H = PlaneToImage(0.0, 2.0, 0.0);
  ASSERT_TRUE(ApplyHomography(H, 0.0, 0.0, &u, &v));
  EXPECT_NEAR(u, 320.0, 1e-9);
  EXPECT_NEAR(v, 180.0, 1e-9);
  const Homography Hneg = {1, 0, 0, 0, 1, 0, 0, 0, -1};
  EXPECT_FALSE(ApplyHomography(Hneg, 0.0, 0.0, &u, &v));
}

TEST(Homography, ImageOfCircleContainsTheProjectedCirclePoints) {
  for (double tilt : {0.0, 0.4, 0.9}) {
    const Homography H = PlaneToImage(tilt, 3.0);
    const double r = 0.525;
    Ellipse e;
    ASSERT_TRUE(ImageOfCircle(H, r, &e)) << "tilt " << tilt;
    const Conic q = ToConic(e);
    for (int k = 0; k < 36; ++k) {
      const double phi = 2 * M_PI * k / 36;
      double u, v;
      ASSERT_TRUE(ApplyHomography(H, r * std::cos(phi), r * std::sin(phi), &u, &v));
      // Algebraic distance, normalised by the gradient: ~ geometric distance in px.
      const double val = q.A * u * u + q.B * u * v + q.C * v * v + q.D * u + q.E * v + q.F;
      const double gx = 2 * q.A * u + q.B * v + q.D, gy = q.B * u + 2 * q.C * v + q.E;
      EXPECT_LT(std::abs(val) / std::hypot(gx, gy), 1e-6) << "tilt " << tilt << " k " << k;
    }
  }
  // A circle partly behind the camera has no ellipse image.
  Ellipse e;
  EXPECT_FALSE(ImageOfCircle(PlaneToImage(1.4, 0.3), 2.0, &e));
  EXPECT_FALSE(ImageOfCircle(PlaneToImage(0.0, 3.0), -1.0, &e));
}

}  // namespace
}  // namespace deck
