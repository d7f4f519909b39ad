/// \file
/// \brief Seeded closed-loop truck-pass simulation: a UAV hovering over a road lands on the
/// MBZIRC deck of a passing truck, running the real pipeline on rendered frames
/// (tracker -> IBVS + gimbal law -> mission -> velocity-controlled quadrotor).
///
/// World frame `w` ("road frame"): origin on the road centreline under the UAV's hover point,
/// x along the truck's direction of travel there, y to the right, z down (NED-like), metres.
/// The ground is the plane z = 0; the deck lies at z = -truck.height_m. The UAV is kinematic
/// (velocity-controlled, levelled attitude), so the body control frame is the world frame
/// turned by the yaw (deck/servo/frames.hpp).
///
/// What the pipeline sees: rendered 8-bit frames, gimbal encoder angles, three laser ranges,
/// odometry (GPS/IMU-grade noise) and the *nominal* truck speed with the road direction
/// (known a priori, as in the paper). No ground truth enters the loop; it is used only to
/// score the run. A run depends only on (params, seed): the processing delay is modelled
/// (`PipelineParams::processing_delay_s`) unless `use_measured_delay` is set.
///
/// \code
///   deck::sim::ScenarioParams p;              // 15 km/h, straight road, paper-like set-up
///   p.truck.speed_kmh = 30.0;
///   std::string why;
///   if (!p.IsValid(&why)) { /* report why */ }
///   deck::sim::RunResult r = deck::sim::RunTruckPass(p, /*seed=*/7);
///   if (r.outcome == deck::sim::Outcome::kLanded) printf("%.2f m\n", r.touchdown_error_m);
///   std::vector<deck::sim::RunResult> all = deck::sim::RunMonteCarlo(p, 1, 200, /*jobs=*/2);
///   deck::sim::MonteCarloSummary s = deck::sim::Summarize(all);
/// \endcode
#pragma once

#include <array>
#include <cstdint>
#include <functional>
#include <string>
#include <vector>

#include <opencv2/core.hpp>

#include "deck/core/camera.hpp"
#include "deck/mission/lasers.hpp"
#include "deck/mission/mission.hpp"
#include "deck/servo/gimbal.hpp"
#include "deck/servo/ibvs.hpp"
#include "deck/synth/deck_pattern_render.hpp"
#include "deck/track/deck_tracker.hpp"

namespace deck::sim {

/// The road: 3 m wide (paper), straight or a constant-curvature arc.
struct RoadParams {
  double width_m = 3.0;  ///< asphalt width, m, > 0
  /// Curvature of the centreline, 1/m, |k| <= 0.02; 0 = straight, 0.005 = a gentle curve of
  /// 200 m radius (positive turns right). The feed-forward uses the road tangent at the UAV.
  double curvature_1_m = 0.0;
  bool IsValid(std::string* why) const;
};

/// The truck (Toro-like utility vehicle) with the deck on its rear.
struct TruckParams {
  double speed_kmh = 15.0;  ///< nominal speed, known to the UAV, km/h, (0, 100]
  /// Human driver: per-run mean offset, uniform in +-speed_bias (fraction of the nominal).
  double speed_bias = 0.03;
  /// Human driver: Ornstein-Uhlenbeck speed fluctuation, std-dev as a fraction, >= 0 ...
  double speed_variation = 0.04;
  double speed_variation_tau_s = 2.0;  ///< ... and its correlation time, s, > 0
  double length_m = 3.0;               ///< body length, m, > deck side
  double width_m = 1.5;                ///< body width, m (paper: 1.5)
  double height_m = 1.5;               ///< deck height above the ground, m (paper: 1.5)
  double deck_from_front_m = 2.2;      ///< deck centre behind the front of the body, m
  double lateral_offset_max_m = 0.25;  ///< lane offset of the truck, uniform +-, m, >= 0
  /// The truck's front passes under the hover point this long after the start, s, > 0 ...
  double lead_time_s = 1.5;
  double lead_time_jitter_s = 0.3;  ///< ... +- this (uniform), s, >= 0
  bool IsValid(std::string* why) const;
};

/// Velocity-controlled quadrotor (DJI Matrice 100-like) and its odometry.
struct UavParams {
  double tau_xy_s = 0.35;                  ///< first-order horizontal velocity response, s, > 0
  double tau_z_s = 0.25;                   ///< vertical, s, > 0
  double tau_yaw_s = 0.2;                  ///< yaw rate, s, > 0
  double max_accel_m_s2 = 6.0;             ///< horizontal acceleration limit, m/s^2, > 0
  double command_latency_s = 0.05;         ///< command to actuation, s, >= 0 ...
  double command_latency_jitter_s = 0.02;  ///< ... + uniform [0, this) per run, s, >= 0
  /// Paper Table 1: 17 m/s horizontal, 4 m/s vertical (the flight controller's limits).
  VelocityLimits limits;
  double hover_altitude_m = 4.0;         ///< above ground, m (paper laser geometry: 4 m)
  double hover_altitude_jitter_m = 0.3;  ///< uniform +-, m, >= 0
  double hover_lateral_max_m = 0.5;      ///< hover point off the road centre, uniform +-, m
  double yaw_offset_max_rad = 0.05;      ///< initial yaw off the road direction, uniform +-
  double legs_below_body_m = 0.15;       ///< bottom of the legs below the body origin, m, > 0
  // --- odometry (GPS + IMU fusion) ---
  double odom_pos_noise_m = 0.05;        ///< white position noise, m, >= 0
  double odom_pos_walk_m_sqrt_s = 0.05;  ///< position bias random walk, m/sqrt(s), >= 0
  double odom_yaw_noise_rad = 0.01;      ///< white yaw noise, rad, >= 0
  double odom_yaw_bias_max_rad = 0.02;   ///< constant yaw bias, uniform +-, rad, >= 0
  bool IsValid(std::string* why) const;
};

/// Stabilised pitch gimbal (Zenmuse X3-like), roll and yaw held at 0.
struct GimbalSimParams {
  double max_rate_rad_s = 2.0;       ///< slew-rate limit of the pitch axis, rad/s, > 0
  double hover_pitch_rad = -1.5;     ///< pitch while hovering (nearly straight down), rad
  double encoder_noise_rad = 0.002;  ///< noise on the reported angle, rad, >= 0
  /// Camera centre in the body frame, m (also given to the IBVS as t_body_cam_m).
  std::array<double, 3> t_body_cam_m{0.10, 0.0, 0.10};
  bool IsValid(std::string* why) const;
};

/// Three SF30-like point lasers at the body origin: nadir and +-side_angle about body x.
struct LaserSimParams {
  double rate_hz = 100.0;             ///< sample rate, Hz, (0, 1000]
  double side_angle_rad = 0.5236;     ///< outward skew of the side lasers (paper: ~30 deg)
  double noise_m = 0.02;              ///< range noise std-dev, m, >= 0
  double dropout_probability = 0.01;  ///< reading lost (NaN), [0, 1)
  double max_range_m = 100.0;         ///< no return beyond, m, > 0
  bool IsValid(std::string* why) const;
};

/// The onboard camera and the image effects (each randomised per run within its range).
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
  bool IsValid(std::string* why) const;
};

