/// \file
/// \brief Clock offset between this computer and the autopilot from MAVLink TIMESYNC round
/// trips (the protocol both PX4 and ArduPilot answer).
///
/// A request carries ts1 = our send time (tc1 = 0); the reply carries the same ts1 and tc1 =
/// the remote clock when it answered. Assuming a symmetric path, offset = tc1 - (ts1 + now) / 2
/// (remote minus local). Samples whose round trip exceeds `max_rtt_ns` are rejected; the
/// estimate is the offset of the fastest round trip among the last `window` accepted samples
/// (the one least disturbed by queueing), and it is usable once `min_samples` were accepted.
///
/// \code
///   deck::flight::TimesyncEstimator ts(deck::flight::TimesyncParams{});
///   ts.AddRoundTrip(reply.ts1, reply.tc1, now_ns);        // for each reply to our request
///   if (ts.converged()) stamp_us = ts.RemoteFromLocal(exposure_ns) / 1000;
/// \endcode
#pragma once

#include <array>
#include <cstdint>
#include <string>

namespace deck::flight {

struct TimesyncParams {
  /// Round trips longer than this are not used, ns, > 0 (loopback: < 1 ms; telemetry radios:
  /// tens of ms).
  std::int64_t max_rtt_ns = 50'000'000;
  /// Samples kept; the fastest round trip among them gives the estimate, [1, 64].
  int window = 16;
  /// Accepted samples before the estimate is used, [1, window].
  int min_samples = 3;
  bool IsValid(std::string* why) const;
};

/// Not thread-safe; no allocation.
class TimesyncEstimator {
 public:
  explicit TimesyncEstimator(const TimesyncParams& params);
  /// One reply: our send time ts1 and the remote time tc1 (both ns), received at now_ns.
  /// Returns false (and changes nothing) for a reply that cannot be ours or is too slow.
  bool AddRoundTrip(std::int64_t ts1_local_ns, std::int64_t tc1_remote_ns,
                    std::int64_t now_local_ns) noexcept;
  bool converged() const noexcept { return count_ >= p_.min_samples; }
  /// Remote minus local clock, ns (0 until the first sample).
  std::int64_t offset_ns() const noexcept { return offset_ns_; }
  /// Round trip of the sample behind the estimate, ns.
  std::int64_t rtt_ns() const noexcept { return rtt_ns_; }
  std::int64_t RemoteFromLocal(std::int64_t local_ns) const noexcept {
    return local_ns + offset_ns_;
  }
  std::int64_t LocalFromRemote(std::int64_t remote_ns) const noexcept {
    return remote_ns - offset_ns_;
  }
  int accepted() const noexcept { return accepted_; }
  int rejected() const noexcept { return rejected_; }
  void Reset() noexcept;

 private:
  struct Sample {
    std::int64_t offset_ns = 0, rtt_ns = 0;
  };
  TimesyncParams p_;
  std::array<Sample, 64> ring_{};
  int head_ = 0, count_ = 0, accepted_ = 0, rejected_ = 0;
  std::int64_t offset_ns_ = 0, rtt_ns_ = 0;
};

}  // namespace deck::flight
