// deckbench run: detection (or, with --track, tracking) on recorded frames without annotations:
// image folders, single images and video files.
//
// The steps, each in its own function so that an option lands where it belongs:
//   CollectInputs  paths -> Inputs (an image folder, a video, or the single images of a folder),
//                  each with a name unique within the run (overlay folder, `sequence` column)
//   RunInput       one input in frame order: frames (ReadFrames) -> FrameProcessor (detector
//                  or tracker) -> deck::RunRecord, pictures, messages
//   Runner::Run    inputs in parallel (--jobs), then everything printed and written in input
//                  order, so that the output does not depend on --jobs
// The CSV columns and JSON keys are deck::RunFields / RunSummaryFields (deck/io/results.hpp),
// shared with the Python `deck run`. With --camera the detector works through the lens and
// each detection gets the deck in metres (the metric columns).
#include <algorithm>
#include <atomic>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <functional>
#include <map>
#include <memory>
#include <mutex>
#include <opencv2/imgcodecs.hpp>
#include <opencv2/imgproc.hpp>
#include <opencv2/videoio.hpp>
#include <set>
#include <sstream>
#include <thread>

#include "commands.hpp"
#include "common.hpp"
#include "deck/detector.hpp"
#include "deck/io/calibration.hpp"
#include "deck/io/dataset.hpp"
#include "deck/io/image_io.hpp"
#include "deck/io/results.hpp"
#include "deck/pose/deck_pose.hpp"
#include "deck/track/deck_tracker.hpp"
#include "track_pictures.hpp"

namespace deckbench {
namespace {
namespace fs = std::filesystem;

const char* const kCmd = "run";

struct RunOptions {
  std::vector<std::string> paths;
  std::string csv_path, json_path, video_path, overlays_dir;
  bool quiet = false;
  bool print = false;              // --print: one line per frame (always for a single image)
  bool track = false;              // --track: one DeckTracker per input, frames in order
  bool track_refine = false;       // --track-refine
  double track_dt_s = 0.0;         // --track-dt; 0: the video's stamps, 0.1 s for image folders
  int jobs = 1;                    // --jobs: inputs in parallel
  std::string camera;              // --camera: calibration (distortion, the deck in metres)
  std::vector<double> gravity;     // --gravity: direction of gravity in the camera frame
  deck::CameraModel camera_model;  // loaded from `camera` by Runner::Run
};

/// One input: its frames are processed in order by one detector or tracker.
struct Input {
  enum class Kind { kFolder, kVideo, kImages };
  Kind kind = Kind::kFolder;
  std::string path;                 // the folder, the video, or the single images' folder
  std::string name;                 // unique within the run
  std::vector<std::string> images;  // kFolder, kImages: frame paths in order
};

const char* KindName(Input::Kind k) {
  switch (k) {
    case Input::Kind::kFolder:
      return "folder";
    case Input::Kind::kVideo:
      return "video";
    case Input::Kind::kImages:
      return "images";
  }
  return "?";
}

/// What one input gave.
struct InputResult {
  std::vector<deck::RunRecord> records;
  std::vector<int> warnings;          // decoder warnings per record
  std::vector<std::string> messages;  // warnings to print, in order
  std::vector<std::string> lines;     // --print lines, in order
  std::string error;                  // the input gave no frame at all (why)
  deck::TrackerCounters counters;     // --track
};

// ---------------------------------------------------------------------------------------------
// Inputs and their names.

// Paths -> inputs. A path that cannot be used is reported and counted; the others run.
std::vector<Input> CollectInputs(const std::vector<std::string>& paths, int* unusable,
                                 std::vector<nlohmann::json>* unusable_json) {
  std::vector<Input> inputs;
  std::map<std::string, size_t> images_of_folder;  // single images grouped by their folder
  for (const std::string& path : paths) {
    std::error_code ec;
    if (fs::is_regular_file(path, ec) && deck::LooksLikeVideo(path)) {
      Input in;
      in.kind = Input::Kind::kVideo;
      in.path = path;
      inputs.push_back(in);
    } else if (fs::is_regular_file(path, ec) && deck::IsImageFile(path)) {
      const std::string dir =
          fs::path(path).has_parent_path() ? fs::path(path).parent_path().string() : ".";
      auto it = images_of_folder.find(dir);
      if (it == images_of_folder.end()) {
        Input in;
        in.kind = Input::Kind::kImages;
        in.path = dir;
        images_of_folder[dir] = inputs.size();
        inputs.push_back(in);
        it = images_of_folder.find(dir);
      }
      inputs[it->second].images.push_back(path);
    } else if (fs::is_regular_file(path, ec)) {
      Error(kCmd, path + ": neither an image nor a video (by its extension)");
      ++*unusable;
      unusable_json->push_back({{"path", path}, {"error", "neither an image nor a video"}});
    } else {
      // A folder: every image it holds (or its sub-folders' images), annotations ignored.
      deck::Dataset data;
      deck::LoadOptions load;
      load.annotations = false;
      const deck::Status s = deck::LoadDataset({path}, &data, load);
      if (!s.ok()) {
        Error(kCmd, s.message());
        ++*unusable;
        unusable_json->push_back({{"path", path}, {"error", s.message()}});
        continue;
      }
      for (const auto& p : data.problems) Warn(kCmd, p.ToString());
      for (const deck::Sequence& seq : data.sequences) {
        Input in;
        in.kind = Input::Kind::kFolder;
        in.path = seq.dir;
        for (const deck::FrameEntry& f : seq.frames) in.images.push_back(f.path);
        inputs.push_back(in);
      }
    }
  }
  std::vector<std::string> paths_of;
  for (const Input& in : inputs) paths_of.push_back(in.path);
  const std::vector<std::string> names = UniqueNames(paths_of);
  for (size_t i = 0; i < inputs.size(); ++i) inputs[i].name = names[i];
  return inputs;
}

// ---------------------------------------------------------------------------------------------
// One frame: detection or tracking, the record, the picture.

class FrameProcessor {
 public:
  explicit FrameProcessor(const RunOptions& o)
      : camera_(o.camera.empty() ? nullptr : &o.camera_model) {
    if (o.gravity.size() == 3) {
      gravity_ = {o.gravity[0], o.gravity[1], o.gravity[2]};
      has_gravity_ = true;
    }
    if (o.track) {
      deck::DeckTrackerParams p;
      p.refine = o.track_refine;
      tracker_ = camera_ ? std::make_unique<deck::DeckTracker>(p, *camera_)
                         : std::make_unique<deck::DeckTracker>(p);
    } else if (camera_) {
      detector_ = std::make_unique<deck::DeckDetector>(deck::DeckDetectorParams(), *camera_);
    } else {
      detector_ = std::make_unique<deck::DeckDetector>();
    }
  }

