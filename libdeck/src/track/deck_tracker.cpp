#include "deck/track/deck_tracker.hpp"

#include <algorithm>
#include <chrono>
#include <cmath>

#include "deck/core/status.hpp"
#include "deck/core/undistort_map.hpp"
#include "internal/lens.hpp"
#include "track/fusion_center.hpp"
#include "track/ring_probe.hpp"

namespace deck {
namespace {

bool Finite(double v) { return std::isfinite(v); }

// The close-range centre without the ring (which is the tracker's own ellipse): the other
// sources the estimator fused, fused again. False when none is left.
bool IndependentCenter(const CloseRangeEstimate& c, double model_std_px, double* x, double* y,
                       double* std_px) {
  track_internal::CenterMeasurement meas[kCenterSourceCount];
  track_internal::SourceMeasurements(c, model_std_px,
                                     c.sources_used & ~SourceBit(CenterSource::kRing), meas);
  // Those sources already agreed with each other in the estimator's gate: no gate here.
  track_internal::FusedCenter f;
  if (!track_internal::FuseCenters(meas, kCenterSourceCount, HUGE_VAL, &f)) return false;
  *x = f.x_px;
  *y = f.y_px;
  *std_px = f.std_px;
  return true;
}

// The default source: a DeckDetector.
class DetectorSource final : public DeckDetectionSource {
 public:
  explicit DetectorSource(const DeckDetectorParams& p) : detector_(p) {}
  DetectorSource(const DeckDetectorParams& p, const CameraModel& camera) : detector_(p, camera) {}
  DeckDetection Detect(const ImageView& image, const RectI* roi) noexcept override {
    return roi ? detector_.Detect(image, *roi) : detector_.Detect(image);
  }

