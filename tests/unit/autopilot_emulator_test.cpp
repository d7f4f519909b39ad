// The autopilot emulator's own rules, driven by raw MAVLink packed with the generated headers:
// PX4 OFFBOARD needs a stream first and fails safe when it stops; ArduPilot GUIDED zeroes a stale
// velocity; LANDING_TARGET frames each autopilot accepts; malformed set-points rejected.
#include <gtest/gtest.h>

#include <cmath>
#include <vector>

#include "deck/sim/autopilot_emulator.hpp"
#include "flight/mav.hpp"

namespace {

using deck::flight::internal::MavReader;
using deck::flight::internal::MavWriter;
using deck::sim::AutopilotEmulator;
using deck::sim::AutopilotEmulatorParams;
using deck::sim::EmulatedAutopilot;
namespace px4 = deck::flight::internal::px4;
constexpr std::int64_t kMs = 1'000'000;

class Hover : public deck::sim::VehicleModel {
 public:
  void Reset(const deck::sim::VehicleState& s) override { s_ = s; }
  void Step(const deck::sim::VelocitySetpoint& sp, const deck::sim::VehicleEnvironment&,
            double dt) override {
    s_.v_w_m_s = sp.v_control_m_s;  // yaw 0: control frame = world
    s_.p_w_m += s_.v_w_m_s * dt;
  }
  const deck::sim::VehicleState& state() const override { return s_; }
  std::string_view name() const override { return "ideal"; }

