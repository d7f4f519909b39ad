// Internal: the generated MAVLink C headers, and a reader and a writer around them that keep
// their parser and sequence state per instance (the generated per-channel globals are unused).
#pragma once

#include <cmath>
#include <cstdint>

#if defined(__GNUC__)
#pragma GCC diagnostic push
#pragma GCC diagnostic ignored "-Wpedantic"
#pragma GCC diagnostic ignored "-Wmissing-field-initializers"
#if !defined(__clang__)
#pragma GCC diagnostic ignored "-Waddress-of-packed-member"
#endif
#endif
#include <common/mavlink.h>
#if defined(__GNUC__)
#pragma GCC diagnostic pop
#endif

#include "deck/flight/mavlink_io.hpp"

namespace deck::flight::internal {

/// Frames bytes into messages with its own parser state.
class MavReader {
 public:
  /// Feeds one byte; returns true when `msg()` holds a complete MAVLink 2 message with a good
  /// CRC. Bad packets and MAVLink 1 are counted in `rx`.
  bool Push(std::uint8_t c, MavlinkRxCounters* rx) noexcept {
    ++rx->bytes;
    const std::uint8_t r = mavlink_frame_char_buffer(&buf_, &status_, c, &msg_, &out_status_);
    if (r == MAVLINK_FRAMING_INCOMPLETE) return false;
    if (r == MAVLINK_FRAMING_BAD_CRC || r == MAVLINK_FRAMING_BAD_SIGNATURE) {
      // mavgen's parser reports an unknown message id as a bad CRC (it has no CRC extra for it).
      if (mavlink_get_msg_entry(buf_.msgid) == nullptr)
        ++rx->unknown_msgid;
      else
        ++rx->bad_crc;
      return false;
    }
    if (r != MAVLINK_FRAMING_OK) return false;
    if (msg_.magic != MAVLINK_STX) {
      ++rx->mavlink1;
      return false;
    }
    ++rx->packets;
    // Sequence gaps per sender (sysid/compid): the link is point-to-point, one peer.
    if (have_seq_ && msg_.sysid == last_sysid_ && msg_.compid == last_compid_) {
      const std::uint8_t expected = static_cast<std::uint8_t>(last_seq_ + 1);
      rx->seq_gaps += static_cast<std::uint8_t>(msg_.seq - expected);
    }
    have_seq_ = true;
    last_seq_ = msg_.seq;
    last_sysid_ = msg_.sysid;
    last_compid_ = msg_.compid;
    return true;
  }
  const mavlink_message_t& msg() const noexcept { return msg_; }

 private:
  mavlink_message_t buf_{};
  mavlink_status_t status_{};
  mavlink_message_t msg_{};
  mavlink_status_t out_status_{};
  bool have_seq_ = false;
  std::uint8_t last_seq_ = 0, last_sysid_ = 0, last_compid_ = 0;
};

/// Packs messages with its own sequence counter and writes them to a sink.
class MavWriter {
 public:
  MavWriter(std::uint8_t sysid, std::uint8_t compid) : sysid_(sysid), compid_(compid) {}
  void set_sink(ByteSink* sink) noexcept { sink_ = sink; }
  std::uint8_t sysid() const noexcept { return sysid_; }
  std::uint8_t compid() const noexcept { return compid_; }
  /// `encode` is a generated mavlink_msg_*_encode_status function, `m` its struct.
  template <typename Encode, typename Msg>
  void Send(Encode encode, const Msg& m, MavlinkTxCounters* tx) noexcept {
    mavlink_message_t out;
    encode(sysid_, compid_, &status_, &out, &m);
    std::uint8_t bytes[MAVLINK_MAX_PACKET_LEN];
    const std::uint16_t n = mavlink_msg_to_send_buffer(bytes, &out);
    ++tx->packets;
    tx->bytes += n;
    if (sink_) sink_->Write(bytes, n);
  }

 private:
  std::uint8_t sysid_, compid_;
  mavlink_status_t status_{};
  ByteSink* sink_ = nullptr;
};

inline bool Finite(float x) { return std::isfinite(x); }

// PX4 custom modes (px4_custom_mode.h): main mode in bits 16-23, sub mode in bits 24-31.
namespace px4 {
constexpr std::uint8_t kMainPosctl = 3, kMainAuto = 4, kMainOffboard = 6;
constexpr std::uint8_t kAutoLoiter = 3, kAutoLand = 6, kAutoPrecland = 9;
constexpr std::uint32_t Mode(std::uint8_t main, std::uint8_t sub = 0) {
  return (static_cast<std::uint32_t>(main) << 16) | (static_cast<std::uint32_t>(sub) << 24);
}
constexpr std::uint8_t Main(std::uint32_t custom) { return (custom >> 16) & 0xff; }
constexpr std::uint8_t Sub(std::uint32_t custom) { return (custom >> 24) & 0xff; }
}  // namespace px4
// ArduCopter flight modes (mode numbers of Copter's custom_mode).
namespace ardu {
constexpr std::uint32_t kGuided = 4, kLoiter = 5, kLand = 9, kPosHold = 16, kBrake = 17;
}

}  // namespace deck::flight::internal
