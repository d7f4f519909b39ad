/// \file
/// \brief The UAV in the simulator's loop, behind one interface: it takes the autopilot's
/// velocity set-point (what a companion computer sends), the wind and the height above the
/// surface below, and steps its state.
///
/// World frame `w`: the simulator's road frame (x along the road at the hover point, y to
/// the right, z down), metres. Body frame `body`: FRD, attached to the airframe (it rolls and
/// pitches); the *control* frame of the set-point is the body frame levelled (yaw only), as
/// in deck/servo/frames.hpp and in PX4/ArduPilot velocity set-points.
///
/// Implementations own all of their state; the same sequence of calls gives the same states.
///
/// \code
///   std::unique_ptr<deck::sim::VehicleModel> uav = ...;   // kinematic or quadrotor
///   deck::sim::VehicleState s0;
///   s0.p_w_m = {0.0, 0.0, -4.0};                            // hover 4 m above the ground
///   uav->Reset(s0);
///   deck::sim::VelocitySetpoint sp;
///   sp.v_control_m_s = {3.0, 0.0, 0.0};                     // 3 m/s forward
///   deck::sim::VehicleEnvironment env;                      // no wind
///   for (int i = 0; i < 300; ++i) uav->Step(sp, env, 1.0 / 300.0);
///   Eigen::Vector3d v = uav->state().v_w_m_s;
/// \endcode
#pragma once

#include <cmath>
#include <limits>
#include <string_view>

#include <Eigen/Core>
#include <Eigen/Geometry>

#include "deck/servo/frames.hpp"

namespace deck::sim {

/// The autopilot's input: a velocity and yaw-rate set-point in the levelled body (control)
/// frame, or the motors cut (after touchdown).
struct VelocitySetpoint {
  Eigen::Vector3d v_control_m_s = Eigen::Vector3d::Zero();  ///< FRD levelled, m/s
  double yaw_rate_rad_s = 0.0;                              ///< about world z (down), rad/s
  bool motors_off = false;
  /// Optional acceleration feed-forward in the same frame, m/s^2 (MAVLink
  /// SET_POSITION_TARGET_LOCAL_NED afx/afy/afz). Models with a velocity controller add it to
  /// their acceleration set-point; the kinematic model ignores it. Zero: none.
  Eigen::Vector3d a_ff_control_m_s2 = Eigen::Vector3d::Zero();
};

/// What the world does to the vehicle at this step.
struct VehicleEnvironment {
  Eigen::Vector3d wind_w_m_s = Eigen::Vector3d::Zero();  ///< air velocity in the world, m/s
  /// Height of the body origin above the surface straight below (deck, roof or ground), m;
  /// +inf when unknown. Used by models with ground effect.
  double height_above_surface_m = std::numeric_limits<double>::infinity();
  /// The camera gimbal's pitch to the horizon at this step, rad (NaN: unknown). Vehicle models
  /// ignore it; a vehicle side that reports the gimbal (an autopilot emulator) uses it.
  double gimbal_pitch_rad = std::numeric_limits<double>::quiet_NaN();
  /// The gimbal's joint angles relative to the airframe at this step (valid: known), rad: a
  /// vehicle side that reports the gimbal's full attitude composes them with the vehicle's.
  bool gimbal_joints_valid = false;
  GimbalAngles gimbal_joints_rad;
};

/// The vehicle's true state (the simulator derives odometry and sensor poses from it).
struct VehicleState {
  Eigen::Vector3d p_w_m = Eigen::Vector3d::Zero();               ///< body origin in the world, m
  Eigen::Vector3d v_w_m_s = Eigen::Vector3d::Zero();             ///< its velocity, world, m/s
  Eigen::Vector3d a_w_m_s2 = Eigen::Vector3d::Zero();            ///< its acceleration, world, m/s^2
  Eigen::Quaterniond q_w_body = Eigen::Quaterniond::Identity();  ///< R_w_body (FRD)
  Eigen::Vector3d omega_body_rad_s = Eigen::Vector3d::Zero();    ///< body rates, rad/s
  double yaw_rad = 0.0;  ///< heading (z-y-x Euler yaw of q_w_body, kept unwrapped), rad
};

/// A UAV model in the simulator's loop. See the file comment.
class VehicleModel {
 public:
  virtual ~VehicleModel() = default;
  /// Starts from `initial` (its acceleration and rates may be left zero).
  virtual void Reset(const VehicleState& initial) = 0;
  /// Advances by dt_s (> 0) with the set-point held constant over the step.
  virtual void Step(const VelocitySetpoint& sp, const VehicleEnvironment& env, double dt_s) = 0;
  virtual const VehicleState& state() const = 0;
  /// A short name for reports ("kinematic", "quadrotor", ...).
  virtual std::string_view name() const = 0;
  /// Collective thrust over weight (1 in hover), for traces; models without one return NaN.
  virtual double thrust_over_weight() const { return std::numeric_limits<double>::quiet_NaN(); }
};

/// Roll and pitch (z-y-x Euler angles) of `q_w_body`, rad. Exactly 0 for a yaw-only quaternion.
inline Eigen::Vector2d RollPitchOf(const Eigen::Quaterniond& q_w_body) {
  const double w = q_w_body.w(), x = q_w_body.x(), y = q_w_body.y(), z = q_w_body.z();
  const double roll = std::atan2(2.0 * (w * x + y * z), 1.0 - 2.0 * (x * x + y * y));
  const double sp = 2.0 * (w * y - z * x);
  const double pitch = std::asin(sp > 1.0 ? 1.0 : (sp < -1.0 ? -1.0 : sp));
  return {roll, pitch};
}

}  // namespace deck::sim
