#include "deck/io/dataset.hpp"

#include <algorithm>
#include <cctype>
#include <cerrno>
#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <unordered_map>
#include <unordered_set>

#include "deck/io/natural_sort.hpp"

namespace deck {
namespace fs = std::filesystem;

const char* ToString(Truth t) {
  switch (t) {
    case Truth::kNone:
      return "none";
    case Truth::kPositive:
      return "positive";
    case Truth::kNegative:
      return "negative";
    case Truth::kUnannotated:
      return "unannotated";
  }
  return "?";
}

std::string Problem::ToString() const {
  std::string s = file;
  if (line > 0) s += ":" + std::to_string(line);
  return s + ": " + message;
}

bool IsImageFile(const std::string& path) {
  std::string ext = fs::path(path).extension().string();
  std::transform(ext.begin(), ext.end(), ext.begin(),
                 [](unsigned char c) { return static_cast<char>(std::tolower(c)); });
  for (const char* e : {".jpg", ".jpeg", ".png", ".bmp", ".tif", ".tiff", ".pgm", ".ppm"})
    if (ext == e) return true;
  return false;
}

namespace {

std::vector<std::string> SplitFields(const std::string& line) {
  std::vector<std::string> out;
  std::istringstream in(line);
  std::string f;
  while (in >> f) out.push_back(f);
  return out;
}

bool ParseNumber(const std::string& s, double* v) {
  if (s.empty()) return false;
  errno = 0;
  char* end = nullptr;
  *v = std::strtod(s.c_str(), &end);
  return end == s.c_str() + s.size() && errno != ERANGE;
}

}  // namespace

std::vector<FrameEntry> ParseAnnotations(const std::string& text, const std::string& file,
                                         std::vector<Problem>* problems) {
  std::vector<FrameEntry> rows;
  std::unordered_set<std::string> seen;
  std::istringstream in(text);
  std::string line;
  int lineno = 0;
  auto problem = [&](const std::string& m) { problems->push_back({file, lineno, m}); };
  while (std::getline(in, line)) {
    ++lineno;
    if (!line.empty() && line.back() == '\r') line.pop_back();
    const std::vector<std::string> f = SplitFields(line);
    if (f.empty()) continue;
    if (lineno == 1 && f[0] == "Filename") continue;  // header
    if (f.size() != 7) {
      problem(
          "expected 7 columns (Filename HasTarget TargetCenterX TargetCenterY TargetWidth "
          "TargetHeight TargetAngle), found " +
          std::to_string(f.size()) + "; row skipped");
      continue;
    }
    double v[6];
    bool ok = true;
    for (int i = 0; i < 6 && ok; ++i) {
      if (!ParseNumber(f[i + 1], &v[i])) {
        problem("column " + std::to_string(i + 2) + " is not a number ('" + f[i + 1] +
                "'); row skipped");
        ok = false;
      } else if (!std::isfinite(v[i])) {
        problem("column " + std::to_string(i + 2) + " is not finite ('" + f[i + 1] +
                "'); row skipped");
        ok = false;
      }
    }
    if (!ok) continue;
    if (v[0] != 0.0 && v[0] != 1.0) {
      problem("HasTarget must be 0 or 1, found '" + f[1] + "'; row skipped");
      continue;
    }
    if (!seen.insert(f[0]).second) {
      problem("duplicate row for " + f[0] + "; the first row is kept");
      continue;
    }
    FrameEntry e;
    e.name = f[0];
    e.line = lineno;
    if (v[0] == 0.0) {
      e.truth = Truth::kNegative;
    } else if (v[1] == -1.0 && v[2] == -1.0 && v[3] == -1.0 && v[4] == -1.0 && v[5] == -1.0) {
      e.truth = Truth::kUnannotated;
    } else if (!(v[3] > 0.0) || !(v[4] > 0.0)) {
      problem("HasTarget=1 needs a positive TargetWidth and TargetHeight, found " + f[4] + " and " +
              f[5] + "; row skipped");
      seen.erase(f[0]);
      continue;
    } else {
      e.truth = Truth::kPositive;
      e.ellipse = AnnotatedEllipse{v[1], v[2], v[3], v[4], v[5]}.Normalized();
    }
    rows.push_back(e);
  }
  return rows;
}

Status ReadAnnotations(const std::string& path, std::vector<FrameEntry>* rows,
                       std::vector<Problem>* problems) {
  std::ifstream in(path, std::ios::binary);
  if (!in) return Status::Error(path + ": cannot open annotation file for reading");
  std::ostringstream ss;
  ss << in.rdbuf();
  if (in.bad()) return Status::Error(path + ": read failed");
  *rows = ParseAnnotations(ss.str(), path, problems);
  return Status::Ok();
}

namespace {

// Lists image file names of a folder, naturally sorted.
Status ListImages(const std::string& dir, std::vector<std::string>* names) {
  names->clear();
  std::error_code ec;
  fs::directory_iterator it(dir, ec);
  if (ec) return Status::Error(dir + ": cannot read folder (" + ec.message() + ")");
  for (; it != fs::directory_iterator(); it.increment(ec)) {
    if (ec) return Status::Error(dir + ": cannot read folder (" + ec.message() + ")");
    std::error_code ec2;
    if (it->is_regular_file(ec2) && IsImageFile(it->path().string()))
      names->push_back(it->path().filename().string());
  }
  NaturalSort(names);
  return Status::Ok();
}

}  // namespace

Status LoadSequence(const std::string& dir, Sequence* out, std::vector<Problem>* problems,
                    const LoadOptions& options) {
  *out = Sequence();
  fs::path p(dir);
  out->dir = dir;
  out->name = p.filename().string();
  if (out->name.empty() || out->name == ".")
    out->name = fs::absolute(p).lexically_normal().parent_path().filename().string();
  std::vector<std::string> images;
  Status s = ListImages(dir, &images);
  if (!s.ok()) return s;
  const std::string gt = (p / kAnnotationFile).string();
  std::error_code ec;
  if (!options.annotations || !fs::exists(gt, ec)) {
    out->annotated = false;
    for (const auto& n : images) {
      FrameEntry e;
      e.name = n;
      e.path = (p / n).string();
      out->frames.push_back(e);
    }
    return Status::Ok();
  }
  out->annotated = true;
  std::vector<FrameEntry> rows;
  std::vector<Problem>& found = out->problems;
  s = ReadAnnotations(gt, &rows, &found);
  if (problems) problems->insert(problems->end(), found.begin(), found.end());
  if (!s.ok()) return s;
  const size_t first_new = found.size();
  std::unordered_set<std::string> on_disk(images.begin(), images.end());
  std::unordered_map<std::string, size_t> by_name;
  for (size_t i = 0; i < rows.size(); ++i) by_name[rows[i].name] = i;
  for (const FrameEntry& r : rows)
    if (!on_disk.count(r.name))
      found.push_back(
          {gt, r.line, "image " + r.name + " is listed but not found in " + dir + "; row skipped"});
  for (const auto& n : images) {
    auto it = by_name.find(n);
    if (it == by_name.end()) {
      found.push_back(
          {(p / n).string(), 0, "image has no row in " + gt + "; left out of the evaluation"});
      continue;
    }
    FrameEntry e = rows[it->second];
    e.path = (p / n).string();
    out->frames.push_back(e);
  }
  if (problems) problems->insert(problems->end(), found.begin() + first_new, found.end());
  return Status::Ok();
}

Status LoadDataset(const std::vector<std::string>& paths, Dataset* out,
                   const LoadOptions& options) {
  *out = Dataset();
  if (paths.empty()) return Status::Error("no input path given");
  for (const std::string& path : paths) {
    std::error_code ec;
    if (!fs::exists(path, ec)) return Status::Error(path + ": no such file or folder");
    if (!fs::is_directory(path, ec)) return Status::Error(path + ": not a folder");
    std::vector<std::string> images;
    Status s = ListImages(path, &images);
    if (!s.ok()) return s;
    const bool is_sequence = !images.empty() || (options.annotations &&
                                                 fs::exists(fs::path(path) / kAnnotationFile, ec));
    if (is_sequence) {
      Sequence seq;
      s = LoadSequence(path, &seq, &out->problems, options);
      if (!s.ok()) return s;
      out->sequences.push_back(std::move(seq));
      continue;
    }
    std::vector<std::string> subdirs;
    fs::directory_iterator it(path, ec);
    if (ec) return Status::Error(path + ": cannot read folder (" + ec.message() + ")");
    for (; it != fs::directory_iterator(); it.increment(ec)) {
      if (ec) return Status::Error(path + ": cannot read folder (" + ec.message() + ")");
      std::error_code ec2;
      if (it->is_directory(ec2)) subdirs.push_back(it->path().filename().string());
    }
    NaturalSort(&subdirs);
    size_t found = 0;
    for (const auto& sub : subdirs) {
      const std::string d = (fs::path(path) / sub).string();
      std::vector<std::string> sub_images;
      const Status ls = ListImages(d, &sub_images);
      if (!ls.ok()) {
        out->problems.push_back({d, 0, ls.message() + "; sequence skipped"});
        continue;
      }
      if (sub_images.empty()) continue;
      Sequence seq;
      s = LoadSequence(d, &seq, &out->problems, options);
      if (!s.ok()) {
        out->problems.push_back({d, 0, s.message() + "; sequence skipped"});
        continue;
      }
      out->sequences.push_back(std::move(seq));
      ++found;
    }
    if (found == 0)
      return Status::Error(path +
                           ": no images found (neither a sequence folder "
                           "nor a folder of sequence folders)");
  }
  return Status::Ok();
}

std::string DatasetDirFromEnv(const std::string& fallback) {
  const char* env = std::getenv("DECK_DATASET_DIR");
  return (env != nullptr && *env != '\0') ? std::string(env) : fallback;
}

}  // namespace deck
