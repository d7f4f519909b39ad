#include "internal/ring_refine.hpp"

#include <algorithm>
#include <cmath>

namespace deck::internal {
namespace {
constexpr double kPi = 3.14159265358979323846;

inline bool Inside(const ImageView& im, double x, double y) {
  return x >= 1 && y >= 1 && x <= im.width - 2 && y <= im.height - 2;
}
inline double Sample(const ImageView& im, double x, double y) {
  const int xi = static_cast<int>(x), yi = static_cast<int>(y);
  const double fx = x - xi, fy = y - yi;
  const std::uint8_t* r0 = im.row(yi) + xi;
  const std::uint8_t* r1 = r0 + im.stride_bytes;
  const double top = r0[0] + fx * (r0[1] - r0[0]);
  const double bot = r1[0] + fx * (r1[1] - r1[0]);
  return top + fy * (bot - top);
}

// Strongest step along p0 -> p1 (sampled every `step` px) where the intensity changes with the
// given sign (+1: increases from p0 to p1); returns its fraction in [0, 1] or -1.
double StrongestStep(const ImageView& im, double x0, double y0, double x1, double y1, int sign,
                     double min_step) {
  const double len = std::hypot(x1 - x0, y1 - y0);
  const int n = std::min(120, std::max(5, static_cast<int>(len / 0.5)));
  double prof[121];
  for (int j = 0; j <= n; ++j) {
    const double f = static_cast<double>(j) / n;
    const double x = x0 + f * (x1 - x0), y = y0 + f * (y1 - y0);
    if (!Inside(im, x, y)) return -1;
    prof[j] = Sample(im, x, y);
  }
  int best = -1;
  double bv = min_step;
  for (int j = 2; j + 2 <= n; ++j) {
    const double g = sign * (prof[j + 1] - prof[j - 1]);
    if (g > bv) {
      bv = g;
      best = j;
    }
  }
  if (best < 0) return -1;
  const double gm = sign * (prof[best] - prof[best - 2]);
  const double gp = sign * (prof[best + 2] - prof[best]);
  const double den = gm - 2 * bv + gp;
  const double off = den < 0 ? std::max(-0.5, std::min(0.5, 0.5 * (gm - gp) / den)) : 0.0;
  return (best + off) / n;
}
}  // namespace

namespace {
bool RingRefineImpl(const ImageView& im, Ellipse* e_io, double r_min, double r_max,
                    RingRefineBuffers* buf, double ray_scale);
}  // namespace

bool RingRefine(const ImageView& im, Ellipse* e_io, double r_min, double r_max,
                RingRefineBuffers* buf, double ray_scale) noexcept {
  try {
    return RingRefineImpl(im, e_io, r_min, r_max, buf, std::max(1e-3, ray_scale));
  } catch (...) {  // std::bad_alloc only: keep the ellipse as it is
    return false;
  }
}

namespace {
bool RingRefineImpl(const ImageView& im, Ellipse* e_io, double r_min, double r_max,
                    RingRefineBuffers* buf, double ray_scale) {
  const Ellipse e = *e_io;
  buf->outer.clear();
  buf->inner.clear();
  buf->inner_r.clear();
  const double per = kPi * (3 * (e.a + e.b) - std::sqrt((3 * e.a + e.b) * (e.a + 3 * e.b)));
  const int n = std::max(48, std::min(1024, static_cast<int>(per / (2.0 * ray_scale))));
  const double c = std::cos(e.theta_rad), s = std::sin(e.theta_rad);
  for (int k = 0; k < n; ++k) {
    const double t = 2 * kPi * k / n;
    const double px = e.cx + c * e.a * std::cos(t) - s * e.b * std::sin(t);
    const double py = e.cy + s * e.a * std::cos(t) + c * e.b * std::sin(t);
    if (!Inside(im, px, py)) continue;
    // Outer edge: radial search 0.94 .. 1.06, intensity increasing outwards.
    const double ox0 = e.cx + 0.94 * (px - e.cx), oy0 = e.cy + 0.94 * (py - e.cy);
    const double ox1 = e.cx + 1.06 * (px - e.cx), oy1 = e.cy + 1.06 * (py - e.cy);
    const double fo = StrongestStep(im, ox0, oy0, ox1, oy1, +1, 10.0);
    if (fo >= 0) {
      const double r = 0.94 + 0.12 * fo;
      buf->outer.push_back(
          {static_cast<float>(e.cx + r * (px - e.cx)), static_cast<float>(e.cy + r * (py - e.cy))});
    }
    // Inner edge: radial search r_min .. r_max, intensity increasing inwards.
    const double ix0 = e.cx + r_max * (px - e.cx), iy0 = e.cy + r_max * (py - e.cy);
    const double ix1 = e.cx + r_min * (px - e.cx), iy1 = e.cy + r_min * (py - e.cy);
    const double fi = StrongestStep(im, ix0, iy0, ix1, iy1, +1, 10.0);
    if (fi >= 0) {
      const double r = r_max - (r_max - r_min) * fi;
      buf->inner.push_back(
          {static_cast<float>(e.cx + r * (px - e.cx)), static_cast<float>(e.cy + r * (py - e.cy))});
      buf->inner_r.push_back(static_cast<float>(r));
    }
  }
  const int no = static_cast<int>(buf->outer.size()), ni = static_cast<int>(buf->inner.size());
  if (no < 12 || ni < 12) return false;
  // Keep inner points near the median ratio (drops cross-arm edges and clutter).
  buf->sorted.assign(buf->inner_r.begin(), buf->inner_r.end());
  std::nth_element(buf->sorted.begin(), buf->sorted.begin() + ni / 2, buf->sorted.end());
  const float med = buf->sorted[ni / 2];
  int m = 0;
  for (int i = 0; i < ni; ++i)
    if (std::abs(buf->inner_r[i] - med) < 0.025f) buf->inner[m++] = buf->inner[i];
  if (m < 12) return false;
  Ellipse out;
  double ratio = 0;
  if (!FitConcentricEllipses(buf->outer.data(), no, buf->inner.data(), m, &out, &ratio))
    return false;
  // The concentric-similar fit ignores perspective (the inner circle's image is neither
  // concentric with nor similar to the outer one) and, being algebraic, shrinks short arcs.
  // Refine it with the exact model of two concentric coplanar circles on the Sampson distance.
  Ellipse inner;
  if (!FitConcentricCircleImages(buf->outer.data(), no, buf->inner.data(), m, out, ratio, &out,
                                 &inner))
    return false;
  ratio = std::sqrt(inner.a * inner.b / (out.a * out.b));
  // Guard against inner points from another edge (cross arm, clutter) pulling the shared
  // shape: keep the joint fit only when it explains the outer edge about as well as the outer
  // edge alone does.
  Ellipse single;
  if (FitEllipse(buf->outer.data(), no, &single)) {
    const double rs = RmsResidual(single, buf->outer.data(), no);
    const double rj = RmsResidual(out, buf->outer.data(), no);
    if (rj > rs + 0.15) return false;
  }
  const Ellipse ec = e.Canonical();
  if (std::hypot(out.cx - ec.cx, out.cy - ec.cy) > 0.3 * ec.b ||
      std::abs(out.a - ec.a) > 0.3 * ec.a || std::abs(out.b - ec.b) > 0.3 * ec.b ||
      std::abs(ratio - med) > 0.05)
    return false;
  *e_io = out;
  return true;
}
}  // namespace

}  // namespace deck::internal