  /// Fills the detection fields of `r`; draws the picture when `picture` is given.
  void Process(const cv::Mat& gray, double t_s, deck::RunRecord* r, cv::Mat* picture) {
    const std::string name = fs::path(r->file).filename().string();
    if (camera_ && (gray.cols != camera_->K.width || gray.rows != camera_->K.height)) {
      // Not searched: the calibration holds for another frame size.
      r->error = deck::FrameError::kUnsupported;
      r->error_message = CameraSizeMessage(r->file, gray, *camera_);
      if (picture) cv::cvtColor(gray, *picture, cv::COLOR_GRAY2BGR);
      return;
    }
    if (tracker_) {
      const deck::TrackedDeck t = tracker_->Track(deck::ViewOf(gray), t_s);
      r->ms = t.time_ms;
      r->t_s = t_s;
      r->track_status = deck::ToString(t.status);
      r->found = t.status != deck::TrackStatus::kLost;
      if (r->found) r->ellipse = deck::ToAnnotation(t.ellipse);
      r->confidence = t.status == deck::TrackStatus::kDetected ? t.detection.confidence : 0.0;
      if (camera_ && r->found && t.undistorted_valid) {
        deck::DeckDetection d;
        d.found = true;
        d.ellipse_undistorted = t.ellipse_undistorted;
        FillMetric(d, Pose(gray, t.ellipse_undistorted), &r->metric);
      }
      if (picture) {
        cv::cvtColor(gray, bgr_, cv::COLOR_GRAY2BGR);
        *picture = DrawTrackOverlay(bgr_, t, name);
      }
      return;
    }
    const auto t0 = std::chrono::steady_clock::now();
    const deck::DeckDetection d = detector_->Detect(deck::ViewOf(gray));
    r->ms =
        std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - t0).count();
    r->found = d.found;
    if (d.found) {
      r->ellipse = deck::ToAnnotation(d.ellipse);
      r->confidence = d.confidence;
      r->completed_from_pattern = d.completed_from_pattern;
      if (camera_) FillMetric(d, Pose(gray, d.ellipse_undistorted), &r->metric);
    }
    if (picture) {
      cv::cvtColor(gray, *picture, cv::COLOR_GRAY2BGR);
      if (d.found) DrawEllipse(picture, d.ellipse, kDetectionColor, 2);
      char conf[32];
      std::snprintf(conf, sizeof(conf), "  deck, confidence %.2f", d.confidence);
      OutlinedText(picture, name + (d.found ? conf : "  no deck"), cv::Point(6, 18), 0.5,
                   cv::Scalar(0, 255, 255));
    }
  }

