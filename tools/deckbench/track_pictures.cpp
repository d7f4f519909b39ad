#include "track_pictures.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <opencv2/imgproc.hpp>

#include "common.hpp"

namespace deckbench {
namespace {

// Search colours (timeline search row and latency bars).
const cv::Scalar kFastColor(0, 190, 230);     // gold: the cheap ring-edge probe
const cv::Scalar kRoiColor(200, 200, 0);      // cyan: detector on the ROI (the ROI rectangle)
const cv::Scalar kFullColor(0, 0, 210);       // red: detector on the full frame
const cv::Scalar kRoiFullColor(140, 0, 140);  // purple: ROI, then the full frame
const cv::Scalar kNoSearchColor(215, 215, 215);
const cv::Scalar kFailedColor(0, 0, 0);
const cv::Scalar kCrossColor(255, 160, 0);  // kTrackColor
const cv::Scalar kTagColor(0, 230, 255);    // yellow
const cv::Scalar kInk(30, 30, 30);
const cv::Scalar kPaper(250, 250, 250);

constexpr int kFont = cv::FONT_HERSHEY_SIMPLEX;

std::string Fmt(const char* format, double v) {
  char buf[64];
  std::snprintf(buf, sizeof(buf), format, v);
  return buf;
}

cv::Scalar SearchColor(bool fast, bool roi, bool full) {
  if (fast) return kFastColor;
  if (roi && full) return kRoiFullColor;
  if (roi) return kRoiColor;
  if (full) return kFullColor;
  return kNoSearchColor;
}

bool Drawable(const deck::Ellipse& e) {
  const double big = 1e5;
  return e.IsValid() && std::abs(e.cx) < big && std::abs(e.cy) < big && e.a < big;
}

// Ellipse outline, dashed when `dashed` (every other segment of a 72-gon).
void DrawEllipseOutline(cv::Mat* bgr, const deck::Ellipse& e, const cv::Scalar& color,
                        int thickness, bool dashed) {
  if (!Drawable(e)) return;
  const deck::AnnotatedEllipse a = deck::ToAnnotation(e);
  std::vector<cv::Point> poly;
  cv::ellipse2Poly(cv::Point(cvRound(a.cx), cvRound(a.cy)),
                   cv::Size(std::max(1, cvRound(a.width / 2)), std::max(1, cvRound(a.height / 2))),
                   cvRound(a.angle_deg), 0, 360, 5, poly);
  for (size_t i = 0; i + 1 < poly.size(); ++i) {
    if (dashed && (i % 2 == 1)) continue;
    cv::line(*bgr, poly[i], poly[i + 1], color, thickness, cv::LINE_AA);
  }
}

void DrawCloseRange(cv::Mat* bgr, const deck::CloseRangeEstimate& c) {
  if (c.cross_found) {
    const cv::Point o(cvRound(c.cross_x_px), cvRound(c.cross_y_px));
    const double len = std::max(20.0, 5.0 * c.cross_half_width_px);
    const int arms = std::clamp(c.cross_arms, 0, 4);
    for (int i = 0; i < arms; ++i) {
      const cv::Point tip(cvRound(c.cross_x_px + len * std::cos(c.arm_angles_rad[i])),
                          cvRound(c.cross_y_px + len * std::sin(c.arm_angles_rad[i])));
      cv::line(*bgr, o, tip, kCrossColor, 2, cv::LINE_AA);
    }
    cv::circle(*bgr, o, std::max(2, cvRound(c.cross_half_width_px)), kCrossColor, 1, cv::LINE_AA);
  }
  if (c.tag.found) {
    std::vector<cv::Point> quad;
    for (const auto& p : c.tag.corners_px) quad.emplace_back(cvRound(p[0]), cvRound(p[1]));
    cv::polylines(*bgr, quad, true, kTagColor, 2, cv::LINE_AA);
    OutlinedText(bgr, "tag " + std::to_string(c.tag.id), quad[0] + cv::Point(4, -4), 0.45,
                 kTagColor);
  }
}

}  // namespace

cv::Scalar TrackStatusColor(deck::TrackStatus s) {
  switch (s) {
    case deck::TrackStatus::kDetected:
      return cv::Scalar(255, 0, 255);  // magenta
    case deck::TrackStatus::kPredicted:
      return cv::Scalar(0, 150, 255);  // orange
    case deck::TrackStatus::kLost:
    default:
      return cv::Scalar(150, 150, 150);  // grey
  }
}

std::string SearchLabel(const deck::TrackedDeck& t) {
  if (t.fast_path) return "fast path";
  if (t.roi_searched && t.full_frame_searched) return "ROI+full frame";
  if (t.roi_searched) return "ROI";
  if (t.full_frame_searched) return "full frame";
  return "no search";
}

cv::Mat DrawTrackOverlay(const cv::Mat& frame_bgr, const deck::TrackedDeck& t,
                         const std::string& header, const deck::Ellipse* truth) {
  constexpr int kLines = 6, kLineH = 17;  // a fixed band: every picture of a run the same size
  cv::Mat out(frame_bgr.rows + kLines * kLineH + 8, frame_bgr.cols, CV_8UC3,
              cv::Scalar(25, 25, 25));
  frame_bgr.copyTo(out(cv::Rect(0, 0, frame_bgr.cols, frame_bgr.rows)));
  cv::Mat frame = out(cv::Rect(0, 0, frame_bgr.cols, frame_bgr.rows));
  cv::Mat* bgr = &frame;
  const cv::Scalar status_color = TrackStatusColor(t.status);
  if (t.roi_searched && t.roi.width > 0 && t.roi.height > 0)
    cv::rectangle(*bgr, cv::Rect(t.roi.x, t.roi.y, t.roi.width, t.roi.height), kRoiColor, 1,
                  cv::LINE_AA);
  if (t.status != deck::TrackStatus::kLost)
    // 2 px, solid when detected, dashed when predicted; the truth (drawn by the caller as dots)
    // shows through both.
    DrawEllipseOutline(bgr, t.ellipse, status_color, 2, t.status == deck::TrackStatus::kPredicted);
  if (t.close_range_ran) DrawCloseRange(bgr, t.close_range);
  if (t.center_valid && std::abs(t.center_x_px) < 1e5 && std::abs(t.center_y_px) < 1e5) {
    const cv::Point c(cvRound(t.center_x_px), cvRound(t.center_y_px));
    cv::drawMarker(*bgr, c, cv::Scalar(0, 0, 0), cv::MARKER_DIAMOND, 14, 4, cv::LINE_AA);
    cv::drawMarker(*bgr, c, cv::Scalar(255, 255, 255), cv::MARKER_DIAMOND, 14, 2, cv::LINE_AA);
    OutlinedText(bgr, deck::ToString(t.center_source), c + cv::Point(10, -8), 0.45,
                 cv::Scalar(255, 255, 255));
  }
  // The truth last, as sparse dots: it shows on the track's line without hiding it.
  if (truth != nullptr) DrawDottedEllipse(bgr, *truth, cv::Scalar(0, 255, 0), 9.0);

  // Legend, in the band below the frame; the header (frame, outcome, why) on up to 2 lines.
  const double scale = 0.45;
  std::vector<std::string> lines = WrapText(header, scale, frame_bgr.cols - 12, 2);
  if (lines.empty()) lines.emplace_back();
  const size_t status_line = lines.size();
  lines.push_back(std::string("track ") + deck::ToString(t.status) + "  age " +
                  std::to_string(t.age_frames) + "  missed " + std::to_string(t.missed_frames) +
                  "  d2 " + Fmt("%.2f", t.innovation_mahalanobis_sq) +
                  (t.reacquired ? "  reacquired" : "") + (t.refined ? "  refined" : ""));
  lines.push_back("search " + SearchLabel(t) + "  " + Fmt("%.3f ms", t.time_ms));
  lines.push_back(std::string("centre ") +
                  (t.center_valid
                       ? std::string(deck::ToString(t.center_source)) + " (" +
                             Fmt("%.1f", t.center_x_px) + ", " + Fmt("%.1f", t.center_y_px) + ")"
                       : std::string("none")));
  if (t.close_range_ran) {
    const deck::CloseRangeEstimate& c = t.close_range;
    std::string s = "close range ";
    s += c.cross_found ? "cross " + std::to_string(c.cross_arms) + " arms" : "no cross";
    if (c.tag.found) s += "  tag " + std::to_string(c.tag.id);
    s += "  " + Fmt("%.3f ms", c.time_ms);
    lines.push_back(s);
  }
  const int swatch = 10;
  for (size_t i = 0; i < lines.size() && i < static_cast<size_t>(kLines); ++i) {
    const int y = frame_bgr.rows + 16 + kLineH * static_cast<int>(i);
    const bool status = i == status_line;
    const int x = 6 + (status ? swatch + 4 : 0);
    if (status)
      cv::rectangle(out, cv::Rect(6, y - swatch, swatch, swatch), status_color, cv::FILLED);
    cv::putText(out, lines[i], cv::Point(x, y), kFont, scale,
                status ? status_color : cv::Scalar(0, 255, 255), 1, cv::LINE_AA);
  }
  return out;
}

cv::Mat TrackTimeline(const std::string& title, const std::string& outcome_label,
                      const std::vector<TimelineFrame>& frames) {
  const int n = std::max<int>(1, static_cast<int>(frames.size()));
  const int w = std::clamp(1200 / n, 1, 16);  // px per frame
  const int left = 130, right = 20, top = 34, row_h = 18, gap = 4, plot_h = 170;
  const int plot_w = n * w;
  const int width = std::max(left + plot_w + right, 760);
  const int rows_y = top, rows = 5;
  const int plot_y = rows_y + rows * (row_h + gap) + 10;
  const int axis_y = plot_y + plot_h;
  const int legend_y = axis_y + 52;
  const int height = legend_y + 3 * 18 + 8;
  cv::Mat img(height, width, CV_8UC3, kPaper);
  auto text = [&](const std::string& s, int x, int y, double scale = 0.42,
                  const cv::Scalar& c = kInk) {
    cv::putText(img, s, cv::Point(x, y), kFont, scale, c, 1, cv::LINE_AA);
  };
  text(title, 8, 20, 0.55);

  // Colour strips.
  const char* row_names[rows] = {"truth", "per-frame", "", "track", "search"};
  for (int r = 0; r < rows; ++r) {
    const int y = rows_y + r * (row_h + gap);
    text(r == 2 ? outcome_label : row_names[r], 8, y + row_h - 5);
    for (int i = 0; i < static_cast<int>(frames.size()); ++i) {
      const TimelineFrame& f = frames[static_cast<size_t>(i)];
      cv::Scalar c;
      if (f.failed) {
        c = kFailedColor;
      } else if (r == 0) {
        switch (f.truth) {
          case deck::Truth::kPositive:
            c = kTruthColor;
            break;
          case deck::Truth::kNegative:
            c = cv::Scalar(90, 90, 90);
            break;
          case deck::Truth::kUnannotated:
            c = cv::Scalar(200, 120, 0);
            break;
          default:
            c = cv::Scalar(215, 215, 215);
        }
      } else if (r == 1 || r == 2) {
        switch (r == 1 ? f.outcome_per_frame : f.outcome) {
          case deck::OutcomeKind::kTP:
          case deck::OutcomeKind::kTN:
            c = cv::Scalar(0, 160, 0);
            break;
          case deck::OutcomeKind::kUnannotated:
            c = cv::Scalar(200, 120, 0);
            break;
          case deck::OutcomeKind::kUnscored:
            c = cv::Scalar(215, 215, 215);
            break;
          default:
            c = cv::Scalar(0, 0, 255);
        }
      } else if (r == 3) {
        c = TrackStatusColor(f.status);
      } else {
        c = SearchColor(f.fast_path, f.roi_searched, f.full_frame_searched);
      }
      cv::rectangle(img, cv::Rect(left + i * w, y, w, row_h), c, cv::FILLED);
      // Track (re)acquisitions: a black tick above the status strip.
      if (r == 3 && f.reacquired && !f.failed)
        cv::rectangle(img, cv::Rect(left + i * w, y - 3, std::max(1, w / 2), 3), kInk, cv::FILLED);
    }
  }

  // Latency, log scale, one bar per frame coloured by search.
  std::vector<double> ms;
  for (const auto& f : frames)
    if (!f.failed && f.time_ms > 0) ms.push_back(f.time_ms);
  cv::rectangle(img, cv::Rect(left, plot_y, plot_w, plot_h), cv::Scalar(255, 255, 255), cv::FILLED);
  cv::rectangle(img, cv::Rect(left, plot_y, plot_w, plot_h), cv::Scalar(160, 160, 160), 1);
  text("latency, ms", 8, plot_y + 14);
  text("(log scale)", 8, plot_y + 30);
  if (!ms.empty()) {
    const auto [mn, mx] = std::minmax_element(ms.begin(), ms.end());
    const int lo = static_cast<int>(std::floor(std::log10(*mn)));
    const int hi = std::max(lo + 1, static_cast<int>(std::ceil(std::log10(*mx))));
    auto y_of = [&](double v) {
      const double u = (std::log10(std::max(v, 1e-12)) - lo) / (hi - lo);
      return axis_y - static_cast<int>(std::lround(std::clamp(u, 0.0, 1.0) * plot_h));
    };
    for (int d = lo; d <= hi; ++d) {
      const int y = y_of(std::pow(10.0, d));
      cv::line(img, cv::Point(left, y), cv::Point(left + plot_w, y), cv::Scalar(220, 220, 220), 1);
      const std::string label =
          d >= 0 ? Fmt("%.0f", std::pow(10.0, d)) : Fmt("%g", std::pow(10.0, d));
      int base = 0;
      const int tw = cv::getTextSize(label, kFont, 0.38, 1, &base).width;
      text(label, left - tw - 4, y + 4, 0.38);
    }
    for (int i = 0; i < static_cast<int>(frames.size()); ++i) {
      const TimelineFrame& f = frames[static_cast<size_t>(i)];
      if (f.failed || f.time_ms <= 0) continue;
      const int y = y_of(f.time_ms);
      cv::rectangle(img, cv::Rect(left + i * w, y, w, std::max(1, axis_y - y)),
                    SearchColor(f.fast_path, f.roi_searched, f.full_frame_searched), cv::FILLED);
    }
    std::vector<double> sorted = ms;
    std::sort(sorted.begin(), sorted.end());
    const size_t m = sorted.size();
    const double median = m % 2 ? sorted[m / 2] : 0.5 * (sorted[m / 2 - 1] + sorted[m / 2]);
    const int ym = y_of(median);
    for (int x = left; x < left + plot_w; x += 10)
      cv::line(img, cv::Point(x, ym), cv::Point(std::min(x + 5, left + plot_w), ym), kInk, 1);
    const std::string ml = "median " + Fmt("%.3f ms", median) + "   max " + Fmt("%.3f ms", *mx);
    text(ml, left + 4, plot_y - 4, 0.4);
  }

  // Frame-index axis.
  double step = 1;
  for (const double s : {1, 2, 5, 10, 20, 25, 50, 100, 200, 250, 500, 1000, 2000, 5000})
    if (n / s <= 12) {
      step = s;
      break;
    }
  for (int i = 0; i < n; i += static_cast<int>(step)) {
    const int x = left + i * w + w / 2;
    cv::line(img, cv::Point(x, axis_y), cv::Point(x, axis_y + 4), kInk, 1);
    const std::string label = std::to_string(i);
    int base = 0;
    const int tw = cv::getTextSize(label, kFont, 0.38, 1, &base).width;
    text(label, x - tw / 2, axis_y + 16, 0.38);
  }
  text("frame index", left + plot_w / 2 - 35, axis_y + 30, 0.4);

  // Colour legend.
  struct Key {
    cv::Scalar c;
    const char* s;
  };
  const std::vector<std::vector<Key>> keys = {
      {{kTruthColor, "positive"},
       {cv::Scalar(90, 90, 90), "negative"},
       {cv::Scalar(200, 120, 0), "unannotated"},
       {cv::Scalar(0, 160, 0), "TP/TN"},
       {cv::Scalar(0, 0, 255), "FN/FP"},
       {kFailedColor, "unreadable"}},
      {{TrackStatusColor(deck::TrackStatus::kDetected), "detected"},
       {TrackStatusColor(deck::TrackStatus::kPredicted), "predicted (coasting)"},
       {TrackStatusColor(deck::TrackStatus::kLost), "lost"},
       {kInk, "tick: (re)acquired"}},
      {{kFastColor, "fast path"},
       {kRoiColor, "ROI"},
       {kFullColor, "full frame"},
       {kRoiFullColor, "ROI+full frame"},
       {kNoSearchColor, "no search"}},
  };
  for (size_t r = 0; r < keys.size(); ++r) {
    int x = 8;
    const int y = legend_y + static_cast<int>(r) * 18;
    for (const Key& k : keys[r]) {
      cv::rectangle(img, cv::Rect(x, y - 10, 12, 12), k.c, cv::FILLED);
      cv::rectangle(img, cv::Rect(x, y - 10, 12, 12), cv::Scalar(120, 120, 120), 1);
      text(k.s, x + 16, y, 0.4);
      int base = 0;
      x += 16 + cv::getTextSize(k.s, kFont, 0.4, 1, &base).width + 16;
    }
  }
  return img;
}

}  // namespace deckbench
