// Deck detector: general ellipse detector (dark-inside ellipses) + deck pattern verification.
#include "deck/detector.hpp"

#include <algorithm>
#include <chrono>
#include <cmath>

#include "deck/core/status.hpp"
#include "internal/edge_refit.hpp"
#include "internal/image_reduce.hpp"
#include "internal/lens.hpp"
#include "internal/pattern_fit.hpp"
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
  if (!(pattern_fit_candidates >= 1)) return fail("pattern_fit_candidates must be >= 1");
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
// The ellipse stages' params for an input image whose object scale is `scale` times the
// reference frame's: the size-like bounds scaled, the pixel-level tolerances kept.
EllipseDetectorParams StageParams(const DeckDetectorParams& p, double scale) {
  EllipseDetectorParams e = p.ellipses;
  e.min_semi_minor_px = std::max(1.0, p.min_semi_axis_px * scale);
  e.max_semi_major_px = std::max(e.min_semi_minor_px + 1.0, p.ellipses.max_semi_major_px * scale);
  e.polarity = kDarkInside;
  return e;
}

// The fallback pass: no 2x2 reduction, fewer groups.
EllipseDetectorParams FallbackParams(const DeckDetectorParams& p, double scale) {
  EllipseDetectorParams e = StageParams(p, scale);
  e.downscale = 1;
  e.grouping.max_groups = std::min(e.grouping.max_groups, p.fallback_max_groups);
  return e;
}

// For a frame reduced by the detector itself (working factor > 1): the stages get an image
// already reduced, and the refit is done by the detector on the full frame.
EllipseDetectorParams Prereduced(EllipseDetectorParams e) {
  e.downscale = 1;
  e.full_res_refine = false;
  return e;
}

// Smallest cross score of a pattern fit whose square's sides are not seen: stricter than
// VerifyParams::min_cross_score, which a dark ring with a dark blob beside it can pass.
constexpr double kPatternMinCrossScore = 0.9;

double MsSince(std::chrono::steady_clock::time_point t0) {
  return std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - t0).count();
}
}  // namespace

WorkingScale DeckDetectorParams::ScaleFor(int width, int height) const {
  WorkingScale w;
  w.scale = std::max(width, height) / reference_size_px;
  w.factor = std::max(1, std::min(8, static_cast<int>(std::floor(w.scale + 0.5))));
  w.working_scale = w.scale / w.factor;
  return w;
}

struct DeckDetector::Impl {
  DeckDetectorParams params;
  // The ellipse stages are built for one working factor and scale (rebuilt when the frame
  // size changes; their buffers then grow again once, as on the first frame). Factor 1: the
  // frame itself is their input (they reduce it 2x2 and refit on it). Factor k > 1: they get
  // the frame box-reduced by k * ellipses.downscale (primary) or by k (fallback), and the
  // detector refits what they find on the full frame.
  int stage_factor = 1;
  double stage_scale = 1.0;
  EllipseDetector ellipses;
  EllipseDetector ellipses_full;  // fallback pass
  DeckVerifier verifier;
  internal::RingRefineBuffers ring_buf;
  internal::ReduceBuffers reduce_buf;
  std::vector<Point2f> refit_pts;
  CameraModel camera;  // K.width == 0: none
  UndistortMap lens;   // built when the camera distorts
  internal::LensRefitBuffers lens_buf;
  DeckDetection Run(const ImageView& image, const RectI& roi, DetectionStats* stats);
  explicit Impl(const DeckDetectorParams& p)
      : params(p),
        ellipses(StageParams(p, 1.0)),
        ellipses_full(FallbackParams(p, 1.0)),
        verifier(p.pattern, p.verify) {
    refit_pts.reserve(2048);
    // The lens refit's normals (at most 1536): no allocation per frame.
    lens_buf.pts.reserve(1536);
    lens_buf.g.reserve(1536);
  }

