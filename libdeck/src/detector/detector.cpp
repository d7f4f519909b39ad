// Deck detector: general ellipse detector (dark-inside ellipses) + deck pattern verification.
#include "deck/detector.hpp"

#include <algorithm>
#include <chrono>
#include <cmath>

#include "deck/core/status.hpp"
#include "internal/edge_refit.hpp"
#include "internal/image_reduce.hpp"
#include "internal/ring_refine.hpp"

namespace deck {

bool DeckDetectorParams::IsValid(std::string* why) const {
  auto fail = [why](const char* m) {
    if (why) *why = m;
    return false;
  };
  if (!(min_semi_axis_px >= 1.0)) return fail("min_semi_axis_px must be >= 1");
  if (!(min_confidence >= 0.0 && min_confidence <= 1.0))
    return fail("min_confidence must be in [0, 1]");
  if (!(max_verified >= 1)) return fail("max_verified must be >= 1");
  if (!(min_support > 0 && min_support <= 1)) return fail("min_support must be in (0, 1]");
  if (!(fallback_max_groups >= 1)) return fail("fallback_max_groups must be >= 1");
  if (!(reference_size_px >= 64 && reference_size_px <= 8192))
    return fail("reference_size_px must be in [64, 8192]");
  if (!(fallback_max_edge_fraction > 0 && fallback_max_edge_fraction <= 1))
    return fail("fallback_max_edge_fraction must be in (0, 1]");
  EllipseDetectorParams e = ellipses;
  e.min_semi_minor_px = min_semi_axis_px;
  e.polarity = kDarkInside;
  if (!e.IsValid(why)) return false;
  if (!pattern.IsValid(why)) return false;
  return verify.IsValid(why);
}

std::vector<std::pair<std::string, double>> DeckDetectorParams::ToList() const {
  return {{"reference_size_px", reference_size_px},
          {"min_semi_axis_px", min_semi_axis_px},
          {"min_confidence", min_confidence},
          {"max_verified", max_verified},
          {"min_support", min_support},
          {"edges.low_threshold", ellipses.edges.low_threshold},
          {"edges.high_threshold", ellipses.edges.high_threshold},
          {"edges.min_chain_pixels", ellipses.edges.min_chain_pixels},
          {"arcs.polyline_tolerance_px", ellipses.arcs.polyline_tolerance_px},
          {"arcs.max_turn_rad", ellipses.arcs.max_turn_rad},
          {"arcs.min_length_px", ellipses.arcs.min_length_px},
          {"grouping.max_arcs", ellipses.grouping.max_arcs},
          {"grouping.max_groups", ellipses.grouping.max_groups},
          {"fit.max_rms_residual_px", ellipses.fit.max_rms_residual_px},
          {"validation.min_support", ellipses.validation.min_support},
          {"validation.min_coverage", ellipses.validation.min_coverage},
          {"pattern.ring_inner_ratio", pattern.ring_inner_ratio},
          {"verify.min_ring_fraction", verify.min_ring_fraction},
          {"verify.min_cross_score", verify.min_cross_score}};
}

namespace {
// The ellipse stages' params for a working image whose object scale is `scale` times the
// reference's: the size-like bounds scaled, the pixel-level tolerances kept.
EllipseDetectorParams StageParams(const DeckDetectorParams& p, double scale) {
  EllipseDetectorParams e = p.ellipses;
  e.min_semi_minor_px = std::max(1.0, p.min_semi_axis_px * scale);
  e.max_semi_major_px = std::max(e.min_semi_minor_px + 1.0, p.ellipses.max_semi_major_px * scale);
  e.polarity = kDarkInside;
  return e;
}

EllipseDetectorParams FullResParams(const DeckDetectorParams& p, double scale) {
  EllipseDetectorParams e = StageParams(p, scale);
  e.downscale = 1;
  e.grouping.max_groups = std::min(e.grouping.max_groups, p.fallback_max_groups);
  return e;
}

double MsSince(std::chrono::steady_clock::time_point t0) {
  return std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - t0).count();
}
}  // namespace

