// Baseline deck detector: Canny + contours + cv::fitEllipseAMS, largest plausible ellipse.
// It is the placeholder the evaluation harness runs until the arc-based detector lands.
#include "deck/detector.hpp"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <opencv2/imgproc.hpp>

#include "deck/core/status.hpp"

namespace deck {

bool DeckDetectorParams::IsValid(std::string* why) const {
  auto fail = [why](const char* m) {
    if (why) *why = m;
    return false;
  };
  if (!(min_semi_axis_px >= 1.0)) return fail("min_semi_axis_px must be >= 1");
  if (!(min_confidence >= 0.0 && min_confidence <= 1.0))
    return fail("min_confidence must be in [0, 1]");
  return true;
}

std::vector<std::pair<std::string, double>> DeckDetectorParams::ToList() const {
  return {{"min_semi_axis_px", min_semi_axis_px}, {"min_confidence", min_confidence}};
}

struct DeckDetector::Impl {
  DeckDetectorParams params;
  cv::Mat edges;
  std::vector<std::vector<cv::Point>> contours;
};

DeckDetector::DeckDetector(const DeckDetectorParams& params) : impl_(new Impl) {
  std::string why;
  DECK_ENSURE(params.IsValid(&why), why.c_str());
  impl_->params = params;
}
DeckDetector::~DeckDetector() = default;
DeckDetector::DeckDetector(DeckDetector&&) noexcept = default;
DeckDetector& DeckDetector::operator=(DeckDetector&&) noexcept = default;

const DeckDetectorParams& DeckDetector::params() const { return impl_->params; }

DeckDetection DeckDetector::Detect(const ImageView& image, DetectionStats* stats) noexcept {
  return Detect(image, RectI{0, 0, image.width, image.height}, stats);
}

DeckDetection DeckDetector::Detect(const ImageView& image, const RectI& roi_in,
                                   DetectionStats* stats) noexcept {
  const auto t0 = std::chrono::steady_clock::now();
  DeckDetection best;
  if (image.empty() || image.width < 8 || image.height < 8) return best;
  const int x0 = std::max(0, roi_in.x), y0 = std::max(0, roi_in.y);
  const int x1 = std::min(image.width, roi_in.x + roi_in.width);
  const int y1 = std::min(image.height, roi_in.y + roi_in.height);
  if (x1 - x0 < 8 || y1 - y0 < 8) return best;
  const cv::Mat full(image.height, image.width, CV_8UC1, const_cast<std::uint8_t*>(image.data),
                     static_cast<size_t>(image.stride_bytes));
  const cv::Mat roi = full(cv::Rect(x0, y0, x1 - x0, y1 - y0));
  cv::Canny(roi, impl_->edges, 50, 150);
  cv::findContours(impl_->edges, impl_->contours, cv::RETR_LIST, cv::CHAIN_APPROX_NONE);
  double best_area = 0;
  for (const auto& c : impl_->contours) {
    if (c.size() < 20) continue;
    const cv::RotatedRect r = cv::fitEllipseAMS(c);
    const double a = r.size.width / 2, b = r.size.height / 2;
    if (!(std::min(a, b) >= impl_->params.min_semi_axis_px)) continue;
    if (std::min(a, b) / std::max(a, b) < 0.3) continue;
    const double area = a * b;
    if (area > best_area) {
      best_area = area;
      best.found = true;
      best.ellipse = Ellipse{r.center.x + x0, r.center.y + y0, a, b, r.angle * M_PI / 180.0};
      best.confidence = 0.5;
    }
  }
  if (stats) {
    *stats = DetectionStats();
    stats->chains = static_cast<int>(impl_->contours.size());
    stats->total_ms =
        std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - t0).count();
  }
  return best;
}

}  // namespace deck
