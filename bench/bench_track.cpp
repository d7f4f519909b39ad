// BM_Track_<Variant>: the tracker over the real MBZIRC sequences, frames in order, one tracker
// per sequence, single thread. Each benchmark iteration is one pass over every frame; the
// per-frame latency percentiles of the Track call are reported as counters (ms_median, ms_p95,
// ms_p99), which is what the 0.5 ms tracking bar is about. Frames: $DECK_DATASET_DIR, else the
// folder configured at build time.
#include <benchmark/benchmark.h>

#include <algorithm>
#include <chrono>
#include <cstdlib>
#include <opencv2/imgcodecs.hpp>
#include <string>
#include <vector>

#include "deck/io/dataset.hpp"
#include "deck/synth/synthesizer.hpp"
#include "deck/track/close_range.hpp"
#include "deck/track/deck_tracker.hpp"

namespace {

struct Frames {
  std::vector<std::vector<cv::Mat>> sequences;
  std::string error;
};

const Frames& LoadFrames() {
  static const Frames frames = [] {
    Frames f;
    deck::Dataset data;
    const std::string dir = deck::DatasetDirFromEnv(DECK_BENCH_DATASET_DIR);
    const deck::Status s = deck::LoadDataset({dir}, &data);
    if (!s.ok()) {
      f.error = s.message();
      return f;
    }
    for (const deck::Sequence& seq : data.sequences) {
      std::vector<cv::Mat> imgs;
      for (const deck::FrameEntry& e : seq.frames) {
        cv::Mat g = cv::imread(e.path, cv::IMREAD_GRAYSCALE);
        if (!g.empty()) imgs.push_back(g);
      }
      f.sequences.push_back(std::move(imgs));
    }
    return f;
  }();
  return frames;
}

double Percentile(std::vector<double>* v, double q) {
  if (v->empty()) return 0.0;
  std::sort(v->begin(), v->end());
  const double pos = q * (v->size() - 1);
  const size_t i = static_cast<size_t>(pos);
  const double f = pos - i;
  return i + 1 < v->size() ? (*v)[i] * (1 - f) + (*v)[i + 1] * f : (*v)[i];
}

void RunTracker(benchmark::State& state, const deck::DeckTrackerParams& params) {
  const Frames& frames = LoadFrames();
  if (!frames.error.empty()) {
    state.SkipWithError(frames.error.c_str());
    return;
  }
  std::vector<deck::DeckTracker> trackers;
  for (size_t i = 0; i < frames.sequences.size(); ++i) trackers.emplace_back(params);
  std::vector<double> ms;
  int64_t n = 0;
  for (auto _ : state) {
    ms.clear();
    for (size_t si = 0; si < frames.sequences.size(); ++si) {
      deck::DeckTracker& tracker = trackers[si];
      tracker.Reset();
      int k = 0;
      for (const cv::Mat& g : frames.sequences[si]) {
        const deck::ImageView v(g.data, g.cols, g.rows, g.step);
        const auto t0 = std::chrono::steady_clock::now();
        const deck::TrackedDeck t = tracker.Track(v, 0.1 * k++);
        ms.push_back(
            std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - t0)
                .count());
        benchmark::DoNotOptimize(t);
        ++n;
      }
    }
  }
  state.SetItemsProcessed(n);
  state.counters["frames"] = static_cast<double>(ms.size());
  state.counters["ms_median"] = Percentile(&ms, 0.5);
  state.counters["ms_p95"] = Percentile(&ms, 0.95);
  state.counters["ms_p99"] = Percentile(&ms, 0.99);
}

void BM_Track_RealSequences(benchmark::State& state) { RunTracker(state, {}); }
BENCHMARK(BM_Track_RealSequences)->Unit(benchmark::kMillisecond)->Iterations(3);

// Without the ring-edge fast path: the detector runs on the ROI every frame.
void BM_Track_RealSequencesNoFastPath(benchmark::State& state) {
  deck::DeckTrackerParams p;
  p.fast_path = false;
  RunTracker(state, p);
}
BENCHMARK(BM_Track_RealSequencesNoFastPath)->Unit(benchmark::kMillisecond)->Iterations(2);

// With Ceres refinement of every accepted detection.
void BM_Track_RealSequencesRefine(benchmark::State& state) {
  deck::DeckTrackerParams p;
  p.refine = true;
  RunTracker(state, p);
}
BENCHMARK(BM_Track_RealSequencesRefine)->Unit(benchmark::kMillisecond)->Iterations(2);

// Baseline: the per-frame detector on the same frames, full frame each time.
void BM_Track_PerFrameDetectorBaseline(benchmark::State& state) {
  const Frames& frames = LoadFrames();
  if (!frames.error.empty()) {
    state.SkipWithError(frames.error.c_str());
    return;
  }
  deck::DeckDetector detector;
  std::vector<double> ms;
  for (auto _ : state) {
    ms.clear();
    for (const auto& seq : frames.sequences)
      for (const cv::Mat& g : seq) {
        const deck::ImageView v(g.data, g.cols, g.rows, g.step);
        const auto t0 = std::chrono::steady_clock::now();
        benchmark::DoNotOptimize(detector.Detect(v));
        ms.push_back(
            std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - t0)
                .count());
      }
  }
  state.counters["ms_median"] = Percentile(&ms, 0.5);
  state.counters["ms_p95"] = Percentile(&ms, 0.95);
  state.counters["ms_p99"] = Percentile(&ms, 0.99);
}
BENCHMARK(BM_Track_PerFrameDetectorBaseline)->Unit(benchmark::kMillisecond)->Iterations(1);

// The close-range estimator alone on a synthesized descent (seed 2, 60 frames, the deck from
// 9 m down to 0.45 m): cross, ring fallback; per-call latency percentiles as counters.
void BM_Track_CloseRangeEstimate(benchmark::State& state) {
  deck::synth::SynthParams sp;
  sp.seed = 2;
  sp.frames = 60;
  sp.close_range = true;
  deck::synth::Synthesizer synth(sp);
  std::vector<cv::Mat> frames;
  deck::synth::SynthFrame f;
  for (int i = 0; i < sp.frames; ++i) {
    if (!synth.Render(i, &f)) {
      state.SkipWithError("synth failed");
      return;
    }
    frames.push_back(f.image.clone());
  }
  deck::CloseRangeEstimator est;
  deck::CloseRangeEstimate out;
  std::vector<double> ms;
  for (auto _ : state) {
    ms.clear();
    for (const cv::Mat& g : frames) {
      const deck::ImageView v(g.data, g.cols, g.rows, g.step);
      const auto t0 = std::chrono::steady_clock::now();
      benchmark::DoNotOptimize(est.Estimate(v, nullptr, &out));
      ms.push_back(
          std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - t0).count());
    }
  }
  state.counters["ms_median"] = Percentile(&ms, 0.5);
  state.counters["ms_p95"] = Percentile(&ms, 0.95);
  state.counters["ms_p99"] = Percentile(&ms, 0.99);
}
BENCHMARK(BM_Track_CloseRangeEstimate)->Unit(benchmark::kMillisecond)->Iterations(5);

}  // namespace

BENCHMARK_MAIN();
