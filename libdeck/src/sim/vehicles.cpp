// The UAV models: kinematic (first simulator) and the rigid-body quadrotor with PX4-like
// inner loops.
#include "deck/sim/vehicles.hpp"

#include <algorithm>
#include <cmath>

#include "deck/core/status.hpp"

namespace deck::sim {
namespace {

constexpr double kGravity = 9.81;

bool Fail(std::string* why, const std::string& m) {
  if (why) *why = m;
  return false;
}
bool Pos(double x) { return std::isfinite(x) && x > 0; }
bool NonNeg(double x) { return std::isfinite(x) && x >= 0; }
bool Pos3(const std::array<double, 3>& v) { return Pos(v[0]) && Pos(v[1]) && Pos(v[2]); }
bool NonNeg3(const std::array<double, 3>& v) {
  return NonNeg(v[0]) && NonNeg(v[1]) && NonNeg(v[2]);
}
Eigen::Vector3d V3(const std::array<double, 3>& a) { return {a[0], a[1], a[2]}; }

double WrapPi(double a) { return std::remainder(a, 2.0 * M_PI); }

// Yaw (z-y-x Euler) of a rotation.
double YawOf(const Eigen::Quaterniond& q) {
  return std::atan2(2.0 * (q.w() * q.z() + q.x() * q.y()),
                    1.0 - 2.0 * (q.y() * q.y() + q.z() * q.z()));
}

Eigen::Quaterniond YawQuaternion(double yaw) {
  return Eigen::Quaterniond(Eigen::AngleAxisd(yaw, Eigen::Vector3d::UnitZ()));
}

}  // namespace

const char* ToString(VehicleKind k) {
  switch (k) {
    case VehicleKind::kQuadrotor:
      return "quadrotor";
    case VehicleKind::kKinematic:
      return "kinematic";
  }
  return "?";
}

// ----------------------------------------------------------------------- kinematic ---------

bool KinematicParams::IsValid(std::string* why) const {
  if (!Pos(tau_xy_s) || !Pos(tau_z_s) || !Pos(tau_yaw_s))
    return Fail(why, "UavParams.tau_xy_s, tau_z_s and tau_yaw_s must be > 0");
  if (!Pos(max_accel_m_s2)) return Fail(why, "UavParams.max_accel_m_s2 must be > 0");
  std::string w;
  if (!limits.IsValid(&w)) return Fail(why, "UavParams." + w);
  return true;
}

KinematicVehicle::KinematicVehicle(const KinematicParams& p) : p_(p) {
  std::string why;
  DECK_ENSURE(p_.IsValid(&why), "KinematicVehicle: invalid KinematicParams (check IsValid)");
}

void KinematicVehicle::Reset(const VehicleState& initial) {
  s_ = initial;
  s_.q_w_body = YawQuaternion(s_.yaw_rad);
  s_.omega_body_rad_s = {0.0, 0.0, initial.omega_body_rad_s.z()};
  s_.a_w_m_s2.setZero();
}

void KinematicVehicle::Step(const VelocitySetpoint& sp, const VehicleEnvironment& /*env*/,
                            double dt) {
  // The arithmetic is written out in the first simulator's order, so that its results stay
  // bit-identical.
  Eigen::Vector3d& v = s_.v_w_m_s;
  const Eigen::Vector3d v_old = v;
  double yaw_rate = s_.omega_body_rad_s.z();
  if (sp.motors_off) {
    v[2] += kGravity * dt;
    yaw_rate = 0.0;
  } else {
    BodyVelocity bv;
    bv.v_body_m_s = {sp.v_control_m_s[0], sp.v_control_m_s[1], sp.v_control_m_s[2]};
    bv.yaw_rate_rad_s = sp.yaw_rate_rad_s;
    Saturate(p_.limits, &bv);
    const double c = std::cos(s_.yaw_rad), s = std::sin(s_.yaw_rad);
    const std::array<double, 3>& b = bv.v_body_m_s;
    const double vc0 = c * b[0] + -s * b[1] + 0.0 * b[2];
    const double vc1 = s * b[0] + c * b[1] + 0.0 * b[2];
    const double vc2 = 0.0 * b[0] + 0.0 * b[1] + 1.0 * b[2];
    double ax = (vc0 - v[0]) / p_.tau_xy_s, ay = (vc1 - v[1]) / p_.tau_xy_s;
    const double an = std::hypot(ax, ay);
    if (an > p_.max_accel_m_s2) {
      ax *= p_.max_accel_m_s2 / an;
      ay *= p_.max_accel_m_s2 / an;
    }
    v[0] += ax * dt;
    v[1] += ay * dt;
    v[2] += (vc2 - v[2]) / p_.tau_z_s * dt;
    yaw_rate += (bv.yaw_rate_rad_s - yaw_rate) / p_.tau_yaw_s * dt;
  }
  for (int i = 0; i < 3; ++i) s_.p_w_m[i] = s_.p_w_m[i] + v[i] * dt;
  s_.yaw_rad += yaw_rate * dt;
  s_.omega_body_rad_s = {0.0, 0.0, yaw_rate};
  s_.q_w_body = YawQuaternion(s_.yaw_rad);
  s_.a_w_m_s2 = (v - v_old) / dt;
}

// -------------------------------------------------------------- velocity controller ---------

bool VelocityControllerParams::IsValid(std::string* why) const {
  std::string w;
  if (!limits.IsValid(&w)) return Fail(why, "VelocityControllerParams." + w);
  if (!Pos(kp_xy) || !Pos(kp_z))
    return Fail(why, "VelocityControllerParams.kp_xy, kp_z must be > 0");
  if (!NonNeg(ki_xy) || !NonNeg(kd_xy) || !NonNeg(ki_z) || !NonNeg(kd_z))
    return Fail(why, "VelocityControllerParams.ki_*, kd_* must be >= 0");
  if (!Pos(accel_filter_tau_s))
    return Fail(why, "VelocityControllerParams.accel_filter_tau_s must be > 0");
  if (!(Pos(max_tilt_rad) && max_tilt_rad < M_PI / 2))
    return Fail(why, "VelocityControllerParams.max_tilt_rad must be in (0, pi/2)");
  if (!(NonNeg(thrust_min) && thrust_min < 1.0))
    return Fail(why, "VelocityControllerParams.thrust_min must be in [0, 1)");
  if (!(std::isfinite(thrust_max) && thrust_max > thrust_min && thrust_max <= 1.0))
    return Fail(why, "VelocityControllerParams.thrust_max must be in (thrust_min, 1]");
  if (!Pos(max_integrator_m_s2))
    return Fail(why, "VelocityControllerParams.max_integrator_m_s2 must be > 0");
  if (!Pos(yaw_p)) return Fail(why, "VelocityControllerParams.yaw_p must be > 0");
  return true;
}

VelocityController::VelocityController(const VelocityControllerParams& p, double mass_kg,
                                       double max_thrust_n)
    : p_(p), mass_kg_(mass_kg), max_thrust_n_(max_thrust_n) {
  std::string why;
  DECK_ENSURE(p_.IsValid(&why), "VelocityController: invalid params (check IsValid)");
  DECK_ENSURE(Pos(mass_kg) && Pos(max_thrust_n), "VelocityController: mass and thrust > 0");
}

void VelocityController::Reset(const VehicleState& s) {
  integ_.setZero();
  a_filt_ = s.a_w_m_s2.allFinite() ? s.a_w_m_s2 : Eigen::Vector3d::Zero();
  yaw_sp_ = s.yaw_rad;
}

AttitudeSetpoint VelocityController::Update(const VelocitySetpoint& sp, const VehicleState& s,
                                            double dt) {
  AttitudeSetpoint out;
  BodyVelocity bv;
  bv.v_body_m_s = {sp.v_control_m_s[0], sp.v_control_m_s[1], sp.v_control_m_s[2]};
  bv.yaw_rate_rad_s = sp.yaw_rate_rad_s;
  Saturate(p_.limits, &bv);
  const double c = std::cos(s.yaw_rad), sn = std::sin(s.yaw_rad);
  const Eigen::Matrix3d R_w_control =
      (Eigen::Matrix3d() << c, -sn, 0.0, sn, c, 0.0, 0.0, 0.0, 1.0).finished();
  const Eigen::Vector3d v_sp_w =
      R_w_control * Eigen::Vector3d(bv.v_body_m_s[0], bv.v_body_m_s[1], bv.v_body_m_s[2]);
  Eigen::Vector3d a_ff_w = Eigen::Vector3d::Zero();
  if (sp.a_ff_control_m_s2.allFinite()) a_ff_w = R_w_control * sp.a_ff_control_m_s2;

  // Acceleration estimate for the D term (PX4 differentiates and filters the velocity).
  const double k = dt / (p_.accel_filter_tau_s + dt);
  a_filt_ += k * (s.a_w_m_s2 - a_filt_);

  const Eigen::Vector3d e = v_sp_w - s.v_w_m_s;
  const Eigen::Vector3d kp(p_.kp_xy, p_.kp_xy, p_.kp_z), ki(p_.ki_xy, p_.ki_xy, p_.ki_z),
      kd(p_.kd_xy, p_.kd_xy, p_.kd_z);
  Eigen::Vector3d a_sp = kp.cwiseProduct(e) + integ_ - kd.cwiseProduct(a_filt_) + a_ff_w;

  // Acceleration -> body z axis (down) and collective thrust, as PX4's accelerationControl:
  // the body z axis along (-ax, -ay, g), tilt limited, then the vertical thrust projected.
  Eigen::Vector3d body_z(-a_sp.x(), -a_sp.y(), kGravity);
  body_z.normalize();
  bool saturated = false;
  const double cos_max = std::cos(p_.max_tilt_rad);
  if (body_z.z() < cos_max) {
    // Rotate toward vertical until the tilt equals the limit (keep the azimuth).
    const double h = std::hypot(body_z.x(), body_z.y());
    const double sin_max = std::sin(p_.max_tilt_rad);
    body_z = {body_z.x() / h * sin_max, body_z.y() / h * sin_max, cos_max};
    saturated = true;
  }
  const double hover = mass_kg_ * kGravity / max_thrust_n_;            // hover thrust, normalised
  double thrust = (hover - a_sp.z() * hover / kGravity) / body_z.z();  // normalised, > 0 up
  if (thrust > p_.thrust_max) {
    thrust = p_.thrust_max;
    saturated = true;
  } else if (thrust < p_.thrust_min) {
    thrust = p_.thrust_min;
    saturated = true;
  }
  // Integrators with anti-windup: frozen on an axis whose error would deepen the saturation.
  const Eigen::Vector3d di = ki.cwiseProduct(e) * dt;
  for (int i = 0; i < 3; ++i) {
    const bool push_up = di[i] * (i == 2 ? -1.0 : 1.0) > 0.0;
    const bool z_sat =
        i == 2 && ((thrust >= p_.thrust_max && push_up) || (thrust <= p_.thrust_min && !push_up));
    const bool xy_sat =
        i < 2 && saturated && body_z.z() <= cos_max + 1e-12 && di[i] * a_sp[i] > 0.0;
    if (!z_sat && !xy_sat)
      integ_[i] = std::clamp(integ_[i] + di[i], -p_.max_integrator_m_s2, p_.max_integrator_m_s2);
  }

  // Yaw: the set-point integrates the commanded rate and is tracked with yaw_p.
  yaw_sp_ += bv.yaw_rate_rad_s * dt;
  yaw_sp_ = s.yaw_rad + std::clamp(WrapPi(yaw_sp_ - s.yaw_rad), -0.5, 0.5);
  // PX4 bodyzToAttitude: x axis from the yaw set-point, projected.
  const Eigen::Vector3d x_c(std::cos(yaw_sp_), std::sin(yaw_sp_), 0.0);
  Eigen::Vector3d body_y = body_z.cross(x_c);
  if (body_y.norm() < 1e-6) body_y = Eigen::Vector3d::UnitY();
  body_y.normalize();
  const Eigen::Vector3d body_x = body_y.cross(body_z);
  Eigen::Matrix3d R_sp;
  R_sp.col(0) = body_x;
  R_sp.col(1) = body_y;
  R_sp.col(2) = body_z;
  out.q_w_body = Eigen::Quaterniond(R_sp).normalized();
  out.thrust_n = thrust * max_thrust_n_;
  out.yaw_rate_ff_rad_s = bv.yaw_rate_rad_s;
  out.a_sp_w_m_s2 = a_sp;
  out.saturated = saturated;
  return out;
}

// ----------------------------------------------------------------------- quadrotor ---------

bool QuadrotorParams::IsValid(std::string* why) const {
  if (!Pos(mass_kg)) return Fail(why, "QuadrotorParams.mass_kg must be > 0");
  if (!Pos3(inertia_kg_m2)) return Fail(why, "QuadrotorParams.inertia_kg_m2 must be > 0");
  if (!Pos(arm_length_m)) return Fail(why, "QuadrotorParams.arm_length_m must be > 0");
  if (!Pos(rotor_radius_m)) return Fail(why, "QuadrotorParams.rotor_radius_m must be > 0");
  if (!(std::isfinite(thrust_to_weight) && thrust_to_weight > 1.0))
    return Fail(why, "QuadrotorParams.thrust_to_weight must be > 1");
  if (!Pos(yaw_moment_per_n)) return Fail(why, "QuadrotorParams.yaw_moment_per_n must be > 0");
  if (!Pos(motor_tau_s)) return Fail(why, "QuadrotorParams.motor_tau_s must be > 0");
  if (!Pos3(attitude_p)) return Fail(why, "QuadrotorParams.attitude_p must be > 0");
  if (!Pos3(max_rate_rad_s)) return Fail(why, "QuadrotorParams.max_rate_rad_s must be > 0");
  if (!Pos(rate_tau_s)) return Fail(why, "QuadrotorParams.rate_tau_s must be > 0");
  if (!NonNeg3(linear_drag) || !NonNeg3(quadratic_drag))
    return Fail(why, "QuadrotorParams.linear_drag and quadratic_drag must be >= 0");
  if (!NonNeg(rotor_above_body_m))
    return Fail(why, "QuadrotorParams.rotor_above_body_m must be >= 0");
  if (!(Pos(max_substep_s) && max_substep_s <= 0.01))
    return Fail(why, "QuadrotorParams.max_substep_s must be in (0, 0.01]");
  std::string w;
  if (!control.IsValid(&w)) return Fail(why, "QuadrotorParams.control: " + w);
  if (control.thrust_max * thrust_to_weight <= 1.0)
    return Fail(why, "QuadrotorParams.control.thrust_max * thrust_to_weight must exceed 1 (hover)");
  return true;
}

double QuadrotorParams::max_thrust_n() const { return thrust_to_weight * mass_kg * kGravity; }

Eigen::Vector3d QuadrotorParams::max_angular_accel_rad_s2() const {
  // X layout, rotors at (+-a, +-a), a = arm / sqrt(2). Around hover (collective = weight),
  // two rotors can go to their maximum and two down by as much: torque 4 a (T_max - T_h) / 4
  // per pair, limited by the rotors reaching zero thrust.
  const double t_hover = mass_kg * kGravity / 4.0;
  const double t_max = max_thrust_n() / 4.0;
  const double margin = std::min(t_max - t_hover, t_hover);
  const double a = arm_length_m / std::sqrt(2.0);
  const double tau_xy = 4.0 * a * margin;
  const double tau_z = 4.0 * yaw_moment_per_n * margin;
  return {tau_xy / inertia_kg_m2[0], tau_xy / inertia_kg_m2[1], tau_z / inertia_kg_m2[2]};
}

QuadrotorVehicle::QuadrotorVehicle(const QuadrotorParams& p)
    : p_(p), ctrl_(p.control, p.mass_kg, p.max_thrust_n()) {
  std::string why;
  DECK_ENSURE(p_.IsValid(&why), "QuadrotorVehicle: invalid QuadrotorParams (check IsValid)");
  max_alpha_ = p_.max_angular_accel_rad_s2();
}

void QuadrotorVehicle::Reset(const VehicleState& initial) {
  s_ = initial;
  if (!(s_.q_w_body.coeffs().allFinite() && s_.q_w_body.norm() > 0.5))
    s_.q_w_body = YawQuaternion(s_.yaw_rad);
  s_.q_w_body.normalize();
  s_.yaw_rad = YawOf(s_.q_w_body);
  if (std::abs(WrapPi(s_.yaw_rad - initial.yaw_rad)) < 1e-9) s_.yaw_rad = initial.yaw_rad;
  const double cz = (s_.q_w_body.toRotationMatrix())(2, 2);
  thrust_n_ = p_.mass_kg * kGravity / std::max(0.3, cz);
  ctrl_.Reset(s_);
  alpha_.setZero();
  att_sp_ = AttitudeSetpoint{};
  att_sp_.q_w_body = s_.q_w_body;
  att_sp_.thrust_n = thrust_n_;
}

double QuadrotorVehicle::thrust_over_weight() const { return thrust_n_ / (p_.mass_kg * kGravity); }

Eigen::Vector3d QuadrotorVehicle::DragForce(const Eigen::Vector3d& v_air_w) const {
  const Eigen::Matrix3d R = s_.q_w_body.toRotationMatrix();
  const Eigen::Vector3d v_b = R.transpose() * v_air_w;
  const Eigen::Vector3d f_b =
      -V3(p_.linear_drag).cwiseProduct(v_b) - v_b.norm() * V3(p_.quadratic_drag).cwiseProduct(v_b);
  return R * f_b;
}

double QuadrotorVehicle::GroundEffectFactor(double height_above_surface_m) const {
  if (!p_.ground_effect || !std::isfinite(height_above_surface_m)) return 1.0;
  const double z =
      std::max(height_above_surface_m + p_.rotor_above_body_m, 0.5 * p_.rotor_radius_m);
  const double r = p_.rotor_radius_m / (4.0 * z);
  return 1.0 / (1.0 - r * r);
}

void QuadrotorVehicle::Step(const VelocitySetpoint& sp, const VehicleEnvironment& env, double dt) {
  DECK_ENSURE(dt > 0.0 && std::isfinite(dt), "QuadrotorVehicle::Step: dt must be > 0");
  const int n = std::max(1, static_cast<int>(std::ceil(dt / p_.max_substep_s - 1e-9)));
  const double h = dt / n;
  // The surface height changes by the vehicle's own motion within the step.
  VehicleEnvironment e = env;
  for (int i = 0; i < n; ++i) {
    Substep(sp, e, h);
    if (std::isfinite(e.height_above_surface_m)) e.height_above_surface_m -= s_.v_w_m_s.z() * h;
  }
}

void QuadrotorVehicle::Substep(const VelocitySetpoint& sp, const VehicleEnvironment& env,
                               double h) {
  const Eigen::Matrix3d R = s_.q_w_body.toRotationMatrix();
  Eigen::Vector3d omega_sp = Eigen::Vector3d::Zero();
  double thrust_cmd = 0.0;
  if (sp.motors_off) {
    ctrl_.Reset(s_);
    omega_sp = s_.omega_body_rad_s;  // no control: the rates coast
  } else {
    att_sp_ = ctrl_.Update(sp, s_, h);
    thrust_cmd = att_sp_.thrust_n;
    // Attitude P (PX4 AttitudeControl, without its yaw de-weighting): error quaternion in the
    // body frame, rate set-point = P * 2 * sign(w) * vector part, plus the yaw feed-forward.
    Eigen::Quaterniond qe = s_.q_w_body.conjugate() * att_sp_.q_w_body;
    if (qe.w() < 0.0) qe.coeffs() = -qe.coeffs();
    const Eigen::Vector3d e_att = 2.0 * qe.vec();
    omega_sp = V3(p_.attitude_p).cwiseProduct(e_att);
    // Yaw-rate feed-forward about world z, in the body frame.
    omega_sp += R.transpose().col(2) * att_sp_.yaw_rate_ff_rad_s;
    for (int i = 0; i < 3; ++i)
      omega_sp[i] = std::clamp(omega_sp[i], -p_.max_rate_rad_s[i], p_.max_rate_rad_s[i]);
  }
  // Body-rate loop: the torque it asks for, (omega_sp - omega) / rate_tau in angular
  // acceleration, limited by what the rotors can give, and reached through the motors' lag.
  Eigen::Vector3d alpha_cmd = (omega_sp - s_.omega_body_rad_s) / p_.rate_tau_s;
  for (int i = 0; i < 3; ++i)
    alpha_cmd[i] = std::clamp(alpha_cmd[i], -max_alpha_[i], max_alpha_[i]);
  if (sp.motors_off) alpha_cmd.setZero();
  alpha_ += (alpha_cmd - alpha_) * (h / (p_.motor_tau_s + h));
  const Eigen::Vector3d alpha = alpha_;
  // Motors: first-order thrust.
  thrust_n_ += (thrust_cmd - thrust_n_) * (h / (p_.motor_tau_s + h));
  thrust_n_ = std::clamp(thrust_n_, 0.0, p_.max_thrust_n());
  // Forces, world frame (z down): gravity, thrust along -z_body, drag on the air velocity.
  const double ge = GroundEffectFactor(env.height_above_surface_m);
  const Eigen::Vector3d v_air = s_.v_w_m_s - env.wind_w_m_s;
  const Eigen::Vector3d f = Eigen::Vector3d(0.0, 0.0, p_.mass_kg * kGravity) -
                            R.col(2) * (thrust_n_ * ge) + DragForce(v_air);
  const Eigen::Vector3d a = f / p_.mass_kg;
  // Semi-implicit Euler for the translation; exponential map for the attitude.
  s_.v_w_m_s += a * h;
  s_.p_w_m += s_.v_w_m_s * h;
  s_.a_w_m_s2 = a;
  s_.omega_body_rad_s += alpha * h;
  const Eigen::Vector3d dtheta = s_.omega_body_rad_s * h;
  const double angle = dtheta.norm();
  if (angle > 0.0) {
    s_.q_w_body = s_.q_w_body * Eigen::Quaterniond(Eigen::AngleAxisd(angle, dtheta / angle));
    s_.q_w_body.normalize();
  }
  const double yaw = YawOf(s_.q_w_body);
  s_.yaw_rad += WrapPi(yaw - s_.yaw_rad);
}

}  // namespace deck::sim
