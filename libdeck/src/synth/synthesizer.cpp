#include "deck/synth/synthesizer.hpp"

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <vector>

#include <Eigen/Core>
#include <Eigen/Geometry>
#include <opencv2/imgcodecs.hpp>
#include <opencv2/imgproc.hpp>

#include "synth/rng.hpp"

namespace deck::synth {
namespace {

using internal::Mix;
using internal::Rng;
using Vec3 = Eigen::Vector3d;

// HomographyFromPose with Eigen vectors (its public signature takes std::array).
Homography HomographyOf(double fx, double fy, double cx, double cy, const Vec3& r1, const Vec3& r2,
                        const Vec3& t) {
  return HomographyFromPose(fx, fy, cx, cy, {r1[0], r1[1], r1[2]}, {r2[0], r2[1], r2[2]},
                            {t[0], t[1], t[2]});
}

constexpr double kPi = 3.14159265358979323846;
constexpr double kDeg = kPi / 180.0;

bool Fail(std::string* why, const std::string& msg) {
  if (why) *why = msg;
  return false;
}

// ---- background -------------------------------------------------------------------------------

// Adds smooth value noise of the given cell size (px) and amplitude to a CV_32F image.
void AddValueNoise(Rng& rng, double cell, double amp, cv::Mat* img) {
  const int W = img->cols, H = img->rows;
  if (cell <= 1.0) {
    for (int y = 0; y < H; ++y) {
      float* p = img->ptr<float>(y);
      for (int x = 0; x < W; ++x) p[x] += static_cast<float>(amp * rng.Uniform(-1, 1));
    }
    return;
  }
  const int gw = std::max(2, static_cast<int>(std::ceil(W / cell)) + 1);
  const int gh = std::max(2, static_cast<int>(std::ceil(H / cell)) + 1);
  cv::Mat grid(gh, gw, CV_32F);
  for (int y = 0; y < gh; ++y)
    for (int x = 0; x < gw; ++x) grid.at<float>(y, x) = static_cast<float>(rng.Uniform(-1, 1));
  cv::Mat up;
  cv::resize(grid, up, img->size(), 0, 0, cv::INTER_CUBIC);
  cv::scaleAdd(up, amp, *img, *img);
}

cv::Point2f RandPoint(Rng& rng, int W, int H, double margin) {
  return {static_cast<float>(rng.Uniform(-margin, W + margin)),
          static_cast<float>(rng.Uniform(-margin, H + margin))};
}

void FillRotRect(cv::Mat* img, cv::Point2f c, cv::Size2f s, float angle_deg, double level) {
  cv::Point2f pts[4];
  cv::RotatedRect(c, s, angle_deg).points(pts);
  std::vector<cv::Point> ip(4);
  // 4 fractional bits for sub-pixel anti-aliased edges.
  for (int i = 0; i < 4; ++i) ip[i] = cv::Point(cvRound(pts[i].x * 16), cvRound(pts[i].y * 16));
  cv::fillConvexPoly(*img, ip, cv::Scalar(level), cv::LINE_AA, 4);
}

// Textured ground into `out` (CV_8UC1): asphalt, grass, dirt or concrete, with road lines and
// clutter.
void DrawGround(Rng& rng, int W, int H, cv::Mat* out) {
  cv::Mat f(H, W, CV_32F);
  const int kind = rng.Int(0, 3);
  double base = 0;
  switch (kind) {
    case 0:  // asphalt
      base = rng.Uniform(60, 140);
      f.setTo(base);
      AddValueNoise(rng, rng.Uniform(150, 300), rng.Uniform(6, 18), &f);
      AddValueNoise(rng, rng.Uniform(25, 60), rng.Uniform(3, 8), &f);
      AddValueNoise(rng, 3, rng.Uniform(3, 7), &f);
      AddValueNoise(rng, 1, rng.Uniform(4, 10), &f);
      break;
    case 1:  // grass
      base = rng.Uniform(55, 115);
      f.setTo(base);
      AddValueNoise(rng, rng.Uniform(80, 200), rng.Uniform(10, 25), &f);
      AddValueNoise(rng, rng.Uniform(6, 12), rng.Uniform(6, 14), &f);
      AddValueNoise(rng, 1, rng.Uniform(6, 12), &f);
      break;
    case 2:  // dirt / sand
      base = rng.Uniform(90, 170);
      f.setTo(base);
      AddValueNoise(rng, rng.Uniform(100, 250), rng.Uniform(10, 30), &f);
      AddValueNoise(rng, rng.Uniform(15, 30), rng.Uniform(5, 12), &f);
      AddValueNoise(rng, 2, rng.Uniform(5, 12), &f);
      break;
    default:  // concrete
      base = rng.Uniform(120, 185);
      f.setTo(base);
      AddValueNoise(rng, rng.Uniform(150, 400), rng.Uniform(5, 12), &f);
      AddValueNoise(rng, 1, rng.Uniform(2, 5), &f);
      break;
  }
  f.convertTo(*out, CV_8U);
  cv::Mat& img = *out;

  if (kind == 1) {  // grass blades
    const int n = rng.Int(600, 1500);
    const double dir = rng.Uniform(0, kPi);
    for (int i = 0; i < n; ++i) {
      const cv::Point2f p = RandPoint(rng, W, H, 0);
      const double a = dir + rng.Uniform(-0.6, 0.6), len = rng.Uniform(3, 9);
      const cv::Point2f q(p.x + static_cast<float>(len * std::cos(a)),
                          p.y + static_cast<float>(len * std::sin(a)));
      cv::line(img, p, q, cv::Scalar(std::clamp(base + rng.Uniform(-35, 35), 0.0, 255.0)), 1,
               cv::LINE_AA);
    }
  } else if (kind == 3) {  // slab seams
    const double a = rng.Uniform(0, kPi), step = rng.Uniform(60, 200);
    const cv::Point2f d(static_cast<float>(std::cos(a)), static_cast<float>(std::sin(a)));
    const cv::Point2f nrm(-d.y, d.x);
    const double diag = std::hypot(W, H);
    for (double s = -diag; s < diag; s += step) {
      const cv::Point2f c(W / 2.f + nrm.x * static_cast<float>(s),
                          H / 2.f + nrm.y * static_cast<float>(s));
      cv::line(img, c - d * static_cast<float>(diag), c + d * static_cast<float>(diag),
               cv::Scalar(base * 0.6), 1, cv::LINE_AA);
    }
  } else {  // stones and stains
    const int stones = kind == 0 ? rng.Int(300, 1500) : (kind == 2 ? rng.Int(100, 800) : 0);
    for (int i = 0; i < stones; ++i) {
      const cv::Point2f c = RandPoint(rng, W, H, 0);
      const double level = std::clamp(base + rng.Uniform(-50, 40), 0.0, 255.0);
      cv::circle(img, cv::Point(cvRound(c.x), cvRound(c.y)), rng.Int(0, 1), cv::Scalar(level), -1,
                 cv::LINE_8);
    }
    const int n = rng.Int(0, 4);
    for (int i = 0; i < n; ++i) {
      const cv::Point2f c = RandPoint(rng, W, H, 20);
      const cv::Size ax(rng.Int(5, 60), rng.Int(5, 40));
      cv::ellipse(img, c, ax, rng.Uniform(0, 180), 0, 360,
                  cv::Scalar(std::max(0.0, base - rng.Uniform(10, 40))), -1, cv::LINE_AA);
    }
  }

  // Road lines: straight or gently curved, solid or dashed.
  if (rng.Chance(0.5)) {
    const int n = rng.Int(1, 3);
    const double a0 = rng.Uniform(0, kPi);
    for (int i = 0; i < n; ++i) {
      const double level = rng.Uniform(170, 245);
      const int thick = rng.Int(2, 10);
      if (rng.Chance(0.6)) {
        const double a = a0 + rng.Uniform(-0.15, 0.15);
        const cv::Point2f c = RandPoint(rng, W, H, 0);
        const cv::Point2f d(static_cast<float>(std::cos(a)), static_cast<float>(std::sin(a)));
        const bool dashed = rng.Chance(0.3);
        const float L = static_cast<float>(std::hypot(W, H));
        if (!dashed) {
          cv::line(img, c - d * L, c + d * L, cv::Scalar(level), thick, cv::LINE_AA);
        } else {
          const float dash = static_cast<float>(rng.Uniform(15, 50));
          for (float s = -L; s < L; s += 2 * dash)
            cv::line(img, c + d * s, c + d * (s + dash), cv::Scalar(level), thick, cv::LINE_AA);
        }
      } else {
        const double R = rng.Uniform(300, 1500);
        const cv::Point2f c = RandPoint(rng, W, H, static_cast<double>(R));
        cv::ellipse(img, c, cv::Size(cvRound(R), cvRound(R * rng.Uniform(0.5, 1.0))),
                    rng.Uniform(0, 180), 0, 360, cv::Scalar(level), thick, cv::LINE_AA);
      }
    }
  }

  // Clutter: bright and dark boxes, a few ring-like distractors (tyres, manholes).
  const int n = rng.Int(0, 5);
  for (int i = 0; i < n; ++i) {
    const int what = rng.Int(0, 5);
    const cv::Point2f c = RandPoint(rng, W, H, 10);
    if (what <= 2) {
      const double level = what == 0 ? rng.Uniform(10, 60) : rng.Uniform(160, 250);
      FillRotRect(&img, c,
                  cv::Size2f(static_cast<float>(rng.Uniform(8, 120)),
                             static_cast<float>(rng.Uniform(8, 120))),
                  static_cast<float>(rng.Uniform(0, 180)), level);
    } else if (what == 3) {
      const int r = rng.Int(6, 60);
      cv::circle(img, c, r, cv::Scalar(rng.Uniform(10, 70)), std::max(1, r / rng.Int(3, 8)),
                 cv::LINE_AA);
    } else {
      cv::line(img, c, RandPoint(rng, W, H, 10), cv::Scalar(rng.Uniform(0, 255)), rng.Int(1, 4),
               cv::LINE_AA);
    }
  }
}

// ---- camera geometry --------------------------------------------------------------------------

struct Pinhole {
  double fx, fy, cx, cy;
};
bool HasCamera(const SynthParams& p) { return p.camera.K.width > 0; }
Pinhole MakePinhole(const SynthParams& p) {
  if (HasCamera(p)) return {p.camera.K.fx, p.camera.K.fy, p.camera.K.cx, p.camera.K.cy};
  const double f = 0.5 * p.width / std::tan(0.5 * p.hfov_deg * kDeg);
  return {f, f, 0.5 * (p.width - 1), 0.5 * (p.height - 1)};
}

// A random view of the deck, wholly inside the image or cut by the border.
bool SampleView(Rng& rng, const SynthParams& p, double radius_m, bool want_cut, Homography* H,
                Ellipse* ring, double* distance_m) {
  const Pinhole k = MakePinhole(p);
  const int W = p.width, Hh = p.height;
  for (int attempt = 0; attempt < 200; ++attempt) {
    double r_px = rng.LogUniform(p.min_ring_radius_px, p.max_ring_radius_px);
    if (!want_cut) r_px = std::min(r_px, 0.48 * std::min(W, Hh));
    const double tilt = p.max_tilt_deg * kDeg * std::sqrt(rng.Uniform());
    const double phi = rng.Uniform(0, 2 * kPi), psi = rng.Uniform(0, 2 * kPi);
    double u, v;
    if (want_cut) {
      u = rng.Uniform(-0.7 * r_px, W - 1 + 0.7 * r_px);
      v = rng.Uniform(-0.7 * r_px, Hh - 1 + 0.7 * r_px);
    } else {
      u = rng.Uniform(r_px, W - 1 - r_px);
      v = rng.Uniform(r_px, Hh - 1 - r_px);
    }
    const Vec3 ray = Vec3((u - k.cx) / k.fx, (v - k.cy) / k.fy, 1.0).normalized();
    const double d = k.fx * radius_m / r_px;
    const Vec3 P = d * ray + 0.0 * ray;
    const Vec3 n0 = -ray;
    const Vec3 a1 = ray.cross(Vec3(0, 1, 0)).normalized();
    const Vec3 a2 = ray.cross(a1);
    const Vec3 axis = std::cos(phi) * a1 + std::sin(phi) * a2;
    const Vec3 n = std::cos(tilt) * n0 + std::sin(tilt) * axis.cross(n0);
    const Vec3 b2 = n.cross(axis);
    const Vec3 e1 = std::cos(psi) * axis + std::sin(psi) * b2;
    const Vec3 e2 = n.cross(e1);
    const Homography h = HomographyOf(k.fx, k.fy, k.cx, k.cy, e1, e2, P);
    Ellipse e;
    if (!ProjectCircle(h, radius_m, &e)) continue;
    if (e.b < 3.0) continue;
    const bool inside = InsideImage(e, W, Hh);
    if (!want_cut && !inside) continue;
    if (want_cut) {
      if (inside) continue;
      const double vis = deck::VisibleFraction(e, W, Hh, 90);
      if (vis < 0.3 || vis > 0.97) continue;
    }
    *H = h;
    *ring = e;
    *distance_m = d;
    return true;
  }
  return false;
}

// Fills the projection of a deck-plane rectangle (a vehicle roof) when wholly in front; through
// a lens its edges are sampled and distorted (they bow).
void FillPlaneRect(const Homography& H, double hx, double hy, double level, cv::Mat* img,
                   const deck::UndistortMap* lens) {
  std::vector<cv::Point> pts;
  const double cs[4][2] = {{-hx, -hy}, {hx, -hy}, {hx, hy}, {-hx, hy}};
  const int per_edge = lens ? 32 : 1;
  for (int k = 0; k < 4; ++k) {
    for (int i = 0; i < per_edge; ++i) {
      const double t = static_cast<double>(i) / per_edge;
      const double X = cs[k][0] + t * (cs[(k + 1) % 4][0] - cs[k][0]);
      const double Y = cs[k][1] + t * (cs[(k + 1) % 4][1] - cs[k][1]);
      double u, v;
      if (!ProjectPoint(H, X, Y, &u, &v)) return;
      if (lens) lens->camera().DistortPixel(u, v, &u, &v);
      if (std::abs(u) > 1e5 || std::abs(v) > 1e5) return;
      pts.emplace_back(cvRound(u * 16), cvRound(v * 16));
    }
  }
  if (lens)
    cv::fillPoly(*img, std::vector<std::vector<cv::Point>>{pts}, cv::Scalar(level), cv::LINE_AA, 4);
  else
    cv::fillConvexPoly(*img, pts, cv::Scalar(level), cv::LINE_AA, 4);
}

struct DeckLook {
  DeckPatternSpec spec;
  DeckShading shading;
  bool thin = false;
  bool roof = false;
  double roof_hx = 0, roof_hy = 0, roof_level = 0;
};

DeckLook SampleLook(Rng& rng, const SynthParams& p) {
  DeckLook look;
  look.thin = rng.Chance(p.thin_pattern_probability);
  look.spec = look.thin ? DeckPatternSpec::Thin() : DeckPatternSpec::Standard();
  if (!look.thin) look.spec.ring_inner_ratio = rng.Uniform(0.79, 0.83);
  if (rng.Chance(0.35)) look.spec.border_width_m = rng.Uniform(0.04, 0.12);
  look.shading.white_level = rng.Uniform(185, 250);
  look.shading.black_level = rng.Uniform(10, 70);
  look.shading.border_level = rng.Uniform(10, 70);
  look.shading.supersample = 4;
  look.roof = rng.Chance(0.5);
  look.roof_hx = look.spec.OuterHalfSide() + rng.Uniform(0.05, 0.8);
  look.roof_hy = look.spec.OuterHalfSide() + rng.Uniform(0.05, 1.2);
  look.roof_level = rng.Uniform(20, 200);
  return look;
}

// Occluders over the deck (limbs, poles, boxes); marks them in the mask.
void DrawOccluders(Rng& rng, const Ellipse& ring, cv::Mat* img, cv::Mat* mask) {
  const int n = rng.Int(1, 2);
  const double r = 0.5 * (ring.a + ring.b);
  for (int i = 0; i < n; ++i) {
    const auto q = ring.Scaled(rng.Uniform(0.6, 1.2)).PointAt(rng.Uniform(0, 2 * kPi));
    const double a = rng.Uniform(0, 2 * kPi), len = r * rng.Uniform(0.5, 2.0);
    const float wid = static_cast<float>(std::max(3.0, r * rng.Uniform(0.1, 0.4)));
    const cv::Point2f c(static_cast<float>(q[0] + 0.5 * len * std::cos(a)),
                        static_cast<float>(q[1] + 0.5 * len * std::sin(a)));
    const cv::Size2f s(static_cast<float>(len), wid);
    const float ang = static_cast<float>(a / kDeg);
    FillRotRect(img, c, s, ang, rng.Uniform(20, 200));
    FillRotRect(mask, c, cv::Size2f(s.width + 4, s.height + 4), ang, 255);
  }
}

// Degradations in float: shadow, glare, brightness/contrast, blur (drawn from `rng`), then
// noise (from `noise_rng`). Marks shadow and glare in `mask`.
void Degrade(Rng& rng, Rng& noise_rng, const SynthParams& p, cv::Mat* f, cv::Mat* mask) {
  const int W = f->cols, H = f->rows;
  if (rng.Chance(p.shadow_probability)) {
    cv::Mat shade(H, W, CV_32F, cv::Scalar(1.0));
    std::vector<cv::Point> poly;
    const cv::Point2f c = RandPoint(rng, W, H, 0);
    const int k = rng.Int(4, 6);
    const double R = rng.Uniform(40, 300);
    for (int i = 0; i < k; ++i) {
      const double a = 2 * kPi * (i + rng.Uniform(0, 0.8)) / k, rr = R * rng.Uniform(0.5, 1.5);
      poly.emplace_back(cvRound(c.x + rr * std::cos(a)), cvRound(c.y + rr * std::sin(a)));
    }
    cv::fillPoly(shade, std::vector<std::vector<cv::Point>>{poly},
                 cv::Scalar(rng.Uniform(0.45, 0.8)));
    cv::GaussianBlur(shade, shade, cv::Size(0, 0), rng.Uniform(2, 8));
    cv::multiply(*f, shade, *f);
    cv::Mat m = shade < 0.99f;
    cv::bitwise_or(*mask, m, *mask);
  }
  if (rng.Chance(p.glare_probability)) {
    const cv::Point2f c = RandPoint(rng, W, H, 0);
    const double sigma = rng.Uniform(10, 80), amp = rng.Uniform(60, 200);
    const double inv = 1.0 / (2 * sigma * sigma);
    for (int y = 0; y < H; ++y) {
      float* row = f->ptr<float>(y);
      std::uint8_t* mrow = mask->ptr<std::uint8_t>(y);
      for (int x = 0; x < W; ++x) {
        const double d2 = (x - c.x) * (x - c.x) + (y - c.y) * (y - c.y);
        const double add = amp * std::exp(-d2 * inv);
        row[x] += static_cast<float>(add);
        if (add > 8) mrow[x] = 255;
      }
    }
  }
  {  // brightness, contrast and a gentle illumination gradient
    const double gain = rng.Uniform(p.contrast_min, p.contrast_max);
    const double off = rng.Uniform(p.brightness_min, p.brightness_max);
    const double gx = rng.Uniform(-20, 20) / W, gy = rng.Uniform(-20, 20) / H;
    for (int y = 0; y < H; ++y) {
      float* row = f->ptr<float>(y);
      for (int x = 0; x < W; ++x)
        row[x] = static_cast<float>((row[x] - 128.0) * gain + 128.0 + off + gx * (x - W / 2) +
                                    gy * (y - H / 2));
    }
  }
  const double sigma = rng.Uniform(0, p.blur_sigma_max);
  if (sigma > 0.25) cv::GaussianBlur(*f, *f, cv::Size(0, 0), sigma, sigma, cv::BORDER_REFLECT);
  if (rng.Chance(p.motion_blur_probability)) {
    const double len = rng.Uniform(1, p.motion_blur_max_px), a = rng.Uniform(0, kPi);
    const int ks = 2 * static_cast<int>(std::ceil(len / 2)) + 1;
    cv::Mat kern(ks, ks, CV_32F, cv::Scalar(0));
    const cv::Point2f c(ks / 2.f, ks / 2.f);
    const cv::Point2f d(static_cast<float>(0.5 * len * std::cos(a)),
                        static_cast<float>(0.5 * len * std::sin(a)));
    cv::line(kern, c - d, c + d, cv::Scalar(1.0), 1, cv::LINE_8);
    const double s = cv::sum(kern)[0];
    if (s > 0) {
      kern /= s;
      cv::filter2D(*f, *f, -1, kern, cv::Point(-1, -1), 0, cv::BORDER_REFLECT);
    }
  }
  const double ns = rng.Uniform(p.noise_sigma_min, p.noise_sigma_max);
  if (ns > 0)
    for (int y = 0; y < H; ++y) {
      float* row = f->ptr<float>(y);
      for (int x = 0; x < W; ++x) row[x] += static_cast<float>(ns * noise_rng.Normal());
    }
}

// The least-squares ellipse through the distorted image of an undistorted ellipse.
// Points past the lens's fold (MaxUndistortedRadius) have no image and are left out.
bool DistortedEllipse(const deck::CameraModel& cam, const Ellipse& e, Ellipse* out) {
  const int n = 720;
  const double rmax = 0.999 * cam.MaxUndistortedRadius();
  std::vector<cv::Point2d> pts;
  double mx = 0, my = 0;
  for (int i = 0; i < n; ++i) {
    const auto q = e.PointAt(2 * kPi * i / n);
    if (std::hypot((q[0] - cam.K.cx) / cam.K.fx, (q[1] - cam.K.cy) / cam.K.fy) > rmax) continue;
    cv::Point2d d;
    cam.DistortPixel(q[0], q[1], &d.x, &d.y);
    pts.push_back(d);
    mx += d.x;
    my += d.y;
  }
  if (pts.size() < 36) return false;
  mx /= pts.size();
  my /= pts.size();
  std::vector<cv::Point2f> rel(pts.size());
  for (size_t i = 0; i < pts.size(); ++i)
    rel[i] = cv::Point2f(static_cast<float>(pts[i].x - mx), static_cast<float>(pts[i].y - my));
  const cv::RotatedRect r = cv::fitEllipseDirect(rel);
  AnnotatedEllipse a{r.center.x + mx, r.center.y + my, r.size.width, r.size.height, r.angle};
  *out = deck::FromAnnotation(a).Canonical();
  return out->IsValid();
}

void FillTruth(const SynthParams& p, const Homography& H, double radius_m, double distance_m,
               bool thin, const deck::UndistortMap* lens, FrameTruth* t) {
  t->H_img_deck = H;
  t->thin_pattern = thin;
  t->distance_m = distance_m;
  t->center_valid = ProjectPoint(H, 0, 0, &t->center_x_px, &t->center_y_px);
  if (t->center_valid && lens)
    lens->camera().DistortPixel(t->center_x_px, t->center_y_px, &t->center_x_px, &t->center_y_px);
  t->annotated = ProjectCircle(H, radius_m, &t->ring_outer_undistorted);
  t->ring_outer = t->ring_outer_undistorted;
  if (t->annotated && lens)
    t->annotated = DistortedEllipse(lens->camera(), t->ring_outer_undistorted, &t->ring_outer);
  if (t->annotated) {
    t->annotation = deck::ToAnnotation(t->ring_outer);
    t->border_cut = !InsideImage(t->ring_outer, p.width, p.height);
  }
  // Pose: H = K [r1 r2 t], so K^-1 H gives the deck axes and centre in the camera frame.
  const Pinhole k = MakePinhole(p);
  auto col = [&](int c) {
    const double x = H[c], y = H[3 + c], z = H[6 + c];
    return Vec3((x - k.cx * z) / k.fx, (y - k.cy * z) / k.fy, z);
  };
  const Vec3 r1 = col(0), r2 = col(1), tr = col(2);
  Vec3 n = r1.cross(r2).normalized();
  if (n.dot(tr) > 0) n = -n;
  t->p_cam_deck_m = {tr[0], tr[1], tr[2]};
  t->n_cam_deck = {n[0], n[1], n[2]};
}

}  // namespace

bool CloseRangeParams::IsValid(std::string* why) const {
  if (!(end_distance_m > 0.1)) return Fail(why, "close_range.end_distance_m must be > 0.1");
  if (!(start_distance_m > end_distance_m) || !std::isfinite(start_distance_m))
    return Fail(why, "close_range.start_distance_m must be > end_distance_m");
  if (!(start_offset_m >= 0) || !std::isfinite(start_offset_m))
    return Fail(why, "close_range.start_offset_m must be >= 0");
  if (!(max_tilt_deg >= 0 && max_tilt_deg <= 30))
    return Fail(why, "close_range.max_tilt_deg must be in [0, 30]");
  if (!(deck_height_m >= 0) || !std::isfinite(deck_height_m))
    return Fail(why, "close_range.deck_height_m must be >= 0");
  return true;
}

bool SynthParams::IsValid(std::string* why) const {
  auto prob = [&](double v, const char* name) {
    return (v >= 0 && v <= 1) ? true : Fail(why, std::string(name) + " must be in [0, 1]");
  };
  if (frames < 1) return Fail(why, "frames must be >= 1");
  if (width < 64 || width > 4096) return Fail(why, "width must be in [64, 4096]");
  if (height < 64 || height > 4096) return Fail(why, "height must be in [64, 4096]");
  if (!(hfov_deg > 10 && hfov_deg < 150)) return Fail(why, "hfov_deg must be in (10, 150)");
  if (camera.K.width > 0) {
    std::string cw;
    if (!camera.IsValid(&cw)) return Fail(why, "camera: " + cw);
    if (camera.K.width != width || camera.K.height != height)
      return Fail(why, "camera: its frame size " + std::to_string(camera.K.width) + "x" +
                           std::to_string(camera.K.height) + " differs from width x height " +
                           std::to_string(width) + "x" + std::to_string(height));
  }
  if (!prob(negative_probability, "negative_probability") ||
      !prob(border_cut_probability, "border_cut_probability") ||
      !prob(partial_probability, "partial_probability") ||
      !prob(thin_pattern_probability, "thin_pattern_probability") ||
      !prob(motion_blur_probability, "motion_blur_probability") ||
      !prob(glare_probability, "glare_probability") ||
      !prob(shadow_probability, "shadow_probability"))
    return false;
  if (!(min_ring_radius_px > 2)) return Fail(why, "min_ring_radius_px must be > 2");
  if (!(max_ring_radius_px >= min_ring_radius_px) || !std::isfinite(max_ring_radius_px))
    return Fail(why, "max_ring_radius_px must be >= min_ring_radius_px");
  if (!(min_ring_radius_px < 0.45 * std::min(width, height)))
    return Fail(why, "min_ring_radius_px must be < 0.45 * min(width, height)");
  if (!(max_tilt_deg >= 0 && max_tilt_deg < 80))
    return Fail(why, "max_tilt_deg must be in [0, 80)");
  if (!(noise_sigma_min >= 0)) return Fail(why, "noise_sigma_min must be >= 0");
  if (!(noise_sigma_max >= noise_sigma_min) || !std::isfinite(noise_sigma_max))
    return Fail(why, "noise_sigma_max must be >= noise_sigma_min");
  if (!(blur_sigma_max >= 0 && blur_sigma_max <= 10))
    return Fail(why, "blur_sigma_max must be in [0, 10]");
  if (!(motion_blur_max_px >= 1 && motion_blur_max_px <= 50))
    return Fail(why, "motion_blur_max_px must be in [1, 50]");
  if (!(brightness_min >= -255 && brightness_max <= 255 && brightness_max >= brightness_min))
    return Fail(why, "brightness_min <= brightness_max, both in [-255, 255]");
  if (!(contrast_min > 0) || !(contrast_max >= contrast_min) || !std::isfinite(contrast_max))
    return Fail(why, "contrast_min must be > 0 and contrast_max >= contrast_min");
  if (jpeg_quality < 1 || jpeg_quality > 100) return Fail(why, "jpeg_quality must be in [1, 100]");
  if (close_range && !close_range_params.IsValid(why)) return false;
  return true;
}

Synthesizer::Synthesizer(const SynthParams& params) : params_(params) {
  valid_ = params_.IsValid(nullptr);
  if (valid_ && HasCamera(params_) && params_.apply_distortion && params_.camera.HasDistortion())
    valid_ = lens_.Build(params_.camera, nullptr);
}

bool Synthesizer::Render(int index, SynthFrame* out) {
  if (!valid_ || out == nullptr || index < 0 || index >= params_.frames) return false;
  const SynthParams& p = params_;
  const int W = p.width, H = p.height;
  out->truth = FrameTruth{};
  out->deck_coverage.create(H, W, CV_8UC1);
  out->deck_coverage.setTo(0);
  out->occlusion_mask.create(H, W, CV_8UC1);
  out->occlusion_mask.setTo(0);
  Rng rng(Mix(p.seed, static_cast<std::uint64_t>(index)));
  cv::Mat& img = work_;
  const deck::UndistortMap* lens = lens_.empty() ? nullptr : &lens_;

  if (!p.close_range) {
    DrawGround(rng, W, H, &img);
    const bool positive = !rng.Chance(p.negative_probability);
    if (positive) {
      const bool cut = rng.Chance(p.border_cut_probability);
      const bool partial = rng.Chance(p.partial_probability);
      const DeckLook look = SampleLook(rng, p);
      Homography Hd;
      Ellipse ring;
      double dist = 0;
      if (SampleView(rng, p, look.spec.ring_outer_radius_m, cut, &Hd, &ring, &dist)) {
        if (look.roof) FillPlaneRect(Hd, look.roof_hx, look.roof_hy, look.roof_level, &img, lens);
        RenderDeck(look.spec, Hd, look.shading, &img, &out->deck_coverage, lens);
        FillTruth(p, Hd, look.spec.ring_outer_radius_m, dist, look.thin, lens, &out->truth);
        out->truth.has_target = cv::countNonZero(out->deck_coverage) > 0;
        if (partial)
          DrawOccluders(rng, out->truth.annotated ? out->truth.ring_outer : ring, &img,
                        &out->occlusion_mask);
      }
    }
  } else {
    // Close-range descent: one sequence; constants from a sequence stream, noise per frame.
    const CloseRangeParams& c = p.close_range_params;
    Rng seq(Mix(p.seed, 0xC1D5E0ULL));
    const DeckLook look = SampleLook(seq, p);
    const double yaw0 = seq.Uniform(0, 2 * kPi), yaw_rate = seq.Uniform(-0.8, 0.8);
    const double off_dir = seq.Uniform(0, 2 * kPi), off_mag = c.start_offset_m * seq.Uniform();
    const double ph1 = seq.Uniform(0, 2 * kPi), ph2 = seq.Uniform(0, 2 * kPi);
    const double sway = seq.Uniform(0, 0.08);
    // Ground texture, 2 cm per pixel, generated once per seed.
    const double kTexM = 0.02;
    const int kTex = 1024;
    if (ground_texture_.empty()) {
      Rng tex(Mix(p.seed, 0x7E47ULL));
      DrawGround(tex, kTex, kTex, &ground_texture_);
    }
    const double s = p.frames > 1 ? static_cast<double>(index) / (p.frames - 1) : 0.0;
    const double h = c.start_distance_m * std::pow(c.end_distance_m / c.start_distance_m, s);
    const double ofs = off_mag * std::pow(1 - s, 1.5);
    const Vec3 C(ofs * std::cos(off_dir) + sway * std::sin(5 * s + ph1),
                 ofs * std::sin(off_dir) + sway * std::sin(7 * s + ph2), h);
    const double yaw = yaw0 + yaw_rate * s;
    const double ax = c.max_tilt_deg * kDeg * std::sin(9 * s + ph1);
    const double ay = c.max_tilt_deg * kDeg * std::sin(11 * s + ph2);
    // Camera axes in the deck frame (z up): level camera looking down, then the wobble.
    Vec3 cx(std::cos(yaw), std::sin(yaw), 0), cy(std::sin(yaw), -std::cos(yaw), 0), cz(0, 0, -1);
    {  // rotate about camera x by ax, then about camera y by ay
      const Vec3 cy1 = std::cos(ax) * cy + std::sin(ax) * cz;
      const Vec3 cz1 = -std::sin(ax) * cy + std::cos(ax) * cz;
      const Vec3 cx2 = std::cos(ay) * cx + -std::sin(ay) * cz1;
      const Vec3 cz2 = std::sin(ay) * cx + std::cos(ay) * cz1;
      cx = cx2, cy = cy1, cz = cz2;
    }
    // Deck point X -> camera: (cx.(X-C), cy.(X-C), cz.(X-C)), i.e. R_cam_deck has the camera
    // axes as rows.
    const Vec3 r1(cx[0], cy[0], cz[0]), r2(cx[1], cy[1], cz[1]);
    const Vec3 t(-cx.dot(C), -cy.dot(C), -cz.dot(C));
    const Pinhole k = MakePinhole(p);
    const Homography Hd = HomographyOf(k.fx, k.fy, k.cx, k.cy, r1, r2, t);
    // Ground plane z = -deck_height, textured: texture px (i, j) -> ground metres.
    const Vec3 r3(cx[2], cy[2], cz[2]);
    const Vec3 tg = t - c.deck_height_m * r3;
    const Homography Hg = HomographyOf(k.fx, k.fy, k.cx, k.cy, r1, r2, tg);
    const double half = 0.5 * kTex * kTexM;
    cv::Matx33d A(kTexM, 0, -half, 0, kTexM, -half, 0, 0, 1);
    cv::Matx33d G(Hg[0], Hg[1], Hg[2], Hg[3], Hg[4], Hg[5], Hg[6], Hg[7], Hg[8]);
    if (!lens) {
      cv::warpPerspective(ground_texture_, img, cv::Mat(G * A), cv::Size(W, H), cv::INTER_LINEAR,
                          cv::BORDER_REFLECT);
    } else {
      // Through the lens: frame px -> undistorted px -> texture px.
      const cv::Matx33d Ti = (G * A).inv();
      cv::Mat mx(H, W, CV_32FC1), my(H, W, CV_32FC1);
      for (int y = 0; y < H; ++y)
        for (int x = 0; x < W; ++x) {
          double uu = x, vu = y;
          lens->Map(x, y, &uu, &vu);
          const cv::Vec3d q = Ti * cv::Vec3d(uu, vu, 1.0);
          mx.at<float>(y, x) = static_cast<float>(q[0] / q[2]);
          my.at<float>(y, x) = static_cast<float>(q[1] / q[2]);
        }
      cv::remap(ground_texture_, img, mx, my, cv::INTER_LINEAR, cv::BORDER_REFLECT);
    }
    if (look.roof) FillPlaneRect(Hd, look.roof_hx, look.roof_hy, look.roof_level, &img, lens);
    RenderDeck(look.spec, Hd, look.shading, &img, &out->deck_coverage, lens);
    FillTruth(p, Hd, look.spec.ring_outer_radius_m, C.norm(), look.thin, lens, &out->truth);
    out->truth.has_target = cv::countNonZero(out->deck_coverage) > 0;
  }

  img.convertTo(layer_, CV_32F);
  if (!p.close_range) {
    Degrade(rng, rng, p, &layer_, &out->occlusion_mask);
  } else {
    // A sequence keeps its lighting, blur, shadow and glare (fixed in the image, like the
    // drone's own shadow or a lens flare); only the noise changes from frame to frame.
    Rng look(Mix(p.seed, 0x11647ULL));
    Degrade(look, rng, p, &layer_, &out->occlusion_mask);
  }
  layer_.convertTo(out->image, CV_8U);
  if (out->truth.has_target) {
    cv::Mat over;
    cv::bitwise_and(out->occlusion_mask, out->deck_coverage, over);
    out->truth.occluded = cv::countNonZero(over) > 0;
  }
  return true;
}

deck::Status WriteSynthSet(const SynthParams& params, const std::string& dir, int* positives,
                           int* border_cut) {
  std::string why;
  if (!params.IsValid(&why)) return deck::Status::Error("invalid synth parameters: " + why);
  namespace fs = std::filesystem;
  std::error_code ec;
  fs::create_directories(dir, ec);
  if (ec || !fs::is_directory(dir))
    return deck::Status::Error("cannot create output folder " + dir +
                               (ec ? ": " + ec.message() : ""));
  const std::string gt_path = (fs::path(dir) / "ground_truth.txt").string();
  const std::string dc_path = (fs::path(dir) / "deck_centers.txt").string();
  const std::string dp_path = (fs::path(dir) / "deck_pose.txt").string();
  std::ofstream gt(gt_path), dc(dc_path), dp(dp_path);
  if (!gt) return deck::Status::Error("cannot write " + gt_path);
  if (!dc) return deck::Status::Error("cannot write " + dc_path);
  if (!dp) return deck::Status::Error("cannot write " + dp_path);
  dp << "Filename\tHasTarget\tUndistCenterX\tUndistCenterY\tUndistWidth\tUndistHeight\t"
        "UndistAngle\tX_m\tY_m\tZ_m\tNX\tNY\tNZ\n";
  gt << "Filename\tHasTarget\tTargetCenterX\tTargetCenterY\tTargetWidth\tTargetHeight\tTargetAngle"
        "\n";
  dc << "Filename\tHasTarget\tDeckCenterX\tDeckCenterY\tBorderCut\tOccluded\tThinPattern\t"
        "Distance\tH00\tH01\tH02\tH10\tH11\tH12\tH20\tH21\tH22\n";
  Synthesizer synth(params);
  SynthFrame f;
  cv::Mat bgr;
  const std::vector<int> jpeg = {cv::IMWRITE_JPEG_QUALITY, params.jpeg_quality};
  int npos = 0, ncut = 0;
  char buf[512];
  for (int i = 0; i < params.frames; ++i) {
    if (!synth.Render(i, &f)) return deck::Status::Error("rendering frame failed");
    char name[32];
    std::snprintf(name, sizeof(name), "frame%04d.jpg", i);
    const std::string path = (fs::path(dir) / name).string();
    cv::cvtColor(f.image, bgr, cv::COLOR_GRAY2BGR);
    bool ok = false;
    try {
      ok = cv::imwrite(path, bgr, jpeg);
    } catch (const cv::Exception&) {
      ok = false;
    }
    if (!ok) return deck::Status::Error("cannot write " + path);
    const FrameTruth& t = f.truth;
    if (!t.has_target) {
      std::snprintf(buf, sizeof(buf), "%s\t0\t0.000\t0.000\t0.000\t0.000\t0.000\n", name);
    } else if (!t.annotated) {
      std::snprintf(buf, sizeof(buf), "%s\t1\t-1.000\t-1.000\t-1.000\t-1.000\t-1.000\n", name);
    } else {
      const auto& a = t.annotation;
      std::snprintf(buf, sizeof(buf), "%s\t1\t%.3f\t%.3f\t%.3f\t%.3f\t%.3f\n", name, a.cx, a.cy,
                    a.width, a.height, a.angle_deg);
    }
    gt << buf;
    if (t.has_target) {
      ++npos;
      if (t.border_cut) ++ncut;
    }
    std::snprintf(buf, sizeof(buf), "%s\t%d\t%.3f\t%.3f\t%d\t%d\t%d\t%.4f", name,
                  t.has_target ? 1 : 0, t.center_valid ? t.center_x_px : -1.0,
                  t.center_valid ? t.center_y_px : -1.0, t.border_cut ? 1 : 0, t.occluded ? 1 : 0,
                  t.thin_pattern ? 1 : 0, t.distance_m);
    dc << buf;
    for (double h : t.H_img_deck) {
      std::snprintf(buf, sizeof(buf), "\t%.9g", h);
      dc << buf;
    }
    dc << '\n';
    if (t.has_target && t.annotated) {
      const deck::AnnotatedEllipse u = deck::ToAnnotation(t.ring_outer_undistorted);
      std::snprintf(buf, sizeof(buf),
                    "%s\t1\t%.4f\t%.4f\t%.4f\t%.4f\t%.4f\t%.6f\t%.6f\t%.6f\t%.7f\t%.7f\t%.7f\n",
                    name, u.cx, u.cy, u.width, u.height, u.angle_deg, t.p_cam_deck_m[0],
                    t.p_cam_deck_m[1], t.p_cam_deck_m[2], t.n_cam_deck[0], t.n_cam_deck[1],
                    t.n_cam_deck[2]);
    } else {
      std::snprintf(buf, sizeof(buf), "%s\t%d\t-1\t-1\t-1\t-1\t-1\t0\t0\t0\t0\t0\t0\n", name,
                    t.has_target ? 1 : 0);
    }
    dp << buf;
  }
  gt.flush();
  dc.flush();
  dp.flush();
  if (!gt) return deck::Status::Error("cannot write " + gt_path);
  if (!dc) return deck::Status::Error("cannot write " + dc_path);
  if (!dp) return deck::Status::Error("cannot write " + dp_path);
  if (positives) *positives = npos;
  if (border_cut) *border_cut = ncut;
  return deck::Status::Ok();
}

}  // namespace deck::synth
