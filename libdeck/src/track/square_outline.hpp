/// \file
/// \brief `SquareFinder`: the deck's white square outline (sides, corners, centre) at close range.
///
/// Works on the close-range estimator's downscaled grey image and its Otsu mask (dark = 255).
/// Edge points are the bright pixels next to a dark one whose grey gradient is strong; straight
/// sides are found by a deterministic sequential RANSAC on them (a point counts when it lies on
/// the line and its gradient is normal to it, pointing to the same bright side), kept as their
/// longest contiguous run, refined to sub-pixel mid-level crossings along the normal and fitted
/// by total least squares. Lines that cannot be the square's sides are dropped (too short, too
/// little contrast, near the cross centre, inside the ring, the deck centre hint on their dark
/// side), then the remaining ones are split into two directions about 90 deg apart in
/// projection, at most one line per direction and bright side (the whitest inner side wins), a
/// pair of parallel lines must face each other (white between them).
///
/// Centre: four sides -> the intersection of the corner diagonals (projectively exact); three
/// sides -> the middle side's corners A, B (both in view) and the square's proportions: the
/// centre is half a side from the middle of AB along the line to the parallel sides' vanishing
/// point, foreshortened by the 1-D projective map that vanishing point implies (exact for a
/// fronto-parallel deck; about 2% of |AB| off under the descents' 8 deg wobble, because the
/// vanishing point of AB itself is unknown). Fewer sides: corners only, no centre. A set of
/// sides that does not make a plausible square (corners not ~90 deg, a side's visible run
/// reaching past its corners, a size the ring or cross contradicts) is retried without one
/// side, the shortest first.
///
/// \code
///   deck::track_internal::SquareFinder sq;   // one per CloseRangeEstimator
///   deck::track_internal::SquareOutline o;
///   sq.Find(work, mask, factor, hints, full_w, full_h, &o);
///   if (o.center_found) use(o.center_x_px, o.center_y_px, o.center_std_px);
/// \endcode
/// Find is deterministic; its buffers grow once per work-image size (the only throw is
/// std::bad_alloc then; CloseRangeEstimator::Estimate catches it).
#pragma once

#include <opencv2/core.hpp>
#include <vector>

#include "deck/core/ellipse.hpp"

namespace deck::track_internal {

struct SquareHints {
  bool cross = false;  ///< a cross was found: lines near it are its arm edges
  double cross_x_px = 0, cross_y_px = 0, cross_half_width_px = 0;
  const Ellipse* ring = nullptr;  ///< ring ellipse (full px) or null: sides lie outside it
  double size_scale = 1.0;        ///< frame size / reference size: scales min_side_len_px
};

struct SquareFinderParams {
  double min_side_len_px = 40.0;       ///< shortest visible side run, px of the reference frame
  double inlier_work_px = 1.0;         ///< RANSAC inlier distance, work px
  int ransac_iterations = 120;         ///< hypotheses per line
  int max_lines = 6;                   ///< lines extracted before selection
  double min_contrast = 25.0;          ///< inner minus outer grey level, grey levels
  double std_four_sides_px = 0.5;      ///< 1-sigma of the 4-side centre, floor, px
  double std_four_sides_frac = 0.002;  ///< plus this fraction of the mean side length
  double std_three_sides_frac = 0.05;  ///< 1-sigma of the 3-side centre, fraction of |AB|
  double std_three_sides_persp = 1.0;  ///< plus this times |AB| times |AB| / (2 |M V|)
  /// Deck proportions for the scale checks: square side / ring outer radius, and square side /
  /// the cross's inscribed radius at its centre (about 0.7 of the arm width). A square whose
  /// side is off by more than `scale_tolerance` (ratio) from what the ring or cross implies is
  /// not the deck's (vehicle roof, road marking).
  double side_per_ring_radius = 1.5 / 0.525;
  double side_per_cross_half_width = 1.5 / (0.7 * 0.125);
  double scale_tolerance = 1.5;
};

struct SquareOutline {
  int sides = 0;  ///< sides fitted, 0..4
  /// Sides as a x + b y + c = 0 in full-image px, (a, b) unit, a x + b y + c > 0 on the deck.
  double line[4][3] = {};
  int corners = 0;  ///< intersections of adjacent sides, 0..4
  double corner_px[4][2] = {};
  bool corner_in_view[4] = {false, false, false, false};
  bool center_found = false;
  double center_x_px = 0, center_y_px = 0, center_std_px = 0;
};

class SquareFinder {
 public:
  explicit SquareFinder(const SquareFinderParams& p = SquareFinderParams()) : p_(p) {}

  /// work: CV_8UC1 downscaled grey; mask: CV_8UC1, 255 = dark (same size); factor: full px per
  /// work px; full_w, full_h: full image size.
  void Find(const cv::Mat& work, const cv::Mat& mask, int factor, int threshold,
            const SquareHints& hints, int full_w, int full_h, SquareOutline* out);

 private:
  struct EdgePoint {
    float x, y;    // work px
    float nx, ny;  // unit grey gradient (towards bright)
  };
  struct Line {
    double a, b, c;  // work px, (a, b) towards bright
    double len;      // run length, work px
    double inner, outer;
    double t0, t1;  // run ends along the line direction (-b, a), work px
  };
  SquareFinderParams p_;
  cv::Mat grad_;  // CV_32FC3: Sobel gx, gy, magnitude of the work image
  std::vector<EdgePoint> pts_;
  std::vector<unsigned char> taken_;
  std::vector<int> idx_;
  std::vector<float> proj_;
  std::vector<double> rx_, ry_;
};

}  // namespace deck::track_internal
