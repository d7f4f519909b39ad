#include "deck/eval/metrics.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>

namespace deck {

OutcomeKind Classify(const FrameOutcome& o) {
  if (o.failed) return OutcomeKind::kUnscored;
  switch (o.truth) {
    case Truth::kPositive:
      if (!o.detected) return OutcomeKind::kFN;
      return o.match.match ? OutcomeKind::kTP : OutcomeKind::kFPandFN;
    case Truth::kNegative:
      return o.detected ? OutcomeKind::kFP : OutcomeKind::kTN;
    case Truth::kUnannotated:
      return OutcomeKind::kUnannotated;
    case Truth::kNone:
      break;
  }
  return OutcomeKind::kUnscored;
}

const char* ToString(OutcomeKind k) {
  switch (k) {
    case OutcomeKind::kTP:
      return "TP";
    case OutcomeKind::kFN:
      return "FN";
    case OutcomeKind::kFPandFN:
      return "FP+FN";
    case OutcomeKind::kFP:
      return "FP";
    case OutcomeKind::kTN:
      return "TN";
    case OutcomeKind::kUnannotated:
      return "unannotated";
    case OutcomeKind::kUnscored:
      return "unscored";
  }
  return "?";
}

std::string ExplainOutcome(const FrameOutcome& o) {
  switch (Classify(o)) {
    case OutcomeKind::kFN:
      return "not found";
    case OutcomeKind::kFP:
      return "a deck reported on a frame without one";
    case OutcomeKind::kFPandFN:
      return ExplainMismatch(o.match);
    default:
      return "";
  }
}

namespace {
double Quantile(const std::vector<double>& sorted, double q) {
  if (sorted.empty()) return 0.0;
  const double pos = q * static_cast<double>(sorted.size() - 1);
  const size_t lo = static_cast<size_t>(std::floor(pos));
  const size_t hi = std::min(lo + 1, sorted.size() - 1);
  const double f = pos - static_cast<double>(lo);
  return sorted[lo] * (1.0 - f) + sorted[hi] * f;
}
OptionalRatio Median(std::vector<double> v) {
  if (v.empty()) return std::nullopt;
  std::sort(v.begin(), v.end());
  return Quantile(v, 0.5);
}
OptionalRatio Ratio(int num, int den) {
  if (den <= 0) return std::nullopt;
  return static_cast<double>(num) / den;
}
}  // namespace

std::string FormatRatio(const OptionalRatio& v, int digits) {
  if (!v) return "n/a";
  char buf[64];
  std::snprintf(buf, sizeof(buf), "%.*f", digits, *v);
  return buf;
}

LatencySummary SummarizeLatency(std::vector<double> s) {
  LatencySummary l;
  if (s.empty()) return l;
  std::sort(s.begin(), s.end());
  l.median = Quantile(s, 0.5);
  l.p95 = Quantile(s, 0.95);
  l.p99 = Quantile(s, 0.99);
  l.max = s.back();
  l.samples = static_cast<int>(s.size());
  return l;
}

void MetricsAccumulator::Merge(const MetricsAccumulator& other) {
  outcomes_.insert(outcomes_.end(), other.outcomes_.begin(), other.outcomes_.end());
}

Metrics MetricsAccumulator::Compute() const {
  Metrics m;
  std::vector<double> center_err, axis_err, latency;
  int fp_negatives = 0;
  for (const FrameOutcome& o : outcomes_) {
    if (o.failed) {
      ++m.frames_failed;
      continue;
    }
    latency.push_back(o.latency_ms);
    const OutcomeKind k = Classify(o);
    switch (k) {
      case OutcomeKind::kTP:
        ++m.tp;
        center_err.push_back(o.match.center_error_px);
        axis_err.push_back(o.match.axis_error_pct);
        break;
      case OutcomeKind::kFN:
        ++m.fn;
        break;
      case OutcomeKind::kFPandFN:
        ++m.fp;
        ++m.fn;
        break;
      case OutcomeKind::kFP:
        ++m.fp;
        ++fp_negatives;
        break;
      case OutcomeKind::kTN:
        ++m.tn;
        break;
      case OutcomeKind::kUnannotated:
        ++m.frames_unannotated;
        if (o.detected) ++m.detected_unannotated;
        break;
      case OutcomeKind::kUnscored:
        break;
    }
    if (o.truth == Truth::kPositive) {
      ++m.positives;
      if (o.border_cut) {
        ++m.frames_border_cut;
        if (k == OutcomeKind::kTP) ++m.tp_border_cut;
      }
    } else if (o.truth == Truth::kNegative) {
      ++m.negatives;
    }
  }
  m.frames = m.positives + m.negatives;
  // Nothing to score is "no value", never a perfect 1 (see the header).
  m.precision = Ratio(m.tp, m.tp + m.fp);
  m.recall = Ratio(m.tp, m.tp + m.fn);
  m.f1 = Ratio(2 * m.tp, 2 * m.tp + m.fp + m.fn);
  m.fp_rate_no_target = Ratio(fp_negatives, m.negatives);
  m.recall_border_cut = Ratio(m.tp_border_cut, m.frames_border_cut);
  m.center_error_px_median = Median(center_err);
  m.axis_error_pct_median = Median(axis_err);
  m.latency_ms = SummarizeLatency(latency);
  return m;
}

}  // namespace deck
