// Match rate of DeckDetector against the fraction of the ring hidden by an occluder inside the
// image, per occluder kind, on synthesized frames with exact truth (deck::synth: the deck wholly
// in view, standard and thin rings, tilts, blur, noise, cast shadows; no built-in occluders).
//
//   bench_occlusion [--frames N] [--seed S] [--csv FILE]
//
// Kinds: leg (a dark bar from outside the deck towards its centre, like a landing-gear leg),
// pole (a dark bar across the whole view, off the centre), shadow (the UAV's shadow: a soft
// disc over the ring where the image is darkened to 40%), glare (a saturated soft disc).
// For each frame, kind and target fraction (0, 10, ..., 60 % of the ring's outer outline), a
// random placement is drawn and the occluder's size is found by bisection so that it covers
// that fraction of the outline (360 samples); the frame is then detected and scored with the
// MBZIRC rule. Not a Google Benchmark: it measures accuracy, not time.
#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <opencv2/imgproc.hpp>
#include <random>
#include <string>
#include <vector>

#include "deck/detector.hpp"
#include "deck/eval/matching.hpp"
#include "deck/synth/synthesizer.hpp"

namespace {

constexpr double kPi = 3.14159265358979323846;
const char* const kKinds[] = {"leg", "pole", "shadow", "glare"};
constexpr int kNumKinds = 4;
constexpr int kNumFractions = 7;  // 0, 10, ..., 60 %

struct Placement {
  double angle = 0, offset = 0, dir = 0;  // kind-specific, drawn once per frame and kind
};

// Draws occluder `kind` of size `s` (px) into `mask` (255 = occluded); for shadow and glare
// the soft mask is the blend weight.
void DrawMask(int kind, const deck::Ellipse& ring, const Placement& pl, double s, cv::Mat* mask) {
  mask->setTo(0);
  const double R = std::sqrt(ring.a * ring.b);
  const cv::Point2d c(ring.cx, ring.cy);
  const cv::Point2d u(std::cos(pl.angle), std::sin(pl.angle));
  const int th = std::max(1, static_cast<int>(std::lround(s)));
  auto P = [](const cv::Point2d& p) {
    return cv::Point(static_cast<int>(std::lround(p.x)), static_cast<int>(std::lround(p.y)));
  };
  switch (kind) {
    case 0:  // leg: from 0.35 R inside to far outside, along direction angle
      cv::line(*mask, P(c + 0.35 * R * u), P(c + 4.0 * R * u), cv::Scalar(255), th, cv::LINE_8);
      break;
    case 1: {  // pole: a line across the view at offset from the centre
      const cv::Point2d d(std::cos(pl.dir), std::sin(pl.dir));
      const cv::Point2d n(-d.y, d.x);
      const cv::Point2d q = c + pl.offset * R * n;
      cv::line(*mask, P(q - 10.0 * R * d), P(q + 10.0 * R * d), cv::Scalar(255), th, cv::LINE_8);
      break;
    }
    default: {  // shadow / glare: a disc centred near the ring at `angle`, radius s
      const cv::Point2d q = c + (0.8 + 0.4 * pl.offset) * R * u;
      cv::circle(*mask, P(q), th, cv::Scalar(255), cv::FILLED, cv::LINE_8);
      break;
    }
  }
}

// Fraction of the ring's outer outline (inside the image) under the mask.
double Hidden(const deck::Ellipse& ring, const cv::Mat& mask) {
  int in = 0, hid = 0;
  for (int k = 0; k < 360; ++k) {
    const auto p = ring.PointAt(2 * kPi * k / 360);
    const int x = static_cast<int>(std::lround(p[0])), y = static_cast<int>(std::lround(p[1]));
    if (x < 0 || y < 0 || x >= mask.cols || y >= mask.rows) continue;
    ++in;
    hid += mask.at<std::uint8_t>(y, x) > 127;
  }
  return in ? static_cast<double>(hid) / in : 0.0;
}

// Paints the occluder into the frame.
void Paint(int kind, const cv::Mat& mask, std::mt19937_64& rng, cv::Mat* img) {
  std::uniform_real_distribution<double> U(0, 1);
  if (kind <= 1) {  // dark solid object with its own shading
    const int level = static_cast<int>(25 + 50 * U(rng));
    img->setTo(cv::Scalar(level), mask);
    return;
  }
  cv::Mat soft;
  mask.convertTo(soft, CV_32F, 1.0 / 255);
  const double sigma = 2.0 + 0.02 * std::max(mask.cols, mask.rows);
  cv::GaussianBlur(soft, soft, cv::Size(0, 0), 0.3 * sigma);
  cv::Mat f;
  img->convertTo(f, CV_32F);
  if (kind == 2) {  // shadow: multiply by 0.4 inside, soft edge
    cv::Mat gain = 1.0 - 0.6 * soft;
    f = f.mul(gain);
  } else {  // glare: towards saturation, soft edge
    f = f + (300.0 - f).mul(soft);
  }
  f.convertTo(*img, CV_8U);
}

}  // namespace

