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

}  // namespace
}  // namespace deck
