/// \file
/// \brief "ours" (issue 15): the estimator-driven onboard pipeline, tracker -> deck motion
/// estimator (deck/estimate/deck_estimator.hpp) -> rendezvous guidance and landing mission
/// with go-around (deck/guidance/landing_mission.hpp). It sees what `PaperPipeline` sees (the
/// frame, the gimbal encoders, the lasers, the odometry with the IMU attitude, the nominal truck
/// speed) and runs the same tracker; only the estimation, the law and the mission differ, so
/// the two compare on the same seeds (`deckbench sim --compare-controllers`).
///
/// Per frame: the lasers received up to the frame's exposure time are replayed into the
/// estimator in time order (the frame arrives 30-60 ms after its exposure, so later samples
/// wait for the next frame), the estimator is predicted to the exposure and updated with the
/// raw ring detection (or the close-range centre as a bearing), and the mission is stepped on
/// the estimate predicted to when the command will act (decision time + command latency). The
/// camera attitude is the IMU attitude composed with the gimbal's joint encoders
/// (deck::CameraAttitude), so the roll of a pitch-only gimbal on a tilting quadrotor is
/// accounted for. The nominal truck speed serves only the laser hand-off (and, optionally, as
/// the estimator's prior); the feed-forward is the estimated deck velocity.
///
/// \code
///   deck::sim::ScenarioParams p = deck::sim::ScenarioParams::ForSpeed(30.0);
///   p.controller = deck::sim::Controller::kOurs;       // or a RunPlugins factory:
///   deck::sim::RunResult r = deck::sim::RunTruckPass(p, 7);
///   deck::sim::RunPlugins plugins;
///   plugins.pipeline = deck::sim::MakeOursFactory(p.ours);
/// \endcode
///
/// After construction, OnLaser and OnTrack (OnFrame after the tracker) allocate nothing
/// (tests/unit/alloc_ours_pipeline_test.cpp); the tracker's own buffers grow only at a new
/// high-water mark of the scene (deck::DeckTracker).
#pragma once

#include <array>
#include <memory>
#include <string>
#include <string_view>

#include "deck/estimate/deck_estimator.hpp"
#include "deck/guidance/landing_mission.hpp"
#include "deck/mission/lasers.hpp"
#include "deck/sim/pipeline.hpp"
#include "deck/track/deck_tracker.hpp"

namespace deck::sim {

/// Which onboard pipeline a run flies (`deckbench sim --controller`).
enum class Controller { kPaper, kOurs };
const char* ToString(Controller c);

struct OursPipelineParams {
  /// The tracker; the simulator copies the paper pipeline's (ScenarioParams::pipeline.tracker)
  /// unless `own_tracker` is set, so both controllers see the same detections.
  DeckTrackerParams tracker;
  bool own_tracker = false;
  /// Estimator; ring_radius_m and t_body_cam_m are overwritten from the deck and the gimbal.
  DeckEstimatorParams estimator;
  /// Mission and guidance; t_body_cam_m is overwritten from the gimbal.
  RendezvousMissionParams mission;
  LaserParams lasers;  ///< passing-vehicle detector (the laser hand-off's event)
  /// Command latency the estimate is predicted over (the autopilot's, not known exactly), s,
  /// >= 0.
  double command_latency_s = 0.06;
  /// Height of the body origin above the bottom of the legs, m, > 0: the guidance's contact
  /// height; the contact range is this + contact_range_margin_m.
  double legs_below_body_m = 0.15;
  double contact_range_margin_m = 0.02;  ///< m, >= 0
  /// Use the nominal truck velocity as the estimator's prior (1-sigma, m/s); <= 0: the
  /// estimator starts from its own wide prior and learns the speed from vision alone.
  double prior_velocity_sigma_m_s = 0.0;
  /// Horizontal acceleration feed-forward sent with the velocity set-point (MAVLink afx/afy),
  /// a_ff = this x (v_set - v_odometry), 1/s, >= 0: it stiffens the autopilot's velocity loop
  /// (PX4's velocity PID rises in about 1 s, too slow to hold a deck at a few centimetres in
  /// the last metre). 0: velocity set-points only.
  double velocity_boost_1_s = 0.0;
  /// Pixel noise of a close-range centre (bearing update), px, > 0.
  double center_sigma_px = 2.0;
  bool IsValid(std::string* why) const;
};

class OursPipeline final : public OnboardPipeline {
 public:
  /// Params must be valid (DECK_ENSURE).
  OursPipeline(const OursPipelineParams& params, const PipelineSetup& setup);
  ~OursPipeline() override;
  void OnLaser(const LaserReading& reading) override;
  PipelineOutput OnFrame(const CameraFrame& frame, const OnboardInput& in) override;
  /// OnFrame after the tracking step: the same, on a track computed elsewhere (a caller with
  /// its own tracker; the allocation test). `frame.image` is not read.
  PipelineOutput OnTrack(const TrackedDeck& track, const CameraFrame& frame,
                         const OnboardInput& in);
  std::string_view name() const override { return "ours"; }

  /// The estimator and mission, for traces and tests.
  const DeckEstimator& estimator() const;
  const RendezvousMissionOutput& mission() const;

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

/// A factory that builds an OursPipeline per run.
PipelineFactory MakeOursFactory(const OursPipelineParams& params);

/// MissionState the simulator records for a LandingState (SEARCH: hover, or triggered once
/// the laser hand-off started; APPROACH and GO_AROUND: catch-up; DESCEND: servo; LANDED: done).
MissionState ToMissionState(LandingState s, bool laser_started);

}  // namespace deck::sim