/// How the gimbal is driven during the servo phase.
enum class GimbalMode {
  /// Paper: the pitch law (Eq. 3) keeps the deck centred in every state. The horizontal
  /// offset then lives in the gimbal angle, which the constant-L IBVS only corrects along
  /// the line of sight (the UAV trails the deck; see docs/sim.md).
  kTrackAlways,
  /// The law acquires and follows the deck (HOVER, CATCH_UP, and SERVO while chasing);
  /// once in SERVO with the nadir laser on the vehicle
  /// (`PipelineParams::gimbal_fix_above_ground_m`) the gimbal slews to the IBVS landing pitch
  /// and stays there, so the image error carries the horizontal offset.
  kFixedInServo,
};

/// The pipeline under test and its timing model.
struct PipelineParams {
  GimbalMode gimbal_mode = GimbalMode::kFixedInServo;
  /// kFixedInServo: "over the vehicle" when the nadir range is this much shorter than the
  /// odometry altitude, m, > 0.
  double gimbal_fix_above_ground_m = 0.8;
  /// Use deck::DeckTracker (ROI, coasting); false: DeckDetector per frame.
  bool use_tracker = true;
  DeckTrackerParams tracker;
  /// IBVS; deck_radius_m and t_body_cam_m are overwritten from the deck spec and gimbal.
  IbvsParams ibvs;
  GimbalParams gimbal;
  MissionParams mission;
  LaserParams lasers;
  /// Feed the servo with the tracker's coasted predictions too (not only fresh detections).
  bool servo_on_prediction = false;
  /// Modelled processing time per frame, s, [0, 1): the frame's outputs act this long after
  /// it was taken; frames arriving while busy are skipped.
  double processing_delay_s = 0.025;
  double processing_delay_jitter_s = 0.01;  ///< + uniform [0, this) per frame, s, >= 0
  /// Use the measured wall time of tracker + servo instead (non-deterministic!).
  bool use_measured_delay = false;
  bool IsValid(std::string* why) const;
};

struct ScenarioParams {
  RoadParams road;
  TruckParams truck;
  UavParams uav;
  GimbalSimParams gimbal;
  LaserSimParams lasers;
  CameraSimParams camera;
  synth::DeckPatternSpec deck;
  PipelineParams pipeline;
  double physics_dt_s = 1.0 / 300.0;  ///< integration step, s, (0, 0.01]
  double max_time_s = 30.0;           ///< run time-out, s, > 0
  /// Randomise start offsets, speeds, delays, light, glare and noise from the seed. When
  /// false every range collapses to its nominal value (noise streams still use the seed).
  bool randomize = true;

  /// The defaults: the paper's set-up with the sim's tuned pipeline (see docs/sim.md).
  static ScenarioParams Default();
  /// Default() at `speed_kmh`, with the trigger the paper suggests for that speed: the
  /// lasers (on the cab) from 10 km/h up, the deck seen by the camera below that.
  static ScenarioParams ForSpeed(double speed_kmh);
  bool IsValid(std::string* why) const;
};

