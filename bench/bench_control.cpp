// BM_<Stage>_<Variant> for the per-frame control path: one call per benchmark iteration, over a
// fixed set of 64 inputs (random views of the deck, gimbal pitches from -86 to -17 degrees).
//   BM_Ibvs_FivePoints, BM_Ibvs_EllipseMoments: deck::Ibvs::Compute (allocation-free);
//   BM_Ibvs_ViSPServoTask: the same law through a vpServo task, as Compute did before (peer);
//   BM_DeckFix_AreaRadius, BM_DeckFix_LevelCircleFit: one ring image -> position + covariance;
//   BM_DeckEstimator_Frame: one camera frame of the estimator (predict, ring fix update, three
//     laser updates, the prediction to the actuation time);
//   BM_LevelServo_Compute, BM_RendezvousMission_Step: the per-frame laws.
// Run single-thread on one core:  taskset -c 0 build/bench/bench_control
#include <benchmark/benchmark.h>
#include <visp3/visual_features/vpFeaturePoint.h>
#include <visp3/vs/vpServo.h>

#include <Eigen/Core>
#include <cmath>
#include <random>
#include <vector>

#include "deck/estimate/deck_estimator.hpp"
#include "deck/estimate/level_view.hpp"
#include "deck/guidance/landing_mission.hpp"
#include "deck/guidance/level_servo.hpp"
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

// Ring images of a deck 0.5..8 m ahead and 1..3 m below, seen by a camera aimed at it from a
// body rolling and pitching by up to 0.2 rad.
struct View {
  deck::Ellipse e;
  Eigen::Matrix3d R_w_cam, R_w_body;
};
std::vector<View> Views() {
  std::mt19937 rng(5);
  std::uniform_real_distribution<double> U(-1.0, 1.0);
  std::vector<View> v;
  while (v.size() < 64) {
    const Eigen::Vector3d q(4.25 + 3.75 * U(rng), 0.5 * U(rng), 2.0 + U(rng));
    View w;
    w.R_w_body = deck::BodyAttitude(0.2 * U(rng), 0.2 * U(rng), 0.0);
    const double pitch = std::atan2(-q.z(), q.x()) - std::asin(-w.R_w_body(2, 0));
    w.R_w_cam = deck::CameraAttitude(w.R_w_body, deck::GimbalAngles{0.0, pitch, 0.0});
    if (deck::ProjectLevelCircle(q, 0.525, kK, w.R_w_cam, &w.e)) v.push_back(w);
  }
  return v;
}

void RunFix(benchmark::State& state, deck::DeckFixMethod m) {
  const std::vector<View> views = Views();
  const deck::EllipseNoiseParams noise;
  size_t i = 0;
  for (auto _ : state) {
    const View& w = views[i++ & 63];
    deck::DeckFix fix;
    deck::DeckFixFromEllipse(w.e, deck::EllipseNoiseCovariance(w.e, noise), kK, w.R_w_cam,
                             Eigen::Vector3d(0.005, 0.005, 0.003), 0.525, &fix, m);
    benchmark::DoNotOptimize(fix);
  }
  state.SetItemsProcessed(state.iterations());
}
void BM_DeckFix_AreaRadius(benchmark::State& s) { RunFix(s, deck::DeckFixMethod::kAreaRadius); }
void BM_DeckFix_LevelCircleFit(benchmark::State& s) {
  RunFix(s, deck::DeckFixMethod::kLevelCircleFit);
}

void BM_DeckEstimator_Frame(benchmark::State& state) {
  const std::vector<View> views = Views();
  deck::DeckEstimatorParams p;
  p.ring_radius_m = 0.525;
  p.max_coast_s = 1e9;    // the replayed views are not one trajectory: never lose the track
  p.gate_fix_chi2 = 1e9;  // ... nor gate it
  deck::DeckEstimator est(p);
  const Eigen::Vector3d v_uav(8.0, 0.0, 0.0);
  double t = 0.0;
  size_t i = 0;
  for (auto _ : state) {
    const View& w = views[i++ & 63];
    for (int l = 0; l < 3; ++l) {
      est.Predict(t += 0.01, v_uav);
      est.UpdateNadirRange(2.4, w.R_w_body);
    }
    est.Predict(t += 0.0033, v_uav);
    est.UpdateEllipse(w.e, 1.0, w.R_w_cam, w.R_w_body);
    deck::DeckEstimate e = est.PredictAt(t + 0.085, v_uav);
    benchmark::DoNotOptimize(e);
  }
  state.SetItemsProcessed(state.iterations());
}

void BM_LevelServo_Compute(benchmark::State& state) {
  const std::vector<View> views = Views();
  deck::LevelServoParams p;
  p.ring_radius_m = 0.525;
  size_t i = 0;
  for (auto _ : state) {
    const View& w = views[i++ & 63];
    deck::LevelServoInput in;
    in.deck_px = w.e;
    in.R_w_cam = w.R_w_cam;
    in.R_w_body = w.R_w_body;
    deck::LevelServoCommand c = deck::ComputeLevelServo(p, kK, in);
    benchmark::DoNotOptimize(c);
  }
  state.SetItemsProcessed(state.iterations());
}

void BM_RendezvousMission_Step(benchmark::State& state) {
  deck::RendezvousMission mission;
  deck::RendezvousMissionInput in;
  in.estimate.initialized = in.estimate.valid = true;
  in.estimate.tracked_s = 1.0;
  in.estimate.v_deck_w_m_s = Eigen::Vector3d(8.0, 0.0, 0.0);
  in.v_uav_w_m_s = Eigen::Vector3d(8.0, 0.0, 0.0);
  double t = 0.0;
  size_t i = 0;
  for (auto _ : state) {
    in.t_s = t += 1.0 / 30.0;
    in.estimate.p_rel_w_m = Eigen::Vector3d(0.3 * std::sin(0.1 * i), 0.1, 2.0);
    ++i;
    const deck::RendezvousMissionOutput& o = mission.Step(in);
    benchmark::DoNotOptimize(o);
  }
  state.SetItemsProcessed(state.iterations());
}

}  // namespace

BENCHMARK(BM_Ibvs_FivePoints);
BENCHMARK(BM_Ibvs_EllipseMoments);
BENCHMARK(BM_Ibvs_ViSPServoTask);
BENCHMARK(BM_DeckFix_AreaRadius);
BENCHMARK(BM_DeckFix_LevelCircleFit);
BENCHMARK(BM_DeckEstimator_Frame);
BENCHMARK(BM_LevelServo_Compute);
BENCHMARK(BM_RendezvousMission_Step);

BENCHMARK_MAIN();
