#include "track/ring_probe.hpp"

#include <algorithm>
#include <cmath>

namespace deck::track_internal {
namespace {

constexpr double kPi = 3.14159265358979323846;

// Bilinear sample; the caller guarantees 0 <= x < w-1, 0 <= y < h-1.
inline float Sample(const ImageView& img, double x, double y) {
  const int x0 = static_cast<int>(x), y0 = static_cast<int>(y);
  const float fx = static_cast<float>(x - x0), fy = static_cast<float>(y - y0);
  const std::uint8_t* r0 = img.row(y0) + x0;
  const std::uint8_t* r1 = r0 + img.stride_bytes;
  const float top = r0[0] + fx * (r0[1] - r0[0]);
  const float bot = r1[0] + fx * (r1[1] - r1[0]);
  return top + fy * (bot - top);
}

}  // namespace

RingProbe::RingProbe(int max_normals) {
  pts_.resize(static_cast<size_t>(std::max(8, max_normals)));
  inl_.resize(pts_.size());
  profile_.resize(512);
}

ProbeResult RingProbe::Probe(const ImageView& img, const Ellipse& e, double band_px, int normals,
                             double min_step, bool fit) noexcept {
  ProbeResult r;
  normals = std::min(normals, static_cast<int>(pts_.size()));
  r.normals = normals;
  if (img.empty() || !e.IsValid() || normals < 8) return r;
  const double step = 0.5;  // px along the normal
  const int half =
      std::min(static_cast<int>(band_px / step) + 2, static_cast<int>(profile_.size() / 2) - 1);
  const double ct = std::cos(e.theta_rad), st = std::sin(e.theta_rad);
  const double xmax = img.width - 1.001, ymax = img.height - 1.001;
  int n = 0;
  for (int i = 0; i < normals; ++i) {
    const double t = 2.0 * kPi * i / normals;
    const double lx = e.a * std::cos(t), ly = e.b * std::sin(t);
    const double px = e.cx + ct * lx - st * ly, py = e.cy + st * lx + ct * ly;
    // Outward normal: gradient of the implicit function, rotated to the image.
    double nx = std::cos(t) / e.a, ny = std::sin(t) / e.b;
    const double nn = std::hypot(nx, ny);
    nx /= nn;
    ny /= nn;
    const double gx = ct * nx - st * ny, gy = st * nx + ct * ny;
    const double x0 = px - half * step * gx, y0 = py - half * step * gy;
    const double x1 = px + half * step * gx, y1 = py + half * step * gy;
    if (std::min(x0, x1) < 0 || std::max(x0, x1) > xmax || std::min(y0, y1) < 0 ||
        std::max(y0, y1) > ymax)
      continue;
    ++r.normals_inside;
    const int len = 2 * half + 1;
    for (int k = 0; k < len; ++k) profile_[k] = Sample(img, x0 + k * step * gx, y0 + k * step * gy);
    // Rise across 2 px (4 samples) centred on k; strongest within the band.
    const int lim = static_cast<int>(band_px / step);
    float best = static_cast<float>(min_step);
    int kb = -1;
    for (int k = std::max(2, half - lim); k <= std::min(len - 3, half + lim); ++k) {
      const float d = profile_[k + 2] - profile_[k - 2];
      if (d > best) {
        best = d;
        kb = k;
      }
    }
    if (kb < 0) continue;
    // Sub-sample peak by a parabola through the neighbouring rises.
    double off = 0.0;
    if (kb > 2 && kb < len - 3) {
      const double dm = profile_[kb + 1] - profile_[kb - 3];
      const double dp = profile_[kb + 3] - profile_[kb - 1];
      const double den = dm - 2.0 * best + dp;
      if (den < 0) off = std::clamp(0.5 * (dm - dp) / den, -0.5, 0.5);
    }
    const double s = (kb - half + off) * step;
    pts_[n].x = static_cast<float>(px + s * gx);
    pts_[n].y = static_cast<float>(py + s * gy);
    ++n;
  }
  r.edges = n;
  r.inliers = n;
  if (r.normals_inside > 0) r.support = static_cast<double>(n) / r.normals_inside;
  if (!fit || n < 8) return r;
  Ellipse f;
  if (!FitEllipse(pts_.data(), n, &f)) return r;
  // Second round without the far points.
  for (int round = 0; round < 2; ++round) {
    const Conic q = ToConic(f);
    const double lim = round == 0 ? 3.0 : 1.5;
    int m = 0;
    for (int i = 0; i < n; ++i)
      if (std::abs(SampsonDistance(q, pts_[i].x, pts_[i].y)) <= lim) inl_[m++] = pts_[i];
    if (m < 8) return r;
    Ellipse g;
    if (!FitEllipse(inl_.data(), m, &g)) return r;
    f = g;
    r.inliers = m;
  }
  r.fitted = true;
  r.ellipse = f;
  r.rms_px = RmsResidual(f, inl_.data(), r.inliers);
  r.support = static_cast<double>(r.inliers) / r.normals_inside;
  return r;
}

}  // namespace deck::track_internal
