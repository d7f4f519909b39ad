#include "deck/mission/lasers.hpp"

#include <algorithm>
#include <cmath>

#include "deck/core/status.hpp"

namespace deck {
namespace {
bool Fail(std::string* why, const char* m) {
  if (why) *why = m;
  return false;
}
}  // namespace

bool LaserParams::IsValid(std::string* why) const {
  if (!(std::isfinite(drop_threshold_m) && drop_threshold_m > 0))
    return Fail(why, "LaserParams.drop_threshold_m must be > 0");
  if (!(std::isfinite(window_s) && window_s > 0))
    return Fail(why, "LaserParams.window_s must be > 0");
  if (!(std::isfinite(min_range_m) && std::isfinite(max_range_m) && min_range_m >= 0 &&
        min_range_m < max_range_m))
    return Fail(why, "LaserParams: need 0 <= min_range_m < max_range_m (finite)");
  if (confirm_samples < 1) return Fail(why, "LaserParams.confirm_samples must be >= 1");
  if (capacity < 2) return Fail(why, "LaserParams.capacity must be >= 2");
  return true;
}

PassingVehicleDetector::PassingVehicleDetector(const LaserParams& params) : p_(params) {
  DECK_ENSURE(params.IsValid(nullptr), "PassingVehicleDetector: invalid LaserParams");
  for (Channel& c : ch_) c.ring.assign(static_cast<size_t>(p_.capacity), Sample{0.0, 0.0});
}

void PassingVehicleDetector::Reset() {
  for (Channel& c : ch_) {
    c.head = 0;
    c.count = 0;
    c.low_run = 0;
    c.low_ref = 0.0;
  }
  last_ = LaserEvent{};
  have_t_ = false;
}

bool PassingVehicleDetector::IsValidRange(double r) const {
  return std::isfinite(r) && r >= p_.min_range_m && r <= p_.max_range_m;
}

LaserEvent PassingVehicleDetector::Update(const LaserReading& r) {
  if (last_.triggered) return last_;
  LaserEvent ev;
  ev.t_s = r.t_s;
  // Time must be finite and not go backwards; otherwise the reading is ignored.
  if (!std::isfinite(r.t_s) || (have_t_ && r.t_s < last_t_s_)) return ev;
  have_t_ = true;
  last_t_s_ = r.t_s;
  const int cap = p_.capacity;
  for (int i = 0; i < kNumLasers; ++i) {
    const double d = r.range_m[static_cast<size_t>(i)];
    if (!IsValidRange(d)) continue;
    ev.valid_mask |= 1 << i;
    Channel& c = ch_[static_cast<size_t>(i)];
    // Reference: the largest valid range in (t - window, t), excluding this reading.
    double ref = -1.0;
    for (int k = 0; k < c.count; ++k) {
      const Sample& s = c.ring[static_cast<size_t>((c.head - 1 - k + cap) % cap)];
      if (r.t_s - s.t_s > p_.window_s) break;  // ring is in time order
      ref = std::max(ref, s.range_m);
    }
    if (c.low_run > 0) ref = std::max(ref, c.low_ref);
    if (ref >= 0 && ref - d > p_.drop_threshold_m) {
      if (c.low_run == 0) c.low_ref = ref;
      ++c.low_run;
      if (c.low_run >= p_.confirm_samples && !ev.triggered) {
        ev.triggered = true;
        ev.laser = i;
        ev.drop_m = ref - d;
      }
    } else {
      c.low_run = 0;
    }
    c.ring[static_cast<size_t>(c.head)] = Sample{r.t_s, d};
    c.head = (c.head + 1) % cap;
    c.count = std::min(c.count + 1, cap);
  }
  last_ = ev;
  return ev;
}

}  // namespace deck
