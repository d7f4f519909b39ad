// The world: road geometry, the truck and its driver events, wind and Dryden turbulence.
#include "deck/sim/world.hpp"

#include <algorithm>
#include <cmath>

#include "sim/geometry.hpp"

namespace deck::sim {
namespace {

bool Fail(std::string* why, const std::string& m) {
  if (why) *why = m;
  return false;
}
bool Pos(double x) { return std::isfinite(x) && x > 0; }
bool NonNeg(double x) { return std::isfinite(x) && x >= 0; }
bool In(double x, double lo, double hi) { return std::isfinite(x) && x >= lo && x <= hi; }

// I_k(h) = int_0^h u^k e^{-2u} du, k = 0, 1, 2 (series for small h: no cancellation).
double ExpMoment(int k, double h) {
  if (h < 0.1) {
    double term = 1.0, sum = 0.0;  // (-2)^n / n!
    for (int n = 0; n < 12; ++n) {
      sum += term * std::pow(h, n + k + 1) / (n + k + 1);
      term *= -2.0 / (n + 1);
    }
    return sum;
  }
  const double e = std::exp(-2.0 * h);
  switch (k) {
    case 0:
      return 0.5 * (1.0 - e);
    case 1:
      return 0.25 * (1.0 - e * (1.0 + 2.0 * h));
    default:
      return 0.25 * (1.0 - e * (1.0 + 2.0 * h + 2.0 * h * h));
  }
}

// One step of the normalised second-order Dryden state (stationary covariance
// [[1/2, 1/4], [1/4, 1/4]]), exact for the step h = dt / T.
void StepSecondOrder(double h, double n0, double n1, Eigen::Vector2d* z) {
  const double a = std::exp(-h);
  const Eigen::Vector2d prev = *z;
  (*z)[0] = a * prev[0];
  (*z)[1] = a * (h * prev[0] + prev[1]);
  const double i0 = ExpMoment(0, h), i1 = ExpMoment(1, h), i2 = ExpMoment(2, h);
  const double l11 = std::sqrt(i0), l21 = i1 / l11;
  const double l22 = std::sqrt(std::max(0.0, i2 - l21 * l21));
  (*z)[0] += l11 * n0;
  (*z)[1] += l21 * n0 + l22 * n1;
}

}  // namespace

// ---------------------------------------------------------------------------- road -------

bool RoadParams::IsValid(std::string* why) const {
  if (!Pos(width_m)) return Fail(why, "RoadParams.width_m must be > 0");
  if (!(std::isfinite(curvature_1_m) && std::abs(curvature_1_m) <= 0.02))
    return Fail(why, "RoadParams.curvature_1_m must be in [-0.02, 0.02]");
  return true;
}

Eigen::Vector3d Road::Point(double s) const {
  if (std::abs(k) < 1e-9) return {s, 0.0, 0.0};
  return {std::sin(k * s) / k, (1.0 - std::cos(k * s)) / k, 0.0};
}

double Road::ArcLength(double x, double y) const {
  if (std::abs(k) < 1e-9) return x;
  return std::atan2(k * x, 1.0 - k * y) / k;
}

// --------------------------------------------------------------------------- truck -------

bool TruckEventParams::IsValid(std::string* why) const {
  if (events_per_run < 1 || events_per_run > 10)
    return Fail(why, "TruckEventParams.events_per_run must be in [1, 10]");
  if (!(NonNeg(window_start_s) && std::isfinite(window_end_s) && window_end_s >= window_start_s))
    return Fail(why, "TruckEventParams.window_start_s must be in [0, window_end_s]");
  if (!(In(brake_probability, 0, 1) && In(accelerate_probability, 0, 1) &&
        brake_probability + accelerate_probability <= 1.0))
    return Fail(why,
                "TruckEventParams.brake_probability + accelerate_probability must be in [0, 1]");
  if (!(Pos(min_accel_m_s2) && In(max_accel_m_s2, min_accel_m_s2, 3.0)))
    return Fail(why, "TruckEventParams.min_accel_m_s2 must be in (0, max_accel_m_s2], max <= 3");
  if (!(NonNeg(speed_change_min) && In(speed_change_max, speed_change_min, 0.7)))
    return Fail(why,
                "TruckEventParams.speed_change_min must be in [0, speed_change_max], max <= 0.7");
  if (!(NonNeg(hold_min_s) && std::isfinite(hold_max_s) && hold_max_s >= hold_min_s))
    return Fail(why, "TruckEventParams.hold_min_s must be in [0, hold_max_s]");
  if (!In(lane_change_m, 0.0, 10.0))
    return Fail(why, "TruckEventParams.lane_change_m must be in [0, 10]");
  if (!(Pos(lane_change_min_s) && std::isfinite(lane_change_max_s) &&
        lane_change_max_s >= lane_change_min_s))
    return Fail(why, "TruckEventParams.lane_change_min_s must be in (0, lane_change_max_s]");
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
  if (events.enabled) {
    std::string w;
    if (!events.IsValid(&w)) return Fail(why, "TruckParams.events: " + w.substr(w.find('.') + 1));
  }
  return true;
}

const char* ToString(TruckEventKind k) {
  switch (k) {
    case TruckEventKind::kBrake:
      return "brake";
    case TruckEventKind::kAccelerate:
      return "accelerate";
    case TruckEventKind::kLaneChange:
      return "lane change";
  }
  return "?";
}

double TruckEvent::SpeedOffset(double t) const {
  if (kind == TruckEventKind::kLaneChange || t <= t_start_s || accel_m_s2 <= 0.0) return 0.0;
  const double dv = std::abs(speed_change_m_s), sign = speed_change_m_s < 0 ? -1.0 : 1.0;
  const double ramp = dv / accel_m_s2;
  const double tau = t - t_start_s;
  double off = 0.0;
  if (tau < ramp) {
    off = accel_m_s2 * tau;
  } else if (tau < ramp + hold_s) {
    off = dv;
  } else if (tau < 2.0 * ramp + hold_s) {
    off = dv - accel_m_s2 * (tau - ramp - hold_s);
  }
  return sign * off;
}

void TruckEvent::Lateral(double t, double* offset_m, double* rate_m_s) const {
  *offset_m = 0.0;
  *rate_m_s = 0.0;
  if (kind != TruckEventKind::kLaneChange || t <= t_start_s) return;
  const double tau = t - t_start_s;
  if (tau >= duration_s) {
    *offset_m = lateral_m;
    return;
  }
  const double ph = M_PI * tau / duration_s;
  *offset_m = 0.5 * lateral_m * (1.0 - std::cos(ph));
  *rate_m_s = 0.5 * lateral_m * M_PI / duration_s * std::sin(ph);
}

Truck::Truck(const TruckParams& p, const Road& road, double speed_bias, double lane_m, double s0_m,
             std::vector<TruckEvent> events)
    : p_(p),
      road_(road),
      v_nom_(p.speed_kmh / 3.6),
      bias_(speed_bias),
      lane_(lane_m),
      s_(s0_m),
      v_(v_nom_ * (1.0 + speed_bias)),
      events_(std::move(events)) {}

void Truck::Step(double t, double dt, double normal) {
  // Human-driver speed: OU process around the biased nominal speed (the first simulator's
  // arithmetic, kept bit-identical), plus the events' speed changes.
  ou_ += -ou_ / p_.speed_variation_tau_s * dt +
         p_.speed_variation * std::sqrt(2.0 * dt / p_.speed_variation_tau_s) * normal;
  double v = v_nom_ * (1.0 + bias_ + ou_);
  if (!events_.empty()) {
    lat_ = lat_rate_ = 0.0;
    for (const TruckEvent& e : events_) {
      v += e.SpeedOffset(t + dt);
      double o = 0.0, r = 0.0;
      e.Lateral(t + dt, &o, &r);
      lat_ += o;
      lat_rate_ += r;
    }
  }
  v_ = std::max(0.0, v);
  s_ += v_ * dt;
  t_ = t + dt;
}

double Truck::Heading() const {
  const double psi = road_.Heading(s_ - 0.5 * p_.length_m);
  if (lat_rate_ == 0.0) return psi;
  return psi + std::atan2(lat_rate_, std::max(v_, 0.5));
}

void Truck::Pose(Eigen::Matrix3d* R_w_truck, Eigen::Vector3d* t_w_truck) const {
  const double s_c = s_ - 0.5 * p_.length_m;
  const double psi = road_.Heading(s_c);
  const Eigen::Vector3d c = road_.Point(s_c);
  const double lane = lat_ == 0.0 ? lane_ : lane_ + lat_;
  *R_w_truck = internal::RotZ(Heading());
  *t_w_truck = {c[0] - std::sin(psi) * lane, c[1] + std::cos(psi) * lane, -p_.height_m};
}

Eigen::Vector3d Truck::Velocity() const {
  const double psi = road_.Heading(s_ - 0.5 * p_.length_m);
  Eigen::Vector3d v{v_ * std::cos(psi), v_ * std::sin(psi), 0.0};
  if (lat_rate_ != 0.0) v += lat_rate_ * Eigen::Vector3d(-std::sin(psi), std::cos(psi), 0.0);
  return v;
}

// ---------------------------------------------------------------------------- wind -------

const char* ToString(Turbulence t) {
  switch (t) {
    case Turbulence::kOff:
      return "off";
    case Turbulence::kLight:
      return "light";
    case Turbulence::kModerate:
      return "moderate";
    case Turbulence::kSevere:
      return "severe";
  }
  return "?";
}

double W20Of(Turbulence t) {
  switch (t) {
    case Turbulence::kLight:
      return kW20LightMps;
    case Turbulence::kModerate:
      return kW20ModerateMps;
    case Turbulence::kSevere:
      return kW20SevereMps;
    case Turbulence::kOff:
      break;
  }
  return 0.0;
}

bool WindParams::IsValid(std::string* why) const {
  if (!In(mean_m_s, 0.0, 20.0)) return Fail(why, "WindParams.mean_m_s must be in [0, 20]");
  if (!In(speed_spread, 0.0, 1.0)) return Fail(why, "WindParams.speed_spread must be in [0, 1]");
  if (!std::isfinite(direction_deg)) return Fail(why, "WindParams.direction_deg must be finite");
  if (!In(direction_spread_deg, 0.0, 180.0))
    return Fail(why, "WindParams.direction_spread_deg must be in [0, 180]");
  if (!Pos(min_altitude_m)) return Fail(why, "WindParams.min_altitude_m must be > 0");
  if (!Pos(min_airspeed_m_s)) return Fail(why, "WindParams.min_airspeed_m_s must be > 0");
  if (gusts) {
    if (!(Pos(gust_rate_per_s) && gust_rate_per_s <= 10))
      return Fail(why, "WindParams.gust_rate_per_s must be in (0, 10]");
    if (!In(gust_max_m_s, 0.0, 20.0))
      return Fail(why, "WindParams.gust_max_m_s must be in [0, 20]");
    if (!(Pos(gust_min_length_s) && std::isfinite(gust_max_length_s) &&
          gust_max_length_s >= gust_min_length_s))
      return Fail(why, "WindParams.gust_min_length_s must be in (0, gust_max_length_s]");
  }
  return true;
}

DrydenScales LowAltitudeDryden(double altitude_m, double w20_m_s) {
  constexpr double kFt = 0.3048;
  const double h_ft = std::min(altitude_m / kFt, 1000.0);
  const double d = 0.177 + 0.000823 * h_ft;
  DrydenScales s;
  s.L_w_m = h_ft * kFt;
  s.L_u_m = s.L_v_m = h_ft / std::pow(d, 1.2) * kFt;
  s.sigma_w_m_s = 0.1 * w20_m_s;
  s.sigma_u_m_s = s.sigma_v_m_s = s.sigma_w_m_s / std::pow(d, 0.4);
  return s;
}

Eigen::Vector3d DrydenFilter::Step(const DrydenScales& s, double V, double dt,
                                   const std::array<double, kNormalsPerStep>& n) {
  if (!started_) {
    // Start in the stationary distribution: no transient.
    x_u_ = n[0];
    x_v_ = {std::sqrt(0.5) * n[1], std::sqrt(0.5) * 0.5 * n[1] + 0.5 * n[2] / std::sqrt(2.0)};
    x_w_ = {std::sqrt(0.5) * n[3], std::sqrt(0.5) * 0.5 * n[3] + 0.5 * n[4] / std::sqrt(2.0)};
    started_ = true;
  } else {
    const double a = std::exp(-dt * V / s.L_u_m);
    x_u_ = a * x_u_ + std::sqrt(std::max(0.0, 1.0 - a * a)) * n[0];
    StepSecondOrder(dt * V / s.L_v_m, n[1], n[2], &x_v_);
    StepSecondOrder(dt * V / s.L_w_m, n[3], n[4], &x_w_);
  }
  const double c0 = std::sqrt(3.0), c1 = 1.0 - std::sqrt(3.0);
  return {s.sigma_u_m_s * x_u_, s.sigma_v_m_s * (c0 * x_v_[0] + c1 * x_v_[1]),
          s.sigma_w_m_s * (c0 * x_w_[0] + c1 * x_w_[1])};
}

Eigen::Vector3d Gust::At(double t) const {
  const double tau = t - t_start_s;
  if (tau <= 0.0 || tau >= length_s) return Eigen::Vector3d::Zero();
  return peak_w_m_s * (0.5 * (1.0 - std::cos(2.0 * M_PI * tau / length_s)));
}

}  // namespace deck::sim
