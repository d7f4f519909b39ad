// Sensors: gimbal dynamics, laser ray casting, parameter checks of the camera and lasers.
#include "deck/sim/sensors.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

#include "sim/geometry.hpp"

namespace deck::sim {
namespace {

bool Fail(std::string* why, const std::string& m) {
  if (why) *why = m;
  return false;
}
bool Pos(double x) { return std::isfinite(x) && x > 0; }
bool NonNeg(double x) { return std::isfinite(x) && x >= 0; }

double LowPass(double f, double x, double tau, double dt) {
  if (tau <= 0.0) return x;
  return f + (x - f) * (dt / (tau + dt));
}

}  // namespace

const char* ToString(GimbalAxes a) {
  switch (a) {
    case GimbalAxes::kPitch:
      return "pitch";
    case GimbalAxes::kPitchRoll:
      return "2-axis";
    case GimbalAxes::kThreeAxis:
      return "3-axis";
  }
  return "?";
}

bool GimbalSimParams::IsValid(std::string* why) const {
  if (!Pos(max_rate_rad_s)) return Fail(why, "GimbalSimParams.max_rate_rad_s must be > 0");
  if (!(std::isfinite(hover_pitch_rad) && hover_pitch_rad >= -M_PI / 2 && hover_pitch_rad <= 0.5))
    return Fail(why, "GimbalSimParams.hover_pitch_rad must be in [-pi/2, 0.5]");
  if (!NonNeg(encoder_noise_rad))
    return Fail(why, "GimbalSimParams.encoder_noise_rad must be >= 0");
  for (double v : t_body_cam_m)
    if (!std::isfinite(v)) return Fail(why, "GimbalSimParams.t_body_cam_m must be finite");
  if (!(NonNeg(lag_s) && lag_s <= 1.0)) return Fail(why, "GimbalSimParams.lag_s must be in [0, 1]");
  if (!(NonNeg(stabilisation_lag_s) && stabilisation_lag_s <= 1.0))
    return Fail(why, "GimbalSimParams.stabilisation_lag_s must be in [0, 1]");
  if (!Pos(heading_follow_s)) return Fail(why, "GimbalSimParams.heading_follow_s must be > 0");
  return true;
}

void GimbalSim::Reset(double pitch, double roll, double body_pitch, double yaw) {
  sp_ = pitch_ = pitch;
  roll_f_ = roll;
  pitch_f_ = body_pitch;
  yaw_f_ = yaw;
  joints_ = JointsFor(pitch_, roll_f_, pitch_f_, 0.0);
  rates_ = GimbalAngles{};
}

GimbalAngles GimbalSim::JointsFor(double pitch, double roll_f, double pitch_f,
                                  double yaw_off) const {
  if (p_.axes == GimbalAxes::kPitch) return GimbalAngles{0.0, pitch - pitch_f, 0.0};
  // Joints J with R_level_body J = Rz(yaw_off) Ry(pitch): J = Rx(-roll) Ry(-pitch_b) Rz Ry.
  const Eigen::Matrix3d J = internal::RotX(-roll_f) * internal::RotY(-pitch_f) *
                            internal::RotZ(yaw_off) * internal::RotY(pitch);
  GimbalAngles g;
  g.pitch_rad = -std::asin(std::clamp(J(2, 0), -1.0, 1.0));
  g.roll_rad = std::atan2(J(2, 1), J(2, 2));
  g.yaw_rad = std::atan2(J(1, 0), J(0, 0));
  return g;
}

void GimbalSim::Step(double dt, double roll, double body_pitch, double yaw) {
  // Set-point response: first-order lag, slew-rate limited (lag 0: pure slew limit).
  double dp = 0.0;
  const double step_max = p_.max_rate_rad_s * dt;
  if (p_.lag_s <= 0.0) {
    dp = std::clamp(sp_ - pitch_, -step_max, step_max);
  } else {
    const double err = sp_ - pitch_;
    dp = std::clamp(err / p_.lag_s * dt, -step_max, step_max);
    if (std::abs(dp) > std::abs(err)) dp = err;
  }
  pitch_ += dp;
  // Stabilisation: the joints follow the body through the stabilisation lag.
  const double pitch_f_old = pitch_f_;
  roll_f_ = LowPass(roll_f_, roll, p_.stabilisation_lag_s, dt);
  pitch_f_ = LowPass(pitch_f_, body_pitch, p_.stabilisation_lag_s, dt);
  yaw_f_ = LowPass(yaw_f_, yaw, p_.heading_follow_s, dt);
  const GimbalAngles old = joints_;
  if (p_.axes == GimbalAxes::kPitch) {
    joints_ = GimbalAngles{0.0, pitch_ - pitch_f_, 0.0};
    rates_ = GimbalAngles{0.0, dp / dt - (pitch_f_ - pitch_f_old) / dt, 0.0};
    return;
  }
  const double yaw_off = p_.axes == GimbalAxes::kThreeAxis ? yaw_f_ - yaw : 0.0;
  joints_ = JointsFor(pitch_, roll_f_, pitch_f_, yaw_off);
  rates_ =
      GimbalAngles{(joints_.roll_rad - old.roll_rad) / dt, (joints_.pitch_rad - old.pitch_rad) / dt,
                   (joints_.yaw_rad - old.yaw_rad) / dt};
}

std::array<double, 9> GimbalSim::RotationOf(const GimbalAngles& j) const {
  return deck::BodyFromCameraRotation(j);
}

std::array<double, 9> GimbalSim::BodyFromCameraRotation() const { return RotationOf(joints_); }

std::array<double, 9> GimbalSim::BodyFromCameraRotationAgo(double e) const {
  return RotationOf(GimbalAngles{joints_.roll_rad - rates_.roll_rad * e,
                                 joints_.pitch_rad - rates_.pitch_rad * e,
                                 joints_.yaw_rad - rates_.yaw_rad * e});
}

bool LaserSimParams::IsValid(std::string* why) const {
  if (!(Pos(rate_hz) && rate_hz <= 1000))
    return Fail(why, "LaserSimParams.rate_hz must be in (0, 1000]");
  if (!(NonNeg(side_angle_rad) && side_angle_rad < 1.4))
    return Fail(why, "LaserSimParams.side_angle_rad must be in [0, 1.4)");
  if (!NonNeg(noise_m)) return Fail(why, "LaserSimParams.noise_m must be >= 0");
  if (!(NonNeg(dropout_probability) && dropout_probability < 1))
    return Fail(why, "LaserSimParams.dropout_probability must be in [0, 1)");
  if (!Pos(max_range_m)) return Fail(why, "LaserSimParams.max_range_m must be > 0");
  return true;
}

std::array<Eigen::Vector3d, 3> LaserDirectionsBody(const LaserSimParams& p) {
  const double sa = std::sin(p.side_angle_rad), ca = std::cos(p.side_angle_rad);
  return {Eigen::Vector3d(0.0, -sa, ca), Eigen::Vector3d(0.0, 0.0, 1.0),
          Eigen::Vector3d(0.0, sa, ca)};
}

double CastRay(const Eigen::Vector3d& o_w, const Eigen::Vector3d& d_w,
               const Eigen::Matrix3d& R_w_truck, const Eigen::Vector3d& t_w_truck, double L,
               double W, double H) {
  double best = std::numeric_limits<double>::infinity();
  if (d_w[2] > 1e-9) best = (0.0 - o_w[2]) / d_w[2];
  const Eigen::Vector3d o = R_w_truck.transpose() * (o_w - t_w_truck);
  const Eigen::Vector3d d = R_w_truck.transpose() * d_w;
  const double lo[3] = {-0.5 * L, -0.5 * W, 0.0}, hi[3] = {0.5 * L, 0.5 * W, H};
  double t0 = 0.0, t1 = best;
  for (int i = 0; i < 3; ++i) {
    if (std::abs(d[i]) < 1e-12) {
      if (o[i] < lo[i] || o[i] > hi[i]) return best;
      continue;
    }
    double a = (lo[i] - o[i]) / d[i], b = (hi[i] - o[i]) / d[i];
    if (a > b) std::swap(a, b);
    t0 = std::max(t0, a);
    t1 = std::min(t1, b);
    if (t0 > t1) return best;
  }
  return std::min(best, t0);
}

CameraModel CameraSimParams::Lens() const {
  CameraModel m;
  m.K = K;
  m.K.cx -= 0.5;
  m.K.cy -= 0.5;
  m.model = distortion;
  m.coeffs = distortion_coeffs;
  return m;
}

bool CameraSimParams::IsValid(std::string* why) const {
  std::string w;
  if (!K.IsValid(&w)) return Fail(why, "CameraSimParams.K: " + w);
  if (!(Pos(fps) && fps <= 240)) return Fail(why, "CameraSimParams.fps must be in (0, 240]");
  if (!NonNeg(exposure_s) || exposure_s > 0.1)
    return Fail(why, "CameraSimParams.exposure_s must be in [0, 0.1]");
  if (!(NonNeg(noise_sigma_min) && NonNeg(noise_sigma_max) && noise_sigma_min <= noise_sigma_max))
    return Fail(why, "CameraSimParams.noise_sigma_min must be in [0, noise_sigma_max]");
  if (!(Pos(illumination_min) && Pos(illumination_max) && illumination_min <= illumination_max))
    return Fail(why, "CameraSimParams.illumination_min must be in (0, illumination_max]");
  if (!(NonNeg(illumination_drift) && illumination_drift <= 0.5))
    return Fail(why, "CameraSimParams.illumination_drift must be in [0, 0.5]");
  if (!(NonNeg(glare_probability) && glare_probability <= 1))
    return Fail(why, "CameraSimParams.glare_probability must be in [0, 1]");
  if (!NonNeg(glare_max_level)) return Fail(why, "CameraSimParams.glare_max_level must be >= 0");
  if (jpeg_quality < 0 || jpeg_quality > 100)
    return Fail(why, "CameraSimParams.jpeg_quality must be in [0, 100]");
  if (deck_supersample < 1 || deck_supersample > 8)
    return Fail(why, "CameraSimParams.deck_supersample must be in [1, 8]");
  if (!(NonNeg(latency_min_s) && std::isfinite(latency_max_s) && latency_max_s >= latency_min_s &&
        latency_max_s <= 0.5))
    return Fail(why, "CameraSimParams.latency_min_s must be in [0, latency_max_s], max <= 0.5");
  if (!(NonNeg(latency_jitter_s) && latency_jitter_s <= 0.1))
    return Fail(why, "CameraSimParams.latency_jitter_s must be in [0, 0.1]");
  if (!(NonNeg(frame_drop_probability) && frame_drop_probability < 1))
    return Fail(why, "CameraSimParams.frame_drop_probability must be in [0, 1)");
  if (distortion != DistortionModel::kNone) {
    const CameraModel lens = Lens();
    if (!lens.IsValid(&w)) return Fail(why, "CameraSimParams lens (distortion): " + w);
  } else {
    for (double c : distortion_coeffs)
      if (c != 0.0)
        return Fail(why, "CameraSimParams.distortion_coeffs must be 0 without a distortion model");
  }
  if (!(std::isfinite(frame_drop_burst) && frame_drop_burst >= 1.0 && frame_drop_burst <= 100))
    return Fail(why, "CameraSimParams.frame_drop_burst must be in [1, 100]");
  return true;
}

}  // namespace deck::sim