  deck::TrackerCounters counters() const {
    return tracker_ ? tracker_->counters() : deck::TrackerCounters();
  }

 private:
  deck::DeckPose Pose(const cv::Mat& gray, const deck::Ellipse& undistorted) const {
    return deck::EstimateDeckPose(deck::ViewOf(gray), undistorted, *camera_, pose_params_,
                                  has_gravity_ ? &gravity_ : nullptr);
  }

  const deck::CameraModel* camera_;  // --camera, or null
  deck::DeckPoseParams pose_params_;
  deck::Vec3d gravity_{};
  bool has_gravity_ = false;
  std::unique_ptr<deck::DeckDetector> detector_;
  std::unique_ptr<deck::DeckTracker> tracker_;
  cv::Mat bgr_;
};

std::string Fmt(const char* f, double v) {
  char b[48];
  std::snprintf(b, sizeof(b), f, v);
  return b;
}

// The --print line of a frame.
std::string FrameLine(const deck::RunRecord& r) {
  std::string s = r.file + ": ";
  if (!deck::HasPixels(r.error)) return s + deck::ToString(r.error) + " (" + r.error_message + ")";
  if (r.found) {
    const deck::AnnotatedEllipse& a = r.ellipse;
    s += "deck at (" + Fmt("%.1f", a.cx) + ", " + Fmt("%.1f", a.cy) + ") px, axes " +
         Fmt("%.1f", a.width) + " x " + Fmt("%.1f", a.height) + " px, angle " +
         Fmt("%.1f", a.angle_deg) + " deg, confidence " + Fmt("%.2f", r.confidence);
  } else {
    s += "no deck found";
  }
  if (r.metric.pose)
    s += "; at x " + Fmt("%.3f", r.metric.p_cam_deck_m[0]) + " y " +
         Fmt("%.3f", r.metric.p_cam_deck_m[1]) + " z " + Fmt("%.3f", r.metric.p_cam_deck_m[2]) +
         " m (camera frame, +-" + Fmt("%.3f", r.metric.position_std_m) + " m, " +
         r.metric.pose_ambiguity + ")";
  if (!r.track_status.empty()) s += " [track " + r.track_status + "]";
  s += " (" + Fmt("%.2f", r.ms) + " ms)";
  if (r.error != deck::FrameError::kNone) s += " [" + std::string(deck::ToString(r.error)) + "]";
  return s;
}

// ---------------------------------------------------------------------------------------------
// One input, in frame order.

/// Where an input's pictures go: overlay files, and the annotated video (with one job only).
struct PictureSinks {
  std::string overlays_dir;          // <overlays>/<input name>, or empty
  cv::VideoWriter* video = nullptr;  // --video
  cv::Size* video_size = nullptr;
  bool wanted() const { return !overlays_dir.empty() || video != nullptr; }
};

class InputRunner {
 public:
  InputRunner(const RunOptions& o, const Input& in, const PictureSinks& sinks, InputResult* out)
      : opt_(o), in_(in), sinks_(sinks), out_(out), processor_(o) {}

  void Run(bool show_progress) {
    if (!sinks_.overlays_dir.empty()) {
      std::string err;
      if (!MakeDirs(sinks_.overlays_dir, &err)) {
        out_->messages.push_back(err);
        sinks_.overlays_dir.clear();
      }
    }
    if (in_.kind == Input::Kind::kVideo) {
      RunVideo(show_progress);
    } else {
      Progress progress(in_.name, in_.images.size());
      RunImages(show_progress ? &progress : nullptr);
      progress.Finish();
    }
    out_->counters = processor_.counters();
  }