WorkingScale DeckDetectorParams::ScaleFor(int width, int height) const {
  WorkingScale w;
  w.scale = std::max(width, height) / reference_size_px;
  w.factor = std::max(1, std::min(16, static_cast<int>(std::floor(w.scale + 0.5))));
  w.working_scale = w.scale / w.factor;
  return w;
}

struct DeckDetector::Impl {
  DeckDetectorParams params;
  double stage_scale = 1.0;  // object scale the ellipse stages were built for
  EllipseDetector ellipses;
  EllipseDetector ellipses_full;  // fallback pass
  DeckVerifier verifier;
  internal::RingRefineBuffers ring_buf;
  internal::ReduceBuffers reduce_buf;
  std::vector<Point2f> refit_pts;
  DeckDetection Run(const ImageView& image, const RectI& roi, DetectionStats* stats);
  explicit Impl(const DeckDetectorParams& p)
      : params(p),
        ellipses(StageParams(p, 1.0)),
        ellipses_full(FullResParams(p, 1.0)),
        verifier(p.pattern, p.verify) {
    refit_pts.reserve(2048);
  }

  // Rebuilds the ellipse stages when the working image's object scale changes (a new frame
  // size): their buffers grow again once, like on the first frame.
  void SetStageScale(double scale) {
    if (scale == stage_scale) return;
    ellipses = EllipseDetector(StageParams(params, scale));
    ellipses_full = EllipseDetector(FullResParams(params, scale));
    stage_scale = scale;
  }

  // Verifies the best candidates (working-image px, mapped to full-image px by `frame`) on the
  // full-resolution image; fills *best when one is accepted. Returns the accepted count.
  int VerifyCandidates(const ImageView& image, const std::vector<ScoredEllipse>& cands,
                       const internal::ReducedFrame& frame, DeckDetection* best) const {
    double best_rank = -1;
    int verified = 0;
    const int nv = std::min(static_cast<int>(cands.size()), params.max_verified);
    for (int i = 0; i < nv; ++i) {
      const ScoredEllipse& c = cands[i];
      if (c.support < params.min_support) continue;
      const Ellipse full = frame.ToFull(c.ellipse);
      const DeckVerification v = verifier.Verify(image, full, frame.factor);
      if (!v.accepted || v.confidence < params.min_confidence) continue;
      ++verified;
      const double rank = v.confidence * c.score;
      if (rank > best_rank) {
        best_rank = rank;
        best->found = true;
        best->ellipse = full;
        best->confidence = v.confidence;
        best->support = c.support;
        best->verification = v;
      }
    }
    return verified;
  }
};

DeckDetector::DeckDetector(const DeckDetectorParams& params) {
  std::string why;
  DECK_ENSURE(params.IsValid(&why), why.c_str());
  impl_.reset(new Impl(params));
}
DeckDetector::~DeckDetector() = default;
DeckDetector::DeckDetector(DeckDetector&&) noexcept = default;
DeckDetector& DeckDetector::operator=(DeckDetector&&) noexcept = default;

const DeckDetectorParams& DeckDetector::params() const { return impl_->params; }

DeckDetection DeckDetector::Detect(const ImageView& image, DetectionStats* stats) noexcept {
  return Detect(image, RectI{0, 0, image.width, image.height}, stats);
}

DeckDetection DeckDetector::Detect(const ImageView& image, const RectI& roi,
                                   DetectionStats* stats) noexcept {
  if (stats) *stats = DetectionStats();
  if (image.empty() || image.width < 8 || image.height < 8 || image.stride_bytes < image.width)
    return DeckDetection();
  try {
    return impl_->Run(image, ClipToImage(roi, image.width, image.height), stats);
  } catch (...) {  // only std::bad_alloc can reach here; a bad frame is "not found"
    if (stats) *stats = DetectionStats();
    return DeckDetection();
  }
}

