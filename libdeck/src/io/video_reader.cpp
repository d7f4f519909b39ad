// deck::VideoReader on FFmpeg (libavformat, libavcodec, libswscale) directly. OpenCV 4.6's
// FFmpeg capture allocates its BGR buffer at the decoder's size but hands out a Mat of the
// size the container declares; on a stream whose header lies (fuzz finding 6, a forged MJPEG
// AVI) that Mat reaches past the buffer. Here every frame is converted at its own decoded
// size into a buffer of that size, and a frame whose size differs from the declared one stops
// the stream with a message.
#include <atomic>
#include <cmath>
#include <cstdarg>
#include <cstring>
#include <filesystem>
#include <mutex>
#include <opencv2/imgproc.hpp>
#include <string>
#include <vector>

#include "deck/io/image_io.hpp"

extern "C" {
#include <libavcodec/avcodec.h>
#include <libavformat/avformat.h>
#include <libavutil/log.h>
#include <libavutil/pixdesc.h>
#include <libswscale/swscale.h>
}

namespace deck {
namespace {

constexpr int kMaxBadPacketsInARow = 64;
constexpr size_t kMaxKeptWarnings = 200;

// FFmpeg's log messages met while a reader works on this thread go to that reader, with its
// file's name, instead of stderr. The callback is process-wide (FFmpeg has one); messages
// outside a reader's calls go to FFmpeg's default callback as before.
struct LogSink {
  std::string path;
  std::vector<std::string>* warnings = nullptr;
  int count = 0;        // warnings since the sink was last read (for the next frame)
  int codec_count = 0;  // of those, from the decoder
  std::string first;    // the first of those
  std::string pending;  // a line FFmpeg has not finished yet
  // While probing the stream (avformat_find_stream_info), FFmpeg decodes a first frame with
  // its own decoder on a possibly partial packet ("EOI missing, emulating" on any MJPEG AVI):
  // the decoder's messages of that probe are dropped; the frame is decoded again later.
  bool drop_codec = false;
};
thread_local LogSink* tl_sink = nullptr;

void LogCallback(void* avcl, int level, const char* fmt, va_list vl) {
  LogSink* sink = tl_sink;
  if (sink == nullptr) {
    av_log_default_callback(avcl, level, fmt, vl);
    return;
  }
  if (level > AV_LOG_WARNING) return;  // info and debug from our own calls: not kept
  char line[1024];
  int print_prefix = 0;
  av_log_format_line2(avcl, level, fmt, vl, line, sizeof(line), &print_prefix);
  sink->pending += line;
  if (sink->pending.empty() || sink->pending.back() != '\n') return;
  while (!sink->pending.empty() && (sink->pending.back() == '\n' || sink->pending.back() == ' '))
    sink->pending.pop_back();
  const AVClass* cls = avcl != nullptr ? *static_cast<const AVClass* const*>(avcl) : nullptr;
  const bool from_codec = cls != nullptr && cls == avcodec_get_class();
  if (from_codec && sink->drop_codec) {
    sink->pending.clear();
    return;
  }
  const char* who = cls != nullptr && cls->item_name != nullptr ? cls->item_name(avcl) : nullptr;
  const std::string msg =
      sink->path + ": FFmpeg " + (who != nullptr ? std::string(who) + ": " : "") + sink->pending;
  sink->pending.clear();
  if (from_codec) ++sink->codec_count;
  if (sink->count++ == 0) sink->first = msg;
  if (sink->warnings->size() < kMaxKeptWarnings) sink->warnings->push_back(msg);
}

void InstallLogCallback() {
  static std::once_flag once;
  std::call_once(once, [] { av_log_set_callback(LogCallback); });
}

// Sets the thread's sink for the duration of a call.
class SinkScope {
 public:
  explicit SinkScope(LogSink* s) : previous_(tl_sink) { tl_sink = s; }
  ~SinkScope() { tl_sink = previous_; }
  SinkScope(const SinkScope&) = delete;
  SinkScope& operator=(const SinkScope&) = delete;

