// deckbench sim: closed-loop truck-pass simulation (Monte Carlo over seeds), plots, video.
#include <spawn.h>
#include <sys/resource.h>
#include <sys/wait.h>
#include <unistd.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdio>
#include <memory>
#include <mutex>
#include <sstream>
#include <string>
#include <vector>

#include <CLI/CLI.hpp>
#include <nlohmann/json.hpp>
#include <opencv2/core.hpp>
#include <opencv2/imgcodecs.hpp>
#include <opencv2/imgproc.hpp>
#include <opencv2/videoio.hpp>

#include "commands.hpp"
#include "common.hpp"
#include "deck/io/calibration.hpp"
#include "deck/servo/ibvs.hpp"
#include "deck/sim/truck_pass.hpp"
#ifdef DECK_HAVE_MAVLINK
#include "deck/sim/mavlink_loop.hpp"
#endif

namespace deckbench {
namespace {

struct SimOptions {
  double speed_kmh = 15.0;
  int runs = 20;
  std::uint64_t seed = 1;
  int jobs = 1;
  std::string json, video, plot, features = "points", frames_dir, trace;
  std::vector<double> sweep;
  bool compare_features = false;
  double curvature = 0.0;
  bool no_tracker = false;
  bool measured_delay = false;
  bool no_randomize = false;
  bool apriltag = false;
  // Lens (issue 16): a calibration file rendered through; the pipeline is given it unless
  // --camera-uncalibrated.
  std::string camera;
  bool camera_uncalibrated = false;
  deck::CameraModel camera_model;  // loaded from `camera` by RunSim
  double min_landed_rate = -1.0;
  int plot_runs = 12;
  bool plot_opencv = false;
  double lambda = -1.0, landing_pitch_deg = 1e9, touchdown_height_m = -1.0;
  bool gimbal_track_always = false;
  std::string trigger = "auto";
  std::string catch_up_switch;
  double catch_up_accel = -1.0, catch_up_extra = -1.0;
  // Simulator realism (issue 14): vehicle, wind, truck events, sensors.
  std::string vehicle;  // "" = the default (quadrotor; kinematic with --legacy)
  bool legacy = false;
  double wind_mps = 0.0, wind_from_deg = std::nan("");
  std::string turbulence = "off", gimbal = "pitch";
  bool gusts = false, truck_events = false, no_ground_effect = false, no_gear_check = false;
  double gear_limit_mps = 1.0, frame_drop = -1.0;
  std::vector<double> camera_latency_ms;
  // Controller (issue 15): the paper's pipeline or ours (estimator + guidance + mission).
  std::string controller = "paper";
  bool compare_controllers = false;
  // Through MAVLink (issue 17): the companion and the autopilot emulator in lockstep.
  bool mavlink = false, compare_mavlink = false;
  std::string mavlink_autopilot = "px4";
  double mavlink_latency_ms = 1.0;
  // The companion as its own process on loopback UDP (deck_companion --lockstep).
  bool mavlink_udp = false, companion_verbose = false;
  std::string companion, companion_args;
  double companion_timeout_s = 5.0;
  double max_landed_diff_pts = -1.0, max_error_median_diff_m = -1.0;
};

const char* TurbulenceName(deck::sim::Turbulence t) { return deck::sim::ToString(t); }

nlohmann::json QuantilesJson(const deck::sim::Quantiles& q) {
  return {{"n", q.n}, {"median", q.median}, {"p95", q.p95}, {"mean", q.mean}, {"max", q.max}};
}

nlohmann::json SummaryJson(const deck::sim::MonteCarloSummary& s) {
  nlohmann::json by_outcome = {
      {"landed", s.landed}, {"aborted", s.aborted}, {"missed", s.missed}, {"timeout", s.timeout}};
  nlohmann::json by_detail = nlohmann::json::object();
  for (const auto& kv : s.by_detail) by_detail[kv.first] = kv.second;
  by_outcome["hard"] = s.hard;
  return {{"runs", s.runs},
          {"landed_rate", s.landed_rate},
          {"on_deck_rate", s.on_deck_rate},
          {"contact_v_vertical_m_s", QuantilesJson(s.contact_v_vertical_m_s)},
          {"time_to_land_s", QuantilesJson(s.time_to_land_s)},
          {"touchdown_error_m", QuantilesJson(s.touchdown_error_m)},
          {"v_rel_horizontal_m_s", QuantilesJson(s.v_rel_horizontal_m_s)},
          {"v_rel_vertical_m_s", QuantilesJson(s.v_rel_vertical_m_s)},
          {"detection_rate", QuantilesJson(s.detection_rate)},
          {"by_outcome", by_outcome},
          {"by_detail", by_detail}};
}

nlohmann::json RunJson(const deck::sim::RunResult& r);

// The pipeline's own report of a run (deckbench sim --mavlink: the link's figures).
void AddPipelineReport(const deck::sim::RunResult& r, nlohmann::json* j) {
  if (r.pipeline_report.empty()) return;
  nlohmann::json f = nlohmann::json::object();
  for (const auto& kv : r.pipeline_report.figures) f[kv.first] = kv.second;
  (*j)["pipeline_report"] = {{"figures", f}, {"note", r.pipeline_report.note}};
}

nlohmann::json RunJsonBase(const deck::sim::RunResult& r) {
  nlohmann::json events = nlohmann::json::array();
  for (const deck::sim::TruckEvent& e : r.truck_events) {
    nlohmann::json je = {{"kind", deck::sim::ToString(e.kind)}, {"t_start_s", e.t_start_s}};
    if (e.kind == deck::sim::TruckEventKind::kLaneChange) {
      je["lateral_m"] = e.lateral_m;
      je["duration_s"] = e.duration_s;
    } else {
      je["accel_m_s2"] = e.accel_m_s2;
      je["speed_change_m_s"] = e.speed_change_m_s;
      je["hold_s"] = e.hold_s;
    }
    events.push_back(je);
  }
  constexpr double kDeg = 180.0 / M_PI;
  return {{"seed", r.seed},
          {"vehicle", r.vehicle},
          {"pipeline", r.pipeline},
          {"wind",
           {{"speed_m_s", r.wind_speed_m_s},
            {"from_deg", r.wind_from_deg},
            {"turbulence", TurbulenceName(r.turbulence)},
            {"gusts", r.gusts}}},
          {"truck_events", events},
          {"contact",
           {{"v_vertical_m_s", r.v_rel_vertical_m_s},
            {"v_horizontal_m_s", r.v_rel_horizontal_m_s},
            {"roll_deg", r.contact_roll_rad * kDeg},
            {"pitch_deg", r.contact_pitch_rad * kDeg},
            {"tilt_deg", r.contact_tilt_rad * kDeg}}},
          {"camera_latency_s", r.camera_latency_s},
          {"frames_dropped", r.frames_dropped},
          {"outcome", deck::sim::ToString(r.outcome)},
          {"detail", r.detail},
          {"trigger", r.trigger == deck::TriggerSource::kLaser    ? "laser"
                      : r.trigger == deck::TriggerSource::kVision ? "vision"
                                                                  : "none"},
          {"t_trigger_s", r.t_trigger_s},
          {"t_first_detection_s", r.t_first_detection_s},
          {"t_end_s", r.t_end_s},
          {"time_to_land_s", r.time_to_land_s},
          {"touchdown_dx_m", r.touchdown_dx_m},
          {"touchdown_dy_m", r.touchdown_dy_m},
          {"touchdown_error_m", r.touchdown_error_m},
          {"v_rel_horizontal_m_s", r.v_rel_horizontal_m_s},
          {"v_rel_vertical_m_s", r.v_rel_vertical_m_s},
          {"frames", r.frames},
          {"frames_skipped", r.frames_skipped},
          {"detection_rate", r.detection_rate},
          {"truck_speed_mean_m_s", r.truck_speed_mean_m_s},
          {"mean_pipeline_ms", r.mean_pipeline_ms}};
}

nlohmann::json RunJson(const deck::sim::RunResult& r) {
  nlohmann::json j = RunJsonBase(r);
  AddPipelineReport(r, &j);
  return j;
}

void PrintSummary(const char* label, const deck::sim::MonteCarloSummary& s) {
  std::printf(
      "%-22s runs %4d  landed %5.1f%%  time-to-land med %5.2f s p95 %5.2f s  "
      "error med %5.3f m p95 %5.3f m  det %5.1f%%\n",
      label, s.runs, 100.0 * s.landed_rate, s.time_to_land_s.median, s.time_to_land_s.p95,
      s.touchdown_error_m.median, s.touchdown_error_m.p95, 100.0 * s.detection_rate.median);
  std::printf(
      "%26s on deck %5.1f%% (hard %d)  touchdown v_rel horiz med %4.2f m/s, "
      "vert med %4.2f p95 %4.2f m/s\n",
      "", 100.0 * s.on_deck_rate, s.hard, s.v_rel_horizontal_m_s.median,
      s.contact_v_vertical_m_s.median, s.contact_v_vertical_m_s.p95);
  for (const auto& kv : s.by_detail)
    std::printf("%26s %-28s %d\n", "", kv.first.c_str(), kv.second);
}

// CPU time of the process (all threads), s.
double ProcessCpuSeconds() {
  struct rusage u {};
  getrusage(RUSAGE_SELF, &u);
  return u.ru_utime.tv_sec + 1e-6 * u.ru_utime.tv_usec + u.ru_stime.tv_sec +
         1e-6 * u.ru_stime.tv_usec;
}
double g_cpu_s_per_run = 0.0;  // of the last RunSet (single-threaded CLI code only)

#ifdef DECK_HAVE_MAVLINK
deck::sim::MavlinkLoopParams MavlinkParams(const SimOptions& o) {
  deck::sim::MavlinkLoopParams m;
  m.ardupilot = o.mavlink_autopilot == "ardupilot";
  m.link_latency_s = 1e-3 * o.mavlink_latency_ms;
  if (o.mavlink_udp) {
    m.companion_executable = o.companion;
    std::istringstream args(o.companion_args);
    for (std::string a; args >> a;) m.companion_args.push_back(a);
    m.companion_timeout_s = o.companion_timeout_s;
    m.companion_verbose = o.companion_verbose;
  }
  return m;
}
#endif

// deck_companion next to this deckbench (the build tree and an install keep them together).
std::string DefaultCompanion() {
  char buf[4096];
  const ssize_t n = ::readlink("/proc/self/exe", buf, sizeof(buf) - 1);
  if (n <= 0) return "deck_companion";
  std::string self(buf, static_cast<size_t>(n));
  const size_t slash = self.rfind('/');
  return (slash == std::string::npos ? std::string(".") : self.substr(0, slash)) +
         "/deck_companion";
}

// A companion process that failed (--mavlink-udp): the first failure, and how many runs.
bool ReportCompanionErrors(const std::vector<deck::sim::RunResult>& results) {
  int failed = 0;
  std::string first;
  for (const auto& r : results)
    for (const auto& kv : r.pipeline_report.figures)
      if (kv.first == "companion_error" && kv.second > 0) {
        if (failed++ == 0) first = "seed " + std::to_string(r.seed) + ": " + r.pipeline_report.note;
      }
  if (failed == 0) return false;
  std::fprintf(stderr, "deckbench sim: --mavlink-udp: %d of %zu runs failed; %s\n", failed,
               results.size(), first.c_str());
  return true;
}

// The link's figures over the runs of a --mavlink set (frame -> set-point at the vehicle).
nlohmann::json MavlinkJson(const std::vector<deck::sim::RunResult>& results) {
  std::vector<double> total, added, added_max, wall_frame, wall_frame_max, wall_tick;
  int holds = 0;
  double rx_errors = 0, guarded = 0;
  for (const auto& r : results) {
    for (const auto& kv : r.pipeline_report.figures) {
      if (kv.first == "frame_to_vehicle_mean_ms") total.push_back(kv.second);
      if (kv.first == "added_mean_ms") added.push_back(kv.second);
      if (kv.first == "added_max_ms") added_max.push_back(kv.second);
      if (kv.first == "companion_hold") holds += kv.second > 0 ? 1 : 0;
      if (kv.first == "rx_errors") rx_errors += kv.second;
      if (kv.first == "guarded") guarded += kv.second;
      if (kv.first == "process_frame_wall_mean_ms") wall_frame.push_back(kv.second);
      if (kv.first == "process_frame_wall_max_ms") wall_frame_max.push_back(kv.second);
      if (kv.first == "process_tick_wall_mean_ms") wall_tick.push_back(kv.second);
    }
  }
  const auto t = deck::sim::ComputeQuantiles(total), a = deck::sim::ComputeQuantiles(added),
             am = deck::sim::ComputeQuantiles(added_max);
  std::printf(
      "%26s MAVLink: frame -> set-point at the vehicle, run means: med %.1f ms; added by the "
      "link: med %.1f ms, worst %.1f ms; companion holds %d; rx errors %.0f; guarded %.0f\n",
      "", t.median, a.median, am.max, holds, rx_errors, guarded);
  nlohmann::json j = {{"frame_to_vehicle_mean_ms", QuantilesJson(t)},
                      {"added_mean_ms", QuantilesJson(a)},
                      {"added_max_ms", QuantilesJson(am)},
                      {"companion_holds", holds},
                      {"rx_errors", rx_errors},
                      {"guarded", guarded}};
  if (!wall_frame.empty()) {
    // --mavlink-udp: the real cost of the process boundary, wall clock (machine-dependent).
    const auto wf = deck::sim::ComputeQuantiles(wall_frame),
               wfm = deck::sim::ComputeQuantiles(wall_frame_max),
               wt = deck::sim::ComputeQuantiles(wall_tick);
    std::printf(
        "%26s companion process, wall clock: frame -> its release and set-points back, run "
        "means: med %.2f ms (worst frame %.1f ms); tick round trip med %.3f ms\n",
        "", wf.median, wfm.max, wt.median);
    j["process_frame_wall_mean_ms"] = QuantilesJson(wf);
    j["process_frame_wall_max_ms"] = QuantilesJson(wfm);
    j["process_tick_wall_mean_ms"] = QuantilesJson(wt);
  }
  return j;
}

deck::sim::MonteCarloSummary RunSet(const deck::sim::ScenarioParams& p, const SimOptions& o,
                                    const std::string& label,
                                    std::vector<deck::sim::RunResult>* results,
                                    bool mavlink = false) {
  const double cpu0 = ProcessCpuSeconds();
  Progress progress(label, static_cast<size_t>(o.runs));
  std::mutex mu;
  deck::sim::RunPlugins plugins;
#ifdef DECK_HAVE_MAVLINK
  if (mavlink) {
    std::string why;
    if (!deck::sim::MakeMavlinkPlugins(p, MavlinkParams(o), &plugins, &why))
      std::fprintf(stderr, "deckbench sim: --mavlink: %s\n", why.c_str());  // checked before
  }
#else
  (void)mavlink;
#endif
  *results = deck::sim::RunMonteCarlo(
      p, o.seed, o.runs, o.jobs,
      [&](int done) {
        std::lock_guard<std::mutex> lock(mu);
        progress.Step(static_cast<size_t>(done));
      },
      &plugins);
  progress.Finish();
  g_cpu_s_per_run = (ProcessCpuSeconds() - cpu0) / std::max(1, o.runs);
  std::printf("%s: %.2f s CPU per run\n", label.c_str(), g_cpu_s_per_run);
  return deck::sim::Summarize(*results);
}

// The first runs again, with their physics samples: what the plots draw.
struct Trace {
  std::vector<deck::sim::TraceSample> s;
  deck::sim::RunResult r;
};

std::vector<Trace> CollectTraces(const deck::sim::ScenarioParams& p, const SimOptions& o) {
  std::vector<Trace> traces(static_cast<size_t>(std::min(o.plot_runs, o.runs)));
  for (size_t i = 0; i < traces.size(); ++i) {
    deck::sim::RunObserver obs;
    obs.sample_every = 6;
    obs.on_sample = [&traces, i](const deck::sim::TraceSample& s) { traces[i].s.push_back(s); };
    traces[i].r = deck::sim::RunTruckPass(p, o.seed + i, &obs);
  }
  return traces;
}

// The traces as JSON for `deck plot` (python/deck/cli/plot.py): per run its samples (world
// frame: x along the road, y right, z down, m), mission state changes, trigger and touchdown;
// and the truck's size, to draw its body around the deck.
nlohmann::json TracesJson(const deck::sim::ScenarioParams& p, const std::vector<Trace>& traces) {
  nlohmann::json runs = nlohmann::json::array();
  for (const Trace& tr : traces) {
    nlohmann::json t = RunJson(tr.r);
    nlohmann::json time = nlohmann::json::array(), uav = nlohmann::json::array(),
                   deck_w = nlohmann::json::array(), phases = nlohmann::json::array();
    for (size_t k = 0; k < tr.s.size(); ++k) {
      const deck::sim::TraceSample& x = tr.s[k];
      time.push_back(x.t_s);
      uav.push_back({x.uav_w[0], x.uav_w[1], x.uav_w[2]});
      deck_w.push_back({x.deck_w[0], x.deck_w[1], x.deck_w[2]});
      if (k == 0 || x.state != tr.s[k - 1].state)
        phases.push_back({{"t_s", x.t_s}, {"state", deck::ToString(x.state)}});
    }
    t["samples"] = {{"t_s", time}, {"uav_w", uav}, {"deck_w", deck_w}};
    t["phases"] = phases;
    runs.push_back(t);
  }
  return {{"frame", "world: x along the road, y right, z down (NED-like), m"},
          {"truck",
           {{"length_m", p.truck.length_m},
            {"width_m", p.truck.width_m},
            {"height_m", p.truck.height_m},
            {"deck_from_front_m", p.truck.deck_from_front_m}}},
          {"runs", runs}};
}

// `deck plot` (matplotlib, in the Python package) when it is installed: 0 when it drew the
// plot, -1 when it is not there (the caller falls back to the quick OpenCV plot).
int PlotWithPython(const std::string& json_path, const std::string& out) {
  const char* argv[] = {"deck", "plot", json_path.c_str(), "-o", out.c_str(), nullptr};
  pid_t pid = 0;
  if (posix_spawnp(&pid, "deck", nullptr, nullptr, const_cast<char* const*>(argv), environ) != 0)
    return -1;
  int status = 0;
  if (waitpid(pid, &status, 0) < 0) return -1;
  if (WIFEXITED(status) && WEXITSTATUS(status) == 0) return 0;
  return WIFEXITED(status) && WEXITSTATUS(status) == 127 ? -1 : 1;
}

// The quick plot without Python: top view (UAV and deck paths, the truck at the trigger and at
// touchdown, the trigger and touchdown points) and height versus time with the mission phases.
bool WritePlotOpenCv(const deck::sim::ScenarioParams& p, const SimOptions& o,
                     const std::vector<Trace>& traces, std::string* error) {
  double x0 = 1e9, x1 = -1e9, y0 = -2.0, y1 = 2.0, t1 = 1.0, zmax = 1.0;
  for (const Trace& tr : traces)
    for (const auto& s : tr.s) {
      x0 = std::min({x0, s.uav_w[0], s.deck_w[0]});
      x1 = std::max({x1, s.uav_w[0], s.deck_w[0]});
      y0 = std::min({y0, s.uav_w[1] - 0.5, s.deck_w[1] - 0.5});
      y1 = std::max({y1, s.uav_w[1] + 0.5, s.deck_w[1] + 0.5});
      t1 = std::max(t1, s.t_s);
      zmax = std::max(zmax, -s.uav_w[2]);
    }
  x0 = std::max(x0, -15.0);               // the truck's approach is not interesting
  x1 += p.truck.deck_from_front_m + 0.5;  // the truck's body around the deck at touchdown
  const int Wd = 1000, Ht = 340, Ha = 340, m = 50, title_h = 30;
  cv::Mat img(title_h + Ht + Ha, Wd, CV_8UC3, cv::Scalar(255, 255, 255));
  cv::Mat whole = img;
  img = whole(cv::Rect(0, title_h, Wd, Ht + Ha));
  auto color_of = [](deck::sim::Outcome oc) {
    switch (oc) {
      case deck::sim::Outcome::kLanded:
        return cv::Scalar(0, 150, 0);
      case deck::sim::Outcome::kAborted:
        return cv::Scalar(0, 0, 220);
      default:
        return cv::Scalar(200, 0, 200);
    }
  };
  const double sx = (Wd - 2 * m) / std::max(1e-3, x1 - x0);
  const double sy = std::min(sx, (Ht - 2 * m) / std::max(1e-3, y1 - y0));
  auto top = [&](double x, double y) {
    return cv::Point(cvRound(m + (x - x0) * sx), cvRound(Ht / 2 + (y - 0.5 * (y0 + y1)) * sy));
  };
  const double st = (Wd - 2 * m) / t1, sz = (Ha - 2 * m) / (zmax + 0.5);
  auto alt = [&](double t, double z_up) {
    return cv::Point(cvRound(m + t * st), cvRound(Ht + Ha - m - z_up * sz));
  };
  // Axes.
  cv::putText(img, "top view: x along the road (m, right), y across it (m, down)", {m, 25},
              cv::FONT_HERSHEY_SIMPLEX, 0.5, cv::Scalar(0, 0, 0), 1, cv::LINE_AA);
  cv::putText(img, "height above the road (m) vs time (s); grey: deck; ticks: mission phases",
              {m, Ht + 25}, cv::FONT_HERSHEY_SIMPLEX, 0.5, cv::Scalar(0, 0, 0), 1, cv::LINE_AA);
  cv::line(img, alt(0, 0), alt(t1, 0), cv::Scalar(0, 0, 0));
  cv::line(img, alt(0, 0), alt(0, zmax + 0.4), cv::Scalar(0, 0, 0));
  for (int k = 0; k <= static_cast<int>(t1); k += 2) {
    cv::putText(img, std::to_string(k), alt(k, 0) + cv::Point(-4, 16), cv::FONT_HERSHEY_PLAIN, 0.9,
                cv::Scalar(0, 0, 0));
  }
  for (int k = 0; k <= static_cast<int>(zmax); ++k)
    cv::putText(img, std::to_string(k), alt(0, k) + cv::Point(-18, 4), cv::FONT_HERSHEY_PLAIN, 0.9,
                cv::Scalar(0, 0, 0));
  for (int x = static_cast<int>(std::ceil(x0 / 5) * 5); x <= x1; x += 5) {
    cv::line(img, top(x, y0), top(x, y1), cv::Scalar(230, 230, 230));
    cv::putText(img, std::to_string(x), top(x, y1) + cv::Point(-6, 14), cv::FONT_HERSHEY_PLAIN, 0.9,
                cv::Scalar(0, 0, 0));
  }
  for (const Trace& tr : traces) {
    const cv::Scalar c = color_of(tr.r.outcome);
    for (size_t k = 1; k < tr.s.size(); ++k) {
      const auto& a = tr.s[k - 1];
      const auto& b = tr.s[k];
      if (b.deck_w[0] >= x0)
        cv::line(img, top(a.deck_w[0], a.deck_w[1]), top(b.deck_w[0], b.deck_w[1]),
                 cv::Scalar(170, 170, 170), 1, cv::LINE_AA);
      if (b.uav_w[0] >= x0)
        cv::line(img, top(a.uav_w[0], a.uav_w[1]), top(b.uav_w[0], b.uav_w[1]), c, 1, cv::LINE_AA);
      cv::line(img, alt(a.t_s, -a.deck_w[2]), alt(b.t_s, -b.deck_w[2]), cv::Scalar(170, 170, 170));
      cv::line(img, alt(a.t_s, -a.uav_w[2]), alt(b.t_s, -b.uav_w[2]), c, 1, cv::LINE_AA);
    }
  }
  // Markers: trigger (triangle), touchdown (cross), mission phase changes (ticks with the
  // state's initial on the height plot), the truck's body at touchdown (grey rectangle).
  const double L = p.truck.length_m, W = p.truck.width_m, ahead = p.truck.deck_from_front_m;
  std::vector<double> vh, vv;
  for (const Trace& tr : traces) {
    const cv::Scalar c = color_of(tr.r.outcome);
    for (size_t k = 0; k < tr.s.size(); ++k) {
      const auto& a = tr.s[k];
      if (k > 0 && a.state != tr.s[k - 1].state) {
        const cv::Point q = alt(a.t_s, -a.uav_w[2]);
        cv::line(img, q + cv::Point(0, -6), q + cv::Point(0, 6), cv::Scalar(0, 0, 0), 1);
        cv::putText(img, std::string(1, deck::ToString(a.state)[0]), q + cv::Point(-3, -9),
                    cv::FONT_HERSHEY_PLAIN, 0.8, cv::Scalar(0, 0, 0));
      }
    }
    auto at = [&tr](double t) {
      const deck::sim::TraceSample* best = tr.s.empty() ? nullptr : &tr.s[0];
      for (const auto& x : tr.s)
        if (std::abs(x.t_s - t) < std::abs(best->t_s - t)) best = &x;
      return best;
    };
    if (tr.r.t_trigger_s >= 0) {
      if (const auto* x = at(tr.r.t_trigger_s); x && x->uav_w[0] >= x0)
        cv::drawMarker(img, top(x->uav_w[0], x->uav_w[1]), c, cv::MARKER_TRIANGLE_UP, 10, 2);
    }
    if (tr.r.outcome == deck::sim::Outcome::kLanded || tr.r.touchdown_error_m >= 0) {
      if (const auto* x = at(tr.r.t_end_s)) {
        cv::drawMarker(img, top(x->uav_w[0], x->uav_w[1]), c, cv::MARKER_TILTED_CROSS, 10, 2);
        cv::drawMarker(img, alt(x->t_s, -x->uav_w[2]), c, cv::MARKER_TILTED_CROSS, 10, 2);
        // The truck's body, from the deck centre and the heading of the deck's path.
        const auto* y = at(tr.r.t_end_s - 0.3);
        double hx = x->deck_w[0] - y->deck_w[0], hy = x->deck_w[1] - y->deck_w[1];
        const double n = std::hypot(hx, hy);
        if (n > 1e-6) {
          hx /= n;
          hy /= n;
          const double fx = x->deck_w[0] + ahead * hx, fy = x->deck_w[1] + ahead * hy;
          std::vector<cv::Point> body;
          for (const auto& [u, v] :
               {std::pair<double, double>{0, -W / 2}, {0, W / 2}, {-L, W / 2}, {-L, -W / 2}})
            body.push_back(top(fx + u * hx - v * hy, fy + u * hy + v * hx));
          cv::polylines(img, body, true, cv::Scalar(160, 160, 160), 1, cv::LINE_AA);
        }
      }
      vh.push_back(tr.r.v_rel_horizontal_m_s);
      vv.push_back(tr.r.v_rel_vertical_m_s);
    }
  }
  cv::putText(img,
              "green landed, red aborted, magenta missed/timeout; triangle trigger, x touchdown",
              {m, 45}, cv::FONT_HERSHEY_SIMPLEX, 0.45, cv::Scalar(0, 0, 0), 1, cv::LINE_AA);
  const deck::sim::Quantiles qh = deck::sim::ComputeQuantiles(vh),
                             qv = deck::sim::ComputeQuantiles(vv);
  char title[200];
  std::snprintf(title, sizeof(title),
                "%.0f km/h, seeds %llu-%llu: touchdown speed rel. to the deck, median horizontal "
                "%.2f m/s, vertical %.2f m/s (%d touchdowns)",
                p.truck.speed_kmh, static_cast<unsigned long long>(o.seed),
                static_cast<unsigned long long>(o.seed + traces.size() - 1), qh.median, qv.median,
                qh.n);
  cv::putText(whole, title, {10, 20}, cv::FONT_HERSHEY_SIMPLEX, 0.5, cv::Scalar(0, 0, 0), 1,
              cv::LINE_AA);
  img = whole;
  if (!cv::imwrite(o.plot, img)) {
    *error = "cannot write the plot " + o.plot;
    return false;
  }
  return true;
}

bool WriteVideo(const deck::sim::ScenarioParams& p, const SimOptions& o, std::string* error) {
  const cv::Size size(p.camera.K.width, p.camera.K.height);
  cv::VideoWriter writer(o.video, cv::VideoWriter::fourcc('M', 'J', 'P', 'G'), p.camera.fps, size,
                         true);
  if (!writer.isOpened()) {
    *error = "cannot open the video " + o.video;
    return false;
  }
  if (!o.frames_dir.empty() && !MakeDirs(o.frames_dir, error)) return false;
  cv::Mat bgr;
  int frame_no = 0;
  int frames_not_written = 0;
  // s*: the features at the landing pose, constant (the sim sets its IBVS up the same way,
  // truck_pass.cpp).
  deck::IbvsParams ibp = p.pipeline.ibvs;
  ibp.deck_radius_m = p.deck.ring_outer_radius_m;
  ibp.t_body_cam_m = p.gimbal.t_body_cam_m;
  std::string why;
  const std::unique_ptr<deck::Ibvs> ibvs = deck::Ibvs::Create(ibp, p.camera.K, &why);
  const bool five_points = ibp.features == deck::IbvsFeatures::kFivePoints;
  FILE* trace = o.trace.empty() ? nullptr : std::fopen(o.trace.c_str(), "w");
  if (!o.trace.empty() && trace == nullptr) {
    *error = o.trace + ": cannot open for writing";
    return false;
  }
  // Units and signs in the column names (docs/sim.md, "Trace CSV"): d*_m the UAV's body
  // origin in the deck frame (x forward along the truck, y right, z down: dz_m < 0 above the
  // deck); vr*_m_s the UAV minus the truck velocity in the world frame (z down: vrz_m_s > 0
  // descends); the command in the levelled body frame (FRD).
  if (trace)
    std::fprintf(trace,
                 "t_s,state,track,servo_ok,dx_m,dy_m,dz_m,vrx_m_s,vry_m_s,vrz_m_s,pitch_deg,"
                 "cmd_vx_m_s,cmd_vy_m_s,cmd_vz_m_s\n");
  deck::sim::RunObserver obs;
  obs.on_frame = [&](const deck::sim::FrameRecord& f) {
    cv::cvtColor(*f.image, bgr, cv::COLOR_GRAY2BGR);
    // The image features: s (yellow, from the tracked ellipse) beside s* (cyan, the landing
    // pose), joined point to point: the error the servo drives to zero.
    const cv::Scalar s_color(0, 230, 255), s_star_color(255, 255, 0);
    auto five = [](const deck::Ellipse& e) {
      const deck::Box b = deck::BoundingBox(e);
      return std::array<cv::Point, 5>{
          cv::Point(cvRound(e.cx), cvRound(e.cy)), cv::Point(cvRound(b.x0), cvRound(b.y0)),
          cv::Point(cvRound(b.x1), cvRound(b.y0)), cv::Point(cvRound(b.x1), cvRound(b.y1)),
          cv::Point(cvRound(b.x0), cvRound(b.y1))};
    };
    if (f.track.status != deck::TrackStatus::kLost) {
      DrawEllipse(&bgr, f.track.ellipse,
                  f.track.status == deck::TrackStatus::kDetected ? kDetectionColor : kTrackColor,
                  2);
    }
    // s* is virtual (at the landing pose the deck overflows the image): an inset shows the
    // image plane around both, the frame's rectangle in grey.
    if (ibvs) {
      const deck::Ellipse& d = ibvs->DesiredEllipse();
      const deck::Box bd = deck::BoundingBox(d);
      double x0 = std::min(0.0, bd.x0), y0 = std::min(0.0, bd.y0);
      double x1 = std::max<double>(size.width, bd.x1), y1 = std::max<double>(size.height, bd.y1);
      const bool tracked = f.track.status != deck::TrackStatus::kLost && f.track.ellipse.IsValid();
      if (tracked) {
        const deck::Box bs = deck::BoundingBox(f.track.ellipse);
        x0 = std::min(x0, bs.x0);
        y0 = std::min(y0, bs.y0);
        x1 = std::max(x1, bs.x1);
        y1 = std::max(y1, bs.y1);
      }
      const int iw = 200, ih = 130;
      const double k = std::min((iw - 12) / (x1 - x0), (ih - 12) / (y1 - y0));
      cv::Mat inset(ih, iw, CV_8UC3, cv::Scalar(35, 35, 35));
      auto map = [&](double x, double y) {
        return cv::Point(cvRound(6 + (x - x0) * k), cvRound(6 + (y - y0) * k));
      };
      auto scaled = [&](const deck::Ellipse& e) {
        return deck::Ellipse{6 + (e.cx - x0) * k, 6 + (e.cy - y0) * k, e.a * k, e.b * k,
                             e.theta_rad};
      };
      cv::rectangle(inset, map(0, 0), map(size.width, size.height), cv::Scalar(150, 150, 150), 1);
      DrawEllipse(&inset, scaled(d), s_star_color, 1);
      const auto sd = five(scaled(d));
      if (five_points)
        for (const cv::Point& q : sd)
          cv::drawMarker(inset, q, s_star_color, cv::MARKER_SQUARE, 6, 1);
      if (tracked) {
        DrawEllipse(&inset, scaled(f.track.ellipse), s_color, 1);
        if (five_points) {
          const auto sp = five(scaled(f.track.ellipse));
          for (size_t i = 0; i < sp.size(); ++i) {
            cv::line(inset, sp[i], sd[i], s_color, 1, cv::LINE_AA);
            cv::circle(inset, sp[i], 2, s_color, cv::FILLED, cv::LINE_AA);
          }
        }
      }
      cv::putText(inset, five_points ? "s -> s*" : "ellipse -> s*", {6, 14},
                  cv::FONT_HERSHEY_SIMPLEX, 0.4, cv::Scalar(255, 255, 255), 1, cv::LINE_AA);
      const cv::Rect at(size.width - iw - 6, size.height - ih - 6, iw, ih);
      if (at.x >= 0 && at.y >= 0) inset.copyTo(bgr(at));
    }
    cv::putText(bgr,
                five_points ? "inset: features s (yellow) and s* at the landing pose (cyan)"
                            : "inset: the ellipse (yellow) and s* at the landing pose (cyan)",
                {8, size.height - 10}, cv::FONT_HERSHEY_SIMPLEX, 0.42, s_color, 1, cv::LINE_AA);
    char line[160];
    std::snprintf(line, sizeof(line), "t %.2f s  %s  %s  servo %s", f.t_s,
                  deck::ToString(f.mission.state), deck::ToString(f.track.status),
                  f.servo_ok ? "ok" : "-");
    cv::putText(bgr, line, {8, 20}, cv::FONT_HERSHEY_SIMPLEX, 0.5, cv::Scalar(0, 255, 255), 1,
                cv::LINE_AA);
    std::snprintf(line, sizeof(line), "cmd v %.2f %.2f %.2f m/s  pitch %.0f deg  h %.2f m",
                  f.mission.v_body_m_s[0], f.mission.v_body_m_s[1], f.mission.v_body_m_s[2],
                  f.gimbal_pitch_rad * 180.0 / M_PI, f.height_above_deck_m);
    cv::putText(bgr, line, {8, 40}, cv::FONT_HERSHEY_SIMPLEX, 0.5, cv::Scalar(0, 255, 255), 1,
                cv::LINE_AA);
    writer.write(bgr);
    if (!o.frames_dir.empty()) {
      char name[64];
      std::snprintf(name, sizeof(name), "/frame%04d.png", frame_no);
      if (!cv::imwrite(o.frames_dir + name, bgr)) ++frames_not_written;
    }
    ++frame_no;
    if (trace) {
      std::fprintf(trace, "%.3f,%s,%s,%d,%.3f,%.3f,%.3f,%.3f,%.3f,%.3f,%.1f,%.3f,%.3f,%.3f\n",
                   f.t_s, deck::ToString(f.mission.state), deck::ToString(f.track.status),
                   f.servo_ok, f.uav_in_deck_m[0], f.uav_in_deck_m[1], f.uav_in_deck_m[2],
                   f.v_rel_w_m_s[0], f.v_rel_w_m_s[1], f.v_rel_w_m_s[2],
                   f.gimbal_pitch_rad * 180 / M_PI, f.mission.v_body_m_s[0],
                   f.mission.v_body_m_s[1], f.mission.v_body_m_s[2]);
    }
  };
  const deck::sim::RunResult r = deck::sim::RunTruckPass(p, o.seed, &obs);
  if (trace) std::fclose(trace);
  if (frames_not_written > 0) {
    *error =
        o.frames_dir + ": " + std::to_string(frames_not_written) + " frames could not be written";
    return false;
  }
  std::printf("video: seed %llu, %s (%s), %d frames -> %s\n",
              static_cast<unsigned long long>(o.seed), deck::sim::ToString(r.outcome),
              r.detail.c_str(), r.frames, o.video.c_str());
  return true;
}

// Vehicle, wind, events and sensor options (issue 14). Returns false with *why on bad values.
bool ApplyRealism(const SimOptions& o, deck::sim::ScenarioParams* p, std::string* why) {
  if (o.legacy) p->DisableNewEffects();
  if (o.vehicle == "kinematic") {
    p->vehicle = deck::sim::VehicleKind::kKinematic;
  } else if (o.vehicle == "quadrotor") {
    p->vehicle = deck::sim::VehicleKind::kQuadrotor;
  } else if (!o.vehicle.empty()) {
    *why = "--vehicle must be quadrotor or kinematic";
    return false;
  }
  p->wind.mean_m_s = o.wind_mps;
  if (std::isfinite(o.wind_from_deg)) {
    p->wind.direction_deg = o.wind_from_deg;
    p->wind.direction_spread_deg = 0.0;
  }
  if (o.turbulence == "off") {
    p->wind.turbulence = deck::sim::Turbulence::kOff;
  } else if (o.turbulence == "light") {
    p->wind.turbulence = deck::sim::Turbulence::kLight;
  } else if (o.turbulence == "moderate") {
    p->wind.turbulence = deck::sim::Turbulence::kModerate;
  } else if (o.turbulence == "severe") {
    p->wind.turbulence = deck::sim::Turbulence::kSevere;
  } else {
    *why = "--turbulence must be off, light, moderate or severe";
    return false;
  }
  if (o.gusts) p->wind.gusts = true;
  if (o.truck_events) p->truck.events.enabled = true;
  if (o.gimbal == "pitch") {
    p->gimbal.axes = deck::sim::GimbalAxes::kPitch;
  } else if (o.gimbal == "2axis") {
    p->gimbal.axes = deck::sim::GimbalAxes::kPitchRoll;
  } else if (o.gimbal == "3axis") {
    p->gimbal.axes = deck::sim::GimbalAxes::kThreeAxis;
  } else {
    *why = "--gimbal must be pitch, 2axis or 3axis";
    return false;
  }
  if (o.no_ground_effect) p->quadrotor.ground_effect = false;
  if (o.no_gear_check) p->uav.gear_check = false;
  p->uav.gear_max_vertical_m_s = o.gear_limit_mps;
  if (o.frame_drop >= 0.0) p->camera.frame_drop_probability = o.frame_drop;
  if (!o.camera_latency_ms.empty()) {
    if (o.camera_latency_ms.size() != 2) {
      *why = "--camera-latency-ms takes MIN MAX";
      return false;
    }
    p->camera.latency_min_s = 1e-3 * o.camera_latency_ms[0];
    p->camera.latency_max_s = 1e-3 * o.camera_latency_ms[1];
  }
  return true;
}

deck::sim::ScenarioParams MakeScenario(const SimOptions& o, double speed_kmh) {
  deck::sim::ScenarioParams p = deck::sim::ScenarioParams::ForSpeed(speed_kmh);
  std::string why_realism;
  ApplyRealism(o, &p, &why_realism);  // checked once in RunSim
  if (o.trigger == "laser" || o.trigger == "vision") {
    const bool laser = o.trigger == "laser";
    p.pipeline.mission.laser_trigger = laser;
    p.pipeline.mission.deck_ahead_at_trigger_m = laser ? -p.truck.deck_from_front_m : 0.0;
  }
  p.pipeline.ibvs.features = o.features == "moments" ? deck::IbvsFeatures::kEllipseMoments
                                                     : deck::IbvsFeatures::kFivePoints;
  p.road.curvature_1_m = o.curvature;
  p.pipeline.use_tracker = !o.no_tracker;
  p.pipeline.use_measured_delay = o.measured_delay;
  p.randomize = !o.no_randomize;
  p.camera.apriltag_placeholder = o.apriltag;
  if (o.camera_model.K.width > 0) {
    // The sim's K uses the pixel-corner convention (OpenCV's cx, cy + 0.5).
    p.camera.K = o.camera_model.K;
    p.camera.K.cx += 0.5;
    p.camera.K.cy += 0.5;
    p.camera.distortion = o.camera_model.model;
    p.camera.distortion_coeffs = o.camera_model.coeffs;
    p.camera.pipeline_knows_distortion = !o.camera_uncalibrated;
  }
  if (o.lambda > 0) p.pipeline.ibvs.lambda = o.lambda;
  if (o.landing_pitch_deg < 1e8)
    p.pipeline.ibvs.landing_gimbal.pitch_rad = o.landing_pitch_deg * M_PI / 180.0;
  if (o.touchdown_height_m > 0) p.pipeline.mission.touchdown_height_m = o.touchdown_height_m;
  if (o.catch_up_switch == "vision")
    p.pipeline.mission.catch_up_switch = deck::CatchUpSwitch::kVision;
  if (o.catch_up_switch == "timed")
    p.pipeline.mission.catch_up_switch = deck::CatchUpSwitch::kTimed;
  if (o.catch_up_switch == "first")
    p.pipeline.mission.catch_up_switch = deck::CatchUpSwitch::kFirst;
  if (o.catch_up_accel > 0) p.pipeline.mission.accel_m_s2 = o.catch_up_accel;
  if (o.catch_up_extra > 0) p.pipeline.mission.catch_up_extra_speed_m_s = o.catch_up_extra;
  if (o.gimbal_track_always) p.pipeline.gimbal_mode = deck::sim::GimbalMode::kTrackAlways;
  p.controller =
      o.controller == "ours" ? deck::sim::Controller::kOurs : deck::sim::Controller::kPaper;
  return p;
}

// One row of the controller comparison (Markdown).
void PrintCompareRow(double speed_kmh, const char* controller,
                     const deck::sim::MonteCarloSummary& s) {
  std::printf(
      "| %.0f km/h | %s | %d | %.1f%% | %.1f%% | %.3f / %.3f | %.2f / %.2f | %.2f | %.2f / %.2f "
      "|\n",
      speed_kmh, controller, s.runs, 100.0 * s.landed_rate, 100.0 * s.on_deck_rate,
      s.touchdown_error_m.median, s.touchdown_error_m.p95, s.contact_v_vertical_m_s.median,
      s.contact_v_vertical_m_s.p95, s.v_rel_horizontal_m_s.median, s.time_to_land_s.median,
      s.time_to_land_s.p95);
  std::fflush(stdout);
}

// --compare-controllers: the paper's and ours on the same seeds at each speed (the sweep's, or
// --speed-kmh), with the same vehicle, wind and events. Returns the lowest landed rate of ours.
int CompareControllers(const SimOptions& o, nlohmann::json* j, double* landed_rate) {
  const std::vector<double> speeds = o.sweep.empty() ? std::vector<double>{o.speed_kmh} : o.sweep;
  std::printf(
      "| truck speed | controller | runs | landed | on deck | touchdown error med / p95 (m) | "
      "contact v_z med / p95 (m/s) | v_rel horiz. med (m/s) | time to land med / p95 (s) |\n");
  std::printf("|---|---|---|---|---|---|---|---|---|\n");
  nlohmann::json rows = nlohmann::json::array();
  std::vector<std::string> details;
  *landed_rate = 1.0;
  std::vector<deck::sim::RunResult> results;
  for (double v : speeds) {
    nlohmann::json row = {{"speed_kmh", v}};
    for (deck::sim::Controller c : {deck::sim::Controller::kPaper, deck::sim::Controller::kOurs}) {
      deck::sim::ScenarioParams pc = MakeScenario(o, v);
      pc.controller = c;
      std::string why;
      if (!pc.IsValid(&why)) {
        std::fprintf(stderr, "deckbench sim: invalid parameter: %s\n", why.c_str());
        return kExitUsage;
      }
      char label[48];
      std::snprintf(label, sizeof(label), "sim %.0f km/h %s", v, deck::sim::ToString(c));
      const auto s = RunSet(pc, o, label, &results);
      PrintCompareRow(v, deck::sim::ToString(c), s);
      std::ostringstream d;
      d << v << " km/h " << deck::sim::ToString(c) << ":";
      for (const auto& kv : s.by_detail) d << " [" << kv.first << " " << kv.second << "]";
      details.push_back(d.str());
      nlohmann::json js = SummaryJson(s);
      js["cpu_s_per_run"] = g_cpu_s_per_run;
      nlohmann::json runs = nlohmann::json::array();
      for (const auto& r : results) runs.push_back(RunJson(r));
      js["per_run"] = runs;
      row[deck::sim::ToString(c)] = js;
      if (c == deck::sim::Controller::kOurs) *landed_rate = std::min(*landed_rate, s.landed_rate);
    }
    rows.push_back(row);
  }
  for (const std::string& d : details) std::printf("%s\n", d.c_str());
  (*j)["compare_controllers"] = rows;
  return kExitOk;
}

int RunSim(SimOptions o) {
  if (o.runs < 1 || o.jobs < 1) {
    std::fprintf(stderr, "deckbench sim: --runs and --jobs must be >= 1\n");
    return kExitUsage;
  }
  if (!o.camera.empty()) {
    const deck::Status cs = deck::LoadCameraModel(o.camera, &o.camera_model);
    if (!cs.ok()) {
      std::fprintf(stderr, "deckbench sim: --camera: %s\n", cs.message().c_str());
      return kExitUsage;
    }
    if (o.mavlink || o.compare_mavlink) {
      std::fprintf(stderr,
                   "deckbench sim: --camera is not supported with --mavlink (the "
                   "companion has no lens option yet)\n");
      return kExitUsage;
    }
  } else if (o.camera_uncalibrated) {
    std::fprintf(stderr, "deckbench sim: --camera-uncalibrated needs --camera\n");
    return kExitUsage;
  }
  deck::sim::ScenarioParams p = MakeScenario(o, o.speed_kmh);
  {
    std::string bad;
    if (!p.camera.IsValid(&bad)) {
      std::fprintf(stderr, "deckbench sim: --camera %s: %s\n", o.camera.c_str(), bad.c_str());
      return kExitUsage;
    }
  }
  {
    deck::sim::ScenarioParams check = p;
    std::string bad;
    if (!ApplyRealism(o, &check, &bad)) {
      std::fprintf(stderr, "deckbench sim: %s\n", bad.c_str());
      return kExitUsage;
    }
  }
  if (o.controller != "paper" && o.controller != "ours") {
    std::fprintf(stderr, "deckbench sim: --controller must be paper or ours\n");
    return kExitUsage;
  }
  if ((o.mavlink || o.compare_mavlink) && o.compare_controllers) {
    std::fprintf(stderr,
                 "deckbench sim: --mavlink and --compare-mavlink fly one --controller (paper or "
                 "ours): not with --compare-controllers\n");
    return kExitUsage;
  }
  if (o.trigger != "auto" && o.trigger != "laser" && o.trigger != "vision") {
    std::fprintf(stderr, "deckbench sim: --trigger must be auto, laser or vision\n");
    return kExitUsage;
  }
  if (o.features == "points") {
    p.pipeline.ibvs.features = deck::IbvsFeatures::kFivePoints;
  } else if (o.features == "moments") {
    p.pipeline.ibvs.features = deck::IbvsFeatures::kEllipseMoments;
  } else {
    std::fprintf(stderr, "deckbench sim: --features must be points or moments\n");
    return kExitUsage;
  }
  std::string why;
  if (!p.IsValid(&why)) {
    std::fprintf(stderr, "deckbench sim: invalid parameter: %s\n", why.c_str());
    return kExitUsage;
  }
  if ((!o.trace.empty() || !o.frames_dir.empty()) && o.video.empty()) {
    std::fprintf(stderr,
                 "deckbench sim: --trace and --frames-dir record the --video run: give "
                 "--video too\n");
    return kExitUsage;
  }
  for (const std::string* f : {&o.json, &o.plot, &o.video, &o.trace}) {
    if (!f->empty() && !CheckWritable(*f, &why)) {
      std::fprintf(stderr, "deckbench sim: %s\n", why.c_str());
      return kExitOutput;
    }
  }
  if (o.mavlink_udp && !o.compare_mavlink) o.mavlink = true;
  if (o.mavlink_udp && o.companion.empty()) o.companion = DefaultCompanion();
  if (o.mavlink || o.compare_mavlink) {
#ifdef DECK_HAVE_MAVLINK
    if (o.mavlink_autopilot != "px4" && o.mavlink_autopilot != "ardupilot") {
      std::fprintf(stderr, "deckbench sim: --mavlink-autopilot must be px4 or ardupilot\n");
      return kExitUsage;
    }
    deck::sim::RunPlugins probe;
    if (!deck::sim::MakeMavlinkPlugins(p, MavlinkParams(o), &probe, &why)) {
      std::fprintf(stderr, "deckbench sim: --mavlink: %s\n", why.c_str());
      return kExitUsage;
    }
    if (!o.sweep.empty() || o.compare_features || !o.video.empty() || !o.plot.empty()) {
      std::fprintf(stderr,
                   "deckbench sim: --mavlink / --compare-mavlink run one set (no --sweep, "
                   "--compare-features, --video or --plot)\n");
      return kExitUsage;
    }
#else
    std::fprintf(stderr, "deckbench sim: --mavlink: built without MAVLink (DECK_WITH_MAVLINK)\n");
    return kExitUsage;
#endif
  }
  cv::setNumThreads(1);  // parallelism is over runs
  nlohmann::json j;
  std::vector<deck::sim::RunResult> results;
  double landed_rate = 0.0;
  if (o.compare_controllers) {
    const int rc = CompareControllers(o, &j, &landed_rate);
    if (rc != kExitOk) return rc;
  } else if (!o.sweep.empty()) {
    std::printf(
        "| truck speed | runs | landed | time to land med / p95 (s) | touchdown error "
        "med / p95 (m) | touchdown v_rel med horiz / vert (m/s) | detection rate med |\n");
    std::printf("|---|---|---|---|---|---|---|\n");
    nlohmann::json sweep = nlohmann::json::array();
    std::vector<std::string> details;
    landed_rate = 1.0;
    for (double v : o.sweep) {
      deck::sim::ScenarioParams pv = MakeScenario(o, v);
      if (!pv.IsValid(&why)) {
        std::fprintf(stderr, "deckbench sim: invalid parameter: %s\n", why.c_str());
        return kExitUsage;
      }
      char label[32];
      std::snprintf(label, sizeof(label), "sim %.0f km/h", v);
      const auto s = RunSet(pv, o, label, &results);
      std::printf(
          "| %.0f km/h | %d | %.1f%% | %.2f / %.2f | %.3f / %.3f | %.2f / %.2f | %.1f%% |\n", v,
          s.runs, 100.0 * s.landed_rate, s.time_to_land_s.median, s.time_to_land_s.p95,
          s.touchdown_error_m.median, s.touchdown_error_m.p95, s.v_rel_horizontal_m_s.median,
          s.v_rel_vertical_m_s.median, 100.0 * s.detection_rate.median);
      std::fflush(stdout);
      std::ostringstream d;
      d << v << " km/h:";
      for (const auto& kv : s.by_detail) d << " [" << kv.first << " " << kv.second << "]";
      details.push_back(d.str());
      nlohmann::json js = SummaryJson(s);
      js["speed_kmh"] = v;
      sweep.push_back(js);
      landed_rate = std::min(landed_rate, s.landed_rate);
    }
    for (const std::string& d : details) std::printf("%s\n", d.c_str());
    j["sweep"] = sweep;
  } else if (o.compare_features) {
    nlohmann::json cmp;
    landed_rate = 1.0;
    for (const char* name : {"points", "moments"}) {
      deck::sim::ScenarioParams pf = p;
      pf.pipeline.ibvs.features = std::string(name) == "points"
                                      ? deck::IbvsFeatures::kFivePoints
                                      : deck::IbvsFeatures::kEllipseMoments;
      const auto s = RunSet(pf, o, std::string("sim ") + name, &results);
      PrintSummary(name, s);
      cmp[name] = SummaryJson(s);
      landed_rate = std::min(landed_rate, s.landed_rate);
    }
    j["features"] = cmp;
  } else if (o.compare_mavlink) {
    // The same seeds in-process and through MAVLink: both columns and their differences.
    std::vector<deck::sim::RunResult> direct, link;
    char label[64];
    std::snprintf(label, sizeof(label), "sim %.0f km/h direct", o.speed_kmh);
    const auto sd = RunSet(p, o, label, &direct);
    PrintSummary(label, sd);
    std::snprintf(label, sizeof(label), "sim %.0f km/h mavlink%s", o.speed_kmh,
                  o.mavlink_udp ? " udp" : "");
    const auto sm = RunSet(p, o, label, &link, /*mavlink=*/true);
    if (ReportCompanionErrors(link)) return kExitInput;
    PrintSummary(label, sm);
    nlohmann::json jm = MavlinkJson(link);
    int same = 0;
    for (size_t i = 0; i < direct.size() && i < link.size(); ++i)
      same += direct[i].outcome == link[i].outcome ? 1 : 0;
    const double d_landed = 100.0 * (sm.landed_rate - sd.landed_rate);
    const double d_on_deck = 100.0 * (sm.on_deck_rate - sd.on_deck_rate);
    const double d_err = sm.touchdown_error_m.median - sd.touchdown_error_m.median;
    std::printf("| %.0f km/h, seeds %llu..%llu | direct | MAVLink | difference |\n", o.speed_kmh,
                static_cast<unsigned long long>(o.seed),
                static_cast<unsigned long long>(o.seed + static_cast<std::uint64_t>(o.runs) - 1));
    std::printf("|---|---|---|---|\n");
    std::printf("| landed | %.1f%% | %.1f%% | %+.1f pts |\n", 100.0 * sd.landed_rate,
                100.0 * sm.landed_rate, d_landed);
    std::printf("| on deck (landed + hard) | %.1f%% | %.1f%% | %+.1f pts |\n",
                100.0 * sd.on_deck_rate, 100.0 * sm.on_deck_rate, d_on_deck);
    std::printf("| touchdown error median | %.3f m | %.3f m | %+.3f m |\n",
                sd.touchdown_error_m.median, sm.touchdown_error_m.median, d_err);
    std::printf("| same outcome per seed | | | %d of %d |\n", same, o.runs);
    j["direct"] = SummaryJson(sd);
    j["mavlink"] = SummaryJson(sm);
    j["mavlink"]["link"] = jm;
    j["difference"] = {{"landed_pts", d_landed},
                       {"on_deck_pts", d_on_deck},
                       {"touchdown_error_median_m", d_err},
                       {"same_outcome", same}};
    nlohmann::json runs = nlohmann::json::array();
    for (size_t i = 0; i < direct.size(); ++i)
      runs.push_back({{"direct", RunJson(direct[i])}, {"mavlink", RunJson(link[i])}});
    j["per_run"] = runs;
    landed_rate = std::min(sd.landed_rate, sm.landed_rate);
    bool bad = false;
    if (o.max_landed_diff_pts >= 0 && std::abs(d_landed) > o.max_landed_diff_pts) {
      std::fprintf(stderr, "deckbench sim: landed rates differ by %.1f pts (> %.1f)\n", d_landed,
                   o.max_landed_diff_pts);
      bad = true;
    }
    if (o.max_landed_diff_pts >= 0 && std::abs(d_on_deck) > o.max_landed_diff_pts) {
      std::fprintf(stderr, "deckbench sim: on-deck rates differ by %.1f pts (> %.1f)\n", d_on_deck,
                   o.max_landed_diff_pts);
      bad = true;
    }
    if (o.max_error_median_diff_m >= 0 && !(std::abs(d_err) <= o.max_error_median_diff_m)) {
      std::fprintf(stderr, "deckbench sim: touchdown error medians differ by %.3f m (> %.3f)\n",
                   d_err, o.max_error_median_diff_m);
      bad = true;
    }
    if (bad) {
      if (!o.json.empty()) WriteTextFile(o.json, j.dump(2) + "\n", &why);
      return kExitThreshold;
    }
  } else {
    char label[64];
    std::snprintf(label, sizeof(label), "sim %.0f km/h %s%s", o.speed_kmh,
                  o.controller == "ours" ? "ours" : o.features.c_str(),
                  o.mavlink ? (o.mavlink_udp ? " mavlink udp" : " mavlink") : "");
    const auto s = RunSet(p, o, label, &results, o.mavlink);
    if (o.mavlink && ReportCompanionErrors(results)) return kExitInput;
    PrintSummary(label, s);
    j = SummaryJson(s);
    if (o.mavlink) j["mavlink"] = MavlinkJson(results);
    j["cpu_s_per_run"] = g_cpu_s_per_run;
    nlohmann::json runs = nlohmann::json::array();
    for (const auto& r : results) runs.push_back(RunJson(r));
    j["per_run"] = runs;
    landed_rate = s.landed_rate;
  }
  j["config"] = {{"speed_kmh", o.speed_kmh},    {"first_seed", o.seed},
                 {"features", o.features},      {"curvature_1_m", o.curvature},
                 {"tracker", !o.no_tracker},    {"measured_delay", o.measured_delay},
                 {"randomize", !o.no_randomize}};
  j["config"]["controller"] = o.compare_controllers ? "paper,ours" : o.controller;
  j["config"]["vehicle"] = deck::sim::ToString(p.vehicle);
  j["config"]["legacy"] = o.legacy;
  j["config"]["wind_mps"] = p.wind.mean_m_s;
  j["config"]["turbulence"] = TurbulenceName(p.wind.turbulence);
  j["config"]["gusts"] = p.wind.gusts;
  j["config"]["truck_events"] = p.truck.events.enabled;
  j["config"]["gimbal"] = deck::sim::ToString(p.gimbal.axes);
  j["config"]["gear_check"] = p.uav.gear_check;
  j["config"]["gear_max_vertical_m_s"] = p.uav.gear_max_vertical_m_s;
  j["config"]["camera_latency_s"] = {p.camera.latency_min_s, p.camera.latency_max_s};
  j["config"]["frame_drop_probability"] = p.camera.frame_drop_probability;
  j["config"]["camera"] = o.camera;
  j["config"]["camera_calibration_given"] = !o.camera.empty() && !o.camera_uncalibrated;
  if (o.mavlink || o.compare_mavlink) {
    j["config"]["mavlink"] = {{"autopilot", o.mavlink_autopilot},
                              {"link_latency_ms", o.mavlink_latency_ms},
                              {"transport", o.mavlink_udp ? "udp" : "in-process"}};
    if (o.mavlink_udp) j["config"]["mavlink"]["companion"] = o.companion;
  }
  if (!o.plot.empty()) {
    // The plots a person studies come from matplotlib (`deck plot`, in the Python package);
    // without it, or with --plot-opencv, the quick OpenCV plot.
    const std::vector<Trace> traces = CollectTraces(p, o);
    j["traces"] = TracesJson(p, traces);
    bool drawn = false;
    if (!o.plot_opencv) {
      const std::string tmp = o.plot + ".deck-plot.json";
      if (WriteTextFile(tmp, j.dump() + "\n", &why)) {
        const int rc = PlotWithPython(tmp, o.plot);
        std::remove(tmp.c_str());
        drawn = rc == 0;
        if (rc < 0)
          std::printf(
              "plot: `deck plot` not found (pip install the Python package, extra "
              "'plot'); the quick OpenCV plot instead\n");
        else if (rc > 0)
          std::fprintf(stderr,
                       "deckbench sim: warning: `deck plot` failed; the quick OpenCV "
                       "plot instead\n");
      }
    }
    if (!drawn && !WritePlotOpenCv(p, o, traces, &why)) {
      std::fprintf(stderr, "deckbench sim: %s\n", why.c_str());
      return kExitOutput;
    }
    std::printf("plot: %s (%s)\n", o.plot.c_str(), drawn ? "matplotlib, deck plot" : "OpenCV");
  }
  // After the plot: with --plot the JSON holds the plotted runs' traces (`deck plot` redraws
  // them).
  if (!o.json.empty() && !WriteTextFile(o.json, j.dump(2) + "\n", &why)) {
    std::fprintf(stderr, "deckbench sim: %s\n", why.c_str());
    return kExitOutput;
  }
  if (!o.video.empty() && !WriteVideo(p, o, &why)) {
    std::fprintf(stderr, "deckbench sim: %s\n", why.c_str());
    return kExitOutput;
  }
  if (o.min_landed_rate >= 0.0 && landed_rate < o.min_landed_rate) {
    std::fprintf(stderr, "deckbench sim: landed rate %.3f below --min-landed-rate %.3f\n",
                 landed_rate, o.min_landed_rate);
    return kExitThreshold;
  }
  return kExitOk;
}

}  // namespace

void AddSimCommand(CLI::App& app, int* exit_code) {
  auto opt = std::make_shared<SimOptions>();
  CLI::App* cmd = app.add_subcommand(
      "sim",
      "Closed-loop truck-pass simulation: a UAV hovering over a road lands on the deck of a "
      "passing truck, running tracker -> IBVS -> mission on rendered 640x360 frames. Monte "
      "Carlo over seeds S..S+N-1; the same seed gives the same result for any --jobs.");
  cmd->add_option("--speed-kmh", opt->speed_kmh, "nominal truck speed, km/h")
      ->capture_default_str();
  cmd->add_option("--runs", opt->runs, "number of seeds")->capture_default_str();
  cmd->add_option("--seed", opt->seed, "first seed")->capture_default_str();
  cmd->add_option("--jobs", opt->jobs, "worker threads (one pipeline each)")->capture_default_str();
  cmd->add_option("--json", opt->json,
                  "write the summary: runs, landed_rate, time_to_land_s{median,p95}, "
                  "touchdown_error_m{median,p95}, by_outcome, by_detail, per_run, ...");
  cmd->add_option("--video", opt->video, "MJPG avi of the first seed's onboard view");
  cmd->add_option("--frames-dir", opt->frames_dir, "also write the --video frames as PNGs here");
  cmd->add_option("--trace", opt->trace, "CSV of the --video run (truth and commands per frame)");
  cmd->add_option("--plot", opt->plot,
                  "PNG: top view and height vs time of the first runs, mission phases, trigger, "
                  "touchdown and its speeds; drawn by `deck plot` (matplotlib) when the Python "
                  "package is installed, else a quick OpenCV plot. With --json, the JSON holds "
                  "the plotted runs' traces");
  cmd->add_flag("--plot-opencv", opt->plot_opencv,
                "--plot: the quick OpenCV plot even with Python");
  cmd->add_option("--plot-runs", opt->plot_runs, "runs drawn in --plot")->capture_default_str();
  cmd->add_option("--features", opt->features, "IBVS features: points | moments")
      ->capture_default_str();
  cmd->add_option("--sweep", opt->sweep, "speeds (km/h) to sweep, e.g. --sweep 5 15 30 50");
  cmd->add_flag("--compare-features", opt->compare_features,
                "run five points and ellipse moments on the same seeds");
  cmd->add_option("--curvature", opt->curvature, "road curvature, 1/m (0.005: gentle curve)")
      ->capture_default_str();
  cmd->add_flag("--no-tracker", opt->no_tracker, "detector per frame instead of the tracker");
  cmd->add_flag("--measured-delay", opt->measured_delay,
                "use the measured pipeline time as processing delay (not reproducible)");
  cmd->add_flag("--no-randomize", opt->no_randomize, "nominal scenario for every seed");
  cmd->add_flag("--apriltag", opt->apriltag, "draw an AprilTag-sized placeholder in the deck");
  cmd->add_option("--camera", opt->camera,
                  "camera calibration (OpenCV YAML/XML or ROS camera_info YAML, as deckbench run "
                  "--camera): its intrinsics replace the default camera and the frames are "
                  "rendered through its distortion; the pipeline's detector is given it");
  cmd->add_flag("--camera-uncalibrated", opt->camera_uncalibrated,
                "with --camera: render through the lens but do not give the pipeline the "
                "calibration (it sees the distorted frames as a pinhole's)");
  cmd->add_option("--lambda", opt->lambda, "IBVS gain, 1/s (default: the sim's tuned value)");
  cmd->add_option("--landing-pitch-deg", opt->landing_pitch_deg,
                  "gimbal pitch at the landing pose and during the servo phase, deg");
  cmd->add_option("--touchdown-height", opt->touchdown_height_m,
                  "nadir range that starts the final descent, m");
  cmd->add_flag("--gimbal-track-always", opt->gimbal_track_always,
                "paper's gimbal law in every state (default: fixed pitch from SERVO on)");
  cmd->add_option("--catch-up-switch", opt->catch_up_switch,
                  "CATCH_UP -> SERVO hand-over: first | vision | timed");
  cmd->add_option("--catch-up-accel", opt->catch_up_accel,
                  "acceleration assumed by the timed hand-over, m/s^2");
  cmd->add_option("--catch-up-extra", opt->catch_up_extra, "catch-up speed above the truck's, m/s");
  cmd->add_option("--trigger", opt->trigger,
                  "landing trigger: auto (lasers from 10 km/h, vision below) | laser | vision")
      ->capture_default_str();
  cmd->add_option("--vehicle", opt->vehicle,
                  "UAV model: quadrotor (rigid body, PX4-like inner loops; default) | kinematic "
                  "(the first simulator's first-order velocity response)");
  cmd->add_flag("--legacy", opt->legacy,
                "every effect added after the first simulator off (kinematic UAV, no camera "
                "latency or drops, no gimbal lag, no IMU noise, no 'hard' outcome): its results "
                "bit for bit");
  cmd->add_option("--wind-mps", opt->wind_mps,
                  "mean wind, m/s, [0, 20]; per run speed +-20%, direction any (see "
                  "--wind-from-deg)")
      ->capture_default_str();
  cmd->add_option("--wind-from-deg", opt->wind_from_deg,
                  "fixed wind direction it blows from, deg (0: from ahead of the truck, 90: from "
                  "its right); default: drawn per run");
  cmd->add_option("--turbulence", opt->turbulence,
                  "Dryden turbulence (MIL-F-8785C low altitude): off | light | moderate | severe")
      ->capture_default_str();
  cmd->add_flag("--gusts", opt->gusts, "discrete 1-cosine gusts (0.1/s, up to 3 m/s)");
  cmd->add_flag("--truck-events", opt->truck_events,
                "truck braking / accelerating (up to 3 m/s^2) and lane changes at random times");
  cmd->add_option("--gimbal", opt->gimbal, "gimbal axes: pitch | 2axis | 3axis")
      ->capture_default_str();
  cmd->add_option("--camera-latency-ms", opt->camera_latency_ms,
                  "exposure-to-available latency range MIN MAX, ms (default 30 60)")
      ->expected(2);
  cmd->add_option("--frame-drop", opt->frame_drop,
                  "probability that a frame is lost in transport, [0, 1) (default 0.01)");
  cmd->add_option("--gear-limit-mps", opt->gear_limit_mps,
                  "deck contact faster than this (vertical) is 'hard', not 'landed', m/s")
      ->capture_default_str();
  cmd->add_flag("--no-gear-check", opt->no_gear_check, "no 'hard' outcome (any speed lands)");
  cmd->add_flag("--no-ground-effect", opt->no_ground_effect, "quadrotor without ground effect");
  cmd->add_option("--controller", opt->controller,
                  "onboard pipeline: paper (tracker -> IBVS + gimbal law -> mission, default) | "
                  "ours (tracker -> deck motion estimator -> rendezvous guidance, soft descent, "
                  "go-around; docs/control.md)")
      ->capture_default_str();
  cmd->add_flag("--compare-controllers", opt->compare_controllers,
                "run paper and ours on the same seeds at --speed-kmh or each --sweep speed "
                "(same vehicle, wind, events): side-by-side table, JSON compare_controllers");
  cmd->add_flag("--mavlink", opt->mavlink,
                "fly through MAVLink 2 in lockstep: the companion core (the same --controller) "
                "sends set-points to the autopilot emulator of the simulated vehicle, which sends "
                "telemetry back (docs/flight-stack.md); the JSON adds the link's latency");
  cmd->add_flag("--compare-mavlink", opt->compare_mavlink,
                "run the seeds in-process and through MAVLink, print both columns");
  cmd->add_option("--mavlink-autopilot", opt->mavlink_autopilot,
                  "autopilot emulated on the link: px4 (OFFBOARD) | ardupilot (GUIDED)")
      ->capture_default_str();
  cmd->add_option("--mavlink-latency-ms", opt->mavlink_latency_ms,
                  "one-way delivery time of each MAVLink message, ms")
      ->capture_default_str()
      ->check(CLI::Range(0.0, 499.0));
  cmd->add_flag("--mavlink-udp", opt->mavlink_udp,
                "--mavlink (or --compare-mavlink) with the companion as its own process: "
                "deck_companion --lockstep per run, on loopback UDP for MAVLink and the frame "
                "stream for camera frames and the clock, knowing no simulator truth "
                "(docs/flight-stack.md)");
  cmd->add_option("--companion", opt->companion,
                  "--mavlink-udp: the deck_companion to run (default: next to deckbench)");
  cmd->add_option("--companion-args", opt->companion_args,
                  "--mavlink-udp: more arguments for deck_companion, space-separated (e.g. its "
                  "--lockstep-fault options)");
  cmd->add_option("--companion-timeout-s", opt->companion_timeout_s,
                  "--mavlink-udp: a run fails (exit 2) when the companion does not answer "
                  "for this long")
      ->capture_default_str()
      ->check(CLI::Range(0.1, 600.0));
  cmd->add_flag("--companion-verbose", opt->companion_verbose,
                "--mavlink-udp: show deck_companion's messages");
  cmd->add_option("--max-landed-diff-pts", opt->max_landed_diff_pts,
                  "--compare-mavlink: exit 4 when the landed or on-deck rates differ by more");
  cmd->add_option("--max-error-median-diff-m", opt->max_error_median_diff_m,
                  "--compare-mavlink: exit 4 when the touchdown error medians differ by more");
  cmd->add_option("--min-landed-rate", opt->min_landed_rate,
                  "exit 4 when the landed rate (lowest over a sweep; ours with "
                  "--compare-controllers) is below this");
  cmd->callback([opt, exit_code]() { *exit_code = RunSim(*opt); });
}

}  // namespace deckbench
