/// \file
/// \brief Landing mission state machine and velocity multiplexer (paper Sections 3.1-3.5,
/// Fig. 2 and the "Mission Control" + "Mux" blocks of Fig. 6). No ViSP, no clock: time is
/// injected with every step, so a run is deterministic and testable.
///
///   HOVER --laser/vision--> TRIGGERED --(next step)--> CATCH_UP
///   CATCH_UP --re-detection after the UAV has built up the vehicle's speed, or t >= t_a--> SERVO
///   SERVO --deck lost and nadir range < blind_height_m--> BLIND --deck seen--> SERVO
///   SERVO/BLIND --nadir range < touchdown_height_m--> TOUCHDOWN --contact/timeout--> DONE
///   any active state --prolonged loss, unsafe altitude, divergence, timeout--> ABORT
///
/// The multiplexer picks the command source from the state: hover (zero velocity),
/// catch-up (vehicle direction at vehicle speed + extra; zero while the catch-up waits for a
/// deck that is still behind, see ComputeCatchUpHold), servo (IBVS command, which carries
/// its own feed-forward), hold-vehicle (vehicle velocity; short losses and BLIND),
/// touchdown (vehicle velocity + fast descent), motors-off, abort-climb.
/// Velocities are in the levelled body frame (x forward, y right, z down; see
/// deck/servo/frames.hpp), m/s.
///
/// \code
///   deck::Mission mission(deck::MissionParams{});
///   deck::MissionInput in;
///   in.t_s = now_s;  in.laser_triggered = laser_event.triggered;
///   in.nadir_range_m = lasers[1];  in.altitude_m = odom_z_up;
///   in.deck_detected = track.ok;  in.servo_ok = cmd.ok();  in.servo_v_body_m_s = ...;
///   in.v_vehicle_body_m_s = truck_velocity_in_body;
///   in.v_uav_body_m_s = odometry_velocity_in_body;  // optional (NaN: modelled)
///   deck::MissionOutput out = mission.Step(in);
///   send_velocity(out.v_body_m_s, out.yaw_rate_rad_s);
///   if (out.motors_off) stop_motors();
/// \endcode
#pragma once

#include <array>
#include <limits>
#include <string>

