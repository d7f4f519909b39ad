/// \file
/// \brief `CloseRangeEstimator`: the deck's centre when the deck fills the view.
///
/// Close to the deck the ring leaves the image and the ellipse detector has nothing to fit.
/// This stage finds the deck centre from what stays visible:
/// - the black cross: the frame is box-downscaled, split dark/bright by Otsu's threshold and
///   a chamfer distance to the nearest bright pixel is computed (all three written here over
///   buffers the object holds, so that nothing is allocated per frame). The cross centre is
///   the dark point farthest from any bright pixel (where the arms cross the inscribed circle
///   is about 0.7 of the arm width, against 0.5 along an arm and less on the ring); a
///   candidate is kept when a circle around it meets 2-4 dark arms of the expected angular
///   width, 90 degrees apart, and its position is refined to the point about which the dark
///   pixels of a central disc balance (point symmetry of the cross);
/// - the white square's outline (on the same work image): straight sides fitted by a
///   deterministic RANSAC on thin gradient edges (refined to sub-pixel, checked for contrast,
///   for the deck on their bright side, against the ring and cross), corners where adjacent
///   sides meet at ~90 deg; four sides give the centre as the intersection of the diagonals
///   (projectively exact), three sides (the middle one's corners in view) from the square's
///   proportions and the parallel sides' vanishing point; fewer sides give corners only;
/// - the ring ellipse (whole or a border-cut arc, from the detector or the tracker): its centre;
/// - optionally an AprilTag at the deck centre (`AprilTagFiducial`).
///
/// Each source found gives a centre and a 1-sigma std (`by_source`). They are gated for
/// consistency (a source more than `fusion_gate_sigmas` combined sigmas from the reference, the
/// source most others agree with, ties to the most certain, is rejected and flagged in
/// `sources_rejected`) and the rest are averaged with weights 1 / std^2: `center_*` is the fused
/// centre, `center_std_px` its std, `source` the largest-weight contributor.
///
/// \code
///   deck::CloseRangeEstimator est;                    // defaults: 640x360-class images
///   deck::CloseRangeEstimate c;
///   est.Estimate(view, ring_or_null, &c);              // ring: tracker ellipse, may be null
///   if (c.found) steer_to(c.center_x_px, c.center_y_px);   // fused; c.center_std_px
///   if (c.rejected(deck::CenterSource::kRing)) ...;      // the ring disagreed with the rest
/// \endcode
///
/// Estimate is noexcept and deterministic; its working images are held by the object (no
/// allocation once warm, except inside libapriltag when the tag is enabled). One per thread.
#pragma once

#include <memory>
#include <string>

#include "deck/core/ellipse.hpp"
#include "deck/core/image_view.hpp"
#include "deck/track/apriltag_fiducial.hpp"

namespace deck {

struct CloseRangeParams {
  /// Longer image side, px, that the size-like params below (min_arm_half_width_px,
  /// min_square_side_px) refer to: for a frame of another size they are scaled by
  /// max(width, height) / this, [64, 8192].
  double reference_size_px = 640.0;
  /// The work image is downscaled so that its width is at most this, px, [80, 4096]. The
  /// cross at close range is tens of pixels wide: 320 keeps it at several px and costs little.
  int work_width_px = 320;
  /// Smallest cross arm half-width accepted, px of the reference frame, > 0.
  double min_arm_half_width_px = 3.0;
  /// Shadows: when the pixels below Otsu's threshold split again into two classes whose means
  /// differ by more than this, grey levels (> 0), the darker class alone is the paint (the other
  /// is white paint in a cast shadow).
  double shadow_split_gap = 60.0;
  /// Fewest dark arms the circle around a cross candidate must meet, [2, 4]. 2 admits a
  /// cross whose other arms are out of view (the two seen must then be about 90 deg apart).
  int min_arms = 3;
  /// Radius of the arm test circle, in units of the candidate's inscribed radius, [1.2, 4].
  double arm_circle_scale = 2.2;
  /// Radius of the centring disc, in units of the inscribed radius, [1, 4].
  double centroid_disc_scale = 2.0;
  /// Refine the centre further as the intersection of the arms' midlines (chord midpoints
  /// across each arm, one line per pair of opposite arms): removes the pull of perspective
  /// and shadows on the balance point. The balance point is kept when fewer than two lines fit.
  bool arm_lines = true;
  /// With a ring given and no cross found, search again with the image border counted as
  /// dark and two arms enough (the cross centre at the border, half the cross out of view).
  bool border_pass = true;
  /// Candidates (distance-transform maxima, largest first) tested per frame, [1, 64].
  int max_candidates = 8;
  /// When a ring ellipse is given, a cross farther than this fraction of its semi-minor axis
  /// from the ellipse centre is ignored, (0, 2].
  double max_cross_ring_offset = 0.5;
  /// Look for the white square's sides and corners.
  bool use_square = true;
  /// Also look for the square when the cross was found. Off by default: the cross is the more
  /// precise source and the square's line search costs several ms on cluttered real frames
  /// (measured 2.4 -> 6-10 ms per call at p90 on the shared frames), so the square is the
  /// fallback for views where the cross is out of sight or hidden.
  bool square_with_cross = false;
  /// Shortest visible run of a square side accepted, px of the reference frame, [8, 4096].
  double min_square_side_px = 40.0;
  /// Least grey-level step across a square side (inner white minus outer), (0, 255).
  double square_min_contrast = 25.0;
  /// Consistency gate of the fusion, in combined sigmas sqrt(s_i^2 + s_ref^2), [1, 20].
  double fusion_gate_sigmas = 3.0;
  /// Error the per-source models below leave out on a real camera (lens distortion, JPEG,
  /// worn paint), px, [0, 20]: added in quadrature to every source's std in the fusion, in
  /// `center_std_px` and in the tracker's filter update. `by_source` keeps the model's own std
  /// (measured on synthesized descents, where 0 is exact).
  double model_std_px = 0.5;
  /// Deck proportions (MBZIRC: 1.5 m square, 0.525 m ring outer radius, 0.125 m cross arms):
  /// square side / ring outer radius, (1, 10], used to reject squares of the wrong size.
  double square_side_per_ring_radius = 1.5 / 0.525;
  /// 1-sigma of each source's centre, px, as floor + k * size^2 (perspective makes the errors
  /// grow with the square of the feature's image size). Measured on the synthesized descents
  /// (tests/unit/close_range_test.cpp prints the error / std ratios); real frames will be worse.
  /// Cross: size = inscribed radius at the centre, px.
  double cross_std_floor_px = 0.01;
  double cross_std_per_hw2 = 0.00018;
  /// Ring: size = semi-minor axis, px (the ellipse centre is not the deck centre under
  /// perspective, and a tracked ellipse of a ring cut by the border drifts).
  double ring_std_floor_px = 0.3;
  double ring_std_per_axis2 = 0.00033;
  /// Square, four sides: floor + fraction of the mean side; three sides: side |AB| times
  /// (square3_std_per_side + square3_std_per_perspective * |AB| / (2 |MV|)), V the vanishing
  /// point of the two parallel sides and M the middle of AB (a tilted deck errs more).
  double square4_std_floor_px = 0.02;
  double square4_std_per_side = 0.00005;
  double square3_std_per_side = 0.010;
  double square3_std_per_perspective = 0.5;
  /// AprilTag centre, px.
  double tag_std_px = 0.5;
  /// Use the AprilTag at the deck centre when found.
  bool use_apriltag = false;
  AprilTagParams apriltag;
  /// Camera intrinsics for the tag's pose; left at zero (invalid), the pose is not computed.
  CameraIntrinsics intrinsics;

