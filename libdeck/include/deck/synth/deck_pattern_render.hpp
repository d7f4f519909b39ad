/// \file
/// \brief Anti-aliased rendering of the MBZIRC landing-deck pattern, flat or under a homography.
///
/// The deck is a white square with a black ring and a black cross (an "X" when the square is
/// seen edge-on: the cross arms run along the square's diagonals and stay inside the ring).
/// Geometry lives in the deck plane, in metres, origin at the deck centre, x and y along the
/// square's edges. `RenderDeck` draws the deck into any image through a 3x3 homography
/// `H_img_deck` (deck metres -> pixels, pixel centres at integer coordinates, as OpenCV) by
/// supersampling each pixel: the ring's edges land exactly on the conics that
/// `ProjectCircle` returns, so ground truth and pixels agree.
///
/// \code
///   deck::synth::DeckPatternSpec spec;                       // standard 1.5 m deck
///   cv::Mat canvas = deck::synth::RenderDeckPattern(spec, 512);  // flat, 512x512 px
///
///   cv::Mat frame(360, 640, CV_8UC1, cv::Scalar(90));        // any background
///   deck::synth::Homography H = ...;                         // K [r1 r2 t]
///   deck::synth::RenderDeck(spec, H, deck::synth::DeckShading{}, &frame);
///   deck::Ellipse ring;                                      // exact image of the outer edge
///   deck::synth::ProjectCircle(H, spec.ring_outer_radius_m, &ring);
/// \endcode
#pragma once

#include <array>
#include <functional>
#include <string>

#include <opencv2/core.hpp>

#include "deck/core/ellipse.hpp"
#include "deck/core/homography.hpp"

namespace deck::synth {

/// Row-major 3x3 homography from deck-plane metres (x, y, 1) to homogeneous pixels. Scale it so
/// that the third output component is the depth (positive in front of the camera), as
/// H = K [r1 r2 t] is; points whose depth is not positive are never drawn.
using Homography = deck::Homography;

/// Optional hook for a central marker (e.g. an AprilTag drawn later): given a point of the
/// central square in the square's own coordinates u, v in [0, 1) (u along deck x, v along deck
/// y), returns the intensity 0..255 to draw there.
using CenterMarkerFn = std::function<double(double u, double v)>;

/// Proportions of the deck pattern, metres in the deck plane.
/// Defaults are the MBZIRC 2017 deck as it appears in the CMU AirLab frames: ring outer
/// diameter about 0.70 of the square side, inner edge at 0.81 of the outer, cross arms
/// about 0.24 of the outer radius wide, reaching about 0.85 of the inner radius.
struct DeckPatternSpec {
  /// Side of the white square, m, > 0. MBZIRC: 1.5.
  double square_side_m = 1.5;
  /// Outer radius of the black ring, m, in (0, square_side_m / 2]. The annotated ellipse.
  double ring_outer_radius_m = 0.525;
  /// Inner radius / outer radius of the ring, in (0, 1). 0.81 real decks, 0.94-0.97 thin.
  double ring_inner_ratio = 0.81;
  /// Full width of each cross arm, m, in (0, 2 * inner radius).
  double cross_arm_width_m = 0.125;
  /// Distance from the centre to the end of each arm, m, in [arm width / 2, inner radius].
  double cross_half_length_m = 0.36;
  /// Direction of one cross arm from the deck x axis, rad. pi/4 puts the arms on the diagonals.
  double cross_angle_rad = 0.78539816339744831;
  /// Width of a dark band around the white square (the mat or roof edge), m, >= 0.
  double border_width_m = 0.0;
  /// Side of a central square marker placeholder (AprilTag-sized), m, >= 0; 0 = none. It must
  /// fit inside the cross centre region: <= 2 * cross_half_length_m.
  double center_square_side_m = 0.0;

  /// The standard MBZIRC deck (the defaults).
  static DeckPatternSpec Standard() { return DeckPatternSpec{}; }
  /// The thin variant seen in `gascola_target`: ring inner edge at 0.955, thinner cross.
  static DeckPatternSpec Thin();

  /// Half side of everything drawn (square plus dark band), m.
  double OuterHalfSide() const { return 0.5 * square_side_m + border_width_m; }
  /// Inner radius of the ring, m.
  double RingInnerRadius() const { return ring_outer_radius_m * ring_inner_ratio; }

  bool IsValid(std::string* why) const;
};

/// Intensities and quality of a render.
struct DeckShading {
  double white_level = 235.0;   ///< white paint, 0..255
  double black_level = 30.0;    ///< ring and cross, 0..255
  double border_level = 25.0;   ///< dark band around the square, 0..255
  double marker_level = 128.0;  ///< central placeholder when no CenterMarkerFn is given
  /// Samples per pixel along each axis, 1..16. 4 gives 16 samples: smooth edges.
  int supersample = 4;
  /// Skip the supersampling of pixels whose footprint in the deck plane stays clear of every
  /// edge of the pattern (same output, several times faster on large decks). Turn off only to
  /// check that claim.
  bool adaptive = true;
  CenterMarkerFn center_marker;  ///< optional, see CenterMarkerFn

  bool IsValid(std::string* why) const;
};

/// What a deck-plane point shows.
enum class DeckPaint { kNone, kWhite, kBlack, kBorder, kMarker };
/// Paint at deck-plane point (x_m, y_m); kNone outside the deck.
DeckPaint PaintAt(const DeckPatternSpec& spec, double x_m, double y_m);

/// Renders the deck into `image` (CV_8UC1 or CV_32FC1, modified in place; pixels the deck does
/// not cover keep their values, partly covered pixels are blended). When `coverage` is not
/// null it receives a CV_8UC1 image of the same size with the covered fraction 0..255.
/// Returns false (image untouched) on an invalid spec/shading, an unsupported image type or a
/// singular H.
bool RenderDeck(const DeckPatternSpec& spec, const Homography& H_img_deck,
                const DeckShading& shading, cv::Mat* image, cv::Mat* coverage = nullptr);

/// Renders the flat deck (square plus band) into a size_px x size_px CV_8UC1 canvas whose
/// edges are the deck's outer edges; `background` fills nothing here but is used for the
/// anti-aliased rim. Returns an empty Mat on invalid input.
cv::Mat RenderDeckPattern(const DeckPatternSpec& spec, int size_px,
                          const DeckShading& shading = DeckShading{}, double background = 0.0);

/// Applies H to a deck-plane point; returns false when the point is not in front (depth <= 0).
bool ProjectPoint(const Homography& H, double x_m, double y_m, double* u_px, double* v_px);

/// The exact image of the deck-plane circle of `radius_m` about the deck centre: the conic
/// C' = H^-T C H^-1 converted to an ellipse. Returns false when the circle is not wholly in
/// front of the camera or its image is not a real ellipse.
bool ProjectCircle(const Homography& H, double radius_m, deck::Ellipse* out);

/// H * (x, y, 1) for H = K [r1 r2 t]: the pinhole camera (fx, fy, cx, cy) with the deck's x/y
/// axes and centre (r1, r2, t) expressed in the camera frame (x right, y down, z forward).
Homography HomographyFromPose(double fx, double fy, double cx, double cy,
                              const std::array<double, 3>& r1, const std::array<double, 3>& r2,
                              const std::array<double, 3>& t);

}  // namespace deck::synth
