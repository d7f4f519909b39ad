// Edge stage on drawn shapes: positions, gradient direction and chains.
#include "deck/edges/edge_extractor.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <opencv2/imgproc.hpp>

#include "deck_drawing.hpp"

namespace deck {
namespace {

TEST(EdgeExtractor, DarkDiscGivesOneChainOnItsBoundaryWithOutwardGradient) {
  cv::Mat im(200, 300, CV_8UC1, cv::Scalar(220));
  cv::circle(im, cv::Point(150, 100), 50, cv::Scalar(40), cv::FILLED, cv::LINE_AA);
  EdgeExtractor ex;
  EdgeStats st;
  ex.Extract(test::View(im), RectI{0, 0, im.cols, im.rows}, &st);
  ASSERT_GE(st.chains, 1);
  EXPECT_GT(st.edge_pixels, 250);
  int n = 0;
  double worst = 0, cos_min = 1;
  for (const EdgePoint& p : ex.points()) {
    const double dx = p.x - 150, dy = p.y - 100, r = std::hypot(dx, dy);
    worst = std::max(worst, std::abs(r - 50));
    const double g = std::hypot(p.gx, p.gy);
    cos_min = std::min(cos_min, (p.gx * dx + p.gy * dy) / (g * r));  // gradient points outward
    ++n;
  }
  EXPECT_GT(n, 250);
  EXPECT_LT(worst, 1.0);
  EXPECT_GT(cos_min, 0.9);
}

TEST(EdgeExtractor, RoiCoordinatesAreFullImageAndBlankGivesNothing) {
  cv::Mat im(200, 300, CV_8UC1, cv::Scalar(128));
  EdgeExtractor ex;
  EdgeStats st;
  ex.Extract(test::View(im), RectI{0, 0, im.cols, im.rows}, &st);
  EXPECT_EQ(st.edge_pixels, 0);
  EXPECT_TRUE(ex.chains().empty());
  cv::rectangle(im, cv::Rect(200, 120, 40, 40), cv::Scalar(10), cv::FILLED);
  ex.Extract(test::View(im), RectI{150, 80, 140, 110}, &st);
  ASSERT_FALSE(ex.points().empty());
  for (const EdgePoint& p : ex.points()) {
    EXPECT_GE(p.x, 198.0f);
    EXPECT_LE(p.x, 241.0f);
    EXPECT_GE(p.y, 118.0f);
    EXPECT_LE(p.y, 161.0f);
  }
  EXPECT_TRUE(ex.IsEdge(static_cast<int>(std::lround(ex.points()[0].x)),
                        static_cast<int>(std::lround(ex.points()[0].y))));
}

TEST(EdgeParams, Validation) {
  EdgeParams p;
  std::string why;
  EXPECT_TRUE(p.IsValid(&why));
  p.high_threshold = p.low_threshold - 1;
  EXPECT_FALSE(p.IsValid(&why));
  EXPECT_NE(why.find("high_threshold"), std::string::npos);
}

}  // namespace
}  // namespace deck
