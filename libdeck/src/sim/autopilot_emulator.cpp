// The autopilot emulator: PX4 / ArduPilot mode rules and MAVLink telemetry over a VehicleModel.
#include "deck/sim/autopilot_emulator.hpp"

#include <algorithm>
#include <cmath>
#include <cstring>

#include "deck/core/status.hpp"
#include "deck/flight/timesync.hpp"
#include "flight/mav.hpp"

namespace deck::sim {
namespace {

using flight::internal::MavReader;
using flight::internal::MavWriter;
namespace px4 = flight::internal::px4;
namespace ardu = flight::internal::ardu;

constexpr std::int64_t kNsPerS = 1'000'000'000;
std::int64_t Ns(double s) { return static_cast<std::int64_t>(std::llround(s * 1e9)); }
bool Rate(double hz) { return std::isfinite(hz) && hz > 0 && hz <= 1000; }
bool Pos(double x) { return std::isfinite(x) && x > 0; }

// A periodic timer on the caller's clock.
struct Timer {
  std::int64_t next = 0, period = 0;
  bool Due(std::int64_t now) {
    if (now < next) return false;
    next = std::max(next + period, now - period);  // no burst after a long step
    return true;
  }
};

}  // namespace

bool AutopilotEmulatorParams::IsValid(std::string* why) const {
  auto fail = [why](const char* m) {
    if (why) *why = m;
    return false;
  };
  if (!Rate(heartbeat_rate_hz) || !Rate(attitude_rate_hz) || !Rate(local_position_rate_hz) ||
      !Rate(distance_sensor_rate_hz) || !Rate(gimbal_status_rate_hz) ||
      !Rate(gimbal_manager_status_rate_hz) || !Rate(timesync_rate_hz))
    return fail("AutopilotEmulatorParams: every *_rate_hz must be in (0, 1000]");
  if (!Pos(offboard_min_rate_hz) || !Pos(offboard_loss_timeout_s) ||
      !Pos(guided_velocity_timeout_s) || !Pos(target_timeout_s))
    return fail("AutopilotEmulatorParams: offboard/guided/target rates and timeouts must be > 0");
  if (timesync_convergence_samples < 1)
    return fail("AutopilotEmulatorParams.timesync_convergence_samples must be >= 1");
  if (!(std::isfinite(plnd_lag_s) && plnd_lag_s >= 0 && plnd_lag_s <= 0.25))
    return fail("AutopilotEmulatorParams.plnd_lag_s must be in [0, 0.25] (ArduPilot's range)");
  if (!Pos(hold_kp_1_s) || !Pos(max_hold_speed_m_s) || !Pos(land_speed_m_s))
    return fail("AutopilotEmulatorParams: hold_kp_1_s, max_hold_speed_m_s, land_speed_m_s > 0");
  if (!Pos(gimbal_max_rate_rad_s) || !(gimbal_min_pitch_rad < gimbal_max_pitch_rad) ||
      !(gimbal_initial_pitch_rad >= gimbal_min_pitch_rad &&
        gimbal_initial_pitch_rad <= gimbal_max_pitch_rad))
    return fail("AutopilotEmulatorParams: gimbal rate > 0, min < max, initial pitch within");
  if (!(std::isfinite(laser_side_angle_rad) && std::abs(laser_side_angle_rad) < 1.5))
    return fail("AutopilotEmulatorParams.laser_side_angle_rad must be in (-1.5, 1.5)");
  if (!(laser_min_m >= 0 && laser_max_m > laser_min_m && laser_max_m < 600))
    return fail("AutopilotEmulatorParams: 0 <= laser_min_m < laser_max_m < 600");
  return true;
}

struct AutopilotEmulator::Impl {
  Impl(const AutopilotEmulatorParams& params, VehicleModel* m, flight::ByteSink* s)
      : p(params),
        defaults(params),
        model(m),
        writer(params.system_id, params.component_id),
        gimbal_writer(params.system_id, MAV_COMP_ID_GIMBAL),
        companion_clock([] {
          flight::TimesyncParams t;
          t.window = 16;
          t.min_samples = 1;
          return t;
        }()) {
    writer.set_sink(s);
    gimbal_writer.set_sink(s);
    lasers.fill(std::nan(""));
    custom_mode =
        p.autopilot == EmulatedAutopilot::kPx4 ? px4::Mode(px4::kMainPosctl) : ardu::kLoiter;
    gimbal_pitch = gimbal_target = p.gimbal_initial_pitch_rad;
    hold_point = model->state().p_w_m;
    target_local.fill(0.0);
  }

