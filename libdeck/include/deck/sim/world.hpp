/// \file
/// \brief The simulator's world: the road, the truck carrying the deck (human-driver speed,
/// braking, accelerating and lane-change events) and the wind (mean + Dryden turbulence per
/// MIL-F-8785C / MIL-HDBK-1797 + discrete gusts).
///
/// World frame `w` ("road frame"): origin on the road centreline under the UAV's hover point,
/// x along the truck's direction of travel there, y to the right, z down, metres.
/// Nothing here draws random numbers: the loop draws them from the run's seed and passes
/// them in (each effect has its own stream, so switching one off changes no other).
///
/// \code
///   deck::sim::DrydenScales s = deck::sim::LowAltitudeDryden(4.0, deck::sim::kW20ModerateMps);
///   deck::sim::DrydenFilter f;
///   std::array<double, deck::sim::DrydenFilter::kNormalsPerStep> n = ...;  // N(0, 1) draws
///   Eigen::Vector3d gust_uvw = f.Step(s, /*airspeed=*/5.0, /*dt=*/1.0 / 300.0, n);
/// \endcode
#pragma once

#include <array>
#include <cmath>
#include <string>
#include <vector>

#include <Eigen/Core>

namespace deck::sim {

// ---------------------------------------------------------------------------- road -------

/// The road: 3 m wide (paper), straight or a constant-curvature arc.
struct RoadParams {
  double width_m = 3.0;  ///< asphalt width, m, > 0
  /// Curvature of the centreline, 1/m, |k| <= 0.02; 0 = straight, 0.005 = a gentle curve of
  /// 200 m radius (positive turns right). The feed-forward uses the road tangent at the UAV.
  double curvature_1_m = 0.0;
  bool IsValid(std::string* why) const;
};

/// Centreline through the origin, heading +x there, curvature k (right positive).
struct Road {
  double k = 0.0;
  Eigen::Vector3d Point(double s) const;
  double Heading(double s) const { return k * s; }
  /// Arc length of the centreline point nearest to (x, y).
  double ArcLength(double x, double y) const;
};

// --------------------------------------------------------------------------- truck -------

/// Driver events beyond the speed fluctuation: braking and accelerating up to max_accel,
/// and lane changes. Off by default; `--truck-events` switches them on.
struct TruckEventParams {
  bool enabled = false;
  int events_per_run = 2;  ///< events drawn per run, [1, 10]
  /// Start times, uniform in [window_start_s, window_end_s] after the run start, s: the
  /// approach, hand-over and servo of a landing (the front passes at about 1.5 s).
  double window_start_s = 0.5;
  double window_end_s = 9.0;
  /// Kind of each event: braking with this probability, accelerating with
  /// accelerate_probability, else a lane change.
  double brake_probability = 0.4;
  double accelerate_probability = 0.3;
  /// Speed events: |acceleration| uniform in [min_accel, max_accel], m/s^2, (0, 3] by the
  /// issue's bound ...
  double min_accel_m_s2 = 1.0;
  double max_accel_m_s2 = 3.0;
  /// ... to a speed change uniform in [min, max] fraction of the nominal speed ...
  double speed_change_min = 0.15;
  double speed_change_max = 0.4;
  /// ... held for hold_min_s..hold_max_s, s, then back at the same acceleration.
  double hold_min_s = 1.0;
  double hold_max_s = 4.0;
  /// Lane change: lateral shift of this size (one lane of the 3 m road), side random, over
  /// a duration uniform in [min, max] s, with a (1 - cos) profile.
  double lane_change_m = 3.0;
  double lane_change_min_s = 3.0;
  double lane_change_max_s = 5.0;
  bool IsValid(std::string* why) const;
};

/// The truck (Toro-like utility vehicle) with the deck on its rear.
struct TruckParams {
  double speed_kmh = 15.0;  ///< nominal speed, known to the UAV, km/h, (0, 100]
  /// Human driver: per-run mean offset, uniform in +-speed_bias (fraction of the nominal).
  double speed_bias = 0.03;
  /// Human driver: Ornstein-Uhlenbeck speed fluctuation, std-dev as a fraction, >= 0 ...
  double speed_variation = 0.04;
  double speed_variation_tau_s = 2.0;  ///< ... and its correlation time, s, > 0
  double length_m = 3.0;               ///< body length, m, > deck side
  double width_m = 1.5;                ///< body width, m (paper: 1.5)
  double height_m = 1.5;               ///< deck height above the ground, m (paper: 1.5)
  double deck_from_front_m = 2.2;      ///< deck centre behind the front of the body, m
  double lateral_offset_max_m = 0.25;  ///< lane offset of the truck, uniform +-, m, >= 0
  /// The truck's front passes under the hover point this long after the start, s, > 0 ...
  double lead_time_s = 1.5;
  double lead_time_jitter_s = 0.3;  ///< ... +- this (uniform), s, >= 0
  TruckEventParams events;
  bool IsValid(std::string* why) const;
};

enum class TruckEventKind { kBrake, kAccelerate, kLaneChange };
const char* ToString(TruckEventKind k);

/// One drawn event.
struct TruckEvent {
  TruckEventKind kind = TruckEventKind::kBrake;
  double t_start_s = 0.0;
  double accel_m_s2 = 0.0;        ///< speed events: |acceleration|, m/s^2
  double speed_change_m_s = 0.0;  ///< speed events: signed change at the hold, m/s
  double hold_s = 0.0;            ///< speed events: time at the changed speed, s
  double lateral_m = 0.0;         ///< lane change: signed shift (right +), m
  double duration_s = 0.0;        ///< lane change: duration, s
  /// Speed offset (m/s) of a speed event at time t.
  double SpeedOffset(double t_s) const;
  /// Lateral offset (m) and its rate (m/s) of a lane change at time t.
  void Lateral(double t_s, double* offset_m, double* rate_m_s) const;
};

/// Draws a run's events from uniform [0, 1) numbers `u` (called in order). Collapses to the
/// ranges' middles when `randomize` is false.
template <class Uniform01>
std::vector<TruckEvent> DrawTruckEvents(const TruckParams& p, Uniform01&& u, bool randomize);

/// The truck's state along the road (the loop steps it; truth only, never seen onboard).
class Truck {
 public:
  /// `speed_bias` and `lane_m` are the run's draws; the front starts at arc length s0_m.
  Truck(const TruckParams& p, const Road& road, double speed_bias, double lane_m, double s0_m,
        std::vector<TruckEvent> events);
  /// Advances by dt with one N(0, 1) draw for the driver's fluctuation (0 to switch it off).
  void Step(double t_s, double dt_s, double normal);
  double speed_m_s() const { return v_; }
  double nominal_speed_m_s() const { return v_nom_; }
  double s_front_m() const { return s_; }
  /// T_w_truck: origin at the roof centre, x forward, y right, z down.
  void Pose(Eigen::Matrix3d* R_w_truck, Eigen::Vector3d* t_w_truck) const;
  Eigen::Vector3d Velocity() const;  ///< world, m/s
  double Heading() const;            ///< road heading + lane-change heading, rad
  const std::vector<TruckEvent>& events() const { return events_; }

