#include "deck/synth/deck_pattern_render.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <string>

namespace ds = deck::synth;

namespace {

constexpr double kPi = 3.14159265358979323846;

// A tilted pinhole view of the deck centred at depth `d` metres.
ds::Homography TiltedView(double tilt_rad, double yaw_rad, double d, double tx = 0.0) {
  const std::array<double, 3> r1 = {std::cos(yaw_rad), std::sin(yaw_rad) * std::cos(tilt_rad),
                                    std::sin(yaw_rad) * std::sin(tilt_rad)};
  const std::array<double, 3> r2 = {-std::sin(yaw_rad), std::cos(yaw_rad) * std::cos(tilt_rad),
                                    std::cos(yaw_rad) * std::sin(tilt_rad)};
  return ds::HomographyFromPose(400, 400, 319.5, 179.5, r1, r2, {tx, 0.0, d});
}

}  // namespace

TEST(DeckPatternSpec, DefaultsAndThinAreValid) {
  std::string why;
  EXPECT_TRUE(ds::DeckPatternSpec{}.IsValid(&why)) << why;
  EXPECT_TRUE(ds::DeckPatternSpec::Thin().IsValid(&why)) << why;
  EXPECT_TRUE(ds::DeckShading{}.IsValid(&why)) << why;
}

TEST(DeckPatternSpec, RejectsBadValuesNamingTheField) {
  std::string why;
  ds::DeckPatternSpec s;
  s.ring_inner_ratio = 1.2;
  EXPECT_FALSE(s.IsValid(&why));
  EXPECT_NE(why.find("ring_inner_ratio"), std::string::npos);
  s = {};
  s.ring_outer_radius_m = 0.9;  // larger than half the square
  EXPECT_FALSE(s.IsValid(&why));
  EXPECT_NE(why.find("ring_outer_radius_m"), std::string::npos);
  s = {};
  s.cross_half_length_m = 0.6;  // beyond the ring's inner edge
  EXPECT_FALSE(s.IsValid(&why));
  EXPECT_NE(why.find("cross_half_length_m"), std::string::npos);
  ds::DeckShading sh;
  sh.supersample = 0;
  EXPECT_FALSE(sh.IsValid(&why));
  EXPECT_NE(why.find("supersample"), std::string::npos);
}

TEST(PaintAt, LayoutOfTheStandardDeck) {
  const ds::DeckPatternSpec s;
  EXPECT_EQ(ds::PaintAt(s, 0, 0), ds::DeckPaint::kBlack);        // cross centre
  EXPECT_EQ(ds::PaintAt(s, 0.2, 0.2), ds::DeckPaint::kBlack);    // along a diagonal arm
  EXPECT_EQ(ds::PaintAt(s, 0.2, 0.0), ds::DeckPaint::kWhite);    // between the arms
  EXPECT_EQ(ds::PaintAt(s, 0.3, 0.3), ds::DeckPaint::kWhite);    // beyond the arm end
  EXPECT_EQ(ds::PaintAt(s, 0.5, 0.0), ds::DeckPaint::kBlack);    // ring
  EXPECT_EQ(ds::PaintAt(s, 0.0, -0.44), ds::DeckPaint::kBlack);  // ring, inner side
  EXPECT_EQ(ds::PaintAt(s, 0.41, 0.0), ds::DeckPaint::kWhite);   // inside the inner edge
  EXPECT_EQ(ds::PaintAt(s, 0.6, 0.0), ds::DeckPaint::kWhite);    // margin
  EXPECT_EQ(ds::PaintAt(s, 0.7, 0.7), ds::DeckPaint::kWhite);    // square corner
  EXPECT_EQ(ds::PaintAt(s, 0.8, 0.0), ds::DeckPaint::kNone);     // off the deck
  ds::DeckPatternSpec b = s;
  b.border_width_m = 0.1;
  b.center_square_side_m = 0.1;
  EXPECT_EQ(ds::PaintAt(b, 0.8, 0.0), ds::DeckPaint::kBorder);
  EXPECT_EQ(ds::PaintAt(b, 0.0, 0.0), ds::DeckPaint::kMarker);
}

