// The companion core: MAVLink in and out (mavgen's generated C), frames, the controller, safety.
#include "deck/flight/companion.hpp"

#include <algorithm>
#include <cmath>
#include <cstring>

#include <Eigen/Geometry>

#include "deck/core/status.hpp"
#include "flight/mav.hpp"
#include "flight/target_geometry.hpp"

namespace deck::flight {
namespace {

using internal::MavReader;
using internal::MavWriter;
namespace px4 = internal::px4;
namespace ardu = internal::ardu;

constexpr std::int64_t kNsPerS = 1'000'000'000;
std::int64_t Ns(double s) { return static_cast<std::int64_t>(std::llround(s * 1e9)); }

bool Fail(std::string* why, const std::string& m) {
  if (why) *why = m;
  return false;
}
bool Pos(double x) { return std::isfinite(x) && x > 0; }

// Velocity + yaw rate: ignore position (1, 2, 4), acceleration (64, 128, 256) and yaw (1024).
constexpr std::uint16_t kVelocityYawRateMask = 1 | 2 | 4 | 64 | 128 | 256 | 1024;
// Velocity + acceleration feed-forward + yaw rate: ignore position (1, 2, 4) and yaw (1024).
constexpr std::uint16_t kVelocityAccelYawRateMask = 1 | 2 | 4 | 1024;
// Limit of an acceleration feed-forward sent, m/s^2 per axis (3 g: beyond any multirotor's
// authority; the autopilot limits the tilt itself).
constexpr double kMaxAccelFf = 30.0;

}  // namespace

const char* ToString(AutopilotProfile p) {
  return p == AutopilotProfile::kPx4 ? "px4" : "ardupilot";
}
const char* ToString(CompanionMode m) {
  return m == CompanionMode::kPrecisionLanding ? "precision-landing" : "visual-servoing";
}
const char* ToString(HoldReason r) {
  switch (r) {
    case HoldReason::kNone:
      return "none";
    case HoldReason::kAutopilotLost:
      return "autopilot heartbeat lost";
    case HoldReason::kTelemetryLost:
      return "telemetry lost";
    case HoldReason::kCameraLost:
      return "camera lost";
    case HoldReason::kDeckLost:
      return "deck lost";
    case HoldReason::kOverrun:
      return "pipeline overrun";
    case HoldReason::kMissionAbort:
      return "mission abort";
    case HoldReason::kModeChanged:
      return "mode changed by pilot";
  }
  return "?";
}
const char* ToString(CompanionState s) {
  switch (s) {
    case CompanionState::kWaitingAutopilot:
      return "waiting-autopilot";
    case CompanionState::kStandby:
      return "standby";
    case CompanionState::kEngaging:
      return "engaging";
    case CompanionState::kEngaged:
      return "engaged";
    case CompanionState::kDone:
      return "done";
    case CompanionState::kHold:
      return "hold";
  }
  return "?";
}

CompanionParams CompanionParams::For(AutopilotProfile autopilot, CompanionMode mode) {
  CompanionParams p;
  p.autopilot = autopilot;
  p.mode = mode;
  p.landing_target_autopilot_clock = autopilot == AutopilotProfile::kArduPilot;
  // Precision landing: the autopilot or the pilot chooses when to land.
  p.engage = mode == CompanionMode::kVisualServoing ? EngagePolicy::kAuto : EngagePolicy::kPilot;
  return p;
}

bool CompanionParams::IsValid(std::string* why) const {
  if (!(Pos(heartbeat_rate_hz) && heartbeat_rate_hz <= 10))
    return Fail(why, "CompanionParams.heartbeat_rate_hz must be in (0, 10]");
  if (!(std::isfinite(setpoint_rate_hz) && setpoint_rate_hz >= 20 && setpoint_rate_hz <= 200))
    return Fail(why, "CompanionParams.setpoint_rate_hz must be in [20, 200]");
  if (!(Pos(timesync_rate_hz) && timesync_rate_hz <= 50))
    return Fail(why, "CompanionParams.timesync_rate_hz must be in (0, 50]");
  if (!(std::isfinite(engage_after_s) && engage_after_s >= 0.5))
    return Fail(why, "CompanionParams.engage_after_s must be >= 0.5 (PX4 needs the stream first)");
  if (!Pos(mode_retry_s)) return Fail(why, "CompanionParams.mode_retry_s must be > 0");
  if (!(Pos(heartbeat_timeout_s) && heartbeat_timeout_s > 1.0 / heartbeat_rate_hz))
    return Fail(why, "CompanionParams.heartbeat_timeout_s must exceed the heartbeat period");
  if (!Pos(telemetry_timeout_s) || !Pos(camera_timeout_s) || !Pos(deck_lost_timeout_s) ||
      !Pos(frame_budget_s) || !Pos(command_max_age_s))
    return Fail(why, "CompanionParams: the timeouts and frame_budget_s must be > 0");
  if (max_overrun_frames < 1) return Fail(why, "CompanionParams.max_overrun_frames must be >= 1");
  std::string w;
  if (!limits.IsValid(&w)) return Fail(why, "CompanionParams.limits: " + w);
  if (!(std::isfinite(gimbal_min_pitch_rad) && std::isfinite(gimbal_max_pitch_rad) &&
        gimbal_min_pitch_rad < gimbal_max_pitch_rad && gimbal_min_pitch_rad >= -M_PI &&
        gimbal_max_pitch_rad <= M_PI))
    return Fail(why, "CompanionParams.gimbal_min_pitch_rad must be < gimbal_max_pitch_rad");
  if (!camera.IsValid(&w)) return Fail(why, "CompanionParams.camera: " + w);
  for (double v : t_body_cam_m)
    if (!std::isfinite(v)) return Fail(why, "CompanionParams.t_body_cam_m must be finite");
  if (!Pos(deck_radius_m)) return Fail(why, "CompanionParams.deck_radius_m must be > 0");
  for (int id : laser_ids)
    if (id < 0 || id > 255) return Fail(why, "CompanionParams.laser_ids must be in [0, 255]");
  if (laser_ids[0] == laser_ids[1] || laser_ids[1] == laser_ids[2] || laser_ids[0] == laser_ids[2])
    return Fail(why, "CompanionParams.laser_ids must be distinct");
  if (!(std::isfinite(target_speed_m_s) && target_speed_m_s >= 0 && target_speed_m_s < 60))
    return Fail(why, "CompanionParams.target_speed_m_s must be in [0, 60)");
  if (!std::isfinite(target_course_rad))
    return Fail(why, "CompanionParams.target_course_rad must be finite");
  if (!timesync.IsValid(&w)) return Fail(why, "CompanionParams.timesync: " + w);
  if (!(std::isfinite(telemetry_rate_hz) && telemetry_rate_hz >= 0 && telemetry_rate_hz <= 500))
    return Fail(why, "CompanionParams.telemetry_rate_hz must be in [0, 500]");
  return true;
}

// ------------------------------------------------------------------------------------------

struct Companion::Impl {
  struct Attitude {
    std::int64_t t_ns = -1;
    double roll = 0, pitch = 0, yaw = 0;
    std::array<double, 3> rates{0, 0, 0};  // body rates, rad/s
  };
  struct Position {
    std::int64_t t_ns = -1;
    std::array<double, 3> p{0, 0, 0}, v{0, 0, 0};
  };
  struct GimbalSample {
    std::int64_t t_ns = -1;
    double pitch = 0.0;
    // The gimbal's attitude: earth frame, yaw relative to the vehicle's heading (w, x, y, z).
    std::array<double, 4> q{1.0, 0.0, 0.0, 0.0};
  };
  template <typename T>
  struct History {
    static constexpr int kSize = 64;
    std::array<T, kSize> ring{};
    int head = 0, count = 0;
    void Push(const T& x) {
      ring[head] = x;
      head = (head + 1) % kSize;
      if (count < kSize) ++count;
    }
    const T& Latest() const { return ring[(head + kSize - 1) % kSize]; }
    /// The newest sample not after t (the oldest one when all are later).
    const T& At(std::int64_t t_ns) const {
      for (int i = 1; i <= count; ++i) {
        const T& s = ring[(head + kSize - i) % kSize];
        if (s.t_ns <= t_ns) return s;
      }
      return ring[(head + kSize - count) % kSize];
    }
  };

