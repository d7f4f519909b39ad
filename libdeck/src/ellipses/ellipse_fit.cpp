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

namespace {
// Symmetric 3x3 matrix of a conic (x^T Q x with x = (u, v, 1)) and back.
Eigen::Matrix3d ConicMatrix(const Conic& q) {
  Eigen::Matrix3d Q;
  Q << q.A, 0.5 * q.B, 0.5 * q.D, 0.5 * q.B, q.C, 0.5 * q.E, 0.5 * q.D, 0.5 * q.E, q.F;
  return Q;
}
Conic MatrixConic(const Eigen::Matrix3d& Q) {
  Conic q;
  q.A = Q(0, 0);
  q.B = Q(0, 1) + Q(1, 0);
  q.C = Q(1, 1);
  q.D = Q(0, 2) + Q(2, 0);
  q.E = Q(1, 2) + Q(2, 1);
  q.F = Q(2, 2);
  return q;
}

// Sampson residual of x (normalised coordinates) to the conic Q and its derivatives with
// respect to the 8 parameters (A, B, C, D, E of the outer conic, F = -1 fixed; m1, m2, m3 of
// the inner conic Q + m m^T), when J is not null. `inner` selects the conic. Returns false at
// a singular gradient.
bool SampsonResidual(const Eigen::Matrix3d& Qo, const Eigen::Vector3d& m, const Eigen::Vector3d& x,
                     bool inner, double* r, Eigen::Matrix<double, 8, 1>* J) {
  const double mx = m.dot(x);
  const Eigen::Matrix3d Q = inner ? Eigen::Matrix3d(Qo + m * m.transpose()) : Qo;
  const Eigen::Vector3d q = Q * x;
  const double f = x.dot(q);
  const double g2 = 4.0 * (q(0) * q(0) + q(1) * q(1));
  if (!(g2 > 1e-18)) return false;
  const double g = std::sqrt(g2);
  *r = f / g;
  if (J == nullptr) return true;
  // d/dp of f and of (q0, q1), per parameter: dQ x and x^T dQ x.
  const double u = x(0), v = x(1);
  Eigen::Vector3d dq[8];
  double df[8];
  dq[0] = Eigen::Vector3d(u, 0, 0);  // A
  df[0] = u * u;
  dq[1] = Eigen::Vector3d(0.5 * v, 0.5 * u, 0);  // B
  df[1] = u * v;
  dq[2] = Eigen::Vector3d(0, v, 0);  // C
  df[2] = v * v;
  dq[3] = Eigen::Vector3d(0.5, 0, 0.5 * u);  // D
  df[3] = u;
  dq[4] = Eigen::Vector3d(0, 0.5, 0.5 * v);  // E
  df[4] = v;
  for (int k = 0; k < 3; ++k) {
    if (inner) {
      dq[5 + k] = m * x(k);
      dq[5 + k](k) += mx;
      df[5 + k] = 2.0 * x(k) * mx;
    } else {
      dq[5 + k].setZero();
      df[5 + k] = 0.0;
    }
  }
  for (int j = 0; j < 8; ++j) {
    const double dg = 4.0 * (q(0) * dq[j](0) + q(1) * dq[j](1)) / g;
    (*J)(j) = (df[j] * g - f * dg) / g2;
  }
  return true;
}
}  // namespace

