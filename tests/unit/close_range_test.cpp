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
  std::vector<double> err, err_src[4];
  int by_source[4] = {0, 0, 0, 0};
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
      "centre error median %.2f px, p90 %.2f px; sources cross %d ring %d tag %d\n",
      eligible, estimated, coverage, median, p90, by_source[1], by_source[2], by_source[3]);
  for (int k = 1; k < 4; ++k) {
    std::vector<double>& e = err_src[k];
    if (e.empty()) continue;
    std::sort(e.begin(), e.end());
    std::printf("  from %s: %zu frames, median %.2f px, max %.2f px\n",
                ToString(static_cast<CenterSource>(k)), e.size(), e[e.size() / 2], e.back());
  }
  EXPECT_GE(coverage, 0.95);
  EXPECT_LE(median, 2.0);
}

}  // namespace
}  // namespace deck