  Impl(const CompanionParams& params, Controller* ctl, ByteSink* s)
      : p(params),
        controller(ctl),
        sink(s),
        writer(params.system_id, params.component_id),
        timesync(params.timesync) {
    writer.set_sink(s);
    laser_range.fill(std::nan(""));
    laser_latest.fill(std::nan(""));
  }

  CompanionParams p;
  Controller* controller;
  ByteSink* sink;
  MavReader reader;
  MavWriter writer;
  TimesyncEstimator timesync;
  CompanionCounters counters;
  CompanionLastOutput last;
  CompanionState state = CompanionState::kWaitingAutopilot;
  HoldReason hold_reason = HoldReason::kNone;
  bool started = false;
  std::int64_t t_start = 0;
  std::int64_t t_standby = -1;       // first autopilot heartbeat
  std::int64_t t_stream_start = -1;  // first set-point streamed
  std::int64_t t_heartbeat_rx = -1, t_telemetry_rx = -1;
  std::int64_t t_next_heartbeat = 0, t_next_timesync = 0, t_next_mode = 0;
  std::int64_t t_last_setpoint = -1, t_last_frame = -1, t_last_deck = -1, t_command = -1;
  bool ap_armed = false;
  std::uint32_t ap_custom_mode = 0;
  bool gimbal_configured = false;
  History<Attitude> attitudes;
  History<GimbalSample> gimbals;
  History<Position> positions;
  double gimbal_pitch = -1.5707963267948966;
  bool have_gimbal = false;
  std::uint32_t laser_stamp_ms = 0;
  int laser_mask = 0;
  std::int64_t laser_t = 0;
  std::array<double, 3> laser_range{}, laser_latest{};
  bool frame_pending = false;
  std::int64_t pending_exposure = 0, pending_arrival = 0;
  ControllerOutput pending;
  TargetEstimate target;
  int overrun_run = 0;
  bool deck_acquired = false;
  std::array<double, 3> cmd_v_body{0, 0, 0};
  std::array<double, 3> cmd_a_body{0, 0, 0};
  double cmd_yaw_rate = 0.0;
  bool hold_confirmed = false;
  int interval_acks = 0, interval_rounds = 0;  // MAV_CMD_SET_MESSAGE_INTERVAL
  std::int64_t t_next_interval = 0;