namespace deck {

enum class MissionState { kHover, kTriggered, kCatchUp, kServo, kBlind, kTouchdown, kDone, kAbort };
enum class TriggerSource { kNone, kLaser, kVision };
enum class AbortReason {
  kNone,
  kTargetLost,      ///< deck lost longer than loss_timeout_s away from the deck
  kBlindTimeout,    ///< BLIND for more than blind_periods without touchdown
  kCatchUpTimeout,  ///< no re-detection within max_catch_up_s
  kUnsafeHeight,    ///< altitude outside [min_altitude_m, max_altitude_m]
  kDivergence,      ///< servo error grew for divergence_frames frames
  kCommanded,       ///< RequestAbort()
  /// The estimator-driven mission ("ours", deck::RendezvousMission): its descents all ended
  /// in a go-around, or its time budget ran out.
  kTooManyAttempts,
  kTimeBudget,
};
enum class CommandSource {
  kHover,
  kCatchUp,
  kServo,
  kHoldVehicle,
  kTouchdown,
  kMotorsOff,
  kAbortClimb
};
/// How CATCH_UP hands over to SERVO (paper Section 3.4).
enum class CatchUpSwitch {
  /// When the deck is re-detected: redetect_frames valid servo commands once the vision
  /// hand-over is armed (the UAV has built up enough speed, see
  /// MissionParams::redetect_max_gain_m). The deck seen while the vehicle passes below
  /// the still slow UAV is the pass itself, not a re-detection.
  kVision,
  kTimed,  ///< after the computed t_a
  kFirst,  ///< whichever comes first (default)
};

const char* ToString(MissionState s);
const char* ToString(AbortReason r);
const char* ToString(CommandSource s);

struct MissionParams {
  // --- trigger ---
  bool laser_trigger = true;      ///< HOVER -> TRIGGERED on the laser detector
  bool vision_trigger = true;     ///< HOVER -> TRIGGERED on deck detection
  int vision_trigger_frames = 2;  ///< consecutive detections for the vision trigger, >= 1
  // --- catch-up (Section 3.4) ---
  CatchUpSwitch catch_up_switch = CatchUpSwitch::kFirst;
  double catch_up_extra_speed_m_s = 1.0;  ///< catch-up speed = vehicle speed + this, > 0
  double sensing_delay_s = 0.1;           ///< vehicle passage to trigger, s, >= 0
  double command_delay_s = 0.2;           ///< trigger to the UAV starting to move, s, >= 0
  double accel_m_s2 = 2.5;                ///< UAV acceleration to the catch-up speed, m/s^2, > 0
  /// Deck centre's distance ahead of the UAV along the travel direction when the vehicle is
  /// sensed, m (negative: the deck is still behind, e.g. the laser saw the cab).
  double deck_ahead_at_trigger_m = 0.0;
  double t_a_margin_s = 0.0;  ///< added to the computed t_a, s, >= 0
  int redetect_frames = 2;    ///< consecutive valid servo commands to switch, >= 1
  /// The vision hand-over is armed once the deck can no longer run away: the distance it can
  /// still gain on the UAV before the UAV matches the vehicle's speed, (v - v_uav)^2 / (2
  /// accel_m_s2), is at most this. v_uav is the UAV's speed along the vehicle's direction,
  /// measured (MissionInput::v_uav_body_m_s) or, when not measured, modelled
  /// (ComputeCatchUpSpeedTime). Until then the deck in view is the vehicle passing below a
  /// UAV still too slow to follow it, not a re-detection. m, >= 0; a large value arms the
  /// hand-over at the trigger (the old rule).
  double redetect_max_gain_m = 1.0;
  double max_catch_up_s = 10.0;  ///< CATCH_UP longer than this aborts, s, > 0
  // --- servo / blind (Section 3.5) ---
  double loss_timeout_s = 0.5;        ///< deck loss longer than this (not BLIND) aborts, s, > 0
  double blind_height_m = 1.0;        ///< nadir range under which a loss means BLIND, m, > 0
  int blind_periods = 3;              ///< frames held in BLIND before aborting, >= 1
  double divergence_ratio = 3.0;      ///< error > ratio * best error counts as diverging, > 1
  double divergence_min_error = 0.3;  ///< ... and error above this (normalised units), >= 0
  int divergence_frames = 10;         ///< consecutive diverging frames to abort, >= 1
  // --- touchdown ---
  /// Nadir range under which TOUCHDOWN starts, m, > 0. Keep it a little above the servo's
  /// landing height (IbvsParams::landing_height_m, 0.5 m), which the servo approaches
  /// asymptotically.
  double touchdown_height_m = 0.6;
  double touchdown_descent_m_s = 1.0;  ///< extra descent speed in TOUCHDOWN, m/s, > 0
  /// Nadir range meaning contact -> DONE, m, >= 0: the laser's height above the feet.
  double contact_height_m = 0.15;
  double touchdown_max_s = 1.0;  ///< TOUCHDOWN lasts at most this, then DONE, s, > 0
  // --- safety ---
  double min_altitude_m = 1.0;       ///< altitude (odometry, above ground) floor, m
  double max_altitude_m = 30.0;      ///< altitude ceiling, m, > min_altitude_m
  double abort_climb_m_s = 1.0;      ///< climb speed in ABORT, m/s, > 0
  double max_horizontal_m_s = 17.0;  ///< output limits (paper Table 1), m/s, > 0
  double max_vertical_m_s = 4.0;
  double max_yaw_rate_rad_s = 1.7453292519943295;
  bool IsValid(std::string* why) const;
};

/// One step of input. Time must be finite and non-decreasing; NaN marks a missing reading.
struct MissionInput {
  double t_s = 0.0;              ///< injected monotonic time, s
  bool laser_triggered = false;  ///< PassingVehicleDetector latched event
  double nadir_range_m = std::numeric_limits<double>::quiet_NaN();  ///< nadir laser, m
  double altitude_m = std::numeric_limits<double>::quiet_NaN();     ///< above ground, m
  bool deck_detected = false;  ///< the tracker has the deck this frame
  bool servo_ok = false;       ///< the servo produced a command this frame
  std::array<double, 3> servo_v_body_m_s{0.0, 0.0, 0.0};
  double servo_yaw_rate_rad_s = 0.0;
  double servo_error_norm = 0.0;
  /// The ground vehicle's velocity in the body frame (known/estimated), m/s.
  std::array<double, 3> v_vehicle_body_m_s{0.0, 0.0, 0.0};
  /// The UAV's own velocity in the body frame (odometry), m/s; any NaN component = not
  /// measured (the vision hand-over then waits for the modelled time instead).
  std::array<double, 3> v_uav_body_m_s{std::numeric_limits<double>::quiet_NaN(),
                                       std::numeric_limits<double>::quiet_NaN(),
                                       std::numeric_limits<double>::quiet_NaN()};
};

struct MissionOutput {
  MissionState state = MissionState::kHover;
  MissionState previous = MissionState::kHover;
  bool transitioned = false;    ///< state changed at this step
  bool input_rejected = false;  ///< bad time/velocity: previous command repeated
  CommandSource source = CommandSource::kHover;
  std::array<double, 3> v_body_m_s{0.0, 0.0, 0.0};
  double yaw_rate_rad_s = 0.0;
  bool motors_off = false;
  AbortReason abort_reason = AbortReason::kNone;
  TriggerSource trigger = TriggerSource::kNone;
  double t_trigger_s = 0.0;
  double t_a_s = 0.0;     ///< catch-up time computed at the trigger, s
  double t_hold_s = 0.0;  ///< catch-up hold computed at the trigger (ComputeCatchUpHold), s
  /// Time after the trigger at which the vision hand-over was armed, s; -1 while not armed.
  double t_redetect_armed_s = -1.0;
  double time_in_state_s = 0.0;
};

/// Hold (s after the trigger) before the catch-up command starts. A deck still behind the UAV
/// at the trigger (deck_ahead_at_trigger_m < 0: the lasers saw the cab) and a slow vehicle:
/// flying off at once would leave the deck behind for good. The UAV hovers until, starting
/// then (plus command_delay_s) and accelerating at accel_m_s2, it would reach the vehicle's
/// speed level with the deck. 0 when that moment is already past (fast vehicle, or the deck
/// ahead); 0 for an invalid or zero speed.
double ComputeCatchUpHold(const MissionParams& p, double vehicle_speed_m_s);

/// Time t_a (s after the trigger) at which the UAV, starting at rest command_delay_s after
/// the hold (ComputeCatchUpHold) and accelerating at accel_m_s2 to v_c = min(vehicle_speed +
/// catch_up_extra_speed_m_s, max_horizontal_m_s), last draws level with the deck (a deck that
/// starts behind may first overtake the UAV), plus t_a_margin_s; 0 when the UAV is never
/// behind. Returns a negative value for an invalid speed or when v_c <= vehicle speed (the
/// timed switch is then off).
double ComputeCatchUpTime(const MissionParams& p, double vehicle_speed_m_s);

/// Modelled time (s after the trigger) at which the vision hand-over arms: the UAV's speed
/// reaches v_arm = v - sqrt(2 accel_m_s2 redetect_max_gain_m) (capped by v_c), at hold +
/// command_delay_s + v_arm / accel_m_s2; 0 when v_arm <= 0. Negative for an invalid speed.
double ComputeCatchUpSpeedTime(const MissionParams& p, double vehicle_speed_m_s);

/// Command candidates, one per source.
struct CommandCandidates {
  std::array<double, 3> servo_v_body_m_s{0.0, 0.0, 0.0};
  double servo_yaw_rate_rad_s = 0.0;
  std::array<double, 3> v_vehicle_body_m_s{0.0, 0.0, 0.0};
  double blind_vz_m_s = 0.0;  ///< vertical speed kept in BLIND (last servo vz)
};

/// The velocity multiplexer: source for a state (servo_ok selects servo vs hold in SERVO).
CommandSource SourceFor(MissionState s, bool servo_ok);
/// Fills v and yaw rate for `source` from the candidates and params, then saturates.
void Multiplex(const MissionParams& p, CommandSource source, const CommandCandidates& c,
               MissionOutput* out);

/// The state machine. Not thread-safe; no allocation.
class Mission {
 public:
  /// Params must be valid (DECK_ENSURE).
  explicit Mission(const MissionParams& params);
  MissionOutput Step(const MissionInput& in);
  /// Abort at the next Step (reason kCommanded).
  void RequestAbort() { abort_requested_ = true; }
  void Reset();
  MissionState state() const { return out_.state; }
  const MissionOutput& last() const { return out_; }
  const MissionParams& params() const { return p_; }

 private:
  void Enter(MissionState s, double t_s);
  MissionParams p_;
  MissionOutput out_;
  bool started_ = false;
  bool abort_requested_ = false;
  double last_t_s_ = 0.0;
  double t_enter_s_ = 0.0;
  double t_last_servo_ok_s_ = 0.0;
  int detect_run_ = 0;
  int servo_run_ = 0;
  double t_speed_s_ = 0.0;  // modelled speed-match time, s after the trigger
  int blind_frames_ = 0;
  int diverge_run_ = 0;
  double best_error_ = 0.0;
  double last_servo_vz_m_s_ = 0.0;
};

}  // namespace deck
