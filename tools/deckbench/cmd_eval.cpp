// deckbench eval: run the detector over annotated sequences and score it with the authors' rule.
//
// The steps, each in its own function so that an option lands where it belongs:
//   LoadInputs        paths -> annotated sequences (unique names), the frames to score
//   DetectFrames      per-frame detection, frames in parallel (--jobs)
//   TrackSequences    --track: one tracker per sequence, sequences in parallel
//   (ScoreFrame)      detection vs truth -> FrameOutcome, for both of the above
//   PrintTable        the table (ratios without a value print n/a)
//   WritePictures     --overlays: frames, contact sheets, track timelines
//   WriteResults      --json / --csv through deck/io/results.hpp (shared with Python `deck eval`)
// With --camera the detector works through the lens, each detection gets the deck's pose in
// metres, and sequences with a deck_pose.txt (deckbench synth) are scored on it (pose_eval.hpp).
#include <algorithm>
#include <atomic>
#include <chrono>
#include <cstdio>
#include <filesystem>
#include <functional>
#include <map>
#include <opencv2/imgcodecs.hpp>
#include <opencv2/imgproc.hpp>
#include <sstream>
#include <thread>

#include "commands.hpp"
#include "common.hpp"
#include "deck/detector.hpp"
#include "deck/eval/matching.hpp"
#include "deck/eval/metrics.hpp"
#include "deck/io/calibration.hpp"
#include "deck/io/dataset.hpp"
#include "deck/io/image_io.hpp"
#include "deck/io/results.hpp"
#include "deck/pose/deck_pose.hpp"
#include "deck/track/deck_tracker.hpp"
#include "pose_eval.hpp"
#include "resize.hpp"
#include "track_pictures.hpp"

namespace deckbench {
namespace {
namespace fs = std::filesystem;

const char* const kCmd = "eval";

struct EvalOptions {
  std::vector<std::string> paths;
  std::string json_path, csv_path, overlays_dir;
  int jobs = 1;
  double min_f1 = -1.0;
  bool quiet = false;
  bool track = false;         // --track: one DeckTracker per sequence, frames in order
  double track_dt_s = 0.1;    // --track-dt: time between consecutive frames, s
  bool track_refine = false;  // --track-refine: Ceres refinement of accepted detections
  double resize = 1.0;        // --resize: frames and truth scaled by this factor
  std::string camera;         // --camera: calibration file (distortion, metric pose)
  std::vector<double> pose_range{2.0, 8.0};  // --pose-range: ranges the pose block reports
};

struct FrameResult {
  deck::FrameOutcome outcome;
  deck::DeckDetection detection;
  deck::DecodeReport decode;  // how the frame was read (error kind, decoder warnings)
  deck::DeckPose pose;        // with --camera, when found
  std::string overlay_error;  // set when its overlay could not be written
  cv::Mat thumb;              // for the contact sheet, with --overlays
  deck::TrackStatus track_status = deck::TrackStatus::kLost;  // with --track
  TimelineFrame timeline;                                     // with --track --overlays
};

// --track: per-sequence tracker counters, for the table and the JSON.
struct TrackSeqResult {
  deck::TrackerCounters counters;
  int positives = 0, positives_covered = 0;  // positive frames with a detected/predicted deck
  std::vector<double> latency_ms;
  // Side by side with per-frame detection of the same frames (the detector alone, run in the
  // same loop outside the tracker's timing).
  deck::MetricsAccumulator per_frame;
  int misses_per_frame = 0, misses_track = 0;  // positive frames with no output at all
  // Gap frames: positive frames the detector alone misses after it saw the deck in the same
  // pass (no negative frame in between), i.e. where a tracker can coast; a miss on a deck's
  // first frames in view is not a gap.
  int gap_frames = 0, gap_misses_track = 0;