  bool IsValid(std::string* why) const;
};

/// Which feature gave the centre (the values index `CloseRangeEstimate::by_source`).
enum class CenterSource { kNone, kCross, kRing, kAprilTag, kSquare };
constexpr int kCenterSourceCount = 5;
const char* ToString(CenterSource s);
/// Bit of a source in `CloseRangeEstimate::sources_used` / `sources_rejected`.
constexpr unsigned SourceBit(CenterSource s) { return 1u << static_cast<unsigned>(s); }

/// One source's own centre estimate.
struct CenterCandidate {
  bool available = false;
  double x_px = 0.0, y_px = 0.0;  ///< full-image px
  double std_px = 0.0;            ///< 1-sigma, px
};

struct CloseRangeEstimate {
  bool found = false;
  double center_x_px = 0.0, center_y_px = 0.0;  ///< the deck centre, full-image px
  /// 1-sigma uncertainty of the centre, px (isotropic), > 0 when found: that of the fused
  /// sources, 1 / sqrt(sum 1 / std_i^2). The tracker weighs the centre by it.
  double center_std_px = 0.0;
  CenterSource source = CenterSource::kNone;  ///< the largest-weight contributor
  /// Every source's own centre, indexed by `static_cast<int>(CenterSource)`.
  CenterCandidate by_source[kCenterSourceCount];
  unsigned sources_used = 0;      ///< SourceBit of each source fused
  unsigned sources_rejected = 0;  ///< SourceBit of each source dropped as inconsistent
  bool used(CenterSource s) const { return (sources_used & SourceBit(s)) != 0; }
  bool rejected(CenterSource s) const { return (sources_rejected & SourceBit(s)) != 0; }
  // The cross, when found.
  bool cross_found = false;
  double cross_x_px = 0.0, cross_y_px = 0.0;
  double cross_half_width_px = 0.0;         ///< inscribed radius at the centre, ~0.7 arm width
  int cross_arms = 0;                       ///< dark arms met by the test circle
  double arm_angles_rad[4] = {0, 0, 0, 0};  ///< directions of the arms found, image frame
  // The white square, when enabled: sides and corners found (full-image px), centre when 3-4
  // sides were found (in by_source[kSquare]).
  int square_sides = 0;
  int square_corners = 0;
  double square_corners_px[4][2] = {{0, 0}, {0, 0}, {0, 0}, {0, 0}};
  bool square_corner_in_view[4] = {false, false, false, false};
  // The tag, when enabled and found.
  AprilTagObservation tag;
  double time_ms = 0.0;
};

class CloseRangeEstimator {
 public:
  /// Params must be valid (DECK_ENSURE).
  explicit CloseRangeEstimator(const CloseRangeParams& params = CloseRangeParams());
  ~CloseRangeEstimator();
  CloseRangeEstimator(CloseRangeEstimator&&) noexcept;
  CloseRangeEstimator& operator=(CloseRangeEstimator&&) noexcept;
  CloseRangeEstimator(const CloseRangeEstimator&) = delete;
  CloseRangeEstimator& operator=(const CloseRangeEstimator&) = delete;

  /// `ring` (may be null): the ring's outer ellipse from the detector or tracker, whole or cut
  /// by the border; a source of its own, and used to reject a cross far from it and square
  /// sides inside it. `try_square`: false skips the square this call whatever the params say
  /// (a caller with a good ring measurement saves its cost). Returns out->found.
  bool Estimate(const ImageView& image, const Ellipse* ring, CloseRangeEstimate* out,
                bool try_square = true) noexcept;

  const CloseRangeParams& params() const noexcept;

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

}  // namespace deck
