// The truck pass through MAVLink in lockstep: companion (pipeline side) and autopilot
// emulator (vehicle side) on one simulated byte link. See deck/sim/mavlink_loop.hpp.
#include "deck/sim/mavlink_loop.hpp"

#include <unistd.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <deque>
#include <vector>

#include "deck/core/status.hpp"
#include "deck/flight/companion.hpp"
#include "deck/flight/controller.hpp"
#include "deck/sim/autopilot_emulator.hpp"
#include "geometry.hpp"
#include "remote_companion.hpp"

namespace deck::sim {
namespace {

std::int64_t Ns(double s) { return std::llround(s * 1e9); }

// One direction of the link: messages delivered in order, each `latency` after it was sent.
class LinkQueue final : public flight::ByteSink, public internal::StampedSink {
 public:
  explicit LinkQueue(std::int64_t latency_ns) : latency_ns_(latency_ns) {}
  void set_clock(std::int64_t now_ns) { now_ns_ = now_ns; }
  void Write(const std::uint8_t* data, std::size_t size) noexcept override {
    WriteAt(data, size, now_ns_);
  }
  void WriteAt(const std::uint8_t* data, std::size_t size, std::int64_t sent_ns) override {
    queue_.push_back({sent_ns + latency_ns_, std::vector<std::uint8_t>(data, data + size)});
    ++packets_;
  }
  template <typename F>
  void Deliver(std::int64_t now_ns, F&& to) {
    while (!queue_.empty() && queue_.front().first <= now_ns) {
      const auto& m = queue_.front();
      to(m.second.data(), m.second.size(), m.first);
      queue_.pop_front();
    }
  }
  std::uint64_t packets() const { return packets_; }

 private:
  std::int64_t latency_ns_;
  std::int64_t now_ns_ = 0;
  std::deque<std::pair<std::int64_t, std::vector<std::uint8_t>>> queue_;
  std::uint64_t packets_ = 0;
};

// The autopilot's estimate: the truth plus the simulator's last odometry error. The emulator
// reads its state; its own Step is unused (the simulator steps the real vehicle).
class EstimateModel final : public VehicleModel {
 public:
  void Reset(const VehicleState& s) override { s_ = s; }
  void Step(const VelocitySetpoint&, const VehicleEnvironment&, double) override {}
  const VehicleState& state() const override { return s_; }
  std::string_view name() const override { return "estimate"; }
  void Set(const VehicleState& truth, const Eigen::Vector3d& dp, double droll, double dpitch,
           double dyaw) {
    s_ = truth;
    s_.p_w_m += dp;
    const Eigen::Vector2d rp = RollPitchOf(truth.q_w_body);
    s_.yaw_rad = truth.yaw_rad + dyaw;
    s_.q_w_body = Eigen::Quaterniond(internal::RotZYX(s_.yaw_rad, rp[1] + dpitch, rp[0] + droll));
  }

 private:
  VehicleState s_;
};

// Counts the controller's frames (the companion skips it when it has no telemetry or holds).
class CountingController final : public flight::Controller {
 public:
  explicit CountingController(std::unique_ptr<flight::Controller> c) : c_(std::move(c)) {}
  void OnLasers(const LaserReading& r) noexcept override { c_->OnLasers(r); }
  flight::ControllerOutput OnFrame(const flight::OnboardInputs& in) noexcept override {
    ++frames_;
    return c_->OnFrame(in);
  }
  void Reset() noexcept override { c_->Reset(); }
  const char* name() const noexcept override { return c_->name(); }
  const PipelineOutput* last_pipeline_output() const noexcept override {
    return c_->last_pipeline_output();
  }
  std::uint64_t frames() const { return frames_; }

