// The annotation convention, checked on the real frames: the annotated ellipse (a RotatedRect
// with full axes in degrees) lies on the OUTER edge of the black ring. Along rays from the
// centre, the mean intensity rises most steeply (dark ring -> white surround) at scale 1.0.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <opencv2/imgproc.hpp>

#include "deck/io/dataset.hpp"
#include "deck/io/image_io.hpp"
#include "test_support.hpp"

namespace deck {
namespace {

// Mean intensity on the ellipse scaled by s, over the samples inside the image.
double RingMean(const cv::Mat& g, const Ellipse& e, double s, int* used) {
  double sum = 0;
  int n = 0;
  for (int k = 0; k < 360; ++k) {
    const auto p = e.Scaled(s).PointAt(k * 3.14159265358979 / 180.0);
    const int x = static_cast<int>(std::lround(p[0])), y = static_cast<int>(std::lround(p[1]));
    if (x < 0 || y < 0 || x >= g.cols || y >= g.rows) continue;
    sum += g.at<uchar>(y, x);
    ++n;
  }
  *used = n;
  return n ? sum / n : 0;
}

TEST(AnnotationConvention, AnnotatedEllipseIsTheOuterEdgeOfTheRing) {
  DECK_REQUIRE_DATASET();
  Dataset data;
  ASSERT_TRUE(LoadDataset({test::DatasetDir()}, &data).ok());
  ASSERT_GE(data.sequences.size(), 5u);
  std::vector<double> edge_scales;
  int checked = 0;
  for (const Sequence& seq : data.sequences) {
    int taken = 0, seen = 0;
    for (const FrameEntry& f : seq.frames) {
      if (f.truth != Truth::kPositive || f.ellipse.width < 40) continue;
      if (seen++ % 7 != 0) continue;  // spread the samples over the sequence
      cv::Mat g;
      ASSERT_TRUE(LoadGray(f.path, &g).ok()) << f.path;
      const Ellipse e = FromAnnotation(f.ellipse);
      // Profile over scales 0.85 .. 1.15; keep the scale of the steepest dark->bright rise.
      double best = -1e9, best_s = 0;
      int used = 0;
      for (double s = 0.86; s <= 1.14; s += 0.005) {
        int u1, u2;
        const double d = RingMean(g, e, s + 0.01, &u1) - RingMean(g, e, s - 0.01, &u2);
        used = std::min(u1, u2);
        if (d > best) {
          best = d;
          best_s = s;
        }
      }
      if (used < 90) continue;  // mostly out of view
      edge_scales.push_back(best_s);
      ++checked;
      if (++taken == 5) break;
    }
  }
  ASSERT_GE(checked, 30);
  std::sort(edge_scales.begin(), edge_scales.end());
  const double median = edge_scales[edge_scales.size() / 2];
  EXPECT_NEAR(median, 1.0, 0.015) << "the annotated ellipse is not the outer ring edge";
  const auto near = std::count_if(edge_scales.begin(), edge_scales.end(),
                                  [](double s) { return std::abs(s - 1.0) <= 0.035; });
  EXPECT_GE(static_cast<double>(near) / edge_scales.size(), 0.85)
      << "of " << edge_scales.size() << " frames, only " << near << " have the edge at 1.0";
}

}  // namespace
}  // namespace deck
