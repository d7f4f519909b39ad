// Monte Carlo over seeds (one pipeline per worker thread) and the summary statistics.
#include <algorithm>
#include <atomic>
#include <cmath>
#include <map>
#include <thread>

#include "deck/sim/truck_pass.hpp"

namespace deck::sim {

std::vector<RunResult> RunMonteCarlo(const ScenarioParams& params, std::uint64_t first_seed,
                                     int runs, int jobs, const std::function<void(int)>& progress,
                                     const RunPlugins* plugins) {
  std::vector<RunResult> out(static_cast<size_t>(std::max(0, runs)));
  if (runs <= 0) return out;
  jobs = std::clamp(jobs, 1, runs);
  std::atomic<int> next{0}, done{0};
  auto worker = [&]() {
    for (;;) {
      const int i = next.fetch_add(1);
      if (i >= runs) return;
      // Each run owns its renderer, tracker, servo and mission: nothing is shared.
      out[static_cast<size_t>(i)] =
          RunTruckPass(params, first_seed + static_cast<std::uint64_t>(i), nullptr, plugins);
      const int d = done.fetch_add(1) + 1;
      if (progress) progress(d);
    }
  };
  if (jobs == 1) {
    worker();
  } else {
    std::vector<std::thread> pool;
    pool.reserve(static_cast<size_t>(jobs));
    for (int j = 0; j < jobs; ++j) pool.emplace_back(worker);
    for (std::thread& t : pool) t.join();
  }
  return out;
}

Quantiles ComputeQuantiles(std::vector<double> v) {
  Quantiles q;
  q.n = static_cast<int>(v.size());
  if (v.empty()) return q;
  std::sort(v.begin(), v.end());
  auto at = [&v](double f) {
    const double pos = f * static_cast<double>(v.size() - 1);
    const size_t i = static_cast<size_t>(std::floor(pos));
    const size_t j = std::min(i + 1, v.size() - 1);
    return v[i] + (pos - static_cast<double>(i)) * (v[j] - v[i]);
  };
  q.median = at(0.5);
  q.p95 = at(0.95);
  q.max = v.back();
  double s = 0;
  for (double x : v) s += x;
  q.mean = s / static_cast<double>(v.size());
  return q;
}

MonteCarloSummary Summarize(const std::vector<RunResult>& results) {
  MonteCarloSummary s;
  s.runs = static_cast<int>(results.size());
  std::vector<double> ttl, err, vh, vv, det;
  std::map<std::string, int> by;
  for (const RunResult& r : results) {
    // Touchdown figures over every deck contact (landed or hard).
    if (r.outcome == Outcome::kLanded || r.outcome == Outcome::kHard) {
      if (r.time_to_land_s >= 0) ttl.push_back(r.time_to_land_s);
      err.push_back(r.touchdown_error_m);
      vh.push_back(r.v_rel_horizontal_m_s);
      vv.push_back(r.v_rel_vertical_m_s);
    }
    switch (r.outcome) {
      case Outcome::kLanded:
        ++s.landed;
        break;
      case Outcome::kHard:
        ++s.hard;
        break;
      case Outcome::kAborted:
        ++s.aborted;
        break;
      case Outcome::kMissed:
        ++s.missed;
        break;
      case Outcome::kTimeout:
        ++s.timeout;
        break;
    }
    if (r.frames_deck_visible > 0) det.push_back(r.detection_rate);
    ++by[std::string(ToString(r.outcome)) + ": " + r.detail];
  }
  s.landed_rate = s.runs > 0 ? static_cast<double>(s.landed) / s.runs : 0.0;
  s.on_deck_rate = s.runs > 0 ? static_cast<double>(s.landed + s.hard) / s.runs : 0.0;
  s.time_to_land_s = ComputeQuantiles(ttl);
  s.touchdown_error_m = ComputeQuantiles(err);
  s.v_rel_horizontal_m_s = ComputeQuantiles(vh);
  s.v_rel_vertical_m_s = ComputeQuantiles(vv);
  s.contact_v_vertical_m_s = s.v_rel_vertical_m_s;  // the same contacts, the same speed
  s.detection_rate = ComputeQuantiles(det);
  s.by_detail.assign(by.begin(), by.end());
  return s;
}

}  // namespace deck::sim
