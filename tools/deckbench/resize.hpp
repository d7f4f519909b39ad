// deckbench eval --resize: a dataset evaluated at another size, frames and truth scaled alike.
#pragma once

#include <opencv2/core.hpp>

#include "deck/core/ellipse.hpp"

namespace deckbench {

/// Resizes an 8-bit grey frame by `factor` (> 0) to round(factor * size) px with ImageMagick's
/// default filters, so that `--resize F` gives the frames `convert -resize F*100%` makes
/// (within a few grey levels): enlarging with the Mitchell-Netravali cubic (B = C = 1/3,
/// support 2), reducing with 3-lobe Lanczos stretched by 1 / factor; separable, edge pixels
/// repeated. Factor 1 copies.
void ResizeFrame(const cv::Mat& gray, double factor, cv::Mat* out);

/// An annotation (centre px, full axes) moved to a frame resized from in_w x in_h to out_w x
/// out_h: pixel centres map as x' = (x + 0.5) out_w / in_w - 0.5 (the mapping both resizers
/// use), axes by the geometric mean of the two factors (exact when the aspect is kept).
deck::AnnotatedEllipse ScaleAnnotation(const deck::AnnotatedEllipse& a, int in_w, int in_h,
                                       int out_w, int out_h);

/// `--resize`: resizes *gray in place by `factor` (1: untouched; `scratch` is a work buffer)
/// and returns the annotation `a` moved to the new frame.
deck::AnnotatedEllipse ApplyResize(double factor, cv::Mat* gray, cv::Mat* scratch,
                                   const deck::AnnotatedEllipse& a);

}  // namespace deckbench
