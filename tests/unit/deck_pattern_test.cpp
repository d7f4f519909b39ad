// Deck verification accepts drawn decks (both variants) and rejects a plain ring, a plain
// ellipse and a filled disc.
#include "deck/verify/deck_pattern.hpp"

#include <gtest/gtest.h>

#include "deck_drawing.hpp"

namespace deck {
namespace {

DeckVerification VerifyDrawn(const test::DeckDrawing& d, const cv::Matx33d& H) {
  const cv::Mat im = test::RenderDeck(d, H);
  DeckVerifier v;
  return v.Verify(test::View(im), test::OuterEllipse(H));
}

TEST(DeckVerifier, AcceptsDrawnDeckFrontalAndTilted) {
  test::DeckDrawing d;
  for (double tilt : {1.0, 0.6, 0.4}) {
    const auto H = test::MakeHomography(320, 180, 90, tilt, 0.4, 0.1);
    const DeckVerification r = VerifyDrawn(d, H);
    EXPECT_TRUE(r.accepted) << "tilt " << tilt << " ring " << r.ring_score << " cross "
                            << r.cross_score;
    EXPECT_GT(r.confidence, 0.8);
  }
}

TEST(DeckVerifier, AcceptsThinVariantWithDefaults) {
  test::DeckDrawing d;
  d.ring_inner_ratio = 0.955;
  d.arm_width_ratio = 0.03;
  const auto H = test::MakeHomography(320, 180, 110, 0.7, 0.2);
  const DeckVerification r = VerifyDrawn(d, H);
  EXPECT_TRUE(r.accepted) << "ring " << r.ring_score << " cross " << r.cross_score;
  // and with the preset
  const cv::Mat im = test::RenderDeck(d, H);
  DeckVerifier thin(DeckPattern::ThinRing());
  EXPECT_TRUE(thin.Verify(test::View(im), test::OuterEllipse(H)).accepted);
}

TEST(DeckVerifier, AcceptsPartialViewAtTheBorder) {
  test::DeckDrawing d;
  const auto H = test::MakeHomography(590, 180, 100, 0.8, 0.3);  // a third out of the image
  const DeckVerification r = VerifyDrawn(d, H);
  EXPECT_TRUE(r.accepted) << "ring " << r.ring_score << " cross " << r.cross_score;
}

TEST(DeckVerifier, RejectsPlainRingPlainEllipseAndDisc) {
  const auto H = test::MakeHomography(320, 180, 90, 0.7, 0.4);
  test::DeckDrawing ring;
  ring.cross = false;
  EXPECT_FALSE(VerifyDrawn(ring, H).accepted) << "ring without cross";
  test::DeckDrawing outline;  // a thin dark ellipse outline on white: no ring band inside
  outline.cross = false;
  outline.ring_inner_ratio = 0.99;
  EXPECT_FALSE(VerifyDrawn(outline, H).accepted) << "plain ellipse";
  test::DeckDrawing disc;  // filled dark disc
  disc.cross = false;
  disc.ring_inner_ratio = 0.41;
  EXPECT_FALSE(VerifyDrawn(disc, H).accepted) << "filled disc";
  test::DeckDrawing nothing;  // white square only
  nothing.ring = false;
  nothing.cross = false;
  EXPECT_FALSE(VerifyDrawn(nothing, H).accepted) << "blank square";
}

TEST(DeckPattern, Validation) {
  std::string why;
  EXPECT_TRUE(DeckPattern().IsValid(&why));
  EXPECT_TRUE(DeckPattern::ThinRing().IsValid(&why));
  DeckPattern p;
  p.ring_inner_ratio = 1.2;
  EXPECT_FALSE(p.IsValid(&why));
  EXPECT_NE(why.find("ring_inner_ratio"), std::string::npos);
  VerifyParams v;
  EXPECT_TRUE(v.IsValid(&why));
  v.rays = 4;
  EXPECT_FALSE(v.IsValid(&why));
  EXPECT_NE(why.find("rays"), std::string::npos);
}

}  // namespace
}  // namespace deck
