// Test helper (detector tests): renders the MBZIRC deck pattern under a homography, with the
// exact image ellipse of the ring's outer edge. Header-only, OpenCV.
#pragma once

#include <cmath>
#include <opencv2/imgproc.hpp>

#include "deck/core/ellipse.hpp"
#include "deck/core/image_view.hpp"

namespace deck::test {

struct DeckDrawing {
  double ring_inner_ratio = 0.81;
  double arm_width_ratio = 0.12;
  bool ring = true;
  bool cross = true;
  bool square = true;
  int background = 90;
  int white = 235;
  int black = 30;
};

// Canonical deck: ring outer radius kR px centred in a kSize x kSize image.
constexpr int kCanonSize = 1000;
constexpr double kCanonR = 300.0;

inline cv::Mat RenderCanonical(const DeckDrawing& d) {
  const int ss = 2;  // supersampling
  cv::Mat big(kCanonSize * ss, kCanonSize * ss, CV_8UC1, cv::Scalar(d.background));
  const double c = kCanonSize * ss / 2.0, R = kCanonR * ss;
  if (d.square)
    cv::rectangle(big, cv::Point2d(c - 1.3 * R, c - 1.3 * R), cv::Point2d(c + 1.3 * R, c + 1.3 * R),
                  cv::Scalar(d.white), cv::FILLED);
  if (d.ring) {
    cv::circle(big, cv::Point2d(c, c), static_cast<int>(R), cv::Scalar(d.black), cv::FILLED,
               cv::LINE_AA);
    cv::circle(big, cv::Point2d(c, c), static_cast<int>(R * d.ring_inner_ratio),
               cv::Scalar(d.white), cv::FILLED, cv::LINE_AA);
  }
  if (d.cross) {
    const double L = R * d.ring_inner_ratio * 0.99;
    const int w = std::max(1, static_cast<int>(R * d.arm_width_ratio));
    for (double ang : {M_PI / 4, 3 * M_PI / 4}) {
      const cv::Point2d u(std::cos(ang) * L, std::sin(ang) * L);
      cv::line(big, cv::Point2d(c, c) - u, cv::Point2d(c, c) + u, cv::Scalar(d.black), w,
               cv::LINE_AA);
    }
  }
  cv::Mat out;
  cv::resize(big, out, cv::Size(kCanonSize, kCanonSize), 0, 0, cv::INTER_AREA);
  return out;
}

// Homography mapping the canonical deck to an image: centre at (cx, cy), outer radius r px,
// tilt (foreshortening along y, 1 = frontal), rotation rot_rad, and a little perspective.
inline cv::Matx33d MakeHomography(double cx, double cy, double r, double tilt, double rot_rad,
                                  double persp = 0.0) {
  const double s = r / kCanonR, c0 = kCanonSize / 2.0;
  const cv::Matx33d T0(1, 0, -c0, 0, 1, -c0, 0, 0, 1);
  const cv::Matx33d S(s, 0, 0, 0, s * tilt, 0, 0, 0, 1);
  const cv::Matx33d Rm(std::cos(rot_rad), -std::sin(rot_rad), 0, std::sin(rot_rad),
                       std::cos(rot_rad), 0, 0, 0, 1);
  const cv::Matx33d P(1, 0, 0, 0, 1, 0, 0, persp / kCanonR, 1);
  const cv::Matx33d T1(1, 0, cx, 0, 1, cy, 0, 0, 1);
  return T1 * Rm * S * P * T0;
}

// Image of the ring's outer circle under H.
inline Ellipse OuterEllipse(const cv::Matx33d& H) {
  const double c0 = kCanonSize / 2.0, R = kCanonR;
  const cv::Matx33d C(1, 0, -c0, 0, 1, -c0, -c0, -c0, c0 * c0 + c0 * c0 - R * R);
  const cv::Matx33d Hi = H.inv();
  const cv::Matx33d Cp = Hi.t() * C * Hi;
  Conic q{Cp(0, 0), 2 * Cp(0, 1), Cp(1, 1), 2 * Cp(0, 2), 2 * Cp(1, 2), Cp(2, 2)};
  Ellipse e;
  FromConic(q, &e);
  return e;
}

// Renders the deck into a width x height image (background elsewhere) with mild noise.
inline cv::Mat RenderDeck(const DeckDrawing& d, const cv::Matx33d& H, int width = 640,
                          int height = 360, double noise_sigma = 3.0, unsigned seed = 1) {
  const cv::Mat canon = RenderCanonical(d);
  cv::Mat out;
  cv::warpPerspective(canon, out, cv::Mat(H), cv::Size(width, height), cv::INTER_LINEAR,
                      cv::BORDER_CONSTANT, cv::Scalar(d.background));
  if (noise_sigma > 0) {
    cv::Mat n(out.size(), CV_16SC1);
    cv::RNG rng(seed);
    rng.fill(n, cv::RNG::NORMAL, 0, noise_sigma);
    cv::Mat o16;
    out.convertTo(o16, CV_16SC1);
    o16 += n;
    o16.convertTo(out, CV_8UC1);
  }
  return out;
}

inline ImageView View(const cv::Mat& m) {
  return ImageView(m.data, m.cols, m.rows, static_cast<std::ptrdiff_t>(m.step));
}

}  // namespace deck::test
