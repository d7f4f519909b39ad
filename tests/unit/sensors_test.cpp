// Sensors: the gimbal's slew limit, lag and stabilisation for each axis option; the lasers' ray
// casting; the camera parameter checks.
#include "deck/sim/sensors.hpp"

#include <gtest/gtest.h>

#include <Eigen/Geometry>
#include <cmath>
#include <string>

namespace {

using deck::sim::GimbalAxes;
using deck::sim::GimbalSim;
using deck::sim::GimbalSimParams;

Eigen::Matrix3d Rzyx(double yaw, double pitch, double roll) {
  return (Eigen::AngleAxisd(yaw, Eigen::Vector3d::UnitZ()) *
          Eigen::AngleAxisd(pitch, Eigen::Vector3d::UnitY()) *
          Eigen::AngleAxisd(roll, Eigen::Vector3d::UnitX()))
      .toRotationMatrix();
}

// Camera optical axis in the levelled frame for a body attitude and the gimbal's joints.
Eigen::Vector3d OpticalAxisLevel(const GimbalSim& g, double roll, double pitch) {
  const std::array<double, 9> Rbc = g.BodyFromCameraRotation();
  Eigen::Matrix3d R;
  for (int r = 0; r < 3; ++r)
    for (int c = 0; c < 3; ++c) R(r, c) = Rbc[static_cast<size_t>(3 * r + c)];
  return Rzyx(0.0, pitch, roll) * R * Eigen::Vector3d::UnitZ();
}

TEST(GimbalSim, SlewLimitedAndLagged) {
  GimbalSimParams p;
  p.lag_s = 0.05;
  GimbalSim g(p);
  g.Reset(-1.5, 0.0, 0.0, 0.0);
  g.SetSetpoint(-0.5);  // 1 rad up: slew-limited at 2 rad/s first
  const double dt = 1.0 / 300.0;
  double prev = g.stabilised_pitch_rad();
  for (int i = 0; i < 300; ++i) {
    g.Step(dt, 0.0, 0.0, 0.0);
    EXPECT_LE(g.stabilised_pitch_rad() - prev, p.max_rate_rad_s * dt + 1e-12);
    prev = g.stabilised_pitch_rad();
  }
  EXPECT_NEAR(g.stabilised_pitch_rad(), -0.5, 1e-4);
  // A small step follows the first-order lag: 63% after lag_s.
  g.SetSetpoint(-0.45);
  for (int i = 0; i < 15; ++i) g.Step(dt, 0.0, 0.0, 0.0);
  EXPECT_NEAR((g.stabilised_pitch_rad() + 0.5) / 0.05, 1.0 - std::exp(-15 * dt / 0.05), 0.03);
}

// Pitch-only: the body's pitch is compensated, its roll is not; 2-axis: both are.
TEST(GimbalSim, StabilisesTheConfiguredAxes) {
  const double roll = 0.3, pitch = -0.25, sp = -1.2, dt = 1.0 / 300.0;
  for (GimbalAxes axes : {GimbalAxes::kPitch, GimbalAxes::kPitchRoll, GimbalAxes::kThreeAxis}) {
    SCOPED_TRACE(deck::sim::ToString(axes));
    GimbalSimParams p;
    p.axes = axes;
    GimbalSim g(p);
    g.Reset(sp, 0.0, 0.0, 0.0);
    for (int i = 0; i < 300; ++i) g.Step(dt, roll, pitch, 0.0);
    const Eigen::Vector3d z = OpticalAxisLevel(g, roll, pitch);
    if (axes == GimbalAxes::kPitch) {
      EXPECT_NEAR(g.joints().pitch_rad, sp - pitch, 1e-6);
      EXPECT_EQ(g.joints().roll_rad, 0.0);
      EXPECT_GT(std::abs(z.y()), 0.05);  // the camera looks sideways with the body roll
    } else {
      // Levelled camera at the set-point pitch: optical axis (cos sp, 0, -sin sp).
      EXPECT_NEAR(z.x(), std::cos(sp), 1e-6);
      EXPECT_NEAR(z.y(), 0.0, 1e-6);
      EXPECT_NEAR(z.z(), -std::sin(sp), 1e-6);
    }
  }
}

TEST(GimbalSim, ParamsRejectBadValues) {
  GimbalSimParams p;
  std::string why;
  EXPECT_TRUE(p.IsValid(&why)) << why;
  p.lag_s = -0.1;
  EXPECT_FALSE(p.IsValid(&why));
  EXPECT_NE(why.find("lag_s"), std::string::npos) << why;
}

TEST(Lasers, RayHitsRoofOrGround) {
  const deck::sim::LaserSimParams lp;
  const auto dirs = deck::sim::LaserDirectionsBody(lp);
  EXPECT_NEAR(dirs[1].z(), 1.0, 1e-12);
  EXPECT_NEAR(dirs[0].norm(), 1.0, 1e-12);
  const Eigen::Matrix3d R = Eigen::Matrix3d::Identity();
  const Eigen::Vector3d truck(0.0, 0.0, -1.5);  // roof centre 1.5 m up
  const Eigen::Vector3d o(0.0, 0.0, -4.0);
  EXPECT_NEAR(deck::sim::CastRay(o, dirs[1], R, truck, 3.0, 1.5, 1.5), 2.5, 1e-12);
  const Eigen::Vector3d o2(10.0, 0.0, -4.0);  // beside the truck: the ground
  EXPECT_NEAR(deck::sim::CastRay(o2, dirs[1], R, truck, 3.0, 1.5, 1.5), 4.0, 1e-12);
}

TEST(CameraSimParams, LatencyAndDropsChecked) {
  deck::sim::CameraSimParams c;
  std::string why;
  EXPECT_TRUE(c.IsValid(&why)) << why;
  c.latency_min_s = 0.1;
  c.latency_max_s = 0.05;
  EXPECT_FALSE(c.IsValid(&why));
  EXPECT_NE(why.find("latency_min_s"), std::string::npos) << why;
  c = deck::sim::CameraSimParams();
  c.frame_drop_probability = 1.0;
  EXPECT_FALSE(c.IsValid(&why));
  EXPECT_NE(why.find("frame_drop_probability"), std::string::npos) << why;
}

}  // namespace