 private:
  std::unique_ptr<flight::Controller> c_;
  std::uint64_t frames_ = 0;
};

}  // namespace

bool MavlinkLoopParams::IsValid(std::string* why) const {
  if (!(std::isfinite(link_latency_s) && link_latency_s >= 0 && link_latency_s < 0.5)) {
    if (why) *why = "MavlinkLoopParams.link_latency_s must be in [0, 0.5)";
    return false;
  }
  if (!(std::isfinite(companion_timeout_s) && companion_timeout_s > 0 &&
        companion_timeout_s <= 600)) {
    if (why) *why = "MavlinkLoopParams.companion_timeout_s must be in (0, 600]";
    return false;
  }
  return true;
}

namespace {

// Everything of one run: both ends and the link between them.
struct Loop {
  Loop(const ScenarioParams& P, const MavlinkLoopParams& L, const PipelineSetup& setup)
      : to_autopilot(Ns(L.link_latency_s)),
        to_companion(Ns(L.link_latency_s)),
        dt_s(P.physics_dt_s) {
    real = MakeVehicle(P);
    AutopilotEmulatorParams ap;
    ap.autopilot = L.ardupilot ? EmulatedAutopilot::kArduPilot : EmulatedAutopilot::kPx4;
    ap.laser_side_angle_rad = P.lasers.side_angle_rad;
    ap.laser_max_m = std::min(P.lasers.max_range_m, 599.0);
    ap.distance_sensor_rate_hz = P.lasers.rate_hz;
    ap.gimbal_initial_pitch_rad = P.gimbal.hover_pitch_rad;
    autopilot_params = ap;
    if (!L.companion_executable.empty()) {
      // What a user would put on deck_companion's command line for this vehicle.
      internal::RemoteCompanionSetup rs;
      rs.executable = L.companion_executable;
      rs.extra_args = L.companion_args;
      rs.ardupilot = L.ardupilot;
      rs.timeout_s = L.companion_timeout_s;
      rs.verbose = L.companion_verbose;
      rs.width = setup.K.width;
      rs.height = setup.K.height;
      rs.fx = setup.K.fx;
      rs.fy = setup.K.fy;
      rs.cx = setup.K.cx;
      rs.cy = setup.K.cy;
      rs.target_speed_kmh = P.truck.speed_kmh;
      rs.deck_radius_m = setup.deck.ring_outer_radius_m;
      for (int i = 0; i < 3; ++i)
        rs.camera_offset_m[i] = setup.t_body_cam_m[static_cast<size_t>(i)];
      rs.max_horizontal_m_s = P.uav.limits.max_horizontal_m_s;
      rs.max_vertical_m_s = P.uav.limits.max_vertical_m_s;
      rs.max_yaw_rate_rad_s = P.uav.limits.max_yaw_rate_rad_s;
      rs.engage_after_s = 0.5;  // as below
      rs.controller = ToString(P.controller);
      rs.legs_below_body_m = P.uav.legs_below_body_m;
      rs.command_latency_s = OursParamsFor(P).command_latency_s;
      remote = std::make_unique<internal::RemoteCompanion>();
      remote->Start(rs);  // a failure is reported by the run (companion_error)
      return;
    }
    std::string why;
    std::unique_ptr<flight::Controller> ctl;
    if (P.controller == Controller::kOurs)
      ctl = flight::OursController::Create(OursParamsFor(P), setup, &why);
    else
      ctl = flight::PaperController::Create(P.pipeline, setup, &why);
    DECK_ENSURE(ctl != nullptr, "MavlinkLoop: the controller rejected the params");
    controller = std::make_unique<CountingController>(std::move(ctl));
    flight::CompanionParams cp = flight::CompanionParams::For(
        L.ardupilot ? flight::AutopilotProfile::kArduPilot : flight::AutopilotProfile::kPx4,
        flight::CompanionMode::kVisualServoing);
    cp.camera = setup.K;
    cp.t_body_cam_m = setup.t_body_cam_m;
    cp.deck_radius_m = setup.deck.ring_outer_radius_m;
    cp.target_speed_m_s = P.truck.speed_kmh / 3.6;
    cp.target_course_rad = 0.0;  // the road's x axis at the hover point (straight road)
    cp.limits = P.uav.limits;
    // The run starts about 1.5 s before the truck trips the lasers, hovering: take over as soon
    // as the companion allows (0.5 s of set-points streaming at 25 Hz; PX4 wants > 2 Hz)
    // rather than after the default second, which a real flight spends long before the truck
    // comes. Until then the autopilot holds position on its (noisy) estimate.
    cp.engage_after_s = 0.5;
    companion = std::make_unique<flight::Companion>(cp, controller.get(), &to_autopilot);
  }

