/// \file
/// \brief The companion computer's core: MAVLink 2 to and from the autopilot, camera frames in,
/// a pluggable `Controller`, and the safety rules around it. No clock, no socket: bytes, frames
/// and the time (ns of the companion's monotonic clock) are injected, so a run is deterministic
/// given its inputs. The program around it is tools/deck_companion; docs/flight-stack.md tells
/// how to wire it to PX4 or ArduPilot.
///
/// Two modes:
/// - precision landing: the autopilot lands; each frame with the deck gives a LANDING_TARGET
///   with the autopilot profile's semantics (see `AutopilotProfile`);
/// - visual servoing: the controller flies; velocity + yaw-rate set-points
///   (SET_POSITION_TARGET_LOCAL_NED, MAV_FRAME_LOCAL_NED, type mask 0x05C7) stream at
///   `setpoint_rate_hz` from start-up (PX4 needs the stream before OFFBOARD is accepted), the
///   companion requests OFFBOARD (PX4) or GUIDED (ArduPilot) after `engage_after_s`, and gimbal
///   pitch goes out as GIMBAL_MANAGER_SET_PITCHYAW (gimbal protocol v2).
///
/// Safety: a HEARTBEAT at 1 Hz both ways; the companion holds (stops the controller's commands,
/// streams zero velocity, asks for AUTO.LOITER / LOITER and says why on STATUSTEXT) on autopilot
/// heartbeat or telemetry loss, camera loss, deck loss past a timeout, repeated pipeline
/// overruns or a mission abort. The hold is latched. Every command passes a guard: never a
/// non-finite or out-of-limit value. Malformed or unexpected input is counted and ignored.
///
/// \code
///   deck::flight::CompanionParams p = deck::flight::CompanionParams::For(
///       deck::flight::AutopilotProfile::kPx4, deck::flight::CompanionMode::kVisualServoing);
///   p.camera = K;
///   deck::flight::Companion c(p, controller.get(), &udp_sink);
///   c.OnMavlinkBytes(buf, n, now_ns());                 // whatever the link delivers
///   c.OnFrame(view, exposure_ns, now_ns());             // each camera frame
///   c.Tick(now_ns());                                   // at least every 10 ms
/// \endcode
#pragma once

#include <array>
#include <cstdint>
#include <memory>
#include <string>

#include "deck/core/camera.hpp"
#include "deck/core/image_view.hpp"
#include "deck/flight/controller.hpp"
#include "deck/flight/mavlink_io.hpp"
#include "deck/flight/timesync.hpp"
#include "deck/servo/ibvs.hpp"

