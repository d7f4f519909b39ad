// DeckDetector on the real MBZIRC frames with the authors' matching rule (centre within
// 0.1*min(W,H), W and H within 10%, after width<=height normalisation). Floors well below the
// measured values (see the detector report) so that the test fails on real regressions only.
#include <gtest/gtest.h>

#include <dirent.h>
#include <algorithm>
#include <cmath>
#include <fstream>
#include <opencv2/imgcodecs.hpp>
#include <sstream>
#include <string>
#include <vector>

#include "deck/detector.hpp"
#include "test_support.hpp"

namespace deck {
namespace {

std::vector<std::string> Sequences(const std::string& root) {
  std::vector<std::string> out;
  if (DIR* d = opendir(root.c_str())) {
    while (dirent* e = readdir(d)) {
      const std::string n = e->d_name;
      if (n[0] != '.' && std::ifstream(root + "/" + n + "/ground_truth.txt").good())
        out.push_back(n);
    }
    closedir(d);
  }
  std::sort(out.begin(), out.end());
  return out;
}

TEST(DetectorData, F1OnRealFrames) {
  DECK_REQUIRE_DATASET();
  const std::string root = test::DatasetDir();
  DeckDetector det;
  int tp = 0, fp = 0, fn = 0, neg = 0, neg_fp = 0, cut = 0, cut_tp = 0;
  std::vector<double> centre_err;
  for (const std::string& seq : Sequences(root)) {
    std::ifstream f(root + "/" + seq + "/ground_truth.txt");
    std::string line;
    std::getline(f, line);  // header
    int row = 0;
    while (std::getline(f, line)) {
      if (row++ % 2) continue;  // every other frame keeps the test short
      std::istringstream is(line);
      std::string name;
      double has, v[5];
      is >> name >> has >> v[0] >> v[1] >> v[2] >> v[3] >> v[4];
      if (v[0] == -1 && v[1] == -1 && v[2] == -1) continue;  // never annotated
      const cv::Mat im = cv::imread(root + "/" + seq + "/" + name, cv::IMREAD_GRAYSCALE);
      ASSERT_FALSE(im.empty()) << name;
      const DeckDetection d =
          det.Detect(ImageView(im.data, im.cols, im.rows, static_cast<std::ptrdiff_t>(im.step)));
      if (has < 0.5) {
        ++neg;
        if (d.found) ++fp, ++neg_fp;
        continue;
      }
      const AnnotatedEllipse t = AnnotatedEllipse{v[0], v[1], v[2], v[3], v[4]}.Normalized();
      const bool is_cut = !InsideImage(FromAnnotation(t), im.cols, im.rows);
      cut += is_cut;
      bool match = false;
      if (d.found) {
        const AnnotatedEllipse a = ToAnnotation(d.ellipse);
        const double ce = std::hypot(a.cx - t.cx, a.cy - t.cy);
        match = ce <= 0.1 * std::min(t.width, t.height) &&
                std::abs(a.width - t.width) <= 0.1 * t.width &&
                std::abs(a.height - t.height) <= 0.1 * t.height;
        if (match) centre_err.push_back(ce);
      }
      if (match) {
        ++tp;
        cut_tp += is_cut;
      } else {
        ++fn;
        if (d.found) ++fp;
      }
    }
  }
  ASSERT_GT(tp + fn, 500) << "expected the shared MBZIRC frames";
  const double f1 = 2.0 * tp / (2.0 * tp + fp + fn);
  std::sort(centre_err.begin(), centre_err.end());
  const double median = centre_err[centre_err.size() / 2];
  RecordProperty("f1", std::to_string(f1));
  EXPECT_GE(f1, 0.98) << "tp " << tp << " fp " << fp << " fn " << fn;
  EXPECT_LE(neg_fp, std::max(1, neg / 50)) << "false positives on frames without a deck";
  EXPECT_GE(static_cast<double>(cut_tp) / std::max(1, cut), 0.88) << "border-cut recall";
  EXPECT_LE(median, 1.0) << "median centre error, px";
}

}  // namespace
}  // namespace deck