 private:
  void RunImages(Progress* progress) {
    std::set<std::string> used;  // overlay file names in this input's folder
    for (size_t i = 0; i < in_.images.size(); ++i) {
      const std::string& path = in_.images[i];
      deck::RunRecord r = NewRecord(path, static_cast<int>(i));
      deck::DecodeReport report;
      const deck::Status s = deck::LoadGray(path, &gray_, &report);
      r.error = report.error;
      r.error_message = report.message;
      if (!report.message.empty()) out_->messages.push_back(report.message);
      const double dt = opt_.track_dt_s > 0 ? opt_.track_dt_s : 0.1;
      if (s.ok()) {
        std::string stem = fs::path(path).stem().string();
        if (!used.insert(stem).second) {  // a.jpg and a.png in one folder
          stem = fs::path(path).filename().string();
          used.insert(stem);
        }
        Frame(r, static_cast<double>(i) * dt, stem);
      }
      Keep(r, report.warnings);
      if (progress) progress->Step(i + 1);
    }
  }

  void RunVideo(bool show_progress) {
    deck::VideoReader reader;
    const deck::Status s = reader.Open(in_.path);
    if (!s.ok()) {
      out_->error = s.message();
      return;
    }
    Progress bar(in_.name, static_cast<size_t>(reader.announced_frames()));
    Progress* progress = show_progress ? &bar : nullptr;
    const double fps = reader.fps() > 0 ? reader.fps() : 30.0;
    double last_t = -HUGE_VAL;
    deck::DecodeReport report;
    size_t shown = 0;
    while (reader.Next(&gray_, &report)) {
      const int k = reader.frame_index();
      deck::RunRecord r = NewRecord(in_.path + "#" + std::to_string(k), k);
      r.error = report.error;
      r.error_message = report.message;
      // Frame times: the stream's stamps while they increase, else one frame period on.
      double t = reader.frame_time_s();
      if (opt_.track_dt_s > 0) t = k * opt_.track_dt_s;
      if (!std::isfinite(t) || !(t > last_t)) t = k == 0 ? 0.0 : last_t + 1.0 / fps;
      last_t = t;
      r.t_s = t;
      Frame(r, t, Fmt("frame_%06.0f", k));
      Keep(r, report.warnings);
      for (; shown < reader.warnings().size(); ++shown)
        out_->messages.push_back(reader.warnings()[shown]);
      if (report.warnings == 0 && !report.message.empty())  // concealed errors, no message
        out_->messages.push_back(report.message);
      if (progress) progress->Step(static_cast<size_t>(k + 1));
    }
    for (; shown < reader.warnings().size(); ++shown)
      out_->messages.push_back(reader.warnings()[shown]);
    bar.Finish();
    if (!reader.error().empty()) out_->messages.push_back(reader.error());
    if (out_->records.empty() && out_->error.empty())
      out_->error =
          reader.error().empty() ? in_.path + ": no frame could be decoded" : reader.error();
  }

  deck::RunRecord NewRecord(const std::string& file, int frame) const {
    deck::RunRecord r;
    r.file = file;
    r.sequence = in_.name;
    r.frame = frame;
    return r;
  }

  // Detection or tracking on a decoded frame, and its pictures.
  void Frame(deck::RunRecord& r, double t_s, const std::string& overlay_stem) {
    cv::Mat* picture = sinks_.wanted() ? &picture_ : nullptr;
    processor_.Process(gray_, t_s, &r, picture);
    if (!opt_.track && in_.kind != Input::Kind::kVideo) r.t_s = NAN;  // no clock without --track
    if (!picture) return;
    if (!sinks_.overlays_dir.empty()) {
      const std::string file = (fs::path(sinks_.overlays_dir) / (overlay_stem + ".jpg")).string();
      if (!cv::imwrite(file, picture_)) out_->messages.push_back(file + ": cannot write overlay");
    }
    if (sinks_.video != nullptr) {
      if (!sinks_.video->isOpened()) {
        sinks_.video->open(opt_.video_path, cv::VideoWriter::fourcc('M', 'J', 'P', 'G'), 30.0,
                           picture_.size(), true);
        *sinks_.video_size = picture_.size();
      }
      if (sinks_.video->isOpened()) {
        if (picture_.size() != *sinks_.video_size)
          cv::resize(picture_, picture_, *sinks_.video_size);
        sinks_.video->write(picture_);
      }
    }
  }

