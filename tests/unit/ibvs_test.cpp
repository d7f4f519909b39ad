// IBVS: the control law against an independent Eigen computation of Eq. 4-7, sign
// conventions, and closed-loop convergence on an own pinhole simulation.
#include "deck/servo/ibvs.hpp"

#include <gtest/gtest.h>
#include <visp3/core/vpCircle.h>
#include <visp3/visual_features/vpFeatureBuilder.h>
#include <visp3/visual_features/vpFeatureEllipse.h>
#include <visp3/visual_features/vpFeaturePoint.h>
#include <visp3/vs/vpAdaptiveGain.h>
#include <visp3/vs/vpServo.h>

#include <Eigen/Dense>
#include <Eigen/Geometry>
#include <cmath>
#include <random>

namespace {

constexpr double kPi = 3.14159265358979323846;
const deck::CameraIntrinsics kK{380.0, 380.0, 320.0, 180.0, 640, 360};

// --- independent geometry ------------------------------------------------------------------

// Camera axes expressed in the body frame: optical axis = gimbal x, image x = gimbal y,
// image y = gimbal z; gimbal = Rz(yaw) Ry(pitch) Rx(roll) of the body frame.
Eigen::Matrix3d RBodyCam(const deck::GimbalAngles& g) {
  const Eigen::Matrix3d Rbg = (Eigen::AngleAxisd(g.yaw_rad, Eigen::Vector3d::UnitZ()) *
                               Eigen::AngleAxisd(g.pitch_rad, Eigen::Vector3d::UnitY()) *
                               Eigen::AngleAxisd(g.roll_rad, Eigen::Vector3d::UnitX()))
                                  .toRotationMatrix();
  Eigen::Matrix3d R;
  R.col(0) = Rbg * Eigen::Vector3d::UnitY();
  R.col(1) = Rbg * Eigen::Vector3d::UnitZ();
  R.col(2) = Rbg * Eigen::Vector3d::UnitX();
  return R;
}

Eigen::Matrix3d Skew(const Eigen::Vector3d& t) {
  Eigen::Matrix3d S;
  S << 0, -t.z(), t.y(), t.z(), 0, -t.x(), -t.y(), t.x(), 0;
  return S;
}

// Eq. 7.
Eigen::Matrix<double, 6, 6> CVb(const deck::GimbalAngles& g, const Eigen::Vector3d& t_bc) {
  const Eigen::Matrix3d cRb = RBodyCam(g).transpose();
  const Eigen::Vector3d ctb = -cRb * t_bc;
  Eigen::Matrix<double, 6, 6> V = Eigen::Matrix<double, 6, 6>::Zero();
  V.topLeftCorner<3, 3>() = cRb;
  V.topRightCorner<3, 3>() = Skew(ctb) * cRb;
  V.bottomRightCorner<3, 3>() = cRb;
  return V;
}

// Eq. 6 for one point. The paper prints 1 - y*^2 in the second row; the point interaction
// matrix has 1 + y^2 there (dy/dt = -vy/Z + y vz/Z + (1 + y^2) wx - x y wy - x wz), which is
// what ViSP implements. The test uses the correct entry, so it also guards against the typo.
Eigen::Matrix<double, 2, 6> LPoint(double x, double y, double Z) {
  Eigen::Matrix<double, 2, 6> L;
  L << -1 / Z, 0, x / Z, x * y, -(1 + x * x), y,  //
      0, -1 / Z, y / Z, 1 + y * y, -x * y, -x;
  return L;
}

// Five-point features computed here from the ellipse (bounding box of the image-aligned
// rectangle from the extreme points of the ellipse, found by dense sampling).
Eigen::Matrix<double, 10, 1> Features(const deck::Ellipse& e) {
  double x0 = 1e300, x1 = -1e300, y0 = 1e300, y1 = -1e300;
  const double c = std::cos(e.theta_rad), s = std::sin(e.theta_rad);
  // Exact extremes: d/dt of the parametric form; tx = atan2(-b s, a c), ty = atan2(b c, a s).
  for (double t : {std::atan2(-e.b * s, e.a * c), std::atan2(e.b * c, e.a * s)}) {
    for (double tt : {t, t + kPi}) {
      const double u = e.cx + e.a * std::cos(tt) * c - e.b * std::sin(tt) * s;
      const double v = e.cy + e.a * std::cos(tt) * s + e.b * std::sin(tt) * c;
      x0 = std::min(x0, u), x1 = std::max(x1, u), y0 = std::min(y0, v), y1 = std::max(y1, v);
    }
  }
  auto nx = [](double u) { return (u - kK.cx) / kK.fx; };
  auto ny = [](double v) { return (v - kK.cy) / kK.fy; };
  Eigen::Matrix<double, 10, 1> f;
  f << nx(e.cx), ny(e.cy), nx(x0), ny(y0), nx(x1), ny(y0), nx(x1), ny(y1), nx(x0), ny(y1);
  return f;
}

// Image of the deck ring: sample the circle, project with a pinhole, fit a conic (SVD).
bool ImageOfDeck(const Eigen::Vector3d& p_w_body, double yaw, const deck::GimbalAngles& g,
                 const Eigen::Vector3d& t_bc, const Eigen::Vector3d& p_w_deck, double r,
                 deck::Ellipse* out) {
  const Eigen::Matrix3d R_wb = Eigen::AngleAxisd(yaw, Eigen::Vector3d::UnitZ()).toRotationMatrix();
  const Eigen::Matrix3d R_wc = R_wb * RBodyCam(g);
  const Eigen::Vector3d p_w_cam = p_w_body + R_wb * t_bc;
  Eigen::Matrix<double, 48, 6> A;
  for (int i = 0; i < 48; ++i) {
    const double t = 2 * kPi * i / 48.0;
    const Eigen::Vector3d P = p_w_deck + r * Eigen::Vector3d(std::cos(t), std::sin(t), 0);
    const Eigen::Vector3d Pc = R_wc.transpose() * (P - p_w_cam);
    if (Pc.z() <= 1e-6) return false;
    const double u = kK.fx * Pc.x() / Pc.z() + kK.cx;
    const double v = kK.fy * Pc.y() / Pc.z() + kK.cy;
    // Scale for conditioning.
    const double x = u / 1000.0, y = v / 1000.0;
    A.row(i) << x * x, x * y, y * y, x, y, 1.0;
  }
  Eigen::JacobiSVD<Eigen::MatrixXd> svd(A, Eigen::ComputeFullV);
  const Eigen::VectorXd q = svd.matrixV().col(5);
  deck::Conic c{q(0) / 1e6, q(1) / 1e6, q(2) / 1e6, q(3) / 1e3, q(4) / 1e3, q(5)};
  return deck::FromConic(c, out);
}

std::unique_ptr<deck::Ibvs> Make(const deck::IbvsParams& p) {
  std::string why;
  auto ibvs = deck::Ibvs::Create(p, kK, &why);
  EXPECT_TRUE(ibvs) << why;
  return ibvs;
}

// --- tests ---------------------------------------------------------------------------------

TEST(Ibvs, DesiredFeaturesAreTheDeckAtTheLandingPose) {
  deck::IbvsParams p;
  auto ibvs = Make(p);
  ASSERT_TRUE(ibvs);
  // Looking down, camera 0.1 m below and 0.1 m ahead of the body: Z* = 0.5 - 0.1.
  EXPECT_NEAR(ibvs->DesiredDepthM(), 0.4, 1e-12);
  deck::Ellipse e;
  ASSERT_TRUE(ImageOfDeck({0, 0, -0.5}, 0.0, p.landing_gimbal,
                          {p.t_body_cam_m[0], p.t_body_cam_m[1], p.t_body_cam_m[2]}, {0, 0, 0},
                          p.deck_radius_m, &e));
  const deck::Ellipse& d = ibvs->DesiredEllipse();
  EXPECT_NEAR(d.cx, e.cx, 1e-6);
  EXPECT_NEAR(d.cy, e.cy, 1e-6);
  EXPECT_NEAR(d.a, e.a, 1e-6);
  EXPECT_NEAR(d.b, e.b, 1e-6);
  // The gimbal offset: the deck is behind the camera, so it is imaged below the centre
  // (image top = forward when looking down): 0.1 / 0.4 * fy px.
  EXPECT_NEAR(d.cx, kK.cx, 1e-6);
  EXPECT_NEAR(d.cy, kK.cy + 0.25 * kK.fy, 1e-6);
  const Eigen::Matrix<double, 10, 1> f = Features(d);
  for (int i = 0; i < 10; ++i) EXPECT_NEAR(ibvs->DesiredFeatures()[i], f(i), 1e-9) << i;
}

// Our moments of the projected deck must be ViSP's moments of the same circle (the
// vpFeatureEllipse convention n_ij = mu_ij / area), for tilted views too.
TEST(Ibvs, EllipseMomentsFollowViSPConvention) {
  std::mt19937 rng(5);
  std::uniform_real_distribution<double> U(-1.0, 1.0);
  for (int i = 0; i < 50; ++i) {
    const Eigen::Matrix3d R = (Eigen::AngleAxisd(0.6 * U(rng), Eigen::Vector3d::UnitX()) *
                               Eigen::AngleAxisd(0.6 * U(rng), Eigen::Vector3d::UnitY()) *
                               Eigen::AngleAxisd(kPi * U(rng), Eigen::Vector3d::UnitZ()))
                                  .toRotationMatrix();
    const Eigen::Vector3d t(0.5 * U(rng), 0.3 * U(rng), 2.0 + U(rng));
    deck::Pose3 T;
    for (int r = 0; r < 3; ++r) {
      for (int c = 0; c < 3; ++c) T.R[3 * r + c] = R(r, c);
      T.t[r] = t(r);
    }
    const double radius = 0.6;
    deck::Ellipse e;
    ASSERT_TRUE(deck::ProjectCircle(kK, T, radius, &e));
    const std::array<double, 5> f = deck::EllipseMomentFeatures(e, kK);
    vpCircle circle;
    const Eigen::Vector3d n = R.col(2);
    circle.setWorldCoordinates(n.x(), n.y(), n.z(), t.x(), t.y(), t.z(), radius);
    circle.track(vpHomogeneousMatrix());
    vpFeatureEllipse fe;
    vpFeatureBuilder::create(fe, circle);
    EXPECT_NEAR(f[0], fe.get_x(), 1e-9);
    EXPECT_NEAR(f[1], fe.get_y(), 1e-9);
    EXPECT_NEAR(f[2], fe.get_n20(), 1e-9);
    EXPECT_NEAR(f[3], fe.get_n11(), 1e-9);
    EXPECT_NEAR(f[4], fe.get_n02(), 1e-9);
  }
}

TEST(Ibvs, ControlLawMatchesIndependentPseudoInverse) {
  std::mt19937 rng(12345);
  std::uniform_real_distribution<double> U(-1.0, 1.0);
  for (bool yaw : {true, false}) {
    deck::IbvsParams p;
    p.control_yaw = yaw;
    p.lambda = 0.7;
    p.limits.max_horizontal_m_s = 1e6;  // compare the unsaturated law
    p.limits.max_vertical_m_s = 1e6;
    p.limits.max_yaw_rate_rad_s = 1e6;
    auto ibvs = Make(p);
    ASSERT_TRUE(ibvs);
    const double Z = ibvs->DesiredDepthM();
    Eigen::Matrix<double, 10, 1> s_star;
    for (int i = 0; i < 10; ++i) s_star(i) = ibvs->DesiredFeatures()[i];
    Eigen::Matrix<double, 10, 6> L;
    for (int i = 0; i < 5; ++i)
      L.middleRows<2>(2 * i) = LPoint(s_star(2 * i), s_star(2 * i + 1), Z);
    Eigen::Matrix<double, 6, 4> J = Eigen::Matrix<double, 6, 4>::Zero();
    J(0, 0) = J(1, 1) = J(2, 2) = 1.0;
    J(5, 3) = yaw ? 1.0 : 0.0;
    const Eigen::Vector3d t_bc(p.t_body_cam_m[0], p.t_body_cam_m[1], p.t_body_cam_m[2]);
    for (int trial = 0; trial < 200; ++trial) {
      deck::IbvsInput in;
      in.deck_px = {320 + 250 * U(rng), 180 + 150 * U(rng), 20 + 60 * std::abs(U(rng)),
                    15 + 50 * std::abs(U(rng)), kPi * U(rng)};
      in.gimbal = {0.2 * U(rng), -kPi / 2 + 0.6 * std::abs(U(rng)), 0.3 * U(rng)};
      in.v_ff_body_m_s = {2 * U(rng), 2 * U(rng), 0.2 * U(rng)};
      in.yaw_rate_ff_rad_s = 0.1 * U(rng);
      const deck::ServoCommand cmd = ibvs->Compute(in);
      ASSERT_TRUE(cmd.ok()) << deck::ToString(cmd.status);
      const Eigen::Matrix<double, 10, 1> e = Features(in.deck_px) - s_star;
      const Eigen::Matrix<double, 10, 4> A = L * CVb(in.gimbal, t_bc) * J;
      const Eigen::Matrix<double, 4, 10> Ap = A.completeOrthogonalDecomposition().pseudoInverse();
      const Eigen::Vector4d v = -p.lambda * Ap * e;
      const double scale = 1.0 + v.norm();
      EXPECT_NEAR(cmd.feedback.v_body_m_s[0], v(0), 1e-8 * scale);
      EXPECT_NEAR(cmd.feedback.v_body_m_s[1], v(1), 1e-8 * scale);
      EXPECT_NEAR(cmd.feedback.v_body_m_s[2], v(2), 1e-8 * scale);
      EXPECT_NEAR(cmd.feedback.yaw_rate_rad_s, v(3), 1e-8 * scale);
      EXPECT_NEAR(cmd.cmd.v_body_m_s[0], v(0) + in.v_ff_body_m_s[0], 1e-8 * scale);
      EXPECT_NEAR(cmd.cmd.v_body_m_s[2], v(2) + in.v_ff_body_m_s[2], 1e-8 * scale);
      EXPECT_NEAR(cmd.cmd.yaw_rate_rad_s, v(3) + in.yaw_rate_ff_rad_s, 1e-8 * scale);
      EXPECT_NEAR(cmd.error_norm, e.norm(), 1e-9);
      if (!yaw) {
        EXPECT_NEAR(cmd.feedback.yaw_rate_rad_s, 0.0, 1e-12);
      }
    }
  }
}

// Compute is vpServo's control law without ViSP at run time: the same command as a vpServo task
// set up as the controller used to be (EYEINHAND_L_cVe_eJe, DESIRED, PSEUDO_INVERSE), for both
// feature sets, constant and adaptive gain, with and without the yaw column.
TEST(Ibvs, ComputeEqualsViSPsServoTask) {
  std::mt19937 rng(99);
  std::uniform_real_distribution<double> U(-1.0, 1.0);
  for (deck::IbvsFeatures f :
       {deck::IbvsFeatures::kFivePoints, deck::IbvsFeatures::kEllipseMoments}) {
    for (bool adaptive : {false, true}) {
      for (bool yaw : {true, false}) {
        deck::IbvsParams p;
        p.features = f;
        p.adaptive_gain = adaptive;
        p.control_yaw = yaw;
        p.lambda = 2.5;
        p.limits.max_horizontal_m_s = 1e6;
        p.limits.max_vertical_m_s = 1e6;
        p.limits.max_yaw_rate_rad_s = 1e6;
        p.landing_gimbal.pitch_rad = -80.0 * kPi / 180.0;
        auto ibvs = Make(p);
        ASSERT_TRUE(ibvs);
        const double Z = ibvs->DesiredDepthM();
        const double* ss = ibvs->DesiredFeatures();
        vpServo task;
        task.setServo(vpServo::EYEINHAND_L_cVe_eJe);
        task.setInteractionMatrixType(vpServo::DESIRED, vpServo::PSEUDO_INVERSE);
        vpAdaptiveGain gain;
        if (adaptive) {
          gain.initStandard(p.gain_at_zero, p.gain_at_infinity, p.slope_at_zero);
        } else {
          gain.initFromConstant(p.lambda);
        }
        task.setLambda(gain);
        vpMatrix bJb(6, 4, 0.0);
        bJb[0][0] = bJb[1][1] = bJb[2][2] = 1.0;
        bJb[5][3] = yaw ? 1.0 : 0.0;
        vpFeaturePoint pts[5], pts_d[5];
        vpFeatureEllipse ell, ell_d;
        if (f == deck::IbvsFeatures::kFivePoints) {
          for (int i = 0; i < 5; ++i) {
            pts_d[i].buildFrom(ss[2 * i], ss[2 * i + 1], Z);
            pts[i].buildFrom(ss[2 * i], ss[2 * i + 1], Z);
            task.addFeature(pts[i], pts_d[i]);
          }
        } else {
          ell_d.buildFrom(ss[0], ss[1], ss[2], ss[3], ss[4], 0.0, 0.0, 1.0 / Z);
          ell.buildFrom(ss[0], ss[1], ss[2], ss[3], ss[4], 0.0, 0.0, 1.0 / Z);
          task.addFeature(ell, ell_d);
        }
        for (int trial = 0; trial < 100; ++trial) {
          deck::IbvsInput in;
          in.deck_px = {320 + 250 * U(rng), 180 + 150 * U(rng), 20 + 60 * std::abs(U(rng)),
                        15 + 50 * std::abs(U(rng)), kPi * U(rng)};
          in.gimbal = {0.2 * U(rng), -kPi / 2 + 1.2 * std::abs(U(rng)), 0.3 * U(rng)};
          const deck::Pose3 Tbc = deck::BodyFromCamera(in.gimbal, p.t_body_cam_m);
          vpHomogeneousMatrix bMc;
          for (unsigned r = 0; r < 3; ++r) {
            for (unsigned c = 0; c < 3; ++c) bMc[r][c] = Tbc.R[3 * r + c];
            bMc[r][3] = Tbc.t[r];
          }
          task.set_cVe(vpVelocityTwistMatrix(bMc.inverse()));
          task.set_eJe(bJb);
          if (f == deck::IbvsFeatures::kFivePoints) {
            const std::array<double, 10> s = deck::FivePointFeatures(in.deck_px, kK);
            for (int i = 0; i < 5; ++i) pts[i].buildFrom(s[2 * i], s[2 * i + 1], Z);
          } else {
            const std::array<double, 5> m = deck::EllipseMomentFeatures(in.deck_px, kK);
            ell.buildFrom(m[0], m[1], m[2], m[3], m[4]);
          }
          const vpColVector q = task.computeControlLaw();
          const deck::ServoCommand cmd = ibvs->Compute(in);
          ASSERT_TRUE(cmd.ok());
          const double scale = 1.0 + q.frobeniusNorm();
          EXPECT_NEAR(cmd.feedback.v_body_m_s[0], q[0], 1e-9 * scale);
          EXPECT_NEAR(cmd.feedback.v_body_m_s[1], q[1], 1e-9 * scale);
          EXPECT_NEAR(cmd.feedback.v_body_m_s[2], q[2], 1e-9 * scale);
          EXPECT_NEAR(cmd.feedback.yaw_rate_rad_s, q[3], 1e-9 * scale);
          EXPECT_NEAR(cmd.error_norm, task.getError().frobeniusNorm(), 1e-12);
        }
      }
    }
  }
}

TEST(Ibvs, AdaptiveGainIsViSPs) {
  deck::IbvsParams p;
  p.adaptive_gain = true;
  auto ibvs = Make(p);
  ASSERT_TRUE(ibvs);
  deck::IbvsInput in;
  in.deck_px = {340, 200, 60, 55, 0.1};
  const deck::ServoCommand c = ibvs->Compute(in);
  ASSERT_TRUE(c.ok());
  EXPECT_LT(c.lambda, p.gain_at_zero);
  EXPECT_GT(c.lambda, p.gain_at_infinity);
}

// Deck displaced from its landing position by dp (body frame): the body must move along dp.
TEST(Ibvs, SignConventionsForSeveralGimbalAngles) {
  struct Case {
    double pitch_deg, height_m;
  };
  for (const Case& cs : {Case{-90, 0.5}, Case{-75, 1.5}, Case{-60, 3.0}}) {
    deck::IbvsParams p;
    p.landing_gimbal.pitch_rad = cs.pitch_deg * kPi / 180;
    p.landing_height_m = cs.height_m;
    auto ibvs = Make(p);
    ASSERT_TRUE(ibvs);
    const Eigen::Vector3d t_bc(p.t_body_cam_m[0], p.t_body_cam_m[1], p.t_body_cam_m[2]);
    const double d = 0.1 * cs.height_m;
    const Eigen::Vector3d dps[] = {{0, d, 0}, {0, -d, 0}, {-d, 0, 0},
                                   {d, 0, 0}, {0, 0, d},  {0, 0, -0.5 * d}};
    for (const Eigen::Vector3d& dp : dps) {
      deck::Ellipse e;
      // Body at the origin, deck at its landing position + dp (world = body frame here).
      ASSERT_TRUE(ImageOfDeck({0, 0, 0}, 0.0, p.landing_gimbal, t_bc,
                              Eigen::Vector3d(0, 0, cs.height_m) + dp, p.deck_radius_m, &e));
      deck::IbvsInput in;
      in.deck_px = e;
      in.gimbal = p.landing_gimbal;
      const deck::ServoCommand c = ibvs->Compute(in);
      ASSERT_TRUE(c.ok());
      const Eigen::Vector3d v(c.cmd.v_body_m_s[0], c.cmd.v_body_m_s[1], c.cmd.v_body_m_s[2]);
      int axis = 0;
      dp.cwiseAbs().maxCoeff(&axis);
      EXPECT_GT(v(axis) * dp(axis), 0.0)
          << "pitch " << cs.pitch_deg << " dp " << dp.transpose() << " v " << v.transpose();
      EXPECT_GT(v.dot(dp), 0.5 * v.norm() * dp.norm())
          << "pitch " << cs.pitch_deg << " dp " << dp.transpose() << " v " << v.transpose();
    }
  }
}

TEST(Ibvs, ImageShiftLookingDown) {
  deck::IbvsParams p;  // looking down: image right = body right, image down = body back
  auto ibvs = Make(p);
  ASSERT_TRUE(ibvs);
  const deck::Ellipse d = ibvs->DesiredEllipse();
  deck::IbvsInput in;
  in.gimbal = p.landing_gimbal;
  in.deck_px = d;
  in.deck_px.cx += 30;  // deck right of its desired position
  deck::ServoCommand c = ibvs->Compute(in);
  ASSERT_TRUE(c.ok());
  EXPECT_GT(c.cmd.v_body_m_s[1], 0.0);
  in.deck_px = d;
  in.deck_px.cy += 30;  // deck lower in the image = behind
  c = ibvs->Compute(in);
  EXPECT_LT(c.cmd.v_body_m_s[0], 0.0);
  in.deck_px = d.Scaled(0.8);  // smaller = farther below
  c = ibvs->Compute(in);
  EXPECT_GT(c.cmd.v_body_m_s[2], 0.0);
  in.deck_px = d;
  c = ibvs->Compute(in);
  EXPECT_NEAR(c.error_norm, 0.0, 1e-12);
  EXPECT_NEAR(std::abs(c.cmd.v_body_m_s[0]) + std::abs(c.cmd.v_body_m_s[1]) +
                  std::abs(c.cmd.v_body_m_s[2]) + std::abs(c.cmd.yaw_rate_rad_s),
              0.0, 1e-12);
}

struct SimResult {
  Eigen::Vector3d rel_err;  // body position - landing position, m
  double yaw;
  double final_error_norm;
  bool ok;
};

// Closed loop at 30 Hz: the command is applied exactly (ideal velocity tracking).
SimResult Simulate(const deck::IbvsParams& p, const Eigen::Vector3d& v_deck_w, bool ff, int steps,
                   const Eigen::Vector3d& start_offset) {
  auto ibvs = Make(p);
  SimResult r{Eigen::Vector3d::Zero(), 0.0, 0.0, false};
  if (!ibvs) return r;
  const Eigen::Vector3d t_bc(p.t_body_cam_m[0], p.t_body_cam_m[1], p.t_body_cam_m[2]);
  const double dt = 1.0 / 30.0;
  Eigen::Vector3d deck(0, 0, 0);
  const Eigen::Vector3d landing_offset(0, 0, -p.landing_height_m);
  Eigen::Vector3d body = deck + landing_offset + start_offset;
  double yaw = 0.0;
  for (int k = 0; k < steps; ++k) {
    deck::IbvsInput in;
    if (!ImageOfDeck(body, yaw, p.landing_gimbal, t_bc, deck, p.deck_radius_m, &in.deck_px))
      return r;
    in.gimbal = p.landing_gimbal;
    const Eigen::Matrix3d R_wb =
        Eigen::AngleAxisd(yaw, Eigen::Vector3d::UnitZ()).toRotationMatrix();
    if (ff) {
      const Eigen::Vector3d v_b = R_wb.transpose() * v_deck_w;
      in.v_ff_body_m_s = {v_b.x(), v_b.y(), v_b.z()};
    }
    const deck::ServoCommand c = ibvs->Compute(in);
    if (!c.ok()) return r;
    r.final_error_norm = c.error_norm;
    body +=
        dt * R_wb * Eigen::Vector3d(c.cmd.v_body_m_s[0], c.cmd.v_body_m_s[1], c.cmd.v_body_m_s[2]);
    yaw += dt * c.cmd.yaw_rate_rad_s;
    deck += dt * v_deck_w;
  }
  r.rel_err = body - (deck + landing_offset);
  r.yaw = yaw;
  r.ok = true;
  return r;
}

TEST(IbvsClosedLoop, StaticDeckIsReached) {
  for (deck::IbvsFeatures f :
       {deck::IbvsFeatures::kFivePoints, deck::IbvsFeatures::kEllipseMoments}) {
    deck::IbvsParams p;
    p.features = f;
    const SimResult r = Simulate(p, Eigen::Vector3d::Zero(), true, 900, {-0.6, 0.4, -1.5});
    ASSERT_TRUE(r.ok);
    EXPECT_LT(r.rel_err.norm(), 0.01) << "features " << static_cast<int>(f) << " err "
                                      << r.rel_err.transpose() << " yaw " << r.yaw;
    EXPECT_LT(std::abs(r.yaw), 0.05);
  }
}

TEST(IbvsClosedLoop, MovingDeckNeedsFeedForward) {
  deck::IbvsParams p;
  const Eigen::Vector3d v_deck(2.0, 0.5, 0.0);
  const SimResult with_ff = Simulate(p, v_deck, true, 900, {-0.6, 0.4, -1.5});
  const SimResult without = Simulate(p, v_deck, false, 900, {-0.6, 0.4, -1.5});
  ASSERT_TRUE(with_ff.ok);
  ASSERT_TRUE(without.ok);
  EXPECT_LT(with_ff.rel_err.norm(), 0.01) << with_ff.rel_err.transpose();
  EXPECT_LT(with_ff.final_error_norm, 1e-3);
  // Proportional feedback alone keeps a constant lag behind the deck.
  EXPECT_GT(without.rel_err.norm(), 0.05) << without.rel_err.transpose();
  EXPECT_LT(without.rel_err.x(), 0.0);  // behind the deck along its motion
}

TEST(Ibvs, WithholdsCommandsWithAReason) {
  deck::IbvsParams p;
  auto ibvs = Make(p);
  ASSERT_TRUE(ibvs);
  deck::IbvsInput in;
  in.deck_px = {320, 180, 0.0, 10, 0};
  EXPECT_EQ(ibvs->Compute(in).status, deck::ServoStatus::kInvalidEllipse);
  in.deck_px = {NAN, 180, 10, 10, 0};
  EXPECT_EQ(ibvs->Compute(in).status, deck::ServoStatus::kInvalidEllipse);
  in.deck_px = {320, 180, 10, 10, 0};
  in.gimbal.pitch_rad = INFINITY;
  EXPECT_EQ(ibvs->Compute(in).status, deck::ServoStatus::kInvalidGimbal);
  in.gimbal.pitch_rad = -1.0;
  in.v_ff_body_m_s[1] = NAN;
  const deck::ServoCommand c = ibvs->Compute(in);
  EXPECT_EQ(c.status, deck::ServoStatus::kInvalidFeedForward);
  EXPECT_EQ(c.cmd.v_body_m_s[0], 0.0);
  EXPECT_STRNE(deck::ToString(c.status), "ok");
}

TEST(Ibvs, OutputIsSaturatedAndFinite) {
  deck::IbvsParams p;
  p.limits.max_horizontal_m_s = 3.0;
  p.limits.max_vertical_m_s = 1.0;
  p.limits.max_yaw_rate_rad_s = 0.5;
  auto ibvs = Make(p);
  ASSERT_TRUE(ibvs);
  std::mt19937 rng(7);
  std::uniform_real_distribution<double> U(-1.0, 1.0);
  for (int i = 0; i < 500; ++i) {
    deck::IbvsInput in;
    in.deck_px = {320 + 1e5 * U(rng), 180 + 1e5 * U(rng), 1e-3 + 1e4 * std::abs(U(rng)),
                  1e-3 + 1e3 * std::abs(U(rng)), 10 * U(rng)};
    in.gimbal = {kPi * U(rng), kPi * U(rng), kPi * U(rng)};
    in.v_ff_body_m_s = {20 * U(rng), 20 * U(rng), 5 * U(rng)};
    const deck::ServoCommand c = ibvs->Compute(in);
    if (!c.ok()) continue;
    EXPECT_LE(std::hypot(c.cmd.v_body_m_s[0], c.cmd.v_body_m_s[1]), 3.0 + 1e-9);
    EXPECT_LE(std::abs(c.cmd.v_body_m_s[2]), 1.0);
    EXPECT_LE(std::abs(c.cmd.yaw_rate_rad_s), 0.5);
    for (double v : c.cmd.v_body_m_s) EXPECT_TRUE(std::isfinite(v));
  }
}

TEST(Ibvs, SaturateKeepsHorizontalDirectionAndCleansNaN) {
  deck::VelocityLimits lim;
  lim.max_horizontal_m_s = 5.0;
  deck::BodyVelocity v;
  v.v_body_m_s = {6.0, 8.0, -10.0};
  v.yaw_rate_rad_s = NAN;
  EXPECT_TRUE(deck::Saturate(lim, &v));
  EXPECT_NEAR(v.v_body_m_s[0], 3.0, 1e-12);
  EXPECT_NEAR(v.v_body_m_s[1], 4.0, 1e-12);
  EXPECT_EQ(v.v_body_m_s[2], -4.0);
  EXPECT_EQ(v.yaw_rate_rad_s, 0.0);
  deck::BodyVelocity small;
  small.v_body_m_s = {1, 1, 1};
  EXPECT_FALSE(deck::Saturate(lim, &small));
}

TEST(Ibvs, BadParamsNameTheField) {
  std::string why;
  deck::IbvsParams p;
  p.lambda = -1;
  EXPECT_FALSE(deck::Ibvs::Create(p, kK, &why));
  EXPECT_NE(why.find("lambda"), std::string::npos) << why;
  p = deck::IbvsParams{};
  p.t_body_cam_m[2] = 0.6;  // camera below the deck at landing
  EXPECT_FALSE(p.IsValid(&why));
  EXPECT_NE(why.find("t_body_cam_m"), std::string::npos) << why;
  p = deck::IbvsParams{};
  p.limits.max_vertical_m_s = 0;
  EXPECT_FALSE(p.IsValid(&why));
  EXPECT_NE(why.find("max_vertical_m_s"), std::string::npos) << why;
  deck::CameraIntrinsics bad = kK;
  bad.fx = 0;
  EXPECT_FALSE(deck::Ibvs::Create(deck::IbvsParams{}, bad, &why));
  EXPECT_NE(why.find("fx"), std::string::npos) << why;
  p = deck::IbvsParams{};
  p.landing_gimbal.pitch_rad = 0.5;  // looking up: the deck is not imaged
  EXPECT_FALSE(deck::Ibvs::Create(p, kK, &why));
}

TEST(Ibvs, MovedControllerStillWorks) {
  auto a = Make(deck::IbvsParams{});
  ASSERT_TRUE(a);
  deck::Ibvs b = std::move(*a);
  deck::IbvsInput in;
  in.deck_px = {330, 190, 50, 45, 0.3};
  in.gimbal.pitch_rad = -kPi / 2;
  EXPECT_TRUE(b.Compute(in).ok());
}

}  // namespace
