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
  EXPECT_DOUBLE_EQ(m.precision, 0.5);
  EXPECT_DOUBLE_EQ(m.recall, 0.5);
  EXPECT_DOUBLE_EQ(m.f1, 0.5);
  EXPECT_DOUBLE_EQ(m.fp_rate_no_target, 0.5);
  EXPECT_EQ(m.frames_border_cut, 2);
  EXPECT_DOUBLE_EQ(m.recall_border_cut, 0.5);
  EXPECT_EQ(m.frames_unannotated, 1);
  EXPECT_EQ(m.detected_unannotated, 1);
  EXPECT_EQ(m.frames_failed, 1);
  EXPECT_DOUBLE_EQ(m.center_error_px_median, 1.0);
}

TEST(Metrics, EmptySequenceHasNothingWrong) {
  MetricsAccumulator acc;
  acc.Add(Neg(false));
  const Metrics m = acc.Compute();
  EXPECT_DOUBLE_EQ(m.precision, 1.0);
  EXPECT_DOUBLE_EQ(m.recall, 1.0);
  EXPECT_DOUBLE_EQ(m.f1, 1.0);
}

TEST(Metrics, NoDetectionsOnPositivesGivesZeroF1) {
  MetricsAccumulator acc;
  acc.Add(Pos(false, false));
  EXPECT_DOUBLE_EQ(acc.Compute().f1, 0.0);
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