 private:
  DeckDetector detector_;
};

}  // namespace

const char* ToString(FrameInput f) {
  switch (f) {
    case FrameInput::kAccepted:
      return "accepted";
    case FrameInput::kTimeNotFinite:
      return "time not finite";
    case FrameInput::kTimeNotIncreasing:
      return "time not increasing";
  }
  return "?";
}

const char* ToString(TrackStatus s) {
  switch (s) {
    case TrackStatus::kDetected:
      return "detected";
    case TrackStatus::kPredicted:
      return "predicted";
    case TrackStatus::kLost:
      return "lost";
  }
  return "?";
}

bool DeckTrackerParams::IsValid(std::string* why) const {
  auto fail = [why](const std::string& msg) {
    if (why) *why = msg;
    return false;
  };
  std::string sub;
  if (!detector.IsValid(&sub)) return fail("detector." + sub);
  if (!filter.IsValid(&sub)) return fail("filter." + sub);
  if (refine && !refiner.IsValid(&sub)) return fail("refiner." + sub);
  if (!(Finite(gate_mahalanobis_sq) && gate_mahalanobis_sq > 0))
    return fail("gate_mahalanobis_sq must be > 0");
  if (!(Finite(gate_max_axis_ratio) && (gate_max_axis_ratio == 0.0 || gate_max_axis_ratio >= 1.0)))
    return fail("gate_max_axis_ratio must be 0 (off) or >= 1");
  if (max_coast_frames < 0 || max_coast_frames > 1000)
    return fail("max_coast_frames must be in [0, 1000]");
  if (reacquire_after_outliers < 0 || reacquire_after_outliers > 100)
    return fail("reacquire_after_outliers must be in [0, 100]");
  if (!(Finite(roi_scale) && roi_scale >= 1.0)) return fail("roi_scale must be >= 1");
  if (!(Finite(roi_margin_px) && roi_margin_px >= 0)) return fail("roi_margin_px must be >= 0");
  if (!(Finite(roi_sigmas) && roi_sigmas >= 0)) return fail("roi_sigmas must be >= 0");
  if (!(Finite(roi_max_area_fraction) && roi_max_area_fraction > 0 && roi_max_area_fraction <= 1))
    return fail("roi_max_area_fraction must be in (0, 1]");
  if (probe_normals < 16 || probe_normals > 256) return fail("probe_normals must be in [16, 256]");
  if (!(Finite(probe_min_step) && probe_min_step > 0)) return fail("probe_min_step must be > 0");
  if (!(Finite(probe_band_min_px) && probe_band_min_px > 0))
    return fail("probe_band_min_px must be > 0");
  if (!(Finite(probe_band_max_fraction) && probe_band_max_fraction > 0 &&
        probe_band_max_fraction <= 0.5))
    return fail("probe_band_max_fraction must be in (0, 0.5]");
  if (!(Finite(fast_min_support) && fast_min_support > 0 && fast_min_support <= 1))
    return fail("fast_min_support must be in (0, 1]");
  if (!(Finite(fast_max_rms_px) && fast_max_rms_px > 0)) return fail("fast_max_rms_px must be > 0");
  if (!(Finite(fast_min_inside_fraction) && fast_min_inside_fraction >= 0 &&
        fast_min_inside_fraction <= 1))
    return fail("fast_min_inside_fraction must be in [0, 1]");
  if (!(Finite(coast_min_support) && coast_min_support >= 0 && coast_min_support <= 1))
    return fail("coast_min_support must be in [0, 1]");
  if (!(Finite(coast_min_inside_fraction) && coast_min_inside_fraction >= 0 &&
        coast_min_inside_fraction <= 1))
    return fail("coast_min_inside_fraction must be in [0, 1]");
  if (close_range && !close_range_params.IsValid(&sub)) return fail("close_range_params." + sub);
  if (!(Finite(close_range_min_axis_fraction) && close_range_min_axis_fraction >= 0 &&
        close_range_min_axis_fraction <= 10))
    return fail("close_range_min_axis_fraction must be in [0, 10]");
  if (!(Finite(close_range_gate_mahalanobis_sq) && close_range_gate_mahalanobis_sq > 0))
    return fail("close_range_gate_mahalanobis_sq must be > 0");
  if (close_range_max_frames < 0 || close_range_max_frames > 100000)
    return fail("close_range_max_frames must be in [0, 100000]");
  if (!(Finite(cut_noise_gain) && cut_noise_gain >= 0)) return fail("cut_noise_gain must be >= 0");
  if (!(Finite(refine_max_shift_px) && refine_max_shift_px > 0))
    return fail("refine_max_shift_px must be > 0");
  return true;
}

struct DeckTracker::Impl {
  DeckTrackerParams p;
  std::unique_ptr<DetectorSource> own_source;
  DeckDetectionSource* source = nullptr;
  EllipseFilter filter;
  EllipseRefiner refiner;
  RefineSummary refine_summary;  // reused: keeps its message buffer
  track_internal::RingProbe probe;
  CloseRangeEstimator close_range;
  bool tracking = false;
  int age = 0, missed = 0, outliers = 0;
  int close_range_run = 0;  // frames carried by close-range centres since the last ring
  int blind = 0;            // consecutive frames with neither a ring nor a close-range centre
  TrackerCounters counters;
  // Size-like params (ROI margin, probe band floor, fast-path residual, refine shift) are px of
  // the detector's reference frame: scaled by this for the frame at hand (Track sets it).
  double px_scale = 1.0;
  double last_t_s = NAN;  // time of the last accepted frame
  TrackedDeck last_out;   // its output, repeated for a frame that is not processed
  UndistortMap lens;      // built when the camera distorts
  internal::LensRefitBuffers lens_buf;

  explicit Impl(const DeckTrackerParams& params)
      : p(params),
        filter(params.filter),
        refiner(params.refiner),
        close_range(params.close_range ? params.close_range_params : CloseRangeParams()) {}

  double ProbeBand(const Ellipse& pred, const EllipseCovariance& cov) const {
    const double sigma = std::sqrt(std::max(cov[0], cov[6])) + std::sqrt(std::max(cov[12], 0.0));
    const double lo = p.probe_band_min_px * px_scale;
    return std::clamp(3.0 * sigma + 2.0 * px_scale, lo,
                      std::max(lo, p.probe_band_max_fraction * pred.b));
  }

