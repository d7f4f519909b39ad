#include "deck/refine/ellipse_refiner.hpp"

#include <ceres/gradient_checker.h>
#include <ceres/manifold.h>
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <cstdio>
#include <limits>
#include <random>
#include <vector>

#include "deck/synth/synthesizer.hpp"
#include "refine/point_distance_cost.hpp"

namespace deck {
namespace {

constexpr double kPi = 3.14159265358979323846;

// ---- a small exact-truth renderer (until deck::synth is available) -------------------------

struct Frame {
  int width = 0, height = 0;
  std::vector<std::uint8_t> pixels;
  ImageView view() const { return ImageView(pixels.data(), width, height, width); }
};

// Dark elliptical ring (outer ellipse `e`, inner ellipse e scaled by `inner_scale`) on a
// bright background, 8x8 supersampled near the edges (pixel centres at integer coordinates),
// blurred by a [1 2 1]/4 kernel (a mild optical PSF), plus Gaussian noise.
Frame RenderRing(const Ellipse& e, double inner_scale, int width, int height, double noise_sigma,
                 std::uint32_t seed, double dark = 30.0, double bright = 220.0) {
  Frame f;
  f.width = width;
  f.height = height;
  std::vector<double> img(static_cast<std::size_t>(width) * height);
  const double ct = std::cos(e.theta_rad), st = std::sin(e.theta_rad);
  auto r2 = [&](double x, double y, double s) {
    const double dx = x - e.cx, dy = y - e.cy;
    const double u = (ct * dx + st * dy) / (e.a * s), v = (-st * dx + ct * dy) / (e.b * s);
    return u * u + v * v;
  };
  auto in_ring = [&](double x, double y) {
    return r2(x, y, 1.0) <= 1.0 && r2(x, y, inner_scale) > 1.0;
  };
  const double margin_out = 1.0 + 2.0 / e.b;  // normalised-radius margin for "near an edge"
  const double margin_in = 1.0 - 2.0 / e.b;
  for (int y = 0; y < height; ++y) {
    for (int x = 0; x < width; ++x) {
      const double ro = std::sqrt(r2(x, y, 1.0)), ri = std::sqrt(r2(x, y, inner_scale));
      const bool near = (ro > margin_in && ro < margin_out) || (ri > margin_in && ri < margin_out);
      double cover;
      if (!near) {
        cover = in_ring(x, y) ? 1.0 : 0.0;
      } else {
        int hits = 0;
        for (int sy = 0; sy < 8; ++sy)
          for (int sx = 0; sx < 8; ++sx)
            hits += in_ring(x - 0.5 + (sx + 0.5) / 8.0, y - 0.5 + (sy + 0.5) / 8.0) ? 1 : 0;
        cover = hits / 64.0;
      }
      img[static_cast<std::size_t>(y) * width + x] = bright + cover * (dark - bright);
    }
  }
  // Separable [1 2 1]/4 blur, edges clamped.
  std::vector<double> tmp(img.size());
  for (int y = 0; y < height; ++y)
    for (int x = 0; x < width; ++x) {
      const int xm = std::max(x - 1, 0), xp = std::min(x + 1, width - 1);
      const double* r = &img[static_cast<std::size_t>(y) * width];
      tmp[static_cast<std::size_t>(y) * width + x] = 0.25 * (r[xm] + 2 * r[x] + r[xp]);
    }
  std::mt19937 rng(seed);
  std::normal_distribution<double> noise(0.0, noise_sigma);
  f.pixels.resize(img.size());
  for (int y = 0; y < height; ++y)
    for (int x = 0; x < width; ++x) {
      const int ym = std::max(y - 1, 0), yp = std::min(y + 1, height - 1);
      const double v = 0.25 * (tmp[static_cast<std::size_t>(ym) * width + x] +
                               2 * tmp[static_cast<std::size_t>(y) * width + x] +
                               tmp[static_cast<std::size_t>(yp) * width + x]) +
                       noise(rng);
      f.pixels[static_cast<std::size_t>(y) * width + x] =
          static_cast<std::uint8_t>(std::clamp(std::lround(v), 0L, 255L));
    }
  return f;
}

// Perturbs the centre by 1-2 px (random direction), each axis by 3-5% (random sign) and the
// angle by up to 0.05 rad.
Ellipse Perturb(const Ellipse& e, std::mt19937* rng) {
  std::uniform_real_distribution<double> u01(0.0, 1.0);
  const double r = 1.0 + u01(*rng), phi = 2 * kPi * u01(*rng);
  auto sign = [&] { return u01(*rng) < 0.5 ? -1.0 : 1.0; };
  Ellipse p = e;
  p.cx += r * std::cos(phi);
  p.cy += r * std::sin(phi);
  p.a *= 1.0 + sign() * (0.03 + 0.02 * u01(*rng));
  p.b *= 1.0 + sign() * (0.03 + 0.02 * u01(*rng));
  p.theta_rad += 0.05 * (2 * u01(*rng) - 1);
  return p;
}

double CentreError(const Ellipse& e, const Ellipse& truth) {
  return std::hypot(e.cx - truth.cx, e.cy - truth.cy);
}
// Relative axis error: worst of the two semi-axes, both in canonical form.
double AxisError(const Ellipse& e, const Ellipse& truth) {
  const Ellipse a = e.Canonical(), b = truth.Canonical();
  return std::max(std::abs(a.a - b.a) / b.a, std::abs(a.b - b.b) / b.b);
}
double Median(std::vector<double> v) {
  std::sort(v.begin(), v.end());
  const std::size_t n = v.size();
  return n % 2 ? v[n / 2] : 0.5 * (v[n / 2 - 1] + v[n / 2]);
}

std::vector<double> SamplePoints(const Ellipse& e, int n, double t0, double t1, double sigma,
                                 std::mt19937* rng) {
  std::normal_distribution<double> noise(0.0, sigma);
  std::vector<double> xy;
  for (int i = 0; i < n; ++i) {
    const double t = t0 + (t1 - t0) * (i + 0.5) / n;
    const auto p = e.PointAt(t);
    xy.push_back(p[0] + noise(*rng));
    xy.push_back(p[1] + noise(*rng));
  }
  return xy;
}

// ---- params --------------------------------------------------------------------------------

TEST(EllipseRefinerParams, DefaultsValidAndBadFieldsNamed) {
  EllipseRefinerParams p;
  std::string why;
  EXPECT_TRUE(p.IsValid(&why)) << why;
  p.loss_scale_px = 0;
  EXPECT_FALSE(p.IsValid(&why));
  EXPECT_NE(why.find("loss_scale_px"), std::string::npos);
  p = EllipseRefinerParams();
  p.search_band_frac = -0.1;
  EXPECT_FALSE(p.IsValid(&why));
  EXPECT_NE(why.find("search_band_frac"), std::string::npos);
  p = EllipseRefinerParams();
  p.min_points = 3;
  EXPECT_FALSE(p.IsValid(&why));
  EXPECT_NE(why.find("min_points"), std::string::npos);
  p = EllipseRefinerParams();
  p.max_normal_angle_deg = std::numeric_limits<double>::quiet_NaN();
  EXPECT_FALSE(p.IsValid(&why));
  EXPECT_NE(why.find("max_normal_angle_deg"), std::string::npos);
}

TEST(EllipseRefiner, InvalidParamsGiveUnusableNotCrash) {
  EllipseRefinerParams p;
  p.max_iterations = 0;
  EllipseRefiner refiner(p);
  const Ellipse e{100, 100, 50, 30, 0.3};
  std::mt19937 rng(1);
  const auto xy = SamplePoints(e, 50, 0, 2 * kPi, 0.0, &rng);
  Ellipse out;
  RefineSummary s;
  EXPECT_FALSE(refiner.Refine(e, xy.data(), 50, &out, &s));
  EXPECT_FALSE(s.usable);
  EXPECT_NE(s.message.find("max_iterations"), std::string::npos);
}

// ---- distance and Jacobian -----------------------------------------------------------------

TEST(SignedDistance, MatchesDenseSampling) {
  std::mt19937 rng(7);
  std::uniform_real_distribution<double> u(-1, 1);
  for (int trial = 0; trial < 100; ++trial) {
    const Ellipse e{10 * u(rng), 10 * u(rng), 40 + 20 * u(rng), 20 + 5 * u(rng), kPi * u(rng)};
    // Points within 8 px of the ellipse, inside and outside.
    const auto q = e.PointAt(kPi * u(rng));
    const double x = q[0] + 8 * u(rng), y = q[1] + 8 * u(rng);
    double best = 1e300;
    for (int k = 0; k < 100000; ++k) {
      const auto p = e.PointAt(2 * kPi * k / 100000.0);
      best = std::min(best, std::hypot(p[0] - x, p[1] - y));
    }
    const double d = SignedDistanceToEllipse(e, x, y);
    EXPECT_NEAR(std::abs(d), best, 2e-3) << "trial " << trial;
    const bool outside = NormalizedRadius(e, x, y) > 1.0;
    if (best > 1e-3) {
      EXPECT_EQ(d > 0, outside) << "trial " << trial;
    }
  }
}

TEST(PointDistanceCost, GradientCheckerAgreesWithNumeric) {
  std::mt19937 rng(11);
  std::uniform_real_distribution<double> u(-1, 1);
  // GradientChecker differentiates numerically with Ridders' method, whose first step is
  // ridders_relative_initial_step_size * |x| (2 px on cx = 200 with the default 1e-2). The
  // orthogonal distance is smooth only while the point stays off the ellipse's evolute (where
  // the nearest foot point jumps), which a point 5 px inside a flat ellipse can cross under a
  // 2 px shift, so the first step is kept well below a pixel.
  ceres::NumericDiffOptions numeric;
  numeric.ridders_relative_initial_step_size = 1e-4;
  int checked = 0;
  for (int trial = 0; trial < 100; ++trial) {
    const double params[5] = {200 + 20 * u(rng), 150 + 20 * u(rng), 60 + 30 * u(rng),
                              35 + 10 * u(rng), kPi * u(rng)};
    const Ellipse e{params[0], params[1], params[2], params[3], params[4]};
    const auto q = e.PointAt(kPi * u(rng));
    refine_internal::PointDistanceCost cost(q[0] + 5 * u(rng), q[1] + 5 * u(rng));
    const std::vector<const ceres::Manifold*>* no_manifolds = nullptr;
    ceres::GradientChecker checker(&cost, no_manifolds, numeric);
    const double* blocks[1] = {params};
    ceres::GradientChecker::ProbeResults results;
    EXPECT_TRUE(checker.Probe(blocks, 1e-6, &results)) << results.error_log;
    EXPECT_LT(results.maximum_relative_error, 1e-6);
    ++checked;
  }
  EXPECT_EQ(checked, 100);
}

// ---- fitting on given points ---------------------------------------------------------------

TEST(EllipseRefiner, PropertyPointsWithNoiseFitBack) {
  std::mt19937 rng(3);
  std::uniform_real_distribution<double> u(-1, 1);
  EllipseRefiner refiner;
  for (int trial = 0; trial < 50; ++trial) {
    const Ellipse truth{320 + 50 * u(rng), 240 + 50 * u(rng), 90 + 40 * u(rng), 60 + 20 * u(rng),
                        kPi * u(rng)};
    const auto xy = SamplePoints(truth, 150, 0, 2 * kPi, 0.1, &rng);
    const Ellipse init = Perturb(truth, &rng);
    Ellipse out;
    RefineSummary s;
    ASSERT_TRUE(refiner.Refine(init, xy.data(), 150, &out, &s)) << s.BriefReport();
    EXPECT_LT(CentreError(out, truth), 0.05) << s.BriefReport();
    EXPECT_LT(AxisError(out, truth), 1e-3) << s.BriefReport();
    EXPECT_NEAR(s.rms_px, 0.1, 0.03);  // the normal component of the noise
    EXPECT_EQ(s.points_used, 150);
    EXPECT_LE(s.final_cost, s.initial_cost);
  }
}

TEST(EllipseRefiner, RobustLossRejectsOutliers) {
  std::mt19937 rng(5);
  std::uniform_real_distribution<double> u(-1, 1);
  EllipseRefinerParams pc;
  pc.loss = RobustLoss::kCauchy;
  EllipseRefinerParams pn;
  pn.loss = RobustLoss::kNone;
  EllipseRefiner cauchy(pc), plain(pn);
  std::vector<double> err_cauchy, err_plain;
  for (int trial = 0; trial < 20; ++trial) {
    const Ellipse truth{320, 240, 100 + 20 * u(rng), 70 + 10 * u(rng), kPi * u(rng)};
    auto xy = SamplePoints(truth, 160, 0, 2 * kPi, 0.1, &rng);
    // 25% outliers: pushed 3-12 px off the ellipse, all to the outside (a biased clutter).
    for (int i = 0; i < 160; i += 4) {
      const double dx = xy[2 * i] - truth.cx, dy = xy[2 * i + 1] - truth.cy;
      const double r = std::hypot(dx, dy), off = 7.5 + 4.5 * u(rng);
      xy[2 * i] += off * dx / r;
      xy[2 * i + 1] += off * dy / r;
    }
    const Ellipse init = Perturb(truth, &rng);
    Ellipse oc, on;
    ASSERT_TRUE(cauchy.Refine(init, xy.data(), 160, &oc, nullptr));
    ASSERT_TRUE(plain.Refine(init, xy.data(), 160, &on, nullptr));
    err_cauchy.push_back(AxisError(oc, truth));
    err_plain.push_back(AxisError(on, truth));
    EXPECT_LT(CentreError(oc, truth), 0.1);
  }
  EXPECT_LT(Median(err_cauchy), 2e-3);
  EXPECT_GT(Median(err_plain), 5 * Median(err_cauchy));  // the loss is what does it
}

TEST(EllipseRefiner, PartialArc120Degrees) {
  std::mt19937 rng(9);
  std::uniform_real_distribution<double> u(-1, 1);
  EllipseRefiner refiner;
  std::vector<double> centre, axis;
  for (int trial = 0; trial < 30; ++trial) {
    const Ellipse truth{320, 240, 110 + 20 * u(rng), 80 + 10 * u(rng), kPi * u(rng)};
    const double t0 = kPi * u(rng);
    const auto xy = SamplePoints(truth, 80, t0, t0 + 2 * kPi / 3, 0.05, &rng);
    const Ellipse init = Perturb(truth, &rng);
    Ellipse out;
    RefineSummary s;
    ASSERT_TRUE(refiner.Refine(init, xy.data(), 80, &out, &s)) << s.BriefReport();
    centre.push_back(CentreError(out, truth));
    axis.push_back(AxisError(out, truth));
  }
  // A 120 deg arc constrains the ellipse poorly; still well below the 1-2 px / 3-5% start.
  EXPECT_LT(Median(centre), 0.5);
  EXPECT_LT(Median(axis), 0.005);
}

// ---- degenerate input ----------------------------------------------------------------------

TEST(EllipseRefiner, DegenerateInputIsUnusableNotACrash) {
  EllipseRefiner refiner;
  const Ellipse e{100, 100, 50, 30, 0.3};
  std::mt19937 rng(2);
  auto xy = SamplePoints(e, 40, 0, 2 * kPi, 0.05, &rng);
  Ellipse out;
  RefineSummary s;

  EXPECT_FALSE(refiner.Refine(e, xy.data(), 4, &out, &s));  // too few
  EXPECT_FALSE(s.usable);
  EXPECT_EQ(out.cx, e.cx);  // the initial ellipse comes back
  EXPECT_FALSE(refiner.Refine(e, nullptr, 40, &out, &s));
  EXPECT_FALSE(refiner.Refine(e, xy.data(), 40, nullptr, &s));

  const double nan = std::numeric_limits<double>::quiet_NaN();
  std::vector<double> all_nan(80, nan);
  EXPECT_FALSE(refiner.Refine(e, all_nan.data(), 40, &out, &s));
  EXPECT_EQ(s.points_used, 0);

  // Some NaN / inf points: skipped, the rest still fit.
  for (int i = 0; i < 40; i += 5) xy[2 * i] = nan;
  xy[3] = std::numeric_limits<double>::infinity();
  EXPECT_TRUE(refiner.Refine(e, xy.data(), 40, &out, &s)) << s.BriefReport();
  EXPECT_EQ(s.points_used, 40 - 8 - 1);

  Ellipse bad = e;
  bad.a = nan;
  EXPECT_FALSE(refiner.Refine(bad, xy.data(), 40, &out, &s));
  bad = e;
  bad.b = -3;
  EXPECT_FALSE(refiner.Refine(bad, xy.data(), 40, &out, &s));

  // All points at one spot: Ceres may "converge", but never to a crash.
  std::vector<double> same(80, 100.0);
  refiner.Refine(e, same.data(), 40, &out, &s);
  EXPECT_TRUE(out.IsValid());

  EXPECT_FALSE(refiner.RefineOnImage(ImageView(), e, &out, &s));
  EXPECT_FALSE(s.usable);
  // A flat image has no edges.
  std::vector<std::uint8_t> flat(200 * 200, 128);
  EXPECT_FALSE(refiner.RefineOnImage(ImageView(flat.data(), 200, 200, 200), e, &out, &s));
  EXPECT_FALSE(s.usable);
  EXPECT_FALSE(s.BriefReport().empty());
}

// ---- on images -----------------------------------------------------------------------------

struct ImageRun {
  std::vector<double> centre_before, centre_after, axis_before, axis_after;
  int usable = 0;
};

ImageRun RunOnSyntheticFrames(int frames, std::uint32_t seed, bool border_cut,
                              const EllipseRefinerParams& params = {}) {
  std::mt19937 rng(seed);
  std::uniform_real_distribution<double> u(-1, 1);
  EllipseRefiner refiner(params);
  ImageRun run;
  for (int f = 0; f < frames; ++f) {
    const double a = 70 + 50 * (0.5 + 0.5 * u(rng));
    Ellipse truth{320 + 60 * u(rng), 240 + 40 * u(rng), a, a * (0.75 + 0.25 * (0.5 + 0.5 * u(rng))),
                  kPi * u(rng)};
    if (border_cut) {
      truth.cx = (f % 2 ? 640 - 0.55 * truth.a : 0.55 * truth.a) + 5 * u(rng);
      truth.cy = 240 + 40 * u(rng);
    }
    const Frame img = RenderRing(truth, 0.7, 640, 480, 3.0, seed + 1000 + f);
    const Ellipse init = Perturb(truth, &rng);
    Ellipse out;
    RefineSummary s;
    const bool ok = refiner.RefineOnImage(img.view(), init, &out, &s);
    run.usable += ok ? 1 : 0;
    run.centre_before.push_back(CentreError(init, truth));
    run.axis_before.push_back(AxisError(init, truth));
    run.centre_after.push_back(CentreError(out, truth));
    run.axis_after.push_back(AxisError(out, truth));
    if (border_cut) {
      for (int i = 0; i < refiner.last_num_points(); ++i) {
        const double x = refiner.last_points()[2 * i], y = refiner.last_points()[2 * i + 1];
        EXPECT_TRUE(x >= 0 && x <= 639 && y >= 0 && y <= 479);
      }
      EXPECT_LT(s.points_found, refiner.params().num_normals);
    }
  }
  return run;
}

TEST(EllipseRefinerOnImage, MeetsIssue4BarsOnSyntheticRings) {
  const ImageRun r = RunOnSyntheticFrames(40, 42, false);
  const double cb = Median(r.centre_before), ca = Median(r.centre_after);
  const double ab = Median(r.axis_before), aa = Median(r.axis_after);
  std::printf(
      "[refine] 40 frames: median centre error %.4f -> %.4f px, axis error %.3f%% -> "
      "%.4f%%, usable %d/40\n",
      cb, ca, 100 * ab, 100 * aa, r.usable);
  EXPECT_EQ(r.usable, 40);
  EXPECT_LE(ca, 0.1);
  EXPECT_LE(aa, 0.003);
  EXPECT_LE(2 * ca, cb);
  EXPECT_LE(2 * aa, ab);
}

TEST(EllipseRefinerOnImage, BorderCutEllipses) {
  const ImageRun r = RunOnSyntheticFrames(12, 77, true);
  const double ca = Median(r.centre_after), aa = Median(r.axis_after);
  std::printf("[refine] border-cut: median centre error %.4f -> %.4f px, axis %.3f%% -> %.4f%%\n",
              Median(r.centre_before), ca, 100 * Median(r.axis_before), 100 * aa);
  EXPECT_EQ(r.usable, 12);
  EXPECT_LE(ca, 0.2);
  EXPECT_LE(aa, 0.005);
}

// deck::synth frames: the whole deck under perspective on textured ground, with blur, motion
// blur, noise, contrast and brightness changes, shadows and glare; the truth is the exact
// image of the ring's outer circle. Occluded frames are left out (an occluder over the ring
// edge is not an error of the refiner); border-cut ones are kept.
TEST(EllipseRefinerOnImage, MeetsIssue4BarsOnSynthFrames) {
  synth::SynthParams sp;
  sp.seed = 2024;
  sp.frames = 80;
  sp.negative_probability = 0.0;
  sp.partial_probability = 0.0;
  sp.min_ring_radius_px = 25.0;
  sp.max_ring_radius_px = 160.0;
  std::string why;
  ASSERT_TRUE(sp.IsValid(&why)) << why;
  synth::Synthesizer synth(sp);
  synth::SynthFrame f;
  EllipseRefiner refiner;
  std::mt19937 rng(99);
  ImageRun r;
  int frames = 0;
  for (int i = 0; i < sp.frames; ++i) {
    ASSERT_TRUE(synth.Render(i, &f));
    if (!f.truth.has_target || !f.truth.annotated || f.truth.occluded) continue;
    const Ellipse truth = f.truth.ring_outer;
    const Ellipse init = Perturb(truth, &rng);
    const ImageView view(f.image.data, f.image.cols, f.image.rows,
                         static_cast<std::ptrdiff_t>(f.image.step));
    Ellipse out;
    RefineSummary s;
    r.usable += refiner.RefineOnImage(view, init, &out, &s) ? 1 : 0;
    ++frames;
    r.centre_before.push_back(CentreError(init, truth));
    r.axis_before.push_back(AxisError(init, truth));
    r.centre_after.push_back(CentreError(out, truth));
    r.axis_after.push_back(AxisError(out, truth));
  }
  ASSERT_GE(frames, 40);
  const double cb = Median(r.centre_before), ca = Median(r.centre_after);
  const double ab = Median(r.axis_before), aa = Median(r.axis_after);
  std::printf(
      "[refine] synth, %d frames: median centre error %.4f -> %.4f px, axis error %.3f%% "
      "-> %.4f%%, usable %d/%d\n",
      frames, cb, ca, 100 * ab, 100 * aa, r.usable, frames);
  EXPECT_GE(r.usable, frames * 9 / 10);
  EXPECT_LE(ca, 0.1);
  EXPECT_LE(aa, 0.003);
  EXPECT_LE(2 * ca, cb);
  EXPECT_LE(2 * aa, ab);
}

TEST(EllipseRefinerOnImage, PolarityPicksTheRightEdge) {
  // Thin ring: the inner edge lies 6 px inside the outer one, within the search band.
  const Ellipse truth{320, 240, 100, 80, 0.4};
  const Frame img = RenderRing(truth, 0.93, 640, 480, 2.0, 5);
  std::mt19937 rng(8);
  const Ellipse init = Perturb(truth, &rng);

  EllipseRefiner outer;  // kDarkInside: the outer edge
  Ellipse out;
  ASSERT_TRUE(outer.RefineOnImage(img.view(), init, &out, nullptr));
  EXPECT_LT(CentreError(out, truth), 0.15);
  EXPECT_LT(AxisError(out, truth), 0.004);

  EllipseRefinerParams pb;
  pb.polarity = EdgePolarity::kBrightInside;  // the inner edge of the ring
  EllipseRefiner inner(pb);
  const Ellipse inner_truth = truth.Scaled(0.93);
  ASSERT_TRUE(inner.RefineOnImage(img.view(), Perturb(inner_truth, &rng), &out, nullptr));
  EXPECT_LT(CentreError(out, inner_truth), 0.15);
  EXPECT_LT(AxisError(out, inner_truth), 0.004);
}

TEST(EllipseRefinerOnImage, Deterministic) {
  const Ellipse truth{300, 220, 90, 70, 1.0};
  const Frame img = RenderRing(truth, 0.7, 640, 480, 3.0, 6);
  std::mt19937 rng(4);
  const Ellipse init = Perturb(truth, &rng);
  EllipseRefiner r1, r2;
  Ellipse o1, o2, o3;
  r1.RefineOnImage(img.view(), init, &o1, nullptr);
  r2.RefineOnImage(img.view(), init, &o2, nullptr);
  r1.RefineOnImage(img.view(), init, &o3, nullptr);  // warm buffers give the same answer
  EXPECT_EQ(o1.cx, o2.cx);
  EXPECT_EQ(o1.a, o2.a);
  EXPECT_EQ(o1.theta_rad, o2.theta_rad);
  EXPECT_EQ(o1.cx, o3.cx);
  EXPECT_EQ(o1.b, o3.b);
}

}  // namespace
}  // namespace deck
