// The closed loop: world models, sensors, the pipeline under test, scoring.
#include "deck/sim/truck_pass.hpp"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <deque>
#include <memory>

#include "deck/core/status.hpp"
#include "deck/detector.hpp"
#include "sim/scene_renderer.hpp"
#include "synth/rng.hpp"

namespace deck::sim {
namespace {

using Vec3 = std::array<double, 3>;
using synth::internal::Mix;
using synth::internal::Rng;
constexpr double kGravity = 9.81;

bool Fail(std::string* why, const std::string& m) {
  if (why) *why = m;
  return false;
}
bool Pos(double x) { return std::isfinite(x) && x > 0; }
bool NonNeg(double x) { return std::isfinite(x) && x >= 0; }

std::array<double, 9> Rz(double yaw) {
  const double c = std::cos(yaw), s = std::sin(yaw);
  return {c, -s, 0, s, c, 0, 0, 0, 1};
}
Vec3 Mul(const std::array<double, 9>& R, const Vec3& v) {
  return {R[0] * v[0] + R[1] * v[1] + R[2] * v[2], R[3] * v[0] + R[4] * v[1] + R[5] * v[2],
          R[6] * v[0] + R[7] * v[1] + R[8] * v[2]};
}
Vec3 MulT(const std::array<double, 9>& R, const Vec3& v) {
  return {R[0] * v[0] + R[3] * v[1] + R[6] * v[2], R[1] * v[0] + R[4] * v[1] + R[7] * v[2],
          R[2] * v[0] + R[5] * v[1] + R[8] * v[2]};
}
Vec3 Add(const Vec3& a, const Vec3& b) { return {a[0] + b[0], a[1] + b[1], a[2] + b[2]}; }
Vec3 Sub(const Vec3& a, const Vec3& b) { return {a[0] - b[0], a[1] - b[1], a[2] - b[2]}; }
Vec3 Scale(const Vec3& a, double k) { return {a[0] * k, a[1] * k, a[2] * k}; }

Pose3 Compose(const Pose3& A, const Pose3& B) {
  Pose3 out;
  for (int r = 0; r < 3; ++r)
    for (int c = 0; c < 3; ++c) {
      double s = 0;
      for (int k = 0; k < 3; ++k) s += A.R[3 * r + k] * B.R[3 * k + c];
      out.R[3 * r + c] = s;
    }
  out.t = Add(Mul(A.R, B.t), A.t);
  return out;
}

// --- road: centreline through the origin, heading +x there, curvature k (right positive) ---
struct Road {
  double k = 0.0;
  Vec3 Point(double s) const {
    if (std::abs(k) < 1e-9) return {s, 0.0, 0.0};
    return {std::sin(k * s) / k, (1.0 - std::cos(k * s)) / k, 0.0};
  }
  double Heading(double s) const { return k * s; }
  double ArcLength(double x, double y) const {
    if (std::abs(k) < 1e-9) return x;
    return std::atan2(k * x, 1.0 - k * y) / k;
  }
};

// Ray against the truck box (truck frame: x forward, y right, z down from the roof, z in
// [0, H]) and the ground; returns the range or +inf.
double CastRay(const Vec3& o_w, const Vec3& d_w, const Pose3& T_w_truck, double L, double W,
               double H) {
  double best = std::numeric_limits<double>::infinity();
  if (d_w[2] > 1e-9) best = (0.0 - o_w[2]) / d_w[2];
  const Vec3 o = MulT(T_w_truck.R, Sub(o_w, T_w_truck.t));
  const Vec3 d = MulT(T_w_truck.R, d_w);
  const double lo[3] = {-0.5 * L, -0.5 * W, 0.0}, hi[3] = {0.5 * L, 0.5 * W, H};
  double t0 = 0.0, t1 = best;
  for (int i = 0; i < 3; ++i) {
    if (std::abs(d[i]) < 1e-12) {
      if (o[i] < lo[i] || o[i] > hi[i]) return best;
      continue;
    }
    double a = (lo[i] - o[i]) / d[i], b = (hi[i] - o[i]) / d[i];
    if (a > b) std::swap(a, b);
    t0 = std::max(t0, a);
    t1 = std::min(t1, b);
    if (t0 > t1) return best;
  }
  return std::min(best, t0);
}

struct TimedCommand {
  double t_s;
  Vec3 v_body;
  double yaw_rate;
  bool motors_off;
};

}  // namespace

// ------------------------------------------------------------------------- params ---------

bool RoadParams::IsValid(std::string* why) const {
  if (!Pos(width_m)) return Fail(why, "RoadParams.width_m must be > 0");
  if (!(std::isfinite(curvature_1_m) && std::abs(curvature_1_m) <= 0.02))
    return Fail(why, "RoadParams.curvature_1_m must be in [-0.02, 0.02]");
  return true;
}

bool TruckParams::IsValid(std::string* why) const {
  if (!(Pos(speed_kmh) && speed_kmh <= 100))
    return Fail(why, "TruckParams.speed_kmh must be in (0, 100]");
  if (!(NonNeg(speed_bias) && speed_bias < 0.5))
    return Fail(why, "TruckParams.speed_bias must be in [0, 0.5)");
  if (!(NonNeg(speed_variation) && speed_variation < 0.5))
    return Fail(why, "TruckParams.speed_variation must be in [0, 0.5)");
  if (!Pos(speed_variation_tau_s))
    return Fail(why, "TruckParams.speed_variation_tau_s must be > 0");
  if (!Pos(width_m)) return Fail(why, "TruckParams.width_m must be > 0");
  if (!Pos(height_m)) return Fail(why, "TruckParams.height_m must be > 0");
  if (!Pos(length_m)) return Fail(why, "TruckParams.length_m must be > 0");
  if (!(Pos(deck_from_front_m) && deck_from_front_m < length_m))
    return Fail(why, "TruckParams.deck_from_front_m must be in (0, length_m)");
  if (!NonNeg(lateral_offset_max_m))
    return Fail(why, "TruckParams.lateral_offset_max_m must be >= 0");
  if (!Pos(lead_time_s)) return Fail(why, "TruckParams.lead_time_s must be > 0");
  if (!(NonNeg(lead_time_jitter_s) && lead_time_jitter_s < lead_time_s))
    return Fail(why, "TruckParams.lead_time_jitter_s must be in [0, lead_time_s)");
  return true;
}

bool UavParams::IsValid(std::string* why) const {
  if (!Pos(tau_xy_s) || !Pos(tau_z_s) || !Pos(tau_yaw_s))
    return Fail(why, "UavParams.tau_xy_s, tau_z_s and tau_yaw_s must be > 0");
  if (!Pos(max_accel_m_s2)) return Fail(why, "UavParams.max_accel_m_s2 must be > 0");
  if (!NonNeg(command_latency_s)) return Fail(why, "UavParams.command_latency_s must be >= 0");
  if (!NonNeg(command_latency_jitter_s))
    return Fail(why, "UavParams.command_latency_jitter_s must be >= 0");
  std::string w;
  if (!limits.IsValid(&w)) return Fail(why, "UavParams." + w);
  if (!Pos(hover_altitude_m)) return Fail(why, "UavParams.hover_altitude_m must be > 0");
  if (!(NonNeg(hover_altitude_jitter_m) && hover_altitude_jitter_m < hover_altitude_m))
    return Fail(why, "UavParams.hover_altitude_jitter_m must be in [0, hover_altitude_m)");
  if (!NonNeg(hover_lateral_max_m)) return Fail(why, "UavParams.hover_lateral_max_m must be >= 0");
  if (!NonNeg(yaw_offset_max_rad)) return Fail(why, "UavParams.yaw_offset_max_rad must be >= 0");
  if (!Pos(legs_below_body_m)) return Fail(why, "UavParams.legs_below_body_m must be > 0");
  if (!NonNeg(odom_pos_noise_m) || !NonNeg(odom_pos_walk_m_sqrt_s) || !NonNeg(odom_yaw_noise_rad) ||
      !NonNeg(odom_yaw_bias_max_rad))
    return Fail(why, "UavParams.odom_* noise levels must be >= 0");
  return true;
}

bool GimbalSimParams::IsValid(std::string* why) const {
  if (!Pos(max_rate_rad_s)) return Fail(why, "GimbalSimParams.max_rate_rad_s must be > 0");
  if (!(std::isfinite(hover_pitch_rad) && hover_pitch_rad >= -M_PI / 2 && hover_pitch_rad <= 0.5))
    return Fail(why, "GimbalSimParams.hover_pitch_rad must be in [-pi/2, 0.5]");
  if (!NonNeg(encoder_noise_rad))
    return Fail(why, "GimbalSimParams.encoder_noise_rad must be >= 0");
  for (double v : t_body_cam_m)
    if (!std::isfinite(v)) return Fail(why, "GimbalSimParams.t_body_cam_m must be finite");
  return true;
}

bool LaserSimParams::IsValid(std::string* why) const {
  if (!(Pos(rate_hz) && rate_hz <= 1000))
    return Fail(why, "LaserSimParams.rate_hz must be in (0, 1000]");
  if (!(NonNeg(side_angle_rad) && side_angle_rad < 1.4))
    return Fail(why, "LaserSimParams.side_angle_rad must be in [0, 1.4)");
  if (!NonNeg(noise_m)) return Fail(why, "LaserSimParams.noise_m must be >= 0");
  if (!(NonNeg(dropout_probability) && dropout_probability < 1))
    return Fail(why, "LaserSimParams.dropout_probability must be in [0, 1)");
  if (!Pos(max_range_m)) return Fail(why, "LaserSimParams.max_range_m must be > 0");
  return true;
}

bool CameraSimParams::IsValid(std::string* why) const {
  std::string w;
  if (!K.IsValid(&w)) return Fail(why, "CameraSimParams.K: " + w);
  if (!(Pos(fps) && fps <= 240)) return Fail(why, "CameraSimParams.fps must be in (0, 240]");
  if (!NonNeg(exposure_s) || exposure_s > 0.1)
    return Fail(why, "CameraSimParams.exposure_s must be in [0, 0.1]");
  if (!(NonNeg(noise_sigma_min) && NonNeg(noise_sigma_max) && noise_sigma_min <= noise_sigma_max))
    return Fail(why, "CameraSimParams.noise_sigma_min must be in [0, noise_sigma_max]");
  if (!(Pos(illumination_min) && Pos(illumination_max) && illumination_min <= illumination_max))
    return Fail(why, "CameraSimParams.illumination_min must be in (0, illumination_max]");
  if (!(NonNeg(illumination_drift) && illumination_drift <= 0.5))
    return Fail(why, "CameraSimParams.illumination_drift must be in [0, 0.5]");
  if (!(NonNeg(glare_probability) && glare_probability <= 1))
    return Fail(why, "CameraSimParams.glare_probability must be in [0, 1]");
  if (!NonNeg(glare_max_level)) return Fail(why, "CameraSimParams.glare_max_level must be >= 0");
  if (jpeg_quality < 0 || jpeg_quality > 100)
    return Fail(why, "CameraSimParams.jpeg_quality must be in [0, 100]");
  if (deck_supersample < 1 || deck_supersample > 8)
    return Fail(why, "CameraSimParams.deck_supersample must be in [1, 8]");
  return true;
}

bool PipelineParams::IsValid(std::string* why) const {
  std::string w;
  if (use_tracker && !tracker.IsValid(&w)) return Fail(why, "PipelineParams.tracker: " + w);
  if (!use_tracker && !tracker.detector.IsValid(&w))
    return Fail(why, "PipelineParams.tracker.detector: " + w);
  if (!gimbal.IsValid(&w)) return Fail(why, "PipelineParams.gimbal: " + w);
  if (!mission.IsValid(&w)) return Fail(why, "PipelineParams.mission: " + w);
  if (!lasers.IsValid(&w)) return Fail(why, "PipelineParams.lasers: " + w);
  if (!(NonNeg(processing_delay_s) && processing_delay_s < 1))
    return Fail(why, "PipelineParams.processing_delay_s must be in [0, 1)");
  if (!NonNeg(processing_delay_jitter_s))
    return Fail(why, "PipelineParams.processing_delay_jitter_s must be >= 0");
  return true;
}

ScenarioParams ScenarioParams::Default() {
  ScenarioParams p;
  IbvsParams& ib = p.pipeline.ibvs;
  ib.lambda = 7.0;
  ib.control_yaw = false;
  ib.landing_gimbal.pitch_rad = -80.0 * M_PI / 180.0;
  // Descend no faster than this under IBVS: a UAV trailing a fast truck otherwise dives
  // along the line of sight and loses the deck at a grazing angle.
  ib.limits.max_vertical_m_s = 0.8;
  // The pitch law may raise the camera to 20 deg below the horizon, not to grazing views.
  p.pipeline.gimbal.max_pitch_rad = -0.35;
  MissionParams& m = p.pipeline.mission;
  m.laser_trigger = true;  // the cab trips the lasers first, 2.2 m ahead of the deck
  m.deck_ahead_at_trigger_m = -p.truck.deck_from_front_m;
  m.sensing_delay_s = 0.05;
  m.command_delay_s = 0.1;
  m.accel_m_s2 = 3.0;
  m.catch_up_extra_speed_m_s = 2.5;
  m.blind_height_m = 1.2;
  m.blind_periods = 10;
  m.touchdown_height_m = 0.8;
  m.touchdown_descent_m_s = 2.0;
  m.contact_height_m = p.uav.legs_below_body_m + 0.03;
  return p;
}

ScenarioParams ScenarioParams::ForSpeed(double speed_kmh) {
  ScenarioParams p = Default();
  p.truck.speed_kmh = speed_kmh;
  if (speed_kmh < 10.0) {
    // Slow truck: trigger on the deck seen below. On the cab-triggered lasers the catch-up
    // starts while the deck is still 2.2 m behind and the UAV flies away from it.
    p.pipeline.mission.laser_trigger = false;
    p.pipeline.mission.deck_ahead_at_trigger_m = 0.0;
  }
  return p;
}

bool ScenarioParams::IsValid(std::string* why) const {
  if (!road.IsValid(why) || !truck.IsValid(why) || !uav.IsValid(why) || !gimbal.IsValid(why) ||
      !lasers.IsValid(why) || !camera.IsValid(why) || !pipeline.IsValid(why))
    return false;
  std::string w;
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
  }
  return "?";
}

