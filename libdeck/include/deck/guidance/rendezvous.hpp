/// \file
/// \brief Rendezvous and landing guidance on the deck estimate: bring the UAV alongside the
/// deck at the deck's speed, brake the closing speed, descend softly inside a cone, climb
/// away for a go-around. Pure functions of the estimate; the state machine that sequences
/// them is deck::RendezvousMission (deck/guidance/landing_mission.hpp).
///
/// Horizontal (every phase): v = v_deck + a_deck * accel_feedforward_s + u(e), where e is the
/// horizontal offset from the UAV to its target point over the deck and u the closing
/// velocity along e, |u| = min(k d, s_b(d), u_max) for d = |e|: proportional near the target,
/// and never faster than what braking at a_b can stop at the target allowing for the UAV's
/// response lag tau (s_b = -a_b tau + sqrt((a_b tau)^2 + 2 a_b d); the "square-root
/// controller" of ArduPilot's position loop with a lag margin), so the relative speed is zero
/// on arrival instead of an overshoot past the deck. The target point trails the deck centre
/// by approach_behind_m along its direction of travel at the approach height and moves onto
/// the centre as the UAV descends (a glide from behind and above: the forward-looking camera
/// keeps the deck ahead and below). Vertical, by phase:
///  - kApproach: hold approach height above the deck (raised for a far deck so that the camera
///    sees it at least view_elevation_rad below the horizon: a grazing ring is undetectable);
///  - kDescend: descend while inside the cone (horizontal error <= r0 + slope h, relative
///    speed <= align_speed + align_speed_slope h) at the profile speed
///    min(descent_speed, contact_speed + flare_gain (h_lead - contact_height)), slowed by
///    1 - (d / r)^2 towards the cone's edge; h_lead is the height the UAV will have when its
///    velocity loop (lag descent_lead_s) reaches the command, so the contact speed is met at
///    contact; outside the cone, hold the height (the descent resumes when back inside);
///  - kGoAround: climb to the approach height at climb_speed, still closing horizontally.
/// Velocities are in the world frame `w` of the estimate (z down) and, rotated by the odometry
/// yaw, in the levelled body frame of deck/servo/frames.hpp.
///
/// \code
///   deck::RendezvousParams rp;                                     // defaults: 1.0 m/s gear
///   deck::DeckEstimate est = estimator.PredictAt(t + latency, v_uav_w);
///   deck::GuidanceInput in;
///   in.estimate = est;  in.v_uav_w_m_s = v_uav_w;  in.yaw_rad = yaw_odom;
///   deck::GuidanceCommand c = deck::ComputeGuidance(rp, deck::GuidancePhase::kDescend, in);
///   send_velocity(c.v_body_m_s, c.yaw_rate_rad_s);
/// \endcode
///
/// No allocation, no exceptions.
#pragma once

#include <string>

#include <Eigen/Core>

#include "deck/estimate/deck_estimator.hpp"

