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
#include <limits>

namespace deck {
namespace refine_internal {

/// Foot point on the axis-aligned ellipse (a, b) of the point (u, v) (ellipse frame).
struct Foot {
  double t;     ///< ellipse parameter of the foot point, rad
  double c, s;  ///< cos t, sin t
};

/// Newton on g(t) = (X(t) - Q) . X'(t) = 0, safeguarded so that every step goes downhill in
/// |X(t) - Q|^2. `warm` (may be null, or hold a NaN t) warm-starts it from the foot of the
/// previous evaluation, cos/sin included, so that a warm call needs no trigonometry. A cold
/// start is the parameter of the point's radial projection in the normalised frame, in the
/// basin of the nearest foot for every point closer than the smaller radius of curvature
/// (edge points near the ellipse).
inline Foot FootPoint(double a, double b, double u, double v, const Foot* warm) {
  const bool is_warm = warm != nullptr && std::isfinite(warm->t);
  double t, c, s;
  if (is_warm) {
    t = warm->t;
    c = warm->c;
    s = warm->s;
  } else {
    t = std::atan2(a * v, b * u);
    c = std::cos(t);
    s = std::sin(t);
  }
  const double ab2 = b * b - a * a;
  for (int it = 0; it < 16; ++it) {
    const double g = ab2 * s * c + a * u * s - b * v * c;
    double h = ab2 * (c * c - s * s) + a * u * c + b * v * s;
    const double gn = a * a * s * s + b * b * c * c;  // |X'|^2, the Gauss-Newton curvature
    if (!(h > 0.1 * gn)) h = gn;                      // not locally convex: safeguard
    double dt = -g / h;
    if (dt > 0.5) dt = 0.5;
    if (dt < -0.5) dt = -0.5;
    t += dt;
    if (std::abs(dt) < 1e-3) {
      // Rotate (c, s) by dt with a 5th-order series (error < dt^6 / 720): no sincos call.
      const double d2 = dt * dt;
      const double cd = 1.0 - d2 * (0.5 - d2 / 24.0);
      const double sd = dt * (1.0 - d2 * (1.0 / 6.0 - d2 / 120.0));
      const double c1 = c * cd - s * sd;
      s = s * cd + c * sd;
      c = c1;
    } else {
      c = std::cos(t);
      s = std::sin(t);
    }
    // Quadratic convergence: the error left after a step dt is about dt^2 (< 1e-13 rad).
    if (std::abs(dt) < 3e-7) break;
  }
  // A warm start far from the answer can end on the wrong stationary point; redo cold.
  const double h_end = ab2 * (c * c - s * s) + a * u * c + b * v * s;
  if (is_warm && !(h_end > 0)) return FootPoint(a, b, u, v, nullptr);
  return {t, c, s};
}

/// Signed distance d (px, positive outside) from image point (x, y) to the ellipse p =
/// {cx, cy, a, b, theta}, with cos/sin theta given; `jac` (may be null) receives dd/dp.
/// `foot` is in: the warm start (t NaN for none), out: the foot point.
inline double DistanceAndJacobian(const double* p, double ct, double st, double x, double y,
                                  Foot* foot, double* jac) {
  const double a = p[2], b = p[3];
  const double dx = x - p[0], dy = y - p[1];
  const double u = ct * dx + st * dy;
  const double v = -st * dx + ct * dy;
  const Foot f = FootPoint(a, b, u, v, foot);
  *foot = f;
  double m_u = b * f.c, m_v = a * f.s;  // outward normal, ellipse frame
  const double inv = 1.0 / std::sqrt(m_u * m_u + m_v * m_v);
  m_u *= inv;
  m_v *= inv;
  const double d = m_u * (u - a * f.c) + m_v * (v - b * f.s);
  if (jac != nullptr) {
    jac[0] = -(ct * m_u - st * m_v);  // -n_x, image frame
    jac[1] = -(st * m_u + ct * m_v);  // -n_y
    jac[2] = -m_u * f.c;
    jac[3] = -m_v * f.s;
    jac[4] = -(m_v * a * f.c - m_u * b * f.s);
  }
  return d;
}

/// Signed distance, for tools and tests.
inline double SignedDistance(const double* p, double x, double y, double* t_foot) {
  Foot f{std::numeric_limits<double>::quiet_NaN(), 1.0, 0.0};
  const double d = DistanceAndJacobian(p, std::cos(p[4]), std::sin(p[4]), x, y, &f, nullptr);
  if (t_foot != nullptr) *t_foot = f.t;
  return d;
}

/// One edge point's orthogonal distance, one residual block per point so that Ceres applies
/// the robust loss (with its Triggs correction) to each point.
///
/// The foot point is warm-started from the previous evaluation (a mutable cache: Ceres
/// evaluates single-threaded here), which makes the nested solve one or two Newton steps
/// without trigonometry. The point is settable so that the refiner keeps a pool of these and
/// re-points them every frame; `SetPoint` clears the cache.
class PointDistanceCost final : public ceres::SizedCostFunction<1, 5> {
 public:
  PointDistanceCost() = default;
  PointDistanceCost(double x, double y) : x_(x), y_(y) {}
  void SetPoint(double x, double y) {
    x_ = x;
    y_ = y;
    foot_.t = std::numeric_limits<double>::quiet_NaN();
  }
  /// Minimum semi-axis accepted; below it Evaluate fails and Ceres shrinks its step (cheaper
  /// than parameter bounds, which make Ceres add a projected line search per iteration).
  void SetMinSemiAxis(double min_axis_px) { min_axis_ = min_axis_px; }
  /// An inactive block evaluates to a zero residual with a zero Jacobian: the refiner keeps
  /// one persistent ceres::Problem and switches off the blocks it has no point for.
  void SetActive(bool active) { active_ = active; }
  /// Distance at p (cos/sin of theta given), warm-started like Evaluate.
  double Distance(const double* p, double ct, double st) const {
    return DistanceAndJacobian(p, ct, st, x_, y_, &foot_, nullptr);
  }

  bool Evaluate(double const* const* parameters, double* residuals,
                double** jacobians) const override {
    if (!active_) {
      residuals[0] = 0.0;
      if (jacobians != nullptr && jacobians[0] != nullptr)
        for (int j = 0; j < 5; ++j) jacobians[0][j] = 0.0;
      return true;
    }
    const double* p = parameters[0];
    if (!(p[2] >= min_axis_) || !(p[3] >= min_axis_) || !std::isfinite(p[4])) return false;
    double* jac = jacobians != nullptr ? jacobians[0] : nullptr;
    residuals[0] = DistanceAndJacobian(p, std::cos(p[4]), std::sin(p[4]), x_, y_, &foot_, jac);
    return std::isfinite(residuals[0]);
  }

 private:
  double x_ = 0.0, y_ = 0.0;
  double min_axis_ = 1e-9;
  bool active_ = true;
  mutable Foot foot_{std::numeric_limits<double>::quiet_NaN(), 1.0, 0.0};
};

}  // namespace refine_internal
}  // namespace deck
