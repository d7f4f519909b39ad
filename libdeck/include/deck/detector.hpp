/// \file
/// \brief `DeckDetector`: finds the MBZIRC landing deck in one grayscale frame.
///
/// The chain is image -> edges -> arcs -> ellipse candidates -> verified deck. The detector
/// owns all of its working buffers: after the first frames of a given size, `Detect` does no
/// heap allocation and throws nothing. One detector per thread; detectors are independent.
///
/// \code
///   deck::DeckDetector detector;                       // MBZIRC defaults
///   deck::DetectionStats stats;
///   deck::DeckDetection d = detector.Detect(view, &stats);
///   if (d.found) use(deck::ToAnnotation(d.ellipse));   // outer edge of the black ring
/// \endcode
#pragma once

#include <memory>
#include <string>
#include <utility>
#include <vector>

#include "deck/core/camera_model.hpp"
#include "deck/core/ellipse.hpp"
#include "deck/core/image_view.hpp"
#include "deck/ellipses/ellipse_detector.hpp"
#include "deck/verify/deck_pattern.hpp"

namespace deck {

/// How a frame of a given size is processed (`DeckDetectorParams::ScaleFor`).
struct WorkingScale {
  /// max(width, height) / reference_size_px: object sizes in the frame are this many times
  /// the reference frame's.
  double scale = 1.0;
  /// The search runs on the frame box-reduced by this integer factor, max(1, round(scale)):
  /// the working image, about the reference size whatever the input size.
  int factor = 1;
  /// scale / factor: object sizes in the working image relative to the reference frame.
  double working_scale = 1.0;
};

/// Parameters of the deck detector. Defaults are the MBZIRC deck seen by a 640x360 camera.
///
/// Resolution: every size-like parameter (min_semi_axis_px, ellipses.max_semi_major_px) is in
/// px of a reference frame whose longer side is `reference_size_px`, and is scaled by
/// s = max(width, height) / reference_size_px for the frame at hand, so it keeps its meaning
/// (the same deck in the same view) at any resolution. The edge, arc, grouping, fitting and
/// validation stages run on a working image, the frame (or ROI) box-reduced by
/// k = max(1, round(s)), so their pixel-level tolerances (edge thresholds, polyline and fit
/// residuals in px, search bands) stay in px of an image of about the reference size and the
/// cost barely depends on the input size. The verification, the winner's refit and the
/// border-cut ring refit run on the full-resolution frame with their sampling scaled by k.
struct DeckDetectorParams {
  /// Longer image side, px, that the size-like parameters refer to, [64, 8192]. 640: the
  /// MBZIRC camera. Change it only together with those parameters.
  double reference_size_px = 640.0;
  /// Smallest outer-ring semi-minor axis reported, px of the reference frame (scaled by s).
  /// Lower it for far decks (slower).
  double min_semi_axis_px = 6.0;
  /// Lowest verification confidence in [0, 1] for a deck to be reported.
  double min_confidence = 0.5;
  /// Smallest edge support (fraction of the visible ellipse with matching edges, leaving out
  /// the sectors the verifier finds hidden by an occluder or glare) of a reported deck; stricter
  /// than the generic ellipse validation. Range (0, 1].
  double min_support = 0.65;
  /// Candidates (best support first) passed to the pattern verifier per frame. Range >= 1.
  int max_verified = 8;
  /// The ellipse stages, run on the working image. `ellipses.min_semi_minor_px` is overridden
  /// by min_semi_axis_px and `ellipses.polarity` by kDarkInside (the outer ring edge has the
  /// dark side inside); `ellipses.max_semi_major_px` is in px of the reference frame (scaled
  /// like min_semi_axis_px), the other pixel quantities in px of the image each stage sees.
  EllipseDetectorParams ellipses;
  /// When the (reduced-image) ellipse stages find no deck, run them once more on the working
  /// image without the 2x2 reduction: recovers small or low-contrast decks at the price of a
  /// slower frame. Only used when ellipses.downscale > 1.
  bool full_res_fallback = true;
  /// Cost bound of the fallback: skipped when more than this fraction of the reduced image is
  /// edge pixels (dense texture such as grass, where the full-resolution pass costs several
  /// ms and rarely finds a deck the reduced pass missed). Range (0, 1]; 1 = always.
  double fallback_max_edge_fraction = 0.12;
  /// Arc groups fitted by the fallback pass (bounds its cost; the reduced pass uses
  /// ellipses.grouping.max_groups). Range >= 1.
  int fallback_max_groups = 60;
  /// Refit border-cut decks jointly with the inner edge of the ring (concentric ellipses).
  bool ring_refine = true;
  /// Pattern completion of decks mostly out of view: when neither pass verifies a deck, the
  /// best candidates cut by the image border are fitted as the planar pattern (a homography
  /// aligning the ring's outer and inner edges and the white square's sides with the image's
  /// edges), verified through that homography, and the whole ring's ellipse it implies is
  /// reported (`DeckDetection::completed_from_pattern`). Costs nothing on frames where the
  /// ring search finds the deck.
  bool pattern_fit = true;
  /// Border-cut candidates tried by the pattern fit per frame (bounds its cost). Range >= 1.
  int pattern_fit_candidates = 3;
  /// The landing pattern (default MBZIRC; the thin gascola variant passes too).
  DeckPattern pattern;
  VerifyParams verify;

