// Detector benchmarks on real frames: BM_<Stage>_<Variant>.
//
// Frames: every frame of every sequence under $DECK_DATASET_DIR (default: the configured
// shared MBZIRC folder), decoded once to grayscale. Each benchmark iteration processes ONE
// frame (cycling through all of them), so the reported time is the mean per frame; the
// full-frame benchmark also reports the median and p99 over frames (wall and thread CPU time)
// and per-stage medians.
// Run single-threaded: the detector itself never spawns threads.
#include <benchmark/benchmark.h>
#include <dirent.h>

#include <algorithm>
#include <chrono>
#include <cstdlib>
#include <ctime>
#include <opencv2/imgcodecs.hpp>
#include <opencv2/imgproc.hpp>
#include <string>
#include <vector>

#include "deck/arcs/arc_extractor.hpp"
#include "deck/arcs/arc_grouper.hpp"
#include "deck/detector.hpp"
#include "deck/edges/edge_extractor.hpp"
#include "deck/ellipses/ellipse_detector.hpp"
#include "deck/io/resize.hpp"
#include "deck/verify/deck_pattern.hpp"

namespace {

std::string DatasetDir() {
  if (const char* e = std::getenv("DECK_DATASET_DIR")) return e;
  return DECK_BENCH_DATASET_DIR;
}

std::vector<std::string> ListDir(const std::string& dir) {
  std::vector<std::string> out;
  if (DIR* d = opendir(dir.c_str())) {
    while (dirent* e = readdir(d)) {
      if (e->d_name[0] != '.') out.push_back(e->d_name);
    }
    closedir(d);
  }
  std::sort(out.begin(), out.end());
  return out;
}

const std::vector<cv::Mat>& Frames() {
  static const std::vector<cv::Mat> frames = [] {
    std::vector<cv::Mat> f;
    const std::string root = DatasetDir();
    for (const std::string& seq : ListDir(root)) {
      for (const std::string& name : ListDir(root + "/" + seq)) {
        if (name.size() < 4 || name.compare(name.size() - 4, 4, ".jpg") != 0) continue;
        cv::Mat m = cv::imread(root + "/" + seq + "/" + name, cv::IMREAD_GRAYSCALE);
        if (!m.empty()) f.push_back(m);
      }
    }
    return f;
  }();
  return frames;
}

// The frames reduced 2x2 (what the ellipse stages see with the default downscale = 2).
const std::vector<cv::Mat>& HalfFrames() {
  static const std::vector<cv::Mat> half = [] {
    std::vector<cv::Mat> h;
    for (const cv::Mat& f : Frames()) {
      cv::Mat r;
      cv::resize(f, r, cv::Size(f.cols / 2, f.rows / 2), 0, 0, cv::INTER_AREA);
      h.push_back(r);
    }
    return h;
  }();
  return half;
}

double ThreadCpuMs() {
  timespec t;
  clock_gettime(CLOCK_THREAD_CPUTIME_ID, &t);
  return t.tv_sec * 1e3 + t.tv_nsec * 1e-6;
}

deck::ImageView View(const cv::Mat& m) {
  return deck::ImageView(m.data, m.cols, m.rows, static_cast<std::ptrdiff_t>(m.step));
}

bool NeedFrames(benchmark::State& state) {
  if (Frames().empty()) {
    state.SkipWithError(("no frames under " + DatasetDir() + " (set DECK_DATASET_DIR)").c_str());
    return false;
  }
  return true;
}

double Percentile(std::vector<double> v, double p) {
  if (v.empty()) return 0.0;
  std::sort(v.begin(), v.end());
  return v[std::min(v.size() - 1, static_cast<size_t>(p * v.size()))];
}

deck::EllipseDetectorParams DeckEllipseParams() {
  const deck::DeckDetectorParams p;
  deck::EllipseDetectorParams e = p.ellipses;
  e.min_semi_minor_px = p.min_semi_axis_px;
  e.polarity = deck::kDarkInside;
  return e;
}

void RunEdges(benchmark::State& state, const std::vector<cv::Mat>& frames) {
  deck::EdgeExtractor edges(DeckEllipseParams().edges);
  size_t i = 0;
  for (auto _ : state) {
    const cv::Mat& m = frames[i++ % frames.size()];
    edges.Extract(View(m), deck::RectI{0, 0, m.cols, m.rows});
    benchmark::DoNotOptimize(edges.points().data());
  }
}
// Edge stage on the 2x2-reduced frames (the default pipeline) and on full frames (fallback).
void BM_Edges_HalfRes(benchmark::State& state) {
  if (NeedFrames(state)) RunEdges(state, HalfFrames());
}
BENCHMARK(BM_Edges_HalfRes)->Unit(benchmark::kMillisecond);
void BM_Edges_FullRes(benchmark::State& state) {
  if (NeedFrames(state)) RunEdges(state, Frames());
}
BENCHMARK(BM_Edges_FullRes)->Unit(benchmark::kMillisecond);

// Arc extraction and grouping on precomputed edges (only the stage itself is timed).
void BM_Arcs_SplitChainsHalfRes(benchmark::State& state) {
  if (!NeedFrames(state)) return;
  const auto& frames = HalfFrames();
  const deck::EllipseDetectorParams p = DeckEllipseParams();
  std::vector<deck::EdgeExtractor> edges;
  const size_t n = std::min<size_t>(frames.size(), 200);
  for (size_t k = 0; k < n; ++k) {
    const size_t f = k * frames.size() / n;
    edges.emplace_back(p.edges);
    edges.back().Extract(View(frames[f]), deck::RectI{0, 0, frames[f].cols, frames[f].rows});
  }
  deck::ArcExtractor arcs(p.arcs);
  size_t i = 0;
  for (auto _ : state) {
    const deck::EdgeExtractor& e = edges[i++ % n];
    arcs.Extract(e.points(), e.chains());
    benchmark::DoNotOptimize(arcs.arcs().data());
  }
}
BENCHMARK(BM_Arcs_SplitChainsHalfRes)->Unit(benchmark::kMillisecond);

void BM_Grouping_SinglesAndPairsHalfRes(benchmark::State& state) {
  if (!NeedFrames(state)) return;
  const auto& frames = HalfFrames();
  const deck::EllipseDetectorParams p = DeckEllipseParams();
  std::vector<std::vector<deck::Arc>> arcs;
  const size_t n = std::min<size_t>(frames.size(), 200);
  deck::EdgeExtractor edges(p.edges);
  deck::ArcExtractor ax(p.arcs);
  for (size_t k = 0; k < n; ++k) {
    const size_t f = k * frames.size() / n;
    edges.Extract(View(frames[f]), deck::RectI{0, 0, frames[f].cols, frames[f].rows});
    ax.Extract(edges.points(), edges.chains());
    arcs.push_back(ax.arcs());
  }
  deck::ArcGrouper grouper(p.grouping);
  size_t i = 0;
  for (auto _ : state) {
    grouper.Group(arcs[i++ % n], deck::kDarkInside);
    benchmark::DoNotOptimize(grouper.groups().data());
  }
}
BENCHMARK(BM_Grouping_SinglesAndPairsHalfRes)->Unit(benchmark::kMillisecond);

// Full ellipse detector (edges .. validation), dark-inside ellipses as the deck detector uses.
void BM_Ellipses_DarkInside(benchmark::State& state) {
  if (!NeedFrames(state)) return;
  const auto& frames = Frames();
  deck::EllipseDetector det(DeckEllipseParams());
  size_t i = 0;
  for (auto _ : state) {
    const cv::Mat& m = frames[i++ % frames.size()];
    benchmark::DoNotOptimize(det.Detect(View(m), deck::RectI{0, 0, m.cols, m.rows}).data());
  }
}
BENCHMARK(BM_Ellipses_DarkInside)->Unit(benchmark::kMillisecond);

// Pattern verification of the best candidates of each frame.
void BM_Verify_DeckPattern(benchmark::State& state) {
  if (!NeedFrames(state)) return;
  const auto& frames = Frames();
  deck::EllipseDetector det(DeckEllipseParams());
  std::vector<std::pair<size_t, deck::Ellipse>> cands;
  for (size_t f = 0; f < frames.size(); f += 3) {
    const auto& r = det.Detect(View(frames[f]), deck::RectI{0, 0, frames[f].cols, frames[f].rows});
    for (size_t k = 0; k < std::min<size_t>(r.size(), 4); ++k) cands.push_back({f, r[k].ellipse});
  }
  if (cands.empty()) {
    state.SkipWithError("no candidates");
    return;
  }
  deck::DeckVerifier verifier;
  size_t i = 0;
  for (auto _ : state) {
    const auto& c = cands[i++ % cands.size()];
    benchmark::DoNotOptimize(verifier.Verify(View(frames[c.first]), c.second));
  }
}
BENCHMARK(BM_Verify_DeckPattern)->Unit(benchmark::kMicrosecond);

// The product: DeckDetector::Detect on full frames. Counters: median / p99 over frames and
// the per-stage medians from DetectionStats (all ms).
void BM_Detector_FullFrame(benchmark::State& state) {
  if (!NeedFrames(state)) return;
  const auto& frames = Frames();
  deck::DeckDetector det;
  // Warm-up: one pass so buffers reach their working size.
  for (const cv::Mat& m : frames) det.Detect(View(m));
  std::vector<double> total, cpu, edges, arcs, grouping, fitting, validation, verify;
  const size_t cap = 1 << 16;
  for (auto* v : {&total, &cpu, &edges, &arcs, &grouping, &fitting, &validation, &verify})
    v->reserve(cap);
  size_t i = 0;
  for (auto _ : state) {
    const cv::Mat& m = frames[i++ % frames.size()];
    deck::DetectionStats s;
    const double c0 = ThreadCpuMs();
    const auto t0 = std::chrono::steady_clock::now();
    benchmark::DoNotOptimize(det.Detect(View(m), &s));
    const double ms =
        std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - t0).count();
    const double cms = ThreadCpuMs() - c0;
    if (total.size() < cap) {
      total.push_back(ms);
      cpu.push_back(cms);
      edges.push_back(s.edges_ms);
      arcs.push_back(s.arcs_ms);
      grouping.push_back(s.grouping_ms);
      fitting.push_back(s.fitting_ms);
      validation.push_back(s.validation_ms);
      verify.push_back(s.verify_ms);
    }
  }
  state.counters["median_ms"] = Percentile(total, 0.5);
  state.counters["p99_ms"] = Percentile(total, 0.99);
  // Thread CPU time per frame: the same statistics without time spent preempted (shared host).
  state.counters["cpu_median_ms"] = Percentile(cpu, 0.5);
  state.counters["cpu_p99_ms"] = Percentile(cpu, 0.99);
  state.counters["edges_ms"] = Percentile(edges, 0.5);
  state.counters["arcs_ms"] = Percentile(arcs, 0.5);
  state.counters["grouping_ms"] = Percentile(grouping, 0.5);
  state.counters["fitting_ms"] = Percentile(fitting, 0.5);
  state.counters["validation_ms"] = Percentile(validation, 0.5);
  state.counters["verify_ms"] = Percentile(verify, 0.5);
  state.counters["frames"] = static_cast<double>(frames.size());
}
BENCHMARK(BM_Detector_FullFrame)->Unit(benchmark::kMillisecond)->MinTime(5.0);

