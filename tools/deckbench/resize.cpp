#include "resize.hpp"

#include <utility>

#include "deck/io/resize.hpp"

namespace deckbench {

deck::AnnotatedEllipse ApplyResize(double factor, cv::Mat* gray, cv::Mat* scratch,
                                   const deck::AnnotatedEllipse& a) {
  if (factor == 1.0) return a;
  const int w = gray->cols, h = gray->rows;
  deck::ResizeFrame(*gray, factor, scratch);
  std::swap(*gray, *scratch);
  return deck::ScaleAnnotation(a, w, h, gray->cols, gray->rows);
}

}  // namespace deckbench
