/// \file
/// \brief A non-owning view of an 8-bit grayscale image, the input of every per-frame call.
///
/// \code
///   cv::Mat gray = cv::imread("frame.jpg", cv::IMREAD_GRAYSCALE);
///   deck::ImageView view(gray.data, gray.cols, gray.rows, gray.step);
/// \endcode
#pragma once

#include <cstddef>
#include <cstdint>

namespace deck {

/// Row-major 8-bit single-channel pixels; `stride_bytes` >= `width`. The view never owns.
struct ImageView {
  const std::uint8_t* data = nullptr;
  int width = 0;
  int height = 0;
  std::ptrdiff_t stride_bytes = 0;

  ImageView() = default;
  ImageView(const std::uint8_t* d, int w, int h, std::ptrdiff_t stride)
      : data(d), width(w), height(h), stride_bytes(stride) {}

  bool empty() const { return data == nullptr || width <= 0 || height <= 0; }
  const std::uint8_t* row(int y) const { return data + y * stride_bytes; }
  std::uint8_t at(int x, int y) const { return row(y)[x]; }
};

/// Integer pixel rectangle, half-open: [x, x+width) x [y, y+height).
struct RectI {
  int x = 0, y = 0, width = 0, height = 0;
  bool empty() const { return width <= 0 || height <= 0; }
};

/// The part of `roi` inside a width x height image (empty when they do not overlap). Computed
/// in 64 bits, so any int rectangle is accepted without overflow.
inline RectI ClipToImage(const RectI& roi, int width, int height) {
  const long long x0 = roi.x < 0 ? 0 : roi.x, y0 = roi.y < 0 ? 0 : roi.y;
  long long x1 = static_cast<long long>(roi.x) + roi.width;
  long long y1 = static_cast<long long>(roi.y) + roi.height;
  if (x1 > width) x1 = width;
  if (y1 > height) y1 = height;
  if (x1 <= x0 || y1 <= y0) return RectI{0, 0, 0, 0};
  return RectI{static_cast<int>(x0), static_cast<int>(y0), static_cast<int>(x1 - x0),
               static_cast<int>(y1 - y0)};
}

}  // namespace deck
