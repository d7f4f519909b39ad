// libFuzzer target: decoding arbitrary bytes as deck::LoadGray does (deck::DecodeGray: JPEGs
// through libjpeg with deck's own error manager, other formats through cv::imdecode) and the
// conversion rule. A success must be an 8-bit single-channel image within the size limit, with
// a report whose kind has pixels; a failure must name the source and carry a kind without.
#include <cstddef>
#include <cstdint>
#include <cstdlib>
#include <string>

#include "deck/io/image_io.hpp"

extern "C" int LLVMFuzzerInitialize(int*, char***) {
  // Keep a forged header from making OpenCV allocate gigabytes (libFuzzer's RSS limit would
  // stop the run on an out-of-memory that is not deck's): 16 Mpx is above any camera frame.
  // (deck's JPEG path checks the header's size itself, before any pixel buffer.)
  setenv("OPENCV_IO_MAX_IMAGE_PIXELS", "16777216", 1);
  return 0;
}

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  cv::Mat gray;
  deck::DecodeReport report;
  const deck::Status s = deck::DecodeGray(data, size, "fuzz-input", &gray, &report);
  if (s.ok()) {
    if (gray.type() != CV_8UC1 || gray.empty() || gray.cols > deck::kMaxImageSide ||
        gray.rows > deck::kMaxImageSide)
      std::abort();
    if (!deck::HasPixels(report.error)) std::abort();
    if (report.error != deck::FrameError::kNone &&
        report.message.find("fuzz-input") == std::string::npos)
      std::abort();
    const deck::ImageView v = deck::ViewOf(gray);
    if (v.empty() || v.width != gray.cols || v.height != gray.rows) std::abort();
  } else {
    if (s.message().find("fuzz-input") == std::string::npos) std::abort();
    if (deck::HasPixels(report.error)) std::abort();
  }
  return 0;
}
