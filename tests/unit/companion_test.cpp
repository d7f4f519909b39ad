// The companion core against the autopilot emulator, in-process, on a simulated clock: modes and
// their rules, set-point rates, LANDING_TARGET semantics per profile, TIMESYNC, the safety holds,
// the command guard, malformed input, determinism.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdint>
#include <functional>
#include <random>
#include <vector>

#include "deck/flight/companion.hpp"
#include "deck/flight/timesync.hpp"
#include "deck/sim/autopilot_emulator.hpp"

namespace {

using deck::flight::AutopilotProfile;
using deck::flight::Companion;
using deck::flight::CompanionMode;
using deck::flight::CompanionParams;
using deck::flight::CompanionState;
using deck::flight::HoldReason;
using deck::sim::AutopilotEmulator;
using deck::sim::AutopilotEmulatorParams;
using deck::sim::EmulatedAutopilot;

constexpr std::int64_t kMs = 1'000'000;

// A test double of deck::sim::VehicleModel: first-order velocity response (tau 0.2 s), level.
class FirstOrderVehicle : public deck::sim::VehicleModel {
 public:
  void Reset(const deck::sim::VehicleState& s) override { s_ = s; }
  void Step(const deck::sim::VelocitySetpoint& sp, const deck::sim::VehicleEnvironment&,
            double dt) override {
    const Eigen::Matrix3d R =
        Eigen::AngleAxisd(s_.yaw_rad, Eigen::Vector3d::UnitZ()).toRotationMatrix();
    const Eigen::Vector3d v_cmd =
        sp.motors_off ? Eigen::Vector3d(0, 0, 0) : Eigen::Vector3d(R * sp.v_control_m_s);
    s_.v_w_m_s += (v_cmd - s_.v_w_m_s) * (dt / 0.2);
    s_.p_w_m += s_.v_w_m_s * dt;
    s_.yaw_rad += sp.yaw_rate_rad_s * dt;
    s_.q_w_body = Eigen::Quaterniond(Eigen::AngleAxisd(s_.yaw_rad, Eigen::Vector3d::UnitZ()));
  }
  const deck::sim::VehicleState& state() const override { return s_; }
  std::string_view name() const override { return "first-order test double"; }

