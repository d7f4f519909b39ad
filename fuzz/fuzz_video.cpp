// libFuzzer target: deck::VideoReader on arbitrary file contents. The bytes are written to a
// temporary .avi file (VideoReader opens videos by path), opened and read to the end (at most
// 16 frames). Every frame delivered must be 8-bit grayscale of the size the stream declares;
// a stop must say why, naming the file. VideoReader decodes with FFmpeg directly (deck's code,
// instrumented here; FFmpeg itself is not).
#include <unistd.h>

#include <cstddef>
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <string>

#include "deck/io/image_io.hpp"

namespace {
std::string TempPath() {
  const char* dir = std::getenv("TMPDIR");
  return std::string(dir != nullptr ? dir : "/tmp") + "/deck_fuzz_video_" +
         std::to_string(getpid()) + ".avi";
}
}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  static const std::string path = TempPath();
  std::FILE* f = std::fopen(path.c_str(), "wb");
  if (f == nullptr) std::abort();
  if (size > 0 && std::fwrite(data, 1, size, f) != size) std::abort();
  std::fclose(f);
  deck::VideoReader reader;
  if (reader.Open(path).ok()) {
    cv::Mat gray;
    deck::DecodeReport report;
    for (int i = 0; i < 16 && reader.Next(&gray, &report); ++i) {
      if (gray.type() != CV_8UC1 || gray.empty()) std::abort();
      if (gray.cols != reader.width() || gray.rows != reader.height()) std::abort();
      if (report.error != deck::FrameError::kNone && report.error != deck::FrameError::kCorrupt)
        std::abort();
    }
    if (!reader.error().empty() && reader.error().find(path) == std::string::npos) std::abort();
    for (const std::string& w : reader.warnings())
      if (w.find(path) == std::string::npos) std::abort();
    (void)reader.frame_time_s();
    (void)reader.announced_frames();
    (void)reader.fps();
  }
  std::remove(path.c_str());
  return 0;
}
