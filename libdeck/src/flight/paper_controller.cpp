// The paper pipeline as a companion controller: an adapter from the companion's onboard data
// to deck::sim::PaperPipeline, the one implementation of the paper's per-frame logic.
#include <cmath>

#include "deck/flight/controller.hpp"
#include "pipeline_output.hpp"

namespace deck::flight {
namespace {

bool Fail(std::string* why, const std::string& m) {
  if (why) *why = m;
  return false;
}

}  // namespace

PaperControllerParams PaperControllerParams::Default(double deck_from_front_m,
                                                     double legs_below_body_m) {
  // The laser-triggered set-up (a vehicle at 10 km/h or more).
  const sim::PipelineParams t =
      sim::PipelineParams::ForTarget(15.0, deck_from_front_m, legs_below_body_m);
  PaperControllerParams p;
  p.tracker = t.tracker;
  p.ibvs = t.ibvs;
  p.ibvs.deck_radius_m = 0.525;
  p.gimbal = t.gimbal;
  p.mission = t.mission;
  p.lasers = t.lasers;
  p.gimbal_mode = t.gimbal_mode == sim::GimbalMode::kTrackAlways ? PaperGimbalMode::kTrackAlways
                                                                 : PaperGimbalMode::kFixedInServo;
  p.gimbal_fix_above_ground_m = t.gimbal_fix_above_ground_m;
  p.servo_on_prediction = t.servo_on_prediction;
  return p;
}

sim::PipelineParams PaperControllerParams::ToPipelineParams() const {
  sim::PipelineParams p;
  p.gimbal_mode = gimbal_mode == PaperGimbalMode::kTrackAlways ? sim::GimbalMode::kTrackAlways
                                                               : sim::GimbalMode::kFixedInServo;
  p.gimbal_fix_above_ground_m = gimbal_fix_above_ground_m;
  p.use_tracker = true;
  p.tracker = tracker;
  p.ibvs = ibvs;
  p.gimbal = gimbal;
  p.mission = mission;
  p.lasers = lasers;
  p.servo_on_prediction = servo_on_prediction;
  return p;
}

bool PaperControllerParams::IsValid(std::string* why) const {
  std::string w;
  if (!tracker.IsValid(&w)) return Fail(why, "PaperControllerParams.tracker: " + w);
  if (!ibvs.IsValid(&w)) return Fail(why, "PaperControllerParams.ibvs: " + w);
  if (!gimbal.IsValid(&w)) return Fail(why, "PaperControllerParams.gimbal: " + w);
  if (!mission.IsValid(&w)) return Fail(why, "PaperControllerParams.mission: " + w);
  if (!lasers.IsValid(&w)) return Fail(why, "PaperControllerParams.lasers: " + w);
  if (!(std::isfinite(gimbal_fix_above_ground_m) && gimbal_fix_above_ground_m > 0))
    return Fail(why, "PaperControllerParams.gimbal_fix_above_ground_m must be > 0");
  if (!(std::isfinite(hover_pitch_rad) && hover_pitch_rad >= -M_PI / 2 && hover_pitch_rad <= 0.5))
    return Fail(why, "PaperControllerParams.hover_pitch_rad must be in [-pi/2, 0.5]");
  return true;
}

std::unique_ptr<PaperController> PaperController::Create(const PaperControllerParams& params,
                                                         const CameraIntrinsics& K,
                                                         std::string* why) {
  std::string w;
  if (!params.IsValid(&w)) {
    if (why) *why = w;
    return nullptr;
  }
  sim::PipelineSetup s;
  s.K = K;
  s.deck.ring_outer_radius_m = params.ibvs.deck_radius_m;
  s.t_body_cam_m = params.ibvs.t_body_cam_m;
  s.gimbal_search_pitch_rad = params.hover_pitch_rad;
  return Create(params.ToPipelineParams(), s, why);
}

std::unique_ptr<PaperController> PaperController::Create(const sim::PipelineParams& params,
                                                         const sim::PipelineSetup& setup,
                                                         std::string* why) {
  std::string w;
  if (!params.IsValid(&w)) {
    if (why) *why = w;
    return nullptr;
  }
  if (!setup.K.IsValid(&w)) {
    if (why) *why = "camera intrinsics: " + w;
    return nullptr;
  }
  // The pipeline takes the deck radius and the camera offset from the set-up; check the IBVS
  // with them here (PaperPipeline asserts).
  IbvsParams ib = params.ibvs;
  ib.deck_radius_m = setup.deck.ring_outer_radius_m;
  ib.t_body_cam_m = setup.t_body_cam_m;
  if (!Ibvs::Create(ib, setup.K, &w)) {
    if (why) *why = "ibvs: " + w;
    return nullptr;
  }
  return std::unique_ptr<PaperController>(new PaperController(params, setup));
}

PaperController::PaperController(const sim::PipelineParams& p, const sim::PipelineSetup& s)
    : params_(p), setup_(s), pipeline_(std::make_unique<sim::PaperPipeline>(p, s)) {}

PaperController::~PaperController() = default;

void PaperController::OnLasers(const LaserReading& reading) noexcept {
  pipeline_->OnLaser(reading);
}

void PaperController::Reset() noexcept {
  pipeline_ = std::make_unique<sim::PaperPipeline>(params_, setup_);
  last_ = sim::PipelineOutput{};
}

ControllerOutput PaperController::OnFrame(const OnboardInputs& in) noexcept {
  sim::CameraFrame f;
  f.image = in.image;
  f.t_exposure_s = in.t_exposure_s;
  f.exposure_s = setup_.exposure_s;
  // The pipeline adds the IMU pitch to the encoder's: with odometry pitch 0 it uses the
  // gimbal's pitch relative to the horizon as given.
  f.gimbal_encoder_rad = GimbalAngles{0.0, in.gimbal.pitch_rad, 0.0};
  sim::OnboardInput o;
  sim::Odometry& od = o.odometry;
  od.t_s = in.t_exposure_s;
  // The pipeline's odometry is the latest estimate (deck::sim::OnboardInput::odometry).
  const bool now_p = std::isfinite(in.p_local_now_m[0]) && std::isfinite(in.p_local_now_m[1]) &&
                     std::isfinite(in.p_local_now_m[2]);
  const bool now_v = std::isfinite(in.v_local_now_m_s[0]) && std::isfinite(in.v_local_now_m_s[1]) &&
                     std::isfinite(in.v_local_now_m_s[2]);
  const std::array<double, 3>& p = now_p ? in.p_local_now_m : in.p_local_m;
  const std::array<double, 3>& v = now_v ? in.v_local_now_m_s : in.v_local_m_s;
  od.p_w_m = Eigen::Vector3d(p[0], p[1], p[2]);
  od.v_w_m_s = Eigen::Vector3d(v[0], v[1], v[2]);
  od.yaw_rad = std::isfinite(in.yaw_now_rad) ? in.yaw_now_rad : in.yaw_rad;
  od.q_w_body = Eigen::Quaterniond(Eigen::AngleAxisd(in.yaw_rad, Eigen::Vector3d::UnitZ()));
  o.v_vehicle_nominal_w_m_s =
      Eigen::Vector3d(in.v_target_local_m_s[0], in.v_target_local_m_s[1], in.v_target_local_m_s[2]);
  o.yaw_rate_nominal_rad_s = in.yaw_rate_target_rad_s;
  o.t_available_s = in.t_now_s;
  o.t_decision_s = in.t_now_s;
  last_ = pipeline_->OnFrame(f, o);

  const TrackStatus ts = last_.track.status;
  return ToControllerOutput(last_, ts == TrackStatus::kDetected || (params_.servo_on_prediction &&
                                                                    ts == TrackStatus::kPredicted));
}

}  // namespace deck::flight
