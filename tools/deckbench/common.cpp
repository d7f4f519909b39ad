#include "common.hpp"

#include <unistd.h>

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <map>
#include <opencv2/imgproc.hpp>
#include <set>
#include <sstream>

namespace deckbench {
namespace fs = std::filesystem;

void Error(const std::string& cmd, const std::string& message) {
  std::fprintf(stderr, "deckbench %s: %s\n", cmd.c_str(), message.c_str());
}

void Warn(const std::string& cmd, const std::string& message) {
  std::fprintf(stderr, "deckbench %s: warning: %s\n", cmd.c_str(), message.c_str());
}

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

nlohmann::json FieldsToJson(const deck::FieldList& fields) {
  nlohmann::json j = nlohmann::json::object();
  for (const deck::Field& f : fields) {
    nlohmann::json* at = &j;
    std::string name = f.name;
    for (size_t dot; (dot = name.find('.')) != std::string::npos; name = name.substr(dot + 1))
      at = &(*at)[name.substr(0, dot)];
    nlohmann::json v;
    if (std::holds_alternative<bool>(f.value)) {
      v = std::get<bool>(f.value);
    } else if (std::holds_alternative<long long>(f.value)) {
      v = std::get<long long>(f.value);
    } else if (std::holds_alternative<double>(f.value)) {
      const double d = std::get<double>(f.value);
      if (std::isfinite(d)) v = d;
    } else if (std::holds_alternative<std::string>(f.value)) {
      v = std::get<std::string>(f.value);
    }
    (*at)[name] = v;
  }
  return j;
}

nlohmann::json MetricsToJson(const deck::Metrics& m) {
  return FieldsToJson(deck::MetricsFields(m));
}

nlohmann::json ParamsToJson(const deck::DeckDetectorParams& p) {
  nlohmann::json j = nlohmann::json::object();
  for (const auto& [name, value] : p.ToList()) j[name] = value;
  return j;
}

bool WriteTextFile(const std::string& path, const std::string& text, std::string* error) {
  if (IsStdout(path)) {
    std::cout << text;
    std::cout.flush();
    if (!std::cout) {
      *error = "standard output: write failed";
      return false;
    }
    return true;
  }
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
  if (IsStdout(path)) return true;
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

std::vector<std::string> UniqueNames(const std::vector<std::string>& paths) {
  auto parts = [](const std::string& path) {  // own name first, then the parents
    // Lexically, not canonically: a symlinked sequence keeps the name it is given by.
    std::error_code ec;
    fs::path a = fs::absolute(path, ec).lexically_normal();
    if (ec) a = fs::path(path).lexically_normal();
    std::vector<std::string> p;
    for (const auto& c : a) {
      const std::string s = c.string();
      if (!s.empty() && s != "/" && s != ".") p.push_back(s);
    }
    std::reverse(p.begin(), p.end());
    if (p.empty()) p.push_back("input");
    return p;
  };
  const size_t n = paths.size();
  std::vector<std::vector<std::string>> comps;
  for (const std::string& path : paths) comps.push_back(parts(path));
  std::vector<size_t> depth(n, 1);
  auto name_at = [&](size_t i) {
    std::string s;
    for (size_t k = std::min(depth[i], comps[i].size()); k-- > 0;)
      s += (s.empty() ? "" : "_") + comps[i][k];
    return s;
  };
  // Deepen the names of inputs that clash until they differ or run out of parents.
  for (bool changed = true; changed;) {
    changed = false;
    std::map<std::string, std::vector<size_t>> by_name;
    for (size_t i = 0; i < n; ++i) by_name[name_at(i)].push_back(i);
    for (const auto& entry : by_name) {
      const std::vector<size_t>& group = entry.second;
      if (group.size() < 2) continue;
      std::set<std::vector<std::string>> distinct;
      for (size_t i : group) distinct.insert(comps[i]);
      if (distinct.size() < 2) continue;  // the same path twice: suffixed below
      for (size_t i : group)
        if (depth[i] < comps[i].size()) {
          ++depth[i];
          changed = true;
        }
    }
  }
  std::vector<std::string> out;
  std::map<std::string, int> used;
  for (size_t i = 0; i < n; ++i) {
    const std::string s = name_at(i);
    const int k = ++used[s];
    out.push_back(k == 1 ? s : s + "_" + std::to_string(k));
  }
  return out;
}

namespace {
std::string Num(double v) {
  char b[32];
  std::snprintf(b, sizeof(b), "%g", v);
  return b;
}
}  // namespace

std::string RangeText(double lo, double hi) { return " [" + Num(lo) + ", " + Num(hi) + "]"; }

CLI::Validator InRange(double lo, double hi) {
  return CLI::Validator(
      [lo, hi](std::string& input) -> std::string {
        double v = 0;
        if (!CLI::detail::lexical_cast(input, v)) return "'" + input + "' is not a number";
        if (!(v >= lo && v <= hi)) return input + " is not in" + RangeText(lo, hi);
        return std::string();
      },
      "");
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

void DrawDottedEllipse(cv::Mat* bgr, const deck::Ellipse& e, const cv::Scalar& color,
                       double spacing_px) {
  const double big = 1e5;
  if (!e.IsValid() || std::abs(e.cx) > big || std::abs(e.cy) > big || e.a > big || e.b > big)
    return;
  // Ramanujan's perimeter, then one dot every spacing_px.
  const double a = std::abs(e.a), b = std::abs(e.b);
  const double h = (a - b) * (a - b) / ((a + b) * (a + b));
  const double perimeter = M_PI * (a + b) * (1 + 3 * h / (10 + std::sqrt(4 - 3 * h)));
  const int n = std::clamp(static_cast<int>(perimeter / spacing_px), 12, 2000);
  for (int i = 0; i < n; ++i) {
    const auto p = e.PointAt(2.0 * M_PI * i / n);
    cv::circle(*bgr, cv::Point(cvRound(p[0]), cvRound(p[1])), 1, color, cv::FILLED, cv::LINE_AA);
  }
  cv::drawMarker(*bgr, cv::Point(cvRound(e.cx), cvRound(e.cy)), color, cv::MARKER_TILTED_CROSS, 7,
                 1);
}

void OutlinedText(cv::Mat* bgr, const std::string& text, cv::Point at, double scale,
                  const cv::Scalar& color) {
  cv::putText(*bgr, text, at, cv::FONT_HERSHEY_SIMPLEX, scale, cv::Scalar(0, 0, 0), 3, cv::LINE_AA);
  cv::putText(*bgr, text, at, cv::FONT_HERSHEY_SIMPLEX, scale, color, 1, cv::LINE_AA);
}

std::vector<std::string> WrapText(const std::string& text, double scale, int width_px,
                                  int max_lines) {
  auto width = [scale](const std::string& s) {
    int base = 0;
    return cv::getTextSize(s, cv::FONT_HERSHEY_SIMPLEX, scale, 1, &base).width;
  };
  std::vector<std::string> lines;
  std::string line, word;
  std::istringstream in(text);
  while (in >> word) {
    const std::string longer = line.empty() ? word : line + " " + word;
    if (!line.empty() && width(longer) > width_px) {
      lines.push_back(line);
      line = word;
    } else {
      line = longer;
    }
  }
  if (!line.empty()) lines.push_back(line);
  if (static_cast<int>(lines.size()) > max_lines) {
    lines.resize(static_cast<size_t>(max_lines));
    std::string& last = lines.back();
    while (!last.empty() && width(last + "...") > width_px) last.pop_back();
    last += "...";
  }
  return lines;
}

cv::Mat ContactSheet(const std::string& title, const std::vector<SheetTile>& tiles,
                     const std::vector<LegendEntry>& legend, int columns) {
  if (tiles.empty()) return cv::Mat();
  constexpr int kFont = cv::FONT_HERSHEY_SIMPLEX;
  const cv::Scalar paper(245, 245, 245), ink(30, 30, 30);
  const int tw = tiles[0].thumb.cols, th = tiles[0].thumb.rows, pad = 4, caption_h = 16;
  const int n = static_cast<int>(tiles.size());
  const int cols = std::min(columns, n), rows = (n + cols - 1) / cols;
  const int cell_w = tw + 2 * pad, cell_h = th + 2 * pad + caption_h;
  const int width = std::max(cols * cell_w, 640);
  // Legend: as many lines as needed at this width.
  std::vector<std::vector<size_t>> lines(1);
  {
    int x = 8;
    for (size_t i = 0; i < legend.size(); ++i) {
      int base = 0;
      const int w = 22 + cv::getTextSize(legend[i].text, kFont, 0.42, 1, &base).width + 18;
      if (x + w > width - 8 && !lines.back().empty()) {
        lines.emplace_back();
        x = 8;
      }
      lines.back().push_back(i);
      x += w;
    }
  }
  const int header_h = 28 + 20 * static_cast<int>(lines.size()) + 6;
  cv::Mat sheet(header_h + rows * cell_h, width, CV_8UC3, paper);
  cv::putText(sheet, title, cv::Point(8, 20), kFont, 0.55, ink, 1, cv::LINE_AA);
  for (size_t l = 0; l < lines.size(); ++l) {
    int x = 8;
    const int y = 28 + 20 * static_cast<int>(l) + 14;
    for (size_t i : lines[l]) {
      const LegendEntry& e = legend[i];
      if (e.ring) {
        cv::rectangle(sheet, cv::Rect(x, y - 11, 16, 14), cv::Scalar(120, 120, 120), cv::FILLED);
        cv::ellipse(sheet, cv::Point(x + 8, y - 4), cv::Size(6, 5), 0, 0, 360, e.color, 2,
                    cv::LINE_AA);
      } else {
        cv::rectangle(sheet, cv::Rect(x, y - 11, 16, 14), e.color, cv::FILLED);
      }
      cv::putText(sheet, e.text, cv::Point(x + 22, y), kFont, 0.42, ink, 1, cv::LINE_AA);
      int base = 0;
      x += 22 + cv::getTextSize(e.text, kFont, 0.42, 1, &base).width + 18;
    }
  }
  for (int i = 0; i < n; ++i) {
    const SheetTile& t = tiles[static_cast<size_t>(i)];
    const int r = i / cols, c = i % cols;
    const cv::Rect cell(c * cell_w, header_h + r * cell_h, cell_w, th + 2 * pad);
    sheet(cell).setTo(t.color);
    if (t.thumb.size() == cv::Size(tw, th) && t.thumb.type() == CV_8UC3)
      t.thumb.copyTo(sheet(cv::Rect(cell.x + pad, cell.y + pad, tw, th)));
    // Caption: the frame name, shortened from the left when too long for the tile.
    std::string cap = t.caption;
    int base = 0;
    while (cap.size() > 4 && cv::getTextSize(cap, kFont, 0.4, 1, &base).width > cell_w - 4)
      cap = "~" + cap.substr(2);
    cv::putText(sheet, cap, cv::Point(cell.x + 2, cell.y + th + 2 * pad + 12), kFont, 0.4, ink, 1,
                cv::LINE_AA);
  }
  return sheet;
}

}  // namespace deckbench