 private:
  deck::sim::VehicleState s_;
};

// A scripted controller: a fixed command, and a deck ellipse given by the test.
class ScriptedController : public deck::flight::Controller {
 public:
  std::function<deck::flight::ControllerOutput(const deck::flight::OnboardInputs&)> fn;
  deck::flight::OnboardInputs last_in;
  int laser_samples = 0;
  void OnLasers(const deck::LaserReading&) noexcept override { ++laser_samples; }
  deck::flight::ControllerOutput OnFrame(const deck::flight::OnboardInputs& in) noexcept override {
    last_in = in;
    if (fn) return fn(in);
    deck::flight::ControllerOutput o;
    o.command_valid = true;
    o.v_body_m_s = {1.0, 0.0, 0.0};
    o.state = deck::MissionState::kServo;
    return o;
  }
  void Reset() noexcept override {}
  const char* name() const noexcept override { return "scripted"; }
};

struct Buffer : deck::flight::ByteSink {
  std::vector<std::uint8_t> bytes;
  void Write(const std::uint8_t* d, std::size_t n) noexcept override {
    bytes.insert(bytes.end(), d, d + n);
  }
};

// The loop: 5 ms physics steps, frames at 30 Hz (2 ms to arrive, 8 ms to process).
struct Loop {
  explicit Loop(AutopilotProfile profile, CompanionMode mode, ScriptedController* ctl)
      : cp(CompanionParams::For(profile, mode)) {
    ap_p.autopilot =
        profile == AutopilotProfile::kPx4 ? EmulatedAutopilot::kPx4 : EmulatedAutopilot::kArduPilot;
    deck::sim::VehicleState s0;
    s0.p_w_m = {0.0, 0.0, -4.0};
    model.Reset(s0);
    if (mode == CompanionMode::kPrecisionLanding) cp.engage = deck::flight::EngagePolicy::kAuto;
    ap = std::make_unique<AutopilotEmulator>(ap_p, &model, &to_companion);
    companion = std::make_unique<Companion>(cp, ctl, &to_autopilot);
    image.assign(640 * 360, 100);
  }
  void Run(double seconds) {
    const std::int64_t end = t + static_cast<std::int64_t>(seconds * 1e9);
    while (t < end) {
      t += 5 * kMs;
      ap->SetLaserRanges({4.6, 4.0, 4.6});
      ap->Step(0.005, deck::sim::VehicleEnvironment{}, t);
      if (deliver_up)
        companion->OnMavlinkBytes(to_companion.bytes.data(), to_companion.bytes.size(), t);
      to_companion.bytes.clear();
      if (camera_on && t >= next_frame) {
        next_frame += 33 * kMs + kMs / 3;
        companion->OnFrame(deck::ImageView(image.data(), 640, 360, 640), t - 2 * kMs, t);
        companion->FinishFrame(t + processing_ns);
      }
      companion->Tick(t);
      if (on_step) on_step();
      if (deliver_down) ap->OnMavlinkBytes(to_autopilot.bytes.data(), to_autopilot.bytes.size(), t);
      all_down.insert(all_down.end(), to_autopilot.bytes.begin(), to_autopilot.bytes.end());
      to_autopilot.bytes.clear();
    }
  }
  CompanionParams cp;
  AutopilotEmulatorParams ap_p;
  FirstOrderVehicle model;
  Buffer to_companion, to_autopilot;
  std::vector<std::uint8_t> all_down;
  std::unique_ptr<AutopilotEmulator> ap;
  std::unique_ptr<Companion> companion;
  std::vector<std::uint8_t> image;
  std::int64_t t = 0, next_frame = 0, processing_ns = 8 * kMs;
  bool deliver_up = true, deliver_down = true, camera_on = true;
  std::function<void()> on_step;
};

class ServoProfiles : public ::testing::TestWithParam<AutopilotProfile> {};

TEST_P(ServoProfiles, EngagesStreamsAndFliesTheCommand) {
  ScriptedController ctl;
  Loop L(GetParam(), CompanionMode::kVisualServoing, &ctl);
  L.Run(3.0);
  EXPECT_EQ(L.companion->state(), CompanionState::kEngaged);
  EXPECT_TRUE(L.ap->external_control()) << L.ap->mode_name();
  // Set-point rate at the vehicle over 2 s, and the longest gap.
  const std::uint64_t n0 = L.ap->counters().setpoints;
  std::int64_t last = L.ap->last_setpoint_rx_ns(), worst_gap = 0;
  L.on_step = [&] {
    const std::int64_t r = L.ap->last_setpoint_rx_ns();
    if (r != last) {
      worst_gap = std::max(worst_gap, r - last);
      last = r;
    }
  };
  L.Run(2.0);
  const double rate = (L.ap->counters().setpoints - n0) / 2.0;
  EXPECT_GE(rate, 20.0);
  EXPECT_LE(worst_gap, 50 * kMs);
  // The body command (1 m/s forward) flies the vehicle forward (yaw 0: +x local).
  EXPECT_NEAR(L.model.state().v_w_m_s.x(), 1.0, 0.05);
  EXPECT_NEAR(L.model.state().v_w_m_s.y(), 0.0, 0.05);
  EXPECT_EQ(L.ap->counters().setpoints_rejected, 0u);
  EXPECT_EQ(L.companion->counters().tx.guarded, 0u);
  // Telemetry reached the controller: odometry, gimbal, lasers.
  EXPECT_NEAR(ctl.last_in.p_local_m[2], L.model.state().p_w_m.z(), 0.05);
  EXPECT_NEAR(ctl.last_in.gimbal.pitch_rad, -1.5, 1e-3);
  EXPECT_NEAR(ctl.last_in.laser_range_m[1], 4.0, 1e-9);
  EXPECT_GT(ctl.laser_samples, 150);
  EXPECT_EQ(L.companion->counters().rx.bad_crc, 0u);
  EXPECT_EQ(L.companion->counters().rx.invalid_fields, 0u);
}

INSTANTIATE_TEST_SUITE_P(Companion, ServoProfiles,
                         ::testing::Values(AutopilotProfile::kPx4, AutopilotProfile::kArduPilot),
                         [](const auto& info) {
                           return std::string(deck::flight::ToString(info.param));
                         });

TEST(Companion, TimesyncFindsTheAutopilotClock) {
  ScriptedController ctl;
  Loop L(AutopilotProfile::kArduPilot, CompanionMode::kVisualServoing, &ctl);
  L.Run(2.0);
  ASSERT_TRUE(L.companion->timesync().converged());
  const std::int64_t truth = L.ap->AutopilotTimeNs(L.t) - L.t;
  // The in-process loop delivers with up to 5 ms of step quantisation each way.
  EXPECT_NEAR(static_cast<double>(L.companion->timesync().offset_ns()), static_cast<double>(truth),
              5.0 * kMs);
}

TEST(Companion, LinkLossHoldsWithinHalfASecond) {
  for (AutopilotProfile profile : {AutopilotProfile::kPx4, AutopilotProfile::kArduPilot}) {
    ScriptedController ctl;
    Loop L(profile, CompanionMode::kVisualServoing, &ctl);
    L.Run(3.0);
    ASSERT_EQ(L.companion->state(), CompanionState::kEngaged);
    const std::int64_t t_loss = L.t;
    L.deliver_up = false;  // the autopilot's messages stop reaching the companion
    std::int64_t t_hold = -1, t_ap_hold = -1;
    L.on_step = [&] {
      if (t_hold < 0 && L.companion->state() == CompanionState::kHold) t_hold = L.t;
      if (t_ap_hold < 0 && !L.ap->external_control()) t_ap_hold = L.t;
    };
    L.Run(1.0);
    ASSERT_GE(t_hold, 0) << deck::flight::ToString(profile);
    EXPECT_EQ(L.companion->hold_reason(), HoldReason::kTelemetryLost);
    EXPECT_LE(t_hold - t_loss, 500 * kMs);
    // The hold request reached the autopilot (the other direction still works).
    ASSERT_GE(t_ap_hold, 0);
    EXPECT_LE(t_ap_hold - t_loss, 500 * kMs);
    EXPECT_STREQ(L.ap->last_statustext(), "deck: hold: telemetry lost");
    // The vehicle brakes: holding position.
    L.Run(2.0);
    EXPECT_LT(L.model.state().v_w_m_s.norm(), 0.1);
  }
}

TEST(Companion, CameraLossHoldsWithinHalfASecond) {
  ScriptedController ctl;
  Loop L(AutopilotProfile::kPx4, CompanionMode::kVisualServoing, &ctl);
  L.Run(3.0);
  ASSERT_EQ(L.companion->state(), CompanionState::kEngaged);
  const std::int64_t t_loss = L.t;
  L.camera_on = false;
  std::int64_t t_ap_hold = -1;
  L.on_step = [&] {
    if (t_ap_hold < 0 && !L.ap->external_control()) t_ap_hold = L.t;
  };
  L.Run(1.0);
  EXPECT_EQ(L.companion->state(), CompanionState::kHold);
  EXPECT_EQ(L.companion->hold_reason(), HoldReason::kCameraLost);
  ASSERT_GE(t_ap_hold, 0);
  EXPECT_LE(t_ap_hold - t_loss, 500 * kMs);
  EXPECT_STREQ(L.ap->mode_name(), "AUTO.LOITER");
  EXPECT_STREQ(L.ap->last_statustext(), "deck: hold: camera lost");
  // Latched: frames coming back do not re-engage.
  L.camera_on = true;
  L.Run(2.0);
  EXPECT_EQ(L.companion->state(), CompanionState::kHold);
  EXPECT_FALSE(L.ap->external_control());
}

TEST(Companion, RepeatedOverrunsHold) {
  ScriptedController ctl;
  Loop L(AutopilotProfile::kArduPilot, CompanionMode::kVisualServoing, &ctl);
  L.Run(3.0);
  ASSERT_EQ(L.companion->state(), CompanionState::kEngaged);
  L.processing_ns = 60 * kMs;  // over the 50 ms budget
  L.Run(0.05);                 // one late frame: dropped, still engaged
  EXPECT_EQ(L.companion->state(), CompanionState::kEngaged);
  EXPECT_GE(L.companion->counters().overruns, 1u);
  L.Run(0.2);
  EXPECT_EQ(L.companion->state(), CompanionState::kHold);
  EXPECT_EQ(L.companion->hold_reason(), HoldReason::kOverrun);
  L.Run(0.5);
  EXPECT_STREQ(L.ap->mode_name(), "LOITER");
}

TEST(Companion, MissionAbortHoldsAndTouchdownDisarms) {
  ScriptedController ctl;
  Loop L(AutopilotProfile::kPx4, CompanionMode::kVisualServoing, &ctl);
  L.Run(3.0);
  ctl.fn = [](const deck::flight::OnboardInputs&) {
    deck::flight::ControllerOutput o;
    o.command_valid = true;
    o.state = deck::MissionState::kDone;
    o.motors_off = true;
    return o;
  };
  L.ap->SetOnGround(true);
  L.Run(1.0);
  EXPECT_EQ(L.companion->state(), CompanionState::kDone);
  EXPECT_FALSE(L.ap->armed());

  ScriptedController ctl2;
  Loop M(AutopilotProfile::kPx4, CompanionMode::kVisualServoing, &ctl2);
  M.Run(3.0);
  ctl2.fn = [](const deck::flight::OnboardInputs&) {
    deck::flight::ControllerOutput o;
    o.command_valid = true;
    o.state = deck::MissionState::kAbort;
    o.abort_reason = deck::AbortReason::kTargetLost;
    return o;
  };
  M.Run(0.5);
  EXPECT_EQ(M.companion->hold_reason(), HoldReason::kMissionAbort);
  EXPECT_STREQ(M.ap->mode_name(), "AUTO.LOITER");
}

TEST(Companion, GuardNeverSendsNonFiniteOrOutOfLimitCommands) {
  ScriptedController ctl;
  int k = 0;
  ctl.fn = [&k](const deck::flight::OnboardInputs&) {
    deck::flight::ControllerOutput o;
    o.command_valid = true;
    o.state = deck::MissionState::kServo;
    const double bad[4] = {std::nan(""), 1e9, -std::numeric_limits<double>::infinity(), 50.0};
    o.v_body_m_s = {bad[k % 4], bad[(k + 1) % 4], bad[(k + 2) % 4]};
    o.yaw_rate_rad_s = bad[(k + 3) % 4];
    o.gimbal_valid = true;
    o.gimbal_pitch_rad = bad[k % 4];
    ++k;
    return o;
  };
  Loop L(AutopilotProfile::kPx4, CompanionMode::kVisualServoing, &ctl);
  double worst_h = 0, worst_v = 0, worst_yaw = 0;
  L.on_step = [&] {
    const auto& sp = L.ap->setpoint();
    ASSERT_TRUE(sp.v_control_m_s.allFinite());
    ASSERT_TRUE(std::isfinite(sp.yaw_rate_rad_s));
    if (L.ap->external_control()) {
      worst_h = std::max(worst_h, std::hypot(sp.v_control_m_s.x(), sp.v_control_m_s.y()));
      worst_v = std::max(worst_v, std::abs(sp.v_control_m_s.z()));
      worst_yaw = std::max(worst_yaw, std::abs(sp.yaw_rate_rad_s));
    }
    ASSERT_TRUE(std::isfinite(L.ap->gimbal_pitch_rad()));
  };
  L.Run(4.0);
  EXPECT_GT(L.companion->counters().tx.guarded, 10u);
  EXPECT_EQ(L.ap->counters().setpoints_rejected, 0u);  // nothing non-finite went out
  EXPECT_LE(worst_h, L.cp.limits.max_horizontal_m_s + 1e-3);
  EXPECT_LE(worst_v, L.cp.limits.max_vertical_m_s + 1e-3);
  EXPECT_LE(worst_yaw, L.cp.limits.max_yaw_rate_rad_s + 1e-3);
  EXPECT_GE(L.ap->gimbal_pitch_rad(), L.cp.gimbal_min_pitch_rad - 1e-6);
  EXPECT_LE(L.ap->gimbal_pitch_rad(), L.cp.gimbal_max_pitch_rad + 1e-6);
}

// Precision landing: the deck 0.6 m ahead and 0.3 m right of the point below the camera, on the
// ground; the scripted controller reports its exact image. PX4 gets it in LOCAL_NED with the
// exposure time mapped onto its clock; ArduPilot in BODY_FRD with distance = |(x, y, z)|.
class PrecisionLanding : public ::testing::TestWithParam<AutopilotProfile> {};

TEST_P(PrecisionLanding, TargetInTheProfilesFrameAndClock) {
  ScriptedController ctl;
  const deck::CameraIntrinsics K{380.0, 380.0, 320.0, 180.0, 640, 360};
  Eigen::Vector3d deck_w(0.6, 0.3, 0.0);
  Loop* loop = nullptr;
  ctl.fn = [&](const deck::flight::OnboardInputs& in) {
    deck::flight::ControllerOutput o;
    o.state = deck::MissionState::kServo;
    // Camera pose from the onboard inputs (the same the companion uses) and the deck's image.
    const deck::Pose3 T_b_c = deck::BodyFromCamera(in.gimbal, {0.10, 0.0, 0.10});
    Eigen::Matrix3d R_b_c;
    for (int r = 0; r < 3; ++r)
      for (int c = 0; c < 3; ++c) R_b_c(r, c) = T_b_c.R[3 * r + c];
    const Eigen::Matrix3d R_w_b =
        Eigen::AngleAxisd(in.yaw_rad, Eigen::Vector3d::UnitZ()).toRotationMatrix();
    const Eigen::Vector3d p_w(in.p_local_m[0], in.p_local_m[1], in.p_local_m[2]);
    const Eigen::Vector3d c_w = p_w + R_w_b * Eigen::Vector3d(T_b_c.t[0], T_b_c.t[1], T_b_c.t[2]);
    const Eigen::Matrix3d R_w_c = R_w_b * R_b_c;
    deck::Pose3 T_c_d;
    const Eigen::Matrix3d R_c_d = R_w_c.transpose();  // deck frame = world axes
    const Eigen::Vector3d t_c_d = R_w_c.transpose() * (deck_w - c_w);
    for (int r = 0; r < 3; ++r) {
      for (int c = 0; c < 3; ++c) T_c_d.R[3 * r + c] = R_c_d(r, c);
      T_c_d.t[r] = t_c_d(r);
    }
    o.deck_valid = deck::ProjectCircle(K, T_c_d, 0.525, &o.deck_px);
    (void)loop;
    return o;
  };
  Loop L(GetParam(), CompanionMode::kPrecisionLanding, &ctl);
  loop = &L;
  L.Run(1.0);
  L.Run(4.0);
  EXPECT_GT(L.companion->counters().landing_targets_tx, 100u);
  EXPECT_GT(L.ap->counters().landing_targets, 100u);
  EXPECT_EQ(L.ap->counters().landing_targets_rejected, 0u);
  // The emulated precision landing used it: the vehicle moved over the deck and descends.
  const auto& tgt = L.ap->landing_target_local_m();
  // Range from the ring's size is first-order: a few cm at 4 m.
  EXPECT_NEAR(tgt[0], deck_w.x(), 0.08);
  EXPECT_NEAR(tgt[1], deck_w.y(), 0.08);
  EXPECT_NEAR(tgt[2], deck_w.z(), 0.15);
  EXPECT_NEAR(L.model.state().p_w_m.x(), deck_w.x(), 0.15);
  EXPECT_NEAR(L.model.state().p_w_m.y(), deck_w.y(), 0.15);
  EXPECT_GT(L.model.state().p_w_m.z(), -3.5);  // descending
  if (GetParam() == AutopilotProfile::kPx4) {
    // time_usec (companion clock) mapped by PX4's own TIMESYNC: the exposure on its clock.
    const std::int64_t exposure = L.companion->last_output().frame_exposure_ns;
    EXPECT_NEAR(static_cast<double>(L.ap->landing_target_time_ns()),
                static_cast<double>(L.ap->AutopilotTimeNs(exposure)), 5.0 * kMs);
    EXPECT_STREQ(L.ap->mode_name(), "AUTO.PRECLAND");
  } else {
    EXPECT_STREQ(L.ap->mode_name(), "LAND");
  }
}

INSTANTIATE_TEST_SUITE_P(Companion, PrecisionLanding,
                         ::testing::Values(AutopilotProfile::kPx4, AutopilotProfile::kArduPilot),
                         [](const auto& info) {
                           return std::string(deck::flight::ToString(info.param));
                         });

TEST(Companion, MalformedInputIsCountedAndIgnored) {
  ScriptedController ctl;
  Loop L(AutopilotProfile::kPx4, CompanionMode::kVisualServoing, &ctl);
  L.Run(3.0);
  ASSERT_EQ(L.companion->state(), CompanionState::kEngaged);
  std::mt19937 rng(7);
  std::vector<std::uint8_t> junk(20000);
  for (auto& b : junk) b = static_cast<std::uint8_t>(rng());
  // Corrupted copies of real traffic too: flipped bytes inside valid packets.
  L.on_step = [&] {
    std::vector<std::uint8_t> copy = L.to_companion.bytes;
    for (std::size_t i = 0; i < copy.size(); i += 37) copy[i] ^= 0x5a;
    L.companion->OnMavlinkBytes(copy.data(), copy.size(), L.t);
    L.companion->OnMavlinkBytes(junk.data() + (L.t / kMs) % 10000, 500, L.t);
  };
  L.Run(2.0);
  const auto& rx = L.companion->counters().rx;
  EXPECT_GT(rx.bad_crc + rx.unknown_msgid, 100u);
  EXPECT_EQ(L.companion->state(), CompanionState::kEngaged);
  EXPECT_NEAR(L.model.state().v_w_m_s.x(), 1.0, 0.05);
}

TEST(Companion, SameInputsSameBytes) {
  auto run = [] {
    ScriptedController ctl;
    Loop L(AutopilotProfile::kPx4, CompanionMode::kVisualServoing, &ctl);
    L.Run(4.0);
    return L.all_down;
  };
  const std::vector<std::uint8_t> a = run(), b = run();
  ASSERT_GT(a.size(), 1000u);
  EXPECT_EQ(a, b);
}

TEST(Timesync, FastestRoundTripWins) {
  deck::flight::TimesyncParams p;
  p.window = 4;
  p.min_samples = 2;
  deck::flight::TimesyncEstimator ts(p);
  const std::int64_t offset = 123'456'789;
  // Remote answers at the midpoint plus queueing; the fastest trip is the truth.
  ts.AddRoundTrip(1'000'000, 1'000'000 + 2'000'000 + offset + 1'500'000,
                  1'000'000 + 4'000'000 + 3'000'000);
  EXPECT_FALSE(ts.converged());
  ts.AddRoundTrip(10'000'000, 10'000'000 + 500'000 + offset, 10'000'000 + 1'000'000);
  EXPECT_TRUE(ts.converged());
  EXPECT_EQ(ts.offset_ns(), offset);
  EXPECT_FALSE(ts.AddRoundTrip(20'000'000, 0, 20'000'001));               // tc1 = 0 is a request
  EXPECT_FALSE(ts.AddRoundTrip(30'000'000, 5, 29'000'000));               // from the future
  EXPECT_FALSE(ts.AddRoundTrip(30'000'000, 5, 30'000'000 + 60'000'000));  // too slow
  EXPECT_EQ(ts.LocalFromRemote(ts.RemoteFromLocal(42)), 42);
}

}  // namespace
