// An analytic truck pass for the control tests: no rendering, the deck ring is projected
// exactly and measured with known noise, so estimators and laws can be judged against truth.
//
//  - World `w`: x along the (straight) road, y right, z down; ground z = 0, deck z = -1.5 m.
//  - Truck: a box whose front passes x = 0 at lead_time_s; speed = nominal x (1 + bias + OU
//    fluctuation) + scheduled events (braking / accelerating at a given rate, jerk-limited).
//  - UAV: velocity-controlled quadrotor-like model: first-order velocity response with an
//    acceleration limit and a command latency; the body tilts with the horizontal
//    acceleration (roll/pitch = atan(a/g) through a first-order attitude lag, tilt-limited),
//    so the camera on a pitch-only gimbal rolls with every lateral correction. Optional wind
//    as an extra acceleration (drag-like: (wind - v) / wind_tau_s).
//  - Gimbal: one pitch joint, stabilised: the joint tracks (set-point - body pitch) with a
//    slew-rate limit; the encoder reports the joint angle with noise.
//  - Camera 640x360, f = 380 px; a frame sees the ring when its centre is in the image, at
//    least min_visible_fraction of the outline is in view (the detector refits border-cut
//    rings; docs/sim.md counts a frame detectable when the centre is in view) and the minor
//    axis is >= 3 px and the ring's radius
//    is below max_ring_radius_heights; then the ellipse (exact projection) plus white noise in
//    (cx, cy, a, b, theta) with the levels of deck::EllipseNoiseParams (the angle's noise grows
//    for round ellipses, every level with the part of the ring out of view). A larger ring whose
//    centre is in view gives the centre only.
//  - Lasers: nadir beam along body +z at 100 Hz against the roof (within the truck box) or the
//    ground, noise and dropouts. Odometry velocity with an OU error; IMU roll/pitch with white
//    noise plus an OU drift.
#pragma once

#include <Eigen/Core>
#include <cstdint>
#include <deque>
#include <random>
#include <vector>

#include "deck/core/camera.hpp"
#include "deck/core/ellipse.hpp"

