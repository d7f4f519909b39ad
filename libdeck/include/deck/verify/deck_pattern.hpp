/// \file
/// \brief Deck pattern and its verifier: is this ellipse the outer edge of the deck's black ring?
///
/// The verifier samples the image in the ellipse's affine-normalised frame (the ellipse maps to
/// the unit circle). Along rays it expects a dark ring just inside radius 1 with bright paint on
/// both sides (white surround outside, white disc inside); on circles inside the ring it expects
/// two dark lines through the centre (the cross). Every test is local and relative (contrast
/// of a ray against its own white), so glare and shadows only cost the rays they cover, and
/// samples outside the image are skipped, so partial views are verified on their visible part.
///
/// Occlusion: a failing ray where the deck's white is not seen on a side of the ring (a dark
/// object over it, a leg or a pole, hides that edge of the ring) or where the ring is as bright as
/// the white and the white saturates (glare) is a hidden ray. Runs of hidden rays (at most
/// `max_occluded_sectors` sectors of at least `min_occluded_sector_rays` rays, in all at most
/// `max_occluded_fraction` of the visible rays) are left out of the ring score and their directions
/// out of the cross test, so a deck with a sector hidden is judged on the rest; scattered failing
/// rays stay failures.
///
/// `VerifyProjective` runs the same tests through a homography of the ring-normalised deck
/// plane (exact under perspective, e.g. after the pattern fit of `DeckDetector`).
///
/// \code
///   deck::DeckVerifier verifier(deck::DeckPattern::Mbzirc());
///   deck::DeckVerification v = verifier.Verify(view, candidate);
///   if (v.accepted) use(v.confidence);
/// \endcode
#pragma once

#include <string>

#include "deck/core/ellipse.hpp"
#include "deck/core/homography.hpp"
#include "deck/core/image_view.hpp"

namespace deck {

/// Geometry of the landing pattern, in units of the outer radius of the black ring.
struct DeckPattern {
  /// Inner edge of the black ring / outer edge. MBZIRC: 0.81 (0.78-0.84 seen). The verifier
  /// looks for the dark band between ring_inner_ratio and 1, so a thinner ring (larger ratio)
  /// still passes with the default; set it to describe the pattern more tightly.
  double ring_inner_ratio = 0.81;
  /// Width of one cross arm / outer radius. MBZIRC ~0.12; thin variant ~0.03. Informative:
  /// the cross test adapts to the arm width it sees.
  double cross_arm_width_ratio = 0.12;
  /// Half side of the white square / outer radius of the ring (the square's sides run along the
  /// cross's bisectors). MBZIRC: 0.75 m / 0.525 m = 1.43. Used by the detector's planar pattern
  /// fit (`DeckDetectorParams::pattern_fit`). Range (1, 3].
  double square_half_side_ratio = 1.43;
  /// The white surround extends at least this far (outer radii) on every side. Range (1, 2].
  double surround_ratio = 1.12;
  /// Smallest angle between the two cross lines in the normalised frame, rad (90 deg ideal,
  /// perspective changes it). Range (0, pi/2].
  double min_cross_angle_rad = 0.8;

