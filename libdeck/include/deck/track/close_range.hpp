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
/// - the ring ellipse (whole or a border-cut arc, from the detector or the tracker) when the
///   cross is not found: its centre;
/// - optionally an AprilTag at the deck centre (`AprilTagFiducial`), which wins when found.
///
/// \code
///   deck::CloseRangeEstimator est;                    // defaults: 640x360-class images
///   deck::CloseRangeEstimate c;
///   est.Estimate(view, ring_or_null, &c);              // ring: tracker ellipse, may be null
///   if (c.found) steer_to(c.center_x_px, c.center_y_px);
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
  /// The work image is downscaled so that its width is at most this, px, [80, 4096]. The
  /// cross at close range is tens of pixels wide: 320 keeps it at several px and costs little.
  int work_width_px = 320;
  /// Smallest cross arm half-width accepted, px in the full image, > 0.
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
  /// Use the AprilTag at the deck centre when found.
  bool use_apriltag = false;
  AprilTagParams apriltag;
  /// Camera intrinsics for the tag's pose; left at zero (invalid), the pose is not computed.
  CameraIntrinsics intrinsics;

  bool IsValid(std::string* why) const;
};

/// Which feature gave the centre.
enum class CenterSource { kNone, kCross, kRing, kAprilTag };
const char* ToString(CenterSource s);

struct CloseRangeEstimate {
  bool found = false;
  double center_x_px = 0.0, center_y_px = 0.0;  ///< the deck centre, full-image px
  /// 1-sigma uncertainty of the centre, px (isotropic), > 0 when found. The tracker weighs
  /// the close-range centre by it in its Kalman update.
  double center_std_px = 0.0;
  CenterSource source = CenterSource::kNone;
  // The cross, when found.
  bool cross_found = false;
  double cross_x_px = 0.0, cross_y_px = 0.0;
  double cross_half_width_px = 0.0;         ///< inscribed radius at the centre, ~0.7 arm width
  int cross_arms = 0;                       ///< dark arms met by the test circle
  double arm_angles_rad[4] = {0, 0, 0, 0};  ///< directions of the arms found, image frame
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
  /// by the border; used as a fallback and to reject a cross far from it. Returns out->found.
  bool Estimate(const ImageView& image, const Ellipse* ring, CloseRangeEstimate* out) noexcept;

  const CloseRangeParams& params() const noexcept;

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

}  // namespace deck
