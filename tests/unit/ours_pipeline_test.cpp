// The estimator-driven pipeline ("ours", deck/sim/ours_pipeline.hpp) in the closed-loop
// simulator: a few fixed seeds at 30 km/h on the quadrotor must land softly on the deck, and
// the controller switch must select it. The full figures (seeds 1..200) are in docs/control.md;
// these seeds are from the development range (1001..), not the evaluation's.
#include "deck/sim/ours_pipeline.hpp"

#include <gtest/gtest.h>

#include <string>

#include "deck/sim/truck_pass.hpp"

namespace {

using deck::sim::Controller;
using deck::sim::Outcome;
using deck::sim::RunResult;
using deck::sim::ScenarioParams;

TEST(OursPipeline, ParamsValidateNamingTheField) {
  std::string why;
  deck::sim::OursPipelineParams p;
  EXPECT_TRUE(p.IsValid(&why)) << why;
  p.velocity_boost_1_s = -1.0;
  EXPECT_FALSE(p.IsValid(&why));
  EXPECT_NE(why.find("velocity_boost_1_s"), std::string::npos) << why;
  p = deck::sim::OursPipelineParams();
  p.mission.guidance.contact_speed_m_s = 0.0;
  EXPECT_FALSE(p.IsValid(&why));
  EXPECT_NE(why.find("mission"), std::string::npos) << why;
  ScenarioParams s = ScenarioParams::ForSpeed(30.0);
  s.controller = Controller::kOurs;
  s.ours.center_sigma_px = 0.0;
  EXPECT_FALSE(s.IsValid(&why));
  EXPECT_NE(why.find("center_sigma_px"), std::string::npos) << why;
}

TEST(OursPipeline, StatesMapToTheSimulatorsMissionStates) {
  using deck::LandingState;
  using deck::MissionState;
  EXPECT_EQ(deck::sim::ToMissionState(LandingState::kSearch, false), MissionState::kHover);
  EXPECT_EQ(deck::sim::ToMissionState(LandingState::kSearch, true), MissionState::kTriggered);
  EXPECT_EQ(deck::sim::ToMissionState(LandingState::kDescend, false), MissionState::kServo);
  EXPECT_EQ(deck::sim::ToMissionState(LandingState::kLanded, false), MissionState::kDone);
  EXPECT_EQ(deck::sim::ToMissionState(LandingState::kAbort, false), MissionState::kAbort);
  EXPECT_STREQ(deck::sim::ToString(Controller::kOurs), "ours");
}

// Ours lands softly at 30 km/h on the quadrotor (where the paper's pipeline lands hard on
// every seed: contact at about 1.75 m/s). Three development seeds, about 4 s of CPU each.
TEST(OursPipeline, LandsSoftlyAt30KmhOnTheQuadrotor) {
  ScenarioParams p = ScenarioParams::ForSpeed(30.0);
  p.controller = Controller::kOurs;
  for (std::uint64_t seed : {1001u, 1002u, 1003u}) {
    const RunResult r = deck::sim::RunTruckPass(p, seed);
    EXPECT_EQ(r.pipeline, "ours");
    EXPECT_EQ(r.outcome, Outcome::kLanded) << "seed " << seed << ": " << r.detail;
    EXPECT_LT(r.v_rel_vertical_m_s, p.uav.gear_max_vertical_m_s) << "seed " << seed;
    EXPECT_LT(r.touchdown_error_m, 0.35) << "seed " << seed;
    EXPECT_LT(r.v_rel_horizontal_m_s, 0.8) << "seed " << seed;
  }
}

}  // namespace
