// deck_flight_loop: the loop a flight stack runs at camera rate, on synthetic inputs.
//
// Per frame: tracked deck ellipse (or none), odometry, gimbal angles and the three laser
// ranges come in; a body-frame velocity command, a gimbal pitch setpoint and a motors-off
// flag go out. deck::PassingVehicleDetector, deck::Ibvs, deck::GimbalController and
// deck::Mission do the work; a deadline monitor reports a frame whose processing overran
// its budget and then sends the last command that was produced in time instead.
//
// The world is simulated here (a truck passing under a hovering UAV, first-order velocity
// response, pinhole camera, noisy lasers with dropouts); it stands in for the flight stack.
//
//   deck_flight_loop [--truck-speed 3] [--lateral 0.3] [--no-laser] [--seed 1]
//                    [--stall-frame N --stall-ms M] [--deadline-ms 33] [--expect-done] [-v]
#include <Eigen/Geometry>
#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <optional>
#include <random>
#include <string>
#include <thread>

#include "deck/mission/lasers.hpp"
#include "deck/mission/mission.hpp"
#include "deck/servo/gimbal.hpp"
#include "deck/servo/ibvs.hpp"

namespace {

constexpr double kPi = 3.14159265358979323846;

struct Options {
  double truck_speed_m_s = 3.0;
  double lateral_m = 0.3;  // truck centre line, right of the UAV
  bool laser = true;
  unsigned seed = 1;
  int stall_frame = -1;
  double stall_ms = 0.0;
  double deadline_ms = 1000.0 / 30.0;
  bool expect_done = false;
  bool verbose = false;
};

bool Parse(int argc, char** argv, Options* o) {
  for (int i = 1; i < argc; ++i) {
    const std::string a = argv[i];
    auto num = [&](double* v) {
      if (i + 1 >= argc) return false;
      char* end = nullptr;
      *v = std::strtod(argv[++i], &end);
      return end && *end == '\0';
    };
    double v = 0;
    if (a == "--truck-speed" && num(&v)) {
      o->truck_speed_m_s = v;
    } else if (a == "--lateral" && num(&v)) {
      o->lateral_m = v;
    } else if (a == "--no-laser") {
      o->laser = false;
    } else if (a == "--seed" && num(&v)) {
      o->seed = static_cast<unsigned>(v);
    } else if (a == "--stall-frame" && num(&v)) {
      o->stall_frame = static_cast<int>(v);
    } else if (a == "--stall-ms" && num(&v)) {
      o->stall_ms = v;
    } else if (a == "--deadline-ms" && num(&v) && v > 0) {
      o->deadline_ms = v;
    } else if (a == "--expect-done") {
      o->expect_done = true;
    } else if (a == "-v") {
      o->verbose = true;
    } else {
      std::fprintf(stderr, "deck_flight_loop: bad argument '%s'\n", a.c_str());
      return false;
    }
  }
  return true;
}

// --- the deadline monitor ------------------------------------------------------------------

/// Measures each frame's processing time against a budget. Wall clock; the flight stack's
/// own monotonic clock would be used on the vehicle.
class DeadlineMonitor {
 public:
  explicit DeadlineMonitor(double budget_s) : budget_s_(budget_s) {}
  void Begin() { t0_ = std::chrono::steady_clock::now(); }
  /// True when the frame overran; the caller then holds the last safe command.
  bool End(int frame, double sim_t_s) {
    const double dt = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0_).count();
    worst_s_ = std::max(worst_s_, dt);
    if (dt <= budget_s_) return false;
    ++overruns_;
    std::fprintf(stderr,
                 "[deadline] frame %d (t=%.3f s) took %.1f ms > %.1f ms: holding the last "
                 "safe command\n",
                 frame, sim_t_s, 1e3 * dt, 1e3 * budget_s_);
    return true;
  }
  int overruns() const { return overruns_; }
  double worst_s() const { return worst_s_; }

 private:
  double budget_s_;
  std::chrono::steady_clock::time_point t0_;
  int overruns_ = 0;
  double worst_s_ = 0.0;
};

// --- the simulated world (stands in for the flight stack) -----------------------------------