  void SetStages(const WorkingScale& ws) {
    if (ws.factor == stage_factor && ws.working_scale == stage_scale) return;
    if (ws.factor == 1) {
      ellipses = EllipseDetector(StageParams(params, ws.working_scale));
      ellipses_full = EllipseDetector(FallbackParams(params, ws.working_scale));
    } else {
      const int d = params.ellipses.downscale;
      ellipses = EllipseDetector(Prereduced(StageParams(params, ws.working_scale / d)));
      ellipses_full = EllipseDetector(Prereduced(FallbackParams(params, ws.working_scale)));
    }
    stage_factor = ws.factor;
    stage_scale = ws.working_scale;
  }

  // Verifies the best candidates (px of the stages' input, mapped to full-image px by
  // `frame`) on the full-resolution image; fills *best when one is accepted. With
  // `refit_scale` > 0 each candidate is first refit on the full frame, its search band and
  // normal spacing scaled by it (the working factor): full-resolution positions, the cost of
  // the reference frame. Returns the accepted count.
  int VerifyCandidates(const ImageView& image, const RectI& roi,
                       const std::vector<ScoredEllipse>& cands, const internal::ReducedFrame& frame,
                       double refit_scale, double refit_band, double working_factor,
                       DeckDetection* best, double* best_rank) {
    int verified = 0;
    const int nv = std::min(static_cast<int>(cands.size()), params.max_verified);
    for (int i = 0; i < nv; ++i) {
      const ScoredEllipse& c = cands[i];
      // Cheap bound first: the support cannot rise above c.support / (1 - the largest fraction
      // the verifier may leave out as hidden).
      if (c.support < params.min_support * (1.0 - params.verify.max_occluded_fraction)) continue;
      Ellipse full = frame.ToFull(c.ellipse);
      if (refit_scale > 0) {
        internal::EdgeRefitParams rp;
        rp.search_px = refit_band * refit_scale;
        rp.normal_spacing_px = 1.5 * refit_scale;
        rp.min_points = params.ellipses.fit.min_points;
        rp.polarity = kDarkInside;
        full = internal::RefitOnEdges(image, roi, full, rp, &refit_pts).Canonical();
      }
      // Pixel-level margins of the verifier: px of the working image (the frame reduced by the
      // working factor), whatever pass found the candidate.
      const DeckVerification v = verifier.Verify(image, full, working_factor);
      if (!v.accepted || v.confidence < params.min_confidence) continue;
      // Support where the ring is not hidden: the validation samples and the verifier's rays are
      // both evenly spaced in the ellipse's parameter, so the hidden rays' fraction is that of
      // the samples an occluder took away.
      const double support = std::min(1.0, c.support / (1.0 - v.occluded_fraction()));
      if (support < params.min_support) continue;
      ++verified;
      // Ranked by the verification's confidence and the support and coverage where the ring is
      // not hidden.
      const double coverage = std::min(1.0, c.coverage / (1.0 - v.occluded_fraction()));
      const double rank = v.confidence * support * std::sqrt(coverage);
      if (rank > *best_rank) {
        *best_rank = rank;
        best->found = true;
        best->ellipse = full;
        best->confidence = v.confidence;
        best->support = support;
        best->verification = v;
      }
    }
    return verified;
  }

