/// \file
/// \brief The simulator's two UAV models behind `VehicleModel`: the kinematic model of the
/// first simulator (velocity follows the command at first order; kept for comparison) and a
/// rigid-body quadrotor (the default) whose inner loops stand for a PX4-like cascaded
/// controller: velocity PID with acceleration feed-forward -> tilt and thrust set-point ->
/// attitude P -> body-rate loop -> motors.
///
/// Frames as in vehicle_model.hpp: world `w` x along the road, y right, z down; body FRD.
///
/// \code
///   deck::sim::QuadrotorParams qp;                       // DJI M100-like, PX4-like gains
///   std::string why;
///   if (!qp.IsValid(&why)) { /* report why */ }
///   deck::sim::QuadrotorVehicle uav(qp);
///   deck::sim::VehicleState s0;
///   s0.p_w_m = {0.0, 0.0, -4.0};
///   uav.Reset(s0);                                       // hover thrust, level
///   deck::sim::VelocitySetpoint sp;
///   sp.v_control_m_s = {3.0, 0.0, 0.0};
///   deck::sim::VehicleEnvironment env;
///   env.wind_w_m_s = {0.0, 5.0, 0.0};                    // 5 m/s from the left
///   for (int i = 0; i < 900; ++i) uav.Step(sp, env, 1.0 / 300.0);
///   Eigen::Vector2d roll_pitch = deck::sim::RollPitchOf(uav.state().q_w_body);
/// \endcode
#pragma once

#include <array>
#include <memory>
#include <string>

#include "deck/servo/ibvs.hpp"
#include "deck/sim/vehicle_model.hpp"

namespace deck::sim {

// ------------------------------------------------------------------------ kinematic -------

/// The first simulator's UAV: velocity follows the saturated command at first order with a
/// horizontal acceleration limit; attitude stays level (yaw only); wind is ignored.
struct KinematicParams {
  double tau_xy_s = 0.35;       ///< horizontal velocity time constant, s, > 0
  double tau_z_s = 0.25;        ///< vertical, s, > 0
  double tau_yaw_s = 0.2;       ///< yaw rate, s, > 0
  double max_accel_m_s2 = 6.0;  ///< horizontal acceleration limit, m/s^2, > 0
  VelocityLimits limits;        ///< the flight controller's set-point limits
  bool IsValid(std::string* why) const;
};

class KinematicVehicle final : public VehicleModel {
 public:
  explicit KinematicVehicle(const KinematicParams& p);
  void Reset(const VehicleState& initial) override;
  void Step(const VelocitySetpoint& sp, const VehicleEnvironment& env, double dt_s) override;
  const VehicleState& state() const override { return s_; }
  std::string_view name() const override { return "kinematic"; }

 private:
  KinematicParams p_;
  VehicleState s_;
};

// --------------------------------------------------------------- velocity controller -------

/// PX4-like multicopter velocity controller (mc_pos_control's velocity PID and
/// acceleration-to-thrust step). Names of the PX4 parameters each field stands for are
/// given; defaults are PX4's except the tilt limit (35 deg, the default).
struct VelocityControllerParams {
  VelocityLimits limits;  ///< set-point saturation (the flight controller's limits)
  double kp_xy = 1.8;     ///< MPC_XY_VEL_P_ACC, (m/s^2)/(m/s), > 0
  double ki_xy = 0.4;     ///< MPC_XY_VEL_I_ACC, (m/s^2)/m, >= 0
  double kd_xy = 0.2;     ///< MPC_XY_VEL_D_ACC, (m/s^2)/(m/s^2), >= 0
  double kp_z = 4.0;      ///< MPC_Z_VEL_P_ACC, > 0
  double ki_z = 2.0;      ///< MPC_Z_VEL_I_ACC, >= 0
  double kd_z = 0.0;      ///< MPC_Z_VEL_D_ACC, >= 0
  /// Acceleration estimate low-pass (for the D term), s, > 0 (PX4 filters the velocity
  /// derivative; MPC_VELD_LP 5 Hz).
  double accel_filter_tau_s = 0.032;
  double max_tilt_rad = 0.6109;  ///< MPC_TILTMAX_AIR (35 deg), (0, pi/2)
  double thrust_min = 0.12;      ///< MPC_THR_MIN, fraction of the maximum thrust, [0, 1)
  double thrust_max = 1.0;       ///< MPC_THR_MAX, (thrust_min, 1]
  /// Integrators are clamped to this acceleration, m/s^2, > 0 (PX4 clamps the vertical one
  /// to g and bounds the horizontal ones by anti-windup at the tilt limit, as here).
  double max_integrator_m_s2 = 9.81;
  double yaw_p = 2.8;  ///< MC_YAW_P: yaw set-point (integrated yaw rate) tracking, 1/s, > 0
  bool IsValid(std::string* why) const;
};

/// Output of one controller update: the attitude and thrust set-point for the attitude loop.
struct AttitudeSetpoint {
  Eigen::Quaterniond q_w_body = Eigen::Quaterniond::Identity();  ///< desired attitude
  double thrust_n = 0.0;                                         ///< collective, N
  double yaw_rate_ff_rad_s = 0.0;                                ///< yaw-rate feed-forward
  Eigen::Vector3d a_sp_w_m_s2 = Eigen::Vector3d::Zero();         ///< acceleration set-point (world)
  bool saturated = false;                                        ///< tilt or thrust limit active
};

/// The velocity controller on its own, so that another plant (RotorPy in the cross-check)
/// can be flown by the same code. Holds the integrators, the acceleration filter and the
/// yaw set-point.
class VelocityController {
 public:
  /// `mass_kg` and `max_thrust_n` (> 0) scale accelerations to thrust.
  VelocityController(const VelocityControllerParams& p, double mass_kg, double max_thrust_n);
  /// Integrators zeroed, yaw set-point at the state's yaw.
  void Reset(const VehicleState& s);
  /// One update over dt_s (> 0) from the true state (the autopilot's estimate is taken as
  /// perfect). The set-point is saturated with `limits` and turned by the state's yaw.
  AttitudeSetpoint Update(const VelocitySetpoint& sp, const VehicleState& s, double dt_s);
  const VelocityControllerParams& params() const { return p_; }

