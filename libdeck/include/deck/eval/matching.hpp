/// \file
/// \brief The authors' matching rule between a detected and an annotated ellipse.
///
/// A detection matches the truth (W, H full axes, W <= H) when its centre is within
/// 0.1 * min(W, H) of the true centre and its width and height are each within 10% of W and
/// H. Both ellipses are first brought to the annotation convention (width <= height, swapping
/// the axes and adding 90 degrees when needed), so the rule does not depend on how either
/// side orders its axes; the angle itself is not part of the rule.
///
/// \code
///   deck::MatchResult m = deck::MatchEllipses(deck::ToAnnotation(detection.ellipse), truth);
///   if (m.match) ...; m.center_error_px; m.axis_error_pct;
/// \endcode
#pragma once

#include <string>

#include "deck/core/ellipse.hpp"

namespace deck {

/// Tolerances of the rule; the defaults are the authors' and should not change for reporting.
struct MatchRule {
  double center_fraction = 0.1;  ///< centre tolerance as a fraction of min(W, H)
  double axis_fraction = 0.1;    ///< width and height tolerance, fraction of W and H
};

struct MatchResult {
  bool match = false;
  double center_error_px = 0.0;   ///< distance between centres, px
  double width_error_pct = 0.0;   ///< |w - W| / W * 100
  double height_error_pct = 0.0;  ///< |h - H| / H * 100
  /// Mean of the two relative axis errors, % (the "axis error" of the reports).
  double axis_error_pct = 0.0;
  double center_tolerance_px = 0.0;  ///< the rule's centre tolerance for this truth, px
  double axis_tolerance_pct = 0.0;   ///< the rule's width and height tolerance, %
};

/// Why a detection does not match, in words: "centre off by 14.2 px (allowed 5.1)" and/or
/// "width off by 23% (allowed 10%)", "height off by ..."; empty when it matches.
std::string ExplainMismatch(const MatchResult& m);

MatchResult MatchEllipses(const AnnotatedEllipse& detection, const AnnotatedEllipse& truth,
                          const MatchRule& rule = MatchRule());

}  // namespace deck
