// Edge stage: 3x3 Sobel, non-maximum suppression along the quantised gradient direction,
// hysteresis from strong seeds, then 8-connected chain tracing with sub-pixel refinement.
// Written by hand (rather than cv::Canny) to keep the gradients, to avoid per-call
// allocations and to fuse the passes.
#include "deck/edges/edge_extractor.hpp"

#include <algorithm>
#include <chrono>
#include <cstdlib>

#include "deck/core/status.hpp"

namespace deck {

bool EdgeParams::IsValid(std::string* why) const {
  auto fail = [why](const char* m) {
    if (why) *why = m;
    return false;
  };
  if (!(low_threshold >= 1 && low_threshold <= 2040))
    return fail("EdgeParams.low_threshold must be in [1, 2040]");
  if (!(high_threshold >= low_threshold && high_threshold <= 2040))
    return fail("EdgeParams.high_threshold must be in [low_threshold, 2040]");
  if (!(min_chain_pixels >= 2)) return fail("EdgeParams.min_chain_pixels must be >= 2");
  return true;
}

EdgeExtractor::EdgeExtractor(const EdgeParams& params) : params_(params) {
  std::string why;
  DECK_ENSURE(params.IsValid(&why), why.c_str());
}

namespace {

// Direction class of a gradient: 0 horizontal gradient (compare left/right), 1 vertical,
// 2 diagonal with gx*gy > 0 (compare (-1,-1),(+1,+1)), 3 diagonal with gx*gy < 0.
inline int DirClass(int gx, int gy) {
  const int ax = std::abs(gx), ay = std::abs(gy);
  // tan(22.5 deg) = 0.41421, tan(67.5 deg) = 2.41421 (fixed point, 2^15).
  if ((ay << 15) < ax * 13573) return 0;
  if ((ay << 15) > ax * 79109) return 1;
  return ((gx ^ gy) >= 0) ? 2 : 3;
}

// One row of the 3x3 Sobel (x in [1, w-2]); separate function so that the restrict
// qualifiers let the compiler vectorise it.
void SobelRow(const std::uint8_t* __restrict r0, const std::uint8_t* __restrict r1,
              const std::uint8_t* __restrict r2, std::int16_t* __restrict gxr,
              std::int16_t* __restrict gyr, std::uint16_t* __restrict mr, int w) {
  for (int x = 1; x < w - 1; ++x) {
    const int gx = (r0[x + 1] - r0[x - 1]) + 2 * (r1[x + 1] - r1[x - 1]) + (r2[x + 1] - r2[x - 1]);
    const int gy = (r2[x - 1] + 2 * r2[x] + r2[x + 1]) - (r0[x - 1] + 2 * r0[x] + r0[x + 1]);
    gxr[x] = static_cast<std::int16_t>(gx);
    gyr[x] = static_cast<std::int16_t>(gy);
    mr[x] = static_cast<std::uint16_t>((gx < 0 ? -gx : gx) + (gy < 0 ? -gy : gy));
  }
}

}  // namespace

void EdgeExtractor::Smooth(const ImageView& image) {
  // Separable binomial [1 2 1] / 4 in both directions; the outer ring of pixels is copied.
  const int w = roi_.width, h = roi_.height;
  for (int y = 0; y < h; ++y) {
    const std::uint8_t* __restrict r = image.row(roi_.y + y) + roi_.x;
    std::uint16_t* __restrict t = tmp_.data() + static_cast<size_t>(y) * w;
    t[0] = static_cast<std::uint16_t>(4 * r[0]);
    for (int x = 1; x < w - 1; ++x)
      t[x] = static_cast<std::uint16_t>(r[x - 1] + 2 * r[x] + r[x + 1]);
    t[w - 1] = static_cast<std::uint16_t>(4 * r[w - 1]);
  }
  for (int y = 0; y < h; ++y) {
    const std::uint16_t* __restrict a = tmp_.data() + static_cast<size_t>(y > 0 ? y - 1 : y) * w;
    const std::uint16_t* __restrict b = tmp_.data() + static_cast<size_t>(y) * w;
    const std::uint16_t* __restrict c =
        tmp_.data() + static_cast<size_t>(y < h - 1 ? y + 1 : y) * w;
    std::uint8_t* __restrict o = smooth_.data() + static_cast<size_t>(y) * w;
    for (int x = 0; x < w; ++x) o[x] = static_cast<std::uint8_t>((a[x] + 2 * b[x] + c[x] + 8) >> 4);
  }
}

void EdgeExtractor::Gradients(const ImageView& image) {
  const int w = roi_.width, h = roi_.height;
  // Borders of the ROI get zero gradient (never edges).
  for (int y = 0; y < h; ++y) {
    std::int16_t* __restrict gxr = dx_.data() + static_cast<size_t>(y) * w;
    std::int16_t* __restrict gyr = dy_.data() + static_cast<size_t>(y) * w;
    std::uint16_t* __restrict mr = mag_.data() + static_cast<size_t>(y) * w;
    const int iy = roi_.y + y;
    if (y == 0 || y == h - 1) {
      std::fill(gxr, gxr + w, 0);
      std::fill(gyr, gyr + w, 0);
      std::fill(mr, mr + w, 0);
      continue;
    }
    const std::uint8_t* __restrict r0;
    const std::uint8_t* __restrict r1;
    const std::uint8_t* __restrict r2;
    if (params_.presmooth) {
      r1 = smooth_.data() + static_cast<size_t>(y) * w;
      r0 = r1 - w;
      r2 = r1 + w;
    } else {
      r0 = image.row(iy - 1) + roi_.x;
      r1 = image.row(iy) + roi_.x;
      r2 = image.row(iy + 1) + roi_.x;
    }
    gxr[0] = gyr[0] = 0;
    mr[0] = 0;
    SobelRow(r0, r1, r2, gxr, gyr, mr, w);
    gxr[w - 1] = gyr[w - 1] = 0;
    mr[w - 1] = 0;
  }
}

void EdgeExtractor::Suppress() {
  const int w = roi_.width, h = roi_.height;
  const int lo = params_.low_threshold, hi = params_.high_threshold;
  std::fill(edge_.begin(), edge_.end(), 0);
  stack_.clear();
  const int offs[4][2] = {{-1, 1}, {-w, w}, {-w - 1, w + 1}, {-w + 1, w - 1}};
  for (int y = 2; y < h - 2; ++y) {
    const size_t row = static_cast<size_t>(y) * w;
    const std::uint16_t* mr = mag_.data() + row;
    for (int x = 2; x < w - 2; ++x) {
      const int m = mr[x];
      if (m <= lo) continue;
      const size_t i = row + x;
      const int d = DirClass(dx_[i], dy_[i]);
      const std::uint16_t* mp = mag_.data() + i;
      if (!(m > mp[offs[d][0]] && m >= mp[offs[d][1]])) continue;
      if (m > hi) {
        edge_[i] = kEdge;
        stack_.push_back(static_cast<int>(i));
      } else {
        edge_[i] = 1;
      }
    }
  }
}

void EdgeExtractor::Hysteresis() {
  const int w = roi_.width;
  const int nb[8] = {-w - 1, -w, -w + 1, -1, 1, w - 1, w, w + 1};
  edge_pixels_ = static_cast<int>(stack_.size());
  while (!stack_.empty()) {
    const int i = stack_.back();
    stack_.pop_back();
    for (int k = 0; k < 8; ++k) {
      const int j = i + nb[k];
      if (edge_[j] == 1) {
        edge_[j] = kEdge;
        stack_.push_back(j);
        ++edge_pixels_;
      }
    }
  }
}

int EdgeExtractor::Walk(int start, std::vector<int>* out) {
  const int w = roi_.width;
  // 4-neighbours first so that staircases are followed pixel by pixel.
  const int nb[8] = {-w, 1, w, -1, -w - 1, -w + 1, w + 1, w - 1};
  out->clear();
  int cur = start;
  for (;;) {
    int next = -1;
    for (int k = 0; k < 8; ++k) {
      const int j = cur + nb[k];
      if (edge_[j] == kEdge) {
        next = j;
        break;
      }
    }
    if (next < 0) break;
    edge_[next] = kEdge + 1;
    out->push_back(next);
    cur = next;
  }
  return static_cast<int>(out->size());
}

void EdgeExtractor::SubPixel(int x, int y, float* sx, float* sy) const {
  const int w = roi_.width;
  const int lx = x - roi_.x, ly = y - roi_.y;
  *sx = static_cast<float>(x);
  *sy = static_cast<float>(y);
  if (lx < 1 || ly < 1 || lx >= roi_.width - 1 || ly >= roi_.height - 1) return;
  const size_t i = static_cast<size_t>(ly) * w + lx;
  const int d = DirClass(dx_[i], dy_[i]);
  static const int kStep[4][2] = {{1, 0}, {0, 1}, {1, 1}, {1, -1}};
  const int ux = kStep[d][0], uy = kStep[d][1];
  const float mm = mag_[i - ux - static_cast<ptrdiff_t>(uy) * w];
  const float m0 = mag_[i];
  const float mp = mag_[i + ux + static_cast<ptrdiff_t>(uy) * w];
  const float den = mm - 2.f * m0 + mp;
  if (!(den < 0.f)) return;
  float t = 0.5f * (mm - mp) / den;
  t = std::min(0.5f, std::max(-0.5f, t));
  *sx += t * ux;
  *sy += t * uy;
}

void EdgeExtractor::Trace() {
  const int w = roi_.width, h = roi_.height;
  points_.clear();
  chains_.clear();
  for (int y = 2; y < h - 2; ++y) {
    for (int x = 2; x < w - 2; ++x) {
      const int s = y * w + x;
      if (edge_[s] != kEdge) continue;
      edge_[s] = kEdge + 1;
      const int na = Walk(s, &walk_a_);
      const int nb = Walk(s, &walk_b_);
      const int n = na + nb + 1;
      if (n < params_.min_chain_pixels) continue;
      EdgeChain c;
      c.begin = static_cast<int>(points_.size());
      auto emit = [this, w](int idx) {
        const int lx = idx % w, ly = idx / w;
        EdgePoint p;
        SubPixel(lx + roi_.x, ly + roi_.y, &p.x, &p.y);
        p.gx = dx_[idx];
        p.gy = dy_[idx];
        points_.push_back(p);
      };
      for (int k = nb - 1; k >= 0; --k) emit(walk_b_[k]);
      emit(s);
      for (int k = 0; k < na; ++k) emit(walk_a_[k]);
      c.end = static_cast<int>(points_.size());
      chains_.push_back(c);
    }
  }
}

void EdgeExtractor::Extract(const ImageView& image, const RectI& roi_in,
                            EdgeStats* stats) noexcept {
  const auto t0 = std::chrono::steady_clock::now();
  points_.clear();
  chains_.clear();
  edge_pixels_ = 0;
  const int x0 = std::max(0, roi_in.x), y0 = std::max(0, roi_in.y);
  const int x1 = std::min(image.width, roi_in.x + roi_in.width);
  const int y1 = std::min(image.height, roi_in.y + roi_in.height);
  roi_ = RectI{x0, y0, std::max(0, x1 - x0), std::max(0, y1 - y0)};
  if (!image.empty() && roi_.width >= 8 && roi_.height >= 8) {
    try {
      const size_t n = static_cast<size_t>(roi_.width) * roi_.height;
      if (dx_.size() < n) {
        dx_.resize(n);
        dy_.resize(n);
        mag_.resize(n);
        edge_.resize(n);
        smooth_.resize(n);
        tmp_.resize(n);
        stack_.reserve(n / 4);
        walk_a_.reserve(n / 8);
        walk_b_.reserve(n / 8);
        points_.reserve(n / 8);
        chains_.reserve(n / 64);
      }
      if (edge_.size() != n) edge_.resize(n);  // Suppress() clears exactly the ROI
      if (params_.presmooth) Smooth(image);
      Gradients(image);
      Suppress();
      Hysteresis();
      Trace();
    } catch (...) {  // bad_alloc only; report an empty frame
      points_.clear();
      chains_.clear();
      roi_ = RectI{x0, y0, 0, 0};
    }
  } else {
    roi_ = RectI{x0, y0, 0, 0};
  }
  if (stats) {
    stats->edge_pixels = edge_pixels_;
    stats->chains = static_cast<int>(chains_.size());
    stats->ms =
        std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - t0).count();
  }
}

}  // namespace deck
