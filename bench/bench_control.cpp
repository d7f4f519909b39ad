// BM_<Stage>_<Variant> for the per-frame control path: one call per benchmark iteration, over a
// fixed set of 64 inputs (random views of the deck, gimbal pitches from -86 to -17 degrees).
//   BM_Ibvs_FivePoints, BM_Ibvs_EllipseMoments: deck::Ibvs::Compute (allocation-free);
//   BM_Ibvs_ViSPServoTask: the same law through a vpServo task, as Compute did before (peer);
// Run single-thread on one core:  taskset -c 0 build/bench/bench_control
#include <benchmark/benchmark.h>
#include <visp3/visual_features/vpFeaturePoint.h>
#include <visp3/vs/vpServo.h>

#include <cmath>
#include <random>
#include <vector>

#include "deck/servo/ibvs.hpp"

namespace {

const deck::CameraIntrinsics kK{380.0, 380.0, 320.0, 180.0, 640, 360};

std::vector<deck::IbvsInput> Inputs() {
  std::mt19937 rng(11);
  std::uniform_real_distribution<double> U(-1.0, 1.0);
  std::vector<deck::IbvsInput> v(64);
  for (deck::IbvsInput& in : v) {
    in.deck_px = {320 + 250 * U(rng), 180 + 150 * U(rng), 20 + 60 * std::abs(U(rng)),
                  15 + 50 * std::abs(U(rng)), 3.0 * U(rng)};
    in.gimbal = {0.0, -1.5 + 1.2 * std::abs(U(rng)), 0.0};
    in.v_ff_body_m_s = {8.0, 0.0, 0.0};
  }
  return v;
}

deck::IbvsParams SimParams(deck::IbvsFeatures f) {
  deck::IbvsParams p;  // as deck::sim::ScenarioParams::Default() sets it
  p.features = f;
  p.lambda = 7.0;
  p.control_yaw = false;
  p.landing_gimbal.pitch_rad = -80.0 * M_PI / 180.0;
  p.limits.max_vertical_m_s = 0.8;
  p.deck_radius_m = 0.525;
  return p;
}

void RunIbvs(benchmark::State& state, deck::IbvsFeatures f) {
  std::string why;
  auto ibvs = deck::Ibvs::Create(SimParams(f), kK, &why);
  if (!ibvs) {
    state.SkipWithError(why.c_str());
    return;
  }
  const std::vector<deck::IbvsInput> in = Inputs();
  size_t i = 0;
  for (auto _ : state) {
    deck::ServoCommand c = ibvs->Compute(in[i++ & 63]);
    benchmark::DoNotOptimize(c);
  }
  state.SetItemsProcessed(state.iterations());
}

void BM_Ibvs_FivePoints(benchmark::State& state) {
  RunIbvs(state, deck::IbvsFeatures::kFivePoints);
}
void BM_Ibvs_EllipseMoments(benchmark::State& state) {
  RunIbvs(state, deck::IbvsFeatures::kEllipseMoments);
}

// The previous implementation of Compute (vpServo::computeControlLaw per call), kept as the peer.
void BM_Ibvs_ViSPServoTask(benchmark::State& state) {
  const deck::IbvsParams p = SimParams(deck::IbvsFeatures::kFivePoints);
  std::string why;
  auto ibvs = deck::Ibvs::Create(p, kK, &why);
  if (!ibvs) {
    state.SkipWithError(why.c_str());
    return;
  }
  const double Z = ibvs->DesiredDepthM();
  const double* ss = ibvs->DesiredFeatures();
  vpServo task;
  task.setServo(vpServo::EYEINHAND_L_cVe_eJe);
  task.setInteractionMatrixType(vpServo::DESIRED, vpServo::PSEUDO_INVERSE);
  task.setLambda(p.lambda);
  vpMatrix bJb(6, 4, 0.0);
  bJb[0][0] = bJb[1][1] = bJb[2][2] = 1.0;
  vpFeaturePoint pts[5], pts_d[5];
  for (int i = 0; i < 5; ++i) {
    pts_d[i].buildFrom(ss[2 * i], ss[2 * i + 1], Z);
    pts[i].buildFrom(ss[2 * i], ss[2 * i + 1], Z);
    task.addFeature(pts[i], pts_d[i]);
  }
  const std::vector<deck::IbvsInput> in = Inputs();
  size_t i = 0;
  for (auto _ : state) {
    const deck::IbvsInput& x = in[i++ & 63];
    const deck::Pose3 Tbc = deck::BodyFromCamera(x.gimbal, p.t_body_cam_m);
    vpHomogeneousMatrix bMc;
    for (unsigned r = 0; r < 3; ++r) {
      for (unsigned c = 0; c < 3; ++c) bMc[r][c] = Tbc.R[3 * r + c];
      bMc[r][3] = Tbc.t[r];
    }
    task.set_cVe(vpVelocityTwistMatrix(bMc.inverse()));
    task.set_eJe(bJb);
    const std::array<double, 10> s = deck::FivePointFeatures(x.deck_px, kK);
    for (int k = 0; k < 5; ++k) pts[k].buildFrom(s[2 * k], s[2 * k + 1], Z);
    vpColVector q = task.computeControlLaw();
    benchmark::DoNotOptimize(q);
  }
  state.SetItemsProcessed(state.iterations());
}

}  // namespace

BENCHMARK(BM_Ibvs_FivePoints);
BENCHMARK(BM_Ibvs_EllipseMoments);
BENCHMARK(BM_Ibvs_ViSPServoTask);

BENCHMARK_MAIN();
