#include "square_outline.hpp"

#include <algorithm>
#include <cmath>
#include <cstdint>

namespace deck::track_internal {
namespace {

constexpr double kCosNormal = 0.94;  // ~20 deg between a point's gradient and the line normal

// Bilinear grey level; false outside.
bool Grey(const cv::Mat& img, double x, double y, double* g) {
  if (!(x >= 0 && y >= 0 && x <= img.cols - 1.001 && y <= img.rows - 1.001)) return false;
  const int x0 = static_cast<int>(x), y0 = static_cast<int>(y);
  const double fx = x - x0, fy = y - y0;
  const std::uint8_t* r0 = img.ptr<std::uint8_t>(y0) + x0;
  const std::uint8_t* r1 = img.ptr<std::uint8_t>(y0 + 1) + x0;
  *g = (1 - fy) * ((1 - fx) * r0[0] + fx * r0[1]) + fy * ((1 - fx) * r1[0] + fx * r1[1]);
  return true;
}

// Total-least-squares line a x + b y + c = 0, (a, b) unit and oriented along (sx, sy).
bool FitTls(const double* x, const double* y, int n, double sx, double sy, double* a, double* b,
            double* c) {
  if (n < 2) return false;
  double mx = 0, my = 0;
  for (int i = 0; i < n; ++i) {
    mx += x[i];
    my += y[i];
  }
  mx /= n;
  my /= n;
  double sxx = 0, sxy = 0, syy = 0;
  for (int i = 0; i < n; ++i) {
    const double u = x[i] - mx, v = y[i] - my;
    sxx += u * u;
    sxy += u * v;
    syy += v * v;
  }
  const double th = 0.5 * std::atan2(2 * sxy, sxx - syy);  // direction of the line
  double na = -std::sin(th), nb = std::cos(th);
  if (na * sx + nb * sy < 0) na = -na, nb = -nb;
  *a = na;
  *b = nb;
  *c = -(na * mx + nb * my);
  return true;
}

// Intersection of two lines; false when near parallel.
bool Intersect(const double* l0, const double* l1, double* x, double* y) {
  const double det = l0[0] * l1[1] - l0[1] * l1[0];
  if (std::fabs(det) < 1e-9) return false;
  *x = (l0[1] * l1[2] - l1[1] * l0[2]) / det;
  *y = (l1[0] * l0[2] - l0[0] * l1[2]) / det;
  return std::isfinite(*x) && std::isfinite(*y);
}

}  // namespace

void SquareFinder::Find(const cv::Mat& work, const cv::Mat& mask, int factor, int threshold,
                        const SquareHints& hints, int full_w, int full_h,
                        SquareOutline* out) noexcept {
  *out = SquareOutline();
  const int w = work.cols, h = work.rows;
  if (w < 8 || h < 8 || mask.cols != w || mask.rows != h || factor < 1) return;
  const double f = factor;
  const std::size_t cap = static_cast<std::size_t>(w) * h;
  if (pts_.capacity() < cap) {  // once per work-image size (warm-up)
    pts_.reserve(cap);
    taken_.reserve(cap);
    idx_.reserve(cap);
    proj_.reserve(cap);
    rx_.reserve(cap);
    ry_.reserve(cap);
  }
  pts_.clear();
  // Edge points: bright pixels with a dark 4-neighbour and a strong gradient.
  const float min_grad = static_cast<float>(4.0 * 0.5 * p_.min_contrast);
  for (int v = 1; v + 1 < h; ++v) {
    const std::uint8_t* m0 = mask.ptr<std::uint8_t>(v - 1);
    const std::uint8_t* m1 = mask.ptr<std::uint8_t>(v);
    const std::uint8_t* m2 = mask.ptr<std::uint8_t>(v + 1);
    const std::uint8_t* g0 = work.ptr<std::uint8_t>(v - 1);
    const std::uint8_t* g1 = work.ptr<std::uint8_t>(v);
    const std::uint8_t* g2 = work.ptr<std::uint8_t>(v + 1);
    for (int u = 1; u + 1 < w; ++u) {
      if (m1[u] || !(m0[u] | m2[u] | m1[u - 1] | m1[u + 1])) continue;
      const float gx =
          (g0[u + 1] + 2.f * g1[u + 1] + g2[u + 1]) - (g0[u - 1] + 2.f * g1[u - 1] + g2[u - 1]);
      const float gy =
          (g2[u - 1] + 2.f * g2[u] + g2[u + 1]) - (g0[u - 1] + 2.f * g0[u] + g0[u + 1]);
      const float mag = std::sqrt(gx * gx + gy * gy);
      if (mag < min_grad) continue;
      pts_.push_back({static_cast<float>(u), static_cast<float>(v), gx / mag, gy / mag});
    }
  }
  const int n = static_cast<int>(pts_.size());
  if (n < 8) return;
  taken_.assign(n, 0);
  proj_.resize(n);

  std::uint64_t rng = 0x9E3779B97F4A7C15ULL;  // same sequence every frame: deterministic
  auto next = [&rng](int mod) {
    rng ^= rng << 13;
    rng ^= rng >> 7;
    rng ^= rng << 17;
    return static_cast<int>((rng >> 11) % static_cast<std::uint64_t>(mod));
  };
  const double min_len = p_.min_side_len_px / f;
  const double tol = p_.inlier_work_px;
  Line lines[8];
  int nlines = 0;
  for (int attempt = 0; attempt < p_.max_lines + 4 && nlines < std::min(p_.max_lines, 8);
       ++attempt) {
    // Best hypothesis.
    int best = 0;
    double ba = 0, bb = 0, bc = 0;
    for (int it = 0; it < p_.ransac_iterations; ++it) {
      const int i = next(n), j = next(n);
      const EdgePoint &pi = pts_[i], &pj = pts_[j];
      if (taken_[i] || taken_[j]) continue;
      const double dx = pj.x - pi.x, dy = pj.y - pi.y, d = std::hypot(dx, dy);
      if (d < 8.0) continue;
      double a = -dy / d, b = dx / d;
      if (a * pi.nx + b * pi.ny < 0) a = -a, b = -b;
      if (a * pi.nx + b * pi.ny < kCosNormal || a * pj.nx + b * pj.ny < kCosNormal) continue;
      const double c = -(a * pi.x + b * pi.y);
      int cnt = 0;
      for (int k = 0; k < n; ++k) {
        const EdgePoint& q = pts_[k];
        if (!taken_[k] && std::fabs(a * q.x + b * q.y + c) <= tol &&
            a * q.nx + b * q.ny >= kCosNormal)
          ++cnt;
      }
      if (cnt > best) {
        best = cnt;
        ba = a, bb = b, bc = c;
      }
    }
    if (best < std::max(6.0, 0.5 * min_len)) break;
    // Inliers, sorted along the line; keep the longest run with gaps <= 3 work px.
    idx_.clear();
    const double tx = -bb, ty = ba;
    for (int k = 0; k < n; ++k) {
      const EdgePoint& q = pts_[k];
      if (!taken_[k] && std::fabs(ba * q.x + bb * q.y + bc) <= tol &&
          ba * q.nx + bb * q.ny >= kCosNormal) {
        idx_.push_back(k);
        proj_[k] = static_cast<float>(tx * q.x + ty * q.y);
        taken_[k] = 1;  // used up whether or not the line survives
      }
    }
    std::sort(idx_.begin(), idx_.end(),
              [this](int x, int y) { return proj_[x] != proj_[y] ? proj_[x] < proj_[y] : x < y; });
    int run0 = 0, run_best0 = 0, run_best1 = 0;
    for (int k = 1; k <= static_cast<int>(idx_.size()); ++k) {
      if (k == static_cast<int>(idx_.size()) || proj_[idx_[k]] - proj_[idx_[k - 1]] > 3.0f) {
        if (proj_[idx_[k - 1]] - proj_[idx_[run0]] >
            proj_[idx_[std::max(run_best1 - 1, 0)]] - proj_[idx_[run_best0]])
          run_best0 = run0, run_best1 = k;
        run0 = k;
      }
    }
    if (run_best1 <= run_best0) continue;
    const double len = proj_[idx_[run_best1 - 1]] - proj_[idx_[run_best0]];
    if (len < min_len) continue;
    // Sub-pixel: mid-level crossing along the normal at each run point.
    rx_.clear();
    ry_.clear();
    double inner = 0, outer = 0;
    int nio = 0;
    for (int k = run_best0; k < run_best1; ++k) {
      const EdgePoint& q = pts_[idx_[k]];
      double g[13];
      bool ok = true;
      for (int s = 0; s < 13 && ok; ++s)
        ok = Grey(work, q.x + (s - 6) * 0.5 * ba, q.y + (s - 6) * 0.5 * bb, &g[s]);
      if (!ok) continue;
      const double lo = *std::min_element(g, g + 13), hi = *std::max_element(g, g + 13);
      if (hi - lo < p_.min_contrast) continue;
      const double level = 0.5 * (lo + hi);
      double t_best = 1e9;
      for (int s = 0; s + 1 < 13; ++s)
        if (g[s] <= level && g[s + 1] > level) {
          const double t = (s - 6) * 0.5 + 0.5 * (level - g[s]) / (g[s + 1] - g[s]);
          if (std::fabs(t) < std::fabs(t_best)) t_best = t;
        }
      if (std::fabs(t_best) > 2.0) continue;
      rx_.push_back(q.x + t_best * ba);
      ry_.push_back(q.y + t_best * bb);
      inner += g[12];
      outer += g[0];
      ++nio;
    }
    if (nio < std::max(6.0, 0.4 * len)) continue;
    Line L;
    if (!FitTls(rx_.data(), ry_.data(), nio, ba, bb, &L.a, &L.b, &L.c)) continue;
    L.len = len;
    L.inner = inner / nio;
    L.outer = outer / nio;
    if (L.inner - L.outer < p_.min_contrast || L.inner <= threshold) continue;
    // Hints: the deck centre on the bright side, far from the line.
    // Full px: x_w = (x_f + 0.5) / f - 0.5, so f (a x_w + b y_w + c) = a x_f + b y_f + lc.
    const double la = L.a, lb = L.b, lc = L.c * f + 0.5 * (L.a + L.b) * (1.0 - f);
    if (hints.cross) {
      const double s = la * hints.cross_x_px + lb * hints.cross_y_px + lc;
      if (s < 3.0 * hints.cross_half_width_px) continue;
    }
    if (hints.ring && hints.ring->IsValid()) {
      const double s = la * hints.ring->cx + lb * hints.ring->cy + lc;
      if (s < 1.15 * std::min(hints.ring->a, hints.ring->b)) continue;
    }
    lines[nlines++] = L;
  }
  if (nlines == 0) return;

  // Two directions about 90 deg apart; per direction at most one line per bright side.
  int ref = 0;
  for (int i = 1; i < nlines; ++i)
    if (lines[i].len > lines[ref].len) ref = i;
  int slot[2][2] = {{-1, -1}, {-1, -1}};  // [group][side]
  double gdir[2][2] = {{lines[ref].a, lines[ref].b}, {-lines[ref].b, lines[ref].a}};
  for (int i = 0; i < nlines; ++i) {
    const Line& L = lines[i];
    const double c0 = L.a * gdir[0][0] + L.b * gdir[0][1];
    const double c1 = L.a * gdir[1][0] + L.b * gdir[1][1];
    int g, s;
    if (std::fabs(c0) >= 0.9) {  // within ~25 deg of the reference direction
      g = 0;
      s = c0 > 0 ? 0 : 1;
    } else if (std::fabs(c1) >= 0.85) {  // 90 +- ~30 deg
      g = 1;
      s = c1 > 0 ? 0 : 1;
    } else {
      continue;
    }
    if (slot[g][s] < 0 || L.inner > lines[slot[g][s]].inner) slot[g][s] = i;
  }
  // A parallel pair must face each other (the deck between them): else keep the whiter one.
  for (int g = 0; g < 2; ++g) {
    if (slot[g][0] < 0 || slot[g][1] < 0) continue;
    const Line& A = lines[slot[g][0]];
    const Line& B = lines[slot[g][1]];
    // A point of B on A's bright side and vice versa: B's offset along A's normal.
    const double px = -B.a * B.c, py = -B.b * B.c;  // foot of B from the origin
    const double qx = -A.a * A.c, qy = -A.b * A.c;
    const bool facing = A.a * px + A.b * py + A.c > min_len && B.a * qx + B.b * qy + B.c > min_len;
    if (!facing) slot[g][A.inner >= B.inner ? 1 : 0] = -1;
  }
  // Sides in full px, in the order g0s0, g1s0, g0s1, g1s1 (around the square).
  const int order[4][2] = {{0, 0}, {1, 0}, {0, 1}, {1, 1}};
  double fl[4][3];
  bool have[4];
  for (int k = 0; k < 4; ++k) {
    const int i = slot[order[k][0]][order[k][1]];
    have[k] = i >= 0;
    if (!have[k]) continue;
    const Line& L = lines[i];
    fl[k][0] = L.a;
    fl[k][1] = L.b;
    fl[k][2] = L.c * f + 0.5 * (L.a + L.b) * (1.0 - f);
    out->line[out->sides][0] = fl[k][0];
    out->line[out->sides][1] = fl[k][1];
    out->line[out->sides][2] = fl[k][2];
    ++out->sides;
  }
  // Corners of adjacent sides (k, k+1), with a 90 deg +- 30 check in projection.
  double cx[4], cy[4];
  bool have_c[4];
  for (int k = 0; k < 4; ++k) {
    const int k1 = (k + 1) % 4;
    have_c[k] = have[k] && have[k1] &&
                std::fabs(fl[k][0] * fl[k1][0] + fl[k][1] * fl[k1][1]) < 0.5 &&
                Intersect(fl[k], fl[k1], &cx[k], &cy[k]);
    if (!have_c[k]) continue;
    out->corner_px[out->corners][0] = cx[k];
    out->corner_px[out->corners][1] = cy[k];
    out->corner_in_view[out->corners] =
        cx[k] >= 0 && cy[k] >= 0 && cx[k] < full_w && cy[k] < full_h;
    ++out->corners;
  }
  // Side length in full px against what the ring or the cross implies.
  auto scale_ok = [&](double side) {
    const double tol = p_.scale_tolerance;
    if (hints.ring && hints.ring->IsValid()) {
      const double e = p_.side_per_ring_radius * std::sqrt(hints.ring->a * hints.ring->b);
      if (side > tol * e || side * tol < e) return false;
    }
    if (hints.cross && hints.cross_half_width_px > 0) {
      // The inscribed radius is coarse (work-image distance transform): twice the tolerance.
      const double e = p_.side_per_cross_half_width * hints.cross_half_width_px;
      if (side > 2 * tol * e || side * 2 * tol < e) return false;
    }
    return true;
  };
  if (out->sides == 4 && out->corners == 4) {
    // Diagonals: corner 0 (sides 0,1) - corner 2 (sides 2,3); corner 1 - corner 3.
    double d0[3], d1[3];
    auto line_through = [](double x0, double y0, double x1, double y1, double* l) {
      l[0] = y0 - y1;
      l[1] = x1 - x0;
      l[2] = x0 * y1 - x1 * y0;
    };
    line_through(cx[0], cy[0], cx[2], cy[2], d0);
    line_through(cx[1], cy[1], cx[3], cy[3], d1);
    double x, y;
    if (!Intersect(d0, d1, &x, &y)) return;
    double mean_side = 0;
    for (int k = 0; k < 4; ++k)
      mean_side += 0.25 * std::hypot(cx[(k + 1) % 4] - cx[k], cy[(k + 1) % 4] - cy[k]);
    // Sanity: sides of a square in a near-top-down view; the centre inside.
    for (int k = 0; k < 4; ++k) {
      const double s = std::hypot(cx[(k + 1) % 4] - cx[k], cy[(k + 1) % 4] - cy[k]);
      if (s < 0.5 * mean_side || s > 1.5 * mean_side) return;
      if (fl[k][0] * x + fl[k][1] * y + fl[k][2] <= 0) return;
    }
    if (!scale_ok(mean_side)) return;
    out->center_found = true;
    out->center_x_px = x;
    out->center_y_px = y;
    out->center_std_px = p_.std_four_sides_px + p_.std_four_sides_frac * mean_side;
    return;
  }
  if (out->sides == 3 && out->corners == 2) {
    // The middle side m is adjacent to both others: the missing side is m + 2.
    int m = -1;
    for (int k = 0; k < 4; ++k)
      if (have[k] && have[(k + 1) % 4] && have[(k + 3) % 4]) m = k;
    if (m < 0) return;
    const int kp = (m + 1) % 4, km = (m + 3) % 4;
    // Corners: m with m+1 is corner m; m-1 with m is corner m-1.
    const double ax = cx[m], ay = cy[m], bx = cx[km], by = cy[km];
    if (!have_c[m] || !have_c[km]) return;
    const double s = std::hypot(bx - ax, by - ay);
    if (s < min_len * f || !scale_ok(s)) return;
    // Directions of the parallel sides pointing into the deck (positive side of m).
    double ux = 0, uy = 0;
    for (int k : {kp, km}) {
      double dx = -fl[k][1], dy = fl[k][0];
      if (fl[m][0] * dx + fl[m][1] * dy < 0) dx = -dx, dy = -dy;
      ux += dx;
      uy += dy;
    }
    const double un = std::hypot(ux, uy);
    if (un < 1e-6) return;
    const double x = 0.5 * (ax + bx) + 0.5 * s * ux / un;
    const double y = 0.5 * (ay + by) + 0.5 * s * uy / un;
    out->center_found = true;
    out->center_x_px = x;
    out->center_y_px = y;
    out->center_std_px = std::max(1.0, p_.std_three_sides_frac * s);
  }
}

}  // namespace deck::track_internal
