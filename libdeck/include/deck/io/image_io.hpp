/// \file
/// \brief Image and video loading as 8-bit grayscale, with errors that name the file and
/// decoder warnings that are counted and attributed to it.
///
/// Conversion rule: 8-bit grayscale is taken as is; 8-bit BGR or BGRA (the MBZIRC JPEGs have
/// three identical channels) is converted with OpenCV's luma weights; any other depth
/// (16-bit, float) or a 2-channel image is rejected with a message, never guessed.
///
/// Decoders: JPEG files are decoded with libjpeg(-turbo) directly, with an error manager of
/// deck's own, so that its warnings ("Corrupt JPEG data: ...", "Premature end of JPEG file")
/// are counted and reported with the file's name instead of being printed anonymously on
/// stderr; the pixels are those OpenCV's JPEG decoder gives (same library, same settings).
/// PNG, BMP, TIFF and PNM go through `cv::imdecode`; any other content is refused as
/// unreadable before OpenCV sees it (some of OpenCV's optional decoders abort on forged
/// bytes). Videos are read with FFmpeg (libavformat,
/// libavcodec, libswscale) directly: every frame is converted at its own decoded size, and a
/// stream whose frames do not have the size its header declares is refused (OpenCV 4.6's
/// FFmpeg capture sizes its output from the header but its buffer from the decoder, and reads
/// past that buffer on such a stream; see docs/robustness.md).
///
/// \code
///   cv::Mat gray;
///   deck::DecodeReport report;
///   deck::Status s = deck::LoadGray("frame0001.jpg", &gray, &report);
///   if (!s.ok()) std::cerr << s.message() << "\n";   // "frame0001.jpg: not a readable image"
///   else if (report.error != deck::FrameError::kNone) std::cerr << report.message << "\n";
/// \endcode
#pragma once

#include <cstddef>
#include <cstdint>
#include <memory>
#include <opencv2/core/mat.hpp>
#include <string>
#include <vector>

#include "deck/core/image_view.hpp"
#include "deck/core/status.hpp"

namespace deck {

/// Largest image side accepted (px); larger files are rejected as implausible camera frames.
constexpr int kMaxImageSide = 16384;

/// What reading one frame met; the `error` column of `deckbench run`/`eval` results
/// (deck/io/results.hpp), whose values are the `ToString` names.
enum class FrameError {
  kNone,         ///< "": read cleanly
  kUnreadable,   ///< "unreadable": missing, empty, not an image or not decodable; no pixels
  kUnsupported,  ///< "unsupported": decoded, but a pixel format the rule rejects (16-bit, ...)
  kTruncated,    ///< "truncated": the data ends early; the decoder filled the rest (grey)
  kCorrupt,      ///< "corrupt": the decoder met corrupt data and recovered; pixels may be wrong
};
/// "", "unreadable", "unsupported", "truncated", "corrupt".
const char* ToString(FrameError e);
/// True when the frame has pixels to work on (none, truncated or corrupt).
inline bool HasPixels(FrameError e) {
  return e == FrameError::kNone || e == FrameError::kTruncated || e == FrameError::kCorrupt;
}

/// How one frame was decoded.
struct DecodeReport {
  FrameError error = FrameError::kNone;
  int warnings = 0;     ///< decoder warnings met on this frame (libjpeg, FFmpeg)
  std::string message;  ///< the error, or the first warning, naming the file; empty if none
};

/// Reads an image file as 8-bit grayscale into *gray. Truncated or corrupt JPEG data is not
/// an error (the decoded pixels are returned) but is described in `*report` when given.
Status LoadGray(const std::string& path, cv::Mat* gray, DecodeReport* report = nullptr);
/// The same on an encoded image in memory (e.g. a compressed image message); `what` names it.
Status DecodeGray(const std::uint8_t* data, std::size_t size, const std::string& what,
                  cv::Mat* gray, DecodeReport* report = nullptr);
/// Converts a decoded image (any OpenCV type) to 8-bit grayscale by the rule above; `what`
/// names the source in the error message.
Status ToGray(const cv::Mat& image, const std::string& what, cv::Mat* gray);
/// A view of a CV_8UC1 matrix.
ImageView ViewOf(const cv::Mat& gray);

/// True when the path names a file that should be read as video (by extension).
bool LooksLikeVideo(const std::string& path);

/// Frames of a video file, in order, as grayscale (FFmpeg; one decoding thread).
///
/// A packet that fails to decode is skipped and recorded in `warnings()` (the run goes on);
/// FFmpeg's own warnings met while reading are recorded there too, with the file's name, and
/// not printed. A frame decoded with concealed errors comes with `FrameError::kCorrupt`.
/// The stream stops, with `error()` saying why, at a frame whose size differs from the size
/// the stream declares, after 64 undecodable packets in a row, and when the file ends before
/// the frame count it announced.
class VideoReader {
 public:
  VideoReader();
  ~VideoReader();
  VideoReader(VideoReader&&) noexcept;
  VideoReader& operator=(VideoReader&&) noexcept;
  /// Opens the file; the message names it when it cannot be opened or has no video stream.
  Status Open(const std::string& path);
  /// Next frame; returns false at the end of the stream or when it stops (see `error()`).
  /// `report` (optional) describes this frame's decoding.
  bool Next(cv::Mat* gray, DecodeReport* report = nullptr);
  /// 0-based index of the last frame returned (-1 before the first).
  int frame_index() const { return index_; }
  /// Presentation time of the last frame returned, s from the stream's start (NaN when the
  /// stream gives none).
  double frame_time_s() const;
  /// Number of frames announced by the container (0 when absent or implausible).
  int announced_frames() const;
  /// Average frame rate declared by the stream, frames/s (0 when absent or implausible).
  double fps() const;
  /// Width and height the stream declares, px.
  int width() const;
  int height() const;
  /// Why the stream stopped before its end; empty at a clean end.
  const std::string& error() const { return error_; }
  /// Decoder problems met so far that were not fatal (skipped packets, FFmpeg warnings),
  /// each naming the file.
  const std::vector<std::string>& warnings() const;

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
  int index_ = -1;
  std::string error_;
};

}  // namespace deck
