// No heap allocation per frame in the estimator-driven pipeline ("ours") once warmed up: every
// OnLaser and OnFrame call of a closed-loop run at 30 km/h (tracker, estimator, guidance,
// mission) is counted after the first second of tracking. See
// tests/robustness/counting_allocator.hpp.
#include <gtest/gtest.h>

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
  Counting(std::unique_ptr<OursPipeline> inner, long* news, int* counted)
      : inner_(std::move(inner)), news_(news), counted_(counted) {}
  void OnLaser(const LaserReading& r) override {
    if (!warm()) return inner_->OnLaser(r);
    AllocCounter::Start();
    inner_->OnLaser(r);
    AllocCounter::Stop();
    *news_ += AllocCounter::news();
  }
  PipelineOutput OnFrame(const CameraFrame& f, const OnboardInput& in) override {
    if (!warm()) {
      const PipelineOutput out = inner_->OnFrame(f, in);
      if (out.status.deck_detected && t_first_detection_ < 0) t_first_detection_ = in.odometry.t_s;
      last_t_ = in.odometry.t_s;
      return out;
    }
    AllocCounter::Start();
    const PipelineOutput out = inner_->OnFrame(f, in);
    AllocCounter::Stop();
    *news_ += AllocCounter::news();
    ++*counted_;
    last_t_ = in.odometry.t_s;
    return out;
  }
  std::string_view name() const override { return "counting"; }

 private:
  bool warm() const { return t_first_detection_ >= 0 && last_t_ > t_first_detection_ + 1.0; }
  std::unique_ptr<OursPipeline> inner_;
  long* news_;
  int* counted_;
  double t_first_detection_ = -1.0, last_t_ = 0.0;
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
    return std::make_unique<Counting>(std::make_unique<OursPipeline>(op, s), &news, &counted);
  };
  const RunResult r = RunTruckPass(p, 1001, nullptr, &plugins);
  EXPECT_GT(counted, 60) << "too few frames counted (" << ToString(r.outcome) << ")";
  EXPECT_EQ(news, 0) << "operator new calls in " << counted << " frames";
  if (news != 0) AllocCounter::PrintStacks();
}

}  // namespace
}  // namespace deck::sim
