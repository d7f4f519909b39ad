#include "deck/track/close_range.hpp"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <opencv2/core.hpp>
#include <vector>

#include "deck/core/status.hpp"
#include "fusion_center.hpp"
#include "square_outline.hpp"

namespace deck {
namespace {

constexpr double kPi = 3.14159265358979323846;
constexpr int kCircleSamples = 96;

struct Candidate {
  float r = 0;
  int x = 0, y = 0;  // work image px
};

// Otsu's threshold over hist[lo..hi]; `gap` (may be null) receives the distance between the
// two class means. Returns lo when the range holds a single value.
int OtsuThreshold(const int* hist, int lo, int hi, double* gap) {
  double total = 0, sum_all = 0;
  for (int i = lo; i <= hi; ++i) {
    total += hist[i];
    sum_all += i * static_cast<double>(hist[i]);
  }
  double w0 = 0, sum0 = 0, best_var = -1;
  int thr = lo;
  double best_gap = 0;
  for (int i = lo; i <= hi; ++i) {
    w0 += hist[i];
    sum0 += i * static_cast<double>(hist[i]);
    if (w0 <= 0 || w0 >= total) continue;
    const double m0 = sum0 / w0, m1 = (sum_all - sum0) / (total - w0);
    const double var = w0 * (total - w0) * (m0 - m1) * (m0 - m1);
    if (var > best_var) {
      best_var = var;
      thr = i;
      best_gap = m1 - m0;
    }
  }
  if (gap) *gap = best_gap;
  return thr;
}

}  // namespace

const char* ToString(CenterSource s) {
  switch (s) {
    case CenterSource::kNone:
      return "none";
    case CenterSource::kCross:
      return "cross";
    case CenterSource::kRing:
      return "ring";
    case CenterSource::kAprilTag:
      return "apriltag";
    case CenterSource::kSquare:
      return "square";
  }
  return "?";
}

bool CloseRangeParams::IsValid(std::string* why) const {
  auto fail = [why](const std::string& m) {
    if (why) *why = m;
    return false;
  };
  if (!(reference_size_px >= 64 && reference_size_px <= 8192))
    return fail("reference_size_px must be in [64, 8192]");
  if (work_width_px < 80 || work_width_px > 4096)
    return fail("work_width_px must be in [80, 4096]");
  if (!(std::isfinite(min_arm_half_width_px) && min_arm_half_width_px > 0))
    return fail("min_arm_half_width_px must be > 0");
  if (min_arms < 2 || min_arms > 4) return fail("min_arms must be in [2, 4]");
  if (!(arm_circle_scale >= 1.2 && arm_circle_scale <= 4))
    return fail("arm_circle_scale must be in [1.2, 4]");
  if (!(centroid_disc_scale >= 1 && centroid_disc_scale <= 4))
    return fail("centroid_disc_scale must be in [1, 4]");
  if (!(std::isfinite(shadow_split_gap) && shadow_split_gap > 0))
    return fail("shadow_split_gap must be > 0");
  if (max_candidates < 1 || max_candidates > 64) return fail("max_candidates must be in [1, 64]");
  if (!(max_cross_ring_offset > 0 && max_cross_ring_offset <= 2))
    return fail("max_cross_ring_offset must be in (0, 2]");
  if (!(min_square_side_px >= 8 && min_square_side_px <= 4096))
    return fail("min_square_side_px must be in [8, 4096]");
  if (!(square_min_contrast > 0 && square_min_contrast < 255))
    return fail("square_min_contrast must be in (0, 255)");
  if (!(fusion_gate_sigmas >= 1 && fusion_gate_sigmas <= 20))
    return fail("fusion_gate_sigmas must be in [1, 20]");
  if (!(model_std_px >= 0 && model_std_px <= 20)) return fail("model_std_px must be in [0, 20]");
  const struct {
    const char* name;
    double v;
    bool positive;
  } stds[] = {{"cross_std_floor_px", cross_std_floor_px, true},
              {"cross_std_per_hw2", cross_std_per_hw2, false},
              {"ring_std_floor_px", ring_std_floor_px, true},
              {"ring_std_per_axis2", ring_std_per_axis2, false},
              {"square4_std_floor_px", square4_std_floor_px, true},
              {"square4_std_per_side", square4_std_per_side, false},
              {"square3_std_per_side", square3_std_per_side, true},
              {"square3_std_per_perspective", square3_std_per_perspective, false},
              {"tag_std_px", tag_std_px, true}};
  for (const auto& e : stds)
    if (!(std::isfinite(e.v) && (e.positive ? e.v > 0 : e.v >= 0) && e.v <= 100))
      return fail(std::string(e.name) +
                  (e.positive ? " must be in (0, 100]" : " must be in [0, 100]"));
  if (!(square_side_per_ring_radius > 1 && square_side_per_ring_radius <= 10))
    return fail("square_side_per_ring_radius must be in (1, 10]");
  std::string sub;
  if (use_apriltag && !apriltag.IsValid(&sub)) return fail("apriltag." + sub);
  return true;
}

struct CloseRangeEstimator::Impl {
  CloseRangeParams p;
  cv::Mat work, mask, dist;  // created once per image size
  std::vector<Candidate> cands;
  std::unique_ptr<AprilTagFiducial> tags;
  track_internal::SquareFinder square;
  int run_start[kCircleSamples], run_len[kCircleSamples];
  signed char ring_state[kCircleSamples];  // 1 dark, 0 bright, -1 outside the image