  /// Checks every field; on failure names the field and the rule in *why.
  bool IsValid(std::string* why) const;
  /// The scale, working factor and working scale for a width x height frame.
  WorkingScale ScaleFor(int width, int height) const;
  /// Flat list of (name, value) for reports (e.g. the "detector" key of deckbench JSON).
  std::vector<std::pair<std::string, double>> ToList() const;
};

/// One deck found in a frame.
struct DeckDetection {
  bool found = false;
  /// Outer edge of the black ring, in the frame's (original) px: the edge the MBZIRC
  /// annotations use. Through a distorting lens (a detector built with a CameraModel) the
  /// ring's image is not an ellipse; this is then the least-squares ellipse through its
  /// distorted outline, i.e. what an annotator would draw on the frame.
  Ellipse ellipse;
  /// The same edge in undistorted px (the ideal pinhole image of the camera's K), where it is an
  /// exact ellipse: the input of the metric pose (`deck::EstimateDeckPose`). Equal to `ellipse`
  /// without a camera or without distortion.
  Ellipse ellipse_undistorted;
  /// Verification confidence in [0, 1].
  double confidence = 0.0;
  /// Edge support of the ellipse (fraction of its visible part, hidden sectors left out), [0, 1].
  double support = 0.0;
  /// True when the ellipse is not wholly inside the image.
  bool border_cut = false;
  /// The ring's ellipse was completed from the planar pattern fit (`DeckDetectorParams::
  /// pattern_fit`): too little of the ring was in view for the ring search, and the ellipse is
  /// the image of the ring through `pattern_homography`.
  bool completed_from_pattern = false;
  /// With completed_from_pattern: the deck plane in units of the ring's outer radius (centre at
  /// the origin, the square's sides along the axes) -> frame px. Zero otherwise.
  Homography pattern_homography{};
  /// Details of the pattern verification (ring and cross scores).
  DeckVerification verification;
};

/// Per-frame counts and times of each stage.
struct DetectionStats {
  double total_ms = 0.0;
  double reduce_ms = 0.0;  ///< box reduction to the working image (0 when factor 1)
  double edges_ms = 0.0;
  double arcs_ms = 0.0;
  double grouping_ms = 0.0;
  double fitting_ms = 0.0;
  double verify_ms = 0.0;
  double validation_ms = 0.0;  ///< ellipse support validation, refits and merging
  bool used_fallback = false;  ///< the fallback pass (working image without 2x2) ran
  int pattern_fits = 0;        ///< border-cut candidates fitted as the planar pattern
  int working_factor = 1;      ///< the frame was box-reduced by this factor for the search
  /// The frame's size differs from the camera's (a detector built with a CameraModel): the
  /// frame was not searched.
  bool frame_size_mismatch = false;
  int edge_pixels = 0;
  int chains = 0;
  int arcs = 0;
  int groups = 0;
  int candidates = 0;
  int verified = 0;
};

class DeckDetector {
 public:
  /// Params must be valid (DECK_ENSURE); check `IsValid` first on user input.
  explicit DeckDetector(const DeckDetectorParams& params = DeckDetectorParams());
  /// Detection on frames of a calibrated camera, distortion included: edge points are
  /// undistorted before arcs are fitted, and each detection carries both `ellipse` (frame px)
  /// and `ellipse_undistorted`. `camera` must be valid (DECK_ENSURE; check `IsValid` first);
  /// frames must have its size. Without distortion it behaves as the plain constructor.
  DeckDetector(const DeckDetectorParams& params, const CameraModel& camera);
  ~DeckDetector();
  DeckDetector(DeckDetector&&) noexcept;
  DeckDetector& operator=(DeckDetector&&) noexcept;
  DeckDetector(const DeckDetector&) = delete;
  DeckDetector& operator=(const DeckDetector&) = delete;

  /// Full-frame detection. An empty or too small image gives `found == false`.
  DeckDetection Detect(const ImageView& image, DetectionStats* stats = nullptr) noexcept;
  /// Detection restricted to a region of interest (clipped to the image); the ellipse is in
  /// full-image coordinates. Used by the tracker.
  DeckDetection Detect(const ImageView& image, const RectI& roi,
                       DetectionStats* stats = nullptr) noexcept;

  const DeckDetectorParams& params() const;
  /// The camera given at construction (K.width == 0 when none).
  const CameraModel& camera() const;

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

}  // namespace deck
