/// \file
/// \brief Frames and annotations at another size, resampled the way ImageMagick's
/// `convert -resize P%` does by default (for evaluating a dataset at another resolution).
///
/// \code
///   cv::Mat big;
///   deck::ResizeFrame(gray, 3.0, &big);                          // 640x360 -> 1920x1080
///   deck::AnnotatedEllipse t = deck::ScaleAnnotation(truth, 640, 360, big.cols, big.rows);
/// \endcode
#pragma once

#include <opencv2/core/mat.hpp>

#include "deck/core/ellipse.hpp"

namespace deck {

/// Resizes an 8-bit grey frame by `factor` (> 0) to round(factor * size) px with ImageMagick's
/// default filters, so that factor F gives the frames `convert -resize F*100%` makes (within
/// a few grey levels): enlarging with the Mitchell-Netravali cubic (B = C = 1/3, support 2),
/// reducing with 3-lobe Lanczos stretched by 1 / factor; separable, edge pixels repeated.
/// Factor 1 copies. Not for the per-frame path (allocates, double precision).
void ResizeFrame(const cv::Mat& gray, double factor, cv::Mat* out);

/// An annotation (centre px, full axes) moved to a frame resized from in_w x in_h to out_w x
/// out_h: pixel centres map as x' = (x + 0.5) out_w / in_w - 0.5 (the mapping both resizers
/// use), axes by the geometric mean of the two factors (exact when the aspect is kept).
AnnotatedEllipse ScaleAnnotation(const AnnotatedEllipse& a, int in_w, int in_h, int out_w,
                                 int out_h);

}  // namespace deck
