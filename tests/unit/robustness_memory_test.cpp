// Bounded memory over a long run: 3000 frames (400 under ASan) (16 synthesized frames re-used)
// through one detector and one tracker; the resident set may not grow after the warm-up. Under
// AddressSanitizer the allocator's quarantine makes RSS meaningless, so the RSS bound is
// checked in the release build only; there LeakSanitizer (at exit) is the check instead.
#include <gtest/gtest.h>

#include <unistd.h>
#include <cstdio>

#include <fstream>
#include <vector>

#include "deck/detector.hpp"
#include "deck/io/image_io.hpp"
#include "deck/track/deck_tracker.hpp"
#include "synth_frames.hpp"

#if defined(__SANITIZE_ADDRESS__)
#define DECK_UNDER_ASAN 1
#elif defined(__has_feature)
#if __has_feature(address_sanitizer)
#define DECK_UNDER_ASAN 1
#endif
#endif

namespace deck {
namespace {

long ResidentKiB() {
  std::ifstream statm("/proc/self/statm");
  long pages = 0, resident = 0;
  statm >> pages >> resident;
  return resident * (sysconf(_SC_PAGESIZE) / 1024);
}

TEST(RobustnessMemory, LongRunKeepsBoundedMemory) {
  const std::vector<cv::Mat> frames = test::SynthFrames(16, 41);
  ASSERT_EQ(frames.size(), 16u);
  DeckDetector detector;
  DeckTracker tracker;
#ifdef DECK_UNDER_ASAN
  const int kFrames = 400, kWarm = 200;  // ~25 ms a frame under ASan; LeakSanitizer checks
#else
  const int kFrames = 3000, kWarm = 200;
#endif
  long rss_warm = 0;
  double t = 0.0;
  int found = 0;
  for (int i = 0; i < kFrames; ++i) {
    const ImageView v = ViewOf(frames[static_cast<size_t>(i) % frames.size()]);
    found += detector.Detect(v).found;
    tracker.Track(v, t += 1.0 / 30.0);
    if (i == kWarm) rss_warm = ResidentKiB();
  }
  const long rss_end = ResidentKiB();
  EXPECT_GT(found, kFrames / 4);
  EXPECT_EQ(tracker.counters().frames, kFrames);
#ifdef DECK_UNDER_ASAN
  // Under ASan the resident size says nothing (shadow memory, quarantine); this build checks
  // the frame loop runs and LeakSanitizer checks for leaks at exit.
  std::printf("RSS grew %ld KiB under ASan (not checked)\n", rss_end - rss_warm);
#else
  // 2 MiB of slack for allocator noise; a 1 KiB leak per frame would add ~2.7 MiB.
  EXPECT_LT(rss_end - rss_warm, 2048) << "RSS grew from " << rss_warm << " KiB to " << rss_end
                                      << " KiB over " << kFrames - kWarm << " frames";
#endif
}

}  // namespace
}  // namespace deck