  // ---- helpers ----
  std::uint32_t EngagedMode() const {
    if (p.mode == CompanionMode::kVisualServoing)
      return p.autopilot == AutopilotProfile::kPx4 ? px4::Mode(px4::kMainOffboard) : ardu::kGuided;
    return p.autopilot == AutopilotProfile::kPx4 ? px4::Mode(px4::kMainAuto, px4::kAutoPrecland)
                                                 : ardu::kLand;
  }
  std::uint32_t HoldMode() const {
    return p.autopilot == AutopilotProfile::kPx4 ? px4::Mode(px4::kMainAuto, px4::kAutoLoiter)
                                                 : ardu::kLoiter;
  }
  bool IsMode(std::uint32_t custom, std::uint32_t want) const {
    if (p.autopilot == AutopilotProfile::kArduPilot) return custom == want;
    // PX4: the main mode decides; the sub mode only within AUTO.
    if (px4::Main(custom) != px4::Main(want)) return false;
    return px4::Main(want) != px4::kMainAuto || px4::Sub(custom) == px4::Sub(want);
  }
  // Autopilot boot time (ms) to the companion clock: through TIMESYNC once converged, else the
  // arrival time (the best there is).
  std::int64_t LocalFromAutopilotMs(std::uint32_t ms, std::int64_t now) const {
    if (!timesync.converged()) return now;
    const std::int64_t t = timesync.LocalFromRemote(static_cast<std::int64_t>(ms) * 1'000'000);
    // A stamp from the future or far in the past is not believed.
    if (t > now || t < now - kNsPerS) return now;
    return t;
  }

