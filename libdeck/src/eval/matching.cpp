#include "deck/eval/matching.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>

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
  r.center_tolerance_px = tol_center;
  r.axis_tolerance_pct = rule.axis_fraction * 100.0;
  r.match = r.center_error_px <= tol_center &&
            std::abs(d.width - t.width) <= rule.axis_fraction * t.width &&
            std::abs(d.height - t.height) <= rule.axis_fraction * t.height;
  return r;
}

std::string ExplainMismatch(const MatchResult& m) {
  if (m.match) return "";
  std::string out;
  char buf[96];
  auto add = [&out](const char* s) { out += (out.empty() ? "" : ", ") + std::string(s); };
  if (!(m.center_error_px <= m.center_tolerance_px)) {
    std::snprintf(buf, sizeof(buf), "centre off by %.1f px (allowed %.1f)", m.center_error_px,
                  m.center_tolerance_px);
    add(buf);
  }
  for (const auto& [name, err] : {std::pair<const char*, double>{"width", m.width_error_pct},
                                  std::pair<const char*, double>{"height", m.height_error_pct}}) {
    if (err > m.axis_tolerance_pct) {
      std::snprintf(buf, sizeof(buf), "%s off by %.0f%% (allowed %.0f%%)", name, err,
                    m.axis_tolerance_pct);
      add(buf);
    }
  }
  if (out.empty()) out = "does not match the truth";
  return out;
}

}  // namespace deck