  static track_internal::SquareFinderParams SquareParams(const CloseRangeParams& p) {
    track_internal::SquareFinderParams s;
    s.min_side_len_px = p.min_square_side_px;
    s.min_contrast = p.square_min_contrast;
    s.std_four_sides_px = p.square4_std_floor_px;
    s.std_four_sides_frac = p.square4_std_per_side;
    s.std_three_sides_frac = p.square3_std_per_side;
    s.std_three_sides_persp = p.square3_std_per_perspective;
    s.side_per_ring_radius = p.square_side_per_ring_radius;
    return s;
  }

  explicit Impl(const CloseRangeParams& params) : p(params), square(SquareParams(params)) {
    cands.reserve(4096);
    if (p.use_apriltag) tags = std::make_unique<AprilTagFiducial>(p.apriltag);
  }

  // Dark arms met by a circle of radius R about (x, y) in the work image; angles out.
  int CountArms(double x, double y, double R, double r, double* angles) {
    const int w = mask.cols, h = mask.rows;
    for (int i = 0; i < kCircleSamples; ++i) {
      const double t = 2.0 * kPi * i / kCircleSamples;
      const int u = static_cast<int>(std::lround(x + R * std::cos(t)));
      const int v = static_cast<int>(std::lround(y + R * std::sin(t)));
      ring_state[i] = (u < 0 || v < 0 || u >= w || v >= h) ? -1
                      : mask.at<std::uint8_t>(v, u)        ? 1
                                                           : 0;
    }
    // Start scanning at a non-dark sample so runs do not wrap.
    int s0 = -1;
    for (int i = 0; i < kCircleSamples; ++i)
      if (ring_state[i] != 1) {
        s0 = i;
        break;
      }
    if (s0 < 0) return 0;  // all dark: inside a blob, not a cross
    int runs = 0;
    int i = 0;
    while (i < kCircleSamples) {
      const int k = (s0 + i) % kCircleSamples;
      if (ring_state[k] != 1) {
        ++i;
        continue;
      }
      int len = 0;
      while (i < kCircleSamples && ring_state[(s0 + i) % kCircleSamples] == 1) {
        ++len;
        ++i;
      }
      run_start[runs] = k;
      run_len[runs] = len;
      ++runs;
    }
    // An arm of half-width ~0.7 r seen from R spans about 2 asin(0.7 r / R).
    const double expect = 2.0 * std::asin(std::min(1.0, 0.71 * r / R));
    const double step = 2.0 * kPi / kCircleSamples;
    int arms = 0;
    for (int j = 0; j < runs; ++j) {
      const double span = run_len[j] * step;
      if (span < 0.4 * expect || span > 2.2 * expect) return 0;  // blob or ring, not arms
      if (arms < 4) angles[arms] = (run_start[j] + 0.5 * (run_len[j] - 1)) * step;
      ++arms;
    }
    if (arms > 4) return 0;
    // Neighbouring arms of a cross are 90 deg apart (perspective bends it a little).
    for (int j = 0; j + 1 < std::min(arms, 4); ++j) {
      double d = std::remainder(angles[j + 1] - angles[j], 2.0 * kPi);
      d = std::fabs(d);
      const double to90 = std::fabs(std::remainder(d, 0.5 * kPi));
      if (to90 > 0.35 || d < 0.9) return 0;
    }
    return arms;
  }