  void SendHeartbeat() {
    mavlink_heartbeat_t hb{};
    hb.type = MAV_TYPE_ONBOARD_CONTROLLER;
    hb.autopilot = MAV_AUTOPILOT_INVALID;
    hb.base_mode = 0;
    hb.custom_mode = 0;
    hb.system_status = state == CompanionState::kHold ? MAV_STATE_CRITICAL : MAV_STATE_ACTIVE;
    writer.Send(mavlink_msg_heartbeat_encode_status, hb, &counters.tx);
    ++counters.heartbeats_tx;
  }
  void SendStatusText(std::uint8_t severity, const char* text) {
    mavlink_statustext_t st{};
    st.severity = severity;
    std::strncpy(st.text, text, sizeof(st.text));  // 50 chars, not terminated when full
    writer.Send(mavlink_msg_statustext_encode_status, st, &counters.tx);
    ++counters.statustext_tx;
  }
  void SendCommand(std::uint16_t command, float p1, float p2 = 0, float p3 = 0, float p4 = 0,
                   float p5 = 0, float p6 = 0, float p7 = 0) {
    mavlink_command_long_t c{};
    c.target_system = p.system_id;
    c.target_component = p.autopilot_component_id;
    c.command = command;
    c.param1 = p1, c.param2 = p2, c.param3 = p3, c.param4 = p4, c.param5 = p5, c.param6 = p6,
    c.param7 = p7;
    writer.Send(mavlink_msg_command_long_encode_status, c, &counters.tx);
  }
  void SendMode(std::uint32_t custom) {
    ++counters.mode_requests;
    if (p.autopilot == AutopilotProfile::kPx4) {
      SendCommand(MAV_CMD_DO_SET_MODE, MAV_MODE_FLAG_CUSTOM_MODE_ENABLED, px4::Main(custom),
                  px4::Sub(custom));
    } else {
      SendCommand(MAV_CMD_DO_SET_MODE, MAV_MODE_FLAG_CUSTOM_MODE_ENABLED,
                  static_cast<float>(custom));
    }
  }
  // The telemetry the controller runs on, at telemetry_rate_hz (MAV_CMD_SET_MESSAGE_INTERVAL):
  // repeated every second until the autopilot accepted all three, at most 5 times.
  void RequestTelemetryRates(std::int64_t now) {
    if (!(p.telemetry_rate_hz > 0) || interval_acks >= 3 || interval_rounds >= 5 ||
        now < t_next_interval)
      return;
    const float us = static_cast<float>(1e6 / p.telemetry_rate_hz);
    interval_acks = 0;
    for (std::uint32_t id : {MAVLINK_MSG_ID_ATTITUDE, MAVLINK_MSG_ID_LOCAL_POSITION_NED,
                             MAVLINK_MSG_ID_GIMBAL_DEVICE_ATTITUDE_STATUS})
      SendCommand(MAV_CMD_SET_MESSAGE_INTERVAL, static_cast<float>(id), us);
    ++interval_rounds;
    t_next_interval = now + kNsPerS;
  }
  void SendTimesyncRequest(std::int64_t now) {
    mavlink_timesync_t ts{};
    ts.tc1 = 0;
    ts.ts1 = now;
    writer.Send(mavlink_msg_timesync_encode_status, ts, &counters.tx);
  }
  void SendSetpoint(std::int64_t now, bool zero) {
    BodyVelocity bv;
    if (!zero) {
      bv.v_body_m_s = cmd_v_body;
      bv.yaw_rate_rad_s = cmd_yaw_rate;
    }
    if (Saturate(p.limits, &bv)) ++counters.tx.guarded;  // non-finite -> 0, clipped to limits
    const double yaw = attitudes.count ? attitudes.Latest().yaw : 0.0;
    const double c = std::cos(yaw), s = std::sin(yaw);
    const std::array<double, 3> v{c * bv.v_body_m_s[0] - s * bv.v_body_m_s[1],
                                  s * bv.v_body_m_s[0] + c * bv.v_body_m_s[1], bv.v_body_m_s[2]};
    // The acceleration feed-forward (zero commands and controllers without one: none).
    std::array<double, 3> ab{0, 0, 0};
    bool accel = false;
    if (!zero) {
      for (int i = 0; i < 3; ++i) {
        double a = cmd_a_body[static_cast<size_t>(i)];
        if (!std::isfinite(a)) {
          a = 0.0;
          ++counters.tx.guarded;
        } else if (std::abs(a) > kMaxAccelFf) {
          a = std::clamp(a, -kMaxAccelFf, kMaxAccelFf);
          ++counters.tx.guarded;
        }
        ab[static_cast<size_t>(i)] = a;
        accel = accel || a != 0.0;
      }
    }
    mavlink_set_position_target_local_ned_t sp{};
    sp.time_boot_ms = static_cast<std::uint32_t>(
        std::max<std::int64_t>(0, timesync.RemoteFromLocal(now)) / 1'000'000);
    sp.target_system = p.system_id;
    sp.target_component = p.autopilot_component_id;
    sp.coordinate_frame = MAV_FRAME_LOCAL_NED;
    sp.type_mask = accel ? kVelocityAccelYawRateMask : kVelocityYawRateMask;
    sp.vx = static_cast<float>(v[0]);
    sp.vy = static_cast<float>(v[1]);
    sp.vz = static_cast<float>(v[2]);
    if (accel) {
      sp.afx = static_cast<float>(c * ab[0] - s * ab[1]);
      sp.afy = static_cast<float>(s * ab[0] + c * ab[1]);
      sp.afz = static_cast<float>(ab[2]);
    }
    sp.yaw_rate = static_cast<float>(bv.yaw_rate_rad_s);
    writer.Send(mavlink_msg_set_position_target_local_ned_encode_status, sp, &counters.tx);
    ++counters.setpoints_tx;
    if (t_stream_start < 0) t_stream_start = now;
    t_last_setpoint = now;
    last.v_local_m_s = v;
    last.yaw_rate_rad_s = bv.yaw_rate_rad_s;
    last.sent_ns = now;
  }
  void SendGimbal(double pitch) {
    if (!std::isfinite(pitch)) {
      ++counters.tx.guarded;
      return;
    }
    const double clipped = std::clamp(pitch, p.gimbal_min_pitch_rad, p.gimbal_max_pitch_rad);
    if (clipped != pitch) ++counters.tx.guarded;
    mavlink_gimbal_manager_set_pitchyaw_t g{};
    g.target_system = p.system_id;
    g.target_component = p.autopilot_component_id;  // the gimbal manager runs on the autopilot
    // Pitch relative to the horizon (pitch lock), yaw following the vehicle (no yaw lock).
    g.flags = GIMBAL_MANAGER_FLAGS_ROLL_LOCK | GIMBAL_MANAGER_FLAGS_PITCH_LOCK;
    g.gimbal_device_id = p.gimbal_device_id;
    g.pitch = static_cast<float>(clipped);
    g.yaw = 0.0f;
    g.pitch_rate = std::nanf("");
    g.yaw_rate = std::nanf("");
    writer.Send(mavlink_msg_gimbal_manager_set_pitchyaw_encode_status, g, &counters.tx);
    ++counters.gimbal_tx;
  }
  void SendLandingTarget(std::int64_t exposure, std::int64_t now) {
    const TargetEstimate& t = target;
    const bool px4_profile = p.autopilot == AutopilotProfile::kPx4;
    const std::array<double, 3>& xyz = px4_profile ? t.p_local_m : t.p_frd_m;
    // Vehicle to target (ArduPilot requires |(x, y, z)| with position_valid).
    const double dist = std::sqrt(t.p_frd_m[0] * t.p_frd_m[0] + t.p_frd_m[1] * t.p_frd_m[1] +
                                  t.p_frd_m[2] * t.p_frd_m[2]);
    bool finite = std::isfinite(dist) && std::isfinite(t.angle_x_rad) &&
                  std::isfinite(t.angle_y_rad) && std::isfinite(t.size_rad);
    for (double v : xyz) finite = finite && std::isfinite(v) && std::abs(v) < 1e5;
    if (!finite) {
      ++counters.tx.guarded;
      return;
    }
    // An autopilot-clock stamp needs the clock offset first (TIMESYNC converges in < 1 s).
    if (p.landing_target_autopilot_clock && !timesync.converged()) return;
    mavlink_landing_target_t lt{};
    const std::int64_t stamp =
        p.landing_target_autopilot_clock ? timesync.RemoteFromLocal(exposure) : exposure;
    lt.time_usec = static_cast<std::uint64_t>(std::max<std::int64_t>(0, stamp) / 1000);
    lt.target_num = 0;
    lt.frame = px4_profile ? MAV_FRAME_LOCAL_NED : MAV_FRAME_BODY_FRD;
    lt.angle_x = static_cast<float>(t.angle_x_rad);
    lt.angle_y = static_cast<float>(t.angle_y_rad);
    lt.distance = static_cast<float>(dist);
    lt.size_x = static_cast<float>(t.size_rad);
    lt.size_y = static_cast<float>(t.size_rad);
    lt.x = static_cast<float>(xyz[0]);
    lt.y = static_cast<float>(xyz[1]);
    lt.z = static_cast<float>(xyz[2]);
    lt.q[0] = 1.0f;
    lt.type = LANDING_TARGET_TYPE_VISION_FIDUCIAL;
    lt.position_valid = 1;
    writer.Send(mavlink_msg_landing_target_encode_status, lt, &counters.tx);
    ++counters.landing_targets_tx;
    last.target_m = xyz;
    last.sent_ns = now;
  }

