/// \file
/// \brief Fitting stage: numerically stable direct least-squares ellipse fit.
///
/// The fit is Fitzgibbon's ellipse-specific algebraic fit in the stable partitioned form of
/// Halir and Flusser, computed on coordinates normalised to zero mean and unit RMS radius (so
/// it is invariant to where the points sit in the image). It works on partial arcs: points of
/// only the visible part of an ellipse (cut by the image border or occluded) are enough when
/// they span a sufficient angle. No allocation; fixed-size linear algebra only.
///
/// \code
///   std::vector<deck::Point2f> pts = ...;                 // points on (part of) an ellipse
///   deck::Ellipse e;
///   if (deck::FitEllipse(pts.data(), static_cast<int>(pts.size()), &e)) use(e);
///   double d = deck::SampsonDistance(deck::ToConic(e), x, y);   // ~ geometric distance, px
/// \endcode
#pragma once

#include <string>

#include "deck/core/ellipse.hpp"

namespace deck {

/// A 2-D point, px.
struct Point2f {
  float x = 0.f, y = 0.f;
};

/// Parameters of the fitting stage (used by EllipseDetector).
struct FitParams {
  /// Fewest points accepted by a fit. Range >= 5 (5 points define a conic).
  int min_points = 8;
  /// Largest RMS Sampson distance (px) of the fitted points for a candidate to be kept.
  double max_rms_residual_px = 1.5;
  /// Smallest accepted ratio of semi-minor to semi-major axis. Range (0, 1].
  double min_axis_ratio = 0.2;

  bool IsValid(std::string* why) const;
};

/// Direct least-squares ellipse fit of n points. Returns false when the points do not determine
/// an ellipse (fewer than 5, collinear, or the best conic is not an ellipse). `out` is canonical
/// (a >= b, theta in [0, pi)).
bool FitEllipse(const Point2f* pts, int n, Ellipse* out) noexcept;

/// Joint direct fit of two concentric, similar ellipses (same centre, axes ratio and
/// orientation; the inner one scaled by `*ratio`): e.g. the outer and inner edges of a ring.
/// Both point sets constrain the common shape, which steadies fits on short visible arcs.
/// Returns false like FitEllipse; on success `outer` is canonical and *ratio in (0, 1).
bool FitConcentricEllipses(const Point2f* outer_pts, int n_outer, const Point2f* inner_pts,
                           int n_inner, Ellipse* outer, double* ratio) noexcept;

/// Geometric joint fit of the images of two concentric coplanar circles (e.g. the outer and
/// inner edges of a ring) under perspective. Their conics satisfy C_inner = C_outer + m m^T
/// (m is a multiple of the image of the plane's line at infinity), so the pair has 8 degrees
/// of freedom: the outer ellipse, the vanishing line and the radius ratio. Unlike
/// FitConcentricEllipses (same centre, similar shapes: exact only without perspective) this
/// model is exact for any view. Minimises the sum of Huber-weighted Sampson distances of both
/// point sets (Levenberg-Marquardt, at most `max_iterations`), starting from `init_outer` and
/// `init_ratio` (in (0, 1)), e.g. FitConcentricEllipses' answer. The Sampson (geometric)
/// cost avoids the algebraic fit's shrinking bias on short arcs. Returns false when the start
/// is invalid or the result is not a pair of nested real ellipses; `outer` and `inner`
/// (optional) are canonical. No allocation.
bool FitConcentricCircleImages(const Point2f* outer_pts, int n_outer, const Point2f* inner_pts,
                               int n_inner, const Ellipse& init_outer, double init_ratio,
                               Ellipse* outer, Ellipse* inner = nullptr,
                               int max_iterations = 15) noexcept;

/// First-order (Sampson) approximation of the distance from (x, y) to the conic, px.
double SampsonDistance(const Conic& q, double x, double y) noexcept;

/// RMS Sampson distance of n points to the ellipse, px.
double RmsResidual(const Ellipse& e, const Point2f* pts, int n) noexcept;

}  // namespace deck
