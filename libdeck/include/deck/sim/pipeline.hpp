/// \file
/// \brief The pipeline under test: what runs on the UAV's onboard computer, behind a narrow
/// interface. Per camera frame and per laser sample it receives only what the onboard
/// computer has (the frame with its exposure time, the gimbal encoder angles, the laser
/// ranges, the odometry with the IMU attitude and body rates, and the nominal truck speed
/// known a priori) and returns a velocity/yaw-rate set-point for the autopilot and a gimbal
/// set-point. It never sees the truth. `PaperPipeline` is the paper's method (tracker ->
/// IBVS + gimbal law -> mission); another controller, or a proxy that sends the same data
/// to a separate process (MAVLink), implements `OnboardPipeline` and is passed to
/// RunTruckPass with a `PipelineFactory` (docs/sim.md, "The pipeline interface").
///
/// Frames: world `w` (road frame, x along the road at the hover point, y right, z down);
/// body FRD; the set-point is in the levelled body (control) frame (deck/servo/frames.hpp).
///
/// \code
///   class MyPipeline : public deck::sim::OnboardPipeline {
///    public:
///     void OnLaser(const deck::LaserReading& r) override { last_ = r; }
///     deck::sim::PipelineOutput OnFrame(const deck::sim::CameraFrame& f,
///                                       const deck::sim::OnboardInput& in) override {
///       deck::sim::PipelineOutput out;            // hover, gimbal held
///       out.status.state = deck::MissionState::kHover;
///       return out;
///     }
///     std::string_view name() const override { return "mine"; }
///    private:
///     deck::LaserReading last_;
///   };
///   deck::sim::RunPlugins plugins;
///   plugins.pipeline = [](const deck::sim::PipelineSetup&) {
///     return std::make_unique<MyPipeline>();
///   };
///   deck::sim::RunResult r = deck::sim::RunTruckPass(params, 7, nullptr, &plugins);
/// \endcode
#pragma once

#include <functional>
#include <memory>
#include <string>
#include <string_view>
#include <utility>
#include <vector>

#include <Eigen/Core>
#include <Eigen/Geometry>

#include "deck/core/camera.hpp"
#include "deck/core/image_view.hpp"
#include "deck/mission/lasers.hpp"
#include "deck/mission/mission.hpp"
#include "deck/servo/frames.hpp"
#include "deck/servo/gimbal.hpp"
#include "deck/servo/ibvs.hpp"
#include "deck/sim/sensors.hpp"
#include "deck/sim/vehicle_model.hpp"
#include "deck/synth/deck_pattern_render.hpp"
#include "deck/track/deck_tracker.hpp"