enum class Outcome {
  kLanded,   ///< legs touched the deck square
  kAborted,  ///< the mission aborted (see abort_reason)
  kMissed,   ///< contact elsewhere: truck roof off the deck, truck side, ground
  kTimeout,  ///< nothing happened before max_time_s
};
const char* ToString(Outcome o);

/// Score of one run (ground truth used here only).
struct RunResult {
  std::uint64_t seed = 0;
  Outcome outcome = Outcome::kTimeout;
  AbortReason abort_reason = AbortReason::kNone;
  std::string detail;  ///< e.g. "deck", "truck roof", "ground", the abort reason
  MissionState final_state = MissionState::kHover;
  TriggerSource trigger = TriggerSource::kNone;
  double t_trigger_s = -1.0;          ///< mission trigger time, s (-1: none)
  double t_first_detection_s = -1.0;  ///< first frame with a detection, s (-1: none)
  double t_end_s = 0.0;               ///< contact, abort or time-out, s
  double time_to_land_s = -1.0;       ///< first detection to touchdown (landed only), s
  /// Touchdown: body origin relative to the deck centre in the deck frame (x forward), m.
  double touchdown_dx_m = 0.0, touchdown_dy_m = 0.0;
  double touchdown_error_m = -1.0;  ///< horizontal distance, m (contact only)
  /// UAV minus truck velocity at contact: horizontal norm, vertical (down +), m/s.
  double v_rel_horizontal_m_s = 0.0, v_rel_vertical_m_s = 0.0;
  int frames = 0;               ///< frames processed
  int frames_skipped = 0;       ///< frames dropped while the pipeline was busy
  int frames_deck_visible = 0;  ///< processed frames with the ring centre in view
  int frames_detected = 0;      ///< ... of which the pipeline detected the deck
  double detection_rate = 0.0;  ///< frames_detected / frames_deck_visible
  double truck_speed_mean_m_s = 0.0;
  double mean_pipeline_ms = 0.0;  ///< measured wall time of tracker + servo per frame
};

/// One physics sample for plots (true states, world frame).
struct TraceSample {
  double t_s = 0.0;
  std::array<double, 3> uav_w{};
  std::array<double, 3> deck_w{};  ///< deck centre
  MissionState state = MissionState::kHover;
};

/// One processed frame for videos.
struct FrameRecord {
  double t_s = 0.0;
  const cv::Mat* image = nullptr;  ///< the rendered CV_8UC1 frame (valid during the call)
  TrackedDeck track;
  bool servo_ok = false;
  MissionOutput mission;
  double gimbal_pitch_rad = 0.0;
  double height_above_deck_m = 0.0;       ///< truth, for the overlay only
  std::array<double, 3> uav_in_deck_m{};  ///< truth: body origin in the deck frame, m
  std::array<double, 3> v_rel_w_m_s{};    ///< truth: UAV minus truck velocity, world, m/s
  ServoCommand servo;                     ///< this frame's servo output (when servo_ok)
};

/// Optional observer of a run (e.g. to record a trajectory or a video).
struct RunObserver {
  std::function<void(const TraceSample&)> on_sample;  ///< every `sample_every` physics steps
  int sample_every = 10;
  std::function<void(const FrameRecord&)> on_frame;  ///< every processed frame
};

/// Runs one truck pass. Never throws for valid params (DECK_ENSURE on invalid ones).
RunResult RunTruckPass(const ScenarioParams& params, std::uint64_t seed,
                       const RunObserver* observer = nullptr);

/// Runs seeds first_seed .. first_seed + runs - 1 on `jobs` threads (one pipeline per
/// thread). Results are in seed order and identical for any `jobs`. `progress` (optional)
/// is called from worker threads with the number of finished runs.
std::vector<RunResult> RunMonteCarlo(const ScenarioParams& params, std::uint64_t first_seed,
                                     int runs, int jobs,
                                     const std::function<void(int)>& progress = {});

struct Quantiles {
  int n = 0;
  double median = 0.0, p95 = 0.0, mean = 0.0, max = 0.0;
};
/// Nearest-rank-interpolated quantiles of `v` (n = 0 gives zeros).
Quantiles ComputeQuantiles(std::vector<double> v);

struct MonteCarloSummary {
  int runs = 0;
  int landed = 0, aborted = 0, missed = 0, timeout = 0;
  double landed_rate = 0.0;
  Quantiles time_to_land_s;                            ///< landed runs
  Quantiles touchdown_error_m;                         ///< landed runs
  Quantiles v_rel_horizontal_m_s, v_rel_vertical_m_s;  ///< landed runs
  Quantiles detection_rate;                            ///< all runs with a visible deck
  /// Counts per "outcome: detail" (e.g. "aborted: target lost"), sorted by key.
  std::vector<std::pair<std::string, int>> by_detail;
};
MonteCarloSummary Summarize(const std::vector<RunResult>& results);

}  // namespace deck::sim
