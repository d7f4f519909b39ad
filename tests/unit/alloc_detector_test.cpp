// Zero heap allocations per frame in DeckDetector once warmed up (tests/robustness/
// counting_allocator.hpp replaces operator new, and malloc outside ASan, in this executable).
// Warm-up: every frame once, full frame and ROI. Counted: many passes over the same frames.
#include <gtest/gtest.h>

#include "counting_allocator.hpp"
#include "deck/detector.hpp"
#include "deck/io/image_io.hpp"
#include "synth_frames.hpp"

namespace deck {
namespace {

using test::AllocCounter;

RectI RoiAround(const DeckDetection& d, int w, int h) {
  if (!d.found) return RectI{w / 4, h / 4, w / 2, h / 2};
  const int r = static_cast<int>(d.ellipse.a * 1.5) + 16;
  return RectI{static_cast<int>(d.ellipse.cx) - r, static_cast<int>(d.ellipse.cy) - r, 2 * r,
               2 * r};
}

void ExpectNoAllocations(const char* what) {
  EXPECT_EQ(AllocCounter::news(), 0) << what << ": operator new called per frame";
  if (AllocCounter::malloc_counted()) {
    EXPECT_EQ(AllocCounter::mallocs(), 0)
        << what << ": malloc-level allocations per frame (" << AllocCounter::bytes() << " bytes)";
  }
  if (AllocCounter::news() != 0 || (AllocCounter::malloc_counted() && AllocCounter::mallocs()))
    AllocCounter::PrintStacks();
}

TEST(AllocDetector, CounterSeesAllocations) {
  EXPECT_TRUE(AllocCounter::SelfTest()) << "the replaced operator new / malloc is not in effect";
}

TEST(AllocDetector, NoHeapAllocationPerFrameOnceWarm) {
  const std::vector<cv::Mat> frames = test::SynthFrames(12, 11);
  ASSERT_EQ(frames.size(), 12u);
  DeckDetector detector;
  std::vector<RectI> rois;
  int found = 0;
  for (const cv::Mat& f : frames) {  // warm-up
    const DeckDetection d = detector.Detect(ViewOf(f));
    found += d.found ? 1 : 0;
    rois.push_back(RoiAround(d, f.cols, f.rows));
    detector.Detect(ViewOf(f), rois.back());
  }
  ASSERT_GT(found, 3) << "the frames should show the deck, or the test proves little";
  DetectionStats stats;
  AllocCounter::Start();
  for (int pass = 0; pass < 10; ++pass)
    for (size_t i = 0; i < frames.size(); ++i) detector.Detect(ViewOf(frames[i]), &stats);
  AllocCounter::Stop();
  ExpectNoAllocations("Detect(full frame)");

  AllocCounter::Start();
  for (int pass = 0; pass < 10; ++pass)
    for (size_t i = 0; i < frames.size(); ++i) detector.Detect(ViewOf(frames[i]), rois[i], &stats);
  AllocCounter::Stop();
  ExpectNoAllocations("Detect(ROI)");
}

// At 1280x720 the search runs on a box-reduced working image: its buffers, the rebuilt
// stages and the full-frame refits are warm after the first frames too.
TEST(AllocDetector, NoHeapAllocationPerFrameOnceWarmAt1280x720) {
  const std::vector<cv::Mat> frames = test::SynthFrames(8, 12, false, 1280, 720);
  ASSERT_EQ(frames.size(), 8u);
  DeckDetector detector;
  std::vector<RectI> rois;
  int found = 0;
  for (const cv::Mat& f : frames) {  // warm-up
    const DeckDetection d = detector.Detect(ViewOf(f));
    found += d.found ? 1 : 0;
    rois.push_back(RoiAround(d, f.cols, f.rows));
    detector.Detect(ViewOf(f), rois.back());
  }
  ASSERT_GT(found, 2) << "the frames should show the deck, or the test proves little";
  DetectionStats stats;
  AllocCounter::Start();
  for (int pass = 0; pass < 5; ++pass)
    for (size_t i = 0; i < frames.size(); ++i) {
      detector.Detect(ViewOf(frames[i]), &stats);
      detector.Detect(ViewOf(frames[i]), rois[i], &stats);
    }
  AllocCounter::Stop();
  ExpectNoAllocations("Detect(1280x720, full frame and ROI)");
}

}  // namespace
}  // namespace deck
