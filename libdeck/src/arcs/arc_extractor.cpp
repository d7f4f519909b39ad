// Arc stage: Douglas-Peucker polyline per chain, then cuts at corners, inflections and
// polarity flips; straight or inconsistent pieces are dropped.
#include "deck/arcs/arc_extractor.hpp"

#include <algorithm>
#include <chrono>
#include <cmath>

#include "deck/core/status.hpp"

namespace deck {

bool ArcParams::IsValid(std::string* why) const {
  auto fail = [why](const char* m) {
    if (why) *why = m;
    return false;
  };
  if (!(polyline_tolerance_px > 0 && polyline_tolerance_px <= 5))
    return fail("ArcParams.polyline_tolerance_px must be in (0, 5]");
  if (!(max_turn_rad > 0 && max_turn_rad < 3.14159))
    return fail("ArcParams.max_turn_rad must be in (0, pi)");
  if (!(corner_sagitta_factor > 0)) return fail("ArcParams.corner_sagitta_factor must be > 0");
  if (!(min_corner_turn_rad >= 0 && min_corner_turn_rad <= max_turn_rad))
    return fail("ArcParams.min_corner_turn_rad must be in [0, max_turn_rad]");
  if (!(inflection_min_turn_rad >= 0 && inflection_min_turn_rad <= 0.5))
    return fail("ArcParams.inflection_min_turn_rad must be in [0, 0.5]");
  if (!(min_length_px >= 3)) return fail("ArcParams.min_length_px must be >= 3");
  if (!(min_total_turn_rad >= 0)) return fail("ArcParams.min_total_turn_rad must be >= 0");
  if (!(min_sagitta_px >= 0)) return fail("ArcParams.min_sagitta_px must be >= 0");
  if (!(min_sagitta_ratio >= 0 && min_sagitta_ratio < 0.5))
    return fail("ArcParams.min_sagitta_ratio must be in [0, 0.5)");
  if (!(min_gradient_consistency >= 0 && min_gradient_consistency <= 1))
    return fail("ArcParams.min_gradient_consistency must be in [0, 1]");
  return true;
}

ArcExtractor::ArcExtractor(const ArcParams& params) : params_(params) {
  std::string why;
  DECK_ENSURE(params.IsValid(&why), why.c_str());
  arcs_.reserve(1024);
  vertices_.reserve(1024);
  dp_stack_.reserve(256);
}

void ArcExtractor::EmitPiece(const std::vector<EdgePoint>& pts, int vf, int vl) {
  const int nseg = vl - vf;
  if (nseg < 2) return;
  float len = 0, turn_sum = 0, cos_sum = 0;
  for (int s = vf; s < vl; ++s) {
    len += seg_len_[s];
    cos_sum += seg_len_[s] * keep_cos_[s];
  }
  for (int k = vf + 1; k < vl; ++k) {
    turn_sum += turn_[k];
  }
  if (len < params_.min_length_px) return;
  // Signed: small noisy turns of either sign on a straight piece cancel out.
  if (std::abs(turn_sum) < params_.min_total_turn_rad) return;
  {
    // Straight pieces: every polyline vertex within min_sagitta_px of the chord.
    const EdgePoint& q0 = pts[chain_begin_ + vertices_[vf]];
    const EdgePoint& q1 = pts[chain_begin_ + vertices_[vl]];
    const float lx = q1.x - q0.x, ly = q1.y - q0.y, ll = std::sqrt(lx * lx + ly * ly);
    if (ll > 1e-3f) {
      float sag = 0;
      for (int k = vf + 1; k < vl; ++k) {
        const EdgePoint& q = pts[chain_begin_ + vertices_[k]];
        sag = std::max(sag, std::abs(lx * (q.y - q0.y) - ly * (q.x - q0.x)) / ll);
      }
      if (sag < std::max(static_cast<float>(params_.min_sagitta_px),
                         static_cast<float>(params_.min_sagitta_ratio) * ll))
        return;
    }
  }
  const float cos_mean = cos_sum / std::max(len, 1e-6f);
  if (std::abs(cos_mean) < params_.min_gradient_consistency) return;
  const float sigma = turn_sum >= 0 ? 1.f : -1.f;
  Arc a;
  a.begin = chain_begin_ + vertices_[vf];
  a.end = chain_begin_ + vertices_[vl] + 1;
  a.length_px = len;
  a.total_turn_rad = std::abs(turn_sum);
  a.polarity = (sigma * cos_mean > 0) ? kBrightInside : kDarkInside;
  const EdgePoint& p0 = pts[a.begin];
  const EdgePoint& p1 = pts[a.end - 1];
  const EdgePoint& pm = pts[(a.begin + a.end - 1) / 2];
  a.first = {p0.x, p0.y};
  a.last = {p1.x, p1.y};
  a.middle = {pm.x, pm.y};
  arcs_.push_back(a);
}

void ArcExtractor::SplitChain(const std::vector<EdgePoint>& all, const EdgeChain& c) {
  const int n = c.size();
  if (n < 5) return;
  const EdgePoint* p = all.data() + c.begin;
  chain_begin_ = c.begin;
  const float eps = static_cast<float>(params_.polyline_tolerance_px);

  // Douglas-Peucker with an explicit stack.
  keep_.assign(static_cast<size_t>(n), 0);
  keep_[0] = keep_[n - 1] = 1;
  dp_stack_.clear();
  {
    const float ex = p[n - 1].x - p[0].x, ey = p[n - 1].y - p[0].y;
    if (ex * ex + ey * ey < 9.f) {  // closed (or nearly): cut at the point farthest from p0
      int far = 0;
      float best = -1;
      for (int i = 1; i < n - 1; ++i) {
        const float dx = p[i].x - p[0].x, dy = p[i].y - p[0].y;
        const float d = dx * dx + dy * dy;
        if (d > best) {
          best = d;
          far = i;
        }
      }
      keep_[far] = 1;
      dp_stack_.push_back({0, far});
      dp_stack_.push_back({far, n - 1});
    } else {
      dp_stack_.push_back({0, n - 1});
    }
  }
  while (!dp_stack_.empty()) {
    const auto [i, j] = dp_stack_.back();
    dp_stack_.pop_back();
    if (j - i < 2) continue;
    const float lx = p[j].x - p[i].x, ly = p[j].y - p[i].y;
    const float ll = std::sqrt(lx * lx + ly * ly);
    int kmax = -1;
    float dmax = 0;
    for (int k = i + 1; k < j; ++k) {
      const float dx = p[k].x - p[i].x, dy = p[k].y - p[i].y;
      const float d = ll > 1e-6f ? std::abs(lx * dy - ly * dx) / ll : std::sqrt(dx * dx + dy * dy);
      if (d > dmax) {
        dmax = d;
        kmax = k;
      }
    }
    if (dmax > eps && kmax > 0) {
      keep_[kmax] = 1;
      dp_stack_.push_back({i, kmax});
      dp_stack_.push_back({kmax, j});
    }
  }
  vertices_.clear();
  for (int i = 0; i < n; ++i)
    if (keep_[i]) vertices_.push_back(i);
  const int m = static_cast<int>(vertices_.size());
  if (m < 3) return;

  // Segments: direction, length, mean cos between gradient and left normal.
  seg_len_.resize(m - 1);
  seg_dx_.resize(m - 1);
  seg_dy_.resize(m - 1);
  keep_cos_.resize(m - 1);
  turn_.assign(static_cast<size_t>(m), 0.f);
  for (int s = 0; s + 1 < m; ++s) {
    const int i = vertices_[s], j = vertices_[s + 1];
    float dx = p[j].x - p[i].x, dy = p[j].y - p[i].y;
    const float l = std::sqrt(dx * dx + dy * dy);
    seg_len_[s] = l;
    if (l > 1e-6f) {
      dx /= l;
      dy /= l;
    }
    seg_dx_[s] = dx;
    seg_dy_[s] = dy;
    const float nx = -dy, ny = dx;
    float cs = 0;
    int cnt = 0;
    for (int k = i + (s > 0 ? 1 : 0); k <= j; ++k) {
      const float g = std::sqrt(p[k].gx * p[k].gx + p[k].gy * p[k].gy);
      if (g > 0) {
        cs += (p[k].gx * nx + p[k].gy * ny) / g;
        ++cnt;
      }
    }
    keep_cos_[s] = cnt ? cs / cnt : 0.f;
  }
  for (int k = 1; k + 1 < m; ++k) {
    const float cr = seg_dx_[k - 1] * seg_dy_[k] - seg_dy_[k - 1] * seg_dx_[k];
    const float dt = seg_dx_[k - 1] * seg_dx_[k] + seg_dy_[k - 1] * seg_dy_[k];
    turn_[k] = std::atan2(cr, dt);
  }

  // Cut at corners, inflections and polarity flips.
  const float max_turn = static_cast<float>(params_.max_turn_rad);
  const float infl = static_cast<float>(params_.inflection_min_turn_rad);
  const float corner_sag = static_cast<float>(params_.corner_sagitta_factor) * eps;
  const float min_corner = static_cast<float>(params_.min_corner_turn_rad);
  int start = 0;
  int sign = 0;
  for (int k = 1; k + 1 < m; ++k) {
    const float t = turn_[k];
    const float at = std::abs(t);
    float lmax = std::max(seg_len_[k - 1], seg_len_[k]);
    bool corner = at > max_turn || (at > min_corner && lmax * at * 0.125f > corner_sag);
    if (!corner) {
      // A rounded (anti-aliased, blurred) corner spreads its turn over a few vertices joined
      // by very short segments: test the summed turn across them.
      float tsum = t;
      int kk = k;
      while (kk + 2 < m && seg_len_[kk] < 3.f * eps && kk - k < 3) {
        ++kk;
        tsum += turn_[kk];
      }
      if (kk > k) {
        lmax = std::max(seg_len_[k - 1], seg_len_[kk]);
        const float as = std::abs(tsum);
        if (as > max_turn || (as > min_corner && lmax * as * 0.125f > corner_sag)) corner = true;
      }
    }
    const int ts = at > infl ? (t > 0 ? 1 : -1) : 0;
    const bool inflection = sign != 0 && ts != 0 && ts != sign;
    const bool flip = keep_cos_[k - 1] * keep_cos_[k] < 0 && std::abs(keep_cos_[k - 1]) > 0.3f &&
                      std::abs(keep_cos_[k]) > 0.3f;
    if (corner || inflection || flip) {
      EmitPiece(all, start, k);
      start = k;
      sign = corner || flip ? 0 : ts;
      if (corner || flip) turn_[k] = 0.f;  // the corner turn belongs to neither piece
    } else if (ts != 0) {
      sign = ts;
    }
  }
  EmitPiece(all, start, m - 1);
}

void ArcExtractor::Extract(const std::vector<EdgePoint>& points,
                           const std::vector<EdgeChain>& chains, ArcStats* stats) noexcept {
  const auto t0 = std::chrono::steady_clock::now();
  arcs_.clear();
  try {
    for (const EdgeChain& c : chains) SplitChain(points, c);
  } catch (...) {  // bad_alloc only
    arcs_.clear();
  }
  if (stats) {
    stats->arcs = static_cast<int>(arcs_.size());
    stats->ms =
        std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - t0).count();
  }
}

}  // namespace deck
