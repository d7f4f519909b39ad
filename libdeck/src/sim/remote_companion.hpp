// The companion as its own process (deck_companion --lockstep), seen from the simulator: a
// child process, a UDP MAVLink link and the frame stream on loopback, stepped in lockstep (the
// protocol is in deck/flight/transport.hpp). Internal to deck::sim_mavlink.
#pragma once

#include <sys/types.h>

#include <cstdint>
#include <string>
#include <vector>

#include "deck/core/image_view.hpp"
#include "deck/flight/mavlink_io.hpp"
#include "deck/flight/transport.hpp"

namespace deck::sim::internal {

/// What the simulator tells deck_companion about the vehicle (a user's command line: no truth).
struct RemoteCompanionSetup {
  std::string executable;               ///< deck_companion
  std::vector<std::string> extra_args;  ///< appended to its command line (tests: faults)
  bool ardupilot = false;
  double timeout_s = 5.0;  ///< no answer this long: the companion stalled
  bool verbose = false;    ///< its stderr to ours (else /dev/null)
  int width = 640, height = 360;
  double fx = 0, fy = 0, cx = 0, cy = 0;
  double target_speed_kmh = 15.0;
  double deck_radius_m = 0.525;
  double camera_offset_m[3] = {0.10, 0.0, 0.10};
  double max_horizontal_m_s = 8.5, max_vertical_m_s = 2.0, max_yaw_rate_rad_s = 1.0;
  double engage_after_s = 0.5;
  std::string controller = "paper";  ///< --controller
  double legs_below_body_m = 0.15;   ///< --legs-below-body
  double command_latency_s = 0.06;   ///< --command-latency-ms / 1e3
};

/// Where the companion's datagrams go: the link model towards the autopilot, with the time
/// each was sent on the simulator's clock.
class StampedSink {
 public:
  virtual ~StampedSink() = default;
  virtual void WriteAt(const std::uint8_t* data, std::size_t size, std::int64_t sent_ns) = 0;
};

/// Not thread-safe; one per run. Every call after a failure does nothing and returns false.
class RemoteCompanion {
 public:
  RemoteCompanion() = default;
  ~RemoteCompanion();
  RemoteCompanion(const RemoteCompanion&) = delete;
  RemoteCompanion& operator=(const RemoteCompanion&) = delete;

  /// Opens the sockets, starts the process and waits for it to connect (timeout_s).
  bool Start(const RemoteCompanionSetup& setup);
  /// One MAVLink datagram to the companion (the autopilot's message, delivered now).
  void SendMavlink(const std::uint8_t* data, std::size_t size);
  /// A frame; its outputs are due at done_ns. The companion's datagrams go to `to_autopilot`
  /// stamped now_ns (the last step's time).
  bool Frame(const ImageView& image, std::int64_t exposure_ns, std::int64_t done_ns,
             std::int64_t now_ns, StampedSink* to_autopilot, flight::FrameRelease* rel);
  /// The datagrams sent since the last message arrived at arrival_ns: the companion reads them
  /// then (as a companion reading its socket would). What it sends in answer (e.g. TIMESYNC)
  /// goes to `to_autopilot` stamped stamp_ns.
  bool Receive(std::int64_t arrival_ns, std::int64_t stamp_ns, StampedSink* to_autopilot,
               flight::FrameRelease* rel);
  /// A tick at now_ns, finishing the pending frame first when finish_ns >= 0. Datagrams sent
  /// by the finish are stamped finish_ns, the others now_ns.
  bool Tick(std::int64_t now_ns, std::int64_t finish_ns, StampedSink* to_autopilot,
            flight::FrameRelease* rel);

  bool failed() const { return !error_.empty(); }
  const std::string& error() const { return error_; }
  std::uint64_t to_companion() const { return sent_; }
  std::uint64_t to_autopilot() const { return received_; }
  /// Wall-clock time of the exchanges, ms: a frame sent -> its release and the companion's
  /// datagrams received (the companion's processing and the loopback transfer), and a tick.
  double frame_wall_mean_ms() const { return frames_ ? frame_wall_ms_ / frames_ : 0.0; }
  double frame_wall_max_ms() const { return frame_wall_max_ms_; }
  double tick_wall_mean_ms() const { return ticks_ ? tick_wall_ms_ / ticks_ : 0.0; }

 private:
  bool Exchange(const flight::FrameHeader& h, const std::uint8_t* pixels, std::int64_t finish_ns,
                std::int64_t now_ns, StampedSink* to_autopilot, flight::FrameRelease* rel);
  bool Fail(const std::string& why);
  std::string ChildStatus(bool wait);
  void Stop();

  RemoteCompanionSetup setup_;
  flight::MavlinkLink link_;
  flight::FrameStreamServer stream_;
  pid_t pid_ = -1;
  std::uint64_t seq_ = 0, sent_ = 0, received_ = 0;
  std::vector<std::uint8_t> pixels_, rx_;
  double frame_wall_ms_ = 0, frame_wall_max_ms_ = 0, tick_wall_ms_ = 0;
  long frames_ = 0, ticks_ = 0;
  std::string error_;
};

}  // namespace deck::sim::internal
