// deck_autopilot_sim: the vehicle side as its own process, for protocol tests and wiring checks.
// The autopilot emulator (deck::sim::AutopilotEmulator) on a UDP MAVLink link, flying a
// first-order velocity model (until the simulator's VehicleModel implementations land), and a
// camera on the frame stream (tcp://): one static deck on a flat ground, seen from the
// emulated vehicle's camera pose. The truck-pass world comes with `deckbench sim --mavlink`.
//
//   deck_autopilot_sim --autopilot px4 --mavlink udpout:127.0.0.1:14540 --frames
//   tcp://127.0.0.1:5600
#include <poll.h>
#include <CLI/CLI.hpp>
#include <nlohmann/json.hpp>
#include <opencv2/core.hpp>

#include <cmath>
#include <csignal>
#include <cstdio>
#include <fstream>
#include <vector>

#include "deck/core/camera.hpp"
#include "deck/flight/transport.hpp"
#include "deck/servo/frames.hpp"
#include "deck/sim/autopilot_emulator.hpp"
#include "deck/synth/deck_pattern_render.hpp"

namespace {

volatile std::sig_atomic_t g_stop = 0;
void OnSignal(int) { g_stop = 1; }

// First-order velocity response (tau), level attitude: stands in for the simulator's models.
class FirstOrderVehicle : public deck::sim::VehicleModel {
 public:
  explicit FirstOrderVehicle(double tau_s) : tau_(tau_s) {}
  void Reset(const deck::sim::VehicleState& s) override { s_ = s; }
  void Step(const deck::sim::VelocitySetpoint& sp, const deck::sim::VehicleEnvironment&,
            double dt) override {
    const Eigen::Matrix3d R =
        Eigen::AngleAxisd(s_.yaw_rad, Eigen::Vector3d::UnitZ()).toRotationMatrix();
    const Eigen::Vector3d v =
        sp.motors_off ? Eigen::Vector3d::Zero() : Eigen::Vector3d(R * sp.v_control_m_s);
    s_.a_w_m_s2 = (v - s_.v_w_m_s) / tau_;
    s_.v_w_m_s += s_.a_w_m_s2 * dt;
    s_.p_w_m += s_.v_w_m_s * dt;
    s_.p_w_m.z() = std::min(s_.p_w_m.z(), -0.15);  // the ground
    s_.yaw_rad += sp.yaw_rate_rad_s * dt;
    s_.q_w_body = Eigen::Quaterniond(Eigen::AngleAxisd(s_.yaw_rad, Eigen::Vector3d::UnitZ()));
  }
  const deck::sim::VehicleState& state() const override { return s_; }
  std::string_view name() const override { return "first-order"; }

 private:
  double tau_;
  deck::sim::VehicleState s_;
};

}  // namespace

