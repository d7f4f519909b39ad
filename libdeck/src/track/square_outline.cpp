#include "square_outline.hpp"

#include <algorithm>
#include <cmath>
#include <cstdint>

namespace deck::track_internal {
namespace {

constexpr double kCosNormal = 0.94;  // ~20 deg between a point's gradient and the line normal
constexpr int kScorePoints = 300;    // points a RANSAC hypothesis is scored on, at most about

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
                        const SquareHints& hints, int full_w, int full_h, SquareOutline* out) {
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
  // Edge points: local maxima of the Sobel magnitude along the gradient (thin edges, whatever
  // the levels on either side: a white square on a grey roof is not split by the dark/bright
  // threshold that finds the cross), strong enough for `min_contrast`.
  grad_.create(h, w, CV_32FC3);  // gx, gy, magnitude; allocated once per size
  for (int v = 0; v < h; ++v) {
    float* gr = grad_.ptr<float>(v);
    if (v == 0 || v == h - 1) {
      for (int u = 0; u < 3 * w; ++u) gr[u] = 0.f;
      continue;
    }
    const std::uint8_t* g0 = work.ptr<std::uint8_t>(v - 1);
    const std::uint8_t* g1 = work.ptr<std::uint8_t>(v);
    const std::uint8_t* g2 = work.ptr<std::uint8_t>(v + 1);
    gr[0] = gr[1] = gr[2] = 0.f;
    gr[3 * (w - 1)] = gr[3 * (w - 1) + 1] = gr[3 * (w - 1) + 2] = 0.f;
    for (int u = 1; u + 1 < w; ++u) {
      const float gx =
          (g0[u + 1] + 2.f * g1[u + 1] + g2[u + 1]) - (g0[u - 1] + 2.f * g1[u - 1] + g2[u - 1]);
      const float gy =
          (g2[u - 1] + 2.f * g2[u] + g2[u + 1]) - (g0[u - 1] + 2.f * g0[u] + g0[u + 1]);
      gr[3 * u] = gx;
      gr[3 * u + 1] = gy;
      gr[3 * u + 2] = std::sqrt(gx * gx + gy * gy);
    }
  }
  (void)mask;
  // A step of C grey levels gives a Sobel magnitude of about 4 C (2 C once box-blurred).
  const float min_grad = static_cast<float>(2.0 * p_.min_contrast);
  for (int v = 2; v + 2 < h; ++v) {
    const float* gm = grad_.ptr<float>(v);
    for (int u = 2; u + 2 < w; ++u) {
      const float mag = gm[3 * u + 2];
      if (mag < min_grad) continue;
      const float nx = gm[3 * u] / mag, ny = gm[3 * u + 1] / mag;
      const int du = nx > 0.3827f ? 1 : (nx < -0.3827f ? -1 : 0);
      const int dv = ny > 0.3827f ? 1 : (ny < -0.3827f ? -1 : 0);
      const float m1 = grad_.ptr<float>(v + dv)[3 * (u + du) + 2];
      const float m0 = grad_.ptr<float>(v - dv)[3 * (u - du) + 2];
      if (mag < m0 || mag <= m1) continue;
      pts_.push_back({static_cast<float>(u), static_cast<float>(v), nx, ny});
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
  const double min_len = p_.min_side_len_px * hints.size_scale / f;
  const double tol = p_.inlier_work_px;
  Line lines[8];
  int nlines = 0;
  for (int attempt = 0; attempt < p_.max_lines + 4 && nlines < std::min(p_.max_lines, 8);
       ++attempt) {
    // Best hypothesis: from one point and its gradient (even iterations) or two points.
    // Inliers of a x + b y + c = 0 within t, counting every `stride`-th point.
    auto count = [&](double a, double b, double c, double t, int stride) {
      int cnt = 0;
      for (int k = 0; k < n; k += stride) {
        const EdgePoint& q = pts_[k];
        if (!taken_[k] && std::fabs(a * q.x + b * q.y + c) <= t &&
            a * q.nx + b * q.ny >= kCosNormal)
          ++cnt;
      }
      return cnt;
    };
    int best = 0;
    double ba = 0, bb = 0, bc = 0;
    // Hypotheses are scored on at most about kScorePoints points: the cost stays bounded on
    // cluttered real frames (thousands of edge points), the refit below uses them all.
    const int stride = std::max(1, n / kScorePoints);
    for (int it = 0; it < p_.ransac_iterations; ++it) {
      const int i = next(n), j = next(n);
      const EdgePoint &pi = pts_[i], &pj = pts_[j];
      if (taken_[i]) continue;
      double a = pi.nx, b = pi.ny;
      if (it % 2) {
        if (taken_[j]) continue;
        const double dx = pj.x - pi.x, dy = pj.y - pi.y, d = std::hypot(dx, dy);
        if (d < 8.0) continue;
        a = -dy / d, b = dx / d;
        if (a * pi.nx + b * pi.ny < 0) a = -a, b = -b;
        if (a * pi.nx + b * pi.ny < kCosNormal || a * pj.nx + b * pj.ny < kCosNormal) continue;
      }
      const double c = -(a * pi.x + b * pi.y);
      const int cnt = stride * count(a, b, c, tol, stride);
      if (cnt > best) {
        best = cnt;
        ba = a, bb = b, bc = c;
      }
    }
    // Local optimisation: refit to the inliers (wider band first) and recount.
    for (int round = 0; round < 3 && best >= 2; ++round) {
      const double t = round == 0 ? 2.0 * tol : tol;
      rx_.clear();
      ry_.clear();
      for (int k = 0; k < n; ++k) {
        const EdgePoint& q = pts_[k];
        if (!taken_[k] && std::fabs(ba * q.x + bb * q.y + bc) <= t &&
            ba * q.nx + bb * q.ny >= kCosNormal) {
          rx_.push_back(q.x);
          ry_.push_back(q.y);
        }
      }
      double a, b, c;
      if (!FitTls(rx_.data(), ry_.data(), static_cast<int>(rx_.size()), ba, bb, &a, &b, &c)) break;
      const int cnt = count(a, b, c, tol, 1);
      if (round > 0 && cnt < best) break;
      best = cnt;
      ba = a, bb = b, bc = c;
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
    L.t0 = 1e18;
    L.t1 = -1e18;
    for (int k = 0; k < nio; ++k) {
      const double t = -L.b * rx_[k] + L.a * ry_[k];
      L.t0 = std::min(L.t0, t);
      L.t1 = std::max(L.t1, t);
    }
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
  int slot_of[8];
  double max_inner[2][2] = {{-1, -1}, {-1, -1}};
  double gdir[2][2] = {{lines[ref].a, lines[ref].b}, {-lines[ref].b, lines[ref].a}};
  for (int i = 0; i < nlines; ++i) {
    slot_of[i] = -1;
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
    slot_of[i] = 2 * g + s;
    max_inner[g][s] = std::max(max_inner[g][s], L.inner);
  }
  // Per slot, the longest line whose inner side is about as white as the whitest: the deck's
  // side rather than a roof edge (greyer inside) or an object on the deck (shorter).
  for (int i = 0; i < nlines; ++i) {
    if (slot_of[i] < 0) continue;
    const int g = slot_of[i] / 2, s = slot_of[i] % 2;
    if (lines[i].inner < max_inner[g][s] - 30.0) continue;
    if (slot[g][s] < 0 || lines[i].len > lines[slot[g][s]].len) slot[g][s] = i;
  }
  // A parallel pair must face each other (the deck between them): else keep the longer one.
  for (int g = 0; g < 2; ++g) {
    if (slot[g][0] < 0 || slot[g][1] < 0) continue;
    const Line& A = lines[slot[g][0]];
    const Line& B = lines[slot[g][1]];
    // The middle of B's run on A's bright side and vice versa.
    const double tb = 0.5 * (B.t0 + B.t1), ta = 0.5 * (A.t0 + A.t1);
    const double px = -B.a * B.c - B.b * tb, py = -B.b * B.c + B.a * tb;
    const double qx = -A.a * A.c - A.b * ta, qy = -A.b * A.c + A.a * ta;
    const bool facing = A.a * px + A.b * py + A.c > min_len && B.a * qx + B.b * qy + B.c > min_len;
    if (!facing) slot[g][A.len >= B.len ? 1 : 0] = -1;  // keep the longer
  }
  // Sides in full px, in the order g0s0, g1s0, g0s1, g1s1 (around the square).
  const int order[4][2] = {{0, 0}, {1, 0}, {0, 1}, {1, 1}};
  double fl[4][3];
  double run[4][2];  // run ends along (-b, a), full px
  int src[4];
  for (int k = 0; k < 4; ++k) {
    src[k] = slot[order[k][0]][order[k][1]];
    if (src[k] < 0) continue;
    const Line& L = lines[src[k]];
    fl[k][0] = L.a;
    fl[k][1] = L.b;
    fl[k][2] = L.c * f + 0.5 * (L.a + L.b) * (1.0 - f);
    // t along (-b, a) is invariant up to the offset: full t = f t_w + 0.5 (f - 1) (a - b).
    run[k][0] = L.t0 * f + 0.5 * (f - 1.0) * (L.a - L.b);
    run[k][1] = L.t1 * f + 0.5 * (f - 1.0) * (L.a - L.b);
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
  // Solves with the sides in `use` (bits 0..3); false when they do not make a plausible square
  // (corners not ~90 deg, a side's visible run reaching past its corners, wrong size).
  auto solve = [&](unsigned use, SquareOutline* o) {
    *o = SquareOutline();
    bool have[4];
    for (int k = 0; k < 4; ++k) {
      have[k] = src[k] >= 0 && (use >> k & 1u);
      if (!have[k]) continue;
      for (int e = 0; e < 3; ++e) o->line[o->sides][e] = fl[k][e];
      ++o->sides;
    }
    double cx[4], cy[4];
    bool have_c[4];
    bool ok = true;
    for (int k = 0; k < 4; ++k) {
      const int k1 = (k + 1) % 4;
      have_c[k] = have[k] && have[k1] &&
                  std::fabs(fl[k][0] * fl[k1][0] + fl[k][1] * fl[k1][1]) < 0.5 &&
                  Intersect(fl[k], fl[k1], &cx[k], &cy[k]);
      if (have[k] && have[k1] && !have_c[k]) ok = false;
      if (!have_c[k]) continue;
      o->corner_px[o->corners][0] = cx[k];
      o->corner_px[o->corners][1] = cy[k];
      o->corner_in_view[o->corners] = cx[k] >= 0 && cy[k] >= 0 && cx[k] < full_w && cy[k] < full_h;
      ++o->corners;
    }
    if (!ok) return false;
    // Each side's visible run lies between its corners: corner k ends side k and starts
    // side k+1. A run past a corner means one of the two lines is not the square's.
    for (int k = 0; k < 4; ++k) {
      if (!have[k]) continue;
      const double dx = -fl[k][1], dy = fl[k][0];
      double lo = -1e18, hi = 1e18;
      const int kprev = (k + 3) % 4;
      double side = 0;
      if (have_c[k]) {
        const double t = dx * cx[k] + dy * cy[k];
        if (have_c[kprev]) {
          lo = std::min(t, dx * cx[kprev] + dy * cy[kprev]);
          hi = std::max(t, dx * cx[kprev] + dy * cy[kprev]);
          side = hi - lo;
        } else {
          // Only corner k: the run lies on the side of it away from side k+1.
          const double toward = -(fl[(k + 1) % 4][0] * dx + fl[(k + 1) % 4][1] * dy);
          (toward > 0 ? hi : lo) = t;
        }
      } else if (have_c[kprev]) {
        const double t = dx * cx[kprev] + dy * cy[kprev];
        const double toward = -(fl[kprev][0] * dx + fl[kprev][1] * dy);
        lo = -1e18;
        hi = 1e18;
        (toward > 0 ? hi : lo) = t;
      }
      const double slack = 3.0 + 0.03 * side + f;
      if (run[k][0] < lo - slack || run[k][1] > hi + slack) return false;
    }
    if (o->sides == 4 && o->corners == 4) {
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
      if (!Intersect(d0, d1, &x, &y)) return false;
      double mean_side = 0;
      for (int k = 0; k < 4; ++k)
        mean_side += 0.25 * std::hypot(cx[(k + 1) % 4] - cx[k], cy[(k + 1) % 4] - cy[k]);
      for (int k = 0; k < 4; ++k) {
        const double sl = std::hypot(cx[(k + 1) % 4] - cx[k], cy[(k + 1) % 4] - cy[k]);
        if (sl < 0.5 * mean_side || sl > 1.5 * mean_side) return false;
        if (fl[k][0] * x + fl[k][1] * y + fl[k][2] <= 0) return false;
      }
      if (!scale_ok(mean_side)) return false;
      o->center_found = true;
      o->center_x_px = x;
      o->center_y_px = y;
      o->center_std_px = p_.std_four_sides_px + p_.std_four_sides_frac * mean_side;
      return true;
    }
    if (o->sides == 3 && o->corners == 2) {
      // The middle side m is adjacent to both others: the missing side is m + 2.
      int m = -1;
      for (int k = 0; k < 4; ++k)
        if (have[k] && have[(k + 1) % 4] && have[(k + 3) % 4]) m = k;
      if (m < 0) return false;
      const int kp = (m + 1) % 4, km = (m + 3) % 4;
      if (!have_c[m] || !have_c[km]) return false;
      const double ax = cx[m], ay = cy[m], bx = cx[km], by = cy[km];
      const double sl = std::hypot(bx - ax, by - ay);
      if (sl < min_len * f || !scale_ok(sl)) return false;
      // Both corners in view (a little margin): extrapolated far, the sides are too uncertain.
      const double mg = 0.05 * sl;
      for (const double* q : {cx + m, cx + km}) {
        const double qy = q == cx + m ? cy[m] : cy[km];
        if (*q < -mg || qy < -mg || *q > full_w - 1 + mg || qy > full_h - 1 + mg) return false;
      }
      // The parallel sides' runs are no longer than the square's side.
      for (int k : {kp, km})
        if (run[k][1] - run[k][0] > 1.2 * sl) return false;
      // Directions of the parallel sides pointing into the deck (positive side of m).
      double ux = 0, uy = 0;
      for (int k : {kp, km}) {
        double dx = -fl[k][1], dy = fl[k][0];
        if (fl[m][0] * dx + fl[m][1] * dy < 0) dx = -dx, dy = -dy;
        ux += dx;
        uy += dy;
      }
      double un = std::hypot(ux, uy);
      if (un < 1e-6) return false;
      ux /= un;
      uy /= un;
      // The centre is half a side from the middle M of AB along the midline, which runs to the
      // vanishing point V of the parallel sides; with the local scale at M taken from |AB|,
      // the distance in the image is D h / (D + h) for h = |AB| / 2 and D the signed distance
      // from M to V (positive on the deck's side): the 1-D projective map along the midline.
      const double mx = 0.5 * (ax + bx), my = 0.5 * (ay + by), hh = 0.5 * sl;
      double dist = hh;
      double vx, vy;
      double persp = 0;  // h / |MV|: 0 for parallel sides, grows with the deck's tilt
      if (Intersect(fl[kp], fl[km], &vx, &vy)) {
        const double ddx = vx - mx, ddy = vy - my, dd = std::hypot(ddx, ddy);
        persp = hh / std::max(dd, 1e-9);
        const double sgn = fl[m][0] * ddx + fl[m][1] * ddy >= 0 ? 1.0 : -1.0;
        const double D = sgn * dd;
        if (dd > 2.0 * hh && dd < 1e7) {
          ux = sgn * ddx / dd;
          uy = sgn * ddy / dd;
          dist = D * hh / (D + hh);
        }
      }
      o->center_found = true;
      o->center_x_px = mx + dist * ux;
      o->center_y_px = my + dist * uy;
      // The unknown vanishing point of AB errs about as much as the one found corrects.
      o->center_std_px =
          std::max(1.0, sl * (p_.std_three_sides_frac + p_.std_three_sides_persp * persp));
      return true;
    }
    return o->sides <= 2;  // corners only
  };
  // All sides found; when they do not fit, leave one out (the shortest first).
  unsigned all = 0;
  for (int k = 0; k < 4; ++k)
    if (src[k] >= 0) all |= 1u << k;
  if (solve(all, out) && (out->center_found || out->sides <= 2)) return;
  int drop[4] = {0, 1, 2, 3};
  std::sort(drop, drop + 4, [&](int x, int y) {
    const double lx = src[x] >= 0 ? lines[src[x]].len : 1e18;
    const double ly = src[y] >= 0 ? lines[src[y]].len : 1e18;
    return lx != ly ? lx < ly : x < y;
  });
  SquareOutline trial;
  for (int d : drop) {
    if (src[d] < 0) continue;
    if (solve(all & ~(1u << d), &trial) && trial.center_found) {
      *out = trial;
      return;
    }
  }
  // No centre: report the sides and corners of the full set.
  solve(all, out);
  out->center_found = false;
}

}  // namespace deck::track_internal
