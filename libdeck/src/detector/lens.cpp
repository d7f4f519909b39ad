// Detection through a distorting lens: see internal/lens.hpp.
#include "internal/lens.hpp"

#include <algorithm>
#include <cmath>

namespace deck::internal {
namespace {

constexpr double kPi = 3.14159265358979323846;

// Pixel Jacobian of the distortion at undistorted px (uu, vu): d(frame px) / d(undistorted px).
void PixelJacobian(const CameraModel& cam, double uu, double vu, double* u, double* v,
                   double P[4]) {
  const double fx = cam.K.fx, fy = cam.K.fy;
  double xd, yd, J[4];
  cam.Distort((uu - cam.K.cx) / fx, (vu - cam.K.cy) / fy, &xd, &yd, J);
  *u = fx * xd + cam.K.cx;
  *v = fy * yd + cam.K.cy;
  P[0] = J[0];
  P[1] = J[1] * fx / fy;
  P[2] = J[2] * fy / fx;
  P[3] = J[3];
}

double Bilinear(const ImageView& im, double x, double y) {
  const int xi = static_cast<int>(x), yi = static_cast<int>(y);
  const double fx = x - xi, fy = y - yi;
  const std::uint8_t* r0 = im.row(yi) + xi;
  const std::uint8_t* r1 = r0 + im.stride_bytes;
  const double top = r0[0] + fx * (r0[1] - r0[0]);
  const double bot = r1[0] + fx * (r1[1] - r1[0]);
  return top + fy * (bot - top);
}

// Strongest dark-to-bright step along the unit direction (nx, ny) within +-half px of (px, py),
// sub-pixel; false when the profile leaves the frame or the step is weak.
bool FindStep(const ImageView& im, double px, double py, double nx, double ny, double half,
              double* d_out) {
  const int steps = static_cast<int>(std::ceil(half * 2));  // 0.5 px steps each side
  const int m = 2 * steps + 3;
  const double ext = 0.5 * (steps + 1);
  const double ax = px - ext * nx, ay = py - ext * ny, bx = px + ext * nx, by = py + ext * ny;
  if (std::min(ax, bx) < 1 || std::min(ay, by) < 1 || std::max(ax, bx) > im.width - 2 ||
      std::max(ay, by) > im.height - 2)
    return false;
  double prof[40];
  if (m > 40) return false;
  for (int j = 0; j < m; ++j) {
    const double d = 0.5 * (j - (steps + 1));
    prof[j] = Bilinear(im, px + d * nx, py + d * ny);
  }
  int best = -1;
  double bestv = 0;
  for (int j = 1; j + 1 < m; ++j) {
    const double g = prof[j + 1] - prof[j - 1];
    if (g > bestv) bestv = g, best = j;
  }
  if (best < 2 || best > m - 3 || bestv < 8.0) return false;
  const double gm = prof[best] - prof[best - 2], gp = prof[best + 2] - prof[best];
  const double den = gm - 2 * bestv + gp;
  double off = den < 0 ? 0.5 * (gm - gp) / den : 0.0;
  off = std::max(-0.5, std::min(0.5, off));
  *d_out = 0.5 * (best + off - (steps + 1));
  return true;
}

// Fit with one trimming step: points whose Sampson distance in frame px (`g`: each point's
// undistorted px per frame px across the curve) is beyond 3x the median and 0.5 px are dropped.
// The edge steps are measured in the frame, so that is where an outlier is judged: in
// undistorted px a lens that stretches the periphery would make its good points look like
// outliers and keep bad points near the centre. pts and g are compacted together.
bool RobustFit(std::vector<Point2f>* pts, std::vector<float>* g, Ellipse* out) {
  const int n = static_cast<int>(pts->size());
  if (n < 12 || !FitEllipse(pts->data(), n, out)) return false;
  float dist[4096];
  const int nd = std::min(n, 4096);
  const Conic c = ToConic(*out);
  for (int i = 0; i < nd; ++i)
    dist[i] = static_cast<float>(std::abs(SampsonDistance(c, (*pts)[i].x, (*pts)[i].y)) / (*g)[i]);
  float med_buf[4096];
  std::copy(dist, dist + nd, med_buf);
  std::nth_element(med_buf, med_buf + nd / 2, med_buf + nd);
  const double lim = std::max(0.5, 3.0 * med_buf[nd / 2]);
  int k = 0;
  for (int i = 0; i < nd; ++i)
    if (dist[i] <= lim) {
      (*pts)[k] = (*pts)[i];
      (*g)[k++] = (*g)[i];
    }
  pts->resize(static_cast<size_t>(k));
  g->resize(static_cast<size_t>(k));
  return k >= 12 && FitEllipse(pts->data(), k, out);
}

}  // namespace

void UndistortEdgePoints(const UndistortMap& lens, const StageFrame& f,
                         const std::vector<EdgePoint>& in, const std::vector<EdgeChain>& chains,
                         std::vector<EdgePoint>* out, std::vector<EdgeChain>* out_chains) noexcept {
  out->clear();
  out_chains->clear();
  for (const EdgeChain& ch : chains) {
    int start = static_cast<int>(out->size());
    for (int i = ch.begin; i < ch.end; ++i) {
      const EdgePoint& p = in[i];
      double uu, vu, Ju[4];
      if (!lens.Map(f.off_x + f.scale * p.x, f.off_y + f.scale * p.y, &uu, &vu, Ju)) {
        if (static_cast<int>(out->size()) - start >= 2)
          out_chains->push_back({start, static_cast<int>(out->size())});
        else
          out->resize(static_cast<size_t>(start));
        start = static_cast<int>(out->size());
        continue;
      }
      // Gradient covector: g_u = Ju^-T g_d (Ju = d undistorted / d frame, from the table).
      const double det = Ju[0] * Ju[3] - Ju[1] * Ju[2];
      if (!(det > 1e-9)) continue;
      EdgePoint q;
      q.x = static_cast<float>((uu - f.off_x) / f.scale);
      q.y = static_cast<float>((vu - f.off_y) / f.scale);
      q.gx = static_cast<float>((Ju[3] * p.gx - Ju[2] * p.gy) / det);
      q.gy = static_cast<float>((-Ju[1] * p.gx + Ju[0] * p.gy) / det);
      out->push_back(q);
    }
    if (static_cast<int>(out->size()) - start >= 2)
      out_chains->push_back({start, static_cast<int>(out->size())});
    else
      out->resize(static_cast<size_t>(start));
  }
}

bool ToFrameEllipse(const CameraModel& cam, double max_r2, const StageFrame& f, const Ellipse& e,
                    Ellipse* frame) noexcept {
  const Ellipse full{f.off_x + f.scale * e.cx, f.off_y + f.scale * e.cy, f.scale * e.a,
                     f.scale * e.b, e.theta_rad};
  // 32 outline points: the distorted outline is smooth, and a conic fit needs few. Points past
  // the lens's fold have no image and are left out.
  constexpr int kN = 32;
  Point2f pts[kN];
  int k = 0;
  for (int i = 0; i < kN; ++i) {
    const auto q = full.PointAt(2 * kPi * i / kN);
    const double xn = (q[0] - cam.K.cx) / cam.K.fx, yn = (q[1] - cam.K.cy) / cam.K.fy;
    if (xn * xn + yn * yn > max_r2) continue;
    double u, v;
    cam.DistortPixel(q[0], q[1], &u, &v);
    pts[k++] = {static_cast<float>((u - f.off_x) / f.scale),
                static_cast<float>((v - f.off_y) / f.scale)};
  }
  return k >= 12 && FitEllipse(pts, k, frame);
}

bool MapFrameEllipse(const UndistortMap& lens, const Ellipse& frame, int w, int h,
                     Ellipse* undistorted) noexcept {
  constexpr int kN = 96;
  Point2f q[kN];
  int k = 0;
  for (int i = 0; i < kN; ++i) {
    const auto p = frame.PointAt(2 * kPi * i / kN);
    double uu, vu;
    if (p[0] < 0 || p[1] < 0 || p[0] > w - 1 || p[1] > h - 1) continue;
    if (lens.Map(p[0], p[1], &uu, &vu)) q[k++] = {static_cast<float>(uu), static_cast<float>(vu)};
  }
  return k >= 12 && FitEllipse(q, k, undistorted);
}

bool RefitUndistorted(const ImageView& im, const UndistortMap& lens, Ellipse* frame_ellipse,
                      Ellipse* undistorted, LensRefitBuffers* buf) noexcept {
  const CameraModel& cam = lens.camera();
  const Ellipse e0 = *frame_ellipse;
  std::vector<Point2f>& pts = buf->pts;
  // Start: the frame ellipse's outline mapped point by point. It differs from the ring's true
  // undistorted image only by how far the distorted ring is from an ellipse.
  Ellipse em;
  if (!MapFrameEllipse(lens, e0, im.width, im.height, &em)) return false;
  // Two passes along the exact distorted outline of the current undistorted estimate: the
  // outer edge's sub-pixel step across it (less reach on small rings, whose square edge is
  // near), undistorted and fitted.
  const double search0 = std::max(1.0, std::min(3.0, 0.15 * std::min(e0.a, e0.b)));
  // Normals about every frame px of outline (e0's perimeter), up to 1536. The information is
  // in the frame's pixels, and a wide lens leaves fewer of them on a ring than the undistorted
  // render would while stretching each one in undistorted px: sampling every px keeps the
  // undistorted fit's error near the pinhole path's (which samples every 1.5 px of a ring
  // that is larger in its frame). Every 2 px, at most 360, it was 1.6x on the fisheye.
  const double per = kPi * (3 * (e0.a + e0.b) - std::sqrt((3 * e0.a + e0.b) * (e0.a + 3 * e0.b)));
  const int n = std::max(32, std::min(1536, static_cast<int>(per)));
  Ellipse eu = em;
  bool ok = false;
  for (int pass = 0; pass < 2; ++pass) {
    const double search = pass == 0 ? search0 : std::max(1.0, 0.5 * search0);
    const double c = std::cos(eu.theta_rad), s = std::sin(eu.theta_rad);
    pts.clear();
    buf->g.clear();
    for (int k = 0; k < n; ++k) {
      const double t = 2 * kPi * k / n, ct = std::cos(t), st = std::sin(t);
      const double pu = eu.cx + c * eu.a * ct - s * eu.b * st;
      const double pv = eu.cy + s * eu.a * ct + c * eu.b * st;
      const double nux = c * ct / eu.a - s * st / eu.b, nuy = s * ct / eu.a + c * st / eu.b;
      double u, v, P[4];
      PixelJacobian(cam, pu, pv, &u, &v, P);
      if (u < 2 || v < 2 || u > im.width - 3 || v > im.height - 3) continue;
      // A normal (covector) maps by the inverse transpose: n_d ~ P^-T n_u.
      const double det = P[0] * P[3] - P[1] * P[2];
      if (!(std::abs(det) > 1e-12)) continue;
      double nx = (P[3] * nux - P[2] * nuy) / det, ny = (-P[1] * nux + P[0] * nuy) / det;
      const double nl = std::hypot(nx, ny);
      nx /= nl;
      ny /= nl;
      double d, uu, vu;
      if (!FindStep(im, u, v, nx, ny, search, &d)) continue;
      if (!lens.Map(u + d * nx, v + d * ny, &uu, &vu)) continue;
      // Across the curve one frame px is |P^-T n_u| undistorted px (n_u the unit normal).
      pts.push_back({static_cast<float>(uu), static_cast<float>(vu)});
      buf->g.push_back(static_cast<float>(nl / std::hypot(nux, nuy)));
    }
    Ellipse e2;
    if (static_cast<int>(pts.size()) < std::max(12, n / 5) || !RobustFit(&pts, &buf->g, &e2)) break;
    if (std::hypot(e2.cx - eu.cx, e2.cy - eu.cy) > 0.25 * std::min(eu.a, eu.b) ||
        std::abs(e2.a - eu.a) > 0.2 * eu.a || std::abs(e2.b - eu.b) > 0.2 * eu.b)
      break;
    eu = e2;
    ok = true;
  }
  // A measurement that strays from the verified frame ellipse's mapping is not trusted.
  if (ok &&
      (std::hypot(eu.cx - em.cx, eu.cy - em.cy) > std::max(0.75, 0.05 * std::min(em.a, em.b)) ||
       std::abs(eu.a - em.a) > std::max(0.75, 0.05 * em.a) ||
       std::abs(eu.b - em.b) > std::max(0.75, 0.05 * em.b)))
    eu = em;
  *undistorted = eu.Canonical();
  Ellipse fr;
  if (ToFrameEllipse(cam, lens.max_radius2(), StageFrame{}, *undistorted, &fr))
    *frame_ellipse = fr.Canonical();
  return true;
}

}  // namespace deck::internal
