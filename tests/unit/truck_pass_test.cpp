// Closed-loop regression of the truck-pass simulator: a few fixed seeds must land, the same
// seed must give the same result, and the result must not depend on the number of threads.
#include "deck/sim/truck_pass.hpp"

#include <gtest/gtest.h>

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

// The closed loop at 15 km/h on fixed seeds: lands near the centre, fast, on every seed.
TEST(TruckPass, FixedSeedsLandAndRepeat) {
  const ScenarioParams p = ScenarioParams::Default();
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

}  // namespace
