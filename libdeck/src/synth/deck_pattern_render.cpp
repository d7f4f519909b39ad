#include "deck/synth/deck_pattern_render.hpp"

#include <algorithm>
#include <cmath>

namespace deck::synth {
namespace {

bool Fail(std::string* why, const char* msg) {
  if (why) *why = msg;
  return false;
}

bool Invert3(const Homography& m, Homography* inv) { return deck::InvertHomography(m, inv); }

}  // namespace

DeckPatternSpec DeckPatternSpec::Thin() {
  DeckPatternSpec s;
  s.ring_inner_ratio = 0.955;
  s.cross_arm_width_m = 0.06;
  s.cross_half_length_m = 0.42;
  return s;
}

bool DeckPatternSpec::IsValid(std::string* why) const {
  if (!(square_side_m > 0) || !std::isfinite(square_side_m))
    return Fail(why, "square_side_m must be > 0");
  if (!(ring_outer_radius_m > 0) || !(ring_outer_radius_m <= 0.5 * square_side_m))
    return Fail(why, "ring_outer_radius_m must be in (0, square_side_m / 2]");
  if (!(ring_inner_ratio > 0) || !(ring_inner_ratio < 1))
    return Fail(why, "ring_inner_ratio must be in (0, 1)");
  if (!(cross_arm_width_m > 0) || !(cross_arm_width_m < 2 * RingInnerRadius()))
    return Fail(why, "cross_arm_width_m must be in (0, 2 * inner radius)");
  if (!(cross_half_length_m >= 0.5 * cross_arm_width_m) ||
      !(cross_half_length_m <= RingInnerRadius()))
    return Fail(why, "cross_half_length_m must be in [cross_arm_width_m / 2, inner radius]");
  if (!std::isfinite(cross_angle_rad)) return Fail(why, "cross_angle_rad must be finite");
  if (!(border_width_m >= 0) || !std::isfinite(border_width_m))
    return Fail(why, "border_width_m must be >= 0");
  if (!(center_square_side_m >= 0) || !(center_square_side_m <= 2 * cross_half_length_m))
    return Fail(why, "center_square_side_m must be in [0, 2 * cross_half_length_m]");
  return true;
}

bool DeckShading::IsValid(std::string* why) const {
  for (double v : {white_level, black_level, border_level, marker_level})
    if (!(v >= 0 && v <= 255))
      return Fail(why, "levels (white/black/border/marker) must be in [0, 255]");
  if (supersample < 1 || supersample > 16) return Fail(why, "supersample must be in [1, 16]");
  return true;
}

namespace {

// Distance from (x, y) to the nearest edge line of the pattern, m. Edges are taken as whole
// lines or circles, so the value never exceeds the true distance to the nearest edge.
double EdgeClearance(const DeckPatternSpec& s, double cos_a, double sin_a, double x, double y) {
  const double half = 0.5 * s.square_side_m, outer = half + s.border_width_m;
  const double ax = std::abs(x), ay = std::abs(y);
  double d = std::min(std::abs(ax - half), std::abs(ay - half));
  if (s.border_width_m > 0) d = std::min({d, std::abs(ax - outer), std::abs(ay - outer)});
  if (s.center_square_side_m > 0) {
    const double h = 0.5 * s.center_square_side_m;
    d = std::min({d, std::abs(ax - h), std::abs(ay - h)});
  }
  const double r = std::sqrt(x * x + y * y);
  d = std::min({d, std::abs(r - s.ring_outer_radius_m), std::abs(r - s.RingInnerRadius())});
  const double u = std::abs(cos_a * x + sin_a * y), v = std::abs(-sin_a * x + cos_a * y);
  const double hw = 0.5 * s.cross_arm_width_m, hl = s.cross_half_length_m;
  return std::min({d, std::abs(u - hl), std::abs(u - hw), std::abs(v - hl), std::abs(v - hw)});
}

}  // namespace

DeckPaint PaintAt(const DeckPatternSpec& s, double x, double y) {
  const double half = 0.5 * s.square_side_m;
  const double ax = std::abs(x), ay = std::abs(y);
  if (ax > half || ay > half) {
    const double outer = half + s.border_width_m;
    return (ax <= outer && ay <= outer) ? DeckPaint::kBorder : DeckPaint::kNone;
  }
  if (s.center_square_side_m > 0) {
    const double h = 0.5 * s.center_square_side_m;
    if (ax < h && ay < h) return DeckPaint::kMarker;
  }
  const double r2 = x * x + y * y;
  const double ro = s.ring_outer_radius_m, ri = s.RingInnerRadius();
  if (r2 <= ro * ro && r2 >= ri * ri) return DeckPaint::kBlack;
  const double c = std::cos(s.cross_angle_rad), sn = std::sin(s.cross_angle_rad);
  const double u = std::abs(c * x + sn * y), v = std::abs(-sn * x + c * y);
  const double hw = 0.5 * s.cross_arm_width_m, hl = s.cross_half_length_m;
  if ((u <= hl && v <= hw) || (v <= hl && u <= hw)) return DeckPaint::kBlack;
  return DeckPaint::kWhite;
}

bool ProjectPoint(const Homography& H, double x, double y, double* u, double* v) {
  const double w = H[6] * x + H[7] * y + H[8];
  if (!(w > 0)) return false;
  *u = (H[0] * x + H[1] * y + H[2]) / w;
  *v = (H[3] * x + H[4] * y + H[5]) / w;
  return true;
}

bool ProjectCircle(const Homography& H, double radius_m, deck::Ellipse* out) {
  return deck::ImageOfCircle(H, radius_m, out);
}

Homography HomographyFromPose(double fx, double fy, double cx, double cy,
                              const std::array<double, 3>& r1, const std::array<double, 3>& r2,
                              const std::array<double, 3>& t) {
  // K * [r1 r2 t] with K = [fx 0 cx; 0 fy cy; 0 0 1].
  return {fx * r1[0] + cx * r1[2],
          fx * r2[0] + cx * r2[2],
          fx * t[0] + cx * t[2],
          fy * r1[1] + cy * r1[2],
          fy * r2[1] + cy * r2[2],
          fy * t[1] + cy * t[2],
          r1[2],
          r2[2],
          t[2]};
}

namespace {

double Level(const DeckShading& sh, DeckPaint p, double X, double Y, double csq) {
  switch (p) {
    case DeckPaint::kWhite:
      return sh.white_level;
    case DeckPaint::kBlack:
      return sh.black_level;
    case DeckPaint::kBorder:
      return sh.border_level;
    case DeckPaint::kMarker:
      return sh.center_marker ? sh.center_marker(X / csq + 0.5, Y / csq + 0.5) : sh.marker_level;
    case DeckPaint::kNone:
      break;
  }
  return 0.0;
}

// How image pixels reach the deck plane. Each view gives the pixel region the deck can cover,
// the deck point of an image sample, and the reach of a pixel's footprint in the deck plane
// (false when it cannot be bounded cheaply: the pixel is then supersampled).
class PinholeView {
 public:
  PinholeView(const Homography& H, const Homography& Hi) : H_(H), Hi_(Hi) {}