int main(int argc, char** argv) {
  int frames = 60;
  unsigned long long seed = 20261301;
  const char* csv = nullptr;
  for (int i = 1; i + 1 < argc; i += 2) {
    if (!std::strcmp(argv[i], "--frames"))
      frames = std::atoi(argv[i + 1]);
    else if (!std::strcmp(argv[i], "--seed"))
      seed = std::strtoull(argv[i + 1], nullptr, 10);
    else if (!std::strcmp(argv[i], "--csv"))
      csv = argv[i + 1];
    else {
      std::fprintf(stderr, "unknown option %s\n", argv[i]);
      return 2;
    }
  }
  deck::synth::SynthParams p;
  p.seed = seed;
  p.frames = frames * 3;  // room to skip frames whose deck is not wholly in view
  p.negative_probability = 0.0;
  p.border_cut_probability = 0.0;
  p.partial_probability = 0.0;
  p.glare_probability = 0.0;
  p.thin_pattern_probability = 0.3;
  p.min_ring_radius_px = 20.0;
  p.max_ring_radius_px = 120.0;
  std::string why;
  if (!p.IsValid(&why)) {
    std::fprintf(stderr, "bad synth params: %s\n", why.c_str());
    return 2;
  }
  deck::synth::Synthesizer synth(p);
  deck::synth::SynthFrame f;
  deck::DeckDetector det;
  std::mt19937_64 rng(seed ^ 0x5DEECE66DULL);
  std::uniform_real_distribution<double> U(0, 1);
  int n[kNumKinds][kNumFractions] = {}, m[kNumKinds][kNumFractions] = {};
  double achieved[kNumKinds][kNumFractions] = {};
  std::FILE* out = csv ? std::fopen(csv, "w") : nullptr;
  if (out) std::fprintf(out, "frame,kind,target,hidden,found,match,thin\n");
  cv::Mat mask, img;
  int used = 0;
  for (int i = 0; i < p.frames && used < frames; ++i) {
    if (!synth.Render(i, &f) || !f.truth.annotated || f.truth.border_cut) continue;
    const deck::Ellipse ring = f.truth.ring_outer;
    if (!deck::InsideImage(ring.Scaled(1.15), f.image.cols, f.image.rows)) continue;
    ++used;
    mask.create(f.image.rows, f.image.cols, CV_8UC1);
    const deck::AnnotatedEllipse truth = f.truth.annotation.Normalized();
    const double R = std::sqrt(ring.a * ring.b);
    for (int k = 0; k < kNumKinds; ++k) {
      Placement pl;
      pl.angle = 2 * kPi * U(rng);
      pl.offset = k == 1 ? 0.6 * U(rng) : U(rng);
      pl.dir = 2 * kPi * U(rng);
      for (int q = 0; q < kNumFractions; ++q) {
        const double target = 0.1 * q;
        double hidden = 0;
        img = f.image.clone();
        if (q > 0) {
          // Bisection on the occluder's size for the target hidden fraction.
          double lo = 0.5, hi = 6.0 * R;
          for (int it = 0; it < 24; ++it) {
            const double mid = 0.5 * (lo + hi);
            DrawMask(k, ring, pl, mid, &mask);
            (Hidden(ring, mask) < target ? lo : hi) = mid;
          }
          DrawMask(k, ring, pl, hi, &mask);
          hidden = Hidden(ring, mask);
          Paint(k, mask, rng, &img);
        }
        const deck::ImageView view(img.data, img.cols, img.rows,
                                   static_cast<std::ptrdiff_t>(img.step));
        const deck::DeckDetection d = det.Detect(view);
        const bool match =
            d.found && deck::MatchEllipses(deck::ToAnnotation(d.ellipse).Normalized(), truth).match;
        ++n[k][q];
        m[k][q] += match;
        achieved[k][q] += hidden;
        if (out)
          std::fprintf(out, "%d,%s,%.2f,%.3f,%d,%d,%d\n", i, kKinds[k], target, hidden,
                       d.found ? 1 : 0, match ? 1 : 0, f.truth.thin_pattern ? 1 : 0);
      }
    }
  }
  if (out) std::fclose(out);
  std::printf("occlusion synth frames: seed %llu, %d frames per cell (deck wholly in view)\n", seed,
              used);
  std::printf("match rate by fraction of the ring's outline hidden (mean achieved in brackets)\n");
  std::printf("%-8s", "kind");
  for (int q = 0; q < kNumFractions; ++q) std::printf("   %3d%%        ", 10 * q);
  std::printf("\n");
  for (int k = 0; k < kNumKinds; ++k) {
    std::printf("%-8s", kKinds[k]);
    for (int q = 0; q < kNumFractions; ++q)
      std::printf("  %5.3f (%3.0f%%)", n[k][q] ? static_cast<double>(m[k][q]) / n[k][q] : 0.0,
                  n[k][q] ? 100.0 * achieved[k][q] / n[k][q] : 0.0);
    std::printf("\n");
  }
  return 0;
}