  void Hold(HoldReason r, std::int64_t now) {
    if (state == CompanionState::kHold || state == CompanionState::kDone) return;
    state = CompanionState::kHold;
    hold_reason = r;
    hold_confirmed = false;
    char text[50];
    std::snprintf(text, sizeof(text), "deck: hold: %s", ToString(r));
    SendStatusText(MAV_SEVERITY_CRITICAL, text);
    if (r == HoldReason::kModeChanged) {
      hold_confirmed = true;  // the pilot has it: ask for nothing, send nothing more
      return;
    }
    if (p.mode == CompanionMode::kVisualServoing) SendSetpoint(now, /*zero=*/true);
    SendMode(HoldMode());
    t_next_mode = now + Ns(p.mode_retry_s);
  }

  void FlushLasers() {
    if (laser_mask == 0) return;
    LaserReading r;
    r.t_s = static_cast<double>(laser_t) * 1e-9;
    for (int i = 0; i < 3; ++i)
      r.range_m[i] = (laser_mask >> i) & 1 ? laser_range[i] : std::nan("");
    laser_latest = r.range_m;
    ++counters.laser_samples;
    if (controller) controller->OnLasers(r);
    laser_mask = 0;
    laser_range.fill(std::nan(""));
  }

  void Handle(const mavlink_message_t& m, std::int64_t now) {
    MavlinkRxCounters& rx = counters.rx;
    if (m.sysid != p.system_id) {
      ++rx.foreign;
      return;
    }
    const bool from_autopilot = m.compid == p.autopilot_component_id;
    switch (m.msgid) {
      case MAVLINK_MSG_ID_HEARTBEAT: {
        mavlink_heartbeat_t hb;
        mavlink_msg_heartbeat_decode(&m, &hb);
        if (!from_autopilot || hb.type == MAV_TYPE_GCS || hb.type == MAV_TYPE_ONBOARD_CONTROLLER ||
            hb.autopilot == MAV_AUTOPILOT_INVALID) {
          ++rx.unexpected;
          return;
        }
        const std::uint8_t want =
            p.autopilot == AutopilotProfile::kPx4 ? MAV_AUTOPILOT_PX4 : MAV_AUTOPILOT_ARDUPILOTMEGA;
        if (hb.autopilot != want) {
          ++rx.invalid_fields;  // the other autopilot: its modes mean something else
          return;
        }
        ++rx.used;
        ++counters.heartbeats_rx;
        t_heartbeat_rx = now;
        ap_armed = (hb.base_mode & MAV_MODE_FLAG_SAFETY_ARMED) != 0;
        ap_custom_mode = hb.custom_mode;
        return;
      }
      case MAVLINK_MSG_ID_ATTITUDE: {
        if (!from_autopilot) break;
        mavlink_attitude_t a;
        mavlink_msg_attitude_decode(&m, &a);
        if (!(std::isfinite(a.roll) && std::isfinite(a.pitch) && std::isfinite(a.yaw) &&
              std::abs(a.roll) <= 3.2f && std::abs(a.pitch) <= 1.6f && std::abs(a.yaw) <= 6.3f)) {
          ++rx.invalid_fields;
          return;
        }
        ++rx.used;
        const bool rates_ok = std::isfinite(a.rollspeed) && std::isfinite(a.pitchspeed) &&
                              std::isfinite(a.yawspeed) && std::abs(a.rollspeed) < 50.f &&
                              std::abs(a.pitchspeed) < 50.f && std::abs(a.yawspeed) < 50.f;
        Attitude at{LocalFromAutopilotMs(a.time_boot_ms, now), a.roll, a.pitch, a.yaw};
        if (rates_ok) at.rates = {a.rollspeed, a.pitchspeed, a.yawspeed};
        attitudes.Push(at);
        t_telemetry_rx = now;
        return;
      }
      case MAVLINK_MSG_ID_LOCAL_POSITION_NED: {
        if (!from_autopilot) break;
        mavlink_local_position_ned_t l;
        mavlink_msg_local_position_ned_decode(&m, &l);
        const float vals[6] = {l.x, l.y, l.z, l.vx, l.vy, l.vz};
        bool ok = true;
        for (int i = 0; i < 6; ++i) ok = ok && std::isfinite(vals[i]);
        ok = ok && std::abs(l.x) < 1e5f && std::abs(l.y) < 1e5f && std::abs(l.z) < 1e4f &&
             std::abs(l.vx) < 100.f && std::abs(l.vy) < 100.f && std::abs(l.vz) < 100.f;
        if (!ok) {
          ++rx.invalid_fields;
          return;
        }
        ++rx.used;
        positions.Push(Position{
            LocalFromAutopilotMs(l.time_boot_ms, now), {l.x, l.y, l.z}, {l.vx, l.vy, l.vz}});
        t_telemetry_rx = now;
        return;
      }
      case MAVLINK_MSG_ID_DISTANCE_SENSOR: {
        mavlink_distance_sensor_t d;
        mavlink_msg_distance_sensor_decode(&m, &d);
        int idx = -1;
        for (int i = 0; i < 3; ++i)
          if (p.laser_ids[i] == d.id) idx = i;
        if (idx < 0) {
          ++rx.unexpected;
          return;
        }
        ++rx.used;
        if (laser_mask != 0 && (d.time_boot_ms != laser_stamp_ms || ((laser_mask >> idx) & 1)))
          FlushLasers();
        if (laser_mask == 0) {
          laser_stamp_ms = d.time_boot_ms;
          laser_t = LocalFromAutopilotMs(d.time_boot_ms, now);
        }
        const bool in_range = d.max_distance > d.min_distance &&
                              d.current_distance >= d.min_distance &&
                              d.current_distance <= d.max_distance;
        laser_range[idx] = in_range ? d.current_distance * 0.01 : std::nan("");
        laser_mask |= 1 << idx;
        if (laser_mask == 7) FlushLasers();
        return;
      }
      case MAVLINK_MSG_ID_GIMBAL_DEVICE_ATTITUDE_STATUS: {
        mavlink_gimbal_device_attitude_status_t g;
        mavlink_msg_gimbal_device_attitude_status_decode(&m, &g);
        const double w = g.q[0], x = g.q[1], y = g.q[2], z = g.q[3];
        const double n = std::sqrt(w * w + x * x + y * y + z * z);
        if (!(std::isfinite(n) && std::abs(n - 1.0) < 0.01) ||
            (g.flags & GIMBAL_DEVICE_FLAGS_YAW_IN_EARTH_FRAME)) {
          ++rx.invalid_fields;  // (earth-frame yaw is fine for pitch, but not what we asked for)
          return;
        }
        ++rx.used;
        // z-y-x Euler pitch of the gimbal relative to the horizon.
        gimbal_pitch = std::asin(std::clamp(2.0 * (w * y - z * x) / (n * n), -1.0, 1.0));
        gimbals.Push(GimbalSample{
            LocalFromAutopilotMs(g.time_boot_ms, now), gimbal_pitch, {w / n, x / n, y / n, z / n}});
        have_gimbal = true;
        return;
      }
      case MAVLINK_MSG_ID_TIMESYNC: {
        mavlink_timesync_t ts;
        mavlink_msg_timesync_decode(&m, &ts);
        if (ts.tc1 == 0) {
          // A request: answer with our clock (PX4 maps our LANDING_TARGET stamps with it).
          if (ts.ts1 <= 0) {
            ++rx.invalid_fields;
            return;
          }
          ++rx.used;
          mavlink_timesync_t r{};
          r.tc1 = now;
          r.ts1 = ts.ts1;
          writer.Send(mavlink_msg_timesync_encode_status, r, &counters.tx);
          ++counters.timesync_requests_answered;
          return;
        }
        if (timesync.AddRoundTrip(ts.ts1, ts.tc1, now)) {
          ++rx.used;
          ++counters.timesync_replies;
        } else {
          ++rx.invalid_fields;
        }
        return;
      }
      case MAVLINK_MSG_ID_COMMAND_ACK: {
        mavlink_command_ack_t a;
        mavlink_msg_command_ack_decode(&m, &a);
        if (a.target_system != 0 &&
            (a.target_system != p.system_id ||
             (a.target_component != 0 && a.target_component != p.component_id))) {
          ++rx.foreign;
          return;
        }
        ++rx.used;
        if (a.result == MAV_RESULT_ACCEPTED || a.result == MAV_RESULT_IN_PROGRESS) {
          ++counters.commands_acked;
          if (a.command == MAV_CMD_SET_MESSAGE_INTERVAL) ++interval_acks;
        } else {
          ++counters.commands_denied;
        }
        return;
      }
      default:
        break;
    }
    ++rx.unexpected;
  }

