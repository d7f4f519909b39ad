// Guidance: the closing law, the descent profile and cone, the gimbal aim, the level-feature
// servo and the RendezvousMission state machine on scripted estimates.
#include <gtest/gtest.h>

#include <Eigen/Geometry>
#include <algorithm>
#include <cmath>

#include "deck/estimate/level_view.hpp"
#include "deck/guidance/landing_mission.hpp"
#include "deck/guidance/level_servo.hpp"
#include "deck/guidance/rendezvous.hpp"
#include "deck/servo/ibvs.hpp"

namespace deck {
namespace {

constexpr double kPi = 3.14159265358979323846;

DeckEstimate Estimate(const Eigen::Vector3d& p_rel, const Eigen::Vector3d& v_deck, double t = 0) {
  DeckEstimate e;
  e.initialized = e.valid = true;
  e.t_s = t;
  e.p_rel_w_m = p_rel;
  e.v_deck_w_m_s = v_deck;
  e.tracked_s = 1.0;
  e.covariance = EstimatorCovariance::Identity() * 1e-3;
  return e;
}

TEST(Rendezvous, ParamsNameTheField) {
  std::string why;
  RendezvousParams p;
  EXPECT_TRUE(p.IsValid(&why)) << why;
  p.brake_accel_m_s2 = 0;
  EXPECT_FALSE(p.IsValid(&why));
  EXPECT_NE(why.find("brake_accel_m_s2"), std::string::npos);
  p = RendezvousParams();
  p.contact_speed_m_s = 3.0;  // above descent_speed_m_s
  EXPECT_FALSE(p.IsValid(&why));
  EXPECT_NE(why.find("contact_speed_m_s"), std::string::npos);
  p = RendezvousParams();
  p.approach_height_m = 0.1;  // below the contact height
  EXPECT_FALSE(p.IsValid(&why));
  RendezvousMissionParams m;
  EXPECT_TRUE(m.IsValid(&why)) << why;
  m.max_attempts = 0;
  EXPECT_FALSE(m.IsValid(&why));
  EXPECT_NE(why.find("max_attempts"), std::string::npos);
  LevelServoParams l;
  EXPECT_TRUE(l.IsValid(&why));
  l.lambda_1_s = -1;
  EXPECT_FALSE(l.IsValid(&why));
  EXPECT_NE(why.find("lambda_1_s"), std::string::npos);
}

// The closing speed is proportional near the target and never faster than what braking at
// brake_accel_m_s2 after the response lag stops at the target.
TEST(Rendezvous, ClosingLawBrakesInTime) {
  RendezvousParams p;
  EXPECT_EQ(ClosingVelocity(p, Eigen::Vector2d::Zero()).norm(), 0.0);
  double prev = 0.0;
  for (double d = 0.01; d < 60.0; d *= 1.2) {
    const Eigen::Vector2d e(d * 0.6, d * 0.8);
    const Eigen::Vector2d u = ClosingVelocity(p, e);
    const double s = u.norm();
    EXPECT_NEAR(u.normalized().dot(e.normalized()), 1.0, 1e-12);
    EXPECT_GE(s, prev - 1e-12);
    EXPECT_LE(s, p.max_closing_speed_m_s + 1e-12);
    EXPECT_LE(s, p.position_gain_1_s * d + 1e-12);
    // Lag then braking: the distance needed is at most the distance left.
    EXPECT_LE(s * p.response_lag_s + s * s / (2.0 * p.brake_accel_m_s2), d + 1e-9) << d;
    prev = s;
  }
}

TEST(Rendezvous, DescentProfileMeetsTheContactSpeed) {
  RendezvousParams p;
  EXPECT_NEAR(DescentSpeed(p, p.contact_height_m), p.contact_speed_m_s, 1e-12);
  EXPECT_LT(p.contact_speed_m_s, 1.0);  // the default landing-gear limit
  double prev = 0.0;
  for (double h = 0.0; h < 5.0; h += 0.05) {
    const double v = DescentSpeed(p, h);
    EXPECT_GE(v, p.contact_speed_m_s - 1e-12);
    EXPECT_LE(v, p.descent_speed_m_s + 1e-12);
    EXPECT_GE(v, prev - 1e-12);
    prev = v;
  }
  EXPECT_NEAR(ApproachHeight(p, 0.0), p.approach_height_m, 1e-12);
  EXPECT_NEAR(ApproachHeight(p, 15.0), 15.0 * std::tan(p.view_elevation_rad), 1e-9);
  EXPECT_NEAR(ApproachHeight(p, 1e3), p.max_approach_height_m, 1e-12);
  // The target trails a moving deck at the approach height, and is the centre at contact.
  const Eigen::Vector2d v(8.0, 0.0);
  EXPECT_NEAR(TargetOffset(p, p.approach_height_m, v).x(), -p.approach_behind_m, 1e-12);
  EXPECT_NEAR(TargetOffset(p, p.contact_height_m, v).norm(), 0.0, 1e-12);
  EXPECT_NEAR(TargetOffset(p, p.approach_height_m, Eigen::Vector2d(0.5, 0.0)).norm(), 0.0, 1e-12);
}

TEST(Rendezvous, GuidanceMatchesTheDeckAndDescendsOnlyInTheCone) {
  RendezvousParams p;
  GuidanceInput in;
  EXPECT_FALSE(ComputeGuidance(p, GuidancePhase::kDescend, in).ok);  // no estimate
  const Eigen::Vector3d v_deck(8.0, 0.5, 0.0);
  in.v_uav_w_m_s = v_deck;
  in.yaw_rad = std::atan2(0.5, 8.0);
  // On the target point (behind the deck by the glide offset at this height): deck's velocity.
  const double h = 1.2;
  const Eigen::Vector2d off = TargetOffset(p, h, v_deck.head<2>());
  in.estimate = Estimate(Eigen::Vector3d(-off.x(), -off.y(), h), v_deck);
  GuidanceCommand c = ComputeGuidance(p, GuidancePhase::kDescend, in);
  ASSERT_TRUE(c.ok);
  EXPECT_LT((c.v_w_m_s.head<2>() - v_deck.head<2>()).norm(), 1e-9);
  EXPECT_TRUE(c.in_cone);
  EXPECT_NEAR(c.v_w_m_s.z(), DescentSpeed(p, h), 1e-9);
  EXPECT_NEAR(c.yaw_rate_rad_s, 0.0, 1e-9);
  // The body-frame command is the world one turned by the yaw.
  EXPECT_NEAR(c.v_body_m_s.head<2>().norm(), c.v_w_m_s.head<2>().norm(), 1e-9);
  EXPECT_NEAR(c.v_body_m_s.y(), 0.0, 1e-9);
  // 1 m to the side at 1.2 m: outside the cone, hold the height, close towards the deck.
  in.estimate = Estimate(Eigen::Vector3d(-off.x(), 1.0 - off.y(), h), v_deck);
  c = ComputeGuidance(p, GuidancePhase::kDescend, in);
  EXPECT_FALSE(c.in_cone);
  EXPECT_NEAR(c.v_w_m_s.z(), 0.0, 1e-12);
  EXPECT_GT(c.v_w_m_s.y(), v_deck.y());
  // ... below the commit height the descent goes on all the same.
  in.estimate = Estimate(Eigen::Vector3d(0.0, 1.0, 0.3), v_deck);
  EXPECT_GT(ComputeGuidance(p, GuidancePhase::kDescend, in).v_w_m_s.z(), 0.0);
  // Too fast relative to the deck: outside the cone.
  in.estimate = Estimate(Eigen::Vector3d(-off.x(), -off.y(), h), v_deck);
  in.v_uav_w_m_s = v_deck + Eigen::Vector3d(2.0, 0.0, 0.0);
  EXPECT_FALSE(ComputeGuidance(p, GuidancePhase::kDescend, in).in_cone);
  // Approach below the approach height climbs; go-around too.
  in.v_uav_w_m_s = v_deck;
  in.estimate = Estimate(Eigen::Vector3d(0.0, 0.0, 0.8), v_deck);
  EXPECT_LT(ComputeGuidance(p, GuidancePhase::kApproach, in).v_w_m_s.z(), 0.0);
  EXPECT_LT(ComputeGuidance(p, GuidancePhase::kGoAround, in).v_w_m_s.z(), 0.0);
  EXPECT_GE(ComputeGuidance(p, GuidancePhase::kGoAround, in).v_w_m_s.z(), -p.climb_speed_m_s);
  // A deck far ahead: the closing speed is capped, the total speed saturated to the limit.
  in.estimate = Estimate(Eigen::Vector3d(40.0, 0.0, 3.0), Eigen::Vector3d(14.0, 0.0, 0.0));
  c = ComputeGuidance(p, GuidancePhase::kApproach, in);
  EXPECT_TRUE(c.saturated);
  EXPECT_NEAR(c.v_w_m_s.head<2>().norm(), p.max_horizontal_m_s, 1e-9);
  EXPECT_GT(c.target_height_m, p.approach_height_m);  // climbs to see a far deck
  // Yaw turns towards the deck's heading.
  in.yaw_rad = 0.3;
  EXPECT_LT(ComputeGuidance(p, GuidancePhase::kApproach, in).yaw_rate_rad_s, 0.0);
}

TEST(Rendezvous, GimbalAimsAtTheDeck) {
  const Eigen::Vector3d t_bc(0.1, 0.0, 0.1);
  const double lo = -kPi / 2, hi = 0.35;
  // 3 m ahead, 2 m below the body (1.9 m below the camera, 2.9 m ahead of it).
  EXPECT_NEAR(GimbalAimPitch({3.0, 0.0, 2.0}, 0.0, t_bc, lo, hi), std::atan2(-1.9, 2.9), 1e-12);
  // The same deck in a world where the UAV is yawed by 90 deg: the deck is then to its side.
  EXPECT_NEAR(GimbalAimPitch({0.0, 3.0, 2.0}, kPi / 2, t_bc, lo, hi), std::atan2(-1.9, 2.9), 1e-9);
  EXPECT_NEAR(GimbalAimPitch({0.0, 0.0, 2.0}, 0.0, t_bc, lo, hi), lo, 1e-12);   // below/behind
  EXPECT_NEAR(GimbalAimPitch({1.0, 0.0, -3.0}, 0.0, t_bc, lo, hi), hi, 1e-12);  // well above
}

// The level features decay exponentially whatever the gimbal pitch and the body attitude.
TEST(LevelServo, ExponentialDecayIndependentOfTheGimbal) {
  const CameraIntrinsics K{380.0, 380.0, 320.0, 180.0, 640, 360};
  LevelServoParams p;
  p.ring_radius_m = 0.525;
  for (double pitch_deg : {-25.0, -50.0, -85.0}) {
    // Kinematic loop: the body follows the command exactly; the deck moves at v_deck.
    Eigen::Vector3d uav(0, 0, -3.0), deck(2.5, 0.4, 0.0);
    const Eigen::Vector3d v_deck(6.0, 0.0, 0.0);
    const double dt = 1.0 / 30.0;
    double e0 = -1.0, e1 = 0.0;
    for (int k = 0; k < 30; ++k) {
      const Eigen::Matrix3d R_w_body = BodyAttitude(0.1 * std::sin(k * 0.3), -0.05, 0.0);
      const double joint = pitch_deg * kPi / 180.0 + 0.05;
      const Eigen::Matrix3d R_w_cam = CameraAttitude(R_w_body, {0.0, joint, 0.0});
      Ellipse e;
      ASSERT_TRUE(ProjectLevelCircle(deck - (uav + R_w_body * p.t_body_cam_m), p.ring_radius_m, K,
                                     R_w_cam, &e));
      LevelServoInput in;
      in.deck_px = e;
      in.R_w_cam = R_w_cam;
      in.R_w_body = R_w_body;
      in.v_ff_body_m_s = v_deck;
      const LevelServoCommand c = ComputeLevelServo(p, K, in);
      ASSERT_TRUE(c.ok);
      if (e0 < 0) e0 = c.error_m.norm();
      e1 = c.error_m.norm();
      uav += dt * c.v_body_m_s;
      deck += dt * v_deck;
    }
    // 1 s at lambda: exp(-lambda * 29 dt) of the start.
    EXPECT_NEAR(e1 / e0, std::exp(-p.lambda_1_s * 29 * dt), 0.01) << pitch_deg;
  }
  LevelServoInput bad;
  bad.deck_px = {320, 180, -1, 10, 0};
  EXPECT_FALSE(ComputeLevelServo(p, K, bad).ok);
}

// --- the mission on scripted estimates --------------------------------------------------------

struct Script {
  RendezvousMission mission;
  double t = 0.0;
  explicit Script(const RendezvousMissionParams& p = RendezvousMissionParams()) : mission(p) {}
  const RendezvousMissionOutput& Step(const DeckEstimate& e, const Eigen::Vector3d& v_uav,
                                      double nadir = NAN, double altitude = 4.0) {
    RendezvousMissionInput in;
    in.t_s = t;
    in.estimate = e;
    in.v_uav_w_m_s = v_uav;
    in.altitude_m = altitude;
    in.nadir_range_m = nadir;
    t += 1.0 / 30.0;
    return mission.Step(in);
  }
};

TEST(RendezvousMission, SearchApproachDescendLand) {
  Script s;
  const Eigen::Vector3d v(6.0, 0.0, 0.0);
  EXPECT_EQ(s.Step(DeckEstimate{}, Eigen::Vector3d::Zero()).state, LandingState::kSearch);
  EXPECT_NEAR(s.mission.last().gimbal_pitch_rad, RendezvousMissionParams().search_pitch_rad, 0);
  EXPECT_EQ(s.mission.last().v_body_m_s.norm(), 0.0);
  // A deck 3 m ahead: approach.
  EXPECT_EQ(s.Step(Estimate({3.0, 0.0, 2.0}, v), Eigen::Vector3d::Zero()).state,
            LandingState::kApproach);
  EXPECT_GE(s.mission.last().t_first_track_s, 0.0);
  EXPECT_GT(s.mission.last().v_body_m_s.x(), 6.0);
  EXPECT_GT(s.mission.last().gimbal_pitch_rad, -kPi / 2);  // aims ahead
  // On the target, matched: descend after align_hold_s.
  const RendezvousParams g;
  const Eigen::Vector2d off = TargetOffset(g, 2.0, v.head<2>());
  int steps = 0;
  while (s.Step(Estimate({-off.x(), 0.0, 2.0}, v), v).state == LandingState::kApproach &&
         steps < 30)
    ++steps;
  EXPECT_EQ(s.mission.state(), LandingState::kDescend);
  EXPECT_EQ(s.mission.last().attempts, 1);
  EXPECT_GT(s.mission.last().v_body_m_s.z(), 0.0);
  // Near the deck, looking down; contact needs contact_confirm readings.
  s.Step(Estimate({0.0, 0.0, 0.5}, v), v, 0.5);
  EXPECT_NEAR(s.mission.last().gimbal_pitch_rad, -kPi / 2, 1e-12);
  EXPECT_EQ(s.Step(Estimate({0.0, 0.0, 0.16}, v), v, 0.16).state, LandingState::kDescend);
  EXPECT_EQ(s.Step(Estimate({0.0, 0.0, 0.16}, v), v, 0.16).state, LandingState::kLanded);
  EXPECT_TRUE(s.mission.last().motors_off);
  EXPECT_EQ(s.Step(Estimate({0.0, 0.0, 2.0}, v), v).state, LandingState::kLanded);  // terminal
}

TEST(RendezvousMission, GoAroundOnLossAndAbortAfterTheAttempts) {
  RendezvousMissionParams p;
  p.max_attempts = 2;
  Script s(p);
  const Eigen::Vector3d v(6.0, 0.0, 0.0);
  const RendezvousParams g;
  auto over = [&](double h) {
    const Eigen::Vector2d off = TargetOffset(g, h, v.head<2>());
    return Estimate({-off.x(), 0.0, h}, v);
  };
  s.Step(over(2.0), v);
  for (int i = 0; i < 10; ++i) s.Step(over(2.0), v);
  ASSERT_EQ(s.mission.state(), LandingState::kDescend);
  // Vision lost above the commit height for lost_goaround_s: go around, climb.
  DeckEstimate lost = over(1.2);
  lost.since_vision_s = p.lost_goaround_s + 0.1;
  EXPECT_EQ(s.Step(lost, v).state, LandingState::kGoAround);
  EXPECT_EQ(s.mission.last().last_go_around, GoAroundReason::kLost);
  EXPECT_LT(s.mission.last().v_body_m_s.z(), 0.0);
  // Re-acquired at the approach height, aligned: second descent.
  for (int i = 0; i < 10; ++i) s.Step(over(2.0), v);
  ASSERT_EQ(s.mission.state(), LandingState::kDescend);
  EXPECT_EQ(s.mission.last().attempts, 2);
  // Off the cone low down: with the attempts used up, abort (climb).
  DeckEstimate off = Estimate({1.5, 0.0, 1.0}, v);
  EXPECT_EQ(s.Step(off, v).state, LandingState::kAbort);
  EXPECT_EQ(s.mission.last().abort_reason, LandingAbortReason::kTooManyAttempts);
  EXPECT_LT(s.mission.last().v_body_m_s.z(), 0.0);
  EXPECT_STRNE(ToString(LandingAbortReason::kTooManyAttempts), "?");
}

TEST(RendezvousMission, CommittedDescentBridgesABlindFinish) {
  Script s;
  const Eigen::Vector3d v(6.0, 0.0, 0.0);
  s.Step(Estimate({0.0, 0.0, 2.0}, v), v);
  for (int i = 0; i < 10; ++i) s.Step(Estimate({-0.3, 0.0, 2.0}, v), v);
  ASSERT_EQ(s.mission.state(), LandingState::kDescend);
  DeckEstimate blind = Estimate({0.0, 0.0, 0.4}, v);  // below the commit height
  blind.since_vision_s = 1.0;
  EXPECT_EQ(s.Step(blind, v).state, LandingState::kDescend);
  EXPECT_GT(s.mission.last().v_body_m_s.z(), 0.0);
  blind.since_vision_s = RendezvousMissionParams().max_blind_s + 0.1;
  EXPECT_EQ(s.Step(blind, v).state, LandingState::kGoAround);
  EXPECT_EQ(s.mission.last().last_go_around, GoAroundReason::kBlindTooLong);
}

TEST(RendezvousMission, LaserHandOffTimeBudgetAndBadInput) {
  RendezvousMissionParams p;
  p.max_mission_s = 1.0;
  RendezvousMission m(p);
  RendezvousMissionInput in;
  in.laser_triggered = true;
  in.v_prior_w_m_s = Eigen::Vector3d(4.0, 0.0, 0.0);
  double vx = 0.0;
  for (int i = 0; i < 30; ++i) {
    in.t_s = i / 30.0;
    const RendezvousMissionOutput& o = m.Step(in);
    EXPECT_EQ(o.state, LandingState::kSearch);
    EXPECT_GE(o.v_body_m_s.x(), vx - 1e-12);  // accelerating along the prior
    EXPECT_LE(o.v_body_m_s.x(), 4.0 + 1e-12);
    vx = o.v_body_m_s.x();
  }
  EXPECT_GT(vx, 1.0);
  EXPECT_GE(m.last().t_laser_start_s, 0.0);
  // A decreasing time is rejected, the command repeated.
  in.t_s = 0.5;
  EXPECT_TRUE(m.Step(in).input_rejected);
  // Time budget from the first track.
  in.estimate = Estimate({3.0, 0.0, 2.0}, {4.0, 0.0, 0.0});
  in.t_s = 2.0;
  EXPECT_EQ(m.Step(in).state, LandingState::kApproach);
  in.t_s = 3.1;
  EXPECT_EQ(m.Step(in).state, LandingState::kAbort);
  EXPECT_EQ(m.last().abort_reason, LandingAbortReason::kTimeBudget);
  RendezvousMission m2(p);
  in.t_s = 0.0;
  m2.RequestAbort();
  EXPECT_EQ(m2.Step(in).state, LandingState::kAbort);
  EXPECT_EQ(m2.last().abort_reason, LandingAbortReason::kCommanded);
}

TEST(RendezvousMission, SearchHoldsItsPointAndOnlyTheCrossTrackDuringTheHandOff) {
  RendezvousMissionParams p;
  p.hold_gain_1_s = 1.0;
  p.hold_max_speed_m_s = 2.0;
  RendezvousMission m(p);
  RendezvousMissionInput in;
  in.yaw_rad = 0.5 * kPi;  // nose along world +y: body x = world y, body y = -world x
  in.p_uav_w_m = Eigen::Vector3d(10.0, 20.0, -4.0);
  in.t_s = 0.0;
  EXPECT_NEAR(m.Step(in).v_body_m_s.norm(), 0.0, 1e-12);  // the hold point is where it starts
  // Blown 0.5 m to world +x and 0.3 m to world +y: back towards the point, world (-0.5, -0.3).
  in.p_uav_w_m = Eigen::Vector3d(10.5, 20.3, -4.0);
  in.t_s = 0.1;
  const Eigen::Vector3d v = m.Step(in).v_body_m_s;
  EXPECT_NEAR(v.x(), -0.3, 1e-9);  // body x = world y
  EXPECT_NEAR(v.y(), 0.5, 1e-9);   // body y = -world x
  EXPECT_EQ(v.z(), 0.0);
  // Far off: capped at hold_max_speed_m_s.
  in.p_uav_w_m = Eigen::Vector3d(20.0, 20.0, -4.0);
  in.t_s = 0.2;
  EXPECT_NEAR(m.Step(in).v_body_m_s.norm(), 2.0, 1e-9);
  // Laser hand-off along world +x: the along-track part is the acceleration profile, the
  // cross-track offset (0.4 m to world +y) is still held.
  in.p_uav_w_m = Eigen::Vector3d(15.0, 20.4, -4.0);
  in.laser_triggered = true;
  in.v_prior_w_m_s = Eigen::Vector3d(4.0, 0.0, 0.0);
  in.t_s = 0.3;
  m.Step(in);
  in.t_s = 0.8;
  const RendezvousMissionOutput& o = m.Step(in);
  const double a = std::min(p.laser_start_accel_m_s2, 16.0 / (2.0 * p.deck_behind_at_trigger_m));
  EXPECT_NEAR(-o.v_body_m_s.y(), a * 0.5, 1e-9);  // world x: the profile, not pulled back
  EXPECT_NEAR(o.v_body_m_s.x(), -0.4, 1e-9);      // world y: held
  // Without an odometry position the hover is a zero-velocity set-point, as before.
  RendezvousMission m2(p);
  RendezvousMissionInput in2;
  in2.t_s = 0.0;
  m2.Step(in2);
  in2.t_s = 0.1;
  EXPECT_EQ(m2.Step(in2).v_body_m_s.norm(), 0.0);
  RendezvousMissionParams bad = p;
  bad.hold_gain_1_s = -1.0;
  EXPECT_FALSE(bad.IsValid(nullptr));
}

}  // namespace
}  // namespace deck
