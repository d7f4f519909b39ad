// libFuzzer target: decoding arbitrary bytes with cv::imdecode (as deck::LoadGray does) and
// converting the result with deck::ToGray. A success must be an 8-bit single-channel image of
// the decoded size; a failure must carry a message naming the source.
#include <cstddef>
#include <cstdint>
#include <cstdlib>
#include <opencv2/imgcodecs.hpp>
#include <string>

#include "deck/io/image_io.hpp"

extern "C" int LLVMFuzzerInitialize(int*, char***) {
  // Keep a forged header from making OpenCV allocate gigabytes (libFuzzer's RSS limit would
  // stop the run on an out-of-memory that is not deck's): 16 Mpx is above any camera frame.
  setenv("OPENCV_IO_MAX_IMAGE_PIXELS", "16777216", 1);
  return 0;
}

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const cv::Mat bytes(1, static_cast<int>(size), CV_8UC1, const_cast<std::uint8_t*>(data));
  cv::Mat decoded;
  try {
    decoded = cv::imdecode(bytes, cv::IMREAD_UNCHANGED);
  } catch (const cv::Exception&) {
    return 0;  // LoadGray turns this into "not a readable image"
  }
  cv::Mat gray;
  const deck::Status s = deck::ToGray(decoded, "fuzz-input", &gray);
  if (s.ok()) {
    if (gray.type() != CV_8UC1 || gray.cols != decoded.cols || gray.rows != decoded.rows)
      std::abort();
    const deck::ImageView v = deck::ViewOf(gray);
    if (v.empty() || v.width != gray.cols || v.height != gray.rows) std::abort();
  } else if (s.message().find("fuzz-input") == std::string::npos) {
    std::abort();
  }
  return 0;
}
