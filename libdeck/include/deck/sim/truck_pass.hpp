/// \file
/// \brief Seeded closed-loop truck-pass simulation: a UAV hovering over a road lands on the
/// MBZIRC deck of a passing truck, running the pipeline under test on rendered frames.
///
/// The simulator's parts, each in its own header, stepped by a short loop (truck_pass.cpp):
///   - world (deck/sim/world.hpp): road, truck with driver events, wind and turbulence;
///   - vehicle (deck/sim/vehicle_model.hpp, vehicles.hpp): a `VehicleModel`, by default the
///     rigid-body quadrotor with PX4-like inner loops, or the first simulator's kinematic UAV;
///   - sensors (deck/sim/sensors.hpp): camera timing and image effects (the renderer is
///     internal), gimbal, lasers, odometry;
///   - the pipeline under test (deck/sim/pipeline.hpp): an `OnboardPipeline`, by default the
///     paper's tracker -> IBVS + gimbal law -> mission.
///
/// World frame `w` ("road frame"): origin on the road centreline under the UAV's hover point,
/// x along the truck's direction of travel there, y to the right, z down (NED-like), metres.
/// The ground is the plane z = 0; the deck lies at z = -truck.height_m. Body frame FRD.
///
/// What the pipeline sees: rendered 8-bit frames, gimbal encoder angles, three laser ranges,
/// odometry (GPS/IMU-grade noise, with attitude and body rates) and the *nominal* truck speed
/// with the road direction (known a priori, as in the paper). No ground truth enters the
/// loop; it is used only to score the run. A run depends only on (params, seed): the
/// processing delay is modelled (`PipelineParams::processing_delay_s`) unless
/// `use_measured_delay` is set.
///
/// \code
///   deck::sim::ScenarioParams p = deck::sim::ScenarioParams::ForSpeed(30.0);  // quadrotor
///   p.wind.mean_m_s = 5.0;
///   p.wind.turbulence = deck::sim::Turbulence::kModerate;
///   std::string why;
///   if (!p.IsValid(&why)) { /* report why */ }
///   deck::sim::RunResult r = deck::sim::RunTruckPass(p, /*seed=*/7);
///   if (r.outcome == deck::sim::Outcome::kLanded) printf("%.2f m\n", r.touchdown_error_m);
///   std::vector<deck::sim::RunResult> all = deck::sim::RunMonteCarlo(p, 1, 200, /*jobs=*/2);
///   deck::sim::MonteCarloSummary s = deck::sim::Summarize(all);
///   deck::sim::ScenarioParams old = deck::sim::ScenarioParams::ForSpeed(30.0);
///   old.DisableNewEffects();                  // the first simulator, bit for bit
/// \endcode
#pragma once

#include <array>
#include <cstdint>
#include <functional>
#include <memory>
#include <string>
#include <vector>

#include <opencv2/core.hpp>

#include <Eigen/Core>

#include "deck/core/camera.hpp"
#include "deck/mission/lasers.hpp"
#include "deck/mission/mission.hpp"
#include "deck/servo/gimbal.hpp"
#include "deck/servo/ibvs.hpp"
#include "deck/sim/ours_pipeline.hpp"
#include "deck/sim/pipeline.hpp"
#include "deck/sim/sensors.hpp"
#include "deck/sim/vehicle_model.hpp"
#include "deck/sim/vehicles.hpp"
#include "deck/sim/world.hpp"
#include "deck/synth/deck_pattern_render.hpp"
#include "deck/track/deck_tracker.hpp"