 private:
  VelocityControllerParams p_;
  double mass_kg_, max_thrust_n_;
  Eigen::Vector3d integ_ = Eigen::Vector3d::Zero();
  Eigen::Vector3d a_filt_ = Eigen::Vector3d::Zero();
  double yaw_sp_ = 0.0;
};

// ---------------------------------------------------------------------- quadrotor -------

/// Rigid-body quadrotor, DJI Matrice 100-like (about 2.4 kg with camera and computer), with
/// the PX4-like inner loops. Thrust-to-weight 2; the drag is chosen so that the Table 1
/// top speed (17 m/s) is reached at the 35 deg tilt limit (see docs/sim.md).
struct QuadrotorParams {
  double mass_kg = 2.4;  ///< > 0
  /// Principal moments of inertia (body x, y, z), kg m^2, > 0 (used for the torque limits
  /// and by the RotorPy cross-check).
  std::array<double, 3> inertia_kg_m2{0.06, 0.06, 0.11};
  double arm_length_m = 0.325;      ///< centre to rotor (X layout), m, > 0
  double rotor_radius_m = 0.17;     ///< for ground effect, m, > 0
  double thrust_to_weight = 2.0;    ///< maximum collective thrust / weight, > 1
  double yaw_moment_per_n = 0.016;  ///< rotor drag torque per newton of thrust, m, > 0
  double motor_tau_s = 0.03;        ///< first-order rotor response (thrust and torques), s, > 0
  /// Attitude loop (PX4 MC_ROLL_P, MC_PITCH_P, MC_YAW_P): rate set-point per rad of error, 1/s.
  std::array<double, 3> attitude_p{6.5, 6.5, 2.8};
  /// Body-rate limits (MC_ROLLRATE_MAX, MC_PITCHRATE_MAX, MC_YAWRATE_MAX), rad/s, > 0.
  std::array<double, 3> max_rate_rad_s{3.84, 3.84, 3.49};
  /// Body-rate loop (PX4 rate PID): it asks for the angular acceleration
  /// (omega_sp - omega) / rate_tau_s, limited by the torque the rotors can make and reached
  /// through the motors' lag (motor_tau_s), s, > 0.
  double rate_tau_s = 0.04;
  /// Drag in the body frame on the air-relative velocity v_a (RotorPy's form):
  /// F = -linear .* v_a - |v_a| quadratic .* v_a. Linear: rotor (H-force) drag, N/(m/s);
  /// quadratic: parasitic drag, N/(m/s)^2; both >= 0.
  std::array<double, 3> linear_drag{0.25, 0.25, 0.35};
  std::array<double, 3> quadratic_drag{0.042, 0.042, 0.08};
  /// Cheeseman-Bennett ground effect T / (1 - (R / 4z)^2) with z the rotor height above the
  /// surface below (z >= rotor_radius_m / 2 for the formula).
  bool ground_effect = true;
  double rotor_above_body_m = 0.05;  ///< rotor plane above the body origin, m, >= 0
  /// Internal integration step, s, (0, 0.01]: each Step() is cut into steps this short.
  double max_substep_s = 0.002;
  VelocityControllerParams control;
  bool IsValid(std::string* why) const;
  double max_thrust_n() const;
  /// Largest angular acceleration the rotors give about body x, y, z around hover, rad/s^2.
  Eigen::Vector3d max_angular_accel_rad_s2() const;
};

class QuadrotorVehicle final : public VehicleModel {
 public:
  explicit QuadrotorVehicle(const QuadrotorParams& p);
  /// Starts from `initial` with the thrust balancing gravity along its attitude and the
  /// controller's integrators at zero.
  void Reset(const VehicleState& initial) override;
  void Step(const VelocitySetpoint& sp, const VehicleEnvironment& env, double dt_s) override;
  const VehicleState& state() const override { return s_; }
  std::string_view name() const override { return "quadrotor"; }
  double thrust_over_weight() const override;
  /// The controller's last output (for traces and tests).
  const AttitudeSetpoint& last_setpoint() const { return att_sp_; }
  /// Force of the drag on the body for an air-relative velocity, world frame, N.
  Eigen::Vector3d DragForce(const Eigen::Vector3d& v_air_w_m_s) const;
  /// Thrust multiplier of the ground effect at this height of the body above the surface.
  double GroundEffectFactor(double height_above_surface_m) const;

 private:
  void Substep(const VelocitySetpoint& sp, const VehicleEnvironment& env, double h);
  QuadrotorParams p_;
  VelocityController ctrl_;
  Eigen::Vector3d max_alpha_;
  VehicleState s_;
  AttitudeSetpoint att_sp_;
  double thrust_n_ = 0.0;
  Eigen::Vector3d alpha_ = Eigen::Vector3d::Zero();  // angular acceleration (motor lag)
};

// ------------------------------------------------------------------------- choice -------

enum class VehicleKind {
  kQuadrotor,  ///< rigid body with PX4-like inner loops (default)
  kKinematic,  ///< first-order velocity response, level attitude (the first simulator)
};
const char* ToString(VehicleKind k);

}  // namespace deck::sim
