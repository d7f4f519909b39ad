// Synthesized frames for the robustness tests (deck::synth, seeded: the same frames every run).
#pragma once

#include <cstdint>
#include <opencv2/core.hpp>
#include <vector>

#include "deck/synth/synthesizer.hpp"

namespace deck::test {

/// `n` frames of `width` x `height`: independent random views (about 80% with the deck), or one
/// close-range descent (the deck moves smoothly, as a tracker sees it).
inline std::vector<cv::Mat> SynthFrames(int n, std::uint64_t seed, bool close_range = false,
                                        int width = 640, int height = 360) {
  deck::synth::SynthParams p;
  p.seed = seed;
  p.frames = n;
  p.width = width;
  p.height = height;
  p.close_range = close_range;
  deck::synth::Synthesizer synth(p);
  std::vector<cv::Mat> out;
  deck::synth::SynthFrame f;
  for (int i = 0; i < n; ++i) {
    if (!synth.Render(i, &f)) break;
    out.push_back(f.image.clone());
  }
  return out;
}

}  // namespace deck::test
