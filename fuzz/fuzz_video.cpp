// libFuzzer target: deck::VideoReader on arbitrary file contents. The bytes are written to a
// temporary .avi file (OpenCV opens videos by path only), opened and read to the end (at most
// 16 frames). Every frame delivered must be 8-bit grayscale; an early end must not crash.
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

extern "C" int LLVMFuzzerInitialize(int*, char***) {
  // With cv::CAP_ANY, a file FFmpeg rejects is offered to the GStreamer and gPhoto2 backends.
  // gPhoto2 probes USB cameras and leaks libusb device lists on every open, and GStreamer's
  // plugin scan takes about a second per input: both would drown the run in findings that
  // are not deck's. Fuzz the FFmpeg path (and OpenCV's own MJPEG reader), which reads AVIs.
  setenv("OPENCV_VIDEOIO_PRIORITY_GSTREAMER", "0", 1);
  setenv("OPENCV_VIDEOIO_PRIORITY_GPHOTO2", "0", 1);
  return 0;
}

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  static const std::string path = TempPath();
  std::FILE* f = std::fopen(path.c_str(), "wb");
  if (f == nullptr) std::abort();
  if (size > 0 && std::fwrite(data, 1, size, f) != size) std::abort();
  std::fclose(f);
  deck::VideoReader reader;
  if (reader.Open(path).ok()) {
    cv::Mat gray;
    for (int i = 0; i < 16 && reader.Next(&gray); ++i) {
      if (gray.type() != CV_8UC1 || gray.empty()) std::abort();
    }
    (void)reader.announced_frames();
    (void)reader.fps();
  }
  std::remove(path.c_str());
  return 0;
}
