/// \file
/// \brief General-purpose ellipse detector: edges -> arcs -> groups -> fits -> validated,
/// de-duplicated ellipses with scores.
///
/// Validation measures support along the whole ellipse: at evenly spaced samples it looks for
/// an edge pixel across the curve whose gradient agrees with the ellipse normal (and the
/// requested polarity). Only samples inside the processed region count, so ellipses cut by the
/// image border are scored on their visible part; partially occluded ones pass when the
/// visible support is high enough. Validated ellipses are refit on their supporting edge
/// points (sub-pixel) and near-duplicates are merged.
///
/// \code
///   deck::EllipseDetectorParams p;
///   p.polarity = deck::kDarkInside;
///   deck::EllipseDetector det(p);
///   for (const deck::ScoredEllipse& s : det.Detect(view, roi)) use(s.ellipse, s.score);
/// \endcode
#pragma once

#include <memory>
#include <string>
#include <vector>

#include "deck/arcs/arc_extractor.hpp"
#include "deck/arcs/arc_grouper.hpp"
#include "deck/core/ellipse.hpp"
#include "deck/core/image_view.hpp"
#include "deck/core/undistort_map.hpp"
#include "deck/edges/edge_extractor.hpp"
#include "deck/ellipses/ellipse_fit.hpp"

namespace deck {

/// Parameters of the validation / clustering stage.
struct ValidationParams {
  /// Spacing of the support samples along the ellipse, px. Range [0.5, 10].
  double sample_spacing_px = 2.5;
  /// Spacing used when collecting points for the final refit, px. Range [0.5, 10].
  double refine_spacing_px = 1.0;
  /// Largest distance across the curve to an edge pixel counted as support, px. Range [0, 5].
  double search_px = 2.0;
  /// Largest angle between an edge pixel's gradient and the ellipse normal, rad. Range (0, pi/2].
  double max_gradient_angle_rad = 0.5;
  /// Smallest fraction of the visible samples with support. Range (0, 1].
  double min_support = 0.55;
  /// Smallest fraction of the ellipse inside the processed region. Range (0, 1].
  double min_visible_fraction = 0.3;
  /// Smallest fraction of the visible angular sectors (of 16) holding support. Range [0, 1].
  double min_coverage = 0.5;
  /// Refits on the supporting points. Range [0, 5].
  int refine_iterations = 2;
  /// Two ellipses are duplicates when their centres are closer than this times the smaller
  /// semi-minor axis and their axes agree within `merge_axis_tolerance`.
  double merge_centre_factor = 0.1;
  double merge_axis_tolerance = 0.1;

  bool IsValid(std::string* why) const;
};

struct EllipseDetectorParams {
  EdgeParams edges;
  ArcParams arcs;
  GroupParams grouping;
  FitParams fit;
  ValidationParams validation;
  /// Smallest semi-minor axis reported, px.
  double min_semi_minor_px = 6.0;
  /// Largest semi-major axis reported, px.
  double max_semi_major_px = 1200.0;
  /// kDarkInside, kBrightInside or kAnyPolarity.
  int polarity = kAnyPolarity;
  /// Most ellipses returned (best first).
  int max_results = 12;
  /// Edges, arcs, grouping, fitting and validation run on the image reduced by this factor
  /// (1 or 2; 2 = 2x2 average, about 4x faster). Results are always in full-image px.
  int downscale = 2;
  /// Refits each result on full-resolution gradient maxima found across the curve (sub-pixel),
  /// which restores full-resolution accuracy after a reduced-image detection.
  bool full_res_refine = true;
  /// Half-width of the full-resolution search across the curve, px (first pass; the second
  /// pass uses half of it). Range [1, 8].
  double refine_search_px = 3.0;

  bool IsValid(std::string* why) const;
};

/// One validated ellipse.
struct ScoredEllipse {
  Ellipse ellipse;                ///< canonical, full-image px
  double score = 0.0;             ///< support x sqrt(coverage), in [0, 1]
  double support = 0.0;           ///< fraction of visible samples with edge support
  double coverage = 0.0;          ///< fraction of visible angular sectors with support
  double visible_fraction = 0.0;  ///< fraction of the ellipse inside the processed region
  int polarity = kAnyPolarity;
  int points = 0;  ///< supporting points of the final fit
};

struct EllipseDetectorStats {
  EdgeStats edges;
  ArcStats arcs;
  GroupStats grouping;
  int candidates = 0;  ///< fits passing the shape checks
  int validated = 0;   ///< ellipses after validation and merging
  double fitting_ms = 0.0;
  double validation_ms = 0.0;
  double total_ms = 0.0;
};

class EllipseDetector {
 public:
  explicit EllipseDetector(const EllipseDetectorParams& params = EllipseDetectorParams());
  ~EllipseDetector();
  EllipseDetector(EllipseDetector&&) noexcept;
  EllipseDetector& operator=(EllipseDetector&&) noexcept;

  /// Detects ellipses in `roi` of `image` (clipped). Results (best first) stay valid until the
  /// next call. Never throws.
  const std::vector<ScoredEllipse>& Detect(const ImageView& image, const RectI& roi,
                                           EllipseDetectorStats* stats = nullptr) noexcept;

  /// Detection through a distorting lens (non-owning; nullptr = none; must outlive the
  /// detector's use). Edge points are undistorted before the arc stage, so arcs are grouped and
  /// fitted as true ellipses; results stay in input px (each as the least-squares ellipse of
  /// its distorted outline). The input images are the lens's frames, or frames reduced from
  /// them: frame px = input_off + input_scale * input px.
  void SetLens(const UndistortMap* lens, double input_scale = 1.0, double input_off_x = 0.0,
               double input_off_y = 0.0) noexcept;

  /// Support of an arbitrary ellipse against the current frame's edges (after Detect).
  ScoredEllipse Score(const Ellipse& e, int polarity) const noexcept;

  const EllipseDetectorParams& params() const;
  /// Intermediate results of the last frame, for debugging and tuning.
  const EdgeExtractor& edges() const;
  const ArcExtractor& arcs() const;
  const ArcGrouper& grouper() const;

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

}  // namespace deck
