#include "deck/io/image_io.hpp"

#include <algorithm>
#include <cctype>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <opencv2/imgcodecs.hpp>
#include <opencv2/imgproc.hpp>
#include <opencv2/videoio.hpp>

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

Status LoadGray(const std::string& path, cv::Mat* gray) {
  std::error_code ec;
  if (!std::filesystem::exists(path, ec)) return Status::Error(path + ": no such file");
  if (std::filesystem::is_directory(path, ec)) return Status::Error(path + ": is a folder");
  const auto size = std::filesystem::file_size(path, ec);
  if (ec) return Status::Error(path + ": cannot read (" + ec.message() + ")");
  if (size == 0) return Status::Error(path + ": empty file (0 bytes)");
  std::ifstream in(path, std::ios::binary);
  if (!in) return Status::Error(path + ": cannot open for reading");
  std::vector<uchar> bytes(static_cast<size_t>(size));
  in.read(reinterpret_cast<char*>(bytes.data()), static_cast<std::streamsize>(size));
  if (!in) return Status::Error(path + ": read failed");
  cv::Mat decoded;
  try {
    decoded = cv::imdecode(bytes, cv::IMREAD_UNCHANGED);
  } catch (const cv::Exception& e) {
    return Status::Error(path + ": not a readable image (" + e.what() + ")");
  }
  if (decoded.empty())
    return Status::Error(path + ": not a readable image (truncated or not an image)");
  return ToGray(decoded, path, gray);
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

struct VideoReader::Impl {
  cv::VideoCapture cap;
  cv::Mat frame;
  std::string path;
};

VideoReader::VideoReader() : impl_(new Impl) {}
VideoReader::~VideoReader() = default;

Status VideoReader::Open(const std::string& path) {
  impl_->path = path;
  index_ = -1;
  error_.clear();
  std::error_code ec;
  if (!std::filesystem::is_regular_file(path, ec)) return Status::Error(path + ": no such file");
  try {
    if (!impl_->cap.open(path, cv::CAP_FFMPEG))
      return Status::Error(path + ": cannot open as video (unknown format or codec)");
  } catch (const cv::Exception& e) {
    return Status::Error(path + ": cannot open as video (" + e.what() + ")");
  }
  return Status::Ok();
}

bool VideoReader::Next(cv::Mat* gray) {
  if (!impl_->cap.isOpened()) return false;
  try {
    if (!impl_->cap.read(impl_->frame) || impl_->frame.empty()) {
      const int announced = announced_frames();
      if (announced > 0 && index_ + 1 < announced)
        error_ = impl_->path + ": video ended early at frame " + std::to_string(index_ + 1) +
                 " of " + std::to_string(announced) + " announced";
      return false;
    }
  } catch (const cv::Exception& e) {
    error_ = impl_->path + ": frame " + std::to_string(index_ + 1) + " failed to decode (" +
             e.what() + ")";
    return false;
  }
  ++index_;
  const Status s = ToGray(impl_->frame, impl_->path + " frame " + std::to_string(index_), gray);
  if (!s.ok()) {
    error_ = s.message();
    return false;
  }
  return true;
}

int VideoReader::announced_frames() const {
  if (!impl_->cap.isOpened()) return 0;
  // Containers can announce anything (a forged header gives -9e18): keep plausible counts only.
  const double n = impl_->cap.get(cv::CAP_PROP_FRAME_COUNT);
  return std::isfinite(n) && n >= 0 && n <= 1e9 ? static_cast<int>(n) : 0;
}
double VideoReader::fps() const {
  return impl_->cap.isOpened() ? impl_->cap.get(cv::CAP_PROP_FPS) : 0.0;
}

}  // namespace deck