namespace deck {

struct RendezvousParams {
  // --- horizontal ---
  /// Closing gain near the target, 1/s, > 0 (keep gain x response_lag_s below about 0.8).
  double position_gain_1_s = 1.8;
  /// Braking deceleration the closing speed must allow, m/s^2, > 0. Keep it well below the
  /// UAV's acceleration limit (about 6 m/s^2 at 35 deg tilt) so the velocity loop can follow.
  double brake_accel_m_s2 = 2.5;
  /// The UAV's horizontal response lag (velocity loop + command latency), s, >= 0.
  double response_lag_s = 0.4;
  /// Largest closing speed relative to the deck, m/s, > 0.
  double max_closing_speed_m_s = 8.0;
  /// The deck's estimated acceleration is fed forward times this (the UAV's velocity-loop lag
  /// plus the command latency), s, >= 0.
  double accel_feedforward_s = 0.35;
  /// Target point: the body origin this far from the deck centre (deck-centred, world axes,
  /// horizontal), m. Zero lands on the centre.
  Eigen::Vector2d target_offset_m = Eigen::Vector2d::Zero();
  /// ... plus this far behind the deck (against its velocity) at the approach height, shrinking
  /// linearly to 0 at contact height, m, >= 0 (only when the deck moves faster than 1 m/s): a
  /// margin against overshooting the deck, which a forward-looking camera then cannot see.
  double approach_behind_m = 0.3;
  /// Integral action on the horizontal error near the target (takes out the velocity loop's
  /// tracking error of a slowly accelerating deck), 1/s^2, >= 0; applied by
  /// deck::RendezvousMission through GuidanceInput::v_integral_w_m_s, within
  /// +-max_integral_m_s, and accumulated only within integral_radius_m of the target.
  double integral_gain_1_s2 = 0.4;
  double max_integral_m_s = 0.5;
  double integral_radius_m = 0.5;
  /// The integrator leaks with this time constant (no wind-up over a long approach), s, > 0.
  double integral_leak_s = 3.0;
  // --- vertical ---
  /// Height of the body origin above the deck while approaching, m, > contact_height_m.
  double approach_height_m = 2.0;
  /// Keep a far deck at least this far below the camera's horizon, rad, [0, 1.2): the
  /// approach height grows to d tan(this) for a deck d metres away, up to max_approach_height_m.
  double view_elevation_rad = 0.26;
  double max_approach_height_m = 5.0;  ///< m, >= approach_height_m
  double height_gain_1_s = 1.2;        ///< height hold gain, 1/s, > 0
  double climb_speed_m_s = 1.5;        ///< go-around / approach climb limit, m/s, > 0
  /// Descent cone: the horizontal error allowed to keep descending at height h above the deck
  /// is cone_radius_m + cone_slope * h, m; > 0 and >= 0.
  double cone_radius_m = 0.10;
  double cone_slope = 0.25;
  /// Above this height the descent slows towards the cone's edge (1 - (d / r)^2); below it the
  /// profile speed holds whatever the error (a slowdown there makes the UAV float just above
  /// the deck), m, >= 0.
  double cone_slowdown_above_m = 0.5;
  /// Below this height the descent is committed: it continues at the profile speed outside the
  /// cone too (holding the height there leaves the UAV floating over a deck that slips away;
  /// deck::RendezvousMission does not go around below it), m, >= 0.
  double commit_height_m = 0.5;
  /// Relative horizontal speed allowed while descending at height h: align_speed_m_s +
  /// align_speed_slope_1_s * h, m/s, > 0 and >= 0.
  double align_speed_m_s = 0.4;
  double align_speed_slope_1_s = 0.3;
  /// Descent speed profile: min(descent_speed_m_s, contact_speed_m_s + flare_gain_1_s (h -
  /// contact_height_m)), m/s. contact_speed_m_s must be below the landing gear's limit
  /// (default 1.0 m/s) with margin for the velocity loop's lag.
  double descent_speed_m_s = 1.5;
  double contact_speed_m_s = 0.4;
  double flare_gain_1_s = 1.0;
  /// The vertical velocity loop's lag (plus latency) the profile leads by, s, >= 0.
  double descent_lead_s = 0.3;
  /// Height of the body origin above the deck at contact (legs), m, > 0.
  double contact_height_m = 0.15;
  // --- yaw and limits ---
  /// Turn the nose towards the deck's direction of travel (so that a forward-looking camera
  /// sees the deck ahead), rate = gain * heading error; 0 disables. 1/s, >= 0.
  double yaw_gain_1_s = 0.8;
  double max_horizontal_m_s = 17.0;  ///< output limits (paper Table 1), m/s, > 0
  double max_vertical_m_s = 4.0;
  double max_yaw_rate_rad_s = 1.0;
  bool IsValid(std::string* why) const;
};

enum class GuidancePhase { kApproach, kDescend, kGoAround };
const char* ToString(GuidancePhase p);

struct GuidanceInput {
  DeckEstimate estimate;  ///< predicted to when the command acts (DeckEstimator::PredictAt)
  Eigen::Vector3d v_uav_w_m_s = Eigen::Vector3d::Zero();  ///< odometry velocity, world
  double yaw_rad = 0.0;                                   ///< odometry yaw (world frame)
  /// Integral correction added to the horizontal command (the caller's integrator of the
  /// horizontal error times integral_gain_1_s2), world, m/s.
  Eigen::Vector2d v_integral_w_m_s = Eigen::Vector2d::Zero();
};

struct GuidanceCommand {
  bool ok = false;  ///< false: the estimate was not initialised or not finite (hold)
  Eigen::Vector3d v_w_m_s = Eigen::Vector3d::Zero();     ///< world frame, m/s
  Eigen::Vector3d v_body_m_s = Eigen::Vector3d::Zero();  ///< levelled body frame, m/s
  double yaw_rate_rad_s = 0.0;
  // --- diagnostics ---
  Eigen::Vector2d error_w_m = Eigen::Vector2d::Zero();  ///< target - UAV, horizontal, world
  double horizontal_error_m = 0.0;                      ///< |target - UAV| horizontally, m
  double height_above_deck_m = 0.0;                     ///< the estimate's, m
  double relative_speed_m_s = 0.0;                      ///< |v_uav - v_deck| horizontally, m/s
  double cone_radius_m = 0.10;                          ///< allowed error at this height, m
  bool in_cone = false;          ///< error and relative speed allow descending
  double target_height_m = 0.0;  ///< the height the vertical law aims at, m
  bool saturated = false;
};

/// The closing velocity for a horizontal error e (target - UAV), m/s (see file comment).
Eigen::Vector2d ClosingVelocity(const RendezvousParams& p, const Eigen::Vector2d& error_m);
/// The descent speed (positive down) at height h above the deck (profile only, no lead), m/s.
double DescentSpeed(const RendezvousParams& p, double height_m);
/// The horizontal target offset from the deck centre at height h for a deck moving at v_deck
/// (target_offset_m and the approach_behind_m glide), m.
Eigen::Vector2d TargetOffset(const RendezvousParams& p, double height_m,
                             const Eigen::Vector2d& v_deck_m_s);
/// The approach height for a deck at horizontal distance d, m.
double ApproachHeight(const RendezvousParams& p, double distance_m);
/// One guidance step.
GuidanceCommand ComputeGuidance(const RendezvousParams& p, GuidancePhase phase,
                                const GuidanceInput& in);

/// Pitch set-point that points a pitch-only gimbal's optical axis at the estimated deck:
/// atan2(-z, x) of the deck relative to the camera in the levelled body frame, clamped to
/// [min_pitch_rad, max_pitch_rad] (directly above or behind the deck: min_pitch_rad, looking
/// down). `p_rel_w_m`: deck - body origin (world); `t_body_cam_m`: the lever arm.
double GimbalAimPitch(const Eigen::Vector3d& p_rel_w_m, double yaw_rad,
                      const Eigen::Vector3d& t_body_cam_m, double min_pitch_rad,
                      double max_pitch_rad);

}  // namespace deck
