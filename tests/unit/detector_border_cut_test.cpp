// Regression floor of DeckDetector's accuracy on decks cut by the image border, on synthesized
// frames with exact truth (deck::synth::Synthesizer: every positive border-cut, standard and
// thin rings, tilts up to 75 deg, blur, noise). bench/border_cut_accuracy.cpp (bench_border_cut)
// prints the full table per visible fraction; the floors below sit under what it measures.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <vector>

#include "deck/detector.hpp"
#include "deck/eval/matching.hpp"
#include "deck/synth/synthesizer.hpp"

namespace deck {
namespace {

double Median(std::vector<double> v) {
  if (v.empty()) return NAN;
  std::nth_element(v.begin(), v.begin() + v.size() / 2, v.end());
  return v[v.size() / 2];
}

TEST(DetectorBorderCut, SynthesizedBorderCutAccuracyFloor) {
  synth::SynthParams p;
  p.seed = 77;
  p.frames = 300;
  p.negative_probability = 0.0;
  p.border_cut_probability = 1.0;
  p.partial_probability = 0.0;
  p.thin_pattern_probability = 0.5;
  p.min_ring_radius_px = 20.0;
  p.max_tilt_deg = 75.0;
  std::string why;
  ASSERT_TRUE(p.IsValid(&why)) << why;
  synth::Synthesizer synth(p);
  synth::SynthFrame f;
  DeckDetector det;
  int n = 0, found = 0, matched = 0, n_low = 0, matched_low = 0;
  std::vector<double> bias_low, err_low;  // signed / absolute mean axis error, visible < 0.45
  for (int i = 0; i < p.frames; ++i) {
    ASSERT_TRUE(synth.Render(i, &f));
    if (!f.truth.annotated || !f.truth.border_cut) continue;
    const ImageView view(f.image.data, f.image.cols, f.image.rows,
                         static_cast<std::ptrdiff_t>(f.image.step));
    const DeckDetection d = det.Detect(view);
    const double vis = VisibleFraction(f.truth.ring_outer, f.image.cols, f.image.rows, 360);
    const bool low = vis < 0.45;
    ++n;
    n_low += low;
    if (!d.found) continue;
    ++found;
    const AnnotatedEllipse t = f.truth.annotation.Normalized();
    const AnnotatedEllipse a = ToAnnotation(d.ellipse).Normalized();
    const bool m = MatchEllipses(a, t).match;
    matched += m;
    if (!low) continue;
    matched_low += m;
    const double dw = (a.width - t.width) / t.width, dh = (a.height - t.height) / t.height;
    bias_low.push_back(0.5 * (dw + dh));
    err_low.push_back(std::max(std::abs(dw), std::abs(dh)));
  }
  ASSERT_GT(n, 250);
  ASSERT_GT(n_low, 80);
  const double match_rate = static_cast<double>(matched) / n;
  const double match_low = static_cast<double>(matched_low) / n_low;
  // Measured (2026-12-14, bench_border_cut --seed 77 --frames 300): 297 frames, found 0.960,
  // matched 0.919; visible < 0.45: 115 frames, matched 0.835, median axis bias -0.001, median
  // max axis error 0.008. Before the perspective-exact ring fit: matched 0.879 / 0.739, bias
  // -0.007, error 0.013 (each floor below fails on it).
  EXPECT_GE(static_cast<double>(found) / n, 0.93);
  EXPECT_GE(match_rate, 0.90);
  EXPECT_GE(match_low, 0.79);
  EXPECT_LT(std::abs(Median(bias_low)), 0.004);
  EXPECT_LT(Median(err_low), 0.011);
}

// Border-cut synthesized frames (the regression floor's look, another seed).
synth::SynthParams BorderCutParams(unsigned long long seed, int frames) {
  synth::SynthParams p;
  p.seed = seed;
  p.frames = frames;
  p.negative_probability = 0.0;
  p.border_cut_probability = 1.0;
  p.partial_probability = 0.0;
  p.thin_pattern_probability = 0.5;
  p.min_ring_radius_px = 20.0;
  p.max_tilt_deg = 75.0;
  return p;
}

// The planar pattern fit (DeckDetectorParams::pattern_fit) only runs where the ring search
// verifies no deck: it leaves every other frame as it was, recovers decks with too little ring in
// view, and what it reports is the ring's image through its homography, matching the truth.
TEST(DetectorBorderCut, PatternFitCompletesDecksTheRingSearchMisses) {
  const synth::SynthParams p = BorderCutParams(4242, 300);
  std::string why;
  ASSERT_TRUE(p.IsValid(&why)) << why;
  synth::Synthesizer synth(p);
  synth::SynthFrame f;
  DeckDetectorParams off_params;
  off_params.pattern_fit = false;
  DeckDetector on, off(off_params);
  int n = 0, same = 0, recovered = 0, completed = 0, completed_match = 0, fits = 0;
  for (int i = 0; i < p.frames; ++i) {
    ASSERT_TRUE(synth.Render(i, &f));
    if (!f.truth.annotated || !f.truth.border_cut) continue;
    const ImageView view(f.image.data, f.image.cols, f.image.rows,
                         static_cast<std::ptrdiff_t>(f.image.step));
    DetectionStats st;
    const DeckDetection a = off.Detect(view);
    const DeckDetection b = on.Detect(view, &st);
    ++n;
    fits += st.pattern_fits;
    const AnnotatedEllipse t = f.truth.annotation.Normalized();
    if (a.found) {
      EXPECT_EQ(st.pattern_fits, 0) << "frame " << i;
      EXPECT_FALSE(b.completed_from_pattern) << "frame " << i;
      same += b.found && b.ellipse.cx == a.ellipse.cx && b.ellipse.a == a.ellipse.a;
      continue;
    }
    if (!b.found) continue;
    ASSERT_TRUE(b.completed_from_pattern) << "frame " << i;
    EXPECT_TRUE(b.border_cut);
    Ellipse e;
    ASSERT_TRUE(ImageOfCircle(b.pattern_homography, 1.0, &e));
    EXPECT_NEAR(e.cx, b.ellipse.cx, 1e-6 * (1 + std::abs(e.cx)));
    EXPECT_NEAR(std::max(e.a, e.b), std::max(b.ellipse.a, b.ellipse.b), 1e-6 * e.a);
    ++completed;
    const bool m = MatchEllipses(ToAnnotation(b.ellipse).Normalized(), t).match;
    completed_match += m;
    recovered += m;
  }
  ASSERT_GT(n, 250);
  EXPECT_GT(fits, 0);
  // Measured (2026-12-15): the pattern fit completes 4 of the decks the ring search misses, 3 of
  // which match the truth (with the fit off, recovered is 0).
  EXPECT_GE(recovered, 2);
  EXPECT_GE(completed_match, 0.6 * completed);
  EXPECT_GT(same, 0.85 * n);
}

// On frames with no deck the pattern fit runs (candidates cut by the border) and adds nothing to
// what the ring search reports.
TEST(DetectorBorderCut, PatternFitFindsNoDeckOnEmptyFrames) {
  synth::SynthParams p = BorderCutParams(9191, 200);
  p.negative_probability = 1.0;
  std::string why;
  ASSERT_TRUE(p.IsValid(&why)) << why;
  synth::Synthesizer synth(p);
  synth::SynthFrame f;
  DeckDetectorParams off_params;
  off_params.pattern_fit = false;
  DeckDetector det, off(off_params);
  int fits = 0, found = 0, found_off = 0;
  for (int i = 0; i < p.frames; ++i) {
    ASSERT_TRUE(synth.Render(i, &f));
    const ImageView view(f.image.data, f.image.cols, f.image.rows,
                         static_cast<std::ptrdiff_t>(f.image.step));
    DetectionStats st;
    const DeckDetection d = det.Detect(view, &st);
    fits += st.pattern_fits;
    found += d.found;
    found_off += off.Detect(view).found;
    EXPECT_FALSE(d.completed_from_pattern) << "frame " << i;
  }
  EXPECT_GT(fits, 10);  // the fallback was exercised
  EXPECT_EQ(found, found_off);
}

}  // namespace
}  // namespace deck
