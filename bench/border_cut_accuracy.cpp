// Accuracy of DeckDetector on synthesized border-cut frames (exact truth), per visible fraction
// of the ring's outer ellipse: detection rate, match rate under the MBZIRC rule (centre within
// 0.1 min(W, H), W and H within 10 %) and the distribution of centre and axis errors.
//
//   bench_border_cut [--frames N] [--seed S] [--thin P] [--blur SIGMA] [--tilt DEG] [--ring-refine
//   0|1]
//                    [--csv FILE] [--dump DIR (frames not matched, PNG)]
//                    [--index I (frame I only)] [--pattern-fit 0|1]
//                    [--negatives P (share of frames rendered without a deck: false positives)]
//
// Not a Google Benchmark: it measures accuracy, not time. Frames are rendered by
// deck::synth::Synthesizer with every positive cut by the border (no occluders, no negatives).
// The frames not matched are split by what went wrong (see `Miss`), so that a change can be
// aimed at the largest class; --dump draws the truth (green) and the detection (red).
#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <string>
#include <vector>

#include "deck/detector.hpp"
#include "deck/eval/matching.hpp"
#include "deck/synth/synthesizer.hpp"

#include <opencv2/imgcodecs.hpp>
#include <opencv2/imgproc.hpp>

namespace {

// Why a frame was not matched.
enum Miss {
  kMatched = 0,
  kNoneNoCandidate,  // nothing found, and no border-cut candidate reached the pattern fit
  kNoneRejected,     // nothing found: the pattern fit ran and was not accepted
  kWrongRingSearch,  // found by the ring search (verified), outside the matching rule
  kWrongPattern,     // completed from the pattern, outside the matching rule
  kMissKinds
};
const char* const kMissNames[kMissKinds] = {
    "matched", "none, no border candidate fitted", "none, pattern fit not accepted",
    "wrong, verified by the ring search", "wrong, completed from the pattern"};

struct Row {
  Miss miss = kMatched;
  double vis = 0;
  bool thin = false;
  bool found = false;
  bool match = false;
  double centre_rel = 0;        // centre error / min(W, H)
  double w_err = 0, h_err = 0;  // signed relative errors of W and H
};

double Quantile(std::vector<double> v, double q) {
  if (v.empty()) return NAN;
  std::sort(v.begin(), v.end());
  const size_t k = std::min(v.size() - 1, static_cast<size_t>(q * (v.size() - 1) + 0.5));
  return v[k];
}

void Report(const char* name, const std::vector<Row>& rows) {
  const double edges[] = {0.3, 0.45, 0.6, 0.75, 0.9, 1.0};
  std::printf("\n%s\n", name);
  std::printf("%-11s %5s %6s %6s | %8s %8s | %8s %8s %8s | %8s %8s\n", "visible", "n", "det",
              "match", "cen_med", "cen_p90", "|ax|med", "|ax|p90", "ax_bias", "W_bias", "H_bias");
  int tn = 0, tf = 0, tm = 0;
  for (int b = 0; b < 5; ++b) {
    std::vector<double> cen, ax, sax, wb, hb;
    int n = 0, f = 0, m = 0;
    for (const Row& r : rows) {
      if (r.vis < edges[b] || r.vis >= edges[b + 1]) continue;
      ++n;
      if (!r.found) continue;
      ++f;
      if (r.match) ++m;
      cen.push_back(r.centre_rel);
      ax.push_back(std::max(std::abs(r.w_err), std::abs(r.h_err)));
      sax.push_back(0.5 * (r.w_err + r.h_err));
      wb.push_back(r.w_err);
      hb.push_back(r.h_err);
    }
    tn += n;
    tf += f;
    tm += m;
    std::printf("[%.2f,%.2f) %5d %6.3f %6.3f | %8.3f %8.3f | %8.3f %8.3f %+8.3f | %+8.3f %+8.3f\n",
                edges[b], edges[b + 1], n, n ? double(f) / n : 0.0, n ? double(m) / n : 0.0,
                Quantile(cen, 0.5), Quantile(cen, 0.9), Quantile(ax, 0.5), Quantile(ax, 0.9),
                Quantile(sax, 0.5), Quantile(wb, 0.5), Quantile(hb, 0.5));
  }
  std::printf("%-11s %5d %6.3f %6.3f\n", "all", tn, tn ? double(tf) / tn : 0.0,
              tn ? double(tm) / tn : 0.0);
}

// The frames not matched by class: with 30-45% of the ring in view (the row of the bar)
// and in all.
void ReportMisses(const std::vector<Row>& rows) {
  int low[kMissKinds] = {0}, all[kMissKinds] = {0};
  int nlow = 0;
  for (const Row& r : rows) {
    ++all[r.miss];
    if (r.vis >= 0.3 && r.vis < 0.45) {
      ++nlow;
      ++low[r.miss];
    }
  }
  std::printf("\nframes not matched, by class (share of the frames)\n");
  std::printf("%-36s %16s %16s\n", "class", "[0.30,0.45)", "all");
  for (int k = 1; k < kMissKinds; ++k)
    std::printf("%-36s %5d (%6.3f) %7d (%6.3f)\n", kMissNames[k], low[k],
                nlow ? double(low[k]) / nlow : 0.0, all[k],
                rows.empty() ? 0.0 : double(all[k]) / rows.size());
}

// The frame with the truth (green) and the detection (red, when one) drawn, for --dump.
cv::Mat Overlay(const cv::Mat& gray, const deck::AnnotatedEllipse* truth,
                const deck::AnnotatedEllipse* detection) {
  cv::Mat bgr;
  cv::cvtColor(gray, bgr, cv::COLOR_GRAY2BGR);
  const auto draw = [&](const deck::AnnotatedEllipse& e, const cv::Scalar& colour) {
    cv::ellipse(
        bgr,
        cv::RotatedRect(cv::Point2f(static_cast<float>(e.cx), static_cast<float>(e.cy)),
                        cv::Size2f(static_cast<float>(e.width), static_cast<float>(e.height)),
                        static_cast<float>(e.angle_deg)),
        colour, 1, cv::LINE_AA);
  };
  if (truth) draw(*truth, cv::Scalar(0, 200, 0));
  if (detection) draw(*detection, cv::Scalar(0, 0, 255));
  return bgr;
}

}  // namespace

