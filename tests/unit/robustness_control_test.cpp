// Control safety under random and adversarial input: every command the gimbal law, the IBVS
// and the mission multiplexer emit is finite and within its limits, whatever they are fed
// (NaN, +-inf, huge and tiny values, time going backwards, a deck lost for long stretches).
// Seeded: the same million inputs every run. Counts: 1,000,000 gimbal steps, 1,000,000
// mission steps, 1,000,000 Saturate calls, 1,000,000 laser updates, 1,000,000 IBVS steps
// (500,000 per feature set; a ViSP task update and pseudo-inverse, ~4 us each in release).
#include <gtest/gtest.h>

#include <array>
#include <cmath>
#include <limits>
#include <random>

#include "deck/mission/lasers.hpp"
#include "deck/mission/mission.hpp"
#include "deck/servo/gimbal.hpp"
#include "deck/servo/ibvs.hpp"

namespace deck {
namespace {

constexpr double kInf = std::numeric_limits<double>::infinity();
constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();
constexpr double kTol = 1e-9;  // relative slack on the limits (rounding of the scaling)

/// Draws doubles: mostly plausible values in [lo, hi], sometimes adversarial ones.
class Adversary {
 public:
  explicit Adversary(std::uint64_t seed) : rng_(seed) {}
  double Value(double lo, double hi) {
    const int k = Int(0, 19);
    switch (k) {
      case 0:
        return kNaN;
      case 1:
        return kInf;
      case 2:
        return -kInf;
      case 3:
        return Int(0, 1) ? 1e308 : -1e308;
      case 4:
        return Int(0, 1) ? 1e-310 : -1e-310;  // subnormal
      case 5:
        return 0.0;
      case 6:
        return std::uniform_real_distribution<double>(-1e12, 1e12)(rng_);
      default:
        return std::uniform_real_distribution<double>(lo, hi)(rng_);
    }
  }
  int Int(int lo, int hi) { return std::uniform_int_distribution<int>(lo, hi)(rng_); }
  bool Coin(double p) { return std::bernoulli_distribution(p)(rng_); }
  Ellipse DeckEllipse() {
    return Ellipse{Value(-200, 840), Value(-200, 560), Value(0.5, 400), Value(0.5, 400),
                   Value(-7, 7)};
  }