TEST(RenderDeckPattern, FlatCanvasShowsRingCrossAndWhiteCorners) {
  const ds::DeckPatternSpec s;
  const cv::Mat c = ds::RenderDeckPattern(s, 300);
  ASSERT_FALSE(c.empty());
  ASSERT_EQ(c.rows, 300);
  const double px_per_m = 300 / 1.5;
  auto at = [&](double x_m, double y_m) {
    return c.at<std::uint8_t>(cvRound(149.5 + y_m * px_per_m), cvRound(149.5 + x_m * px_per_m));
  };
  EXPECT_LT(at(0, 0), 60);
  EXPECT_LT(at(0.47, 0), 60);
  EXPECT_GT(at(0.6, 0), 200);
  EXPECT_GT(at(0.7, -0.7), 200);
  EXPECT_GT(at(0.2, 0), 200);
  // Anti-aliased: some pixels on the ring's edge are strictly between the two levels.
  int mid = 0;
  for (int x = 0; x < 300; ++x) {
    const int v = c.at<std::uint8_t>(150, x);
    if (v > 45 && v < 220) ++mid;
  }
  EXPECT_GT(mid, 0);
}

TEST(ProjectCircle, ProjectedCirclePointsLieOnTheConic) {
  for (double tilt : {0.0, 0.4, 0.9, 1.2}) {
    for (double yaw : {0.0, 0.7, 2.0}) {
      const ds::Homography H = TiltedView(tilt, yaw, 4.0, 0.8);
      deck::Ellipse e;
      ASSERT_TRUE(ds::ProjectCircle(H, 0.525, &e)) << tilt << " " << yaw;
      for (int i = 0; i < 36; ++i) {
        const double t = 2 * kPi * i / 36;
        double u, v;
        ASSERT_TRUE(ds::ProjectPoint(H, 0.525 * std::cos(t), 0.525 * std::sin(t), &u, &v));
        EXPECT_NEAR(deck::NormalizedRadius(e, u, v), 1.0, 1e-9);
      }
    }
  }
}

TEST(ProjectCircle, EllipseCentreDiffersFromProjectedDeckCentreUnderTilt) {
  const ds::Homography H = TiltedView(1.0, 0.3, 3.0);
  deck::Ellipse e;
  ASSERT_TRUE(ds::ProjectCircle(H, 0.525, &e));
  double u, v;
  ASSERT_TRUE(ds::ProjectPoint(H, 0, 0, &u, &v));
  EXPECT_GT(std::hypot(e.cx - u, e.cy - v), 1.0);
}

TEST(ProjectCircle, FailsWhenTheCircleReachesBehindTheCamera) {
  // Camera 0.3 m from the deck centre, looking at it at a grazing 80 degrees.
  const ds::Homography H = TiltedView(80 * kPi / 180, 0.0, 0.3);
  deck::Ellipse e;
  EXPECT_FALSE(ds::ProjectCircle(H, 0.525, &e));
}

TEST(RenderDeck, RingEdgeLiesOnTheProjectedConic) {
  for (double tilt : {0.0, 0.6, 1.0}) {
    const ds::Homography H = TiltedView(tilt, 0.5, 4.0);
    cv::Mat img(360, 640, CV_8UC1, cv::Scalar(128));
    cv::Mat cov;
    ASSERT_TRUE(ds::RenderDeck(ds::DeckPatternSpec{}, H, ds::DeckShading{}, &img, &cov));
    deck::Ellipse e;
    ASSERT_TRUE(ds::ProjectCircle(H, 0.525, &e));
    ASSERT_GT(e.b, 20);
    for (int i = 0; i < 72; ++i) {
      const double t = 2 * kPi * i / 72;
      const auto in = e.Scaled(0.95).PointAt(t), out = e.Scaled(1.05).PointAt(t);
      EXPECT_LT(img.at<std::uint8_t>(cvRound(in[1]), cvRound(in[0])), 60) << tilt << " " << i;
      EXPECT_GT(img.at<std::uint8_t>(cvRound(out[1]), cvRound(out[0])), 200) << tilt << " " << i;
    }
    EXPECT_GT(cv::countNonZero(cov), 0);
    EXPECT_EQ(img.at<std::uint8_t>(0, 0), 128);  // background untouched
  }
}

