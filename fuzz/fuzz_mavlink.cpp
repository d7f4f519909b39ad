// libFuzzer target: arbitrary bytes as the MAVLink input of the companion (from the autopilot)
// and of the autopilot emulator (from the companion), interleaved with their timers and frames.
// Nothing may crash, and nothing either sends may be non-finite or out of its limits.
#include <cmath>
#include <cstddef>
#include <cstdint>
#include <cstdlib>
#include <vector>

#include "deck/flight/companion.hpp"
#include "deck/sim/autopilot_emulator.hpp"

namespace {

class Still : public deck::sim::VehicleModel {
 public:
  void Reset(const deck::sim::VehicleState& s) override { s_ = s; }
  void Step(const deck::sim::VelocitySetpoint& sp, const deck::sim::VehicleEnvironment&,
            double dt) override {
    if (!sp.v_control_m_s.allFinite() || !std::isfinite(sp.yaw_rate_rad_s)) std::abort();
    s_.v_w_m_s = sp.v_control_m_s;
    s_.p_w_m += s_.v_w_m_s * dt;
  }
  const deck::sim::VehicleState& state() const override { return s_; }
  std::string_view name() const override { return "still"; }

 private:
  deck::sim::VehicleState s_;
};

class Fixed : public deck::flight::Controller {
 public:
  void OnLasers(const deck::LaserReading& r) noexcept override {
    if (!std::isfinite(r.t_s)) std::abort();
  }
  deck::flight::ControllerOutput OnFrame(const deck::flight::OnboardInputs& in) noexcept override {
    for (double v : in.p_local_m)
      if (!std::isfinite(v)) std::abort();
    if (!std::isfinite(in.yaw_rad) || !std::isfinite(in.gimbal.pitch_rad)) std::abort();
    deck::flight::ControllerOutput o;
    o.command_valid = true;
    o.v_body_m_s = {1.0, 0.0, 0.0};
    o.deck_valid = true;
    o.deck_px = deck::Ellipse{320.0, 180.0, 40.0, 35.0, 0.0};
    o.gimbal_valid = true;
    o.gimbal_pitch_rad = -1.2;
    o.state = deck::MissionState::kServo;
    return o;
  }
  void Reset() noexcept override {}
  const char* name() const noexcept override { return "fixed"; }
};

struct Null : deck::flight::ByteSink {
  void Write(const std::uint8_t*, std::size_t) noexcept override {}
};

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  if (size < 1) return 0;
  const std::uint8_t flags = data[0];
  ++data;
  --size;
  const auto profile = (flags & 1) ? deck::flight::AutopilotProfile::kArduPilot
                                   : deck::flight::AutopilotProfile::kPx4;
  const auto mode = (flags & 2) ? deck::flight::CompanionMode::kPrecisionLanding
                                : deck::flight::CompanionMode::kVisualServoing;
  Fixed ctl;
  Null null;
  deck::flight::Companion companion(deck::flight::CompanionParams::For(profile, mode), &ctl, &null);
  Still model;
  deck::sim::AutopilotEmulatorParams ap;
  ap.autopilot =
      (flags & 4) ? deck::sim::EmulatedAutopilot::kArduPilot : deck::sim::EmulatedAutopilot::kPx4;
  deck::sim::AutopilotEmulator emulator(ap, &model, &null);
  static std::vector<std::uint8_t> image(640 * 360, 90);
  std::int64_t t = 1'000'000'000;
  // Chunks of up to 64 bytes, alternately to each side, 5 ms apart; a frame every 7 chunks.
  std::size_t i = 0;
  for (int k = 0; i < size; ++k) {
    const std::size_t n = std::min<std::size_t>(size - i, 1 + (data[i] & 63));
    if (k % 2 == 0)
      companion.OnMavlinkBytes(data + i, n, t);
    else
      emulator.OnMavlinkBytes(data + i, n, t);
    i += n;
    t += 5'000'000;
    emulator.Step(0.005, {}, t);
    if (k % 7 == 0) {
      companion.OnFrame(deck::ImageView(image.data(), 640, 360, 640), t - 1'000'000, t);
      companion.FinishFrame(t + 1'000'000);
    }
    companion.Tick(t);
    if (!std::isfinite(emulator.gimbal_pitch_rad())) std::abort();
    const auto& o = companion.last_output();
    for (double v : o.v_local_m_s)
      if (!std::isfinite(v) || std::abs(v) > 10.0) std::abort();
  }
  return 0;
}