  RectI RoiFor(const Ellipse& e, const EllipseCovariance& cov, int w, int h) const {
    const double sigma = std::sqrt(std::max(cov[0], cov[6]));
    const double half =
        std::max(e.a, e.b) * p.roi_scale + p.roi_margin_px * px_scale + p.roi_sigmas * sigma;
    const double x0 = std::max(0.0, std::floor(e.cx - half));
    const double y0 = std::max(0.0, std::floor(e.cy - half));
    const double x1 = std::min(static_cast<double>(w), std::ceil(e.cx + half));
    const double y1 = std::min(static_cast<double>(h), std::ceil(e.cy + half));
    RectI r;
    if (!(x1 > x0 && y1 > y0)) return r;  // prediction left the image: empty ROI
    r.x = static_cast<int>(x0);
    r.y = static_cast<int>(y0);
    r.width = static_cast<int>(x1 - x0);
    r.height = static_cast<int>(y1 - y0);
    return r;
  }

  // Measurement noise factors for a detection whose outline is `f` in the image.
  MeasurementNoiseScale CutScale(double f) const {
    MeasurementNoiseScale k;
    if (p.cut_noise_gain <= 0.0 || f >= 1.0) return k;
    const double g = 1.0 + p.cut_noise_gain * (1.0 - f) / std::max(f, 0.05);
    k.center = k.axes = k.angle = g;
    return k;
  }

  // Refines when enabled; returns the ellipse to feed the filter.
  Ellipse MaybeRefine(const ImageView& image, const Ellipse& e, bool* refined) {
    *refined = false;
    if (!p.refine) return e;
    Ellipse r;
    if (!refiner.RefineOnImage(image, e, &r, &refine_summary)) return e;
    if (std::hypot(r.cx - e.cx, r.cy - e.cy) > p.refine_max_shift_px * px_scale) return e;
    *refined = true;
    return r;
  }
};

DeckTracker::DeckTracker(const DeckTrackerParams& params) {
  std::string why;
  DECK_ENSURE(params.IsValid(&why), why.c_str());
  impl_ = std::make_unique<Impl>(params);
  impl_->own_source = std::make_unique<DetectorSource>(params.detector);
  impl_->source = impl_->own_source.get();
}

DeckTracker::DeckTracker(const DeckTrackerParams& params, const CameraModel& camera) {
  std::string why;
  DECK_ENSURE(params.IsValid(&why), why.c_str());
  DECK_ENSURE(camera.IsValid(&why), why.c_str());
  impl_ = std::make_unique<Impl>(params);
  impl_->own_source = std::make_unique<DetectorSource>(params.detector, camera);
  impl_->source = impl_->own_source.get();
  if (camera.HasDistortion()) {
    impl_->lens.Build(camera, nullptr);
    impl_->lens_buf.pts.reserve(1536);  // the refit's normals: no allocation per frame
    impl_->lens_buf.g.reserve(1536);
  }
}

DeckTracker::DeckTracker(const DeckTrackerParams& params, DeckDetectionSource* source) {
  std::string why;
  DECK_ENSURE(params.IsValid(&why), why.c_str());
  DECK_ENSURE(source != nullptr, "DeckTracker: source must not be null");
  impl_ = std::make_unique<Impl>(params);
  impl_->source = source;
}

DeckTracker::~DeckTracker() = default;
DeckTracker::DeckTracker(DeckTracker&&) noexcept = default;
DeckTracker& DeckTracker::operator=(DeckTracker&&) noexcept = default;

void DeckTracker::Reset() noexcept {
  impl_->tracking = false;
  impl_->age = impl_->missed = impl_->outliers = impl_->close_range_run = impl_->blind = 0;
  impl_->counters = TrackerCounters();
  impl_->last_t_s = NAN;
  impl_->last_out = TrackedDeck();
}

double DeckTracker::last_time_s() const noexcept { return impl_->last_t_s; }

const TrackerCounters& DeckTracker::counters() const noexcept { return impl_->counters; }
const DeckTrackerParams& DeckTracker::params() const noexcept { return impl_->p; }

TrackedDeck DeckTracker::Track(const ImageView& image, double t_s) noexcept {
  const auto t0 = std::chrono::steady_clock::now();
  Impl& m = *impl_;
  const bool finite_time = std::isfinite(t_s);
  if (!finite_time || (std::isfinite(m.last_t_s) && !(t_s > m.last_t_s))) {
    // Not processed: the track as it stands, no detection, the reason.
    TrackedDeck out = m.last_out;
    out.input = finite_time ? FrameInput::kTimeNotIncreasing : FrameInput::kTimeNotFinite;
    out.detection = DeckDetection();
    out.innovation_mahalanobis_sq = 0.0;
    out.roi_searched = out.full_frame_searched = out.reacquired = false;
    out.close_range_updated = out.refined = out.fast_path = out.close_range_ran = false;
    ++m.counters.rejected;
    out.time_ms =
        std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - t0).count();
    return out;
  }
  m.last_t_s = t_s;
  TrackedDeck out;
  ++m.counters.frames;
  const bool valid_image = !image.empty();
  const int w = image.width, h = image.height;
  if (valid_image) m.px_scale = m.p.detector.ScaleFor(w, h).scale;