  // The projected outer square when it is wholly in front, widened by a pixel.
  bool Region(double hs, int W, int Ht, int* x0, int* y0, int* x1, int* y1) const {
    double minu = 1e300, minv = 1e300, maxu = -1e300, maxv = -1e300;
    for (int k = 0; k < 4; ++k) {
      double u, v;
      if (!ProjectPoint(H_, (k & 1) ? hs : -hs, (k & 2) ? hs : -hs, &u, &v)) return true;
      minu = std::min(minu, u), maxu = std::max(maxu, u);
      minv = std::min(minv, v), maxv = std::max(maxv, v);
    }
    return ClipRegion(minu, minv, maxu, maxv, 1, W, Ht, x0, y0, x1, y1);
  }

  bool ToDeck(double u, double v, double* X, double* Y) const {
    const double w = Hi_[6] * u + Hi_[7] * v + Hi_[8];
    if (!(w > 0)) return false;  // the ray meets the plane behind the camera
    *X = (Hi_[0] * u + Hi_[1] * v + Hi_[2]) / w;
    *Y = (Hi_[3] * u + Hi_[4] * v + Hi_[5]) / w;
    return true;
  }

  // The deck point under the pixel centre and the Jacobian of pixels -> deck metres there.
  bool Footprint(int x, int y, double* X, double* Y, double* reach) const {
    const double w = Hi_[6] * x + Hi_[7] * y + Hi_[8];
    const double dw = 0.5 * (std::abs(Hi_[6]) + std::abs(Hi_[7]));
    if (!(w > 0 && dw < 0.05 * w)) return false;
    *X = (Hi_[0] * x + Hi_[1] * y + Hi_[2]) / w;
    *Y = (Hi_[3] * x + Hi_[4] * y + Hi_[5]) / w;
    const double j00 = (Hi_[0] - *X * Hi_[6]) / w, j01 = (Hi_[1] - *X * Hi_[7]) / w;
    const double j10 = (Hi_[3] - *Y * Hi_[6]) / w, j11 = (Hi_[4] - *Y * Hi_[7]) / w;
    // Samples lie within 0.71 px of the centre; 1.25 covers the Jacobian's variation.
    *reach = 1.25 * 0.7072 * std::sqrt(j00 * j00 + j01 * j01 + j10 * j10 + j11 * j11);
    return true;
  }

