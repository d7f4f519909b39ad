// The UAV models: hover equilibrium, thrust and tilt limits, energy-consistent drag, the wind
// through the drag, the kinematic model's first-order response, determinism.
#include "deck/sim/vehicles.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <string>

namespace {

using deck::sim::QuadrotorParams;
using deck::sim::QuadrotorVehicle;
using deck::sim::VehicleEnvironment;
using deck::sim::VehicleState;
using deck::sim::VelocitySetpoint;

constexpr double kDt = 1.0 / 300.0;
constexpr double kG = 9.81;

double TiltOf(const VehicleState& s) {
  return std::acos(std::clamp(s.q_w_body.toRotationMatrix()(2, 2), -1.0, 1.0));
}

VehicleState Hover(double alt = 4.0) {
  VehicleState s;
  s.p_w_m = {0.0, 0.0, -alt};
  return s;
}

TEST(QuadrotorParams, DefaultsValidAndBadValuesNamed) {
  std::string why;
  EXPECT_TRUE(QuadrotorParams().IsValid(&why)) << why;
  QuadrotorParams p;
  p.thrust_to_weight = 0.9;
  EXPECT_FALSE(p.IsValid(&why));
  EXPECT_NE(why.find("thrust_to_weight"), std::string::npos) << why;
  p = QuadrotorParams();
  p.control.max_tilt_rad = 2.0;
  EXPECT_FALSE(p.IsValid(&why));
  EXPECT_NE(why.find("max_tilt_rad"), std::string::npos) << why;
  p = QuadrotorParams();
  p.linear_drag[0] = -1.0;
  EXPECT_FALSE(p.IsValid(&why));
  EXPECT_NE(why.find("linear_drag"), std::string::npos) << why;
}

// Zero set-point from hover: nothing moves, the thrust equals the weight.
TEST(Quadrotor, HoverIsAnEquilibrium) {
  QuadrotorParams qp;
  qp.ground_effect = false;
  QuadrotorVehicle uav(qp);
  uav.Reset(Hover());
  const VelocitySetpoint sp;
  const VehicleEnvironment env;
  for (int i = 0; i < 3000; ++i) uav.Step(sp, env, kDt);
  const VehicleState& s = uav.state();
  EXPECT_LT(s.v_w_m_s.norm(), 1e-9);
  EXPECT_LT((s.p_w_m - Eigen::Vector3d(0.0, 0.0, -4.0)).norm(), 1e-9);
  EXPECT_LT(TiltOf(s), 1e-9);
  EXPECT_NEAR(uav.thrust_over_weight(), 1.0, 1e-9);
}

// A 17 m/s step: the tilt stays within the 35 deg limit (plus the attitude loop's small
// overshoot) and the UAV settles at the commanded speed (reachable by design at the limit).
TEST(Quadrotor, TiltLimitHonouredAndTopSpeedReached) {
  QuadrotorParams qp;
  QuadrotorVehicle uav(qp);
  uav.Reset(Hover());
  VelocitySetpoint sp;
  sp.v_control_m_s = {17.0, 0.0, 0.0};
  double max_tilt = 0.0;
  for (int i = 0; i < 300 * 30; ++i) {
    uav.Step(sp, VehicleEnvironment{}, kDt);
    max_tilt = std::max(max_tilt, TiltOf(uav.state()));
  }
  EXPECT_LE(max_tilt, qp.control.max_tilt_rad + 1.0 * M_PI / 180.0);
  EXPECT_GT(max_tilt, qp.control.max_tilt_rad - 2.0 * M_PI / 180.0);  // the limit was reached
  EXPECT_NEAR(uav.state().v_w_m_s.x(), 17.0, 0.3);
  EXPECT_LT(std::abs(uav.state().v_w_m_s.z()), 0.05);
}

// A hard climb: the thrust never exceeds its maximum and the climb acceleration is bounded by
// (thrust-to-weight - 1) g; a dive command keeps at least the minimum thrust.
TEST(Quadrotor, ThrustLimitsHonoured) {
  QuadrotorParams qp;
  qp.control.limits.max_vertical_m_s = 20.0;
  QuadrotorVehicle uav(qp);
  uav.Reset(Hover());
  VelocitySetpoint up;
  up.v_control_m_s = {0.0, 0.0, -20.0};
  const double tw_max = qp.thrust_to_weight * qp.control.thrust_max;
  double max_tw = 0.0, max_up_accel = 0.0;
  for (int i = 0; i < 600; ++i) {
    uav.Step(up, VehicleEnvironment{}, kDt);
    max_tw = std::max(max_tw, uav.thrust_over_weight());
    max_up_accel = std::max(max_up_accel, -uav.state().a_w_m_s2.z());
  }
  EXPECT_LE(max_tw, tw_max + 1e-12);
  EXPECT_GT(max_tw, tw_max - 0.01);  // saturated
  EXPECT_LE(max_up_accel, (tw_max - 1.0) * kG + 1e-9);
  VelocitySetpoint down;
  down.v_control_m_s = {0.0, 0.0, 20.0};
  double min_tw = 10.0;
  for (int i = 0; i < 600; ++i) {
    uav.Step(down, VehicleEnvironment{}, kDt);
    min_tw = std::min(min_tw, uav.thrust_over_weight());
  }
  EXPECT_GE(min_tw, qp.thrust_to_weight * qp.control.thrust_min - 1e-9);
}

// The drag only dissipates: F . v_air <= 0, and in a motors-off fall the kinetic energy gained
// equals the work of gravity plus the (negative) work of the drag; the fall ends at the
// analytic terminal speed of the linear + quadratic law.
TEST(Quadrotor, DragIsEnergyConsistent) {
  QuadrotorParams qp;
  qp.ground_effect = false;
  QuadrotorVehicle uav(qp);
  uav.Reset(Hover(1000.0));
  for (int i = 0; i < 50; ++i) {
    const Eigen::Vector3d v(std::sin(1.3 * i) * 10, std::cos(0.7 * i) * 8, std::sin(0.3 * i) * 5);
    EXPECT_LE(uav.DragForce(v).dot(v), 0.0);
  }
  EXPECT_EQ(uav.DragForce(Eigen::Vector3d::Zero()).norm(), 0.0);
  VelocitySetpoint off;
  off.motors_off = true;
  const double m = qp.mass_kg;
  const VehicleState s0 = uav.state();
  double work_drag = 0.0;
  const int n = 300 * 5;
  for (int i = 0; i < n; ++i) {
    const Eigen::Vector3d v0 = uav.state().v_w_m_s;
    uav.Step(off, VehicleEnvironment{}, kDt);
    const Eigen::Vector3d v1 = uav.state().v_w_m_s;
    // Trapezoid rule on the drag power.
    work_drag += 0.5 * (uav.DragForce(v0).dot(v0) + uav.DragForce(v1).dot(v1)) * kDt;
  }
  const VehicleState& s1 = uav.state();
  const double dke = 0.5 * m * (s1.v_w_m_s.squaredNorm() - s0.v_w_m_s.squaredNorm());
  const double w_gravity = m * kG * (s1.p_w_m.z() - s0.p_w_m.z());
  EXPECT_LT(work_drag, 0.0);
  EXPECT_NEAR(dke, w_gravity + work_drag, 0.01 * std::abs(dke));
  for (int i = 0; i < 300 * 60; ++i) uav.Step(off, VehicleEnvironment{}, kDt);
  // Terminal speed: k_l v + k_q v^2 = m g along body z.
  const double kl = qp.linear_drag[2], kq = qp.quadratic_drag[2];
  const double v_term = (-kl + std::sqrt(kl * kl + 4.0 * kq * m * kG)) / (2.0 * kq);
  EXPECT_NEAR(uav.state().v_w_m_s.z(), v_term, 0.01 * v_term);
}

// Hovering in a steady wind: the integrators hold the position, the UAV leans into the wind by
// atan(drag / weight).
TEST(Quadrotor, SteadyWindActsThroughTheDrag) {
  QuadrotorParams qp;
  qp.ground_effect = false;
  QuadrotorVehicle uav(qp);
  uav.Reset(Hover());
  VehicleEnvironment env;
  env.wind_w_m_s = {0.0, 5.0, 0.0};  // blowing towards +y
  for (int i = 0; i < 300 * 30; ++i) uav.Step(VelocitySetpoint{}, env, kDt);
  const VehicleState& s = uav.state();
  EXPECT_LT(s.v_w_m_s.norm(), 0.01);
  const double drag = qp.linear_drag[1] * 5.0 + qp.quadratic_drag[1] * 25.0;
  EXPECT_NEAR(TiltOf(s), std::atan(drag / (qp.mass_kg * kG)), 0.3 * M_PI / 180.0);
  const Eigen::Vector2d rp = deck::sim::RollPitchOf(s.q_w_body);
  EXPECT_LT(rp[0], 0.0);  // rolled left, into the wind from the left
}

// The velocity response of the PX4-like loops: no steady-state error, bounded overshoot.
TEST(Quadrotor, VelocityStepSettles) {
  QuadrotorVehicle uav(QuadrotorParams{});
  uav.Reset(Hover());
  VelocitySetpoint sp;
  sp.v_control_m_s = {3.0, 0.0, 0.0};
  double peak = 0.0, t90 = -1.0;
  for (int i = 0; i < 300 * 15; ++i) {
    uav.Step(sp, VehicleEnvironment{}, kDt);
    const double vx = uav.state().v_w_m_s.x();
    peak = std::max(peak, vx);
    if (t90 < 0 && vx >= 2.7) t90 = (i + 1) * kDt;
  }
  // The integrator's slow mode (ki / kp) leaves a few per cent of overshoot that decays.
  EXPECT_NEAR(uav.state().v_w_m_s.x(), 3.0, 0.02);
  EXPECT_LT(peak, 3.0 * 1.10);
  EXPECT_GT(t90, 0.5);
  EXPECT_LT(t90, 2.5);
}

TEST(Quadrotor, GroundEffectRaisesThrustNearTheSurface) {
  QuadrotorParams qp;
  QuadrotorVehicle uav(qp);
  EXPECT_DOUBLE_EQ(uav.GroundEffectFactor(std::numeric_limits<double>::infinity()), 1.0);
  EXPECT_GT(uav.GroundEffectFactor(0.2), 1.01);
  EXPECT_LT(uav.GroundEffectFactor(3.0), 1.001);
  qp.ground_effect = false;
  EXPECT_DOUBLE_EQ(QuadrotorVehicle(qp).GroundEffectFactor(0.2), 1.0);
}

TEST(Quadrotor, SameInputsSameStates) {
  QuadrotorVehicle a(QuadrotorParams{}), b(QuadrotorParams{});
  a.Reset(Hover());
  b.Reset(Hover());
  VehicleEnvironment env;
  for (int i = 0; i < 2000; ++i) {
    VelocitySetpoint sp;
    sp.v_control_m_s = {2.0 * std::sin(0.01 * i), std::cos(0.013 * i), 0.3};
    sp.yaw_rate_rad_s = 0.2;
    env.wind_w_m_s = {std::sin(0.02 * i), 0.0, 0.0};
    a.Step(sp, env, kDt);
    b.Step(sp, env, kDt);
  }
  EXPECT_EQ(a.state().p_w_m, b.state().p_w_m);
  EXPECT_EQ(a.state().q_w_body.coeffs(), b.state().q_w_body.coeffs());
  EXPECT_NEAR(a.state().yaw_rad, 0.2 * 2000 * kDt, 0.2);  // the yaw rate is followed
}

TEST(Kinematic, FirstOrderResponseWithAccelerationLimit) {
  deck::sim::KinematicParams kp;
  deck::sim::KinematicVehicle uav(kp);
  uav.Reset(Hover());
  VelocitySetpoint sp;
  sp.v_control_m_s = {0.0, 0.0, -1.0};  // climb: no acceleration limit on z
  const int n = static_cast<int>(std::lround(kp.tau_z_s / kDt));
  for (int i = 0; i < n; ++i) uav.Step(sp, VehicleEnvironment{}, kDt);
  EXPECT_NEAR(uav.state().v_w_m_s.z(), -(1.0 - std::exp(-1.0)), 0.01);
  sp.v_control_m_s = {17.0, 0.0, 0.0};
  uav.Reset(Hover());
  uav.Step(sp, VehicleEnvironment{}, kDt);
  EXPECT_NEAR(uav.state().a_w_m_s2.x(), kp.max_accel_m_s2, 1e-9);
  EXPECT_EQ(deck::sim::RollPitchOf(uav.state().q_w_body), Eigen::Vector2d(0.0, 0.0));
  VehicleEnvironment wind;
  wind.wind_w_m_s = {10.0, 0.0, 0.0};  // ignored by the kinematic model
  deck::sim::KinematicVehicle calm(kp);
  calm.Reset(Hover());
  uav.Reset(Hover());
  for (int i = 0; i < 100; ++i) {
    uav.Step(sp, wind, kDt);
    calm.Step(sp, VehicleEnvironment{}, kDt);
  }
  EXPECT_EQ(uav.state().v_w_m_s, calm.state().v_w_m_s);
}

}  // namespace
