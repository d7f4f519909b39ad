// DeckDetector at other resolutions: the same synthesized frames (exact truth) resized by
// deck::ResizeFrame (ImageMagick's filters) to x0.5 .. x3 give the same decks, scaled; the
// working factor follows the size; size-like params keep their meaning (min_semi_axis_px is
// px of the reference frame); the box reduction maps pixel centres exactly.
#include <gtest/gtest.h>

#include <cmath>
#include <vector>

#include "deck/detector.hpp"
#include "deck/eval/matching.hpp"
#include "deck/io/image_io.hpp"
#include "deck/io/resize.hpp"
#include "deck/synth/synthesizer.hpp"
#include "internal/image_reduce.hpp"

namespace deck {
namespace {

TEST(DetectorResolution, WorkingFactorFollowsTheFrameSize) {
  const DeckDetectorParams p;
  EXPECT_EQ(p.ScaleFor(640, 360).factor, 1);
  EXPECT_EQ(p.ScaleFor(320, 180).factor, 1);
  EXPECT_DOUBLE_EQ(p.ScaleFor(320, 180).working_scale, 0.5);
  EXPECT_EQ(p.ScaleFor(1280, 720).factor, 2);
  EXPECT_EQ(p.ScaleFor(1920, 1080).factor, 3);
  EXPECT_DOUBLE_EQ(p.ScaleFor(1920, 1080).working_scale, 1.0);
  EXPECT_EQ(p.ScaleFor(1024, 768).factor, 2);  // 1.6 -> 2, working scale 0.8
  EXPECT_NEAR(p.ScaleFor(1024, 768).working_scale, 0.8, 1e-12);
}

TEST(DetectorResolution, BoxReduceAveragesBlocksAndMapsCentres) {
  cv::Mat im(9, 12, CV_8UC1);
  for (int y = 0; y < im.rows; ++y)
    for (int x = 0; x < im.cols; ++x)
      im.at<std::uint8_t>(y, x) = static_cast<std::uint8_t>(10 * x + y);
  internal::ReduceBuffers buf;
  const RectI roi{0, 0, 12, 9};
  const ImageView r = internal::BoxReduce(ViewOf(im), roi, 3, &buf);
  ASSERT_EQ(r.width, 4);
  ASSERT_EQ(r.height, 3);
  // Block (1, 2): x 3..5, y 6..8: mean 10 * 4 + 7 = 47.
  EXPECT_EQ(r.at(1, 2), 47);
  const internal::ReducedFrame f = internal::ReducedFrame::Of(roi, 3);
  const Ellipse e = f.ToFull(Ellipse{1, 2, 1, 1, 0});
  EXPECT_DOUBLE_EQ(e.cx, 4.0);  // centre of pixels 3..5
  EXPECT_DOUBLE_EQ(e.cy, 7.0);
}

// Synthesized views at 640x360 with exact truth, then each resized.
struct Frame {
  cv::Mat image;
  AnnotatedEllipse truth;
};
std::vector<Frame> Views(int n, std::uint64_t seed) {
  synth::SynthParams p;
  p.seed = seed;
  p.frames = n;
  p.negative_probability = 0.0;
  p.border_cut_probability = 0.2;
  p.min_ring_radius_px = 14.0;
  synth::Synthesizer s(p);
  synth::SynthFrame f;
  std::vector<Frame> out;
  for (int i = 0; i < n; ++i)
    if (s.Render(i, &f) && f.truth.annotated) out.push_back({f.image.clone(), f.truth.annotation});
  return out;
}

TEST(DetectorResolution, SameDecksFromHalfToThreeTimesTheSize) {
  const std::vector<Frame> frames = Views(40, 4242);
  ASSERT_GT(frames.size(), 30u);
  DeckDetector det;
  const double factors[] = {1.0, 2.0, 3.0, 0.5};
  int matched[4] = {0, 0, 0, 0};
  double err_sum[4] = {0, 0, 0, 0};
  int both = 0;
  for (const Frame& f : frames) {
    DeckDetection d[4];
    bool m[4];
    for (int k = 0; k < 4; ++k) {
      cv::Mat im;
      ResizeFrame(f.image, factors[k], &im);
      DetectionStats st;
      d[k] = det.Detect(ViewOf(im), &st);
      EXPECT_EQ(st.working_factor, factors[k] >= 1.5 ? static_cast<int>(factors[k]) : 1);
      const AnnotatedEllipse t =
          ScaleAnnotation(f.truth, f.image.cols, f.image.rows, im.cols, im.rows);
      const MatchResult r =
          d[k].found ? MatchEllipses(ToAnnotation(d[k].ellipse), t) : MatchResult();
      m[k] = d[k].found && r.match;
      matched[k] += m[k];
      if (m[k]) err_sum[k] += r.center_error_px / factors[k];
    }
    both += m[0] && m[2];
  }
  const int n = static_cast<int>(frames.size());
  // Measured (seed 4242, 40 frames): see the printout; x2 and x3 within two frames of x1.
  std::printf(
      "matched x1 %d, x2 %d, x3 %d, x0.5 %d of %d; mean centre error in x1 px: %.3f %.3f %.3f "
      "%.3f\n",
      matched[0], matched[1], matched[2], matched[3], n, err_sum[0] / std::max(1, matched[0]),
      err_sum[1] / std::max(1, matched[1]), err_sum[2] / std::max(1, matched[2]),
      err_sum[3] / std::max(1, matched[3]));
  EXPECT_GE(matched[0], n - 4);
  EXPECT_GE(matched[1], matched[0] - 2);
  EXPECT_GE(matched[2], matched[0] - 2);
  EXPECT_GE(matched[3], n / 2);
  // Accuracy scales with the resolution: in reference px, x3 is no worse than x1 (plus 25%).
  EXPECT_LT(err_sum[2] / std::max(1, matched[2]),
            1.25 * err_sum[0] / std::max(1, matched[0]) + 0.05);
  EXPECT_GT(both, n / 2);
}

TEST(DetectorResolution, MinSemiAxisIsInReferencePixels) {
  // min_semi_axis_px = 20 (reference px) means 20 px at 640x360 and 60 px at 1920x1080: no
  // reported deck is smaller, at either size, and decks above it are found at both.
  const std::vector<Frame> frames = Views(60, 99);
  DeckDetectorParams p;
  p.min_semi_axis_px = 20.0;
  DeckDetector det(p);
  int above = 0, found[2] = {0, 0};
  for (const Frame& f : frames) {
    const double bmin = 0.5 * std::min(f.truth.width, f.truth.height);
    const bool big = bmin > 26.0;
    above += big;
    for (int i = 0; i < 2; ++i) {
      const double k = i == 0 ? 1.0 : 3.0;
      cv::Mat im;
      ResizeFrame(f.image, k, &im);
      const DeckDetection d = det.Detect(ViewOf(im));
      if (!d.found) continue;
      // Refits after the size check may move an axis a little.
      EXPECT_GE(std::min(d.ellipse.a, d.ellipse.b), 0.9 * 20.0 * k) << "x" << k;
      found[i] += big;
    }
  }
  ASSERT_GT(above, 10);
  EXPECT_GE(found[0], above - 3);
  EXPECT_GE(found[1], above - 3);
}

}  // namespace
}  // namespace deck
