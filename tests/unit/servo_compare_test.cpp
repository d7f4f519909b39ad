// Which servo law works from behind the deck? Three designs flown on the analytic pass
// (tests/support/analytic_pass: quadrotor-like tilt, pitch-only gimbal so the camera rolls
// with the body, latency, sensor noise) from the same hand-over states:
//  - paper: deck::Ibvs, five points with a constant interaction matrix at the -80 deg landing
//    pitch (the simulator's tuning: lambda 7, descent limited to 0.8 m/s), the gimbal pitch law
//    capped at -20 deg that slews to -80 deg once the nadir laser sees the truck, and the
//    nominal truck speed fed forward;
//  - level: deck::ComputeLevelServo, the ring de-rotated into a virtual level camera by the
//    full camera attitude (interaction matrix -I), the gimbal keeping the deck centred, the
//    nominal speed fed forward; no filter;
//  - ours: deck::DeckEstimator + deck::RendezvousMission (estimated velocity, braking, cone).
// paper and level run under the paper's mission (deck::Mission with the simulator's settings:
// SERVO, BLIND below 1.2 m, TOUCHDOWN below 0.8 m, abort after 0.5 s without the deck); ours
// under deck::RendezvousMission. A run succeeds when it lands: on the deck with a contact
// speed of at most 1.0 m/s, within 15 s.
#include <gtest/gtest.h>

#include <Eigen/Geometry>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <string>
#include <vector>

#include "analytic_pass.hpp"
#include "deck/estimate/deck_estimator.hpp"
#include "deck/guidance/landing_mission.hpp"
#include "deck/guidance/level_servo.hpp"
#include "deck/mission/mission.hpp"
#include "deck/servo/gimbal.hpp"
#include "deck/servo/ibvs.hpp"