// World: x along the road, y right, z down; ground at z = 0.
struct World {
  // Truck: front at x_front, centre line at y = lateral, top at 1.5 m, 4 m long, 1.5 m wide.
  double x_front = -25.0, lateral = 0.3, v_truck = 3.0;
  static constexpr double kLength = 4.0, kWidth = 1.5, kHeight = 1.5, kDeckBehindFront = 2.0;
  static constexpr double kFeetBelowLaser = 0.15;  // laser at the body origin
  Eigen::Vector3d p{0.0, 0.0, -4.0};               // UAV body origin
  Eigen::Vector3d v{0.0, 0.0, 0.0};
  double yaw = 0.0;
  double pitch = -kPi / 2;  // gimbal
  bool motors_off = false, on_deck = false, crashed = false;
  static constexpr int kDelayFrames = 6;  // 0.2 s at 30 Hz
  static constexpr double kAccel = 2.5;   // m/s^2
  Eigen::Vector3d delayed[kDelayFrames] = {};
  int head = 0;

  Eigen::Vector3d Deck() const { return {x_front - kDeckBehindFront, lateral, -kHeight}; }
  bool OverTruck(double x, double y) const {
    return x <= x_front && x >= x_front - kLength && std::abs(y - lateral) <= kWidth / 2;
  }
  // Range along a body-frame ray from the body origin to the truck top or the ground.
  double Laser(const Eigen::Vector3d& d_body) const {
    const Eigen::Vector3d d = Eigen::AngleAxisd(yaw, Eigen::Vector3d::UnitZ()) * d_body;
    const double t_top = (-kHeight - p.z()) / d.z();
    const Eigen::Vector3d hit = p + t_top * d;
    if (t_top > 0 && OverTruck(hit.x(), hit.y())) return t_top;
    return -p.z() / d.z();
  }
  void Step(double dt, const Eigen::Vector3d& v_cmd_body, double yaw_rate) {
    x_front += v_truck * dt;
    if (on_deck) {  // magnets hold the UAV on the deck
      p.x() += v_truck * dt;
      return;
    }
    // The vehicle's velocity loop: commands act after kDelayFrames, the velocity then moves
    // towards the command at most kAccel (the kinematics MissionParams models for t_a).
    delayed[head] = Eigen::AngleAxisd(yaw, Eigen::Vector3d::UnitZ()) * v_cmd_body;
    head = (head + 1) % kDelayFrames;
    const Eigen::Vector3d v_cmd = delayed[head];
    if (motors_off) {
      v.z() += 9.81 * dt;
    } else {
      const Eigen::Vector3d dv = v_cmd - v;
      const double n = dv.norm(), max_dv = kAccel * dt;
      v += n > max_dv ? dv * (max_dv / n) : dv;
      yaw += yaw_rate * dt;
    }
    p += v * dt;
    const double feet_z = p.z() + kFeetBelowLaser;
    if (OverTruck(p.x(), p.y()) && feet_z >= -kHeight && feet_z - v.z() * dt < -kHeight + 1e-9) {
      p.z() = -kHeight - kFeetBelowLaser;
      v = {v_truck, 0, 0};
      on_deck = true;
    } else if (feet_z >= 0.0) {
      crashed = true;
    }
  }
};

Eigen::Isometry3d ToIso(const deck::Pose3& T) {
  Eigen::Isometry3d I = Eigen::Isometry3d::Identity();
  for (int r = 0; r < 3; ++r) {
    for (int c = 0; c < 3; ++c) I.linear()(r, c) = T.R[3 * r + c];
    I.translation()(r) = T.t[r];
  }
  return I;
}

deck::Pose3 ToPose(const Eigen::Isometry3d& I) {
  deck::Pose3 T;
  for (int r = 0; r < 3; ++r) {
    for (int c = 0; c < 3; ++c) T.R[3 * r + c] = I.linear()(r, c);
    T.t[r] = I.translation()(r);
  }
  return T;
}

}  // namespace