  bool Ready(std::int64_t now) const {
    const bool telemetry = attitudes.count > 0 && positions.count > 0 && t_telemetry_rx >= 0 &&
                           now - t_telemetry_rx <= Ns(p.telemetry_timeout_s);
    const bool camera = t_last_frame >= 0 && now - t_last_frame <= Ns(p.camera_timeout_s);
    return telemetry && camera && timesync.converged();
  }

  void Tick(std::int64_t now) {
    if (!started) {
      started = true;
      t_start = now;
      t_next_heartbeat = now;
      t_next_timesync = now;
    }
    if (now >= t_next_heartbeat) {
      SendHeartbeat();
      t_next_heartbeat = now + Ns(1.0 / p.heartbeat_rate_hz);
    }
    if (now >= t_next_timesync) {
      SendTimesyncRequest(now);
      t_next_timesync = now + Ns(1.0 / p.timesync_rate_hz);
    }
    if (state == CompanionState::kWaitingAutopilot) {
      if (t_heartbeat_rx >= 0)
        state = CompanionState::kStandby;
      else
        return;
    }
    RequestTelemetryRates(now);
    const bool active = state == CompanionState::kStandby || state == CompanionState::kEngaging ||
                        state == CompanionState::kEngaged;
    if (active) {
      if (now - t_heartbeat_rx > Ns(p.heartbeat_timeout_s)) {
        Hold(HoldReason::kAutopilotLost, now);
      } else if (t_telemetry_rx >= 0 && now - t_telemetry_rx > Ns(p.telemetry_timeout_s)) {
        Hold(HoldReason::kTelemetryLost, now);
      } else if (t_last_frame >= 0 && now - t_last_frame > Ns(p.camera_timeout_s)) {
        Hold(HoldReason::kCameraLost, now);
      } else if (p.mode == CompanionMode::kPrecisionLanding && deck_acquired &&
                 now - t_last_deck > Ns(p.deck_lost_timeout_s)) {
        Hold(HoldReason::kDeckLost, now);
      } else if (state == CompanionState::kEngaged && !IsMode(ap_custom_mode, EngagedMode())) {
        Hold(HoldReason::kModeChanged, now);
      }
    }
    const std::int64_t period = Ns(1.0 / p.setpoint_rate_hz);
    switch (state) {
      case CompanionState::kWaitingAutopilot:
        break;
      case CompanionState::kStandby:
      case CompanionState::kEngaging:
        if (IsMode(ap_custom_mode, EngagedMode())) {
          state = CompanionState::kEngaged;
        } else if (p.engage == EngagePolicy::kAuto && now >= t_next_mode && Ready(now) &&
                   now - (p.mode == CompanionMode::kVisualServoing ? t_stream_start : t_standby) >=
                       Ns(p.engage_after_s) &&
                   (p.mode != CompanionMode::kVisualServoing || t_stream_start >= 0)) {
          SendMode(EngagedMode());
          state = CompanionState::kEngaging;
          t_next_mode = now + Ns(p.mode_retry_s);
        }
        [[fallthrough]];
      case CompanionState::kEngaged:
        if (p.mode == CompanionMode::kVisualServoing &&
            (t_last_setpoint < 0 || now - t_last_setpoint >= period)) {
          const bool stale = t_command < 0 || now - t_command > Ns(p.command_max_age_s);
          SendSetpoint(now, stale);
        }
        break;
      case CompanionState::kHold:
        if (hold_confirmed) break;
        if (IsMode(ap_custom_mode, HoldMode())) {
          hold_confirmed = true;  // the autopilot holds: stop streaming, it has the vehicle
          break;
        }
        if (now >= t_next_mode) {
          SendMode(HoldMode());
          t_next_mode = now + Ns(p.mode_retry_s);
        }
        if (p.mode == CompanionMode::kVisualServoing && now - t_last_setpoint >= period)
          SendSetpoint(now, /*zero=*/true);
        break;
      case CompanionState::kDone:
        if (ap_armed && now >= t_next_mode) {
          SendCommand(MAV_CMD_COMPONENT_ARM_DISARM, 0.0f, 21196.0f);  // force: on the deck
          t_next_mode = now + Ns(p.mode_retry_s);
        }
        break;
    }
  }