namespace deck {
namespace {

constexpr double kPi = 3.14159265358979323846;

enum class Law { kPaper, kLevel, kOurs };
const char* Name(Law l) { return l == Law::kPaper ? "paper" : l == Law::kLevel ? "level" : "ours"; }

struct Result {
  bool ok = false;
  bool on_deck = false;
  double t_s = 0.0;
  std::string why;
};

MissionParams PaperMission(const test::AnalyticPassParams& P) {
  MissionParams m;  // as deck::sim::ScenarioParams::Default()
  m.laser_trigger = false;
  m.vision_trigger = true;
  m.accel_m_s2 = 3.0;
  m.catch_up_extra_speed_m_s = 2.5;
  m.blind_height_m = 1.2;
  m.blind_periods = 10;
  m.touchdown_height_m = 0.8;
  m.touchdown_descent_m_s = 2.0;
  m.contact_height_m = P.legs_below_body_m + 0.03;
  return m;
}

Result FlyHandOver(Law law, const test::AnalyticPassParams& P, std::uint64_t seed) {
  test::AnalyticPass pass(P, seed);
  const double delay = 0.025;
  // paper
  IbvsParams ip;
  ip.lambda = 7.0;
  ip.control_yaw = false;
  ip.landing_gimbal.pitch_rad = -80.0 * kPi / 180.0;
  ip.limits.max_vertical_m_s = 0.8;
  ip.deck_radius_m = P.ring_radius_m;
  ip.t_body_cam_m = {P.t_body_cam_m.x(), P.t_body_cam_m.y(), P.t_body_cam_m.z()};
  std::string why;
  std::unique_ptr<Ibvs> ibvs = Ibvs::Create(ip, P.K, &why);
  GimbalParams gp;
  gp.max_pitch_rad = law == Law::kPaper ? -0.35 : 0.35;
  GimbalController gimbal(gp, P.K);
  gimbal.SetDesiredCenterPx(law == Law::kPaper ? ibvs->DesiredEllipse().cx : P.K.cx,
                            law == Law::kPaper ? ibvs->DesiredEllipse().cy : P.K.cy);
  Mission paper_mission(PaperMission(P));
  // level
  LevelServoParams lp;
  lp.ring_radius_m = P.ring_radius_m;
  lp.t_body_cam_m = P.t_body_cam_m;
  // ours
  DeckEstimatorParams ep;
  ep.ring_radius_m = P.ring_radius_m;
  ep.t_body_cam_m = P.t_body_cam_m;
  DeckEstimator est(ep);
  RendezvousMissionParams mp;
  mp.t_body_cam_m = P.t_body_cam_m;
  mp.guidance.contact_height_m = P.legs_below_body_m;
  mp.contact_range_m = P.legs_below_body_m + 0.02;
  RendezvousMission mission(mp);
  Result r;
  double nadir = NAN;
  while (pass.t() < 15.0 && !pass.contact().happened) {
    const test::PassFrame f = pass.NextFrame();
    const Eigen::Vector3d rel = f.p_rel_w();  // deck - UAV
    for (const test::LaserSample& l : f.lasers) {
      est.Predict(l.t_s, l.v_uav_odom_w);
      est.UpdateNadirRange(l.range_m, l.R_w_body_meas);
      nadir = l.range_m;
    }
    const double yaw = f.yaw_odom_rad;
    const Eigen::Matrix3d Rz = Eigen::AngleAxisd(yaw, Eigen::Vector3d::UnitZ()).toRotationMatrix();
    const Eigen::Vector3d v_ff_body = Rz.transpose() * Eigen::Vector3d(P.speed_m_s, 0.0, 0.0);
    // The camera's pitch relative to the horizon (what a stabilised gimbal reports).
    const double cam_pitch =
        f.gimbal_joint_meas_rad + std::asin(-std::clamp(f.R_w_body_meas(2, 0), -1.0, 1.0));
    Eigen::Vector3d v_body = Eigen::Vector3d::Zero();
    bool motors_off = false;
    if (law == Law::kOurs) {
      est.Predict(f.t_s, f.v_uav_odom_w);
      if (f.ellipse_ok) {
        est.UpdateEllipse(f.ellipse_px, f.visible_fraction, f.R_w_cam_meas, f.R_w_body_meas);
      } else if (f.center_ok) {
        est.UpdateCenter(f.center_u_px, f.center_v_px, 2.0, f.R_w_cam_meas, f.R_w_body_meas);
      }
      RendezvousMissionInput in;
      in.t_s = f.t_s + delay;
      in.estimate = est.PredictAt(f.t_s + delay + P.latency_s, f.v_uav_odom_w);
      in.v_uav_w_m_s = f.v_uav_odom_w;
      in.yaw_rad = yaw;
      in.altitude_m = f.altitude_odom_m;
      in.nadir_range_m = nadir;
      const RendezvousMissionOutput& o = mission.Step(in);
      v_body = o.v_body_m_s;
      motors_off = o.motors_off;
      pass.CommandGimbal(o.gimbal_pitch_rad);
      if (o.state == LandingState::kAbort) {
        r.why = std::string("abort: ") + ToString(o.abort_reason);
        return r;
      }
    } else {
      MissionInput mi;
      mi.t_s = f.t_s + delay;
      mi.nadir_range_m = nadir;
      mi.altitude_m = f.altitude_odom_m;
      mi.deck_detected = f.ellipse_ok;
      mi.v_vehicle_body_m_s = {v_ff_body.x(), v_ff_body.y(), v_ff_body.z()};
      const Eigen::Vector3d vu = Rz.transpose() * f.v_uav_odom_w;
      mi.v_uav_body_m_s = {vu.x(), vu.y(), vu.z()};
      if (f.ellipse_ok) {
        if (law == Law::kPaper) {
          IbvsInput in;
          in.deck_px = f.ellipse_px;
          in.gimbal = GimbalAngles{0.0, cam_pitch, 0.0};
          in.v_ff_body_m_s = {v_ff_body.x(), v_ff_body.y(), v_ff_body.z()};
          const ServoCommand c = ibvs->Compute(in);
          mi.servo_ok = c.ok();
          mi.servo_v_body_m_s = c.cmd.v_body_m_s;
          mi.servo_error_norm = c.error_norm;
        } else {
          LevelServoInput in;
          in.deck_px = f.ellipse_px;
          in.R_w_cam = f.R_w_cam_meas;
          in.R_w_body = f.R_w_body_meas;
          in.v_ff_body_m_s = v_ff_body;
          const LevelServoCommand c = ComputeLevelServo(lp, P.K, in);
          mi.servo_ok = c.ok;
          mi.servo_v_body_m_s = {c.v_body_m_s.x(), c.v_body_m_s.y(), c.v_body_m_s.z()};
          mi.servo_error_norm = c.error_m.norm();
        }
      }
      const MissionOutput mo = paper_mission.Step(mi);
      v_body = Eigen::Vector3d(mo.v_body_m_s[0], mo.v_body_m_s[1], mo.v_body_m_s[2]);
      motors_off = mo.motors_off;
      // Gimbal: the paper fixes it at the landing pitch over the truck in SERVO; the level
      // law keeps the deck centred.
      const bool servo_phase = mo.state == MissionState::kServo ||
                               mo.state == MissionState::kBlind ||
                               mo.state == MissionState::kTouchdown;
      const bool over = std::isfinite(nadir) && nadir < f.altitude_odom_m - 0.8;
      if (law == Law::kPaper && servo_phase && over) {
        pass.CommandGimbal(ip.landing_gimbal.pitch_rad);
      } else if (f.ellipse_ok) {
        const GimbalCommand g = gimbal.Compute(f.ellipse_px, cam_pitch, 1.0 / 30.0);
        if (g.ok) pass.CommandGimbal(g.pitch_setpoint_rad);
      }
      if (mo.state == MissionState::kAbort) {
        r.why = std::string("abort: ") + ToString(mo.abort_reason);
        return r;
      }
    }
    if (std::getenv("DECK_TRACE"))
      std::printf("T %.3f rel %.2f %.2f %.2f ell %d cam_pitch %.2f v %.2f %.2f %.2f vu %.2f\n",
                  f.t_s, rel.x(), rel.y(), rel.z(), f.ellipse_ok, cam_pitch, v_body.x(), v_body.y(),
                  v_body.z(), f.v_uav_w.x());
    pass.Command(f.t_s + delay, v_body, 0.0, motors_off);
  }
  const test::Contact& c = pass.contact();
  char buf[128];
  if (!c.happened) {
    r.why = "no contact";
  } else {
    r.ok = c.on_deck && c.v_down_m_s <= 1.0;
    r.on_deck = c.on_deck;
    r.t_s = c.t_s;
    std::snprintf(buf, sizeof(buf), "%s, error %.2f m, contact %.2f m/s down",
                  c.on_deck ? "on the deck" : (c.on_roof ? "on the roof" : "off the truck"),
                  std::hypot(c.dx_m, c.dy_m), c.v_down_m_s);
    r.why = buf;
  }
  return r;
}

struct HandOver {
  const char* name;
  Eigen::Vector3d uav_minus_deck;
  double dv;
  double pitch_deg;
};

// The table of docs/control.md ("Features and law from behind the deck"): 3 hand-over states
// x 3 laws x seeds 1..10 at 30 km/h.
TEST(ServoCompare, FromBehindAndAbove) {
  const HandOver cases[] = {
      {"behind 3.5 m, 1.8 m/s slower, gimbal -20 deg", {-3.5, 0.2, -2.5}, -1.8, -20.0},
      {"behind 2 m, matched, gimbal -45 deg", {-2.0, -0.2, -2.0}, 0.0, -45.0},
      {"above 0.3 m, matched, gimbal -80 deg", {-0.3, 0.15, -2.0}, 0.0, -80.0},
  };
  int ok[3][3] = {}, deck[3][3] = {};
  for (int c = 0; c < 3; ++c) {
    for (Law law : {Law::kPaper, Law::kLevel, Law::kOurs}) {
      std::vector<double> times;
      int on_deck = 0;
      std::string first_failure;
      for (std::uint64_t seed = 1; seed <= 10; ++seed) {
        test::AnalyticPassParams P;
        P.speed_m_s = 30.0 / 3.6;
        P.start_relative = true;
        P.start_uav_minus_deck_m = cases[c].uav_minus_deck;
        P.start_relative_speed_m_s = cases[c].dv;
        P.start_gimbal_pitch_rad = cases[c].pitch_deg * kPi / 180.0;
        // Generous to the paper's BLIND phase: the ring is detected until it is as large as
        // the image (the default cut-off, 0.6 image heights, ends its servo near 1.2 m).
        P.max_ring_radius_heights = 1.0;
        const Result r = FlyHandOver(law, P, seed);
        on_deck += r.on_deck;
        if (r.ok) {
          ++ok[c][static_cast<int>(law)];
          times.push_back(r.t_s);
        } else if (first_failure.empty()) {
          first_failure = r.why;
        }
      }
      deck[c][static_cast<int>(law)] = on_deck;
      double mean_t = 0;
      for (double t : times) mean_t += t / times.size();
      std::printf("%-46s %-6s on the deck %2d/10, landed %2d/10, mean time %.2f s%s%s\n",
                  cases[c].name, Name(law), on_deck, ok[c][static_cast<int>(law)],
                  times.empty() ? NAN : mean_t, first_failure.empty() ? "" : " | e.g. ",
                  first_failure.c_str());
    }
  }
  // The gimbal-independent features bring the UAV onto the deck from every hand-over state;
  // the paper's constant-L law loses the deck from behind at -45 deg. Only ours lands softly
  // (the paper's touchdown descends at 2 m/s).
  for (int c = 0; c < 3; ++c) {
    EXPECT_GE(deck[c][1], 9) << cases[c].name;
    EXPECT_GE(ok[c][2], 9) << cases[c].name;
  }
  EXPECT_LT(deck[1][0], deck[1][1]);
}

}  // namespace
}  // namespace deck
