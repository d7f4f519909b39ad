#include "pose_eval.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <sstream>

namespace deckbench {
namespace {

double Median(std::vector<double> v) {
  if (v.empty()) return NAN;
  std::sort(v.begin(), v.end());
  const size_t n = v.size();
  return n % 2 ? v[n / 2] : 0.5 * (v[n / 2 - 1] + v[n / 2]);
}

double AngleDeg(const deck::Vec3d& a, const deck::Vec3d& b) {
  const double na = std::sqrt(a[0] * a[0] + a[1] * a[1] + a[2] * a[2]);
  const double nb = std::sqrt(b[0] * b[0] + b[1] * b[1] + b[2] * b[2]);
  const double c = (a[0] * b[0] + a[1] * b[1] + a[2] * b[2]) / (na * nb);
  return std::acos(std::max(-1.0, std::min(1.0, c))) * 180.0 / 3.14159265358979323846;
}

struct Stats {
  int frames = 0, cross_tested = 0, cross_right = 0, distinct = 0, distinct_right = 0;
  int by[4] = {0, 0, 0, 0};
  double ctr_px = NAN, pos_rel = NAN, pos_m = NAN, normal_deg = NAN, normal_p90 = NAN;
};

Stats Compute(const std::vector<PoseError>& all, double lo, double hi) {
  Stats s;
  std::vector<double> ctr, rel, pos, nrm;
  for (const PoseError& e : all) {
    if (e.range_m < lo || e.range_m > hi) continue;
    ++s.frames;
    ++s.by[static_cast<int>(e.resolved_by)];
    ctr.push_back(e.undistorted_center_px);
    rel.push_back(e.position_m / e.range_m);
    pos.push_back(e.position_m);
    nrm.push_back(e.normal_deg);
    // Right: the chosen solution is the one nearer the truth.
    const bool right = e.normal_deg <= e.other_normal_deg;
    if (e.cross_tested) {
      ++s.cross_tested;
      s.cross_right += right ? 1 : 0;
    }
    if (e.resolved_by != deck::PoseAmbiguity::kUnique) {
      ++s.distinct;
      s.distinct_right += right ? 1 : 0;
    }
  }
  s.ctr_px = Median(ctr);
  s.pos_rel = Median(rel);
  s.pos_m = Median(pos);
  s.normal_deg = Median(nrm);
  if (!nrm.empty()) {
    std::sort(nrm.begin(), nrm.end());
    s.normal_p90 = nrm[static_cast<size_t>(0.9 * (nrm.size() - 1))];
  }
  return s;
}

}  // namespace

std::map<std::string, PoseTruth> LoadPoseTruth(const std::string& dir,
                                               std::vector<std::string>* problems) {
  std::map<std::string, PoseTruth> out;
  const std::string path = (std::filesystem::path(dir) / "deck_pose.txt").string();
  std::ifstream f(path);
  if (!f) return out;
  std::string line;
  int ln = 0;
  while (std::getline(f, line)) {
    ++ln;
    if (ln == 1 || line.empty()) continue;  // header
    std::istringstream is(line);
    std::string name;
    int has = 0;
    PoseTruth t;
    double v[11];
    if (!(is >> name >> has)) {
      problems->push_back(path + ":" + std::to_string(ln) + ": unreadable row");
      continue;
    }
    bool ok = true;
    for (double& x : v) ok = ok && static_cast<bool>(is >> x);
    if (!ok) {
      problems->push_back(path + ":" + std::to_string(ln) + ": expected 13 columns");
      continue;
    }
    t.valid = has == 1 && v[2] > 0;
    t.undistorted = {v[0], v[1], v[2], v[3], v[4]};
    t.p_m = {v[5], v[6], v[7]};
    t.n = {v[8], v[9], v[10]};
    out[name] = t;
  }
  return out;
}

PoseError ScorePose(const deck::DeckPose& pose, const deck::Ellipse& undistorted,
                    const PoseTruth& t) {
  PoseError e;
  const deck::Ellipse tu = deck::FromAnnotation(t.undistorted);
  e.undistorted_center_px = std::hypot(undistorted.cx - tu.cx, undistorted.cy - tu.cy);
  const auto& p = pose.p_cam_deck_m;
  e.position_m =
      std::sqrt((p[0] - t.p_m[0]) * (p[0] - t.p_m[0]) + (p[1] - t.p_m[1]) * (p[1] - t.p_m[1]) +
                (p[2] - t.p_m[2]) * (p[2] - t.p_m[2]));
  e.range_m = std::sqrt(t.p_m[0] * t.p_m[0] + t.p_m[1] * t.p_m[1] + t.p_m[2] * t.p_m[2]);
  e.normal_deg = AngleDeg(pose.n_cam_deck, t.n);
  e.other_normal_deg = AngleDeg(pose.other.n_cam, t.n);
  e.resolved_by = pose.resolved_by;
  e.cross_tested = pose.cross_asymmetry >= 0 && pose.cross_asymmetry_other >= 0;
  return e;
}

void PoseSummary::Print(FILE* out, double lo, double hi) const {
  const Stats s = Compute(errors, lo, hi);
  std::fprintf(
      out,
      "\npose (true positives with exact truth, range %.1f-%.1f m): %d frames\n"
      "  undistorted centre error median %.3f px; position error median %.3f m = %.2f%% of the "
      "range; normal error median %.2f deg (p90 %.2f)\n"
      "  ambiguity: %d unique, %d cross, %d gravity, %d unresolved; right (the chosen solution "
      "is the one nearer the truth) on %d/%d frames with the cross in view (%.2f%%), %d/%d with "
      "two distinct solutions\n",
      lo, hi, s.frames, s.ctr_px, s.pos_m, 100 * s.pos_rel, s.normal_deg, s.normal_p90, s.by[0],
      s.by[1], s.by[2], s.by[3], s.cross_right, s.cross_tested,
      s.cross_tested ? 100.0 * s.cross_right / s.cross_tested : NAN, s.distinct_right, s.distinct);
}

nlohmann::json PoseSummary::ToJson(double lo, double hi) const {
  const Stats s = Compute(errors, lo, hi);
  auto num = [](double v) { return std::isfinite(v) ? nlohmann::json(v) : nlohmann::json(); };
  return {
      {"range_m", {lo, hi}},
      {"frames", s.frames},
      {"undistorted_center_error_px_median", num(s.ctr_px)},
      {"position_error_m_median", num(s.pos_m)},
      {"position_error_fraction_of_range_median", num(s.pos_rel)},
      {"normal_error_deg_median", num(s.normal_deg)},
      {"normal_error_deg_p90", num(s.normal_p90)},
      {"resolved_by",
       {{"unique", s.by[0]}, {"cross", s.by[1]}, {"gravity", s.by[2]}, {"unresolved", s.by[3]}}},
      {"cross_in_view", s.cross_tested},
      {"right_with_cross_in_view", s.cross_right},
      {"distinct", s.distinct},
      {"right_distinct", s.distinct_right}};
}

}  // namespace deckbench
