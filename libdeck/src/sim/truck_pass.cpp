// The closed loop: it steps the world (deck/sim/world.hpp), the vehicle (VehicleModel), the
// sensors (deck/sim/sensors.hpp, the renderer) and the pipeline under test (OnboardPipeline),
// and scores the run. Parameters checks and defaults first, then the loop.
#include "deck/sim/truck_pass.hpp"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <deque>
#include <memory>

#include "deck/core/status.hpp"
#include "sim/geometry.hpp"
#include "sim/scene_renderer.hpp"
#include "synth/rng.hpp"

namespace deck::sim {
namespace {

using internal::Pose;
using synth::internal::Mix;
using synth::internal::Rng;

bool Fail(std::string* why, const std::string& m) {
  if (why) *why = m;
  return false;
}
bool Pos(double x) { return std::isfinite(x) && x > 0; }
bool NonNeg(double x) { return std::isfinite(x) && x >= 0; }

// The run's random streams. The first three are the first simulator's (their draws are
// unchanged); each later effect has a stream of its own, so that switching one effect on or
// off changes no other draw.
enum Stream : std::uint64_t {
  kScenario = 1,    // scenario draws and the truck's speed fluctuation
  kNoise = 2,       // laser, encoder-pitch, odometry noise and the processing delay
  kRenderer = 3,    // image noise and texture
  kWind = 4,        // mean wind and gusts
  kTurbulence = 5,  // Dryden white noise
  kCamera = 6,      // camera latency and frame drops
  kImu = 7,         // IMU attitude, gyro and the roll/yaw encoders
  kEvents = 8,      // truck events
};

struct TimedCommand {
  double t_s;
  VelocitySetpoint sp;
};

// A frame between exposure and processing.
struct PendingFrame {
  double t_exposure_s = 0.0, t_available_s = 0.0;
  int slot = 0;
  GimbalAngles encoder;
  bool visible = false;
  // Truth at exposure, for the observer.
  double height_above_deck_m = 0.0, gimbal_pitch_rad = 0.0, roll_rad = 0.0, pitch_rad = 0.0;
  Eigen::Vector3d uav_in_deck_m = Eigen::Vector3d::Zero(), v_rel_w_m_s = Eigen::Vector3d::Zero();
  GimbalAngles joints;
};

// Euler-angle rates (roll, pitch, yaw) from body rates.
Eigen::Vector3d EulerRates(double roll, double pitch, const Eigen::Vector3d& w) {
  const double sr = std::sin(roll), cr = std::cos(roll), tp = std::tan(pitch);
  const double cp = std::cos(pitch);
  const double a = w[1] * sr + w[2] * cr;
  return {w[0] + a * tp, w[1] * cr - w[2] * sr, a / cp};
}

}  // namespace

// ------------------------------------------------------------------------- params ---------

bool UavParams::IsValid(std::string* why) const {
  std::string w;
  if (!Kinematic().IsValid(&w)) return Fail(why, w);
  if (!NonNeg(command_latency_s)) return Fail(why, "UavParams.command_latency_s must be >= 0");
  if (!NonNeg(command_latency_jitter_s))
    return Fail(why, "UavParams.command_latency_jitter_s must be >= 0");
  if (!Pos(hover_altitude_m)) return Fail(why, "UavParams.hover_altitude_m must be > 0");
  if (!(NonNeg(hover_altitude_jitter_m) && hover_altitude_jitter_m < hover_altitude_m))
    return Fail(why, "UavParams.hover_altitude_jitter_m must be in [0, hover_altitude_m)");
  if (!NonNeg(hover_lateral_max_m)) return Fail(why, "UavParams.hover_lateral_max_m must be >= 0");
  if (!NonNeg(yaw_offset_max_rad)) return Fail(why, "UavParams.yaw_offset_max_rad must be >= 0");
  if (!Pos(legs_below_body_m)) return Fail(why, "UavParams.legs_below_body_m must be > 0");
  if (!NonNeg(odom_pos_noise_m) || !NonNeg(odom_pos_walk_m_sqrt_s) || !NonNeg(odom_yaw_noise_rad) ||
      !NonNeg(odom_yaw_bias_max_rad) || !NonNeg(odom_attitude_noise_rad) ||
      !NonNeg(odom_gyro_noise_rad_s))
    return Fail(why, "UavParams.odom_* noise levels must be >= 0");
  if (!Pos(gear_max_vertical_m_s)) return Fail(why, "UavParams.gear_max_vertical_m_s must be > 0");
  return true;
}

KinematicParams UavParams::Kinematic() const {
  KinematicParams k;
  k.tau_xy_s = tau_xy_s;
  k.tau_z_s = tau_z_s;
  k.tau_yaw_s = tau_yaw_s;
  k.max_accel_m_s2 = max_accel_m_s2;
  k.limits = limits;
  return k;
}

ScenarioParams ScenarioParams::Default() {
  ScenarioParams p;
  p.pipeline = PipelineParams::ForTarget(p.truck.speed_kmh, p.truck.deck_from_front_m,
                                         p.uav.legs_below_body_m);
  // Ours (issue 15), tuned on development seeds 1001.. (never on 1..200; docs/control.md).
  OursPipelineParams& o = p.ours;
  o.velocity_boost_1_s = 3.0;  // PX4's velocity loop rises in ~1 s: stiffen it via afx/afy
  o.estimator.accel_sigma_m_s2 = 1.0;
  RendezvousParams& g = o.mission.guidance;
  g.approach_behind_m = 0.0;  // the gimbal looks straight down: aim at the centre
  g.commit_height_m = 0.8;    // the ring overfills the image below ~0.7 m: commit above that
  g.contact_speed_m_s = 0.45;
  g.flare_gain_1_s = 1.4;
  g.brake_accel_m_s2 = 3.5;
  g.response_lag_s = 0.35;
  g.descent_speed_m_s = 2.0;
  g.integral_gain_1_s2 = 1.0;
  o.mission.max_blind_s = 2.0;
  // Not on by default: the position hold while waiting (o.mission.hold_gain_1_s = 1.0) with
  // the nominal road speed as the estimator's prior (o.prior_velocity_sigma_m_s = 0.5) lands
  // 100% in 5 m/s wind at 15 km/h (90% without), but it regresses calm runs (docs/control.md,
  // "Position hold while waiting").
  return p;
}

ScenarioParams ScenarioParams::ForSpeed(double speed_kmh) {
  ScenarioParams p = Default();
  p.truck.speed_kmh = speed_kmh;
  const PipelineParams tuned =
      PipelineParams::ForTarget(speed_kmh, p.truck.deck_from_front_m, p.uav.legs_below_body_m);
  p.pipeline.mission.laser_trigger = tuned.mission.laser_trigger;
  p.pipeline.mission.deck_ahead_at_trigger_m = tuned.mission.deck_ahead_at_trigger_m;
  return p;
}

ScenarioParams& ScenarioParams::DisableNewEffects() {
  vehicle = VehicleKind::kKinematic;
  camera.latency_min_s = camera.latency_max_s = camera.latency_jitter_s = 0.0;
  camera.frame_drop_probability = 0.0;
  gimbal.lag_s = 0.0;
  gimbal.stabilisation_lag_s = 0.0;
  uav.odom_attitude_noise_rad = 0.0;
  uav.odom_gyro_noise_rad_s = 0.0;
  uav.gear_check = false;
  wind = WindParams{};
  truck.events.enabled = false;
  end_when_truck_passed = false;
  return *this;
}

bool ScenarioParams::IsValid(std::string* why) const {
  if (!road.IsValid(why) || !truck.IsValid(why) || !wind.IsValid(why) || !uav.IsValid(why) ||
      !gimbal.IsValid(why) || !lasers.IsValid(why) || !camera.IsValid(why) ||
      !pipeline.IsValid(why))
    return false;
  if (controller == Controller::kOurs && !OursParamsFor(*this).IsValid(why)) return false;
  std::string w;
  if (vehicle == VehicleKind::kQuadrotor && !quadrotor.IsValid(&w))
    return Fail(why, "ScenarioParams.quadrotor: " + w.substr(w.find('.') + 1));
  if (!deck.IsValid(&w)) return Fail(why, "ScenarioParams.deck: " + w);
  if (deck.square_side_m > truck.width_m + 1e-9 ||
      truck.deck_from_front_m + 0.5 * deck.square_side_m > truck.length_m + 1e-9 ||
      truck.deck_from_front_m < 0.5 * deck.square_side_m)
    return Fail(why, "ScenarioParams.deck: the deck square must fit on the truck roof");
  if (!(Pos(physics_dt_s) && physics_dt_s <= 0.01))
    return Fail(why, "ScenarioParams.physics_dt_s must be in (0, 0.01]");
  if (!Pos(max_time_s)) return Fail(why, "ScenarioParams.max_time_s must be > 0");
  if (uav.legs_below_body_m >= pipeline.mission.touchdown_height_m)
    return Fail(why,
                "ScenarioParams: mission.touchdown_height_m must exceed uav.legs_below_body_m");
  return true;
}

const char* ToString(Outcome o) {
  switch (o) {
    case Outcome::kLanded:
      return "landed";
    case Outcome::kAborted:
      return "aborted";
    case Outcome::kMissed:
      return "missed";
    case Outcome::kTimeout:
      return "timeout";
    case Outcome::kHard:
      return "hard";
  }
  return "?";
}

std::unique_ptr<VehicleModel> MakeVehicle(const ScenarioParams& P) {
  if (P.vehicle == VehicleKind::kKinematic)
    return std::make_unique<KinematicVehicle>(P.uav.Kinematic());
  QuadrotorParams q = P.quadrotor;
  q.control.limits = P.uav.limits;
  return std::make_unique<QuadrotorVehicle>(q);
}

PipelineSetup MakePipelineSetup(const ScenarioParams& P) {
  PipelineSetup s;
  s.K = P.camera.K;
  if (P.camera.distortion != DistortionModel::kNone && P.camera.pipeline_knows_distortion)
    s.camera = P.camera.Lens();
  const int steps_per_frame =
      std::max(1, static_cast<int>(std::lround(1.0 / (P.camera.fps * P.physics_dt_s))));
  s.frame_period_s = steps_per_frame * P.physics_dt_s;
  s.exposure_s = P.camera.exposure_s;
  s.deck = P.deck;
  s.t_body_cam_m = P.gimbal.t_body_cam_m;
  s.gimbal_axes = P.gimbal.axes;
  s.gimbal_search_pitch_rad = P.gimbal.hover_pitch_rad;
  s.lasers = P.lasers;
  return s;
}

OursPipelineParams OursParamsFor(const ScenarioParams& P) {
  OursPipelineParams o = P.ours;
  if (!o.own_tracker) o.tracker = P.pipeline.tracker;
  o.legs_below_body_m = P.uav.legs_below_body_m;
  o.command_latency_s = P.uav.command_latency_s + 0.5 * P.uav.command_latency_jitter_s;
  return o;
}

std::unique_ptr<OnboardPipeline> MakePipeline(const ScenarioParams& P, const PipelineSetup& setup) {
  if (P.controller == Controller::kOurs)
    return std::make_unique<OursPipeline>(OursParamsFor(P), setup);
  return std::make_unique<PaperPipeline>(P.pipeline, setup);
}

// --------------------------------------------------------------------------- run -----------

RunResult RunTruckPass(const ScenarioParams& P, std::uint64_t seed, const RunObserver* obs,
                       const RunPlugins* plugins) {
  std::string why;
  DECK_ENSURE(P.IsValid(&why), "RunTruckPass: invalid ScenarioParams (check IsValid)");
  RunResult res;
  res.seed = seed;
  Rng scen(Mix(seed, kScenario));
  Rng noise(Mix(seed, kNoise));
  const bool rnd = P.randomize;
  auto U = [&](double lo, double hi) { return rnd ? scen.Uniform(lo, hi) : 0.5 * (lo + hi); };
  auto Sym = [&](double a) { return rnd ? scen.Uniform(-a, a) : 0.0; };

  // --- scenario draws (fixed order: the first simulator's) ---
  const double v_nom = P.truck.speed_kmh / 3.6;
  const double speed_bias = Sym(P.truck.speed_bias);
  const double lead = P.truck.lead_time_s + Sym(P.truck.lead_time_jitter_s);
  const double lane = Sym(P.truck.lateral_offset_max_m);
  const double hover_alt = P.uav.hover_altitude_m + Sym(P.uav.hover_altitude_jitter_m);
  const double hover_lat = Sym(P.uav.hover_lateral_max_m);
  const double yaw0 = Sym(P.uav.yaw_offset_max_rad);
  const double latency = P.uav.command_latency_s + U(0.0, P.uav.command_latency_jitter_s);
  const double yaw_bias = Sym(P.uav.odom_yaw_bias_max_rad);
  const double illum = U(P.camera.illumination_min, P.camera.illumination_max);
  const double illum_phase = U(0.0, 2.0 * M_PI);
  const double noise_sigma = U(P.camera.noise_sigma_min, P.camera.noise_sigma_max);
  const bool glare = rnd ? scen.Chance(P.camera.glare_probability) : false;
  const double glare_level = glare ? scen.Uniform(0.3, 1.0) * P.camera.glare_max_level : 0.0;
  const double sun_el = U(0.6, 1.3), sun_az = U(-M_PI, M_PI);
  const double delay_base = P.pipeline.processing_delay_s;

  // --- the later effects' draws (own streams) ---
  Rng wind_rng(Mix(seed, kWind)), turb_rng(Mix(seed, kTurbulence)), cam_rng(Mix(seed, kCamera));
  Rng imu_rng(Mix(seed, kImu)), event_rng(Mix(seed, kEvents));
  const WindDraw wind = DrawWind(
      P.wind, P.max_time_s, [&] { return wind_rng.Uniform(); }, rnd);
  std::vector<TruckEvent> events = DrawTruckEvents(
      P.truck, [&] { return event_rng.Uniform(); }, rnd);
  const double cam_latency = rnd ? cam_rng.Uniform(P.camera.latency_min_s, P.camera.latency_max_s)
                                 : 0.5 * (P.camera.latency_min_s + P.camera.latency_max_s);
  res.wind_speed_m_s = wind.speed_m_s;
  res.wind_from_deg = P.wind.mean_m_s > 0.0 ? wind.from_deg : 0.0;
  res.turbulence = P.wind.turbulence;
  res.gusts = static_cast<int>(wind.gusts.size());
  res.camera_latency_s = cam_latency;
  res.truck_events = events;

  // --- world ---
  const Road road{P.road.curvature_1_m};
  const double L = P.truck.length_m, W = P.truck.width_m, H = P.truck.height_m;
  const double deck_x = 0.5 * L - P.truck.deck_from_front_m;  // deck centre in truck frame
  const double half_side = 0.5 * P.deck.square_side_m;
  Truck truck(P.truck, road, speed_bias, lane, -v_nom * lead, std::move(events));
  DrydenFilter dryden;
  const bool turbulent = P.wind.turbulence != Turbulence::kOff;
  const double w20 = W20Of(P.wind.turbulence);
  const Eigen::Vector3d wind_u_axis = wind.speed_m_s > 1e-6
                                          ? Eigen::Vector3d(wind.mean_w_m_s.normalized())
                                          : Eigen::Vector3d::UnitX();
  const Eigen::Vector3d wind_v_axis(-wind_u_axis.y(), wind_u_axis.x(), 0.0);

  // --- sensors: renderer, gimbal, lasers ---
  internal::SceneConfig sc;
  sc.K = P.camera.K;
  if (P.camera.distortion != DistortionModel::kNone) sc.lens = P.camera.Lens();
  sc.road_width_m = P.road.width_m;
  sc.road_curvature_1_m = P.road.curvature_1_m;
  sc.truck_length_m = L;
  sc.truck_width_m = W;
  sc.truck_height_m = H;
  sc.deck_x_in_truck_m = deck_x;
  sc.deck = P.deck;
  if (P.camera.apriltag_placeholder && sc.deck.center_square_side_m == 0.0)
    sc.deck.center_square_side_m = 0.3;
  sc.deck_supersample = P.camera.deck_supersample;
  sc.sun_dir_w = {std::cos(sun_el) * std::cos(sun_az), std::cos(sun_el) * std::sin(sun_az),
                  -std::sin(sun_el)};
  sc.shadow = P.camera.shadow;
  sc.jpeg_quality = P.camera.jpeg_quality;
  // Textured ground where the camera can look during a landing; beyond it the texture
  // is mirrored (BORDER_REFLECT).
  sc.ground_x_min_m = -v_nom * (lead + 1.0) - 15.0;
  sc.ground_x_max_m = v_nom * (lead + std::min(P.max_time_s, 15.0)) * 1.2 + 25.0;
  sc.ground_half_width_m = 25.0;
  sc.texture_m_per_px = std::clamp((sc.ground_x_max_m - sc.ground_x_min_m) / 3000.0, 0.05, 0.2);
  internal::SceneRenderer renderer(sc, Mix(seed, kRenderer));
  GimbalSim gimbal(P.gimbal);
  const std::array<Eigen::Vector3d, 3> laser_dirs_b = LaserDirectionsBody(P.lasers);
  const Eigen::Vector3d t_body_cam(P.gimbal.t_body_cam_m[0], P.gimbal.t_body_cam_m[1],
                                   P.gimbal.t_body_cam_m[2]);

  // --- vehicle and pipeline under test ---
  const PipelineSetup setup = MakePipelineSetup(P);
  std::unique_ptr<VehicleModel> uav;
  std::unique_ptr<OnboardPipeline> pipeline;
  if (plugins && plugins->vehicle_and_pipeline) {
    plugins->vehicle_and_pipeline(setup, &uav, &pipeline);
  } else {
    uav = plugins && plugins->vehicle ? plugins->vehicle() : MakeVehicle(P);
    pipeline = plugins && plugins->pipeline ? plugins->pipeline(setup) : MakePipeline(P, setup);
  }
  DECK_ENSURE(uav != nullptr, "RunTruckPass: the vehicle factory returned null");
  DECK_ENSURE(pipeline != nullptr, "RunTruckPass: the pipeline factory returned null");
  res.vehicle = std::string(uav->name());
  res.pipeline = std::string(pipeline->name());
  {
    VehicleState s0;
    s0.p_w_m = {0.0, hover_lat, -hover_alt};
    s0.yaw_rad = yaw0;
    s0.q_w_body = Eigen::Quaterniond(Eigen::AngleAxisd(yaw0, Eigen::Vector3d::UnitZ()));
    uav->Reset(s0);
  }
  gimbal.Reset(P.gimbal.hover_pitch_rad, 0.0, 0.0, yaw0);

  // --- loop state ---
  const double dt = P.physics_dt_s;
  Eigen::Vector3d odom_bias = Eigen::Vector3d::Zero();
  std::deque<TimedCommand> cmd_queue;
  std::deque<std::pair<double, double>> gimbal_queue;
  VelocitySetpoint cmd;
  MissionState state = MissionState::kHover;
  const int steps_per_frame = std::max(1, static_cast<int>(std::lround(1.0 / (P.camera.fps * dt))));
  const int steps_per_laser =
      std::max(1, static_cast<int>(std::lround(1.0 / (P.lasers.rate_hz * dt))));
  double busy_until = -1.0, last_available = -1.0, last_measured_s = delay_base;
  double speed_sum = 0.0, pipeline_ms_sum = 0.0;
  long steps_done = 0;
  double t_done = -1.0;
  std::deque<PendingFrame> pending;
  std::vector<cv::Mat> slots(1);
  std::vector<int> free_slots{0};
  bool in_drop = false;
  const double drop_p = P.camera.frame_drop_probability;
  const double drop_stay = 1.0 - 1.0 / P.camera.frame_drop_burst;
  const double drop_enter = drop_p > 0.0 ? drop_p * (1.0 - drop_stay) / (1.0 - drop_p) : 0.0;
  const long max_steps = static_cast<long>(std::ceil(P.max_time_s / dt));
  const Eigen::Vector3d leg_tips[4] = {{0.2, 0.2, P.uav.legs_below_body_m},
                                       {0.2, -0.2, P.uav.legs_below_body_m},
                                       {-0.2, 0.2, P.uav.legs_below_body_m},
                                       {-0.2, -0.2, P.uav.legs_below_body_m}};
  auto lowest_leg_z = [&](const Eigen::Matrix3d& R, const Eigen::Vector3d& p) {
    double z = -std::numeric_limits<double>::infinity();
    for (const Eigen::Vector3d& leg : leg_tips)
      z = std::max(z, R(2, 0) * leg[0] + R(2, 1) * leg[1] + R(2, 2) * leg[2]);
    return p[2] + z;
  };
  double prev_legs_z = -std::numeric_limits<double>::infinity();
  {
    const VehicleState& x0 = uav->state();
    const Eigen::Vector2d rp = RollPitchOf(x0.q_w_body);
    prev_legs_z = lowest_leg_z(internal::RotZYX(x0.yaw_rad, rp[1], rp[0]), x0.p_w_m);
  }

  auto camera_pose = [&](const Eigen::Vector3d& pos, const Eigen::Matrix3d& R_w_body,
                         const std::array<double, 9>& R_body_cam) {
    Pose3 T_body_cam;
    T_body_cam.R = R_body_cam;
    T_body_cam.t = P.gimbal.t_body_cam_m;
    Pose T_w_body;
    T_w_body.R = R_w_body;
    T_w_body.t = pos;
    return T_w_body * internal::FromPose3(T_body_cam);
  };
  auto project = [&](const Pose& T_w_cam, const Eigen::Vector3d& p_w, double* u, double* vv) {
    const Eigen::Vector3d c = T_w_cam.InverseTimes(p_w);
    if (c[2] < 0.05) return false;
    *u = P.camera.K.fx * c[0] / c[2] + P.camera.K.cx;
    *vv = P.camera.K.fy * c[1] / c[2] + P.camera.K.cy;
    return true;
  };

  // A pipeline output issued at t_out: commands queued, status recorded.
  auto apply = [&](const PipelineOutput& out, double t_out) {
    if (out.status.trigger != TriggerSource::kNone && res.t_trigger_s < 0) {
      res.t_trigger_s = out.status.t_trigger_s;
      res.trigger = out.status.trigger;
    }
    if (out.setpoint_valid) cmd_queue.push_back({t_out + latency, out.setpoint});
    if (out.gimbal.valid) gimbal_queue.emplace_back(t_out, out.gimbal.angles_rad.pitch_rad);
    state = out.status.state;
  };
  // True when the output ends the run (abort); marks the mission's end (kDone).
  auto ended = [&](const PipelineOutput& out, double t_out) {
    if (state == MissionState::kAbort) {
      res.outcome = Outcome::kAborted;
      res.abort_reason = out.status.abort_reason;
      res.detail = ToString(out.status.abort_reason);
      res.final_state = state;
      res.t_end_s = t_out;
      return true;
    }
    if (state == MissionState::kDone && t_done < 0) t_done = t_out;
    res.final_state = state;
    return false;
  };

  for (long step = 0; step <= max_steps; ++step) {
    const double t = step * dt;
    const VehicleState& x = uav->state();
    const Eigen::Vector3d p = x.p_w_m, v = x.v_w_m_s;
    const Eigen::Vector2d rp = RollPitchOf(x.q_w_body);
    const double roll = rp[0], pitch = rp[1];
    const Eigen::Matrix3d R_w_body = internal::RotZYX(x.yaw_rad, pitch, roll);
    Eigen::Matrix3d R_w_truck;
    Eigen::Vector3d t_w_truck;
    truck.Pose(&R_w_truck, &t_w_truck);
    const Eigen::Vector3d deck_w = R_w_truck * Eigen::Vector3d(deck_x, 0.0, 0.0) + t_w_truck;
    const Eigen::Vector3d v_truck = truck.Velocity();

    // ---- lasers (fixed to the body) ----
    if (step % steps_per_laser == 0) {
      LaserReading r;
      r.t_s = t;
      for (int i = 0; i < kNumLasers; ++i) {
        const Eigen::Vector3d d_w = R_w_body * laser_dirs_b[static_cast<size_t>(i)];
        double range = CastRay(p, d_w, R_w_truck, t_w_truck, L, W, H);
        range += P.lasers.noise_m * noise.Normal();
        if (!(range <= P.lasers.max_range_m) || noise.Chance(P.lasers.dropout_probability))
          range = std::nan("");
        r.range_m[static_cast<size_t>(i)] = range;
      }
      pipeline->OnLaser(r);
    }

    // ---- camera: exposure (render now, deliver after the latency) ----
    if (step % steps_per_frame == 0 && t_done < 0.0) {
      bool dropped = false;
      if (drop_p > 0.0) {
        in_drop = cam_rng.Chance(in_drop ? drop_stay : drop_enter);
        dropped = in_drop;
      }
      double t_avail = t + cam_latency;
      if (P.camera.latency_jitter_s > 0.0)
        t_avail += cam_rng.Uniform(0.0, P.camera.latency_jitter_s);
      t_avail = std::max(t_avail, last_available);
      if (dropped) {
        ++res.frames_dropped;
      } else if (t_avail < busy_until - 1e-9) {
        ++res.frames_skipped;
      } else {
        last_available = t_avail;
        PendingFrame pf;
        pf.t_exposure_s = t;
        pf.t_available_s = t_avail;
        if (free_slots.empty()) {
          free_slots.push_back(static_cast<int>(slots.size()));
          slots.emplace_back();
        }
        pf.slot = free_slots.back();
        free_slots.pop_back();
        const Pose T_w_cam = camera_pose(p, R_w_body, gimbal.BodyFromCameraRotation());
        internal::SceneState ss;
        ss.T_w_cam = T_w_cam;
        ss.T_w_truck.R = R_w_truck;
        ss.T_w_truck.t = t_w_truck;
        ss.uav_w = p;
        ss.uav_yaw_rad = x.yaw_rad;
        ss.illumination = illum * (1.0 + P.camera.illumination_drift *
                                             std::sin(2.0 * M_PI * t / 7.0 + illum_phase));
        ss.glare_level = glare_level;
        ss.noise_sigma = noise_sigma;
        // Image motion of the deck centre (or of a ground point ahead) during the exposure.
        if (P.camera.exposure_s > 0.0) {
          const double e = P.camera.exposure_s;
          const Eigen::Vector3d er = EulerRates(roll, pitch, x.omega_body_rad_s);
          const Eigen::Matrix3d R_prev =
              internal::RotZYX(x.yaw_rad - er[2] * e, pitch - er[1] * e, roll - er[0] * e);
          const Pose T_prev = camera_pose(p - v * e, R_prev, gimbal.BodyFromCameraRotationAgo(e));
          Eigen::Vector3d q = deck_w, q_prev = deck_w - v_truck * e;
          double u1 = 0, v1 = 0, u0 = 0, v0 = 0;
          if (!project(T_w_cam, q, &u1, &v1)) {
            q = T_w_cam * Eigen::Vector3d(0.0, 0.0, 5.0);
            q_prev = q;
            project(T_w_cam, q, &u1, &v1);
          }
          if (project(T_prev, q_prev, &u0, &v0)) ss.blur_px = {u1 - u0, v1 - v0};
        }
        renderer.Render(ss, &slots[static_cast<size_t>(pf.slot)]);
        // Scoring only: is the ring mostly in view?
        {
          double u, vv;
          const Eigen::Vector3d c = T_w_cam.InverseTimes(deck_w);
          pf.visible = project(T_w_cam, deck_w, &u, &vv) && u >= 0 && vv >= 0 &&
                       u < P.camera.K.width && vv < P.camera.K.height &&
                       P.camera.K.fy * P.deck.ring_outer_radius_m / c[2] < 0.6 * P.camera.K.height;
        }
        // Encoders: the pitch noise on the first simulator's stream, the others on the IMU's.
        const GimbalAngles j = gimbal.joints();
        pf.encoder.pitch_rad = j.pitch_rad + P.gimbal.encoder_noise_rad * noise.Normal();
        if (P.gimbal.axes != GimbalAxes::kPitch) {
          pf.encoder.roll_rad = j.roll_rad + P.gimbal.encoder_noise_rad * imu_rng.Normal();
          pf.encoder.yaw_rad = j.yaw_rad + P.gimbal.encoder_noise_rad * imu_rng.Normal();
        }
        pf.joints = j;
        pf.gimbal_pitch_rad = gimbal.stabilised_pitch_rad();
        pf.roll_rad = roll;
        pf.pitch_rad = pitch;
        pf.height_above_deck_m = deck_w[2] - p[2];
        pf.uav_in_deck_m = R_w_truck.transpose() * (p - deck_w);
        pf.v_rel_w_m_s = v - v_truck;
        pending.push_back(pf);
      }
    }

    // ---- frames that have arrived: the pipeline under test ----
    while (!pending.empty() && pending.front().t_available_s <= t + 1e-12 && t_done < 0.0) {
      const PendingFrame pf = pending.front();
      pending.pop_front();
      free_slots.push_back(pf.slot);
      if (t < busy_until - 1e-9) {
        ++res.frames_skipped;
        continue;
      }
      const cv::Mat& frame = slots[static_cast<size_t>(pf.slot)];
      ++res.frames;
      if (pf.visible) ++res.frames_deck_visible;
      // Odometry (the first simulator's draws first, then the IMU's).
      OnboardInput in;
      Odometry& od = in.odometry;
      od.t_s = t;
      od.yaw_rad = x.yaw_rad + yaw_bias + P.uav.odom_yaw_noise_rad * noise.Normal();
      od.p_w_m = p + odom_bias;
      for (int i = 0; i < 3; ++i) od.p_w_m[i] += P.uav.odom_pos_noise_m * noise.Normal();
      od.roll_rad = roll + P.uav.odom_attitude_noise_rad * imu_rng.Normal();
      od.pitch_rad = pitch + P.uav.odom_attitude_noise_rad * imu_rng.Normal();
      od.q_w_body = Eigen::Quaterniond(internal::RotZYX(od.yaw_rad, od.pitch_rad, od.roll_rad));
      od.v_w_m_s = v;  // odometry velocity (no noise modelled)
      od.omega_body_rad_s = x.omega_body_rad_s;
      for (int i = 0; i < 3; ++i)
        od.omega_body_rad_s[i] += P.uav.odom_gyro_noise_rad_s * imu_rng.Normal();
      const double psi_road = road.Heading(road.ArcLength(od.p_w_m[0], od.p_w_m[1]));
      in.v_vehicle_nominal_w_m_s = {v_nom * std::cos(psi_road), v_nom * std::sin(psi_road), 0.0};
      in.yaw_rate_nominal_rad_s = P.road.curvature_1_m * v_nom;
      in.t_available_s = t;
      const double delay =
          P.pipeline.use_measured_delay
              ? last_measured_s
              : delay_base + noise.Uniform(0.0, P.pipeline.processing_delay_jitter_s);
      in.t_decision_s = t + delay;
      CameraFrame cf;
      cf.image =
          ImageView(frame.data, frame.cols, frame.rows, static_cast<std::ptrdiff_t>(frame.step));
      cf.t_exposure_s = pf.t_exposure_s;
      cf.exposure_s = P.camera.exposure_s;
      cf.gimbal_encoder_rad = pf.encoder;

      const auto w0 = std::chrono::steady_clock::now();
      const PipelineOutput out = pipeline->OnFrame(cf, in);
      const double measured_ms =
          std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - w0).count();
      pipeline_ms_sum += measured_ms;
      // Measured mode: outputs act after the measured time (the pipeline was told the
      // previous frame's, as it cannot know its own in advance).
      const double t_out = P.pipeline.use_measured_delay ? t + 1e-3 * measured_ms : t + delay;
      last_measured_s = 1e-3 * measured_ms;
      if (out.status.deck_detected) {
        if (pf.visible) ++res.frames_detected;
        if (res.t_first_detection_s < 0) res.t_first_detection_s = pf.t_exposure_s;
      }
      apply(out, t_out);
      busy_until = t_out;
      if (obs && obs->on_frame) {
        FrameRecord fr;
        fr.t_s = pf.t_exposure_s;
        fr.t_exposure_s = pf.t_exposure_s;
        fr.image = &frame;
        fr.track = out.track;
        fr.servo_ok = out.servo_ok;
        fr.mission = out.mission;
        fr.gimbal_pitch_rad = pf.gimbal_pitch_rad;
        fr.height_above_deck_m = pf.height_above_deck_m;
        fr.uav_in_deck_m = pf.uav_in_deck_m;
        fr.v_rel_w_m_s = pf.v_rel_w_m_s;
        fr.servo = out.servo;
        fr.roll_rad = pf.roll_rad;
        fr.pitch_rad = pf.pitch_rad;
        fr.gimbal_joints = pf.joints;
        obs->on_frame(fr);
      }
      if (ended(out, t_out)) break;
    }
    if (res.outcome != Outcome::kAborted && t_done < 0.0) {
      PipelineOutput po;
      if (pipeline->Poll(t, &po)) {
        apply(po, t);
        ended(po, t);
      }
    }
    if (res.outcome == Outcome::kAborted) break;

    // ---- wind at the UAV ----
    VehicleEnvironment env;
    if (P.wind.Any()) {
      Eigen::Vector3d w = wind.mean_w_m_s;
      if (turbulent) {
        const double alt = std::max(-p[2], P.wind.min_altitude_m);
        const DrydenScales ds = LowAltitudeDryden(alt, w20);
        const double airspeed = std::max((v - wind.mean_w_m_s).norm(), P.wind.min_airspeed_m_s);
        std::array<double, DrydenFilter::kNormalsPerStep> n{};
        for (double& z : n) z = turb_rng.Normal();
        const Eigen::Vector3d uvw = dryden.Step(ds, airspeed, dt, n);
        w += uvw[0] * wind_u_axis + uvw[1] * wind_v_axis + Eigen::Vector3d(0.0, 0.0, uvw[2]);
      }
      for (const Gust& g : wind.gusts) w += g.At(t);
      env.wind_w_m_s = w;
    }
    if (obs && obs->on_sample && step % std::max(1, obs->sample_every) == 0) {
      TraceSample ts;
      ts.t_s = t;
      ts.uav_w = p;
      ts.deck_w = deck_w;
      ts.state = state;
      ts.roll_rad = roll;
      ts.pitch_rad = pitch;
      ts.wind_w_m_s = env.wind_w_m_s;
      ts.truck_speed_m_s = truck.speed_m_s();
      obs->on_sample(ts);
    }

    // ---- actuators: queued commands, gimbal, vehicle ----
    while (!cmd_queue.empty() && cmd_queue.front().t_s <= t + 1e-12) {
      cmd = cmd_queue.front().sp;
      cmd_queue.pop_front();
    }
    while (!gimbal_queue.empty() && gimbal_queue.front().first <= t + 1e-12) {
      gimbal.SetSetpoint(gimbal_queue.front().second);
      gimbal_queue.pop_front();
    }
    gimbal.Step(dt, roll, pitch, x.yaw_rad);
    env.gimbal_pitch_rad = gimbal.stabilised_pitch_rad();
    env.gimbal_joints_valid = true;
    env.gimbal_joints_rad = gimbal.joints();
    {
      const Eigen::Vector3d q = R_w_truck.transpose() * (p - t_w_truck);
      const bool over = std::abs(q[0]) <= 0.5 * L && std::abs(q[1]) <= 0.5 * W;
      env.height_above_surface_m = (over ? -H : 0.0) - p[2];
    }
    uav->Step(cmd, env, dt);
    const double walk = P.uav.odom_pos_walk_m_sqrt_s * std::sqrt(dt);
    for (int i = 0; i < 3; ++i) odom_bias[i] += walk * noise.Normal();
    truck.Step(t, dt, rnd ? scen.Normal() : 0.0);
    speed_sum += truck.speed_m_s();
    ++steps_done;

    // ---- contact ----
    const VehicleState& x2 = uav->state();
    const Eigen::Vector2d rp2 = RollPitchOf(x2.q_w_body);
    const Eigen::Matrix3d R2 = internal::RotZYX(x2.yaw_rad, rp2[1], rp2[0]);
    truck.Pose(&R_w_truck, &t_w_truck);
    const Eigen::Vector3d q = R_w_truck.transpose() * (x2.p_w_m - t_w_truck);
    const bool inside = std::abs(q[0]) <= 0.5 * L && std::abs(q[1]) <= 0.5 * W;
    const double legs_z = lowest_leg_z(R2, x2.p_w_m);
    const double surface = inside ? -H : 0.0;
    if (legs_z >= surface) {
      res.t_end_s = t + dt;
      const double dqx = q[0] - deck_x, dqy = q[1];
      res.touchdown_dx_m = dqx;
      res.touchdown_dy_m = dqy;
      res.touchdown_error_m = std::hypot(dqx, dqy);
      const Eigen::Vector3d vt = truck.Velocity();
      res.v_rel_horizontal_m_s = std::hypot(x2.v_w_m_s[0] - vt[0], x2.v_w_m_s[1] - vt[1]);
      res.v_rel_vertical_m_s = x2.v_w_m_s[2];
      res.contact_roll_rad = rp2[0];
      res.contact_pitch_rad = rp2[1];
      res.contact_tilt_rad = std::acos(std::clamp(R2(2, 2), -1.0, 1.0));
      if (inside && prev_legs_z < -H) {
        if (std::abs(dqx) <= half_side && std::abs(dqy) <= half_side) {
          const bool hard =
              P.uav.gear_check && res.v_rel_vertical_m_s > P.uav.gear_max_vertical_m_s;
          res.outcome = hard ? Outcome::kHard : Outcome::kLanded;
          res.detail = hard ? "deck, too fast" : "deck";
          if (res.t_first_detection_s >= 0)
            res.time_to_land_s = res.t_end_s - res.t_first_detection_s;
        } else {
          res.outcome = Outcome::kMissed;
          res.detail = "truck roof";
        }
      } else {
        res.outcome = Outcome::kMissed;
        res.detail = inside ? "truck side" : "ground";
      }
      break;
    }
    prev_legs_z = legs_z;
    if (t_done >= 0 && t > t_done + 3.0) break;  // motors off but nothing below: keep falling
    if (P.end_when_truck_passed && state == MissionState::kHover &&
        truck.s_front_m() - L - road.ArcLength(x2.p_w_m[0], x2.p_w_m[1]) > 15.0) {
      res.detail = "truck passed";
      res.t_end_s = t + dt;
      break;
    }
  }
  if (res.outcome == Outcome::kTimeout && res.detail.empty()) {
    res.detail = "no contact";
    res.t_end_s = steps_done * dt;
  }
  res.truck_speed_mean_m_s = steps_done > 0 ? speed_sum / steps_done : v_nom;
  res.detection_rate = res.frames_deck_visible > 0
                           ? static_cast<double>(res.frames_detected) / res.frames_deck_visible
                           : 0.0;
  res.mean_pipeline_ms = res.frames > 0 ? pipeline_ms_sum / res.frames : 0.0;
  res.pipeline_report = pipeline->Report();
  return res;
}

}  // namespace deck::sim