namespace deck::test {

struct TruckEvent {
  double t_start_s = 0.0;
  double accel_m_s2 = 0.0;  ///< negative: braking
  double duration_s = 0.0;
};

struct AnalyticPassParams {
  // --- truck ---
  double speed_m_s = 30.0 / 3.6;
  double speed_bias = 0.03;       ///< uniform +-, fraction
  double speed_variation = 0.04;  ///< OU std-dev, fraction
  double speed_tau_s = 2.0;
  double lead_time_s = 1.5;  ///< the truck's front passes under the hover point at this time
  double truck_length_m = 3.0, truck_width_m = 1.5, truck_height_m = 1.5;
  double deck_from_front_m = 2.2;
  double lane_offset_max_m = 0.25;
  double ring_radius_m = 0.525;
  std::vector<TruckEvent> events;
  double event_jerk_m_s3 = 15.0;  ///< how fast an event's acceleration ramps in and out
  // --- UAV ---
  double hover_altitude_m = 4.0;
  double tau_xy_s = 0.35, tau_z_s = 0.25;
  double max_accel_m_s2 = 6.0;
  double max_tilt_rad = 0.61;  ///< 35 deg
  double tau_att_s = 0.12;     ///< attitude lag behind the acceleration's tilt
  double latency_s = 0.06;     ///< command latency
  double max_speed_m_s = 17.0, max_vz_m_s = 4.0;
  Eigen::Vector3d wind_w_m_s = Eigen::Vector3d::Zero();
  double wind_tau_s = 4.0;      ///< drag time constant: the wind's pull is (wind - v) / tau
  double gust_sigma_m_s = 0.0;  ///< OU turbulence on the wind, std-dev per axis
  double legs_below_body_m = 0.15;
  Eigen::Vector3d t_body_cam_m{0.10, 0.0, 0.10};
  double gimbal_rate_rad_s = 2.0;
  double gimbal_min_rad = -1.5707963267948966, gimbal_max_rad = 0.5235987755982988;
  double hover_pitch_rad = -1.5;
  // --- sensors ---
  CameraIntrinsics K{380.0, 380.0, 320.0, 180.0, 640, 360};
  double fps = 30.0;
  double detect_probability = 0.97;
  double min_visible_fraction = 0.4;
  /// A ring whose semi-major axis exceeds this many image heights is not detected (docs/sim.md:
  /// "not much larger than the image"); its centre alone is, when in view.
  double max_ring_radius_heights = 0.6;
  double center_sigma_px = 1.0, axis_sigma_px = 1.0, angle_sigma_rad = 0.03;
  double angle_roundness_rad_px = 1.0;  ///< as deck::EllipseNoiseParams
  double close_center_sigma_px = 2.0;
  double laser_rate_hz = 100.0, laser_sigma_m = 0.02, laser_dropout = 0.01;
  double odom_vel_sigma_m_s = 0.05, odom_vel_tau_s = 0.5;
  double imu_tilt_white_rad = 0.004, imu_tilt_drift_rad = 0.006, imu_drift_tau_s = 5.0;
  double encoder_sigma_rad = 0.002;
  double physics_dt_s = 1.0 / 300.0;
  // --- optional mid-air start (a hand-over state, for comparing servo laws) ---
  bool start_relative = false;
  Eigen::Vector3d start_uav_minus_deck_m{-3.0, 0.0, -2.5};  ///< world, z down
  double start_relative_speed_m_s = 0.0;                    ///< UAV speed - truck speed
  double start_gimbal_pitch_rad = -0.35;
};

struct LaserSample {
  double t_s = 0.0;
  double range_m = 0.0;  ///< NaN: dropout
  Eigen::Matrix3d R_w_body_meas = Eigen::Matrix3d::Identity();
  Eigen::Vector3d v_uav_odom_w = Eigen::Vector3d::Zero();
};

/// What the pipeline gets at one camera frame, plus the truth at the exposure time.
struct PassFrame {
  double t_s = 0.0;
  bool ellipse_ok = false;  ///< the ring was detected
  Ellipse ellipse_px;
  double visible_fraction = 1.0;
  bool center_ok = false;  ///< close range: centre only (ellipse_ok false)
  double center_u_px = 0.0, center_v_px = 0.0;
  Eigen::Matrix3d R_w_cam_meas = Eigen::Matrix3d::Identity();
  Eigen::Matrix3d R_w_body_meas = Eigen::Matrix3d::Identity();
  double gimbal_joint_meas_rad = 0.0;
  Eigen::Vector3d v_uav_odom_w = Eigen::Vector3d::Zero();
  double yaw_odom_rad = 0.0;
  double altitude_odom_m = 0.0;     ///< above ground
  std::vector<LaserSample> lasers;  ///< nadir samples since the previous frame
  // --- truth ---
  Eigen::Vector3d p_uav_w = Eigen::Vector3d::Zero();
  Eigen::Vector3d v_uav_w = Eigen::Vector3d::Zero();
  Eigen::Vector3d p_deck_w = Eigen::Vector3d::Zero();
  Eigen::Vector3d v_deck_w = Eigen::Vector3d::Zero();
  Eigen::Vector3d a_deck_w = Eigen::Vector3d::Zero();
  Eigen::Matrix3d R_w_cam = Eigen::Matrix3d::Identity();
  bool ring_in_view = false;  ///< truth: the ring would be detectable (before the dropout draw)
  Eigen::Vector3d p_rel_w() const { return p_deck_w - p_uav_w; }
};

struct Contact {
  bool happened = false;
  bool on_deck = false;  ///< legs on the deck square
  bool on_roof = false;  ///< legs on the truck roof (deck or not)
  double t_s = 0.0;
  double dx_m = 0.0, dy_m = 0.0;      ///< body - deck centre, m
  double v_down_m_s = 0.0;            ///< vertical speed at contact, m/s
  double v_rel_horizontal_m_s = 0.0;  ///< relative to the truck, m/s
};

class AnalyticPass {
 public:
  AnalyticPass(const AnalyticPassParams& p, std::uint64_t seed);
  /// Runs the physics to the next camera frame and returns its sensor data.
  PassFrame NextFrame();
  /// A command from the pipeline, decided at t_decided_s; it acts after the latency.
  /// Velocity in the levelled body frame (FRD, yaw only), m/s.
  void Command(double t_decided_s, const Eigen::Vector3d& v_body_m_s, double yaw_rate_rad_s,
               bool motors_off);
  /// Gimbal pitch set-point (absolute, relative to the horizon), rad.
  void CommandGimbal(double pitch_rad) { gimbal_sp_ = pitch_rad; }
  const Contact& contact() const { return contact_; }
  double t() const { return t_; }
  const AnalyticPassParams& params() const { return prm_; }
  /// Truth helpers.
  Eigen::Vector3d DeckW() const;
  Eigen::Vector3d TruckVelocityW() const;
  Eigen::Vector3d UavW() const { return pos_; }
  Eigen::Vector3d UavVelocityW() const { return v_; }
  double UavYaw() const { return yaw_; }
  Eigen::Matrix3d BodyW() const;