  AutopilotEmulatorParams p;
  AutopilotEmulatorParams defaults;  // p as constructed (the default stream rates)
  VehicleModel* model;
  MavReader reader;
  MavWriter writer, gimbal_writer;
  flight::TimesyncEstimator companion_clock;  // PX4: companion minus autopilot clock
  AutopilotEmulatorCounters counters;
  bool started = false;
  std::int64_t boot = 0;
  Timer t_heartbeat, t_attitude, t_position, t_distance, t_gimbal, t_gimbal_mgr, t_timesync;
  std::uint32_t custom_mode = 0;
  bool armed = true, on_ground = false, failsafe = false;
  std::uint8_t gimbal_primary_sysid = 0, gimbal_primary_compid = 0;
  // Set-point stream.
  std::array<std::int64_t, 8> sp_times{};  // arrival times of the last set-points (ring)
  int sp_head = 0, sp_count = 0;
  std::int64_t last_sp_ns = -1;
  VelocitySetpoint sp_external;  // control frame, from the last set-point
  bool sp_body = false;          // the last set-point was BODY_NED (already control frame)
  Eigen::Vector3d sp_local = Eigen::Vector3d::Zero();
  Eigen::Vector3d sp_accel_local = Eigen::Vector3d::Zero();  // acceleration feed-forward
  double sp_yaw_rate = 0.0;
  VelocitySetpoint applied;
  Eigen::Vector3d hold_point = Eigen::Vector3d::Zero();
  double gimbal_pitch = 0, gimbal_target = 0;
  bool gimbal_external = false;
  double gimbal_external_pitch = 0;
  bool gimbal_joints_external = false;  // the attitude from the joints on the vehicle's
  Eigen::Matrix3d gimbal_joints_R = Eigen::Matrix3d::Identity();  // Rz(y) Ry(p) Rx(r)
  std::array<double, 3> lasers{};
  std::array<double, 3> target_local{};
  std::int64_t target_time_ns = -1, target_rx_ns = -1;
  char last_text[51] = {};

  std::int64_t ApTime(std::int64_t now) const { return now - boot; }
  // MAV_CMD_SET_MESSAGE_INTERVAL for the streamed telemetry. False: not a stream or a bad rate.
  bool SetInterval(float msg_id, float interval_us) {
    if (!(std::isfinite(msg_id) && std::isfinite(interval_us))) return false;
    double* rate = nullptr;
    double base = 0.0;
    Timer* timer = nullptr;
    switch (static_cast<int>(msg_id)) {
      case MAVLINK_MSG_ID_ATTITUDE:
        rate = &p.attitude_rate_hz, base = defaults.attitude_rate_hz, timer = &t_attitude;
        break;
      case MAVLINK_MSG_ID_LOCAL_POSITION_NED:
        rate = &p.local_position_rate_hz, base = defaults.local_position_rate_hz,
        timer = &t_position;
        break;
      case MAVLINK_MSG_ID_GIMBAL_DEVICE_ATTITUDE_STATUS:
        rate = &p.gimbal_status_rate_hz, base = defaults.gimbal_status_rate_hz, timer = &t_gimbal;
        break;
      case MAVLINK_MSG_ID_DISTANCE_SENSOR:
        rate = &p.distance_sensor_rate_hz, base = defaults.distance_sensor_rate_hz,
        timer = &t_distance;
        break;
      default:
        return false;
    }
    const double hz = interval_us == 0.0f ? base : 1e6 / static_cast<double>(interval_us);
    if (!(interval_us >= 0.0f && Rate(hz))) return false;
    *rate = hz;
    timer->period = Ns(1.0 / hz);
    ++counters.interval_changes;
    return true;
  }
  std::uint32_t ApMs(std::int64_t now) const {
    return static_cast<std::uint32_t>(std::max<std::int64_t>(0, ApTime(now)) / 1'000'000);
  }
  bool Px4() const { return p.autopilot == EmulatedAutopilot::kPx4; }
  bool External() const {
    return Px4() ? px4::Main(custom_mode) == px4::kMainOffboard : custom_mode == ardu::kGuided;
  }
  bool Landing(bool* precision) const {
    if (Px4()) {
      *precision = custom_mode == px4::Mode(px4::kMainAuto, px4::kAutoPrecland);
      return *precision || custom_mode == px4::Mode(px4::kMainAuto, px4::kAutoLand);
    }
    *precision = custom_mode == ardu::kLand;  // PLND_ENABLED = 1 assumed
    return custom_mode == ardu::kLand;
  }
  const char* ModeName() const {
    if (Px4()) {
      switch (px4::Main(custom_mode)) {
        case px4::kMainPosctl:
          return "POSCTL";
        case px4::kMainOffboard:
          return "OFFBOARD";
        case px4::kMainAuto:
          switch (px4::Sub(custom_mode)) {
            case px4::kAutoLoiter:
              return "AUTO.LOITER";
            case px4::kAutoLand:
              return "AUTO.LAND";
            case px4::kAutoPrecland:
              return "AUTO.PRECLAND";
            default:
              return "AUTO";
          }
        default:
          return "OTHER";
      }
    }
    switch (custom_mode) {
      case ardu::kGuided:
        return "GUIDED";
      case ardu::kLoiter:
        return "LOITER";
      case ardu::kLand:
        return "LAND";
      case ardu::kBrake:
        return "BRAKE";
      case ardu::kPosHold:
        return "POSHOLD";
      default:
        return "OTHER";
    }
  }
  bool KnownMode(std::uint32_t m) const {
    if (Px4()) {
      if (m == px4::Mode(px4::kMainPosctl) || m == px4::Mode(px4::kMainOffboard)) return true;
      return px4::Main(m) == px4::kMainAuto &&
             (px4::Sub(m) == px4::kAutoLoiter || px4::Sub(m) == px4::kAutoLand ||
              px4::Sub(m) == px4::kAutoPrecland);
    }
    return m == ardu::kGuided || m == ardu::kLoiter || m == ardu::kLand || m == ardu::kBrake ||
           m == ardu::kPosHold;
  }
  bool StreamActive(std::int64_t now) const {
    // At least offboard_min_rate_hz over the last second and the newest one fresh.
    if (last_sp_ns < 0 || now - last_sp_ns > Ns(1.0 / p.offboard_min_rate_hz)) return false;
    int in_last_s = 0;
    for (int i = 0; i < sp_count; ++i)
      if (now - sp_times[i] <= kNsPerS) ++in_last_s;
    return in_last_s >= static_cast<int>(std::ceil(p.offboard_min_rate_hz));
  }

