// Arc extraction on synthetic drawn ellipses and polygons.
#include "deck/arcs/arc_extractor.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <opencv2/imgproc.hpp>

#include "deck_drawing.hpp"

namespace deck {
namespace {

struct Arcs {
  EdgeExtractor edges;
  ArcExtractor arcs;
  void Run(const cv::Mat& im) {
    edges.Extract(test::View(im), RectI{0, 0, im.cols, im.rows});
    arcs.Extract(edges.points(), edges.chains());
  }
};

TEST(ArcExtractor, DrawnEllipseGivesConvexArcsOnTheEllipseWithPolarity) {
  cv::Mat im(300, 400, CV_8UC1, cv::Scalar(210));
  const Ellipse truth{200, 150, 110, 60, 0.3};
  cv::ellipse(im, cv::Point2d(truth.cx, truth.cy), cv::Size2d(truth.a, truth.b),
              truth.theta_rad * 180 / M_PI, 0, 360, cv::Scalar(50), cv::FILLED, cv::LINE_AA);
  Arcs s;
  s.Run(im);
  ASSERT_FALSE(s.arcs.arcs().empty());
  double covered = 0;
  for (const Arc& a : s.arcs.arcs()) {
    EXPECT_EQ(a.polarity, kDarkInside);
    covered += a.length_px;
    for (int i = a.begin; i < a.end; ++i) {
      const EdgePoint& p = s.edges.points()[i];
      EXPECT_NEAR(NormalizedRadius(truth, p.x, p.y), 1.0, 0.03);
    }
  }
  EXPECT_GT(covered, 0.9 * 2 * M_PI * std::sqrt((110.0 * 110 + 60 * 60) / 2));

  // Inverted contrast: bright ellipse on dark ground.
  cv::Mat inv = 255 - im;
  s.Run(inv);
  ASSERT_FALSE(s.arcs.arcs().empty());
  for (const Arc& a : s.arcs.arcs()) EXPECT_EQ(a.polarity, kBrightInside);
}

TEST(ArcExtractor, StraightSidesAndCornersGiveNoArcs) {
  cv::Mat im(300, 400, CV_8UC1, cv::Scalar(210));
  const cv::Point poly[4] = {{60, 50}, {330, 70}, {300, 250}, {90, 230}};
  cv::fillConvexPoly(im, poly, 4, cv::Scalar(40), cv::LINE_AA);
  Arcs s;
  s.Run(im);
  EXPECT_GT(s.edges.points().size(), 500u);
  double len = 0;
  for (const Arc& a : s.arcs.arcs()) len += a.length_px;
  EXPECT_LT(len, 40.0) << "a quadrilateral should not yield long curved arcs";
}

TEST(ArcExtractor, WavyBoundaryIsSplitAtInflections) {
  // Dark region below y = 150 + 50 sin(x / 40): its boundary inflects every 40*pi px.
  cv::Mat im(300, 400, CV_8UC1, cv::Scalar(210));
  std::vector<cv::Point> poly;
  for (int x = 0; x < 400; ++x)
    poly.push_back(cv::Point(x, static_cast<int>(std::lround(150 + 50 * std::sin(x / 40.0)))));
  poly.push_back(cv::Point(399, 299));
  poly.push_back(cv::Point(0, 299));
  cv::fillPoly(im, std::vector<std::vector<cv::Point>>{poly}, cv::Scalar(40), cv::LINE_AA);
  Arcs s;
  s.Run(im);
  ASSERT_FALSE(s.arcs.arcs().empty());
  // One half period turns by 2*atan(50/40) = 1.79 rad; an arc across an inflection would turn
  // less than its length suggests but would contain both signs: check each arc stays within
  // one half period.
  for (const Arc& a : s.arcs.arcs()) {
    EXPECT_LT(a.total_turn_rad, 2.0);
    EXPECT_LT(std::abs(a.last.x - a.first.x), 1.25 * 40 * M_PI);  // a period is 2 * 40 * pi
  }
}

TEST(ArcParams, Validation) {
  ArcParams p;
  std::string why;
  EXPECT_TRUE(p.IsValid(&why));
  p.max_turn_rad = 4;
  EXPECT_FALSE(p.IsValid(&why));
  EXPECT_NE(why.find("max_turn_rad"), std::string::npos);
}

}  // namespace
}  // namespace deck
