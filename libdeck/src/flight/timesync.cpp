#include "deck/flight/timesync.hpp"

#include "deck/core/status.hpp"

namespace deck::flight {

bool TimesyncParams::IsValid(std::string* why) const {
  auto fail = [why](const char* m) {
    if (why) *why = m;
    return false;
  };
  if (max_rtt_ns <= 0) return fail("TimesyncParams.max_rtt_ns must be > 0");
  if (window < 1 || window > 64) return fail("TimesyncParams.window must be in [1, 64]");
  if (min_samples < 1 || min_samples > window)
    return fail("TimesyncParams.min_samples must be in [1, window]");
  return true;
}

TimesyncEstimator::TimesyncEstimator(const TimesyncParams& params) : p_(params) {
  std::string why;
  DECK_ENSURE(p_.IsValid(&why), "TimesyncEstimator: invalid params (check IsValid)");
}

void TimesyncEstimator::Reset() noexcept {
  head_ = count_ = accepted_ = rejected_ = 0;
  offset_ns_ = rtt_ns_ = 0;
}

bool TimesyncEstimator::AddRoundTrip(std::int64_t ts1, std::int64_t tc1,
                                     std::int64_t now) noexcept {
  // A reply older than our clock or from the future is not a reply to us; tc1 must be set.
  const std::int64_t rtt = now - ts1;
  if (ts1 <= 0 || tc1 <= 0 || rtt < 0 || rtt > p_.max_rtt_ns) {
    ++rejected_;
    return false;
  }
  // offset = tc1 - (ts1 + now) / 2, without overflowing the sum.
  const std::int64_t offset = tc1 - (ts1 + rtt / 2);
  ring_[head_] = Sample{offset, rtt};
  head_ = (head_ + 1) % p_.window;
  if (count_ < p_.window) ++count_;
  ++accepted_;
  int best = 0;
  for (int i = 1; i < count_; ++i)
    if (ring_[i].rtt_ns < ring_[best].rtt_ns) best = i;
  offset_ns_ = ring_[best].offset_ns;
  rtt_ns_ = ring_[best].rtt_ns;
  return true;
}

}  // namespace deck::flight
