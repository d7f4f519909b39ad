/// \file
/// \brief The controller a companion runs: onboard data in (a frame, the gimbal, the lasers,
/// odometry), set-points out. Pluggable: `PaperController` is the paper's pipeline
/// (DeckTracker -> Ibvs + GimbalController -> Mission, PassingVehicleDetector on the lasers);
/// other controllers implement the same interface. `PaperController` is an adapter: the
/// per-frame logic is deck::sim::PaperPipeline's (deck/sim/pipeline.hpp), the one the
/// in-process simulator flies, fed from the companion's onboard data.
///
/// Frames (deck/servo/frames.hpp): the local frame is the autopilot's NED frame (origin on the
/// ground at the home point, so altitude = -z); the body control frame is FRD levelled (yaw
/// only). Times are the companion's clock in seconds.
///
/// \code
///   deck::flight::PaperControllerParams p;            // the sim's tuned paper pipeline
///   std::string why;
///   auto ctl = deck::flight::PaperController::Create(p, K, &why);  // nullptr + why if bad
///   ctl->OnLasers(reading);                            // every laser sample (~100 Hz)
///   deck::flight::ControllerOutput out = ctl->OnFrame(inputs);  // every camera frame
///   if (out.command_valid) send(out.v_body_m_s, out.yaw_rate_rad_s);
/// \endcode
#pragma once

#include <array>
#include <limits>
#include <memory>
#include <string>

#include "deck/core/camera.hpp"
#include "deck/core/ellipse.hpp"
#include "deck/core/image_view.hpp"
#include "deck/mission/lasers.hpp"
#include "deck/mission/mission.hpp"
#include "deck/servo/frames.hpp"
#include "deck/servo/gimbal.hpp"
#include "deck/servo/ibvs.hpp"
#include "deck/sim/ours_pipeline.hpp"
#include "deck/sim/pipeline.hpp"
#include "deck/track/deck_tracker.hpp"

