// General ellipse detector: chains the edge, arc, grouping, fitting and validation stages.
#include "deck/ellipses/ellipse_detector.hpp"

#include <algorithm>
#include <chrono>
#include <cmath>

#include "deck/core/status.hpp"
#include "internal/edge_refit.hpp"
#include "internal/lens.hpp"

namespace deck {
namespace {
constexpr double kPi = 3.14159265358979323846;
constexpr int kSectors = 16;

double MsSince(std::chrono::steady_clock::time_point t0) {
  return std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - t0).count();
}

double Perimeter(const Ellipse& e) {
  const double a = e.a, b = e.b;
  return kPi * (3 * (a + b) - std::sqrt((3 * a + b) * (a + 3 * b)));
}

bool Duplicate(const Ellipse& x, const Ellipse& y, double centre_factor, double axis_tol) {
  const double bmin = std::min(x.b, y.b);
  const double dx = x.cx - y.cx, dy = x.cy - y.cy;
  if (dx * dx + dy * dy > (centre_factor * bmin) * (centre_factor * bmin)) return false;
  if (std::abs(x.a - y.a) > axis_tol * std::max(x.a, y.a)) return false;
  if (std::abs(x.b - y.b) > axis_tol * std::max(x.b, y.b)) return false;
  return true;
}
}  // namespace

bool ValidationParams::IsValid(std::string* why) const {
  auto fail = [why](const char* m) {
    if (why) *why = m;
    return false;
  };
  if (!(sample_spacing_px >= 0.5 && sample_spacing_px <= 10))
    return fail("ValidationParams.sample_spacing_px must be in [0.5, 10]");
  if (!(refine_spacing_px >= 0.5 && refine_spacing_px <= 10))
    return fail("ValidationParams.refine_spacing_px must be in [0.5, 10]");
  if (!(search_px >= 0 && search_px <= 5))
    return fail("ValidationParams.search_px must be in [0, 5]");
  if (!(max_gradient_angle_rad > 0 && max_gradient_angle_rad <= kPi / 2))
    return fail("ValidationParams.max_gradient_angle_rad must be in (0, pi/2]");
  if (!(min_support > 0 && min_support <= 1))
    return fail("ValidationParams.min_support must be in (0, 1]");
  if (!(min_visible_fraction > 0 && min_visible_fraction <= 1))
    return fail("ValidationParams.min_visible_fraction must be in (0, 1]");
  if (!(min_coverage >= 0 && min_coverage <= 1))
    return fail("ValidationParams.min_coverage must be in [0, 1]");
  if (!(refine_iterations >= 0 && refine_iterations <= 5))
    return fail("ValidationParams.refine_iterations must be in [0, 5]");
  if (!(merge_centre_factor >= 0)) return fail("ValidationParams.merge_centre_factor must be >= 0");
  if (!(merge_axis_tolerance >= 0))
    return fail("ValidationParams.merge_axis_tolerance must be >= 0");
  return true;
}

bool EllipseDetectorParams::IsValid(std::string* why) const {
  if (!edges.IsValid(why) || !arcs.IsValid(why) || !grouping.IsValid(why) || !fit.IsValid(why) ||
      !validation.IsValid(why))
    return false;
  auto fail = [why](const char* m) {
    if (why) *why = m;
    return false;
  };
  if (!(min_semi_minor_px >= 1))
    return fail("EllipseDetectorParams.min_semi_minor_px must be >= 1");
  if (!(max_semi_major_px > min_semi_minor_px))
    return fail("EllipseDetectorParams.max_semi_major_px must be > min_semi_minor_px");
  if (!(polarity == kAnyPolarity || polarity == kDarkInside || polarity == kBrightInside))
    return fail(
        "EllipseDetectorParams.polarity must be kAnyPolarity, kDarkInside or kBrightInside");
  if (!(max_results >= 1)) return fail("EllipseDetectorParams.max_results must be >= 1");
  if (!(downscale == 1 || downscale == 2))
    return fail("EllipseDetectorParams.downscale must be 1 or 2");
  if (!(refine_search_px >= 1 && refine_search_px <= 8))
    return fail("EllipseDetectorParams.refine_search_px must be in [1, 8]");
  return true;
}

