// The ring in a virtual level camera: conic de-rotation by the camera attitude, the deck fix and
// its first-order covariance.
#include "deck/estimate/level_view.hpp"

#include <Eigen/Dense>
#include <Eigen/Geometry>
#include <algorithm>
#include <cmath>

namespace deck {
namespace {

bool Fail(std::string* why, const char* m) {
  if (why) *why = m;
  return false;
}

bool Finite(const Ellipse& e) {
  return std::isfinite(e.cx) && std::isfinite(e.cy) && std::isfinite(e.a) && std::isfinite(e.b) &&
         std::isfinite(e.theta_rad);
}

// Conic of the pixel ellipse in normalised camera coordinates (K^T C K), scale-normalised.
Eigen::Matrix3d NormalisedConic(const Ellipse& e, const CameraIntrinsics& K) {
  const Conic q = ToConic(e);
  Eigen::Matrix3d C;
  C << q.A, 0.5 * q.B, 0.5 * q.D,  //
      0.5 * q.B, q.C, 0.5 * q.E,   //
      0.5 * q.D, 0.5 * q.E, q.F;
  Eigen::Matrix3d Km;
  Km << K.fx, 0.0, K.cx, 0.0, K.fy, K.cy, 0.0, 0.0, 1.0;
  return Km.transpose() * C * Km;
}

// Centre, area radius and axis ratio of the conic C (normalised level coordinates).
bool CircleOfConic(Eigen::Matrix3d C, LevelCircle* out) {
  Eigen::Matrix2d M = C.topLeftCorner<2, 2>();
  if (M.trace() < 0.0) {
    C = -C;
    M = -M;
  }
  const double det = M.determinant();
  if (!(det > 0.0) || !std::isfinite(det)) return false;
  const Eigen::Vector2d d = C.topRightCorner<2, 1>();
  const Eigen::Vector2d m0 = -M.inverse() * d;
  const double k = -(C(2, 2) + d.dot(m0));
  if (!(k > 0.0) || !std::isfinite(k)) return false;
  const double tr = M.trace();
  const double disc = std::sqrt(std::max(0.0, 0.25 * tr * tr - det));
  const double l_max = 0.5 * tr + disc, l_min = 0.5 * tr - disc;
  out->x = m0.x();
  out->y = m0.y();
  out->radius = std::sqrt(k / std::sqrt(det));
  out->axis_ratio = l_max > 0.0 ? std::sqrt(std::max(0.0, l_min) / l_max) : 0.0;
  return std::isfinite(out->radius) && out->radius > 0.0;
}

bool Derotate(const Ellipse& e, const CameraIntrinsics& K, const Eigen::Matrix3d& R_w_cam,
              LevelCircle* out) {
  // The ring must lie below the camera: its centre's viewing ray points down.
  const Eigen::Vector3d ray =
      R_w_cam * Eigen::Vector3d((e.cx - K.cx) / K.fx, (e.cy - K.cy) / K.fy, 1.0);
  if (!(ray.z() > 1e-6)) return false;
  const Eigen::Matrix3d C = R_w_cam * NormalisedConic(e, K) * R_w_cam.transpose();
  return CircleOfConic(C / C.norm(), out);
}

bool Fix(const Ellipse& e, const CameraIntrinsics& K, const Eigen::Matrix3d& R_w_cam, double r_m,
         Eigen::Vector3d* p, LevelCircle* lc) {
  LevelCircle c;
  if (!Derotate(e, K, R_w_cam, &c)) return false;
  *p = Eigen::Vector3d(c.x, c.y, 1.0) * (r_m / c.radius);
  if (lc) *lc = c;
  return true;
}

}  // namespace

Eigen::Matrix3d BodyAttitude(double roll_rad, double pitch_rad, double yaw_rad) {
  return (Eigen::AngleAxisd(yaw_rad, Eigen::Vector3d::UnitZ()) *
          Eigen::AngleAxisd(pitch_rad, Eigen::Vector3d::UnitY()) *
          Eigen::AngleAxisd(roll_rad, Eigen::Vector3d::UnitX()))
      .toRotationMatrix();
}

Eigen::Matrix3d CameraAttitude(const Eigen::Matrix3d& R_w_body, const GimbalAngles& joint) {
  const std::array<double, 9> R = BodyFromCameraRotation(joint);
  return R_w_body * Eigen::Map<const Eigen::Matrix<double, 3, 3, Eigen::RowMajor>>(R.data());
}

bool DerotateEllipse(const Ellipse& e_px, const CameraIntrinsics& K, const Eigen::Matrix3d& R_w_cam,
                     LevelCircle* out) noexcept {
  if (!e_px.IsValid() || !R_w_cam.allFinite()) return false;
  return Derotate(e_px, K, R_w_cam, out);
}

bool EllipseNoiseParams::IsValid(std::string* why) const {
  if (!(std::isfinite(center_sigma_px) && center_sigma_px > 0))
    return Fail(why, "EllipseNoiseParams.center_sigma_px must be > 0");
  if (!(std::isfinite(axis_sigma_px) && axis_sigma_px > 0))
    return Fail(why, "EllipseNoiseParams.axis_sigma_px must be > 0");
  if (!(std::isfinite(angle_sigma_rad) && angle_sigma_rad > 0))
    return Fail(why, "EllipseNoiseParams.angle_sigma_rad must be > 0");
  if (!(std::isfinite(angle_roundness_rad_px) && angle_roundness_rad_px >= 0))
    return Fail(why, "EllipseNoiseParams.angle_roundness_rad_px must be >= 0");
  if (!(std::isfinite(border_cut_gain) && border_cut_gain >= 0))
    return Fail(why, "EllipseNoiseParams.border_cut_gain must be >= 0");
  return true;
}

EllipseCov EllipseNoiseCovariance(const Ellipse& e, const EllipseNoiseParams& p,
                                  double visible_fraction) noexcept {
  const double vf = std::isfinite(visible_fraction) ? std::clamp(visible_fraction, 0.0, 1.0) : 0.0;
  const double k = 1.0 + p.border_cut_gain * (1.0 - vf);
  const double ab = std::isfinite(e.a - e.b) ? std::abs(e.a - e.b) : 0.0;
  const double s_theta = p.angle_sigma_rad + p.angle_roundness_rad_px / std::max(ab, 0.5);
  EllipseCov C = EllipseCov::Zero();
  C(0, 0) = C(1, 1) = k * k * p.center_sigma_px * p.center_sigma_px;
  C(2, 2) = C(3, 3) = k * k * p.axis_sigma_px * p.axis_sigma_px;
  C(4, 4) = k * k * s_theta * s_theta;
  return C;
}

bool ProjectLevelCircle(const Eigen::Vector3d& p, double r_m, const CameraIntrinsics& K,
                        const Eigen::Matrix3d& R_w_cam, Ellipse* out_px) noexcept {
  if (!p.allFinite() || !R_w_cam.allFinite() || !(p.z() > 0.0) || !(r_m > 0.0)) return false;
  // Every point of the circle must be in front of the camera.
  const Eigen::Vector3d q = R_w_cam.transpose() * p;
  const Eigen::Vector3d zc = R_w_cam.transpose().row(2).transpose();  // camera axis, world
  if (!(q.z() - r_m * zc.head<2>().norm() > 1e-6)) return false;
  const double x0 = p.x() / p.z(), y0 = p.y() / p.z(), rho = r_m / p.z();
  Eigen::Matrix3d Cw;
  Cw << 1.0, 0.0, -x0, 0.0, 1.0, -y0, -x0, -y0, x0 * x0 + y0 * y0 - rho * rho;
  const Eigen::Matrix3d Cn = R_w_cam.transpose() * Cw * R_w_cam;
  Eigen::Matrix3d Ki;
  Ki << 1.0 / K.fx, 0.0, -K.cx / K.fx, 0.0, 1.0 / K.fy, -K.cy / K.fy, 0.0, 0.0, 1.0;
  Eigen::Matrix3d C = Ki.transpose() * Cn * Ki;
  C /= C.norm();
  const Conic c{C(0, 0), 2.0 * C(0, 1), C(1, 1), 2.0 * C(0, 2), 2.0 * C(1, 2), C(2, 2)};
  return FromConic(c, out_px);
}

namespace {

using Vec5 = Eigen::Matrix<double, 5, 1>;

// Centre and shape matrix S = R diag(a^2, b^2) R^T of an ellipse: continuous through a = b.
Vec5 ShapeParams(const Ellipse& e) {
  const double c = std::cos(e.theta_rad), s = std::sin(e.theta_rad);
  const double a2 = e.a * e.a, b2 = e.b * e.b;
  Vec5 v;
  v << e.cx, e.cy, a2 * c * c + b2 * s * s, (a2 - b2) * s * c, a2 * s * s + b2 * c * c;
  return v;
}

// d ShapeParams / d (cx, cy, a, b, theta).
Eigen::Matrix<double, 5, 5> ShapeJacobian(const Ellipse& e) {
  const double c = std::cos(e.theta_rad), s = std::sin(e.theta_rad);
  const double a = e.a, b = e.b, d = a * a - b * b;
  Eigen::Matrix<double, 5, 5> J = Eigen::Matrix<double, 5, 5>::Zero();
  J(0, 0) = 1.0;
  J(1, 1) = 1.0;
  J(2, 2) = 2 * a * c * c, J(2, 3) = 2 * b * s * s, J(2, 4) = -2 * d * s * c;
  J(3, 2) = 2 * a * s * c, J(3, 3) = -2 * b * s * c, J(3, 4) = d * (c * c - s * s);
  J(4, 2) = 2 * a * s * s, J(4, 3) = 2 * b * c * c, J(4, 4) = 2 * d * s * c;
  return J;
}

bool Predict(const Eigen::Vector3d& p, double r, const CameraIntrinsics& K,
             const Eigen::Matrix3d& R, Vec5* out) {
  Ellipse e;
  if (!ProjectLevelCircle(p, r, K, R, &e)) return false;
  *out = ShapeParams(e);
  return true;
}

// Jacobian of the predicted shape params over the position (central differences).
bool PositionJacobian(const Eigen::Vector3d& p, double r, const CameraIntrinsics& K,
                      const Eigen::Matrix3d& R, Eigen::Matrix<double, 5, 3>* J) {
  const double h = 1e-5 * std::max(1.0, p.norm());
  for (int i = 0; i < 3; ++i) {
    Vec5 fp, fm;
    const Eigen::Vector3d d = h * Eigen::Vector3d::Unit(i);
    if (!Predict(p + d, r, K, R, &fp) || !Predict(p - d, r, K, R, &fm)) return false;
    J->col(i) = (fp - fm) / (2.0 * h);
  }
  return true;
}

// Jacobian of the predicted shape params over a small world rotation of the camera.
bool AttitudeJacobian(const Eigen::Vector3d& p, double r, const CameraIntrinsics& K,
                      const Eigen::Matrix3d& R, Eigen::Matrix<double, 5, 3>* J) {
  const double h = 1e-6;
  for (int i = 0; i < 3; ++i) {
    Vec5 fp, fm;
    const Eigen::Matrix3d Rp = Eigen::AngleAxisd(h, Eigen::Vector3d::Unit(i)).toRotationMatrix();
    if (!Predict(p, r, K, Rp * R, &fp) || !Predict(p, r, K, Rp.transpose() * R, &fm)) return false;
    J->col(i) = (fp - fm) / (2.0 * h);
  }
  return true;
}

bool FitLevelCircle(const Ellipse& e_meas, const EllipseCov& cov, const CameraIntrinsics& K,
                    const Eigen::Matrix3d& R, const Eigen::Vector3d& att_sigma, double r,
                    DeckFix* out) {
  // The measurement in shape space, axes in canonical order (a >= b): swap the covariance too.
  Ellipse e = e_meas;
  EllipseCov C = cov;
  if (e.a < e.b) {
    std::swap(e.a, e.b);
    e.theta_rad += 0.5 * 3.14159265358979323846;
    for (int k = 0; k < 5; ++k) std::swap(C(2, k), C(3, k));
    for (int k = 0; k < 5; ++k) std::swap(C(k, 2), C(k, 3));
  }
  const Vec5 z = ShapeParams(e);
  const Eigen::Matrix<double, 5, 5> Js = ShapeJacobian(e);
  Eigen::Matrix<double, 5, 5> S = Js * C * Js.transpose();
  // Floor on the shape noise (at a = b the angle's noise maps to nothing and S is singular):
  // 0.3% of the shape scale.
  const double floor = 1e-5 * e.a * e.a * e.a * e.a;
  for (int k = 2; k < 5; ++k) S(k, k) += floor;
  Eigen::Vector3d p = out->p_cam_deck_w_m;
  Eigen::Matrix<double, 5, 3> Ja;
  if (!AttitudeJacobian(p, r, K, R, &Ja)) return false;
  S += Ja * att_sigma.cwiseAbs2().asDiagonal() * Ja.transpose();
  const Eigen::LDLT<Eigen::Matrix<double, 5, 5>> W(S);
  if (W.info() != Eigen::Success) return false;
  Eigen::Matrix<double, 5, 3> J;
  Vec5 f;
  double chi2 = 0.0;
  int it = 0;
  for (; it < 8; ++it) {
    if (!Predict(p, r, K, R, &f) || !PositionJacobian(p, r, K, R, &J)) return false;
    const Vec5 res = z - f;
    const Eigen::Matrix3d N = J.transpose() * W.solve(J);
    const Eigen::Vector3d g = J.transpose() * W.solve(res);
    Eigen::Vector3d dp = N.ldlt().solve(g);
    if (!dp.allFinite()) return false;
    // Keep the circle in front of the camera: at most halve the depth per step.
    const double lim = 0.5 * p.z();
    if (dp.norm() > lim) dp *= lim / dp.norm();
    p += dp;
    if (dp.norm() < 1e-7 * p.norm()) {
      ++it;
      break;
    }
  }
  if (!Predict(p, r, K, R, &f) || !PositionJacobian(p, r, K, R, &J)) return false;
  const Vec5 res = z - f;
  chi2 = res.dot(W.solve(res));
  const Eigen::Matrix3d N = J.transpose() * W.solve(J);
  const Eigen::Matrix3d cov_p = N.inverse();
  if (!cov_p.allFinite() || !p.allFinite()) return false;
  // At the optimum J^T W r = 0; a camera rotation d moves the prediction by Ja d, so the fix
  // moves by -(J^T W J)^-1 J^T W Ja d.
  if (!AttitudeJacobian(p, r, K, R, &Ja)) return false;
  out->d_p_d_attitude = -cov_p * (J.transpose() * W.solve(Ja));
  out->p_cam_deck_w_m = p;
  out->cov_m2 = 0.5 * (cov_p + cov_p.transpose());
  out->fit_chi2 = chi2;
  out->iterations = it;
  return true;
}

}  // namespace

bool DeckFixFromEllipse(const Ellipse& e_px, const EllipseCov& cov_px, const CameraIntrinsics& K,
                        const Eigen::Matrix3d& R_w_cam, const Eigen::Vector3d& attitude_sigma_rad,
                        double ring_radius_m, DeckFix* out, DeckFixMethod method) noexcept {
  *out = DeckFix{};
  if (!e_px.IsValid() || !Finite(e_px) || !cov_px.allFinite() || !R_w_cam.allFinite() ||
      !attitude_sigma_rad.allFinite() || !(std::isfinite(ring_radius_m) && ring_radius_m > 0))
    return false;
  Eigen::Vector3d p;
  if (!Fix(e_px, K, R_w_cam, ring_radius_m, &p, &out->level)) return false;
  out->p_cam_deck_w_m = p;
  if (method == DeckFixMethod::kLevelCircleFit) {
    DeckFix fit = *out;
    if (FitLevelCircle(e_px, cov_px, K, R_w_cam, attitude_sigma_rad, ring_radius_m, &fit)) {
      *out = fit;
      out->ok = true;
      return true;
    }
    // The fit failed (degenerate view): fall back to the closed form below.
  }
  // Jacobian of the closed-form fix over (cx, cy, a, b, theta) and a small world rotation of
  // the camera, by central differences (steps far above rounding, far below the noise).
  Eigen::Matrix<double, 3, 8> J;
  const double h_px = 1e-3 * std::max(1.0, 0.01 * std::max(e_px.a, e_px.b));
  const double steps[8] = {h_px, h_px, h_px, h_px, 1e-5, 1e-6, 1e-6, 1e-6};
  for (int i = 0; i < 8; ++i) {
    Eigen::Vector3d pp, pm;
    Ellipse ep = e_px, em = e_px;
    Eigen::Matrix3d Rp = R_w_cam, Rm = R_w_cam;
    const double h = steps[i];
    switch (i) {
      case 0:
        ep.cx += h, em.cx -= h;
        break;
      case 1:
        ep.cy += h, em.cy -= h;
        break;
      case 2:
        ep.a += h, em.a -= h;
        break;
      case 3:
        ep.b += h, em.b -= h;
        break;
      case 4:
        ep.theta_rad += h, em.theta_rad -= h;
        break;
      default: {
        const Eigen::Vector3d axis = Eigen::Vector3d::Unit(i - 5);
        Rp = Eigen::AngleAxisd(h, axis).toRotationMatrix() * R_w_cam;
        Rm = Eigen::AngleAxisd(-h, axis).toRotationMatrix() * R_w_cam;
      }
    }
    if (!Fix(ep, K, Rp, ring_radius_m, &pp, nullptr) ||
        !Fix(em, K, Rm, ring_radius_m, &pm, nullptr))
      return false;
    J.col(i) = (pp - pm) / (2.0 * h);
  }
  Eigen::Matrix<double, 8, 8> S = Eigen::Matrix<double, 8, 8>::Zero();
  S.topLeftCorner<5, 5>() = cov_px;
  for (int i = 0; i < 3; ++i) S(5 + i, 5 + i) = attitude_sigma_rad(i) * attitude_sigma_rad(i);
  out->cov_m2 = J * S * J.transpose();
  out->d_p_d_attitude = J.rightCols<3>();
  out->ok = out->cov_m2.allFinite();
  return out->ok;
}

}  // namespace deck