namespace deck::flight {

/// What the controller knows at one frame (all onboard: no truth).
struct OnboardInputs {
  ImageView image;            ///< the frame, 8-bit grayscale
  double t_exposure_s = 0.0;  ///< exposure time, s (increasing)
  /// Time the outputs are computed for, s (>= t_exposure_s): the mission's clock.
  double t_now_s = 0.0;
  GimbalAngles gimbal;  ///< gimbal angles at the exposure, rad (levelled body frame)
  /// Vehicle (UAV) odometry at the exposure: local NED position and velocity, heading.
  std::array<double, 3> p_local_m{0.0, 0.0, 0.0};
  std::array<double, 3> v_local_m_s{0.0, 0.0, 0.0};
  double yaw_rad = 0.0;
  /// The latest odometry when the frame is processed (local NED, heading): what decisions taken
  /// now use (PaperController's mission and feed-forward, as deck::sim::OnboardInput::odometry
  /// is "the latest estimate when the frame becomes available"). NaN: use the exposure's.
  std::array<double, 3> p_local_now_m{std::numeric_limits<double>::quiet_NaN(),
                                      std::numeric_limits<double>::quiet_NaN(),
                                      std::numeric_limits<double>::quiet_NaN()};
  std::array<double, 3> v_local_now_m_s{std::numeric_limits<double>::quiet_NaN(),
                                        std::numeric_limits<double>::quiet_NaN(),
                                        std::numeric_limits<double>::quiet_NaN()};
  double yaw_now_rad = std::numeric_limits<double>::quiet_NaN();
  /// The latest attitude's roll and pitch, rad, and body rates (ATTITUDE rollspeed, pitchspeed,
  /// yawspeed), rad/s, with the time of the latest odometry (companion clock, s). NaN: unknown
  /// (controllers that need them treat the vehicle as level).
  double roll_now_rad = std::numeric_limits<double>::quiet_NaN();
  double pitch_now_rad = std::numeric_limits<double>::quiet_NaN();
  std::array<double, 3> omega_body_now_rad_s{0.0, 0.0, 0.0};
  double t_odometry_s = std::numeric_limits<double>::quiet_NaN();
  /// The gimbal's joint angles relative to the airframe at the exposure (what an encoder
  /// reads), from the gimbal's attitude and the vehicle's: valid when both were known.
  bool gimbal_joints_valid = false;
  GimbalAngles gimbal_joints;
  /// The latest laser ranges (left, nadir, right), m, NaN when missing (for controllers that
  /// do not keep their own: PaperController uses the last OnLasers sample, as the companion
  /// flushes its lasers into OnLasers before each frame).
  std::array<double, kNumLasers> laser_range_m{std::numeric_limits<double>::quiet_NaN(),
                                               std::numeric_limits<double>::quiet_NaN(),
                                               std::numeric_limits<double>::quiet_NaN()};
  /// The ground vehicle's velocity, local NED, m/s (known a priori, or estimated), and its yaw
  /// rate (road curvature x speed), rad/s.
  std::array<double, 3> v_target_local_m_s{0.0, 0.0, 0.0};
  double yaw_rate_target_rad_s = 0.0;
};

/// One frame's outputs.
struct ControllerOutput {
  /// The deck this frame (tracked or detected), px; for precision landing too.
  bool deck_valid = false;
  Ellipse deck_px;
  /// Velocity set-point in the body control frame (FRD levelled), m/s, and yaw rate, rad/s.
  bool command_valid = false;
  std::array<double, 3> v_body_m_s{0.0, 0.0, 0.0};
  double yaw_rate_rad_s = 0.0;
  /// Acceleration feed-forward with the velocity, same frame, m/s^2 (SET_POSITION_TARGET_LOCAL_NED
  /// afx/afy/afz); all zero: none (the set-point then carries velocity and yaw rate only).
  std::array<double, 3> a_ff_body_m_s2{0.0, 0.0, 0.0};
  bool motors_off = false;  ///< touchdown: cut the motors
  /// Gimbal pitch set-point, rad (positive up), when the controller wants to move it.
  bool gimbal_valid = false;
  double gimbal_pitch_rad = 0.0;
  /// Mission state (controllers without one report kServo while commanding).
  MissionState state = MissionState::kHover;
  AbortReason abort_reason = AbortReason::kNone;
  TriggerSource trigger = TriggerSource::kNone;  ///< set on the frame that triggered
  double t_trigger_s = -1.0;                     ///< the trigger's time (-1: none)
  bool finished() const { return state == MissionState::kDone || state == MissionState::kAbort; }
};

/// A controller run by the companion. Implementations are deterministic (same inputs, same
/// outputs), do not throw, and do not allocate per call once warm.
class Controller {
 public:
  virtual ~Controller() = default;
  /// One laser sample (time in the companion's clock, s).
  virtual void OnLasers(const LaserReading& reading) noexcept = 0;
  virtual ControllerOutput OnFrame(const OnboardInputs& in) noexcept = 0;
  virtual void Reset() noexcept = 0;
  virtual const char* name() const noexcept = 0;
  /// The simulator pipeline's full output for the last frame, for controllers that adapt one
  /// (traces and the simulator's scoring); nullptr otherwise.
  virtual const sim::PipelineOutput* last_pipeline_output() const noexcept { return nullptr; }
};

/// How the paper pipeline drives the gimbal (deck::sim::GimbalMode).
enum class PaperGimbalMode { kTrackAlways, kFixedInServo };

/// The paper pipeline's parameters, the companion's subset of deck::sim::PipelineParams.
/// Default(): the simulator's tuned set-up (deck::sim::PipelineParams::ForTarget), so that
/// the companion and the in-process sim run the same controller.
struct PaperControllerParams {
  DeckTrackerParams tracker;
  IbvsParams ibvs;
  GimbalParams gimbal;
  MissionParams mission;
  LaserParams lasers;
  PaperGimbalMode gimbal_mode = PaperGimbalMode::kFixedInServo;
  /// kFixedInServo: "over the vehicle" when the nadir range is this much shorter than the
  /// altitude, m, > 0.
  double gimbal_fix_above_ground_m = 0.8;
  /// Pitch while searching (hover, deck lost), rad.
  double hover_pitch_rad = -1.5;
  /// Feed the servo with the tracker's coasted predictions too.
  bool servo_on_prediction = false;
  /// The sim's tuned values (lambda 7, landing pitch -80 deg, ...), for a deck `deck_from_front_m`
  /// behind the front of the vehicle that trips the lasers and legs `legs_below_body_m` below
  /// the body origin.
  static PaperControllerParams Default(double deck_from_front_m = 2.2,
                                       double legs_below_body_m = 0.15);
  bool IsValid(std::string* why) const;
  /// The same set-up as the simulator's pipeline params (processing-delay fields unused).
  sim::PipelineParams ToPipelineParams() const;
};

/// deck::sim::PaperPipeline behind the Controller interface: the local NED frame stands for
/// the simulator's world frame, the latest odometry (`*_now`, else the exposure's) for the
/// simulator's, the gimbal pitch (relative to the horizon) for the encoder pitch plus the IMU
/// pitch, t_now_s for the decision time.
class PaperController final : public Controller {
 public:
  /// nullptr and `why` when the params or intrinsics are invalid.
  static std::unique_ptr<PaperController> Create(const PaperControllerParams& params,
                                                 const CameraIntrinsics& K, std::string* why);
  /// From the simulator's own params and set-up (deckbench sim --mavlink flies exactly the
  /// in-process run's controller).
  static std::unique_ptr<PaperController> Create(const sim::PipelineParams& params,
                                                 const sim::PipelineSetup& setup, std::string* why);
  ~PaperController() override;
  void OnLasers(const LaserReading& reading) noexcept override;
  ControllerOutput OnFrame(const OnboardInputs& in) noexcept override;
  void Reset() noexcept override;
  const char* name() const noexcept override { return "paper"; }
  /// The pipeline's full output for the last frame (track, servo, mission).
  const sim::PipelineOutput* last_pipeline_output() const noexcept override { return &last_; }
  const TrackedDeck& last_track() const { return last_.track; }