  /// Adds another sequence's result (for the overall line).
  void Add(const TrackSeqResult& o) {
    deck::TrackerCounters& c = counters;
    const deck::TrackerCounters& d = o.counters;
    c.frames += d.frames;
    c.detected += d.detected;
    c.predicted += d.predicted;
    c.lost += d.lost;
    c.fast_hits += d.fast_hits;
    c.roi_searches += d.roi_searches;
    c.full_searches += d.full_searches;
    c.gate_rejections += d.gate_rejections;
    c.track_losses += d.track_losses;
    c.acquisitions += d.acquisitions;
    c.close_range_runs += d.close_range_runs;
    c.close_range_updates += d.close_range_updates;
    c.rejected += d.rejected;
    positives += o.positives;
    positives_covered += o.positives_covered;
    latency_ms.insert(latency_ms.end(), o.latency_ms.begin(), o.latency_ms.end());
    per_frame.Merge(o.per_frame);
    misses_per_frame += o.misses_per_frame;
    misses_track += o.misses_track;
    gap_frames += o.gap_frames;
    gap_misses_track += o.gap_misses_track;
  }
};

// Everything the steps share: the dataset, the frames in order, their results.
struct Evaluation {
  deck::Dataset data;
  struct Item {
    size_t seq, frame;
  };
  std::vector<Item> items;            // every frame, sequences in order
  std::vector<size_t> seq_begin;      // first item of each sequence (+ the end)
  std::vector<FrameResult> results;   // per item
  std::vector<TrackSeqResult> track;  // per sequence, with --track
  std::vector<deck::MetricsAccumulator> per_seq;
  deck::MetricsAccumulator all;
  deck::CameraModel camera;  // with --camera
  bool use_camera = false;
};

std::string Fmt(double v, int digits = 3) {
  char buf[32];
  std::snprintf(buf, sizeof(buf), "%.*f", digits, v);
  return buf;
}

// ---------------------------------------------------------------------------------------------

// Paths -> annotated sequences with unique names. Returns an exit code (kExitOk to go on).
int LoadInputs(const EvalOptions& opt, Evaluation* ev) {
  const deck::Status s = deck::LoadDataset(opt.paths, &ev->data);
  if (!s.ok()) {
    Error(kCmd, s.message());
    return kExitInput;
  }
  for (const auto& p : ev->data.problems) Warn(kCmd, p.ToString());
  // Two folders with the same name would share an overlay folder and a JSON key.
  std::vector<std::string> dirs;
  for (const deck::Sequence& seq : ev->data.sequences) dirs.push_back(seq.dir);
  const std::vector<std::string> names = UniqueNames(dirs);
  for (size_t si = 0; si < ev->data.sequences.size(); ++si) ev->data.sequences[si].name = names[si];
  ev->seq_begin.assign(1, 0);
  for (size_t si = 0; si < ev->data.sequences.size(); ++si) {
    const deck::Sequence& seq = ev->data.sequences[si];
    if (!seq.annotated)
      Warn(kCmd, seq.dir + ": no " + deck::kAnnotationFile + "; its frames are run but not scored");
    for (size_t fi = 0; fi < seq.frames.size(); ++fi) ev->items.push_back({si, fi});
    ev->seq_begin.push_back(ev->items.size());
  }
  if (ev->items.empty()) {
    Error(kCmd, "no frames to evaluate");
    return kExitInput;
  }
  ev->results.resize(ev->items.size());
  return kExitOk;
}

// The outcome of a detection (or the track's ellipse) on a frame; `truth` is the frame's
// annotation (moved with --resize).
void ScoreFrame(const deck::FrameEntry& f, const deck::AnnotatedEllipse& truth, const cv::Mat& gray,
                bool found, const deck::Ellipse& ellipse, deck::FrameOutcome* o) {
  o->truth = f.truth;
  o->detected = found;
  if (f.truth != deck::Truth::kPositive) return;
  o->border_cut = !deck::InsideImage(deck::FromAnnotation(truth), gray.cols, gray.rows);
  if (found) o->match = deck::MatchEllipses(deck::ToAnnotation(ellipse), truth);
}

// Reads a frame into `gray`; false (the frame counted as failed, and named) when it has no
// pixels, or when `camera` is given and the frame is not of its size (not searched).
bool ReadFrame(const deck::FrameEntry& f, const deck::CameraModel* camera, cv::Mat* gray,
               FrameResult* r) {
  r->outcome.truth = f.truth;
  deck::LoadGray(f.path, gray, &r->decode);
  if (deck::HasPixels(r->decode.error)) {
    if (camera == nullptr || (gray->cols == camera->K.width && gray->rows == camera->K.height))
      return true;
    r->decode.error = deck::FrameError::kUnsupported;
    r->decode.message = CameraSizeMessage(f.path, *gray, *camera);
  }
  r->outcome.failed = true;
  r->timeline.failed = true;
  return false;
}

// The label of a frame's overlay: name, outcome, and why it is wrong when it is.
std::string OverlayLabel(const deck::FrameEntry& f, const FrameResult& r) {
  std::string label = f.name + "  " + deck::ToString(deck::Classify(r.outcome));
  const std::string why = deck::ExplainOutcome(r.outcome);
  if (!why.empty()) label += ": " + why;
  return label;
}

std::string OverlayPath(const EvalOptions& opt, const deck::Sequence& seq,
                        const deck::FrameEntry& f) {
  return (fs::path(opt.overlays_dir) / seq.name / (fs::path(f.name).stem().string() + ".jpg"))
      .string();
}

void DetectFrames(const EvalOptions& opt, Evaluation* ev) {
  const deck::DeckDetectorParams params;
  const deck::DeckPoseParams pose_params;
  const deck::CameraModel& camera = ev->camera;
  std::atomic<size_t> next{0}, done{0};
  Progress progress("eval", ev->items.size());
  auto worker = [&]() {
    deck::DeckDetector detector =
        ev->use_camera ? deck::DeckDetector(params, camera) : deck::DeckDetector(params);
    cv::Mat gray, bgr, scratch;
    for (size_t k = next++; k < ev->items.size(); k = next++) {
      const deck::Sequence& seq = ev->data.sequences[ev->items[k].seq];
      const deck::FrameEntry& f = seq.frames[ev->items[k].frame];
      FrameResult& r = ev->results[k];
      if (!ReadFrame(f, ev->use_camera ? &camera : nullptr, &gray, &r)) {
        const size_t d = ++done;
        if (opt.jobs == 1 && !opt.quiet) progress.Step(d);
        continue;
      }
      const deck::AnnotatedEllipse truth = ApplyResize(opt.resize, &gray, &scratch, f.ellipse);
      const auto t0 = std::chrono::steady_clock::now();
      r.detection = detector.Detect(deck::ViewOf(gray));
      r.outcome.latency_ms =
          std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - t0).count();
      if (ev->use_camera && r.detection.found)
        r.pose = deck::EstimateDeckPose(deck::ViewOf(gray), r.detection.ellipse_undistorted, camera,
                                        pose_params);
      ScoreFrame(f, truth, gray, r.detection.found, r.detection.ellipse, &r.outcome);
      if (!opt.overlays_dir.empty()) {
        cv::cvtColor(gray, bgr, cv::COLOR_GRAY2BGR);
        if (f.truth == deck::Truth::kPositive)
          DrawEllipse(&bgr, deck::FromAnnotation(truth), kTruthColor, 2);
        if (r.detection.found) DrawEllipse(&bgr, r.detection.ellipse, kDetectionColor, 1);
        std::string label = OverlayLabel(f, r);
        if (r.detection.found) label += "  conf " + Fmt(r.detection.confidence, 2);
        const std::vector<std::string> lines = WrapText(label, 0.5, bgr.cols - 12, 2);
        for (size_t i = 0; i < lines.size(); ++i)
          OutlinedText(&bgr, lines[i], cv::Point(6, 18 + 18 * static_cast<int>(i)), 0.5,
                       cv::Scalar(0, 255, 255));
        const std::string out = OverlayPath(opt, seq, f);
        if (!cv::imwrite(out, bgr)) r.overlay_error = out + ": cannot write overlay";
        cv::resize(bgr, r.thumb, cv::Size(192, 108), 0, 0, cv::INTER_AREA);
      }
      const size_t d = ++done;
      if (opt.jobs == 1 && !opt.quiet) progress.Step(d);
    }
  };
  const int jobs = std::max(1, opt.jobs);
  if (jobs == 1) {
    worker();
  } else {
    std::vector<std::thread> pool;
    for (int j = 0; j < jobs; ++j) pool.emplace_back(worker);
    for (auto& t : pool) t.join();
  }
  progress.Finish();
}

// --track: each worker takes whole sequences and runs them in frame order with one tracker (a
// predicted ellipse counts as a detection for the per-frame scores).
void TrackSequences(const EvalOptions& opt, Evaluation* ev) {
  const deck::DeckDetectorParams params;
  ev->track.assign(ev->data.sequences.size(), TrackSeqResult());
  std::atomic<size_t> next_seq{0}, done{0};
  Progress progress("eval --track", ev->items.size());
  auto worker = [&]() {
    deck::DeckTrackerParams tparams;
    tparams.detector = params;
    tparams.refine = opt.track_refine;
    cv::Mat gray, bgr, scratch;
    const deck::DeckPoseParams pose_params;
    const deck::CameraModel& camera = ev->camera;
    deck::DeckDetector alone =
        ev->use_camera ? deck::DeckDetector(params, camera) : deck::DeckDetector(params);
    for (size_t si = next_seq++; si < ev->data.sequences.size(); si = next_seq++) {
      deck::DeckTracker tracker =
          ev->use_camera ? deck::DeckTracker(tparams, camera) : deck::DeckTracker(tparams);
      TrackSeqResult& tr = ev->track[si];
      bool seen = false;  // the detector alone saw the deck since the last negative frame
      const deck::Sequence& seq = ev->data.sequences[si];
      for (size_t fi = 0; fi < seq.frames.size(); ++fi) {
        const deck::FrameEntry& f = seq.frames[fi];
        FrameResult& r = ev->results[ev->seq_begin[si] + fi];
        if (!ReadFrame(f, ev->use_camera ? &camera : nullptr, &gray, &r)) {
          ++done;
          continue;
        }
        const deck::AnnotatedEllipse truth = ApplyResize(opt.resize, &gray, &scratch, f.ellipse);
        const deck::TrackedDeck t =
            tracker.Track(deck::ViewOf(gray), static_cast<double>(fi) * opt.track_dt_s);
        r.track_status = t.status;
        r.outcome.latency_ms = t.time_ms;
        tr.latency_ms.push_back(t.time_ms);
        r.detection.found = t.status != deck::TrackStatus::kLost;
        r.detection.ellipse = t.ellipse;
        r.detection.ellipse_undistorted = t.ellipse_undistorted;
        r.detection.confidence = t.detection.confidence;
        if (ev->use_camera && t.undistorted_valid)
          r.pose = deck::EstimateDeckPose(deck::ViewOf(gray), t.ellipse_undistorted, camera,
                                          pose_params);
        r.detection.completed_from_pattern =
            t.status == deck::TrackStatus::kDetected && t.detection.completed_from_pattern;
        ScoreFrame(f, truth, gray, r.detection.found, r.detection.ellipse, &r.outcome);
        const deck::DeckDetection pf = alone.Detect(deck::ViewOf(gray));
        deck::FrameOutcome pfo;
        ScoreFrame(f, truth, gray, pf.found, pf.ellipse, &pfo);
        if (f.truth == deck::Truth::kPositive) {
          ++tr.positives;
          tr.positives_covered += r.detection.found ? 1 : 0;
          tr.misses_per_frame += pf.found ? 0 : 1;
          tr.misses_track += r.detection.found ? 0 : 1;
          if (!pf.found && seen) {
            ++tr.gap_frames;
            tr.gap_misses_track += r.detection.found ? 0 : 1;
          }
        } else if (f.truth == deck::Truth::kNegative) {
          seen = false;
        }
        if (pf.found && f.truth != deck::Truth::kNegative) seen = true;
        tr.per_frame.Add(pfo);
        if (!opt.overlays_dir.empty()) {
          TimelineFrame& tl = r.timeline;
          tl.truth = f.truth;
          tl.outcome = deck::Classify(r.outcome);
          tl.outcome_per_frame = deck::Classify(pfo);
          tl.status = t.status;
          tl.fast_path = t.fast_path;
          tl.roi_searched = t.roi_searched;
          tl.full_frame_searched = t.full_frame_searched;
          tl.reacquired = t.reacquired;
          tl.time_ms = t.time_ms;
          cv::cvtColor(gray, bgr, cv::COLOR_GRAY2BGR);
          // The truth as green dots over the track: each stays visible on the other.
          const deck::Ellipse truth_px = deck::FromAnnotation(truth);
          const cv::Mat pic = DrawTrackOverlay(
              bgr, t, OverlayLabel(f, r), f.truth == deck::Truth::kPositive ? &truth_px : nullptr);
          const std::string out = OverlayPath(opt, seq, f);
          if (!cv::imwrite(out, pic)) r.overlay_error = out + ": cannot write overlay";
          // The thumbnail shows the frame only, not the legend band.
          cv::resize(pic(cv::Rect(0, 0, bgr.cols, bgr.rows)), r.thumb, cv::Size(192, 108), 0, 0,
                     cv::INTER_AREA);
        }
        const size_t d = ++done;
        if (opt.jobs == 1 && !opt.quiet) progress.Step(d);
      }
      tr.counters = tracker.counters();
    }
  };
  const int jobs = std::max(1, opt.jobs);
  if (jobs == 1) {
    worker();
  } else {
    std::vector<std::thread> pool;
    for (int j = 0; j < jobs; ++j) pool.emplace_back(worker);
    for (auto& t : pool) t.join();
  }
  progress.Finish();
}

// ---------------------------------------------------------------------------------------------

void PrintTable(FILE* out, const std::vector<std::string>& names,
                const std::vector<deck::Metrics>& rows, const deck::Metrics& overall) {
  std::fprintf(out, "%-30s %6s %5s %4s %4s %4s %6s %6s %6s %6s %12s %7s %7s %9s %7s %7s\n",
               "sequence", "frames", "TP", "FP", "FN", "TN", "prec", "recall", "F1", "FPR0",
               "border-cut", "ctr_px", "axis_%", "unannot", "ms_med", "ms_p99");
  auto line = [out](const std::string& name, const deck::Metrics& m) {
    const std::string bc = deck::FormatRatio(m.recall_border_cut, 2) + " (" +
                           std::to_string(m.frames_border_cut) + ")";
    const std::string un =
        std::to_string(m.detected_unannotated) + "/" + std::to_string(m.frames_unannotated);
    const bool timed = m.latency_ms.samples > 0;
    std::fprintf(out, "%-30.30s %6d %5d %4d %4d %4d %6s %6s %6s %6s %12s %7s %7s %9s %7s %7s\n",
                 name.c_str(), m.frames, m.tp, m.fp, m.fn, m.tn,
                 deck::FormatRatio(m.precision).c_str(), deck::FormatRatio(m.recall).c_str(),
                 deck::FormatRatio(m.f1).c_str(), deck::FormatRatio(m.fp_rate_no_target).c_str(),
                 bc.c_str(), deck::FormatRatio(m.center_error_px_median, 2).c_str(),
                 deck::FormatRatio(m.axis_error_pct_median, 2).c_str(), un.c_str(),
                 timed ? Fmt(m.latency_ms.median, 2).c_str() : "n/a",
                 timed ? Fmt(m.latency_ms.p99, 2).c_str() : "n/a");
  };
  for (size_t i = 0; i < rows.size(); ++i) line(names[i], rows[i]);
  std::fprintf(out, "%s\n", std::string(150, '-').c_str());
  line("overall", overall);
  std::fprintf(out,
               "border-cut frames (truth not wholly inside the image): %d, recall %s (%d found)\n",
               overall.frames_border_cut, deck::FormatRatio(overall.recall_border_cut).c_str(),
               overall.tp_border_cut);
  std::fprintf(out, "never-annotated frames (left out of the metrics): %d, with a detection: %d\n",
               overall.frames_unannotated, overall.detected_unannotated);
  if (overall.frames_failed > 0)
    std::fprintf(out, "frames that could not be read (not scored): %d\n", overall.frames_failed);
}

// Decoder problems over every frame: counted, each named on stderr.
struct DecodeCounts {
  int unreadable = 0, unsupported = 0, truncated = 0, corrupt = 0, warnings = 0;
};

DecodeCounts ReportDecoding(FILE* out, const Evaluation& ev) {
  DecodeCounts c;
  for (const FrameResult& r : ev.results) {
    if (!r.decode.message.empty()) Warn(kCmd, r.decode.message);
    if (!r.overlay_error.empty()) Warn(kCmd, r.overlay_error);
    switch (r.decode.error) {
      case deck::FrameError::kUnreadable:
        ++c.unreadable;
        break;
      case deck::FrameError::kUnsupported:
        ++c.unsupported;
        break;
      case deck::FrameError::kTruncated:
        ++c.truncated;
        break;
      case deck::FrameError::kCorrupt:
        ++c.corrupt;
        break;
      case deck::FrameError::kNone:
        break;
    }
    c.warnings += r.decode.warnings;
  }
  if (c.truncated + c.corrupt + c.warnings > 0)
    std::fprintf(out,
                 "decoder warnings: %d (truncated frames %d, corrupt frames %d; each named above, "
                 "scored on what was decoded)\n",
                 c.warnings, c.truncated, c.corrupt);
  return c;
}

nlohmann::json PrintTrackTable(FILE* out, const EvalOptions& opt, const Evaluation& ev,
                               const deck::Metrics& overall) {
  nlohmann::json track_json;
  // Tracking summary: coverage = positive frames with a detected or predicted deck.
  std::fprintf(out, "\ntracking (frames in order, dt %.3f s): status counts, losses and latency\n",
               opt.track_dt_s);
  std::fprintf(out, "%-30s %6s %6s %6s %6s %8s %6s %6s %7s %7s %7s | %6s %6s %5s %5s %5s %5s\n",
               "sequence", "det", "pred", "lost", "cover", "losses", "acq", "gate", "ms_med",
               "ms_p95", "ms_p99", "F1_pf", "F1_trk", "m_pf", "m_trk", "gaps", "g_trk");
  auto track_line = [out](const std::string& name, const TrackSeqResult& r,
                          const deck::Metrics& track_metrics) {
    const deck::TrackerCounters& c = r.counters;
    const deck::LatencySummary l = deck::SummarizeLatency(r.latency_ms);
    const deck::OptionalRatio coverage =
        r.positives > 0
            ? deck::OptionalRatio(static_cast<double>(r.positives_covered) / r.positives)
            : std::nullopt;
    const deck::Metrics pfm = r.per_frame.Compute();
    std::fprintf(out,
                 "%-30.30s %6d %6d %6d %6s %8d %6d %6d %7.3f %7.3f %7.3f | %6s %6s %5d %5d %5d "
                 "%5d\n",
                 name.c_str(), c.detected, c.predicted, c.lost, deck::FormatRatio(coverage).c_str(),
                 c.track_losses, c.acquisitions, c.gate_rejections, l.median, l.p95, l.p99,
                 deck::FormatRatio(pfm.f1).c_str(), deck::FormatRatio(track_metrics.f1).c_str(),
                 r.misses_per_frame, r.misses_track, r.gap_frames, r.gap_misses_track);
    auto ratio = [](const deck::OptionalRatio& v) {
      return v ? nlohmann::json(*v) : nlohmann::json();
    };
    nlohmann::json j;
    j["per_frame_f1"] = ratio(pfm.f1);
    j["track_f1"] = ratio(track_metrics.f1);
    j["misses_per_frame"] = r.misses_per_frame;
    j["misses_track"] = r.misses_track;
    j["gap_frames"] = r.gap_frames;
    j["gap_misses_track"] = r.gap_misses_track;
    j["detected"] = c.detected;
    j["predicted"] = c.predicted;
    j["lost"] = c.lost;
    j["recall_detected_or_predicted"] = ratio(coverage);
    j["track_losses"] = c.track_losses;
    j["acquisitions"] = c.acquisitions;
    j["gate_rejections"] = c.gate_rejections;
    j["roi_searches"] = c.roi_searches;
    j["full_searches"] = c.full_searches;
    j["close_range_runs"] = c.close_range_runs;
    j["close_range_updates"] = c.close_range_updates;
    j["latency_ms"] = {{"median", l.median}, {"p95", l.p95}, {"p99", l.p99}, {"max", l.max}};
    return j;
  };
  track_json["dt_s"] = opt.track_dt_s;
  track_json["refine"] = opt.track_refine;
  TrackSeqResult all_seq;
  for (size_t si = 0; si < ev.data.sequences.size(); ++si) {
    const TrackSeqResult& tr = ev.track[si];
    track_json["sequences"][ev.data.sequences[si].name] =
        track_line(ev.data.sequences[si].name, tr, ev.per_seq[si].Compute());
    all_seq.Add(tr);
  }
  track_json["overall"] = track_line("overall", all_seq, overall);
  std::fprintf(out,
               "F1_pf / m_pf: the detector alone on the same frames; m_*: positive frames with no "
               "output; gaps: positive frames the detector alone misses after it saw the deck in "
               "the same pass, g_trk: of those, frames the track leaves without output\n");
  return track_json;
}

// The contact sheet's colours, explained on the sheet itself.
std::vector<LegendEntry> SheetLegend(bool track) {
  std::vector<LegendEntry> l = {{kCorrectFrame, "frame: correct (TP or TN)"},
                                {kWrongFrame, "frame: wrong (FN, FP, FP+FN)"},
                                {kUnannotatedFrame, "frame: never annotated"},
                                {kUnreadableFrame, "frame: unreadable"},
                                {kTruthColor, "truth", true}};
  if (track) {
    l.push_back({TrackStatusColor(deck::TrackStatus::kDetected), "track (detected)", true});
    l.push_back({TrackStatusColor(deck::TrackStatus::kPredicted), "track (predicted)", true});
  } else {
    l.push_back({kDetectionColor, "detection", true});
  }
  return l;
}

int WritePictures(FILE* out, const EvalOptions& opt, const Evaluation& ev) {
  for (size_t si = 0; si < ev.data.sequences.size(); ++si) {
    const deck::Sequence& seq = ev.data.sequences[si];
    std::vector<SheetTile> tiles;
    int wrong = 0;
    for (size_t k = ev.seq_begin[si]; k < ev.seq_begin[si + 1]; ++k) {
      const FrameResult& r = ev.results[k];
      const std::string& name = seq.frames[ev.items[k].frame].name;
      SheetTile t;
      t.caption = fs::path(name).stem().string();
      if (r.thumb.empty()) {
        if (!r.outcome.failed) continue;
        t.thumb = cv::Mat(108, 192, CV_8UC3, cv::Scalar(60, 60, 60));
        cv::putText(t.thumb, deck::ToString(r.decode.error), cv::Point(8, 60),
                    cv::FONT_HERSHEY_SIMPLEX, 0.5, cv::Scalar(255, 255, 255), 1, cv::LINE_AA);
        t.color = kUnreadableFrame;
      } else {
        t.thumb = r.thumb;
        switch (deck::Classify(r.outcome)) {
          case deck::OutcomeKind::kTP:
          case deck::OutcomeKind::kTN:
            t.color = kCorrectFrame;
            break;
          case deck::OutcomeKind::kUnannotated:
          case deck::OutcomeKind::kUnscored:
            t.color = kUnannotatedFrame;
            break;
          default:
            t.color = kWrongFrame;
            ++wrong;
        }
      }
      tiles.push_back(t);
    }
    if (tiles.empty()) continue;
    const std::string title = seq.name + ": " + std::to_string(tiles.size()) + " frames, " +
                              std::to_string(wrong) + " wrong" +
                              (opt.track ? " (track)" : " (per-frame detection)");
    const std::string sheet = (fs::path(opt.overlays_dir) / (seq.name + "_sheet.png")).string();
    if (!cv::imwrite(sheet, ContactSheet(title, tiles, SheetLegend(opt.track), 16))) {
      Error(kCmd, sheet + ": cannot write contact sheet");
      return kExitOutput;
    }
  }
  // --track: one timeline per sequence (frames that could not be read shown black).
  for (size_t si = 0; opt.track && si < ev.data.sequences.size(); ++si) {
    const deck::Sequence& seq = ev.data.sequences[si];
    if (seq.frames.empty()) continue;
    std::vector<TimelineFrame> frames;
    for (size_t k = ev.seq_begin[si]; k < ev.seq_begin[si + 1]; ++k)
      frames.push_back(ev.results[k].timeline);
    const TrackSeqResult& tr = ev.track[si];
    const std::string title = seq.name + "  (" + std::to_string(frames.size()) +
                              " frames: " + std::to_string(tr.counters.detected) + " detected, " +
                              std::to_string(tr.counters.predicted) + " predicted, " +
                              std::to_string(tr.counters.lost) + " lost, " +
                              std::to_string(tr.counters.track_losses) + " losses)";
    const std::string timeline =
        (fs::path(opt.overlays_dir) / (seq.name + "_timeline.png")).string();
    if (!cv::imwrite(timeline, TrackTimeline(title, "outcome (track)", frames))) {
      Error(kCmd, timeline + ": cannot write timeline");
      return kExitOutput;
    }
  }
  std::fprintf(out,
               "overlays: %s (truth green, detection red; a wrong frame says why; contact sheets "
               "framed green = correct, red = wrong, blue = never annotated, grey = unreadable)\n",
               opt.overlays_dir.c_str());
  if (opt.track)
    std::fprintf(out,
                 "track pictures: truth green dots, track magenta when detected, orange dashed "
                 "when predicted, ROI cyan, centre white diamond; <sequence>_timeline.png per "
                 "sequence\n");
  return kExitOk;
}

// --camera: the undistorted ellipse and the pose of each true positive against the exact truth
// of the sequences that have it (deck_pose.txt, deckbench synth); the blocks printed.
PoseSummary ScorePoses(FILE* out, const EvalOptions& opt, const Evaluation& ev) {
  PoseSummary summary;
  for (size_t si = 0; si < ev.data.sequences.size(); ++si) {
    std::vector<std::string> problems;
    const auto truth = LoadPoseTruth(ev.data.sequences[si].dir, &problems);
    for (const auto& p : problems) Warn(kCmd, p);
    if (truth.empty()) continue;
    for (size_t k = ev.seq_begin[si]; k < ev.seq_begin[si + 1]; ++k) {
      const FrameResult& r = ev.results[k];
      const deck::FrameEntry& f = ev.data.sequences[si].frames[k - ev.seq_begin[si]];
      if (deck::Classify(r.outcome) != deck::OutcomeKind::kTP || !r.pose.valid) continue;
      const auto it = truth.find(f.name);
      if (it == truth.end() || !it->second.valid) continue;
      summary.Add(ScorePose(r.pose, r.detection.ellipse_undistorted, it->second));
    }
  }
  const deck::CameraModel& c = ev.camera;
  std::fprintf(out, "\ncamera: %s (%s, fx %.2f fy %.2f cx %.2f cy %.2f, %dx%d)\n",
               opt.camera.c_str(), deck::DistortionModelName(c.model), c.K.fx, c.K.fy, c.K.cx,
               c.K.cy, c.K.width, c.K.height);
  if (!summary.errors.empty()) {
    summary.Print(out, 0.0, 1e9);
    if (opt.pose_range.size() == 2) summary.Print(out, opt.pose_range[0], opt.pose_range[1]);
  }
  return summary;
}

deck::EvalRecord RecordOf(const EvalOptions& opt, const deck::Sequence& seq,
                          const deck::FrameEntry& f, const FrameResult& r) {
  deck::EvalRecord rec;
  rec.sequence = seq.name;
  rec.file = f.name;
  rec.truth = f.truth;
  rec.border_cut = r.outcome.border_cut;
  rec.found = r.detection.found;
  if (rec.found) {
    rec.ellipse = deck::ToAnnotation(r.detection.ellipse);
    rec.confidence = r.detection.confidence;
    rec.completed_from_pattern = r.detection.completed_from_pattern;
  }
  rec.outcome = deck::Classify(r.outcome);
  rec.scored_match = r.detection.found && f.truth == deck::Truth::kPositive;
  rec.center_error_px = r.outcome.match.center_error_px;
  rec.axis_error_pct = r.outcome.match.axis_error_pct;
  rec.ms = r.outcome.latency_ms;
  if (opt.track && !r.outcome.failed) rec.track_status = deck::ToString(r.track_status);
  rec.reason = deck::ExplainOutcome(r.outcome);
  rec.error = r.decode.error;
  rec.error_message = r.decode.message;
  if (r.detection.found && !opt.camera.empty() && r.detection.ellipse_undistorted.IsValid())
    FillMetric(r.detection, r.pose, &rec.metric);
  return rec;
}

int WriteResults(const EvalOptions& opt, const Evaluation& ev,
                 const std::vector<std::string>& names, const std::vector<deck::Metrics>& rows,
                 const deck::Metrics& overall, const DecodeCounts& decode,
                 const nlohmann::json& track_json, const PoseSummary& pose) {
  std::string err;
  if (!opt.json_path.empty()) {
    nlohmann::json j;
    j["version"] = DECK_VERSION;
    j["command"] = "eval";
    j["overall"] = MetricsToJson(overall);
    j["sequences"] = nlohmann::json::object();
    for (size_t i = 0; i < names.size(); ++i) j["sequences"][names[i]] = MetricsToJson(rows[i]);
    j["detector"] = ParamsToJson(deck::DeckDetectorParams());
    j["jobs"] = std::max(1, opt.jobs);
    j["decoding"] = {{"unreadable", decode.unreadable},
                     {"unsupported", decode.unsupported},
                     {"truncated", decode.truncated},
                     {"corrupt", decode.corrupt},
                     {"decoder_warnings", decode.warnings}};
    if (opt.resize != 1.0) j["resize"] = opt.resize;
    if (opt.track) j["track"] = track_json;
    if (ev.use_camera) {
      j["camera"] = CameraToJson(opt.camera, ev.camera);
      if (!pose.errors.empty()) {
        j["pose"]["all"] = pose.ToJson(0.0, 1e9);
        if (opt.pose_range.size() == 2)
          j["pose"]["range"] = pose.ToJson(opt.pose_range[0], opt.pose_range[1]);
      }
    }
    j["frames"] = nlohmann::json::array();
    for (size_t k = 0; k < ev.items.size(); ++k) {
      const deck::Sequence& seq = ev.data.sequences[ev.items[k].seq];
      j["frames"].push_back(FieldsToJson(
          deck::EvalFields(RecordOf(opt, seq, seq.frames[ev.items[k].frame], ev.results[k]))));
    }
    if (!WriteTextFile(opt.json_path, j.dump(1) + "\n", &err)) {
      Error(kCmd, err);
      return kExitOutput;
    }
  }
  if (!opt.csv_path.empty()) {
    std::string csv = deck::CsvHeader(deck::EvalColumns());
    for (size_t k = 0; k < ev.items.size(); ++k) {
      const deck::Sequence& seq = ev.data.sequences[ev.items[k].seq];
      csv += deck::CsvRow(
          deck::EvalFields(RecordOf(opt, seq, seq.frames[ev.items[k].frame], ev.results[k])));
    }
    if (!WriteTextFile(opt.csv_path, csv, &err)) {
      Error(kCmd, err);
      return kExitOutput;
    }
  }
  return kExitOk;
}

int RunEval(const EvalOptions& opt) {
  std::string err;
  if (IsStdout(opt.json_path) && IsStdout(opt.csv_path)) {
    Error(kCmd, "--csv - and --json - cannot both go to standard output");
    return kExitUsage;
  }
  // The table goes to stderr when a results file goes to standard output.
  FILE* out = IsStdout(opt.json_path) || IsStdout(opt.csv_path) ? stderr : stdout;
  for (const std::string* p : {&opt.json_path, &opt.csv_path})
    if (!p->empty() && !CheckWritable(*p, &err)) {
      Error(kCmd, err);
      return kExitOutput;
    }
  if (!opt.overlays_dir.empty() && !MakeDirs(opt.overlays_dir, &err)) {
    Error(kCmd, err);
    return kExitOutput;
  }
  Evaluation ev;
  if (!opt.camera.empty()) {
    const deck::Status cs = deck::LoadCameraModel(opt.camera, &ev.camera);
    if (!cs.ok()) {
      Error(kCmd, "--camera: " + cs.message());
      return kExitUsage;
    }
    if (opt.resize != 1.0) {
      Error(kCmd, "--camera with --resize: a calibration holds for the frame size it was made for");
      return kExitUsage;
    }
    ev.use_camera = true;
  }
  if (const int rc = LoadInputs(opt, &ev); rc != kExitOk) return rc;
  if (!opt.overlays_dir.empty())
    for (const auto& seq : ev.data.sequences)
      if (!MakeDirs((fs::path(opt.overlays_dir) / seq.name).string(), &err)) {
        Error(kCmd, err);
        return kExitOutput;
      }
  if (opt.track)
    TrackSequences(opt, &ev);
  else
    DetectFrames(opt, &ev);

  // Per-sequence and overall metrics, in input order (deterministic whatever --jobs is).
  ev.per_seq.assign(ev.data.sequences.size(), deck::MetricsAccumulator());
  for (size_t k = 0; k < ev.items.size(); ++k) {
    ev.per_seq[ev.items[k].seq].Add(ev.results[k].outcome);
    ev.all.Add(ev.results[k].outcome);
  }
  const DecodeCounts decode = ReportDecoding(out, ev);
  std::vector<std::string> names;
  std::vector<deck::Metrics> rows;
  for (size_t si = 0; si < ev.data.sequences.size(); ++si) {
    if (!ev.data.sequences[si].annotated) continue;
    names.push_back(ev.data.sequences[si].name);
    rows.push_back(ev.per_seq[si].Compute());
  }
  const deck::Metrics overall = ev.all.Compute();
  PrintTable(out, names, rows, overall);
  if (opt.jobs > 1)
    std::fprintf(out, "note: latency measured with %d jobs in parallel; use --jobs 1 for timing\n",
                 opt.jobs);
  const PoseSummary pose = ev.use_camera ? ScorePoses(out, opt, ev) : PoseSummary();
  nlohmann::json track_json;
  if (opt.track) track_json = PrintTrackTable(out, opt, ev, overall);
  if (!opt.overlays_dir.empty())
    if (const int rc = WritePictures(out, opt, ev); rc != kExitOk) return rc;
  std::fflush(out);
  if (const int rc = WriteResults(opt, ev, names, rows, overall, decode, track_json, pose);
      rc != kExitOk)
    return rc;
  if (overall.frames == 0) {
    Error(kCmd, "no usable input: no frame was scored (" +
                    std::string(names.empty() ? "no sequence has a ground_truth.txt"
                                              : "no annotated frame could be read") +
                    "); the metrics are n/a");
    return kExitInput;
  }
  if (opt.min_f1 >= 0 && !(overall.f1 >= opt.min_f1)) {
    Error(kCmd, "overall F1 " + deck::FormatRatio(overall.f1, 4) + " is below the required " +
                    Fmt(opt.min_f1, 4) +
                    (overall.f1 ? "" : " (no F1: no positive frame and no detection)"));
    return kExitThreshold;
  }
  return kExitOk;
}

}  // namespace

