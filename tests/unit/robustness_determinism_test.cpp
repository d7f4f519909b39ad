// Determinism: the same frames give bit-identical detections and tracks, whatever detector
// instance runs them, in whatever order, and whatever frames came before (no state leaks from
// one frame into the next detection). The across-`--jobs` check of deckbench is in
// tests/robustness/deckbench_robustness.sh.
#include <gtest/gtest.h>

#include <cstring>
#include <vector>

#include "deck/detector.hpp"
#include "deck/io/image_io.hpp"
#include "deck/track/deck_tracker.hpp"
#include "synth_frames.hpp"

namespace deck {
namespace {

bool SameBits(double a, double b) { return std::memcmp(&a, &b, sizeof a) == 0; }

::testing::AssertionResult Identical(const DeckDetection& a, const DeckDetection& b) {
  if (a.found != b.found) return ::testing::AssertionFailure() << "found differs";
  if (!a.found) return ::testing::AssertionSuccess();
  const double va[] = {a.ellipse.cx,        a.ellipse.cy, a.ellipse.a, a.ellipse.b,
                       a.ellipse.theta_rad, a.confidence, a.support};
  const double vb[] = {b.ellipse.cx,        b.ellipse.cy, b.ellipse.a, b.ellipse.b,
                       b.ellipse.theta_rad, b.confidence, b.support};
  for (int i = 0; i < 7; ++i)
    if (!SameBits(va[i], vb[i]))
      return ::testing::AssertionFailure() << "field " << i << ": " << va[i] << " vs " << vb[i];
  if (a.border_cut != b.border_cut) return ::testing::AssertionFailure() << "border_cut";
  return ::testing::AssertionSuccess();
}

TEST(RobustnessDeterminism, DetectionsAreBitIdenticalAcrossInstancesAndOrder) {
  const std::vector<cv::Mat> frames = test::SynthFrames(16, 31);
  ASSERT_EQ(frames.size(), 16u);
  DeckDetector first;
  std::vector<DeckDetection> ref;
  int found = 0;
  for (const cv::Mat& f : frames) {
    ref.push_back(first.Detect(ViewOf(f)));
    found += ref.back().found;
  }
  ASSERT_GT(found, 4);
  // Another instance, frames in reverse order, each preceded by a different frame size.
  DeckDetector second;
  const cv::Mat small(120, 200, CV_8UC1, cv::Scalar(60));
  for (size_t k = frames.size(); k-- > 0;) {
    second.Detect(ViewOf(small));
    EXPECT_TRUE(Identical(ref[k], second.Detect(ViewOf(frames[k])))) << "frame " << k;
  }
  // The first instance again, a second pass: no drift from its own history.
  for (size_t k = 0; k < frames.size(); ++k)
    EXPECT_TRUE(Identical(ref[k], first.Detect(ViewOf(frames[k])))) << "frame " << k;
}

TEST(RobustnessDeterminism, TracksAreBitIdenticalAcrossRuns) {
  const std::vector<cv::Mat> frames = test::SynthFrames(30, 5, /*close_range=*/true);
  ASSERT_EQ(frames.size(), 30u);
  std::vector<TrackedDeck> a, b;
  for (auto* out : {&a, &b}) {
    DeckTracker tracker;
    for (size_t i = 0; i < frames.size(); ++i)
      out->push_back(tracker.Track(ViewOf(frames[i]), static_cast<double>(i) / 30.0));
  }
  for (size_t i = 0; i < frames.size(); ++i) {
    EXPECT_EQ(a[i].status, b[i].status) << "frame " << i;
    EXPECT_TRUE(
        SameBits(a[i].ellipse.cx, b[i].ellipse.cx) && SameBits(a[i].ellipse.cy, b[i].ellipse.cy) &&
        SameBits(a[i].ellipse.a, b[i].ellipse.a) && SameBits(a[i].ellipse.b, b[i].ellipse.b) &&
        SameBits(a[i].ellipse.theta_rad, b[i].ellipse.theta_rad))
        << "frame " << i;
    EXPECT_TRUE(SameBits(a[i].innovation_mahalanobis_sq, b[i].innovation_mahalanobis_sq))
        << "frame " << i;
    EXPECT_TRUE(Identical(a[i].detection, b[i].detection)) << "frame " << i;
  }
}

}  // namespace
}  // namespace deck
