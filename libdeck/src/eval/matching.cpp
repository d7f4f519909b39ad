#include "deck/eval/matching.hpp"

#include <algorithm>
#include <cmath>

namespace deck {

MatchResult MatchEllipses(const AnnotatedEllipse& detection, const AnnotatedEllipse& truth,
                          const MatchRule& rule) {
  const AnnotatedEllipse d = detection.Normalized();
  const AnnotatedEllipse t = truth.Normalized();
  MatchResult r;
  r.center_error_px = std::hypot(d.cx - t.cx, d.cy - t.cy);
  if (!(t.width > 0) || !(t.height > 0)) return r;
  r.width_error_pct = std::abs(d.width - t.width) / t.width * 100.0;
  r.height_error_pct = std::abs(d.height - t.height) / t.height * 100.0;
  r.axis_error_pct = 0.5 * (r.width_error_pct + r.height_error_pct);
  const double tol_center = rule.center_fraction * std::min(t.width, t.height);
  r.match = r.center_error_px <= tol_center &&
            std::abs(d.width - t.width) <= rule.axis_fraction * t.width &&
            std::abs(d.height - t.height) <= rule.axis_fraction * t.height;
  return r;
}

}  // namespace deck
