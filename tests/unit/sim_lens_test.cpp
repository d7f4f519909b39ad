// The simulator's lens (issue 16): frames rendered through a barrel distortion, the pipeline's
// tracker seeing through its calibration, and the closed loop ending on the deck as the
// pinhole run of the same intrinsics does.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <cstdio>
#include <string>
#include <vector>

#include <opencv2/core.hpp>

#include "deck/sim/truck_pass.hpp"

namespace {

using deck::DistortionModel;
using deck::sim::Outcome;
using deck::sim::RunResult;
using deck::sim::ScenarioParams;

// 15 km/h through the intrinsics of bench/cameras/plumb_bob_k1_-0.3.yaml (f = 560 px: the
// strongest barrel that stays one-to-one to the corners of 640x360); `k1` 0 is its pinhole.
ScenarioParams Scenario(double k1, bool calibrated) {
  ScenarioParams p = ScenarioParams::ForSpeed(15.0);
  p.camera.K = {560.0, 560.0, 320.0, 180.0, 640, 360};
  if (k1 != 0.0) {
    p.camera.distortion = DistortionModel::kPlumbBob;
    p.camera.distortion_coeffs = {k1, 0, 0, 0, 0, 0, 0, 0};
    p.camera.pipeline_knows_distortion = calibrated;
  }
  return p;
}

bool OnDeck(const RunResult& r) {
  return r.outcome == Outcome::kLanded || r.outcome == Outcome::kHard;
}

struct Frames {
  std::vector<cv::Mat> images;
  int detected = 0, undistorted = 0;
};

// The first frames of a short run, and on how many detected frames the ring in undistorted px
// differs from the frame's (by more than 0.5 px in centre or major axis).
Frames FirstFrames(ScenarioParams p, std::uint64_t seed) {
  p.max_time_s = 2.5;
  Frames f;
  deck::sim::RunObserver obs;
  obs.on_frame = [&f](const deck::sim::FrameRecord& r) {
    if (f.images.size() < 3) f.images.push_back(r.image->clone());
    if (r.track.status == deck::TrackStatus::kDetected) {
      ++f.detected;
      const deck::Ellipse &e = r.track.ellipse, &u = r.track.ellipse_undistorted;
      if (r.track.undistorted_valid && std::abs(u.cx - e.cx) + std::abs(u.cy - e.cy) +
                                               std::abs(std::max(u.a, u.b) - std::max(e.a, e.b)) >
                                           0.5)
        ++f.undistorted;
    }
  };
  deck::sim::RunTruckPass(p, seed, &obs);
  return f;
}

TEST(SimLens, CameraParamsRejectAFoldingLensNamingTheField) {
  ScenarioParams p = ScenarioParams::ForSpeed(15.0);
  std::string why;
  // The default 380 px camera: k1 = -0.3 folds back inside the frame.
  p.camera.distortion = DistortionModel::kPlumbBob;
  p.camera.distortion_coeffs = {-0.3, 0, 0, 0, 0, 0, 0, 0};
  EXPECT_FALSE(p.IsValid(&why));
  EXPECT_NE(why.find("distortion"), std::string::npos) << why;
  p.camera.distortion = DistortionModel::kNone;
  EXPECT_FALSE(p.IsValid(&why));
  EXPECT_NE(why.find("distortion_coeffs"), std::string::npos) << why;
  EXPECT_TRUE(Scenario(-0.3, true).IsValid(&why)) << why;
}

TEST(SimLens, FramesAreRenderedThroughTheLensWithOrWithoutTheCalibration) {
  const Frames pin = FirstFrames(Scenario(0.0, true), 3);
  const Frames cal = FirstFrames(Scenario(-0.3, true), 3);
  const Frames raw = FirstFrames(Scenario(-0.3, false), 3);
  ASSERT_FALSE(pin.images.empty());
  ASSERT_FALSE(cal.images.empty());
  ASSERT_FALSE(raw.images.empty());
  // The calibration goes to the pipeline only: the first frame (before the two runs' commands
  // differ) is the same through the lens either way, and far from the pinhole's.
  EXPECT_EQ(cv::norm(cal.images[0], raw.images[0], cv::NORM_L1), 0.0);
  const double mad = cv::norm(pin.images[0], raw.images[0], cv::NORM_L1) /
                     static_cast<double>(pin.images[0].total());
  EXPECT_GT(mad, 4.0) << "mean absolute difference to the pinhole frame, grey levels";
  // The tracker sees through the calibration only when it is given.
  EXPECT_GT(cal.detected, 0);
  EXPECT_GT(cal.undistorted, cal.detected / 2);
  EXPECT_EQ(raw.undistorted, 0);
}

// The ours controller (issue 15) through the lens: seed 7 missed the deck when the estimator
// was fed the detection's own undistorted ellipse (not set on the tracker's probe path).
TEST(SimLens, OursControllerLandsThroughTheLensAsThroughThePinhole) {
  ScenarioParams pin_p = Scenario(0.0, true), cal_p = Scenario(-0.3, true);
  pin_p.controller = cal_p.controller = deck::sim::Controller::kOurs;
  const RunResult pin = deck::sim::RunTruckPass(pin_p, 7);
  const RunResult cal = deck::sim::RunTruckPass(cal_p, 7);
  SCOPED_TRACE(std::string("pinhole ") + ToString(pin.outcome) + " " + pin.detail + ", lens " +
               ToString(cal.outcome) + " " + cal.detail);
  EXPECT_EQ(pin.outcome, Outcome::kLanded);
  EXPECT_EQ(cal.outcome, pin.outcome);
}

TEST(SimLens, BarrelLensWithCalibrationEndsOnDeckAsThePinholeRun) {
  for (std::uint64_t seed : {1u, 2u}) {
    const RunResult pin = deck::sim::RunTruckPass(Scenario(0.0, true), seed);
    const RunResult cal = deck::sim::RunTruckPass(Scenario(-0.3, true), seed);
    SCOPED_TRACE("seed " + std::to_string(seed) + ": pinhole " + ToString(pin.outcome) + " " +
                 pin.detail + ", lens " + ToString(cal.outcome) + " " + cal.detail);
    EXPECT_TRUE(OnDeck(pin));
    EXPECT_EQ(OnDeck(cal), OnDeck(pin));
    EXPECT_GT(cal.detection_rate, 0.8);
    std::printf("seed %d: touchdown error pinhole %.3f m, barrel lens %.3f m\n",
                static_cast<int>(seed), pin.touchdown_error_m, cal.touchdown_error_m);
  }
}

}  // namespace
