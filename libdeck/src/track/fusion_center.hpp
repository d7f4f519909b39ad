/// \file
/// \brief Consistency gating and inverse-variance fusion of deck-centre measurements.
///
/// Each close-range feature (tag, cross, square, ring) gives an image point and an isotropic
/// 1-sigma std. `FuseCenters` picks a reference (the measurement most others agree with; ties:
/// the most certain), drops measurements farther than `gate_sigmas` combined sigmas from it and
/// averages the rest weighted by 1 / std^2. Pure, allocation-free, deterministic.
///
/// \code
///   deck::track_internal::CenterMeasurement m[2] = {{true, 100, 50, 0.5}, {true, 101, 50, 2}};
///   deck::track_internal::FusedCenter f;
///   deck::track_internal::FuseCenters(m, 2, 3.0, &f);  // f.x_px ~ 100.06, f.used = 0b11
/// \endcode
#pragma once

#include "deck/track/close_range.hpp"

namespace deck::track_internal {

struct CenterMeasurement {
  bool available = false;
  double x_px = 0.0, y_px = 0.0;
  double std_px = 0.0;  ///< 1-sigma, > 0
};

struct FusedCenter {
  bool found = false;
  double x_px = 0.0, y_px = 0.0;
  double std_px = 0.0;    ///< 1 / sqrt(sum of weights)
  unsigned used = 0;      ///< bit i: measurement i contributed
  unsigned rejected = 0;  ///< bit i: available but inconsistent with the reference
  int best = -1;          ///< index of the largest-weight contributor
};

/// n <= 16 measurements; unavailable ones and ones with a non-finite or non-positive std are
/// ignored. Returns out->found.
bool FuseCenters(const CenterMeasurement* m, int n, double gate_sigmas, FusedCenter* out) noexcept;

/// The estimate's per-source centres whose `SourceBit` is in `keep`, as measurements indexed by
/// source, each std widened by `model_std_px` in quadrature (the others unavailable).
void SourceMeasurements(const CloseRangeEstimate& c, double model_std_px, unsigned keep,
                        CenterMeasurement out[kCenterSourceCount]) noexcept;

}  // namespace deck::track_internal
