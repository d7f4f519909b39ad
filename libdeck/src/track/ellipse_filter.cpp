#include "deck/track/ellipse_filter.hpp"

#include <algorithm>
#include <cmath>
#include <opencv2/core.hpp>
#include <opencv2/video/tracking.hpp>

#include "deck/core/status.hpp"

namespace deck {
namespace {

constexpr double kPi = 3.14159265358979323846;
constexpr int kStates = 10;
constexpr int kMeas = 5;

bool Positive(double v) { return std::isfinite(v) && v > 0.0; }
double Sq(double v) { return v * v; }

// Noise factors below 1 (or not finite) are taken as 1: a measurement is never trusted more
// than the nominal noise.
MeasurementNoiseScale Sanitized(const MeasurementNoiseScale& k) {
  auto f = [](double v) { return std::isfinite(v) && v > 1.0 ? std::min(v, 1e6) : 1.0; };
  return MeasurementNoiseScale{f(k.center), f(k.axes), f(k.angle)};
}

// theta + k*pi closest to ref.
double UnwrapPi(double theta, double ref) { return theta - kPi * std::round((theta - ref) / kPi); }

}  // namespace

bool EllipseFilterParams::IsValid(std::string* why) const {
  auto fail = [why](const char* msg) {
    if (why) *why = msg;
    return false;
  };
  if (!Positive(center_accel_px_s2)) return fail("center_accel_px_s2 must be > 0");
  if (!Positive(axis_accel_px_s2)) return fail("axis_accel_px_s2 must be > 0");
  if (!Positive(angle_accel_rad_s2)) return fail("angle_accel_rad_s2 must be > 0");
  if (!Positive(center_sigma_px)) return fail("center_sigma_px must be > 0");
  if (!Positive(axis_sigma_px)) return fail("axis_sigma_px must be > 0");
  if (!Positive(angle_sigma_rad)) return fail("angle_sigma_rad must be > 0");
  if (!(std::isfinite(angle_roundness_rad_px) && angle_roundness_rad_px >= 0.0))
    return fail("angle_roundness_rad_px must be >= 0");
  if (!Positive(init_rate_sigma_px_s)) return fail("init_rate_sigma_px_s must be > 0");
  if (!Positive(init_angle_rate_sigma_rad_s))
    return fail("init_angle_rate_sigma_rad_s must be > 0");
  if (!Positive(max_dt_s)) return fail("max_dt_s must be > 0");
  return true;
}

struct EllipseFilter::Impl {
  EllipseFilterParams p;
  cv::KalmanFilter kf;
  cv::Mat z;  // 5x1 measurement, reused
  bool init = false;
  double t_s = 0.0;

  explicit Impl(const EllipseFilterParams& params)
      : p(params), kf(kStates, kMeas, 0, CV_64F), z(kMeas, 1, CV_64F) {
    kf.transitionMatrix = cv::Mat::eye(kStates, kStates, CV_64F);
    kf.measurementMatrix = cv::Mat::zeros(kMeas, kStates, CV_64F);
    for (int i = 0; i < kMeas; ++i) kf.measurementMatrix.at<double>(i, i) = 1.0;
  }

  double AngleSigma(double a, double b) const {
    return p.angle_sigma_rad + p.angle_roundness_rad_px / std::max(std::abs(a - b), 0.5);
  }

  void SetMeasurementNoise(double a, double b,
                           const MeasurementNoiseScale& k = MeasurementNoiseScale()) {
    cv::Mat& R = kf.measurementNoiseCov;
    R.setTo(0.0);
    const double c2 = Sq(p.center_sigma_px * k.center);
    const double a2 = Sq(p.axis_sigma_px * k.axes);
    const double s = AngleSigma(a, b) * k.angle;
    R.at<double>(0, 0) = c2;
    R.at<double>(1, 1) = c2;
    R.at<double>(2, 2) = a2;
    R.at<double>(3, 3) = a2;
    R.at<double>(4, 4) = s * s;
  }

