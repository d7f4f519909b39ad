#include "common.hpp"

#include <unistd.h>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <opencv2/imgproc.hpp>

namespace deckbench {
namespace fs = std::filesystem;

Progress::Progress(std::string label, size_t total)
    : label_(std::move(label)), total_(total), enabled_(isatty(fileno(stderr)) != 0) {}

void Progress::Step(size_t done) {
  if (!enabled_ || total_ == 0) return;
  const int pct = static_cast<int>(100 * done / total_);
  if (pct == last_percent_) return;
  last_percent_ = pct;
  const int width = 30, filled = pct * width / 100;
  std::fprintf(stderr, "\r%-28.28s [%s%s] %3d%% (%zu/%zu)", label_.c_str(),
               std::string(static_cast<size_t>(filled), '#').c_str(),
               std::string(static_cast<size_t>(width - filled), '.').c_str(), pct, done, total_);
  std::fflush(stderr);
}

void Progress::Finish() {
  if (!enabled_) return;
  std::fprintf(stderr, "\r%*s\r", 80, "");
  std::fflush(stderr);
}

nlohmann::json MetricsToJson(const deck::Metrics& m) {
  return {
      {"frames", m.frames},
      {"tp", m.tp},
      {"fp", m.fp},
      {"fn", m.fn},
      {"tn", m.tn},
      {"positives", m.positives},
      {"negatives", m.negatives},
      {"precision", m.precision},
      {"recall", m.recall},
      {"f1", m.f1},
      {"fp_rate_no_target", m.fp_rate_no_target},
      {"center_error_px_median", m.center_error_px_median},
      {"axis_error_pct_median", m.axis_error_pct_median},
      {"recall_border_cut", m.recall_border_cut},
      {"frames_border_cut", m.frames_border_cut},
      {"frames_unannotated", m.frames_unannotated},
      {"detected_unannotated", m.detected_unannotated},
      {"frames_failed", m.frames_failed},
      {"latency_ms",
       {{"median", m.latency_ms.median},
        {"p95", m.latency_ms.p95},
        {"p99", m.latency_ms.p99},
        {"max", m.latency_ms.max}}},
  };
}

nlohmann::json ParamsToJson(const deck::DeckDetectorParams& p) {
  nlohmann::json j = nlohmann::json::object();
  for (const auto& [name, value] : p.ToList()) j[name] = value;
  return j;
}

bool WriteTextFile(const std::string& path, const std::string& text, std::string* error) {
  std::ofstream out(path, std::ios::binary | std::ios::trunc);
  if (!out) {
    *error = path + ": cannot open for writing";
    return false;
  }
  out << text;
  out.close();
  if (!out) {
    *error = path + ": write failed";
    return false;
  }
  return true;
}

bool MakeDirs(const std::string& path, std::string* error) {
  std::error_code ec;
  fs::create_directories(path, ec);
  if (ec || !fs::is_directory(path, ec)) {
    *error = path + ": cannot create folder (" + (ec ? ec.message() : "not a folder") + ")";
    return false;
  }
  return true;
}

bool CheckWritable(const std::string& path, std::string* error) {
  fs::path p(path);
  fs::path parent = p.has_parent_path() ? p.parent_path() : fs::path(".");
  std::error_code ec;
  if (!fs::is_directory(parent, ec)) {
    *error = path + ": cannot write (folder " + parent.string() + " does not exist)";
    return false;
  }
  if (fs::is_directory(p, ec)) {
    *error = path + ": cannot write (is a folder)";
    return false;
  }
  if (access(parent.c_str(), W_OK) != 0) {
    *error = path + ": cannot write (folder " + parent.string() + " is not writable)";
    return false;
  }
  return true;
}

void DrawEllipse(cv::Mat* bgr, const deck::Ellipse& e, const cv::Scalar& color, int thickness) {
  if (!e.IsValid()) return;
  const deck::AnnotatedEllipse a = deck::ToAnnotation(e);
  // cv::ellipse takes semi-axes and a shift for sub-pixel drawing.
  constexpr int kShift = 4;
  constexpr double kScale = 1 << kShift;
  const double big = 1e5;
  if (std::abs(a.cx) > big || std::abs(a.cy) > big || a.height > big) return;
  cv::ellipse(*bgr, cv::Point(cvRound(a.cx * kScale), cvRound(a.cy * kScale)),
              cv::Size(cvRound(a.width / 2 * kScale), cvRound(a.height / 2 * kScale)), a.angle_deg,
              0, 360, color, thickness, cv::LINE_AA, kShift);
  cv::drawMarker(*bgr, cv::Point(cvRound(a.cx), cvRound(a.cy)), color, cv::MARKER_CROSS, 8, 1);
}

cv::Mat ContactSheet(const std::vector<cv::Mat>& thumbs, const std::vector<cv::Scalar>& colors,
                     int columns) {
  if (thumbs.empty()) return cv::Mat();
  const int tw = thumbs[0].cols, th = thumbs[0].rows, pad = 3;
  const int n = static_cast<int>(thumbs.size());
  const int cols = std::min(columns, n), rows = (n + cols - 1) / cols;
  cv::Mat sheet(rows * (th + 2 * pad), cols * (tw + 2 * pad), CV_8UC3, cv::Scalar(40, 40, 40));
  for (int i = 0; i < n; ++i) {
    const int r = i / cols, c = i % cols;
    cv::Rect cell(c * (tw + 2 * pad), r * (th + 2 * pad), tw + 2 * pad, th + 2 * pad);
    sheet(cell).setTo(colors[static_cast<size_t>(i)]);
    thumbs[static_cast<size_t>(i)].copyTo(sheet(cv::Rect(cell.x + pad, cell.y + pad, tw, th)));
  }
  return sheet;
}

}  // namespace deckbench