DeckDetection DeckDetector::Impl::Run(const ImageView& image, const RectI& roi,
                                      DetectionStats* stats) {
  const auto t0 = std::chrono::steady_clock::now();
  DeckDetection best;
  // The working image: the ROI box-reduced to about the reference size (the frame's size, not
  // the ROI's, sets the factor, so that an ROI search sees the deck as the full frame does).
  const WorkingScale ws = params.ScaleFor(image.width, image.height);
  SetStageScale(ws.working_scale);
  const int k = ws.factor;
  ImageView work = image;
  RectI wroi = roi;
  internal::ReducedFrame frame;
  double reduce_ms = 0;
  if (k > 1) {
    work = internal::BoxReduce(image, roi, k, &reduce_buf);
    wroi = RectI{0, 0, work.width, work.height};
    frame = internal::ReducedFrame::Of(roi, k);
    reduce_ms = MsSince(t0);
  }
  EllipseDetectorStats es;
  int verified = 0;
  double verify_ms = 0;
  if (!work.empty() && work.width >= 8 && work.height >= 8) {
    const std::vector<ScoredEllipse>& cands = ellipses.Detect(work, wroi, &es);
    auto tv = std::chrono::steady_clock::now();
    verified = VerifyCandidates(image, cands, frame, &best);
    verify_ms = MsSince(tv);
  }
  bool fallback = false;
  const double reduced_px = static_cast<double>(std::max(0, wroi.width)) *
                            std::max(0, wroi.height) /
                            (params.ellipses.downscale * params.ellipses.downscale);
  const bool cluttered = es.edges.edge_pixels > params.fallback_max_edge_fraction * reduced_px;
  if (!best.found && params.full_res_fallback && params.ellipses.downscale > 1 && !cluttered &&
      !work.empty() && work.width >= 8 && work.height >= 8) {
    fallback = true;
    EllipseDetectorStats fs;
    const std::vector<ScoredEllipse>& c2 = ellipses_full.Detect(work, wroi, &fs);
    auto tv = std::chrono::steady_clock::now();
    verified += VerifyCandidates(image, c2, frame, &best);
    verify_ms += MsSince(tv);
    es.edges.ms += fs.edges.ms;
    es.arcs.ms += fs.arcs.ms;
    es.grouping.ms += fs.grouping.ms;
    es.fitting_ms += fs.fitting_ms;
    es.validation_ms += fs.validation_ms;
    es.candidates += fs.candidates;
  }
  double refine_ms = 0;
  if (best.found) {
    const auto tr = std::chrono::steady_clock::now();
    // Searched on a reduced image: refit the winner on the full-resolution frame, with the
    // sampling scaled by k (the same tolerance to blur, k times finer positions).
    if (k > 1 && params.ellipses.full_res_refine) {
      internal::EdgeRefitParams rp;
      rp.search_px = params.ellipses.refine_search_px * k;
      rp.px_scale = k;
      rp.min_points = params.ellipses.fit.min_points;
      rp.polarity = kDarkInside;
      best.ellipse = internal::RefitOnEdges(image, roi, best.ellipse, rp, &refit_pts).Canonical();
    }
    best.border_cut = !InsideImage(best.ellipse, image.width, image.height);
    // Border-cut decks: refit the outer edge jointly with the ring's inner edge.
    if (best.border_cut && params.ring_refine) {
      const double r_hi = std::min(0.985, 1.0 - 1.5 * k / std::max(1.0, best.ellipse.b));
      internal::RingRefine(image, &best.ellipse, 0.70, r_hi, &ring_buf, k);
    }
    refine_ms = MsSince(tr);
  }
  if (stats) {
    stats->reduce_ms = reduce_ms;
    stats->edges_ms = es.edges.ms;
    stats->arcs_ms = es.arcs.ms;
    stats->grouping_ms = es.grouping.ms;
    stats->fitting_ms = es.fitting_ms;
    stats->validation_ms = es.validation_ms + refine_ms;
    stats->verify_ms = verify_ms;
    stats->used_fallback = fallback;
    stats->working_factor = k;
    stats->edge_pixels = es.edges.edge_pixels;
    stats->chains = es.edges.chains;
    stats->arcs = es.arcs.arcs;
    stats->groups = es.grouping.groups;
    stats->candidates = es.candidates;
    stats->verified = verified;
    stats->total_ms = MsSince(t0);
  }
  return best;
}

}  // namespace deck
