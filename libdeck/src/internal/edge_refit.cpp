#include "internal/edge_refit.hpp"

#include <algorithm>
#include <cmath>

namespace deck::internal {
namespace {
constexpr double kPi = 3.14159265358979323846;

double Perimeter(const Ellipse& e) {
  const double a = e.a, b = e.b;
  return kPi * (3 * (a + b) - std::sqrt((3 * a + b) * (a + 3 * b)));
}

inline double Bilinear(const ImageView& im, double x, double y) {
  const int xi = static_cast<int>(x), yi = static_cast<int>(y);
  const double fx = x - xi, fy = y - yi;
  const std::uint8_t* r0 = im.row(yi) + xi;
  const std::uint8_t* r1 = r0 + im.stride_bytes;
  const double top = r0[0] + fx * (r0[1] - r0[0]);
  const double bot = r1[0] + fx * (r1[1] - r1[0]);
  return top + fy * (bot - top);
}
}  // namespace

Ellipse RefitOnEdges(const ImageView& im, const RectI& roi, const Ellipse& e0,
                     const EdgeRefitParams& p, std::vector<Point2f>* pts) {
  Ellipse e = e0;
  const double sgn = p.polarity == -1 ? -1.0 : 1.0;
  constexpr double h = 0.5;  // profile step, px
  const double x0 = roi.x + 1, y0 = roi.y + 1, x1 = roi.x + roi.width - 2,
               y1 = roi.y + roi.height - 2;
  for (int pass = 0; pass < 2; ++pass) {
    const double search = pass == 0 ? p.search_px : 0.5 * p.search_px;
    const int nsteps = std::min(30, static_cast<int>(std::ceil(search / h)));  // steps each side
    const double per = Perimeter(e);
    const int n =
        std::max(32, std::min(1536, static_cast<int>(per / std::max(0.1, p.normal_spacing_px))));
    const double c = std::cos(e.theta_rad), s = std::sin(e.theta_rad);
    pts->clear();
    double prof[64];
    for (int k = 0; k < n; ++k) {
      const double t = 2 * kPi * k / n;
      const double ct = std::cos(t), st = std::sin(t);
      const double u = e.a * ct, v = e.b * st;
      const double px = e.cx + c * u - s * v, py = e.cy + s * u + c * v;
      const double gu = ct / e.a, gv = st / e.b;
      double nx = c * gu - s * gv, ny = s * gu + c * gv;
      const double nl = std::sqrt(nx * nx + ny * ny);
      nx /= nl;
      ny /= nl;
      const double ext = h * (nsteps + 1);
      if (px - ext < x0 || px + ext > x1 || py - ext < y0 || py + ext > y1) {
        // Partly outside: only keep samples whose whole profile is inside.
        const double ax = px - ext * nx, ay = py - ext * ny, bx = px + ext * nx, by = py + ext * ny;
        if (std::min(ax, bx) < x0 || std::max(ax, bx) > x1 || std::min(ay, by) < y0 ||
            std::max(ay, by) > y1)
          continue;
      }
      const int m = 2 * nsteps + 3;  // samples at d = -(nsteps+1) h .. +(nsteps+1) h
      for (int j = 0; j < m; ++j) {
        const double d = h * (j - (nsteps + 1));
        prof[j] = Bilinear(im, px + d * nx, py + d * ny);
      }
      // Step over 2 h at each inner sample.
      int best = -1;
      double bestv = 0;
      for (int j = 1; j + 1 < m; ++j) {
        const double g = sgn * (prof[j + 1] - prof[j - 1]);
        if (g > bestv) {
          bestv = g;
          best = j;
        }
      }
      if (best < 2 || best > m - 3 || bestv < p.min_step) continue;
      const double gm = sgn * (prof[best] - prof[best - 2]);
      const double gp = sgn * (prof[best + 2] - prof[best]);
      const double den = gm - 2 * bestv + gp;
      double off = den < 0 ? 0.5 * (gm - gp) / den : 0.0;
      off = std::max(-0.5, std::min(0.5, off));
      const double d = h * (best + off - (nsteps + 1));
      pts->push_back({static_cast<float>(px + d * nx), static_cast<float>(py + d * ny)});
    }
    Ellipse e2;
    if (static_cast<int>(pts->size()) < std::max(p.min_points, n / 5) ||
        !FitEllipse(pts->data(), static_cast<int>(pts->size()), &e2))
      break;
    const double bmin = std::min(e.a, e.b);
    const Ellipse ec = e.Canonical();
    if (std::hypot(e2.cx - e.cx, e2.cy - e.cy) > 0.25 * bmin ||
        std::abs(e2.a - ec.a) > 0.2 * ec.a || std::abs(e2.b - ec.b) > 0.2 * ec.b)
      break;
    e = e2;
  }
  return e;
}

}  // namespace deck::internal