struct EllipseDetector::Impl {
  EllipseDetectorParams params;
  EdgeExtractor edges;
  ArcExtractor arcs;
  ArcGrouper grouper;
  std::vector<Point2f> fit_pts;
  std::vector<Point2f> support_pts;
  std::vector<Ellipse> seen;
  std::vector<ScoredEllipse> found;
  std::vector<ScoredEllipse> results;
  std::vector<std::uint8_t> half;  // reduced ROI when downscale == 2
  std::vector<Point2f> refine_pts;
  double scale = 1.0, off_x = 0.0, off_y = 0.0;  // full = off + scale * edge coordinates
  const UndistortMap* lens = nullptr;            // distortion hook (internal/lens.hpp)
  double lens_scale = 1.0, lens_off_x = 0.0, lens_off_y = 0.0;  // frame = off + scale * input
  // Edge coordinates -> the lens's frame px.
  internal::StageFrame LensFrame() const {
    return {lens_scale * scale, lens_off_x + lens_scale * off_x, lens_off_y + lens_scale * off_y};
  }
  std::vector<EdgePoint> lens_pts;  // undistorted edge points
  std::vector<EdgeChain> lens_chains;
  const std::vector<EdgePoint>* pts = nullptr;  // what the arc stage sees

  explicit Impl(const EllipseDetectorParams& p)
      : params(p), edges(p.edges), arcs(p.arcs), grouper(p.grouping) {
    fit_pts.reserve(4096);
    support_pts.reserve(8192);
    seen.reserve(static_cast<size_t>(p.grouping.max_groups));
    found.reserve(static_cast<size_t>(p.grouping.max_groups));
    results.reserve(static_cast<size_t>(p.max_results));
    refine_pts.reserve(2048);
  }

  Ellipse ToFull(const Ellipse& e) const {
    return {off_x + scale * e.cx, off_y + scale * e.cy, scale * e.a, scale * e.b, e.theta_rad};
  }
  Ellipse ToEdge(const Ellipse& e) const {
    return {(e.cx - off_x) / scale, (e.cy - off_y) / scale, e.a / scale, e.b / scale, e.theta_rad};
  }

  // 2x2 average of the ROI into `half`; returns its view.
  ImageView Downsample(const ImageView& image, const RectI& roi) {
    const int w2 = roi.width / 2, h2 = roi.height / 2;
    half.resize(static_cast<size_t>(w2) * h2);
    for (int y = 0; y < h2; ++y) {
      const std::uint8_t* r0 = image.row(roi.y + 2 * y) + roi.x;
      const std::uint8_t* r1 = r0 + image.stride_bytes;
      std::uint8_t* o = half.data() + static_cast<size_t>(y) * w2;
      for (int x = 0; x < w2; ++x)
        o[x] = static_cast<std::uint8_t>(
            (r0[2 * x] + r0[2 * x + 1] + r1[2 * x] + r1[2 * x + 1] + 2) >> 2);
    }
    return ImageView(half.data(), w2, h2, w2);
  }

  // Full-resolution refit (internal/edge_refit): the strongest step of the expected polarity
  // along the normals, sub-pixel, then a direct fit.
  Ellipse RefineFull(const ImageView& im, const RectI& roi, const Ellipse& e0, int polarity) {
    internal::EdgeRefitParams rp;
    rp.search_px = params.refine_search_px;
    rp.min_points = params.fit.min_points;
    rp.polarity = polarity == kBrightInside ? -1 : 1;
    return internal::RefitOnEdges(im, roi, e0, rp, &refine_pts);
  }

  bool ShapeOk(const Ellipse& e) const {
    return e.IsValid() && e.b * scale >= params.min_semi_minor_px &&
           e.a * scale <= params.max_semi_major_px && e.b >= params.fit.min_axis_ratio * e.a;
  }

