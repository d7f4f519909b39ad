// DeckDetector on drawn decks under homographies (incl. border-cut and occluded), ROI, and
// frames without a deck (blank, noise, plain ring).
#include "deck/detector.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <opencv2/core.hpp>

#include "deck_drawing.hpp"

namespace deck {
namespace {

struct Case {
  double cx, cy, r, tilt, rot, persp;
};

void ExpectMatches(const DeckDetection& d, const Ellipse& truth, const char* what) {
  ASSERT_TRUE(d.found) << what;
  const Ellipse g = d.ellipse.Canonical(), t = truth.Canonical();
  EXPECT_LT(std::hypot(g.cx - t.cx, g.cy - t.cy), 1.0) << what;
  EXPECT_NEAR(g.a, t.a, 0.03 * t.a) << what;
  EXPECT_NEAR(g.b, t.b, 0.03 * t.b) << what;
  EXPECT_GE(d.confidence, 0.5) << what;
}

TEST(DeckDetector, FindsDrawnDeckUnderHomographies) {
  DeckDetector det;
  const Case cases[] = {{320, 180, 80, 1.0, 0.0, 0.0},
                        {300, 170, 60, 0.6, 0.7, 0.2},
                        {250, 200, 110, 0.45, -0.3, 0.3},
                        {400, 150, 25, 0.8, 1.1, 0.0},
                        {330, 190, 150, 0.9, 0.2, 0.1}};
  for (const Case& c : cases) {
    const auto H = test::MakeHomography(c.cx, c.cy, c.r, c.tilt, c.rot, c.persp);
    const cv::Mat im = test::RenderDeck(test::DeckDrawing(), H);
    DetectionStats st;
    const DeckDetection d = det.Detect(test::View(im), &st);
    ExpectMatches(d, test::OuterEllipse(H), "drawn deck");
    EXPECT_FALSE(d.border_cut);
    EXPECT_GT(st.edge_pixels, 0);
    EXPECT_GE(st.verified, 1);
  }
}

TEST(DeckDetector, FindsBorderCutDeck) {
  DeckDetector det;
  const Case cases[] = {
      {600, 180, 90, 0.8, 0.3, 0.1}, {300, 20, 100, 0.6, 0.2, 0.0}, {40, 300, 90, 0.9, -0.4, 0.0}};
  for (const Case& c : cases) {
    const auto H = test::MakeHomography(c.cx, c.cy, c.r, c.tilt, c.rot, c.persp);
    const cv::Mat im = test::RenderDeck(test::DeckDrawing(), H);
    const DeckDetection d = det.Detect(test::View(im));
    const Ellipse t = test::OuterEllipse(H);
    ASSERT_FALSE(InsideImage(t, im.cols, im.rows));
    ExpectMatches(d, t, "border-cut deck");
    EXPECT_TRUE(d.border_cut);
  }
}

TEST(DeckDetector, FindsDeckWithASectorHiddenByALegOrAPole) {
  // About a third of the ring's outline under a dark leg (to the centre) or a grey pole
  // (across): the verifier judges around the hidden sector, and the reported support is that of
  // the part not hidden.
  DeckDetector det;
  const auto H = test::MakeHomography(300, 180, 90, 0.8, 0.4, 0.1);
  const Ellipse truth = test::OuterEllipse(H);
  cv::Mat leg = test::RenderDeck(test::DeckDrawing(), H);
  cv::line(leg, cv::Point(330, 190), cv::Point(700, 310), cv::Scalar(25), 100, cv::LINE_8);
  const DeckDetection dl = det.Detect(test::View(leg));
  ExpectMatches(dl, truth, "leg");
  EXPECT_GT(dl.verification.occluded_rays, 0);
  EXPECT_GE(dl.support, det.params().min_support);
  DeckDetectorParams strict;
  strict.verify.max_occluded_fraction = 0.0;  // every visible ray judged: the leg deck is lost
  EXPECT_FALSE(DeckDetector(strict).Detect(test::View(leg)).found);
  cv::Mat pole = test::RenderDeck(test::DeckDrawing(), H);
  cv::line(pole, cv::Point(150, -40), cv::Point(470, 400), cv::Scalar(100), 45, cv::LINE_8);
  const DeckDetection dp = det.Detect(test::View(pole));
  ExpectMatches(dp, truth, "pole");
  EXPECT_GT(dp.verification.occluded_rays, 0);
}

TEST(DeckDetector, RoiDetectionReportsFullImageCoordinates) {
  DeckDetector det;
  const auto H = test::MakeHomography(420, 200, 60, 0.7, 0.5, 0.1);
  const cv::Mat im = test::RenderDeck(test::DeckDrawing(), H);
  const DeckDetection d = det.Detect(test::View(im), RectI{300, 80, 240, 240});
  ExpectMatches(d, test::OuterEllipse(H), "roi");
  EXPECT_FALSE(det.Detect(test::View(im), RectI{0, 0, 200, 200}).found);
}

TEST(DeckDetector, NothingOnBlankNoiseOrPlainRing) {
  DeckDetector det;
  cv::Mat blank(360, 640, CV_8UC1, cv::Scalar(128));
  EXPECT_FALSE(det.Detect(test::View(blank)).found);
  cv::Mat noise(360, 640, CV_8UC1);
  cv::RNG rng(5);
  rng.fill(noise, cv::RNG::UNIFORM, 0, 256);
  EXPECT_FALSE(det.Detect(test::View(noise)).found);
  test::DeckDrawing ring;
  ring.cross = false;
  const cv::Mat im = test::RenderDeck(ring, test::MakeHomography(320, 180, 80, 0.8, 0.2));
  EXPECT_FALSE(det.Detect(test::View(im)).found);
  EXPECT_FALSE(det.Detect(ImageView()).found);
  EXPECT_FALSE(det.Detect(test::View(blank), RectI{-50, -50, 20, 20}).found);
}

TEST(DeckDetector, Deterministic) {
  DeckDetector a, b;
  const auto H = test::MakeHomography(300, 170, 70, 0.6, 0.7, 0.2);
  const cv::Mat im = test::RenderDeck(test::DeckDrawing(), H);
  const DeckDetection x = a.Detect(test::View(im)), y = b.Detect(test::View(im));
  const DeckDetection z = a.Detect(test::View(im));
  ASSERT_TRUE(x.found);
  EXPECT_EQ(x.ellipse.cx, y.ellipse.cx);
  EXPECT_EQ(x.ellipse.b, y.ellipse.b);
  EXPECT_EQ(x.ellipse.cx, z.ellipse.cx);
  EXPECT_EQ(x.confidence, z.confidence);
}

TEST(DeckDetectorParams, ValidationNamesTheField) {
  DeckDetectorParams p;
  std::string why;
  EXPECT_TRUE(p.IsValid(&why));
  p.ellipses.edges.low_threshold = 0;
  EXPECT_FALSE(p.IsValid(&why));
  EXPECT_NE(why.find("low_threshold"), std::string::npos);
  p = DeckDetectorParams();
  p.verify.min_cross_score = 2;
  EXPECT_FALSE(p.IsValid(&why));
  EXPECT_NE(why.find("min_cross_score"), std::string::npos);
  EXPECT_FALSE(p.ToList().empty());
}

}  // namespace
}  // namespace deck