  // Measurement in the state's axis order and angle branch, written into z.
  void Align(const Ellipse& m) {
    const double ap = kf.statePost.at<double>(2), bp = kf.statePost.at<double>(3);
    const double tp = kf.statePost.at<double>(4);
    // Variant 1: (a, b, theta); variant 2: (b, a, theta + pi/2). Pick the closest.
    const double t1 = UnwrapPi(m.theta_rad, tp);
    const double t2 = UnwrapPi(m.theta_rad + 0.5 * kPi, tp);
    const double sa = AngleSigma(ap, bp);
    const double c1 =
        ((m.a - ap) * (m.a - ap) + (m.b - bp) * (m.b - bp)) / (p.axis_sigma_px * p.axis_sigma_px) +
        (t1 - tp) * (t1 - tp) / (sa * sa);
    const double c2 =
        ((m.b - ap) * (m.b - ap) + (m.a - bp) * (m.a - bp)) / (p.axis_sigma_px * p.axis_sigma_px) +
        (t2 - tp) * (t2 - tp) / (sa * sa);
    double* zz = z.ptr<double>();
    zz[0] = m.cx;
    zz[1] = m.cy;
    if (c1 <= c2) {
      zz[2] = m.a;
      zz[3] = m.b;
      zz[4] = t1;
    } else {
      zz[2] = m.b;
      zz[3] = m.a;
      zz[4] = t2;
    }
  }
};

EllipseFilter::EllipseFilter(const EllipseFilterParams& params) {
  std::string why;
  DECK_ENSURE(params.IsValid(&why), why.c_str());
  impl_ = std::make_unique<Impl>(params);
}
EllipseFilter::~EllipseFilter() = default;
EllipseFilter::EllipseFilter(EllipseFilter&&) noexcept = default;
EllipseFilter& EllipseFilter::operator=(EllipseFilter&&) noexcept = default;

void EllipseFilter::Init(double t_s, const Ellipse& measured) noexcept {
  Impl& m = *impl_;
  const Ellipse e = measured.Canonical();
  m.kf.statePost.setTo(0.0);
  double* x = m.kf.statePost.ptr<double>();
  x[0] = e.cx;
  x[1] = e.cy;
  x[2] = e.a;
  x[3] = e.b;
  x[4] = e.theta_rad;
  m.SetMeasurementNoise(e.a, e.b);
  cv::Mat& P = m.kf.errorCovPost;
  P.setTo(0.0);
  for (int i = 0; i < kMeas; ++i) P.at<double>(i, i) = m.kf.measurementNoiseCov.at<double>(i, i);
  const double r2 = m.p.init_rate_sigma_px_s * m.p.init_rate_sigma_px_s;
  for (int i = 5; i < 9; ++i) P.at<double>(i, i) = r2;
  P.at<double>(9, 9) = m.p.init_angle_rate_sigma_rad_s * m.p.init_angle_rate_sigma_rad_s;
  m.kf.statePost.copyTo(m.kf.statePre);
  P.copyTo(m.kf.errorCovPre);
  m.t_s = t_s;
  m.init = true;
}

bool EllipseFilter::initialized() const noexcept { return impl_->init; }

void EllipseFilter::Predict(double t_s) noexcept {
  Impl& m = *impl_;
  if (!m.init) return;
  double dt = t_s - m.t_s;
  if (!(dt > 0.0)) return;
  m.t_s = t_s;
  dt = std::min(dt, m.p.max_dt_s);
  cv::Mat& F = m.kf.transitionMatrix;
  for (int i = 0; i < kMeas; ++i) F.at<double>(i, i + kMeas) = dt;
  // White-noise acceleration: Q = q^2 [dt^3/3 dt^2/2; dt^2/2 dt] per component.
  cv::Mat& Q = m.kf.processNoiseCov;
  Q.setTo(0.0);
  const double q[kMeas] = {m.p.center_accel_px_s2, m.p.center_accel_px_s2, m.p.axis_accel_px_s2,
                           m.p.axis_accel_px_s2, m.p.angle_accel_rad_s2};
  for (int i = 0; i < kMeas; ++i) {
    const double q2 = q[i] * q[i];
    Q.at<double>(i, i) = q2 * dt * dt * dt / 3.0;
    Q.at<double>(i, i + kMeas) = q2 * dt * dt / 2.0;
    Q.at<double>(i + kMeas, i) = q2 * dt * dt / 2.0;
    Q.at<double>(i + kMeas, i + kMeas) = q2 * dt;
  }
  m.kf.predict();  // copies the prediction into statePost / errorCovPost as well
  // Semi-axes stay positive.
  double* x = m.kf.statePost.ptr<double>();
  x[2] = std::max(x[2], 1.0);
  x[3] = std::max(x[3], 1.0);
  m.kf.statePre.at<double>(2) = x[2];
  m.kf.statePre.at<double>(3) = x[3];
}

double EllipseFilter::MahalanobisSq(const Ellipse& measured,
                                    const MeasurementNoiseScale& scale) const noexcept {
  Impl& m = *impl_;
  if (!m.init) return 0.0;
  const MeasurementNoiseScale k = Sanitized(scale);
  m.Align(measured);
  const double* x = m.kf.statePost.ptr<double>();
  const double* zz = m.z.ptr<double>();
  cv::Matx<double, 5, 1> y;
  cv::Matx<double, 5, 5> S;
  for (int i = 0; i < kMeas; ++i) {
    y(i) = zz[i] - x[i];
    for (int j = 0; j < kMeas; ++j) S(i, j) = m.kf.errorCovPost.at<double>(i, j);
  }
  const double sa = m.AngleSigma(x[2], x[3]) * k.angle;
  const double c2 = Sq(m.p.center_sigma_px * k.center);
  const double a2 = Sq(m.p.axis_sigma_px * k.axes);
  S(0, 0) += c2;
  S(1, 1) += c2;
  S(2, 2) += a2;
  S(3, 3) += a2;
  S(4, 4) += sa * sa;
  const cv::Matx<double, 5, 5> Si = S.inv(cv::DECOMP_CHOLESKY);
  const double d2 = (y.t() * Si * y)(0);
  return std::isfinite(d2) ? d2 : 1e300;
}

void EllipseFilter::Correct(const Ellipse& measured, const MeasurementNoiseScale& scale) noexcept {
  Impl& m = *impl_;
  if (!m.init) {
    Init(m.t_s, measured);
    return;
  }
  m.Align(measured);
  const double* x = m.kf.statePost.ptr<double>();
  m.SetMeasurementNoise(x[2], x[3], Sanitized(scale));
  // predict() left statePre == statePost; keep them equal when Correct follows a Correct.
  m.kf.statePost.copyTo(m.kf.statePre);
  m.kf.errorCovPost.copyTo(m.kf.errorCovPre);
  m.kf.correct(m.z);
  double* xp = m.kf.statePost.ptr<double>();
  xp[2] = std::max(xp[2], 1.0);
  xp[3] = std::max(xp[3], 1.0);
}

double EllipseFilter::CenterMahalanobisSq(double x_px, double y_px, double std_px) const noexcept {
  const Impl& m = *impl_;
  if (!m.init || !(std::isfinite(x_px) && std::isfinite(y_px) && Positive(std_px))) return 1e300;
  const cv::Mat& P = m.kf.errorCovPost;
  const double* x = m.kf.statePost.ptr<double>();
  const cv::Matx22d S(P.at<double>(0, 0) + Sq(std_px), P.at<double>(0, 1), P.at<double>(1, 0),
                      P.at<double>(1, 1) + Sq(std_px));
  const cv::Vec2d y(x_px - x[0], y_px - x[1]);
  const double d2 = (y.t() * S.inv(cv::DECOMP_CHOLESKY) * y)(0);
  return std::isfinite(d2) ? d2 : 1e300;
}

void EllipseFilter::CorrectCenter(double x_px, double y_px, double std_px) noexcept {
  Impl& m = *impl_;
  if (!m.init || !(std::isfinite(x_px) && std::isfinite(y_px) && Positive(std_px))) return;
  // H = [I2 0]: S = P[0:2, 0:2] + R, K = P[:, 0:2] S^-1, x += K y, P -= K P[0:2, :].
  cv::Mat& P = m.kf.errorCovPost;
  double* x = m.kf.statePost.ptr<double>();
  const cv::Matx22d S(P.at<double>(0, 0) + Sq(std_px), P.at<double>(0, 1), P.at<double>(1, 0),
                      P.at<double>(1, 1) + Sq(std_px));
  const cv::Matx22d Si = S.inv(cv::DECOMP_CHOLESKY);
  if (!std::isfinite(Si(0, 0))) return;
  const cv::Vec2d y(x_px - x[0], y_px - x[1]);
  cv::Matx<double, kStates, 2> K;
  for (int i = 0; i < kStates; ++i) {
    const double p0 = P.at<double>(i, 0), p1 = P.at<double>(i, 1);
    K(i, 0) = p0 * Si(0, 0) + p1 * Si(1, 0);
    K(i, 1) = p0 * Si(0, 1) + p1 * Si(1, 1);
  }
  for (int i = 0; i < kStates; ++i) x[i] += K(i, 0) * y(0) + K(i, 1) * y(1);
  cv::Matx<double, 2, kStates> top;  // rows 0, 1 of P before the update
  for (int j = 0; j < kStates; ++j) {
    top(0, j) = P.at<double>(0, j);
    top(1, j) = P.at<double>(1, j);
  }
  for (int i = 0; i < kStates; ++i)
    for (int j = 0; j < kStates; ++j)
      P.at<double>(i, j) -= K(i, 0) * top(0, j) + K(i, 1) * top(1, j);
  for (int i = 0; i < kStates; ++i)  // keep it symmetric
    for (int j = i + 1; j < kStates; ++j) {
      const double v = 0.5 * (P.at<double>(i, j) + P.at<double>(j, i));
      P.at<double>(i, j) = P.at<double>(j, i) = v;
    }
  x[2] = std::max(x[2], 1.0);
  x[3] = std::max(x[3], 1.0);
  m.kf.statePost.copyTo(m.kf.statePre);
  P.copyTo(m.kf.errorCovPre);
}

Ellipse EllipseFilter::ellipse_raw() const noexcept {
  const double* x = impl_->kf.statePost.ptr<double>();
  return Ellipse{x[0], x[1], x[2], x[3], x[4]};
}

Ellipse EllipseFilter::ellipse() const noexcept { return ellipse_raw().Canonical(); }

EllipseCovariance EllipseFilter::covariance() const noexcept {
  EllipseCovariance c{};
  for (int i = 0; i < kMeas; ++i)
    for (int j = 0; j < kMeas; ++j) c[i * kMeas + j] = impl_->kf.errorCovPost.at<double>(i, j);
  return c;
}

std::array<double, 2> EllipseFilter::center_rate_px_s() const noexcept {
  const double* x = impl_->kf.statePost.ptr<double>();
  return {x[5], x[6]};
}

double EllipseFilter::last_time_s() const noexcept { return impl_->t_s; }

const EllipseFilterParams& EllipseFilter::params() const noexcept { return impl_->p; }

}  // namespace deck