namespace deck::sim {

/// The UAV (DJI Matrice 100-like): start, limits, legs, odometry, and the kinematic model's
/// response (the quadrotor's own parameters are in `ScenarioParams::quadrotor`).
struct UavParams {
  // --- kinematic model (VehicleKind::kKinematic) ---
  double tau_xy_s = 0.35;       ///< first-order horizontal velocity response, s, > 0
  double tau_z_s = 0.25;        ///< vertical, s, > 0
  double tau_yaw_s = 0.2;       ///< yaw rate, s, > 0
  double max_accel_m_s2 = 6.0;  ///< horizontal acceleration limit, m/s^2, > 0
  // --- both models ---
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
  double odom_pos_noise_m = 0.05;          ///< white position noise, m, >= 0
  double odom_pos_walk_m_sqrt_s = 0.05;    ///< position bias random walk, m/sqrt(s), >= 0
  double odom_yaw_noise_rad = 0.01;        ///< white yaw noise, rad, >= 0
  double odom_yaw_bias_max_rad = 0.02;     ///< constant yaw bias, uniform +-, rad, >= 0
  double odom_attitude_noise_rad = 0.003;  ///< white roll/pitch noise (IMU), rad, >= 0
  double odom_gyro_noise_rad_s = 0.005;    ///< white body-rate noise, rad/s, >= 0
  // --- landing gear ---
  /// A deck contact faster than this (vertical, relative to the deck) is "hard", not
  /// "landed", m/s, > 0 (typical small-UAV gear: 1 m/s) ...
  double gear_max_vertical_m_s = 1.0;
  bool gear_check = true;  ///< ... unless this is false (the first simulator's scoring)
  bool IsValid(std::string* why) const;
  KinematicParams Kinematic() const;  ///< the kinematic model's parameters
};

struct ScenarioParams {
  RoadParams road;
  TruckParams truck;  ///< includes the driver events (truck.events)
  WindParams wind;
  VehicleKind vehicle = VehicleKind::kQuadrotor;
  QuadrotorParams quadrotor;  ///< VehicleKind::kQuadrotor (limits set from uav.limits)
  UavParams uav;
  GimbalSimParams gimbal;
  LaserSimParams lasers;
  CameraSimParams camera;
  synth::DeckPatternSpec deck;
  /// The paper's pipeline (also the simulator's model of the onboard computer's processing
  /// delay, `processing_delay_s`, for either controller).
  PipelineParams pipeline;
  /// Which onboard pipeline flies the run when RunPlugins gives none: the paper's
  /// (PaperPipeline with `pipeline`) or ours (OursPipeline with `ours`; its tracker is
  /// `pipeline.tracker` unless ours.own_tracker, its legs and command latency are the UAV's).
  Controller controller = Controller::kPaper;
  OursPipelineParams ours;
  double physics_dt_s = 1.0 / 300.0;  ///< integration step, s, (0, 0.01]
  double max_time_s = 30.0;           ///< run time-out, s, > 0
  /// Randomise start offsets, speeds, delays, light, glare and noise from the seed. When
  /// false every range collapses to its nominal value (noise streams still use the seed).
  bool randomize = true;
  /// End the run as a time-out ("truck passed") once the pipeline is still hovering and the
  /// truck's rear is 15 m past the UAV along the road: nothing can trigger a landing any
  /// more, and hovering on to max_time_s would cost about 7 s of CPU (C++ only for now).
  bool end_when_truck_passed = true;

