#include "sim/scene_renderer.hpp"

#include <algorithm>
#include <cmath>

#include <opencv2/imgcodecs.hpp>
#include <opencv2/imgproc.hpp>

#include "synth/rng.hpp"

namespace deck::sim::internal {
namespace {

using Vec3 = Eigen::Vector3d;

// HomographyFromPose with Eigen vectors (its public signature takes std::array).
synth::Homography HomographyOf(double fx, double fy, double cx, double cy, const Vec3& r1,
                               const Vec3& r2, const Vec3& t) {
  return synth::HomographyFromPose(fx, fy, cx, cy, {r1[0], r1[1], r1[2]}, {r2[0], r2[1], r2[2]},
                                   {t[0], t[1], t[2]});
}

// World point -> camera frame.
Vec3 ToCam(const Pose& T_w_cam, const Vec3& p_w) { return T_w_cam.InverseTimes(p_w); }

// Pixel (corner convention of CameraIntrinsics shifted to OpenCV's pixel centres).
cv::Point2d Project(const CameraIntrinsics& K, const Vec3& p_c) {
  return {K.fx * p_c[0] / p_c[2] + K.cx - 0.5, K.fy * p_c[1] / p_c[2] + K.cy - 0.5};
}

// Clips a polygon (camera frame) to z >= z_min (Sutherland-Hodgman, one plane).
void ClipNear(const std::vector<Vec3>& in, double z_min, std::vector<Vec3>* out) {
  out->clear();
  const size_t n = in.size();
  for (size_t i = 0; i < n; ++i) {
    const Vec3& a = in[i];
    const Vec3& b = in[(i + 1) % n];
    const bool ain = a[2] >= z_min, bin = b[2] >= z_min;
    if (ain) out->push_back(a);
    if (ain != bin) {
      const double t = (z_min - a[2]) / (b[2] - a[2]);
      out->emplace_back(a[0] + t * (b[0] - a[0]), a[1] + t * (b[1] - a[1]), z_min);
    }
  }
}

void FillPolygonCam(const CameraIntrinsics& K, const std::vector<Vec3>& poly_c, double level,
                    cv::Mat* img) {
  std::vector<Vec3> clipped;
  ClipNear(poly_c, 0.02, &clipped);
  if (clipped.size() < 3) return;
  constexpr int kShift = 4;
  std::vector<cv::Point> pts;
  pts.reserve(clipped.size());
  for (const Vec3& p : clipped) {
    cv::Point2d q = Project(K, p);
    // Keep coordinates in a safe range for the integer rasteriser.
    q.x = std::clamp(q.x, -1e5, 1e5);
    q.y = std::clamp(q.y, -1e5, 1e5);
    pts.emplace_back(cvRound(q.x * (1 << kShift)), cvRound(q.y * (1 << kShift)));
  }
  cv::fillConvexPoly(*img, pts, cv::Scalar(level), cv::LINE_AA, kShift);
}

cv::Mat MakeGroundTexture(const SceneConfig& c, std::uint64_t seed) {
  synth::internal::Rng rng(seed);
  const double res = c.texture_m_per_px;
  const int cols = static_cast<int>(std::ceil((c.ground_x_max_m - c.ground_x_min_m) / res));
  const int rows = static_cast<int>(std::ceil(2.0 * c.ground_half_width_m / res));
  cv::RNG cvrng(seed ^ 0x5DEECE66DULL);
  // Grass / dirt: coarse blotches plus fine grain.
  cv::Mat coarse(rows / 32 + 2, cols / 32 + 2, CV_32F);
  cvrng.fill(coarse, cv::RNG::NORMAL, 0.0, 18.0);
  cv::Mat tex;
  cv::resize(coarse, tex, cv::Size(cols, rows), 0, 0, cv::INTER_CUBIC);
  cv::Mat fine(rows, cols, CV_32F);
  cvrng.fill(fine, cv::RNG::NORMAL, 0.0, 10.0);
  cv::GaussianBlur(fine, fine, cv::Size(3, 3), 0.8);
  tex += fine;
  tex += rng.Uniform(95.0, 135.0);
  // The road: asphalt band with white edge lines, following the centreline.
  std::vector<cv::Point> centre;
  const double k = c.road_curvature_1_m;
  for (double s = c.ground_x_min_m; s <= c.ground_x_max_m; s += 1.0) {
    double x = s, y = 0.0;
    if (std::abs(k) > 1e-9) {
      x = std::sin(k * s) / k;
      y = (1.0 - std::cos(k * s)) / k;
    }
    centre.emplace_back(cvRound((x - c.ground_x_min_m) / res * 16.0),
                        cvRound((y + c.ground_half_width_m) / res * 16.0));
  }
  const double asphalt = rng.Uniform(55.0, 85.0);
  const int line_px = std::max(1, static_cast<int>(0.12 / res));
  cv::Mat road_mask(rows, cols, CV_8U, cv::Scalar(0));
  cv::polylines(road_mask, centre, false, cv::Scalar(255),
                static_cast<int>((c.road_width_m + 0.3) / res), cv::LINE_8, 4);
  cv::Mat road_inner(rows, cols, CV_8U, cv::Scalar(0));
  cv::polylines(road_inner, centre, false, cv::Scalar(255),
                static_cast<int>((c.road_width_m + 0.3) / res) - 2 * line_px, cv::LINE_8, 4);
  cv::Mat asphalt_tex(rows, cols, CV_32F);
  cvrng.fill(asphalt_tex, cv::RNG::NORMAL, asphalt, 6.0);
  asphalt_tex.copyTo(tex, road_inner);
  cv::Mat lines = road_mask & ~road_inner;
  tex.setTo(cv::Scalar(rng.Uniform(170.0, 215.0)), lines);
  // Clutter: dark and light patches (oil stains, gravel, bushes).
  for (int i = 0; i < 400; ++i) {
    const cv::Point p(rng.Int(0, cols - 1), rng.Int(0, rows - 1));
    const int r = rng.Int(3, 25);
    cv::circle(tex, p, r, cv::Scalar(rng.Uniform(40.0, 170.0)), -1, cv::LINE_AA);
  }
  cv::GaussianBlur(tex, tex, cv::Size(3, 3), 0.7);
  cv::Mat out;
  tex.convertTo(out, CV_8U);
  return out;
}

}  // namespace

SceneRenderer::SceneRenderer(const SceneConfig& config, std::uint64_t seed)
    : c_(config), seed_(seed), rng_(seed * 2654435761ULL + 1ULL) {
  texture_ = MakeGroundTexture(c_, seed);
  const int w = c_.K.width, h = c_.K.height;
  Kc_ = c_.K;
  lens_ = c_.lens.K.width > 0 && c_.lens.HasDistortion();
  if (lens_) BuildLensMap();
  noise_.create(2 * h, 2 * w, CV_32F);
  rng_.fill(noise_, cv::RNG::NORMAL, 0.0, 1.0);
  vignette_.create(h, w, CV_32F);
  const double r2max = 0.25 * (static_cast<double>(w) * w + static_cast<double>(h) * h);
  for (int y = 0; y < h; ++y) {
    float* row = vignette_.ptr<float>(y);
    for (int x = 0; x < w; ++x) {
      const double dx = x - 0.5 * w, dy = y - 0.5 * h;
      row[x] = static_cast<float>(1.0 - 0.22 * (dx * dx + dy * dy) / r2max);
    }
  }
}

void SceneRenderer::BuildLensMap() {
  // Frame px (OpenCV centres) -> undistorted px, once; the canvas holds their bounding box
  // (at most one frame size of margin each side: a wide fisheye's far periphery takes the
  // canvas's border pixels). Where the model has no inverse the canvas's corner is used.
  const CameraModel& cam = c_.lens;
  const int w = c_.K.width, h = c_.K.height;
  map_x_.create(h, w, CV_32F);
  map_y_.create(h, w, CV_32F);
  double u0 = 0, u1 = w - 1, v0 = 0, v1 = h - 1;
  for (int y = 0; y < h; ++y)
    for (int x = 0; x < w; ++x) {
      double uu, vu;
      if (!cam.UndistortPixel(x, y, &uu, &vu) || !std::isfinite(uu) || !std::isfinite(vu)) {
        uu = -1e6;
        vu = -1e6;
      } else {
        u0 = std::min(u0, uu), u1 = std::max(u1, uu), v0 = std::min(v0, vu), v1 = std::max(v1, vu);
      }
      map_x_.at<float>(y, x) = static_cast<float>(uu);
      map_y_.at<float>(y, x) = static_cast<float>(vu);
    }
  const int px0 = std::min(w, static_cast<int>(std::ceil(-u0)) + 2);
  const int px1 = std::min(w, static_cast<int>(std::ceil(u1 - (w - 1))) + 2);
  const int py0 = std::min(h, static_cast<int>(std::ceil(-v0)) + 2);
  const int py1 = std::min(h, static_cast<int>(std::ceil(v1 - (h - 1))) + 2);
  Kc_.cx += px0;
  Kc_.cy += py0;
  Kc_.width = w + px0 + px1;
  Kc_.height = h + py0 + py1;
  map_x_ += cv::Scalar(px0);
  map_y_ += cv::Scalar(py0);
}

void SceneRenderer::DrawTruck(const SceneState& s, cv::Mat* img) {
  const double L = 0.5 * c_.truck_length_m, W = 0.5 * c_.truck_width_m, H = c_.truck_height_m;
  // Camera centre in the truck frame (for back-face culling).
  const Vec3 cam_t = s.T_w_truck.InverseTimes(s.T_w_cam.t);
  struct Face {
    Vec3 n;
    std::array<Vec3, 4> v;
    double level;
  };
  const std::array<Face, 5> faces{{
      {Vec3(0, 0, -1), {Vec3(-L, -W, 0), Vec3(L, -W, 0), Vec3(L, W, 0), Vec3(-L, W, 0)}, 125.0},
      {Vec3(1, 0, 0), {Vec3(L, -W, 0), Vec3(L, W, 0), Vec3(L, W, H), Vec3(L, -W, H)}, 100.0},
      {Vec3(-1, 0, 0), {Vec3(-L, -W, 0), Vec3(-L, W, 0), Vec3(-L, W, H), Vec3(-L, -W, H)}, 60.0},
      {Vec3(0, 1, 0), {Vec3(-L, W, 0), Vec3(L, W, 0), Vec3(L, W, H), Vec3(-L, W, H)}, 85.0},
      {Vec3(0, -1, 0), {Vec3(-L, -W, 0), Vec3(L, -W, 0), Vec3(L, -W, H), Vec3(-L, -W, H)}, 75.0},
  }};  // roof, front, back, right, left
  std::vector<Vec3> poly;
  for (const Face& f : faces) {
    const Vec3 d = cam_t - f.v[0];
    if (d.dot(f.n) <= 0.0) continue;
    poly.clear();
    for (const Vec3& v : f.v) poly.push_back(ToCam(s.T_w_cam, s.T_w_truck * v));
    FillPolygonCam(Kc_, poly, f.level, img);
  }
}

void SceneRenderer::DrawShadow(const SceneState& s) {
  shadow_mask_.create(Kc_.height, Kc_.width, CV_8U);
  shadow_mask_.setTo(cv::Scalar(0));
  const Vec3& sun = c_.sun_dir_w;
  if (!(sun[2] < -0.05)) return;
  // Hit of the sun ray through the UAV on the roof plane, else on the ground.
  auto hit = [&](double z0) {
    const double lam = (s.uav_w[2] - z0) / sun[2];
    return Vec3{s.uav_w[0] - lam * sun[0], s.uav_w[1] - lam * sun[1], z0};
  };
  Vec3 h = hit(-c_.truck_height_m);
  const Vec3 h_t = s.T_w_truck.InverseTimes(h);
  const bool on_roof = s.uav_w[2] < -c_.truck_height_m &&
                       std::abs(h_t[0]) <= 0.5 * c_.truck_length_m &&
                       std::abs(h_t[1]) <= 0.5 * c_.truck_width_m;
  if (!on_roof) h = hit(0.0);
  const double cy = std::cos(s.uav_yaw_rad), sy = std::sin(s.uav_yaw_rad);
  std::vector<Vec3> poly;
  auto disc = [&](double ox, double oy, double r) {
    poly.clear();
    for (int i = 0; i < 14; ++i) {
      const double a = 2.0 * M_PI * i / 14.0;
      const double bx = ox + r * std::cos(a), by = oy + r * std::sin(a);
      const Vec3 p_w(h[0] + cy * bx - sy * by, h[1] + sy * bx + cy * by, h[2]);
      poly.push_back(ToCam(s.T_w_cam, p_w));
    }
    FillPolygonCam(Kc_, poly, 255.0, &shadow_mask_);
  };
  disc(0.0, 0.0, 0.16);
  for (int i = 0; i < 4; ++i) {
    const double a = M_PI / 4 + i * M_PI / 2;
    disc(0.33 * std::cos(a), 0.33 * std::sin(a), 0.2);
    disc(0.17 * std::cos(a), 0.17 * std::sin(a), 0.05);
  }
}

void SceneRenderer::Render(const SceneState& s, cv::Mat* out) {
  const CameraIntrinsics& Kf = c_.K;  // the frame
  const CameraIntrinsics& K = Kc_;    // the pinhole canvas (the frame without a lens)
  const cv::Size size(K.width, K.height);
  // --- ground: homography from texture pixels to image pixels ---
  const Eigen::Matrix3d& R = s.T_w_cam.R;  // camera -> world
  const Vec3 r1 = R.transpose() * Vec3(1, 0, 0), r2 = R.transpose() * Vec3(0, 1, 0);
  const Vec3 t = R.transpose() * (-s.T_w_cam.t);
  const synth::Homography Hg = HomographyOf(K.fx, K.fy, K.cx - 0.5, K.cy - 0.5, r1, r2, t);
  const double res = c_.texture_m_per_px;
  cv::Matx33d H_img_ground(Hg[0], Hg[1], Hg[2], Hg[3], Hg[4], Hg[5], Hg[6], Hg[7], Hg[8]);
  cv::Matx33d A(res, 0, c_.ground_x_min_m, 0, res, -c_.ground_half_width_m, 0, 0, 1);
  cv::warpPerspective(texture_, frame_, cv::Mat(H_img_ground * A), size, cv::INTER_LINEAR,
                      cv::BORDER_REFLECT);
  // Sky above the horizon: the world z (down) of the ray through pixel (u, v) is
  // dz = R20 x + R21 y + R22 with x, y its normalised coordinates; sky where dz < 0 (haze
  // band up to 0.03). Without camera roll (R20 = 0) one test per row.
  for (int v = 0; v < K.height; ++v) {
    const double y = (v + 0.5 - K.cy) / K.fy;
    if (R(2, 0) == 0.0) {
      const double dz = R(2, 0) * 0.0 + R(2, 1) * y + R(2, 2);
      if (dz < 0.03) frame_.row(v).setTo(cv::Scalar(dz < 0.0 ? 205 : 160));
      continue;
    }
    unsigned char* row = frame_.ptr<unsigned char>(v);
    for (int u = 0; u < K.width; ++u) {
      const double x = (u + 0.5 - K.cx) / K.fx;
      const double dz = R(2, 0) * x + R(2, 1) * y + R(2, 2);
      if (dz < 0.03) row[u] = dz < 0.0 ? 205 : 160;
    }
  }
  // --- truck, deck ---
  DrawTruck(s, &frame_);
  {
    const Vec3 deck_w = s.T_w_truck * Vec3(c_.deck_x_in_truck_m, 0.0, 0.0);
    const Vec3 td = ToCam(s.T_w_cam, deck_w);
    const Vec3 dx = R.transpose() * (s.T_w_truck.R * Vec3(1, 0, 0));
    const Vec3 dy = R.transpose() * (s.T_w_truck.R * Vec3(0, 1, 0));
    const synth::Homography Hd = HomographyOf(K.fx, K.fy, K.cx - 0.5, K.cy - 0.5, dx, dy, td);
    synth::DeckShading shading;
    shading.supersample = c_.deck_supersample;
    if (!synth::RenderDeck(c_.deck, Hd, shading, &frame_, &coverage_)) {
      coverage_.create(size, CV_8U);
      coverage_.setTo(cv::Scalar(0));
    }
  }
  // --- through the lens: the canvas remapped into the frame ---
  cv::Mat* img = &frame_;
  cv::Mat* cov = &coverage_;
  if (lens_) {
    cv::remap(frame_, canvas_, map_x_, map_y_, cv::INTER_LINEAR, cv::BORDER_REPLICATE);
    cv::remap(coverage_, canvas_cov_, map_x_, map_y_, cv::INTER_LINEAR, cv::BORDER_CONSTANT);
    img = &canvas_;
    cov = &canvas_cov_;
  }
  // --- motion blur along the image motion during the exposure ---
  std::array<double, 2> blur = s.blur_px;
  double blur_len = std::hypot(blur[0], blur[1]);
  constexpr double kMaxBlurPx = 10.0;  // keeps filter2D in its direct (non-DFT) regime
  if (blur_len > kMaxBlurPx) {
    blur[0] *= kMaxBlurPx / blur_len;
    blur[1] *= kMaxBlurPx / blur_len;
    blur_len = kMaxBlurPx;
  }
  if (blur_len >= 1.0) {
    const int half = static_cast<int>(std::ceil(0.5 * blur_len));
    const int ks = 2 * half + 1;
    cv::Mat k8(ks, ks, CV_8U, cv::Scalar(0));
    constexpr int kShift = 4;
    const double c0 = half;
    cv::line(k8, cv::Point(cvRound((c0 - 0.5 * blur[0]) * 16), cvRound((c0 - 0.5 * blur[1]) * 16)),
             cv::Point(cvRound((c0 + 0.5 * blur[0]) * 16), cvRound((c0 + 0.5 * blur[1]) * 16)),
             cv::Scalar(255), 1, cv::LINE_AA, kShift);
    k8.convertTo(kernel_, CV_32F);
    const double sum = cv::sum(kernel_)[0];
    if (sum > 0) {
      kernel_ /= sum;
      cv::filter2D(*img, *img, -1, kernel_, cv::Point(-1, -1), 0, cv::BORDER_REPLICATE);
    }
  }
  // --- light: gain, vignetting, shadow, glare, noise ---
  img->convertTo(lit_, CV_32F, s.illumination);
  lit_ = lit_.mul(vignette_);
  if (c_.shadow) {
    DrawShadow(s);
    cv::Mat* mask = &shadow_mask_;
    if (lens_) {
      cv::remap(shadow_mask_, canvas_shadow_, map_x_, map_y_, cv::INTER_LINEAR,
                cv::BORDER_CONSTANT);
      mask = &canvas_shadow_;
    }
    cv::Mat sh;
    mask->convertTo(sh, CV_32F, -0.5 / 255.0, 1.0);
    lit_ = lit_.mul(sh);
  }
  if (s.glare_level > 0.0) {
    const Vec3& sun = c_.sun_dir_w;
    const Vec3 m_c = R.transpose() * Vec3(sun[0], sun[1], -sun[2]);  // mirror image of the sun
    if (m_c[2] > 0.05) {
      cv::Point2d g = Project(K, m_c);
      if (lens_) {  // canvas px -> undistorted px -> frame px
        g.x -= K.cx - Kf.cx;
        g.y -= K.cy - Kf.cy;
        c_.lens.DistortPixel(g.x, g.y, &g.x, &g.y);
      }
      const double sigma = 30.0;
      const int x0 = std::max(0, static_cast<int>(g.x - 3 * sigma));
      const int x1 = std::min(Kf.width, static_cast<int>(g.x + 3 * sigma));
      const int y0 = std::max(0, static_cast<int>(g.y - 3 * sigma));
      const int y1 = std::min(Kf.height, static_cast<int>(g.y + 3 * sigma));
      for (int y = y0; y < y1; ++y) {
        float* row = lit_.ptr<float>(y);
        const unsigned char* cv_row = cov->ptr<unsigned char>(y);
        for (int x = x0; x < x1; ++x) {
          const double d2 = ((x - g.x) * (x - g.x) + (y - g.y) * (y - g.y)) / (sigma * sigma);
          const double shine = 0.15 + 0.85 * cv_row[x] / 255.0;
          row[x] += static_cast<float>(s.glare_level * shine * std::exp(-0.5 * d2));
        }
      }
    }
  }
  if (s.noise_sigma > 0.0) {
    // Unit-variance noise drawn once; each frame takes a random window of it.
    const int ox = static_cast<int>(rng_.uniform(0, noise_.cols - Kf.width + 1));
    const int oy = static_cast<int>(rng_.uniform(0, noise_.rows - Kf.height + 1));
    cv::scaleAdd(noise_(cv::Rect(ox, oy, Kf.width, Kf.height)), s.noise_sigma, lit_, lit_);
  }
  lit_.convertTo(*out, CV_8U);
  if (c_.jpeg_quality > 0) {
    cv::imencode(".jpg", *out, jpeg_, {cv::IMWRITE_JPEG_QUALITY, c_.jpeg_quality});
    cv::imdecode(jpeg_, cv::IMREAD_GRAYSCALE, out);
  }
  ++frame_index_;
}

}  // namespace deck::sim::internal