  void StatusText(std::uint8_t severity, const char* text) {
    mavlink_statustext_t st{};
    st.severity = severity;
    std::strncpy(st.text, text, sizeof(st.text));
    writer.Send(mavlink_msg_statustext_encode_status, st, &counters.tx);
  }
  void Ack(std::uint16_t command, std::uint8_t result, const mavlink_message_t& m) {
    mavlink_command_ack_t a{};
    a.command = command;
    a.result = result;
    a.target_system = m.sysid;
    a.target_component = m.compid;
    writer.Send(mavlink_msg_command_ack_encode_status, a, &counters.tx);
  }
  bool SetMode(std::uint32_t m, std::int64_t now) {
    if (!KnownMode(m)) return false;
    if (Px4() && px4::Main(m) == px4::kMainOffboard && !StreamActive(now)) return false;
    if (m != custom_mode) {
      custom_mode = m;
      hold_point = model->state().p_w_m;
      failsafe = false;
      ++counters.mode_changes;
    }
    return true;
  }

  void Handle(const mavlink_message_t& m, std::int64_t now) {
    flight::MavlinkRxCounters& rx = counters.rx;
    if (m.sysid != p.system_id) {
      ++rx.foreign;
      return;
    }
    switch (m.msgid) {
      case MAVLINK_MSG_ID_HEARTBEAT:
        ++rx.used;
        ++counters.heartbeats_rx;
        return;
      case MAVLINK_MSG_ID_STATUSTEXT: {
        mavlink_statustext_t st;
        mavlink_msg_statustext_decode(&m, &st);
        std::memcpy(last_text, st.text, sizeof(st.text));
        last_text[50] = '\0';
        ++rx.used;
        ++counters.statustexts_rx;
        return;
      }
      case MAVLINK_MSG_ID_TIMESYNC: {
        mavlink_timesync_t ts;
        mavlink_msg_timesync_decode(&m, &ts);
        if (ts.tc1 == 0) {
          if (ts.ts1 <= 0) break;
          mavlink_timesync_t r{};
          r.tc1 = ApTime(now);
          r.ts1 = ts.ts1;
          writer.Send(mavlink_msg_timesync_encode_status, r, &counters.tx);
          ++rx.used;
          return;
        }
        // A reply to our request (PX4): the companion's clock relative to ours.
        if (Px4() && companion_clock.AddRoundTrip(ts.ts1, ts.tc1, ApTime(now))) {
          ++counters.timesync_replies;
          ++rx.used;
          return;
        }
        ++rx.invalid_fields;
        return;
      }
      case MAVLINK_MSG_ID_SET_POSITION_TARGET_LOCAL_NED: {
        mavlink_set_position_target_local_ned_t s;
        mavlink_msg_set_position_target_local_ned_decode(&m, &s);
        if (s.target_system != p.system_id) {
          ++rx.foreign;
          return;
        }
        // Velocity (+ yaw rate), optionally with an acceleration feed-forward: position ignored,
        // velocity used, acceleration all ignored or all used (not as a force).
        const bool accel_used = (s.type_mask & 0x1c0) == 0 && (s.type_mask & 512) == 0;
        const bool vel_mask = (s.type_mask & 0x7) == 0x7 && (s.type_mask & 0x38) == 0 &&
                              ((s.type_mask & 0x1c0) == 0x1c0 || accel_used);
        const bool frame_ok =
            s.coordinate_frame == MAV_FRAME_LOCAL_NED || s.coordinate_frame == MAV_FRAME_BODY_NED;
        const bool yaw_rate_used = (s.type_mask & 2048) == 0;
        const bool finite =
            std::isfinite(s.vx) && std::isfinite(s.vy) && std::isfinite(s.vz) &&
            (!yaw_rate_used || std::isfinite(s.yaw_rate)) &&
            (!accel_used || (std::isfinite(s.afx) && std::isfinite(s.afy) && std::isfinite(s.afz)));
        if (!vel_mask || !frame_ok || !finite) {
          ++counters.setpoints_rejected;
          ++rx.invalid_fields;
          return;
        }
        ++rx.used;
        ++counters.setpoints;
        sp_body = s.coordinate_frame == MAV_FRAME_BODY_NED;
        sp_local = Eigen::Vector3d(s.vx, s.vy, s.vz);
        sp_accel_local =
            accel_used ? Eigen::Vector3d(s.afx, s.afy, s.afz) : Eigen::Vector3d::Zero();
        sp_yaw_rate = yaw_rate_used ? s.yaw_rate : 0.0;
        last_sp_ns = now;
        sp_times[sp_head] = now;
        sp_head = (sp_head + 1) % static_cast<int>(sp_times.size());
        if (sp_count < static_cast<int>(sp_times.size())) ++sp_count;
        return;
      }
      case MAVLINK_MSG_ID_SET_MODE: {
        mavlink_set_mode_t sm;
        mavlink_msg_set_mode_decode(&m, &sm);
        if (sm.target_system != p.system_id) {
          ++rx.foreign;
          return;
        }
        ++rx.used;
        if (SetMode(sm.custom_mode, now))
          ++counters.mode_changes;
        else
          ++counters.mode_changes_denied;
        return;
      }
      case MAVLINK_MSG_ID_COMMAND_LONG: {
        mavlink_command_long_t c;
        mavlink_msg_command_long_decode(&m, &c);
        if (c.target_system != p.system_id ||
            (c.target_component != 0 && c.target_component != p.component_id)) {
          ++rx.foreign;
          return;
        }
        ++rx.used;
        switch (c.command) {
          case MAV_CMD_DO_SET_MODE: {
            const auto iu = [](float f) {
              return std::isfinite(f) && f >= 0 && f < 256 ? static_cast<std::uint32_t>(f) : 255u;
            };
            const std::uint32_t mode = Px4() ? px4::Mode(static_cast<std::uint8_t>(iu(c.param2)),
                                                         static_cast<std::uint8_t>(iu(c.param3)))
                                             : iu(c.param2);
            const bool ok =
                (iu(c.param1) & MAV_MODE_FLAG_CUSTOM_MODE_ENABLED) && SetMode(mode, now);
            if (!ok) ++counters.mode_changes_denied;
            Ack(c.command, ok ? MAV_RESULT_ACCEPTED : MAV_RESULT_DENIED, m);
            return;
          }
          case MAV_CMD_COMPONENT_ARM_DISARM: {
            const bool arm = c.param1 == 1.0f;
            const bool force = c.param2 == 21196.0f;
            bool ok = false;
            if (!arm && (on_ground || force)) {
              armed = false;
              ok = true;
            } else if (arm && armed) {
              ok = true;
            }
            Ack(c.command, ok ? MAV_RESULT_ACCEPTED : MAV_RESULT_DENIED, m);
            return;
          }
          case MAV_CMD_DO_GIMBAL_MANAGER_PITCHYAW: {
            if (!std::isfinite(c.param1)) {
              Ack(c.command, MAV_RESULT_DENIED, m);
              return;
            }
            gimbal_target = std::clamp(static_cast<double>(c.param1) * M_PI / 180.0,
                                       p.gimbal_min_pitch_rad, p.gimbal_max_pitch_rad);
            ++counters.gimbal_commands;
            Ack(c.command, MAV_RESULT_ACCEPTED, m);
            return;
          }
          case MAV_CMD_DO_GIMBAL_MANAGER_CONFIGURE: {
            if (c.param1 == -2.0f) {  // "take control" by the sender
              gimbal_primary_sysid = m.sysid;
              gimbal_primary_compid = m.compid;
            } else if (std::isfinite(c.param1) && c.param1 >= 0 && c.param2 >= 0) {
              gimbal_primary_sysid = static_cast<std::uint8_t>(c.param1);
              gimbal_primary_compid = static_cast<std::uint8_t>(c.param2);
            }
            Ack(c.command, MAV_RESULT_ACCEPTED, m);
            return;
          }
          case MAV_CMD_SET_MESSAGE_INTERVAL: {
            // param1: the message id; param2: the interval, us (0: the default rate; -1, stop,
            // is not supported for these streams).
            Ack(c.command,
                SetInterval(c.param1, c.param2) ? MAV_RESULT_ACCEPTED : MAV_RESULT_DENIED, m);
            return;
          }
          case MAV_CMD_REQUEST_MESSAGE: {
            if (c.param1 == MAVLINK_MSG_ID_GIMBAL_MANAGER_INFORMATION) {
              Ack(c.command, MAV_RESULT_ACCEPTED, m);
              mavlink_gimbal_manager_information_t gi{};
              gi.time_boot_ms = ApMs(now);
              gi.cap_flags =
                  GIMBAL_MANAGER_CAP_FLAGS_HAS_PITCH_AXIS | GIMBAL_MANAGER_CAP_FLAGS_HAS_PITCH_LOCK;
              gi.gimbal_device_id = MAV_COMP_ID_GIMBAL;
              gi.pitch_min = static_cast<float>(p.gimbal_min_pitch_rad);
              gi.pitch_max = static_cast<float>(p.gimbal_max_pitch_rad);
              writer.Send(mavlink_msg_gimbal_manager_information_encode_status, gi, &counters.tx);
              return;
            }
            Ack(c.command, MAV_RESULT_UNSUPPORTED, m);
            return;
          }
          default:
            Ack(c.command, MAV_RESULT_UNSUPPORTED, m);
            return;
        }
      }
      case MAVLINK_MSG_ID_GIMBAL_MANAGER_SET_PITCHYAW: {
        mavlink_gimbal_manager_set_pitchyaw_t g;
        mavlink_msg_gimbal_manager_set_pitchyaw_decode(&m, &g);
        if (g.target_system != p.system_id) {
          ++rx.foreign;
          return;
        }
        if (std::isnan(g.pitch)) {  // "ignore pitch"
          ++rx.used;
          return;
        }
        if (!std::isfinite(g.pitch) || !(g.flags & GIMBAL_MANAGER_FLAGS_PITCH_LOCK)) {
          ++rx.invalid_fields;  // only horizon-relative pitch is emulated
          return;
        }
        ++rx.used;
        ++counters.gimbal_commands;
        gimbal_target = std::clamp(static_cast<double>(g.pitch), p.gimbal_min_pitch_rad,
                                   p.gimbal_max_pitch_rad);
        return;
      }
      case MAVLINK_MSG_ID_LANDING_TARGET: {
        mavlink_landing_target_t lt;
        mavlink_msg_landing_target_decode(&m, &lt);
        const VehicleState& s = model->state();
        bool ok =
            lt.position_valid && std::isfinite(lt.x) && std::isfinite(lt.y) && std::isfinite(lt.z);
        if (Px4()) {
          // PX4 uses position targets in MAV_FRAME_LOCAL_NED only (mavlink_receiver.cpp).
          ok = ok && lt.frame == MAV_FRAME_LOCAL_NED;
          if (ok) {
            target_local = {lt.x, lt.y, lt.z};
            // Timesync::sync_stamp: the companion's stamp mapped to our clock once converged,
            // else the arrival time.
            const std::int64_t stamp = static_cast<std::int64_t>(lt.time_usec) * 1000;
            target_time_ns = companion_clock.accepted() >= p.timesync_convergence_samples
                                 ? companion_clock.LocalFromRemote(stamp)
                                 : ApTime(now);
          }
        } else {
          const double norm =
              std::sqrt(double(lt.x) * lt.x + double(lt.y) * lt.y + double(lt.z) * lt.z);
          ok = ok && (lt.frame == MAV_FRAME_BODY_FRD || lt.frame == MAV_FRAME_LOCAL_FRD) &&
               std::isfinite(lt.distance) && std::abs(lt.distance - norm) <= 0.01 * norm + 1e-3;
          if (ok) {
            // Body FRD at the arrival time minus PLND_LAG (the attitude then ~ now).
            const Eigen::Vector3d rel =
                lt.frame == MAV_FRAME_BODY_FRD
                    ? Eigen::Vector3d(s.q_w_body * Eigen::Vector3d(lt.x, lt.y, lt.z))
                    : Eigen::Vector3d(lt.x, lt.y, lt.z);
            const Eigen::Vector3d t = s.p_w_m - s.v_w_m_s * p.plnd_lag_s + rel;
            target_local = {t.x(), t.y(), t.z()};
            target_time_ns = ApTime(now) - Ns(p.plnd_lag_s);
          }
        }
        if (!ok) {
          ++counters.landing_targets_rejected;
          ++rx.invalid_fields;
          return;
        }
        target_rx_ns = now;
        ++counters.landing_targets;
        ++rx.used;
        return;
      }
      default:
        break;
    }
    ++rx.unexpected;
  }

