// Closed-loop landings on the analytic truck pass (tests/support/analytic_pass): the deck
// estimator and the rendezvous mission ("ours") fly the quadrotor-like UAV with its pitch-only
// gimbal, latency, odometry and IMU errors, at 15, 30 and 50 km/h, with the truck braking and
// accelerating, and in wind. A preview of part 2 of issue 15 (the real simulator), and the
// regression floor for the mission's logic.
#include <gtest/gtest.h>

#include <Eigen/Geometry>
#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <vector>

#include "analytic_pass.hpp"
#include "deck/estimate/deck_estimator.hpp"
#include "deck/guidance/landing_mission.hpp"

namespace deck {
namespace {

struct Outcome {
  bool contact = false, on_deck = false, soft = false, landed = false;
  double t_detect = -1, t_contact = -1;
  double err_m = 0, v_down = 0, v_rel = 0;
  double est_err_m = 0, ctl_err_m = 0;  // at the last frame: |estimate - truth|, |estimate|
  int go_arounds = 0;
  LandingState final_state = LandingState::kSearch;
};

DeckEstimatorParams EstimatorFor(const test::AnalyticPassParams& P) {
  DeckEstimatorParams p;
  p.ring_radius_m = P.ring_radius_m;
  p.t_body_cam_m = P.t_body_cam_m;
  return p;  // otherwise the library defaults (not matched to the generator's noise)
}

RendezvousMissionParams MissionFor(const test::AnalyticPassParams& P) {
  RendezvousMissionParams m;
  m.t_body_cam_m = P.t_body_cam_m;
  m.guidance.contact_height_m = P.legs_below_body_m;
  m.contact_range_m = P.legs_below_body_m + 0.02;
  return m;
}

Outcome Fly(const test::AnalyticPassParams& P, std::uint64_t seed, double t_max_s = 25.0,
            bool trace = false) {
  const bool use_prior = !std::getenv("DECK_NO_PRIOR");
  test::AnalyticPass pass(P, seed);
  DeckEstimator est(EstimatorFor(P));
  // The nominal road speed as the estimator's prior (DECK_ESTIMATOR_PRIOR=sigma, m/s): off by
  // default, the estimator then learns the deck's velocity from vision alone.
  if (std::getenv("DECK_ESTIMATOR_PRIOR"))
    est.SetVelocityPrior(Eigen::Vector3d(P.speed_m_s, 0.0, 0.0),
                         std::atof(std::getenv("DECK_ESTIMATOR_PRIOR")));
  RendezvousMission mission(MissionFor(P));
  Outcome o;
  const double delay = 0.025;  // processing, frame to command
  double nadir = NAN;
  // The nadir laser's passing-vehicle event (a drop of more than 1 m), as Algorithm 1.
  bool laser_event = false;
  double nadir_ref = NAN;
  while (pass.t() < t_max_s && !pass.contact().happened) {
    const test::PassFrame f = pass.NextFrame();
    for (const test::LaserSample& l : f.lasers) {
      est.Predict(l.t_s, l.v_uav_odom_w);
      est.UpdateNadirRange(l.range_m, l.R_w_body_meas);
      nadir = l.range_m;
      if (std::isfinite(l.range_m)) {
        if (std::isfinite(nadir_ref) && nadir_ref - l.range_m > 1.0) laser_event = true;
        nadir_ref = std::isfinite(nadir_ref) ? std::max(nadir_ref, l.range_m) : l.range_m;
      }
    }
    est.Predict(f.t_s, f.v_uav_odom_w);
    if (f.ellipse_ok) {
      if (o.t_detect < 0) o.t_detect = f.t_s;
      est.UpdateEllipse(f.ellipse_px, f.visible_fraction, f.R_w_cam_meas, f.R_w_body_meas);
    } else if (f.center_ok) {
      est.UpdateCenter(f.center_u_px, f.center_v_px, P.close_center_sigma_px, f.R_w_cam_meas,
                       f.R_w_body_meas);
    }
    RendezvousMissionInput in;
    in.t_s = f.t_s + delay;
    in.estimate = est.PredictAt(f.t_s + delay + P.latency_s, f.v_uav_odom_w);
    in.v_uav_w_m_s = f.v_uav_odom_w;
    in.yaw_rad = f.yaw_odom_rad;
    in.altitude_m = f.altitude_odom_m;
    in.nadir_range_m = nadir;
    in.laser_triggered = laser_event;
    if (use_prior) in.v_prior_w_m_s = Eigen::Vector3d(P.speed_m_s, 0.0, 0.0);  // nominal speed
    const RendezvousMissionOutput& out = mission.Step(in);
    pass.Command(f.t_s + delay, out.v_body_m_s, out.yaw_rate_rad_s, out.motors_off);
    pass.CommandGimbal(out.gimbal_pitch_rad);
    if (trace) {
      const Eigen::Vector3d r = f.p_rel_w();
      std::printf(
          "T %.3f %-9s rel %6.2f %5.2f %5.2f est %6.2f %5.2f %5.2f v %5.2f/%5.2f vu %5.2f "
          "%5.2f ell %d ctr %d sv %.2f cone %d g %.2f\n",
          f.t_s, ToString(out.state), r.x(), r.y(), r.z(), in.estimate.p_rel_w_m.x(),
          in.estimate.p_rel_w_m.y(), in.estimate.p_rel_w_m.z(), in.estimate.v_deck_w_m_s.x(),
          f.v_deck_w.x(), f.v_uav_w.x(), f.v_uav_w.z(), f.ellipse_ok, f.center_ok,
          in.estimate.since_vision_s, out.guidance.in_cone, out.gimbal_pitch_rad);
    }
    o.final_state = out.state;
    o.est_err_m = (in.estimate.p_rel_w_m - f.p_rel_w()).head<2>().norm();
    o.ctl_err_m = in.estimate.p_rel_w_m.head<2>().norm();
    o.go_arounds = out.go_arounds;
    if (out.state == LandingState::kAbort) break;
  }
  const test::Contact& c = pass.contact();
  o.contact = c.happened;
  o.on_deck = c.on_deck;
  o.err_m = std::hypot(c.dx_m, c.dy_m);
  o.v_down = c.v_down_m_s;
  o.v_rel = c.v_rel_horizontal_m_s;
  o.soft = c.happened && c.v_down_m_s <= 1.0;
  o.landed = o.on_deck && o.soft;
  o.t_contact = c.t_s;
  return o;
}

double Median(std::vector<double> v) {
  if (v.empty()) return NAN;
  std::sort(v.begin(), v.end());
  return v[v.size() / 2];
}
double Quantile(std::vector<double> v, double q) {
  if (v.empty()) return NAN;
  std::sort(v.begin(), v.end());
  return v[std::min(v.size() - 1, static_cast<size_t>(q * v.size()))];
}

struct Summary {
  int runs = 0, landed = 0, hard = 0, missed = 0, aborted = 0, timeout = 0, go_arounds = 0;
  std::vector<double> err, v_down, v_rel, t_land, est_err, ctl_err;
};

template <class MakeParams>
Summary SweepWith(const MakeParams& make, std::uint64_t s0, int n, const char* name) {
  Summary s;
  for (std::uint64_t seed = s0; seed < s0 + n; ++seed) {
    const test::AnalyticPassParams P = make(seed);
    const Outcome o = Fly(P, seed);
    ++s.runs;
    s.go_arounds += o.go_arounds;
    if (!o.landed)
      std::printf("  %s seed %llu: %s, contact %d on deck %d err %.2f v_down %.2f state %s\n", name,
                  static_cast<unsigned long long>(seed), o.on_deck ? "hard" : "not on the deck",
                  o.contact, o.on_deck, o.err_m, o.v_down, ToString(o.final_state));
    if (o.landed) {
      ++s.landed;
    } else if (o.on_deck) {
      ++s.hard;
    } else if (o.contact) {
      ++s.missed;
    } else if (o.final_state == LandingState::kAbort) {
      ++s.aborted;
    } else {
      ++s.timeout;
    }
    if (o.on_deck) {
      s.err.push_back(o.err_m);
      s.est_err.push_back(o.est_err_m);
      s.ctl_err.push_back(o.ctl_err_m);
      s.v_down.push_back(o.v_down);
      s.v_rel.push_back(o.v_rel);
      if (o.t_detect >= 0) s.t_land.push_back(o.t_contact - o.t_detect);
    }
  }
  std::printf(
      "%-30s runs %3d landed %5.1f%% (hard %d missed %d aborted %d timeout %d; go-arounds %d) | "
      "err med %.3f p95 %.3f m | v_down med %.2f max %.2f | v_rel med %.2f | t_land med %.2f s\n",
      name, s.runs, 100.0 * s.landed / s.runs, s.hard, s.missed, s.aborted, s.timeout, s.go_arounds,
      Median(s.err), Quantile(s.err, 0.95), Median(s.v_down),
      s.v_down.empty() ? NAN : *std::max_element(s.v_down.begin(), s.v_down.end()), Median(s.v_rel),
      Median(s.t_land));
  std::printf(
      "%-30s   at the last frame: estimate error med %.3f p95 %.3f, estimate offset med %.3f "
      "p95 %.3f m\n",
      "", Median(s.est_err), Quantile(s.est_err, 0.95), Median(s.ctl_err),
      Quantile(s.ctl_err, 0.95));
  return s;
}

Summary Sweep(const test::AnalyticPassParams& P, std::uint64_t s0, int n, const char* name) {
  return SweepWith([&P](std::uint64_t) { return P; }, s0, n, name);
}

// Seeds: DECK_SEED0 (default 1) and DECK_RUNS (default 20) widen the sweep by hand;
// DECK_TRACE_SEED=N [DECK_TRACE_KMH=V] prints every frame of one run first.
std::uint64_t Seed0() {
  return std::getenv("DECK_SEED0") ? std::atoi(std::getenv("DECK_SEED0")) : 1;
}
int Runs() { return std::getenv("DECK_RUNS") ? std::atoi(std::getenv("DECK_RUNS")) : 20; }

// Floors for the suite (seeds 1..20; the full figures are in docs/control.md): the landed rate
// (on the deck, contact at most 1.0 m/s down), and for the landed runs the touchdown error and
// the contact speed medians.
void ExpectFloors(const Summary& s, const char* name, double min_landed, double max_err_med) {
  EXPECT_GE(static_cast<double>(s.landed) / s.runs, min_landed) << name;
  EXPECT_LE(Median(s.err), max_err_med) << name;
  EXPECT_LE(Median(s.v_down), 0.6) << name;
}

TEST(LandingClosedLoop, Speeds) {
  if (std::getenv("DECK_TRACE_SEED")) {
    test::AnalyticPassParams P;
    P.speed_m_s =
        (std::getenv("DECK_TRACE_KMH") ? std::atof(std::getenv("DECK_TRACE_KMH")) : 30.0) / 3.6;
    Fly(P, std::atoi(std::getenv("DECK_TRACE_SEED")), 25.0, true);
  }
  for (double kmh : {15.0, 30.0, 50.0}) {
    test::AnalyticPassParams P;
    P.speed_m_s = kmh / 3.6;
    char name[64];
    std::snprintf(name, sizeof(name), "%.0f km/h", kmh);
    const Summary s = Sweep(P, Seed0(), Runs(), name);
    ExpectFloors(s, name, kmh < 40 ? 0.95 : 0.85, kmh < 40 ? 0.12 : 0.2);
  }
}

TEST(LandingClosedLoop, TruckEventsAndWind) {
  // Braking at 3 m/s^2 then accelerating at 3 m/s^2, starting at a time set from the seed so
  // that the events fall in every phase (chase, alignment, descent).
  const Summary ev = SweepWith(
      [](std::uint64_t seed) {
        test::AnalyticPassParams P;
        P.speed_m_s = 30.0 / 3.6;
        const double t0 = 2.0 + 0.37 * static_cast<double>(seed % 11);
        P.events = {{t0, -3.0, 1.0}, {t0 + 2.5, 3.0, 1.0}};
        return P;
      },
      Seed0(), Runs(), "30 km/h truck events 3 m/s^2");
  ExpectFloors(ev, "events", 0.95, 0.12);
  test::AnalyticPassParams P;
  P.speed_m_s = 30.0 / 3.6;
  P.wind_w_m_s = Eigen::Vector3d(-3.5, 3.5, 0.0);  // 5 m/s from ahead-left
  P.gust_sigma_m_s = 1.0;
  const Summary w = Sweep(P, Seed0(), Runs(), "30 km/h wind 5 m/s + gusts 1 m/s");
  ExpectFloors(w, "wind", 0.95, 0.12);
}

}  // namespace
}  // namespace deck
