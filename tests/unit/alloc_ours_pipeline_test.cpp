// No heap allocation per frame in the estimator-driven pipeline ("ours") once warmed up: every
// OnLaser and OnTrack call of a closed-loop run at 30 km/h (odometry interpolation, estimator,
// guidance, mission) is counted after the first second of tracking. The tracker runs outside
// the count: its detector's buffers grow at a new high-water mark of the scene, which a
// closed-loop run keeps meeting (alloc_tracker_test covers it on repeated frames). See
// tests/robustness/counting_allocator.hpp.
#include <gtest/gtest.h>

#include <cstdio>
#include <memory>

#include "counting_allocator.hpp"
#include "deck/sim/ours_pipeline.hpp"
#include "deck/sim/truck_pass.hpp"

namespace deck::sim {
namespace {

using test::AllocCounter;

// Wraps the pipeline under test and counts what its calls allocate once warmed up.
class Counting final : public OnboardPipeline {
 public:
  Counting(std::unique_ptr<OursPipeline> inner, const DeckTrackerParams& tp, long* news,
           int* counted)
      : inner_(std::move(inner)), tracker_(tp), news_(news), counted_(counted) {}
  void OnLaser(const LaserReading& r) override {
    if (!warm()) return inner_->OnLaser(r);
    AllocCounter::Start();
    inner_->OnLaser(r);
    AllocCounter::Stop();
    *news_ += AllocCounter::news();
    if (AllocCounter::news() != 0 && !printed_) {
      printed_ = true;
      std::printf("OnLaser at t = %.2f s allocated:\n", r.t_s);
      AllocCounter::PrintStacks();
    }
  }
  PipelineOutput OnFrame(const CameraFrame& f, const OnboardInput& in) override {
    const TrackedDeck td = tracker_.Track(f.image, f.t_exposure_s);
    if (!warm()) {
      const PipelineOutput out = inner_->OnTrack(td, f, in);
      if (out.status.deck_detected && t_first_detection_ < 0) t_first_detection_ = in.odometry.t_s;
      last_t_ = in.odometry.t_s;
      return out;
    }
    AllocCounter::Start();
    const PipelineOutput out = inner_->OnTrack(td, f, in);
    AllocCounter::Stop();
    *news_ += AllocCounter::news();
    if (AllocCounter::news() != 0 && !printed_) {
      printed_ = true;
      std::printf("OnTrack at t = %.2f s allocated:\n", in.odometry.t_s);
      AllocCounter::PrintStacks();
    }
    ++*counted_;
    last_t_ = in.odometry.t_s;
    return out;
  }
  std::string_view name() const override { return "counting"; }

 private:
  bool warm() const { return t_first_detection_ >= 0 && last_t_ > t_first_detection_ + 1.0; }
  std::unique_ptr<OursPipeline> inner_;
  DeckTracker tracker_;
  long* news_;
  int* counted_;
  double t_first_detection_ = -1.0, last_t_ = 0.0;
  bool printed_ = false;
};

TEST(AllocOursPipeline, CounterSeesAllocations) {
  EXPECT_TRUE(AllocCounter::SelfTest()) << "the replaced operator new / malloc is not in effect";
}

TEST(AllocOursPipeline, NoHeapAllocationPerFrameOnceWarm) {
  ScenarioParams p = ScenarioParams::ForSpeed(30.0);
  p.controller = Controller::kOurs;
  const OursPipelineParams op = OursParamsFor(p);
  long news = 0;
  int counted = 0;
  RunPlugins plugins;
  plugins.pipeline = [&](const PipelineSetup& s) -> std::unique_ptr<OnboardPipeline> {
    return std::make_unique<Counting>(std::make_unique<OursPipeline>(op, s), op.tracker, &news,
                                      &counted);
  };
  const RunResult r = RunTruckPass(p, 1001, nullptr, &plugins);
  EXPECT_GT(counted, 60) << "too few frames counted (" << ToString(r.outcome) << ")";
  EXPECT_EQ(news, 0) << "operator new calls in " << counted << " frames";
}

}  // namespace
}  // namespace deck::sim
