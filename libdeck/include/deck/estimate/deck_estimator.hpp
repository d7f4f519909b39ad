/// \file
/// \brief Deck motion estimator: the deck's position relative to the UAV and its velocity and
/// acceleration in the odometry frame, from the tracked ring, the camera attitude, the nadir
/// laser and the odometry velocity, in a Kalman filter with propagated covariances.
///
/// State (12, world axes `w`, z down; deck/estimate/level_view.hpp):
///   p   deck centre minus the UAV's reference point (body origin, where the nadir laser is), m
///   v   deck velocity, m/s            a   deck acceleration, m/s^2
///   b   slowly varying camera attitude error (IMU tilt drift, gimbal encoder offset, heading
///       against the odometry frame), small world rotations about x, y, z, rad
/// Model: p' = v - v_uav, v' = a, a' = -a / tau + white noise (Singer manoeuvre model, per
/// axis; horizontal and vertical levels apart), b first-order Gauss-Markov. Treating a drifting
/// attitude error as white noise would let the filter average away an error that does not
/// average out (overconfident at close range); as a state, it is estimated where the laser
/// makes it observable and otherwise keeps the position covariance honest (the Schmidt idea,
/// estimated rather than considered). The UAV's own velocity v_uav is an *input*
/// (odometry), so the filter needs no model of the UAV and no absolute position; odometry
/// position drift does not enter. The yaw of the camera attitude must be in the same frame as
/// the odometry velocity (a constant yaw bias of that frame then rotates every estimate alike).
///
/// Measurements, each with its own covariance:
///  - ring ellipse -> DeckFix (level_view.hpp): the ring centre relative to the camera from the
///    de-rotated circle (range from the apparent size), covariance propagated from the
///    ellipse's pixel covariance and the attitude noise; + lever arm R_w_body t_body_cam;
///  - deck centre pixel only (close range: cross / square / AprilTag, no ring): a bearing, EKF
///    update through the projection;
///  - nadir laser range: ray along body +z from the body origin; on a level deck it measures
///    p_z = range * (R_w_body e_z)_z, taken only when the ray's predicted hit lies within
///    `laser_max_offset_m` of the deck centre and the innovation passes the gate.
/// Each update is gated on its normalised innovation squared (chi-square); a run of rejected
/// ring fixes restarts the filter on the newest one (the track jumped).
///
/// \code
///   deck::DeckEstimatorParams p;  p.ring_radius_m = 0.525;  p.t_body_cam_m = {0.1, 0.0, 0.1};
///   deck::DeckEstimator est(p);
///   est.SetVelocityPrior(v_nominal_w, 3.0);                // optional, before the first fix
///   // every camera frame (t_s: exposure time):
///   est.Predict(t_s, v_uav_w);                             // odometry velocity, world, m/s
///   if (track.status == deck::TrackStatus::kDetected)
///     est.UpdateEllipse(track.detection.ellipse, track.visible_fraction, R_w_cam, R_w_body);
///   // every laser sample: est.Predict(t_laser, v_uav_w); est.UpdateNadirRange(r, R_w_body);
///   const deck::DeckEstimate now = est.PredictAt(t_s + latency_s, v_uav_w);  // for control
///   if (now.valid) v_ff_w = now.v_deck_w_m_s;
/// \endcode
///
/// After construction no call allocates or throws (fixed-size Eigen; checked by
/// tests/unit/alloc_control_test.cpp). Not thread-safe; one instance per deck.
#pragma once

#include <string>

#include <Eigen/Core>

#include "deck/core/camera.hpp"
#include "deck/core/ellipse.hpp"
#include "deck/estimate/level_view.hpp"

