// Decoding benchmarks: BM_Decode_<Path>. deck::DecodeGray (libjpeg with deck's error manager,
// so that decoder warnings are counted and named) against what deck::LoadGray did before it
// (cv::imdecode, then the luma rule), on the encoded bytes of the real frames in memory (no
// file system in the loop). Each iteration decodes ONE frame, cycling through all of them.
//   taskset -c 0 build/bench/bench_io [--benchmark_filter=...]
// Instruction counts (not disturbed by other load): `--decode-once N` decodes the first N
// frames once with each path, in DecodeAllDeck and DecodeAllOpenCv, for callgrind:
//   valgrind --tool=callgrind --toggle-collect='*DecodeAllDeck*' build/bench/bench_io --decode-once
//   200 valgrind --tool=callgrind --toggle-collect='*DecodeAllOpenCv*' build/bench/bench_io
//   --decode-once 200
#include <benchmark/benchmark.h>

#include <cstdio>
#include <filesystem>
#include <fstream>
#include <opencv2/imgcodecs.hpp>
#include <opencv2/imgproc.hpp>
#include <string>
#include <vector>

#include "deck/io/dataset.hpp"
#include "deck/io/image_io.hpp"

namespace {

std::string DatasetDir() {
  if (const char* e = std::getenv("DECK_DATASET_DIR")) return e;
  return DECK_BENCH_DATASET_DIR;
}

const std::vector<std::vector<unsigned char>>& Encoded() {
  static const std::vector<std::vector<unsigned char>> files = [] {
    std::vector<std::vector<unsigned char>> out;
    deck::Dataset data;
    if (!deck::LoadDataset({DatasetDir()}, &data).ok()) return out;
    for (const deck::Sequence& s : data.sequences)
      for (const deck::FrameEntry& f : s.frames) {
        std::ifstream in(f.path, std::ios::binary);
        out.emplace_back((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
      }
    return out;
  }();
  return files;
}

void BM_Decode_DeckLibjpeg(benchmark::State& state) {
  const auto& files = Encoded();
  if (files.empty()) {
    state.SkipWithError(("no frames under " + DatasetDir()).c_str());
    return;
  }
  cv::Mat gray;
  deck::DecodeReport report;
  size_t i = 0;
  for (auto _ : state) {
    const auto& b = files[i++ % files.size()];
    benchmark::DoNotOptimize(deck::DecodeGray(b.data(), b.size(), "frame", &gray, &report));
  }
  state.SetItemsProcessed(state.iterations());
}
BENCHMARK(BM_Decode_DeckLibjpeg)->Unit(benchmark::kMillisecond);

void BM_Decode_OpenCvImdecode(benchmark::State& state) {
  const auto& files = Encoded();
  if (files.empty()) {
    state.SkipWithError(("no frames under " + DatasetDir()).c_str());
    return;
  }
  cv::Mat decoded, gray;
  size_t i = 0;
  for (auto _ : state) {
    const auto& b = files[i++ % files.size()];
    decoded = cv::imdecode(
        cv::Mat(1, static_cast<int>(b.size()), CV_8UC1, const_cast<unsigned char*>(b.data())),
        cv::IMREAD_UNCHANGED);
    if (decoded.channels() == 3) cv::cvtColor(decoded, gray, cv::COLOR_BGR2GRAY);
    benchmark::DoNotOptimize(gray.data);
  }
  state.SetItemsProcessed(state.iterations());
}
BENCHMARK(BM_Decode_OpenCvImdecode)->Unit(benchmark::kMillisecond);

// --decode-once: each path once over the same frames (kept out of line for callgrind).
__attribute__((noinline)) size_t DecodeAllDeck(size_t n) {
  const auto& files = Encoded();
  cv::Mat gray;
  deck::DecodeReport report;
  size_t ok = 0;
  for (size_t i = 0; i < n && i < files.size(); ++i)
    ok += deck::DecodeGray(files[i].data(), files[i].size(), "frame", &gray, &report).ok();
  return ok;
}

__attribute__((noinline)) size_t DecodeAllOpenCv(size_t n) {
  const auto& files = Encoded();
  cv::Mat decoded, gray;
  size_t ok = 0;
  for (size_t i = 0; i < n && i < files.size(); ++i) {
    decoded = cv::imdecode(cv::Mat(1, static_cast<int>(files[i].size()), CV_8UC1,
                                   const_cast<unsigned char*>(files[i].data())),
                           cv::IMREAD_UNCHANGED);
    if (decoded.channels() == 3) cv::cvtColor(decoded, gray, cv::COLOR_BGR2GRAY);
    ok += !gray.empty();
  }
  return ok;
}

}  // namespace

int main(int argc, char** argv) {
  if (argc == 3 && std::string(argv[1]) == "--decode-once") {
    const size_t n = static_cast<size_t>(std::stoul(argv[2]));
    Encoded();  // load the files first, outside the counted functions
    const size_t a = DecodeAllDeck(n), b = DecodeAllOpenCv(n);
    std::printf("decoded %zu frames with deck::DecodeGray, %zu with cv::imdecode\n", a, b);
    return a == b ? 0 : 1;
  }
  benchmark::Initialize(&argc, argv);
  benchmark::RunSpecifiedBenchmarks();
  benchmark::Shutdown();
  return 0;
}
