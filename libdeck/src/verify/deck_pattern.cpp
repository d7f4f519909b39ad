// Deck verifier: ring test along rays, cross test on circles, in the ellipse's affine frame.
#include "deck/verify/deck_pattern.hpp"

#include <algorithm>
#include <cmath>

#include "deck/core/status.hpp"

namespace deck {
namespace {
constexpr double kPi = 3.14159265358979323846;
constexpr int kMaxRays = 512;
constexpr int kMaxAngles = 1024;

// Bilinear sample at (x, y); -1 when outside the image.
inline float Sample(const ImageView& im, double x, double y) {
  if (!(x >= 0 && y >= 0 && x <= im.width - 1 && y <= im.height - 1)) return -1.f;
  const int x0 = std::min(static_cast<int>(x), im.width - 2);
  const int y0 = std::min(static_cast<int>(y), im.height - 2);
  const float fx = static_cast<float>(x - x0), fy = static_cast<float>(y - y0);
  const std::uint8_t* r0 = im.row(y0) + x0;
  const std::uint8_t* r1 = im.row(y0 + 1) + x0;
  const float top = r0[0] + fx * (r0[1] - r0[0]);
  const float bot = r1[0] + fx * (r1[1] - r1[0]);
  return top + fy * (bot - top);
}

// Maps the normalised frame (unit circle = the ellipse) to the image.
struct Frame {
  double cx, cy, ax, ay, bx, by;  // centre, a-axis vector, b-axis vector
  explicit Frame(const Ellipse& e) {
    const double c = std::cos(e.theta_rad), s = std::sin(e.theta_rad);
    cx = e.cx;
    cy = e.cy;
    ax = e.a * c;
    ay = e.a * s;
    bx = -e.b * s;
    by = e.b * c;
  }
  float At(const ImageView& im, double r, double cphi, double sphi) const {
    const double u = r * cphi, v = r * sphi;
    return Sample(im, cx + u * ax + v * bx, cy + u * ay + v * by);
  }
};

float Median(float* v, int n) {
  if (n <= 0) return 0.f;
  std::nth_element(v, v + n / 2, v + n);
  return v[n / 2];
}
}  // namespace

bool DeckPattern::IsValid(std::string* why) const {
  auto fail = [why](const char* m) {
    if (why) *why = m;
    return false;
  };
  if (!(ring_inner_ratio > 0.4 && ring_inner_ratio < 0.99))
    return fail("DeckPattern.ring_inner_ratio must be in (0.4, 0.99)");
  if (!(cross_arm_width_ratio > 0 && cross_arm_width_ratio < 0.5))
    return fail("DeckPattern.cross_arm_width_ratio must be in (0, 0.5)");
  if (!(surround_ratio > 1 && surround_ratio <= 2))
    return fail("DeckPattern.surround_ratio must be in (1, 2]");
  if (!(min_cross_angle_rad > 0 && min_cross_angle_rad <= kPi / 2))
    return fail("DeckPattern.min_cross_angle_rad must be in (0, pi/2]");
  return true;
}

bool VerifyParams::IsValid(std::string* why) const {
  auto fail = [why](const char* m) {
    if (why) *why = m;
    return false;
  };
  if (!(rays >= 16 && rays <= kMaxRays)) return fail("VerifyParams.rays must be in [16, 512]");
  if (!(cross_angles >= 32 && cross_angles <= kMaxAngles))
    return fail("VerifyParams.cross_angles must be in [32, 1024]");
  if (!(min_contrast >= 0)) return fail("VerifyParams.min_contrast must be >= 0");
  if (!(min_relative_contrast >= 0 && min_relative_contrast < 1))
    return fail("VerifyParams.min_relative_contrast must be in [0, 1)");
  if (!(min_ring_only_fraction > 0 && min_ring_only_fraction <= 1))
    return fail("VerifyParams.min_ring_only_fraction must be in (0, 1]");
  if (!(min_ring_fraction > 0 && min_ring_fraction <= 1))
    return fail("VerifyParams.min_ring_fraction must be in (0, 1]");
  if (!(min_visible_fraction > 0 && min_visible_fraction <= 1))
    return fail("VerifyParams.min_visible_fraction must be in (0, 1]");
  if (!(min_cross_score >= 0 && min_cross_score <= 1))
    return fail("VerifyParams.min_cross_score must be in [0, 1]");
  return true;
}

DeckVerifier::DeckVerifier(const DeckPattern& pattern, const VerifyParams& params)
    : pattern_(pattern), params_(params) {
  std::string why;
  DECK_ENSURE(pattern.IsValid(&why), why.c_str());
  DECK_ENSURE(params.IsValid(&why), why.c_str());
}

DeckVerification DeckVerifier::Verify(const ImageView& im, const Ellipse& outer,
                                      double px_scale) const noexcept {
  DeckVerification out;
  if (im.empty() || im.width < 2 || im.height < 2 || !outer.IsValid()) return out;
  const Frame f(outer);
  // Pixel-level margins (edge blur) are px_scale px: in units of the outer radius, margin / bmin.
  const double bmin = std::min(outer.a, outer.b) / std::max(1e-3, px_scale);
  const double ratio = pattern_.ring_inner_ratio;
  const double sur = pattern_.surround_ratio - 1.0;

  // Radii of the ring test, with at least ~1 px between the samples and the edges.
  const double o1 = std::min(sur * 0.6, std::max(0.05, 1.5 / bmin));
  const double o2 = std::min(sur, std::max(0.10, 2.5 / bmin));
  const double r_hi = 1.0 - std::max(0.025, 0.8 / bmin);
  const double r_lo = std::min(r_hi, ratio + std::max(0.03, 0.8 / bmin));
  const double i1 = std::max(0.35, ratio - std::max(0.06, 1.5 / bmin));
  const double i2 = std::max(0.3, ratio - std::max(0.14, 3.0 / bmin));
  constexpr int kRingSamples = 5;

  const int nr = params_.rays;
  float contrast[kMaxRays];
  float whites[kMaxRays];
  int visible = 0, pass = 0;
  for (int k = 0; k < nr; ++k) {
    const double phi = 2 * kPi * k / nr;
    const double cp = std::cos(phi), sp = std::sin(phi);
    float ring = 1e9f;
    bool ring_ok = true;
    for (int j = 0; j < kRingSamples; ++j) {
      const double r = r_hi - (r_hi - r_lo) * j / (kRingSamples - 1);
      const float v = f.At(im, r, cp, sp);
      if (v < 0) {
        ring_ok = false;
        break;
      }
      ring = std::min(ring, v);
    }
    if (!ring_ok) continue;
    const float in = std::max(f.At(im, i1, cp, sp), f.At(im, i2, cp, sp));
    if (in < 0) continue;
    const float ou = std::max(f.At(im, 1.0 + o1, cp, sp), f.At(im, 1.0 + o2, cp, sp));
    const float white = ou >= 0 ? std::min(ou, in) : in;
    whites[visible] = in;
    ++visible;
    const float c = white - ring;
    if (c >= std::max(static_cast<float>(params_.min_contrast),
                      static_cast<float>(params_.min_relative_contrast) * white))
      contrast[pass++] = c;
  }
  out.visible_rays = visible;
  if (visible < params_.min_visible_fraction * nr || visible == 0) return out;
  out.ring_score = static_cast<double>(pass) / visible;
  out.ring_contrast = pass > 0 ? Median(contrast, pass) : 0.0;
  // White of the disc inside the ring: floor of the cross test's background (in partial views
  // the visible part of a circle can be mostly cross arm).
  const float inner_white = Median(whites, visible);
  if (pass == 0) return out;

  // Cross test: darkness profiles on circles inside the ring (one per radius; the line
  // search below allows each radius its own small angular shift, which absorbs perspective).
  const int na = params_.cross_angles;
  constexpr int kRadii = 5;
  const double radii[kRadii] = {0.3, 0.4, 0.5, 0.6, 0.7};
  float prof[kRadii][kMaxAngles], sorted[kMaxAngles];
  float bg[kRadii];
  int nvalid_total = 0;
  for (int q = 0; q < kRadii; ++q) {
    int nvalid = 0;
    const double r = radii[q] * ratio / 0.81;
    for (int j = 0; j < na; ++j) {
      const double phi = 2 * kPi * j / na;
      prof[q][j] = f.At(im, r, std::cos(phi), std::sin(phi));
      if (prof[q][j] >= 0) sorted[nvalid++] = prof[q][j];
    }
    bg[q] = std::max(nvalid > 0 ? Median(sorted, nvalid) : 0.f, inner_white);
    nvalid_total += nvalid;
  }
  if (nvalid_total < kRadii * na / 8) {
    // The cross region is (mostly) outside the image: judge on the ring alone, strictly.
    out.cross_score = 0.0;
    out.confidence = 0.5 * out.ring_score + 0.25;
    out.accepted = out.ring_score >= params_.min_ring_only_fraction;
    return out;
  }
  const int win = std::max(1, na / 64);
  // Darkness of the half-line at angle index j: per radius the darkest sample within +-win,
  // averaged over the radii where it is visible; < -1e8 when not visible.
  auto half = [&](int j) -> float {
    float sum = 0;
    int cnt = 0;
    for (int q = 0; q < kRadii; ++q) {
      float best = -1e9f;
      for (int d = -win; d <= win; ++d) {
        const float v = prof[q][((j + d) % na + na) % na];
        if (v >= 0) best = std::max(best, bg[q] - v);
      }
      if (best > -1e8f) {
        sum += best;
        ++cnt;
      }
    }
    return cnt ? sum / cnt : -1e9f;
  };
  const int nh = na / 2;
  float line[kMaxAngles / 2] = {0.f};
  for (int j = 0; j < nh; ++j) {
    const float h1 = half(j), h2 = half(j + nh);
    if (h1 > -1e8f && h2 > -1e8f)
      line[j] = 0.5f * (h1 + h2);
    else if (h1 > -1e8f)
      line[j] = h1;
    else if (h2 > -1e8f)
      line[j] = h2;
    else
      line[j] = -1e9f;
  }
  int j1 = 0;
  for (int j = 1; j < nh; ++j)
    if (line[j] > line[j1]) j1 = j;
  // Second line: the darkest direction between min_cross_angle_rad and 90 deg from the first.
  // When that window is mostly outside the image (partial view), the first line decides.
  const int sep = static_cast<int>(std::ceil(pattern_.min_cross_angle_rad / (2 * kPi / na)));
  int j2 = -1, window = 0, seen = 0;
  for (int j = 0; j < nh; ++j) {
    int d = std::abs(j - j1);
    d = std::min(d, nh - d);
    if (d < sep) continue;
    ++window;
    if (line[j] < -1e8f) continue;
    ++seen;
    if (j2 < 0 || line[j] > line[j2]) j2 = j;
  }
  if (line[j1] < -1e8f) return out;
  // Whether the second line can be seen at all: directions within 15 deg of perpendicular.
  int near = 0, near_seen = 0;
  const int tol = std::max(1, static_cast<int>(std::lround((15.0 / 180.0) * nh)));
  for (int d = -tol; d <= tol; ++d) {
    const int j = ((j1 + nh / 2 + d) % nh + nh) % nh;
    ++near;
    if (line[j] > -1e8f) ++near_seen;
  }
  const bool second_visible = j2 >= 0 && seen * 3 >= window && near_seen * 3 >= near;
  const double cross = second_visible ? std::min(line[j1], line[j2]) : line[j1];
  out.cross_angle_rad = 2 * kPi * j1 / na;
  out.cross_score = std::max(0.0, std::min(1.0, cross / (0.5 * out.ring_contrast)));
  out.confidence = 0.5 * (out.ring_score + out.cross_score);
  out.accepted =
      out.ring_score >= params_.min_ring_fraction && out.cross_score >= params_.min_cross_score;
  return out;
}

}  // namespace deck
