// deck/io/results.hpp: the one definition of the run/eval CSV columns and JSON keys.
#include "deck/io/results.hpp"

#include <gtest/gtest.h>

namespace deck {
namespace {

TEST(Results, RunColumnsKeepTheDocumentedOrderAndEveryRecordHasThem) {
  const std::vector<std::string> expected = {
      "file", "found", "cx", "cy", "width", "height", "angle_deg", "confidence", "ms", "error",
      "sequence", "frame", "t_s", "track_status", "error_message",
      // with a camera (issue 16): the stamp of a bag message, the ring in undistorted px, the
      // deck in metres
      "stamp_ns", "cx_undist", "cy_undist", "width_undist", "height_undist", "angle_deg_undist",
      "x_m", "y_m", "z_m", "normal_x", "normal_y", "normal_z", "position_std_m", "pose_ambiguity",
      // the ring completed from the planar pattern fit (issue 13)
      "completed_from_pattern"};
  EXPECT_EQ(RunColumns(), expected);
  RunRecord r;
  r.found = true;
  r.error = FrameError::kCorrupt;
  r.track_status = "detected";
  EXPECT_EQ(FieldNames(RunFields(r)), RunColumns());
  EXPECT_EQ(CsvHeader(RunColumns()),
            "file,found,cx,cy,width,height,angle_deg,confidence,ms,error,sequence,frame,t_s,"
            "track_status,error_message,stamp_ns,cx_undist,cy_undist,width_undist,height_undist,"
            "angle_deg_undist,x_m,y_m,z_m,normal_x,normal_y,normal_z,position_std_m,"
            "pose_ambiguity,completed_from_pattern\n");
}

TEST(Results, RunRowsLeaveMissingValuesEmptyAndQuoteText) {
  RunRecord r;
  r.file = "a/b.jpg";
  r.sequence = "b";
  r.error = FrameError::kUnreadable;
  r.error_message = "a/b.jpg: not a readable image (truncated, or \"not\" an image)";
  EXPECT_EQ(CsvRow(RunFields(r)),
            "a/b.jpg,0,,,,,,,,unreadable,b,0,,,\"a/b.jpg: not a readable image (truncated, or "
            "\"\"not\"\" an image)\",,,,,,,,,,,,,,,0\n");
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
            ",,,,,,,,,,,,,,,0\n");
}

TEST(Results, MetricColumnsCarryTheUndistortedEllipseAndTheDeckInMetres) {
  RunRecord r;
  r.file = "bag.mcap:/cam#4";
  r.found = true;
  r.metric.stamp_ns = 1700000000033333333LL;
  r.metric.undistorted = true;
  r.metric.ellipse_undistorted = AnnotatedEllipse{100.5, 50.25, 60, 40, 10};
  r.metric.pose = true;
  r.metric.p_cam_deck_m = {0.12345, -0.5, 4.25};
  r.metric.n_cam_deck = {0.0, 0.6, -0.8};
  r.metric.position_std_m = 0.0125;
  r.metric.pose_ambiguity = "cross";
  const std::string row = CsvRow(RunFields(r));
  EXPECT_NE(row.find(",1700000000033333333,100.500,50.250,60.000,40.000,10.000,0.1235,-0.5000,"
                     "4.2500,0.0000,0.6000,-0.8000,0.0125,cross,0\n"),
            std::string::npos)
      << row;
  // The undistorted ellipse alone (a detection whose pose failed): no metres.
  r.metric.pose = false;
  const FieldList f = RunFields(r);
  for (const Field& x : f) {
    if (x.name == "x_m" || x.name == "pose_ambiguity" || x.name == "position_std_m") {
      EXPECT_TRUE(std::holds_alternative<std::monostate>(x.value)) << x.name;
    }
  }
  // eval has the same block at its end.
  const std::vector<std::string>& e = EvalColumns();
  const std::vector<std::string>& c = RunColumns();
  ASSERT_GE(e.size(), 14u);
  EXPECT_EQ(std::vector<std::string>(e.end() - 14, e.end()),
            std::vector<std::string>(c.end() - 14, c.end()));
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