  /// The defaults: the paper's set-up with the sim's tuned pipeline (see docs/sim.md).
  static ScenarioParams Default();
  /// Default() at `speed_kmh`, with the trigger the paper suggests for that speed: the
  /// lasers (on the cab) from 10 km/h up, the deck seen by the camera below that.
  static ScenarioParams ForSpeed(double speed_kmh);
  /// Switches off every effect added after the first simulator: kinematic vehicle, no camera
  /// latency or frame drops, gimbal without lag, no IMU attitude noise, no "hard" outcome,
  /// no wind, no truck events, no early end once the truck has passed. Results are then
  /// bit-identical to the first simulator's.
  ScenarioParams& DisableNewEffects();
  bool IsValid(std::string* why) const;
};

enum class Outcome {
  kLanded,   ///< legs touched the deck square
  kAborted,  ///< the mission aborted (see abort_reason)
  kMissed,   ///< contact elsewhere: truck roof off the deck, truck side, ground
  kTimeout,  ///< nothing happened before max_time_s
  /// On the deck square but faster than the landing gear allows
  /// (UavParams::gear_max_vertical_m_s).
  kHard,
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
  double time_to_land_s = -1.0;       ///< first detection to touchdown (deck contacts only), s
  /// Touchdown: body origin relative to the deck centre in the deck frame (x forward), m.
  double touchdown_dx_m = 0.0, touchdown_dy_m = 0.0;
  double touchdown_error_m = -1.0;  ///< horizontal distance, m (contact only)
  /// UAV minus truck velocity at contact: horizontal norm, vertical (down +), m/s.
  double v_rel_horizontal_m_s = 0.0, v_rel_vertical_m_s = 0.0;
  /// Attitude at contact: roll, pitch (z-y-x Euler) and tilt (angle of body z from the
  /// vertical), rad.
  double contact_roll_rad = 0.0, contact_pitch_rad = 0.0, contact_tilt_rad = 0.0;
  int frames = 0;               ///< frames processed
  int frames_skipped = 0;       ///< frames dropped while the pipeline was busy
  int frames_dropped = 0;       ///< frames lost in transport (CameraSimParams drops)
  int frames_deck_visible = 0;  ///< processed frames with the ring centre in view
  int frames_detected = 0;      ///< ... of which the pipeline detected the deck
  double detection_rate = 0.0;  ///< frames_detected / frames_deck_visible
  double truck_speed_mean_m_s = 0.0;
  double mean_pipeline_ms = 0.0;  ///< measured wall time of the pipeline per frame
  // --- the run's draws, for reports ---
  std::string vehicle;          ///< VehicleModel::name()
  std::string pipeline;         ///< OnboardPipeline::name()
  double wind_speed_m_s = 0.0;  ///< mean wind drawn for the run
  double wind_from_deg = 0.0;   ///< direction it comes from (0: from +x, 90: from +y)
  Turbulence turbulence = Turbulence::kOff;
  int gusts = 0;                  ///< discrete gusts drawn
  double camera_latency_s = 0.0;  ///< the run's exposure-to-available latency (base)
  std::vector<TruckEvent> truck_events;
  PipelineReport pipeline_report;  ///< OnboardPipeline::Report() at the end (often empty)
};

/// One physics sample for plots (true states, world frame).
struct TraceSample {
  double t_s = 0.0;
  Eigen::Vector3d uav_w = Eigen::Vector3d::Zero();
  Eigen::Vector3d deck_w = Eigen::Vector3d::Zero();  ///< deck centre
  MissionState state = MissionState::kHover;
  double roll_rad = 0.0, pitch_rad = 0.0;                ///< UAV attitude
  Eigen::Vector3d wind_w_m_s = Eigen::Vector3d::Zero();  ///< air velocity at the UAV
  double truck_speed_m_s = 0.0;
};

/// One processed frame for videos.
struct FrameRecord {
  double t_s = 0.0;
  const cv::Mat* image = nullptr;  ///< the rendered CV_8UC1 frame (valid during the call)
  TrackedDeck track;
  bool servo_ok = false;
  MissionOutput mission;
  double gimbal_pitch_rad = 0.0;
  double height_above_deck_m = 0.0;                         ///< truth, for the overlay only
  Eigen::Vector3d uav_in_deck_m = Eigen::Vector3d::Zero();  ///< truth: body in the deck frame
  Eigen::Vector3d v_rel_w_m_s = Eigen::Vector3d::Zero();    ///< truth: UAV minus truck, m/s
  ServoCommand servo;                      ///< this frame's servo output (when servo_ok)
  double roll_rad = 0.0, pitch_rad = 0.0;  ///< truth: UAV attitude at exposure
  GimbalAngles gimbal_joints;              ///< truth: gimbal joints at exposure
  double t_exposure_s = 0.0;               ///< the frame's exposure (t_s: processed)
};

/// Optional observer of a run (e.g. to record a trajectory or a video).
struct RunObserver {
  std::function<void(const TraceSample&)> on_sample;  ///< every `sample_every` physics steps
  int sample_every = 10;
  std::function<void(const FrameRecord&)> on_frame;  ///< every processed frame
};

/// Replaceable parts of a run. Empty factories give the defaults: the vehicle named by
/// ScenarioParams::vehicle and the PaperPipeline with ScenarioParams::pipeline.
struct RunPlugins {
  std::function<std::unique_ptr<VehicleModel>()> vehicle;
  PipelineFactory pipeline;
  /// A vehicle and a pipeline made together, as the two ends of one link (deckbench sim
  /// --mavlink: the autopilot emulator with the vehicle, the companion as the pipeline; see
  /// deck/sim/mavlink_loop.hpp). When set, it replaces `vehicle` and `pipeline`; it must fill
  /// both. The pipeline is destroyed before the vehicle.
  std::function<void(const PipelineSetup&, std::unique_ptr<VehicleModel>*,
                     std::unique_ptr<OnboardPipeline>*)>
      vehicle_and_pipeline;
};

/// The default vehicle of `params` (kinematic or quadrotor).
std::unique_ptr<VehicleModel> MakeVehicle(const ScenarioParams& params);
/// What the pipeline knows before the run, from `params`.
PipelineSetup MakePipelineSetup(const ScenarioParams& params);
/// The ours-pipeline parameters `params` implies (tracker, legs, nominal command latency).
OursPipelineParams OursParamsFor(const ScenarioParams& params);
/// The default pipeline of `params` (ScenarioParams::controller).
std::unique_ptr<OnboardPipeline> MakePipeline(const ScenarioParams& params,
                                              const PipelineSetup& setup);

/// Runs one truck pass. Never throws for valid params (DECK_ENSURE on invalid ones).
RunResult RunTruckPass(const ScenarioParams& params, std::uint64_t seed,
                       const RunObserver* observer = nullptr, const RunPlugins* plugins = nullptr);

/// Runs seeds first_seed .. first_seed + runs - 1 on `jobs` threads (one pipeline per
/// thread). Results are in seed order and identical for any `jobs`. `progress` (optional)
/// is called from worker threads with the number of finished runs. The plugins' factories
/// are called once per run, from the worker threads.
std::vector<RunResult> RunMonteCarlo(const ScenarioParams& params, std::uint64_t first_seed,
                                     int runs, int jobs,
                                     const std::function<void(int)>& progress = {},
                                     const RunPlugins* plugins = nullptr);

struct Quantiles {
  int n = 0;
  double median = 0.0, p95 = 0.0, mean = 0.0, max = 0.0;
};
/// Nearest-rank-interpolated quantiles of `v` (n = 0 gives zeros).
Quantiles ComputeQuantiles(std::vector<double> v);

struct MonteCarloSummary {
  int runs = 0;
  int landed = 0, aborted = 0, missed = 0, timeout = 0, hard = 0;
  double landed_rate = 0.0;   ///< landed (soft) / runs
  double on_deck_rate = 0.0;  ///< (landed + hard) / runs: on the deck at any speed
  /// Vertical speed at a deck contact (landed and hard runs), m/s.
  Quantiles contact_v_vertical_m_s;
  Quantiles time_to_land_s;                            ///< deck contacts (landed + hard)
  Quantiles touchdown_error_m;                         ///< deck contacts
  Quantiles v_rel_horizontal_m_s, v_rel_vertical_m_s;  ///< deck contacts
  Quantiles detection_rate;                            ///< all runs with a visible deck
  /// Counts per "outcome: detail" (e.g. "aborted: target lost"), sorted by key.
  std::vector<std::pair<std::string, int>> by_detail;
};
MonteCarloSummary Summarize(const std::vector<RunResult>& results);

}  // namespace deck::sim