  bool accepted = false;
  Ellipse accepted_ellipse;
  MeasurementNoiseScale accepted_scale;
  bool coast_evidence = true;  // the predicted ring still shows in the image
  if (m.tracking) {
    m.filter.Predict(t_s);
    if (valid_image) {
      const Ellipse pred = m.filter.ellipse();
      const EllipseCovariance cov = m.filter.covariance();
      const double band = m.ProbeBand(pred, cov);
      // Gate a candidate with the noise of its own visibility; keeps the winner's scale.
      auto gate = [&](const Ellipse& e, MeasurementNoiseScale* k_out) {
        const MeasurementNoiseScale k = m.CutScale(VisibleFraction(e, w, h));
        const double d2 = m.filter.MahalanobisSq(e, k);
        out.innovation_mahalanobis_sq = d2;
        if (d2 > m.p.gate_mahalanobis_sq) return false;
        if (m.p.gate_max_axis_ratio > 0.0) {
          const Ellipse c = e.Canonical();
          const double ra = c.a / std::max(pred.a, 1e-9), rb = c.b / std::max(pred.b, 1e-9);
          const double lim = m.p.gate_max_axis_ratio;
          if (!(ra <= lim && ra >= 1.0 / lim && rb <= lim && rb >= 1.0 / lim)) return false;
        }
        *k_out = k;
        return true;
      };
      // 0. Fast path: the ring's outer edge near the prediction.
      if (m.p.fast_path) {
        const track_internal::ProbeResult pr =
            m.probe.Probe(image, pred, band, m.p.probe_normals, m.p.probe_min_step, true);
        if (pr.fitted && pr.support >= m.p.fast_min_support &&
            pr.rms_px <= m.p.fast_max_rms_px * m.px_scale &&
            pr.normals_inside >= m.p.fast_min_inside_fraction * pr.normals &&
            gate(pr.ellipse, &accepted_scale)) {
          accepted = true;
          out.fast_path = true;
          ++m.counters.fast_hits;
          out.detection.found = true;
          out.detection.ellipse = pr.ellipse;
          out.detection.confidence = pr.support;
          out.detection.support = pr.support;
          out.detection.border_cut = !InsideImage(pr.ellipse, w, h);
        }
      }
      const RectI roi = m.RoiFor(pred, cov, w, h);
      const double image_area = static_cast<double>(w) * h;
      // 1. ROI around the prediction.
      if (!accepted && !roi.empty() &&
          static_cast<double>(roi.width) * roi.height <= m.p.roi_max_area_fraction * image_area) {
        out.roi_searched = true;
        out.roi = roi;
        ++m.counters.roi_searches;
        const DeckDetection d = m.source->Detect(image, &roi);
        if (d.found && d.ellipse.IsValid()) {
          if (gate(d.ellipse, &accepted_scale)) {
            accepted = true;
            out.detection = d;
          } else {
            ++m.counters.gate_rejections;
          }
        }
      }
      // 2. Full frame when the ROI gave nothing acceptable.
      if (!accepted) {
        out.full_frame_searched = true;
        ++m.counters.full_searches;
        const DeckDetection d = m.source->Detect(image, nullptr);
        if (d.found && d.ellipse.IsValid()) {
          if (gate(d.ellipse, &accepted_scale)) {
            accepted = true;
            out.detection = d;
          } else {
            ++m.counters.gate_rejections;
            if (++m.outliers > m.p.reacquire_after_outliers) {
              // The deck keeps showing up away from the prediction: restart the track there.
              bool refined = false;
              const Ellipse e = m.MaybeRefine(image, d.ellipse, &refined);
              accepted_ellipse = e;
              accepted_scale = MeasurementNoiseScale();
              m.filter.Init(t_s, e);
              m.age = 0;
              m.missed = m.blind = m.close_range_run = 0;
              m.outliers = 0;
              out.reacquired = true;
              out.refined = refined;
              out.detection = d;
              ++m.counters.acquisitions;
              accepted = true;
            }
          }
        }
      }
      if (!accepted && (m.p.coast_min_support > 0 || m.p.coast_min_inside_fraction > 0)) {
        // Coast only while the predicted ring is still in view and shows some edge.
        const track_internal::ProbeResult pr =
            m.probe.Probe(image, pred, band, m.p.probe_normals, m.p.probe_min_step, false);
        const double inside = static_cast<double>(pr.normals_inside) / std::max(1, pr.normals);
        coast_evidence =
            inside >= m.p.coast_min_inside_fraction && pr.support >= m.p.coast_min_support;
      }
      if (accepted && !out.reacquired) {
        bool refined = false;
        accepted_ellipse = m.MaybeRefine(image, out.detection.ellipse, &refined);
        out.refined = refined;
        m.filter.Correct(accepted_ellipse, accepted_scale);
        m.outliers = 0;
      }
    }
  } else if (valid_image) {
    out.full_frame_searched = true;
    ++m.counters.full_searches;
    const DeckDetection d = m.source->Detect(image, nullptr);
    if (d.found && d.ellipse.IsValid()) {
      bool refined = false;
      const Ellipse e = m.MaybeRefine(image, d.ellipse, &refined);
      accepted_ellipse = e;
      m.filter.Init(t_s, e);
      m.tracking = true;
      m.age = 0;
      m.missed = m.blind = m.close_range_run = 0;
      m.outliers = 0;
      out.reacquired = true;
      out.refined = refined;
      out.detection = d;
      ++m.counters.acquisitions;
      accepted = true;
    }
  }
  if (accepted) out.visible_fraction = VisibleFraction(accepted_ellipse, w, h);

