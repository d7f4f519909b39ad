/// \file
/// \brief The estimator-driven landing mission ("ours"): search, rendezvous, soft descent,
/// go-around and retry, contact. It sequences deck::ComputeGuidance on a deck::DeckEstimate
/// and points the gimbal at the estimated deck. Kept apart from the paper's deck::Mission
/// (deck/mission/mission.hpp) so that both run side by side (`--controller paper|ours`).
///
///   SEARCH --estimate tracked min_track_s--> APPROACH --in the cone align_hold_s--> DESCEND
///   (SEARCH with a laser event and a prior speed: the laser hand-off accelerates meanwhile)
///   DESCEND --contact (nadir laser, or the estimate without one)--> LANDED (motors off)
///   DESCEND --above the commit height: vision lost, off the cone, unsafe altitude--> GO_AROUND
///   GO_AROUND --climbed back, in the cone align_hold_s--> DESCEND (attempts counted)
///   APPROACH/GO_AROUND --no track for lost_search_s--> SEARCH (hover, wait for the deck)
///   any --max_attempts descents, or max_mission_s since the first track--> ABORT (climb)
///
/// Below guidance.commit_height_m the descent is committed: a lost ring there (it overfills the
/// image near the deck) is bridged by the estimator's prediction and the nadir laser for at
/// most max_blind_s. Away from the deck the odometry altitude never goes below min_altitude_m
/// (the estimate's height above the deck can drift while the deck is out of view). Time is
/// injected; nothing reads a clock.
///
/// \code
///   deck::RendezvousMission mission(deck::RendezvousMissionParams{});
///   // every frame, after the estimator's updates:
///   deck::RendezvousMissionInput in;
///   in.t_s = t;  in.estimate = estimator.PredictAt(t + latency_s, v_uav_w);
///   in.v_uav_w_m_s = v_uav_w;  in.yaw_rad = yaw_odom;  in.altitude_m = -p_odom_w.z();
///   in.nadir_range_m = lasers[deck::kNadirLaser];
///   const deck::RendezvousMissionOutput& out = mission.Step(in);
///   send_velocity(out.v_body_m_s, out.yaw_rate_rad_s);  send_gimbal_pitch(out.gimbal_pitch_rad);
///   if (out.motors_off) stop_motors();
/// \endcode
///
/// Not thread-safe; no allocation, no exceptions.
#pragma once

#include <limits>
#include <string>

#include <Eigen/Core>

#include "deck/guidance/rendezvous.hpp"

