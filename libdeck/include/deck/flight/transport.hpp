/// \file
/// \brief The links of a companion: a MAVLink byte link (UDP or serial) and the frame stream,
/// a minimal camera protocol over a local TCP socket. POSIX only.
///
/// MAVLink link addresses (as MAVSDK/pymavlink spell them):
/// - `udpin:HOST:PORT`   listen on HOST:PORT, reply to whoever sent last (autopilot connects)
/// - `udpout:HOST:PORT`  send to HOST:PORT from an ephemeral port (PX4 SITL's 14540 style)
/// - `serial:DEVICE:BAUD` e.g. serial:/dev/ttyAMA0:921600 (8N1, raw, no flow control)
///
/// Frame stream ("deck frame stream", version 1), `tcp://HOST:PORT`: the camera side listens,
/// the companion connects. Each frame is a 64-byte little-endian header then the pixels:
///
///   offset size field
///        0    4 magic "DKFS"
///        4    2 version (1)          6  2 header size (64)
///        8    8 seq (frame counter, from 0)
///       16    8 exposure_ns: mid-exposure, CLOCK_MONOTONIC of the host (as V4L2 stamps)
///       24    4 width               28  4 height
///       32    4 stride (bytes/row)  36  4 format (1 = GRAY8)
///       40    4 payload bytes (stride * height)
///       44    4 flags (bit 0: lockstep, the sender waits for the release; bit 1: tick)
///       48    8 mavlink_sent: MAVLink datagrams the sender's side had sent when the frame left
///       56    8 now_ns: lockstep only, the time the receiver must take as its clock
///
/// The receiver answers each frame with an 80-byte release ("DKFR", version 2, 2 bytes zero,
/// then the FrameRelease fields in order, see below), like a camera driver getting its buffer
/// back. In real time the sender may ignore releases; in lockstep it waits for them.
///
/// Lockstep (`deckbench sim --mavlink-udp`, docs/flight-stack.md): the simulator is the sender
/// and owns the clock. It sends one message per physics step and waits for its release:
/// - a frame (flags = lockstep): the receiver runs it with now_ns as the time its outputs are
///   due; the MAVLink it sends meanwhile belongs to the previous step;
/// - a tick (flags = lockstep | tick, payload 0, no pixels): the receiver takes now_ns as its
///   clock, first finishes the pending frame when exposure_ns >= 0 (then exposure_ns is that
///   frame's decision time), then runs its timers;
/// - a receive (flags = lockstep | tick | receive-only, bit 2): the receiver reads the MAVLink
///   that arrived at now_ns, stamped so, and nothing else (the sender sends one per arrival
///   time between two ticks, so the companion sees each message when it arrives).
/// Before answering, the receiver reads MAVLink until it has received `mavlink_sent`
/// datagrams from the sender; after the release, the sender reads until it has the
/// receiver's `mavlink_sent`. So nothing is in flight when either side acts, and a run is
/// the same on every machine. Before the first step the receiver sends one 1-byte datagram
/// (0x00, not a MAVLink start byte) so that the sender learns its UDP address.
///
/// \code
///   deck::flight::MavlinkLink link;
///   deck::Status s = link.Open("udpout:127.0.0.1:14540");
///   deck::flight::FrameStreamClient cam;
///   s = cam.Connect("tcp://127.0.0.1:5600", 640, 360);
///   if (cam.Poll(&frame)) companion.OnFrame(frame.view, frame.exposure_ns, now);
/// \endcode
#pragma once

#include <cstddef>
#include <cstdint>
#include <string>
#include <vector>

#include "deck/core/image_view.hpp"
#include "deck/core/status.hpp"
#include "deck/flight/mavlink_io.hpp"

namespace deck::flight {

/// CLOCK_MONOTONIC, ns (the clock of the companion and of the frame stream).
std::int64_t MonotonicNowNs();

/// A MAVLink byte link. Writes never block (a full socket drops the packet and counts it).
class MavlinkLink final : public ByteSink {
 public:
  MavlinkLink() = default;
  ~MavlinkLink() override;
  MavlinkLink(const MavlinkLink&) = delete;
  MavlinkLink& operator=(const MavlinkLink&) = delete;
  /// Opens `address` (see the file comment); the message names the address and the problem.
  Status Open(const std::string& address);
  void Close();
  /// Reads what is available (non-blocking); 0 when nothing.
  std::size_t Read(std::uint8_t* buffer, std::size_t capacity) noexcept;
  void Write(const std::uint8_t* data, std::size_t size) noexcept override;
  /// For poll().
  int fd() const noexcept { return fd_; }
  /// The local UDP port (0 for serial or before Open): with udpin:HOST:0, the one bound.
  int local_port() const noexcept;
  std::uint64_t send_errors() const noexcept { return send_errors_; }
  /// A udpin link sends nothing until a peer has spoken.
  bool has_peer() const noexcept { return have_peer_; }

