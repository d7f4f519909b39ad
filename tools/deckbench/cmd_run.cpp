// deckbench run: detection on recorded folders or video files, without annotations.
#include <chrono>
#include <cstdio>
#include <filesystem>
#include <iostream>
#include <opencv2/imgcodecs.hpp>
#include <opencv2/imgproc.hpp>
#include <opencv2/videoio.hpp>
#include <sstream>

#include "commands.hpp"
#include "common.hpp"
#include "deck/detector.hpp"
#include "deck/io/dataset.hpp"
#include "deck/io/image_io.hpp"

namespace deckbench {
namespace {
namespace fs = std::filesystem;

struct RunOptions {
  std::vector<std::string> paths;
  std::string csv_path, json_path, video_path, overlays_dir;
  bool quiet = false;
};

struct RunRow {
  std::string source, file;
  bool ok = true;
  deck::DeckDetection det;
  double ms = 0;
};

std::string F3(double v) {
  char b[32];
  std::snprintf(b, sizeof(b), "%.3f", v);
  return b;
}

class Runner {
 public:
  explicit Runner(const RunOptions& o) : opt_(o) {}

  int Run() {
    std::string err;
    for (const std::string* p : {&opt_.csv_path, &opt_.json_path, &opt_.video_path})
      if (!p->empty() && !CheckWritable(*p, &err)) return Fail(err, kExitOutput);
    if (!opt_.overlays_dir.empty() && !MakeDirs(opt_.overlays_dir, &err))
      return Fail(err, kExitOutput);
    int inputs = 0;
    for (const std::string& path : opt_.paths) {
      std::error_code ec;
      if (fs::is_regular_file(path, ec) && deck::LooksLikeVideo(path)) {
        if (RunVideo(path)) ++inputs;
      } else if (fs::is_regular_file(path, ec) && deck::IsImageFile(path)) {
        RunImage(fs::path(path).parent_path().string(), path);
        ++inputs;
      } else {
        deck::Dataset data;
        const deck::Status s = deck::LoadDataset({path}, &data);
        if (!s.ok()) {
          std::cerr << "deckbench run: " << s.message() << "\n";
          continue;
        }
        for (const auto& p : data.problems) std::cerr << "warning: " << p.ToString() << "\n";
        for (const auto& seq : data.sequences) {
          Progress progress(seq.name, seq.frames.size());
          size_t i = 0;
          for (const auto& f : seq.frames) {
            RunImage(seq.name, f.path);
            if (!opt_.quiet) progress.Step(++i);
          }
          progress.Finish();
        }
        ++inputs;
      }
    }
    if (writer_.isOpened()) writer_.release();
    if (inputs == 0) return Fail("no usable input", kExitInput);
    int found = 0, bad = 0;
    for (const auto& r : rows_) {
      found += r.det.found ? 1 : 0;
      bad += r.ok ? 0 : 1;
    }
    std::printf("frames: %zu, deck found: %d, unreadable: %d\n", rows_.size(), found, bad);
    return WriteOutputs();
  }

 private:
  int Fail(const std::string& m, int code) {
    std::cerr << "deckbench run: " << m << "\n";
    return code;
  }

  void Detect(const std::string& source, const std::string& file, const cv::Mat& gray) {
    RunRow r;
    r.source = source;
    r.file = file;
    const auto t0 = std::chrono::steady_clock::now();
    r.det = detector_.Detect(deck::ViewOf(gray));
    r.ms = std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - t0).count();
    rows_.push_back(r);
    if (opt_.video_path.empty() && opt_.overlays_dir.empty()) return;
    cv::cvtColor(gray, bgr_, cv::COLOR_GRAY2BGR);
    if (r.det.found) DrawEllipse(&bgr_, r.det.ellipse, kDetectionColor, 2);
    cv::putText(bgr_, fs::path(file).filename().string() + (r.det.found ? "  deck" : "  -"),
                cv::Point(6, 18), cv::FONT_HERSHEY_SIMPLEX, 0.5, cv::Scalar(0, 255, 255), 1,
                cv::LINE_AA);
    if (!opt_.overlays_dir.empty()) {
      const fs::path dir = fs::path(opt_.overlays_dir) / fs::path(source).filename();
      std::string err;
      if (MakeDirs(dir.string(), &err))
        cv::imwrite((dir / (fs::path(file).stem().string() + ".jpg")).string(), bgr_);
    }
    if (!opt_.video_path.empty()) {
      if (!writer_.isOpened())
        writer_.open(opt_.video_path, cv::VideoWriter::fourcc('M', 'J', 'P', 'G'), 30.0,
                     bgr_.size(), true);
      if (writer_.isOpened()) {
        if (video_size_.area() == 0) video_size_ = bgr_.size();
        if (bgr_.size() != video_size_) cv::resize(bgr_, bgr_, video_size_);
        writer_.write(bgr_);
      }
    }
  }

