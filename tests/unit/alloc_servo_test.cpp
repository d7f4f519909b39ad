// Zero heap allocations per frame in the control path once warmed up: Ibvs::Compute (both
// feature sets, constant and adaptive gain) and GimbalController::Compute. See
// tests/robustness/counting_allocator.hpp.
#include <gtest/gtest.h>

#include <cmath>
#include <random>

#include "counting_allocator.hpp"
#include "deck/servo/gimbal.hpp"
#include "deck/servo/ibvs.hpp"

namespace deck {
namespace {

using test::AllocCounter;

const CameraIntrinsics kK{380.0, 380.0, 320.0, 180.0, 640, 360};

void ExpectNoAllocation(const char* what) {
  EXPECT_EQ(AllocCounter::news(), 0) << what << ": operator new called per frame";
  if (AllocCounter::malloc_counted()) {
    EXPECT_EQ(AllocCounter::mallocs(), 0)
        << what << ": malloc-level allocations per frame (" << AllocCounter::bytes() << " bytes)";
  }
  if (AllocCounter::news() != 0 || (AllocCounter::malloc_counted() && AllocCounter::mallocs()))
    AllocCounter::PrintStacks();
}

TEST(AllocServo, CounterSeesAllocations) {
  EXPECT_TRUE(AllocCounter::SelfTest()) << "the replaced operator new / malloc is not in effect";
}

TEST(AllocServo, IbvsComputeAllocatesNothingPerFrame) {
  for (IbvsFeatures f : {IbvsFeatures::kFivePoints, IbvsFeatures::kEllipseMoments}) {
    for (bool adaptive : {false, true}) {
      IbvsParams p;
      p.features = f;
      p.adaptive_gain = adaptive;
      p.control_yaw = !adaptive;
      std::string why;
      std::unique_ptr<Ibvs> ibvs = Ibvs::Create(p, kK, &why);
      ASSERT_TRUE(ibvs) << why;
      std::mt19937 rng(3);
      std::uniform_real_distribution<double> U(-1.0, 1.0);
      std::vector<IbvsInput> inputs(64);
      for (IbvsInput& in : inputs) {
        in.deck_px = {320 + 250 * U(rng), 180 + 150 * U(rng), 20 + 60 * std::abs(U(rng)),
                      15 + 50 * std::abs(U(rng)), 3.0 * U(rng)};
        in.gimbal = {0.1 * U(rng), -1.5 + 1.2 * std::abs(U(rng)), 0.1 * U(rng)};
        in.v_ff_body_m_s = {8.0 * U(rng), U(rng), 0.0};
      }
      inputs[5].deck_px.a = -1.0;  // a withheld command takes the same path
      for (const IbvsInput& in : inputs) ibvs->Compute(in);  // warm-up
      int ok = 0;
      AllocCounter::Start();
      for (int pass = 0; pass < 20; ++pass)
        for (const IbvsInput& in : inputs) ok += ibvs->Compute(in).ok();
      AllocCounter::Stop();
      EXPECT_GT(ok, 1000);
      ExpectNoAllocation(f == IbvsFeatures::kFivePoints ? "Ibvs five points" : "Ibvs moments");
    }
  }
}

TEST(AllocServo, GimbalComputeAllocatesNothingPerFrame) {
  GimbalController g(GimbalParams{}, kK);
  g.SetDesiredCenterPx(320.0, 275.0);
  const Ellipse e{330.0, 200.0, 40.0, 30.0, 0.2};
  g.Compute(e, -1.0, 1.0 / 30.0);
  double pitch = -1.0;
  AllocCounter::Start();
  for (int i = 0; i < 1000; ++i) pitch = g.Compute(e, pitch, 1.0 / 30.0).pitch_setpoint_rad;
  AllocCounter::Stop();
  EXPECT_TRUE(std::isfinite(pitch));
  ExpectNoAllocation("GimbalController");
}

}  // namespace
}  // namespace deck