 private:
  LogSink* previous_;
};

std::string AvError(int code) {
  char buf[AV_ERROR_MAX_STRING_SIZE] = {0};
  av_strerror(code, buf, sizeof(buf));
  return buf;
}

// 8-bit luma in the first plane, one byte per sample (planar and semi-planar YUV, gray).
bool HasLumaPlane(AVPixelFormat f) {
  const AVPixFmtDescriptor* d = av_pix_fmt_desc_get(f);
  if (d == nullptr || (d->flags & (AV_PIX_FMT_FLAG_RGB | AV_PIX_FMT_FLAG_PAL |
                                   AV_PIX_FMT_FLAG_HWACCEL | AV_PIX_FMT_FLAG_BITSTREAM)))
    return false;
  return d->nb_components >= 1 && d->comp[0].plane == 0 && d->comp[0].depth == 8 &&
         d->comp[0].step == 1 && d->comp[0].offset == 0 && d->comp[0].shift == 0;
}

bool FullRange(const AVFrame* f) {
  switch (static_cast<AVPixelFormat>(f->format)) {
    case AV_PIX_FMT_YUVJ420P:
    case AV_PIX_FMT_YUVJ422P:
    case AV_PIX_FMT_YUVJ444P:
    case AV_PIX_FMT_YUVJ440P:
    case AV_PIX_FMT_YUVJ411P:
      return true;
    case AV_PIX_FMT_GRAY8:
      return f->color_range != AVCOL_RANGE_MPEG;
    default:
      return f->color_range == AVCOL_RANGE_JPEG;
  }
}

}  // namespace

struct VideoReader::Impl {
  AVFormatContext* fmt = nullptr;
  AVCodecContext* codec = nullptr;
  AVPacket* packet = nullptr;
  AVFrame* frame = nullptr;
  SwsContext* sws = nullptr;
  int stream = -1;
  int width = 0, height = 0;  // declared
  double time_base_s = 0.0;
  int64_t start_pts = 0;
  double frame_time_s = NAN;
  bool flushing = false, ended = false;
  int bad_in_a_row = 0, bad_packets = 0, packets = 0;
  bool last_packet_bad = false;
  std::vector<std::string> warnings;
  LogSink sink;
  cv::Mat bgr;
  std::uint8_t expand[256];  // limited-range (16-235) luma to full range

  Impl() {
    for (int v = 0; v < 256; ++v) {
      const double y = std::round((v - 16) * 255.0 / 219.0);
      expand[v] = static_cast<std::uint8_t>(y < 0 ? 0 : y > 255 ? 255 : y);
    }
  }
  ~Impl() { Close(); }

  void Close() {
    SinkScope scope(&sink);  // what FFmpeg says while closing belongs to this reader too
    sws_freeContext(sws);
    sws = nullptr;
    av_frame_free(&frame);
    av_packet_free(&packet);
    avcodec_free_context(&codec);
    avformat_close_input(&fmt);
    stream = -1;
    width = height = 0;
    frame_time_s = NAN;
    flushing = ended = false;
    bad_in_a_row = bad_packets = packets = 0;
    last_packet_bad = false;
    warnings.clear();
    sink = LogSink();
    sink.warnings = &warnings;
  }

