/// \file
/// \brief The vehicle side of a MAVLink closed loop: an autopilot emulator that speaks MAVLink 2
/// like PX4 or ArduPilot for the messages a deck companion uses, and flies a
/// `deck::sim::VehicleModel` with them. Usable in-process (bytes in, bytes out through a
/// `ByteSink`) and from a separate process (tools/deck_autopilot_sim on UDP).
///
/// Sends: HEARTBEAT (1 Hz), ATTITUDE, LOCAL_POSITION_NED, DISTANCE_SENSOR (one per laser),
/// GIMBAL_DEVICE_ATTITUDE_STATUS (from the gimbal's component, 154), GIMBAL_MANAGER_STATUS,
/// TIMESYNC (answers; PX4 also asks), COMMAND_ACK, STATUSTEXT. Accepts:
/// SET_POSITION_TARGET_LOCAL_NED (velocity + yaw rate, optionally with the acceleration
/// feed-forward afx/afy/afz; MAV_FRAME_LOCAL_NED or BODY_NED),
/// COMMAND_LONG (DO_SET_MODE, COMPONENT_ARM_DISARM, DO_GIMBAL_MANAGER_PITCHYAW /
/// _CONFIGURE, REQUEST_MESSAGE, SET_MESSAGE_INTERVAL for ATTITUDE, LOCAL_POSITION_NED,
/// DISTANCE_SENSOR and GIMBAL_DEVICE_ATTITUDE_STATUS), SET_MODE, GIMBAL_MANAGER_SET_PITCHYAW,
/// LANDING_TARGET, HEARTBEAT, STATUSTEXT. Everything else is counted and ignored.
///
/// Rules it enforces, as the autopilots do:
/// - PX4 OFFBOARD is refused unless set-points have been streaming (at least
///   `offboard_min_rate_hz` over the last second, the last one fresh); in OFFBOARD, no set-point
///   for `offboard_loss_timeout_s` (COM_OF_LOSS_T) is a failsafe: AUTO.LOITER (hold), said on
///   STATUSTEXT. PRECLAND flies to LANDING_TARGET (position_valid, MAV_FRAME_LOCAL_NED only,
///   time_usec mapped through PX4's own TIMESYNC estimate of the companion's clock).
/// - ArduPilot GUIDED takes velocity set-points any time and zeroes them after
///   `guided_velocity_timeout_s` (3 s) without a new one; LAND with precision landing uses
///   LANDING_TARGET in MAV_FRAME_BODY_FRD (distance must be |(x, y, z)|), stamped on arrival
///   minus `plnd_lag_s`, stale after 1 s.
/// Local frame = the simulator's world frame (NED-like, origin on the ground), so altitude = -z.
///
/// \code
///   deck::sim::AutopilotEmulatorParams p;        // PX4, armed, holding
///   deck::sim::AutopilotEmulator ap(p, &vehicle_model, &sink);
///   ap.OnMavlinkBytes(bytes, n, now_ns);         // what the companion sent
///   ap.SetLaserRanges({left, nadir, right});     // from the simulator's sensors
///   ap.Step(dt_s, environment, now_ns);          // flies the model, sends telemetry when due
/// \endcode
#pragma once

#include <array>
#include <cstdint>
#include <memory>
#include <string>

#include "deck/flight/mavlink_io.hpp"
#include "deck/servo/frames.hpp"
#include "deck/sim/vehicle_model.hpp"

