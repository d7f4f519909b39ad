// Detection through a distorting lens: what it costs, and the alternative of undistorting the
// whole image first (issue 16: "undistort the edge points, not the whole image, unless you
// measure that it is cheaper"). BM_Lens_<What>_<Camera>.
//
// Frames: 300 synthesized frames per camera (seed 1601), rendered through the lens of
// bench/cameras/<camera>.yaml, plus the same scenes through the pinhole of its intrinsics.
// Each iteration processes one frame. Pin to one core: `taskset -c 0 build/bench/bench_lens`
// (OpenCV's remap would otherwise use both cores; it is also limited to one thread here).
#include <benchmark/benchmark.h>

#include <map>
#include <opencv2/core.hpp>
#include <opencv2/imgproc.hpp>
#include <string>
#include <vector>

#include "deck/detector.hpp"
#include "deck/edges/edge_extractor.hpp"
#include "deck/io/calibration.hpp"
#include "deck/synth/synthesizer.hpp"
#include "internal/lens.hpp"

namespace {

struct Set {
  deck::CameraModel camera;
  std::vector<cv::Mat> distorted, pinhole;
  cv::Mat map1, map2;  // cv::remap tables: frame of the pinhole K <- distorted frame
};

const Set& Frames(const std::string& name) {
  static std::map<std::string, Set> sets;
  auto it = sets.find(name);
  if (it != sets.end()) return it->second;
  Set s;
  const std::string path = std::string(DECK_SOURCE_DIR) + "/bench/cameras/" + name + ".yaml";
  if (!deck::LoadCameraModel(path, &s.camera).ok()) return sets[name];
  deck::synth::SynthParams p;
  p.seed = 1601;
  p.frames = 300;
  p.camera = s.camera;
  p.width = s.camera.K.width;
  p.height = s.camera.K.height;
  deck::synth::SynthParams q = p;
  q.apply_distortion = false;
  deck::synth::Synthesizer a(p), b(q);
  deck::synth::SynthFrame f;
  for (int i = 0; i < p.frames; ++i) {
    if (a.Render(i, &f)) s.distorted.push_back(f.image.clone());
    if (b.Render(i, &f)) s.pinhole.push_back(f.image.clone());
  }
  const cv::Matx33d K(s.camera.K.fx, 0, s.camera.K.cx, 0, s.camera.K.fy, s.camera.K.cy, 0, 0, 1);
  // The remap table: for each pixel of the undistorted image (same K and size), where it is in
  // the frame. Built with deck's own model (OpenCV's initUndistortRectifyMap gives the same).
  cv::Mat mx(p.height, p.width, CV_32FC1), my(p.height, p.width, CV_32FC1);
  for (int y = 0; y < p.height; ++y)
    for (int x = 0; x < p.width; ++x) {
      double u, v;
      s.camera.DistortPixel(x, y, &u, &v);
      mx.at<float>(y, x) = static_cast<float>(u);
      my.at<float>(y, x) = static_cast<float>(v);
    }
  cv::convertMaps(mx, my, s.map1, s.map2, CV_16SC2);
  (void)K;
  return sets[name] = std::move(s);
}

deck::ImageView View(const cv::Mat& m) {
  return deck::ImageView(m.data, m.cols, m.rows, static_cast<std::ptrdiff_t>(m.step));
}

bool Need(benchmark::State& state, const Set& s) {
  if (s.distorted.empty()) {
    state.SkipWithError("bench/cameras file missing or invalid");
    return false;
  }
  return true;
}

// The detector without a camera on the undistorted renders of the same scenes (reference).
void BM_Lens_DetectorPinhole(benchmark::State& state, const char* cam) {
  const Set& s = Frames(cam);
  if (!Need(state, s)) return;
  deck::DeckDetector det;
  size_t i = 0;
  for (auto _ : state)
    benchmark::DoNotOptimize(det.Detect(View(s.pinhole[i++ % s.pinhole.size()])));
}
// The detector with the camera on the distorted frames: edge points undistorted.
void BM_Lens_DetectorEdgePoints(benchmark::State& state, const char* cam) {
  const Set& s = Frames(cam);
  if (!Need(state, s)) return;
  deck::DeckDetector det(deck::DeckDetectorParams(), s.camera);
  size_t i = 0;
  for (auto _ : state)
    benchmark::DoNotOptimize(det.Detect(View(s.distorted[i++ % s.distorted.size()])));
}
// The alternative: remap the whole frame to the pinhole image (same K and size), then detect.
void BM_Lens_DetectorRemapImage(benchmark::State& state, const char* cam) {
  const Set& s = Frames(cam);
  if (!Need(state, s)) return;
  cv::setNumThreads(1);
  deck::DeckDetector det;
  cv::Mat und;
  size_t i = 0;
  for (auto _ : state) {
    cv::remap(s.distorted[i++ % s.distorted.size()], und, s.map1, s.map2, cv::INTER_LINEAR);
    benchmark::DoNotOptimize(det.Detect(View(und)));
  }
}
// The two undistortion steps alone: the remap of one frame, and the edge-point hook (on the
// 2x2-reduced edges, as the detector's primary pass sees them).
void BM_Lens_RemapOnly(benchmark::State& state, const char* cam) {
  const Set& s = Frames(cam);
  if (!Need(state, s)) return;
  cv::setNumThreads(1);
  cv::Mat und;
  size_t i = 0;
  for (auto _ : state) {
    cv::remap(s.distorted[i++ % s.distorted.size()], und, s.map1, s.map2, cv::INTER_LINEAR);
    benchmark::DoNotOptimize(und.data);
  }
}
void BM_Lens_EdgePointsOnly(benchmark::State& state, const char* cam) {
  const Set& s = Frames(cam);
  if (!Need(state, s)) return;
  deck::UndistortMap map;
  map.Build(s.camera, nullptr);
  const size_t n = std::min<size_t>(s.distorted.size(), 100);
  std::vector<deck::EdgeExtractor> edges;
  for (size_t k = 0; k < n; ++k) {
    cv::Mat half;
    cv::resize(s.distorted[k], half, cv::Size(), 0.5, 0.5, cv::INTER_AREA);
    edges.emplace_back(deck::DeckDetectorParams().ellipses.edges);
    edges.back().Extract(View(half), deck::RectI{0, 0, half.cols, half.rows});
  }
  std::vector<deck::EdgePoint> pts;
  std::vector<deck::EdgeChain> chains;
  size_t i = 0, points = 0;
  for (auto _ : state) {
    const deck::EdgeExtractor& e = edges[i++ % n];
    deck::internal::UndistortEdgePoints(map, {2.0, 0.5, 0.5}, e.points(), e.chains(), &pts,
                                        &chains);
    points += pts.size();
    benchmark::DoNotOptimize(pts.data());
  }
  state.counters["points_per_frame"] =
      benchmark::Counter(static_cast<double>(points) / std::max<size_t>(1, state.iterations()));
}

BENCHMARK_CAPTURE(BM_Lens_DetectorPinhole, plumb_bob, "plumb_bob_k1_-0.3")
    ->Unit(benchmark::kMillisecond);
BENCHMARK_CAPTURE(BM_Lens_DetectorEdgePoints, plumb_bob, "plumb_bob_k1_-0.3")
    ->Unit(benchmark::kMillisecond);
BENCHMARK_CAPTURE(BM_Lens_DetectorRemapImage, plumb_bob, "plumb_bob_k1_-0.3")
    ->Unit(benchmark::kMillisecond);
BENCHMARK_CAPTURE(BM_Lens_RemapOnly, plumb_bob, "plumb_bob_k1_-0.3")->Unit(benchmark::kMillisecond);
BENCHMARK_CAPTURE(BM_Lens_EdgePointsOnly, plumb_bob, "plumb_bob_k1_-0.3")
    ->Unit(benchmark::kMillisecond);
BENCHMARK_CAPTURE(BM_Lens_DetectorPinhole, fisheye, "fisheye_150deg")
    ->Unit(benchmark::kMillisecond);
BENCHMARK_CAPTURE(BM_Lens_DetectorEdgePoints, fisheye, "fisheye_150deg")
    ->Unit(benchmark::kMillisecond);
BENCHMARK_CAPTURE(BM_Lens_DetectorRemapImage, fisheye, "fisheye_150deg")
    ->Unit(benchmark::kMillisecond);
BENCHMARK_CAPTURE(BM_Lens_RemapOnly, fisheye, "fisheye_150deg")->Unit(benchmark::kMillisecond);
BENCHMARK_CAPTURE(BM_Lens_EdgePointsOnly, fisheye, "fisheye_150deg")->Unit(benchmark::kMillisecond);

}  // namespace

BENCHMARK_MAIN();