  void Keep(const deck::RunRecord& r, int warnings) {
    out_->records.push_back(r);
    out_->warnings.push_back(warnings);
    if (opt_.print) out_->lines.push_back(FrameLine(r));
  }

  const RunOptions& opt_;
  const Input& in_;
  PictureSinks sinks_;
  InputResult* out_;
  FrameProcessor processor_;
  cv::Mat gray_, picture_;
};

// ---------------------------------------------------------------------------------------------

class Runner {
 public:
  explicit Runner(RunOptions o) : opt_(std::move(o)) {}

  int Run() {
    std::string err;
    if (IsStdout(opt_.csv_path) && IsStdout(opt_.json_path)) {
      Error(kCmd, "--csv - and --json - cannot both go to standard output");
      return kExitUsage;
    }
    // Tables and per-frame lines go to stderr when a results file goes to standard output.
    report_ = IsStdout(opt_.csv_path) || IsStdout(opt_.json_path) ? stderr : stdout;
    for (const std::string* p : {&opt_.csv_path, &opt_.json_path, &opt_.video_path})
      if (!p->empty() && !CheckWritable(*p, &err)) return Fail(err, kExitOutput);
    if (!opt_.overlays_dir.empty() && !MakeDirs(opt_.overlays_dir, &err))
      return Fail(err, kExitOutput);
    if (!opt_.camera.empty()) {
      const deck::Status cs = deck::LoadCameraModel(opt_.camera, &opt_.camera_model);
      if (!cs.ok()) return Fail("--camera: " + cs.message(), kExitUsage);
    } else if (!opt_.gravity.empty()) {
      return Fail("--gravity needs --camera", kExitUsage);
    }
    int unusable = 0;
    std::vector<nlohmann::json> unusable_json;
    const std::vector<Input> inputs = CollectInputs(opt_.paths, &unusable, &unusable_json);
    // A single image: print what was found (the quick demo).
    if (opt_.paths.size() == 1 && inputs.size() == 1 && inputs[0].kind == Input::Kind::kImages &&
        inputs[0].images.size() == 1)
      opt_.print = true;
    int jobs = std::max(1, opt_.jobs);
    if (!opt_.video_path.empty() && jobs > 1) {
      std::fprintf(report_,
                   "note: --video writes the frames in input order: inputs run one at "
                   "a time\n");
      jobs = 1;
    }
    std::vector<InputResult> results(inputs.size());
    cv::VideoWriter video;
    cv::Size video_size;
    auto sinks_for = [&](const Input& in) {
      PictureSinks s;
      if (!opt_.overlays_dir.empty())
        s.overlays_dir = (fs::path(opt_.overlays_dir) / in.name).string();
      if (!opt_.video_path.empty()) {
        s.video = &video;
        s.video_size = &video_size;
      }
      return s;
    };
    if (jobs == 1) {
      for (size_t i = 0; i < inputs.size(); ++i) {
        InputRunner(opt_, inputs[i], sinks_for(inputs[i]), &results[i]).Run(!opt_.quiet);
        Print(inputs[i], results[i]);  // as each input ends
      }
    } else {
      std::atomic<size_t> next{0}, done{0};
      Progress progress("run", inputs.size());
      std::mutex mu;
      auto worker = [&]() {
        for (size_t i = next++; i < inputs.size(); i = next++) {
          InputRunner(opt_, inputs[i], sinks_for(inputs[i]), &results[i]).Run(false);
          const size_t d = ++done;
          std::lock_guard<std::mutex> lock(mu);
          if (!opt_.quiet) progress.Step(d);
        }
      };
      std::vector<std::thread> pool;
      for (int j = 0; j < std::min<int>(jobs, static_cast<int>(inputs.size())); ++j)
        pool.emplace_back(worker);
      for (auto& t : pool) t.join();
      progress.Finish();
      for (size_t i = 0; i < inputs.size(); ++i) Print(inputs[i], results[i]);
    }
    if (video.isOpened()) video.release();

    deck::RunSummary summary;
    summary.inputs = static_cast<int>(opt_.paths.size());
    summary.inputs_unusable = unusable;
    deck::TrackerCounters counters;
    for (const InputResult& r : results) {
      if (!r.error.empty()) ++summary.inputs_unusable;
      for (size_t k = 0; k < r.records.size(); ++k) summary.Add(r.records[k], r.warnings[k]);
      counters.detected += r.counters.detected;
      counters.predicted += r.counters.predicted;
      counters.lost += r.counters.lost;
      counters.track_losses += r.counters.track_losses;
      counters.rejected += r.counters.rejected;
    }
    PrintSummary(summary, counters);
    const int rc = WriteOutputs(inputs, results, summary, counters, unusable_json);
    if (rc != kExitOk) return rc;
    if (summary.usable() == 0) {
      Error(kCmd, summary.frames == 0
                      ? "no usable input: no frame was read"
                      : "no usable input: none of the " + std::to_string(summary.frames) +
                            " frames could be decoded");
      return kExitInput;
    }
    return kExitOk;
  }

