#include "analytic_pass.hpp"

#include <Eigen/Geometry>
#include <algorithm>
#include <cmath>
#include <limits>

#include "deck/estimate/level_view.hpp"
#include "deck/servo/ibvs.hpp"

namespace deck::test {
namespace {

constexpr double kG = 9.81;

Eigen::Matrix3d Rz(double yaw) {
  return Eigen::AngleAxisd(yaw, Eigen::Vector3d::UnitZ()).toRotationMatrix();
}

}  // namespace

AnalyticPass::AnalyticPass(const AnalyticPassParams& p, std::uint64_t seed)
    : prm_(p), rng_(seed * 0x9E3779B97F4A7C15ULL + 17) {
  steps_per_frame_ =
      std::max(1, static_cast<int>(std::lround(1.0 / (prm_.fps * prm_.physics_dt_s))));
  steps_per_laser_ =
      std::max(1, static_cast<int>(std::lround(1.0 / (prm_.laser_rate_hz * prm_.physics_dt_s))));
  bias_ = prm_.speed_bias * (2.0 * U_(rng_) - 1.0);
  lane_ = prm_.lane_offset_max_m * (2.0 * U_(rng_) - 1.0);
  truck_base_v_ = prm_.speed_m_s * (1.0 + bias_);
  truck_v_ = truck_base_v_;
  truck_x_ = -truck_v_ * prm_.lead_time_s;  // the truck's front
  const double alt = prm_.hover_altitude_m + 0.3 * (2.0 * U_(rng_) - 1.0);
  pos_ = Eigen::Vector3d(0.0, 0.3 * (2.0 * U_(rng_) - 1.0), -alt);
  yaw_ = 0.03 * (2.0 * U_(rng_) - 1.0);
  joint_ = gimbal_sp_ = prm_.hover_pitch_rad;
  prev_legs_z_ = pos_.z() + prm_.legs_below_body_m;
  imu_roll_drift_ = prm_.imu_tilt_drift_rad * N_(rng_);
  imu_pitch_drift_ = prm_.imu_tilt_drift_rad * N_(rng_);
  for (int i = 0; i < 3; ++i) odom_err_(i) = prm_.odom_vel_sigma_m_s * N_(rng_);
  if (prm_.start_relative) {
    truck_x_ = 20.0;
    pos_ = DeckW() + prm_.start_uav_minus_deck_m;
    v_ = Eigen::Vector3d(truck_v_ + prm_.start_relative_speed_m_s, 0.0, 0.0);
    cmd_.v_body = Eigen::Vector3d(v_.x(), 0.0, 0.0);
    yaw_ = 0.0;
    joint_ = gimbal_sp_ = prm_.start_gimbal_pitch_rad;
    prev_legs_z_ = pos_.z() + prm_.legs_below_body_m;
  }
}

Eigen::Vector3d AnalyticPass::DeckW() const {
  const double x = truck_x_ - prm_.deck_from_front_m;
  return {x, lane_, -prm_.truck_height_m};
}

Eigen::Vector3d AnalyticPass::TruckVelocityW() const { return {truck_v_, 0.0, 0.0}; }

Eigen::Matrix3d AnalyticPass::BodyW() const { return BodyAttitude(roll_, pitch_, yaw_); }

Eigen::Matrix3d AnalyticPass::CameraW(const Eigen::Matrix3d& R_w_body, double joint) const {
  return CameraAttitude(R_w_body, GimbalAngles{0.0, joint, 0.0});
}

double AnalyticPass::EventAccel(double t) const {
  double a = 0.0;
  for (const TruckEvent& e : prm_.events)
    if (t >= e.t_start_s && t < e.t_start_s + e.duration_s) a += e.accel_m_s2;
  return a;
}

double AnalyticPass::NadirRange(const Eigen::Matrix3d& R_w_body) {
  const Eigen::Vector3d d = R_w_body.col(2);
  if (!(d.z() > 1e-6)) return std::numeric_limits<double>::quiet_NaN();
  const double H = prm_.truck_height_m;
  const double t_roof = (-H - pos_.z()) / d.z();
  if (t_roof > 0.0) {
    const Eigen::Vector3d hit = pos_ + t_roof * d;
    const double front = truck_x_;
    if (hit.x() <= front && hit.x() >= front - prm_.truck_length_m &&
        std::abs(hit.y() - lane_) <= 0.5 * prm_.truck_width_m)
      return t_roof;
  }
  return (0.0 - pos_.z()) / d.z();
}

void AnalyticPass::Command(double t_decided_s, const Eigen::Vector3d& v_body_m_s,
                           double yaw_rate_rad_s, bool motors_off) {
  queue_.push_back({t_decided_s + prm_.latency_s, v_body_m_s, yaw_rate_rad_s, motors_off});
}

void AnalyticPass::Step() {
  const double dt = prm_.physics_dt_s;
  while (!queue_.empty() && queue_.front().t_s <= t_ + 1e-12) {
    cmd_ = queue_.front();
    queue_.pop_front();
  }
  // --- truck: driver speed (OU) through a 0.5 s drivetrain lag, plus jerk-limited events ---
  ou_ += -ou_ / prm_.speed_tau_s * dt +
         prm_.speed_variation * std::sqrt(2.0 * dt / prm_.speed_tau_s) * N_(rng_);
  const double v_drv = prm_.speed_m_s * (1.0 + bias_ + ou_);
  const double a_base = (v_drv - truck_base_v_) / 0.5;
  truck_base_v_ += a_base * dt;
  const double a_ev_target = EventAccel(t_);
  const double jmax = prm_.event_jerk_m_s3 * dt;
  event_a_ += std::clamp(a_ev_target - event_a_, -jmax, jmax);
  truck_dv_ += event_a_ * dt;
  const double v_new = std::max(0.0, truck_base_v_ + truck_dv_);
  truck_a_ = (v_new - truck_v_) / dt;
  truck_v_ = v_new;
  truck_x_ += truck_v_ * dt;
  // --- UAV ---
  if (prm_.gust_sigma_m_s > 0.0) {
    for (int i = 0; i < 3; ++i)
      gust_(i) += -gust_(i) / 1.0 * dt + prm_.gust_sigma_m_s * std::sqrt(2.0 * dt) * N_(rng_);
  }
  const Eigen::Vector3d wind = prm_.wind_w_m_s + gust_;
  const Eigen::Vector3d a_drag = (wind - v_) / prm_.wind_tau_s;
  if (cmd_.motors_off) {
    a_ = Eigen::Vector3d(0.0, 0.0, kG) + a_drag;
    yaw_rate_ = 0.0;
  } else {
    Eigen::Vector3d vc = Rz(yaw_) * cmd_.v_body;
    const double h = vc.head<2>().norm();
    if (h > prm_.max_speed_m_s) vc.head<2>() *= prm_.max_speed_m_s / h;
    vc.z() = std::clamp(vc.z(), -prm_.max_vz_m_s, prm_.max_vz_m_s);
    // PX4-like velocity loop: P on the velocity error (1/tau) with an integrator that takes out
    // a steady wind; the thrust must also cancel the drag.
    const Eigen::Vector3d ev = vc - v_;
    Eigen::Vector3d a_cmd(ev.x() / prm_.tau_xy_s + vel_int_.x(),
                          ev.y() / prm_.tau_xy_s + vel_int_.y(),
                          ev.z() / prm_.tau_z_s + vel_int_.z());
    const double amax = std::min(prm_.max_accel_m_s2, kG * std::tan(prm_.max_tilt_rad));
    const double an = a_cmd.head<2>().norm();
    // Anti-windup (as PX4): the integrator runs only while the acceleration is not saturated.
    // Integral gains as PX4's defaults: MPC_XY_VEL_I_ACC 0.4, MPC_Z_VEL_I_ACC 2.0 (1/s^2).
    if (an <= amax) vel_int_ += Eigen::Vector3d(0.4 * ev.x(), 0.4 * ev.y(), 2.0 * ev.z()) * dt;
    vel_int_ = vel_int_.cwiseMax(-3.0).cwiseMin(3.0);
    if (an > amax) a_cmd.head<2>() *= amax / an;
    a_cmd.z() = std::clamp(a_cmd.z(), -6.0, 6.0);
    // Thrust tilt: the horizontal thrust acceleration is a_cmd - drag, in the heading frame.
    const Eigen::Vector3d at = Rz(yaw_).transpose() * (a_cmd - a_drag);
    const double pitch_des =
        std::clamp(-std::atan2(at.x(), kG), -prm_.max_tilt_rad, prm_.max_tilt_rad);
    const double roll_des =
        std::clamp(std::atan2(at.y(), kG), -prm_.max_tilt_rad, prm_.max_tilt_rad);
    roll_ += (roll_des - roll_) / prm_.tau_att_s * dt;
    pitch_ += (pitch_des - pitch_) / prm_.tau_att_s * dt;
    // The acceleration the tilted thrust actually gives (attitude lag), plus drag.
    const Eigen::Vector3d a_thrust_h =
        Rz(yaw_) * Eigen::Vector3d(-kG * std::tan(pitch_), kG * std::tan(roll_), 0.0);
    a_ = Eigen::Vector3d(a_thrust_h.x(), a_thrust_h.y(), a_cmd.z() - a_drag.z()) + a_drag;
    yaw_rate_ += (cmd_.yaw_rate - yaw_rate_) / 0.2 * dt;
  }
  v_ += a_ * dt;
  pos_ += v_ * dt;
  yaw_ += yaw_rate_ * dt;
  // --- gimbal: one pitch joint, stabilised in pitch, slew-limited ---
  const double joint_target =
      std::clamp(gimbal_sp_ - pitch_, prm_.gimbal_min_rad - 0.6, prm_.gimbal_max_rad);
  const double sl = prm_.gimbal_rate_rad_s * dt;
  joint_ += std::clamp(joint_target - joint_, -sl, sl);
  // --- sensor error processes ---
  const double a_o = dt / prm_.odom_vel_tau_s;
  for (int i = 0; i < 3; ++i)
    odom_err_(i) += -odom_err_(i) * a_o + prm_.odom_vel_sigma_m_s * std::sqrt(2.0 * a_o) * N_(rng_);
  const double a_i = dt / prm_.imu_drift_tau_s;
  imu_roll_drift_ +=
      -imu_roll_drift_ * a_i + prm_.imu_tilt_drift_rad * std::sqrt(2.0 * a_i) * N_(rng_);
  imu_pitch_drift_ +=
      -imu_pitch_drift_ * a_i + prm_.imu_tilt_drift_rad * std::sqrt(2.0 * a_i) * N_(rng_);
  t_ += dt;
  ++step_;
  // --- lasers ---
  const Eigen::Matrix3d R_w_body = BodyW();
  if (step_ % steps_per_laser_ == 0) {
    LaserSample s;
    s.t_s = t_;
    double r = NadirRange(R_w_body) + prm_.laser_sigma_m * N_(rng_);
    if (U_(rng_) < prm_.laser_dropout) r = std::numeric_limits<double>::quiet_NaN();
    s.range_m = r;
    s.R_w_body_meas = BodyAttitude(roll_ + imu_roll_drift_ + prm_.imu_tilt_white_rad * N_(rng_),
                                   pitch_ + imu_pitch_drift_ + prm_.imu_tilt_white_rad * N_(rng_),
                                   yaw_ + 0.002 * N_(rng_));
    s.v_uav_odom_w = v_ + odom_err_;
    lasers_.push_back(s);
  }
  // --- contact ---
  if (!contact_.happened) {
    const Eigen::Vector3d deck = DeckW();
    const double front = truck_x_;
    const bool inside = pos_.x() <= front && pos_.x() >= front - prm_.truck_length_m &&
                        std::abs(pos_.y() - lane_) <= 0.5 * prm_.truck_width_m;
    const double legs_z = pos_.z() + prm_.legs_below_body_m;
    const double surface = inside ? -prm_.truck_height_m : 0.0;
    if (legs_z >= surface) {
      contact_.happened = true;
      contact_.t_s = t_;
      contact_.dx_m = pos_.x() - deck.x();
      contact_.dy_m = pos_.y() - deck.y();
      contact_.v_down_m_s = v_.z();
      contact_.v_rel_horizontal_m_s = std::hypot(v_.x() - truck_v_, v_.y());
      contact_.on_roof = inside && prev_legs_z_ < -prm_.truck_height_m;
      const double half = 0.75;  // deck square half side
      contact_.on_deck =
          contact_.on_roof && std::abs(contact_.dx_m) <= half && std::abs(contact_.dy_m) <= half;
    }
    prev_legs_z_ = legs_z;
  }
}

PassFrame AnalyticPass::NextFrame() {
  if (frames_ > 0) {
    for (int i = 0; i < steps_per_frame_; ++i) Step();
  }
  ++frames_;
  PassFrame f;
  f.t_s = t_;
  f.lasers.swap(lasers_);
  lasers_.clear();
  const Eigen::Matrix3d R_w_body = BodyW();
  f.R_w_cam = CameraW(R_w_body, joint_);
  f.p_uav_w = pos_;
  f.v_uav_w = v_;
  f.p_deck_w = DeckW();
  f.v_deck_w = TruckVelocityW();
  f.a_deck_w = Eigen::Vector3d(truck_a_, 0.0, 0.0);
  // Onboard measurements.
  const double roll_m = roll_ + imu_roll_drift_ + prm_.imu_tilt_white_rad * N_(rng_);
  const double pitch_m = pitch_ + imu_pitch_drift_ + prm_.imu_tilt_white_rad * N_(rng_);
  f.yaw_odom_rad = yaw_ + 0.002 * N_(rng_);
  f.R_w_body_meas = BodyAttitude(roll_m, pitch_m, f.yaw_odom_rad);
  f.gimbal_joint_meas_rad = joint_ + prm_.encoder_sigma_rad * N_(rng_);
  f.R_w_cam_meas = CameraW(f.R_w_body_meas, f.gimbal_joint_meas_rad);
  f.v_uav_odom_w = v_ + odom_err_;
  f.altitude_odom_m = -pos_.z() + 0.05 * N_(rng_);
  // The ring.
  const Eigen::Vector3d p_cam = pos_ + R_w_body * prm_.t_body_cam_m;
  Pose3 T_cam_deck;
  const Eigen::Matrix3d Rcw = f.R_w_cam.transpose();
  const Eigen::Vector3d t = Rcw * (f.p_deck_w - p_cam);
  for (int r = 0; r < 3; ++r) {
    for (int c = 0; c < 3; ++c) T_cam_deck.R[3 * r + c] = Rcw(r, c);
    T_cam_deck.t[r] = t(r);
  }
  Ellipse e;
  if (t.z() > 0.2 && ProjectCircle(prm_.K, T_cam_deck, prm_.ring_radius_m, &e)) {
    const CameraIntrinsics& K = prm_.K;
    const double cu = K.fx * t.x() / t.z() + K.cx, cv = K.fy * t.y() / t.z() + K.cy;
    const bool centre_in = cu >= 0 && cv >= 0 && cu < K.width && cv < K.height;
    const Ellipse ec = e.Canonical();
    const double vf = VisibleFraction(e, K.width, K.height);
    const bool big = ec.a > prm_.max_ring_radius_heights * K.height;
    f.visible_fraction = vf;
    f.ring_in_view = centre_in && !big && vf >= prm_.min_visible_fraction && ec.b >= 3.0;
    const bool detected = U_(rng_) < prm_.detect_probability;
    if (f.ring_in_view && detected) {
      const double k = 1.0 + 3.0 * (1.0 - vf);  // as deck::EllipseNoiseParams::border_cut_gain
      f.ellipse_ok = true;
      f.ellipse_px = {
          e.cx + k * prm_.center_sigma_px * N_(rng_), e.cy + k * prm_.center_sigma_px * N_(rng_),
          e.a + k * prm_.axis_sigma_px * N_(rng_), e.b + k * prm_.axis_sigma_px * N_(rng_),
          e.theta_rad + k *
                            (prm_.angle_sigma_rad +
                             prm_.angle_roundness_rad_px / std::max(ec.a - ec.b, 0.5)) *
                            N_(rng_)};
    } else if (centre_in && big && detected) {
      f.center_ok = true;
      f.center_u_px = cu + prm_.close_center_sigma_px * N_(rng_);
      f.center_v_px = cv + prm_.close_center_sigma_px * N_(rng_);
    }
  }
  return f;
}

double AimPitch(const Eigen::Vector3d& q, double min_rad, double max_rad) {
  return std::clamp(std::atan2(-q.z(), q.x()), min_rad, max_rad);
}

void TruthPursuit(AnalyticPass* pass, const PassFrame& f, double height_above_deck_m,
                  double behind_m) {
  const AnalyticPassParams& P = pass->params();
  const Eigen::Vector3d rel = f.p_deck_w - f.p_uav_w;
  const Eigen::Matrix3d Rz_t = Rz(pass->UavYaw()).transpose();
  const Eigen::Vector3d cam = f.p_uav_w + pass->BodyW() * P.t_body_cam_m;
  const Eigen::Vector3d q_level = Rz_t * (f.p_deck_w - cam);
  // Aim the gimbal at the deck when it is near, else the hover pitch.
  pass->CommandGimbal(rel.head<2>().norm() < 12.0
                          ? AimPitch(q_level, P.gimbal_min_rad, P.gimbal_max_rad)
                          : P.hover_pitch_rad);
  Eigen::Vector3d v_w = Eigen::Vector3d::Zero();
  if (rel.x() > -0.5) {  // the deck has reached the UAV: chase, braking the closing speed
    const Eigen::Vector3d target =
        f.p_deck_w + Eigen::Vector3d(-behind_m, 0.0, -height_above_deck_m);
    const Eigen::Vector3d e = target - f.p_uav_w;
    const double d = e.head<2>().norm();
    const double s = std::min(1.5 * d, std::sqrt(2.0 * 3.0 * d));
    v_w.head<2>() = f.v_deck_w.head<2>() + 0.4 * f.a_deck_w.head<2>();
    if (d > 1e-9) v_w.head<2>() += e.head<2>() / d * s;
    v_w.z() = f.v_deck_w.z() + std::clamp(1.2 * e.z(), -1.5, 1.5);
  }
  pass->Command(f.t_s, Rz_t * v_w, 0.0, false);
}

}  // namespace deck::test
