// Circle pose from the ring's ellipse: the two plane solutions of the viewing cone, the
// ambiguity test with the cross, and the covariance.
#include "deck/pose/deck_pose.hpp"

#include <algorithm>
#include <cmath>

#include <Eigen/Dense>

namespace deck {
namespace {

constexpr double kPi = 3.14159265358979323846;
constexpr int kMaxCross = 64;

Eigen::Vector3d E(const Vec3d& v) { return {v[0], v[1], v[2]}; }
Vec3d A(const Eigen::Vector3d& v) { return {v.x(), v.y(), v.z()}; }

double AngleDeg(const Vec3d& a, const Vec3d& b) {
  const double c = std::clamp(E(a).normalized().dot(E(b).normalized()), -1.0, 1.0);
  return std::acos(c) * 180.0 / kPi;
}

// Bilinear sample of an 8-bit view at (x, y) (pixel centres at integers); false outside.
bool Sample(const ImageView& im, double x, double y, double* v) {
  if (!(x >= 0 && y >= 0 && x < im.width - 1 && y < im.height - 1)) return false;
  const int xi = static_cast<int>(x), yi = static_cast<int>(y);
  const double fx = x - xi, fy = y - yi;
  const std::uint8_t* r0 = im.row(yi) + xi;
  const std::uint8_t* r1 = r0 + im.stride_bytes;
  const double top = r0[0] + fx * (r0[1] - r0[0]);
  const double bot = r1[0] + fx * (r1[1] - r1[0]);
  *v = top + fy * (bot - top);
  return true;
}

// Camera-frame point -> original (distorted) px; false behind the camera.
bool ProjectToOriginal(const CameraModel& cam, const Eigen::Vector3d& X, double* u, double* v) {
  if (!(X.z() > 1e-9)) return false;
  double xd, yd;
  cam.Distort(X.x() / X.z(), X.y() / X.z(), &xd, &yd);
  *u = cam.K.fx * xd + cam.K.cx;
  *v = cam.K.fy * yd + cam.K.cy;
  return std::isfinite(*u) && std::isfinite(*v);
}

// Point symmetry of the disc inside the ring about the deck centre, seen through a solution:
// mean |I(q) - I(-q)| over plane points q, relative to the spread of the samples (p90 - p10).
// Returns -1 when too few symmetric pairs are in view.
double CrossAsymmetry(const ImageView& im, const CameraModel& cam, const CirclePoseSolution& s,
                      double disc_radius_m, int n) {
  if (im.empty()) return -1.0;
  n = std::clamp(n, 8, kMaxCross);
  const Eigen::Vector3d N = E(s.n_cam).normalized(), P = E(s.p_cam_m);
  Eigen::Vector3d e1 = N.cross(Eigen::Vector3d::UnitX());
  if (e1.norm() < 0.3) e1 = N.cross(Eigen::Vector3d::UnitY());
  e1.normalize();
  const Eigen::Vector3d e2 = N.cross(e1);
  float vals[kMaxCross * kMaxCross];
  int nv = 0, pairs = 0, total = 0;
  double sum = 0;
  for (int i = 0; i < n; ++i) {
    for (int j = 0; j < n / 2; ++j) {  // half the grid: each pair once
      const double qx = disc_radius_m * (2.0 * (i + 0.5) / n - 1.0);
      const double qy = disc_radius_m * (2.0 * (j + 0.5) / n - 1.0);
      if (qx * qx + qy * qy > disc_radius_m * disc_radius_m) continue;
      ++total;
      const Eigen::Vector3d d = qx * e1 + qy * e2;
      double u1, v1, u2, v2, i1, i2;
      if (!ProjectToOriginal(cam, P + d, &u1, &v1) || !ProjectToOriginal(cam, P - d, &u2, &v2))
        continue;
      if (!Sample(im, u1, v1, &i1) || !Sample(im, u2, v2, &i2)) continue;
      sum += std::abs(i1 - i2);
      ++pairs;
      vals[nv++] = static_cast<float>(i1);
      vals[nv++] = static_cast<float>(i2);
    }
  }
  if (pairs < 16 || pairs < total / 4) return -1.0;
  const int k10 = nv / 10, k90 = nv - 1 - nv / 10;
  std::nth_element(vals, vals + k10, vals + nv);
  const double lo = vals[k10];
  std::nth_element(vals, vals + k90, vals + nv);
  const double hi = vals[k90];
  const double spread = std::max(8.0, hi - lo);
  return sum / pairs / spread;
}

// Picks the solution of `sols` nearest in normal to `ref`.
int Nearest(const CirclePoseSolution sols[2], int n, const Vec3d& ref) {
  if (n < 2) return 0;
  return E(sols[0].n_cam).dot(E(ref)) >= E(sols[1].n_cam).dot(E(ref)) ? 0 : 1;
}

Eigen::Matrix<double, 6, 1> PoseVector(const CirclePoseSolution& s) {
  Eigen::Matrix<double, 6, 1> v;
  v << s.p_cam_m[0], s.p_cam_m[1], s.p_cam_m[2], s.n_cam[0], s.n_cam[1], s.n_cam[2];
  return v;
}

}  // namespace

const char* PoseAmbiguityName(PoseAmbiguity a) {
  switch (a) {
    case PoseAmbiguity::kUnique:
      return "unique";
    case PoseAmbiguity::kCross:
      return "cross";
    case PoseAmbiguity::kGravity:
      return "gravity";
    case PoseAmbiguity::kUnresolved:
      return "unresolved";
  }
  return "?";
}

bool DeckPoseParams::IsValid(std::string* why) const {
  auto fail = [why](const char* m) {
    if (why) *why = m;
    return false;
  };
  if (!(ring_outer_radius_m > 0) || !std::isfinite(ring_outer_radius_m))
    return fail("DeckPoseParams.ring_outer_radius_m must be finite and > 0");
  if (!(ring_inner_ratio > 0 && ring_inner_ratio < 1))
    return fail("DeckPoseParams.ring_inner_ratio must be in (0, 1)");
  if (!(edge_noise_px > 0) || !std::isfinite(edge_noise_px))
    return fail("DeckPoseParams.edge_noise_px must be finite and > 0");
  if (!(unique_angle_deg >= 0)) return fail("DeckPoseParams.unique_angle_deg must be >= 0");
  if (!(cross_min_margin >= 0)) return fail("DeckPoseParams.cross_min_margin must be >= 0");
  if (!(cross_samples >= 8 && cross_samples <= 128))
    return fail("DeckPoseParams.cross_samples must be in [8, 128]");
  return true;
}

int SolveCirclePose(const Ellipse& e, const CameraIntrinsics& K, double radius_m,
                    CirclePoseSolution out[2]) {
  if (!e.IsValid() || !(radius_m > 0) || !(K.fx > 0) || !(K.fy > 0)) return 0;
  // Conic in pixels -> viewing cone X^T Q X = 0 in the camera frame (Q = K^T C K). The conic is
  // built in coordinates centred on the ellipse and scaled by its size, for conditioning.
  const Conic c = ToConic(e);
  Eigen::Matrix3d C;
  C << c.A, c.B / 2, c.D / 2, c.B / 2, c.C, c.E / 2, c.D / 2, c.E / 2, c.F;
  Eigen::Matrix3d Km;
  Km << K.fx, 0, K.cx, 0, K.fy, K.cy, 0, 0, 1;
  Eigen::Matrix3d Q = Km.transpose() * C * Km;
  const double qn = Q.norm();
  if (!(qn > 0) || !std::isfinite(qn)) return 0;
  Q /= qn;
  Eigen::SelfAdjointEigenSolver<Eigen::Matrix3d> es(Q);
  Eigen::Vector3d lam = es.eigenvalues();
  Eigen::Matrix3d V = es.eigenvectors();
  int npos = (lam.array() > 0).count();
  if (npos == 1) {  // make two eigenvalues positive
    Q = -Q;
    lam = -lam;
    // ascending order reverses
    lam = Eigen::Vector3d(lam(2), lam(1), lam(0));
    V = Eigen::Matrix3d(V.rowwise().reverse());
    npos = 2;
  }
  if (npos != 2 || !(lam(0) < 0)) return 0;
  const double l3 = lam(0), l2 = lam(1), l1 = lam(2);  // l1 >= l2 > 0 > l3
  const Eigen::Vector3d v1 = V.col(2), v3 = V.col(0);
  const double h = std::sqrt(std::max(0.0, (l1 - l2) / (l1 - l3)));
  const double g = std::sqrt(std::max(0.0, (l2 - l3) / (l1 - l3)));
  const Eigen::Matrix3d Qi = Q.inverse();
  for (int k = 0; k < 2; ++k) {
    Eigen::Vector3d n = (k == 0 ? h : -h) * v1 + g * v3;
    n.normalize();
    // Centre of the section: its image is the pole of the plane's vanishing line.
    const Eigen::Vector3d m = Qi * n;
    const double nm = n.dot(m);
    if (!(std::abs(nm) > 1e-15)) return 0;
    Eigen::Vector3d Xc1 = m / nm;  // on the plane n . X = 1
    Eigen::Vector3d u = n.cross(Eigen::Vector3d::UnitX());
    if (u.norm() < 0.3) u = n.cross(Eigen::Vector3d::UnitY());
    u.normalize();
    const double quu = u.dot(Q * u), qcc = Xc1.dot(Q * Xc1);
    if (!(quu > 0) || !(qcc < 0)) return 0;
    const double rho = std::sqrt(-qcc / quu);  // section radius on n . X = 1
    Eigen::Vector3d Xc = (radius_m / rho) * Xc1;
    if (Xc.z() < 0) Xc = -Xc;
    if (n.dot(Xc) > 0) n = -n;  // towards the camera
    out[k].p_cam_m = A(Xc);
    out[k].n_cam = A(n);
    if (!std::isfinite(Xc.norm()) || !std::isfinite(n.norm())) return 0;
  }
  return 2;
}

bool RingEllipseCovariance(const Ellipse& e, const CameraModel& cam, double sigma,
                           std::array<double, 25>* cov) noexcept {
  if (!e.IsValid() || !(sigma > 0)) return false;
  const int n = 720;
  const double c = std::cos(e.theta_rad), s = std::sin(e.theta_rad);
  Eigen::Matrix<double, 5, 5> H = Eigen::Matrix<double, 5, 5>::Zero();
  const int W = cam.K.width, Ht = cam.K.height;
  double prev_u = 0, prev_v = 0;
  bool have_prev = false;
  int used = 0;
  for (int k = 0; k <= n; ++k) {
    const double t = 2 * kPi * k / n;
    const double ct = std::cos(t), st = std::sin(t);
    const double pu = e.cx + c * e.a * ct - s * e.b * st;
    const double pv = e.cy + s * e.a * ct + c * e.b * st;
    // Outward unit normal in undistorted px.
    double nx = c * ct / e.a - s * st / e.b, ny = s * ct / e.a + c * st / e.b;
    const double nl = std::hypot(nx, ny);
    nx /= nl;
    ny /= nl;
    const double xn = (pu - cam.K.cx) / cam.K.fx, yn = (pv - cam.K.cy) / cam.K.fy;
    double xd, yd, J[4];
    cam.Distort(xn, yn, &xd, &yd, J);
    const double u = cam.K.fx * xd + cam.K.cx, v = cam.K.fy * yd + cam.K.cy;
    const bool inside = u >= 0 && v >= 0 && u <= W - 1 && v <= Ht - 1;
    const double ds = have_prev ? std::hypot(u - prev_u, v - prev_v) : 0.0;
    prev_u = u;
    prev_v = v;
    have_prev = true;
    if (k == 0 || !inside) continue;
    // Pixel Jacobian d(original px)/d(undistorted px) and magnification along the normal.
    const double jx = cam.K.fx * (J[0] * nx / cam.K.fx + J[1] * ny / cam.K.fy);
    const double jy = cam.K.fy * (J[2] * nx / cam.K.fx + J[3] * ny / cam.K.fy);
    const double mag = std::hypot(jx, jy);
    if (!(mag > 1e-9)) continue;
    const double su = sigma / mag;  // noise of the normal distance in undistorted px
    Eigen::Matrix<double, 1, 5> r;
    // d p / d (cx, cy, a, b, theta), projected on the normal.
    const double dax = c * ct, day = s * ct;
    const double dbx = -s * st, dby = c * st;
    const double dtx = -s * e.a * ct - c * e.b * st, dty = c * e.a * ct - s * e.b * st;
    r << nx, ny, nx * dax + ny * day, nx * dbx + ny * dby, nx * dtx + ny * dty;
    H += (ds / (su * su)) * r.transpose() * r;
    ++used;
  }
  if (used < 10) return false;
  Eigen::FullPivLU<Eigen::Matrix<double, 5, 5>> lu(H);
  if (!lu.isInvertible()) return false;
  const Eigen::Matrix<double, 5, 5> S = lu.inverse();
  for (int i = 0; i < 25; ++i) (*cov)[i] = S(i / 5, i % 5);
  return S.allFinite();
}

DeckPose EstimateDeckPose(const ImageView& image, const Ellipse& ring, const CameraModel& cam,
                          const DeckPoseParams& pp, const Vec3d* gravity_cam) noexcept {
  DeckPose pose;
  CirclePoseSolution sol[2];
  if (SolveCirclePose(ring, cam.K, pp.ring_outer_radius_m, sol) != 2) return pose;
  const double disc = 0.92 * pp.ring_inner_ratio * pp.ring_outer_radius_m;
  const double a0 = CrossAsymmetry(image, cam, sol[0], disc, pp.cross_samples);
  const double a1 = CrossAsymmetry(image, cam, sol[1], disc, pp.cross_samples);
  int pick = 0;
  const bool cross_ok = a0 >= 0 && a1 >= 0;
  if (cross_ok) pick = a0 <= a1 ? 0 : 1;
  if (AngleDeg(sol[0].n_cam, sol[1].n_cam) < pp.unique_angle_deg) {
    pose.resolved_by = PoseAmbiguity::kUnique;
  } else if (cross_ok && std::abs(a0 - a1) >= pp.cross_min_margin) {
    pose.resolved_by = PoseAmbiguity::kCross;
  } else if (gravity_cam && E(*gravity_cam).norm() > 0) {
    const Vec3d up = A(-E(*gravity_cam).normalized());
    pick = Nearest(sol, 2, up);
    pose.resolved_by = PoseAmbiguity::kGravity;
  } else {
    pose.resolved_by = PoseAmbiguity::kUnresolved;
  }
  const CirclePoseSolution& best = sol[pick];
  pose.p_cam_deck_m = best.p_cam_m;
  pose.n_cam_deck = best.n_cam;
  pose.other = sol[1 - pick];
  pose.cross_asymmetry = pick == 0 ? a0 : a1;
  pose.cross_asymmetry_other = pick == 0 ? a1 : a0;
  pose.range_m = E(best.p_cam_m).norm();
  pose.valid = std::isfinite(pose.range_m);
  // Covariance: the ellipse's, through a central-difference Jacobian of the chosen branch.
  std::array<double, 25> ce;
  if (pose.valid && RingEllipseCovariance(ring, cam, pp.edge_noise_px, &ce)) {
    Eigen::Matrix<double, 6, 5> Jp;
    const double steps[5] = {1e-3, 1e-3, 1e-3, 1e-3, 1e-5};
    bool ok = true;
    for (int j = 0; j < 5 && ok; ++j) {
      Ellipse ep = ring, em = ring;
      double* fp[5] = {&ep.cx, &ep.cy, &ep.a, &ep.b, &ep.theta_rad};
      double* fm[5] = {&em.cx, &em.cy, &em.a, &em.b, &em.theta_rad};
      *fp[j] += steps[j];
      *fm[j] -= steps[j];
      CirclePoseSolution sp[2], sm[2];
      if (SolveCirclePose(ep, cam.K, pp.ring_outer_radius_m, sp) != 2 ||
          SolveCirclePose(em, cam.K, pp.ring_outer_radius_m, sm) != 2) {
        ok = false;
        break;
      }
      const CirclePoseSolution& a = sp[Nearest(sp, 2, best.n_cam)];
      const CirclePoseSolution& b = sm[Nearest(sm, 2, best.n_cam)];
      Jp.col(j) = (PoseVector(a) - PoseVector(b)) / (2 * steps[j]);
    }
    if (ok) {
      Eigen::Matrix<double, 5, 5> Se;
      for (int i = 0; i < 25; ++i) Se(i / 5, i % 5) = ce[i];
      const Eigen::Matrix<double, 6, 6> Sp = Jp * Se * Jp.transpose();
      for (int i = 0; i < 9; ++i) {
        pose.cov_p_m2[i] = Sp(i / 3, i % 3);
        pose.cov_n[i] = Sp(3 + i / 3, 3 + i % 3);
      }
      Eigen::SelfAdjointEigenSolver<Eigen::Matrix3d> es(Sp.topLeftCorner<3, 3>());
      pose.position_std_m = std::sqrt(std::max(0.0, es.eigenvalues()(2)));
    }
  }
  return pose;
}

}  // namespace deck
