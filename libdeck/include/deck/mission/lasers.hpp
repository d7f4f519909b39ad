/// \file
/// \brief Passing-vehicle sensing with three point lasers (paper Section 3.2, Algorithm 1).
///
/// Lasers: 0 = left (about -30 deg roll), 1 = nadir, 2 = right (about +30 deg). A vehicle
/// passing below raises the surface under a beam, so the range drops suddenly. The detector
/// triggers when, for any laser, the largest valid range seen in the last `window_s` exceeds
/// the current range by more than `drop_threshold_m`, on `confirm_samples` consecutive valid
/// readings of that laser. This is Algorithm 1 with the "last" reading replaced by the
/// window maximum, which also catches a vehicle edge spread over a few samples, while a
/// slow terrain change (less than the threshold per window) never triggers.
/// Readings that are NaN, infinite, or outside [min_range_m, max_range_m] (SF30 dropouts
/// read as 0 or max range) are ignored; they neither trigger nor reset a confirmation.
/// Once triggered the detector latches until `Reset()`.
///
/// \code
///   deck::PassingVehicleDetector det(deck::LaserParams{});
///   deck::LaserReading r{t_s, {left_m, nadir_m, right_m}};
///   deck::LaserEvent ev = det.Update(r);
///   if (ev.triggered) start_landing(ev.t_s);
/// \endcode
#pragma once

#include <array>
#include <string>
#include <vector>

namespace deck {

constexpr int kNumLasers = 3;
constexpr int kNadirLaser = 1;

struct LaserParams {
  /// Range drop that means "vehicle below", m, > 0. Set it to a large value smaller than
  /// the vehicle's height (paper: vehicle 1.5 m high); default 1.0.
  double drop_threshold_m = 1.0;
  /// Look-back window for the reference range, s, > 0. A vehicle edge must produce the drop
  /// within this time; terrain slopes slower than drop_threshold_m / window_s never trigger.
  double window_s = 0.3;
  /// Valid measurement range, m; 0 <= min < max. SF30: about 0.2 to 100 m.
  double min_range_m = 0.2;
  double max_range_m = 100.0;
  /// Consecutive low valid readings of the same laser needed to trigger, >= 1.
  int confirm_samples = 2;
  /// Max samples kept per laser in the window, >= 2 (allocated once). Must cover window_s at
  /// the laser rate; older samples are dropped first.
  int capacity = 128;
  bool IsValid(std::string* why) const;
};

/// One reading of the three lasers, ranges along the beams in m (NaN = no return).
struct LaserReading {
  double t_s = 0.0;  ///< monotonic time, s
  std::array<double, kNumLasers> range_m{};
};

struct LaserEvent {
  bool triggered = false;  ///< latched
  int laser = -1;          ///< which laser triggered, -1 if none
  double drop_m = 0.0;     ///< window max - current range at the trigger, m
  double t_s = 0.0;        ///< time of the triggering reading
  int valid_mask = 0;      ///< bit i set when laser i's current reading was valid
};

/// Not thread-safe. No allocation after construction.
class PassingVehicleDetector {
 public:
  /// Params must be valid (DECK_ENSURE).
  explicit PassingVehicleDetector(const LaserParams& params);
  LaserEvent Update(const LaserReading& r);
  void Reset();
  const LaserEvent& last() const { return last_; }
  bool IsValidRange(double range_m) const;

 private:
  struct Sample {
    double t_s;
    double range_m;
  };
  struct Channel {
    std::vector<Sample> ring;  // capacity entries
    int head = 0;              // next write
    int count = 0;
    int low_run = 0;
    double low_ref = 0.0;  // reference max when the low run started
  };
  LaserParams p_;
  std::array<Channel, kNumLasers> ch_;
  LaserEvent last_;
  double last_t_s_ = 0.0;
  bool have_t_ = false;
};

}  // namespace deck
