/// \file
/// \brief The typed ellipse used everywhere in deck, and its conversions.
///
/// An `Ellipse` is stored by semi-axes and a rotation in radians. The MBZIRC annotations
/// (and `cv::fitEllipse`) use a `cv::RotatedRect`-like convention instead: full axis lengths
/// and degrees. `ToAnnotation` / `FromAnnotation` convert between the two.
///
/// \code
///   deck::Ellipse e{320.0, 180.0, 50.0, 30.0, 0.2};
///   deck::AnnotatedEllipse a = deck::ToAnnotation(e);   // width <= height, degrees
///   deck::Conic c = deck::ToConic(e);                    // A x^2 + B xy + C y^2 + D x + E y + F
/// \endcode
#pragma once

#include <array>

namespace deck {

/// An ellipse in image pixels (x right, y down).
/// `a` is the semi-axis along the direction `theta_rad` (measured from the +x axis towards +y,
/// i.e. clockwise on screen); `b` the semi-axis perpendicular to it. No ordering of a and b is
/// implied; use `Canonical()` for a >= b and theta in [0, pi).
struct Ellipse {
  double cx = 0.0;         ///< centre x, px
  double cy = 0.0;         ///< centre y, px
  double a = 0.0;          ///< semi-axis along theta_rad, px
  double b = 0.0;          ///< semi-axis across theta_rad, px
  double theta_rad = 0.0;  ///< orientation of axis a, rad

  /// Same ellipse with a >= b and theta_rad in [0, pi).
  Ellipse Canonical() const;
  /// True when all fields are finite and both semi-axes are positive.
  bool IsValid() const;
  /// Point on the ellipse at parameter t (rad).
  std::array<double, 2> PointAt(double t) const;
  /// Same ellipse scaled about its centre.
  Ellipse Scaled(double s) const { return {cx, cy, a * s, b * s, theta_rad}; }
};

/// Axis-aligned bounding box of an ellipse, px.
struct Box {
  double x0 = 0, y0 = 0, x1 = 0, y1 = 0;
};
Box BoundingBox(const Ellipse& e);

/// True when the ellipse lies wholly inside a width x height image.
bool InsideImage(const Ellipse& e, int width, int height);

/// Fraction of the ellipse's outline inside a width x height image, from `samples` (>= 1)
/// points at equal parameter steps (1 for an ellipse wholly inside).
double VisibleFraction(const Ellipse& e, int width, int height, int samples = 72);

/// The annotation convention: an OpenCV `cv::RotatedRect` as `cv::fitEllipse` returns it.
/// Full axis lengths in px, angle in degrees (image y down); the width is the axis along the
/// angle. `Normalized()` gives width <= height and angle in [0, 180), as in the MBZIRC files.
struct AnnotatedEllipse {
  double cx = 0.0, cy = 0.0;
  double width = 0.0, height = 0.0;  ///< full axis lengths, px
  double angle_deg = 0.0;
  AnnotatedEllipse Normalized() const;
};

AnnotatedEllipse ToAnnotation(const Ellipse& e);
Ellipse FromAnnotation(const AnnotatedEllipse& r);

/// Conic coefficients: A x^2 + B x y + C y^2 + D x + E y + F = 0.
struct Conic {
  double A = 0, B = 0, C = 0, D = 0, E = 0, F = 0;
};
Conic ToConic(const Ellipse& e);
/// Converts a conic to an ellipse; returns false when the conic is not a real ellipse.
bool FromConic(const Conic& c, Ellipse* out);

/// Algebraic "radius" of a point in the ellipse's normalised frame: 1 on the ellipse, <1 inside.
double NormalizedRadius(const Ellipse& e, double x, double y);

}  // namespace deck
