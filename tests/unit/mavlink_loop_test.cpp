// The truck pass through MAVLink (deck/sim/mavlink_loop.hpp), and the one implementation of
// the paper's onboard logic: flight::PaperController is sim::PaperPipeline.
#include "deck/sim/mavlink_loop.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <map>
#include <memory>
#include <string>

#include "deck/flight/controller.hpp"
#include "deck/sim/truck_pass.hpp"

namespace {

using deck::sim::Outcome;
using deck::sim::RunResult;
using deck::sim::ScenarioParams;

// The companion's controller driven with the simulator's onboard data.
class ControllerAsPipeline final : public deck::sim::OnboardPipeline {
 public:
  ControllerAsPipeline(const deck::sim::PipelineParams& p, const deck::sim::PipelineSetup& s) {
    std::string why;
    ctl_ = deck::flight::PaperController::Create(p, s, &why);
    EXPECT_NE(ctl_, nullptr) << why;
  }
  void OnLaser(const deck::LaserReading& r) override { ctl_->OnLasers(r); }
  deck::sim::PipelineOutput OnFrame(const deck::sim::CameraFrame& f,
                                    const deck::sim::OnboardInput& in) override {
    deck::flight::OnboardInputs c;
    c.image = f.image;
    c.t_exposure_s = f.t_exposure_s;
    c.t_now_s = in.t_decision_s;
    c.gimbal = deck::GimbalAngles{0.0, f.gimbal_encoder_rad.pitch_rad + in.odometry.pitch_rad, 0.0};
    for (int i = 0; i < 3; ++i) {
      c.p_local_m[i] = in.odometry.p_w_m[i];
      c.v_local_m_s[i] = in.odometry.v_w_m_s[i];
      c.v_target_local_m_s[i] = in.v_vehicle_nominal_w_m_s[i];
    }
    c.yaw_rad = in.odometry.yaw_rad;
    c.yaw_rate_target_rad_s = in.yaw_rate_nominal_rad_s;
    const deck::flight::ControllerOutput o = ctl_->OnFrame(c);
    deck::sim::PipelineOutput out;
    out.setpoint.v_control_m_s = {o.v_body_m_s[0], o.v_body_m_s[1], o.v_body_m_s[2]};
    out.setpoint.yaw_rate_rad_s = o.yaw_rate_rad_s;
    out.setpoint.motors_off = o.motors_off;
    out.setpoint_valid = o.command_valid;
    out.gimbal = {o.gimbal_valid, deck::GimbalAngles{0.0, o.gimbal_pitch_rad, 0.0}};
    out.status.state = o.state;
    out.status.abort_reason = o.abort_reason;
    out.status.trigger = o.trigger;
    out.status.t_trigger_s = o.t_trigger_s;
    out.status.deck_detected = ctl_->last_track().status == deck::TrackStatus::kDetected;
    return out;
  }
  std::string_view name() const override { return "controller"; }

 private:
  std::unique_ptr<deck::flight::PaperController> ctl_;
};

// Our controller (flight::OursController) driven with the simulator's onboard data.
class OursAsPipeline final : public deck::sim::OnboardPipeline {
 public:
  OursAsPipeline(const deck::sim::OursPipelineParams& p, const deck::sim::PipelineSetup& s) {
    std::string why;
    ctl_ = deck::flight::OursController::Create(p, s, &why);
    EXPECT_NE(ctl_, nullptr) << why;
  }
  void OnLaser(const deck::LaserReading& r) override { ctl_->OnLasers(r); }
  deck::sim::PipelineOutput OnFrame(const deck::sim::CameraFrame& f,
                                    const deck::sim::OnboardInput& in) override {
    const deck::sim::Odometry& od = in.odometry;
    deck::flight::OnboardInputs c;
    c.image = f.image;
    c.t_exposure_s = f.t_exposure_s;
    c.t_now_s = in.t_decision_s;
    c.gimbal_joints_valid = true;
    c.gimbal_joints = f.gimbal_encoder_rad;
    for (int i = 0; i < 3; ++i) {
      c.p_local_now_m[i] = od.p_w_m[i];
      c.v_local_now_m_s[i] = od.v_w_m_s[i];
      c.omega_body_now_rad_s[i] = od.omega_body_rad_s[i];
      c.v_target_local_m_s[i] = in.v_vehicle_nominal_w_m_s[i];
    }
    c.yaw_now_rad = od.yaw_rad;
    c.roll_now_rad = od.roll_rad;
    c.pitch_now_rad = od.pitch_rad;
    c.t_odometry_s = od.t_s;
    c.yaw_rate_target_rad_s = in.yaw_rate_nominal_rad_s;
    const deck::flight::ControllerOutput o = ctl_->OnFrame(c);
    deck::sim::PipelineOutput out;
    out.setpoint.v_control_m_s = {o.v_body_m_s[0], o.v_body_m_s[1], o.v_body_m_s[2]};
    out.setpoint.a_ff_control_m_s2 = {o.a_ff_body_m_s2[0], o.a_ff_body_m_s2[1],
                                      o.a_ff_body_m_s2[2]};
    out.setpoint.yaw_rate_rad_s = o.yaw_rate_rad_s;
    out.setpoint.motors_off = o.motors_off;
    out.setpoint_valid = o.command_valid;
    out.gimbal = {o.gimbal_valid, deck::GimbalAngles{0.0, o.gimbal_pitch_rad, 0.0}};
    out.status = ctl_->last_pipeline_output()->status;
    return out;
  }
  std::string_view name() const override { return "ours controller"; }

