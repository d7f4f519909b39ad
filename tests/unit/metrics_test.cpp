#include "deck/eval/metrics.hpp"

#include <gtest/gtest.h>

namespace deck {
namespace {

FrameOutcome Pos(bool detected, bool match, bool border = false) {
  FrameOutcome o;
  o.truth = Truth::kPositive;
  o.detected = detected;
  o.match.match = match;
  o.match.center_error_px = 1.0;
  o.match.axis_error_pct = 2.0;
  o.border_cut = border;
  return o;
}
FrameOutcome Neg(bool detected) {
  FrameOutcome o;
  o.truth = Truth::kNegative;
  o.detected = detected;
  return o;
}

TEST(Metrics, CountsFollowTheDocumentedRule) {
  MetricsAccumulator acc;
  acc.Add(Pos(true, true));
  acc.Add(Pos(true, true, true));
  acc.Add(Pos(false, false, true));
  acc.Add(Pos(true, false));  // wrong ellipse: FP and FN
  acc.Add(Neg(false));
  acc.Add(Neg(true));
  FrameOutcome un;
  un.truth = Truth::kUnannotated;
  un.detected = true;
  acc.Add(un);
  FrameOutcome failed = Pos(false, false);
  failed.failed = true;
  acc.Add(failed);
  const Metrics m = acc.Compute();
  EXPECT_EQ(m.frames, 6);
  EXPECT_EQ(m.tp, 2);
  EXPECT_EQ(m.fp, 2);
  EXPECT_EQ(m.fn, 2);
  EXPECT_EQ(m.tn, 1);
  EXPECT_EQ(m.precision, 0.5);
  EXPECT_EQ(m.recall, 0.5);
  EXPECT_EQ(m.f1, 0.5);
  EXPECT_EQ(m.fp_rate_no_target, 0.5);
  EXPECT_EQ(m.frames_border_cut, 2);
  EXPECT_EQ(m.recall_border_cut, 0.5);
  EXPECT_EQ(m.frames_unannotated, 1);
  EXPECT_EQ(m.detected_unannotated, 1);
  EXPECT_EQ(m.frames_failed, 1);
  EXPECT_EQ(m.center_error_px_median, 1.0);
  EXPECT_EQ(m.latency_ms.samples, 7);
}

// Nothing to score is no value, never a perfect 1.0 (issue #12: `eval` printed 1.000 over 0
// frames and passed --min-f1 0.99).
TEST(Metrics, NoScoredFrameGivesNoRatioAtAll) {
  MetricsAccumulator acc;
  FrameOutcome un;
  un.truth = Truth::kNone;  // a sequence without annotations
  acc.Add(un);
  const Metrics m = acc.Compute();
  EXPECT_EQ(m.frames, 0);
  for (const OptionalRatio& r :
       {m.precision, m.recall, m.f1, m.fp_rate_no_target, m.recall_border_cut,
        m.center_error_px_median, m.axis_error_pct_median})
    EXPECT_FALSE(r.has_value());
  EXPECT_FALSE(m.f1 >= 0.5) << "a missing F1 must not pass a threshold";
  EXPECT_EQ(FormatRatio(m.f1), "n/a");
  EXPECT_EQ(MetricsAccumulator().Compute().latency_ms.samples, 0);
}

TEST(Metrics, OnlyCorrectNegativesHaveAFalsePositiveRateButNoF1) {
  MetricsAccumulator acc;
  acc.Add(Neg(false));
  const Metrics m = acc.Compute();
  EXPECT_FALSE(m.precision.has_value());
  EXPECT_FALSE(m.recall.has_value());
  EXPECT_FALSE(m.f1.has_value());
  EXPECT_EQ(m.fp_rate_no_target, 0.0);
}

TEST(Metrics, BorderCutRecallWithoutBorderCutFramesHasNoValue) {
  MetricsAccumulator acc;
  acc.Add(Pos(true, true));
  const Metrics m = acc.Compute();
  EXPECT_EQ(m.frames_border_cut, 0);
  EXPECT_FALSE(m.recall_border_cut.has_value());
  EXPECT_FALSE(m.fp_rate_no_target.has_value());  // no negative frame
  EXPECT_EQ(m.f1, 1.0);
  EXPECT_EQ(FormatRatio(m.recall_border_cut, 2), "n/a");
  EXPECT_EQ(FormatRatio(m.f1, 2), "1.00");
}

TEST(Metrics, NoDetectionsOnPositivesGivesZeroF1) {
  MetricsAccumulator acc;
  acc.Add(Pos(false, false));
  const Metrics m = acc.Compute();
  EXPECT_EQ(m.f1, 0.0);
  EXPECT_EQ(m.recall, 0.0);
  EXPECT_FALSE(m.precision.has_value());  // nothing detected
}

TEST(Metrics, WrongFramesAreExplainedInWords) {
  EXPECT_EQ(ExplainOutcome(Pos(false, false)), "not found");
  EXPECT_EQ(ExplainOutcome(Neg(true)), "a deck reported on a frame without one");
  EXPECT_EQ(ExplainOutcome(Pos(true, true)), "");
  const AnnotatedEllipse truth{100, 100, 40, 50, 0};
  FrameOutcome o = Pos(true, false);
  o.match = MatchEllipses(AnnotatedEllipse{110, 100, 40, 50, 0}, truth);
  EXPECT_EQ(ExplainOutcome(o), "centre off by 10.0 px (allowed 4.0)");
  o.match = MatchEllipses(AnnotatedEllipse{100, 100, 40, 60, 0}, truth);
  EXPECT_EQ(ExplainOutcome(o), "height off by 20% (allowed 10%)");
}

TEST(Metrics, LatencyPercentilesInterpolate) {
  std::vector<double> v;
  for (int i = 1; i <= 101; ++i) v.push_back(i);
  const LatencySummary l = SummarizeLatency(v);
  EXPECT_DOUBLE_EQ(l.median, 51);
  EXPECT_DOUBLE_EQ(l.p95, 96);
  EXPECT_DOUBLE_EQ(l.p99, 100);
  EXPECT_DOUBLE_EQ(l.max, 101);
  EXPECT_DOUBLE_EQ(SummarizeLatency({}).median, 0);
}

}  // namespace
}  // namespace deck