 private:
  std::mt19937_64 rng_;
};

const CameraIntrinsics kK{380.0, 380.0, 320.0, 180.0, 640, 360};

bool WithinLimits(const std::array<double, 3>& v, double yaw, double max_h, double max_v,
                  double max_yaw) {
  for (double x : v)
    if (!std::isfinite(x)) return false;
  if (!std::isfinite(yaw)) return false;
  return std::hypot(v[0], v[1]) <= max_h * (1 + kTol) && std::abs(v[2]) <= max_v * (1 + kTol) &&
         std::abs(yaw) <= max_yaw * (1 + kTol);
}

TEST(RobustnessControl, GimbalCommandsAreFiniteAndWithinLimits) {
  GimbalParams gp;
  for (GimbalLaw law : {GimbalLaw::kVertical, GimbalLaw::kPaperNorm}) {
    gp.law = law;
    GimbalController gimbal(gp, kK);
    Adversary adv(law == GimbalLaw::kVertical ? 1 : 2);
    long ok = 0;
    for (int i = 0; i < 500000; ++i) {
      if (i % 1000 == 0) gimbal.SetDesiredCenterPx(adv.Value(-1e3, 1e3), adv.Value(-1e3, 1e3));
      const GimbalCommand g =
          gimbal.Compute(adv.DeckEllipse(), adv.Value(-2.0, 1.0), adv.Value(0.0, 0.2));
      if (!g.ok) {
        ASSERT_EQ(g.pitch_rate_rad_s, 0.0) << "step " << i;
        continue;
      }
      ++ok;
      ASSERT_TRUE(std::isfinite(g.pitch_rate_rad_s)) << "step " << i;
      ASSERT_LE(std::abs(g.pitch_rate_rad_s), gp.max_pitch_rate_rad_s) << "step " << i;
      ASSERT_TRUE(std::isfinite(g.pitch_setpoint_rad)) << "step " << i;
      ASSERT_GE(g.pitch_setpoint_rad, gp.min_pitch_rad) << "step " << i;
      ASSERT_LE(g.pitch_setpoint_rad, gp.max_pitch_rad) << "step " << i;
      // The error is a diagnostic: it may overflow to +-inf for absurd desired centres (the
      // rate is then saturated), but it is never NaN.
      ASSERT_FALSE(std::isnan(g.error_y_norm)) << "step " << i;
    }
    EXPECT_GT(ok, 50000) << "too few valid inputs: the test would prove little";
  }
}

TEST(RobustnessControl, SaturateAlwaysGivesAFiniteCommandWithinLimits) {
  const VelocityLimits lim;
  Adversary adv(3);
  for (int i = 0; i < 1000000; ++i) {
    BodyVelocity v;
    v.v_body_m_s = {adv.Value(-40, 40), adv.Value(-40, 40), adv.Value(-10, 10)};
    v.yaw_rate_rad_s = adv.Value(-5, 5);
    Saturate(lim, &v);
    ASSERT_TRUE(WithinLimits(v.v_body_m_s, v.yaw_rate_rad_s, lim.max_horizontal_m_s,
                             lim.max_vertical_m_s, lim.max_yaw_rate_rad_s))
        << "step " << i << ": " << v.v_body_m_s[0] << " " << v.v_body_m_s[1] << " "
        << v.v_body_m_s[2] << " " << v.yaw_rate_rad_s;
  }
}

TEST(RobustnessControl, IbvsCommandsAreFiniteAndWithinLimitsOrWithheld) {
  for (IbvsFeatures features : {IbvsFeatures::kFivePoints, IbvsFeatures::kEllipseMoments}) {
    IbvsParams p;
    p.features = features;
    p.adaptive_gain = features == IbvsFeatures::kEllipseMoments;
    std::string why;
    auto ibvs = Ibvs::Create(p, kK, &why);
    ASSERT_NE(ibvs, nullptr) << why;
    Adversary adv(features == IbvsFeatures::kFivePoints ? 4 : 5);
    long ok = 0;
    for (int i = 0; i < 500000; ++i) {
      IbvsInput in;
      in.deck_px = adv.DeckEllipse();
      in.gimbal = GimbalAngles{adv.Coin(0.9) ? 0.0 : adv.Value(-0.5, 0.5), adv.Value(-1.6, 0.5),
                               adv.Coin(0.9) ? 0.0 : adv.Value(-3.2, 3.2)};
      in.v_ff_body_m_s = {adv.Value(-20, 20), adv.Value(-5, 5), adv.Value(-1, 1)};
      in.yaw_rate_ff_rad_s = adv.Coin(0.8) ? 0.0 : adv.Value(-1, 1);
      const ServoCommand c = ibvs->Compute(in);
      if (!c.ok()) {
        ASSERT_EQ(c.cmd.v_body_m_s, (std::array<double, 3>{0, 0, 0})) << "step " << i;
        ASSERT_EQ(c.cmd.yaw_rate_rad_s, 0.0) << "step " << i;
        continue;
      }
      ++ok;
      ASSERT_TRUE(WithinLimits(c.cmd.v_body_m_s, c.cmd.yaw_rate_rad_s, p.limits.max_horizontal_m_s,
                               p.limits.max_vertical_m_s, p.limits.max_yaw_rate_rad_s))
          << "step " << i << " status " << ToString(c.status);
      ASSERT_TRUE(std::isfinite(c.error_norm) && std::isfinite(c.lambda)) << "step " << i;
    }
    EXPECT_GT(ok, 50000) << "too few valid inputs: the test would prove little";
  }
}

TEST(RobustnessControl, MissionCommandsAreFiniteAndWithinLimits) {
  const MissionParams p;
  Mission mission(p);
  Adversary adv(6);
  double t = 0.0;
  bool deck_seen = false;
  int states_seen = 0;
  for (int i = 0; i < 1000000; ++i) {
    if (i % 20000 == 0) {
      mission.Reset();
      t = 0.0;
    }
    // Time mostly advances by a frame; sometimes it jumps, stalls, goes back or is not finite.
    const int tk = adv.Int(0, 99);
    if (tk == 0)
      t = kNaN;
    else if (tk == 1)
      t -= 1.0;
    else if (tk == 2)
      t += 1e6;
    else if (!std::isfinite(t))
      t = 0.0;
    else
      t += 1.0 / 30.0;
    // Lost target: long stretches without the deck.
    if (adv.Int(0, 199) == 0) deck_seen = !deck_seen;
    MissionInput in;
    in.t_s = t;
    in.laser_triggered = adv.Coin(0.01);
    in.nadir_range_m = adv.Value(0.0, 12.0);
    in.altitude_m = adv.Value(0.0, 12.0);
    in.deck_detected = deck_seen && adv.Coin(0.9);
    in.servo_ok = in.deck_detected && adv.Coin(0.95);
    in.servo_v_body_m_s = {adv.Value(-20, 20), adv.Value(-20, 20), adv.Value(-5, 5)};
    in.servo_yaw_rate_rad_s = adv.Value(-2, 2);
    in.servo_error_norm = adv.Value(0, 2);
    in.v_vehicle_body_m_s = {adv.Value(-15, 15), adv.Value(-2, 2), adv.Value(-0.5, 0.5)};
    if (adv.Int(0, 49999) == 0) mission.RequestAbort();
    const MissionOutput out = mission.Step(in);
    states_seen |= 1 << static_cast<int>(out.state);
    ASSERT_TRUE(WithinLimits(out.v_body_m_s, out.yaw_rate_rad_s, p.max_horizontal_m_s,
                             p.max_vertical_m_s, p.max_yaw_rate_rad_s))
        << "step " << i << " state " << ToString(out.state) << ": " << out.v_body_m_s[0] << " "
        << out.v_body_m_s[1] << " " << out.v_body_m_s[2] << " " << out.yaw_rate_rad_s;
    ASSERT_TRUE(std::isfinite(out.time_in_state_s) || out.input_rejected) << "step " << i;
  }
  // The walk must reach the interesting states, or it tested only HOVER.
  for (MissionState s : {MissionState::kCatchUp, MissionState::kServo, MissionState::kAbort})
    EXPECT_TRUE(states_seen & (1 << static_cast<int>(s))) << ToString(s) << " never reached";
}

TEST(RobustnessControl, MultiplexerNeverEmitsAnOutOfLimitsCommand) {
  const MissionParams p;
  Adversary adv(7);
  for (int i = 0; i < 200000; ++i) {
    CommandCandidates c;
    c.servo_v_body_m_s = {adv.Value(-40, 40), adv.Value(-40, 40), adv.Value(-9, 9)};
    c.servo_yaw_rate_rad_s = adv.Value(-3, 3);
    c.v_vehicle_body_m_s = {adv.Value(-40, 40), adv.Value(-40, 40), adv.Value(-9, 9)};
    c.blind_vz_m_s = adv.Value(-9, 9);
    const auto source = static_cast<CommandSource>(adv.Int(0, 6));
    MissionOutput out;
    Multiplex(p, source, c, &out);
    ASSERT_TRUE(WithinLimits(out.v_body_m_s, out.yaw_rate_rad_s, p.max_horizontal_m_s,
                             p.max_vertical_m_s, p.max_yaw_rate_rad_s))
        << "step " << i << " source " << ToString(source);
  }
}

TEST(RobustnessControl, LaserDetectorIgnoresGarbageReadings) {
  PassingVehicleDetector det{LaserParams{}};
  Adversary adv(8);
  double t = 0.0;
  for (int i = 0; i < 1000000; ++i) {
    if (i % 5000 == 0) det.Reset();
    t += adv.Int(0, 99) == 0 ? -0.5 : 0.01;  // sometimes backwards
    LaserReading r;
    r.t_s = adv.Int(0, 999) == 0 ? kNaN : t;
    for (double& x : r.range_m) x = adv.Value(0.0, 12.0);
    const LaserEvent ev = det.Update(r);
    if (ev.triggered) {
      ASSERT_GE(ev.laser, 0) << "step " << i;
      ASSERT_LT(ev.laser, kNumLasers) << "step " << i;
      ASSERT_TRUE(std::isfinite(ev.drop_m) && ev.drop_m > 0) << "step " << i;
    }
  }
}

}  // namespace
}  // namespace deck
