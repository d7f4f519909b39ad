// The detector's planar pattern fit (libdeck/src/internal/pattern_fit.*) on synthesized
// border-cut frames with exact truth: started from the true ring, it stays on it, and its
// optional cross-arm samples (PatternFitParams::cross_arms) find the arms' centre lines.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>

#include "deck/core/homography.hpp"
#include "deck/synth/synthesizer.hpp"
#include "internal/pattern_fit.hpp"

namespace deck {
namespace {

TEST(PatternFit, StartedFromTheTruthItFindsTheRingTheSquareAndTheCrossArms) {
  synth::SynthParams p;
  p.seed = 4242;
  p.frames = 80;
  p.negative_probability = 0.0;
  p.border_cut_probability = 1.0;
  p.partial_probability = 0.0;
  p.thin_pattern_probability = 0.0;  // the standard cross: arms wide enough to see both edges
  p.min_ring_radius_px = 40.0;
  p.max_tilt_deg = 45.0;
  p.glare_probability = 0.0;
  p.shadow_probability = 0.0;
  std::string why;
  ASSERT_TRUE(p.IsValid(&why)) << why;
  synth::Synthesizer synth(p);
  synth::SynthFrame f;
  internal::PatternFitParams fp;
  fp.cross_arms = true;
  int frames = 0, arms_frames = 0, arms_found = 0, on_ring = 0;
  for (int i = 0; i < p.frames; ++i) {
    ASSERT_TRUE(synth.Render(i, &f));
    if (!f.truth.annotated || !f.truth.border_cut) continue;
    const ImageView view(f.image.data, f.image.cols, f.image.rows,
                         static_cast<std::ptrdiff_t>(f.image.step));
    internal::PatternFitResult r;
    if (!internal::FitPattern(view, f.truth.ring_outer, -1.0, fp, &r)) continue;
    ++frames;
    Ellipse e;
    ASSERT_TRUE(ImageOfCircle(r.H, 1.0, &e));
    const Ellipse& t = f.truth.ring_outer;
    const double size = std::min(t.a, t.b);
    on_ring += std::hypot(e.cx - t.cx, e.cy - t.cy) < 0.1 * size &&
               std::abs(std::max(e.a, e.b) / std::max(t.a, t.b) - 1) < 0.1 &&
               std::abs(std::min(e.a, e.b) / std::min(t.a, t.b) - 1) < 0.1;
    if (r.cross_seen < 8) continue;
    ++arms_frames;
    arms_found += r.cross_inliers >= 0.6 * r.cross_seen;
  }
  ASSERT_GE(frames, 30);
  ASSERT_GE(arms_frames, 15);
  // Measured (2026-12-15): 80 of 80 fits on the ring; the arms found on 53 of the 72 frames that
  // show them (the first version, whose profile stopped at the search band, found none: a wide
  // arm's two edges lie outside it).
  EXPECT_GE(static_cast<double>(on_ring) / frames, 0.95);
  EXPECT_GE(static_cast<double>(arms_found) / arms_frames, 0.6)
      << arms_found << " of " << arms_frames << "; on the ring " << on_ring << " of " << frames;
}

}  // namespace
}  // namespace deck