int main(int argc, char** argv) {
  int frames = 400;
  unsigned long long seed = 20261214;
  double thin = 0.5;
  double blur = 1.2;
  double tilt = 75.0;
  const char* csv = nullptr;
  const char* dump = nullptr;  // folder for the frames not matched
  int only = -1;               // --index I: frame I alone
  double negatives = 0.0;      // share of the frames without a deck
  deck::DeckDetectorParams dp;
  for (int i = 1; i + 1 < argc; i += 2) {
    if (!std::strcmp(argv[i], "--frames"))
      frames = std::atoi(argv[i + 1]);
    else if (!std::strcmp(argv[i], "--seed"))
      seed = std::strtoull(argv[i + 1], nullptr, 10);
    else if (!std::strcmp(argv[i], "--thin"))
      thin = std::atof(argv[i + 1]);
    else if (!std::strcmp(argv[i], "--blur"))
      blur = std::atof(argv[i + 1]);
    else if (!std::strcmp(argv[i], "--tilt"))
      tilt = std::atof(argv[i + 1]);
    else if (!std::strcmp(argv[i], "--csv"))
      csv = argv[i + 1];
    else if (!std::strcmp(argv[i], "--index"))
      only = std::atoi(argv[i + 1]);
    else if (!std::strcmp(argv[i], "--dump"))
      dump = argv[i + 1];
    else if (!std::strcmp(argv[i], "--negatives"))
      negatives = std::atof(argv[i + 1]);
    else if (!std::strcmp(argv[i], "--pattern-fit"))
      dp.pattern_fit = std::atoi(argv[i + 1]) != 0;
    else if (!std::strcmp(argv[i], "--ring-refine"))
      dp.ring_refine = std::atoi(argv[i + 1]) != 0;
    else {
      std::fprintf(stderr, "unknown option %s\n", argv[i]);
      return 2;
    }
  }
  deck::synth::SynthParams p;
  p.seed = seed;
  p.frames = frames;
  p.negative_probability = negatives;
  p.border_cut_probability = 1.0;
  p.partial_probability = 0.0;
  p.thin_pattern_probability = thin;
  p.min_ring_radius_px = 20.0;
  p.blur_sigma_max = blur;
  p.max_tilt_deg = tilt;
  std::string why;
  if (!p.IsValid(&why)) {
    std::fprintf(stderr, "bad synth params: %s\n", why.c_str());
    return 2;
  }
  deck::synth::Synthesizer synth(p);
  deck::synth::SynthFrame f;
  deck::DeckDetector det(dp);
  std::vector<Row> rows;
  std::FILE* out = csv ? std::fopen(csv, "w") : nullptr;
  if (out)
    std::fprintf(out,
                 "index,thin,visible,found,match,true_cx,true_cy,true_w,true_h,true_deg,"
                 "det_cx,det_cy,det_w,det_h,det_deg,completed_from_pattern,miss\n");
  int empty = 0, false_pos = 0, false_pattern = 0;
  for (int i = only >= 0 ? only : 0; i < (only >= 0 ? only + 1 : frames); ++i) {
    if (!synth.Render(i, &f)) continue;
    const cv::Mat& im = f.image;
    const deck::ImageView view(im.data, im.cols, im.rows, static_cast<std::ptrdiff_t>(im.step));
    if (!f.truth.has_target) {
      ++empty;
      const deck::DeckDetection d = det.Detect(view);
      if (d.found) {
        ++false_pos;
        false_pattern += d.completed_from_pattern;
        const deck::AnnotatedEllipse a = deck::ToAnnotation(d.ellipse);
        if (dump)
          cv::imwrite(std::string(dump) + "/false_positive" + std::to_string(i) +
                          (d.completed_from_pattern ? "_pattern" : "") + ".png",
                      Overlay(im, nullptr, &a));
      }
      continue;
    }
    if (!f.truth.annotated || !f.truth.border_cut) continue;
    deck::DetectionStats stats;
    const deck::DeckDetection d = det.Detect(view, &stats);
    Row r;
    r.vis = deck::VisibleFraction(f.truth.ring_outer, im.cols, im.rows, 360);
    r.thin = f.truth.thin_pattern;
    r.found = d.found;
    const deck::AnnotatedEllipse t = f.truth.annotation.Normalized();
    deck::AnnotatedEllipse a;
    if (d.found) {
      a = deck::ToAnnotation(d.ellipse).Normalized();
      const deck::MatchResult m = deck::MatchEllipses(a, t);
      r.match = m.match;
      r.centre_rel = m.center_error_px / std::min(t.width, t.height);
      r.w_err = (a.width - t.width) / t.width;
      r.h_err = (a.height - t.height) / t.height;
    }
    if (!r.match)
      r.miss = !d.found ? (stats.pattern_fits > 0 ? kNoneRejected : kNoneNoCandidate)
                        : (d.completed_from_pattern ? kWrongPattern : kWrongRingSearch);
    rows.push_back(r);
    if (dump && !r.match)
      cv::imwrite(
          std::string(dump) + "/miss" + std::to_string(i) + (d.found ? "_wrong" : "_none") + ".png",
          Overlay(im, &t, d.found ? &a : nullptr));
    if (out)
      std::fprintf(out,
                   "%d,%d,%.3f,%d,%d,%.2f,%.2f,%.2f,%.2f,%.2f,%.2f,%.2f,%.2f,%.2f,%.2f,%d,%d\n", i,
                   r.thin ? 1 : 0, r.vis, r.found ? 1 : 0, r.match ? 1 : 0, t.cx, t.cy, t.width,
                   t.height, t.angle_deg, a.cx, a.cy, a.width, a.height, a.angle_deg,
                   d.completed_from_pattern ? 1 : 0, static_cast<int>(r.miss));
  }
  if (out) std::fclose(out);
  std::vector<Row> std_rows, thin_rows;
  for (const Row& r : rows) (r.thin ? thin_rows : std_rows).push_back(r);
  std::printf(
      "border-cut synth frames: seed %llu, %zu frames, blur sigma <= %.2f, tilt <= %.0f deg\n",
      seed, rows.size(), blur, tilt);
  std::printf("cen: centre error / min(W,H); |ax|: max(|dW|/W, |dH|/H); bias: median signed\n");
  Report("standard ring (inner 0.79-0.83)", std_rows);
  Report("thin ring (inner 0.955)", thin_rows);
  Report("all", rows);
  ReportMisses(rows);
  if (empty > 0)
    std::printf(
        "\nframes without a deck: %d, false positives: %d (completed from the pattern: %d)\n",
        empty, false_pos, false_pattern);
  return 0;
}