TEST(RenderDeck, FloatImagesAndOutOfViewDecks) {
  cv::Mat f(100, 100, CV_32FC1, cv::Scalar(10.0f));
  const ds::Homography H =
      ds::HomographyFromPose(100, 100, 49.5, 49.5, {1, 0, 0}, {0, 1, 0}, {0, 0, 3});
  ASSERT_TRUE(ds::RenderDeck(ds::DeckPatternSpec{}, H, ds::DeckShading{}, &f));
  EXPECT_LT(f.at<float>(50, 50), 60.0f);
  // Deck 20 m to the side: nothing drawn.
  cv::Mat g(100, 100, CV_8UC1, cv::Scalar(10)), cov;
  const ds::Homography Hs =
      ds::HomographyFromPose(100, 100, 49.5, 49.5, {1, 0, 0}, {0, 1, 0}, {20, 0, 3});
  ASSERT_TRUE(ds::RenderDeck(ds::DeckPatternSpec{}, Hs, ds::DeckShading{}, &g, &cov));
  EXPECT_EQ(cv::countNonZero(cov), 0);
  EXPECT_EQ(cv::countNonZero(g != 10), 0);
  // Unsupported image type.
  cv::Mat c3(10, 10, CV_8UC3);
  EXPECT_FALSE(ds::RenderDeck(ds::DeckPatternSpec{}, H, ds::DeckShading{}, &c3));
}

TEST(RenderDeck, CenterMarkerHookIsCalled) {
  ds::DeckPatternSpec s;
  s.center_square_side_m = 0.2;
  ds::DeckShading sh;
  sh.center_marker = [](double u, double) { return u < 0.5 ? 0.0 : 255.0; };
  const cv::Mat c = ds::RenderDeckPattern(s, 300, sh);
  ASSERT_FALSE(c.empty());
  EXPECT_LT(c.at<std::uint8_t>(150, 140), 30);
  EXPECT_GT(c.at<std::uint8_t>(150, 160), 225);
}

TEST(RenderDeck, AdaptiveSamplingGivesTheSameBytesAsFullSupersampling) {
  ds::DeckPatternSpec thin = ds::DeckPatternSpec::Thin();
  thin.border_width_m = 0.08;
  thin.center_square_side_m = 0.15;
  for (const ds::DeckPatternSpec& spec : {ds::DeckPatternSpec{}, thin}) {
    for (double tilt : {0.0, 0.7, 1.2}) {
      for (double d : {0.9, 3.0, 12.0}) {
        const ds::Homography H = TiltedView(tilt, 0.4, d, 0.1);
        ds::DeckShading fast, full;
        fast.white_level = full.white_level = 213.37;
        full.adaptive = false;
        cv::Mat a(360, 640, CV_8UC1, cv::Scalar(77)), b = a.clone(), ca, cb;
        ASSERT_TRUE(ds::RenderDeck(spec, H, fast, &a, &ca));
        ASSERT_TRUE(ds::RenderDeck(spec, H, full, &b, &cb));
        EXPECT_EQ(cv::countNonZero(a != b), 0) << tilt << " " << d;
        EXPECT_EQ(cv::countNonZero(ca != cb), 0) << tilt << " " << d;
      }
    }
  }
}