  // Pixel box [floor(min) - margin, ceil(max) + margin] within the frame; false when the
  // outline lies out of view.
  static bool ClipRegion(double minu, double minv, double maxu, double maxv, int margin, int W,
                         int Ht, int* x0, int* y0, int* x1, int* y1) {
    if (maxu < -1 || maxv < -1 || minu > W || minv > Ht) return false;
    *x0 = std::max(0, static_cast<int>(std::floor(minu)) - margin);
    *y0 = std::max(0, static_cast<int>(std::floor(minv)) - margin);
    *x1 = std::min(W - 1, static_cast<int>(std::ceil(maxu)) + margin);
    *y1 = std::min(Ht - 1, static_cast<int>(std::ceil(maxv)) + margin);
    return true;
  }

 private:
  const Homography& H_;
  const Homography& Hi_;
};

// The deck through a lens: each sample of the original (distorted) frame is undistorted
// through the table, then mapped to the deck plane.
class LensView {
 public:
  LensView(const Homography& H, const Homography& Hi, const deck::UndistortMap& map)
      : pinhole_(H, Hi), H_(H), map_(map) {}

  // The distorted image of the outer square's outline, sampled densely (straight edges bow
  // under distortion), widened by two pixels.
  bool Region(double hs, int W, int Ht, int* x0, int* y0, int* x1, int* y1) const {
    double minu = 1e300, minv = 1e300, maxu = -1e300, maxv = -1e300;
    const double cs[4][2] = {{-hs, -hs}, {hs, -hs}, {hs, hs}, {-hs, hs}};
    for (int k = 0; k < 4; ++k) {
      for (int i = 0; i < 64; ++i) {
        const double t = i / 64.0;
        const double X = cs[k][0] + t * (cs[(k + 1) % 4][0] - cs[k][0]);
        const double Y = cs[k][1] + t * (cs[(k + 1) % 4][1] - cs[k][1]);
        double uu, vu, u, v;
        if (!ProjectPoint(H_, X, Y, &uu, &vu)) return true;
        map_.camera().DistortPixel(uu, vu, &u, &v);
        minu = std::min(minu, u), maxu = std::max(maxu, u);
        minv = std::min(minv, v), maxv = std::max(maxv, v);
      }
    }
    return PinholeView::ClipRegion(minu, minv, maxu, maxv, 2, W, Ht, x0, y0, x1, y1);
  }

  bool ToDeck(double u, double v, double* X, double* Y) const {
    double uu, vu;
    return map_.Map(u, v, &uu, &vu) && pinhole_.ToDeck(uu, vu, X, Y);
  }

  // Deck points under the pixel's corners bound its footprint.
  bool Footprint(int x, int y, double* X, double* Y, double* reach) const {
    if (!ToDeck(x, y, X, Y)) return false;
    double r = 0;
    for (int k = 0; k < 4; ++k) {
      double cX, cY;
      if (!ToDeck(x + ((k & 1) ? 0.5 : -0.5), y + ((k & 2) ? 0.5 : -0.5), &cX, &cY)) return false;
      r = std::max(r, std::hypot(cX - *X, cY - *Y));
    }
    *reach = 1.25 * r;
    return true;
  }