  // Close range: the cross / square / tag locate the deck centre when the ring is large, cut
  // by the border or out of view; their centre also updates the filter.
  const bool cut_measurement = accepted && out.visible_fraction < 1.0;
  if (m.p.close_range && valid_image) {
    const Ellipse current = accepted ? accepted_ellipse.Canonical() : m.filter.ellipse();
    const bool have = m.tracking;
    const bool big =
        have && std::max(current.a, current.b) >= m.p.close_range_min_axis_fraction * h;
    const bool cut = have && !InsideImage(current, w, h);
    if (!have || big || cut) {
      out.close_range_ran = true;
      ++m.counters.close_range_runs;
      // With the ring measured this frame the close-range centre is only reported, not
      // tracked: the square's costly line search is left to frames without a ring.
      m.close_range.Estimate(image, have ? &current : nullptr, &out.close_range, !accepted);
      const CloseRangeEstimate& c = out.close_range;
      // Only without a ring measurement: the ellipse's centre is not the image of the deck
      // centre under perspective (they differ by px at close range), so the two are not
      // fused into one state; the cross carries the track while the ring is out of view.
      // The ring's own centre is the filter's ellipse: only the other sources that the
      // estimator fused (cross, square, tag) make the measurement, fused again without it.
      double cx = 0.0, cy = 0.0, std_px = 0.0;
      if (have && !accepted && m.p.close_range_update && c.found &&
          IndependentCenter(c, m.p.close_range_params.model_std_px, &cx, &cy, &std_px) &&
          m.filter.CenterMahalanobisSq(cx, cy, std_px) <= m.p.close_range_gate_mahalanobis_sq) {
        m.filter.CorrectCenter(cx, cy, std_px);
        out.close_range_updated = true;
        ++m.counters.close_range_updates;
      }
    }
  }

