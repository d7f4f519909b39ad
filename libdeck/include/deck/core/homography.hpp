/// \file
/// \brief Plane-to-image homographies: the 3x3 type shared by the detector, tracker and synth.
///
/// A `Homography` is row-major, maps plane points (x, y, 1) to homogeneous pixels, and is scaled
/// so that the third output component is positive for points in front of the camera (as
/// H = K [r1 r2 t] is).
///
/// \code
///   deck::Homography H = ...;                            // deck plane -> image px
///   double u, v;
///   if (deck::ApplyHomography(H, 0.0, 0.0, &u, &v)) use(u, v);   // image of the deck centre
///   deck::Ellipse ring;
///   if (deck::ImageOfCircle(H, 0.525, &ring)) use(ring);         // exact image of a circle
/// \endcode
#pragma once

#include <array>

#include "deck/core/ellipse.hpp"

namespace deck {

/// Row-major 3x3 homography, plane (x, y, 1) -> homogeneous image px.
using Homography = std::array<double, 9>;

/// H (x, y, 1) dehomogenised; false when the point is not in front (third component <= 0) or
/// the result is not finite.
bool ApplyHomography(const Homography& H, double x, double y, double* u, double* v);

/// Inverse of H (any scale); false when H is singular or not finite.
bool InvertHomography(const Homography& H, Homography* out);

/// a * b.
Homography MultiplyHomography(const Homography& a, const Homography& b);

/// The exact image of the plane circle of `radius` about the plane's origin: the conic
/// C' = H^-T C H^-1 as an ellipse. False when the circle is not wholly in front of the camera
/// or its image is not a real ellipse.
bool ImageOfCircle(const Homography& H, double radius, Ellipse* out);

}  // namespace deck