 private:
  int Fail(const std::string& m, int code) {
    Error(kCmd, m);
    return code;
  }

  // An input's messages and --print lines, as soon as it is done (in input order).
  void Print(const Input& in, const InputResult& r) {
    if (!r.error.empty()) Error(kCmd, r.error);
    for (const std::string& m : r.messages) Warn(kCmd, m);
    for (const std::string& l : r.lines) std::fprintf(report_, "%s\n", l.c_str());
    (void)in;
  }

  void PrintSummary(const deck::RunSummary& s, const deck::TrackerCounters& c) {
    std::fprintf(report_, "frames: %d (%d decoded), deck found: %d", s.frames, s.usable(), s.found);
    std::fprintf(report_, "; unreadable %d, unsupported %d, truncated %d, corrupt %d", s.unreadable,
                 s.unsupported, s.truncated, s.corrupt);
    std::fprintf(report_, "; decoder warnings %d", s.decoder_warnings);
    if (s.inputs_unusable > 0) std::fprintf(report_, "; inputs unusable %d", s.inputs_unusable);
    std::fprintf(report_, "\n");
    if (opt_.track)
      std::fprintf(report_, "track: detected %d, predicted %d, lost %d, track losses %d%s\n",
                   c.detected, c.predicted, c.lost, c.track_losses,
                   c.rejected
                       ? (", frames refused for their time " + std::to_string(c.rejected)).c_str()
                       : "");
    std::fflush(report_);
  }

  int WriteOutputs(const std::vector<Input>& inputs, const std::vector<InputResult>& results,
                   const deck::RunSummary& summary, const deck::TrackerCounters& counters,
                   const std::vector<nlohmann::json>& unusable_json) {
    std::string err;
    if (!opt_.csv_path.empty()) {
      std::string csv = deck::CsvHeader(deck::RunColumns());
      for (const InputResult& r : results)
        for (const deck::RunRecord& rec : r.records) csv += deck::CsvRow(deck::RunFields(rec));
      if (!WriteTextFile(opt_.csv_path, csv, &err)) return Fail(err, kExitOutput);
    }
    if (!opt_.json_path.empty()) {
      nlohmann::json j;
      j["version"] = DECK_VERSION;
      j["command"] = "run";
      j["detector"] = ParamsToJson(deck::DeckDetectorParams());
      if (opt_.track) {
        j["track"] = {
            {"dt_s", opt_.track_dt_s > 0 ? nlohmann::json(opt_.track_dt_s)
                                         : nlohmann::json("video stamps; 0.1 for images")},
            {"refine", opt_.track_refine},
            {"detected", counters.detected},
            {"predicted", counters.predicted},
            {"lost", counters.lost},
            {"track_losses", counters.track_losses},
            {"rejected", counters.rejected}};
      }
      if (!opt_.camera.empty()) j["camera"] = CameraToJson(opt_.camera, opt_.camera_model);
      j["summary"] = FieldsToJson(deck::RunSummaryFields(summary));
      j["inputs"] = nlohmann::json::array();
      for (size_t i = 0; i < inputs.size(); ++i) {
        nlohmann::json in{{"path", inputs[i].path},
                          {"name", inputs[i].name},
                          {"kind", KindName(inputs[i].kind)},
                          {"frames", results[i].records.size()}};
        in["error"] =
            results[i].error.empty() ? nlohmann::json() : nlohmann::json(results[i].error);
        j["inputs"].push_back(in);
      }
      for (const nlohmann::json& u : unusable_json) j["inputs"].push_back(u);
      j["warnings"] = nlohmann::json::array();
      for (const InputResult& r : results)
        for (const std::string& m : r.messages) j["warnings"].push_back(m);
      j["frames"] = nlohmann::json::array();
      for (const InputResult& r : results)
        for (const deck::RunRecord& rec : r.records)
          j["frames"].push_back(FieldsToJson(deck::RunFields(rec)));
      if (!WriteTextFile(opt_.json_path, j.dump(1) + "\n", &err)) return Fail(err, kExitOutput);
    }
    return kExitOk;
  }