 private:
  std::unique_ptr<deck::flight::OursController> ctl_;
};

double Figure(const RunResult& r, const std::string& name) {
  for (const auto& kv : r.pipeline_report.figures)
    if (kv.first == name) return kv.second;
  ADD_FAILURE() << "no figure " << name;
  return std::nan("");
}

TEST(PaperController, IsThePaperPipelineBitForBit) {
  const ScenarioParams p = ScenarioParams::ForSpeed(15.0);
  const RunResult direct = deck::sim::RunTruckPass(p, 2);
  deck::sim::RunPlugins plugins;
  plugins.pipeline = [&](const deck::sim::PipelineSetup& s) {
    return std::make_unique<ControllerAsPipeline>(p.pipeline, s);
  };
  const RunResult via = deck::sim::RunTruckPass(p, 2, nullptr, &plugins);
  EXPECT_EQ(via.outcome, direct.outcome);
  EXPECT_EQ(via.frames, direct.frames);
  EXPECT_EQ(via.frames_detected, direct.frames_detected);
  EXPECT_EQ(via.t_end_s, direct.t_end_s);
  EXPECT_EQ(via.touchdown_dx_m, direct.touchdown_dx_m);
  EXPECT_EQ(via.touchdown_dy_m, direct.touchdown_dy_m);
  EXPECT_EQ(via.t_trigger_s, direct.t_trigger_s);
}

TEST(OursController, IsTheOursPipelineBitForBit) {
  ScenarioParams p = ScenarioParams::ForSpeed(15.0);
  p.controller = deck::sim::Controller::kOurs;
  const RunResult direct = deck::sim::RunTruckPass(p, 2);
  ASSERT_EQ(direct.outcome, Outcome::kLanded) << direct.detail;
  deck::sim::RunPlugins plugins;
  const deck::sim::OursPipelineParams op = deck::sim::OursParamsFor(p);
  plugins.pipeline = [&](const deck::sim::PipelineSetup& s) {
    return std::make_unique<OursAsPipeline>(op, s);
  };
  const RunResult via = deck::sim::RunTruckPass(p, 2, nullptr, &plugins);
  EXPECT_EQ(via.outcome, direct.outcome);
  EXPECT_EQ(via.frames, direct.frames);
  EXPECT_EQ(via.frames_detected, direct.frames_detected);
  EXPECT_EQ(via.t_end_s, direct.t_end_s);
  EXPECT_EQ(via.touchdown_dx_m, direct.touchdown_dx_m);
  EXPECT_EQ(via.touchdown_dy_m, direct.touchdown_dy_m);
  EXPECT_EQ(via.v_rel_vertical_m_s, direct.v_rel_vertical_m_s);
}

TEST(MavlinkLoop, FliesOursThroughTheLink) {
  ScenarioParams p = ScenarioParams::ForSpeed(15.0);
  p.controller = deck::sim::Controller::kOurs;
  deck::sim::MavlinkLoopParams m;  // PX4, 1 ms
  deck::sim::RunPlugins plugins;
  std::string why;
  ASSERT_TRUE(deck::sim::MakeMavlinkPlugins(p, m, &plugins, &why)) << why;
  const RunResult a = deck::sim::RunTruckPass(p, 3, nullptr, &plugins);
  EXPECT_EQ(a.pipeline, "ours via mavlink");
  EXPECT_EQ(Figure(a, "rx_errors"), 0.0);
  EXPECT_EQ(Figure(a, "guarded"), 0.0);
  EXPECT_EQ(Figure(a, "companion_hold"), 0.0) << a.pipeline_report.note;
  // Our soft descent lands (the paper's 2 m/s final descent is a hard contact).
  EXPECT_EQ(a.outcome, Outcome::kLanded) << a.detail;
  EXPECT_LT(a.v_rel_vertical_m_s, 1.0);
  EXPECT_LT(a.touchdown_error_m, 0.3);
}

TEST(MavlinkLoop, RejectsWhatItCannotFly) {
  deck::sim::RunPlugins plugins;
  std::string why;
  ScenarioParams p = ScenarioParams::ForSpeed(15.0);
  deck::sim::MavlinkLoopParams m;
  m.link_latency_s = -1.0;
  EXPECT_FALSE(deck::sim::MakeMavlinkPlugins(p, m, &plugins, &why));
  EXPECT_NE(why.find("link_latency_s"), std::string::npos) << why;
  m = deck::sim::MavlinkLoopParams{};
  p.road.curvature_1_m = 0.005;
  EXPECT_FALSE(deck::sim::MakeMavlinkPlugins(p, m, &plugins, &why));
  EXPECT_NE(why.find("straight road"), std::string::npos) << why;
  p = ScenarioParams::ForSpeed(15.0);
  p.pipeline.use_measured_delay = true;
  EXPECT_FALSE(deck::sim::MakeMavlinkPlugins(p, m, &plugins, &why));
  EXPECT_TRUE(deck::sim::MakeMavlinkPlugins(ScenarioParams::ForSpeed(15.0), m, &plugins, &why))
      << why;
  EXPECT_TRUE(static_cast<bool>(plugins.vehicle_and_pipeline));
}

TEST(MavlinkLoop, FliesTheRunThroughTheLinkDeterministically) {
  const ScenarioParams p = ScenarioParams::ForSpeed(15.0);
  deck::sim::MavlinkLoopParams m;  // PX4, 1 ms
  deck::sim::RunPlugins plugins;
  std::string why;
  ASSERT_TRUE(deck::sim::MakeMavlinkPlugins(p, m, &plugins, &why)) << why;
  const RunResult direct = deck::sim::RunTruckPass(p, 3);
  const RunResult a = deck::sim::RunTruckPass(p, 3, nullptr, &plugins);
  const RunResult b = deck::sim::RunTruckPass(p, 3, nullptr, &plugins);
  // Deterministic by seed.
  EXPECT_EQ(a.outcome, b.outcome);
  EXPECT_EQ(a.t_end_s, b.t_end_s);
  EXPECT_EQ(a.touchdown_dx_m, b.touchdown_dx_m);
  EXPECT_EQ(a.frames, b.frames);
  // The link carried the run, cleanly: no decode errors, nothing clipped, no hold.
  EXPECT_EQ(a.pipeline, "paper via mavlink");
  EXPECT_EQ(Figure(a, "rx_errors"), 0.0);
  EXPECT_EQ(Figure(a, "guarded"), 0.0);
  EXPECT_EQ(Figure(a, "companion_hold"), 0.0) << a.pipeline_report.note;
  EXPECT_GT(Figure(a, "to_companion_packets"), 1000.0);
  EXPECT_GT(Figure(a, "setpoints_tx"), 20.0 * a.t_end_s * 0.8);  // >= 20 Hz while flying
  // Added latency: at least the link's, at most the link's plus two physics steps.
  const double added = Figure(a, "added_mean_ms");
  EXPECT_GE(added, 1e3 * m.link_latency_s);
  EXPECT_LE(Figure(a, "added_max_ms"), 1e3 * (m.link_latency_s + 2.0 * p.physics_dt_s) + 1e-6);
  EXPECT_GT(Figure(a, "latency_samples"), 30.0);
  // The same landing as in-process, up to the link's effect on this seed.
  EXPECT_EQ(a.trigger, direct.trigger);
  EXPECT_NEAR(a.t_trigger_s, direct.t_trigger_s, 0.1);
  const bool on_deck_direct =
      direct.outcome == Outcome::kLanded || direct.outcome == Outcome::kHard;
  const bool on_deck = a.outcome == Outcome::kLanded || a.outcome == Outcome::kHard;
  EXPECT_TRUE(on_deck_direct) << direct.detail;
  EXPECT_EQ(on_deck, on_deck_direct) << a.detail;
  EXPECT_NEAR(a.t_end_s, direct.t_end_s, 0.4);
  EXPECT_LT(std::hypot(a.touchdown_dx_m - direct.touchdown_dx_m,
                       a.touchdown_dy_m - direct.touchdown_dy_m),
            0.4);
}

TEST(MavlinkLoop, ArduPilotProfileFliesToo) {
  const ScenarioParams p = ScenarioParams::ForSpeed(15.0);
  deck::sim::MavlinkLoopParams m;
  m.ardupilot = true;
  deck::sim::RunPlugins plugins;
  std::string why;
  ASSERT_TRUE(deck::sim::MakeMavlinkPlugins(p, m, &plugins, &why)) << why;
  const RunResult a = deck::sim::RunTruckPass(p, 3, nullptr, &plugins);
  EXPECT_TRUE(a.outcome == Outcome::kLanded || a.outcome == Outcome::kHard) << a.detail;
  EXPECT_EQ(Figure(a, "rx_errors"), 0.0);
  EXPECT_NE(a.pipeline_report.note.find("GUIDED"), std::string::npos) << a.pipeline_report.note;
}

}  // namespace