 private:
  PaperController(const sim::PipelineParams& p, const sim::PipelineSetup& s);
  sim::PipelineParams params_;
  sim::PipelineSetup setup_;
  std::unique_ptr<sim::PaperPipeline> pipeline_;
  sim::PipelineOutput last_;
};

/// deck::sim::OursPipeline (the deck motion estimator, rendezvous guidance, soft descent and
/// go-around of issue 15) behind the Controller interface, the same adapter as PaperController:
/// the local NED frame stands for the simulator's world frame, the latest odometry (`*_now`,
/// with the attitude's roll, pitch and body rates) for the simulator's odometry, the gimbal's
/// joint angles (from its attitude and the vehicle's) for the encoders, t_now_s for the decision
/// time. The acceleration feed-forward of its velocity boost goes out as a_ff_body_m_s2.
class OursController final : public Controller {
 public:
  /// From the simulator's params and set-up (deckbench sim --mavlink flies exactly the
  /// in-process run's controller); nullptr and `why` when invalid.
  static std::unique_ptr<OursController> Create(const sim::OursPipelineParams& params,
                                                const sim::PipelineSetup& setup, std::string* why);
  /// The simulator's tuned defaults (deck::sim::OursParamsFor(ScenarioParams::ForSpeed)) for a
  /// vehicle at `target_speed_kmh` flown by a UAV whose legs reach `legs_below_body_m` below
  /// the body origin, with `command_latency_s` of the autopilot's velocity loop.
  static sim::OursPipelineParams DefaultParams(double target_speed_kmh, double legs_below_body_m,
                                               double command_latency_s);
  ~OursController() override;
  void OnLasers(const LaserReading& reading) noexcept override;
  ControllerOutput OnFrame(const OnboardInputs& in) noexcept override;
  void Reset() noexcept override;
  const char* name() const noexcept override { return "ours"; }
  const sim::PipelineOutput* last_pipeline_output() const noexcept override { return &last_; }

 private:
  OursController(const sim::OursPipelineParams& p, const sim::PipelineSetup& s);
  sim::OursPipelineParams params_;
  sim::PipelineSetup setup_;
  std::unique_ptr<sim::OursPipeline> pipeline_;
  sim::PipelineOutput last_;
};

}  // namespace deck::flight