  // After the simulator reset the vehicle: the emulator starts holding where it is.
  void Start() {
    estimate.Set(real->state(), Eigen::Vector3d::Zero(), 0.0, 0.0, 0.0);
    autopilot = std::make_unique<AutopilotEmulator>(autopilot_params, &estimate, &to_companion);
    autopilot->SetExternalGimbalPitch(autopilot_params.gimbal_initial_pitch_rad);
  }

  // The vehicle side and the link at a physics step's time, now_ns (the autopilot samples the
  // state and the lasers the simulator has then). The emulator's model is the estimate: `env`
  // is not used by it.
  void Advance(double dt, const VehicleEnvironment& env) {
    now_ns = Ns(static_cast<double>(steps) * dt);
    ++steps;
    estimate.Set(real->state(), odom_dp, odom_droll, odom_dpitch, odom_dyaw);
    to_autopilot.Deliver(now_ns, [&](const std::uint8_t* d, std::size_t n, std::int64_t t) {
      autopilot->OnMavlinkBytes(d, n, t);
    });
    to_companion.set_clock(now_ns);
    autopilot->Step(dt, env, now_ns);
    if (remote) {
      // The companion reads each message when it arrives (one receive per arrival time); its
      // answers leave on the link at the clock the in-process companion's would (the last
      // step's).
      std::int64_t group_ns = -1;
      to_companion.Deliver(now_ns, [&](const std::uint8_t* d, std::size_t n, std::int64_t t) {
        if (group_ns >= 0 && t != group_ns)
          remote->Receive(group_ns, prev_now_ns, &to_autopilot, &remote_release);
        group_ns = t;
        remote->SendMavlink(d, n);
      });
      if (group_ns >= 0) remote->Receive(group_ns, prev_now_ns, &to_autopilot, &remote_release);
      prev_now_ns = now_ns;
      std::int64_t finish = -1;
      if (done_ns >= 0 && done_ns <= now_ns) {
        finish = done_ns;
        done_ns = -1;
      }
      const std::uint64_t before = remote->to_autopilot();
      if (remote->Tick(now_ns, finish, &to_autopilot, &remote_release) && finish >= 0 &&
          remote_release.mavlink_sent_at_finish > before) {
        awaiting = true;
        awaiting_sent_ns = finish;
        awaiting_available_ns = available_ns;
      }
      return;
    }
    to_companion.Deliver(now_ns, [&](const std::uint8_t* d, std::size_t n, std::int64_t t) {
      companion->OnMavlinkBytes(d, n, t);
    });
    FinishDue();
    to_autopilot.set_clock(now_ns);
    companion->Tick(now_ns);
  }

  // The outputs of the pending frame leave at its decision time.
  void FinishDue() {
    if (remote || done_ns < 0 || done_ns > now_ns) return;
    to_autopilot.set_clock(done_ns);
    const std::uint64_t before = companion->counters().setpoints_tx;
    companion->FinishFrame(done_ns);
    if (companion->counters().setpoints_tx != before) {
      awaiting = true;
      awaiting_sent_ns = done_ns;
      awaiting_available_ns = available_ns;
    }
    done_ns = -1;
  }

  std::unique_ptr<VehicleModel> real;
  EstimateModel estimate;
  LinkQueue to_autopilot, to_companion;
  std::unique_ptr<CountingController> controller;
  std::unique_ptr<flight::Companion> companion;
  AutopilotEmulatorParams autopilot_params;
  std::unique_ptr<AutopilotEmulator> autopilot;
  // --mavlink-udp: the companion process (then `controller` and `companion` are null).
  std::unique_ptr<internal::RemoteCompanion> remote;
  flight::FrameRelease remote_release;  // its state after the last message
  double dt_s;
  long steps = 0;
  std::int64_t now_ns = 0, prev_now_ns = 0;
  std::int64_t done_ns = -1, available_ns = 0;
  Eigen::Vector3d odom_dp = Eigen::Vector3d::Zero();
  double odom_droll = 0, odom_dpitch = 0, odom_dyaw = 0;
  // Latency of the set-point sent for the last frame (frame available -> at the vehicle).
  bool awaiting = false;
  std::int64_t awaiting_sent_ns = 0, awaiting_available_ns = 0;
  int latency_n = 0;
  double latency_sum = 0, latency_max = 0, added_sum = 0, added_max = 0;
};

// The real vehicle, stepped by the simulator with the autopilot's set-point; each step also
// runs the autopilot and the link.
class LoopVehicle final : public VehicleModel {
 public:
  explicit LoopVehicle(std::shared_ptr<Loop> l) : l_(std::move(l)) {}
  void Reset(const VehicleState& s) override {
    l_->real->Reset(s);
    l_->Start();
  }
  void Step(const VelocitySetpoint& sp, const VehicleEnvironment& env, double dt) override {
    l_->real->Step(sp, env, dt);
    // The gimbal device reports its attitude as it is (its own IMU), from the next step on.
    if (std::isfinite(env.gimbal_pitch_rad))
      l_->autopilot->SetExternalGimbalPitch(env.gimbal_pitch_rad);
    if (env.gimbal_joints_valid) l_->autopilot->SetExternalGimbalJoints(env.gimbal_joints_rad);
  }
  const VehicleState& state() const override { return l_->real->state(); }
  std::string_view name() const override { return l_->real->name(); }
  double thrust_over_weight() const override { return l_->real->thrust_over_weight(); }