  void RunImage(const std::string& source, const std::string& path) {
    const deck::Status s = deck::LoadGray(path, &gray_);
    if (!s.ok()) {
      std::cerr << "warning: " << s.message() << "\n";
      RunRow r;
      r.source = source;
      r.file = path;
      r.ok = false;
      rows_.push_back(r);
      return;
    }
    Detect(source, path, gray_);
  }

  bool RunVideo(const std::string& path) {
    deck::VideoReader reader;
    const deck::Status s = reader.Open(path);
    if (!s.ok()) {
      std::cerr << "deckbench run: " << s.message() << "\n";
      return false;
    }
    const int announced = reader.announced_frames();
    Progress progress(fs::path(path).filename().string(),
                      announced > 0 ? static_cast<size_t>(announced) : 0);
    while (reader.Next(&gray_)) {
      Detect(path, path + "#" + std::to_string(reader.frame_index()), gray_);
      if (!opt_.quiet) progress.Step(static_cast<size_t>(reader.frame_index() + 1));
    }
    progress.Finish();
    if (!reader.error().empty()) std::cerr << "warning: " << reader.error() << "\n";
    return true;
  }

  int WriteOutputs() {
    std::string err;
    if (!opt_.csv_path.empty()) {
      std::ostringstream csv;
      csv << "file,found,cx,cy,width,height,angle_deg,confidence,ms,error\n";
      for (const auto& r : rows_) {
        csv << r.file << ',' << (r.det.found ? 1 : 0) << ',';
        if (r.det.found) {
          const deck::AnnotatedEllipse a = deck::ToAnnotation(r.det.ellipse);
          csv << F3(a.cx) << ',' << F3(a.cy) << ',' << F3(a.width) << ',' << F3(a.height) << ','
              << F3(a.angle_deg) << ',' << F3(r.det.confidence) << ',';
        } else {
          csv << ",,,,,,";
        }
        csv << F3(r.ms) << ',' << (r.ok ? "" : "unreadable") << '\n';
      }
      if (!WriteTextFile(opt_.csv_path, csv.str(), &err)) return Fail(err, kExitOutput);
    }
    if (!opt_.json_path.empty()) {
      nlohmann::json j;
      j["version"] = DECK_VERSION;
      j["detector"] = ParamsToJson(detector_.params());
      j["frames"] = nlohmann::json::array();
      for (const auto& r : rows_) {
        nlohmann::json f{{"file", r.file}, {"found", r.det.found}, {"ms", r.ms}};
        if (!r.ok) f["error"] = "unreadable";
        if (r.det.found) {
          const deck::AnnotatedEllipse a = deck::ToAnnotation(r.det.ellipse);
          f["cx"] = a.cx;
          f["cy"] = a.cy;
          f["width"] = a.width;
          f["height"] = a.height;
          f["angle_deg"] = a.angle_deg;
          f["confidence"] = r.det.confidence;
        }
        j["frames"].push_back(f);
      }
      if (!WriteTextFile(opt_.json_path, j.dump(1) + "\n", &err)) return Fail(err, kExitOutput);
    }
    return kExitOk;
  }

  RunOptions opt_;
  deck::DeckDetector detector_;
  std::vector<RunRow> rows_;
  cv::Mat gray_, bgr_;
  cv::VideoWriter writer_;
  cv::Size video_size_;
};

}  // namespace

void AddRunCommand(CLI::App& app, int* exit_code) {
  auto opt = std::make_shared<RunOptions>();
  CLI::App* cmd = app.add_subcommand(
      "run",
      "Detect the deck on recorded frames without annotations: image folders (one sequence or "
      "a folder of sequences, natural order), single images, or video files.");
  cmd->add_option("paths", opt->paths, "folders, images or videos")->required();
  cmd->add_option("--csv", opt->csv_path,
                  "per-frame results: file,found,cx,cy,width,height,angle_deg,confidence,ms "
                  "(ellipse in the annotation convention)");
  cmd->add_option("--json", opt->json_path, "per-frame results as JSON");
  cmd->add_option("--video", opt->video_path, "annotated video (MJPG .avi)");
  cmd->add_option("--overlays", opt->overlays_dir, "annotated frames, one folder per input");
  cmd->add_flag("--quiet", opt->quiet, "no progress bar");
  cmd->callback([opt, exit_code]() { *exit_code = Runner(*opt).Run(); });
}

}  // namespace deckbench
