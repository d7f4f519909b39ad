// deckbench eval: run the detector over annotated sequences and score it with the authors' rule.
#include <algorithm>
#include <atomic>
#include <chrono>
#include <cstdio>
#include <filesystem>
#include <iostream>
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
#include "deck/pose/deck_pose.hpp"
#include "deck/track/deck_tracker.hpp"
#include "pose_eval.hpp"
#include "resize.hpp"
#include "track_pictures.hpp"

namespace deckbench {
namespace {
namespace fs = std::filesystem;

struct EvalOptions {
  std::vector<std::string> paths;
  std::string json_path, csv_path, overlays_dir;
  int jobs = 1;
  double min_f1 = -1.0;
  bool quiet = false;
  bool track = false;         // --track: one DeckTracker per sequence, frames in order
  double track_dt_s = 0.1;    // --track-dt: time between consecutive frames, s
  bool track_refine = false;  // --track-refine: Ceres refinement of accepted detections
  std::string camera;         // --camera: calibration file (distortion, metric pose)
  std::vector<double> pose_range{2.0, 8.0};  // --pose-range: ranges the pose block reports
  double resize = 1.0;                       // --resize: frames and truth scaled by this factor
};

struct FrameResult {
  deck::FrameOutcome outcome;
  deck::DeckDetection detection;
  deck::DeckPose pose;  // with --camera
  std::string error;    // set when the frame could not be read
  cv::Mat thumb;        // for the contact sheet, with --overlays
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

std::string Fmt(double v, int digits = 3) {
  char buf[32];
  std::snprintf(buf, sizeof(buf), "%.*f", digits, v);
  return buf;
}

void PrintTable(const std::vector<std::string>& names, const std::vector<deck::Metrics>& rows,
                const deck::Metrics& overall) {
  std::printf("%-30s %6s %5s %4s %4s %4s %6s %6s %6s %6s %12s %7s %7s %9s %7s %7s\n", "sequence",
              "frames", "TP", "FP", "FN", "TN", "prec", "recall", "F1", "FPR0", "border-cut",
              "ctr_px", "axis_%", "unannot", "ms_med", "ms_p99");
  auto line = [](const std::string& name, const deck::Metrics& m) {
    const std::string bc =
        Fmt(m.recall_border_cut, 2) + " (" + std::to_string(m.frames_border_cut) + ")";
    const std::string un =
        std::to_string(m.detected_unannotated) + "/" + std::to_string(m.frames_unannotated);
    std::printf(
        "%-30.30s %6d %5d %4d %4d %4d %6.3f %6.3f %6.3f %6.3f %12s %7.2f %7.2f %9s %7.2f %7.2f\n",
        name.c_str(), m.frames, m.tp, m.fp, m.fn, m.tn, m.precision, m.recall, m.f1,
        m.fp_rate_no_target, bc.c_str(), m.center_error_px_median, m.axis_error_pct_median,
        un.c_str(), m.latency_ms.median, m.latency_ms.p99);
  };
  for (size_t i = 0; i < rows.size(); ++i) line(names[i], rows[i]);
  std::printf("%s\n", std::string(150, '-').c_str());
  line("overall", overall);
  std::printf("border-cut frames (truth not wholly inside the image): %d, recall %.3f (%d found)\n",
              overall.frames_border_cut, overall.recall_border_cut, overall.tp_border_cut);
  std::printf("never-annotated frames (left out of the metrics): %d, with a detection: %d\n",
              overall.frames_unannotated, overall.detected_unannotated);
  if (overall.frames_failed > 0)
    std::printf("frames that could not be read (not scored): %d\n", overall.frames_failed);
}

int RunEval(const EvalOptions& opt) {
  std::string err;
  if (!opt.json_path.empty() && !CheckWritable(opt.json_path, &err)) {
    std::cerr << "deckbench eval: " << err << "\n";
    return kExitOutput;
  }
  if (!opt.csv_path.empty() && !CheckWritable(opt.csv_path, &err)) {
    std::cerr << "deckbench eval: " << err << "\n";
    return kExitOutput;
  }
  if (!opt.overlays_dir.empty() && !MakeDirs(opt.overlays_dir, &err)) {
    std::cerr << "deckbench eval: " << err << "\n";
    return kExitOutput;
  }
  deck::Dataset data;
  const deck::Status s = deck::LoadDataset(opt.paths, &data);
  if (!s.ok()) {
    std::cerr << "deckbench eval: " << s.message() << "\n";
    return kExitInput;
  }
  for (const auto& p : data.problems) std::cerr << "warning: " << p.ToString() << "\n";
  struct Item {
    size_t seq, frame;
  };
  std::vector<Item> items;
  for (size_t si = 0; si < data.sequences.size(); ++si) {
    if (!data.sequences[si].annotated)
      std::cerr << "warning: " << data.sequences[si].dir << ": no " << deck::kAnnotationFile
                << "; its frames are run but not scored\n";
    for (size_t fi = 0; fi < data.sequences[si].frames.size(); ++fi) items.push_back({si, fi});
  }
  if (items.empty()) {
    std::cerr << "deckbench eval: no frames to evaluate\n";
    return kExitInput;
  }
  if (!opt.overlays_dir.empty())
    for (const auto& seq : data.sequences)
      if (!MakeDirs((fs::path(opt.overlays_dir) / seq.name).string(), &err)) {
        std::cerr << "deckbench eval: " << err << "\n";
        return kExitOutput;
      }

  const deck::DeckDetectorParams params;
  deck::CameraModel camera;
  const bool use_camera = !opt.camera.empty();
  if (use_camera) {
    const deck::Status cs = deck::LoadCameraModel(opt.camera, &camera);
    if (!cs.ok()) {
      std::cerr << "deckbench eval: --camera: " << cs.message() << "\n";
      return kExitUsage;
    }
    if (opt.resize != 1.0) {
      std::cerr << "deckbench eval: --camera with --resize: a calibration holds for the frame "
                   "size it was made for\n";
      return kExitUsage;
    }
    if (opt.track) {
      std::cerr << "deckbench eval: --camera with --track is not supported yet (the tracker "
                   "works in frame px without the lens)\n";
      return kExitUsage;
    }
  }
  const deck::DeckPoseParams pose_params;
  std::vector<FrameResult> results(items.size());
  std::atomic<size_t> next{0}, done{0};
  Progress progress("eval", items.size());
  auto worker = [&]() {
    deck::DeckDetector detector =
        use_camera ? deck::DeckDetector(params, camera) : deck::DeckDetector(params);
    cv::Mat gray, bgr, scratch;
    for (size_t k = next++; k < items.size(); k = next++) {
      const deck::Sequence& seq = data.sequences[items[k].seq];
      const deck::FrameEntry& f = seq.frames[items[k].frame];
      FrameResult& r = results[k];
      r.outcome.truth = f.truth;
      const deck::Status ls = deck::LoadGray(f.path, &gray);
      if (!ls.ok()) {
        r.error = ls.message();
        r.outcome.failed = true;
        ++done;
        continue;
      }
      const deck::AnnotatedEllipse truth = ApplyResize(opt.resize, &gray, &scratch, f.ellipse);
      const auto t0 = std::chrono::steady_clock::now();
      r.detection = detector.Detect(deck::ViewOf(gray));
      r.outcome.latency_ms =
          std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - t0).count();
      r.outcome.detected = r.detection.found;
      if (use_camera && r.detection.found)
        r.pose = deck::EstimateDeckPose(deck::ViewOf(gray), r.detection.ellipse_undistorted, camera,
                                        pose_params);
      if (use_camera && !r.detection.found && gray.cols != camera.K.width)
        r.error = f.path + ": frame is " + std::to_string(gray.cols) + "x" +
                  std::to_string(gray.rows) + " but the camera calibration is for " +
                  std::to_string(camera.K.width) + "x" + std::to_string(camera.K.height);
      if (f.truth == deck::Truth::kPositive) {
        r.outcome.border_cut =
            !deck::InsideImage(deck::FromAnnotation(truth), gray.cols, gray.rows);
        if (r.detection.found)
          r.outcome.match = deck::MatchEllipses(deck::ToAnnotation(r.detection.ellipse), truth);
      }
      if (!opt.overlays_dir.empty()) {
        cv::cvtColor(gray, bgr, cv::COLOR_GRAY2BGR);
        if (f.truth == deck::Truth::kPositive)
          DrawEllipse(&bgr, deck::FromAnnotation(truth), kTruthColor, 2);
        if (r.detection.found) DrawEllipse(&bgr, r.detection.ellipse, kDetectionColor, 1);
        const std::string label =
            f.name + "  " + deck::ToString(deck::Classify(r.outcome)) +
            (r.detection.found ? "  conf " + Fmt(r.detection.confidence, 2) : "");
        cv::putText(bgr, label, cv::Point(6, 18), cv::FONT_HERSHEY_SIMPLEX, 0.5,
                    cv::Scalar(0, 255, 255), 1, cv::LINE_AA);
        const std::string out =
            (fs::path(opt.overlays_dir) / seq.name / (fs::path(f.name).stem().string() + ".jpg"))
                .string();
        if (!cv::imwrite(out, bgr)) r.error = out + ": cannot write overlay";
        cv::resize(bgr, r.thumb, cv::Size(192, 108), 0, 0, cv::INTER_AREA);
      }
      const size_t d = ++done;
      if (opt.jobs == 1 && !opt.quiet) progress.Step(d);
    }
  };
  // --track: each worker takes whole sequences and runs them in frame order with one tracker
  // (a predicted ellipse counts as a detection for the per-frame scores).
  std::vector<size_t> seq_begin(data.sequences.size() + 1, 0);
  for (size_t si = 0; si < data.sequences.size(); ++si)
    seq_begin[si + 1] = seq_begin[si] + data.sequences[si].frames.size();
  std::vector<TrackSeqResult> track_results(data.sequences.size());
  std::atomic<size_t> next_seq{0};
  auto track_worker = [&]() {
    deck::DeckTrackerParams tparams;
    tparams.detector = params;
    tparams.refine = opt.track_refine;
    cv::Mat gray, bgr, scratch;
    deck::DeckDetector alone(params);
    for (size_t si = next_seq++; si < data.sequences.size(); si = next_seq++) {
      deck::DeckTracker tracker(tparams);
      TrackSeqResult& tr = track_results[si];
      bool seen = false;  // the detector alone saw the deck since the last negative frame
      const deck::Sequence& seq = data.sequences[si];
      for (size_t fi = 0; fi < seq.frames.size(); ++fi) {
        const deck::FrameEntry& f = seq.frames[fi];
        FrameResult& r = results[seq_begin[si] + fi];
        r.outcome.truth = f.truth;
        const deck::Status ls = deck::LoadGray(f.path, &gray);
        if (!ls.ok()) {
          r.error = ls.message();
          r.outcome.failed = true;
          r.timeline.failed = true;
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
        r.detection.confidence = t.detection.confidence;
        r.outcome.detected = r.detection.found;
        const deck::DeckDetection pf = alone.Detect(deck::ViewOf(gray));
        deck::FrameOutcome pfo;
        pfo.truth = f.truth;
        pfo.detected = pf.found;
        if (f.truth == deck::Truth::kPositive) {
          ++tr.positives;
          tr.positives_covered += r.detection.found ? 1 : 0;
          r.outcome.border_cut =
              !deck::InsideImage(deck::FromAnnotation(truth), gray.cols, gray.rows);
          if (r.detection.found)
            r.outcome.match = deck::MatchEllipses(deck::ToAnnotation(r.detection.ellipse), truth);
          pfo.border_cut = r.outcome.border_cut;
          if (pf.found) pfo.match = deck::MatchEllipses(deck::ToAnnotation(pf.ellipse), truth);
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
          if (f.truth == deck::Truth::kPositive)
            DrawEllipse(&bgr, deck::FromAnnotation(truth), kTruthColor, 2);
          const cv::Mat pic = DrawTrackOverlay(bgr, t, f.name + "  " + deck::ToString(tl.outcome));
          const std::string out =
              (fs::path(opt.overlays_dir) / seq.name / (fs::path(f.name).stem().string() + ".jpg"))
                  .string();
          if (!cv::imwrite(out, pic)) r.error = out + ": cannot write overlay";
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
    if (opt.track)
      track_worker();
    else
      worker();
  } else {
    std::vector<std::thread> pool;
    for (int j = 0; j < jobs; ++j) {
      if (opt.track)
        pool.emplace_back(track_worker);
      else
        pool.emplace_back(worker);
    }
    for (auto& t : pool) t.join();
  }
  progress.Finish();

  // Per-sequence and overall metrics, in input order (deterministic whatever --jobs is).
  std::vector<deck::MetricsAccumulator> per_seq(data.sequences.size());
  deck::MetricsAccumulator all;
  for (size_t k = 0; k < items.size(); ++k) {
    const FrameResult& r = results[k];
    if (!r.error.empty()) std::cerr << "warning: " << r.error << "\n";
    per_seq[items[k].seq].Add(r.outcome);
    all.Add(r.outcome);
  }
  std::vector<std::string> names;
  std::vector<deck::Metrics> rows;
  for (size_t si = 0; si < data.sequences.size(); ++si) {
    if (!data.sequences[si].annotated) continue;
    names.push_back(data.sequences[si].name);
    rows.push_back(per_seq[si].Compute());
  }
  const deck::Metrics overall = all.Compute();
  PrintTable(names, rows, overall);
  // --camera: the undistorted ellipse and the pose against exact truth (synthesized sets).
  PoseSummary pose_summary;
  if (use_camera) {
    for (size_t si = 0; si < data.sequences.size(); ++si) {
      std::vector<std::string> problems;
      const auto truth = LoadPoseTruth(data.sequences[si].dir, &problems);
      for (const auto& p : problems) std::cerr << "warning: " << p << "\n";
      if (truth.empty()) continue;
      for (size_t k = seq_begin[si]; k < seq_begin[si + 1]; ++k) {
        const FrameResult& r = results[k];
        const deck::FrameEntry& f = data.sequences[si].frames[k - seq_begin[si]];
        if (deck::Classify(r.outcome) != deck::OutcomeKind::kTP || !r.pose.valid) continue;
        const auto it = truth.find(f.name);
        if (it == truth.end() || !it->second.valid) continue;
        pose_summary.Add(ScorePose(r.pose, r.detection.ellipse_undistorted, it->second));
      }
    }
    std::printf("\ncamera: %s (%s, fx %.2f fy %.2f cx %.2f cy %.2f, %dx%d)\n", opt.camera.c_str(),
                deck::DistortionModelName(camera.model), camera.K.fx, camera.K.fy, camera.K.cx,
                camera.K.cy, camera.K.width, camera.K.height);
    if (!pose_summary.errors.empty()) {
      pose_summary.Print(0.0, 1e9);
      if (opt.pose_range.size() == 2) pose_summary.Print(opt.pose_range[0], opt.pose_range[1]);
    }
  }
  if (jobs > 1)
    std::printf("note: latency measured with %d jobs in parallel; use --jobs 1 for timing\n", jobs);
  nlohmann::json track_json;
  if (opt.track) {
    // Tracking summary: coverage = positive frames with a detected or predicted deck.
    std::printf("\ntracking (frames in order, dt %.3f s): status counts, losses and latency\n",
                opt.track_dt_s);
    std::printf("%-30s %6s %6s %6s %6s %8s %6s %6s %7s %7s %7s | %6s %6s %5s %5s %5s %5s\n",
                "sequence", "det", "pred", "lost", "cover", "losses", "acq", "gate", "ms_med",
                "ms_p95", "ms_p99", "F1_pf", "F1_trk", "m_pf", "m_trk", "gaps", "g_trk");
    auto track_line = [&](const std::string& name, const TrackSeqResult& r,
                          const deck::Metrics& track_metrics) {
      const deck::TrackerCounters& c = r.counters;
      const deck::LatencySummary l = deck::SummarizeLatency(r.latency_ms);
      const double coverage =
          r.positives > 0 ? static_cast<double>(r.positives_covered) / r.positives : 1.0;
      const deck::Metrics pfm = r.per_frame.Compute();
      std::printf(
          "%-30.30s %6d %6d %6d %6.3f %8d %6d %6d %7.3f %7.3f %7.3f | %6.3f %6.3f %5d %5d %5d "
          "%5d\n",
          name.c_str(), c.detected, c.predicted, c.lost, coverage, c.track_losses, c.acquisitions,
          c.gate_rejections, l.median, l.p95, l.p99, pfm.f1, track_metrics.f1, r.misses_per_frame,
          r.misses_track, r.gap_frames, r.gap_misses_track);
      nlohmann::json j;
      j["per_frame_f1"] = pfm.f1;
      j["track_f1"] = track_metrics.f1;
      j["misses_per_frame"] = r.misses_per_frame;
      j["misses_track"] = r.misses_track;
      j["gap_frames"] = r.gap_frames;
      j["gap_misses_track"] = r.gap_misses_track;
      j["detected"] = c.detected;
      j["predicted"] = c.predicted;
      j["lost"] = c.lost;
      j["recall_detected_or_predicted"] = coverage;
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
    for (size_t si = 0; si < data.sequences.size(); ++si) {
      const TrackSeqResult& tr = track_results[si];
      track_json["sequences"][data.sequences[si].name] =
          track_line(data.sequences[si].name, tr, per_seq[si].Compute());
      all_seq.Add(tr);
    }
    track_json["overall"] = track_line("overall", all_seq, overall);
    std::printf(
        "F1_pf / m_pf: the detector alone on the same frames; m_*: positive frames with no "
        "output; gaps: positive frames the detector alone misses after it saw the deck in the "
        "same pass, g_trk: of those, frames the track leaves without output\n");
  }

  if (!opt.overlays_dir.empty()) {
    for (size_t si = 0; si < data.sequences.size(); ++si) {
      std::vector<cv::Mat> thumbs;
      std::vector<cv::Scalar> colors;
      for (size_t k = 0; k < items.size(); ++k) {
        if (items[k].seq != si || results[k].thumb.empty()) continue;
        thumbs.push_back(results[k].thumb);
        switch (deck::Classify(results[k].outcome)) {
          case deck::OutcomeKind::kTP:
          case deck::OutcomeKind::kTN:
            colors.emplace_back(0, 160, 0);
            break;
          case deck::OutcomeKind::kUnannotated:
            colors.emplace_back(200, 120, 0);
            break;
          default:
            colors.emplace_back(0, 0, 255);
        }
      }
      if (thumbs.empty()) continue;
      const std::string sheet =
          (fs::path(opt.overlays_dir) / (data.sequences[si].name + "_sheet.png")).string();
      if (!cv::imwrite(sheet, ContactSheet(thumbs, colors, 16))) {
        std::cerr << "deckbench eval: " << sheet << ": cannot write contact sheet\n";
        return kExitOutput;
      }
    }
    // --track: one timeline per sequence (frames that could not be read shown black).
    for (size_t si = 0; opt.track && si < data.sequences.size(); ++si) {
      const deck::Sequence& seq = data.sequences[si];
      if (seq.frames.empty()) continue;
      std::vector<TimelineFrame> frames;
      for (size_t k = seq_begin[si]; k < seq_begin[si + 1]; ++k)
        frames.push_back(results[k].timeline);
      const TrackSeqResult& tr = track_results[si];
      const std::string title = seq.name + "  (" + std::to_string(frames.size()) +
                                " frames: " + std::to_string(tr.counters.detected) + " detected, " +
                                std::to_string(tr.counters.predicted) + " predicted, " +
                                std::to_string(tr.counters.lost) + " lost, " +
                                std::to_string(tr.counters.track_losses) + " losses)";
      const std::string timeline =
          (fs::path(opt.overlays_dir) / (seq.name + "_timeline.png")).string();
      if (!cv::imwrite(timeline, TrackTimeline(title, "outcome (track)", frames))) {
        std::cerr << "deckbench eval: " << timeline << ": cannot write timeline\n";
        return kExitOutput;
      }
    }
    std::printf(
        "overlays: %s (green frame = correct, red = miss or false detection, "
        "blue = never annotated)\n",
        opt.overlays_dir.c_str());
    if (opt.track)
      std::printf(
          "track pictures: ellipse magenta = detected, orange dashed = predicted, ROI cyan, "
          "centre white diamond; <sequence>_timeline.png per sequence\n");
  }

  if (!opt.json_path.empty()) {
    nlohmann::json j;
    j["version"] = DECK_VERSION;
    j["overall"] = MetricsToJson(overall);
    j["sequences"] = nlohmann::json::object();
    for (size_t i = 0; i < names.size(); ++i) j["sequences"][names[i]] = MetricsToJson(rows[i]);
    j["detector"] = ParamsToJson(params);
    j["jobs"] = jobs;
    if (opt.resize != 1.0) j["resize"] = opt.resize;
    if (opt.track) j["track"] = track_json;
    if (use_camera) {
      j["camera"] = {{"file", opt.camera},      {"model", deck::DistortionModelName(camera.model)},
                     {"fx", camera.K.fx},       {"fy", camera.K.fy},
                     {"cx", camera.K.cx},       {"cy", camera.K.cy},
                     {"width", camera.K.width}, {"height", camera.K.height}};
      if (!pose_summary.errors.empty()) {
        j["pose"]["all"] = pose_summary.ToJson(0.0, 1e9);
        if (opt.pose_range.size() == 2)
          j["pose"]["range"] = pose_summary.ToJson(opt.pose_range[0], opt.pose_range[1]);
      }
    }
    if (!WriteTextFile(opt.json_path, j.dump(2) + "\n", &err)) {
      std::cerr << "deckbench eval: " << err << "\n";
      return kExitOutput;
    }
  }
  if (!opt.csv_path.empty()) {
    std::ostringstream csv;
    csv << "sequence,file,truth,border_cut,found,cx,cy,width,height,angle_deg,confidence,"
           "outcome,center_error_px,axis_error_pct,ms"
        << (opt.track ? ",track_status\n" : "\n");
    for (size_t k = 0; k < items.size(); ++k) {
      const deck::Sequence& seq = data.sequences[items[k].seq];
      const deck::FrameEntry& f = seq.frames[items[k].frame];
      const FrameResult& r = results[k];
      const deck::AnnotatedEllipse a = deck::ToAnnotation(r.detection.ellipse);
      csv << seq.name << ',' << f.name << ',' << deck::ToString(f.truth) << ','
          << (r.outcome.border_cut ? 1 : 0) << ',' << (r.detection.found ? 1 : 0) << ',';
      if (r.detection.found)
        csv << Fmt(a.cx) << ',' << Fmt(a.cy) << ',' << Fmt(a.width) << ',' << Fmt(a.height) << ','
            << Fmt(a.angle_deg) << ',' << Fmt(r.detection.confidence) << ',';
      else
        csv << ",,,,,,";
      csv << deck::ToString(deck::Classify(r.outcome)) << ',';
      if (r.detection.found && f.truth == deck::Truth::kPositive)
        csv << Fmt(r.outcome.match.center_error_px) << ',' << Fmt(r.outcome.match.axis_error_pct);
      else
        csv << ',';
      csv << ',' << Fmt(r.outcome.latency_ms, 4);
      if (opt.track) csv << ',' << deck::ToString(r.track_status);
      csv << '\n';
    }
    if (!WriteTextFile(opt.csv_path, csv.str(), &err)) {
      std::cerr << "deckbench eval: " << err << "\n";
      return kExitOutput;
    }
  }
  if (opt.min_f1 >= 0 && !(overall.f1 >= opt.min_f1)) {
    std::fprintf(stderr, "deckbench eval: overall F1 %.4f is below the required %.4f\n", overall.f1,
                 opt.min_f1);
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
      "ground_truth.txt) or a folder of sequences; default: $DECK_DATASET_DIR.");
  cmd->add_option("paths", opt->paths, "sequence folders or folders of sequences");
  cmd->add_option("--json", opt->json_path,
                  "write {overall, sequences, detector, version} metrics as JSON");
  cmd->add_option("--csv", opt->csv_path, "write one row per frame as CSV");
  cmd->add_option("--overlays", opt->overlays_dir,
                  "write each frame with truth (green) and detection (red), and a contact sheet "
                  "per sequence (frames framed green = correct, red = wrong, blue = never "
                  "annotated). With --track the frames show the track instead: its ellipse "
                  "magenta when detected, orange dashed when predicted (coasting), the ROI "
                  "searched in cyan, the deck centre (white diamond, labelled ring/cross/tag), the "
                  "close-range cross and tag, and a legend (status, age, missed frames, "
                  "Mahalanobis d2, search, ms); plus <sequence>_timeline.png: truth, outcome, "
                  "track status, search and latency per frame");
  cmd->add_option("--jobs", opt->jobs,
                  "frames processed in parallel (latency is only "
                  "meaningful with 1)")
      ->check(CLI::Range(1, 256));
  cmd->add_option("--min-f1", opt->min_f1, "exit with code 4 when the overall F1 is lower")
      ->check(CLI::Range(0.0, 1.0));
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
                  "(x' = (x + 0.5) FACTOR - 0.5, axes x FACTOR)")
      ->check(CLI::Range(0.05, 8.0));
  cmd->add_option("--track-dt", opt->track_dt_s, "time between consecutive frames with --track, s")
      ->check(CLI::Range(1e-4, 10.0));
  cmd->add_option("--camera", opt->camera,
                  "camera calibration (OpenCV YAML/XML or ROS camera_info YAML): detection "
                  "through its distortion and the deck's pose in metres; sequences with a "
                  "deck_pose.txt (deckbench synth) are also scored on the undistorted ellipse, "
                  "position and normal")
      ->check(CLI::ExistingFile);
  cmd->add_option("--pose-range", opt->pose_range,
                  "with --camera: also report the pose figures over this range band, m")
      ->expected(2)
      ->capture_default_str();
  cmd->callback([opt, exit_code]() {
    if (opt->paths.empty()) {
      const std::string env = deck::DatasetDirFromEnv("");
      if (env.empty()) {
        std::cerr << "deckbench eval: give a PATH or set DECK_DATASET_DIR\n";
        *exit_code = kExitUsage;
        return;
      }
      opt->paths.push_back(env);
    }
    *exit_code = RunEval(*opt);
  });
}

}  // namespace deckbench