  RunOptions opt_;
  FILE* report_ = stdout;
};

}  // namespace

void AddRunCommand(CLI::App& app, int* exit_code) {
  auto opt = std::make_shared<RunOptions>();
  CLI::App* cmd = app.add_subcommand(
      "run",
      "Detect the deck on recorded frames without annotations: image folders (one sequence or "
      "a folder of sequences, natural order; a ground_truth.txt is ignored: every image is run), "
      "single images, or video files. A single image prints the deck found.");
  cmd->add_option("paths", opt->paths, "folders, images or videos")->required();
  cmd->add_option("--csv", opt->csv_path,
                  "per-frame results, '-' for standard output; columns "
                  "file,found,cx,cy,width,height,angle_deg,confidence,ms,error,sequence,frame,t_s,"
                  "track_status,error_message, then (with --camera) stamp_ns, the undistorted "
                  "ellipse cx_undist..angle_deg_undist and the deck in metres x_m,y_m,z_m,"
                  "normal_x,normal_y,normal_z,position_std_m,pose_ambiguity, then "
                  "completed_from_pattern (README: Results files)");
  cmd->add_option("--json", opt->json_path,
                  "per-frame results and the summary as JSON, '-' for standard output");
  cmd->add_option("--video", opt->video_path,
                  "annotated video of every frame (MJPG .avi; inputs run one at a time)");
  cmd->add_option("--overlays", opt->overlays_dir,
                  "annotated frames: DIR/<input>/<frame>.jpg, videos DIR/<video>/frame_NNNNNN.jpg "
                  "(inputs that share a name are told apart by their parent folders)");
  cmd->add_flag("--print", opt->print,
                "one line per frame: the deck's centre, axes, angle, confidence and time");
  cmd->add_flag("--track", opt->track,
                "track: one DeckTracker per input over its frames in order (a predicted ellipse "
                "counts as found; adds track_status)");
  cmd->add_flag("--track-refine", opt->track_refine,
                "with --track: refine accepted detections with the Ceres refiner (slower)");
  cmd->add_option("--track-dt", opt->track_dt_s,
                  "with --track: time between frames, s (default: a video's own stamps, 0.1 s "
                  "between images)" +
                      RangeText(1e-4, 10))
      ->check(InRange(1e-4, 10.0));
  cmd->add_option("--jobs", opt->jobs,
                  "inputs processed in parallel (output identical to --jobs 1; latency only "
                  "meaningful with 1)" +
                      RangeText(1, 256))
      ->check(InRange(1, 256));
  cmd->add_flag("--quiet", opt->quiet, "no progress bar");
  cmd->add_option("--camera", opt->camera,
                  "camera calibration (OpenCV YAML/XML or ROS camera_info YAML): detection "
                  "through its distortion, the ring in undistorted px and the deck's position "
                  "and normal in metres (camera frame: x right, y down, z forward; docs/camera.md)"
                  "; frames of another size are not searched (error unsupported)")
      ->check(CLI::ExistingFile);
  cmd->add_option("--gravity", opt->gravity,
                  "with --camera: the direction of gravity in the camera frame (GX GY GZ, any "
                  "length), to settle the pose's two-fold ambiguity when the cross cannot")
      ->expected(3);
  cmd->callback([opt, exit_code]() { *exit_code = Runner(*opt).Run(); });
}

}  // namespace deckbench