  // Bilinear grey level of the work image; false outside.
  bool Grey(double x, double y, double* g) const {
    if (x < 0 || y < 0 || x > work.cols - 1.001 || y > work.rows - 1.001) return false;
    const int x0 = static_cast<int>(x), y0 = static_cast<int>(y);
    const double fx = x - x0, fy = y - y0;
    const std::uint8_t* r0 = work.ptr<std::uint8_t>(y0) + x0;
    const std::uint8_t* r1 = work.ptr<std::uint8_t>(y0 + 1) + x0;
    *g = (1 - fy) * ((1 - fx) * r0[0] + fx * r0[1]) + fy * ((1 - fx) * r1[0] + fx * r1[1]);
    return true;
  }

  // Midpoints of chords across the arm at direction phi from (x, y), at distances
  // [1.4 r, 3.2 r] along it; appended to (px, py). Returns the count added.
  int ArmPoints(double x, double y, double r, double phi, double thr, double* px, double* py, int n,
                int cap) const {
    const double ux = std::cos(phi), uy = std::sin(phi), nx = -uy, ny = ux;
    const double step = 0.25;
    const int added0 = n;
    for (double sd = 1.4 * r; sd <= 3.2 * r && n < cap; sd += 0.3 * r) {
      const double cx = x + sd * ux, cy = y + sd * uy;
      double g;
      if (!Grey(cx, cy, &g) || g > thr) continue;  // the chord's centre must be on the arm
      double ends[2];
      bool ok = true;
      for (int side = 0; side < 2 && ok; ++side) {
        const double dir = side == 0 ? -1.0 : 1.0;
        double prev = g, t = 0;
        ok = false;
        for (t = step; t <= 2.5 * r; t += step) {
          double gv;
          if (!Grey(cx + dir * t * nx, cy + dir * t * ny, &gv)) break;
          if (gv > thr) {  // crossing between t - step and t
            const double frac = (thr - prev) / std::max(gv - prev, 1e-6);
            ends[side] = dir * (t - step + frac * step);
            ok = true;
            break;
          }
          prev = gv;
        }
      }
      if (!ok) continue;
      const double width = ends[1] - ends[0];
      if (width < 0.6 * 1.41 * r || width > 2.5 * 1.41 * r) continue;
      const double mid = 0.5 * (ends[0] + ends[1]);
      px[n] = cx + mid * nx;
      py[n] = cy + mid * ny;
      ++n;
    }
    return n - added0;
  }

  // Total-least-squares line through points: centroid (mx, my), direction (dx, dy).
  static bool FitLine(const double* px, const double* py, int n, double* mx, double* my, double* dx,
                      double* dy) {
    if (n < 3) return false;
    double sx = 0, sy = 0;
    for (int i = 0; i < n; ++i) {
      sx += px[i];
      sy += py[i];
    }
    *mx = sx / n;
    *my = sy / n;
    double sxx = 0, sxy = 0, syy = 0;
    for (int i = 0; i < n; ++i) {
      const double a = px[i] - *mx, b = py[i] - *my;
      sxx += a * a;
      sxy += a * b;
      syy += b * b;
    }
    const double th = 0.5 * std::atan2(2 * sxy, sxx - syy);
    *dx = std::cos(th);
    *dy = std::sin(th);
    return sxx + syy > 1.0;
  }

  // The cross centre as the intersection of the arms' midlines (one line per pair of
  // opposite arms, or per single arm). Unbiased by perspective and shading, unlike a
  // centroid. Returns false when fewer than two lines are found or they are near parallel.
  bool RefineByArms(double* x, double* y, double r, const double* angles, int arms, double thr) {
    double lx[4], ly[4], ldx[4], ldy[4];
    int lines = 0;
    bool used[4] = {false, false, false, false};
    double px[64], py[64];
    const int na = std::min(arms, 4);
    for (int i = 0; i < na; ++i) {
      if (used[i]) continue;
      used[i] = true;
      int n = ArmPoints(*x, *y, r, angles[i], thr, px, py, 0, 64);
      for (int j = i + 1; j < na; ++j)
        if (!used[j] && std::fabs(std::remainder(angles[j] - angles[i], 2 * kPi)) > kPi - 0.5) {
          used[j] = true;
          n += ArmPoints(*x, *y, r, angles[j], thr, px, py, n, 64);
          break;
        }
      if (FitLine(px, py, n, &lx[lines], &ly[lines], &ldx[lines], &ldy[lines])) ++lines;
    }
    if (lines < 2) return false;
    // Intersect the first two lines: l0 + a d0 = l1 + b d1.
    const double det = ldx[0] * (-ldy[1]) - ldy[0] * (-ldx[1]);
    if (std::fabs(det) < 0.5) return false;  // less than 30 deg apart
    const double bx = lx[1] - lx[0], by = ly[1] - ly[0];
    const double a = (bx * (-ldy[1]) - by * (-ldx[1])) / det;
    const double ix = lx[0] + a * ldx[0], iy = ly[0] + a * ldy[0];
    if (std::hypot(ix - *x, iy - *y) > r) return false;  // not where the arms cross
    *x = ix;
    *y = iy;
    return true;
  }