namespace deck {

enum class LandingState { kSearch, kApproach, kDescend, kGoAround, kLanded, kAbort };
enum class GoAroundReason {
  kNone,
  kLost,          ///< no ring or centre update for lost_goaround_s above the commit height
  kOffCone,       ///< horizontal error beyond go_around_cone_factor x the cone
  kUnsafeHeight,  ///< odometry altitude below min_altitude_m and not over the deck
  kBlindTooLong,  ///< committed, but without vision for max_blind_s
};
enum class LandingAbortReason {
  kNone,
  kTooManyAttempts,  ///< max_attempts descents ended in a go-around
  kTimeBudget,       ///< max_mission_s since the first track
  kCommanded,        ///< RequestAbort()
};
const char* ToString(LandingState s);
const char* ToString(GoAroundReason r);
const char* ToString(LandingAbortReason r);

struct RendezvousMissionParams {
  RendezvousParams guidance;
  /// Laser hand-off (optional): on a passing-vehicle event (deck::PassingVehicleDetector) in
  /// SEARCH with a prior deck velocity (RendezvousMissionInput::v_prior_w_m_s, e.g. a nominal
  /// road speed), accelerate along it so that a deck `deck_behind_at_trigger_m` behind the
  /// sensed point arrives under the UAV when the UAV reaches the prior speed: acceleration
  /// min(accel_m_s2, v^2 / (2 deck_behind_at_trigger_m)). The camera then acquires the deck
  /// at a small relative speed instead of the full vehicle speed. Off without a prior.
  bool laser_start = true;
  double deck_behind_at_trigger_m = 2.2;  ///< m, > 0 (the lasers see the cab first)
  double laser_start_accel_m_s2 = 4.0;    ///< the UAV's usable acceleration, m/s^2, > 0
  /// The estimate must have been tracked this long before the approach starts, s, >= 0.
  double min_track_s = 0.1;
  /// In the cone (error and relative speed) this long before descending, s, >= 0.
  double align_hold_s = 0.15;
  /// Go-around when, below go_around_check_height_m, the horizontal error exceeds this factor
  /// times the cone radius, > 1; ...
  double go_around_cone_factor = 2.0;
  double go_around_check_height_m = 1.5;  ///< ... m, > 0
  /// Go-around when no vision update came for this long above the commit height, s, > 0.
  double lost_goaround_s = 0.5;
  /// Committed descent: without vision for this long it goes around all the same, s, > 0.
  double max_blind_s = 2.5;
  /// APPROACH / GO_AROUND without any vision for this long: back to SEARCH, s, > 0 (the
  /// estimate is followed blind until then: a fast deck may run out of the detector's range
  /// while the UAV accelerates).
  double lost_search_s = 10.0;
  int max_attempts = 4;         ///< descents allowed (the first plus go-arounds), >= 1
  double max_mission_s = 60.0;  ///< from the first track, s, > 0
  /// Contact: nadir laser range at or below this (the laser's height above the feet plus a
  /// margin: cutting the motors above the deck drops the UAV, from 5 cm at 1 m/s) on
  /// contact_confirm consecutive steps, m, > 0. Without a laser reading, the estimate's height
  /// at or below guidance.contact_height_m + contact_estimate_margin_m counts.
  double contact_range_m = 0.17;
  int contact_confirm = 2;  ///< >= 1
  double contact_estimate_margin_m = 0.01;
  /// Odometry altitude (above ground) floor away from the deck, m, >= 0. "Away" is the
  /// estimate's horizontal error above 1 m, or the nadir laser seeing the ground (its range
  /// within ground_margin_m of the altitude, m, > 0): a drifting estimate can place the deck
  /// under the UAV when it is not.
  double min_altitude_m = 1.0;
  double ground_margin_m = 0.5;
  double abort_climb_m_s = 1.0;  ///< climb in ABORT, m/s, > 0
  /// Position hold while waiting (SEARCH), when the input carries an odometry position
  /// (RendezvousMissionInput::p_uav_w_m): a zero-velocity hover walks off the road in wind and
  /// turbulence before the vehicle comes. The hold point is where SEARCH was entered; the
  /// command is -gain x (p - hold), at most hold_max_speed_m_s. During the laser hand-off only
  /// the cross-track part (perpendicular to the prior velocity) is held. 0 disables. 1/s, >= 0.
  double hold_gain_1_s = 0.0;
  double hold_max_speed_m_s = 2.0;  ///< m/s, > 0
  // --- gimbal (pitch-only, relative to the horizon) ---
  double search_pitch_rad = -1.5;  ///< while no estimate: nearly straight down
  /// Below this height of the camera above the deck, with the horizontal error under
  /// look_down_error_m, the gimbal looks straight down (min_pitch_rad), where a close-range
  /// detector sees the deck's centre; otherwise it aims at the estimated deck. m, >= 0.
  double look_down_height_m = 1.0;
  double look_down_error_m = 0.25;
  double min_pitch_rad = -1.5707963267948966;
  double max_pitch_rad = 0.35;
  /// Camera centre in the body frame (the gimbal's lever arm), m.
  Eigen::Vector3d t_body_cam_m{0.10, 0.0, 0.10};
  bool IsValid(std::string* why) const;
};

struct RendezvousMissionInput {
  double t_s = 0.0;                                       ///< injected monotonic time, s
  DeckEstimate estimate;                                  ///< predicted to when the command acts
  Eigen::Vector3d v_uav_w_m_s = Eigen::Vector3d::Zero();  ///< odometry velocity, world
  double yaw_rad = 0.0;                                   ///< odometry yaw
  double altitude_m = std::numeric_limits<double>::quiet_NaN();     ///< above ground; NaN: none
  double nadir_range_m = std::numeric_limits<double>::quiet_NaN();  ///< NaN: no reading
  bool laser_triggered = false;  ///< deck::PassingVehicleDetector's latched event
  /// Prior deck velocity for the laser hand-off (world, m/s); NaN: none.
  Eigen::Vector3d v_prior_w_m_s =
      Eigen::Vector3d::Constant(std::numeric_limits<double>::quiet_NaN());
  /// Odometry position of the UAV (world, m), for the position hold while waiting
  /// (RendezvousMissionParams::hold_gain_1_s); NaN: none (a zero-velocity hover).
  Eigen::Vector3d p_uav_w_m = Eigen::Vector3d::Constant(std::numeric_limits<double>::quiet_NaN());
};

struct RendezvousMissionOutput {
  LandingState state = LandingState::kSearch;
  LandingState previous = LandingState::kSearch;
  bool transitioned = false;
  bool input_rejected = false;  ///< non-finite or decreasing time: previous command repeated
  Eigen::Vector3d v_body_m_s = Eigen::Vector3d::Zero();  ///< levelled body frame, m/s
  double yaw_rate_rad_s = 0.0;
  bool motors_off = false;
  double gimbal_pitch_rad = -1.5;  ///< pitch set-point (relative to the horizon), rad
  GuidanceCommand guidance;        ///< the guidance step behind the command (diagnostics)
  int attempts = 0;                ///< descents started
  int go_arounds = 0;
  GoAroundReason last_go_around = GoAroundReason::kNone;
  LandingAbortReason abort_reason = LandingAbortReason::kNone;
  double time_in_state_s = 0.0;
  double t_first_track_s = -1.0;  ///< when SEARCH first left, s; -1 before
  double t_laser_start_s = -1.0;  ///< when the laser hand-off started, s; -1: not started
};

class RendezvousMission {
 public:
  /// Params must be valid (DECK_ENSURE).
  explicit RendezvousMission(const RendezvousMissionParams& params = RendezvousMissionParams());
  const RendezvousMissionOutput& Step(const RendezvousMissionInput& in) noexcept;
  void RequestAbort() noexcept { abort_requested_ = true; }
  void Reset() noexcept;
  LandingState state() const noexcept { return out_.state; }
  const RendezvousMissionOutput& last() const noexcept { return out_; }
  const RendezvousMissionParams& params() const noexcept { return p_; }

 private:
  void Enter(LandingState s, double t_s);
  RendezvousMissionParams p_;
  RendezvousMissionOutput out_;
  bool started_ = false;
  bool abort_requested_ = false;
  double last_t_s_ = 0.0;
  double t_enter_s_ = 0.0;
  double t_in_cone_s_ = -1.0;  // when the current in-cone run began, -1: not in the cone
  int contact_run_ = 0;        // consecutive steps with the contact condition
  Eigen::Vector2d integral_m_s_ = Eigen::Vector2d::Zero();  // integral correction, world
  bool hold_set_ = false;                                   // the SEARCH hold point is set
  Eigen::Vector2d hold_w_m_ = Eigen::Vector2d::Zero();      // SEARCH hold point, world
};

}  // namespace deck