  // Converts the decoded frame to grey at its own size.
  bool ToGray(cv::Mat* gray, std::string* why) {
    const int w = frame->width, h = frame->height;
    const auto f = static_cast<AVPixelFormat>(frame->format);
    gray->create(h, w, CV_8UC1);
    if (HasLumaPlane(f)) {
      const bool full = FullRange(frame);
      for (int y = 0; y < h; ++y) {
        const std::uint8_t* src =
            frame->data[0] + static_cast<std::ptrdiff_t>(y) * frame->linesize[0];
        std::uint8_t* dst = gray->ptr<std::uint8_t>(y);
        if (full) {
          std::memcpy(dst, src, static_cast<size_t>(w));
        } else {
          for (int x = 0; x < w; ++x) dst[x] = expand[src[x]];
        }
      }
      return true;
    }
    // Other formats (RGB, packed YUV, palettes, > 8 bits): to BGR, then deck's luma rule.
    sws = sws_getCachedContext(sws, w, h, f, w, h, AV_PIX_FMT_BGR24, SWS_BILINEAR, nullptr, nullptr,
                               nullptr);
    if (sws == nullptr) {
      *why = std::string("pixel format ") +
             (av_get_pix_fmt_name(f) ? av_get_pix_fmt_name(f) : "?") + " cannot be converted";
      return false;
    }
    bgr.create(h, w, CV_8UC3);
    std::uint8_t* dst[4] = {bgr.data, nullptr, nullptr, nullptr};
    int dst_stride[4] = {static_cast<int>(bgr.step), 0, 0, 0};
    sws_scale(sws, frame->data, frame->linesize, 0, h, dst, dst_stride);
    cv::cvtColor(bgr, *gray, cv::COLOR_BGR2GRAY);
    return true;
  }
};

VideoReader::VideoReader() : impl_(new Impl) { impl_->sink.warnings = &impl_->warnings; }
VideoReader::~VideoReader() = default;
VideoReader::VideoReader(VideoReader&&) noexcept = default;
VideoReader& VideoReader::operator=(VideoReader&&) noexcept = default;

Status VideoReader::Open(const std::string& path) {
  Impl& m = *impl_;
  m.Close();
  index_ = -1;
  error_.clear();
  m.sink.path = path;
  std::error_code ec;
  if (!std::filesystem::exists(path, ec)) return Status::Error(path + ": no such file");
  if (!std::filesystem::is_regular_file(path, ec))
    return Status::Error(path + ": not a regular file");
  InstallLogCallback();
  SinkScope scope(&m.sink);
  // "file:" keeps FFmpeg from reading a name like "pipe:0" or "concat:..." as a protocol.
  const std::string url = "file:" + path;
  int rc = avformat_open_input(&m.fmt, url.c_str(), nullptr, nullptr);
  if (rc < 0) {
    m.Close();
    return Status::Error(path + ": cannot open as video (" + AvError(rc) + ")");
  }
  m.sink.drop_codec = true;
  rc = avformat_find_stream_info(m.fmt, nullptr);
  m.sink.drop_codec = false;
  if (rc < 0) {
    m.Close();
    return Status::Error(path + ": cannot open as video (no stream information: " + AvError(rc) +
                         ")");
  }
  const AVCodec* decoder = nullptr;
  m.stream = av_find_best_stream(m.fmt, AVMEDIA_TYPE_VIDEO, -1, -1, &decoder, 0);
  if (m.stream < 0 || decoder == nullptr) {
    const std::string why =
        m.stream == AVERROR_DECODER_NOT_FOUND ? "no decoder for its codec" : "no video stream";
    m.Close();
    return Status::Error(path + ": cannot open as video (" + why + ")");
  }
  const AVStream* st = m.fmt->streams[m.stream];
  m.width = st->codecpar->width;
  m.height = st->codecpar->height;
  if (m.width < 0 || m.height < 0 || m.width > kMaxImageSide || m.height > kMaxImageSide) {
    const std::string size = std::to_string(m.width) + "x" + std::to_string(m.height);
    m.Close();
    return Status::Error(path + ": the video declares frames of " + size +
                         ", outside the supported 1.." + std::to_string(kMaxImageSide) +
                         " px per side");
  }
  m.codec = avcodec_alloc_context3(decoder);
  if (m.codec == nullptr || avcodec_parameters_to_context(m.codec, st->codecpar) < 0) {
    m.Close();
    return Status::Error(path + ": cannot open as video (decoder set-up failed)");
  }
  m.codec->thread_count = 1;  // frames and FFmpeg's messages stay on the calling thread
  rc = avcodec_open2(m.codec, decoder, nullptr);
  if (rc < 0) {
    m.Close();
    return Status::Error(path + ": cannot open as video (decoder " + decoder->name + ": " +
                         AvError(rc) + ")");
  }
  m.packet = av_packet_alloc();
  m.frame = av_frame_alloc();
  if (m.packet == nullptr || m.frame == nullptr) {
    m.Close();
    return Status::Error(path + ": out of memory opening the video");
  }
  m.time_base_s = av_q2d(st->time_base);
  m.start_pts = st->start_time != AV_NOPTS_VALUE ? st->start_time : 0;
  m.sink.count = m.sink.codec_count = 0;  // open-time warnings stay in warnings()
  return Status::Ok();
}

bool VideoReader::Next(cv::Mat* gray, DecodeReport* report) {
  Impl& m = *impl_;
  if (report) *report = DecodeReport();
  if (m.codec == nullptr || m.ended) return false;
  SinkScope scope(&m.sink);
  const std::string& path = m.sink.path;
  for (;;) {
    int rc = avcodec_receive_frame(m.codec, m.frame);
    if (rc == 0) {
      const int w = m.frame->width, h = m.frame->height;
      if (m.width == 0 || m.height == 0) {  // the container declared none: the first frame's
        m.width = w;
        m.height = h;
      }
      if (w != m.width || h != m.height) {
        error_ = path + ": frame " + std::to_string(index_ + 1) + " is " + std::to_string(w) + "x" +
                 std::to_string(h) + " but the stream declares " + std::to_string(m.width) + "x" +
                 std::to_string(m.height) +
                 " px: refused (a forged or corrupt stream; the rest is not read)";
        m.ended = true;
        av_frame_unref(m.frame);
        return false;
      }
      std::string why;
      if (!m.ToGray(gray, &why)) {
        error_ = path + ": frame " + std::to_string(index_ + 1) + ": " + why;
        m.ended = true;
        av_frame_unref(m.frame);
        return false;
      }
      ++index_;
      const int64_t ts = m.frame->best_effort_timestamp;
      m.frame_time_s = ts == AV_NOPTS_VALUE ? NAN : (ts - m.start_pts) * m.time_base_s;
      const bool concealed =
          m.frame->decode_error_flags != 0 || (m.frame->flags & AV_FRAME_FLAG_CORRUPT) != 0;
      if (report && (concealed || m.sink.codec_count > 0)) {
        report->error = FrameError::kCorrupt;
        report->warnings = std::max(1, m.sink.codec_count);
        report->message = m.sink.codec_count > 0 ? m.sink.first
                                                 : path + ": frame " + std::to_string(index_) +
                                                       ": the decoder concealed errors in it";
      }
      m.sink.count = m.sink.codec_count = 0;
      av_frame_unref(m.frame);
      return true;
    }
    if (rc == AVERROR_EOF) {
      m.ended = true;
      const int announced = announced_frames();
      // Frames missing beyond the skipped packets, or a last packet that did not decode (a cut
      // file): the video ended early. A packet skipped in the middle is only a warning.
      const int missing = announced - (index_ + 1);
      if (announced > 0 && missing > 0 && (missing > m.bad_packets || m.last_packet_bad)) {
        error_ = path + ": video ended early at frame " + std::to_string(index_ + 1) + " of " +
                 std::to_string(announced) + " announced";
        if (m.bad_packets > 0)
          error_ += " (" + std::to_string(m.bad_packets) + " packets could not be decoded)";
      }
      return false;
    }
    if (rc != AVERROR(EAGAIN)) {
      error_ = path + ": frame " + std::to_string(index_ + 1) + " failed to decode (" +
               AvError(rc) + ")";
      m.ended = true;
      return false;
    }
    // The decoder wants input.
    if (m.flushing) {
      m.ended = true;
      return false;
    }
    rc = av_read_frame(m.fmt, m.packet);
    if (rc < 0) {  // end of file (or a read error): drain the decoder
      if (rc != AVERROR_EOF && m.warnings.size() < kMaxKeptWarnings)
        m.warnings.push_back(path + ": read stopped (" + AvError(rc) + ")");
      m.flushing = true;
      avcodec_send_packet(m.codec, nullptr);
      continue;
    }
    if (m.packet->stream_index != m.stream) {
      av_packet_unref(m.packet);
      continue;
    }
    ++m.packets;
    rc = avcodec_send_packet(m.codec, m.packet);
    av_packet_unref(m.packet);
    m.last_packet_bad = rc < 0 && rc != AVERROR(EAGAIN);
    if (m.last_packet_bad) {
      ++m.bad_packets;
      if (m.warnings.size() < kMaxKeptWarnings)
        m.warnings.push_back(path + ": packet " + std::to_string(m.packets - 1) + " (after frame " +
                             std::to_string(index_) + ") could not be decoded and is skipped (" +
                             AvError(rc) + ")");
      m.sink.count = m.sink.codec_count = 0;  // its messages belong to the skipped packet
      if (++m.bad_in_a_row >= kMaxBadPacketsInARow) {
        error_ = path + ": " + std::to_string(m.bad_in_a_row) +
                 " packets in a row could not be decoded; the rest is not read";
        m.ended = true;
        return false;
      }
      continue;
    }
    m.bad_in_a_row = 0;
  }
}

double VideoReader::frame_time_s() const { return impl_->frame_time_s; }

int VideoReader::announced_frames() const {
  if (impl_->fmt == nullptr || impl_->stream < 0) return 0;
  const int64_t n = impl_->fmt->streams[impl_->stream]->nb_frames;
  return n > 0 && n <= 1000000000 ? static_cast<int>(n) : 0;
}

double VideoReader::fps() const {
  if (impl_->fmt == nullptr || impl_->stream < 0) return 0.0;
  const AVStream* st = impl_->fmt->streams[impl_->stream];
  double f = av_q2d(st->avg_frame_rate);
  if (!(std::isfinite(f) && f > 0.0 && f <= 10000.0)) f = av_q2d(st->r_frame_rate);
  return std::isfinite(f) && f > 0.0 && f <= 10000.0 ? f : 0.0;
}

int VideoReader::width() const { return impl_->width; }
int VideoReader::height() const { return impl_->height; }
const std::vector<std::string>& VideoReader::warnings() const { return impl_->warnings; }

}  // namespace deck
