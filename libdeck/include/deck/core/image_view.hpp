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

}  // namespace deck