namespace deck::sim {

enum class EmulatedAutopilot { kPx4, kArduPilot };

struct AutopilotEmulatorParams {
  EmulatedAutopilot autopilot = EmulatedAutopilot::kPx4;
  std::uint8_t system_id = 1;
  std::uint8_t component_id = 1;
  /// The caller's time (ns) at which the autopilot booted: its clock is now - boot_time_ns.
  /// Negative: 10 s before the first Step (so its clock differs from the companion's).
  std::int64_t boot_time_ns = -1;
  // --- telemetry rates, Hz, (0, 1000] ---
  double heartbeat_rate_hz = 1.0;
  double attitude_rate_hz = 50.0;
  double local_position_rate_hz = 30.0;
  double distance_sensor_rate_hz = 100.0;
  double gimbal_status_rate_hz = 30.0;
  double gimbal_manager_status_rate_hz = 5.0;
  double timesync_rate_hz = 10.0;  ///< PX4 asks the companion; ArduPilot only answers
  // --- mode rules ---
  double offboard_min_rate_hz = 2.0;       ///< PX4: stream before OFFBOARD, Hz
  double offboard_loss_timeout_s = 1.0;    ///< PX4 COM_OF_LOSS_T, s
  double guided_velocity_timeout_s = 3.0;  ///< ArduPilot GUIDED, s
  int timesync_convergence_samples = 10;   ///< PX4 needs this many before mapping stamps
  double plnd_lag_s = 0.02;                ///< ArduPilot PLND_LAG, s
  double target_timeout_s = 1.0;           ///< a landing target is stale after this, s
  // --- the emulated position controller (hold, land, precland) ---
  double hold_kp_1_s = 1.0;
  double max_hold_speed_m_s = 3.0;
  double land_speed_m_s = 0.7;  ///< PX4 MPC_LAND_SPEED / ArduPilot LAND_SPEED (0.5)
  // --- gimbal (pitch axis) ---
  double gimbal_max_rate_rad_s = 2.0;
  double gimbal_min_pitch_rad = -1.5707963267948966;
  double gimbal_max_pitch_rad = 0.5235987755982988;
  double gimbal_initial_pitch_rad = -1.5;
  // --- lasers (DISTANCE_SENSOR ids 0 left, 1 nadir, 2 right) ---
  double laser_side_angle_rad = 0.5236;
  double laser_min_m = 0.2, laser_max_m = 100.0;
  bool IsValid(std::string* why) const;
};

struct AutopilotEmulatorCounters {
  flight::MavlinkRxCounters rx;
  flight::MavlinkTxCounters tx;
  std::uint64_t setpoints = 0, setpoints_rejected = 0;
  std::uint64_t mode_changes = 0, mode_changes_denied = 0;
  std::uint64_t landing_targets = 0, landing_targets_rejected = 0;
  std::uint64_t gimbal_commands = 0;
  std::uint64_t failsafes = 0;
  std::uint64_t statustexts_rx = 0;
  std::uint64_t heartbeats_rx = 0;
  std::uint64_t timesync_replies = 0;
  std::uint64_t interval_changes = 0;  ///< MAV_CMD_SET_MESSAGE_INTERVAL accepted
};

/// Not thread-safe. No allocation after construction.
class AutopilotEmulator {
 public:
  /// `model` and `sink` are not owned and must outlive the emulator; params must be valid
  /// (DECK_ENSURE). The vehicle starts armed and holding where the model is.
  AutopilotEmulator(const AutopilotEmulatorParams& params, VehicleModel* model,
                    flight::ByteSink* sink);
  ~AutopilotEmulator();
  AutopilotEmulator(const AutopilotEmulator&) = delete;
  AutopilotEmulator& operator=(const AutopilotEmulator&) = delete;

  void OnMavlinkBytes(const std::uint8_t* data, std::size_t size, std::int64_t now_ns) noexcept;
  /// The lasers' current ranges along their beams, m (NaN: no return).
  void SetLaserRanges(const std::array<double, 3>& range_m) noexcept;
  /// A gimbal outside the emulator (the simulator's): GIMBAL_DEVICE_ATTITUDE_STATUS reports
  /// this pitch relative to the horizon, rad, from now on, instead of the emulated gimbal's.
  void SetExternalGimbalPitch(double pitch_rad) noexcept;
  /// A gimbal outside the emulator whose joint angles relative to the airframe are known (the
  /// simulator's): GIMBAL_DEVICE_ATTITUDE_STATUS reports the camera's full attitude from now on
  /// (the vehicle's attitude composed with these joints, earth frame, yaw relative to the
  /// vehicle), so that a pitch-only gimbal's roll with the airframe is seen too.
  void SetExternalGimbalJoints(const GimbalAngles& joints) noexcept;
  /// Touchdown seen by the simulator: the vehicle rests (land detector), then disarms when told.
  void SetOnGround(bool on_ground) noexcept;
  /// Advances the vehicle by dt_s with the mode's set-point and sends what is due at now_ns.
  void Step(double dt_s, const VehicleEnvironment& env, std::int64_t now_ns) noexcept;

  /// The autopilot's clock at the caller's time now_ns, ns since its boot.
  std::int64_t AutopilotTimeNs(std::int64_t now_ns) const noexcept;
  std::uint32_t custom_mode() const noexcept;
  /// "POSCTL", "OFFBOARD", "AUTO.LOITER", "AUTO.PRECLAND", "GUIDED", "LOITER", "LAND", ...
  const char* mode_name() const noexcept;
  bool armed() const noexcept;
  /// The vehicle follows the companion's velocity set-points now (OFFBOARD / GUIDED).
  bool external_control() const noexcept;
  double gimbal_pitch_rad() const noexcept;
  /// The pitch the last gimbal command asked for (clamped to the gimbal's range), rad.
  double gimbal_target_pitch_rad() const noexcept;
  const VelocitySetpoint& setpoint() const noexcept;  ///< applied at the last Step
  const AutopilotEmulatorCounters& counters() const noexcept;
  /// The latest landing target accepted: local NED position and its time on the autopilot's
  /// clock, ns (-1: none).
  const std::array<double, 3>& landing_target_local_m() const noexcept;
  std::int64_t landing_target_time_ns() const noexcept;
  /// Last set-point's arrival time on the caller's clock, ns (-1: none).
  std::int64_t last_setpoint_rx_ns() const noexcept;
  /// The companion's last STATUSTEXT (empty if none).
  const char* last_statustext() const noexcept;
  /// MAVLink packets sent so far (lockstep accounting).
  std::uint64_t packets_sent() const noexcept;
  /// Failsafe / hold the autopilot entered by itself (cleared by a mode change).
  bool failsafe_active() const noexcept;

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

}  // namespace deck::sim