  void OnFrame(const ImageView& image, std::int64_t exposure, std::int64_t now) {
    ++counters.frames;
    if (image.empty() || image.width != p.camera.width || image.height != p.camera.height ||
        exposure > now || (t_last_frame >= 0 && exposure <= pending_exposure) ||
        image.stride_bytes < image.width) {
      ++counters.frames_rejected;
      return;
    }
    t_last_frame = now;
    if (!controller || state == CompanionState::kHold || state == CompanionState::kDone) return;
    // No odometry yet: the controller would see the vehicle on the ground at the origin.
    if (attitudes.count == 0 || positions.count == 0) {
      ++counters.frames_no_telemetry;
      return;
    }
    FlushLasers();
    OnboardInputs in;
    in.image = image;
    in.t_exposure_s = static_cast<double>(exposure) * 1e-9;
    in.t_now_s = static_cast<double>(now) * 1e-9;
    const Attitude att = attitudes.count ? attitudes.At(exposure) : Attitude{};
    const Position pos = positions.count ? positions.At(exposure) : Position{};
    // Position at the exposure: the sample before it, moved on by its velocity.
    const double dt =
        pos.t_ns >= 0 ? std::clamp(static_cast<double>(exposure - pos.t_ns) * 1e-9, 0.0, 0.1) : 0.0;
    for (int i = 0; i < 3; ++i) in.p_local_m[i] = pos.p[i] + pos.v[i] * dt;
    in.v_local_m_s = pos.v;
    in.yaw_rad = att.yaw;
    // The latest estimate, for decisions taken now (the mission, the feed-forward).
    const Position& pos_now = positions.Latest();
    in.p_local_now_m = pos_now.p;
    in.v_local_now_m_s = pos_now.v;
    in.yaw_now_rad = attitudes.Latest().yaw;
    // The gimbal at the exposure (its status stamped on the autopilot's clock).
    const GimbalSample gs = gimbals.count ? gimbals.At(exposure) : GimbalSample{};
    in.gimbal = GimbalAngles{0.0, gimbals.count ? gs.pitch : gimbal_pitch, 0.0};
    // The joints relative to the airframe (what the encoders read), from the gimbal's attitude
    // and the vehicle's at the exposure.
    if (gimbals.count) {
      const Eigen::Quaterniond q_g(gs.q[0], gs.q[1], gs.q[2], gs.q[3]);
      const Eigen::Matrix3d R_w_body = (Eigen::AngleAxisd(att.yaw, Eigen::Vector3d::UnitZ()) *
                                        Eigen::AngleAxisd(att.pitch, Eigen::Vector3d::UnitY()) *
                                        Eigen::AngleAxisd(att.roll, Eigen::Vector3d::UnitX()))
                                           .toRotationMatrix();
      const Eigen::Matrix3d R_w_gimbal =
          Eigen::AngleAxisd(att.yaw, Eigen::Vector3d::UnitZ()).toRotationMatrix() *
          q_g.toRotationMatrix();
      const Eigen::Matrix3d J = R_w_body.transpose() * R_w_gimbal;  // Rz(y) Ry(p) Rx(r)
      in.gimbal_joints =
          GimbalAngles{std::atan2(J(2, 1), J(2, 2)), std::asin(std::clamp(-J(2, 0), -1.0, 1.0)),
                       std::atan2(J(1, 0), J(0, 0))};
      in.gimbal_joints_valid = true;
    }
    const Attitude& att_now = attitudes.Latest();
    in.roll_now_rad = att_now.roll;
    in.pitch_now_rad = att_now.pitch;
    in.omega_body_now_rad_s = att_now.rates;
    in.t_odometry_s = static_cast<double>(pos_now.t_ns) * 1e-9;  // the velocity's time
    in.laser_range_m = laser_latest;
    in.v_target_local_m_s = {p.target_speed_m_s * std::cos(p.target_course_rad),
                             p.target_speed_m_s * std::sin(p.target_course_rad), 0.0};
    pending = controller->OnFrame(in);
    pending_exposure = exposure;
    pending_arrival = now;
    frame_pending = true;
    if (pending.deck_valid) {
      ++counters.frames_deck;
      target = EstimateTarget(pending.deck_px, p.camera, p.deck_radius_m, in.gimbal, p.t_body_cam_m,
                              in.p_local_m, att.roll, att.pitch, att.yaw);
    }
  }