 private:
  struct Cmd {
    double t_s;
    Eigen::Vector3d v_body;
    double yaw_rate;
    bool motors_off;
  };
  void Step();
  double EventAccel(double t) const;
  Eigen::Matrix3d CameraW(const Eigen::Matrix3d& R_w_body, double joint) const;
  double NadirRange(const Eigen::Matrix3d& R_w_body);

  AnalyticPassParams prm_;
  std::mt19937_64 rng_;
  std::normal_distribution<double> N_{0.0, 1.0};
  std::uniform_real_distribution<double> U_{0.0, 1.0};
  double t_ = 0.0;
  long step_ = 0;
  long frames_ = 0;
  int steps_per_frame_ = 10, steps_per_laser_ = 3;
  // truck
  double truck_x_ = 0.0, truck_v_ = 0.0, ou_ = 0.0, bias_ = 0.0, lane_ = 0.0, event_a_ = 0.0;
  double truck_base_v_ = 0.0, truck_dv_ = 0.0, truck_a_ = 0.0;
  // UAV
  Eigen::Vector3d pos_ = Eigen::Vector3d::Zero(), v_ = Eigen::Vector3d::Zero();
  Eigen::Vector3d vel_int_ = Eigen::Vector3d::Zero();  // the autopilot's integral term
  Eigen::Vector3d a_ = Eigen::Vector3d::Zero();
  double roll_ = 0.0, pitch_ = 0.0, yaw_ = 0.0, yaw_rate_ = 0.0;
  double joint_ = 0.0, gimbal_sp_ = 0.0;
  std::deque<Cmd> queue_;
  Cmd cmd_{0.0, Eigen::Vector3d::Zero(), 0.0, false};
  Eigen::Vector3d gust_ = Eigen::Vector3d::Zero();
  // sensor errors
  Eigen::Vector3d odom_err_ = Eigen::Vector3d::Zero();
  double imu_roll_drift_ = 0.0, imu_pitch_drift_ = 0.0;
  std::vector<LaserSample> lasers_;
  double prev_legs_z_ = 0.0;
  Contact contact_;
};

/// A reference pursuit that uses the truth (for open-loop estimator tests): holds the hover
/// point until the deck has passed under it, then chases it with v = v_truck + k (target - p),
/// target `height_above_deck_m` above the deck and `behind_m` behind it, the gimbal aimed at the
/// deck. Returns nothing; commands `pass` directly.
void TruthPursuit(AnalyticPass* pass, const PassFrame& f, double height_above_deck_m,
                  double behind_m);

/// The gimbal pitch that points the optical axis at a point `q_level` (deck - camera, in the
/// levelled body frame: x forward, z down), clamped to [min, max].
double AimPitch(const Eigen::Vector3d& q_level, double min_rad, double max_rad);

}  // namespace deck::test