  // Support of e with the given polarity (kDarkInside: gradient along the outward normal).
  // When collect is set, pushes the sub-pixel position of every supporting edge pixel.
  ScoredEllipse Validate(const Ellipse& e, int polarity, double spacing,
                         std::vector<Point2f>* collect) const {
    ScoredEllipse r;
    r.ellipse = e;
    r.polarity = polarity;
    const RectI& roi = edges.roi();
    if (roi.width <= 0) return r;
    const double per = Perimeter(e);
    const int n = std::max(24, std::min(2048, static_cast<int>(per / spacing)));
    const double c = std::cos(e.theta_rad), s = std::sin(e.theta_rad);
    const double cos_max = std::cos(params.validation.max_gradient_angle_rad);
    const double xmin = roi.x + 2, ymin = roi.y + 2, xmax = roi.x + roi.width - 3,
                 ymax = roi.y + roi.height - 3;
    const int steps = static_cast<int>(std::floor(params.validation.search_px));
    int visible = 0, inliers = 0;
    int sector_vis[kSectors] = {0}, sector_in[kSectors] = {0};
    const double dt = 2 * kPi / n;
    const double cdt = std::cos(dt), sdt = std::sin(dt);
    double ct = 1.0, st = 0.0;  // cos t, sin t by rotation
    for (int k = 0; k < n; ++k) {
      if (k > 0) {
        const double nc = ct * cdt - st * sdt;
        st = st * cdt + ct * sdt;
        ct = nc;
      }
      const double u = e.a * ct, v = e.b * st;
      const double px = e.cx + c * u - s * v, py = e.cy + s * u + c * v;
      if (px < xmin || px > xmax || py < ymin || py > ymax) continue;
      ++visible;
      const int sec = k * kSectors / n;
      ++sector_vis[sec];
      // Outward normal: gradient of the implicit function.
      const double gu = ct / e.a, gv = st / e.b;
      double nx = c * gu - s * gv, ny = s * gu + c * gv;
      const double nl = std::sqrt(nx * nx + ny * ny);
      nx /= nl;
      ny /= nl;
      bool hit = false;
      for (int j = 0; j <= 2 * steps && !hit; ++j) {
        const int d = (j + 1) / 2 * ((j & 1) ? 1 : -1);  // 0, +1, -1, +2, -2
        const int qx = static_cast<int>(std::floor(px + d * nx + 0.5));
        const int qy = static_cast<int>(std::floor(py + d * ny + 0.5));
        if (!edges.IsEdge(qx, qy)) continue;
        float gx, gy;
        edges.Gradient(qx, qy, &gx, &gy);
        const double gl = std::sqrt(static_cast<double>(gx) * gx + static_cast<double>(gy) * gy);
        if (gl <= 0) continue;
        double cosang = (gx * nx + gy * ny) / gl;
        if (polarity == kBrightInside) cosang = -cosang;
        if (polarity == kAnyPolarity) cosang = std::abs(cosang);
        if (cosang < cos_max) continue;
        hit = true;
        if (collect) {
          Point2f p;
          edges.SubPixel(qx, qy, &p.x, &p.y);
          collect->push_back(p);
        }
      }
      if (hit) {
        ++inliers;
        ++sector_in[sec];
      }
    }
    int secv = 0, seci = 0;
    for (int q = 0; q < kSectors; ++q) {
      if (sector_vis[q] > 0) ++secv;
      if (sector_in[q] > 0) ++seci;
    }
    r.visible_fraction = static_cast<double>(visible) / n;
    r.support = visible > 0 ? static_cast<double>(inliers) / visible : 0.0;
    r.coverage = secv > 0 ? static_cast<double>(seci) / secv : 0.0;
    r.score = r.support * std::sqrt(r.coverage);
    r.points = inliers;
    return r;
  }

  bool Passes(const ScoredEllipse& r) const {
    const ValidationParams& v = params.validation;
    return r.visible_fraction >= v.min_visible_fraction && r.support >= v.min_support &&
           r.coverage >= v.min_coverage && r.points >= params.fit.min_points;
  }

  void AddArcPoints(const Arc& a, int max_points) {
    const int n = a.size();
    const int stride = std::max(1, n / max_points);
    for (int i = a.begin; i < a.end; i += stride) fit_pts.push_back({(*pts)[i].x, (*pts)[i].y});
  }