// --------------------------------------------------------------------------- run -----------

RunResult RunTruckPass(const ScenarioParams& P, std::uint64_t seed, const RunObserver* obs) {
  std::string why;
  DECK_ENSURE(P.IsValid(&why), "RunTruckPass: invalid ScenarioParams (check IsValid)");
  RunResult res;
  res.seed = seed;
  Rng scen(Mix(seed, 1));   // scenario draws
  Rng noise(Mix(seed, 2));  // sensor noise streams
  const bool rnd = P.randomize;
  auto U = [&](double lo, double hi) { return rnd ? scen.Uniform(lo, hi) : 0.5 * (lo + hi); };
  auto Sym = [&](double a) { return rnd ? scen.Uniform(-a, a) : 0.0; };

  // --- scenario draws (fixed order) ---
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

  // --- models ---
  const Road road{P.road.curvature_1_m};
  const double L = P.truck.length_m, W = P.truck.width_m, H = P.truck.height_m;
  const double deck_x = 0.5 * L - P.truck.deck_from_front_m;  // deck centre in truck frame
  const double half_side = 0.5 * P.deck.square_side_m;
  internal::SceneConfig sc;
  sc.K = P.camera.K;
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
  internal::SceneRenderer renderer(sc, Mix(seed, 3));

  // --- pipeline under test ---
  const PipelineParams& PP = P.pipeline;
  std::unique_ptr<DeckTracker> tracker;
  std::unique_ptr<DeckDetector> detector;
  if (PP.use_tracker) {
    tracker = std::make_unique<DeckTracker>(PP.tracker);
  } else {
    detector = std::make_unique<DeckDetector>(PP.tracker.detector);
  }
  IbvsParams ibp = PP.ibvs;
  ibp.deck_radius_m = P.deck.ring_outer_radius_m;
  ibp.t_body_cam_m = P.gimbal.t_body_cam_m;
  std::unique_ptr<Ibvs> ibvs = Ibvs::Create(ibp, P.camera.K, &why);
  DECK_ENSURE(ibvs != nullptr, "RunTruckPass: IBVS rejected the params");
  GimbalController gimbal(PP.gimbal, P.camera.K);
  gimbal.SetDesiredCenterPx(ibvs->DesiredEllipse().cx, ibvs->DesiredEllipse().cy);
  Mission mission(PP.mission);
  PassingVehicleDetector laser_det(PP.lasers);

  // --- state ---
  const double dt = P.physics_dt_s;
  double truck_s = -v_nom * lead;  // arc length of the truck's front
  double truck_v = v_nom * (1.0 + speed_bias);
  double ou = 0.0;
  Vec3 p{0.0, hover_lat, -hover_alt}, v{0.0, 0.0, 0.0};
  double yaw = yaw0, yaw_rate = 0.0;
  double pitch = P.gimbal.hover_pitch_rad, pitch_sp = pitch, pitch_rate = 0.0;
  Vec3 odom_bias{0.0, 0.0, 0.0};
  std::deque<TimedCommand> cmd_queue;
  std::deque<std::pair<double, double>> gimbal_queue;
  TimedCommand cmd{0.0, {0.0, 0.0, 0.0}, 0.0, false};
  std::array<double, 3> laser_last{std::nan(""), std::nan(""), std::nan("")};
  const int steps_per_frame = std::max(1, static_cast<int>(std::lround(1.0 / (P.camera.fps * dt))));
  const int steps_per_laser =
      std::max(1, static_cast<int>(std::lround(1.0 / (P.lasers.rate_hz * dt))));
  const double frame_dt = steps_per_frame * dt;
  double busy_until = -1.0, last_frame_t = -1.0;
  double speed_sum = 0.0, pipeline_ms_sum = 0.0;
  long steps_done = 0;
  double prev_legs_z = p[2] + P.uav.legs_below_body_m;
  double t_done = -1.0;
  cv::Mat frame;
  const long max_steps = static_cast<long>(std::ceil(P.max_time_s / dt));

  auto truck_pose = [&](double s_front) {
    const double s_c = s_front - 0.5 * L;
    const double psi = road.Heading(s_c);
    const Vec3 c = road.Point(s_c);
    Pose3 T;
    T.R = Rz(psi);
    T.t = {c[0] - std::sin(psi) * lane, c[1] + std::cos(psi) * lane, -H};
    return T;
  };
  auto camera_pose = [&](const Vec3& pos, double yaw_rad, double pitch_rad) {
    Pose3 T_w_body;
    T_w_body.R = Rz(yaw_rad);
    T_w_body.t = pos;
    return Compose(T_w_body,
                   BodyFromCamera(GimbalAngles{0.0, pitch_rad, 0.0}, P.gimbal.t_body_cam_m));
  };
  auto project = [&](const Pose3& T_w_cam, const Vec3& p_w, double* u, double* vv) {
    const Vec3 c = MulT(T_w_cam.R, Sub(p_w, T_w_cam.t));
    if (c[2] < 0.05) return false;
    *u = P.camera.K.fx * c[0] / c[2] + P.camera.K.cx;
    *vv = P.camera.K.fy * c[1] / c[2] + P.camera.K.cy;
    return true;
  };

  for (long step = 0; step <= max_steps; ++step) {
    const double t = step * dt;
    const Pose3 T_w_truck = truck_pose(truck_s);
    const Vec3 deck_w = Add(Mul(T_w_truck.R, {deck_x, 0.0, 0.0}), T_w_truck.t);
    const double psi_truck = road.Heading(truck_s - 0.5 * L);
    const Vec3 v_truck{truck_v * std::cos(psi_truck), truck_v * std::sin(psi_truck), 0.0};

    // ---- lasers ----
    if (step % steps_per_laser == 0) {
      LaserReading r;
      r.t_s = t;
      const double sa = std::sin(P.lasers.side_angle_rad), ca = std::cos(P.lasers.side_angle_rad);
      const std::array<Vec3, 3> dirs_b{{{0.0, -sa, ca}, {0.0, 0.0, 1.0}, {0.0, sa, ca}}};
      for (int i = 0; i < kNumLasers; ++i) {
        const Vec3 d_w = Mul(Rz(yaw), dirs_b[i]);
        double range = CastRay(p, d_w, T_w_truck, L, W, H);
        range += P.lasers.noise_m * noise.Normal();
        if (!(range <= P.lasers.max_range_m) || noise.Chance(P.lasers.dropout_probability))
          range = std::nan("");
        r.range_m[i] = range;
      }
      laser_last = r.range_m;
      laser_det.Update(r);
    }

    // ---- camera frame + pipeline ----
    if (step % steps_per_frame == 0 && t_done < 0.0) {
      if (t < busy_until - 1e-9) {
        ++res.frames_skipped;
      } else {
        const Pose3 T_w_cam = camera_pose(p, yaw, pitch);
        internal::SceneState ss;
        ss.T_w_cam = T_w_cam;
        ss.T_w_truck = T_w_truck;
        ss.uav_w = p;
        ss.uav_yaw_rad = yaw;
        ss.illumination = illum * (1.0 + P.camera.illumination_drift *
                                             std::sin(2.0 * M_PI * t / 7.0 + illum_phase));
        ss.glare_level = glare_level;
        ss.noise_sigma = noise_sigma;
        // Image motion of the deck centre (or of a ground point ahead) during the exposure.
        if (P.camera.exposure_s > 0.0) {
          const double e = P.camera.exposure_s;
          const Pose3 T_prev =
              camera_pose(Sub(p, Scale(v, e)), yaw - yaw_rate * e, pitch - pitch_rate * e);
          Vec3 q = deck_w, q_prev = Sub(deck_w, Scale(v_truck, e));
          double u1 = 0, v1 = 0, u0 = 0, v0 = 0;
          if (!project(T_w_cam, q, &u1, &v1)) {
            q = Add(T_w_cam.t, Mul(T_w_cam.R, {0.0, 0.0, 5.0}));
            q_prev = q;
            project(T_w_cam, q, &u1, &v1);
          }
          if (project(T_prev, q_prev, &u0, &v0)) ss.blur_px = {u1 - u0, v1 - v0};
        }
        renderer.Render(ss, &frame);
        ++res.frames;

        // Scoring only: is the ring mostly in view?
        bool visible = false;
        {
          double u, vv;
          const Vec3 c = MulT(T_w_cam.R, Sub(deck_w, T_w_cam.t));
          visible = project(T_w_cam, deck_w, &u, &vv) && u >= 0 && vv >= 0 &&
                    u < P.camera.K.width && vv < P.camera.K.height &&
                    P.camera.K.fy * P.deck.ring_outer_radius_m / c[2] < 0.6 * P.camera.K.height;
          if (visible) ++res.frames_deck_visible;
        }

        const auto w0 = std::chrono::steady_clock::now();
        const ImageView view(frame.data, frame.cols, frame.rows,
                             static_cast<std::ptrdiff_t>(frame.step));
        TrackedDeck td;
        if (tracker) {
          td = tracker->Track(view, t);
        } else {
          td.detection = detector->Detect(view);
          td.status = td.detection.found ? TrackStatus::kDetected : TrackStatus::kLost;
          td.ellipse = td.detection.ellipse;
        }
        const bool detected = td.status == TrackStatus::kDetected;
        const bool have =
            detected || (PP.servo_on_prediction && td.status == TrackStatus::kPredicted);
        if (detected) {
          if (visible) ++res.frames_detected;
          if (res.t_first_detection_s < 0) res.t_first_detection_s = t;
        }
        // Onboard estimates.
        const double pitch_meas = pitch + P.gimbal.encoder_noise_rad * noise.Normal();
        const double yaw_odom = yaw + yaw_bias + P.uav.odom_yaw_noise_rad * noise.Normal();
        Vec3 p_odom = Add(p, odom_bias);
        for (double& x : p_odom) x += P.uav.odom_pos_noise_m * noise.Normal();
        const double psi_road = road.Heading(road.ArcLength(p_odom[0], p_odom[1]));
        const Vec3 v_known_w{v_nom * std::cos(psi_road), v_nom * std::sin(psi_road), 0.0};
        const Vec3 v_ff_body = MulT(Rz(yaw_odom), v_known_w);
        ServoCommand sc_cmd;
        sc_cmd.status = ServoStatus::kInvalidEllipse;
        GimbalCommand gc;
        if (have) {
          IbvsInput in;
          in.deck_px = td.ellipse;
          in.gimbal = GimbalAngles{0.0, pitch_meas, 0.0};
          in.v_ff_body_m_s = v_ff_body;
          in.yaw_rate_ff_rad_s = P.road.curvature_1_m * v_nom;
          sc_cmd = ibvs->Compute(in);
          const double gdt = last_frame_t >= 0 ? t - last_frame_t : frame_dt;
          gc = gimbal.Compute(td.ellipse, pitch_meas, gdt);
        }
        const double measured_ms =
            std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - w0)
                .count();
        pipeline_ms_sum += measured_ms;
        double delay = PP.use_measured_delay
                           ? 1e-3 * measured_ms
                           : delay_base + noise.Uniform(0.0, PP.processing_delay_jitter_s);
        const double t_out = t + delay;
        MissionInput mi;
        mi.t_s = t_out;
        mi.laser_triggered = laser_det.last().triggered;
        mi.nadir_range_m = laser_last[kNadirLaser];
        mi.altitude_m = -p_odom[2];
        mi.deck_detected = detected;
        mi.servo_ok = have && sc_cmd.ok();
        mi.servo_v_body_m_s = sc_cmd.cmd.v_body_m_s;
        mi.servo_yaw_rate_rad_s = sc_cmd.cmd.yaw_rate_rad_s;
        mi.servo_error_norm = sc_cmd.error_norm;
        mi.v_vehicle_body_m_s = v_ff_body;
        mi.v_uav_body_m_s = MulT(Rz(yaw_odom), v);  // odometry velocity (no noise modelled)
        const MissionOutput mo = mission.Step(mi);
        if (mo.trigger != TriggerSource::kNone && res.t_trigger_s < 0) {
          res.t_trigger_s = mo.t_trigger_s;
          res.trigger = mo.trigger;
        }
        cmd_queue.push_back({t_out + latency, mo.v_body_m_s, mo.yaw_rate_rad_s, mo.motors_off});
        const bool servo_phase = mo.state == MissionState::kServo ||
                                 mo.state == MissionState::kBlind ||
                                 mo.state == MissionState::kTouchdown;
        // Over the vehicle: the nadir laser sees a surface well above the ground.
        const bool over_truck = std::isfinite(laser_last[kNadirLaser]) &&
                                laser_last[kNadirLaser] < -p_odom[2] - PP.gimbal_fix_above_ground_m;
        if (PP.gimbal_mode == GimbalMode::kFixedInServo && servo_phase && over_truck) {
          gimbal_queue.emplace_back(t_out, ibp.landing_gimbal.pitch_rad);
        } else if (gc.ok) {
          gimbal_queue.emplace_back(t_out, gc.pitch_setpoint_rad);
        } else if (td.status == TrackStatus::kLost && !servo_phase) {
          gimbal_queue.emplace_back(t_out, P.gimbal.hover_pitch_rad);  // back to searching
        }
        busy_until = t_out;
        last_frame_t = t;
        if (obs && obs->on_frame) {
          FrameRecord fr;
          fr.t_s = t;
          fr.image = &frame;
          fr.track = td;
          fr.servo_ok = mi.servo_ok;
          fr.mission = mo;
          fr.gimbal_pitch_rad = pitch;
          fr.height_above_deck_m = deck_w[2] - p[2];
          fr.uav_in_deck_m = MulT(T_w_truck.R, Sub(p, deck_w));
          fr.v_rel_w_m_s = Sub(v, v_truck);
          fr.servo = sc_cmd;
          obs->on_frame(fr);
        }
        if (mo.state == MissionState::kAbort) {
          res.outcome = Outcome::kAborted;
          res.abort_reason = mo.abort_reason;
          res.detail = ToString(mo.abort_reason);
          res.final_state = mo.state;
          res.t_end_s = t_out;
          break;
        }
        if (mo.state == MissionState::kDone && t_done < 0) t_done = t_out;
        res.final_state = mo.state;
      }
    }
    if (obs && obs->on_sample && step % std::max(1, obs->sample_every) == 0) {
      obs->on_sample(TraceSample{t, p, deck_w, mission.state()});
    }

    // ---- actuators: queued commands, gimbal slew, UAV dynamics ----
    while (!cmd_queue.empty() && cmd_queue.front().t_s <= t + 1e-12) {
      cmd = cmd_queue.front();
      cmd_queue.pop_front();
    }
    while (!gimbal_queue.empty() && gimbal_queue.front().first <= t + 1e-12) {
      pitch_sp = gimbal_queue.front().second;
      gimbal_queue.pop_front();
    }
    {
      const double step_max = P.gimbal.max_rate_rad_s * dt;
      const double dp = std::clamp(pitch_sp - pitch, -step_max, step_max);
      pitch += dp;
      pitch_rate = dp / dt;
    }
    if (cmd.motors_off) {
      v[2] += kGravity * dt;
      yaw_rate = 0.0;
    } else {
      BodyVelocity bv;
      bv.v_body_m_s = cmd.v_body;
      bv.yaw_rate_rad_s = cmd.yaw_rate;
      Saturate(P.uav.limits, &bv);
      const Vec3 vc = Mul(Rz(yaw), bv.v_body_m_s);
      double ax = (vc[0] - v[0]) / P.uav.tau_xy_s, ay = (vc[1] - v[1]) / P.uav.tau_xy_s;
      const double an = std::hypot(ax, ay);
      if (an > P.uav.max_accel_m_s2) {
        ax *= P.uav.max_accel_m_s2 / an;
        ay *= P.uav.max_accel_m_s2 / an;
      }
      v[0] += ax * dt;
      v[1] += ay * dt;
      v[2] += (vc[2] - v[2]) / P.uav.tau_z_s * dt;
      yaw_rate += (bv.yaw_rate_rad_s - yaw_rate) / P.uav.tau_yaw_s * dt;
    }
    p = Add(p, Scale(v, dt));
    yaw += yaw_rate * dt;
    const double walk = P.uav.odom_pos_walk_m_sqrt_s * std::sqrt(dt);
    for (double& b : odom_bias) b += walk * noise.Normal();
    // Truck: human-driver speed (OU process around the biased nominal speed).
    ou += -ou / P.truck.speed_variation_tau_s * dt +
          (rnd ? P.truck.speed_variation * std::sqrt(2.0 * dt / P.truck.speed_variation_tau_s) *
                     scen.Normal()
               : 0.0);
    truck_v = std::max(0.0, v_nom * (1.0 + speed_bias + ou));
    truck_s += truck_v * dt;
    speed_sum += truck_v;
    ++steps_done;

    // ---- contact ----
    const Pose3 T2 = truck_pose(truck_s);
    const Vec3 q = MulT(T2.R, Sub(p, T2.t));
    const bool inside = std::abs(q[0]) <= 0.5 * L && std::abs(q[1]) <= 0.5 * W;
    const double legs_z = p[2] + P.uav.legs_below_body_m;
    const double surface = inside ? -H : 0.0;
    if (legs_z >= surface) {
      res.t_end_s = t + dt;
      const Vec3 dq{q[0] - deck_x, q[1], 0.0};
      res.touchdown_dx_m = dq[0];
      res.touchdown_dy_m = dq[1];
      res.touchdown_error_m = std::hypot(dq[0], dq[1]);
      const double psi2 = road.Heading(truck_s - 0.5 * L);
      res.v_rel_horizontal_m_s =
          std::hypot(v[0] - truck_v * std::cos(psi2), v[1] - truck_v * std::sin(psi2));
      res.v_rel_vertical_m_s = v[2];
      if (inside && prev_legs_z < -H) {
        if (std::abs(dq[0]) <= half_side && std::abs(dq[1]) <= half_side) {
          res.outcome = Outcome::kLanded;
          res.detail = "deck";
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
  }
  if (res.outcome == Outcome::kTimeout) {
    res.detail = "no contact";
    res.t_end_s = steps_done * dt;
  }
  res.truck_speed_mean_m_s = steps_done > 0 ? speed_sum / steps_done : v_nom;
  res.detection_rate = res.frames_deck_visible > 0
                           ? static_cast<double>(res.frames_detected) / res.frames_deck_visible
                           : 0.0;
  res.mean_pipeline_ms = res.frames > 0 ? pipeline_ms_sum / res.frames : 0.0;
  return res;
}

}  // namespace deck::sim
