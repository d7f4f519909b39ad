// deck/io/results.hpp: the one definition of the run/eval CSV columns and JSON keys.
#include "deck/io/results.hpp"

#include <gtest/gtest.h>

namespace deck {
namespace {

TEST(Results, RunColumnsKeepTheDocumentedOrderAndEveryRecordHasThem) {
  const std::vector<std::string> expected = {
      "file", "found", "cx",       "cy",    "width", "height",       "angle_deg",    "confidence",
      "ms",   "error", "sequence", "frame", "t_s",   "track_status", "error_message"};
  EXPECT_EQ(RunColumns(), expected);
  RunRecord r;
  r.found = true;
  r.error = FrameError::kCorrupt;
  r.track_status = "detected";
  EXPECT_EQ(FieldNames(RunFields(r)), RunColumns());
  EXPECT_EQ(CsvHeader(RunColumns()),
            "file,found,cx,cy,width,height,angle_deg,confidence,ms,error,sequence,frame,t_s,"
            "track_status,error_message\n");
}

TEST(Results, RunRowsLeaveMissingValuesEmptyAndQuoteText) {
  RunRecord r;
  r.file = "a/b.jpg";
  r.sequence = "b";
  r.error = FrameError::kUnreadable;
  r.error_message = "a/b.jpg: not a readable image (truncated, or \"not\" an image)";
  EXPECT_EQ(CsvRow(RunFields(r)),
            "a/b.jpg,0,,,,,,,,unreadable,b,0,,,\"a/b.jpg: not a readable image (truncated, or "
            "\"\"not\"\" an image)\"\n");
  RunRecord d;
  d.file = "v.avi#3";
  d.found = true;
  d.ellipse = AnnotatedEllipse{10.25, 20.5, 30, 40, 12.5};
  d.confidence = 0.9;
  d.ms = 1.5;
  d.sequence = "v.avi";
  d.frame = 3;
  d.t_s = 0.1;
  d.error = FrameError::kTruncated;
  EXPECT_EQ(CsvRow(RunFields(d)),
            "v.avi#3,1,10.250,20.500,30.000,40.000,12.500,0.900,1.500,truncated,v.avi,3,0.1000,,"
            "\n");
}

TEST(Results, MetricsWithoutValuesAreNullNotOne) {
  const Metrics none = MetricsAccumulator().Compute();
  const FieldList f = MetricsFields(none);
  int nulls = 0;
  for (const Field& x : f) {
    if (x.name == "f1" || x.name == "precision" || x.name == "recall" ||
        x.name == "recall_border_cut" || x.name == "latency_ms.median") {
      EXPECT_TRUE(std::holds_alternative<std::monostate>(x.value)) << x.name;
      ++nulls;
    }
  }
  EXPECT_EQ(nulls, 5);
}

TEST(Results, EvalColumnsAppendTheNewOnesAfterTheOldOnes) {
  const std::vector<std::string>& c = EvalColumns();
  const std::vector<std::string> old = {
      "sequence",   "file",    "truth",           "border_cut",     "found",
      "cx",         "cy",      "width",           "height",         "angle_deg",
      "confidence", "outcome", "center_error_px", "axis_error_pct", "ms"};
  ASSERT_GE(c.size(), old.size());
  EXPECT_EQ(std::vector<std::string>(c.begin(), c.begin() + old.size()), old);
  EvalRecord r;
  r.outcome = OutcomeKind::kFN;
  r.reason = "not found";
  EXPECT_EQ(FieldNames(EvalFields(r)), c);
}

TEST(Results, RunSummaryCountsEachErrorKind) {
  RunSummary s;
  RunRecord r;
  s.Add(r, 0);
  r.error = FrameError::kCorrupt;
  s.Add(r, 2);
  r.error = FrameError::kUnreadable;
  s.Add(r, 0);
  EXPECT_EQ(s.frames, 3);
  EXPECT_EQ(s.corrupt, 1);
  EXPECT_EQ(s.unreadable, 1);
  EXPECT_EQ(s.decoder_warnings, 2);
  EXPECT_EQ(s.usable(), 2);
}

}  // namespace
}  // namespace deck