 private:
  deck::sim::VehicleState s_;
};

struct Sink : deck::flight::ByteSink {
  std::vector<std::uint8_t> bytes;
  void Write(const std::uint8_t* d, std::size_t n) noexcept override {
    bytes.insert(bytes.end(), d, d + n);
  }
};

struct Rig {
  explicit Rig(EmulatedAutopilot a) : gcs(1, 191) {
    p.autopilot = a;
    deck::sim::VehicleState s;
    s.p_w_m = {0, 0, -4};
    model.Reset(s);
    ap = std::make_unique<AutopilotEmulator>(p, &model, &out);
    gcs.set_sink(&in);
  }
  void Deliver() {
    ap->OnMavlinkBytes(in.bytes.data(), in.bytes.size(), t);
    in.bytes.clear();
  }
  void Step(double s) {
    for (std::int64_t end = t + static_cast<std::int64_t>(s * 1e9); t < end;) {
      t += 5 * kMs;
      ap->Step(0.005, {}, t);
    }
  }
  void Mode(std::uint32_t custom) {
    mavlink_command_long_t c{};
    c.target_system = 1;
    c.target_component = 1;
    c.command = MAV_CMD_DO_SET_MODE;
    c.param1 = MAV_MODE_FLAG_CUSTOM_MODE_ENABLED;
    if (p.autopilot == EmulatedAutopilot::kPx4) {
      c.param2 = px4::Main(custom);
      c.param3 = px4::Sub(custom);
    } else {
      c.param2 = static_cast<float>(custom);
    }
    gcs.Send(mavlink_msg_command_long_encode_status, c, &tx);
    Deliver();
  }
  void Setpoint(float vx, std::uint8_t frame = MAV_FRAME_LOCAL_NED, std::uint16_t mask = 0x05C7) {
    mavlink_set_position_target_local_ned_t s{};
    s.target_system = 1;
    s.coordinate_frame = frame;
    s.type_mask = mask;
    s.vx = vx;
    gcs.Send(mavlink_msg_set_position_target_local_ned_encode_status, s, &tx);
    Deliver();
  }
  AutopilotEmulatorParams p;
  Hover model;
  Sink in, out;
  std::unique_ptr<AutopilotEmulator> ap;
  MavWriter gcs;
  deck::flight::MavlinkTxCounters tx;
  std::int64_t t = 0;
};

TEST(AutopilotEmulator, Px4OffboardNeedsAStreamAndFailsSafe) {
  Rig r(EmulatedAutopilot::kPx4);
  r.Step(0.5);
  r.Mode(px4::Mode(px4::kMainOffboard));
  EXPECT_STREQ(r.ap->mode_name(), "POSCTL");
  EXPECT_EQ(r.ap->counters().mode_changes_denied, 1u);
  for (int i = 0; i < 25; ++i) {  // 1 s of set-points at 25 Hz
    r.Setpoint(2.0f);
    r.Step(0.04);
  }
  EXPECT_STREQ(r.ap->mode_name(), "POSCTL");  // streaming alone does not switch
  EXPECT_NEAR(r.model.state().v_w_m_s.x(), 0.0, 1e-9);
  r.Mode(px4::Mode(px4::kMainOffboard));
  EXPECT_TRUE(r.ap->external_control());
  for (int i = 0; i < 10; ++i) {
    r.Setpoint(2.0f);
    r.Step(0.04);
  }
  EXPECT_NEAR(r.model.state().v_w_m_s.x(), 2.0, 1e-6);
  // The stream stops: COM_OF_LOSS_T (1 s) later, AUTO.LOITER and a STATUSTEXT.
  r.Step(0.9);
  EXPECT_TRUE(r.ap->external_control());
  r.Step(0.2);
  EXPECT_STREQ(r.ap->mode_name(), "AUTO.LOITER");
  EXPECT_TRUE(r.ap->failsafe_active());
  EXPECT_EQ(r.ap->counters().failsafes, 1u);
  r.Step(3.0);
  EXPECT_LT(r.model.state().v_w_m_s.norm(), 0.05);
}

TEST(AutopilotEmulator, ArduPilotGuidedZeroesAStaleVelocity) {
  Rig r(EmulatedAutopilot::kArduPilot);
  r.Step(0.2);
  r.Mode(deck::flight::internal::ardu::kGuided);  // no stream needed
  EXPECT_STREQ(r.ap->mode_name(), "GUIDED");
  r.Setpoint(1.5f);
  r.Step(2.9);
  EXPECT_NEAR(r.model.state().v_w_m_s.x(), 1.5, 1e-6);
  r.Step(0.2);
  EXPECT_NEAR(r.model.state().v_w_m_s.x(), 0.0, 1e-9);
  EXPECT_STREQ(r.ap->mode_name(), "GUIDED");
}

TEST(AutopilotEmulator, RejectsMalformedSetpoints) {
  Rig r(EmulatedAutopilot::kArduPilot);
  r.Step(0.2);
  r.Mode(deck::flight::internal::ardu::kGuided);
  r.Setpoint(std::nanf(""));
  r.Setpoint(1.0f, MAV_FRAME_GLOBAL_RELATIVE_ALT);
  r.Setpoint(1.0f, MAV_FRAME_LOCAL_NED, 0);  // position + velocity + acceleration: not emulated
  EXPECT_EQ(r.ap->counters().setpoints_rejected, 3u);
  EXPECT_EQ(r.ap->counters().setpoints, 0u);
  r.Setpoint(1.0f, MAV_FRAME_BODY_NED);
  EXPECT_EQ(r.ap->counters().setpoints, 1u);
}

TEST(AutopilotEmulator, LandingTargetFramesPerAutopilot) {
  for (EmulatedAutopilot a : {EmulatedAutopilot::kPx4, EmulatedAutopilot::kArduPilot}) {
    Rig r(a);
    r.Step(0.2);
    mavlink_landing_target_t lt{};
    lt.position_valid = 1;
    lt.x = 0.5f;
    lt.y = -0.2f;
    lt.z = 4.0f;
    lt.distance = std::sqrt(0.25f + 0.04f + 16.0f);
    lt.frame = MAV_FRAME_BODY_FRD;
    r.gcs.Send(mavlink_msg_landing_target_encode_status, lt, &r.tx);
    lt.frame = MAV_FRAME_LOCAL_NED;
    r.gcs.Send(mavlink_msg_landing_target_encode_status, lt, &r.tx);
    lt.frame = MAV_FRAME_BODY_FRD;
    lt.distance = 1.0f;  // not |(x, y, z)|
    r.gcs.Send(mavlink_msg_landing_target_encode_status, lt, &r.tx);
    r.Deliver();
    // PX4 takes LOCAL_NED only; ArduPilot BODY_FRD with the right distance only.
    EXPECT_EQ(r.ap->counters().landing_targets, 1u);
    EXPECT_EQ(r.ap->counters().landing_targets_rejected, 2u);
    const auto& t = r.ap->landing_target_local_m();
    if (a == EmulatedAutopilot::kPx4) {
      EXPECT_NEAR(t[2], 4.0, 1e-6);  // absolute local position as sent
    } else {
      EXPECT_NEAR(t[2], 0.0, 1e-6);  // vehicle at z = -4 plus 4 m below it
    }
  }
}

TEST(AutopilotEmulator, TelemetryRatesAndClock) {
  Rig r(EmulatedAutopilot::kPx4);
  r.Step(2.0);
  MavReader reader;
  deck::flight::MavlinkRxCounters rx;
  int att = 0, pos = 0, dist = 0, hb = 0, gimbal = 0;
  std::uint32_t last_ms = 0;
  for (std::uint8_t b : r.out.bytes) {
    if (!reader.Push(b, &rx)) continue;
    switch (reader.msg().msgid) {
      case MAVLINK_MSG_ID_ATTITUDE:
        ++att;
        last_ms = mavlink_msg_attitude_get_time_boot_ms(&reader.msg());
        break;
      case MAVLINK_MSG_ID_LOCAL_POSITION_NED:
        ++pos;
        break;
      case MAVLINK_MSG_ID_DISTANCE_SENSOR:
        ++dist;
        break;
      case MAVLINK_MSG_ID_HEARTBEAT:
        ++hb;
        break;
      case MAVLINK_MSG_ID_GIMBAL_DEVICE_ATTITUDE_STATUS:
        ++gimbal;
        EXPECT_EQ(reader.msg().compid, MAV_COMP_ID_GIMBAL);
        break;
    }
  }
  EXPECT_EQ(rx.bad_crc, 0u);
  EXPECT_NEAR(att, 100, 2);
  EXPECT_NEAR(pos, 60, 2);
  EXPECT_NEAR(dist, 600, 6);
  EXPECT_NEAR(hb, 2, 1);
  EXPECT_NEAR(gimbal, 60, 2);
  // Its clock: 10 s since boot at the first step.
  EXPECT_NEAR(last_ms, 12000.0, 25.0);  // 50 Hz samples
}

TEST(AutopilotEmulator, SetMessageIntervalChangesTheStream) {
  Rig r(EmulatedAutopilot::kPx4);
  r.Step(0.2);
  auto interval = [&](std::uint32_t id, float us) {
    mavlink_command_long_t c{};
    c.target_system = 1;
    c.target_component = 1;
    c.command = MAV_CMD_SET_MESSAGE_INTERVAL;
    c.param1 = static_cast<float>(id);
    c.param2 = us;
    r.gcs.Send(mavlink_msg_command_long_encode_status, c, &r.tx);
    r.Deliver();
  };
  interval(MAVLINK_MSG_ID_LOCAL_POSITION_NED, 10000.0f);  // 100 Hz
  interval(MAVLINK_MSG_ID_HEARTBEAT, 10000.0f);           // not a stream it lets change
  interval(MAVLINK_MSG_ID_ATTITUDE, -1.0f);               // stopping is not supported
  EXPECT_EQ(r.ap->counters().interval_changes, 1u);
  r.out.bytes.clear();
  r.Step(1.0);
  MavReader reader;
  deck::flight::MavlinkRxCounters rx;
  int pos = 0, att = 0;
  for (std::uint8_t b : r.out.bytes) {
    if (!reader.Push(b, &rx)) continue;
    if (reader.msg().msgid == MAVLINK_MSG_ID_LOCAL_POSITION_NED) ++pos;
    if (reader.msg().msgid == MAVLINK_MSG_ID_ATTITUDE) ++att;
  }
  EXPECT_NEAR(pos, 100, 2);
  EXPECT_NEAR(att, 50, 2);  // unchanged
}

TEST(AutopilotEmulator, AccelerationFeedForwardReachesTheVehicle) {
  Rig r(EmulatedAutopilot::kArduPilot);
  r.Step(0.2);
  r.Mode(deck::flight::internal::ardu::kGuided);
  mavlink_set_position_target_local_ned_t s{};
  s.target_system = 1;
  s.coordinate_frame = MAV_FRAME_LOCAL_NED;
  s.type_mask = 1 | 2 | 4 | 1024;  // velocity + acceleration + yaw rate
  s.vx = 1.0f;
  s.afx = 2.0f;
  s.afy = -0.5f;
  r.gcs.Send(mavlink_msg_set_position_target_local_ned_encode_status, s, &r.tx);
  r.Deliver();
  EXPECT_EQ(r.ap->counters().setpoints, 1u);
  r.Step(0.01);
  EXPECT_NEAR(r.ap->setpoint().v_control_m_s.x(), 1.0, 1e-6);
  EXPECT_NEAR(r.ap->setpoint().a_ff_control_m_s2.x(), 2.0, 1e-6);
  EXPECT_NEAR(r.ap->setpoint().a_ff_control_m_s2.y(), -0.5, 1e-6);
  s.type_mask = 1 | 2 | 4 | 512 | 1024;  // acceleration as a force: not emulated
  r.gcs.Send(mavlink_msg_set_position_target_local_ned_encode_status, s, &r.tx);
  r.Deliver();
  EXPECT_EQ(r.ap->counters().setpoints_rejected, 1u);
}

}  // namespace