void AddEvalCommand(CLI::App& app, int* exit_code) {
  auto opt = std::make_shared<EvalOptions>();
  CLI::App* cmd = app.add_subcommand(
      "eval",
      "Detect the deck on annotated sequences and score it with the authors' rule (centre within "
      "0.1*min(W,H), width and height within 10%). PATH is a sequence folder (frames + "
      "ground_truth.txt) or a folder of sequences; default: $DECK_DATASET_DIR. With no frame "
      "scored the metrics are n/a and the exit code is 2.");
  cmd->add_option("paths", opt->paths, "sequence folders or folders of sequences");
  cmd->add_option("--json", opt->json_path,
                  "write {overall, sequences, detector, decoding, frames, version} as JSON, '-' "
                  "for standard output (README: Results files)");
  cmd->add_option("--csv", opt->csv_path,
                  "write one row per frame as CSV, '-' for standard output");
  cmd->add_option("--overlays", opt->overlays_dir,
                  "write each frame with truth (green) and detection (red), a wrong frame saying "
                  "why (not found, centre off by N px, width/height off by N%), and a contact "
                  "sheet per sequence with a legend (frames framed green = correct, red = wrong, "
                  "blue = never annotated, grey = unreadable). With --track the frames show the "
                  "track instead: the truth as green dots, the track's ellipse magenta when "
                  "detected, orange dashed when predicted (coasting), the ROI searched in cyan, "
                  "the deck centre (white diamond, labelled ring/cross/tag), the close-range cross "
                  "and tag, and a legend (status, age, missed frames, Mahalanobis d2, search, ms); "
                  "plus <sequence>_timeline.png: truth, outcome, track status, search and latency "
                  "per frame");
  cmd->add_option("--jobs", opt->jobs,
                  "frames processed in parallel (sequences with --track; latency is only "
                  "meaningful with 1)" +
                      RangeText(1, 256))
      ->check(InRange(1, 256));
  cmd->add_option(
         "--min-f1", opt->min_f1,
         "exit with code 4 when the overall F1 is lower (or has no value)" + RangeText(0, 1))
      ->check(InRange(0.0, 1.0));
  cmd->add_flag("--quiet", opt->quiet, "no progress bar");
  cmd->add_flag("--track", opt->track,
                "track: one DeckTracker per sequence over its frames in order (jobs run "
                "sequences in parallel); a predicted ellipse counts as a detection; adds "
                "coverage, track losses and latency to the table and a \"track\" JSON key");
  cmd->add_flag("--track-refine", opt->track_refine,
                "with --track: refine each accepted detection with the Ceres refiner (slower; "
                "Ceres allocates per call)");
  cmd->add_option("--resize", opt->resize,
                  "evaluate at another size: every frame resized by FACTOR with ImageMagick's "
                  "default filters (Mitchell-Netravali cubic to enlarge, Lanczos-3 to reduce: 2 "
                  "gives what `convert -resize 200%` gives) and its truth moved alike "
                  "(x' = (x + 0.5) FACTOR - 0.5, axes x FACTOR)" +
                      RangeText(0.05, 8))
      ->check(InRange(0.05, 8.0));
  cmd->add_option("--track-dt", opt->track_dt_s,
                  "time between consecutive frames with --track, s" + RangeText(1e-4, 10))
      ->check(InRange(1e-4, 10.0));
  cmd->add_option("--camera", opt->camera,
                  "camera calibration (OpenCV YAML/XML or ROS camera_info YAML): detection "
                  "through its distortion and the deck's pose in metres (CSV/JSON x_m, y_m, z_m: "
                  "camera frame, x right, y down, z forward); sequences with a deck_pose.txt "
                  "(deckbench synth) are also scored on the undistorted ellipse, position and "
                  "normal")
      ->check(CLI::ExistingFile);
  cmd->add_option("--pose-range", opt->pose_range,
                  "with --camera: also report the pose figures over this range band, m")
      ->expected(2)
      ->capture_default_str();
  cmd->callback([opt, exit_code]() {
    if (opt->paths.empty()) {
      const std::string env = deck::DatasetDirFromEnv("");
      if (env.empty()) {
        Error(kCmd, "give a PATH or set DECK_DATASET_DIR");
        *exit_code = kExitUsage;
        return;
      }
      opt->paths.push_back(env);
    }
    *exit_code = RunEval(*opt);
  });
}

}  // namespace deckbench
