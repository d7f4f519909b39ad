// Planar pattern fit of the deck (private to the detector): when only a short arc of the ring is in
// view (a deck mostly out of the image), its ellipse fit extrapolates poorly, but the white
// square's edges and the ring's inner edge are seen too. The deck plane's homography is fitted to
// all of them at once: the outer and inner edges of the ring (concentric circles) and the four
// sides of the white square, sampled in the deck plane and aligned with the image's edges by
// robust Gauss-Newton (each sample searched along its projected normal for the strongest step
// of the expected sign). The fitted homography gives the whole ring's ellipse (`ImageOfCircle`)
// and is checked by `DeckVerifier::VerifyProjective`.
#pragma once

#include "deck/core/ellipse.hpp"
#include "deck/core/homography.hpp"
#include "deck/core/image_view.hpp"

namespace deck::internal {

struct PatternFitParams {
  /// Inner edge of the ring / outer edge (DeckPattern::ring_inner_ratio).
  double ring_inner_ratio = 0.81;
  /// Half side of the white square / outer radius of the ring (DeckPattern).
  double square_half_side_ratio = 1.43;
  /// Pixel-level sizes (edge blur, search step) in px of the image: the working factor.
  double px_scale = 1.0;
  /// Smallest step (grey levels) across 2 px_scale px taken as an edge.
  double min_step = 8.0;
  /// Weight (against at most 1 for an image edge sample) of each outer-ring sample out of view
  /// held to the candidate's ellipse: the visible arc and a side or two of the square leave the
  /// homography's perspective part poorly fixed, and the arc's own ellipse is the best guess
  /// for the rest of the ring. 0: free fit.
  double prior_weight = 0.25;
  /// Fit the centre lines of the cross's arms too (dark bars along the square's diagonals, each
  /// found by both of its edges). Off: measured on bench_border_cut seeds 3, 5, 7 and 11 it moved
  /// the match rate by -0.002..+0.005 and made one false positive on the 98 empty shared frames
  /// (session 4, issue 13); kept for the corner/arm seeding that should follow.
  bool cross_arms = false;
};

struct PatternFitResult {
  /// Deck plane in units of the ring's outer radius (centre at the origin, square sides along
  /// the axes) -> image px.
  Homography H{};
  /// Samples of the ring's outer edge and of the square in the image, and those on an edge after
  /// the fit.
  int ring_seen = 0, ring_inliers = 0;
  int square_seen = 0, square_inliers = 0;
  int cross_seen = 0, cross_inliers = 0;
  /// Fit score: inliers over all groups.
  int score = 0;
};

/// Fits the pattern starting from `init`, the candidate outer edge of the ring (full-image px),
/// trying several in-plane rotations of the square (and `cross_angle_rad`, the verifier's
/// strongest cross line in init's normalised frame, when >= 0). Returns false when no fit has
/// enough evidence in the image. Never allocates, never throws.
bool FitPattern(const ImageView& im, const Ellipse& init, double cross_angle_rad,
                const PatternFitParams& p, PatternFitResult* out) noexcept;

}  // namespace deck::internal