 private:
  PinholeView pinhole_;
  const Homography& H_;
  const deck::UndistortMap& map_;
};

// Draws the deck seen through `view`. A pixel whose footprint stays clear of every pattern
// edge takes its paint from one point (same arithmetic as the full path with every sample on
// that paint); the others average shading.supersample^2 samples, blended with what the image
// held where samples miss the deck.
template <class View>
void RenderThrough(const View& view, const DeckPatternSpec& spec, const DeckShading& shading,
                   cv::Mat* image, cv::Mat* coverage) {
  const int W = image->cols, Ht = image->rows;
  int x0 = 0, y0 = 0, x1 = W - 1, y1 = Ht - 1;
  if (!view.Region(spec.OuterHalfSide(), W, Ht, &x0, &y0, &x1, &y1)) return;  // out of view
  const int ss = shading.supersample;
  const double inv_n = 1.0 / (ss * ss);
  double offs[16];
  for (int i = 0; i < ss; ++i) offs[i] = (i + 0.5) / ss - 0.5;
  const double csq = spec.center_square_side_m;
  const bool is8u = image->type() == CV_8UC1;
  const double cos_a = std::cos(spec.cross_angle_rad), sin_a = std::sin(spec.cross_angle_rad);
  for (int y = y0; y <= y1; ++y) {
    std::uint8_t* row8 = is8u ? image->ptr<std::uint8_t>(y) : nullptr;
    float* rowf = is8u ? nullptr : image->ptr<float>(y);
    std::uint8_t* cov = coverage ? coverage->ptr<std::uint8_t>(y) : nullptr;
    for (int x = x0; x <= x1; ++x) {
      double X, Y, reach;
      if (shading.adaptive && view.Footprint(x, y, &X, &Y, &reach) &&
          EdgeClearance(spec, cos_a, sin_a, X, Y) > reach) {
        const DeckPaint p = PaintAt(spec, X, Y);
        if (p == DeckPaint::kNone) continue;
        if (p != DeckPaint::kMarker || !shading.center_marker) {
          const double val = (Level(shading, p, X, Y, csq) * (ss * ss)) * inv_n;
          if (is8u)
            row8[x] = cv::saturate_cast<std::uint8_t>(val);
          else
            rowf[x] = static_cast<float>(val);
          if (cov) cov[x] = 255;
          continue;
        }
      }
      int hits = 0;
      double sum = 0;
      for (int j = 0; j < ss; ++j) {
        for (int i = 0; i < ss; ++i) {
          if (!view.ToDeck(x + offs[i], y + offs[j], &X, &Y)) continue;
          const DeckPaint p = PaintAt(spec, X, Y);
          if (p == DeckPaint::kNone) continue;
          sum += Level(shading, p, X, Y, csq);
          ++hits;
        }
      }
      if (hits == 0) continue;
      const double bg = is8u ? row8[x] : rowf[x];
      const double val = (sum + (ss * ss - hits) * bg) * inv_n;
      if (is8u)
        row8[x] = cv::saturate_cast<std::uint8_t>(val);
      else
        rowf[x] = static_cast<float>(val);
      if (cov) cov[x] = cv::saturate_cast<std::uint8_t>(255.0 * hits * inv_n);
    }
  }
}

}  // namespace

bool RenderDeck(const DeckPatternSpec& spec, const Homography& H, const DeckShading& shading,
                cv::Mat* image, cv::Mat* coverage, const deck::UndistortMap* distortion) {
  if (image == nullptr || image->empty()) return false;
  if (image->type() != CV_8UC1 && image->type() != CV_32FC1) return false;
  if (!spec.IsValid(nullptr) || !shading.IsValid(nullptr)) return false;
  if (distortion && (distortion->empty() || distortion->camera().K.width != image->cols ||
                     distortion->camera().K.height != image->rows))
    return false;
  if (distortion && !distortion->camera().HasDistortion()) distortion = nullptr;
  Homography Hi;
  if (!Invert3(H, &Hi)) return false;
  if (coverage) coverage->create(image->rows, image->cols, CV_8UC1), coverage->setTo(0);
  if (distortion)
    RenderThrough(LensView(H, Hi, *distortion), spec, shading, image, coverage);
  else
    RenderThrough(PinholeView(H, Hi), spec, shading, image, coverage);
  return true;
}

cv::Mat RenderDeckPattern(const DeckPatternSpec& spec, int size_px, const DeckShading& shading,
                          double background) {
  if (size_px <= 0 || !spec.IsValid(nullptr) || !shading.IsValid(nullptr)) return {};
  cv::Mat canvas(size_px, size_px, CV_8UC1, cv::Scalar(std::clamp(background, 0.0, 255.0)));
  // Pixel edges at 0 and size_px map to -hs and +hs: x_m = (u + 0.5) * s - hs.
  const double hs = spec.OuterHalfSide();
  const double s = 2 * hs / size_px;  // metres per pixel
  const double k = 1.0 / s;
  // u = k * x + (hs * k - 0.5), v likewise; affine, depth 1.
  const Homography H = {k, 0, hs * k - 0.5, 0, k, hs * k - 0.5, 0, 0, 1};
  if (!RenderDeck(spec, H, shading, &canvas)) return {};
  return canvas;
}

}  // namespace deck::synth
