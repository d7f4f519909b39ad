// Plane-to-image homographies: application, inverse, product, image of a circle.
#include "deck/core/homography.hpp"

#include <algorithm>
#include <cmath>

namespace deck {

bool ApplyHomography(const Homography& H, double x, double y, double* u, double* v) {
  const double w = H[6] * x + H[7] * y + H[8];
  if (!(w > 0)) return false;
  *u = (H[0] * x + H[1] * y + H[2]) / w;
  *v = (H[3] * x + H[4] * y + H[5]) / w;
  return std::isfinite(*u) && std::isfinite(*v);
}

bool InvertHomography(const Homography& m, Homography* inv) {
  const double a = m[0], b = m[1], c = m[2], d = m[3], e = m[4], f = m[5], g = m[6], h = m[7],
               i = m[8];
  const double A = e * i - f * h, B = -(d * i - f * g), C = d * h - e * g;
  const double det = a * A + b * B + c * C;
  if (!std::isfinite(det) || std::abs(det) < 1e-300) return false;
  const double s = 1.0 / det;
  *inv = {A * s, -(b * i - c * h) * s, (b * f - c * e) * s,
          B * s, (a * i - c * g) * s,  -(a * f - c * d) * s,
          C * s, -(a * h - b * g) * s, (a * e - b * d) * s};
  return true;
}

Homography MultiplyHomography(const Homography& a, const Homography& b) {
  Homography r{};
  for (int i = 0; i < 3; ++i)
    for (int j = 0; j < 3; ++j)
      r[3 * i + j] = a[3 * i] * b[j] + a[3 * i + 1] * b[3 + j] + a[3 * i + 2] * b[6 + j];
  return r;
}

bool ImageOfCircle(const Homography& H, double radius, Ellipse* out) {
  if (!(radius > 0)) return false;
  // Every circle point must be in front: min depth = h33 - r * |(h31, h32)|.
  if (!(H[8] - radius * std::hypot(H[6], H[7]) > 0)) return false;
  Homography Hi;
  if (!InvertHomography(H, &Hi)) return false;
  // Circle x^2 + y^2 - r^2 = 0 as a symmetric matrix Q = diag(1, 1, -r^2); Q' = Hi^T Q Hi.
  const double q[3] = {1.0, 1.0, -radius * radius};
  double M[3][3];
  for (int r = 0; r < 3; ++r)
    for (int c = 0; c < 3; ++c) {
      double acc = 0;
      for (int k = 0; k < 3; ++k) acc += Hi[k * 3 + r] * q[k] * Hi[k * 3 + c];
      M[r][c] = acc;
    }
  // Normalise the scale for numerical comfort (the conic is homogeneous).
  double norm = 0;
  for (auto& row : M)
    for (double v : row) norm = std::max(norm, std::abs(v));
  if (!(norm > 0) || !std::isfinite(norm)) return false;
  Conic cq;
  cq.A = M[0][0] / norm;
  cq.B = 2 * M[0][1] / norm;
  cq.C = M[1][1] / norm;
  cq.D = 2 * M[0][2] / norm;
  cq.E = 2 * M[1][2] / norm;
  cq.F = M[2][2] / norm;
  return FromConic(cq, out);
}

}  // namespace deck