int main(int argc, char** argv) {
  CLI::App app{
      "deck_autopilot_sim: an emulated PX4 or ArduPilot on MAVLink 2 with a camera on "
      "deck's frame stream, for deck_companion (docs/flight-stack.md). Exit codes: 0 ok, "
      "1 bad usage, 2 link unusable."};
  std::string autopilot = "px4", mavlink = "udpout:127.0.0.1:14540",
              frames = "tcp://127.0.0.1:5600", json_path;
  double duration_s = 10.0, fps = 30.0, altitude = 4.0, camera_stop_s = -1.0,
         telemetry_stop_s = -1.0;
  std::vector<double> deck_xy{0.5, 0.2};
  app.add_option("--autopilot", autopilot, "px4 or ardupilot")
      ->check(CLI::IsMember({"px4", "ardupilot"}))
      ->capture_default_str();
  app.add_option("--mavlink", mavlink, "udpin:HOST:PORT or udpout:HOST:PORT")
      ->capture_default_str();
  app.add_option("--frames", frames, "frame stream to serve, tcp://HOST:PORT")
      ->capture_default_str();
  app.add_option("--fps", fps, "camera rate")->capture_default_str()->check(CLI::Range(1.0, 120.0));
  app.add_option("--duration", duration_s, "run time, s")->capture_default_str();
  app.add_option("--altitude", altitude, "start hovering this high, m")->capture_default_str();
  app.add_option("--deck", deck_xy, "deck centre on the ground, local x y, m")->expected(2);
  app.add_option("--camera-stop", camera_stop_s,
                 "stop the camera at this time, s (camera-loss test)");
  app.add_option("--telemetry-stop", telemetry_stop_s,
                 "stop sending MAVLink at this time, s (link-loss test; still receives)");
  app.add_option("--json", json_path, "write what the vehicle saw here on exit");
  try {
    app.parse(argc, argv);
  } catch (const CLI::ParseError& e) {
    return app.exit(e) == 0 ? 0 : 1;
  }
  deck::flight::MavlinkLink link;
  deck::Status s = link.Open(mavlink);
  deck::flight::FrameStreamServer camera;
  if (s.ok()) s = camera.Listen(frames);
  if (!s.ok()) {
    std::fprintf(stderr, "deck_autopilot_sim: %s\n", s.message().c_str());
    return 2;
  }
  std::signal(SIGINT, OnSignal);
  std::signal(SIGTERM, OnSignal);

  // The link can be muted (link-loss test) without the emulator knowing.
  struct MutableSink : deck::flight::ByteSink {
    deck::flight::MavlinkLink* link = nullptr;
    bool muted = false;
    void Write(const std::uint8_t* d, std::size_t n) noexcept override {
      if (!muted) link->Write(d, n);
    }
  } sink;
  sink.link = &link;
  FirstOrderVehicle model(0.35);
  deck::sim::VehicleState s0;
  s0.p_w_m = {0.0, 0.0, -altitude};
  model.Reset(s0);
  deck::sim::AutopilotEmulatorParams ap;
  ap.autopilot = autopilot == "px4" ? deck::sim::EmulatedAutopilot::kPx4
                                    : deck::sim::EmulatedAutopilot::kArduPilot;
  deck::sim::AutopilotEmulator emulator(ap, &model, &sink);

  const deck::CameraIntrinsics K{380.0, 380.0, 320.0, 180.0, 640, 360};
  const deck::synth::DeckPatternSpec spec;
  deck::synth::DeckShading shading;
  shading.supersample = 2;
  cv::Mat frame(K.height, K.width, CV_8UC1);
  std::vector<std::uint8_t> rx(65536);
  const std::int64_t t0 = deck::flight::MonotonicNowNs();
  std::int64_t last = t0, next_frame = t0;
  std::uint64_t seq = 0, frames_sent = 0;
  while (!g_stop) {
    const std::int64_t now = deck::flight::MonotonicNowNs();
    const double t = (now - t0) * 1e-9;
    if (t > duration_s) break;
    pollfd pfd{link.fd(), POLLIN, 0};
    ::poll(&pfd, 1, 2);
    for (std::size_t n; (n = link.Read(rx.data(), rx.size())) > 0;)
      emulator.OnMavlinkBytes(rx.data(), n, deck::flight::MonotonicNowNs());
    const std::int64_t n2 = deck::flight::MonotonicNowNs();
    sink.muted = telemetry_stop_s >= 0 && t >= telemetry_stop_s;
    // Lasers over a flat ground (nadir and +-30 deg rolled).
    const double h = -model.state().p_w_m.z();
    const double c30 = std::cos(ap.laser_side_angle_rad);
    emulator.SetLaserRanges({h / c30, h, h / c30});
    emulator.SetOnGround(h <= 0.151);
    emulator.Step((n2 - last) * 1e-9, deck::sim::VehicleEnvironment{}, n2);
    last = n2;
    camera.Accept();
    if (n2 >= next_frame && !(camera_stop_s >= 0 && t >= camera_stop_s) && camera.connected()) {
      next_frame += static_cast<std::int64_t>(1e9 / fps);
      // The deck on the ground seen from the camera (pose from the vehicle and the gimbal).
      const deck::sim::VehicleState& st = model.state();
      const deck::Pose3 T_b_c = deck::BodyFromCamera(
          deck::GimbalAngles{0.0, emulator.gimbal_pitch_rad(), 0.0}, {0.10, 0.0, 0.10});
      Eigen::Matrix3d R_b_c;
      for (int r = 0; r < 3; ++r)
        for (int c = 0; c < 3; ++c) R_b_c(r, c) = T_b_c.R[3 * r + c];
      const Eigen::Matrix3d R_w_b =
          Eigen::AngleAxisd(st.yaw_rad, Eigen::Vector3d::UnitZ()).toRotationMatrix();
      const Eigen::Matrix3d R_c_w = (R_w_b * R_b_c).transpose();
      const Eigen::Vector3d c_w =
          st.p_w_m + R_w_b * Eigen::Vector3d(T_b_c.t[0], T_b_c.t[1], T_b_c.t[2]);
      const Eigen::Vector3d t_c = R_c_w * (Eigen::Vector3d(deck_xy[0], deck_xy[1], 0.0) - c_w);
      const Eigen::Vector3d r1 = R_c_w.col(0), r2 = R_c_w.col(1);
      frame.setTo(cv::Scalar(95));
      deck::synth::RenderDeck(
          spec,
          deck::synth::HomographyFromPose(K.fx, K.fy, K.cx, K.cy, {r1.x(), r1.y(), r1.z()},
                                          {r2.x(), r2.y(), r2.z()}, {t_c.x(), t_c.y(), t_c.z()}),
          shading, &frame);
      deck::flight::FrameHeader hdr;
      hdr.seq = seq++;
      hdr.exposure_ns = n2;
      hdr.width = K.width;
      hdr.height = K.height;
      hdr.stride = K.width;
      hdr.payload = K.width * K.height;
      hdr.mavlink_sent = emulator.packets_sent();
      if (camera.Send(hdr, frame.data)) ++frames_sent;
      deck::flight::FrameRelease rel;
      while (camera.ReadRelease(&rel, 0)) {
      }
    }
  }
  const auto& c = emulator.counters();
  nlohmann::json j = {
      {"autopilot", autopilot},
      {"mode", emulator.mode_name()},
      {"armed", emulator.armed()},
      {"failsafe", emulator.failsafe_active()},
      {"frames_sent", frames_sent},
      {"setpoints", c.setpoints},
      {"setpoints_rejected", c.setpoints_rejected},
      {"landing_targets", c.landing_targets},
      {"landing_targets_rejected", c.landing_targets_rejected},
      {"gimbal_commands", c.gimbal_commands},
      {"mode_changes", c.mode_changes},
      {"mode_changes_denied", c.mode_changes_denied},
      {"statustext", emulator.last_statustext()},
      {"position_m", {model.state().p_w_m.x(), model.state().p_w_m.y(), model.state().p_w_m.z()}},
      {"rx_bad_crc", c.rx.bad_crc}};
  std::fprintf(stderr,
               "deck_autopilot_sim: %s, %llu set-points, %llu landing targets, %llu frames\n",
               emulator.mode_name(), static_cast<unsigned long long>(c.setpoints),
               static_cast<unsigned long long>(c.landing_targets),
               static_cast<unsigned long long>(frames_sent));
  if (!json_path.empty()) std::ofstream(json_path) << j.dump(2) << "\n";
  return 0;
}
