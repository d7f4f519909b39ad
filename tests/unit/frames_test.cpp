// Frames: camera axes for known gimbal angles and the twist transform of Eq. 7.
#include "deck/servo/frames.hpp"

#include <gtest/gtest.h>

#include <Eigen/Dense>
#include <random>

namespace {

constexpr double kPi = 3.14159265358979323846;

Eigen::Matrix3d M(const std::array<double, 9>& R) {
  return Eigen::Map<const Eigen::Matrix<double, 3, 3, Eigen::RowMajor>>(R.data());
}

TEST(Frames, CameraAxesForKnownGimbalAngles) {
  // Zero angles: optical axis forward, image x right, image y down.
  Eigen::Matrix3d R = M(deck::BodyFromCameraRotation({0, 0, 0}));
  EXPECT_TRUE(R.col(2).isApprox(Eigen::Vector3d(1, 0, 0)));
  EXPECT_TRUE(R.col(0).isApprox(Eigen::Vector3d(0, 1, 0)));
  EXPECT_TRUE(R.col(1).isApprox(Eigen::Vector3d(0, 0, 1)));
  // Pitch -90 deg: looking down, image x right, image y towards the back.
  R = M(deck::BodyFromCameraRotation({0, -kPi / 2, 0}));
  EXPECT_TRUE(R.col(2).isApprox(Eigen::Vector3d(0, 0, 1), 1e-12));
  EXPECT_TRUE(R.col(0).isApprox(Eigen::Vector3d(0, 1, 0), 1e-12));
  EXPECT_TRUE(R.col(1).isApprox(Eigen::Vector3d(-1, 0, 0), 1e-12));
  // Pitch +30 deg raises the optical axis (z up is negative in FRD).
  R = M(deck::BodyFromCameraRotation({0, kPi / 6, 0}));
  EXPECT_LT(R(2, 2), 0.0);
  // Yaw +90 deg: optical axis to the right.
  R = M(deck::BodyFromCameraRotation({0, 0, kPi / 2}));
  EXPECT_TRUE(R.col(2).isApprox(Eigen::Vector3d(0, 1, 0), 1e-12));
  EXPECT_NEAR(R.determinant(), 1.0, 1e-12);
}

// A body twist moves the camera centre with v + w x t_bc; cVb must give that velocity and
// the angular velocity, both in camera coordinates.
TEST(Frames, TwistMatrixMovesTheCameraCentre) {
  std::mt19937 rng(3);
  std::uniform_real_distribution<double> U(-1, 1);
  for (int i = 0; i < 50; ++i) {
    const deck::GimbalAngles g{U(rng), U(rng) * 1.5, U(rng) * 3};
    const std::array<double, 3> t{U(rng), U(rng), U(rng)};
    const deck::Pose3 T = deck::BodyFromCamera(g, t);
    const std::array<double, 36> V = deck::CameraFromBodyTwist(T);
    const Eigen::Matrix<double, 6, 6> Vm =
        Eigen::Map<const Eigen::Matrix<double, 6, 6, Eigen::RowMajor>>(V.data());
    Eigen::Matrix<double, 6, 1> tw;
    tw << U(rng), U(rng), U(rng), U(rng), U(rng), U(rng);
    const Eigen::Vector3d v = tw.head<3>(), w = tw.tail<3>();
    const Eigen::Vector3d t_bc(t[0], t[1], t[2]);
    const Eigen::Matrix3d R_bc = M(T.R);
    const Eigen::Matrix<double, 6, 1> c = Vm * tw;
    EXPECT_TRUE(c.head<3>().isApprox(R_bc.transpose() * (v + w.cross(t_bc)), 1e-12));
    EXPECT_TRUE(c.tail<3>().isApprox(R_bc.transpose() * w, 1e-12));
  }
}

TEST(Frames, FiniteCheck) {
  EXPECT_TRUE((deck::GimbalAngles{0, 1, 2}).IsFinite());
  EXPECT_FALSE((deck::GimbalAngles{0, NAN, 2}).IsFinite());
}

}  // namespace
