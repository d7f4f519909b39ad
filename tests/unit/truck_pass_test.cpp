// Closed-loop regression of the truck-pass simulator: a few fixed seeds must land, the same
// seed must give the same result, and the result must not depend on the number of threads.
#include "deck/sim/truck_pass.hpp"

#include <gtest/gtest.h>

#include <memory>
#include <string>
#include <vector>

namespace {

using deck::sim::Outcome;
using deck::sim::RunResult;
using deck::sim::ScenarioParams;

void ExpectSameRun(const RunResult& a, const RunResult& b) {
  EXPECT_EQ(a.seed, b.seed);
  EXPECT_EQ(a.outcome, b.outcome);
  EXPECT_EQ(a.detail, b.detail);
  EXPECT_EQ(a.frames, b.frames);
  EXPECT_EQ(a.frames_detected, b.frames_detected);
  EXPECT_DOUBLE_EQ(a.t_end_s, b.t_end_s);
  EXPECT_DOUBLE_EQ(a.touchdown_dx_m, b.touchdown_dx_m);
  EXPECT_DOUBLE_EQ(a.touchdown_dy_m, b.touchdown_dy_m);
  EXPECT_DOUBLE_EQ(a.v_rel_vertical_m_s, b.v_rel_vertical_m_s);
}

TEST(ScenarioParams, DefaultsAreValid) {
  std::string why;
  EXPECT_TRUE(ScenarioParams::Default().IsValid(&why)) << why;
  EXPECT_TRUE(ScenarioParams().IsValid(&why)) << why;
}

TEST(ScenarioParams, RejectsBadValuesNamingTheField) {
  std::string why;
  ScenarioParams p = ScenarioParams::Default();
  p.truck.speed_kmh = -1.0;
  EXPECT_FALSE(p.IsValid(&why));
  EXPECT_NE(why.find("speed_kmh"), std::string::npos) << why;

  p = ScenarioParams::Default();
  p.uav.tau_xy_s = 0.0;
  EXPECT_FALSE(p.IsValid(&why));
  EXPECT_NE(why.find("tau_xy_s"), std::string::npos) << why;

  p = ScenarioParams::Default();
  p.camera.jpeg_quality = 101;
  EXPECT_FALSE(p.IsValid(&why));
  EXPECT_NE(why.find("jpeg_quality"), std::string::npos) << why;

  p = ScenarioParams::Default();
  p.road.curvature_1_m = 0.5;
  EXPECT_FALSE(p.IsValid(&why));
  EXPECT_NE(why.find("curvature_1_m"), std::string::npos) << why;

  p = ScenarioParams::Default();
  p.truck.deck_from_front_m = 0.2;  // the deck would hang over the front
  EXPECT_FALSE(p.IsValid(&why));
  EXPECT_NE(why.find("deck"), std::string::npos) << why;
}

TEST(Quantiles, InterpolatesBetweenRanks) {
  const deck::sim::Quantiles q = deck::sim::ComputeQuantiles({4.0, 1.0, 3.0, 2.0, 5.0});
  EXPECT_EQ(q.n, 5);
  EXPECT_DOUBLE_EQ(q.median, 3.0);
  EXPECT_DOUBLE_EQ(q.p95, 4.8);
  EXPECT_DOUBLE_EQ(q.mean, 3.0);
  EXPECT_DOUBLE_EQ(q.max, 5.0);
  EXPECT_EQ(deck::sim::ComputeQuantiles({}).n, 0);
}

TEST(Summarize, CountsOutcomesAndDetails) {
  std::vector<RunResult> rs(4);
  rs[0].outcome = Outcome::kLanded;
  rs[0].detail = "deck";
  rs[0].time_to_land_s = 3.0;
  rs[0].touchdown_error_m = 0.1;
  rs[1] = rs[0];
  rs[1].touchdown_error_m = 0.3;
  rs[2].outcome = Outcome::kAborted;
  rs[2].detail = "target lost";
  rs[3].outcome = Outcome::kMissed;
  rs[3].detail = "ground";
  const deck::sim::MonteCarloSummary s = deck::sim::Summarize(rs);
  EXPECT_EQ(s.runs, 4);
  EXPECT_EQ(s.landed, 2);
  EXPECT_EQ(s.aborted, 1);
  EXPECT_EQ(s.missed, 1);
  EXPECT_DOUBLE_EQ(s.landed_rate, 0.5);
  EXPECT_DOUBLE_EQ(s.touchdown_error_m.median, 0.2);
  ASSERT_EQ(s.by_detail.size(), 3u);
  EXPECT_EQ(s.by_detail[0].first, "aborted: target lost");
}

// The first simulator (every later effect off) at 15 km/h on fixed seeds: lands near the
// centre, fast, on every seed.
TEST(TruckPass, FixedSeedsLandAndRepeat) {
  ScenarioParams p = ScenarioParams::Default();
  p.DisableNewEffects();
  const std::vector<RunResult> serial = deck::sim::RunMonteCarlo(p, 1, 3, 1);
  ASSERT_EQ(serial.size(), 3u);
  for (const RunResult& r : serial) {
    SCOPED_TRACE("seed " + std::to_string(r.seed));
    EXPECT_EQ(r.outcome, Outcome::kLanded) << r.detail;
    EXPECT_LT(r.touchdown_error_m, 0.35);
    EXPECT_GT(r.time_to_land_s, 0.5);
    EXPECT_LT(r.time_to_land_s, 6.0);
    EXPECT_GT(r.detection_rate, 0.8);
    EXPECT_LT(r.v_rel_horizontal_m_s, 0.6);
  }
  // Same seeds on two threads: identical results, in seed order.
  const std::vector<RunResult> parallel = deck::sim::RunMonteCarlo(p, 1, 3, 2);
  ASSERT_EQ(parallel.size(), 3u);
  for (size_t i = 0; i < serial.size(); ++i) ExpectSameRun(serial[i], parallel[i]);
}

// The score is not fooled: a truck that never comes (it starts far away and the run is short)
// is a time-out, never a landing.
TEST(TruckPass, NoTruckIsATimeout) {
  ScenarioParams p = ScenarioParams::Default();
  p.truck.lead_time_s = 20.0;
  p.max_time_s = 1.0;
  const RunResult r = deck::sim::RunTruckPass(p, 5);
  EXPECT_EQ(r.outcome, Outcome::kTimeout);
  EXPECT_EQ(r.frames_detected, 0);
  EXPECT_LT(r.t_trigger_s, 0.0);
}

// The realistic default (quadrotor) with wind, turbulence, gusts and truck events: the run
// records the vehicle, the draws and the contact, and is the same for any number of threads.
TEST(TruckPass, QuadrotorInWindWithEventsRepeatsAcrossThreads) {
  ScenarioParams p = ScenarioParams::Default();
  p.wind.mean_m_s = 5.0;
  p.wind.turbulence = deck::sim::Turbulence::kModerate;
  p.wind.gusts = true;
  p.truck.events.enabled = true;
  p.max_time_s = 12.0;  // bounds the cost of a run that would hover on
  std::string why;
  ASSERT_TRUE(p.IsValid(&why)) << why;
  const std::vector<RunResult> one = deck::sim::RunMonteCarlo(p, 11, 2, 1);
  const std::vector<RunResult> two = deck::sim::RunMonteCarlo(p, 11, 2, 2);
  for (size_t i = 0; i < one.size(); ++i) {
    SCOPED_TRACE("seed " + std::to_string(one[i].seed));
    ExpectSameRun(one[i], two[i]);
    EXPECT_DOUBLE_EQ(one[i].contact_tilt_rad, two[i].contact_tilt_rad);
    EXPECT_EQ(one[i].vehicle, "quadrotor");
    EXPECT_EQ(one[i].pipeline, "paper");
    EXPECT_GE(one[i].wind_speed_m_s, 4.0);
    EXPECT_LE(one[i].wind_speed_m_s, 6.0);
    EXPECT_EQ(one[i].truck_events.size(), 2u);
    EXPECT_GE(one[i].camera_latency_s, 0.03);
    EXPECT_GT(one[i].frames, 30);
    if (one[i].outcome == Outcome::kLanded || one[i].outcome == Outcome::kHard) {
      EXPECT_EQ(one[i].outcome == Outcome::kHard,
                one[i].v_rel_vertical_m_s > p.uav.gear_max_vertical_m_s);
      EXPECT_GT(one[i].v_rel_vertical_m_s, 0.0);
      EXPECT_LT(one[i].contact_tilt_rad, 0.6);
    }
  }
}

// A contact faster than the gear limit is "hard"; with the check off the same run lands.
TEST(TruckPass, FastDeckContactIsHard) {
  ScenarioParams p = ScenarioParams::Default();
  p.uav.gear_max_vertical_m_s = 0.2;  // far below the paper's final descent
  const RunResult hard = deck::sim::RunTruckPass(p, 2);
  p.uav.gear_check = false;
  const RunResult soft = deck::sim::RunTruckPass(p, 2);
  ASSERT_TRUE(soft.outcome == Outcome::kLanded) << soft.detail;
  EXPECT_EQ(hard.outcome, Outcome::kHard);
  EXPECT_DOUBLE_EQ(hard.t_end_s, soft.t_end_s);  // the scoring changed, not the run
  const deck::sim::MonteCarloSummary s = deck::sim::Summarize({hard, soft});
  EXPECT_EQ(s.hard, 1);
  EXPECT_EQ(s.landed, 1);
  EXPECT_DOUBLE_EQ(s.on_deck_rate, 1.0);
  EXPECT_EQ(s.contact_v_vertical_m_s.n, 2);
}

// The pipeline is a replaceable part: a probe that only hovers sees frames after the camera
// latency, lasers at their rate, odometry with the IMU attitude, and the nominal truck speed;
// the run times out (nothing else moves the UAV).
class ProbePipeline : public deck::sim::OnboardPipeline {
 public:
  struct Seen {
    int frames = 0, lasers = 0;
    double min_latency = 1e9, max_latency = 0.0, max_decision_lag = 0.0;
    double v_nominal = 0.0, max_abs_roll = 0.0;
    bool ordered = true;
  };
  explicit ProbePipeline(Seen* seen) : seen_(seen) {}
  void OnLaser(const deck::LaserReading& r) override {
    ++seen_->lasers;
    if (r.t_s < last_laser_) seen_->ordered = false;
    last_laser_ = r.t_s;
  }
  deck::sim::PipelineOutput OnFrame(const deck::sim::CameraFrame& f,
                                    const deck::sim::OnboardInput& in) override {
    ++seen_->frames;
    const double lat = in.t_available_s - f.t_exposure_s;
    seen_->min_latency = std::min(seen_->min_latency, lat);
    seen_->max_latency = std::max(seen_->max_latency, lat);
    seen_->max_decision_lag = std::max(seen_->max_decision_lag, in.t_decision_s - in.t_available_s);
    seen_->v_nominal = in.v_vehicle_nominal_w_m_s.norm();
    seen_->max_abs_roll = std::max(seen_->max_abs_roll, std::abs(in.odometry.roll_rad));
    EXPECT_EQ(f.image.width, 640);
    EXPECT_NEAR(in.odometry.p_w_m.z(), -4.0, 0.6);
    deck::sim::PipelineOutput out;
    out.status.state = deck::MissionState::kHover;
    return out;
  }
  std::string_view name() const override { return "probe"; }

