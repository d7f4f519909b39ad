/// \file
/// \brief The simulator's sensors: the camera (timing: latency from exposure to frame
/// available, frame drops; the image itself comes from the internal renderer), the gimbal
/// it rides on (pitch-only by default, 2- or 3-axis as options; slew limit and lag), the
/// three point lasers fixed to the body, and the odometry (position, velocity, attitude from
/// the IMU, body rates).
///
/// Frames: world `w` (road frame, z down), body FRD (it rolls and pitches), gimbal angles as
/// in deck/servo/frames.hpp but *relative to the body* (the encoder's joint angles).
///
/// \code
///   deck::sim::GimbalSimParams gp;                  // pitch-only, 2 rad/s, 50 ms lag
///   deck::sim::GimbalSim gimbal(gp);
///   gimbal.Reset(gp.hover_pitch_rad, roll, pitch, yaw);
///   gimbal.SetSetpoint(-1.2);                       // camera pitch below the horizon, rad
///   gimbal.Step(1.0 / 300.0, roll, pitch, yaw);     // body attitude (truth) this step
///   deck::GimbalAngles joints = gimbal.joints();    // what the encoders read (no noise)
///   std::array<double, 9> R_body_cam = gimbal.BodyFromCameraRotation();
/// \endcode
#pragma once

#include <array>
#include <string>

#include <Eigen/Core>

#include "deck/core/camera.hpp"
#include "deck/core/camera_model.hpp"
#include "deck/servo/frames.hpp"

namespace deck::sim {

/// Which camera axes the gimbal stabilises.
enum class GimbalAxes {
  kPitch,      ///< pitch only (the paper's Zenmuse X3 set-up as used): the camera rolls with
               ///< the body
  kPitchRoll,  ///< 2-axis: roll and pitch held to the set-point
  kThreeAxis,  ///< 3-axis: roll and pitch held, heading follows the body's smoothed heading
};
const char* ToString(GimbalAxes a);

/// Stabilised gimbal (Zenmuse X3-like).
struct GimbalSimParams {
  double max_rate_rad_s = 2.0;       ///< slew-rate limit of the set-point response, rad/s, > 0
  double hover_pitch_rad = -1.5;     ///< pitch while hovering (nearly straight down), rad
  double encoder_noise_rad = 0.002;  ///< noise on each reported angle, rad, >= 0
  /// Camera centre in the body frame, m (also given to the IBVS as t_body_cam_m).
  std::array<double, 3> t_body_cam_m{0.10, 0.0, 0.10};
  GimbalAxes axes = GimbalAxes::kPitch;
  /// First-order lag of the set-point response (before the slew limit), s, >= 0; 0: the
  /// first simulator's pure slew-rate limit.
  double lag_s = 0.05;
  /// Lag of the stabilisation: the joints follow the body's attitude through a first-order
  /// filter of this time constant, s, >= 0 (0: perfect).
  double stabilisation_lag_s = 0.01;
  /// kThreeAxis: the camera heading follows the body's heading through this low-pass, s, > 0.
  double heading_follow_s = 0.3;
  bool IsValid(std::string* why) const;
};

/// The gimbal's state: the stabilised set-point response and the joints.
class GimbalSim {
 public:
  explicit GimbalSim(const GimbalSimParams& p) : p_(p) {}
  /// Camera pitch (relative to the horizon) `pitch_rad`, body attitude roll/pitch/yaw.
  void Reset(double pitch_rad, double body_roll, double body_pitch, double body_yaw);
  /// New set-point: camera pitch relative to the horizon (the levelled body frame), rad.
  void SetSetpoint(double pitch_rad) { sp_ = pitch_rad; }
  /// Advances by dt with the body's true attitude at the end of the step.
  void Step(double dt, double body_roll, double body_pitch, double body_yaw);
  /// Joint angles relative to the body (frames.hpp order Rz(yaw) Ry(pitch) Rx(roll)).
  GimbalAngles joints() const { return joints_; }
  /// d(joints)/dt over the last step, rad/s.
  GimbalAngles joint_rates() const { return rates_; }
  /// The camera's pitch relative to the horizon that the set-point response has reached.
  double stabilised_pitch_rad() const { return pitch_; }
  /// R_body_cam (row-major) for the current joints.
  std::array<double, 9> BodyFromCameraRotation() const;
  /// R_body_cam for joints moved back by `seconds` along their rates (motion blur).
  std::array<double, 9> BodyFromCameraRotationAgo(double seconds) const;
  const GimbalSimParams& params() const { return p_; }