  void FinishFrame(std::int64_t done) {
    if (!frame_pending) return;
    frame_pending = false;
    if (done - pending_arrival > Ns(p.frame_budget_s)) {
      ++counters.overruns;
      if (++overrun_run >= p.max_overrun_frames) Hold(HoldReason::kOverrun, done);
      return;
    }
    overrun_run = 0;
    if (state == CompanionState::kHold || state == CompanionState::kDone) return;
    last.frame_exposure_ns = pending_exposure;
    if (pending.deck_valid) {
      t_last_deck = done;
      deck_acquired = true;
      if (p.mode == CompanionMode::kPrecisionLanding && target.valid &&
          state != CompanionState::kWaitingAutopilot)
        SendLandingTarget(pending_exposure, done);
    }
    if (p.mode != CompanionMode::kVisualServoing) return;
    if (pending.command_valid) {
      cmd_v_body = pending.v_body_m_s;
      cmd_a_body = pending.a_ff_body_m_s2;
      cmd_yaw_rate = pending.yaw_rate_rad_s;
      t_command = done;
      // A new command goes out at once, also while the stream runs before the mode switch
      // (the autopilot may be in OFFBOARD/GUIDED before its next HEARTBEAT says so).
      const bool streaming =
          state == CompanionState::kEngaged ||
          ((state == CompanionState::kStandby || state == CompanionState::kEngaging) &&
           t_stream_start >= 0);
      if (streaming) SendSetpoint(done, false);
    }
    if (pending.gimbal_valid && state != CompanionState::kWaitingAutopilot)
      SendGimbal(pending.gimbal_pitch_rad);
    if (state != CompanionState::kEngaged) return;
    if (pending.state == MissionState::kAbort) {
      Hold(HoldReason::kMissionAbort, done);
    } else if (pending.motors_off) {
      state = CompanionState::kDone;
      SendStatusText(MAV_SEVERITY_NOTICE, "deck: touchdown, motors off");
      SendCommand(MAV_CMD_COMPONENT_ARM_DISARM, 0.0f, 21196.0f);
      t_next_mode = done + Ns(p.mode_retry_s);
    }
  }
};

Companion::Companion(const CompanionParams& params, Controller* controller, ByteSink* sink) {
  std::string why;
  DECK_ENSURE(params.IsValid(&why), "Companion: invalid CompanionParams (check IsValid)");
  impl_ = std::make_unique<Impl>(params, controller, sink);
}
Companion::~Companion() = default;

void Companion::OnMavlinkBytes(const std::uint8_t* data, std::size_t size,
                               std::int64_t now_ns) noexcept {
  if (!data) return;
  for (std::size_t i = 0; i < size; ++i)
    if (impl_->reader.Push(data[i], &impl_->counters.rx))
      impl_->Handle(impl_->reader.msg(), now_ns);
}
void Companion::OnFrame(const ImageView& image, std::int64_t exposure_ns,
                        std::int64_t now_ns) noexcept {
  impl_->OnFrame(image, exposure_ns, now_ns);
}
void Companion::FinishFrame(std::int64_t done_ns) noexcept { impl_->FinishFrame(done_ns); }
void Companion::Tick(std::int64_t now_ns) noexcept { impl_->Tick(now_ns); }
CompanionState Companion::state() const noexcept { return impl_->state; }
HoldReason Companion::hold_reason() const noexcept { return impl_->hold_reason; }
const CompanionCounters& Companion::counters() const noexcept { return impl_->counters; }
const CompanionLastOutput& Companion::last_output() const noexcept { return impl_->last; }
const TimesyncEstimator& Companion::timesync() const noexcept { return impl_->timesync; }
const ControllerOutput& Companion::last_controller_output() const noexcept {
  return impl_->pending;
}
const CompanionParams& Companion::params() const noexcept { return impl_->p; }
bool Companion::autopilot_armed() const noexcept { return impl_->ap_armed; }
std::uint32_t Companion::autopilot_custom_mode() const noexcept { return impl_->ap_custom_mode; }

}  // namespace deck::flight