  void Run(const ImageView& image, const RectI& roi, EllipseDetectorStats* st) {
    const auto t0 = std::chrono::steady_clock::now();
    EllipseDetectorStats local;
    EllipseDetectorStats& s = st ? *st : local;
    s = EllipseDetectorStats();
    found.clear();
    results.clear();
    seen.clear();
    if (params.downscale == 2) {
      const int x0 = std::max(0, roi.x), y0 = std::max(0, roi.y);
      const int x1 = std::min(image.width, roi.x + roi.width);
      const int y1 = std::min(image.height, roi.y + roi.height);
      const RectI r{x0, y0, std::max(0, x1 - x0), std::max(0, y1 - y0)};
      const ImageView small = r.width >= 16 && r.height >= 16 ? Downsample(image, r) : ImageView();
      scale = 2.0;
      off_x = x0 + 0.5;
      off_y = y0 + 0.5;
      edges.Extract(small, RectI{0, 0, small.width, small.height}, &s.edges);
    } else {
      scale = 1.0;
      off_x = off_y = 0.0;
      edges.Extract(image, roi, &s.edges);
    }
    pts = &edges.points();
    const std::vector<EdgeChain>* chains = &edges.chains();
    if (lens) {  // the distortion hook: arcs see undistorted edge points
      internal::UndistortEdgePoints(*lens, LensFrame(), edges.points(), edges.chains(), &lens_pts,
                                    &lens_chains);
      pts = &lens_pts;
      chains = &lens_chains;
    }
    arcs.Extract(*pts, *chains, &s.arcs);
    grouper.Group(arcs.arcs(), params.polarity, &s.grouping);

    double fit_ms = 0, val_ms = 0;
    const ValidationParams& vp = params.validation;
    for (const ArcGroup& g : grouper.groups()) {
      auto tf = std::chrono::steady_clock::now();
      fit_pts.clear();
      for (int k = 0; k < g.count; ++k) AddArcPoints(arcs.arcs()[g.arc[k]], 96);
      Ellipse e;
      const bool ok = static_cast<int>(fit_pts.size()) >= params.fit.min_points &&
                      FitEllipse(fit_pts.data(), static_cast<int>(fit_pts.size()), &e) &&
                      ShapeOk(e) &&
                      RmsResidual(e, fit_pts.data(), static_cast<int>(fit_pts.size())) <=
                          params.fit.max_rms_residual_px &&
                      (!lens || internal::ToFrameEllipse(lens->camera(), lens->max_radius2(),
                                                         LensFrame(), Ellipse(e), &e));
      bool dup = false;
      if (ok) {
        for (const Ellipse& q : seen)
          if (Duplicate(e, q, vp.merge_centre_factor, vp.merge_axis_tolerance)) {
            dup = true;
            break;
          }
        if (!dup) seen.push_back(e);
      }
      fit_ms += MsSince(tf);
      if (!ok || dup) continue;
      ++s.candidates;
      auto tv = std::chrono::steady_clock::now();
      const int pol = g.count > 0 ? arcs.arcs()[g.arc[0]].polarity : params.polarity;
      ScoredEllipse r = Validate(e, pol, vp.sample_spacing_px, nullptr);
      if (Passes(r)) {
        for (int it = 0; it < vp.refine_iterations; ++it) {
          support_pts.clear();
          Validate(r.ellipse, pol, vp.refine_spacing_px, &support_pts);
          Ellipse e2;
          if (static_cast<int>(support_pts.size()) < params.fit.min_points ||
              !FitEllipse(support_pts.data(), static_cast<int>(support_pts.size()), &e2) ||
              !ShapeOk(e2))
            break;
          ScoredEllipse r2 = Validate(e2, pol, vp.sample_spacing_px, nullptr);
          if (!Passes(r2) || r2.score < r.score - 0.05) break;
          r = r2;
        }
        found.push_back(r);
      }
      val_ms += MsSince(tv);
    }
    // Best first, then merge duplicates.
    auto tv = std::chrono::steady_clock::now();
    std::sort(found.begin(), found.end(), [](const ScoredEllipse& x, const ScoredEllipse& y) {
      if (x.score != y.score) return x.score > y.score;
      if (x.ellipse.cx != y.ellipse.cx) return x.ellipse.cx < y.ellipse.cx;
      return x.ellipse.cy < y.ellipse.cy;
    });
    for (const ScoredEllipse& r : found) {
      bool dup = false;
      for (const ScoredEllipse& q : results)
        if (Duplicate(r.ellipse, q.ellipse, vp.merge_centre_factor, vp.merge_axis_tolerance)) {
          dup = true;
          break;
        }
      if (dup) continue;
      results.push_back(r);
      if (static_cast<int>(results.size()) >= params.max_results) break;
    }
    // Back to full-image px, then the full-resolution refit.
    const RectI froi{std::max(0, roi.x), std::max(0, roi.y),
                     std::min(image.width, roi.x + roi.width) - std::max(0, roi.x),
                     std::min(image.height, roi.y + roi.height) - std::max(0, roi.y)};
    for (ScoredEllipse& r : results) {
      r.ellipse = ToFull(r.ellipse);
      if (params.full_res_refine && froi.width > 8 && froi.height > 8)
        r.ellipse = RefineFull(image, froi, r.ellipse, r.polarity).Canonical();
    }
    val_ms += MsSince(tv);
    s.fitting_ms = fit_ms;
    s.validation_ms = val_ms;
    s.validated = static_cast<int>(results.size());
    s.total_ms = MsSince(t0);
  }
};

