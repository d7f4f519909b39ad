// Mission state machine: every transition, the aborts, the multiplexer and t_a.
#include "deck/mission/mission.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>

namespace {

using deck::AbortReason;
using deck::CommandSource;
using deck::MissionState;

constexpr double kDt = 1.0 / 30.0;

// Drives a Mission with a default, safe input; each test edits `in` between steps.
struct Driver {
  explicit Driver(const deck::MissionParams& p = {}) : m(p) {
    in.altitude_m = 4.0;
    in.nadir_range_m = 4.0;
    in.v_vehicle_body_m_s = {3.0, 0.0, 0.0};
  }
  deck::MissionOutput Step() {
    in.t_s = t;
    t += kDt;
    return out = m.Step(in);
  }
  // Steps until the state differs from `s` or n steps ran.
  deck::MissionOutput StepWhile(MissionState s, int n) {
    for (int i = 0; i < n && m.state() == s; ++i) Step();
    return out;
  }
  void Servo(bool ok, double err = 0.1) {
    in.deck_detected = ok;
    in.servo_ok = ok;
    in.servo_v_body_m_s = {3.2, 0.1, 0.4};
    in.servo_yaw_rate_rad_s = 0.05;
    in.servo_error_norm = err;
  }
  // HOVER -> TRIGGERED (laser) -> CATCH_UP -> SERVO (re-detection once the UAV, measured by
  // odometry, flies at the vehicle's speed).
  void ToServo() {
    Step();
    in.laser_triggered = true;
    Step();
    Step();
    in.v_uav_body_m_s = in.v_vehicle_body_m_s;
    Servo(true);
    StepWhile(MissionState::kCatchUp, 10);
  }
  deck::Mission m;
  deck::MissionInput in;
  deck::MissionOutput out;
  double t = 0.0;
};

TEST(Mission, HoverUntilTriggered) {
  Driver d;
  for (int i = 0; i < 30; ++i) {
    EXPECT_EQ(d.Step().state, MissionState::kHover);
    EXPECT_EQ(d.out.source, CommandSource::kHover);
    EXPECT_EQ(d.out.v_body_m_s[0], 0.0);
  }
}

TEST(Mission, LaserTriggerThenCatchUp) {
  Driver d;
  d.Step();
  d.in.laser_triggered = true;
  deck::MissionOutput o = d.Step();
  EXPECT_EQ(o.state, MissionState::kTriggered);
  EXPECT_TRUE(o.transitioned);
  EXPECT_EQ(o.trigger, deck::TriggerSource::kLaser);
  EXPECT_GT(o.t_a_s, 0.0);
  EXPECT_EQ(o.source, CommandSource::kCatchUp);
  EXPECT_NEAR(o.v_body_m_s[0], 3.0 + d.m.params().catch_up_extra_speed_m_s, 1e-12);
  o = d.Step();
  EXPECT_EQ(o.state, MissionState::kCatchUp);
  EXPECT_EQ(o.previous, MissionState::kTriggered);
}

TEST(Mission, VisionTriggerNeedsConsecutiveDetections) {
  Driver d;
  d.in.deck_detected = true;
  d.Step();
  EXPECT_EQ(d.m.state(), MissionState::kHover);  // 1 of 2
  d.in.deck_detected = false;
  d.Step();
  d.in.deck_detected = true;
  d.Step();
  EXPECT_EQ(d.m.state(), MissionState::kHover);
  d.Step();
  EXPECT_EQ(d.m.state(), MissionState::kTriggered);
  EXPECT_EQ(d.out.trigger, deck::TriggerSource::kVision);

  deck::MissionParams p;
  p.vision_trigger = false;
  p.laser_trigger = false;
  Driver off(p);
  off.in.deck_detected = true;
  off.in.laser_triggered = true;
  for (int i = 0; i < 10; ++i) EXPECT_EQ(off.Step().state, MissionState::kHover);
}

TEST(Mission, CatchUpSwitchesOnRedetection) {
  deck::MissionParams p;
  p.catch_up_switch = deck::CatchUpSwitch::kVision;
  Driver d(p);
  d.Step();
  d.in.laser_triggered = true;
  d.Step();
  d.Step();
  ASSERT_EQ(d.m.state(), MissionState::kCatchUp);
  d.in.v_uav_body_m_s = {3.0, 0.0, 0.0};  // the UAV flies at the vehicle's speed
  d.Servo(true);
  d.Step();
  EXPECT_EQ(d.m.state(), MissionState::kCatchUp);  // 1 of 2
  EXPECT_GE(d.out.t_redetect_armed_s, 0.0);
  d.Step();
  EXPECT_EQ(d.m.state(), MissionState::kServo);
  EXPECT_EQ(d.out.source, CommandSource::kServo);
  EXPECT_EQ(d.out.v_body_m_s[0], 3.2);
  EXPECT_EQ(d.out.yaw_rate_rad_s, 0.05);
}

// The deck still in view from the pass (the vehicle goes under the UAV, which is still slow)
// is no re-detection: SERVO waits until the UAV has built up the vehicle's speed.
TEST(Mission, DeckSeenFromThePassIsNoRedetection) {
  deck::MissionParams p;
  p.catch_up_switch = deck::CatchUpSwitch::kVision;
  p.redetect_max_gain_m = 0.0;  // armed at the full vehicle speed
  Driver d(p);
  d.Step();
  d.in.laser_triggered = true;
  d.Servo(true);  // the deck is in view all the time
  d.Step();
  for (int i = 0; i < 90; ++i) {  // the UAV speeds up at 1.5 m/s^2, to 3 m/s in 2 s
    const double v_uav = std::min(3.0, 1.5 * i * kDt);
    d.in.v_uav_body_m_s = {v_uav, 0.0, 0.0};
    d.Step();
    if (v_uav < 3.0) {
      ASSERT_EQ(d.m.state(), MissionState::kCatchUp) << "v_uav " << v_uav;
      EXPECT_LT(d.out.t_redetect_armed_s, 0.0);
      EXPECT_EQ(d.out.source, CommandSource::kCatchUp);
    }
  }
  EXPECT_EQ(d.m.state(), MissionState::kServo);
  // Armed at 3 m/s (2 s after the trigger, ~0.05 s of slack from the 30 Hz steps).
  EXPECT_NEAR(d.m.last().t_redetect_armed_s, 2.0, 2 * kDt);
  // Allowing the deck to gain 0.45 m more arms earlier: at 3 - sqrt(2 * 2.5 * 0.45) = 1.5 m/s.
  p.redetect_max_gain_m = 0.45;
  Driver h(p);
  h.Step();
  h.in.laser_triggered = true;
  h.Servo(true);
  h.Step();
  for (int i = 0; i < 90 && h.m.state() != MissionState::kServo; ++i) {
    h.in.v_uav_body_m_s = {std::min(3.0, 1.5 * i * kDt), 0.0, 0.0};
    h.Step();
  }
  EXPECT_EQ(h.m.state(), MissionState::kServo);
  EXPECT_NEAR(h.out.t_redetect_armed_s, 1.0, 2 * kDt);
  // Speed away from the vehicle's direction does not count.
  Driver s(deck::MissionParams{p});
  s.Step();
  s.in.laser_triggered = true;
  s.Servo(true);
  s.in.v_uav_body_m_s = {0.0, 5.0, 0.0};
  for (int i = 0; i < 30; ++i) s.Step();
  EXPECT_EQ(s.m.state(), MissionState::kCatchUp);
}

// Without a measured UAV velocity the hand-over waits for the modelled speed-match time;
// a large redetect_max_gain_m gives the old rule (the deck seen at once counts).
TEST(Mission, UnmeasuredSpeedUsesTheModelledTime) {
  deck::MissionParams p;
  p.catch_up_switch = deck::CatchUpSwitch::kVision;
  p.redetect_max_gain_m = 0.0;
  const double t_speed = deck::ComputeCatchUpSpeedTime(p, 3.0);
  EXPECT_NEAR(t_speed, p.command_delay_s + 3.0 / p.accel_m_s2, 1e-12);  // no hold at 3 m/s
  Driver d(p);
  d.Step();
  d.in.laser_triggered = true;
  d.Servo(true);
  d.Step();
  const double t0 = d.out.t_trigger_s;
  d.StepWhile(MissionState::kTriggered, 2);
  d.StepWhile(MissionState::kCatchUp, 1000);
  ASSERT_EQ(d.m.state(), MissionState::kServo);
  EXPECT_GE(d.in.t_s - t0, t_speed);
  EXPECT_LT(d.in.t_s - t0, t_speed + 3 * kDt);

  p.redetect_max_gain_m = 100.0;  // the deck may run away: the old rule
  Driver z(p);
  z.Step();
  z.in.laser_triggered = true;
  z.Servo(true);
  z.Step();
  z.Step();  // CATCH_UP
  z.Step();  // 1 of 2
  EXPECT_EQ(z.m.state(), MissionState::kCatchUp);
  z.Step();
  EXPECT_EQ(z.m.state(), MissionState::kServo);
}

// A slow vehicle sensed by its cab, the deck 2 m behind: the UAV waits for it, then flies
// off so that it reaches the vehicle's speed level with the deck (ComputeCatchUpHold).
TEST(Mission, CatchUpHoldsForADeckStillBehind) {
  deck::MissionParams p;
  p.deck_ahead_at_trigger_m = -2.0;
  Driver d(p);
  d.in.v_vehicle_body_m_s = {1.0, 0.0, 0.0};
  d.Step();
  d.in.laser_triggered = true;
  d.Step();
  const double hold = d.out.t_hold_s;
  // x0 = -2 + 0.1 = -1.9 m; t_move = (1.9 - 1 / 5) / 1 = 1.7 s; hold = 1.7 - 0.2 s.
  EXPECT_NEAR(hold, 1.5, 1e-12);
  EXPECT_NEAR(deck::ComputeCatchUpHold(p, 1.0), hold, 1e-12);
  EXPECT_EQ(d.out.source, CommandSource::kHover);
  const double t0 = d.out.t_trigger_s;
  while (d.in.t_s - t0 < hold - 1e-9) {
    EXPECT_EQ(d.out.source, CommandSource::kHover) << d.in.t_s - t0;
    EXPECT_EQ(d.out.v_body_m_s[0], 0.0);
    d.Step();
  }
  d.Step();
  EXPECT_EQ(d.m.state(), MissionState::kCatchUp);
  EXPECT_EQ(d.out.source, CommandSource::kCatchUp);
  EXPECT_NEAR(d.out.v_body_m_s[0], 1.0 + p.catch_up_extra_speed_m_s, 1e-12);
  // No hold for a fast vehicle (the UAV is still accelerating when the deck passes it) or a
  // deck already ahead.
  EXPECT_EQ(deck::ComputeCatchUpHold(p, 8.0), 0.0);
  p.deck_ahead_at_trigger_m = 0.0;
  EXPECT_EQ(deck::ComputeCatchUpHold(p, 1.0), 0.0);
  EXPECT_EQ(deck::ComputeCatchUpHold(p, 0.0), 0.0);
}

TEST(Mission, CatchUpSwitchesAfterTa) {
  deck::MissionParams p;
  p.catch_up_switch = deck::CatchUpSwitch::kTimed;
  Driver d(p);
  d.Step();
  d.in.laser_triggered = true;
  d.Step();
  const double t_trigger = d.out.t_trigger_s, t_a = d.out.t_a_s;
  d.Servo(true);  // ignored in the timed mode
  d.StepWhile(MissionState::kTriggered, 2);
  d.StepWhile(MissionState::kCatchUp, 1000);
  EXPECT_EQ(d.m.state(), MissionState::kServo);
  EXPECT_GE(d.in.t_s - t_trigger, t_a);
  EXPECT_LT(d.in.t_s - t_trigger, t_a + kDt + 1e-9);
}

TEST(Mission, CatchUpFirstOfBoth) {
  Driver d;  // kFirst; no detection: switches at t_a
  d.Step();
  d.in.laser_triggered = true;
  d.Step();
  const double t_a = d.out.t_a_s, t0 = d.out.t_trigger_s;
  d.StepWhile(MissionState::kTriggered, 2);
  d.StepWhile(MissionState::kCatchUp, 1000);
  EXPECT_EQ(d.m.state(), MissionState::kServo);
  EXPECT_NEAR(d.in.t_s - t0, t_a, kDt + 1e-9);
  // In SERVO without the deck, far from it: hold the vehicle velocity, then abort.
  EXPECT_EQ(d.out.source, CommandSource::kHoldVehicle);
  EXPECT_EQ(d.out.v_body_m_s[0], 3.0);
  d.StepWhile(MissionState::kServo, 1000);
  EXPECT_EQ(d.m.state(), MissionState::kAbort);
  EXPECT_EQ(d.out.abort_reason, AbortReason::kTargetLost);
}

TEST(Mission, CatchUpTimeout) {
  deck::MissionParams p;
  p.catch_up_switch = deck::CatchUpSwitch::kVision;
  p.max_catch_up_s = 2.0;
  Driver d(p);
  d.Step();
  d.in.laser_triggered = true;
  d.Step();
  d.StepWhile(MissionState::kTriggered, 2);
  d.StepWhile(MissionState::kCatchUp, 1000);
  EXPECT_EQ(d.m.state(), MissionState::kAbort);
  EXPECT_EQ(d.out.abort_reason, AbortReason::kCatchUpTimeout);
  EXPECT_EQ(d.out.source, CommandSource::kAbortClimb);
  EXPECT_LT(d.out.v_body_m_s[2], 0.0);  // climbing (z down)
  EXPECT_EQ(d.out.v_body_m_s[0], 0.0);
}

TEST(Mission, ShortLossIsBridgedLongLossAborts) {
  Driver d;
  d.ToServo();
  ASSERT_EQ(d.m.state(), MissionState::kServo);
  d.Servo(false);
  for (int i = 0; i < 10; ++i) {  // 0.33 s < loss_timeout_s
    d.Step();
    EXPECT_EQ(d.m.state(), MissionState::kServo);
    EXPECT_EQ(d.out.source, CommandSource::kHoldVehicle);
  }
  d.Servo(true);
  d.Step();
  EXPECT_EQ(d.out.source, CommandSource::kServo);
  d.Servo(false);
  d.StepWhile(MissionState::kServo, 100);
  EXPECT_EQ(d.m.state(), MissionState::kAbort);
  EXPECT_EQ(d.out.abort_reason, AbortReason::kTargetLost);
}

TEST(Mission, BlindThenTouchdownThenDone) {
  Driver d;
  d.ToServo();
  d.in.nadir_range_m = 0.8;  // close to the deck
  d.Step();
  d.Servo(false);
  d.Step();
  EXPECT_EQ(d.m.state(), MissionState::kBlind);
  EXPECT_EQ(d.out.source, CommandSource::kHoldVehicle);
  EXPECT_EQ(d.out.v_body_m_s[0], 3.0);
  EXPECT_EQ(d.out.v_body_m_s[2], 0.4);  // last servo descent kept
  d.in.nadir_range_m = 0.3;
  d.Step();
  EXPECT_EQ(d.m.state(), MissionState::kTouchdown);
  EXPECT_EQ(d.out.source, CommandSource::kTouchdown);
  EXPECT_NEAR(d.out.v_body_m_s[2], d.m.params().touchdown_descent_m_s, 1e-12);
  EXPECT_FALSE(d.out.motors_off);
  d.in.nadir_range_m = 0.1;  // contact
  d.Step();
  EXPECT_EQ(d.m.state(), MissionState::kDone);
  EXPECT_TRUE(d.out.motors_off);
  EXPECT_EQ(d.out.source, CommandSource::kMotorsOff);
  for (int i = 0; i < 5; ++i) EXPECT_EQ(d.Step().state, MissionState::kDone);
}

TEST(Mission, BlindRedetectionReturnsToServo) {
  Driver d;
  d.ToServo();
  d.in.nadir_range_m = 0.8;
  d.Servo(false);
  d.Step();
  ASSERT_EQ(d.m.state(), MissionState::kBlind);
  d.Servo(true);
  d.Step();
  EXPECT_EQ(d.m.state(), MissionState::kServo);
}

TEST(Mission, BlindTimeout) {
  Driver d;
  d.ToServo();
  d.in.nadir_range_m = 0.8;
  d.Servo(false);
  d.Step();
  ASSERT_EQ(d.m.state(), MissionState::kBlind);
  for (int i = 0; i < d.m.params().blind_periods; ++i) {
    d.Step();
    EXPECT_EQ(d.m.state(), MissionState::kBlind) << i;
  }
  d.Step();
  EXPECT_EQ(d.m.state(), MissionState::kAbort);
  EXPECT_EQ(d.out.abort_reason, AbortReason::kBlindTimeout);
}

TEST(Mission, ServoStraightToTouchdownAndTimeoutToDone) {
  Driver d;
  d.ToServo();
  d.in.nadir_range_m = 0.3;
  d.Step();
  EXPECT_EQ(d.m.state(), MissionState::kTouchdown);
  d.in.nadir_range_m = NAN;  // no contact reading: TOUCHDOWN ends after touchdown_max_s
  d.StepWhile(MissionState::kTouchdown, 1000);
  EXPECT_EQ(d.m.state(), MissionState::kDone);
  EXPECT_TRUE(d.out.motors_off);
}

TEST(Mission, UnsafeHeightAborts) {
  {
    Driver d;
    d.in.altitude_m = 0.5;  // in HOVER
    d.Step();
    EXPECT_EQ(d.m.state(), MissionState::kAbort);
    EXPECT_EQ(d.out.abort_reason, AbortReason::kUnsafeHeight);
  }
  {
    Driver d;
    d.ToServo();
    d.in.altitude_m = 0.9;  // missed the deck, descending to the road
    d.Step();
    EXPECT_EQ(d.out.abort_reason, AbortReason::kUnsafeHeight);
  }
  {
    Driver d;
    d.in.altitude_m = 31.0;
    d.Step();
    EXPECT_EQ(d.out.abort_reason, AbortReason::kUnsafeHeight);
  }
  {
    Driver d;
    d.in.altitude_m = NAN;  // unknown altitude is not checked
    d.Step();
    EXPECT_EQ(d.m.state(), MissionState::kHover);
  }
}

TEST(Mission, DivergenceAborts) {
  Driver d;
  d.ToServo();
  d.Servo(true, 0.05);
  d.Step();
  d.Servo(true, 0.5);  // 10x the best error
  for (int i = 0; i < d.m.params().divergence_frames - 1; ++i) {
    d.Step();
    EXPECT_EQ(d.m.state(), MissionState::kServo);
  }
  d.Step();
  EXPECT_EQ(d.m.state(), MissionState::kAbort);
  EXPECT_EQ(d.out.abort_reason, AbortReason::kDivergence);
}

TEST(Mission, CommandedAbortIsTerminal) {
  Driver d;
  d.ToServo();
  d.m.RequestAbort();
  d.Step();
  EXPECT_EQ(d.m.state(), MissionState::kAbort);
  EXPECT_EQ(d.out.abort_reason, AbortReason::kCommanded);
  d.Servo(true);
  d.in.laser_triggered = true;
  for (int i = 0; i < 5; ++i) EXPECT_EQ(d.Step().state, MissionState::kAbort);
  d.m.Reset();
  EXPECT_EQ(d.m.state(), MissionState::kHover);
}

TEST(Mission, BadInputIsRejected) {
  Driver d;
  d.Step();
  d.Step();
  d.t -= 3 * kDt;  // time goes backwards
  const deck::MissionOutput o = d.Step();
  EXPECT_TRUE(o.input_rejected);
  EXPECT_EQ(o.state, MissionState::kHover);
  d.t += 5 * kDt;
  d.in.v_vehicle_body_m_s[0] = NAN;
  EXPECT_TRUE(d.Step().input_rejected);
  d.in.v_vehicle_body_m_s[0] = 3.0;
  d.ToServo();
  ASSERT_EQ(d.out.source, CommandSource::kServo);
  d.in.servo_v_body_m_s[1] = INFINITY;  // a non-finite servo command counts as no command
  d.Step();
  EXPECT_EQ(d.out.source, CommandSource::kHoldVehicle);
  for (double v : d.out.v_body_m_s) EXPECT_TRUE(std::isfinite(v));
}

TEST(Mission, MultiplexerSaturates) {
  deck::MissionParams p;
  p.max_horizontal_m_s = 2.0;
  deck::CommandCandidates c;
  c.servo_v_body_m_s = {3.0, 4.0, 10.0};
  c.servo_yaw_rate_rad_s = 5.0;
  deck::MissionOutput o;
  deck::Multiplex(p, CommandSource::kServo, c, &o);
  EXPECT_NEAR(o.v_body_m_s[0], 1.2, 1e-12);
  EXPECT_NEAR(o.v_body_m_s[1], 1.6, 1e-12);
  EXPECT_EQ(o.v_body_m_s[2], p.max_vertical_m_s);
  EXPECT_EQ(o.yaw_rate_rad_s, p.max_yaw_rate_rad_s);
  EXPECT_EQ(deck::SourceFor(MissionState::kServo, false), CommandSource::kHoldVehicle);
  EXPECT_EQ(deck::SourceFor(MissionState::kDone, true), CommandSource::kMotorsOff);
}

// t_a against a direct integration of the same kinematics.
TEST(Mission, CatchUpTimeMatchesIntegration) {
  for (double v_t : {0.0, 1.0, 3.0, 8.0}) {
    for (double ahead : {-2.0, 0.0, 3.0}) {
      deck::MissionParams p;
      p.deck_ahead_at_trigger_m = ahead;
      const double t_a = deck::ComputeCatchUpTime(p, v_t);
      ASSERT_GE(t_a, 0.0);
      const double hold = deck::ComputeCatchUpHold(p, v_t);
      const double v_c = v_t + p.catch_up_extra_speed_m_s;
      // The last time the UAV passes the deck (from behind to level), 0 if never behind.
      // With a hold the UAV only touches the deck's track at speed match: check that instead.
      double x_u = 0, v_u = 0, t = 0, t_last = 0.0;
      double x_v = ahead + v_t * p.sensing_delay_s;
      const double h = 1e-4;
      bool behind = x_u < x_v;
      double gap_at_t_a = NAN, v_at_t_a = NAN;
      while (t < 60) {
        if (t >= hold + p.command_delay_s) v_u = std::min(v_c, v_u + p.accel_m_s2 * h);
        if (std::isnan(gap_at_t_a) && t >= t_a) {
          gap_at_t_a = x_v - x_u;
          v_at_t_a = v_u;
        }
        x_u += v_u * h;
        x_v += v_t * h;
        t += h;
        const bool now_behind = x_u < x_v;
        if (behind && !now_behind) t_last = t;
        behind = now_behind;
      }
      if (hold > 0.0) {
        EXPECT_NEAR(gap_at_t_a, 0.0, 2e-3) << "v_t " << v_t << " ahead " << ahead;
        EXPECT_NEAR(v_at_t_a, v_t, 2e-3) << "v_t " << v_t << " ahead " << ahead;
      } else {
        EXPECT_NEAR(t_a, t_last, 2e-3) << "v_t " << v_t << " ahead " << ahead;
      }
    }
  }
  EXPECT_LT(deck::ComputeCatchUpTime(deck::MissionParams{}, NAN), 0.0);
  deck::MissionParams slow;
  slow.max_horizontal_m_s = 5.0;  // the catch-up speed is capped: a 5 m/s vehicle is lost
  EXPECT_LT(deck::ComputeCatchUpTime(slow, 5.0), 0.0);
  EXPECT_GT(deck::ComputeCatchUpTime(slow, 4.5), 0.0);
}

TEST(Mission, ParamsNameTheField) {
  deck::MissionParams p;
  std::string why;
  EXPECT_TRUE(p.IsValid(&why)) << why;
  p.contact_height_m = 0.7;  // above touchdown_height_m
  EXPECT_FALSE(p.IsValid(&why));
  EXPECT_NE(why.find("contact_height_m"), std::string::npos);
  p = deck::MissionParams{};
  p.catch_up_extra_speed_m_s = 0;
  EXPECT_FALSE(p.IsValid(&why));
  EXPECT_NE(why.find("catch_up_extra_speed_m_s"), std::string::npos);
  p = deck::MissionParams{};
  p.redetect_max_gain_m = -1.0;
  EXPECT_FALSE(p.IsValid(&why));
  EXPECT_NE(why.find("redetect_max_gain_m"), std::string::npos);
  EXPECT_STREQ(deck::ToString(MissionState::kCatchUp), "CATCH_UP");
  EXPECT_STREQ(deck::ToString(AbortReason::kDivergence), "servo divergence");
}

}  // namespace
