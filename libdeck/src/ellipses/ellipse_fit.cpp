// Direct least-squares ellipse fit (Fitzgibbon, Pilu, Fisher 1999) in the partitioned form of
// Halir and Flusser (1998), on normalised coordinates.
#include "deck/ellipses/ellipse_fit.hpp"

#include <Eigen/Dense>
#include <cmath>

namespace deck {

namespace {
// The reduced eigen-problem of the direct least-squares fit: the eigenvector of C1^-1 M that
// satisfies the ellipse constraint 4AC - B^2 > 0 (best conditioned one when several do).
bool SolveConstrainedEigen(const Eigen::Matrix3d& M, Eigen::Vector3d* a1) {
  Eigen::Matrix3d Mp;
  Mp.row(0) = M.row(2) * 0.5;
  Mp.row(1) = -M.row(1);
  Mp.row(2) = M.row(0) * 0.5;
  Eigen::EigenSolver<Eigen::Matrix3d> es(Mp, true);
  if (es.info() != Eigen::Success) return false;
  int best = -1;
  double best_cond = 0;
  for (int k = 0; k < 3; ++k) {
    const Eigen::Vector3d v = es.eigenvectors().col(k).real();
    const double cond = 4.0 * v(0) * v(2) - v(1) * v(1);
    if (cond > best_cond) {
      best_cond = cond;
      best = k;
    }
  }
  if (best < 0) return false;
  *a1 = es.eigenvectors().col(best).real();
  return true;
}
}  // namespace

bool FitParams::IsValid(std::string* why) const {
  auto fail = [why](const char* m) {
    if (why) *why = m;
    return false;
  };
  if (!(min_points >= 5)) return fail("FitParams.min_points must be >= 5");
  if (!(max_rms_residual_px > 0)) return fail("FitParams.max_rms_residual_px must be > 0");
  if (!(min_axis_ratio > 0 && min_axis_ratio <= 1))
    return fail("FitParams.min_axis_ratio must be in (0, 1]");
  return true;
}

bool FitEllipse(const Point2f* pts, int n, Ellipse* out) noexcept {
  if (n < 5 || pts == nullptr) return false;
  double mx = 0, my = 0;
  for (int i = 0; i < n; ++i) {
    mx += pts[i].x;
    my += pts[i].y;
  }
  mx /= n;
  my /= n;
  double r2 = 0;
  for (int i = 0; i < n; ++i) {
    const double dx = pts[i].x - mx, dy = pts[i].y - my;
    r2 += dx * dx + dy * dy;
  }
  const double s = std::sqrt(r2 / n);
  if (!(s > 1e-9) || !std::isfinite(s)) return false;
  const double is = 1.0 / s;

  Eigen::Matrix3d S1 = Eigen::Matrix3d::Zero(), S2 = Eigen::Matrix3d::Zero(),
                  S3 = Eigen::Matrix3d::Zero();
  for (int i = 0; i < n; ++i) {
    const double u = (pts[i].x - mx) * is, v = (pts[i].y - my) * is;
    const Eigen::Vector3d d1(u * u, u * v, v * v), d2(u, v, 1.0);
    S1.noalias() += d1 * d1.transpose();
    S2.noalias() += d1 * d2.transpose();
    S3.noalias() += d2 * d2.transpose();
  }
  const double det3 = S3.determinant();
  if (!(std::abs(det3) > 1e-12 * n * n * n)) return false;
  const Eigen::Matrix3d T = -S3.inverse() * S2.transpose();
  const Eigen::Matrix3d M = S1 + S2 * T;
  Eigen::Vector3d a1;
  if (!SolveConstrainedEigen(M, &a1)) return false;
  const Eigen::Vector3d a2 = T * a1;
  const double A = a1(0), B = a1(1), C = a1(2), D = a2(0), E = a2(1), F = a2(2);
  Conic q;
  q.A = A;
  q.B = B;
  q.C = C;
  q.D = -2.0 * A * mx - B * my + D * s;
  q.E = -B * mx - 2.0 * C * my + E * s;
  q.F = A * mx * mx + B * mx * my + C * my * my - D * s * mx - E * s * my + F * s * s;
  return FromConic(q, out);
}

bool FitConcentricEllipses(const Point2f* po, int no, const Point2f* pi, int ni, Ellipse* outer,
                           double* ratio) noexcept {
  if (no < 3 || ni < 3 || no + ni < 7 || po == nullptr || pi == nullptr) return false;
  double mx = 0, my = 0;
  for (int i = 0; i < no; ++i) mx += po[i].x, my += po[i].y;
  for (int i = 0; i < ni; ++i) mx += pi[i].x, my += pi[i].y;
  const int n = no + ni;
  mx /= n;
  my /= n;
  double r2 = 0;
  auto acc_r = [&](const Point2f& p) {
    const double dx = p.x - mx, dy = p.y - my;
    r2 += dx * dx + dy * dy;
  };
  for (int i = 0; i < no; ++i) acc_r(po[i]);
  for (int i = 0; i < ni; ++i) acc_r(pi[i]);
  const double s = std::sqrt(r2 / n);
  if (!(s > 1e-9) || !std::isfinite(s)) return false;
  const double is = 1.0 / s;
  using Mat34 = Eigen::Matrix<double, 3, 4>;
  using Mat44 = Eigen::Matrix4d;
  Eigen::Matrix3d S1 = Eigen::Matrix3d::Zero();
  Mat34 S2 = Mat34::Zero();
  Mat44 S3 = Mat44::Zero();
  auto add = [&](const Point2f& p, bool is_outer) {
    const double u = (p.x - mx) * is, v = (p.y - my) * is;
    const Eigen::Vector3d d1(u * u, u * v, v * v);
    const Eigen::Vector4d d2(u, v, is_outer ? 1.0 : 0.0, is_outer ? 0.0 : 1.0);
    S1.noalias() += d1 * d1.transpose();
    S2.noalias() += d1 * d2.transpose();
    S3.noalias() += d2 * d2.transpose();
  };
  for (int i = 0; i < no; ++i) add(po[i], true);
  for (int i = 0; i < ni; ++i) add(pi[i], false);
  Eigen::FullPivLU<Mat44> lu(S3);
  if (!lu.isInvertible()) return false;
  const Eigen::Matrix<double, 4, 3> T = -lu.inverse() * S2.transpose();
  const Eigen::Matrix3d M = S1 + S2 * T;
  Eigen::Vector3d a1;
  if (!SolveConstrainedEigen(M, &a1)) return false;
  const Eigen::Vector4d a2 = T * a1;
  auto denorm = [&](double F) {
    const double A = a1(0), B = a1(1), C = a1(2), D = a2(0), E = a2(1);
    Conic q;
    q.A = A;
    q.B = B;
    q.C = C;
    q.D = -2.0 * A * mx - B * my + D * s;
    q.E = -B * mx - 2.0 * C * my + E * s;
    q.F = A * mx * mx + B * mx * my + C * my * my - D * s * mx - E * s * my + F * s * s;
    return q;
  };
  Ellipse eo, ei;
  if (!FromConic(denorm(a2(2)), &eo) || !FromConic(denorm(a2(3)), &ei)) return false;
  const double k = ei.a / eo.a;
  if (!(k > 0 && k < 1)) return false;
  *outer = eo;
  if (ratio) *ratio = k;
  return true;
}

double SampsonDistance(const Conic& q, double x, double y) noexcept {
  const double f = q.A * x * x + q.B * x * y + q.C * y * y + q.D * x + q.E * y + q.F;
  const double fx = 2.0 * q.A * x + q.B * y + q.D;
  const double fy = q.B * x + 2.0 * q.C * y + q.E;
  const double g = std::sqrt(fx * fx + fy * fy);
  return g > 0 ? std::abs(f) / g : std::abs(f) * 1e9;
}

double RmsResidual(const Ellipse& e, const Point2f* pts, int n) noexcept {
  if (n <= 0) return 0.0;
  const Conic q = ToConic(e);
  double s = 0;
  for (int i = 0; i < n; ++i) {
    const double d = SampsonDistance(q, pts[i].x, pts[i].y);
    s += d * d;
  }
  return std::sqrt(s / n);
}

}  // namespace deck