namespace deck {

struct DeckEstimatorParams {
  CameraIntrinsics K{380.0, 380.0, 320.0, 180.0, 640, 360};  ///< undistorted pinhole, px
  /// Radius of the circle the tracked ellipse is the image of (outer edge of the black ring),
  /// m, > 0. The MBZIRC deck of the simulator: 0.525.
  double ring_radius_m = 0.6;
  /// Camera centre in the body frame (FRD), m: the gimbal's lever arm.
  Eigen::Vector3d t_body_cam_m{0.10, 0.0, 0.10};
  /// Pixel noise of a ring detection (used by UpdateEllipse without a covariance).
  EllipseNoiseParams ellipse_noise;
  /// How a ring image becomes a position fix (level_view.hpp; the fit is the more precise).
  DeckFixMethod fix_method = DeckFixMethod::kLevelCircleFit;
  /// Camera attitude error as small world rotations about x, y (tilt: IMU roll and pitch plus
  /// gimbal encoder) and z (heading relative to the odometry frame), rad, >= 0: the white part
  /// (frame to frame) ...
  Eigen::Vector3d attitude_sigma_rad{0.005, 0.005, 0.003};
  /// ... and the slowly varying part (a state, 1-sigma, rad, >= 0) with its correlation time,
  /// s, > 0. An EKF2-grade IMU drifts by about 0.5 deg over tens of seconds.
  Eigen::Vector3d attitude_bias_sigma_rad{0.01, 0.01, 0.01};
  double attitude_bias_tau_s = 10.0;
  /// Nadir laser: range noise, m, > 0; a reading is used only when its predicted hit point is
  /// within this distance of the deck centre (horizontally), m, > 0 (the ring radius or the
  /// flat roof around the deck).
  double laser_sigma_m = 0.03;
  double laser_max_offset_m = 0.75;
  /// Deck manoeuvres (Singer model): acceleration 1-sigma, m/s^2, > 0, horizontal (braking,
  /// accelerating, cornering) and vertical (road slope, suspension), and its correlation time,
  /// s, > 0. Raise them for a vehicle that brakes harder.
  double accel_sigma_m_s2 = 2.0;
  double vertical_accel_sigma_m_s2 = 0.1;
  double accel_tau_s = 1.0;
  /// Odometry velocity error, 1-sigma, m/s, >= 0, and its correlation time, s, > 0: it drives
  /// the relative position as a random walk of spectral density 2 sigma^2 tau.
  double odom_velocity_sigma_m_s = 0.05;
  double odom_velocity_tau_s = 0.5;
  /// Initial deck velocity when no prior is set (SetVelocityPrior): zero with this 1-sigma,
  /// m/s, > 0 (covers a vehicle up to about twice this speed), and initial acceleration
  /// 1-sigma, m/s^2, > 0.
  double init_velocity_sigma_m_s = 15.0;
  double init_accel_sigma_m_s2 = 2.0;
  /// Gates on the normalised innovation squared: ring fix (3 dof; 16.3 = chi2 0.999), centre
  /// bearing (2 dof; 13.8), laser (1 dof; 10.8). > 0.
  double gate_fix_chi2 = 16.27;
  double gate_bearing_chi2 = 13.82;
  double gate_laser_chi2 = 10.83;
  /// This many consecutive gated-out ring fixes restart the filter on the last one, >= 1.
  int max_rejected_fixes = 4;
  /// A restart after a loss (coasting past max_coast_s, or a jump) keeps the coasted velocity
  /// and its covariance instead of the prior (a fast deck out of the detector's range for a few
  /// seconds is still moving at about that speed when seen again).
  bool keep_velocity_on_reacquire = true;
  /// Without a ring or centre update for this long the estimate is lost (valid false), s, > 0.
  double max_coast_s = 1.5;
  /// Longest prediction step (a larger time jump is predicted in steps of this), s, > 0.
  double max_dt_s = 0.1;
  bool IsValid(std::string* why) const;
};

/// Outcome of one update.
enum class EstimatorUpdate {
  kAccepted = 0,
  kInitialized,     ///< the filter (re)started on this ring fix
  kReinitialized,   ///< restarted after max_rejected_fixes gated-out fixes
  kGated,           ///< innovation beyond the gate: measurement ignored
  kNotInitialized,  ///< no ring fix yet (centre and laser updates need one)
  kOutOfDeck,       ///< laser: predicted hit point off the deck
  kInvalidInput,    ///< non-finite or degenerate input (e.g. ring seen above the horizon)
};
const char* ToString(EstimatorUpdate u);

struct EstimatorUpdateResult {
  EstimatorUpdate status = EstimatorUpdate::kInvalidInput;
  double nis = 0.0;  ///< normalised innovation squared (0 when not computed)
  int dof = 0;       ///< its degrees of freedom
  bool used() const {
    return status == EstimatorUpdate::kAccepted || status == EstimatorUpdate::kInitialized ||
           status == EstimatorUpdate::kReinitialized;
  }
};

using EstimatorCovariance = Eigen::Matrix<double, 9, 9>;

/// The estimate at one time.
struct DeckEstimate {
  /// The filter has started (on a ring fix): the state below is a prediction at least.
  bool initialized = false;
  /// Initialised, and a ring or centre update within max_coast_s.
  bool valid = false;
  double t_s = 0.0;
  Eigen::Vector3d p_rel_w_m = Eigen::Vector3d::Zero();      ///< deck - UAV reference, world, m
  Eigen::Vector3d v_deck_w_m_s = Eigen::Vector3d::Zero();   ///< deck velocity, world, m/s
  Eigen::Vector3d a_deck_w_m_s2 = Eigen::Vector3d::Zero();  ///< deck acceleration, world
  /// Deck velocity minus the UAV's (the odometry velocity last given), world, m/s.
  Eigen::Vector3d v_rel_w_m_s = Eigen::Vector3d::Zero();
  EstimatorCovariance covariance = EstimatorCovariance::Zero();  ///< of (p, v, a)
  /// The estimated slowly varying camera attitude error (state b), rad, and its 1-sigma.
  Eigen::Vector3d attitude_bias_rad = Eigen::Vector3d::Zero();
  Eigen::Vector3d attitude_bias_sigma_rad = Eigen::Vector3d::Zero();
  double tracked_s = 0.0;       ///< time since the filter (re)started, s
  double since_vision_s = 0.0;  ///< time since the last ring or centre update, s
  /// Height of the UAV reference above the deck, m (p_rel z; z is down).
  double height_above_deck_m() const { return p_rel_w_m.z(); }
  /// 1-sigma of the horizontal position and velocity (sqrt of the larger eigenvalue), m, m/s.
  double position_sigma_m() const;
  double velocity_sigma_m_s() const;
};

struct DeckEstimatorCounters {
  int predictions = 0;
  int fixes = 0, fixes_gated = 0, centers = 0, centers_gated = 0;
  int lasers = 0, lasers_gated = 0, lasers_off_deck = 0;
  int initializations = 0, reinitializations = 0, invalid_inputs = 0;
};

class DeckEstimator {
 public:
  /// Params must be valid (DECK_ENSURE).
  explicit DeckEstimator(const DeckEstimatorParams& params = DeckEstimatorParams());

