// Zero heap allocations per frame in DeckTracker (default params: own DeckDetector, no refiner)
// once warmed up, on a smooth close-range descent and on jumpy independent views (losses,
// coasting, re-acquisition). See tests/robustness/counting_allocator.hpp.
#include <gtest/gtest.h>

#include "counting_allocator.hpp"
#include "deck/io/image_io.hpp"
#include "deck/track/deck_tracker.hpp"
#include "synth_frames.hpp"

namespace deck {
namespace {

using test::AllocCounter;

void CountOverFrames(const std::vector<cv::Mat>& frames, const char* what) {
  DeckTracker tracker;
  double t = 0.0;
  int tracked = 0;
  for (int pass = 0; pass < 2; ++pass)  // warm-up: every frame, twice
    for (const cv::Mat& f : frames) {
      tracked += tracker.Track(ViewOf(f), t += 1.0 / 30.0).status != TrackStatus::kLost;
    }
  ASSERT_GT(tracked, 5) << what << ": the tracker should hold the deck on these frames";
  AllocCounter::Start();
  for (int pass = 0; pass < 5; ++pass)
    for (const cv::Mat& f : frames) tracker.Track(ViewOf(f), t += 1.0 / 30.0);
  AllocCounter::Stop();
  EXPECT_EQ(AllocCounter::news(), 0) << what << ": operator new called per frame";
  if (AllocCounter::malloc_counted()) {
    EXPECT_EQ(AllocCounter::mallocs(), 0)
        << what << ": malloc-level allocations per frame (" << AllocCounter::bytes() << " bytes)";
  }
  if (AllocCounter::news() != 0 || (AllocCounter::malloc_counted() && AllocCounter::mallocs()))
    AllocCounter::PrintStacks();
}

TEST(AllocTracker, CounterSeesAllocations) {
  EXPECT_TRUE(AllocCounter::SelfTest()) << "the replaced operator new / malloc is not in effect";
}

TEST(AllocTracker, NoHeapAllocationPerFrameOnSmoothDescent) {
  CountOverFrames(test::SynthFrames(24, 5, /*close_range=*/true), "close-range descent");
}

TEST(AllocTracker, NoHeapAllocationPerFrameOnJumpyViews) {
  CountOverFrames(test::SynthFrames(16, 9), "independent views");
}

}  // namespace
}  // namespace deck
