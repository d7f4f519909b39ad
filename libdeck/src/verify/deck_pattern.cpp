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

// Maps the normalised frame (unit circle = the ellipse) to the image: the affine frame of an
// ellipse.
struct AffineFrame {
  double cx, cy, ax, ay, bx, by;  // centre, a-axis vector, b-axis vector
  explicit AffineFrame(const Ellipse& e) {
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

// The same through a homography (ring-normalised deck plane -> image): exact under perspective.
struct ProjectiveFrame {
  Homography h;
  bool valid = false;
  explicit ProjectiveFrame(const Homography& H) : h(H) {
    bool finite = true;
    for (double v : h) finite = finite && std::isfinite(v);
    valid = finite && h[8] != 0.0;
    if (valid && h[8] < 0)  // depth positive in front (the deck centre)
      for (double& v : h) v = -v;
  }
  float At(const ImageView& im, double r, double cphi, double sphi) const {
    const double u = r * cphi, v = r * sphi;
    const double w = h[6] * u + h[7] * v + h[8];
    if (!(w > 1e-12)) return -1.f;
    return Sample(im, (h[0] * u + h[1] * v + h[2]) / w, (h[3] * u + h[4] * v + h[5]) / w);
  }
  // Smallest image length of a unit deck-plane step at the centre (px per normalised unit).
  double MinScale() const {
    const double w = h[8];
    const double j00 = (h[0] - h[6] * h[2] / w) / w, j01 = (h[1] - h[7] * h[2] / w) / w;
    const double j10 = (h[3] - h[6] * h[5] / w) / w, j11 = (h[4] - h[7] * h[5] / w) / w;
    // Smaller singular value of the 2x2 Jacobian.
    const double a = j00 * j00 + j10 * j10, b = j00 * j01 + j10 * j11, c = j01 * j01 + j11 * j11;
    const double t = 0.5 * (a + c), d = std::sqrt(std::max(0.0, t * t - (a * c - b * b)));
    return std::sqrt(std::max(0.0, t - d));
  }
};

float Median(float* v, int n) {
  if (n <= 0) return 0.f;
  std::nth_element(v, v + n / 2, v + n);
  return v[n / 2];
}

// Ray states of the ring test. Failing rays that may be hidden are candidates (kCand*) until
// KeepHiddenSectors keeps them (k*, candidate + kKept) or turns them back into kFail.
constexpr signed char kOut = 0, kPass = 1, kFail = 2;
constexpr signed char kCandOutline = 3, kCandInner = 4, kCandGlare = 5;
constexpr signed char kKept = 3;
constexpr signed char kHiddenOutline = kCandOutline + kKept, kHiddenInner = kCandInner + kKept,
                      kHiddenGlare = kCandGlare + kKept;
inline bool IsCandidate(signed char s) { return s >= kCandOutline && s <= kCandGlare; }
inline bool IsHidden(signed char s) { return s >= kHiddenOutline; }
// Grey level from which a white is taken as saturated by glare.
constexpr float kGlareLevel = 245.f;

// Keeps the runs of consecutive candidate rays (circular) at least `min_rays` long that show the
// occluder on the ring's outline (an outline or glare ray; a run of inner-disc rays alone is what
// an ellipse fitted too small looks like), the `max_sectors` longest of them; every other
// candidate becomes kFail.
void KeepHiddenSectors(signed char* state, int n, int min_rays, int max_sectors) {
  int start[kMaxRays], len[kMaxRays], runs = 0;
  bool outline[kMaxRays];
  // Start scanning after a ray that is not a candidate (none: the whole circle is one run).
  int k0 = -1;
  for (int k = 0; k < n && k0 < 0; ++k)
    if (!IsCandidate(state[k])) k0 = k;
  if (k0 < 0) {
    start[0] = 0;
    len[0] = n;
    outline[0] = false;
    for (int k = 0; k < n; ++k) outline[0] = outline[0] || state[k] != kCandInner;
    runs = 1;
  } else {
    // k0 is not a candidate, so every run starts and ends inside one pass from k0.
    for (int i = 1; i < n; ++i) {
      const int k = (k0 + i) % n;
      if (!IsCandidate(state[k])) continue;
      if (IsCandidate(state[(k + n - 1) % n])) {
        ++len[runs - 1];
      } else {
        start[runs] = k;
        len[runs] = 1;
        outline[runs] = false;
        ++runs;
      }
      outline[runs - 1] = outline[runs - 1] || state[k] != kCandInner;
    }
  }
  for (int s = 0; s < max_sectors; ++s) {
    int best = -1;
    for (int r = 0; r < runs; ++r)
      if (outline[r] && len[r] >= min_rays && (best < 0 || len[r] > len[best])) best = r;
    if (best < 0) break;
    for (int i = 0; i < len[best]; ++i) {
      signed char& st = state[(start[best] + i) % n];
      st = static_cast<signed char>(st + kKept);
    }
    len[best] = 0;
  }
  for (int k = 0; k < n; ++k)
    if (IsCandidate(state[k])) state[k] = kFail;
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
  if (!(square_half_side_ratio > 1 && square_half_side_ratio <= 3))
    return fail("DeckPattern.square_half_side_ratio must be in (1, 3]");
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
  if (!(max_occluded_fraction >= 0 && max_occluded_fraction < 1))
    return fail("VerifyParams.max_occluded_fraction must be in [0, 1)");
  if (!(min_cross_score_hidden >= 0 && min_cross_score_hidden <= 1))
    return fail("VerifyParams.min_cross_score_hidden must be in [0, 1]");
  if (!(min_ring_fraction_hidden > 0 && min_ring_fraction_hidden <= 1))
    return fail("VerifyParams.min_ring_fraction_hidden must be in (0, 1]");
  if (!(min_occlusion_contrast >= 0 && min_occlusion_contrast <= 1))
    return fail("VerifyParams.min_occlusion_contrast must be in [0, 1]");
  if (!(min_judged_fraction > 0 && min_judged_fraction <= 1))
    return fail("VerifyParams.min_judged_fraction must be in (0, 1]");
  if (!(min_occluded_sector_rays >= 1 && min_occluded_sector_rays <= rays))
    return fail("VerifyParams.min_occluded_sector_rays must be in [1, rays]");
  if (!(max_occluded_sectors >= 0)) return fail("VerifyParams.max_occluded_sectors must be >= 0");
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
  if (im.empty() || im.width < 2 || im.height < 2 || !outer.IsValid()) return DeckVerification();
  // Pixel-level margins (edge blur) are px_scale px: in units of the outer radius, margin / bmin.
  const double bmin = std::min(outer.a, outer.b) / std::max(1e-3, px_scale);
  return VerifyIn(im, AffineFrame(outer), bmin);
}

DeckVerification DeckVerifier::VerifyProjective(const ImageView& im, const Homography& H_img_ring,
                                                double px_scale) const noexcept {
  if (im.empty() || im.width < 2 || im.height < 2) return DeckVerification();
  const ProjectiveFrame f(H_img_ring);
  if (!f.valid) return DeckVerification();
  const double bmin = f.MinScale() / std::max(1e-3, px_scale);
  if (!(bmin > 0) || !std::isfinite(bmin)) return DeckVerification();
  return VerifyIn(im, f, bmin);
}

template <class Frame>
DeckVerification DeckVerifier::VerifyIn(const ImageView& im, const Frame& f,
                                        double bmin) const noexcept {
  DeckVerification out;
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

  // Per ray: the ring band's darkest sample, the inner disc's and the surround's white (the
  // brighter of two samples each; the surround -1 when outside the image).
  const int nr = params_.rays;
  float ring_v[kMaxRays], in_v[kMaxRays], out_v[kMaxRays];
  signed char state[kMaxRays];  // kOut, kPass, kFail, then kOccluded for hidden sectors
  float contrast[kMaxRays];
  float whites[kMaxRays];
  float levels[2 * kMaxRays];
  int visible = 0, pass = 0;
  for (int k = 0; k < nr; ++k) {
    state[k] = kOut;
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
    ring_v[k] = ring;
    in_v[k] = in;
    out_v[k] = ou;
    ++visible;
    const float c = white - ring;
    if (c >= std::max(static_cast<float>(params_.min_contrast),
                      static_cast<float>(params_.min_relative_contrast) * white)) {
      state[k] = kPass;
      contrast[pass] = c;
      ++pass;
    } else {
      state[k] = kFail;
    }
  }
  out.visible_rays = visible;
  if (visible < params_.min_visible_fraction * nr || visible == 0 || pass == 0) return out;
  out.ring_contrast = Median(contrast, pass);
  // Hidden sectors: failing rays where the ring's band is dark and a side of it is as dark (a
  // dark object over the ring and that side: the ring's edge there is hidden), or where the ray
  // shows one flat level (spread at most 0.2 (W - D)) below W - 0.3 (W - D) (an object of any
  // darker shade over the ring and both its sides), or where the
  // ring is as bright as the deck's white and the white saturates (glare). Levels from the
  // passing rays: the white W is the median of their brighter side (one side of a passing ray
  // may be a lighter occluder), the ring D the median of their band; "dark" is below
  // D + 0.3 (W - D), as dark as the ring's paint (a cast shadow on the white is lighter), a
  // circle sample is dark below (W + D) / 2.
  int nlev = 0;
  for (int k = 0; k < nr; ++k)
    if (state[k] == kPass) levels[nlev++] = std::max(in_v[k], out_v[k]);
  const float white_ref = Median(levels, nlev);
  nlev = 0;
  for (int k = 0; k < nr; ++k)
    if (state[k] == kPass) levels[nlev++] = ring_v[k];
  const float dark_ref = Median(levels, nlev);
  const float mid = 0.5f * (white_ref + dark_ref);
  const float dark_lim = dark_ref + 0.3f * (white_ref - dark_ref);
  const float flat_spread = 0.2f * (white_ref - dark_ref);
  const float flat_top = white_ref - 0.3f * (white_ref - dark_ref);
  int hidden = 0, hidden_outline = 0;
  bool dark_sector = false, glare_sector = false;
  // Only a clear pattern on the rays that pass (median ring contrast at least
  // min_occlusion_contrast W) is judged around hidden sectors: a black ring on white paint, not a
  // faint texture.
  if (params_.max_occluded_fraction > 0 &&
      out.ring_contrast >= params_.min_occlusion_contrast * white_ref) {
    for (int k = 0; k < nr; ++k) {
      if (state[k] != kFail) continue;
      const bool ring_dark = ring_v[k] < dark_lim;
      const bool out_dark = out_v[k] >= 0 && out_v[k] < dark_lim;
      // One flat level across the ray (ring band, inner disc and surround alike) clearly below
      // the deck's white: an object of its own shade lies over that part of the ring (a grey leg
      // is not as dark as the ring's paint).
      const float hi = std::max(ring_v[k], std::max(in_v[k], out_v[k]));
      const float lo = std::min(ring_v[k], std::min(in_v[k], out_v[k]));
      const bool flat = out_v[k] >= 0 && hi - lo <= flat_spread && hi < flat_top;
      if ((ring_dark && out_dark) || flat)
        state[k] = kCandOutline;  // the outer edge is not seen: that part of the outline hidden
      else if (ring_dark && in_v[k] < dark_lim)
        state[k] = kCandInner;  // the outer edge seen, the inner disc hidden
      else if (ring_v[k] >= white_ref && std::max(in_v[k], out_v[k]) >= kGlareLevel)
        state[k] = kCandGlare;
    }
    KeepHiddenSectors(state, nr, params_.min_occluded_sector_rays, params_.max_occluded_sectors);
    for (int k = 0; k < nr; ++k) {
      if (!IsHidden(state[k])) continue;
      ++hidden;
      if (state[k] != kHiddenInner) ++hidden_outline;
      (state[k] == kHiddenGlare ? glare_sector : dark_sector) = true;
    }
    // Too much hidden to judge around (or too little left to judge): every ray is judged.
    if (hidden_outline > params_.max_occluded_fraction * visible ||
        visible - hidden < params_.min_judged_fraction * visible) {
      for (int k = 0; k < nr; ++k)
        if (IsHidden(state[k])) state[k] = kFail;
      hidden = hidden_outline = 0;
      dark_sector = glare_sector = false;
    }
  }
  out.occluded_rays = hidden_outline;
  out.hidden_rays = hidden;
  out.ring_score = static_cast<double>(pass) / (visible - hidden);
  // Judged around hidden sectors, the rest must be clean.
  const double min_ring = hidden > 0 ? params_.min_ring_fraction_hidden : 0.0;
  // White of the disc inside the ring (rays not hidden): floor of the cross test's background
  // (in partial views the visible part of a circle can be mostly cross arm).
  int nw = 0;
  for (int k = 0; k < nr; ++k)
    if (state[k] == kPass || state[k] == kFail) whites[nw++] = in_v[k];
  const float inner_white = Median(whites, nw);

  // Cross test: darkness profiles on circles inside the ring (one per radius; the line
  // search below allows each radius its own small angular shift, which absorbs perspective).
  const int na = params_.cross_angles;
  constexpr int kRadii = 5;
  const double radii[kRadii] = {0.3, 0.4, 0.5, 0.6, 0.7};
  float prof[kRadii][kMaxAngles], sorted[kMaxAngles];
  bool under[kMaxAngles];  // direction under a hidden sector's occluder
  float bg[kRadii];
  int nvalid_total = 0;
  for (int q = 0; q < kRadii; ++q) {
    int nvalid = 0, ndark = 0;
    const double r = radii[q] * ratio / 0.81;
    for (int j = 0; j < na; ++j) {
      const double phi = 2 * kPi * j / na;
      // Directions of a hidden sector: the occluder, not the cross, is what is seen there.
      const int ray = (j * nr + na / 2) / na % nr;
      under[j] = IsHidden(state[ray]);
      prof[q][j] = f.At(im, r, std::cos(phi), std::sin(phi));
    }
    if (dark_sector) {
      // Nearer the centre a dark occluder spans a wider angle than on the ring: the dark
      // samples running on from a hidden sector are the occluder too (a cross arm beside it is
      // lost, the other arms remain).
      for (int pass_dir = 0; pass_dir < 2; ++pass_dir)
        for (int i = 1; i <= na; ++i) {
          const int j = pass_dir == 0 ? i % na : (na - i) % na;
          const int prev = pass_dir == 0 ? i - 1 : (na - i + 1) % na;
          if (under[prev] && !under[j] && prof[q][j] >= 0 && prof[q][j] < mid) under[j] = true;
        }
    }
    for (int j = 0; j < na; ++j) {
      if (under[j]) prof[q][j] = -1.f;
      if (prof[q][j] >= 0) sorted[nvalid++] = prof[q][j];
    }
    if (glare_sector && nvalid > 0) {
      // With glare on the ring, samples brighter than the circle's paint (saturated, or lit by
      // the glare's halo) are glare too: a cross arm under it is not seen.
      const float lim = std::min(
          kGlareLevel, Median(sorted, nvalid) + 0.25f * static_cast<float>(out.ring_contrast));
      nvalid = 0;
      for (int j = 0; j < na; ++j) {
        if (prof[q][j] >= lim) prof[q][j] = -1.f;
        if (prof[q][j] >= 0) sorted[nvalid++] = prof[q][j];
      }
    }
    for (int j = 0; j < nvalid; ++j) ndark += sorted[j] < mid;
    // With a dark occluder on the ring, a circle that is nearly all dark is under it (the
    // cross's arms darken at most about half of a circle).
    if (dark_sector && nvalid > 0 && ndark > 0.8 * nvalid) {
      for (int j = 0; j < na; ++j) prof[q][j] = -1.f;
      nvalid = 0;
    }
    bg[q] = std::max(nvalid > 0 ? Median(sorted, nvalid) : 0.f, inner_white);
    nvalid_total += nvalid;
  }
  if (nvalid_total < kRadii * na / 8) {
    // The cross region is (mostly) outside the image: judge on the ring alone, strictly.
    out.cross_score = 0.0;
    out.confidence = 0.5 * out.ring_score + 0.25;
    out.accepted = out.ring_score >= std::max(params_.min_ring_only_fraction, min_ring);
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
  // With an occluder over part of the cross region, the second line may lie under it: it is
  // only required when most of the directions near the perpendicular are seen.
  const int near_need = dark_sector || glare_sector ? 2 * near : near;
  const bool second_visible = j2 >= 0 && seen * 3 >= window && near_seen * 3 >= near_need;
  const double cross = second_visible ? std::min(line[j1], line[j2]) : line[j1];
  out.cross_angle_rad = 2 * kPi * j1 / na;
  out.cross_score = std::max(0.0, std::min(1.0, cross / (0.5 * out.ring_contrast)));
  out.confidence = 0.5 * (out.ring_score + out.cross_score);
  out.accepted =
      out.ring_score >= std::max(params_.min_ring_fraction, min_ring) &&
      out.cross_score >= (hidden > 0 ? params_.min_cross_score_hidden : params_.min_cross_score);
  return out;
}

}  // namespace deck