EllipseDetector::EllipseDetector(const EllipseDetectorParams& params) {
  std::string why;
  DECK_ENSURE(params.IsValid(&why), why.c_str());
  impl_.reset(new Impl(params));
}
EllipseDetector::~EllipseDetector() = default;
EllipseDetector::EllipseDetector(EllipseDetector&&) noexcept = default;
EllipseDetector& EllipseDetector::operator=(EllipseDetector&&) noexcept = default;

const std::vector<ScoredEllipse>& EllipseDetector::Detect(const ImageView& image, const RectI& roi,
                                                          EllipseDetectorStats* stats) noexcept {
  try {
    // Clipped once here, so that no stage adds unclipped user coordinates.
    impl_->Run(image, ClipToImage(roi, image.width, image.height), stats);
  } catch (...) {  // bad_alloc only; report nothing found
    impl_->results.clear();
  }
  return impl_->results;
}

ScoredEllipse EllipseDetector::Score(const Ellipse& full, int polarity) const noexcept {
  if (!full.IsValid()) return ScoredEllipse();
  const Ellipse e = impl_->ToEdge(full);
  if (polarity == kAnyPolarity) {
    const ScoredEllipse d =
        impl_->Validate(e, kDarkInside, impl_->params.validation.sample_spacing_px, nullptr);
    const ScoredEllipse b =
        impl_->Validate(e, kBrightInside, impl_->params.validation.sample_spacing_px, nullptr);
    ScoredEllipse r = d.score >= b.score ? d : b;
    r.ellipse = full;
    return r;
  }
  ScoredEllipse r =
      impl_->Validate(e, polarity, impl_->params.validation.sample_spacing_px, nullptr);
  r.ellipse = full;
  return r;
}

void EllipseDetector::SetLens(const UndistortMap* lens, double input_scale, double input_off_x,
                              double input_off_y) noexcept {
  impl_->lens =
      lens != nullptr && !lens->empty() && lens->camera().HasDistortion() ? lens : nullptr;
  impl_->lens_scale = input_scale;
  impl_->lens_off_x = input_off_x;
  impl_->lens_off_y = input_off_y;
}

const EllipseDetectorParams& EllipseDetector::params() const { return impl_->params; }
const EdgeExtractor& EllipseDetector::edges() const { return impl_->edges; }
const ArcExtractor& EllipseDetector::arcs() const { return impl_->arcs; }
const ArcGrouper& EllipseDetector::grouper() const { return impl_->grouper; }

}  // namespace deck
