#include "deck/track/close_range.hpp"

#include <apriltag/apriltag.h>
#include <apriltag/tag36h11.h>
#include <gtest/gtest.h>

#include <opencv2/imgproc.hpp>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <vector>

#include "deck/synth/deck_pattern_render.hpp"
#include "deck/synth/synthesizer.hpp"
#include "deck/track/deck_tracker.hpp"

namespace deck {
namespace {

ImageView ViewOf(const cv::Mat& m) { return ImageView(m.data, m.cols, m.rows, m.step); }

// Camera looking straight down from `height_m`, deck centre at pixel (u0, v0), deck rotated
// by `yaw` about the optical axis.
synth::Homography TopDown(double height_m, double u0, double v0, double yaw, double f = 381.0) {
  const double c = std::cos(yaw), s = std::sin(yaw);
  // Deck centre at camera coordinates t such that K t / t_z = (u0, v0).
  const std::array<double, 3> t{(u0 - 320.0) * height_m / f, (v0 - 180.0) * height_m / f, height_m};
  return synth::HomographyFromPose(f, f, 320.0, 180.0, {c, s, 0}, {-s, c, 0}, t);
}

cv::Mat Render(const synth::Homography& H, const synth::DeckShading& shading = {}) {
  cv::Mat img(360, 640, CV_8UC1, cv::Scalar(90));
  synth::DeckPatternSpec spec;
  EXPECT_TRUE(synth::RenderDeck(spec, H, shading, &img));
  return img;
}

TEST(CloseRangeParams, DefaultsValidAndBadFieldNamed) {
  std::string why;
  EXPECT_TRUE(CloseRangeParams().IsValid(&why)) << why;
  CloseRangeParams p;
  p.min_arms = 5;
  EXPECT_FALSE(p.IsValid(&why));
  EXPECT_NE(why.find("min_arms"), std::string::npos);
  p = CloseRangeParams();
  p.use_apriltag = true;
  p.apriltag.tag_size_m = 0;
  EXPECT_FALSE(p.IsValid(&why));
  EXPECT_NE(why.find("apriltag.tag_size_m"), std::string::npos);
  p = CloseRangeParams();
  p.fusion_gate_sigmas = 0.5;
  EXPECT_FALSE(p.IsValid(&why));
  EXPECT_NE(why.find("fusion_gate_sigmas"), std::string::npos);
  p = CloseRangeParams();
  p.ring_std_floor_px = 0;
  EXPECT_FALSE(p.IsValid(&why));
  EXPECT_NE(why.find("ring_std_floor_px"), std::string::npos);
  p = CloseRangeParams();
  p.min_square_side_px = 2;
  EXPECT_FALSE(p.IsValid(&why));
  EXPECT_NE(why.find("min_square_side_px"), std::string::npos);
  p = CloseRangeParams();
  p.model_std_px = -1;
  EXPECT_FALSE(p.IsValid(&why));
  EXPECT_NE(why.find("model_std_px"), std::string::npos);
}

// The model error widens the fused std (in quadrature) without moving a single-source centre.
TEST(CloseRange, ModelErrorWidensTheFusedStd) {
  const synth::Homography H = TopDown(1.2, 300.0, 170.0, 0.2);
  const cv::Mat img = Render(H);
  CloseRangeParams exact;
  exact.model_std_px = 0.0;
  exact.use_square = false;
  CloseRangeParams real = exact;
  real.model_std_px = 2.0;
  CloseRangeEstimator a(exact), b(real);
  CloseRangeEstimate ca, cb;
  ASSERT_TRUE(a.Estimate(ViewOf(img), nullptr, &ca));
  ASSERT_TRUE(b.Estimate(ViewOf(img), nullptr, &cb));
  ASSERT_TRUE(ca.used(CenterSource::kCross));
  EXPECT_DOUBLE_EQ(ca.center_x_px, cb.center_x_px);
  EXPECT_NEAR(cb.center_std_px, std::hypot(ca.center_std_px, 2.0), 1e-9);
}

TEST(CloseRange, FindsCrossCentreWhenRingIsOutOfView) {
  CloseRangeEstimator est;
  for (double yaw : {0.0, 0.3, 0.7}) {
    const double u0 = 300.5, v0 = 170.25;
    const cv::Mat img = Render(TopDown(0.6, u0, v0, yaw));
    CloseRangeEstimate c;
    ASSERT_TRUE(est.Estimate(ViewOf(img), nullptr, &c)) << yaw;
    EXPECT_EQ(c.source, CenterSource::kCross);
    EXPECT_GE(c.cross_arms, 3);
    EXPECT_NEAR(c.center_x_px, u0, 1.0) << yaw;
    EXPECT_NEAR(c.center_y_px, v0, 1.0) << yaw;
  }
}

TEST(CloseRange, FindsCrossNearTheBorder) {
  CloseRangeEstimator est;
  const double u0 = 560.0, v0 = 60.0;
  const cv::Mat img = Render(TopDown(1.2, u0, v0, 0.2));
  CloseRangeEstimate c;
  ASSERT_TRUE(est.Estimate(ViewOf(img), nullptr, &c));
  EXPECT_NEAR(c.center_x_px, u0, 1.5);
  EXPECT_NEAR(c.center_y_px, v0, 1.5);
}

TEST(CloseRange, NothingOnAnEmptyFrameAndRingFallback) {
  CloseRangeEstimator est;
  cv::Mat img(360, 640, CV_8UC1, cv::Scalar(120));
  cv::rectangle(img, cv::Rect(100, 100, 200, 80), cv::Scalar(20), cv::FILLED);  // a dark box
  CloseRangeEstimate c;
  EXPECT_FALSE(est.Estimate(ViewOf(img), nullptr, &c));
  EXPECT_FALSE(c.cross_found);
  const Ellipse ring{320, 180, 80, 60, 0.1};
  EXPECT_TRUE(est.Estimate(ViewOf(img), &ring, &c));
  EXPECT_EQ(c.source, CenterSource::kRing);
  EXPECT_DOUBLE_EQ(c.center_x_px, 320);
}

TEST(CloseRange, AprilTagAtTheCentreGivesIdCentreAndPose) {
  apriltag_family_t* fam = tag36h11_create();
  image_u8_t* tag = apriltag_to_image(fam, 7);  // total_width px including the white border
  const int n = tag->width;
  // The tag's black border spans the middle (n - 2) cells; fit it to a 0.16 m marker.
  const double marker_m = 0.16 * n / (n - 2.0);
  synth::DeckShading shading;
  shading.center_marker = [tag, n](double u, double v) {
    const int x = std::clamp(static_cast<int>(u * n), 0, n - 1);
    const int y = std::clamp(static_cast<int>(v * n), 0, n - 1);
    return static_cast<double>(tag->buf[y * tag->stride + x]);
  };
  synth::DeckPatternSpec spec;
  spec.center_square_side_m = marker_m;
  cv::Mat img(360, 640, CV_8UC1, cv::Scalar(90));
  const double u0 = 330.0, v0 = 190.0, h = 0.9;
  ASSERT_TRUE(synth::RenderDeck(spec, TopDown(h, u0, v0, 0.0), shading, &img));
  CloseRangeParams p;
  p.use_apriltag = true;
  p.apriltag.tag_size_m = 0.16;
  CloseRangeEstimator est(p);
  CloseRangeEstimate c;
  ASSERT_TRUE(est.Estimate(ViewOf(img), nullptr, &c));
  EXPECT_EQ(c.source, CenterSource::kAprilTag);
  EXPECT_EQ(c.tag.id, 7);
  EXPECT_EQ(c.tag.family, TagFamily::kTag36h11);
  EXPECT_NEAR(c.center_x_px, u0, 1.5);
  EXPECT_NEAR(c.center_y_px, v0, 1.5);
  EXPECT_FALSE(c.tag.pose_valid);  // no intrinsics given
  // The tag is fused with whatever else is found (here the four-sided square; the tag hides
  // the cross's centre), and stays the main source.
  EXPECT_TRUE(c.used(CenterSource::kAprilTag));
  EXPECT_EQ(c.sources_rejected, 0u);
  std::printf("tag frame: sources used %#x, cross %d, square sides %d, fused std %.2f px\n",
              c.sources_used, c.cross_found, c.square_sides, c.center_std_px);
  // Higher up, the tag is fused with the four-sided square and the ring (the tag hides the
  // crossing, so the cross itself is not found while a tag sits on it).
  {
    cv::Mat far(360, 640, CV_8UC1, cv::Scalar(90));
    const synth::Homography Hf = TopDown(2.3, u0, v0, 0.3);
    ASSERT_TRUE(synth::RenderDeck(spec, Hf, shading, &far));
    Ellipse ring;
    ASSERT_TRUE(synth::ProjectCircle(Hf, spec.ring_outer_radius_m, &ring));
    CloseRangeEstimate cf;
    ASSERT_TRUE(est.Estimate(ViewOf(far), &ring, &cf));
    std::printf("far tag frame: sources used %#x rejected %#x, square sides %d, fused std %.2f\n",
                cf.sources_used, cf.sources_rejected, cf.square_sides, cf.center_std_px);
    EXPECT_TRUE(cf.used(CenterSource::kAprilTag));
    EXPECT_TRUE(cf.used(CenterSource::kSquare));
    EXPECT_TRUE(cf.used(CenterSource::kRing));
    EXPECT_EQ(cf.sources_rejected, 0u);
    EXPECT_NEAR(cf.center_x_px, u0, 0.5);
    EXPECT_NEAR(cf.center_y_px, v0, 0.5);
  }
  // Pose with the camera intrinsics.
  AprilTagFiducial tags(p.apriltag);
  CameraIntrinsics K{381.0, 381.0, 320.0, 180.0, 640, 360};
  AprilTagObservation o;
  ASSERT_TRUE(tags.Detect(ViewOf(img), &K, &o));
  ASSERT_TRUE(o.pose_valid);
  EXPECT_NEAR(o.t_cam_tag_m[2], h, 0.05);
  EXPECT_NEAR(o.t_cam_tag_m[0], (u0 - 320.0) * h / 381.0, 0.02);
  // image_u8_destroy lives in libapriltag-utils, whose imported target is not global; it
  // frees exactly these two blocks.
  std::free(tag->buf);
  std::free(tag);
  tag36h11_destroy(fam);
}

// A flat grey box over the deck centre (hides the cross and the middle of the ring).
void OccludeCentre(const synth::Homography& H, double half_m, cv::Mat* img) {
  std::vector<cv::Point> pts;
  for (const auto& c : {std::array<double, 2>{-half_m, -half_m},
                        {half_m, -half_m},
                        {half_m, half_m},
                        {-half_m, half_m}}) {
    double u, v;
    ASSERT_TRUE(synth::ProjectPoint(H, c[0], c[1], &u, &v));
    pts.emplace_back(cvRound(u), cvRound(v));
  }
  cv::fillConvexPoly(*img, pts, cv::Scalar(120));
}

TEST(CloseRange, SquareAloneGivesTheCentreWithFourOrThreeSides) {
  CloseRangeEstimator est;
  struct Case {
    double h, u0, v0, yaw;
    int min_sides;
  };
  // Whole square in view (four sides), then the deck off to one side with one side out of view.
  const Case cases[] = {{2.6, 320, 180, 0.2, 4},  {2.6, 300, 170, 0.6, 4}, {2.4, 330, 185, 1.1, 4},
                        {1.9, 560, 180, 0.05, 3}, {1.9, 80, 190, 1.6, 3},  {1.9, 320, 330, 0.1, 3}};
  for (const Case& k : cases) {
    const synth::Homography H = TopDown(k.h, k.u0, k.v0, k.yaw);
    cv::Mat img = Render(H);
    OccludeCentre(H, 0.45, &img);  // no cross, no inner ring
    CloseRangeEstimate c;
    est.Estimate(ViewOf(img), nullptr, &c);
    EXPECT_TRUE(c.found) << k.u0 << " " << k.yaw;
    if (!c.found) continue;
    EXPECT_FALSE(c.cross_found);
    EXPECT_EQ(c.source, CenterSource::kSquare);
    EXPECT_GE(c.square_sides, k.min_sides);
    EXPECT_GE(c.square_corners, k.min_sides == 4 ? 4 : 2);
    const double tol = k.min_sides == 4 ? 1.0 : 4.0;
    EXPECT_NEAR(c.center_x_px, k.u0, tol) << k.u0 << " " << k.yaw;
    EXPECT_NEAR(c.center_y_px, k.v0, tol) << k.u0 << " " << k.yaw;
    // The corners found are the deck's (each within 2 px of a projected corner).
    for (int i = 0; i < c.square_corners; ++i) {
      double best = 1e9;
      for (const auto& q :
           {std::array<double, 2>{-0.75, -0.75}, {0.75, -0.75}, {0.75, 0.75}, {-0.75, 0.75}}) {
        double u, v;
        synth::ProjectPoint(H, q[0], q[1], &u, &v);
        best = std::min(best,
                        std::hypot(u - c.square_corners_px[i][0], v - c.square_corners_px[i][1]));
      }
      EXPECT_LT(best, 2.0) << "corner " << i;
    }
  }
}

TEST(CloseRange, FusionRejectsADisplacedRingAndUsesCrossAndSquare) {
  CloseRangeParams exact;
  exact.model_std_px = 0.0;  // a synthesized image: the per-source models are exact
  exact.square_with_cross = true;
  CloseRangeEstimator est(exact);
  const double u0 = 318.0, v0 = 176.0;
  const synth::Homography H = TopDown(2.5, u0, v0, 0.35);
  const cv::Mat img = Render(H);
  Ellipse ring;
  ASSERT_TRUE(synth::ProjectCircle(H, synth::DeckPatternSpec().ring_outer_radius_m, &ring));
  CloseRangeEstimate c;
  ASSERT_TRUE(est.Estimate(ViewOf(img), &ring, &c));
  EXPECT_TRUE(c.used(CenterSource::kCross));
  EXPECT_TRUE(c.used(CenterSource::kSquare));
  EXPECT_TRUE(c.used(CenterSource::kRing));
  EXPECT_EQ(c.sources_rejected, 0u);
  EXPECT_NEAR(c.center_x_px, u0, 0.5);
  EXPECT_NEAR(c.center_y_px, v0, 0.5);
  // The fused std is below every contributor's.
  for (int k = 1; k < kCenterSourceCount; ++k)
    if (c.by_source[k].available) {
      EXPECT_LE(c.center_std_px, c.by_source[k].std_px);
    }
  // A ring 30 px off: rejected, the centre unchanged.
  Ellipse bad = ring;
  bad.cx += 30.0;
  ASSERT_TRUE(est.Estimate(ViewOf(img), &bad, &c));
  EXPECT_TRUE(c.rejected(CenterSource::kRing));
  EXPECT_FALSE(c.used(CenterSource::kRing));
  EXPECT_TRUE(c.used(CenterSource::kCross));
  EXPECT_NE(c.source, CenterSource::kRing);
  EXPECT_NEAR(c.center_x_px, u0, 0.5);
  EXPECT_NEAR(c.center_y_px, v0, 0.5);
}

TEST(CloseRange, BadImagesGiveNothingWithoutCrashing) {
  CloseRangeEstimator est;
  CloseRangeEstimate c;
  EXPECT_FALSE(est.Estimate(ImageView(), nullptr, &c));
  EXPECT_FALSE(c.found);
  std::uint8_t tiny[5 * 5] = {};
  EXPECT_FALSE(est.Estimate(ImageView(tiny, 5, 5, 5), nullptr, &c));
  for (int level : {0, 128, 255}) {
    const cv::Mat flat(360, 640, CV_8UC1, cv::Scalar(level));
    EXPECT_FALSE(est.Estimate(ViewOf(flat), nullptr, &c)) << level;
    EXPECT_EQ(c.sources_used, 0u);
    EXPECT_EQ(c.square_sides, 0);
  }
  cv::Mat noise(360, 640, CV_8UC1);
  cv::randu(noise, 0, 256);
  EXPECT_FALSE(est.Estimate(ViewOf(noise), nullptr, &c));
  // Thin stripes and a checkerboard: straight edges everywhere, but no square of a deck.
  cv::Mat checker(360, 640, CV_8UC1);
  for (int y = 0; y < checker.rows; ++y)
    for (int x = 0; x < checker.cols; ++x)
      checker.at<std::uint8_t>(y, x) = ((x / 8 + y / 8) % 2) ? 230 : 20;
  est.Estimate(ViewOf(checker), nullptr, &c);  // must not crash; whatever it says is finite
  if (c.found) {
    EXPECT_TRUE(std::isfinite(c.center_x_px) && std::isfinite(c.center_std_px));
  }
}

// Fraction of the deck square (plane points) that lands inside the image.
double VisibleFraction(const synth::Homography& H, int w, int h) {
  int in = 0, all = 0;
  for (int i = 0; i < 40; ++i)
    for (int j = 0; j < 40; ++j) {
      const double x = -0.75 + 1.5 * (i + 0.5) / 40, y = -0.75 + 1.5 * (j + 0.5) / 40;
      double u, v;
      ++all;
      if (synth::ProjectPoint(H, x, y, &u, &v) && u >= 0 && v >= 0 && u < w && v < h) ++in;
    }
  return static_cast<double>(in) / all;
}

// The bar: on synthesized close-range descents, a deck centre on >= 95% of the frames that
// show at least a quarter of the deck, with a median centre error <= 2 px.
TEST(CloseRange, SynthDescentsBar) {
  int eligible = 0, estimated = 0;
  std::vector<double> err, err_src[kCenterSourceCount];
  int by_source[kCenterSourceCount] = {};
  int available[kCenterSourceCount] = {}, rejected[kCenterSourceCount] = {};
  std::vector<double> avail_err[kCenterSourceCount];
  for (std::uint64_t seed : {1u, 2u, 3u, 4u}) {
    synth::SynthParams sp;
    sp.seed = seed;
    sp.frames = 60;
    sp.close_range = true;
    std::string why;
    ASSERT_TRUE(sp.IsValid(&why)) << why;
    synth::Synthesizer synth(sp);
    DeckTracker tracker;
    synth::SynthFrame f;
    for (int i = 0; i < sp.frames; ++i) {
      ASSERT_TRUE(synth.Render(i, &f));
      const TrackedDeck t = tracker.Track(ViewOf(f.image), i / 10.0);
      if (!f.truth.center_valid) continue;
      if (VisibleFraction(f.truth.H_img_deck, f.image.cols, f.image.rows) < 0.25) continue;
      ++eligible;
      if (t.close_range_ran)
        for (int k = 1; k < kCenterSourceCount; ++k) {
          const CenterCandidate& s = t.close_range.by_source[k];
          if (!s.available) continue;
          ++available[k];
          rejected[k] += t.close_range.rejected(static_cast<CenterSource>(k));
          avail_err[k].push_back(
              std::hypot(s.x_px - f.truth.center_x_px, s.y_px - f.truth.center_y_px));
        }
      if (!t.center_valid) continue;
      ++estimated;
      ++by_source[static_cast<int>(t.center_source)];
      err.push_back(
          std::hypot(t.center_x_px - f.truth.center_x_px, t.center_y_px - f.truth.center_y_px));
      err_src[static_cast<int>(t.center_source)].push_back(err.back());
    }
  }
  ASSERT_GT(eligible, 100);
  std::sort(err.begin(), err.end());
  const double median = err.empty() ? 1e9 : err[err.size() / 2];
  const double p90 = err.empty() ? 1e9 : err[err.size() * 9 / 10];
  const double coverage = static_cast<double>(estimated) / eligible;
  std::printf(
      "close range: %d eligible frames (>= 1/4 of the deck visible), estimate on %d (%.3f), "
      "centre error median %.2f px, p90 %.2f px; main source cross %d ring %d tag %d square %d\n",
      eligible, estimated, coverage, median, p90, by_source[1], by_source[2], by_source[3],
      by_source[4]);
  for (int k = 1; k < kCenterSourceCount; ++k) {
    std::vector<double>& e = err_src[k];
    if (e.empty()) continue;
    std::sort(e.begin(), e.end());
    std::printf("  main source %s: %zu frames, median %.2f px, max %.2f px\n",
                ToString(static_cast<CenterSource>(k)), e.size(), e[e.size() / 2], e.back());
  }
  // Each source's own centre where the tracker ran the close-range stage.
  for (int k = 1; k < kCenterSourceCount; ++k) {
    std::vector<double>& e = avail_err[k];
    if (e.empty()) continue;
    std::sort(e.begin(), e.end());
    std::printf("  %-8s found on %3d of %d eligible (%.3f), rejected %d, median %.2f p90 %.2f px\n",
                ToString(static_cast<CenterSource>(k)), available[k], eligible,
                static_cast<double>(available[k]) / eligible, rejected[k], e[e.size() / 2],
                e[e.size() * 9 / 10]);
  }
  EXPECT_GE(coverage, 0.95);
  EXPECT_LE(median, 2.0);
}

// Per-source statistics of the close-range estimate on the synthesized descents: each frame with
// at least a quarter of the deck in view is given to an estimator of its own (ring: the
// tracker's ellipse while it tracks), so every source is measured where it exists, not only
// where the tracker calls the close-range stage.
struct SourceStats {
  int available = 0, used = 0, rejected = 0;
  std::vector<double> err, norm;  // px; error / claimed std
};

struct DescentStats {
  int eligible = 0, found = 0;
  SourceStats src[kCenterSourceCount];
  std::vector<double> fused_err, fused_norm;
  std::vector<double> time_ms;  // printed only (speed is measured in bench/)
  // Frames with two or more sources: fused error and each source's error there.
  std::vector<double> multi_fused, multi_src[kCenterSourceCount];
  // Per source, on the frames with two or more sources where it is available: fused error.
  std::vector<double> multi_fused_at[kCenterSourceCount];
};

double Quantile(std::vector<double> v, double q) {
  if (v.empty()) return 1e9;
  std::sort(v.begin(), v.end());
  return v[std::min(v.size() - 1, static_cast<size_t>(q * v.size()))];
}

DescentStats RunDescents(const CloseRangeParams& p, std::initializer_list<std::uint64_t> seeds) {
  DescentStats st;
  CloseRangeEstimator est(p);
  for (std::uint64_t seed : seeds) {
    synth::SynthParams sp;
    sp.seed = seed;
    sp.frames = 60;
    sp.close_range = true;
    synth::Synthesizer synth(sp);
    DeckTracker tracker;
    synth::SynthFrame f;
    for (int i = 0; i < sp.frames; ++i) {
      if (!synth.Render(i, &f)) continue;
      const TrackedDeck t = tracker.Track(ViewOf(f.image), i / 10.0);
      if (!f.truth.center_valid) continue;
      if (VisibleFraction(f.truth.H_img_deck, f.image.cols, f.image.rows) < 0.25) continue;
      ++st.eligible;
      CloseRangeEstimate c;
      const bool tracked = t.status != TrackStatus::kLost;
      const bool ok = est.Estimate(ViewOf(f.image), tracked ? &t.ellipse : nullptr, &c);
      st.time_ms.push_back(c.time_ms);
      if (!ok) continue;
      ++st.found;
      const double tx = f.truth.center_x_px, ty = f.truth.center_y_px;
      const double fe = std::hypot(c.center_x_px - tx, c.center_y_px - ty);
      st.fused_err.push_back(fe);
      st.fused_norm.push_back(fe / c.center_std_px);
      int n_avail = 0;
      for (int k = 1; k < kCenterSourceCount; ++k) n_avail += c.by_source[k].available;
      if (n_avail >= 2) st.multi_fused.push_back(fe);
      for (int k = 1; k < kCenterSourceCount; ++k) {
        const CenterCandidate& s = c.by_source[k];
        if (!s.available) continue;
        SourceStats& ss = st.src[k];
        ++ss.available;
        ss.used += c.used(static_cast<CenterSource>(k));
        ss.rejected += c.rejected(static_cast<CenterSource>(k));
        const double e = std::hypot(s.x_px - tx, s.y_px - ty);
        ss.err.push_back(e);
        ss.norm.push_back(e / s.std_px);
        if (n_avail >= 2) {
          st.multi_src[k].push_back(e);
          st.multi_fused_at[k].push_back(fe);
        }
      }
    }
  }
  return st;
}

// For an honest isotropic 1-sigma, error / std is Rayleigh: median 1.18, p90 2.15.
constexpr double kRayleighMedian = 1.1774;

// Synthesized images have no lens distortion or worn paint: the fusion is judged with the
// per-source models alone (model_std_px = 0).
CloseRangeParams ExactModel() {
  CloseRangeParams p;
  p.model_std_px = 0.0;
  p.square_with_cross = true;  // every source on every frame, to judge each one
  return p;
}

TEST(CloseRange, PerSourceAccuracyAndHonestStdOnSynthDescents) {
  const DescentStats st = RunDescents(ExactModel(), {1, 2, 3, 4, 5, 6});
  ASSERT_GT(st.eligible, 150);
  std::printf("per source over %d eligible frames (fused found on %d):\n", st.eligible, st.found);
  std::printf("  %-8s %6s %6s %6s %8s %8s %12s\n", "source", "cover", "used", "reject", "median",
              "p90", "med err/std");
  for (int k = 1; k < kCenterSourceCount; ++k) {
    const SourceStats& s = st.src[k];
    if (s.available == 0) continue;
    std::printf("  %-8s %6.3f %6d %6d %8.2f %8.2f %12.2f\n", ToString(static_cast<CenterSource>(k)),
                static_cast<double>(s.available) / st.eligible, s.used, s.rejected,
                Quantile(s.err, 0.5), Quantile(s.err, 0.9), Quantile(s.norm, 0.5));
  }
  std::printf("  %-8s %6.3f %6s %6s %8.2f %8.2f %12.2f\n", "fused",
              static_cast<double>(st.found) / st.eligible, "", "", Quantile(st.fused_err, 0.5),
              Quantile(st.fused_err, 0.9), Quantile(st.fused_norm, 0.5));
  std::printf("  Estimate time median %.2f ms, p90 %.2f ms (indicative only)\n",
              Quantile(st.time_ms, 0.5), Quantile(st.time_ms, 0.9));
  // The claimed std matches the error spread within a factor of 2 for the sources seen often.
  for (int k : {static_cast<int>(CenterSource::kCross), static_cast<int>(CenterSource::kRing),
                static_cast<int>(CenterSource::kSquare)}) {
    const SourceStats& s = st.src[k];
    if (s.available < 20) continue;
    const double r = Quantile(s.norm, 0.5) / kRayleighMedian;
    EXPECT_GT(r, 0.5) << ToString(static_cast<CenterSource>(k)) << ": std too large";
    EXPECT_LT(r, 2.0) << ToString(static_cast<CenterSource>(k)) << ": std too small";
  }
  // The square is seen on a fair share of the descent frames (whole or three sides).
  EXPECT_GE(st.src[static_cast<int>(CenterSource::kSquare)].available, st.eligible / 10);
  // Fusion at least as good as each single source, on the frames where that source and at
  // least one other are available (same frames for both medians).
  ASSERT_GT(st.multi_fused.size(), 30u);
  for (int k = 1; k < kCenterSourceCount; ++k) {
    if (st.multi_src[k].size() < 20) continue;
    const double single = Quantile(st.multi_src[k], 0.5);
    const double fused = Quantile(st.multi_fused_at[k], 0.5);
    std::printf("  %zu frames with %s and another source: %s median %.3f px, fused %.3f px\n",
                st.multi_src[k].size(), ToString(static_cast<CenterSource>(k)),
                ToString(static_cast<CenterSource>(k)), single, fused);
    EXPECT_LE(fused, single * 1.05 + 0.01) << ToString(static_cast<CenterSource>(k));
  }
}

}  // namespace
}  // namespace deck
