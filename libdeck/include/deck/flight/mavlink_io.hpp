/// \file
/// \brief Byte-level MAVLink 2 plumbing shared by the companion and the autopilot emulator:
/// a sink for outgoing bytes and the counters of what came in. The message packing itself is
/// the C code that mavgen generates from pymavlink's XML at build time (cmake/DeckMavlink.cmake);
/// no generated type appears in deck's public headers.
///
/// \code
///   struct UdpSink : deck::flight::ByteSink {
///     void Write(const std::uint8_t* d, std::size_t n) noexcept override { link.Send(d, n); }
///   };
/// \endcode
#pragma once

#include <cstddef>
#include <cstdint>

namespace deck::flight {

/// Where a component writes its outgoing MAVLink packets (one call per packet, at most 280
/// bytes). Implementations must not throw; a failed send is theirs to count.
class ByteSink {
 public:
  virtual ~ByteSink() = default;
  virtual void Write(const std::uint8_t* data, std::size_t size) noexcept = 0;
};

/// What a component's MAVLink input did. Every packet that is not used is counted once, under
/// the first reason that applies; nothing in the input can make a component crash or act.
struct MavlinkRxCounters {
  std::uint64_t bytes = 0;
  std::uint64_t packets = 0;         ///< complete packets with a good CRC
  std::uint64_t bad_crc = 0;         ///< framing found, CRC or length wrong (garbage, noise)
  std::uint64_t mavlink1 = 0;        ///< MAVLink 1 packets (ignored: the link is MAVLink 2)
  std::uint64_t unknown_msgid = 0;   ///< a message the dialect does not define
  std::uint64_t unexpected = 0;      ///< a known message this component does not use
  std::uint64_t foreign = 0;         ///< from another system, or addressed to another one
  std::uint64_t invalid_fields = 0;  ///< used message with non-finite or out-of-range fields
  std::uint64_t seq_gaps = 0;        ///< packets lost according to the sender's sequence
  std::uint64_t used = 0;            ///< packets acted upon
};

/// What a component sent.
struct MavlinkTxCounters {
  std::uint64_t packets = 0;
  std::uint64_t bytes = 0;
  /// Commands replaced or clipped before sending because they were non-finite or out of limits
  /// (0 in a correct run: the guard is the last line, not the control law).
  std::uint64_t guarded = 0;
};

}  // namespace deck::flight
