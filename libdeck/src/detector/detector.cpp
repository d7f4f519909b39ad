// Deck detector: general ellipse detector (dark-inside ellipses) + deck pattern verification.
#include "deck/detector.hpp"

#include <algorithm>
#include <chrono>
#include <cmath>

#include "deck/core/status.hpp"
#include "internal/lens.hpp"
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
  return {{"min_semi_axis_px", min_semi_axis_px},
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
EllipseDetectorParams StageParams(const DeckDetectorParams& p) {
  EllipseDetectorParams e = p.ellipses;
  e.min_semi_minor_px = p.min_semi_axis_px;
  e.polarity = kDarkInside;
  return e;
}
}  // namespace

EllipseDetectorParams FullResParams(const DeckDetectorParams& p) {
  EllipseDetectorParams e = StageParams(p);
  e.downscale = 1;
  e.grouping.max_groups = std::min(e.grouping.max_groups, p.fallback_max_groups);
  return e;
}

struct DeckDetector::Impl {
  DeckDetectorParams params;
  EllipseDetector ellipses;
  EllipseDetector ellipses_full;  // fallback pass
  DeckVerifier verifier;
  internal::RingRefineBuffers ring_buf;
  CameraModel camera;  // K.width == 0: none
  UndistortMap lens;   // built when the camera distorts
  internal::LensRefitBuffers lens_buf;
  DeckDetection Run(const ImageView& image, const RectI& roi, DetectionStats* stats);
  explicit Impl(const DeckDetectorParams& p)
      : params(p),
        ellipses(StageParams(p)),
        ellipses_full(FullResParams(p)),
        verifier(p.pattern, p.verify) {}

  // Verifies the best candidates; fills *best when one is accepted. Returns accepted count.
  int VerifyCandidates(const ImageView& image, const std::vector<ScoredEllipse>& cands,
                       DeckDetection* best) const {
    double best_rank = -1;
    int verified = 0;
    const int nv = std::min(static_cast<int>(cands.size()), params.max_verified);
    for (int i = 0; i < nv; ++i) {
      const ScoredEllipse& c = cands[i];
      if (c.support < params.min_support) continue;
      const DeckVerification v = verifier.Verify(image, c.ellipse);
      if (!v.accepted || v.confidence < params.min_confidence) continue;
      ++verified;
      const double rank = v.confidence * c.score;
      if (rank > best_rank) {
        best_rank = rank;
        best->found = true;
        best->ellipse = c.ellipse;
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
DeckDetector::DeckDetector(const DeckDetectorParams& params, const CameraModel& camera)
    : DeckDetector(params) {
  std::string why;
  DECK_ENSURE(camera.IsValid(&why), why.c_str());
  impl_->camera = camera;
  if (camera.HasDistortion()) {
    impl_->lens.Build(camera, nullptr);
    impl_->ellipses.SetLens(&impl_->lens);
    impl_->ellipses_full.SetLens(&impl_->lens);
  }
}
DeckDetector::~DeckDetector() = default;
DeckDetector::DeckDetector(DeckDetector&&) noexcept = default;
DeckDetector& DeckDetector::operator=(DeckDetector&&) noexcept = default;

const DeckDetectorParams& DeckDetector::params() const { return impl_->params; }
const CameraModel& DeckDetector::camera() const { return impl_->camera; }

DeckDetection DeckDetector::Detect(const ImageView& image, DetectionStats* stats) noexcept {
  return Detect(image, RectI{0, 0, image.width, image.height}, stats);
}

DeckDetection DeckDetector::Detect(const ImageView& image, const RectI& roi,
                                   DetectionStats* stats) noexcept {
  if (stats) *stats = DetectionStats();
  if (image.empty() || image.width < 8 || image.height < 8 || image.stride_bytes < image.width)
    return DeckDetection();
  if (impl_->camera.K.width > 0 &&
      (image.width != impl_->camera.K.width || image.height != impl_->camera.K.height)) {
    if (stats) stats->frame_size_mismatch = true;
    return DeckDetection();
  }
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
  EllipseDetectorStats es;
  const std::vector<ScoredEllipse>& cands = ellipses.Detect(image, roi, &es);
  auto tv = std::chrono::steady_clock::now();
  int verified = VerifyCandidates(image, cands, &best);
  double verify_ms =
      std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - tv).count();
  bool fallback = false;
  const int rw = std::min(image.width, roi.x + roi.width) - std::max(0, roi.x);
  const int rh = std::min(image.height, roi.y + roi.height) - std::max(0, roi.y);
  const double reduced_px = static_cast<double>(std::max(0, rw)) * std::max(0, rh) /
                            (params.ellipses.downscale * params.ellipses.downscale);
  const bool cluttered = es.edges.edge_pixels > params.fallback_max_edge_fraction * reduced_px;
  if (!best.found && params.full_res_fallback && params.ellipses.downscale > 1 && !cluttered) {
    fallback = true;
    EllipseDetectorStats fs;
    const std::vector<ScoredEllipse>& c2 = ellipses_full.Detect(image, roi, &fs);
    tv = std::chrono::steady_clock::now();
    verified += VerifyCandidates(image, c2, &best);
    verify_ms +=
        std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - tv).count();
    es.edges.ms += fs.edges.ms;
    es.arcs.ms += fs.arcs.ms;
    es.grouping.ms += fs.grouping.ms;
    es.fitting_ms += fs.fitting_ms;
    es.validation_ms += fs.validation_ms;
    es.candidates += fs.candidates;
  }
  if (best.found) {
    best.border_cut = !InsideImage(best.ellipse, image.width, image.height);
    // Border-cut decks: refit the outer edge jointly with the ring's inner edge.
    if (best.border_cut && params.ring_refine) {
      const double r_hi = std::min(0.985, 1.0 - 1.5 / std::max(1.0, best.ellipse.b));
      internal::RingRefine(image, &best.ellipse, 0.70, r_hi, &ring_buf);
    }
    best.ellipse_undistorted = best.ellipse;
    // Through a lens: the ring measured again on the frame and fitted in undistorted px.
    if (!lens.empty() && !internal::RefitUndistorted(image, lens, &best.ellipse,
                                                     &best.ellipse_undistorted, &lens_buf))
      best = DeckDetection();
    if (best.found) best.border_cut = !InsideImage(best.ellipse, image.width, image.height);
  }
  if (stats) {
    stats->edges_ms = es.edges.ms;
    stats->arcs_ms = es.arcs.ms;
    stats->grouping_ms = es.grouping.ms;
    stats->fitting_ms = es.fitting_ms;
    stats->validation_ms = es.validation_ms;
    stats->verify_ms = verify_ms;
    stats->used_fallback = fallback;
    stats->edge_pixels = es.edges.edge_pixels;
    stats->chains = es.edges.chains;
    stats->arcs = es.arcs.arcs;
    stats->groups = es.grouping.groups;
    stats->candidates = es.candidates;
    stats->verified = verified;
    stats->total_ms =
        std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - t0).count();
  }
  return best;
}

}  // namespace deck