bool FitConcentricCircleImages(const Point2f* po, int no, const Point2f* pi, int ni,
                               const Ellipse& init_outer, double init_ratio, Ellipse* outer,
                               Ellipse* inner, int max_iterations) noexcept {
  if (po == nullptr || no < 5 || ni < 0 || (ni > 0 && pi == nullptr) || outer == nullptr)
    return false;
  if (!init_outer.IsValid() || !(init_ratio > 0 && init_ratio < 1)) return false;
  // Normalised coordinates: origin at the start centre, unit = sqrt(a b).
  const double cx0 = init_outer.cx, cy0 = init_outer.cy;
  const double s = std::sqrt(init_outer.a * init_outer.b);
  if (!(s > 1e-9) || !std::isfinite(s)) return false;
  const Ellipse en{0.0, 0.0, init_outer.a / s, init_outer.b / s, init_outer.theta_rad};
  Eigen::Matrix3d Qo = ConicMatrix(ToConic(en));
  if (!(std::abs(Qo(2, 2)) > 1e-12)) return false;
  Qo /= -Qo(2, 2);  // F = -1: negative inside
  Eigen::Vector3d m(0, 0, std::sqrt(1.0 - init_ratio * init_ratio));
  const int np = ni > 0 ? 8 : 5;
  const double huber = 1.0 / s;  // 1 px
  auto point = [&](int i) {
    const Point2f& p = i < no ? po[i] : pi[i - no];
    return Eigen::Vector3d((p.x - cx0) / s, (p.y - cy0) / s, 1.0);
  };
  auto cost = [&](const Eigen::Matrix3d& Q, const Eigen::Vector3d& mm) {
    double c = 0;
    for (int i = 0; i < no + ni; ++i) {
      double r;
      if (!SampsonResidual(Q, mm, point(i), i >= no, &r, nullptr)) return 1e300;
      const double a = std::abs(r);
      c += a <= huber ? 0.5 * r * r : huber * (a - 0.5 * huber);
    }
    return c;
  };
  double lambda = 1e-3;
  double c0 = cost(Qo, m);
  if (!(c0 < 1e300)) return false;
  for (int it = 0; it < max_iterations; ++it) {
    Eigen::Matrix<double, 8, 8> H = Eigen::Matrix<double, 8, 8>::Zero();
    Eigen::Matrix<double, 8, 1> b = Eigen::Matrix<double, 8, 1>::Zero();
    Eigen::Matrix<double, 8, 1> J;
    for (int i = 0; i < no + ni; ++i) {
      double r;
      if (!SampsonResidual(Qo, m, point(i), i >= no, &r, &J)) return false;
      const double a = std::abs(r);
      const double w = a <= huber ? 1.0 : huber / a;
      H.noalias() += w * J * J.transpose();
      b.noalias() += w * r * J;
    }
    bool improved = false;
    for (int tries = 0; tries < 6 && !improved; ++tries) {
      Eigen::Matrix<double, 8, 8> A = H;
      for (int j = 0; j < 8; ++j) A(j, j) += lambda * (H(j, j) + 1e-12);
      if (np == 5) {
        A.block<3, 3>(5, 5).setIdentity();
        A.block<5, 3>(0, 5).setZero();
        A.block<3, 5>(5, 0).setZero();
      }
      Eigen::Matrix<double, 8, 1> rhs = -b;
      if (np == 5) rhs.tail<3>().setZero();
      const Eigen::Matrix<double, 8, 1> d = A.ldlt().solve(rhs);
      if (!d.allFinite()) return false;
      Eigen::Matrix3d Q2 = Qo;
      Q2(0, 0) += d(0);
      Q2(0, 1) += 0.5 * d(1);
      Q2(1, 0) += 0.5 * d(1);
      Q2(1, 1) += d(2);
      Q2(0, 2) += 0.5 * d(3);
      Q2(2, 0) += 0.5 * d(3);
      Q2(1, 2) += 0.5 * d(4);
      Q2(2, 1) += 0.5 * d(4);
      const Eigen::Vector3d m2 = m + d.tail<3>();
      const double c2 = cost(Q2, m2);
      if (c2 < c0) {
        const double rel = (c0 - c2) / std::max(c0, 1e-300);
        Qo = Q2;
        m = m2;
        c0 = c2;
        lambda = std::max(1e-9, lambda * 0.3);
        improved = true;
        if (rel < 1e-9) it = max_iterations;  // converged
      } else {
        lambda *= 10;
      }
    }
    if (!improved) break;
  }
  // Back to pixels: x_n = N x with N = [1/s 0 -cx0/s; 0 1/s -cy0/s; 0 0 1].
  Eigen::Matrix3d N;
  N << 1 / s, 0, -cx0 / s, 0, 1 / s, -cy0 / s, 0, 0, 1;
  Ellipse eo, ei;
  if (!FromConic(MatrixConic(N.transpose() * Qo * N), &eo)) return false;
  if (ni > 0) {
    const Eigen::Matrix3d Qi = Qo + m * m.transpose();
    if (!FromConic(MatrixConic(N.transpose() * Qi * N), &ei)) return false;
    // Nested: the inner centre inside the outer ellipse and a smaller area.
    if (!(ei.a * ei.b < eo.a * eo.b) || NormalizedRadius(eo, ei.cx, ei.cy) >= 1.0) return false;
    if (inner) *inner = ei.Canonical();
  }
  *outer = eo.Canonical();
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