 private:
  Seen* seen_;
  double last_laser_ = -1.0;
};

TEST(TruckPass, PipelineIsReplaceable) {
  ScenarioParams p = ScenarioParams::Default();
  p.max_time_s = 2.0;
  ProbePipeline::Seen seen;
  deck::sim::RunPlugins plugins;
  plugins.pipeline = [&seen](const deck::sim::PipelineSetup& setup) {
    EXPECT_EQ(setup.K.width, 640);
    EXPECT_GT(setup.deck.ring_outer_radius_m, 0.0);
    return std::make_unique<ProbePipeline>(&seen);
  };
  const RunResult r = deck::sim::RunTruckPass(p, 3, nullptr, &plugins);
  EXPECT_EQ(r.pipeline, "probe");
  EXPECT_EQ(r.outcome, Outcome::kTimeout);
  EXPECT_TRUE(seen.ordered);
  EXPECT_NEAR(seen.lasers, 200, 2);
  EXPECT_GT(seen.frames, 40);  // 30 Hz minus drops and busy frames
  EXPECT_GE(seen.min_latency, p.camera.latency_min_s - 1e-9);
  EXPECT_LE(seen.max_latency, p.camera.latency_max_s + p.camera.latency_jitter_s + 1.0 / 300.0);
  EXPECT_NEAR(seen.v_nominal, p.truck.speed_kmh / 3.6, 1e-9);
  EXPECT_GT(seen.max_decision_lag, 0.02);
  EXPECT_LT(seen.max_abs_roll, 0.05);  // hovering level, IMU noise only
  EXPECT_EQ(r.frames, seen.frames);
}

}  // namespace

// A run that can no longer land (still hovering, the truck gone) ends early as a time-out.
namespace {
TEST(TruckPass, EndsOnceTheTruckHasPassed) {
  ScenarioParams p = ScenarioParams::Default();
  ProbePipeline::Seen seen;
  deck::sim::RunPlugins plugins;
  plugins.pipeline = [&seen](const deck::sim::PipelineSetup&) {
    return std::make_unique<ProbePipeline>(&seen);
  };
  const RunResult r = deck::sim::RunTruckPass(p, 3, nullptr, &plugins);
  EXPECT_EQ(r.outcome, Outcome::kTimeout);
  EXPECT_EQ(r.detail, "truck passed");
  // Front 1.5 s away at 4.2 m/s, then 3 m of truck and 15 m: about 6 s, not max_time_s.
  EXPECT_GT(r.t_end_s, 4.0);
  EXPECT_LT(r.t_end_s, 8.0);
}
}  // namespace