 private:
  TruckParams p_;
  Road road_;
  double v_nom_, bias_, lane_, s_, v_, ou_ = 0.0, t_ = 0.0;
  double lat_ = 0.0, lat_rate_ = 0.0;  // lane-change offset and rate
  std::vector<TruckEvent> events_;
};

// ---------------------------------------------------------------------------- wind -------

enum class Turbulence { kOff, kLight, kModerate, kSevere };
const char* ToString(Turbulence t);
/// MIL-F-8785C / MIL-HDBK-1797 low-altitude intensities: the wind speed at 20 ft (6.1 m)
/// for light, moderate and severe turbulence, 15, 30 and 45 knots.
constexpr double kW20LightMps = 15.0 * 0.514444;
constexpr double kW20ModerateMps = 30.0 * 0.514444;
constexpr double kW20SevereMps = 45.0 * 0.514444;
double W20Of(Turbulence t);

struct WindParams {
  /// Mean wind speed, m/s, [0, 20]; the speed of each run is uniform in
  /// mean * [1 - speed_spread, 1 + speed_spread].
  double mean_m_s = 0.0;
  double speed_spread = 0.2;  ///< [0, 1]
  /// Direction the wind comes FROM, relative to the road's +x (0: a headwind for the
  /// truck, 90: from the right), deg, drawn uniform in direction_deg +- direction_spread_deg.
  double direction_deg = 0.0;
  double direction_spread_deg = 180.0;  ///< [0, 180]; 180: any direction
  Turbulence turbulence = Turbulence::kOff;
  /// Height floor for the low-altitude formulas, m (MIL-HDBK-1797 gives them from 10 ft).
  double min_altitude_m = 3.048;
  /// Airspeed floor through the frozen turbulence field, m/s, > 0 (a hovering UAV in calm
  /// air still sees turbulence evolve).
  double min_airspeed_m_s = 1.0;
  /// Discrete "1 - cos" gusts (MIL-F-8785C shape, rise and fall), at Poisson times.
  bool gusts = false;
  double gust_rate_per_s = 0.1;    ///< mean number per second, (0, 10]
  double gust_max_m_s = 3.0;       ///< amplitude uniform in [gust_max / 3, gust_max], m/s
  double gust_min_length_s = 1.0;  ///< rise-and-fall time uniform in [min, max], s
  double gust_max_length_s = 3.0;
  bool IsValid(std::string* why) const;
  bool Any() const { return mean_m_s > 0.0 || turbulence != Turbulence::kOff || gusts; }
};

/// Dryden intensities (m/s) and scale lengths (m) in the wind axes (u along the mean wind,
/// v across it, w vertical).
struct DrydenScales {
  double sigma_u_m_s = 0.0, sigma_v_m_s = 0.0, sigma_w_m_s = 0.0;
  double L_u_m = 1.0, L_v_m = 1.0, L_w_m = 1.0;
};

/// MIL-F-8785C low-altitude model (h < 1000 ft, h in ft): L_w = h,
/// L_u = L_v = h / (0.177 + 0.000823 h)^1.2, sigma_w = 0.1 W20,
/// sigma_u = sigma_v = sigma_w / (0.177 + 0.000823 h)^0.4. `altitude_m` is floored by the
/// caller (WindParams::min_altitude_m).
DrydenScales LowAltitudeDryden(double altitude_m, double w20_m_s);

/// Dryden turbulence as filtered white noise, exactly discretised: u by
/// sigma_u sqrt(2 L_u / (pi V)) / (1 + (L_u/V) s); v and w by the MIL-F-8785C form
/// sigma sqrt(L / (pi V)) (1 + sqrt(3) (L/V) s) / (1 + (L/V) s)^2 (MIL-HDBK-1797 writes the
/// same spectrum with 2 L_v = L_u). The spectra in space: Phi_u = sigma^2 (2 L / pi) /
/// (1 + (L Omega)^2), Phi_v = sigma^2 (L / pi) (1 + 3 (L Omega)^2) / (1 + (L Omega)^2)^2.
class DrydenFilter {
 public:
  static constexpr int kNormalsPerStep = 5;
  /// Advances by dt at airspeed V (> 0) and returns (u, v, w), m/s. `normal` are N(0, 1).
  Eigen::Vector3d Step(const DrydenScales& s, double airspeed_m_s, double dt_s,
                       const std::array<double, kNormalsPerStep>& normal);
  void Reset() { x_u_ = 0.0, x_v_.setZero(), x_w_.setZero(), started_ = false; }