int main(int argc, char** argv) {
  Options opt;
  if (!Parse(argc, argv, &opt)) return 2;
  const double dt = 1.0 / 30.0;
  const deck::CameraIntrinsics K{380.0, 380.0, 320.0, 180.0, 640, 360};

  // --- set-up: everything allocated here, nothing per frame ---
  deck::IbvsParams ibvs_p;
  ibvs_p.limits.max_horizontal_m_s = 8.33;  // Table 1 "maximum robot speed"
  ibvs_p.limits.max_vertical_m_s = 1.0;     // gentle descent onto a moving deck
  ibvs_p.landing_height_m = 0.35;           // s* below the touchdown height: still descending there
  ibvs_p.lambda = 1.5;                      // 1/s; 0.8 (default) lands too, in 21 s instead of 16 s
  std::string why;
  std::unique_ptr<deck::Ibvs> ibvs = deck::Ibvs::Create(ibvs_p, K, &why);
  if (!ibvs) {
    std::fprintf(stderr, "deck_flight_loop: %s\n", why.c_str());
    return 2;
  }
  deck::GimbalController gimbal(deck::GimbalParams{}, K);
  gimbal.SetDesiredCenterPx(ibvs->DesiredEllipse().cx, ibvs->DesiredEllipse().cy);
  deck::PassingVehicleDetector lasers(deck::LaserParams{});
  deck::MissionParams mp;
  mp.laser_trigger = opt.laser;
  mp.deck_ahead_at_trigger_m = -World::kDeckBehindFront;  // the lasers see the cab first
  mp.max_horizontal_m_s = ibvs_p.limits.max_horizontal_m_s;
  mp.max_vertical_m_s = 1.5;
  deck::Mission mission(mp);
  DeadlineMonitor deadline(opt.deadline_ms / 1e3);

  World w;
  w.lateral = opt.lateral_m;
  w.v_truck = opt.truck_speed_m_s;
  std::mt19937 rng(opt.seed);
  std::normal_distribution<double> px_noise(0.0, 0.5), laser_noise(0.0, 0.02);
  std::uniform_real_distribution<double> U(0.0, 1.0);
  const double s30 = std::sin(kPi / 6), c30 = std::cos(kPi / 6);
  const Eigen::Vector3d beams[3] = {{0, -s30, c30}, {0, 0, 1}, {0, s30, c30}};

  // The last command produced within the deadline.
  Eigen::Vector3d safe_v = Eigen::Vector3d::Zero();
  double safe_yaw_rate = 0.0, safe_pitch = w.pitch;
  bool safe_motors_off = false;
  deck::MissionState last_state = mission.state();
  double t = 0.0;
  int frame = 0;
  const int max_frames = 60 * 30;
  for (; frame < max_frames && !w.crashed; ++frame, t += dt) {
    // ---- inputs of this frame (from the flight stack) ----
    deck::LaserReading lr;
    lr.t_s = t;
    for (int i = 0; i < 3; ++i) {
      lr.range_m[i] = w.Laser(beams[i]) + laser_noise(rng);
      if (U(rng) < 0.02) lr.range_m[i] = std::nan("");
    }
    const deck::GimbalAngles g{0.0, w.pitch, 0.0};
    std::optional<deck::Ellipse> tracked;
    {
      const Eigen::Isometry3d T_w_b =
          Eigen::Translation3d(w.p) * Eigen::AngleAxisd(w.yaw, Eigen::Vector3d::UnitZ());
      const Eigen::Isometry3d T_w_c = T_w_b * ToIso(deck::BodyFromCamera(g, ibvs_p.t_body_cam_m));
      const Eigen::Isometry3d T_w_d(Eigen::Translation3d(w.Deck()));
      const Eigen::Isometry3d T_c_d = T_w_c.inverse() * T_w_d;
      deck::Ellipse e;
      // Visible: imaged, centre in the image, and not closer than 0.5 m (close to the deck the
      // pattern fills the view and the detector loses it: the paper's blind phase).
      if (T_c_d.translation().z() > 0.5 && !w.on_deck &&
          deck::ProjectCircle(K, ToPose(T_c_d), ibvs_p.deck_radius_m, &e) && e.cx >= 0 &&
          e.cx < K.width && e.cy >= 0 && e.cy < K.height) {
        e.cx += px_noise(rng);
        e.cy += px_noise(rng);
        tracked = e;
      }
    }
    const Eigen::Vector3d v_truck_body =
        Eigen::AngleAxisd(-w.yaw, Eigen::Vector3d::UnitZ()) * Eigen::Vector3d(w.v_truck, 0, 0);

    // ---- the per-frame work, under the deadline ----
    deadline.Begin();
    const deck::LaserEvent ev = lasers.Update(lr);
    deck::ServoCommand sc;
    sc.status = deck::ServoStatus::kInvalidEllipse;
    deck::GimbalCommand gc;
    if (tracked) {
      deck::IbvsInput in;
      in.deck_px = *tracked;
      in.gimbal = g;
      in.v_ff_body_m_s = {v_truck_body.x(), v_truck_body.y(), v_truck_body.z()};
      sc = ibvs->Compute(in);
      gc = gimbal.Compute(*tracked, w.pitch, dt);
    }
    deck::MissionInput mi;
    mi.t_s = t;
    mi.laser_triggered = ev.triggered;
    mi.nadir_range_m = lr.range_m[deck::kNadirLaser];
    mi.altitude_m = -w.p.z();
    mi.deck_detected = tracked.has_value();
    mi.servo_ok = sc.ok();
    mi.servo_v_body_m_s = sc.cmd.v_body_m_s;
    mi.servo_yaw_rate_rad_s = sc.cmd.yaw_rate_rad_s;
    mi.servo_error_norm = sc.error_norm;
    mi.v_vehicle_body_m_s = {v_truck_body.x(), v_truck_body.y(), v_truck_body.z()};
    const deck::MissionOutput mo = mission.Step(mi);
    if (frame == opt.stall_frame) {
      std::this_thread::sleep_for(std::chrono::duration<double, std::milli>(opt.stall_ms));
    }
    if (!deadline.End(frame, t)) {
      safe_v = {mo.v_body_m_s[0], mo.v_body_m_s[1], mo.v_body_m_s[2]};
      safe_yaw_rate = mo.yaw_rate_rad_s;
      safe_motors_off = mo.motors_off;
      // Gimbal: looking down in HOVER; the pitch law (Eq. 3) keeps the deck in view while
      // catching up and approaching; close to the deck (nadir range < 1.5 m) the pitch goes
      // back to the landing pitch of s*, so that the servo's equilibrium is the landing pose.
      const double landing_pitch = ibvs_p.landing_gimbal.pitch_rad;
      const bool close = std::isfinite(mi.nadir_range_m) && mi.nadir_range_m < 1.5 &&
                         mo.state != deck::MissionState::kHover;
      // Without the deck in view it slews back to the landing pitch too (looking down is
      // where a deck that drops behind reappears).
      if (gc.ok && !close && mo.state != deck::MissionState::kHover &&
          mo.state != deck::MissionState::kBlind && mo.state != deck::MissionState::kTouchdown) {
        safe_pitch = gc.pitch_setpoint_rad;
      } else {
        const double step = deck::GimbalParams{}.max_pitch_rate_rad_s * dt;
        safe_pitch += std::clamp(landing_pitch - safe_pitch, -step, step);
      }
    }

    // ---- outputs of this frame (to the flight stack) ----
    if (mo.state != last_state || opt.verbose) {
      std::printf("t=%6.3f  %-9s  src=%-12s v=(%+.2f %+.2f %+.2f) pitch=%+.1f deg%s%s\n", t,
                  deck::ToString(mo.state), deck::ToString(mo.source), safe_v.x(), safe_v.y(),
                  safe_v.z(), safe_pitch * 180 / kPi,
                  mo.state == deck::MissionState::kAbort ? "  abort: " : "",
                  mo.state == deck::MissionState::kAbort ? deck::ToString(mo.abort_reason) : "");
      last_state = mo.state;
    }
    w.pitch = safe_pitch;
    w.motors_off = safe_motors_off;
    w.Step(dt, safe_v, safe_yaw_rate);
    if (mo.state == deck::MissionState::kAbort) break;
    if (mo.state == deck::MissionState::kDone && (w.on_deck || w.crashed)) break;
  }

  const Eigen::Vector3d off = w.p - w.Deck();
  const bool done = mission.state() == deck::MissionState::kDone;
  std::printf(
      "final: %s after %.2f s, on deck: %s, offset from deck centre (x, y) = (%+.3f, "
      "%+.3f) m, deadline overruns: %d (worst %.2f ms)\n",
      deck::ToString(mission.state()), t, w.on_deck ? "yes" : "no", off.x(), off.y(),
      deadline.overruns(), 1e3 * deadline.worst_s());
  if (opt.expect_done) {
    const bool ok = done && w.on_deck && std::hypot(off.x(), off.y()) < 0.4 &&
                    (opt.stall_frame < 0 || deadline.overruns() >= 1);
    return ok ? 0 : 1;
  }
  return 0;
}
