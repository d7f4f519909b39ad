#include "internal/pattern_fit.hpp"

#include <algorithm>
#include <cmath>

#include <Eigen/Dense>

namespace deck::internal {
namespace {
constexpr double kPi = 3.14159265358979323846;
constexpr int kRingSamples = 72;  // per circle
constexpr int kSideSamples = 20;  // per side of the square
constexpr int kArmSamples = 8;    // per arm of the cross
constexpr int kMaxSamples = 2 * kRingSamples + 4 * kSideSamples + 4 * kArmSamples;
constexpr int kMaxProfile = 161;
constexpr int kIterations = 10;
constexpr int kProbeIterations = 4;  // per starting rotation, before the best one goes on

// kCross: the centre line of a cross arm (a dark bar on white, found by its two edges).
enum Group { kOuter = 0, kInner = 1, kSquare = 2, kCross = 3 };

// One edge point of the pattern in the deck plane (ring units): position, unit normal, the sign
// of the intensity change along the normal (+1: brighter outward) and its group.
struct ModelPoint {
  double x, y, nx, ny;
  int sign;
  Group group;
};

struct Model {
  ModelPoint pt[kMaxSamples];
  int n = 0;
  void Add(double x, double y, double nx, double ny, int sign, Group g) {
    pt[n++] = ModelPoint{x, y, nx, ny, sign, g};
  }
};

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

inline bool Project(const Homography& H, double x, double y, double* u, double* v) {
  const double w = H[6] * x + H[7] * y + H[8];
  if (!(w > 1e-9)) return false;
  *u = (H[0] * x + H[1] * y + H[2]) / w;
  *v = (H[3] * x + H[4] * y + H[5]) / w;
  return std::isfinite(*u) && std::isfinite(*v);
}

// A model point seen in the image: its projection, the image normal and the measured offset of
// the strongest step of the right sign along it (px; valid only when `found`).
struct Obs {
  double u, v, nu, nv, offset;
  bool seen, found;
  bool prior;  // an outer-ring sample out of view: offset to the candidate's ellipse
};

// The candidate's ellipse as a prior on the ring's part out of view: the signed offset along
// (nu, nv) from (u, v) to the ellipse, to first order (radially in its normalised frame).
struct Prior {
  double cx, cy, ca, sa, a, b;
  explicit Prior(const Ellipse& e)
      : cx(e.cx), cy(e.cy), ca(std::cos(e.theta_rad)), sa(std::sin(e.theta_rad)), a(e.a), b(e.b) {}
  bool Offset(double u, double v, double nu, double nv, double* off) const {
    const double dx = u - cx, dy = v - cy;
    const double x = (dx * ca + dy * sa) / a, y = (-dx * sa + dy * ca) / b;
    const double rho = std::hypot(x, y);
    if (!(rho > 1e-6)) return false;
    const double dist = std::hypot(dx, dy);
    // The point moved radially to rho = 1, projected on the normal.
    const double t = (1.0 / rho - 1.0) * dist;
    const double cosn = (dx * nu + dy * nv) / dist;
    if (!(std::abs(cosn) > 0.3)) return false;
    *off = t / cosn;
    return std::isfinite(*off);
  }
};

// Projects every model point and searches +-band px along its image normal.
void Measure(const ImageView& im, const Model& m, const Homography& H, double band,
             const PatternFitParams& p, const Prior& prior, Obs* obs) {
  const double step = p.px_scale;
  const int half = std::min((kMaxProfile - 1) / 2, std::max(2, static_cast<int>(band / step)));
  double prof[kMaxProfile];
  bool ok[kMaxProfile];
  for (int i = 0; i < m.n; ++i) {
    const ModelPoint& mp = m.pt[i];
    Obs& o = obs[i];
    o.seen = o.found = o.prior = false;
    double u1, v1;
    if (!Project(H, mp.x, mp.y, &o.u, &o.v) ||
        !Project(H, mp.x + 0.02 * mp.nx, mp.y + 0.02 * mp.ny, &u1, &v1))
      continue;
    const double len = std::hypot(u1 - o.u, v1 - o.v);
    if (!(len > 1e-9)) continue;
    o.nu = (u1 - o.u) / len;
    o.nv = (v1 - o.v) / len;
    if (!Inside(im, o.u, o.v)) {
      if (mp.group == kOuter && p.prior_weight > 0)
        o.prior = prior.Offset(o.u, o.v, o.nu, o.nv, &o.offset);
      continue;
    }
    o.seen = true;
    // A cross arm's centre line is found by both edges of the bar: the profile reaches half the
    // widest arm (0.3 ring radii) beyond the band.
    int maxw = 0, hp = half;
    if (mp.group == kCross) {
      double u2, v2;
      if (!Project(H, mp.x + 0.3 * mp.nx, mp.y + 0.3 * mp.ny, &u2, &v2)) continue;
      maxw = std::max(2, static_cast<int>(std::hypot(u2 - o.u, v2 - o.v) / step));
      hp = std::min((kMaxProfile - 1) / 2, half + maxw / 2 + 2);
    }
    for (int j = -hp; j <= hp; ++j) {
      const double x = o.u + j * step * o.nu, y = o.v + j * step * o.nv;
      ok[j + hp] = Inside(im, x, y);
      prof[j + hp] = ok[j + hp] ? Sample(im, x, y) : 0.0;
    }
    if (mp.group == kCross) {
      // The bar: a falling step then a rising one at most `maxw` samples apart (the arm's width
      // is not known), strongest pair with its middle within the band.
      int bj1 = -1, bj2 = -1;
      double bs = p.min_step;
      for (int j2 = 2; j2 + 1 < 2 * hp + 1; ++j2) {
        if (!ok[j2 - 1] || !ok[j2 + 1]) continue;
        const double g2 = prof[j2 + 1] - prof[j2 - 1];
        if (!(g2 > bs)) continue;
        for (int j1 = std::max(1, j2 - maxw); j1 < j2; ++j1) {
          if (!ok[j1 - 1] || !ok[j1 + 1]) continue;
          if (std::abs(j1 + j2 - 2 * hp) > 2 * half) continue;
          const double sc = std::min(prof[j1 - 1] - prof[j1 + 1], g2);
          if (sc > bs) {
            bs = sc;
            bj1 = j1;
            bj2 = j2;
          }
        }
      }
      if (bj1 < 0) continue;
      o.offset = (0.5 * (bj1 + bj2) - hp) * step;
      o.found = true;
      continue;
    }
    int best = -1;
    double bg = p.min_step;
    for (int j = 1; j + 1 < 2 * half + 1; ++j) {
      if (!ok[j - 1] || !ok[j + 1]) continue;
      const double g = mp.sign * (prof[j + 1] - prof[j - 1]);
      if (g > bg) {
        bg = g;
        best = j;
      }
    }
    if (best < 0) continue;
    // Sub-sample peak of the step (parabola through the neighbouring gradients).
    double sub = 0;
    if (best >= 2 && best + 2 < 2 * half + 1 && ok[best - 2] && ok[best + 2]) {
      const double gm = mp.sign * (prof[best] - prof[best - 2]);
      const double gp = mp.sign * (prof[best + 2] - prof[best]);
      const double den = gm - 2 * bg + gp;
      if (den < 0) sub = std::max(-0.5, std::min(0.5, 0.5 * (gm - gp) / den));
    }
    o.offset = (best - half + sub) * step;
    o.found = true;
  }
}

// One robust Gauss-Newton step of H = H (I + Theta) (Theta: the 8 entries but the last).
// Returns false when the system is degenerate.
bool Step(const Model& m, const Obs* obs, double band, double prior_weight, Homography* H) {
  Eigen::Matrix<double, 8, 8> A = Eigen::Matrix<double, 8, 8>::Zero();
  Eigen::Matrix<double, 8, 1> b = Eigen::Matrix<double, 8, 1>::Zero();
  int used = 0;
  constexpr double eps = 1e-4;
  for (int i = 0; i < m.n; ++i) {
    const Obs& o = obs[i];
    if (!o.found && !o.prior) continue;
    const double r = o.offset / band;
    if (o.found && std::abs(r) >= 1) continue;
    const double w = o.prior ? prior_weight : (1 - r * r) * (1 - r * r);  // Tukey
    const ModelPoint& mp = m.pt[i];
    Eigen::Matrix<double, 8, 1> J;
    for (int k = 0; k < 8; ++k) {
      const int row = k / 3, col = k % 3;  // Theta entry (row, col): H' column col += eps H col row
      Homography Hp = *H;
      for (int q = 0; q < 3; ++q) Hp[3 * q + col] += eps * (*H)[3 * q + row];
      double u, v;
      if (!Project(Hp, mp.x, mp.y, &u, &v)) return false;
      J[k] = ((u - o.u) * o.nu + (v - o.v) * o.nv) / eps;
    }
    A += w * J * J.transpose();
    b += w * J * o.offset;
    used += o.found;
  }
  if (used < 12) return false;
  const double damp = 1e-3 * A.trace() / 8 + 1e-9;
  for (int k = 0; k < 8; ++k) A(k, k) += damp;
  const Eigen::Matrix<double, 8, 1> d = A.ldlt().solve(b);
  if (!d.allFinite()) return false;
  Homography Hn = *H;
  for (int k = 0; k < 8; ++k) {
    const int row = k / 3, col = k % 3;
    for (int q = 0; q < 3; ++q) Hn[3 * q + col] += d[k] * (*H)[3 * q + row];
  }
  *H = Hn;
  return true;
}

// Counts the samples seen and on an edge (|offset| <= tol) per group.
void Count(const Model& m, const Obs* obs, double tol, PatternFitResult* r) {
  r->ring_seen = r->ring_inliers = r->square_seen = r->square_inliers = r->score = 0;
  r->cross_seen = r->cross_inliers = 0;
  for (int i = 0; i < m.n; ++i) {
    if (!obs[i].seen) continue;
    const bool in = obs[i].found && std::abs(obs[i].offset) <= tol;
    if (m.pt[i].group == kCross) {
      ++r->cross_seen;
      r->cross_inliers += in;
      r->score += in;
    } else if (m.pt[i].group == kSquare) {
      ++r->square_seen;
      r->square_inliers += in;
    } else {
      r->score += in;  // the inner edge counts in the score only (its ratio varies)
      if (m.pt[i].group == kOuter) {
        ++r->ring_seen;
        r->ring_inliers += in;
      }
    }
  }
  r->score += r->square_inliers;
}

}  // namespace

bool FitPattern(const ImageView& im, const Ellipse& init, double cross_angle_rad,
                const PatternFitParams& p, PatternFitResult* out) noexcept {
  if (im.empty() || im.width < 8 || im.height < 8 || !init.IsValid()) return false;
  const double k = std::max(1.0, p.px_scale);
  Model m;
  for (int i = 0; i < kRingSamples; ++i) {
    const double t = 2 * kPi * (i + 0.5) / kRingSamples, c = std::cos(t), s = std::sin(t);
    m.Add(c, s, c, s, +1, kOuter);  // outer edge: black ring inside, white outside
  }
  // The inner edge only when the ring is wide enough in the image to tell it from the outer one.
  if ((1 - p.ring_inner_ratio) * init.b >= 4 * k)
    for (int i = 0; i < kRingSamples; ++i) {
      const double t = 2 * kPi * (i + 0.5) / kRingSamples, c = std::cos(t), s = std::sin(t);
      m.Add(p.ring_inner_ratio * c, p.ring_inner_ratio * s, c, s, -1, kInner);
    }
  const double h = p.square_half_side_ratio;
  for (int side = 0; side < 4; ++side) {
    const double nx = side == 0 ? 1 : side == 2 ? -1 : 0, ny = side == 1 ? 1 : side == 3 ? -1 : 0;
    for (int i = 0; i < kSideSamples; ++i) {
      const double t = h * (-0.9 + 1.8 * (i + 0.5) / kSideSamples);
      m.Add(nx * h - ny * t, ny * h + nx * t, nx, ny, -1, kSquare);  // white inside
    }
  }
  // The cross's arms along the square's diagonals, from near the centre to within the shortest
  // arm of the known patterns.
  if (p.cross_arms)
    for (int arm = 0; arm < 4; ++arm) {
      const double t0 = kPi / 4 + arm * kPi / 2, dx = std::cos(t0), dy = std::sin(t0);
      for (int i = 0; i < kArmSamples; ++i) {
        const double t = 0.15 + 0.45 * (i + 0.5) / kArmSamples;
        m.Add(t * dx, t * dy, -dy, dx, -1, kCross);
      }
    }
  // Affine frame of the candidate: unit circle -> ellipse.
  const double ct = std::cos(init.theta_rad), st = std::sin(init.theta_rad);
  const Homography A = {
      init.a * ct, -init.b * st, init.cx, init.a * st, init.b * ct, init.cy, 0, 0, 1};
  const double band0 = std::max(6 * k, std::min(40 * k, 0.25 * init.b));
  auto band_at = [&](int it) { return std::max(2.5 * k, band0 * std::pow(0.75, it)); };
  Obs obs[kMaxSamples];
  const Prior prior(init);
  double starts[5];
  int ns = 0;
  if (cross_angle_rad >= 0) starts[ns++] = cross_angle_rad - kPi / 4;
  for (int j = 0; j < 4; ++j) starts[ns++] = j * kPi / 8;
  // Each start: a few steps, then its score at the last band; the best one goes on.
  Homography best{};
  int best_score = -1;
  for (int s = 0; s < ns; ++s) {
    const double c = std::cos(starts[s]), sn = std::sin(starts[s]);
    Homography H = MultiplyHomography(A, Homography{c, -sn, 0, sn, c, 0, 0, 0, 1});
    bool ok = true;
    for (int it = 0; it < kProbeIterations && ok; ++it) {
      Measure(im, m, H, band_at(it), p, prior, obs);
      ok = Step(m, obs, band_at(it), p.prior_weight, &H);
    }
    if (!ok) continue;
    Measure(im, m, H, band_at(kProbeIterations), p, prior, obs);
    PatternFitResult r;
    Count(m, obs, 1.5 * k, &r);
    if (r.score > best_score) {
      best_score = r.score;
      best = H;
    }
  }
  if (best_score < 0) return false;
  Homography H = best;
  for (int it = kProbeIterations; it < kIterations; ++it) {
    Measure(im, m, H, band_at(it), p, prior, obs);
    if (!Step(m, obs, band_at(it), p.prior_weight, &H)) return false;
  }
  Measure(im, m, H, 2.5 * k, p, prior, obs);
  Count(m, obs, 1.5 * k, out);
  // Scale to a positive depth at the centre.
  if (H[8] < 0)
    for (double& v : H) v = -v;
  out->H = H;
  return true;
}

}  // namespace deck::internal