 private:
  int fd_ = -1;
  enum class Kind { kNone, kUdpIn, kUdpOut, kSerial } kind_ = Kind::kNone;
  alignas(8) unsigned char peer_[128] = {};  // sockaddr_storage
  unsigned peer_len_ = 0;
  bool have_peer_ = false;
  std::uint64_t send_errors_ = 0;
};

/// The header of a frame on the stream (see the file comment).
struct FrameHeader {
  std::uint64_t seq = 0;
  std::int64_t exposure_ns = 0;
  std::uint32_t width = 0, height = 0, stride = 0, format = 1;
  std::uint32_t payload = 0;
  std::uint32_t flags = 0;
  std::uint64_t mavlink_sent = 0;
  std::int64_t now_ns = 0;
  static constexpr std::uint32_t kFlagLockstep = 1;
  static constexpr std::uint32_t kFlagTick = 2;  ///< lockstep tick: no pixels (payload 0)
  /// With kFlagTick: only read the MAVLink that arrived at now_ns (no finish, no timers).
  static constexpr std::uint32_t kFlagReceiveOnly = 4;
  static constexpr std::size_t kSize = 64;
  void Encode(std::uint8_t out[kSize]) const noexcept;
  /// False on a wrong magic, version, size or format, or inconsistent dimensions.
  bool Decode(const std::uint8_t in[kSize]) noexcept;
};
struct FrameRelease {
  std::uint64_t seq = 0;           ///< offset 8
  std::uint64_t mavlink_sent = 0;  ///< 16: MAVLink datagrams the receiver has sent in all
  std::int64_t done_ns = 0;        ///< 24: when the frame's outputs were ready
  // --- lockstep: the receiver's state after the message (0 in real time) ---
  std::uint64_t mavlink_sent_at_finish = 0;  ///< 32: datagrams sent by the end of the finish
  std::uint64_t setpoints_tx = 0;            ///< 40: set-points the companion has sent
  double t_trigger_s = -1.0;                 ///< 48: the mission's trigger time, s
  std::uint8_t mission_state = 0;            ///< 56: deck::MissionState of the last frame run
  std::uint8_t abort_reason = 0;             ///< 57: deck::AbortReason
  std::uint8_t trigger = 0;                  ///< 58: deck::TriggerSource (on the trigger step)
  std::uint8_t deck_detected = 0;            ///< 59: 1: the deck was detected in this frame
  std::uint8_t ran = 0;                      ///< 60: 1: the controller ran on this frame
  std::uint8_t companion_state = 0;          ///< 61: deck::flight::CompanionState
  std::uint8_t hold_reason = 0;              ///< 62: deck::flight::HoldReason
  std::uint64_t rx_errors = 0;               ///< 64: MAVLink input the receiver rejected
  static constexpr std::size_t kSize = 80;
  void Encode(std::uint8_t out[kSize]) const noexcept;
  bool Decode(const std::uint8_t in[kSize]) noexcept;
};

/// One received frame (the view points into the client's buffer until the next Poll).
struct StreamFrame {
  FrameHeader header;
  ImageView view;
};

/// The companion's end of the frame stream. One allocation (the frame buffer) at Connect.
class FrameStreamClient {
 public:
  FrameStreamClient() = default;
  ~FrameStreamClient();
  FrameStreamClient(const FrameStreamClient&) = delete;
  FrameStreamClient& operator=(const FrameStreamClient&) = delete;
  /// Connects to tcp://HOST:PORT (retrying for up to `timeout_s`); frames must be
  /// width x height GRAY8.
  Status Connect(const std::string& address, int width, int height, double timeout_s = 5.0);
  /// Reads what is available without blocking; true when a whole frame has arrived (the
  /// newest one when several have: older ones are counted as dropped and released).
  bool Poll(StreamFrame* frame) noexcept;
  /// Sends the release of frame `seq`.
  void Release(std::uint64_t seq, std::uint64_t mavlink_sent, std::int64_t done_ns) noexcept;
  void Release(const FrameRelease& release) noexcept;
  int fd() const noexcept { return fd_; }
  bool connected() const noexcept { return fd_ >= 0; }
  std::uint64_t frames() const noexcept { return frames_; }
  std::uint64_t dropped() const noexcept { return dropped_; }
  std::uint64_t rejected() const noexcept { return rejected_; }  ///< bad headers (then closed)
  const std::string& error() const noexcept { return error_; }

 private:
  int fd_ = -1;
  int width_ = 0, height_ = 0;
  std::vector<std::uint8_t> buf_;    // header + one frame being received
  std::vector<std::uint8_t> ready_;  // the last complete frame's pixels
  std::size_t have_ = 0;
  FrameHeader pending_, ready_header_;
  bool header_ok_ = false;
  std::uint64_t frames_ = 0, dropped_ = 0, rejected_ = 0;
  std::string error_;
};

/// The camera's end: listens, accepts one companion, sends frames (blocking writes).
class FrameStreamServer {
 public:
  FrameStreamServer() = default;
  ~FrameStreamServer();
  FrameStreamServer(const FrameStreamServer&) = delete;
  FrameStreamServer& operator=(const FrameStreamServer&) = delete;
  /// Listens on tcp://HOST:PORT (PORT 0: any; see port()).
  Status Listen(const std::string& address);
  int port() const noexcept { return port_; }
  /// Accepts a waiting client without blocking; true when one is connected.
  bool Accept() noexcept;
  bool connected() const noexcept { return client_ >= 0; }
  /// Sends a frame; false (and the client dropped) when the peer has gone.
  bool Send(const FrameHeader& header, const std::uint8_t* pixels) noexcept;
  /// Reads a release when one is waiting (timeout_ms: 0 polls, < 0 blocks).
  bool ReadRelease(FrameRelease* release, int timeout_ms) noexcept;
  void DropClient() noexcept;

 private:
  int listen_fd_ = -1, client_ = -1, port_ = 0;
  std::uint8_t rbuf_[FrameRelease::kSize] = {};
  std::size_t rhave_ = 0;
};

}  // namespace deck::flight