namespace deck::flight {

/// The autopilot on the other end, and the semantics of what is sent to it.
enum class AutopilotProfile {
  /// PX4: LANDING_TARGET with position_valid = 1, frame MAV_FRAME_LOCAL_NED, x/y/z the target's
  /// position in the local frame (from LOCAL_POSITION_NED and ATTITUDE at the exposure), and
  /// time_usec the exposure time on the companion's clock: PX4's receiver maps it onto its own
  /// clock with its TIMESYNC estimate (Timesync::sync_stamp), which the companion feeds by
  /// answering PX4's TIMESYNC requests. Hold = AUTO.LOITER; servoing = OFFBOARD.
  kPx4,
  /// ArduPilot (PLND_TYPE = 1, MAVLink): LANDING_TARGET in MAV_FRAME_BODY_FRD with
  /// position_valid = 1, x/y/z the target relative to the vehicle in body FRD and distance =
  /// |(x, y, z)|, plus angle_x/y; time_usec the exposure time on the autopilot's clock (from
  /// the companion's TIMESYNC estimate). ArduPilot itself stamps a target on arrival and
  /// corrects by PLND_LAG (set it to the latency the companion reports). Hold = LOITER;
  /// servoing = GUIDED.
  kArduPilot,
};
enum class CompanionMode { kPrecisionLanding, kVisualServoing };
/// Who switches the autopilot into the mode the companion needs (OFFBOARD/GUIDED for
/// servoing, PRECLAND/LAND for precision landing).
enum class EngagePolicy {
  kAuto,   ///< the companion asks for it, `engage_after_s` after start-up
  kPilot,  ///< the pilot or the mission does; the companion waits
};
/// Why the companion holds (HoldReason::kNone: it does not).
enum class HoldReason {
  kNone,
  kAutopilotLost,  ///< no HEARTBEAT from the autopilot for heartbeat_timeout_s
  kTelemetryLost,  ///< no ATTITUDE / LOCAL_POSITION_NED for telemetry_timeout_s
  kCameraLost,     ///< no frame for camera_timeout_s
  kDeckLost,       ///< deck not seen for deck_lost_timeout_s after it was acquired
  kOverrun,        ///< max_overrun_frames consecutive frames over frame_budget_s
  kMissionAbort,   ///< the controller's mission aborted
  kModeChanged,    ///< the autopilot left the engaged mode (pilot took over): stop commanding
};
const char* ToString(AutopilotProfile p);
const char* ToString(CompanionMode m);
const char* ToString(HoldReason r);

/// The companion's own state.
enum class CompanionState {
  kWaitingAutopilot,  ///< no heartbeat yet
  kStandby,           ///< autopilot seen; streaming (servoing) or watching (precision landing)
  kEngaging,          ///< mode requested, waiting for the heartbeat to show it
  kEngaged,           ///< in OFFBOARD/GUIDED (servo) or PRECLAND/LAND (precision landing)
  kDone,              ///< the controller finished (touchdown)
  kHold,              ///< latched hold (see hold_reason)
};
const char* ToString(CompanionState s);

struct CompanionParams {
  AutopilotProfile autopilot = AutopilotProfile::kPx4;
  CompanionMode mode = CompanionMode::kVisualServoing;
  EngagePolicy engage = EngagePolicy::kAuto;
  /// LANDING_TARGET.time_usec on the autopilot's clock (true) or the companion's (false). For()
  /// sets the profile's semantics; override only for an autopilot build that differs.
  bool landing_target_autopilot_clock = false;
  // --- ids ---
  std::uint8_t system_id = 1;       ///< the vehicle's system id (the companion's is the same)
  std::uint8_t component_id = 191;  ///< MAV_COMP_ID_ONBOARD_COMPUTER
  std::uint8_t autopilot_component_id = 1;
  std::uint8_t gimbal_device_id = 0;  ///< 0: all gimbals of the manager
  // --- rates, s or Hz ---
  double heartbeat_rate_hz = 1.0;
  double setpoint_rate_hz = 25.0;  ///< >= 20: streamed between frames too
  double timesync_rate_hz = 5.0;
  /// ATTITUDE, LOCAL_POSITION_NED and GIMBAL_DEVICE_ATTITUDE_STATUS are asked for at this rate
  /// (MAV_CMD_SET_MESSAGE_INTERVAL, once the autopilot is seen; 0: keep the autopilot's). The
  /// controllers take the vehicle's state as current when a frame arrives: PX4's 30 Hz
  /// LOCAL_POSITION_NED (onboard mode) is up to 33 ms old then (docs/flight-stack.md).
  double telemetry_rate_hz = 100.0;
  double engage_after_s = 1.0;  ///< streaming before the mode request (PX4: > 2 Hz first)
  double mode_retry_s = 0.5;    ///< repeat a mode request until the heartbeat shows it
  // --- safety timeouts ---
  double heartbeat_timeout_s = 1.5;
  double telemetry_timeout_s = 0.3;
  double camera_timeout_s = 0.25;
  double deck_lost_timeout_s = 1.0;
  double frame_budget_s = 0.05;  ///< a frame whose outputs come later than this is an overrun
  int max_overrun_frames = 3;    ///< consecutive overruns that hold (a single one is dropped)
  /// The last command is stale after this long without a new frame output: zero velocity.
  double command_max_age_s = 0.2;
  // --- limits of every command sent ---
  VelocityLimits limits{8.5, 2.0, 1.0};
  double gimbal_min_pitch_rad = -1.5707963267948966;
  double gimbal_max_pitch_rad = 0.5235987755982988;
  // --- camera and target ---
  CameraIntrinsics camera{380.0, 380.0, 320.0, 180.0, 640, 360};
  std::array<double, 3> t_body_cam_m{0.10, 0.0, 0.10};  ///< camera centre in the body frame
  double deck_radius_m = 0.525;                         ///< ring outer radius, m
  /// Laser DISTANCE_SENSOR ids: left, nadir, right.
  std::array<int, 3> laser_ids{0, 1, 2};
  /// The ground vehicle a priori: speed, m/s, and course (direction of travel in the local
  /// NED frame from north, clockwise), rad. The feed-forward of the servo.
  double target_speed_m_s = 15.0 / 3.6;
  double target_course_rad = 0.0;
  TimesyncParams timesync;

