#include "io/jpeg_decoder.hpp"

#include <csetjmp>
#include <cstdio>
// libjpeg's headers need FILE and size_t declared first.
#include <jerror.h>
#include <jpeglib.h>

namespace deck::io_internal {
namespace {

// The error manager: errors longjmp back to DecodeJpeg, warnings are counted and the first one
// is kept. Plain data only (longjmp skips no C++ destructor: only libjpeg's C frames unwind).
struct ErrorManager {
  jpeg_error_mgr pub;
  std::jmp_buf jump;
  int warnings;
  bool truncated;
  char first_warning[JMSG_LENGTH_MAX];
  char error[JMSG_LENGTH_MAX];
};

void OnError(j_common_ptr cinfo) {
  auto* m = reinterpret_cast<ErrorManager*>(cinfo->err);
  (*cinfo->err->format_message)(cinfo, m->error);
  std::longjmp(m->jump, 1);
}

void OnMessage(j_common_ptr cinfo, int level) {
  if (level >= 0) return;  // trace messages
  auto* m = reinterpret_cast<ErrorManager*>(cinfo->err);
  if (m->warnings == 0) (*cinfo->err->format_message)(cinfo, m->first_warning);
  if (cinfo->err->msg_code == JWRN_JPEG_EOF) m->truncated = true;
  ++m->warnings;
  ++cinfo->err->num_warnings;
}

void OnOutput(j_common_ptr) {}  // never print

// The decoding itself, apart so that no object with a destructor lives in the frame that
// setjmp returns to twice.
bool Decode(jpeg_decompress_struct* cinfo, ErrorManager* err, const std::uint8_t* data,
            std::size_t size, int max_side, cv::Mat* out, bool* not_handled) {
  if (setjmp(err->jump) != 0) return false;
  jpeg_mem_src(cinfo, data, static_cast<unsigned long>(size));
  jpeg_read_header(cinfo, TRUE);
  if (cinfo->num_components != 1 && cinfo->num_components != 3) {
    *not_handled = true;
    return false;
  }
  if (cinfo->image_width == 0 || cinfo->image_height == 0 ||
      cinfo->image_width > static_cast<unsigned>(max_side) ||
      cinfo->image_height > static_cast<unsigned>(max_side)) {
    std::snprintf(err->error, sizeof(err->error),
                  "image is %ux%u, larger than the supported %d px per side", cinfo->image_width,
                  cinfo->image_height, max_side);
    return false;
  }
  const bool gray = cinfo->num_components == 1;
#ifdef JCS_EXTENSIONS
  cinfo->out_color_space = gray ? JCS_GRAYSCALE : JCS_EXT_BGR;
#else
  cinfo->out_color_space = gray ? JCS_GRAYSCALE : JCS_RGB;
#endif
  jpeg_start_decompress(cinfo);
  out->create(static_cast<int>(cinfo->output_height), static_cast<int>(cinfo->output_width),
              gray ? CV_8UC1 : CV_8UC3);
  while (cinfo->output_scanline < cinfo->output_height) {
    JSAMPROW row = out->ptr<JSAMPLE>(static_cast<int>(cinfo->output_scanline));
    if (jpeg_read_scanlines(cinfo, &row, 1) != 1) break;  // cannot happen with a memory source
  }
  jpeg_finish_decompress(cinfo);
#ifndef JCS_EXTENSIONS
  if (!gray) {  // RGB -> BGR, the order OpenCV returns
    for (int y = 0; y < out->rows; ++y) {
      std::uint8_t* p = out->ptr<std::uint8_t>(y);
      for (int x = 0; x < out->cols; ++x) std::swap(p[3 * x], p[3 * x + 2]);
    }
  }
#endif
  return true;
}

}  // namespace

bool LooksLikeJpeg(const std::uint8_t* data, std::size_t size) {
  return size >= 3 && data[0] == 0xFF && data[1] == 0xD8 && data[2] == 0xFF;
}

JpegResult DecodeJpeg(const std::uint8_t* data, std::size_t size, int max_side, cv::Mat* out) {
  JpegResult r;
  jpeg_decompress_struct cinfo;
  ErrorManager err;
  cinfo.err = jpeg_std_error(&err.pub);
  err.pub.error_exit = OnError;
  err.pub.emit_message = OnMessage;
  err.pub.output_message = OnOutput;
  err.warnings = 0;
  err.truncated = false;
  err.first_warning[0] = err.error[0] = '\0';
  jpeg_create_decompress(&cinfo);
  bool not_handled = false;
  const bool ok = Decode(&cinfo, &err, data, size, max_side, out, &not_handled);
  jpeg_destroy_decompress(&cinfo);
  r.warnings = err.warnings;
  r.truncated = err.truncated;
  if (not_handled) {
    r.kind = JpegResult::kNotHandled;
  } else if (!ok) {
    r.kind = JpegResult::kError;
    r.message = err.error;
    out->release();
  } else {
    r.kind = JpegResult::kOk;
    r.message = err.first_warning;
  }
  return r;
}

}  // namespace deck::io_internal
