#include "deck/core/ellipse.hpp"

#include <algorithm>
#include <cmath>

namespace deck {
namespace {
constexpr double kPi = 3.14159265358979323846;

double WrapPi(double t) {
  t = std::fmod(t, kPi);
  if (t < 0) t += kPi;
  if (t >= kPi) t -= kPi;
  return t;
}
double Wrap180(double d) {
  d = std::fmod(d, 180.0);
  if (d < 0) d += 180.0;
  if (d >= 180.0) d -= 180.0;
  return d;
}
}  // namespace

Ellipse Ellipse::Canonical() const {
  Ellipse e = *this;
  e.a = std::abs(e.a);
  e.b = std::abs(e.b);
  if (e.a < e.b) {
    std::swap(e.a, e.b);
    e.theta_rad += kPi / 2;
  }
  e.theta_rad = WrapPi(e.theta_rad);
  return e;
}

bool Ellipse::IsValid() const {
  return std::isfinite(cx) && std::isfinite(cy) && std::isfinite(a) && std::isfinite(b) &&
         std::isfinite(theta_rad) && a > 0 && b > 0;
}

std::array<double, 2> Ellipse::PointAt(double t) const {
  const double c = std::cos(theta_rad), s = std::sin(theta_rad);
  const double u = a * std::cos(t), v = b * std::sin(t);
  return {cx + c * u - s * v, cy + s * u + c * v};
}

Box BoundingBox(const Ellipse& e) {
  const double c = std::cos(e.theta_rad), s = std::sin(e.theta_rad);
  const double hx = std::sqrt(e.a * e.a * c * c + e.b * e.b * s * s);
  const double hy = std::sqrt(e.a * e.a * s * s + e.b * e.b * c * c);
  return {e.cx - hx, e.cy - hy, e.cx + hx, e.cy + hy};
}

bool InsideImage(const Ellipse& e, int width, int height) {
  const Box b = BoundingBox(e);
  return b.x0 >= 0 && b.y0 >= 0 && b.x1 <= width - 1 && b.y1 <= height - 1;
}

double VisibleFraction(const Ellipse& e, int width, int height, int samples) {
  samples = std::max(1, samples);
  int inside = 0;
  for (int i = 0; i < samples; ++i) {
    const auto p = e.PointAt(2.0 * kPi * i / samples);
    if (p[0] >= 0.0 && p[1] >= 0.0 && p[0] <= width - 1.0 && p[1] <= height - 1.0) ++inside;
  }
  return static_cast<double>(inside) / samples;
}

AnnotatedEllipse AnnotatedEllipse::Normalized() const {
  AnnotatedEllipse r = *this;
  r.width = std::abs(r.width);
  r.height = std::abs(r.height);
  if (r.width > r.height) {
    std::swap(r.width, r.height);
    r.angle_deg += 90.0;
  }
  r.angle_deg = Wrap180(r.angle_deg);
  return r;
}

AnnotatedEllipse ToAnnotation(const Ellipse& e) {
  AnnotatedEllipse r{e.cx, e.cy, 2.0 * e.a, 2.0 * e.b, e.theta_rad * 180.0 / kPi};
  return r.Normalized();
}

Ellipse FromAnnotation(const AnnotatedEllipse& r) {
  return {r.cx, r.cy, r.width / 2.0, r.height / 2.0, r.angle_deg * kPi / 180.0};
}

Conic ToConic(const Ellipse& e) {
  const double c = std::cos(e.theta_rad), s = std::sin(e.theta_rad);
  const double a2 = e.a * e.a, b2 = e.b * e.b;
  Conic q;
  q.A = c * c / a2 + s * s / b2;
  q.B = 2.0 * c * s * (1.0 / a2 - 1.0 / b2);
  q.C = s * s / a2 + c * c / b2;
  q.D = -2.0 * q.A * e.cx - q.B * e.cy;
  q.E = -q.B * e.cx - 2.0 * q.C * e.cy;
  q.F = q.A * e.cx * e.cx + q.B * e.cx * e.cy + q.C * e.cy * e.cy - 1.0;
  return q;
}

bool FromConic(const Conic& q, Ellipse* out) {
  const double det = 4.0 * q.A * q.C - q.B * q.B;
  if (!(det > 0) || !std::isfinite(det)) return false;
  const double cx = (q.B * q.E - 2.0 * q.C * q.D) / det;
  const double cy = (q.B * q.D - 2.0 * q.A * q.E) / det;
  // Value of the conic at the centre; the centred form is A x^2 + B xy + C y^2 = -F0.
  const double f0 = q.A * cx * cx + q.B * cx * cy + q.C * cy * cy + q.D * cx + q.E * cy + q.F;
  if (!(f0 * q.A < 0)) return false;  // imaginary or degenerate
  const double m = -f0;
  // Eigen-decomposition of [[A, B/2], [B/2, C]].
  const double tr = q.A + q.C;
  const double diff = q.A - q.C;
  const double root = std::sqrt(diff * diff + q.B * q.B);
  const double l1 = 0.5 * (tr - root);  // smaller eigenvalue -> longer axis
  const double l2 = 0.5 * (tr + root);
  if (!(l1 * m > 0) || !(l2 * m > 0)) return false;
  const double theta = 0.5 * std::atan2(q.B, diff) + kPi / 2.0;  // direction of eigenvalue l1
  Ellipse e{cx, cy, std::sqrt(m / l1), std::sqrt(m / l2), theta};
  if (!e.IsValid()) return false;
  *out = e.Canonical();
  return true;
}

double NormalizedRadius(const Ellipse& e, double x, double y) {
  const double c = std::cos(e.theta_rad), s = std::sin(e.theta_rad);
  const double dx = x - e.cx, dy = y - e.cy;
  const double u = (c * dx + s * dy) / e.a, v = (-s * dx + c * dy) / e.b;
  return std::sqrt(u * u + v * v);
}

}  // namespace deck