  /// Defaults with the profile's and mode's semantics.
  static CompanionParams For(AutopilotProfile autopilot, CompanionMode mode);
  bool IsValid(std::string* why) const;
};

/// Counters since construction (the companion reports them on exit and in tests).
struct CompanionCounters {
  MavlinkRxCounters rx;
  MavlinkTxCounters tx;
  std::uint64_t frames = 0;               ///< frames given to OnFrame
  std::uint64_t frames_rejected = 0;      ///< bad image or time (not processed)
  std::uint64_t frames_no_telemetry = 0;  ///< before the first ATTITUDE + LOCAL_POSITION_NED
  std::uint64_t frames_deck = 0;          ///< frames with the deck
  std::uint64_t overruns = 0;             ///< frames whose outputs were dropped (too late)
  std::uint64_t heartbeats_rx = 0, heartbeats_tx = 0;
  std::uint64_t setpoints_tx = 0, landing_targets_tx = 0, gimbal_tx = 0, statustext_tx = 0;
  std::uint64_t timesync_requests_answered = 0, timesync_replies = 0;
  std::uint64_t mode_requests = 0, commands_acked = 0, commands_denied = 0;
  std::uint64_t laser_samples = 0;
};

/// The latest LANDING_TARGET / set-point sent, for logs and tests.
struct CompanionLastOutput {
  std::int64_t frame_exposure_ns = 0;  ///< exposure of the frame behind the last output
  std::int64_t sent_ns = 0;            ///< when it was sent
  std::array<double, 3> v_local_m_s{0.0, 0.0, 0.0};
  double yaw_rate_rad_s = 0.0;
  std::array<double, 3> target_m{0.0, 0.0, 0.0};  ///< last LANDING_TARGET x, y, z
};

/// Not thread-safe: one thread feeds it. No allocation and no exception after construction.
class Companion {
 public:
  /// `controller` (not owned; may be null in precision landing, which then needs a tracker-only
  /// controller, see tools/deck_companion) and `sink` must outlive the companion. Params must
  /// be valid (DECK_ENSURE).
  Companion(const CompanionParams& params, Controller* controller, ByteSink* sink);

  /// Bytes received from the autopilot at now_ns (companion clock).
  void OnMavlinkBytes(const std::uint8_t* data, std::size_t size, std::int64_t now_ns) noexcept;
  /// One camera frame exposed at exposure_ns (companion clock), runs the controller. The caller
  /// passes the time the frame arrived (now_ns) and, after the call, `FinishFrame(done_ns)`
  /// with the time its outputs are ready; outputs later than frame_budget_s are dropped.
  void OnFrame(const ImageView& image, std::int64_t exposure_ns, std::int64_t now_ns) noexcept;
  /// Sends the outputs of the last OnFrame (or drops them as an overrun).
  void FinishFrame(std::int64_t done_ns) noexcept;
  /// Timers: heartbeat, TIMESYNC, set-point stream, mode requests, safety timeouts.
  void Tick(std::int64_t now_ns) noexcept;

  ~Companion();
  Companion(const Companion&) = delete;
  Companion& operator=(const Companion&) = delete;

  CompanionState state() const noexcept;
  HoldReason hold_reason() const noexcept;
  const CompanionCounters& counters() const noexcept;
  const CompanionLastOutput& last_output() const noexcept;
  const TimesyncEstimator& timesync() const noexcept;
  /// The controller's output for the last processed frame.
  const ControllerOutput& last_controller_output() const noexcept;
  const CompanionParams& params() const noexcept;
  /// Autopilot state as last reported by its HEARTBEAT.
  bool autopilot_armed() const noexcept;
  std::uint32_t autopilot_custom_mode() const noexcept;

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

}  // namespace deck::flight
