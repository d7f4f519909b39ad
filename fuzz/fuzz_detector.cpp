// libFuzzer target: DeckDetector::Detect on arbitrary image bytes, sizes, strides and ROIs.
//
// Input layout (missing bytes read as 0):
//   [0..1] width  (little endian, taken modulo 1025: 0..1024 px)
//   [2..3] height (modulo 1025)
//   [4]    extra stride bytes beyond the width (0..255)
//   [5..12] ROI x, y, w, h as int16 (may be negative, outside or empty)
//   [13..] pixels, row by row; when they run out the input is repeated (or zeros if none).
// One detector is kept across inputs, as a camera loop keeps it across frames of changing size.
#include <cmath>
#include <cstddef>
#include <cstdint>
#include <cstdlib>
#include <cstring>
#include <vector>

#include "deck/detector.hpp"

namespace {

std::uint16_t U16(const std::uint8_t* d, std::size_t n, std::size_t at) {
  const std::uint8_t lo = at < n ? d[at] : 0, hi = at + 1 < n ? d[at + 1] : 0;
  return static_cast<std::uint16_t>(lo | (hi << 8));
}

void CheckDetection(const deck::DeckDetection& det) {
  if (!det.found) return;
  const deck::Ellipse& e = det.ellipse;
  const bool finite = std::isfinite(e.cx) && std::isfinite(e.cy) && std::isfinite(e.a) &&
                      std::isfinite(e.b) && std::isfinite(e.theta_rad);
  if (!finite || !(e.a > 0.0) || !(e.b > 0.0) || !(det.confidence >= 0.0) ||
      !(det.confidence <= 1.0) || !(det.support >= 0.0) || !(det.support <= 1.0))
    std::abort();  // a found deck must be a usable ellipse
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  static deck::DeckDetector detector;
  static std::vector<std::uint8_t> pixels;
  const int width = U16(data, size, 0) % 1025;
  const int height = U16(data, size, 2) % 1025;
  const int pad = size > 4 ? data[4] : 0;
  deck::RectI roi;
  roi.x = static_cast<std::int16_t>(U16(data, size, 5));
  roi.y = static_cast<std::int16_t>(U16(data, size, 7));
  roi.width = static_cast<std::int16_t>(U16(data, size, 9));
  roi.height = static_cast<std::int16_t>(U16(data, size, 11));
  const std::size_t header = 13;
  const std::ptrdiff_t stride = width + pad;
  pixels.assign(static_cast<std::size_t>(stride) * static_cast<std::size_t>(height), 0);
  if (size > header) {
    const std::size_t n = size - header;
    for (std::size_t i = 0; i < pixels.size(); ++i) pixels[i] = data[header + i % n];
  }
  const deck::ImageView view(pixels.empty() ? nullptr : pixels.data(), width, height, stride);
  deck::DetectionStats stats;
  CheckDetection(detector.Detect(view, &stats));
  CheckDetection(detector.Detect(view, roi, &stats));
  return 0;
}
