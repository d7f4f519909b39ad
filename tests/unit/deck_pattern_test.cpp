// Deck verification accepts drawn decks (both variants) and rejects a plain ring, a plain
// ellipse and a filled disc; it judges around a sector hidden by an occluder (dark or grey, over
// the ring's outline) but not around a dark patch inside the ring alone.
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

// A bar of grey level `level` and width `width_px` from (x0, y0) to (x1, y1) over the image.
cv::Mat WithBar(cv::Mat im, cv::Point2d p0, cv::Point2d p1, int width_px, int level) {
  cv::line(im, p0, p1, cv::Scalar(level), width_px, cv::LINE_8);
  return im;
}

TEST(DeckVerifier, JudgesAroundASectorHiddenByALeg) {
  test::DeckDrawing d;
  const auto H = test::MakeHomography(320, 180, 90, 0.8, 0.4, 0.1);
  const Ellipse outer = test::OuterEllipse(H);
  DeckVerifier v;
  // A leg from near the centre out of the deck, covering about a third of the outline; both
  // a black one (darker than the ring's paint) and a grey one (between the ring and the white).
  for (int level : {20, 110}) {
    const cv::Mat im = WithBar(test::RenderDeck(d, H), cv::Point2d(320 + 30, 180 + 10),
                               cv::Point2d(320 + 400, 180 + 130), 140, level);
    const DeckVerification r = v.Verify(test::View(im), outer);
    EXPECT_TRUE(r.accepted) << "level " << level << " ring " << r.ring_score << " cross "
                            << r.cross_score << " occluded " << r.occluded_rays;
    EXPECT_GT(r.occluded_rays, 6) << "level " << level;
    EXPECT_LT(r.occluded_fraction(), 0.45) << "level " << level;
    // Judged around the hidden sector only: with hidden sectors off it fails.
    VerifyParams strict;
    strict.max_occluded_fraction = 0.0;
    const DeckVerification rs = DeckVerifier(DeckPattern(), strict).Verify(test::View(im), outer);
    EXPECT_FALSE(rs.accepted) << "level " << level << " ring " << rs.ring_score << " cross "
                              << rs.cross_score;
  }
}

TEST(DeckVerifier, DoesNotLeaveOutADarkPatchInsideTheRingAlone) {
  // A dark patch over the inner disc next to the ring, the outline seen all round: what an
  // ellipse fitted too small looks like. Its rays are judged (and fail), not left out.
  test::DeckDrawing d;
  const auto H = test::MakeHomography(320, 180, 90, 1.0, 0.0);
  cv::Mat im = test::RenderDeck(d, H);
  cv::ellipse(im, cv::Point(320, 180), cv::Size(70, 70), 0, -60, 60, cv::Scalar(30), cv::FILLED);
  const DeckVerification r = DeckVerifier().Verify(test::View(im), test::OuterEllipse(H));
  EXPECT_EQ(r.hidden_rays, 0);
  EXPECT_EQ(r.occluded_rays, 0);
  EXPECT_LT(r.ring_score, 0.8);
}

TEST(DeckVerifier, AHiddenSectorDoesNotExcuseAMissingCross) {
  // A plain ring without its cross, under a leg: judged around the leg, the cross test still
  // rejects it (the occluder is no licence to skip the pattern).
  test::DeckDrawing ring;
  ring.cross = false;
  const auto H = test::MakeHomography(320, 180, 90, 0.8, 0.4);
  const cv::Mat im =
      WithBar(test::RenderDeck(ring, H), cv::Point2d(350, 190), cv::Point2d(720, 310), 80, 20);
  EXPECT_FALSE(DeckVerifier().Verify(test::View(im), test::OuterEllipse(H)).accepted);
}

// The ring-normalised deck plane (outer edge = unit circle) to the image, for VerifyProjective.
Homography RingToImage(const cv::Matx33d& H) {
  const double c0 = test::kCanonSize / 2.0, R = test::kCanonR;
  const cv::Matx33d M = H * cv::Matx33d(R, 0, c0, 0, R, c0, 0, 0, 1);
  Homography out;
  for (int i = 0; i < 9; ++i) out[i] = M.val[i] / M.val[8];
  return out;
}

TEST(DeckVerifier, ProjectiveFrameAcceptsStrongPerspectiveAndRejectsNoCross) {
  test::DeckDrawing d;
  const auto H = test::MakeHomography(320, 180, 110, 0.5, 0.3, 0.35);
  const cv::Mat im = test::RenderDeck(d, H);
  DeckVerifier v;
  const DeckVerification r = v.VerifyProjective(test::View(im), RingToImage(H));
  EXPECT_TRUE(r.accepted) << "ring " << r.ring_score << " cross " << r.cross_score;
  // Exact under perspective: at least as good as the ellipse's affine frame.
  const DeckVerification ra = v.Verify(test::View(im), test::OuterEllipse(H));
  EXPECT_GE(r.ring_score, ra.ring_score);
  EXPECT_GE(r.confidence, ra.confidence - 1e-9) << "affine " << ra.confidence;
  test::DeckDrawing ring;
  ring.cross = false;
  const cv::Mat im2 = test::RenderDeck(ring, H);
  EXPECT_FALSE(v.VerifyProjective(test::View(im2), RingToImage(H)).accepted);
  // A degenerate homography gives an empty result, not a crash.
  EXPECT_FALSE(v.VerifyProjective(test::View(im), Homography{}).accepted);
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
  v = VerifyParams();
  v.max_occluded_fraction = 1.0;
  EXPECT_FALSE(v.IsValid(&why));
  EXPECT_NE(why.find("max_occluded_fraction"), std::string::npos);
  v = VerifyParams();
  v.min_occluded_sector_rays = 0;
  EXPECT_FALSE(v.IsValid(&why));
  EXPECT_NE(why.find("min_occluded_sector_rays"), std::string::npos);
}

}  // namespace
}  // namespace deck