  /// Prior deck velocity for the next (re)initialisation (e.g. a nominal road speed along the
  /// road), world, m/s, and its 1-sigma (> 0). Without one: zero, init_velocity_sigma_m_s.
  void SetVelocityPrior(const Eigen::Vector3d& v_w_m_s, double sigma_m_s) noexcept;
  void ClearVelocityPrior() noexcept;

  /// Propagates to t_s with the UAV's odometry velocity at t_s (world, m/s; the position input
  /// is the trapezoid of the last and this velocity). A time not after the last is a no-op
  /// (the velocity is still recorded). Returns false on a non-finite input.
  bool Predict(double t_s, const Eigen::Vector3d& v_uav_w_m_s) noexcept;

  /// Ring ellipse (px) at the last predicted time, its covariance from the noise model (with the
  /// visible fraction, deck::VisibleFraction) or given, the camera attitude R_w_cam and the body
  /// attitude R_w_body (for the lever arm).
  EstimatorUpdateResult UpdateEllipse(const Ellipse& e_px, double visible_fraction,
                                      const Eigen::Matrix3d& R_w_cam,
                                      const Eigen::Matrix3d& R_w_body) noexcept;
  EstimatorUpdateResult UpdateEllipse(const Ellipse& e_px, const EllipseCov& cov_px,
                                      const Eigen::Matrix3d& R_w_cam,
                                      const Eigen::Matrix3d& R_w_body) noexcept;
  /// Deck centre pixel alone (isotropic 1-sigma sigma_px > 0), a bearing update (needs an
  /// initialised filter: the range comes from the state and the laser).
  EstimatorUpdateResult UpdateCenter(double u_px, double v_px, double sigma_px,
                                     const Eigen::Matrix3d& R_w_cam,
                                     const Eigen::Matrix3d& R_w_body) noexcept;
  /// Nadir laser range (m, along body +z from the body origin; NaN = no return).
  EstimatorUpdateResult UpdateNadirRange(double range_m, const Eigen::Matrix3d& R_w_body) noexcept;

  /// The estimate at the last predicted time.
  DeckEstimate estimate() const noexcept;
  /// Extrapolated to t_s >= the last time (e.g. when the command will act), the UAV keeping the
  /// velocity v_uav_w_m_s; the filter is not changed. Earlier t_s: estimate().
  DeckEstimate PredictAt(double t_s, const Eigen::Vector3d& v_uav_w_m_s) const noexcept;

  bool initialized() const noexcept { return initialized_; }
  /// Forgets the track (and the prior).
  void Reset() noexcept;
  const DeckEstimatorCounters& counters() const noexcept { return counters_; }
  const DeckEstimatorParams& params() const noexcept { return p_; }

 private:
  static constexpr int kN = 12;
  using VecN = Eigen::Matrix<double, kN, 1>;
  using MatN = Eigen::Matrix<double, kN, kN>;
  void PredictStep(double dt, const Eigen::Vector3d& v_uav_mean);
  void Initialize(const Eigen::Vector3d& p, const Eigen::Matrix3d& R, const Eigen::Matrix3d& G);
  template <int M>
  EstimatorUpdateResult Correct(const Eigen::Matrix<double, M, 1>& innovation,
                                const Eigen::Matrix<double, M, kN>& H,
                                const Eigen::Matrix<double, M, M>& R, double gate);

  DeckEstimatorParams p_;
  VecN x_ = VecN::Zero();
  MatN P_ = MatN::Zero();
  bool initialized_ = false;
  bool have_time_ = false;
  double t_s_ = 0.0;
  double t_init_s_ = 0.0;
  double t_vision_s_ = 0.0;
  Eigen::Vector3d v_uav_ = Eigen::Vector3d::Zero();
  bool have_prior_ = false;
  Eigen::Vector3d prior_v_ = Eigen::Vector3d::Zero();
  double prior_sigma_ = 0.0;
  int rejected_run_ = 0;
  DeckEstimatorCounters counters_;
};

}  // namespace deck