 private:
  std::shared_ptr<Loop> l_;
};

// The companion as the simulator's pipeline.
class LoopPipeline final : public OnboardPipeline {
 public:
  explicit LoopPipeline(std::shared_ptr<Loop> l) : l_(std::move(l)) {}

  void OnLaser(const LaserReading& r) override { l_->autopilot->SetLaserRanges(r.range_m); }

  PipelineOutput OnFrame(const CameraFrame& f, const OnboardInput& in) override {
    Loop& l = *l_;
    l.FinishDue();
    // The autopilot's estimate error, from this frame's odometry.
    const VehicleState& x = l.real->state();
    const Eigen::Vector2d rp = RollPitchOf(x.q_w_body);
    l.odom_dp = in.odometry.p_w_m - x.p_w_m;
    l.odom_droll = in.odometry.roll_rad - rp[0];
    l.odom_dpitch = in.odometry.pitch_rad - rp[1];
    l.odom_dyaw = in.odometry.yaw_rad - x.yaw_rad;

    if (l.remote) {
      l.available_ns = Ns(in.t_available_s);
      l.done_ns = Ns(in.t_decision_s);
      PipelineOutput out;
      out.setpoint_valid = false;
      flight::FrameRelease& rel = l.remote_release;
      if (l.remote->Frame(f.image, Ns(f.t_exposure_s), l.done_ns, l.now_ns, &l.to_autopilot,
                          &rel) &&
          rel.ran) {
        PipelineStatus st;
        st.state = static_cast<MissionState>(rel.mission_state);
        st.abort_reason = static_cast<AbortReason>(rel.abort_reason);
        st.trigger = static_cast<TriggerSource>(rel.trigger);
        st.t_trigger_s = rel.t_trigger_s;
        st.deck_detected = rel.deck_detected != 0;
        last_status_ = st;
        out.status = Status(st);
      } else {
        out.status = Status(last_status_);
        out.status.trigger = TriggerSource::kNone;
        out.status.t_trigger_s = -1.0;
        out.status.deck_detected = false;
      }
      reported_state_ = out.status.state;
      return out;
    }
    const std::uint64_t before = l.controller->frames();
    l.available_ns = Ns(in.t_available_s);
    // In lockstep the processing takes no simulated time: the companion runs the controller
    // at the modelled decision time (the in-process pipeline's clock) and its outputs leave
    // then (FinishDue).
    l.done_ns = Ns(in.t_decision_s);
    l.companion->OnFrame(f.image, Ns(f.t_exposure_s), l.done_ns);
    PipelineOutput out;
    out.setpoint_valid = false;  // the vehicle gets its set-points from the autopilot
    if (l.controller->frames() != before) {
      const PipelineOutput& po = *l.controller->last_pipeline_output();
      out.track = po.track;
      out.servo_ok = po.servo_ok;
      out.servo = po.servo;
      out.mission = po.mission;
      last_status_ = po.status;
      out.status = Status(po.status);
    } else {  // not run (no telemetry yet, hold, done): the last status, nothing new
      out.status = Status(last_status_);
      out.status.trigger = TriggerSource::kNone;
      out.status.t_trigger_s = -1.0;
      out.status.deck_detected = false;
    }
    reported_state_ = out.status.state;
    return out;
  }

