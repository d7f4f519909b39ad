// Cost of the Ceres ellipse refinement per frame (issue 4 bar: at most 0.3 ms added per frame,
// single thread).
//
//   BM_Refine_OnImage/<a_px>  edge search on 128 normals + 1 solve (defaults), 640x480 ring
//   BM_Refine_OnImageTwoPass/<a_px>  passes = 2
//   BM_Refine_Points/<n>      one solve on n given edge points (Huber)
//   BM_Refine_PointsCauchy/<n>
//
// Run: build-ref/bench/bench_refine --benchmark_min_time=0.5
#include <benchmark/benchmark.h>

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <random>
#include <vector>

#include "deck/refine/ellipse_refiner.hpp"

namespace {

constexpr double kPi = 3.14159265358979323846;

// Dark ring (inner edge at 0.7 of the outer ellipse) on a bright background, 4x4 supersampled
// near the edges, Gaussian noise. Same model as the unit test's renderer, smaller.
std::vector<std::uint8_t> RenderRing(const deck::Ellipse& e, int w, int h, std::uint32_t seed) {
  std::vector<std::uint8_t> img(static_cast<std::size_t>(w) * h);
  const double ct = std::cos(e.theta_rad), st = std::sin(e.theta_rad);
  auto r = [&](double x, double y, double s) {
    const double dx = x - e.cx, dy = y - e.cy;
    const double u = (ct * dx + st * dy) / (e.a * s), v = (-st * dx + ct * dy) / (e.b * s);
    return std::sqrt(u * u + v * v);
  };
  auto in_ring = [&](double x, double y) { return r(x, y, 1.0) <= 1.0 && r(x, y, 0.7) > 1.0; };
  std::mt19937 rng(seed);
  std::normal_distribution<double> noise(0.0, 3.0);
  const double m = 2.0 / e.b;
  for (int y = 0; y < h; ++y)
    for (int x = 0; x < w; ++x) {
      const double ro = r(x, y, 1.0), ri = r(x, y, 0.7);
      double cover;
      if (std::abs(ro - 1) > m && std::abs(ri - 1) > m) {
        cover = in_ring(x, y) ? 1.0 : 0.0;
      } else {
        int hits = 0;
        for (int sy = 0; sy < 4; ++sy)
          for (int sx = 0; sx < 4; ++sx)
            hits += in_ring(x - 0.5 + (sx + 0.5) / 4, y - 0.5 + (sy + 0.5) / 4) ? 1 : 0;
        cover = hits / 16.0;
      }
      const double v = 220.0 - 190.0 * cover + noise(rng);
      img[static_cast<std::size_t>(y) * w + x] =
          static_cast<std::uint8_t>(std::clamp(std::lround(v), 0L, 255L));
    }
  return img;
}

deck::Ellipse Perturb(const deck::Ellipse& e, std::mt19937* rng) {
  std::uniform_real_distribution<double> u01(0.0, 1.0);
  const double r = 1.0 + u01(*rng), phi = 2 * kPi * u01(*rng);
  deck::Ellipse p = e;
  p.cx += r * std::cos(phi);
  p.cy += r * std::sin(phi);
  p.a *= 1.0 + (u01(*rng) < 0.5 ? -1 : 1) * (0.03 + 0.02 * u01(*rng));
  p.b *= 1.0 + (u01(*rng) < 0.5 ? -1 : 1) * (0.03 + 0.02 * u01(*rng));
  p.theta_rad += 0.05 * (2 * u01(*rng) - 1);
  return p;
}

void RunOnImage(benchmark::State& state, const deck::EllipseRefinerParams& params) {
  const double a = static_cast<double>(state.range(0));
  const deck::Ellipse truth{320.5, 240.25, a, 0.8 * a, 0.4};
  const int w = 640, h = 480;
  const std::vector<std::uint8_t> img = RenderRing(truth, w, h, 1);
  const deck::ImageView view(img.data(), w, h, w);
  std::mt19937 rng(2);
  std::vector<deck::Ellipse> inits;
  for (int i = 0; i < 16; ++i) inits.push_back(Perturb(truth, &rng));
  deck::EllipseRefiner refiner(params);
  deck::Ellipse out;
  deck::RefineSummary summary;
  std::size_t i = 0;
  int usable = 0;
  for (auto _ : state) {
    usable += refiner.RefineOnImage(view, inits[i++ % inits.size()], &out, &summary) ? 1 : 0;
    benchmark::DoNotOptimize(out);
  }
  state.counters["usable"] = benchmark::Counter(usable, benchmark::Counter::kAvgIterations);
  state.counters["points"] = summary.points_used;
  state.counters["iterations"] = summary.iterations;
}
void BM_Refine_OnImage(benchmark::State& state) { RunOnImage(state, {}); }
void BM_Refine_OnImageTwoPass(benchmark::State& state) {
  deck::EllipseRefinerParams params;
  params.passes = 2;
  RunOnImage(state, params);
}
BENCHMARK(BM_Refine_OnImage)->Arg(40)->Arg(100)->Arg(180)->Unit(benchmark::kMicrosecond);
BENCHMARK(BM_Refine_OnImageTwoPass)->Arg(100)->Unit(benchmark::kMicrosecond);

void RunPoints(benchmark::State& state, deck::RobustLoss loss) {
  const int n = static_cast<int>(state.range(0));
  const deck::Ellipse truth{320, 240, 100, 80, 0.4};
  std::mt19937 rng(3);
  std::normal_distribution<double> noise(0.0, 0.1);
  std::vector<double> xy;
  for (int k = 0; k < n; ++k) {
    const auto p = truth.PointAt(2 * kPi * k / n);
    xy.push_back(p[0] + noise(rng));
    xy.push_back(p[1] + noise(rng));
  }
  std::vector<deck::Ellipse> inits;
  for (int i = 0; i < 16; ++i) inits.push_back(Perturb(truth, &rng));
  deck::EllipseRefinerParams params;
  params.loss = loss;
  deck::EllipseRefiner refiner(params);
  deck::Ellipse out;
  deck::RefineSummary summary;
  std::size_t i = 0;
  for (auto _ : state) {
    refiner.Refine(inits[i++ % inits.size()], xy.data(), n, &out, &summary);
    benchmark::DoNotOptimize(out);
  }
  state.counters["iterations"] = summary.iterations;
}
void BM_Refine_Points(benchmark::State& state) { RunPoints(state, deck::RobustLoss::kHuber); }
void BM_Refine_PointsCauchy(benchmark::State& state) {
  RunPoints(state, deck::RobustLoss::kCauchy);
}
BENCHMARK(BM_Refine_Points)->Arg(64)->Arg(128)->Arg(256)->Unit(benchmark::kMicrosecond);
BENCHMARK(BM_Refine_PointsCauchy)->Arg(128)->Unit(benchmark::kMicrosecond);

}  // namespace

BENCHMARK_MAIN();
