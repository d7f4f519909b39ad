#include "deck/io/image_io.hpp"

#include <algorithm>
#include <cctype>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <opencv2/imgcodecs.hpp>
#include <opencv2/imgproc.hpp>

#include "io/jpeg_decoder.hpp"

namespace deck {

Status ToGray(const cv::Mat& image, const std::string& what, cv::Mat* gray) {
  if (image.empty() || image.cols <= 0 || image.rows <= 0)
    return Status::Error(what + ": empty image (0x0)");
  if (image.cols > kMaxImageSide || image.rows > kMaxImageSide)
    return Status::Error(what + ": image is " + std::to_string(image.cols) + "x" +
                         std::to_string(image.rows) + ", larger than the supported " +
                         std::to_string(kMaxImageSide) + " px per side");
  if (image.depth() != CV_8U)
    return Status::Error(what + ": unsupported pixel depth (" +
                         (image.depth() == CV_16U ? std::string("16-bit")
                          : image.depth() == CV_32F || image.depth() == CV_64F
                              ? std::string("floating point")
                              : std::string("non 8-bit")) +
                         "); deck reads 8-bit images only");
  switch (image.channels()) {
    case 1:
      image.copyTo(*gray);
      return Status::Ok();
    case 3:
      cv::cvtColor(image, *gray, cv::COLOR_BGR2GRAY);
      return Status::Ok();
    case 4:
      cv::cvtColor(image, *gray, cv::COLOR_BGRA2GRAY);
      return Status::Ok();
    default:
      return Status::Error(what + ": unsupported number of channels (" +
                           std::to_string(image.channels()) + ")");
  }
}

const char* ToString(FrameError e) {
  switch (e) {
    case FrameError::kNone:
      return "";
    case FrameError::kUnreadable:
      return "unreadable";
    case FrameError::kUnsupported:
      return "unsupported";
    case FrameError::kTruncated:
      return "truncated";
    case FrameError::kCorrupt:
      return "corrupt";
  }
  return "?";
}

namespace {

Status Fail(DecodeReport* report, FrameError e, const std::string& message) {
  if (report) {
    report->error = e;
    report->message = message;
  }
  return Status::Error(message);
}

std::string Warnings(int n) { return std::to_string(n) + (n == 1 ? " warning" : " warnings"); }

bool StartsWith(const std::uint8_t* data, std::size_t size, const char* magic, std::size_t n) {
  return size >= n && std::equal(data, data + n, reinterpret_cast<const std::uint8_t*>(magic));
}

// The formats handed to cv::imdecode: PNG, BMP, TIFF and PNM (P1-P6), told by the same
// signatures OpenCV's own decoders check, all of which OpenCV tries before its other decoders.
// Anything else is refused before OpenCV sees it: OpenCV would otherwise try every decoder it
// was built with, and some (GDCM's DICOM reader on Debian) abort the process on forged bytes
// instead of failing (fuzz/regressions/image).
bool IsDecodableByOpenCv(const std::uint8_t* d, std::size_t size) {
  if (StartsWith(d, size, "\x89PNG\r\n\x1a\n", 8)) return true;
  if (StartsWith(d, size, "BM", 2)) return true;
  if (StartsWith(d, size, "II\x2a\x00", 4) || StartsWith(d, size, "MM\x00\x2a", 4)) return true;
  return size >= 3 && d[0] == 'P' && d[1] >= '1' && d[1] <= '6' &&
         std::isspace(static_cast<unsigned char>(d[2]));
}

}  // namespace

Status DecodeGray(const std::uint8_t* data, std::size_t size, const std::string& what,
                  cv::Mat* gray, DecodeReport* report) {
  if (report) *report = DecodeReport();
  if (size == 0) return Fail(report, FrameError::kUnreadable, what + ": empty file (0 bytes)");
  cv::Mat decoded;
  if (io_internal::LooksLikeJpeg(data, size)) {
    const io_internal::JpegResult j = io_internal::DecodeJpeg(data, size, kMaxImageSide, &decoded);
    if (j.kind == io_internal::JpegResult::kError) {
      if (j.message.rfind("image is ", 0) == 0)
        return Fail(report, FrameError::kUnsupported, what + ": " + j.message);
      return Fail(report, FrameError::kUnreadable,
                  what + ": not a readable image (libjpeg: " + j.message + ")");
    }
    if (j.kind == io_internal::JpegResult::kOk && j.warnings > 0 && report) {
      report->warnings = j.warnings;
      report->error = j.truncated ? FrameError::kTruncated : FrameError::kCorrupt;
      report->message = what + ": " + j.message + " (libjpeg, " + Warnings(j.warnings) + ")" +
                        (j.truncated ? "; the missing rows are filled with grey" : "");
    }
  }
  if (decoded.empty()) {  // not a JPEG, or one libjpeg leaves to OpenCV (CMYK)
    if (!io_internal::LooksLikeJpeg(data, size) && !IsDecodableByOpenCv(data, size))
      return Fail(report, FrameError::kUnreadable,
                  what + ": not a readable image (not a JPEG, PNG, BMP, TIFF or PNM file)");
    try {
      const cv::Mat bytes(1, static_cast<int>(size), CV_8UC1, const_cast<std::uint8_t*>(data));
      decoded = cv::imdecode(bytes, cv::IMREAD_UNCHANGED);
    } catch (const cv::Exception& e) {
      return Fail(report, FrameError::kUnreadable,
                  what + ": not a readable image (" + e.what() + ")");
    }
    if (decoded.empty())
      return Fail(report, FrameError::kUnreadable,
                  what + ": not a readable image (truncated or not an image)");
  }
  if (decoded.type() == CV_8UC1 && decoded.cols <= kMaxImageSide && decoded.rows <= kMaxImageSide) {
    *gray = decoded;  // already grey: no copy
    return Status::Ok();
  }
  const Status s = ToGray(decoded, what, gray);
  if (!s.ok()) return Fail(report, FrameError::kUnsupported, s.message());
  return Status::Ok();
}

Status LoadGray(const std::string& path, cv::Mat* gray, DecodeReport* report) {
  if (report) *report = DecodeReport();
  std::error_code ec;
  if (!std::filesystem::exists(path, ec))
    return Fail(report, FrameError::kUnreadable, path + ": no such file");
  if (std::filesystem::is_directory(path, ec))
    return Fail(report, FrameError::kUnreadable, path + ": is a folder");
  const auto size = std::filesystem::file_size(path, ec);
  if (ec)
    return Fail(report, FrameError::kUnreadable, path + ": cannot read (" + ec.message() + ")");
  if (size == 0) return Fail(report, FrameError::kUnreadable, path + ": empty file (0 bytes)");
  std::ifstream in(path, std::ios::binary);
  if (!in) return Fail(report, FrameError::kUnreadable, path + ": cannot open for reading");
  std::vector<uchar> bytes(static_cast<size_t>(size));
  in.read(reinterpret_cast<char*>(bytes.data()), static_cast<std::streamsize>(size));
  if (!in) return Fail(report, FrameError::kUnreadable, path + ": read failed");
  return DecodeGray(bytes.data(), bytes.size(), path, gray, report);
}

ImageView ViewOf(const cv::Mat& gray) {
  if (gray.empty() || gray.type() != CV_8UC1) return ImageView();
  return ImageView(gray.data, gray.cols, gray.rows, static_cast<std::ptrdiff_t>(gray.step));
}

bool LooksLikeVideo(const std::string& path) {
  std::string ext = std::filesystem::path(path).extension().string();
  std::transform(ext.begin(), ext.end(), ext.begin(),
                 [](unsigned char c) { return static_cast<char>(std::tolower(c)); });
  for (const char* v : {".avi", ".mp4", ".mkv", ".mov", ".webm", ".m4v", ".mpg", ".mpeg"})
    if (ext == v) return true;
  return false;
}

}  // namespace deck
