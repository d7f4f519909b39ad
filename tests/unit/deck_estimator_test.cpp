// Deck estimator: the level view (exact de-rotation, covariance against Monte Carlo), the filter's
// mechanics, and its accuracy and consistency on analytic truck passes
// (tests/support/analytic_pass).
#include "deck/estimate/deck_estimator.hpp"

#include <gtest/gtest.h>

#include <Eigen/Dense>
#include <Eigen/Geometry>
#include <algorithm>
#include <cmath>
#include <cstdio>
#include <random>
#include <vector>

#include "analytic_pass.hpp"
#include "deck/servo/ibvs.hpp"

namespace deck {
namespace {

constexpr double kPi = 3.14159265358979323846;
const CameraIntrinsics kK{380.0, 380.0, 320.0, 180.0, 640, 360};
constexpr double kR = 0.525;

// Image of a level ring at p_deck (world) from a camera at p_cam with attitude R_w_cam.
bool Image(const Eigen::Vector3d& p_cam, const Eigen::Matrix3d& R_w_cam,
           const Eigen::Vector3d& p_deck, Ellipse* e) {
  Pose3 T;
  const Eigen::Matrix3d Rcw = R_w_cam.transpose();
  const Eigen::Vector3d t = Rcw * (p_deck - p_cam);
  for (int r = 0; r < 3; ++r) {
    for (int c = 0; c < 3; ++c) T.R[3 * r + c] = Rcw(r, c);
    T.t[r] = t(r);
  }
  return ProjectCircle(kK, T, kR, e);
}

double Median(std::vector<double> v) {
  if (v.empty()) return NAN;
  std::sort(v.begin(), v.end());
  return v[v.size() / 2];
}
double Quantile(std::vector<double> v, double q) {
  if (v.empty()) return NAN;
  std::sort(v.begin(), v.end());
  return v[std::min(v.size() - 1, static_cast<size_t>(q * v.size()))];
}

// --- level view ----------------------------------------------------------------------------

TEST(LevelView, DerotatedRingIsTheCircleOfTheDeckCentre) {
  std::mt19937 rng(1);
  std::uniform_real_distribution<double> U(-1.0, 1.0);
  int n = 0;
  for (int i = 0; i < 300; ++i) {
    const Eigen::Matrix3d R_w_body = BodyAttitude(0.5 * U(rng), 0.5 * U(rng), kPi * U(rng));
    const GimbalAngles g{0.0, -0.9 + 0.7 * U(rng), 0.0};
    const Eigen::Matrix3d R_w_cam = CameraAttitude(R_w_body, g);
    const Eigen::Vector3d p_cam(0, 0, -3.0 - 2.0 * std::abs(U(rng)));
    // A deck somewhere in the view.
    const Eigen::Vector3d ray = R_w_cam * Eigen::Vector3d(0.5 * U(rng), 0.3 * U(rng), 1.0);
    if (ray.z() < 0.15) continue;
    const Eigen::Vector3d p_deck = p_cam + ray * ((0.0 - p_cam.z()) / ray.z());
    Ellipse e;
    if (!Image(p_cam, R_w_cam, p_deck, &e)) continue;
    LevelCircle c;
    ASSERT_TRUE(DerotateEllipse(e, kK, R_w_cam, &c));
    const Eigen::Vector3d q = p_deck - p_cam;
    EXPECT_NEAR(c.x, q.x() / q.z(), 1e-7);
    EXPECT_NEAR(c.y, q.y() / q.z(), 1e-7);
    EXPECT_NEAR(c.radius, kR / q.z(), 1e-7);
    EXPECT_NEAR(c.axis_ratio, 1.0, 1e-5);
    DeckFix fix;
    ASSERT_TRUE(DeckFixFromEllipse(e, EllipseCov::Identity(), kK, R_w_cam,
                                   Eigen::Vector3d::Constant(0.01), kR, &fix));
    EXPECT_LT((fix.p_cam_deck_w_m - q).norm(), 1e-6 * q.norm());
    ++n;
  }
  EXPECT_GT(n, 150);
}

// The fix does not depend on how the camera is turned: the same deck seen with the gimbal at
// -20 and -85 degrees and the body rolled or pitched gives the same position.
TEST(LevelView, FixIsIndependentOfGimbalPitchAndBodyTilt) {
  const Eigen::Vector3d p_cam(0, 0, -2.5), p_deck(1.5, 0.3, 0.0);
  for (double pitch_deg : {-20.0, -45.0, -60.0, -85.0}) {
    for (double roll : {-0.3, 0.0, 0.25}) {
      for (double body_pitch : {-0.3, 0.0, 0.2}) {
        const Eigen::Matrix3d R_w_body = BodyAttitude(roll, body_pitch, 0.1);
        // Aim roughly at the deck: pitch joint = absolute pitch - body pitch.
        const double joint = pitch_deg * kPi / 180.0 - body_pitch;
        const Eigen::Matrix3d R_w_cam = CameraAttitude(R_w_body, GimbalAngles{0.0, joint, 0.0});
        Ellipse e;
        if (!Image(p_cam, R_w_cam, p_deck, &e)) continue;
        DeckFix fix;
        ASSERT_TRUE(DeckFixFromEllipse(e, EllipseCov::Identity(), kK, R_w_cam,
                                       Eigen::Vector3d::Zero(), kR, &fix));
        EXPECT_LT((fix.p_cam_deck_w_m - (p_deck - p_cam)).norm(), 1e-6)
            << pitch_deg << " " << roll << " " << body_pitch;
      }
    }
  }
}

// The propagated covariance is the spread of the fix under the modelled noise (Monte Carlo),
// near and far, above the deck and at a grazing view from behind.
TEST(LevelView, FixCovarianceMatchesMonteCarlo) {
  struct Geo {
    Eigen::Vector3d p_deck;
    double pitch_rad;
  };
  const Eigen::Vector3d p_cam(0, 0, -2.5);
  std::mt19937 rng(7);
  std::normal_distribution<double> N(0.0, 1.0);
  EllipseNoiseParams noise;
  const Eigen::Vector3d att(0.008, 0.008, 0.004);
  for (const Geo& g : {Geo{{0.3, 0.2, 0.0}, -1.45}, Geo{{3.0, 0.4, 0.0}, -0.72},
                       Geo{{7.0, -0.5, 0.0}, -0.35}, Geo{{1.2, 1.0, -1.2}, -0.6}}) {
    const Eigen::Matrix3d R_w_cam =
        CameraAttitude(BodyAttitude(0.05, -0.1, 0.0), GimbalAngles{0.0, g.pitch_rad + 0.1, 0.0});
    Ellipse e;
    ASSERT_TRUE(Image(p_cam, R_w_cam, g.p_deck, &e));
    const EllipseCov C = EllipseNoiseCovariance(e, noise);
    DeckFix fix;
    ASSERT_TRUE(DeckFixFromEllipse(e, C, kK, R_w_cam, att, kR, &fix));
    const int n = 4000;
    Eigen::Matrix3d S = Eigen::Matrix3d::Zero();
    Eigen::Vector3d mean = Eigen::Vector3d::Zero();
    std::vector<Eigen::Vector3d> xs;
    for (int i = 0; i < n; ++i) {
      Ellipse en = e;
      en.cx += std::sqrt(C(0, 0)) * N(rng);
      en.cy += std::sqrt(C(1, 1)) * N(rng);
      en.a += std::sqrt(C(2, 2)) * N(rng);
      en.b += std::sqrt(C(3, 3)) * N(rng);
      en.theta_rad += std::sqrt(C(4, 4)) * N(rng);
      const Eigen::Vector3d d(att(0) * N(rng), att(1) * N(rng), att(2) * N(rng));
      const Eigen::Matrix3d Rn =
          Eigen::AngleAxisd(d.norm(), d.normalized()).toRotationMatrix() * R_w_cam;
      DeckFix f;
      ASSERT_TRUE(DeckFixFromEllipse(en, C, kK, Rn, att, kR, &f));
      xs.push_back(f.p_cam_deck_w_m);
      mean += f.p_cam_deck_w_m / n;
    }
    for (const Eigen::Vector3d& x : xs) S += (x - mean) * (x - mean).transpose() / (n - 1);
    // Compare the spread along every axis and the total (trace).
    for (int k = 0; k < 3; ++k) {
      EXPECT_NEAR(std::sqrt(S(k, k)), std::sqrt(fix.cov_m2(k, k)),
                  0.12 * std::sqrt(fix.cov_m2(k, k)) + 1e-4)
          << "deck at " << g.p_deck.transpose() << " axis " << k;
    }
    EXPECT_LT((mean - fix.p_cam_deck_w_m).norm(), 0.05 + 0.3 * std::sqrt(S.trace()))
        << "bias of the fix at " << g.p_deck.transpose();
  }
}

// The two ways from a ring image to a position, on the views of analytic passes at 30 km/h
// (deck 3 m or more away: grazing views, where the minor axis is a few pixels): the weighted
// level-circle fit takes the range from the precise major axis and halves the error of the
// closed-form area radius; both covariances are honest (NEES about 3 for 3 dof).
TEST(LevelView, CircleFitIsMorePreciseThanTheAreaRadius) {
  test::AnalyticPassParams P;
  P.speed_m_s = 30.0 / 3.6;
  P.imu_tilt_white_rad = P.imu_tilt_drift_rad = P.encoder_sigma_rad = 0.0;  // pixels only
  std::vector<double> rel[2], nees[2];
  for (std::uint64_t seed = 1; seed <= 6; ++seed) {
    test::AnalyticPass pass(P, seed);
    while (pass.t() < 6.0) {
      const test::PassFrame f = pass.NextFrame();
      test::TruthPursuit(&pass, f, 2.0, 0.5);
      if (!f.ellipse_ok || f.p_rel_w().head<2>().norm() < 3.0) continue;
      const Eigen::Vector3d q = f.p_deck_w - (f.p_uav_w + pass.BodyW() * P.t_body_cam_m);
      for (int m = 0; m < 2; ++m) {
        DeckFix fix;
        ASSERT_TRUE(DeckFixFromEllipse(
            f.ellipse_px,
            EllipseNoiseCovariance(f.ellipse_px, EllipseNoiseParams(), f.visible_fraction), P.K,
            f.R_w_cam, Eigen::Vector3d::Zero(), P.ring_radius_m, &fix,
            m == 0 ? DeckFixMethod::kAreaRadius : DeckFixMethod::kLevelCircleFit));
        const Eigen::Vector3d e = fix.p_cam_deck_w_m - q;
        rel[m].push_back(e.norm() / q.norm());
        nees[m].push_back(e.dot(fix.cov_m2.ldlt().solve(e)));
      }
    }
  }
  ASSERT_GT(rel[0].size(), 100u);
  double mean_nees[2] = {0, 0};
  for (int m = 0; m < 2; ++m)
    for (double x : nees[m]) mean_nees[m] += x / nees[m].size();
  std::printf(
      "grazing views (%zu): relative range error median/p95: area radius %.3f/%.3f, "
      "circle fit %.3f/%.3f; mean NEES (3 dof) %.2f / %.2f\n",
      rel[0].size(), Median(rel[0]), Quantile(rel[0], 0.95), Median(rel[1]), Quantile(rel[1], 0.95),
      mean_nees[0], mean_nees[1]);
  EXPECT_LT(Median(rel[1]), 0.7 * Median(rel[0]));
  for (int m = 0; m < 2; ++m) {
    EXPECT_GT(mean_nees[m], 2.0) << m;
    EXPECT_LT(mean_nees[m], 4.5) << m;
  }
}

// --- the filter ----------------------------------------------------------------------------

DeckEstimatorParams PassParams() {
  DeckEstimatorParams p;
  p.ring_radius_m = kR;
  return p;
}

TEST(DeckEstimator, ParamsNameTheField) {
  std::string why;
  DeckEstimatorParams p;
  EXPECT_TRUE(p.IsValid(&why)) << why;
  p.ring_radius_m = 0;
  EXPECT_FALSE(p.IsValid(&why));
  EXPECT_NE(why.find("ring_radius_m"), std::string::npos);
  p = DeckEstimatorParams();
  p.ellipse_noise.axis_sigma_px = -1;
  EXPECT_FALSE(p.IsValid(&why));
  EXPECT_NE(why.find("axis_sigma_px"), std::string::npos);
  p = DeckEstimatorParams();
  p.max_rejected_fixes = 0;
  EXPECT_FALSE(p.IsValid(&why));
  EXPECT_NE(why.find("max_rejected_fixes"), std::string::npos);
}

TEST(DeckEstimator, RejectsBadInputWithoutChangingTheState) {
  DeckEstimator est(PassParams());
  const Eigen::Matrix3d R_w_cam = CameraAttitude(Eigen::Matrix3d::Identity(), {0, -kPi / 2, 0});
  EXPECT_FALSE(est.Predict(NAN, Eigen::Vector3d::Zero()));
  EXPECT_TRUE(est.Predict(0.0, Eigen::Vector3d::Zero()));
  EXPECT_EQ(est.UpdateNadirRange(2.0, Eigen::Matrix3d::Identity()).status,
            EstimatorUpdate::kNotInitialized);
  EXPECT_EQ(est.UpdateCenter(320, 200, 2.0, R_w_cam, Eigen::Matrix3d::Identity()).status,
            EstimatorUpdate::kNotInitialized);
  EXPECT_EQ(
      est.UpdateEllipse({320, 180, -1, 10, 0}, 1.0, R_w_cam, Eigen::Matrix3d::Identity()).status,
      EstimatorUpdate::kInvalidInput);
  Eigen::Matrix3d bad = R_w_cam;
  bad(0, 0) = NAN;
  EXPECT_EQ(est.UpdateEllipse({320, 180, 40, 40, 0}, 1.0, bad, Eigen::Matrix3d::Identity()).status,
            EstimatorUpdate::kInvalidInput);
  EXPECT_FALSE(est.initialized());
  EXPECT_FALSE(est.estimate().valid);
  EXPECT_STRNE(ToString(EstimatorUpdate::kGated), "?");
}

// A deck moving at constant velocity under a still camera: the velocity converges, the laser
// sharpens the height, an outlier is gated and a jump restarts the filter.
TEST(DeckEstimator, ConstantVelocityDeckUnderAStillCamera) {
  DeckEstimator est(PassParams());
  const Eigen::Matrix3d R_w_body = Eigen::Matrix3d::Identity();
  const Eigen::Matrix3d R_w_cam = CameraAttitude(R_w_body, {0, -kPi / 2, 0});
  const Eigen::Vector3d t_bc = PassParams().t_body_cam_m;
  const Eigen::Vector3d v_deck(1.5, -0.3, 0.0);
  std::mt19937 rng(3);
  std::normal_distribution<double> N(0.0, 1.0);
  const double dt = 1.0 / 30.0;
  Eigen::Vector3d p_deck(-1.0, 0.3, 2.5);  // relative to the body origin (UAV at rest, origin)
  for (int k = 0; k < 60; ++k) {
    const double t = k * dt;
    est.Predict(t, Eigen::Vector3d::Zero());
    Ellipse e;
    ASSERT_TRUE(Image(R_w_body * t_bc, R_w_cam, p_deck, &e));
    e.cx += N(rng), e.cy += N(rng), e.a += N(rng), e.b += N(rng);
    const EstimatorUpdateResult r = est.UpdateEllipse(e, 1.0, R_w_cam, R_w_body);
    EXPECT_TRUE(r.used()) << k << " " << ToString(r.status) << " nis " << r.nis;
    p_deck += v_deck * dt;
  }
  DeckEstimate s = est.estimate();
  ASSERT_TRUE(s.valid);
  EXPECT_LT((s.v_deck_w_m_s - v_deck).head<2>().norm(), 0.25) << s.v_deck_w_m_s.transpose();
  EXPECT_NEAR(s.tracked_s, 59 * dt, 1e-9);
  // The nadir laser on the deck (it is under the UAV now) sharpens the height.
  const double sz_before = std::sqrt(s.covariance(2, 2));
  est.Predict(60 * dt, Eigen::Vector3d::Zero());
  Eigen::Vector3d p_now = p_deck;
  p_now.head<2>() = Eigen::Vector2d(0.2, 0.1);  // (the laser test is about z only)
  const EstimatorUpdateResult lr = est.UpdateNadirRange(p_deck.z(), R_w_body);
  if (lr.status == EstimatorUpdate::kOutOfDeck) {
    // The deck has moved away from the beam: the reading must not be used.
    EXPECT_GT((est.estimate().p_rel_w_m.head<2>()).norm(), PassParams().laser_max_offset_m - 0.3);
  } else {
    EXPECT_TRUE(lr.used()) << ToString(lr.status);
    EXPECT_LT(std::sqrt(est.estimate().covariance(2, 2)), 0.5 * sz_before);
  }
  // An outlier (the ring of something else 3 m away) is gated, the state is kept.
  Ellipse far;
  ASSERT_TRUE(Image(R_w_body * t_bc, R_w_cam, p_deck + Eigen::Vector3d(1.5, 1.0, 0.0), &far));
  const Eigen::Vector3d before = est.estimate().p_rel_w_m;
  EXPECT_EQ(est.UpdateEllipse(far, 1.0, R_w_cam, R_w_body).status, EstimatorUpdate::kGated);
  EXPECT_LT((est.estimate().p_rel_w_m - before).norm(), 1e-12);
  // ... but a persistent jump restarts the filter on it.
  EstimatorUpdateResult r;
  for (int i = 0; i < PassParams().max_rejected_fixes - 1; ++i)
    r = est.UpdateEllipse(far, 1.0, R_w_cam, R_w_body);
  EXPECT_EQ(r.status, EstimatorUpdate::kReinitialized);
  EXPECT_EQ(est.counters().reinitializations, 1);
  // Coasting: valid until max_coast_s without vision, then not.
  est.Predict(60 * dt + 1.0, Eigen::Vector3d::Zero());
  EXPECT_TRUE(est.estimate().valid);
  est.Predict(60 * dt + PassParams().max_coast_s + 0.1, Eigen::Vector3d::Zero());
  EXPECT_FALSE(est.estimate().valid);
}

TEST(DeckEstimator, PredictAtExtrapolatesWithoutChangingTheFilter) {
  DeckEstimator est(PassParams());
  const Eigen::Matrix3d R_w_body = Eigen::Matrix3d::Identity();
  const Eigen::Matrix3d R_w_cam = CameraAttitude(R_w_body, {0, -kPi / 2, 0});
  Ellipse e;
  ASSERT_TRUE(Image(R_w_body * PassParams().t_body_cam_m, R_w_cam, {0.2, 0.0, 2.0}, &e));
  est.SetVelocityPrior({4.0, 0.0, 0.0}, 0.5);
  est.Predict(1.0, Eigen::Vector3d::Zero());
  ASSERT_EQ(est.UpdateEllipse(e, 1.0, R_w_cam, R_w_body).status, EstimatorUpdate::kInitialized);
  const DeckEstimate now = est.estimate();
  EXPECT_NEAR(now.v_deck_w_m_s.x(), 4.0, 1e-12);  // the prior
  const DeckEstimate later = est.PredictAt(1.5, Eigen::Vector3d(1.0, 0.0, 0.0));
  EXPECT_NEAR(later.t_s, 1.5, 1e-12);
  EXPECT_NEAR(later.p_rel_w_m.x() - now.p_rel_w_m.x(), 0.5 * (4.0 - 1.0), 1e-9);
  EXPECT_GT(later.covariance(0, 0), now.covariance(0, 0));
  EXPECT_NEAR(est.estimate().t_s, 1.0, 1e-12);
  EXPECT_NEAR(later.v_rel_w_m_s.x(), 3.0, 1e-9);
}

// --- analytic truck passes -----------------------------------------------------------------

struct PassStats {
  // Frames on which the deck has been in track (ring or centre updates, gaps <= 0.25 s) for at
  // least 1 s: the bar's frames.
  std::vector<double> v_err;  // |v_est - v_true| horizontal
  std::vector<double> p_err;  // |p_est - p_true|
  std::vector<double> nees;   // (p, v) 6-dof NEES
  // Every valid frame (coasting included), for the record.
  std::vector<double> v_err_valid, nees_valid;
  int frames_tracked = 0, frames = 0;
};

DeckEstimatorParams MatchedParams(const test::AnalyticPassParams& P) {
  DeckEstimatorParams p;
  p.ring_radius_m = P.ring_radius_m;
  p.t_body_cam_m = P.t_body_cam_m;
  p.ellipse_noise.center_sigma_px = P.center_sigma_px;
  p.ellipse_noise.axis_sigma_px = P.axis_sigma_px;
  p.ellipse_noise.angle_sigma_rad = P.angle_sigma_rad;
  p.ellipse_noise.angle_roundness_rad_px = P.angle_roundness_rad_px;
  // Tilt: IMU white noise and the encoder (white), the IMU drift (the bias state); heading: the
  // odometry yaw noise.
  const double tilt = std::sqrt(P.imu_tilt_white_rad * P.imu_tilt_white_rad +
                                P.encoder_sigma_rad * P.encoder_sigma_rad);
  p.attitude_sigma_rad = {tilt, tilt, 0.002};
  p.attitude_bias_sigma_rad = {P.imu_tilt_drift_rad, P.imu_tilt_drift_rad, 1e-4};
  p.attitude_bias_tau_s = P.imu_drift_tau_s;
  p.laser_sigma_m = P.laser_sigma_m;
  p.odom_velocity_sigma_m_s = P.odom_vel_sigma_m_s;
  p.odom_velocity_tau_s = P.odom_vel_tau_s;
  return p;
}

void RunPass(const test::AnalyticPassParams& P, std::uint64_t seed, const DeckEstimatorParams& EP,
             PassStats* st, double t_end_s) {
  test::AnalyticPass pass(P, seed);
  DeckEstimator est(EP);
  double t_last_vision = -1e9, t_run_start = 0.0;
  while (pass.t() < t_end_s) {
    const test::PassFrame f = pass.NextFrame();
    for (const test::LaserSample& l : f.lasers) {
      est.Predict(l.t_s, l.v_uav_odom_w);
      est.UpdateNadirRange(l.range_m, l.R_w_body_meas);
    }
    est.Predict(f.t_s, f.v_uav_odom_w);
    EstimatorUpdateResult r;
    if (f.ellipse_ok) {
      r = est.UpdateEllipse(f.ellipse_px, f.visible_fraction, f.R_w_cam_meas, f.R_w_body_meas);
    } else if (f.center_ok) {
      r = est.UpdateCenter(f.center_u_px, f.center_v_px, P.close_center_sigma_px, f.R_w_cam_meas,
                           f.R_w_body_meas);
    }
    if (r.used()) {
      if (f.t_s - t_last_vision > 0.25 || r.status != EstimatorUpdate::kAccepted)
        t_run_start = f.t_s;
      t_last_vision = f.t_s;
    }
    // Chase 0.5 m behind the deck, 2 m above it, then 0.8 m above it from t = 6 s.
    test::TruthPursuit(&pass, f, f.t_s < 6.0 ? 2.0 : 0.8, f.t_s < 6.0 ? 0.5 : 0.0);
    ++st->frames;
    const DeckEstimate s = est.estimate();
    if (!s.valid) continue;
    Eigen::Matrix<double, 6, 1> err;
    err.head<3>() = s.p_rel_w_m - f.p_rel_w();
    err.tail<3>() = s.v_deck_w_m_s - f.v_deck_w;
    const Eigen::Matrix<double, 6, 6> P6 = s.covariance.topLeftCorner<6, 6>();
    const double nees = err.dot(P6.ldlt().solve(err));
    st->v_err_valid.push_back(err.segment<2>(3).norm());
    st->nees_valid.push_back(nees);
    const bool in_track = f.t_s - t_last_vision <= 0.25 && f.t_s - t_run_start >= 1.0;
    if (!in_track) continue;
    ++st->frames_tracked;
    st->v_err.push_back(err.segment<2>(3).norm());
    st->p_err.push_back(err.head<3>().norm());
    st->nees.push_back(nees);
  }
}

// Chi-square 95% quantile and two-sided 95% interval for 6 dof.
constexpr double kChi2_6_95 = 12.592;
constexpr double kChi2_6_lo = 1.237, kChi2_6_hi = 14.449;

struct NeesSummary {
  double mean = 0, below = 0, inside = 0;  // fractions
};
NeesSummary Nees(const std::vector<double>& v) {
  NeesSummary s;
  for (double x : v) {
    s.below += x <= kChi2_6_95;
    s.inside += x >= kChi2_6_lo && x <= kChi2_6_hi;
    s.mean += x;
  }
  const double n = std::max<size_t>(1, v.size());
  s.mean /= n, s.below /= n, s.inside /= n;
  return s;
}

void Report(const char* name, const PassStats& st) {
  const NeesSummary a = Nees(st.nees), b = Nees(st.nees_valid);
  std::printf(
      "%-24s in track >= 1 s: %5d of %5d frames | v err med %.3f p95 %.3f m/s | p err med %.3f m "
      "| NEES mean %.2f, <= chi2_0.95(6) %.1f%%, in two-sided 95%% %.1f%% || all valid: %5zu v "
      "err med %.3f NEES <= chi2_0.95 %.1f%%\n",
      name, st.frames_tracked, st.frames, Median(st.v_err), Quantile(st.v_err, 0.95),
      Median(st.p_err), a.mean, 100 * a.below, 100 * a.inside, st.v_err_valid.size(),
      Median(st.v_err_valid), 100 * b.below);
}

// The bars on synthesized passes at 15, 30 and 50 km/h and with the truck braking and
// accelerating at 3 m/s^2: once the deck has been in track for 1 s, the velocity error median
// is at most 0.2 m/s and the (p, v) NEES is below its chi-square 95% quantile on >= 95% of the
// frames (a consistent filter: 95% expected; a mean NEES far below 6 would mean a filter too
// pessimistic to be useful, so its mean is bounded too).
TEST(DeckEstimatorPass, VelocityAndConsistencyOnTruckPasses) {
  struct Case {
    const char* name;
    double kmh;
    bool events;
    double t_end_s;
  };
  PassStats all;
  for (const Case& c :
       {Case{"15 km/h", 15, false, 9.0}, Case{"30 km/h", 30, false, 9.0},
        Case{"50 km/h", 50, false, 12.0}, Case{"30 km/h braking/accel", 30, true, 9.0}}) {
    test::AnalyticPassParams P;
    P.speed_m_s = c.kmh / 3.6;
    if (c.events) P.events = {{3.5, -3.0, 1.2}, {6.0, 3.0, 1.0}};
    PassStats st;
    // (The filter's defaults were chosen on seeds 101..108; these are the evaluation seeds.)
    for (std::uint64_t seed = 1; seed <= 8; ++seed)
      RunPass(P, seed, MatchedParams(P), &st, c.t_end_s);
    Report(c.name, st);
    EXPECT_GT(st.frames_tracked, 50) << c.name;
    EXPECT_LE(Median(st.v_err), 0.2) << c.name;
    all.frames += st.frames;
    all.frames_tracked += st.frames_tracked;
    all.p_err.insert(all.p_err.end(), st.p_err.begin(), st.p_err.end());
    all.v_err.insert(all.v_err.end(), st.v_err.begin(), st.v_err.end());
    all.nees.insert(all.nees.end(), st.nees.begin(), st.nees.end());
    all.v_err_valid.insert(all.v_err_valid.end(), st.v_err_valid.begin(), st.v_err_valid.end());
    all.nees_valid.insert(all.nees_valid.end(), st.nees_valid.begin(), st.nees_valid.end());
  }
  Report("all", all);
  const NeesSummary n = Nees(all.nees);
  EXPECT_GE(n.below, 0.95);
  EXPECT_GT(n.mean, 0.5 * 6);
  EXPECT_LT(n.mean, 1.5 * 6);
}

// Design check: the drifting part of the attitude error as a filter state (the default) against
// the same error budget treated as white noise. White noise lets the filter average away an
// error that does not average out: overconfident near the deck.
TEST(DeckEstimatorPass, AttitudeDriftAsAStateKeepsTheFilterHonest) {
  test::AnalyticPassParams P;
  P.speed_m_s = 15.0 / 3.6;
  PassStats with_state, white;
  DeckEstimatorParams a = MatchedParams(P), b = a;
  for (int i = 0; i < 2; ++i) {
    b.attitude_sigma_rad(i) = std::hypot(a.attitude_sigma_rad(i), a.attitude_bias_sigma_rad(i));
  }
  b.attitude_bias_sigma_rad.setZero();
  for (std::uint64_t seed = 1; seed <= 8; ++seed) {
    RunPass(P, seed, a, &with_state, 9.0);
    RunPass(P, seed, b, &white, 9.0);
  }
  Report("15 km/h, drift as a state", with_state);
  Report("15 km/h, drift as white", white);
  EXPECT_GT(Nees(with_state.nees).below, Nees(white.nees).below);
  EXPECT_GE(Nees(with_state.nees).below, 0.95);
}

}  // namespace
}  // namespace deck
