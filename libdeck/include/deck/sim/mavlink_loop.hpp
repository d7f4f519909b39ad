/// \file
/// \brief The truck pass flown through MAVLink, in lockstep: the companion core
/// (deck::flight::Companion with the PaperController, i.e. the sim's own PaperPipeline, or with
/// ScenarioParams::controller = kOurs the OursController over the sim's OursPipeline) is the
/// pipeline under test, and deck::sim::AutopilotEmulator is the autopilot of the simulated
/// vehicle. Every command and every telemetry item crosses a MAVLink 2 byte stream (mavgen's C
/// packing on both ends) with a modelled one-way link latency; nothing else passes between
/// them. Time is the simulator's, so a run depends only on (params, seed): `deckbench sim
/// --mavlink` (docs/flight-stack.md, "Flown in the simulator").
///
/// What crosses the link, per direction:
///   companion -> autopilot: HEARTBEAT, TIMESYNC, SET_POSITION_TARGET_LOCAL_NED (velocity +
///     yaw rate, with ours also the acceleration feed-forward; streamed at 25 Hz and on each
///     frame), COMMAND_LONG (SET_MESSAGE_INTERVAL, OFFBOARD, disarm at touchdown, hold),
///     GIMBAL_MANAGER_SET_PITCHYAW, STATUSTEXT;
///   autopilot -> companion: HEARTBEAT, ATTITUDE, LOCAL_POSITION_NED (100 Hz as the companion
///     asks; 50 and 30 Hz before), DISTANCE_SENSOR x3 (100 Hz), GIMBAL_DEVICE_ATTITUDE_STATUS
///     (100 Hz as asked), TIMESYNC, ACKs.
/// Camera frames reach the companion directly (as from a camera on the companion computer),
/// at the simulator's frame-available time, and its outputs leave at the modelled decision
/// time (PipelineParams::processing_delay_s), as in the in-process run.
///
/// The autopilot's estimate: LOCAL_POSITION_NED and ATTITUDE report the true state plus the
/// simulator's odometry error (the difference between the odometry the simulator drew for the
/// last frame and the truth then), so both runs see the same noise. GIMBAL_DEVICE_ATTITUDE_
/// STATUS reports the gimbal's attitude: the simulated gimbal's joints composed with that
/// attitude estimate. The autopilot's velocity set-point (OFFBOARD, or its own hold) goes to the
/// vehicle through the simulator's command latency, like the in-process pipeline's.
///
/// \code
///   deck::sim::ScenarioParams p = deck::sim::ScenarioParams::ForSpeed(15.0);
///   deck::sim::MavlinkLoopParams mp;                 // PX4, 1 ms link
///   deck::sim::RunPlugins plugins;
///   std::string why;
///   if (!deck::sim::MakeMavlinkPlugins(p, mp, &plugins, &why)) { /* report why */ }
///   auto results = deck::sim::RunMonteCarlo(p, 1, 100, 2, {}, &plugins);
///   // results[i].pipeline_report: latency figures, packets, the companion's end state
/// \endcode
#pragma once

#include <string>
#include <vector>

#include "deck/sim/truck_pass.hpp"

namespace deck::sim {

struct MavlinkLoopParams {
  bool ardupilot = false;         ///< false: PX4 (OFFBOARD); true: ArduPilot (GUIDED)
  double link_latency_s = 0.001;  ///< one-way delivery time of each message, s, [0, 0.5)
  /// The companion as its own process (`deckbench sim --mavlink-udp`): the path of
  /// deck_companion, started per run with `--lockstep` on loopback UDP (MAVLink) and the frame
  /// stream (camera frames and the simulator's clock; deck/flight/transport.hpp). It is given
  /// only what a user's command line gives (intrinsics, camera offset, target speed, limits):
  /// no truth. Empty: the companion core runs in this process.
  std::string companion_executable;
  std::vector<std::string> companion_args;  ///< appended to its command line (fault tests)
  /// No answer from the companion process this long, s, (0, 600]: the run fails with
  /// "companion_error" and the reason in its report (a stalled or dead companion never hangs
  /// the simulator).
  double companion_timeout_s = 5.0;
  bool companion_verbose = false;  ///< its stderr to ours, with -v (else /dev/null)
  bool IsValid(std::string* why) const;
};

/// Plugins for RunTruckPass / RunMonteCarlo with these ScenarioParams: per run, a companion
/// and an autopilot emulator on one lockstep link. Each run's RunResult::pipeline_report
/// carries its link figures: "frame_to_vehicle_mean_ms" / "_max_ms" (frame available at the
/// companion -> its set-point handed to the vehicle by the autopilot), "added_mean_ms" /
/// "_max_ms" (the part MAVLink adds to the in-process run's processing delay),
/// "to_autopilot_packets", "to_companion_packets", "rx_errors" (bad CRC, unknown or invalid
/// on either side: 0 expected), "guarded" (commands the guard clipped: 0 expected),
/// "companion_hold" (1 if it held), "companion_error" (1: the companion process failed; the
/// note says why; --mavlink-udp only), and a note with the companion's end state, hold reason
/// and the autopilot's mode. False and `why` when the scenario cannot be flown through
/// MAVLink (a curved road: the companion's feed-forward is a constant course).
bool MakeMavlinkPlugins(const ScenarioParams& params, const MavlinkLoopParams& loop,
                        RunPlugins* plugins, std::string* why);

}  // namespace deck::sim