  // Every physics step at t_s, after the frames and before the actuators: the autopilot and
  // the link run at t_s, and the autopilot's set-point goes to the vehicle.
  bool Poll(double t_s, PipelineOutput* out) override {
    Loop& l = *l_;
    l.Advance(l.dt_s, VehicleEnvironment{});
    const VelocitySetpoint& sp = l.autopilot->setpoint();
    bool any = false;
    if (first_ || sp.v_control_m_s != last_sp_.v_control_m_s ||
        sp.yaw_rate_rad_s != last_sp_.yaw_rate_rad_s || sp.motors_off != last_sp_.motors_off ||
        sp.a_ff_control_m_s2 != last_sp_.a_ff_control_m_s2) {
      out->setpoint = sp;
      out->setpoint_valid = true;
      last_sp_ = sp;
      first_ = false;
      any = true;
    } else {
      out->setpoint_valid = false;
    }
    // The set-point of the last frame reached the vehicle.
    if (l.awaiting && l.autopilot->last_setpoint_rx_ns() >= l.awaiting_sent_ns) {
      l.awaiting = false;
      const double total = 1e-9 * static_cast<double>(Ns(t_s) - l.awaiting_available_ns);
      const double added = 1e-9 * static_cast<double>(Ns(t_s) - l.awaiting_sent_ns);
      ++l.latency_n;
      l.latency_sum += total;
      l.latency_max = std::max(l.latency_max, total);
      l.added_sum += added;
      l.added_max = std::max(l.added_max, added);
    }
    const std::uint64_t g = l.autopilot->counters().gimbal_commands;
    if (g != gimbal_commands_) {
      gimbal_commands_ = g;
      out->gimbal = {true, GimbalAngles{0.0, l.autopilot->gimbal_target_pitch_rad(), 0.0}};
      any = true;
    }
    const PipelineStatus s = Status(last_status_);
    if (s.state != reported_state_) any = true;
    out->status = s;
    out->status.trigger = TriggerSource::kNone;
    out->status.t_trigger_s = -1.0;
    out->status.deck_detected = false;
    reported_state_ = s.state;
    return any;
  }

  std::string_view name() const override {
    return l_->controller && std::string_view(l_->controller->name()) == "ours"
               ? "ours via mavlink"
               : "paper via mavlink";
  }

  PipelineReport Report() const override {
    const Loop& l = *l_;
    PipelineReport r;
    const double n = std::max(1, l.latency_n);
    r.figures = {{"frame_to_vehicle_mean_ms", 1e3 * l.latency_sum / n},
                 {"frame_to_vehicle_max_ms", 1e3 * l.latency_max},
                 {"added_mean_ms", 1e3 * l.added_sum / n},
                 {"added_max_ms", 1e3 * l.added_max},
                 {"latency_samples", static_cast<double>(l.latency_n)}};
    const AutopilotEmulatorCounters& a = l.autopilot->counters();
    auto errors = [](const flight::MavlinkRxCounters& rx) {
      return rx.bad_crc + rx.unknown_msgid + rx.invalid_fields + rx.seq_gaps + rx.mavlink1;
    };
    if (l.remote) {
      const flight::FrameRelease& rel = l.remote_release;
      r.figures.emplace_back("to_autopilot_packets", static_cast<double>(l.to_autopilot.packets()));
      r.figures.emplace_back("to_companion_packets", static_cast<double>(l.remote->to_companion()));
      r.figures.emplace_back("rx_errors", static_cast<double>(rel.rx_errors + errors(a.rx)));
      r.figures.emplace_back("setpoints_tx", static_cast<double>(rel.setpoints_tx));
      const auto state = static_cast<flight::CompanionState>(rel.companion_state);
      r.figures.emplace_back("companion_hold", state == flight::CompanionState::kHold ? 1.0 : 0.0);
      r.figures.emplace_back("companion_error", l.remote->failed() ? 1.0 : 0.0);
      r.figures.emplace_back("process_frame_wall_mean_ms", l.remote->frame_wall_mean_ms());
      r.figures.emplace_back("process_frame_wall_max_ms", l.remote->frame_wall_max_ms());
      r.figures.emplace_back("process_tick_wall_mean_ms", l.remote->tick_wall_mean_ms());
      r.note = l.remote->failed()
                   ? l.remote->error()
                   : std::string("companion process ") + flight::ToString(state) + ", hold " +
                         flight::ToString(static_cast<flight::HoldReason>(rel.hold_reason)) +
                         ", autopilot " + l.autopilot->mode_name();
      return r;
    }
    const flight::CompanionCounters& c = l.companion->counters();
    r.figures.emplace_back("to_autopilot_packets", static_cast<double>(l.to_autopilot.packets()));
    r.figures.emplace_back("to_companion_packets", static_cast<double>(l.to_companion.packets()));
    r.figures.emplace_back("rx_errors", static_cast<double>(errors(c.rx) + errors(a.rx)));
    r.figures.emplace_back("guarded", static_cast<double>(c.tx.guarded));
    r.figures.emplace_back("setpoints_tx", static_cast<double>(c.setpoints_tx));
    const bool hold = l.companion->state() == flight::CompanionState::kHold;
    r.figures.emplace_back("companion_hold", hold ? 1.0 : 0.0);
    r.note = std::string("companion ") + flight::ToString(l.companion->state()) + ", hold " +
             flight::ToString(l.companion->hold_reason()) + ", autopilot " +
             l.autopilot->mode_name();
    return r;
  }