  if (m.tracking) {
    if (accepted) {
      m.missed = m.blind = m.close_range_run = 0;
      out.status = TrackStatus::kDetected;
      ++m.counters.detected;
    } else {
      ++m.missed;
      // A frame carried by the close-range centre is not blind; while such frames go on, the
      // ring is expected to be out of view, so its missing edge does not end the track.
      const bool carried = out.close_range_updated;
      const bool in_close_run = m.close_range_run > 0;
      if (carried) {
        m.blind = 0;
        ++m.close_range_run;
      } else {
        ++m.blind;
      }
      const bool lost = (!coast_evidence && !in_close_run && !carried) ||
                        m.blind > m.p.max_coast_frames ||
                        m.close_range_run > m.p.close_range_max_frames;
      if (lost) {
        m.tracking = false;
        m.outliers = 0;
        m.close_range_run = 0;
        ++m.counters.track_losses;
      } else {
        out.status = TrackStatus::kPredicted;
        ++m.counters.predicted;
      }
    }
  }
  if (m.tracking) {
    ++m.age;
    out.ellipse = m.filter.ellipse();
    // A whole ring's measurement is reported as is (the constant-velocity posterior lags on
    // jumpy sequences); a border-cut one is fused with the prediction.
    if (out.status == TrackStatus::kDetected && m.p.output_measurement &&
        !(cut_measurement && m.p.cut_noise_gain > 0.0 && !out.reacquired))
      out.ellipse = accepted_ellipse.Canonical();
    out.covariance = m.filter.covariance();
    out.age_frames = m.age;
    out.missed_frames = m.missed;
  } else {
    out.status = TrackStatus::kLost;
    out.detection = DeckDetection();
    out.missed_frames = m.missed;
    m.age = 0;
    ++m.counters.lost;
  }
  if (!out.detection.found) out.detection = DeckDetection();
  // The ring in undistorted px. Through a lens a detected frame's ellipse is measured again on
  // the frame and fitted in undistorted px, as the detector does (the frame ellipse, the
  // filter and the ROI stay in frame px); a prediction is only mapped, not measured.
  if (out.status != TrackStatus::kLost) {
    out.undistorted_valid = true;
    out.ellipse_undistorted = out.ellipse;
    if (!m.lens.empty()) {
      Ellipse frame = out.ellipse, eu;
      const bool measure = out.status == TrackStatus::kDetected && valid_image &&
                           w == m.lens.camera().K.width && h == m.lens.camera().K.height;
      out.undistorted_valid =
          measure ? internal::RefitUndistorted(image, m.lens, &frame, &eu, &m.lens_buf)
                  : internal::MapFrameEllipse(m.lens, out.ellipse, m.lens.camera().K.width,
                                              m.lens.camera().K.height, &eu);
      out.ellipse_undistorted = out.undistorted_valid ? eu.Canonical() : Ellipse();
    }
  }
  // The deck centre: the close-range estimate when it found one (cross, square, tag; or the
  // ring fallback without a track), else the tracked ellipse's centre.
  if (out.status != TrackStatus::kLost) {
    out.center_valid = true;
    out.center_x_px = out.ellipse.cx;
    out.center_y_px = out.ellipse.cy;
    out.center_source = CenterSource::kRing;
  }
  if (out.close_range_ran && out.close_range.found) {
    const CloseRangeEstimate& c = out.close_range;
    out.center_valid = true;
    out.center_source = c.source;
    // The measured centre rather than the filter's (which lags it by a fraction of a px
    // on a descent); the filter's is in `ellipse`.
    if (out.status == TrackStatus::kLost || c.source != CenterSource::kRing) {
      out.center_x_px = c.center_x_px;
      out.center_y_px = c.center_y_px;
    }
  }
  out.time_ms =
      std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - t0).count();
  m.last_out = out;
  return out;
}

}  // namespace deck
