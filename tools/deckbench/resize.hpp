// deckbench eval --resize: a dataset evaluated at another size, frames and truth scaled alike
// (deck::ResizeFrame: ImageMagick's default filters).
#pragma once

#include <opencv2/core.hpp>

#include "deck/core/ellipse.hpp"

namespace deckbench {

/// `--resize`: resizes *gray in place by `factor` (1: untouched; `scratch` is a work buffer)
/// and returns the annotation `a` moved to the new frame.
deck::AnnotatedEllipse ApplyResize(double factor, cv::Mat* gray, cv::Mat* scratch,
                                   const deck::AnnotatedEllipse& a);

}  // namespace deckbench