 private:
  double x_u_ = 0.0;
  Eigen::Vector2d x_v_ = Eigen::Vector2d::Zero(), x_w_ = Eigen::Vector2d::Zero();
  bool started_ = false;
};

/// One discrete gust.
struct Gust {
  double t_start_s = 0.0, length_s = 1.0;
  Eigen::Vector3d peak_w_m_s = Eigen::Vector3d::Zero();  ///< air velocity at the peak
  Eigen::Vector3d At(double t_s) const;
};

/// A run's mean wind and gusts, drawn from uniform [0, 1) numbers `u`.
struct WindDraw {
  Eigen::Vector3d mean_w_m_s = Eigen::Vector3d::Zero();  ///< air velocity (blowing TO)
  double speed_m_s = 0.0, from_deg = 0.0;
  std::vector<Gust> gusts;
};
template <class Uniform01>
WindDraw DrawWind(const WindParams& p, double max_time_s, Uniform01&& u, bool randomize);

// ------------------------------------------------------------------ template bodies ------

template <class Uniform01>
std::vector<TruckEvent> DrawTruckEvents(const TruckParams& p, Uniform01&& u, bool randomize) {
  std::vector<TruckEvent> out;
  const TruckEventParams& e = p.events;
  if (!e.enabled) return out;
  auto U = [&](double lo, double hi) { return randomize ? lo + (hi - lo) * u() : 0.5 * (lo + hi); };
  const double v_nom = p.speed_kmh / 3.6;
  for (int i = 0; i < e.events_per_run; ++i) {
    TruckEvent ev;
    const double k = randomize ? u() : 0.0;
    ev.kind = k < e.brake_probability                              ? TruckEventKind::kBrake
              : k < e.brake_probability + e.accelerate_probability ? TruckEventKind::kAccelerate
                                                                   : TruckEventKind::kLaneChange;
    ev.t_start_s = U(e.window_start_s, e.window_end_s);
    ev.accel_m_s2 = U(e.min_accel_m_s2, e.max_accel_m_s2);
    const double dv = U(e.speed_change_min, e.speed_change_max) * v_nom;
    ev.speed_change_m_s = ev.kind == TruckEventKind::kBrake ? -dv : dv;
    ev.hold_s = U(e.hold_min_s, e.hold_max_s);
    const double side = (randomize ? u() : 0.75) < 0.5 ? -1.0 : 1.0;
    ev.lateral_m = side * e.lane_change_m;
    ev.duration_s = U(e.lane_change_min_s, e.lane_change_max_s);
    if (ev.kind != TruckEventKind::kLaneChange) ev.lateral_m = ev.duration_s = 0.0;
    if (ev.kind == TruckEventKind::kLaneChange)
      ev.accel_m_s2 = ev.speed_change_m_s = ev.hold_s = 0.0;
    out.push_back(ev);
  }
  return out;
}

template <class Uniform01>
WindDraw DrawWind(const WindParams& p, double max_time_s, Uniform01&& u, bool randomize) {
  WindDraw w;
  auto U = [&](double lo, double hi) { return randomize ? lo + (hi - lo) * u() : 0.5 * (lo + hi); };
  constexpr double kDeg = 3.14159265358979323846 / 180.0;
  w.speed_m_s = U(p.mean_m_s * (1.0 - p.speed_spread), p.mean_m_s * (1.0 + p.speed_spread));
  w.from_deg =
      U(p.direction_deg - p.direction_spread_deg, p.direction_deg + p.direction_spread_deg);
  // Blowing from `from_deg` (0 = from +x): the air moves towards -direction.
  const double a = w.from_deg * kDeg;
  w.mean_w_m_s = {-w.speed_m_s * std::cos(a), -w.speed_m_s * std::sin(a), 0.0};
  if (p.gusts) {
    double t = 0.0;
    for (;;) {
      const double r = randomize ? u() : 0.5;
      t += -std::log(1.0 - r) / p.gust_rate_per_s;
      if (t >= max_time_s) break;
      Gust g;
      g.t_start_s = t;
      g.length_s = U(p.gust_min_length_s, p.gust_max_length_s);
      const double amp = U(p.gust_max_m_s / 3.0, p.gust_max_m_s);
      const double dir = U(-180.0, 180.0) * kDeg;
      g.peak_w_m_s = {amp * std::cos(dir), amp * std::sin(dir), 0.0};
      w.gusts.push_back(g);
    }
  }
  return w;
}

}  // namespace deck::sim