  void SendTelemetry(std::int64_t now) {
    const VehicleState& s = model->state();
    const std::uint32_t ms = ApMs(now);
    if (t_heartbeat.Due(now)) {
      mavlink_heartbeat_t hb{};
      hb.type = MAV_TYPE_QUADROTOR;
      hb.autopilot = Px4() ? MAV_AUTOPILOT_PX4 : MAV_AUTOPILOT_ARDUPILOTMEGA;
      hb.base_mode = MAV_MODE_FLAG_CUSTOM_MODE_ENABLED | (armed ? MAV_MODE_FLAG_SAFETY_ARMED : 0);
      hb.custom_mode = custom_mode;
      hb.system_status = failsafe ? MAV_STATE_CRITICAL : MAV_STATE_ACTIVE;
      writer.Send(mavlink_msg_heartbeat_encode_status, hb, &counters.tx);
    }
    if (Px4() && t_timesync.Due(now)) {
      mavlink_timesync_t ts{};
      ts.tc1 = 0;
      ts.ts1 = ApTime(now);
      writer.Send(mavlink_msg_timesync_encode_status, ts, &counters.tx);
    }
    if (t_attitude.Due(now)) {
      const Eigen::Matrix3d R = s.q_w_body.toRotationMatrix();
      mavlink_attitude_t a{};
      a.time_boot_ms = ms;
      a.roll = static_cast<float>(std::atan2(R(2, 1), R(2, 2)));
      a.pitch = static_cast<float>(std::asin(std::clamp(-R(2, 0), -1.0, 1.0)));
      a.yaw = static_cast<float>(std::atan2(R(1, 0), R(0, 0)));
      a.rollspeed = static_cast<float>(s.omega_body_rad_s.x());
      a.pitchspeed = static_cast<float>(s.omega_body_rad_s.y());
      a.yawspeed = static_cast<float>(s.omega_body_rad_s.z());
      writer.Send(mavlink_msg_attitude_encode_status, a, &counters.tx);
    }
    if (t_position.Due(now)) {
      mavlink_local_position_ned_t l{};
      l.time_boot_ms = ms;
      l.x = static_cast<float>(s.p_w_m.x());
      l.y = static_cast<float>(s.p_w_m.y());
      l.z = static_cast<float>(s.p_w_m.z());
      l.vx = static_cast<float>(s.v_w_m_s.x());
      l.vy = static_cast<float>(s.v_w_m_s.y());
      l.vz = static_cast<float>(s.v_w_m_s.z());
      writer.Send(mavlink_msg_local_position_ned_encode_status, l, &counters.tx);
    }
    if (t_distance.Due(now)) {
      for (int i = 0; i < 3; ++i) {
        mavlink_distance_sensor_t d{};
        d.time_boot_ms = ms;
        d.min_distance = static_cast<std::uint16_t>(std::lround(p.laser_min_m * 100));
        d.max_distance = static_cast<std::uint16_t>(std::lround(p.laser_max_m * 100));
        // No return: one past the maximum (the convention both autopilots use).
        d.current_distance =
            std::isfinite(lasers[i]) && lasers[i] >= p.laser_min_m && lasers[i] <= p.laser_max_m
                ? static_cast<std::uint16_t>(std::lround(lasers[i] * 100))
                : static_cast<std::uint16_t>(d.max_distance + 1);
        d.type = MAV_DISTANCE_SENSOR_LASER;
        d.id = static_cast<std::uint8_t>(i);
        d.covariance = 4;  // 2 cm std
        if (i == 1) {
          d.orientation = MAV_SENSOR_ROTATION_PITCH_270;
        } else {
          // Down, rolled outwards: body z turned about body x by -+side angle.
          const double a = (i == 0 ? 1.0 : -1.0) * p.laser_side_angle_rad;
          const Eigen::Quaterniond q = Eigen::AngleAxisd(a, Eigen::Vector3d::UnitX()) *
                                       Eigen::AngleAxisd(-M_PI / 2, Eigen::Vector3d::UnitY());
          d.orientation = MAV_SENSOR_ROTATION_CUSTOM;
          d.quaternion[0] = static_cast<float>(q.w());
          d.quaternion[1] = static_cast<float>(q.x());
          d.quaternion[2] = static_cast<float>(q.y());
          d.quaternion[3] = static_cast<float>(q.z());
        }
        writer.Send(mavlink_msg_distance_sensor_encode_status, d, &counters.tx);
      }
    }
    if (t_gimbal.Due(now)) {
      mavlink_gimbal_device_attitude_status_t g{};
      g.time_boot_ms = ms;
      g.flags = GIMBAL_DEVICE_FLAGS_ROLL_LOCK | GIMBAL_DEVICE_FLAGS_PITCH_LOCK |
                GIMBAL_DEVICE_FLAGS_YAW_IN_VEHICLE_FRAME;
      Eigen::Quaterniond q(Eigen::AngleAxisd(gimbal_external ? gimbal_external_pitch : gimbal_pitch,
                                             Eigen::Vector3d::UnitY()));
      if (gimbal_joints_external) {
        // The camera's attitude (the vehicle's composed with the joints), earth frame with the
        // yaw relative to the vehicle's heading (GIMBAL_DEVICE_FLAGS_YAW_IN_VEHICLE_FRAME).
        const Eigen::Matrix3d R_w_body = s.q_w_body.toRotationMatrix();
        const double yaw = std::atan2(R_w_body(1, 0), R_w_body(0, 0));
        q = Eigen::Quaterniond(
            Eigen::AngleAxisd(-yaw, Eigen::Vector3d::UnitZ()).toRotationMatrix() * R_w_body *
            gimbal_joints_R);
        q.normalize();
      }
      g.q[0] = static_cast<float>(q.w());
      g.q[1] = static_cast<float>(q.x());
      g.q[2] = static_cast<float>(q.y());
      g.q[3] = static_cast<float>(q.z());
      g.angular_velocity_x = g.angular_velocity_z = 0.0f;
      g.angular_velocity_y = std::nanf("");
      g.delta_yaw = std::nanf("");
      g.delta_yaw_velocity = std::nanf("");
      g.gimbal_device_id = 0;
      gimbal_writer.Send(mavlink_msg_gimbal_device_attitude_status_encode_status, g, &counters.tx);
    }
    if (t_gimbal_mgr.Due(now)) {
      mavlink_gimbal_manager_status_t g{};
      g.time_boot_ms = ms;
      g.flags = GIMBAL_MANAGER_FLAGS_ROLL_LOCK | GIMBAL_MANAGER_FLAGS_PITCH_LOCK;
      g.gimbal_device_id = MAV_COMP_ID_GIMBAL;
      g.primary_control_sysid = gimbal_primary_sysid;
      g.primary_control_compid = gimbal_primary_compid;
      writer.Send(mavlink_msg_gimbal_manager_status_encode_status, g, &counters.tx);
    }
  }

