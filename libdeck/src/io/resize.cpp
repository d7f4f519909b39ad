// Separable resampling with ImageMagick's default filters (deck::ResizeFrame).
#include "deck/io/resize.hpp"

#include <algorithm>
#include <cmath>
#include <vector>

namespace deck {
namespace {

constexpr double kPi = 3.14159265358979323846;

// Mitchell-Netravali kernel with B = C = 1/3, support 2.
double Mitchell(double x) {
  constexpr double B = 1.0 / 3.0, C = 1.0 / 3.0;
  x = std::abs(x);
  if (x < 1.0)
    return ((12 - 9 * B - 6 * C) * x * x * x + (-18 + 12 * B + 6 * C) * x * x + (6 - 2 * B)) / 6.0;
  if (x < 2.0)
    return ((-B - 6 * C) * x * x * x + (6 * B + 30 * C) * x * x + (-12 * B - 48 * C) * x +
            (8 * B + 24 * C)) /
           6.0;
  return 0.0;
}

// Lanczos: sinc windowed by sinc, 3 lobes, support 3.
double Lanczos3(double x) {
  x = std::abs(x);
  if (x < 1e-9) return 1.0;
  if (x >= 3.0) return 0.0;
  const double px = kPi * x;
  return 3.0 * std::sin(px) * std::sin(px / 3.0) / (px * px);
}

// Taps of one axis: per output coordinate, the first source index and normalised weights.
struct Taps {
  int n = 0;  // taps per output
  std::vector<int> first;
  std::vector<double> w;  // n per output
};

// ImageMagick's separable resampling: output o samples the input at (o + 0.5) / f - 0.5; when
// reducing (f < 1) the kernel is stretched by 1 / f (it averages over the output pixel).
Taps MakeTaps(int in, int out) {
  const double f = static_cast<double>(out) / in;
  const bool enlarge = f >= 1.0;
  const double stretch = enlarge ? 1.0 : 1.0 / f;
  const double support = (enlarge ? 2.0 : 3.0) * stretch;
  Taps t;
  t.n = static_cast<int>(std::ceil(2 * support)) + 1;
  t.first.resize(static_cast<size_t>(out));
  t.w.resize(static_cast<size_t>(out) * t.n);
  for (int o = 0; o < out; ++o) {
    const double src = (o + 0.5) / f - 0.5;
    const int first = static_cast<int>(std::floor(src - support)) + 1;
    t.first[static_cast<size_t>(o)] = first;
    double* w = t.w.data() + static_cast<size_t>(o) * t.n;
    double sum = 0;
    for (int k = 0; k < t.n; ++k) {
      const double x = (src - (first + k)) / stretch;
      sum += w[k] = enlarge ? Mitchell(x) : Lanczos3(x);
    }
    for (int k = 0; k < t.n; ++k) w[k] /= sum;
  }
  return t;
}

}  // namespace

void ResizeFrame(const cv::Mat& gray, double factor, cv::Mat* out) {
  const int w = std::max(1, static_cast<int>(std::lround(gray.cols * factor)));
  const int h = std::max(1, static_cast<int>(std::lround(gray.rows * factor)));
  if (w == gray.cols && h == gray.rows) {
    gray.copyTo(*out);
    return;
  }
  const Taps tx = MakeTaps(gray.cols, w), ty = MakeTaps(gray.rows, h);
  cv::Mat tmp(gray.rows, w, CV_32FC1);
  for (int y = 0; y < gray.rows; ++y) {
    const std::uint8_t* r = gray.ptr<std::uint8_t>(y);
    float* o = tmp.ptr<float>(y);
    for (int x = 0; x < w; ++x) {
      const double* wt = tx.w.data() + static_cast<size_t>(x) * tx.n;
      const int first = tx.first[static_cast<size_t>(x)];
      double v = 0;
      for (int k = 0; k < tx.n; ++k) v += wt[k] * r[std::clamp(first + k, 0, gray.cols - 1)];
      o[x] = static_cast<float>(v);
    }
  }
  out->create(h, w, CV_8UC1);
  std::vector<double> acc(static_cast<size_t>(w));
  for (int y = 0; y < h; ++y) {
    const double* wt = ty.w.data() + static_cast<size_t>(y) * ty.n;
    const int first = ty.first[static_cast<size_t>(y)];
    std::fill(acc.begin(), acc.end(), 0.0);
    for (int k = 0; k < ty.n; ++k) {
      const float* row = tmp.ptr<float>(std::clamp(first + k, 0, gray.rows - 1));
      for (int x = 0; x < w; ++x) acc[static_cast<size_t>(x)] += wt[k] * row[x];
    }
    std::uint8_t* o = out->ptr<std::uint8_t>(y);
    for (int x = 0; x < w; ++x)
      o[x] =
          static_cast<std::uint8_t>(std::clamp(std::lround(acc[static_cast<size_t>(x)]), 0L, 255L));
  }
}

AnnotatedEllipse ScaleAnnotation(const AnnotatedEllipse& a, int in_w, int in_h, int out_w,
                                 int out_h) {
  const double fx = static_cast<double>(out_w) / in_w, fy = static_cast<double>(out_h) / in_h;
  const double f = std::sqrt(fx * fy);
  AnnotatedEllipse r = a;
  r.cx = (a.cx + 0.5) * fx - 0.5;
  r.cy = (a.cy + 0.5) * fy - 0.5;
  r.width = a.width * f;
  r.height = a.height * f;
  return r;
}

}  // namespace deck