 private:
  // The pipeline's status as the run sees it: the controller's mission state, except that
  // touchdown counts as done only once the autopilot disarmed (the motors stop through
  // MAVLink), and a companion hold for any reason but the mission's abort ends the run as an
  // abort ("commanded": the companion commanded the hold).
  PipelineStatus Status(PipelineStatus s) const {
    const Loop& l = *l_;
    if (s.state == MissionState::kDone && l.autopilot->armed()) s.state = MissionState::kTouchdown;
    const bool hold = l.remote ? l.remote->failed() || static_cast<flight::CompanionState>(
                                                           l.remote_release.companion_state) ==
                                                           flight::CompanionState::kHold
                               : l.companion->state() == flight::CompanionState::kHold;
    if (hold && s.state != MissionState::kAbort) {
      s.state = MissionState::kAbort;
      s.abort_reason = AbortReason::kCommanded;
    }
    return s;
  }

  std::shared_ptr<Loop> l_;
  PipelineStatus last_status_;
  VelocitySetpoint last_sp_;
  bool first_ = true;
  std::uint64_t gimbal_commands_ = 0;
  MissionState reported_state_ = MissionState::kHover;
};

}  // namespace

bool MakeMavlinkPlugins(const ScenarioParams& params, const MavlinkLoopParams& loop,
                        RunPlugins* plugins, std::string* why) {
  std::string w;
  if (!loop.IsValid(&w) || !params.IsValid(&w)) {
    if (why) *why = w;
    return false;
  }
  if (params.road.curvature_1_m != 0.0) {
    if (why)
      *why = "--mavlink needs a straight road: the companion's feed-forward is a constant course";
    return false;
  }
  if (!loop.companion_executable.empty() &&
      ::access(loop.companion_executable.c_str(), X_OK) != 0) {
    if (why) *why = "the companion '" + loop.companion_executable + "' is not an executable file";
    return false;
  }
  if (params.pipeline.use_measured_delay) {
    if (why) *why = "--mavlink runs in lockstep: the processing delay must be modelled";
    return false;
  }
  if (params.controller == Controller::kOurs) {
    auto probe =
        flight::OursController::Create(OursParamsFor(params), MakePipelineSetup(params), &w);
    if (!probe) {
      if (why) *why = "ours controller: " + w;
      return false;
    }
  } else {
    auto probe = flight::PaperController::Create(params.pipeline, MakePipelineSetup(params), &w);
    if (!probe) {
      if (why) *why = "paper controller: " + w;
      return false;
    }
  }
  const ScenarioParams P = params;
  const MavlinkLoopParams L = loop;
  *plugins = RunPlugins{};
  plugins->vehicle_and_pipeline = [P, L](const PipelineSetup& setup,
                                         std::unique_ptr<VehicleModel>* vehicle,
                                         std::unique_ptr<OnboardPipeline>* pipeline) {
    auto l = std::make_shared<Loop>(P, L, setup);
    *vehicle = std::make_unique<LoopVehicle>(l);
    *pipeline = std::make_unique<LoopPipeline>(l);
  };
  return true;
}

}  // namespace deck::sim