  // Point about which the dark pixels of a disc balance (mean shift on the mask).
  void Centre(double* x, double* y, double rho) {
    const int w = mask.cols, h = mask.rows;
    for (int it = 0; it < 8; ++it) {
      const double lim = std::min({*x, *y, w - 1.0 - *x, h - 1.0 - *y});
      const double rr = std::min(rho, lim);
      if (rr < 2.0) return;
      const int x0 = static_cast<int>(std::ceil(*x - rr)), x1 = static_cast<int>(*x + rr);
      const int y0 = static_cast<int>(std::ceil(*y - rr)), y1 = static_cast<int>(*y + rr);
      double sx = 0, sy = 0, n = 0;
      for (int v = y0; v <= y1; ++v) {
        const std::uint8_t* row = work.ptr<std::uint8_t>(v);
        const std::uint8_t* mrow = mask.ptr<std::uint8_t>(v);
        for (int u = x0; u <= x1; ++u) {
          const double dx = u - *x, dy = v - *y;
          if (dx * dx + dy * dy > rr * rr || !mrow[u]) continue;
          // Weight by darkness so that anti-aliased edge pixels count in proportion.
          const double wgt = 255.0 - row[u];
          sx += wgt * u;
          sy += wgt * v;
          n += wgt;
        }
      }
      if (n <= 0) return;
      const double nx = sx / n, ny = sy / n;
      const double moved = std::hypot(nx - *x, ny - *y);
      *x = nx;
      *y = ny;
      if (moved < 0.01) return;
    }
  }
};

CloseRangeEstimator::CloseRangeEstimator(const CloseRangeParams& params) {
  std::string why;
  DECK_ENSURE(params.IsValid(&why), why.c_str());
  impl_ = std::make_unique<Impl>(params);
}
CloseRangeEstimator::~CloseRangeEstimator() = default;
CloseRangeEstimator::CloseRangeEstimator(CloseRangeEstimator&&) noexcept = default;
CloseRangeEstimator& CloseRangeEstimator::operator=(CloseRangeEstimator&&) noexcept = default;
const CloseRangeParams& CloseRangeEstimator::params() const noexcept { return impl_->p; }

bool CloseRangeEstimator::Estimate(const ImageView& image, const Ellipse* ring,
                                   CloseRangeEstimate* out, bool try_square) noexcept {
  const auto t0 = std::chrono::steady_clock::now();
  *out = CloseRangeEstimate();
  if (image.empty()) return false;
  Impl& m = *impl_;
  try {
    // Integer box downscale to at most work_width_px (written here, not cv::resize, so
    // that nothing is allocated per frame).
    const int f = std::max(1, (image.width + m.p.work_width_px - 1) / m.p.work_width_px);
    const double size_scale = std::max(image.width, image.height) / m.p.reference_size_px;
    const int ww = image.width / f, wh = image.height / f;
    if (ww < 8 || wh < 8) return false;
    m.work.create(wh, ww, CV_8UC1);
    m.mask.create(wh, ww, CV_8UC1);
    m.dist.create(wh + 2, ww + 2, CV_32FC1);
    const int area = f * f;
    int hist[256] = {0};
    for (int v = 0; v < wh; ++v) {
      std::uint8_t* dst = m.work.ptr<std::uint8_t>(v);
      for (int u = 0; u < ww; ++u) {
        int sum = 0;
        for (int dy = 0; dy < f; ++dy) {
          const std::uint8_t* r = image.row(v * f + dy) + u * f;
          for (int dx = 0; dx < f; ++dx) sum += r[dx];
        }
        dst[u] = static_cast<std::uint8_t>((sum + area / 2) / area);
        ++hist[dst[u]];
      }
    }
    // Otsu's threshold: dark pixels (ring, cross, dark ground) are 255 in the mask. A cast
    // shadow adds a third, middle mode (shadowed white paint) that Otsu lumps with the paint;
    // when the dark class itself splits into two well-separated modes, keep the darker one.
    int thr = OtsuThreshold(hist, 0, 255, nullptr);
    double gap = 0;
    const int thr2 = OtsuThreshold(hist, 0, thr, &gap);
    if (gap > m.p.shadow_split_gap) thr = thr2;
    for (int v = 0; v < wh; ++v) {
      const std::uint8_t* src = m.work.ptr<std::uint8_t>(v);
      std::uint8_t* dst = m.mask.ptr<std::uint8_t>(v);
      for (int u = 0; u < ww; ++u) dst[u] = src[u] <= thr ? 255 : 0;
    }
    const int passes = (ring && m.p.border_pass) ? 2 : 1;
    for (int pass = 0; pass < passes && !out->cross_found; ++pass) {
      const bool border_dark = pass == 1;
      // Chamfer distance (weights 1 and sqrt 2) to the nearest bright pixel. Pass 0: the frame
      // of the padded image counts as bright, so blobs cut by the border do not win. Pass 1
      // (only with a ring to check against, when pass 0 found no cross): the frame counts as
      // dark, so a cross whose centre sits at the border keeps its true width, and two arms
      // are enough.
      const float kD = 1.41421356f;
      for (int v = 0; v < wh + 2; ++v) {
        float* d = m.dist.ptr<float>(v);
        const std::uint8_t* mk = (v >= 1 && v <= wh) ? m.mask.ptr<std::uint8_t>(v - 1) : nullptr;
        for (int u = 0; u < ww + 2; ++u)
          d[u] = (mk && u >= 1 && u <= ww && mk[u - 1]) ? 1e9f : (mk || !border_dark ? 0.f : 1e9f);
      }
      for (int v = 1; v <= wh; ++v) {
        float* d = m.dist.ptr<float>(v);
        const float* up = m.dist.ptr<float>(v - 1);
        for (int u = 1; u <= ww; ++u)
          if (d[u] > 0)
            d[u] = std::min({d[u], d[u - 1] + 1.f, up[u] + 1.f, up[u - 1] + kD, up[u + 1] + kD});
      }
      for (int v = wh; v >= 1; --v) {
        float* d = m.dist.ptr<float>(v);
        const float* dn = m.dist.ptr<float>(v + 1);
        for (int u = ww; u >= 1; --u)
          if (d[u] > 0)
            d[u] = std::min({d[u], d[u + 1] + 1.f, dn[u] + 1.f, dn[u - 1] + kD, dn[u + 1] + kD});
      }
      const double sx = 1.0 / f, sy = 1.0 / f;
      // Local maxima of the distance (3x3), largest first.
      const float rmin = static_cast<float>(m.p.min_arm_half_width_px * size_scale * 1.41 * sx);
      m.cands.clear();
      for (int v = 1; v <= wh; ++v) {
        const float* up = m.dist.ptr<float>(v - 1);
        const float* d = m.dist.ptr<float>(v);
        const float* dn = m.dist.ptr<float>(v + 1);
        for (int u = 1; u <= ww; ++u) {
          const float c = d[u];
          if (c < rmin || m.cands.size() >= m.cands.capacity()) continue;
          if (c < d[u - 1] || c < d[u + 1] || c < up[u - 1] || c < up[u] || c < up[u + 1] ||
              c < dn[u - 1] || c < dn[u] || c < dn[u + 1])
            continue;
          m.cands.push_back({c, u - 1, v - 1});
        }
      }
      std::sort(m.cands.begin(), m.cands.end(), [](const Candidate& a, const Candidate& b) {
        return a.r != b.r ? a.r > b.r : (a.y != b.y ? a.y < b.y : a.x < b.x);
      });
      int tested = 0;
      double ang[4];
      for (size_t i = 0; i < m.cands.size() && tested < m.p.max_candidates; ++i) {
        const Candidate& c = m.cands[i];
        // Skip maxima next to a better one (plateaus give several).
        bool near = false;
        for (size_t j = 0; j < i && !near; ++j)
          near = std::hypot(m.cands[j].x - c.x, m.cands[j].y - c.y) < 1.5 * m.cands[j].r;
        if (near) continue;
        ++tested;
        const int arms = m.CountArms(c.x, c.y, m.p.arm_circle_scale * c.r, c.r, ang);
        if (arms < (border_dark ? 2 : m.p.min_arms)) continue;
        double x = c.x, y = c.y;
        m.Centre(&x, &y, m.p.centroid_disc_scale * c.r);
        if (m.p.arm_lines) m.RefineByArms(&x, &y, c.r, ang, arms, thr);
        const double fx = (x + 0.5) / sx - 0.5, fy = (y + 0.5) / sy - 0.5;
        if (ring) {
          const double off = std::hypot(fx - ring->cx, fy - ring->cy);
          // Pass 1 has less evidence (two arms): it must sit closer to the ring centre.
          const double lim = (border_dark ? 0.5 : 1.0) * m.p.max_cross_ring_offset;
          if (off > lim * std::min(ring->a, ring->b)) continue;
        }
        out->cross_found = true;
        out->cross_x_px = fx;
        out->cross_y_px = fy;
        out->cross_half_width_px = c.r / sx;
        out->cross_arms = arms;
        for (int k = 0; k < std::min(arms, 4); ++k) out->arm_angles_rad[k] = ang[k];
        break;
      }
    }
    if (try_square && m.p.use_square && (m.p.square_with_cross || !out->cross_found)) {
      track_internal::SquareHints hints;
      hints.cross = out->cross_found;
      hints.cross_x_px = out->cross_x_px;
      hints.cross_y_px = out->cross_y_px;
      hints.cross_half_width_px = out->cross_half_width_px;
      hints.ring = (ring && ring->IsValid()) ? ring : nullptr;
      hints.size_scale = size_scale;
      track_internal::SquareOutline sq;
      m.square.Find(m.work, m.mask, f, thr, hints, image.width, image.height, &sq);
      out->square_sides = sq.sides;
      out->square_corners = sq.corners;
      for (int k = 0; k < sq.corners; ++k) {
        out->square_corners_px[k][0] = sq.corner_px[k][0];
        out->square_corners_px[k][1] = sq.corner_px[k][1];
        out->square_corner_in_view[k] = sq.corner_in_view[k];
      }
      if (sq.center_found) {
        CenterCandidate& c = out->by_source[static_cast<int>(CenterSource::kSquare)];
        c.available = true;
        c.x_px = sq.center_x_px;
        c.y_px = sq.center_y_px;
        c.std_px = sq.center_std_px;
      }
    }
  } catch (...) {
    out->cross_found = false;  // OpenCV failure on a bad frame: no cross, keep going
    out->by_source[static_cast<int>(CenterSource::kSquare)] = CenterCandidate();
  }
  if (m.tags) {
    const bool have_k = m.p.intrinsics.IsValid(nullptr);
    m.tags->Detect(image, have_k ? &m.p.intrinsics : nullptr, &out->tag);
  }
  // Every source's own centre, then the gated inverse-variance fusion.
  CenterCandidate* by = out->by_source;
  if (out->tag.found) {
    CenterCandidate& c = by[static_cast<int>(CenterSource::kAprilTag)];
    c = {true, out->tag.center_x_px, out->tag.center_y_px, m.p.tag_std_px};
  }
  if (out->cross_found) {
    CenterCandidate& c = by[static_cast<int>(CenterSource::kCross)];
    c = {true, out->cross_x_px, out->cross_y_px,
         m.p.cross_std_floor_px +
             m.p.cross_std_per_hw2 * out->cross_half_width_px * out->cross_half_width_px};
  }
  if (ring && ring->IsValid()) {
    CenterCandidate& c = by[static_cast<int>(CenterSource::kRing)];
    c = {true, ring->cx, ring->cy,
         m.p.ring_std_floor_px +
             m.p.ring_std_per_axis2 * std::min(ring->a, ring->b) * std::min(ring->a, ring->b)};
  }
  track_internal::CenterMeasurement meas[kCenterSourceCount];
  track_internal::SourceMeasurements(*out, m.p.model_std_px, ~0u, meas);
  track_internal::FusedCenter fused;
  if (track_internal::FuseCenters(meas, kCenterSourceCount, m.p.fusion_gate_sigmas, &fused)) {
    out->found = true;
    out->center_x_px = fused.x_px;
    out->center_y_px = fused.y_px;
    out->center_std_px = fused.std_px;
    out->source = static_cast<CenterSource>(fused.best);
    out->sources_used = fused.used;
    out->sources_rejected = fused.rejected;
  }
  out->time_ms =
      std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - t0).count();
  return out->found;
}

}  // namespace deck