  bool IsValid(std::string* why) const;
  /// The MBZIRC 2017 deck (default).
  static DeckPattern Mbzirc() { return DeckPattern(); }
  /// The thinner variant (gascola_target): ring 0.94-0.97, thin cross. Verified by the default
  /// too; this preset tightens the geometry.
  static DeckPattern ThinRing() {
    DeckPattern p;
    p.ring_inner_ratio = 0.94;
    p.cross_arm_width_ratio = 0.03;
    return p;
  }
};

/// Thresholds of the verifier.
struct VerifyParams {
  /// Rays sampled around the ring. Range [16, 512].
  int rays = 64;
  /// Angles sampled on each circle of the cross test. Range [32, 1024].
  int cross_angles = 128;
  /// Smallest contrast (grey levels) between a ray's white and its ring sample. Range >= 0.
  double min_contrast = 12.0;
  /// ... and relative to the ray's white level. Range [0, 1).
  double min_relative_contrast = 0.08;
  /// Smallest fraction of the visible rays showing the ring. Range (0, 1].
  double min_ring_fraction = 0.68;
  /// Smallest ring fraction when the cross region is outside the image (ring-only decision).
  double min_ring_only_fraction = 0.75;
  /// Smallest fraction of the rays inside the image. Range (0, 1].
  double min_visible_fraction = 0.25;
  /// Smallest cross score (darkness of the weaker cross line relative to half the ring
  /// contrast, clamped to [0, 1]). Range [0, 1].
  double min_cross_score = 0.7;
  /// Largest fraction of the visible rays whose part of the ring's outline may be left out as
  /// hidden (see the file comment), [0, 1); 0 judges every visible ray. More hidden than this:
  /// every ray is judged.
  double max_occluded_fraction = 0.45;
  /// Smallest ring fraction (of the rays judged) when some rays were left out as hidden: the
  /// rest of an occluded deck's ring is clean, a texture's is not. (0, 1].
  double min_ring_fraction_hidden = 0.85;
  /// Smallest cross score when some rays were left out as hidden: the occluder usually lies
  /// over part of the cross too, and the arms left in view are judged against a stricter ring
  /// (min_ring_fraction_hidden). [0, 1].
  double min_cross_score_hidden = 0.35;
  /// Hidden sectors are only left out when the passing rays' median ring contrast is at least
  /// this fraction of the deck's white level W (a black ring on white paint, not a faint
  /// texture; a thin ring blurred at a small scale keeps about a third of W), [0, 1].
  double min_occlusion_contrast = 0.25;
  /// Smallest fraction of the visible rays left to judge after the hidden ones (outline hidden,
  /// or only the inner disc hidden) are left out, (0, 1]; fewer: every ray is judged.
  double min_judged_fraction = 0.25;
  /// Shortest run of consecutive hidden rays taken as a hidden sector, rays, [1, rays].
  int min_occluded_sector_rays = 3;
  /// Most hidden sectors left out (a leg or glare hides one, a pole across the ring two), >= 0.
  int max_occluded_sectors = 2;

  bool IsValid(std::string* why) const;
};

/// Result of verifying one candidate.
struct DeckVerification {
  bool accepted = false;
  double confidence = 0.0;       ///< in [0, 1]: mean of ring and cross scores
  double ring_score = 0.0;       ///< fraction of the visible, not hidden rays showing the ring
  double cross_score = 0.0;      ///< [0, 1]
  double ring_contrast = 0.0;    ///< median white - ring over passing rays, grey levels
  double cross_angle_rad = 0.0;  ///< direction of the strongest cross line, normalised frame
  int visible_rays = 0;
  /// Visible rays left out of the ring score because their part of the ring's outer outline is
  /// hidden (an occluder or glare over it).
  int occluded_rays = 0;
  /// All rays left out as hidden: occluded_rays plus those where only the inner disc is hidden
  /// (the outer edge seen).
  int hidden_rays = 0;
  /// Fraction of the visible rays whose outline is hidden (occluded_rays / visible_rays).
  double occluded_fraction() const {
    return visible_rays > 0 ? static_cast<double>(occluded_rays) / visible_rays : 0.0;
  }
};

class DeckVerifier {
 public:
  explicit DeckVerifier(const DeckPattern& pattern = DeckPattern(),
                        const VerifyParams& params = VerifyParams());
  /// `outer` is the candidate outer edge of the black ring, full-image px. `px_scale`: the
  /// size of the pixel-level margins kept between samples and edges (blur), in px of `image`:
  /// 1 for a frame at the reference resolution, k for one k times larger. Never throws, never
  /// allocates.
  DeckVerification Verify(const ImageView& image, const Ellipse& outer,
                          double px_scale = 1.0) const noexcept;
  /// The same tests through `H_img_ring`: the deck plane in units of the ring's outer radius
  /// (outer edge = unit circle, centre at the origin, the cross on the diagonals of the square's
  /// axes) to image px.
  DeckVerification VerifyProjective(const ImageView& image, const Homography& H_img_ring,
                                    double px_scale = 1.0) const noexcept;

  const DeckPattern& pattern() const { return pattern_; }
  const VerifyParams& params() const { return params_; }

 private:
  template <class Frame>
  DeckVerification VerifyIn(const ImageView& image, const Frame& frame, double bmin) const noexcept;
  DeckPattern pattern_;
  VerifyParams params_;
};

}  // namespace deck
