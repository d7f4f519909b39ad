/// \file
/// \brief Detection metrics over frames: counts, F1, errors on matches and latency.
///
/// Counting, one detection per frame:
/// - positive frame: a matching detection is a TP; no detection is a FN; a detection that
///   does not match is both a FP and a FN;
/// - negative frame (HasTarget=0): a detection is a FP, none is a TN;
/// - never-annotated frame: counted apart (`frames_unannotated`, `detected_unannotated`);
/// - border-cut: a positive frame whose truth ellipse is not wholly inside the image;
///   `recall_border_cut` is the TP share of those frames.
///
/// A ratio whose denominator is zero has no value (`std::nullopt`; `null` in JSON, "n/a" in
/// tables, `None` in Python), never a made-up 0 or 1: precision without detections, recall
/// without positive frames, F1 without TP, FP and FN (nothing scored, or only negatives all
/// correct), the false-positive rate without negatives, border-cut recall without border-cut
/// frames, and the error medians without a TP. `f1 >= x` is false when there is no F1.
///
/// \code
///   deck::MetricsAccumulator acc;
///   acc.Add(outcome);                 // one FrameOutcome per frame
///   deck::Metrics m = acc.Compute();  // m.f1, m.latency_ms.p99, ...
/// \endcode
#pragma once

#include <optional>
#include <string>
#include <vector>

#include "deck/core/ellipse.hpp"
#include "deck/eval/matching.hpp"
#include "deck/io/dataset.hpp"

namespace deck {

/// What happened on one frame.
struct FrameOutcome {
  Truth truth = Truth::kNone;
  bool border_cut = false;  ///< positive frame whose truth leaves the image
  bool detected = false;
  MatchResult match;        ///< valid when truth == kPositive and detected
  double latency_ms = 0.0;  ///< time of the detection call
  bool failed = false;      ///< the frame could not be read: counted apart, not scored
};

/// Classification of one outcome.
enum class OutcomeKind { kTP, kFN, kFPandFN, kFP, kTN, kUnannotated, kUnscored };
OutcomeKind Classify(const FrameOutcome& o);
const char* ToString(OutcomeKind k);
/// Why a frame was scored wrong, in words: "not found" (FN), "a deck reported on a frame
/// without one" (FP), the mismatch (FP+FN, see `ExplainMismatch`); empty otherwise.
std::string ExplainOutcome(const FrameOutcome& o);

struct LatencySummary {
  double median = 0, p95 = 0, p99 = 0, max = 0;  ///< ms
  int samples = 0;                               ///< frames timed (0: the figures are n/a)
};
/// Percentiles by linear interpolation between order statistics; zeros for no samples.
LatencySummary SummarizeLatency(std::vector<double> samples_ms);

/// A figure that may have no value (see the file comment).
using OptionalRatio = std::optional<double>;
/// "n/a" without a value, else the value with `digits` decimals.
std::string FormatRatio(const OptionalRatio& v, int digits = 3);

struct Metrics {
  int frames = 0;  ///< scored frames: positives + negatives
  int tp = 0, fp = 0, fn = 0, tn = 0;
  int positives = 0, negatives = 0;
  OptionalRatio precision, recall, f1;  ///< tp/(tp+fp), tp/(tp+fn), 2tp/(2tp+fp+fn)
  OptionalRatio fp_rate_no_target;      ///< FP on negatives / negatives
  OptionalRatio center_error_px_median, axis_error_pct_median;  ///< over TPs
  int frames_border_cut = 0, tp_border_cut = 0;
  OptionalRatio recall_border_cut;  ///< tp_border_cut / frames_border_cut
  int frames_unannotated = 0, detected_unannotated = 0;
  int frames_failed = 0;  ///< frames that could not be read
  LatencySummary latency_ms;
};

class MetricsAccumulator {
 public:
  void Add(const FrameOutcome& o) { outcomes_.push_back(o); }
  void Merge(const MetricsAccumulator& other);
  Metrics Compute() const;
  const std::vector<FrameOutcome>& outcomes() const { return outcomes_; }

 private:
  std::vector<FrameOutcome> outcomes_;
};

}  // namespace deck
