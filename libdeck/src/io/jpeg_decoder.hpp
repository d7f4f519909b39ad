// JPEG decoding with libjpeg(-turbo) and deck's own error manager: errors become a message,
// warnings are counted and kept (not printed). Internal to deck::io.
#pragma once

#include <cstddef>
#include <cstdint>
#include <opencv2/core/mat.hpp>
#include <string>

namespace deck::io_internal {

/// True when the bytes start with a JPEG SOI marker (FF D8 FF).
bool LooksLikeJpeg(const std::uint8_t* data, std::size_t size);

struct JpegResult {
  enum Kind { kOk, kError, kNotHandled } kind = kError;
  int warnings = 0;        ///< libjpeg warnings (corrupt data, premature end, ...)
  bool truncated = false;  ///< one of them was "premature end of JPEG file"
  std::string message;     ///< the error, or the first warning
};

/// Decodes a JPEG to what cv::imdecode(IMREAD_UNCHANGED) gives: CV_8UC1 for one component,
/// CV_8UC3 BGR for three. kNotHandled for 4-component (CMYK) files, left to OpenCV. Images
/// with a side above `max_side` are an error, before any pixel buffer is allocated.
JpegResult DecodeJpeg(const std::uint8_t* data, std::size_t size, int max_side, cv::Mat* out);

}  // namespace deck::io_internal