  // The planar pattern fit of decks mostly out of view (see DeckDetectorParams::pattern_fit):
  // the best candidates of `cands` (px of a stage's input, mapped by `frame`) that the image
  // border cuts, fitted and verified on the full frame. Fills *best and returns true when one
  // is accepted; *tried counts the fits.
  bool CompleteFromPattern(const ImageView& image, const std::vector<ScoredEllipse>& cands,
                           const internal::ReducedFrame& frame, const WorkingScale& ws, int* tried,
                           DeckDetection* best, double* best_rank) {
    const double k = ws.factor;
    const double min_b = params.min_semi_axis_px * ws.scale;
    internal::PatternFitParams fp;
    fp.ring_inner_ratio = params.pattern.ring_inner_ratio;
    fp.square_half_side_ratio = params.pattern.square_half_side_ratio;
    fp.px_scale = k;
    fp.min_step = params.verify.min_contrast;
    bool any = false;
    for (const ScoredEllipse& c : cands) {
      if (*tried >= params.pattern_fit_candidates) break;
      const Ellipse e0 = frame.ToFull(c.ellipse);
      if (InsideImage(e0, image.width, image.height) || e0.b < min_b) continue;
      ++*tried;
      // The cross's direction, when the candidate shows it, starts the square's rotation.
      const DeckVerification v0 = verifier.Verify(image, e0, k);
      const double cross = v0.cross_score > 0.3 ? v0.cross_angle_rad : -1.0;
      internal::PatternFitResult r;
      if (!internal::FitPattern(image, e0, cross, fp, &r)) continue;
      // The ring's outer edge where it is in view, and either the square's sides or a clear
      // cross (judged by the projective verification below).
      if (r.ring_seen < 6 || r.ring_inliers < 0.6 * r.ring_seen) continue;
      const bool square = r.square_seen >= 12 && r.square_inliers >= 0.5 * r.square_seen;
      Ellipse e;
      if (!ImageOfCircle(r.H, 1.0, &e) || !e.IsValid() || e.b < min_b) continue;
      e = e.Canonical();
      if (InsideImage(e, image.width, image.height)) continue;  // the ring search's case
      const DeckVerification v = verifier.VerifyProjective(image, r.H, k);
      if (!v.accepted || v.confidence < params.min_confidence) continue;
      if (!square && v.cross_score < kPatternMinCrossScore) continue;
      const double support = static_cast<double>(r.ring_inliers) / r.ring_seen;
      const double rank = v.confidence * support;
      if (rank > *best_rank) {
        *best_rank = rank;
        best->found = true;
        best->ellipse = e;
        best->confidence = v.confidence;
        best->support = support;
        best->verification = v;
        best->completed_from_pattern = true;
        best->pattern_homography = r.H;
        any = true;
      }
    }
    return any;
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
  if (camera.HasDistortion()) impl_->lens.Build(camera, nullptr);  // set on the stages per pass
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
  // The frame's size (not the ROI's) sets the working factor, so that an ROI search sees the
  // deck as the full frame does.
  const WorkingScale ws = params.ScaleFor(image.width, image.height);
  SetStages(ws);
  const int k = ws.factor;
  const int d = params.ellipses.downscale;
  const bool fallback_allowed = params.full_res_fallback && d > 1;
  // Factor 1: the stages see the frame (ROI) and reduce it themselves. Factor k > 1: the
  // primary pass sees the ROI box-reduced by k * d, the fallback by k (the working image).
  ImageView in = image;
  RectI in_roi = roi;
  internal::ReducedFrame frame;
  double reduce_ms = 0;
  // Reduced here: candidates are refit on the full frame (unless ellipses.full_res_refine is
  // off) and verified there with the sampling scaled by k.
  const double refit_scale = k > 1 && params.ellipses.full_res_refine ? k : 0.0;
  auto reduce = [&](int f) {
    const auto tr = std::chrono::steady_clock::now();
    in = internal::BoxReduce(image, roi, f, &reduce_buf);
    in_roi = RectI{0, 0, in.width, in.height};
    frame = internal::ReducedFrame::Of(roi, f);
    reduce_ms += MsSince(tr);
  };
  if (k > 1) reduce(k * d);
  const bool usable = !in.empty() && in.width >= 8 && in.height >= 8;
  EllipseDetectorStats es;
  int verified = 0;
  double best_rank = -1;  // of the accepted candidate in *best, over both passes
  double verify_ms = 0;
  // The candidate lists of both passes (owned by the stages) and their frames, for the pattern
  // fit.
  const std::vector<ScoredEllipse>* primary_cands = nullptr;
  const std::vector<ScoredEllipse>* fallback_cands = nullptr;
  internal::ReducedFrame primary_frame, fallback_frame;
  if (usable) {
    if (!lens.empty()) ellipses.SetLens(&lens, frame.factor, frame.origin_x, frame.origin_y);
    const std::vector<ScoredEllipse>& cands = ellipses.Detect(in, in_roi, &es);
    primary_cands = &cands;
    primary_frame = frame;
    auto tv = std::chrono::steady_clock::now();
    // The prereduced primary pass is as coarse as the native one before its full-image refit
    // (d px of the working image), hence the same band in working px.
    verified = VerifyCandidates(image, roi, cands, frame, refit_scale,
                                params.ellipses.refine_search_px, k, &best, &best_rank);
    verify_ms = MsSince(tv);
  }
  bool fallback = false;
  // Edge density of the primary pass's image (the same whatever did the reduction).
  const double primary_px = k > 1 ? static_cast<double>(in_roi.width) * in_roi.height
                                  : static_cast<double>(roi.width) * roi.height / (d * d);
  const bool cluttered = es.edges.edge_pixels > params.fallback_max_edge_fraction * primary_px;
  // A deck accepted only by judging around hidden sectors is weak evidence: the fallback may
  // still find one seen whole (ranked above it).
  const bool weak = best.found && best.verification.hidden_rays > 0;
  if ((!best.found || weak) && fallback_allowed && !cluttered && usable) {
    if (k > 1) reduce(k);
    if (!in.empty() && in.width >= 8 && in.height >= 8) {
      fallback = true;
      EllipseDetectorStats fs;
      if (!lens.empty()) ellipses_full.SetLens(&lens, frame.factor, frame.origin_x, frame.origin_y);
      const std::vector<ScoredEllipse>& c2 = ellipses_full.Detect(in, in_roi, &fs);
      fallback_cands = &c2;
      fallback_frame = frame;
      auto tv = std::chrono::steady_clock::now();
      verified += VerifyCandidates(image, roi, c2, frame, refit_scale,
                                   params.ellipses.refine_search_px, k, &best, &best_rank);
      verify_ms += MsSince(tv);
      es.edges.ms += fs.edges.ms;
      es.arcs.ms += fs.arcs.ms;
      es.grouping.ms += fs.grouping.ms;
      es.fitting_ms += fs.fitting_ms;
      es.validation_ms += fs.validation_ms;
      es.candidates += fs.candidates;
    }
  }
  // No deck verified: the border-cut candidates fitted as the planar pattern (no lens: the
  // homography holds in undistorted px only).
  int pattern_fits = 0;
  if (!best.found && params.pattern_fit && lens.empty()) {
    const auto tp = std::chrono::steady_clock::now();
    if (primary_cands)
      CompleteFromPattern(image, *primary_cands, primary_frame, ws, &pattern_fits, &best,
                          &best_rank);
    if (fallback_cands)
      CompleteFromPattern(image, *fallback_cands, fallback_frame, ws, &pattern_fits, &best,
                          &best_rank);
    verify_ms += MsSince(tp);
  }
  double refine_ms = 0;
  if (best.found && best.completed_from_pattern) {
    best.border_cut = true;
    best.ellipse_undistorted = best.ellipse;
  } else if (best.found) {
    const auto tr = std::chrono::steady_clock::now();
    best.border_cut = !InsideImage(best.ellipse, image.width, image.height);
    // Border-cut decks: refit the outer edge jointly with the ring's inner edge (full frame,
    // radial profiles scaled by the working factor).
    if (best.border_cut && params.ring_refine) {
      const double r_hi = std::min(0.985, 1.0 - 1.5 * k / std::max(1.0, best.ellipse.b));
      internal::RingRefine(image, &best.ellipse, 0.70, r_hi, &ring_buf, k);
    }
    best.ellipse_undistorted = best.ellipse;
    // Through a lens: the ring measured again on the frame and fitted in undistorted px.
    if (!lens.empty() && !internal::RefitUndistorted(image, lens, &best.ellipse,
                                                     &best.ellipse_undistorted, &lens_buf))
      best = DeckDetection();
    if (best.found) best.border_cut = !InsideImage(best.ellipse, image.width, image.height);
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
    stats->pattern_fits = pattern_fits;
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
