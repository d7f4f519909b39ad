// Orthogonal point-to-ellipse distance as a Ceres cost function (never installed).
//
// Parameter block (5): {cx, cy, a, b, theta_rad}, as deck::Ellipse. One residual: the signed
// orthogonal distance d (px, positive outside) from the stored point to the ellipse.
//
// The foot point X(t*) is found by a nested Newton solve on t of
//   g(t) = (X(t) - Q) . X'(t) = 0,  Q the point in the ellipse frame.
// Jacobian: d = n(t*) . (P - C - R X(t*)) with n the outward unit normal. Since g(t*) = 0 the
// derivative through t* vanishes (envelope theorem) and n's derivative is orthogonal to
// P - foot = d n, so  dd/dp = -n . dX/dp |_{t fixed}:
//   dd/dcx = -n_x, dd/dcy = -n_y (image frame)
//   dd/da  = -m_u cos t,  dd/db = -m_v sin t            (m = n in the ellipse frame)
//   dd/dtheta = -(m_v a cos t - m_u b sin t)
#pragma once

#include <ceres/sized_cost_function.h>

#include <cmath>

namespace deck {
namespace refine_internal {

/// Foot-point parameter t* of (u, v) (ellipse frame) on the axis-aligned ellipse (a, b).
inline double FootParameter(double a, double b, double u, double v) {
  // Start at the parameter of the point's radial projection in the normalised frame; this is
  // within the basin of the nearest foot point for every point closer than the smaller
  // radius of curvature, which covers edge points near the ellipse.
  double t = std::atan2(a * v, b * u);
  const double ab2 = b * b - a * a;
  for (int it = 0; it < 12; ++it) {
    const double c = std::cos(t), s = std::sin(t);
    const double g = ab2 * s * c + a * u * s - b * v * c;
    double h = ab2 * (c * c - s * s) + a * u * c + b * v * s;
    const double gn = a * a * s * s + b * b * c * c;  // |X'|^2, the Gauss-Newton curvature
    if (!(h > 0.1 * gn)) h = gn;                      // not locally convex: safeguard
    double dt = -g / h;
    if (dt > 0.5) dt = 0.5;
    if (dt < -0.5) dt = -0.5;
    t += dt;
    if (std::abs(dt) < 1e-13) break;
  }
  return t;
}

/// Signed distance, outward unit normal in the ellipse frame (m_u, m_v) and t*.
struct FootResult {
  double d, m_u, m_v, t;
};

inline FootResult SignedDistance(const double* p, double x, double y) {
  const double cx = p[0], cy = p[1], a = p[2], b = p[3], th = p[4];
  const double ct = std::cos(th), st = std::sin(th);
  const double dx = x - cx, dy = y - cy;
  const double u = ct * dx + st * dy;
  const double v = -st * dx + ct * dy;
  const double t = FootParameter(a, b, u, v);
  const double c = std::cos(t), s = std::sin(t);
  double m_u = b * c, m_v = a * s;
  const double norm = std::sqrt(m_u * m_u + m_v * m_v);
  m_u /= norm;
  m_v /= norm;
  const double d = m_u * (u - a * c) + m_v * (v - b * s);
  return {d, m_u, m_v, t};
}

/// One edge point's orthogonal distance. The point is mutable so that the refiner can keep
/// a pool of these and re-point them every frame.
class PointDistanceCost final : public ceres::SizedCostFunction<1, 5> {
 public:
  PointDistanceCost() = default;
  PointDistanceCost(double x, double y) : x_(x), y_(y) {}
  void SetPoint(double x, double y) {
    x_ = x;
    y_ = y;
  }

  bool Evaluate(double const* const* parameters, double* residuals,
                double** jacobians) const override {
    const double* p = parameters[0];
    if (!(p[2] > 0) || !(p[3] > 0)) return false;
    const FootResult f = SignedDistance(p, x_, y_);
    if (!std::isfinite(f.d)) return false;
    residuals[0] = f.d;
    if (jacobians != nullptr && jacobians[0] != nullptr) {
      double* J = jacobians[0];
      const double ct = std::cos(p[4]), st = std::sin(p[4]);
      const double c = std::cos(f.t), s = std::sin(f.t);
      // Normal in the image frame: R(theta) m.
      const double n_x = ct * f.m_u - st * f.m_v;
      const double n_y = st * f.m_u + ct * f.m_v;
      J[0] = -n_x;
      J[1] = -n_y;
      J[2] = -f.m_u * c;
      J[3] = -f.m_v * s;
      J[4] = -(f.m_v * p[2] * c - f.m_u * p[3] * s);
    }
    return true;
  }

 private:
  double x_ = 0.0, y_ = 0.0;
};

}  // namespace refine_internal
}  // namespace deck