namespace deck::sim {

// --------------------------------------------------------------------- the interface -----

/// Fixed for a run, known before it starts (calibration and configuration).
struct PipelineSetup {
  CameraIntrinsics K;  ///< the camera's intrinsics
  /// The lens calibration (K.width == 0: none, the frames are a pinhole's). With one the
  /// pipelines' trackers see through it (DeckTracker with a CameraModel) and the servo and the
  /// estimator are fed the ring in undistorted px, where K holds.
  CameraModel camera;
  double frame_period_s = 1.0 / 30.0;  ///< nominal time between frames, s
  double exposure_s = 0.008;           ///< exposure time of each frame, s
  synth::DeckPatternSpec deck;         ///< the deck's pattern and size (known target)
  std::array<double, 3> t_body_cam_m{0.10, 0.0, 0.10};  ///< camera centre in the body, m
  GimbalAxes gimbal_axes = GimbalAxes::kPitch;          ///< which axes the gimbal holds
  double gimbal_search_pitch_rad = -1.5;                ///< the gimbal's pitch while searching, rad
  LaserSimParams lasers;                                ///< laser geometry (side angle) and rate
};

/// One camera frame as the onboard computer receives it.
struct CameraFrame {
  ImageView image;            ///< 8-bit grey frame, valid during the call only
  double t_exposure_s = 0.0;  ///< time the frame was taken (onboard clock), s
  double exposure_s = 0.0;    ///< its exposure duration, s
  /// Gimbal encoder angles at exposure: joint angles relative to the *body*, in the order of
  /// deck/servo/frames.hpp (R_body_cam = Rz(yaw) Ry(pitch) Rx(roll) R_gimbal_cam); a
  /// pitch-only gimbal reports roll = yaw = 0. With encoder noise.
  GimbalAngles gimbal_encoder_rad;
};

/// The autopilot's state estimate (GPS + IMU), in the world frame.
struct Odometry {
  double t_s = 0.0;
  Eigen::Vector3d p_w_m = Eigen::Vector3d::Zero();    ///< position (noise, drifting bias)
  Eigen::Vector3d v_w_m_s = Eigen::Vector3d::Zero();  ///< velocity
  Eigen::Quaterniond q_w_body = Eigen::Quaterniond::Identity();  ///< attitude (IMU)
  double roll_rad = 0.0, pitch_rad = 0.0;                        ///< z-y-x Euler angles of q_w_body
  double yaw_rad = 0.0;  ///< heading, unwrapped (with the compass bias)
  Eigen::Vector3d omega_body_rad_s = Eigen::Vector3d::Zero();  ///< gyro, body rates
};

/// Everything else the pipeline gets with a frame.
struct OnboardInput {
  Odometry odometry;  ///< the latest estimate when the frame becomes available
  /// A priori knowledge (the paper's): the ground vehicle's nominal speed along the road
  /// tangent at the odometry position, world frame, m/s, and the road's yaw rate at that
  /// speed (curvature x speed), rad/s.
  Eigen::Vector3d v_vehicle_nominal_w_m_s = Eigen::Vector3d::Zero();
  double yaw_rate_nominal_rad_s = 0.0;
  double t_available_s = 0.0;  ///< the frame reached the onboard computer, s
  /// Onboard time at which this call's outputs are issued, s: the simulator models the
  /// processing time (t_available_s + a seeded delay) so that a run is reproducible. A
  /// pipeline timing its own work (another process) may ignore it.
  double t_decision_s = 0.0;
};

/// A gimbal command: angles of the camera relative to the levelled body frame (horizon).
/// A pitch-only gimbal uses pitch_rad; 2-/3-axis gimbals hold roll and heading themselves.
struct GimbalSetpoint {
  bool valid = false;  ///< false: keep the previous set-point
  GimbalAngles angles_rad;
};

/// What the pipeline reports about itself (the simulator scores aborts and counts
/// detections from it; it carries no truth).
struct PipelineStatus {
  MissionState state = MissionState::kHover;
  AbortReason abort_reason = AbortReason::kNone;
  TriggerSource trigger = TriggerSource::kNone;  ///< set on the step that triggered
  double t_trigger_s = -1.0;
  bool deck_detected = false;  ///< the deck was detected in this frame
};

struct PipelineOutput {
  VelocitySetpoint setpoint;   ///< to the autopilot (control frame), after the command latency
  bool setpoint_valid = true;  ///< false: the autopilot keeps the previous set-point
  GimbalSetpoint gimbal;       ///< to the gimbal, at t_decision_s
  PipelineStatus status;
  // --- optional, for videos and traces (a pipeline may leave them default) ---
  TrackedDeck track;
  bool servo_ok = false;
  ServoCommand servo;
  MissionOutput mission;
};

/// What a pipeline says about its run (no truth): named figures and a free-text note.
struct PipelineReport {
  std::vector<std::pair<std::string, double>> figures;
  std::string note;
  bool empty() const { return figures.empty() && note.empty(); }
};

/// The onboard computer's program. One instance per run; not thread-safe.
class OnboardPipeline {
 public:
  virtual ~OnboardPipeline() = default;
  /// Every laser sample (LaserSimParams::rate_hz), in time order, before any frame of the
  /// same instant.
  virtual void OnLaser(const LaserReading& reading) = 0;
  /// Every frame that reaches the onboard computer while it is not busy (frames arriving
  /// before the previous call's t_decision_s are dropped by the simulator).
  virtual PipelineOutput OnFrame(const CameraFrame& frame, const OnboardInput& in) = 0;
  /// Called every physics step (after the frames of that step) with the simulator's time:
  /// a pipeline whose outputs arrive asynchronously (e.g. from another process over
  /// MAVLink) returns true and fills *out; the simulator applies it as a frame's output
  /// issued at t_s. Default: nothing.
  virtual bool Poll(double t_s, PipelineOutput* out) {
    (void)t_s;
    (void)out;
    return false;
  }
  virtual std::string_view name() const = 0;
  /// Figures the pipeline reports about itself at the end of the run (e.g. a link's latency),
  /// copied into RunResult::pipeline_report. Default: none.
  virtual PipelineReport Report() const { return {}; }
};

using PipelineFactory = std::function<std::unique_ptr<OnboardPipeline>(const PipelineSetup&)>;

// ------------------------------------------------------------- the paper's pipeline ------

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

/// The paper's pipeline and the simulator's timing model of the onboard computer.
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
  /// it is available; frames arriving while busy are skipped.
  double processing_delay_s = 0.025;
  double processing_delay_jitter_s = 0.01;  ///< + uniform [0, this) per frame, s, >= 0
  /// Use the measured wall time of the pipeline instead (non-deterministic!).
  bool use_measured_delay = false;
  bool IsValid(std::string* why) const;

  /// The sim's tuned set-up of the paper's pipeline (docs/sim.md, "Defaults chosen by the
  /// sim") for a ground vehicle moving at `target_speed_kmh`, whose front trips the lasers
  /// `deck_from_front_m` ahead of the deck centre, flown by a UAV whose legs reach
  /// `legs_below_body_m` below the body origin: IBVS gain 7, landing pitch -80 deg, the laser
  /// trigger from 10 km/h up (the deck seen by the camera below). ScenarioParams::Default
  /// and deck::flight::PaperControllerParams::Default (deck_companion) both start from it, so
  /// the in-process and the MAVLink runs fly the same controller.
  static PipelineParams ForTarget(double target_speed_kmh, double deck_from_front_m = 2.2,
                                  double legs_below_body_m = 0.15);
};

/// Tracker -> IBVS + gimbal law -> mission, as in the paper (Keipour et al. 2022). The
/// gimbal angle given to the IBVS and the gimbal law is the camera's pitch relative to the
/// horizon (encoder pitch + IMU pitch), as a stabilised gimbal reports it; the camera's
/// roll is taken as zero (the paper's assumption).
class PaperPipeline final : public OnboardPipeline {
 public:
  PaperPipeline(const PipelineParams& params, const PipelineSetup& setup);
  ~PaperPipeline() override;
  void OnLaser(const LaserReading& reading) override;
  PipelineOutput OnFrame(const CameraFrame& frame, const OnboardInput& in) override;
  std::string_view name() const override { return "paper"; }

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

}  // namespace deck::sim