  // The velocity set-point (control frame) the autopilot's position controller would give.
  VelocitySetpoint Control(std::int64_t now) {
    const VehicleState& s = model->state();
    VelocitySetpoint out;
    out.motors_off = !armed;
    if (!armed) return out;
    const double yaw = s.yaw_rad;
    const Eigen::Matrix3d R_c_w =
        Eigen::AngleAxisd(-yaw, Eigen::Vector3d::UnitZ()).toRotationMatrix();
    auto hold_to = [&](const Eigen::Vector3d& point) {
      Eigen::Vector3d v = p.hold_kp_1_s * (point - s.p_w_m);
      if (v.norm() > p.max_hold_speed_m_s) v *= p.max_hold_speed_m_s / v.norm();
      return Eigen::Vector3d(R_c_w * v);
    };
    // PX4 offboard failsafe: no set-point for COM_OF_LOSS_T.
    if (Px4() && External() &&
        (last_sp_ns < 0 || now - last_sp_ns > Ns(p.offboard_loss_timeout_s))) {
      custom_mode = px4::Mode(px4::kMainAuto, px4::kAutoLoiter);
      hold_point = s.p_w_m;
      failsafe = true;
      ++counters.failsafes;
      StatusText(MAV_SEVERITY_CRITICAL, "Failsafe: offboard control lost, holding");
    }
    if (External()) {
      const bool fresh =
          last_sp_ns >= 0 && (Px4() || now - last_sp_ns <= Ns(p.guided_velocity_timeout_s));
      if (fresh) {
        out.v_control_m_s = sp_body ? sp_local : Eigen::Vector3d(R_c_w * sp_local);
        out.a_ff_control_m_s2 = sp_body ? sp_accel_local : Eigen::Vector3d(R_c_w * sp_accel_local);
        out.yaw_rate_rad_s = sp_yaw_rate;
      }
      return out;  // ArduPilot: zero velocity once the target is stale
    }
    bool precision = false;
    if (Landing(&precision)) {
      const bool target_fresh =
          precision && target_rx_ns >= 0 && now - target_rx_ns <= Ns(p.target_timeout_s);
      Eigen::Vector3d goal = hold_point;
      if (target_fresh) goal = Eigen::Vector3d(target_local[0], target_local[1], s.p_w_m.z());
      Eigen::Vector3d v = hold_to(Eigen::Vector3d(goal.x(), goal.y(), s.p_w_m.z()));
      const double horizontal_error = std::hypot(goal.x() - s.p_w_m.x(), goal.y() - s.p_w_m.y());
      // Descend when over the target (or without one); PX4 precland approaches first.
      v.z() = !target_fresh || horizontal_error < 0.5 ? p.land_speed_m_s : 0.0;
      out.v_control_m_s = v;
      return out;
    }
    out.v_control_m_s = hold_to(hold_point);
    return out;
  }

