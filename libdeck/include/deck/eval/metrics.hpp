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
/// Precision (recall) is 1 when there is no detection (no positive) to score.
///
/// \code
///   deck::MetricsAccumulator acc;
///   acc.Add(outcome);                 // one FrameOutcome per frame
///   deck::Metrics m = acc.Compute();  // m.f1, m.latency_ms.p99, ...
/// \endcode
#pragma once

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

struct LatencySummary {
  double median = 0, p95 = 0, p99 = 0, max = 0;  ///< ms
};
/// Percentiles by linear interpolation between order statistics; zeros for no samples.
LatencySummary SummarizeLatency(std::vector<double> samples_ms);

struct Metrics {
  int frames = 0;  ///< scored frames: positives + negatives
  int tp = 0, fp = 0, fn = 0, tn = 0;
  int positives = 0, negatives = 0;
  double precision = 0, recall = 0, f1 = 0;
  double fp_rate_no_target = 0;                                  ///< FP on negatives / negatives
  double center_error_px_median = 0, axis_error_pct_median = 0;  ///< over TPs
  int frames_border_cut = 0, tp_border_cut = 0;
  double recall_border_cut = 0;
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