 private:
  GimbalAngles JointsFor(double pitch, double roll_f, double pitch_f, double yaw_off) const;
  std::array<double, 9> RotationOf(const GimbalAngles& j) const;
  GimbalSimParams p_;
  double sp_ = 0.0, pitch_ = 0.0;
  double roll_f_ = 0.0, pitch_f_ = 0.0, yaw_f_ = 0.0;
  GimbalAngles joints_, rates_;
};

/// Three SF30-like point lasers at the body origin, fixed to the body: nadir and
/// +-side_angle about body x.
struct LaserSimParams {
  double rate_hz = 100.0;             ///< sample rate, Hz, (0, 1000]
  double side_angle_rad = 0.5236;     ///< outward skew of the side lasers (paper: ~30 deg)
  double noise_m = 0.02;              ///< range noise std-dev, m, >= 0
  double dropout_probability = 0.01;  ///< reading lost (NaN), [0, 1)
  double max_range_m = 100.0;         ///< no return beyond, m, > 0
  bool IsValid(std::string* why) const;
};

/// Unit directions of the three lasers in the body frame (left, nadir, right).
std::array<Eigen::Vector3d, 3> LaserDirectionsBody(const LaserSimParams& p);

/// Range along the ray o_w + r d_w to the truck box (truck frame: x forward, y right, z down
/// from the roof, z in [0, H]; pose R_w_truck, t_w_truck) or the ground z = 0; +inf if none.
double CastRay(const Eigen::Vector3d& o_w, const Eigen::Vector3d& d_w,
               const Eigen::Matrix3d& R_w_truck, const Eigen::Vector3d& t_w_truck, double L,
               double W, double H);

/// The onboard camera, its timing and the image effects (each randomised per run).
struct CameraSimParams {
  CameraIntrinsics K{380.0, 380.0, 320.0, 180.0, 640, 360};  ///< 640x360, ~80 deg HFOV
  double fps = 30.0;                                         ///< frame rate, Hz, (0, 240]
  double exposure_s = 0.008;  ///< exposure for motion blur, s, >= 0 (0 = no motion blur)
  double noise_sigma_min = 1.0, noise_sigma_max = 4.0;      ///< grey levels, 0 <= min <= max
  double illumination_min = 0.65, illumination_max = 1.25;  ///< global gain range, > 0
  double illumination_drift = 0.06;  ///< slow (cloud) gain oscillation amplitude, [0, 0.5]
  /// Sun glare: with this probability a run has a glossy deck; the sun's specular
  /// reflection adds a bright blob (up to glare_max_level grey levels) where it falls.
  double glare_probability = 0.5;
  double glare_max_level = 180.0;
  bool shadow = true;                 ///< draw the UAV's shadow
  int jpeg_quality = 85;              ///< JPEG round trip quality, [1, 100]; 0 = no JPEG
  int deck_supersample = 2;           ///< RenderDeck samples per pixel per axis, [1, 8]
  bool apriltag_placeholder = false;  ///< a grey square in the deck centre
  /// Latency from exposure to the frame being available to the pipeline (USB/CSI transfer,
  /// ISP, driver), s: per run uniform in [latency_min_s, latency_max_s] ...
  double latency_min_s = 0.03;
  double latency_max_s = 0.06;
  double latency_jitter_s = 0.005;  ///< ... + uniform [0, this) per frame, s, >= 0
  /// Frames lost in transport: a frame is dropped with this probability, [0, 1) ...
  double frame_drop_probability = 0.01;
  /// ... and drops come in bursts of this mean length (frames), >= 1 (Gilbert model).
  double frame_drop_burst = 2.0;
  /// Lens distortion (deck::CameraModel's models and coefficient order; kNone: a pinhole).
  /// The frames are rendered through it (docs/sim.md, "Lens"): K is then the calibration's
  /// intrinsics in this struct's pixel-corner convention (OpenCV's cx, cy + 0.5).
  DistortionModel distortion = DistortionModel::kNone;
  std::array<double, 8> distortion_coeffs{};
  /// The pipeline is given the calibration (PipelineSetup::camera) so its detector undistorts
  /// the edge points; false: it sees the distorted frames as if from a pinhole (to measure what
  /// the calibration buys).
  bool pipeline_knows_distortion = true;
  /// The lens as a deck::CameraModel (OpenCV's pixel-centre convention: K.cx, K.cy - 0.5).
  CameraModel Lens() const;
  bool IsValid(std::string* why) const;
};

}  // namespace deck::sim