  void Step(double dt, const VehicleEnvironment& env, std::int64_t now) {
    if (!started) {
      started = true;
      boot = p.boot_time_ns >= 0 ? p.boot_time_ns : now - 10 * kNsPerS;
      auto init = [&](Timer* t, double hz) {
        t->period = Ns(1.0 / hz);
        t->next = now;
      };
      init(&t_heartbeat, p.heartbeat_rate_hz);
      init(&t_attitude, p.attitude_rate_hz);
      init(&t_position, p.local_position_rate_hz);
      init(&t_distance, p.distance_sensor_rate_hz);
      init(&t_gimbal, p.gimbal_status_rate_hz);
      init(&t_gimbal_mgr, p.gimbal_manager_status_rate_hz);
      init(&t_timesync, p.timesync_rate_hz);
    }
    applied = Control(now);
    if (!(dt > 0) || !std::isfinite(dt)) dt = 1e-3;
    if (!on_ground || applied.v_control_m_s.z() < 0) model->Step(applied, env, dt);
    const double step = p.gimbal_max_rate_rad_s * dt;
    gimbal_pitch += std::clamp(gimbal_target - gimbal_pitch, -step, step);
    SendTelemetry(now);
  }
};

AutopilotEmulator::AutopilotEmulator(const AutopilotEmulatorParams& params, VehicleModel* model,
                                     flight::ByteSink* sink) {
  std::string why;
  DECK_ENSURE(params.IsValid(&why), "AutopilotEmulator: invalid params (check IsValid)");
  DECK_ENSURE(model != nullptr, "AutopilotEmulator: a vehicle model is required");
  impl_ = std::make_unique<Impl>(params, model, sink);
}
AutopilotEmulator::~AutopilotEmulator() = default;

void AutopilotEmulator::OnMavlinkBytes(const std::uint8_t* data, std::size_t size,
                                       std::int64_t now_ns) noexcept {
  if (!data) return;
  for (std::size_t i = 0; i < size; ++i)
    if (impl_->reader.Push(data[i], &impl_->counters.rx))
      impl_->Handle(impl_->reader.msg(), now_ns);
}
void AutopilotEmulator::SetLaserRanges(const std::array<double, 3>& r) noexcept {
  impl_->lasers = r;
}
void AutopilotEmulator::SetExternalGimbalPitch(double pitch_rad) noexcept {
  impl_->gimbal_external = true;
  impl_->gimbal_external_pitch = pitch_rad;
}
void AutopilotEmulator::SetExternalGimbalJoints(const GimbalAngles& joints) noexcept {
  impl_->gimbal_joints_external = true;
  impl_->gimbal_joints_R = (Eigen::AngleAxisd(joints.yaw_rad, Eigen::Vector3d::UnitZ()) *
                            Eigen::AngleAxisd(joints.pitch_rad, Eigen::Vector3d::UnitY()) *
                            Eigen::AngleAxisd(joints.roll_rad, Eigen::Vector3d::UnitX()))
                               .toRotationMatrix();
}
void AutopilotEmulator::SetOnGround(bool g) noexcept { impl_->on_ground = g; }
void AutopilotEmulator::Step(double dt_s, const VehicleEnvironment& env,
                             std::int64_t now_ns) noexcept {
  impl_->Step(dt_s, env, now_ns);
}
std::int64_t AutopilotEmulator::AutopilotTimeNs(std::int64_t now_ns) const noexcept {
  return impl_->ApTime(now_ns);
}
std::uint32_t AutopilotEmulator::custom_mode() const noexcept { return impl_->custom_mode; }
const char* AutopilotEmulator::mode_name() const noexcept { return impl_->ModeName(); }
bool AutopilotEmulator::armed() const noexcept { return impl_->armed; }
bool AutopilotEmulator::external_control() const noexcept { return impl_->External(); }
double AutopilotEmulator::gimbal_pitch_rad() const noexcept { return impl_->gimbal_pitch; }
double AutopilotEmulator::gimbal_target_pitch_rad() const noexcept { return impl_->gimbal_target; }
const VelocitySetpoint& AutopilotEmulator::setpoint() const noexcept { return impl_->applied; }
const AutopilotEmulatorCounters& AutopilotEmulator::counters() const noexcept {
  return impl_->counters;
}
const std::array<double, 3>& AutopilotEmulator::landing_target_local_m() const noexcept {
  return impl_->target_local;
}
std::int64_t AutopilotEmulator::landing_target_time_ns() const noexcept {
  return impl_->target_time_ns;
}
std::int64_t AutopilotEmulator::last_setpoint_rx_ns() const noexcept { return impl_->last_sp_ns; }
const char* AutopilotEmulator::last_statustext() const noexcept { return impl_->last_text; }
std::uint64_t AutopilotEmulator::packets_sent() const noexcept {
  return impl_->counters.tx.packets;
}
bool AutopilotEmulator::failsafe_active() const noexcept { return impl_->failsafe; }

}  // namespace deck::sim
