#include "fusion_center.hpp"

#include <cmath>

namespace deck::track_internal {
namespace {

bool Usable(const CenterMeasurement& c) {
  return c.available && std::isfinite(c.x_px) && std::isfinite(c.y_px) && std::isfinite(c.std_px) &&
         c.std_px > 0;
}

bool Consistent(const CenterMeasurement& a, const CenterMeasurement& b, double gate) {
  const double d = std::hypot(a.x_px - b.x_px, a.y_px - b.y_px);
  return d <= gate * std::sqrt(a.std_px * a.std_px + b.std_px * b.std_px);
}

}  // namespace

bool FuseCenters(const CenterMeasurement* m, int n, double gate_sigmas, FusedCenter* out) noexcept {
  *out = FusedCenter();
  if (n > 16) n = 16;
  // Reference: the measurement that the most others agree with; ties go to the smallest std
  // (with two disagreeing measurements, the more certain one).
  int ref = -1, ref_support = -1;
  for (int i = 0; i < n; ++i) {
    if (!Usable(m[i])) continue;
    int support = 0;
    for (int j = 0; j < n; ++j)
      if (j != i && Usable(m[j]) && Consistent(m[i], m[j], gate_sigmas)) ++support;
    if (support > ref_support || (support == ref_support && m[i].std_px < m[ref].std_px)) {
      ref = i;
      ref_support = support;
    }
  }
  if (ref < 0) return false;
  double sw = 0, sx = 0, sy = 0, best_w = -1;
  for (int i = 0; i < n; ++i) {
    if (!Usable(m[i])) continue;
    if (i != ref && !Consistent(m[i], m[ref], gate_sigmas)) {
      out->rejected |= 1u << i;
      continue;
    }
    const double w = 1.0 / (m[i].std_px * m[i].std_px);
    sw += w;
    sx += w * m[i].x_px;
    sy += w * m[i].y_px;
    out->used |= 1u << i;
    if (w > best_w) {
      best_w = w;
      out->best = i;
    }
  }
  out->found = true;
  out->x_px = sx / sw;
  out->y_px = sy / sw;
  out->std_px = 1.0 / std::sqrt(sw);
  return true;
}

void SourceMeasurements(const CloseRangeEstimate& c, double model_std_px, unsigned keep,
                        CenterMeasurement out[kCenterSourceCount]) noexcept {
  for (int k = 0; k < kCenterSourceCount; ++k) {
    const CenterCandidate& s = c.by_source[k];
    const bool kept = (keep & SourceBit(static_cast<CenterSource>(k))) != 0;
    out[k] =
        kept ? CenterMeasurement{s.available, s.x_px, s.y_px, std::hypot(s.std_px, model_std_px)}
             : CenterMeasurement();
  }
}

}  // namespace deck::track_internal
