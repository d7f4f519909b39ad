// Zero heap allocations per frame in the estimator and the guidance once constructed: the level
// view and the ring fix, every DeckEstimator update and prediction, the level-feature servo and
// RendezvousMission::Step, over an analytic truck pass. See
// tests/robustness/counting_allocator.hpp.
#include <gtest/gtest.h>

#include <vector>

#include "analytic_pass.hpp"
#include "counting_allocator.hpp"
#include "deck/estimate/deck_estimator.hpp"
#include "deck/guidance/landing_mission.hpp"
#include "deck/guidance/level_servo.hpp"

namespace deck {
namespace {

using test::AllocCounter;

TEST(AllocControl, CounterSeesAllocations) {
  EXPECT_TRUE(AllocCounter::SelfTest()) << "the replaced operator new / malloc is not in effect";
}

TEST(AllocControl, EstimatorAndGuidanceAllocateNothingPerFrame) {
  // Record a pass first (the generator allocates), then replay it through the pipeline.
  test::AnalyticPassParams P;
  P.speed_m_s = 30.0 / 3.6;
  test::AnalyticPass pass(P, 3);
  std::vector<test::PassFrame> frames;
  while (pass.t() < 9.0) {
    frames.push_back(pass.NextFrame());
    test::TruthPursuit(&pass, frames.back(), frames.back().t_s < 6.0 ? 2.0 : 0.8, 0.0);
  }
  DeckEstimatorParams ep;
  ep.ring_radius_m = P.ring_radius_m;
  DeckEstimator est(ep);
  RendezvousMission mission;
  LevelServoParams lp;
  lp.ring_radius_m = P.ring_radius_m;
  int used = 0, guided = 0;
  auto run = [&](const test::PassFrame& f) {
    for (const test::LaserSample& l : f.lasers) {
      est.Predict(l.t_s, l.v_uav_odom_w);
      est.UpdateNadirRange(l.range_m, l.R_w_body_meas);
    }
    est.Predict(f.t_s, f.v_uav_odom_w);
    if (f.ellipse_ok) {
      used += est.UpdateEllipse(f.ellipse_px, f.visible_fraction, f.R_w_cam_meas, f.R_w_body_meas)
                  .used();
      LevelServoInput li;
      li.deck_px = f.ellipse_px;
      li.R_w_cam = f.R_w_cam_meas;
      li.R_w_body = f.R_w_body_meas;
      ComputeLevelServo(lp, P.K, li);
    } else if (f.center_ok) {
      est.UpdateCenter(f.center_u_px, f.center_v_px, 2.0, f.R_w_cam_meas, f.R_w_body_meas);
    }
    RendezvousMissionInput in;
    in.t_s = f.t_s;
    in.estimate = est.PredictAt(f.t_s + 0.085, f.v_uav_odom_w);
    in.v_uav_w_m_s = f.v_uav_odom_w;
    in.yaw_rad = f.yaw_odom_rad;
    guided += mission.Step(in).state != LandingState::kSearch;
  };
  const size_t warm = frames.size() / 3;
  for (size_t i = 0; i < warm; ++i) run(frames[i]);
  AllocCounter::Start();
  for (size_t i = warm; i < frames.size(); ++i) run(frames[i]);
  AllocCounter::Stop();
  EXPECT_GT(used, 50);
  EXPECT_GT(guided, 50);
  EXPECT_EQ(AllocCounter::news(), 0) << "operator new called per frame";
  if (AllocCounter::malloc_counted()) {
    EXPECT_EQ(AllocCounter::mallocs(), 0)
        << "malloc-level allocations per frame (" << AllocCounter::bytes() << " bytes)";
  }
  if (AllocCounter::news() != 0 || (AllocCounter::malloc_counted() && AllocCounter::mallocs()))
    AllocCounter::PrintStacks();
}

}  // namespace
}  // namespace deck
