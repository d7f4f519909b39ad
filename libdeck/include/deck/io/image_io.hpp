/// \file
/// \brief Image and video loading as 8-bit grayscale, with errors that name the file.
///
/// Conversion rule: 8-bit grayscale is taken as is; 8-bit BGR or BGRA (the MBZIRC JPEGs have
/// three identical channels) is converted with OpenCV's luma weights; any other depth
/// (16-bit, float) or a 2-channel image is rejected with a message, never guessed.
///
/// \code
///   cv::Mat gray;
///   deck::Status s = deck::LoadGray("frame0001.jpg", &gray);
///   if (!s.ok()) std::cerr << s.message() << "\n";   // "frame0001.jpg: not a readable image"
/// \endcode
#pragma once

#include <memory>
#include <opencv2/core/mat.hpp>
#include <string>

#include "deck/core/image_view.hpp"
#include "deck/core/status.hpp"

namespace deck {

/// Largest image side accepted (px); larger files are rejected as implausible camera frames.
constexpr int kMaxImageSide = 16384;

/// Reads an image file as 8-bit grayscale into *gray.
Status LoadGray(const std::string& path, cv::Mat* gray);
/// Converts a decoded image (any OpenCV type) to 8-bit grayscale by the rule above; `what`
/// names the source in the error message.
Status ToGray(const cv::Mat& image, const std::string& what, cv::Mat* gray);
/// A view of a CV_8UC1 matrix.
ImageView ViewOf(const cv::Mat& gray);

/// True when the path names a file that OpenCV should read as video (by extension).
bool LooksLikeVideo(const std::string& path);

/// Frames of a video file, in order, as grayscale.
class VideoReader {
 public:
  VideoReader();
  ~VideoReader();
  /// Opens the file; the message names it when it cannot be opened or decoded.
  Status Open(const std::string& path);
  /// Next frame; returns false at the end of the stream (or on a frame that fails to decode,
  /// after which `error()` says so).
  bool Next(cv::Mat* gray);
  int frame_index() const { return index_; }
  /// Number of frames announced by the container (may be wrong or 0).
  int announced_frames() const;
  double fps() const;
  const std::string& error() const { return error_; }

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
  int index_ = -1;
  std::string error_;
};

}  // namespace deck
