// Our controller (issue 15) as a companion controller: an adapter from the companion's onboard
// data to deck::sim::OursPipeline, the one implementation of its per-frame logic.
#include <cmath>

#include <Eigen/Geometry>

#include "deck/flight/controller.hpp"
#include "deck/sim/truck_pass.hpp"
#include "pipeline_output.hpp"

namespace deck::flight {
namespace {

bool AllFinite(const std::array<double, 3>& v) {
  return std::isfinite(v[0]) && std::isfinite(v[1]) && std::isfinite(v[2]);
}

}  // namespace

sim::OursPipelineParams OursController::DefaultParams(double target_speed_kmh,
                                                      double legs_below_body_m,
                                                      double command_latency_s) {
  sim::ScenarioParams p = sim::ScenarioParams::ForSpeed(target_speed_kmh);
  p.uav.legs_below_body_m = legs_below_body_m;
  sim::OursPipelineParams o = sim::OursParamsFor(p);
  o.command_latency_s = command_latency_s;
  return o;
}

std::unique_ptr<OursController> OursController::Create(const sim::OursPipelineParams& params,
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
  if (!(std::isfinite(setup.deck.ring_outer_radius_m) && setup.deck.ring_outer_radius_m > 0)) {
    if (why) *why = "the deck's ring radius must be > 0";
    return nullptr;
  }
  return std::unique_ptr<OursController>(new OursController(params, setup));
}

OursController::OursController(const sim::OursPipelineParams& p, const sim::PipelineSetup& s)
    : params_(p), setup_(s), pipeline_(std::make_unique<sim::OursPipeline>(p, s)) {}

OursController::~OursController() = default;

void OursController::OnLasers(const LaserReading& reading) noexcept { pipeline_->OnLaser(reading); }

void OursController::Reset() noexcept {
  pipeline_ = std::make_unique<sim::OursPipeline>(params_, setup_);
  last_ = sim::PipelineOutput{};
}

ControllerOutput OursController::OnFrame(const OnboardInputs& in) noexcept {
  sim::CameraFrame f;
  f.image = in.image;
  f.t_exposure_s = in.t_exposure_s;
  f.exposure_s = setup_.exposure_s;
  // The encoders: the gimbal's joints relative to the airframe (without them, its pitch to the
  // horizon less the vehicle's pitch, as for a level vehicle).
  const double roll = std::isfinite(in.roll_now_rad) ? in.roll_now_rad : 0.0;
  const double pitch = std::isfinite(in.pitch_now_rad) ? in.pitch_now_rad : 0.0;
  f.gimbal_encoder_rad = in.gimbal_joints_valid
                             ? in.gimbal_joints
                             : GimbalAngles{0.0, in.gimbal.pitch_rad - pitch, 0.0};
  sim::OnboardInput o;
  sim::Odometry& od = o.odometry;
  const std::array<double, 3>& p = AllFinite(in.p_local_now_m) ? in.p_local_now_m : in.p_local_m;
  const std::array<double, 3>& v =
      AllFinite(in.v_local_now_m_s) ? in.v_local_now_m_s : in.v_local_m_s;
  od.t_s = std::isfinite(in.t_odometry_s) ? in.t_odometry_s : in.t_now_s;
  od.p_w_m = Eigen::Vector3d(p[0], p[1], p[2]);
  od.v_w_m_s = Eigen::Vector3d(v[0], v[1], v[2]);
  od.yaw_rad = std::isfinite(in.yaw_now_rad) ? in.yaw_now_rad : in.yaw_rad;
  od.roll_rad = roll;
  od.pitch_rad = pitch;
  od.q_w_body = Eigen::Quaterniond(Eigen::AngleAxisd(od.yaw_rad, Eigen::Vector3d::UnitZ()) *
                                   Eigen::AngleAxisd(pitch, Eigen::Vector3d::UnitY()) *
                                   Eigen::AngleAxisd(roll, Eigen::Vector3d::UnitX()));
  od.omega_body_rad_s = Eigen::Vector3d(in.omega_body_now_rad_s[0], in.omega_body_now_rad_s[1],
                                        in.omega_body_now_rad_s[2]);
  o.v_vehicle_nominal_w_m_s =
      Eigen::Vector3d(in.v_target_local_m_s[0], in.v_target_local_m_s[1], in.v_target_local_m_s[2]);
  o.yaw_rate_nominal_rad_s = in.yaw_rate_target_rad_s;
  o.t_available_s = in.t_now_s;
  o.t_decision_s = in.t_now_s;
  last_ = pipeline_->OnFrame(f, o);

  return ToControllerOutput(last_, last_.status.deck_detected);
}

}  // namespace deck::flight
