// Deck motion estimator: a fixed-size Kalman filter (Singer model per axis, odometry velocity as
// input) over ring fixes, centre bearings and nadir laser ranges.
#include "deck/estimate/deck_estimator.hpp"

#include <Eigen/Dense>
#include <Eigen/Geometry>
#include <algorithm>
#include <cmath>

#include "deck/core/status.hpp"

namespace deck {
namespace {

bool Fail(std::string* why, const char* m) {
  if (why) *why = m;
  return false;
}
bool Pos(double x) { return std::isfinite(x) && x > 0; }
bool NonNeg(double x) { return std::isfinite(x) && x >= 0; }

Eigen::Matrix3d Skew(const Eigen::Vector3d& t) {
  Eigen::Matrix3d S;
  S << 0, -t.z(), t.y(), t.z(), 0, -t.x(), -t.y(), t.x(), 0;
  return S;
}

double MaxEig2(const Eigen::Matrix2d& M) {
  const double tr = M.trace(), det = M.determinant();
  return 0.5 * tr + std::sqrt(std::max(0.0, 0.25 * tr * tr - det));
}

}  // namespace

const char* ToString(EstimatorUpdate u) {
  switch (u) {
    case EstimatorUpdate::kAccepted:
      return "accepted";
    case EstimatorUpdate::kInitialized:
      return "initialized";
    case EstimatorUpdate::kReinitialized:
      return "reinitialized";
    case EstimatorUpdate::kGated:
      return "gated";
    case EstimatorUpdate::kNotInitialized:
      return "not initialized";
    case EstimatorUpdate::kOutOfDeck:
      return "off the deck";
    case EstimatorUpdate::kInvalidInput:
      return "invalid input";
  }
  return "?";
}

bool DeckEstimatorParams::IsValid(std::string* why) const {
  std::string w;
  if (!K.IsValid(&w)) {
    if (why) *why = "DeckEstimatorParams.K: " + w;
    return false;
  }
  if (!Pos(ring_radius_m)) return Fail(why, "DeckEstimatorParams.ring_radius_m must be > 0");
  if (!t_body_cam_m.allFinite())
    return Fail(why, "DeckEstimatorParams.t_body_cam_m must be finite");
  if (!ellipse_noise.IsValid(&w)) {
    if (why) *why = "DeckEstimatorParams." + w;
    return false;
  }
  if (!(attitude_sigma_rad.allFinite() && (attitude_sigma_rad.array() >= 0).all()))
    return Fail(why, "DeckEstimatorParams.attitude_sigma_rad must be finite and >= 0");
  if (!(attitude_bias_sigma_rad.allFinite() && (attitude_bias_sigma_rad.array() >= 0).all()))
    return Fail(why, "DeckEstimatorParams.attitude_bias_sigma_rad must be finite and >= 0");
  if (!Pos(attitude_bias_tau_s))
    return Fail(why, "DeckEstimatorParams.attitude_bias_tau_s must be > 0");
  if (!Pos(laser_sigma_m)) return Fail(why, "DeckEstimatorParams.laser_sigma_m must be > 0");
  if (!Pos(laser_max_offset_m))
    return Fail(why, "DeckEstimatorParams.laser_max_offset_m must be > 0");
  if (!Pos(accel_sigma_m_s2)) return Fail(why, "DeckEstimatorParams.accel_sigma_m_s2 must be > 0");
  if (!Pos(vertical_accel_sigma_m_s2))
    return Fail(why, "DeckEstimatorParams.vertical_accel_sigma_m_s2 must be > 0");
  if (!Pos(accel_tau_s)) return Fail(why, "DeckEstimatorParams.accel_tau_s must be > 0");
  if (!NonNeg(odom_velocity_sigma_m_s))
    return Fail(why, "DeckEstimatorParams.odom_velocity_sigma_m_s must be >= 0");
  if (!Pos(odom_velocity_tau_s))
    return Fail(why, "DeckEstimatorParams.odom_velocity_tau_s must be > 0");
  if (!Pos(init_velocity_sigma_m_s))
    return Fail(why, "DeckEstimatorParams.init_velocity_sigma_m_s must be > 0");
  if (!Pos(init_accel_sigma_m_s2))
    return Fail(why, "DeckEstimatorParams.init_accel_sigma_m_s2 must be > 0");
  if (!Pos(gate_fix_chi2) || !Pos(gate_bearing_chi2) || !Pos(gate_laser_chi2))
    return Fail(why, "DeckEstimatorParams.gate_*_chi2 must be > 0");
  if (max_rejected_fixes < 1)
    return Fail(why, "DeckEstimatorParams.max_rejected_fixes must be >= 1");
  if (!Pos(max_coast_s)) return Fail(why, "DeckEstimatorParams.max_coast_s must be > 0");
  if (!Pos(max_dt_s)) return Fail(why, "DeckEstimatorParams.max_dt_s must be > 0");
  return true;
}

double DeckEstimate::position_sigma_m() const {
  return std::sqrt(std::max(0.0, MaxEig2(covariance.topLeftCorner<2, 2>())));
}
double DeckEstimate::velocity_sigma_m_s() const {
  return std::sqrt(std::max(0.0, MaxEig2(covariance.block<2, 2>(3, 3))));
}

DeckEstimator::DeckEstimator(const DeckEstimatorParams& params) : p_(params) {
  std::string why;
  DECK_ENSURE(p_.IsValid(&why), "DeckEstimator: invalid DeckEstimatorParams (check IsValid)");
  for (int i = 0; i < 3; ++i)
    P_(9 + i, 9 + i) = p_.attitude_bias_sigma_rad(i) * p_.attitude_bias_sigma_rad(i);
}

void DeckEstimator::SetVelocityPrior(const Eigen::Vector3d& v_w_m_s, double sigma_m_s) noexcept {
  if (!v_w_m_s.allFinite() || !Pos(sigma_m_s)) return;
  have_prior_ = true;
  prior_v_ = v_w_m_s;
  prior_sigma_ = sigma_m_s;
}

void DeckEstimator::ClearVelocityPrior() noexcept { have_prior_ = false; }

void DeckEstimator::Reset() noexcept {
  const DeckEstimatorParams p = p_;
  *this = DeckEstimator(p);
}

void DeckEstimator::PredictStep(double dt, const Eigen::Vector3d& v_uav_mean) {
  const double alpha = 1.0 / p_.accel_tau_s;
  const double e = std::exp(-alpha * dt);
  const double f13 = (alpha * dt - 1.0 + e) / (alpha * alpha);
  const double f23 = (1.0 - e) / alpha;
  const double eb = std::exp(-dt / p_.attitude_bias_tau_s);
  MatN F = MatN::Identity();
  MatN Q = MatN::Zero();
  const double dt2 = dt * dt, dt3 = dt2 * dt, dt4 = dt3 * dt, dt5 = dt4 * dt;
  const double q_odom =
      2.0 * p_.odom_velocity_sigma_m_s * p_.odom_velocity_sigma_m_s * p_.odom_velocity_tau_s * dt;
  for (int i = 0; i < 3; ++i) {
    F(i, 3 + i) = dt;
    F(i, 6 + i) = f13;
    F(3 + i, 6 + i) = f23;
    F(6 + i, 6 + i) = e;
    F(9 + i, 9 + i) = eb;
    const double sa = i < 2 ? p_.accel_sigma_m_s2 : p_.vertical_accel_sigma_m_s2;
    const double q = 2.0 * sa * sa * alpha;  // jerk spectral density of the Singer model
    Q(i, i) = q * dt5 / 20.0 + q_odom;
    Q(i, 3 + i) = Q(3 + i, i) = q * dt4 / 8.0;
    Q(i, 6 + i) = Q(6 + i, i) = q * dt3 / 6.0;
    Q(3 + i, 3 + i) = q * dt3 / 3.0;
    Q(3 + i, 6 + i) = Q(6 + i, 3 + i) = q * dt2 / 2.0;
    Q(6 + i, 6 + i) = sa * sa * (1.0 - e * e);
    const double sb = p_.attitude_bias_sigma_rad(i);
    Q(9 + i, 9 + i) = sb * sb * (1.0 - eb * eb);
  }
  VecN x = F * x_;
  x.head<3>() -= v_uav_mean * dt;
  x_ = x;
  P_ = F * P_ * F.transpose() + Q;
  P_ = 0.5 * (P_ + P_.transpose());
}

bool DeckEstimator::Predict(double t_s, const Eigen::Vector3d& v_uav_w_m_s) noexcept {
  if (!std::isfinite(t_s) || !v_uav_w_m_s.allFinite()) {
    ++counters_.invalid_inputs;
    return false;
  }
  if (!have_time_ || !initialized_ || !(t_s > t_s_)) {
    if (!have_time_ || t_s > t_s_) t_s_ = t_s;
    have_time_ = true;
    v_uav_ = v_uav_w_m_s;
    return true;
  }
  const double dt = t_s - t_s_;
  const int n = std::max(1, static_cast<int>(std::ceil(dt / p_.max_dt_s - 1e-9)));
  const double h = dt / n;
  for (int j = 0; j < n; ++j) {
    // Mean UAV velocity over the sub-step, linear between the two odometry samples.
    const double f = (j + 0.5) / n;
    PredictStep(h, v_uav_ + f * (v_uav_w_m_s - v_uav_));
  }
  t_s_ = t_s;
  v_uav_ = v_uav_w_m_s;
  ++counters_.predictions;
  return true;
}

void DeckEstimator::Initialize(const Eigen::Vector3d& p, const Eigen::Matrix3d& R,
                               const Eigen::Matrix3d& G) {
  // The attitude bias and its covariance carry over (it belongs to the UAV, not the track);
  // its cross-covariance with the new position is that of the fix: p = z - G b.
  const Eigen::Vector3d b = x_.tail<3>();
  const Eigen::Matrix3d Pb = P_.bottomRightCorner<3, 3>();
  const bool keep_velocity = initialized_ && p_.keep_velocity_on_reacquire;
  const Eigen::Vector3d v_keep = x_.segment<3>(3);
  const Eigen::Matrix3d Pv_keep = P_.block<3, 3>(3, 3);
  x_.setZero();
  x_.head<3>() = p - G * b;
  x_.tail<3>() = b;
  P_.setZero();
  P_.topLeftCorner<3, 3>() = R + G * Pb * G.transpose();
  P_.block<3, 3>(0, 9) = -G * Pb;
  P_.block<3, 3>(9, 0) = -Pb * G.transpose();
  P_.bottomRightCorner<3, 3>() = Pb;
  // Velocity: a track lost and found again keeps its (coasted) velocity and covariance, which
  // is honest about the time without vision; a first track takes the prior.
  if (keep_velocity) {
    x_.segment<3>(3) = v_keep;
    P_.block<3, 3>(3, 3) = Pv_keep;
  } else {
    const double sv = have_prior_ ? prior_sigma_ : p_.init_velocity_sigma_m_s;
    if (have_prior_) x_.segment<3>(3) = prior_v_;
    P_(3, 3) = P_(4, 4) = sv * sv;
    P_(5, 5) = std::min(sv, 1.0) * std::min(sv, 1.0);
  }
  P_(6, 6) = P_(7, 7) = p_.init_accel_sigma_m_s2 * p_.init_accel_sigma_m_s2;
  P_(8, 8) = p_.vertical_accel_sigma_m_s2 * p_.vertical_accel_sigma_m_s2;
  initialized_ = true;
  t_init_s_ = t_s_;
  t_vision_s_ = t_s_;
  rejected_run_ = 0;
}

template <int M>
EstimatorUpdateResult DeckEstimator::Correct(const Eigen::Matrix<double, M, 1>& y,
                                             const Eigen::Matrix<double, M, kN>& H,
                                             const Eigen::Matrix<double, M, M>& R, double gate) {
  EstimatorUpdateResult r;
  r.dof = M;
  const Eigen::Matrix<double, M, M> S = H * P_ * H.transpose() + R;
  const Eigen::LLT<Eigen::Matrix<double, M, M>> llt(S);
  if (llt.info() != Eigen::Success || !S.allFinite()) {
    r.status = EstimatorUpdate::kInvalidInput;
    return r;
  }
  const Eigen::Matrix<double, M, M> Si = llt.solve(Eigen::Matrix<double, M, M>::Identity());
  r.nis = y.dot(Si * y);
  if (!std::isfinite(r.nis)) {
    r.status = EstimatorUpdate::kInvalidInput;
    return r;
  }
  if (r.nis > gate) {
    r.status = EstimatorUpdate::kGated;
    return r;
  }
  const Eigen::Matrix<double, kN, M> K = P_ * H.transpose() * Si;
  x_ += K * y;
  const MatN IKH = MatN::Identity() - K * H;
  P_ = IKH * P_ * IKH.transpose() + K * R * K.transpose();  // Joseph form
  P_ = 0.5 * (P_ + P_.transpose());
  r.status = EstimatorUpdate::kAccepted;
  return r;
}

EstimatorUpdateResult DeckEstimator::UpdateEllipse(const Ellipse& e_px, double visible_fraction,
                                                   const Eigen::Matrix3d& R_w_cam,
                                                   const Eigen::Matrix3d& R_w_body) noexcept {
  return UpdateEllipse(e_px, EllipseNoiseCovariance(e_px, p_.ellipse_noise, visible_fraction),
                       R_w_cam, R_w_body);
}

EstimatorUpdateResult DeckEstimator::UpdateEllipse(const Ellipse& e_px, const EllipseCov& cov_px,
                                                   const Eigen::Matrix3d& R_w_cam,
                                                   const Eigen::Matrix3d& R_w_body) noexcept {
  EstimatorUpdateResult r;
  DeckFix fix;
  if (!R_w_body.allFinite() ||
      !DeckFixFromEllipse(e_px, cov_px, p_.K, R_w_cam, p_.attitude_sigma_rad, p_.ring_radius_m,
                          &fix, p_.fix_method)) {
    ++counters_.invalid_inputs;
    return r;
  }
  ++counters_.fixes;
  const Eigen::Vector3d z = fix.p_cam_deck_w_m + R_w_body * p_.t_body_cam_m;
  const bool lost = initialized_ && t_s_ - t_vision_s_ > p_.max_coast_s;
  const Eigen::Matrix3d& G = fix.d_p_d_attitude;
  if (!initialized_ || lost) {
    Initialize(z, fix.cov_m2, G);
    ++counters_.initializations;
    r.status = EstimatorUpdate::kInitialized;
    r.dof = 3;
    return r;
  }
  // z = p + G b + white noise.
  Eigen::Matrix<double, 3, kN> H = Eigen::Matrix<double, 3, kN>::Zero();
  H.leftCols<3>().setIdentity();
  H.rightCols<3>() = G;
  const Eigen::Vector3d y = z - x_.head<3>() - G * x_.tail<3>();
  r = Correct<3>(y, H, fix.cov_m2, p_.gate_fix_chi2);
  if (r.status == EstimatorUpdate::kGated) {
    ++counters_.fixes_gated;
    if (++rejected_run_ >= p_.max_rejected_fixes) {
      Initialize(z, fix.cov_m2, G);
      ++counters_.reinitializations;
      r.status = EstimatorUpdate::kReinitialized;
    }
    return r;
  }
  if (r.used()) {
    rejected_run_ = 0;
    t_vision_s_ = t_s_;
  }
  return r;
}

EstimatorUpdateResult DeckEstimator::UpdateCenter(double u_px, double v_px, double sigma_px,
                                                  const Eigen::Matrix3d& R_w_cam,
                                                  const Eigen::Matrix3d& R_w_body) noexcept {
  EstimatorUpdateResult r;
  r.dof = 2;
  if (!std::isfinite(u_px) || !std::isfinite(v_px) || !Pos(sigma_px) || !R_w_cam.allFinite() ||
      !R_w_body.allFinite()) {
    ++counters_.invalid_inputs;
    return r;
  }
  if (!initialized_ || t_s_ - t_vision_s_ > p_.max_coast_s) {
    r.status = EstimatorUpdate::kNotInitialized;
    return r;
  }
  ++counters_.centers;
  // The camera attitude corrected by the estimated bias: R = Exp(-b) R_w_cam.
  const Eigen::Vector3d b = x_.tail<3>();
  const double bn = b.norm();
  const Eigen::Matrix3d Rb =
      bn > 0.0 ? Eigen::AngleAxisd(-bn, b / bn).toRotationMatrix() * R_w_cam : R_w_cam;
  const Eigen::Vector3d q_w = x_.head<3>() - R_w_body * p_.t_body_cam_m;  // deck - camera
  const Eigen::Vector3d q = Rb.transpose() * q_w;
  if (!(q.z() > 0.05)) {
    r.status = EstimatorUpdate::kInvalidInput;
    return r;
  }
  const CameraIntrinsics& K = p_.K;
  const double iz = 1.0 / q.z();
  Eigen::Matrix<double, 2, 3> Jpi;
  Jpi << K.fx * iz, 0.0, -K.fx * q.x() * iz * iz, 0.0, K.fy * iz, -K.fy * q.y() * iz * iz;
  const Eigen::Matrix<double, 2, 3> Jp = Jpi * Rb.transpose();
  // A small world rotation d of the camera moves q by R^T [q_w]x d; the measured attitude is
  // the true one turned by b, so the pixel moves by -Jatt db.
  const Eigen::Matrix<double, 2, 3> Jatt = Jp * Skew(q_w);
  Eigen::Matrix<double, 2, kN> H = Eigen::Matrix<double, 2, kN>::Zero();
  H.leftCols<3>() = Jp;
  H.rightCols<3>() = -Jatt;
  const Eigen::Matrix3d Satt = p_.attitude_sigma_rad.cwiseAbs2().asDiagonal();
  const Eigen::Matrix2d R =
      sigma_px * sigma_px * Eigen::Matrix2d::Identity() + Jatt * Satt * Jatt.transpose();
  const Eigen::Vector2d y(u_px - (K.fx * q.x() * iz + K.cx), v_px - (K.fy * q.y() * iz + K.cy));
  r = Correct<2>(y, H, R, p_.gate_bearing_chi2);
  if (r.status == EstimatorUpdate::kGated) ++counters_.centers_gated;
  if (r.used()) t_vision_s_ = t_s_;
  return r;
}

EstimatorUpdateResult DeckEstimator::UpdateNadirRange(double range_m,
                                                      const Eigen::Matrix3d& R_w_body) noexcept {
  EstimatorUpdateResult r;
  r.dof = 1;
  if (!std::isfinite(range_m)) return r;  // no return: normal, not counted
  if (!(range_m > 0) || !R_w_body.allFinite()) {
    ++counters_.invalid_inputs;
    return r;
  }
  if (!initialized_) {
    r.status = EstimatorUpdate::kNotInitialized;
    return r;
  }
  const Eigen::Vector3d d = R_w_body.col(2);  // the beam: body +z in the world
  if (!(d.z() > 0.3)) {
    r.status = EstimatorUpdate::kInvalidInput;
    return r;
  }
  ++counters_.lasers;
  const Eigen::Vector3d p = x_.head<3>();
  const Eigen::Vector2d hit = (p.z() / d.z()) * d.head<2>();
  if ((hit - p.head<2>()).norm() > p_.laser_max_offset_m) {
    ++counters_.lasers_off_deck;
    r.status = EstimatorUpdate::kOutOfDeck;
    return r;
  }
  Eigen::Matrix<double, 1, kN> H = Eigen::Matrix<double, 1, kN>::Zero();
  H(0, 2) = 1.0;
  const double s = p_.laser_sigma_m * d.z();
  Eigen::Matrix<double, 1, 1> R;
  R(0, 0) = s * s;
  Eigen::Matrix<double, 1, 1> y;
  y(0) = range_m * d.z() - p.z();
  r = Correct<1>(y, H, R, p_.gate_laser_chi2);
  if (r.status == EstimatorUpdate::kGated) ++counters_.lasers_gated;
  return r;
}

DeckEstimate DeckEstimator::estimate() const noexcept {
  DeckEstimate e;
  e.t_s = t_s_;
  if (!initialized_) return e;
  e.initialized = true;
  e.p_rel_w_m = x_.head<3>();
  e.v_deck_w_m_s = x_.segment<3>(3);
  e.a_deck_w_m_s2 = x_.tail<3>();
  e.v_rel_w_m_s = e.v_deck_w_m_s - v_uav_;
  e.covariance = P_.topLeftCorner<9, 9>();
  e.attitude_bias_rad = x_.tail<3>();
  e.attitude_bias_sigma_rad = P_.bottomRightCorner<3, 3>().diagonal().cwiseSqrt();
  e.tracked_s = t_s_ - t_init_s_;
  e.since_vision_s = t_s_ - t_vision_s_;
  e.valid = e.since_vision_s <= p_.max_coast_s;
  return e;
}

DeckEstimate DeckEstimator::PredictAt(double t_s,
                                      const Eigen::Vector3d& v_uav_w_m_s) const noexcept {
  if (!initialized_ || !std::isfinite(t_s) || !(t_s > t_s_) || !v_uav_w_m_s.allFinite())
    return estimate();
  DeckEstimator copy = *this;
  copy.v_uav_ = v_uav_w_m_s;  // the UAV keeps this velocity until t_s
  copy.Predict(t_s, v_uav_w_m_s);
  return copy.estimate();
}

}  // namespace deck
