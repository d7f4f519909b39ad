// The general ellipse detector on drawn scenes: all ellipses with scores, border-cut and
// occluded ones, polarity filter, nothing on blank frames.
#include "deck/ellipses/ellipse_detector.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <opencv2/imgproc.hpp>

#include "deck_drawing.hpp"

namespace deck {
namespace {

void Draw(cv::Mat* im, const Ellipse& e, int value) {
  cv::ellipse(*im, cv::Point2d(e.cx, e.cy), cv::Size2d(e.a, e.b), e.theta_rad * 180 / M_PI, 0, 360,
              cv::Scalar(value), cv::FILLED, cv::LINE_AA);
}

const ScoredEllipse* Find(const std::vector<ScoredEllipse>& r, const Ellipse& want) {
  for (const ScoredEllipse& s : r) {
    const Ellipse g = s.ellipse.Canonical(), w = want.Canonical();
    if (std::hypot(g.cx - w.cx, g.cy - w.cy) < 1.0 && std::abs(g.a - w.a) < 1.0 &&
        std::abs(g.b - w.b) < 1.0)
      return &s;
  }
  return nullptr;
}

TEST(EllipseDetector, FindsEveryDrawnEllipseIncludingBorderCutAndOccluded) {
  cv::Mat im(360, 640, CV_8UC1, cv::Scalar(200));
  const Ellipse a{150, 120, 70, 40, 0.3};
  const Ellipse b{420, 200, 60, 55, 1.2};
  const Ellipse cut{600, 300, 90, 60, 0.1};  // runs out of the image on the right and bottom
  Draw(&im, a, 40);
  Draw(&im, b, 40);
  Draw(&im, cut, 40);
  cv::rectangle(im, cv::Rect(400, 120, 45, 50), cv::Scalar(200), cv::FILLED);  // occludes b
  for (int ds : {1, 2}) {
    EllipseDetectorParams p;
    p.downscale = ds;
    EllipseDetector det(p);
    EllipseDetectorStats st;
    const auto& r = det.Detect(test::View(im), RectI{0, 0, im.cols, im.rows}, &st);
    for (const Ellipse* e : {&a, &b, &cut}) {
      const ScoredEllipse* s = Find(r, *e);
      ASSERT_NE(s, nullptr) << "downscale " << ds << " missed ellipse at " << e->cx;
      EXPECT_EQ(s->polarity, kDarkInside);
      EXPECT_GT(s->score, 0.6);
    }
    EXPECT_LT(Find(r, cut)->visible_fraction, 0.8);
    EXPECT_GT(st.candidates, 0);
  }
}

TEST(EllipseDetector, PolarityFilterAndBlankFrames) {
  cv::Mat im(240, 320, CV_8UC1, cv::Scalar(60));
  const Ellipse e{160, 120, 60, 40, 0.5};
  Draw(&im, e, 220);  // bright inside
  EllipseDetectorParams p;
  p.polarity = kDarkInside;
  EllipseDetector dark(p);
  EXPECT_EQ(Find(dark.Detect(test::View(im), RectI{0, 0, 320, 240}), e), nullptr);
  p.polarity = kBrightInside;
  EllipseDetector bright(p);
  EXPECT_NE(Find(bright.Detect(test::View(im), RectI{0, 0, 320, 240}), e), nullptr);
  const ScoredEllipse s = bright.Score(e, kBrightInside);
  EXPECT_GT(s.support, 0.9);
  cv::Mat blank(240, 320, CV_8UC1, cv::Scalar(128));
  EXPECT_TRUE(bright.Detect(test::View(blank), RectI{0, 0, 320, 240}).empty());
}

TEST(EllipseDetectorParams, Validation) {
  EllipseDetectorParams p;
  std::string why;
  EXPECT_TRUE(p.IsValid(&why));
  p.downscale = 3;
  EXPECT_FALSE(p.IsValid(&why));
  EXPECT_NE(why.find("downscale"), std::string::npos);
  p = EllipseDetectorParams();
  p.validation.min_support = 0;
  EXPECT_FALSE(p.IsValid(&why));
  EXPECT_NE(why.find("min_support"), std::string::npos);
}

}  // namespace
}  // namespace deck