// The frames resized by percent/100 (deck::ResizeFrame: what ImageMagick's `convert -resize
// percent%` makes), every kResizedStride-th frame (at x3 all 1,529 frames would take 3.2 GB);
// one size is held at a time.
constexpr size_t kResizedStride = 3;
const std::vector<cv::Mat>& ResizedFrames(int percent) {
  static int held = -1;
  static std::vector<cv::Mat> frames;
  if (held != percent) {
    frames.clear();
    frames.shrink_to_fit();
    const auto& all = Frames();
    for (size_t k = 0; k < all.size(); k += kResizedStride) {
      cv::Mat r;
      deck::ResizeFrame(all[k], percent / 100.0, &r);
      frames.push_back(r);
    }
    held = percent;
  }
  return frames;
}

// The product at other camera resolutions: DeckDetector::Detect on the shared frames resized
// to 50, 100, 200 and 300 % (320x180, 640x360, 1280x720, 1920x1080), every third frame. The
// cost should barely depend on the size (the search runs on a working image of about
// 640 px). Counters as BM_Detector_FullFrame; `reduce_ms` is the box reduction.
void BM_Detector_Resized(benchmark::State& state) {
  if (!NeedFrames(state)) return;
  const int percent = static_cast<int>(state.range(0));
  const auto& frames = ResizedFrames(percent);
  deck::DeckDetector det;
  for (const cv::Mat& m : frames) det.Detect(View(m));  // warm-up
  std::vector<double> total, cpu, reduce;
  const size_t cap = 1 << 16;
  total.reserve(cap);
  cpu.reserve(cap);
  reduce.reserve(cap);
  size_t i = 0;
  for (auto _ : state) {
    const cv::Mat& m = frames[i++ % frames.size()];
    deck::DetectionStats s;
    const double c0 = ThreadCpuMs();
    const auto t0 = std::chrono::steady_clock::now();
    benchmark::DoNotOptimize(det.Detect(View(m), &s));
    const double ms =
        std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - t0).count();
    const double cms = ThreadCpuMs() - c0;
    if (total.size() < cap) {
      total.push_back(ms);
      cpu.push_back(cms);
      reduce.push_back(s.reduce_ms);
    }
  }
  state.counters["median_ms"] = Percentile(total, 0.5);
  state.counters["p99_ms"] = Percentile(total, 0.99);
  state.counters["cpu_median_ms"] = Percentile(cpu, 0.5);
  state.counters["cpu_p99_ms"] = Percentile(cpu, 0.99);
  state.counters["reduce_ms"] = Percentile(reduce, 0.5);
  state.counters["width"] = frames.empty() ? 0.0 : frames[0].cols;
  state.counters["frames"] = static_cast<double>(frames.size());
}
BENCHMARK(BM_Detector_Resized)
    ->ArgName("percent")
    ->Arg(50)
    ->Arg(100)
    ->Arg(200)
    ->Arg(300)
    ->Unit(benchmark::kMillisecond)
    ->MinTime(5.0);

}  // namespace

BENCHMARK_MAIN();
