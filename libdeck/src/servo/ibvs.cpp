// IBVS on the deck ellipse (paper Eq. 4-7): ViSP builds the features' interaction matrix at the
// desired pose; the per-frame law is vpServo's, in fixed-size Eigen algebra.
#include "deck/servo/ibvs.hpp"

#include <visp3/visual_features/vpFeatureEllipse.h>
#include <visp3/visual_features/vpFeaturePoint.h>
#include <visp3/vs/vpAdaptiveGain.h>

#include <Eigen/Dense>
#include <cmath>
#include <exception>
#include <utility>

#include "deck/core/status.hpp"

namespace deck {
namespace {

bool Fail(std::string* why, const std::string& m) {
  if (why) *why = m;
  return false;
}

bool Finite3(const std::array<double, 3>& v) {
  return std::isfinite(v[0]) && std::isfinite(v[1]) && std::isfinite(v[2]);
}

Eigen::Matrix3d ToEigen(const std::array<double, 9>& R) {
  Eigen::Matrix3d M;
  for (int r = 0; r < 3; ++r)
    for (int c = 0; c < 3; ++c) M(r, c) = R[3 * r + c];
  return M;
}

Pose3 Inverse(const Pose3& T) {
  const Eigen::Matrix3d R = ToEigen(T.R);
  const Eigen::Vector3d t(T.t[0], T.t[1], T.t[2]);
  const Eigen::Matrix3d Ri = R.transpose();
  const Eigen::Vector3d ti = -Ri * t;
  Pose3 out;
  for (int r = 0; r < 3; ++r) {
    for (int c = 0; c < 3; ++c) out.R[3 * r + c] = Ri(r, c);
    out.t[r] = ti(r);
  }
  return out;
}

}  // namespace

const char* ToString(ServoStatus s) {
  switch (s) {
    case ServoStatus::kOk:
      return "ok";
    case ServoStatus::kInvalidEllipse:
      return "invalid ellipse";
    case ServoStatus::kInvalidGimbal:
      return "invalid gimbal angles";
    case ServoStatus::kInvalidFeedForward:
      return "invalid feed-forward velocity";
    case ServoStatus::kNonFiniteOutput:
      return "non-finite control output";
    case ServoStatus::kVispError:
      return "ViSP exception";
  }
  return "unknown";
}

bool VelocityLimits::IsValid(std::string* why) const {
  if (!(std::isfinite(max_horizontal_m_s) && max_horizontal_m_s > 0))
    return Fail(why, "VelocityLimits.max_horizontal_m_s must be finite and > 0");
  if (!(std::isfinite(max_vertical_m_s) && max_vertical_m_s > 0))
    return Fail(why, "VelocityLimits.max_vertical_m_s must be finite and > 0");
  if (!(std::isfinite(max_yaw_rate_rad_s) && max_yaw_rate_rad_s > 0))
    return Fail(why, "VelocityLimits.max_yaw_rate_rad_s must be finite and > 0");
  return true;
}

bool Saturate(const VelocityLimits& lim, BodyVelocity* v) {
  bool changed = false;
  auto clean = [&changed](double& x) {
    if (!std::isfinite(x)) {
      x = 0.0;
      changed = true;
    }
  };
  clean(v->v_body_m_s[0]);
  clean(v->v_body_m_s[1]);
  clean(v->v_body_m_s[2]);
  clean(v->yaw_rate_rad_s);
  const double h = std::hypot(v->v_body_m_s[0], v->v_body_m_s[1]);
  if (h > lim.max_horizontal_m_s) {
    const double s = lim.max_horizontal_m_s / h;
    v->v_body_m_s[0] *= s;
    v->v_body_m_s[1] *= s;
    changed = true;
  }
  auto clip = [&changed](double& x, double m) {
    if (x > m) {
      x = m;
      changed = true;
    } else if (x < -m) {
      x = -m;
      changed = true;
    }
  };
  clip(v->v_body_m_s[2], lim.max_vertical_m_s);
  clip(v->yaw_rate_rad_s, lim.max_yaw_rate_rad_s);
  return changed;
}

bool IbvsParams::IsValid(std::string* why) const {
  if (!(std::isfinite(lambda) && lambda > 0)) return Fail(why, "IbvsParams.lambda must be > 0");
  if (adaptive_gain) {
    if (!(std::isfinite(gain_at_zero) && gain_at_zero > 0))
      return Fail(why, "IbvsParams.gain_at_zero must be > 0");
    if (!(std::isfinite(gain_at_infinity) && gain_at_infinity > 0))
      return Fail(why, "IbvsParams.gain_at_infinity must be > 0");
    if (!(gain_at_zero >= gain_at_infinity))
      return Fail(why, "IbvsParams.gain_at_zero must be >= gain_at_infinity");
    if (!(std::isfinite(slope_at_zero) && slope_at_zero > 0))
      return Fail(why, "IbvsParams.slope_at_zero must be > 0");
  }
  if (!(std::isfinite(deck_radius_m) && deck_radius_m > 0))
    return Fail(why, "IbvsParams.deck_radius_m must be > 0");
  if (!(std::isfinite(landing_height_m) && landing_height_m > 0))
    return Fail(why, "IbvsParams.landing_height_m must be > 0");
  if (!landing_gimbal.IsFinite()) return Fail(why, "IbvsParams.landing_gimbal must be finite");
  if (!Finite3(t_body_cam_m)) return Fail(why, "IbvsParams.t_body_cam_m must be finite");
  if (!(t_body_cam_m[2] < landing_height_m))
    return Fail(why, "IbvsParams.t_body_cam_m[2] must be < landing_height_m (camera above deck)");
  std::string w;
  if (!limits.IsValid(&w)) return Fail(why, "IbvsParams." + w);
  return true;
}

std::array<double, 10> FivePointFeatures(const Ellipse& e, const CameraIntrinsics& K) {
  const Box b = BoundingBox(e);
  auto nx = [&K](double u) { return (u - K.cx) / K.fx; };
  auto ny = [&K](double v) { return (v - K.cy) / K.fy; };
  return {nx(e.cx), ny(e.cy), nx(b.x0), ny(b.y0), nx(b.x1),
          ny(b.y0), nx(b.x1), ny(b.y1), nx(b.x0), ny(b.y1)};
}

std::array<double, 5> EllipseMomentFeatures(const Ellipse& e, const CameraIntrinsics& K) {
  // Normalised image: x = (u - cx)/fx, y = (v - cy)/fy. The ellipse's second moments in px
  // (mu/area) are M = R diag(a^2, b^2) R^T / 4; in normalised units divide by fx^2, fx fy, fy^2.
  const double c = std::cos(e.theta_rad), s = std::sin(e.theta_rad);
  const double a2 = e.a * e.a, b2 = e.b * e.b;
  const double m20 = (a2 * c * c + b2 * s * s) / 4.0;
  const double m02 = (a2 * s * s + b2 * c * c) / 4.0;
  const double m11 = (a2 - b2) * s * c / 4.0;
  return {(e.cx - K.cx) / K.fx, (e.cy - K.cy) / K.fy, m20 / (K.fx * K.fx), m11 / (K.fx * K.fy),
          m02 / (K.fy * K.fy)};
}

bool ProjectCircle(const CameraIntrinsics& K, const Pose3& T_cam_deck, double r_m,
                   Ellipse* out_px) {
  const Eigen::Matrix3d R = ToEigen(T_cam_deck.R);
  const Eigen::Vector3d t(T_cam_deck.t[0], T_cam_deck.t[1], T_cam_deck.t[2]);
  // Every point of the circle must be in front of the camera.
  const double min_z = t.z() - r_m * std::hypot(R(2, 0), R(2, 1));
  if (!(min_z > 1e-9)) return false;
  Eigen::Matrix3d Km;
  Km << K.fx, 0, K.cx, 0, K.fy, K.cy, 0, 0, 1;
  Eigen::Matrix3d H;
  H.col(0) = r_m * R.col(0);
  H.col(1) = r_m * R.col(1);
  H.col(2) = t;
  const Eigen::Matrix3d G = Km * H;  // unit circle (cos, sin, 1) -> homogeneous pixel
  Eigen::FullPivLU<Eigen::Matrix3d> lu(G);
  if (!lu.isInvertible()) return false;
  const Eigen::Matrix3d Gi = lu.inverse();
  const Eigen::Matrix3d Q = Eigen::Vector3d(1.0, 1.0, -1.0).asDiagonal();
  const Eigen::Matrix3d C = Gi.transpose() * Q * Gi;
  Conic q{C(0, 0), 2.0 * C(0, 1), C(1, 1), 2.0 * C(0, 2), 2.0 * C(1, 2), C(2, 2)};
  return FromConic(q, out_px);
}

// The interaction matrix is constant (computed by ViSP at s*, as vpServo::DESIRED does), so
// the per-frame law needs only fixed-size algebra: cVb from the gimbal angles, J = L* cVb bJb
// (N x 4), its pseudo-inverse by SVD with ViSP's rank rule (singular values above 1e-6 times
// the largest), e1 = J^+ (s - s*), v = -lambda(|e1|_inf) e1. That is vpServo's
// computeControlLaw() for EYEINHAND_L_cVe_eJe / DESIRED / PSEUDO_INVERSE, without its
// per-call vpMatrix temporaries: Compute allocates nothing (tests/unit/alloc_servo_test.cpp).
struct Ibvs::Impl {
  IbvsParams p;
  CameraIntrinsics K;
  vpAdaptiveGain gain;
  Eigen::Matrix<double, 6, 4> bJb = Eigen::Matrix<double, 6, 4>::Zero();
  Eigen::Matrix<double, 10, 6> L10 = Eigen::Matrix<double, 10, 6>::Zero();  // five points
  Eigen::Matrix<double, 5, 6> L5 = Eigen::Matrix<double, 5, 6>::Zero();     // moments
  Ellipse desired;
  double z_star = 0.0;
  std::array<double, 10> s_star{};
  int dim = 10;
};

namespace {

// ViSP's vpMatrix::pseudoInverse(..., svThreshold = 1e-6) rank rule, as vpServo uses it.
constexpr double kSvThreshold = 1e-6;

// e1 = J^+ e for the N x 4 task Jacobian J (fixed sizes: no allocation).
template <int N>
Eigen::Vector4d SolveTask(const Eigen::Matrix<double, N, 6>& L,
                          const Eigen::Matrix<double, 6, 6>& cVb,
                          const Eigen::Matrix<double, 6, 4>& bJb,
                          const Eigen::Matrix<double, N, 1>& e) {
  const Eigen::Matrix<double, N, 4> J = L * cVb * bJb;
  const Eigen::JacobiSVD<Eigen::Matrix<double, N, 4>> svd(
      J, Eigen::ComputeFullU | Eigen::ComputeFullV);
  const Eigen::Vector4d sv = svd.singularValues();
  const double max_sv = sv.maxCoeff();
  const Eigen::Matrix<double, 4, 1> Ute = svd.matrixU().template leftCols<4>().transpose() * e;
  Eigen::Vector4d w = Eigen::Vector4d::Zero();
  for (int k = 0; k < 4; ++k)
    if (sv(k) > max_sv * kSvThreshold) w(k) = Ute(k) / sv(k);
  return svd.matrixV() * w;
}

}  // namespace

std::unique_ptr<Ibvs> Ibvs::Create(const IbvsParams& params, const CameraIntrinsics& K,
                                   std::string* why) {
  std::string w;
  if (!params.IsValid(&w) || !K.IsValid(&w)) {
    Fail(why, w);
    return nullptr;
  }
  auto impl = std::make_unique<Impl>();
  impl->p = params;
  impl->K = K;
  // Landing pose: body origin landing_height_m above the deck centre, deck frame = levelled
  // body frame translated down (z down).
  Pose3 T_body_deck;
  T_body_deck.t = {0.0, 0.0, params.landing_height_m};
  const Pose3 T_cam_body = Inverse(BodyFromCamera(params.landing_gimbal, params.t_body_cam_m));
  Pose3 T_cam_deck;
  {
    const Eigen::Matrix3d R = ToEigen(T_cam_body.R);
    const Eigen::Vector3d t =
        R * Eigen::Vector3d(T_body_deck.t[0], T_body_deck.t[1], T_body_deck.t[2]) +
        Eigen::Vector3d(T_cam_body.t[0], T_cam_body.t[1], T_cam_body.t[2]);
    T_cam_deck.R = T_cam_body.R;  // R_body_deck = I
    T_cam_deck.t = {t.x(), t.y(), t.z()};
  }
  if (!ProjectCircle(K, T_cam_deck, params.deck_radius_m, &impl->desired)) {
    Fail(why,
         "IbvsParams: the deck is not imaged at the landing pose (check landing_gimbal, "
         "t_body_cam_m, landing_height_m)");
    return nullptr;
  }
  impl->z_star = T_cam_deck.t[2];
  try {
    Impl& m = *impl;
    if (params.adaptive_gain) {
      m.gain.initStandard(params.gain_at_zero, params.gain_at_infinity, params.slope_at_zero);
    } else {
      m.gain.initFromConstant(params.lambda);
    }
    m.bJb(0, 0) = 1.0;
    m.bJb(1, 1) = 1.0;
    m.bJb(2, 2) = 1.0;
    m.bJb(5, 3) = params.control_yaw ? 1.0 : 0.0;
    // ViSP builds the interaction matrix at s* (vpServo::DESIRED), once.
    if (params.features == IbvsFeatures::kFivePoints) {
      m.dim = 10;
      m.s_star = FivePointFeatures(m.desired, K);
      for (int i = 0; i < 5; ++i) {
        vpFeaturePoint pd;
        pd.buildFrom(m.s_star[2 * i], m.s_star[2 * i + 1], m.z_star);
        const vpMatrix Li = pd.interaction();
        for (int r = 0; r < 2; ++r)
          for (int c = 0; c < 6; ++c) m.L10(2 * i + r, c) = Li[r][c];
      }
    } else {
      m.dim = 5;
      const std::array<double, 5> f = EllipseMomentFeatures(m.desired, K);
      for (int i = 0; i < 5; ++i) m.s_star[i] = f[i];
      // Constant depth Z* over the deck (plane parallel to the image: A = B = 0, C = 1/Z*),
      // the same approximation as the points' single Z*.
      vpFeatureEllipse ed;
      ed.buildFrom(f[0], f[1], f[2], f[3], f[4], 0.0, 0.0, 1.0 / m.z_star);
      const vpMatrix Le = ed.interaction();
      for (int r = 0; r < 5; ++r)
        for (int c = 0; c < 6; ++c) m.L5(r, c) = Le[r][c];
    }
  } catch (const std::exception& e) {
    Fail(why, std::string("ViSP: ") + e.what());
    return nullptr;
  }
  return std::unique_ptr<Ibvs>(new Ibvs(std::move(impl)));
}

Ibvs::Ibvs(std::unique_ptr<Impl> impl) : impl_(std::move(impl)) {}
Ibvs::~Ibvs() = default;
Ibvs::Ibvs(Ibvs&&) noexcept = default;
Ibvs& Ibvs::operator=(Ibvs&&) noexcept = default;

const Ellipse& Ibvs::DesiredEllipse() const { return impl_->desired; }
double Ibvs::DesiredDepthM() const { return impl_->z_star; }
int Ibvs::FeatureDim() const { return impl_->dim; }
const double* Ibvs::DesiredFeatures() const { return impl_->s_star.data(); }
const IbvsParams& Ibvs::params() const { return impl_->p; }
const CameraIntrinsics& Ibvs::intrinsics() const { return impl_->K; }

ServoCommand Ibvs::Compute(const IbvsInput& in) noexcept {
  ServoCommand out;
  if (!in.deck_px.IsValid()) {
    out.status = ServoStatus::kInvalidEllipse;
    return out;
  }
  if (!in.gimbal.IsFinite()) {
    out.status = ServoStatus::kInvalidGimbal;
    return out;
  }
  if (!Finite3(in.v_ff_body_m_s) || !std::isfinite(in.yaw_rate_ff_rad_s)) {
    out.status = ServoStatus::kInvalidFeedForward;
    return out;
  }
  const Impl& m = *impl_;
  const std::array<double, 36> V = CameraFromBodyTwist(BodyFromCamera(in.gimbal, m.p.t_body_cam_m));
  const Eigen::Matrix<double, 6, 6> cVb =
      Eigen::Map<const Eigen::Matrix<double, 6, 6, Eigen::RowMajor>>(V.data());
  Eigen::Vector4d e1;
  double e_norm = 0.0;
  if (m.p.features == IbvsFeatures::kFivePoints) {
    const std::array<double, 10> s = FivePointFeatures(in.deck_px, m.K);
    Eigen::Matrix<double, 10, 1> e;
    for (int i = 0; i < 10; ++i) e(i) = s[i] - m.s_star[i];
    e_norm = e.norm();
    e1 = SolveTask<10>(m.L10, cVb, m.bJb, e);
  } else {
    const std::array<double, 5> f = EllipseMomentFeatures(in.deck_px, m.K);
    Eigen::Matrix<double, 5, 1> e;
    for (int i = 0; i < 5; ++i) e(i) = f[i] - m.s_star[i];
    e_norm = e.norm();
    e1 = SolveTask<5>(m.L5, cVb, m.bJb, e);
  }
  // vpServo: e = -lambda(e1) e1, the adaptive gain evaluated at |e1|_inf.
  const double lambda = m.gain.value_const(e1.cwiseAbs().maxCoeff());
  out.error_norm = e_norm;
  out.lambda = lambda;
  out.feedback.v_body_m_s = {-lambda * e1(0), -lambda * e1(1), -lambda * e1(2)};
  out.feedback.yaw_rate_rad_s = -lambda * e1(3);
  const BodyVelocity& fb = out.feedback;
  if (!Finite3(fb.v_body_m_s) || !std::isfinite(fb.yaw_rate_rad_s) ||
      !std::isfinite(out.error_norm)) {
    out = ServoCommand{};
    out.status = ServoStatus::kNonFiniteOutput;
    return out;
  }
  for (int i = 0; i < 3; ++i) out.cmd.v_body_m_s[i] = fb.v_body_m_s[i] + in.v_ff_body_m_s[i];
  out.cmd.yaw_rate_rad_s = fb.yaw_rate_rad_s + in.yaw_rate_ff_rad_s;
  out.saturated = Saturate(m.p.limits, &out.cmd);
  return out;
}

}  // namespace deck
