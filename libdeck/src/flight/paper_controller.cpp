// The paper pipeline as a companion controller: the per-frame logic of the in-process sim
// (deck/sim/truck_pass.cpp), fed from onboard data only.
#include <cmath>

#include "deck/flight/controller.hpp"

namespace deck::flight {
namespace {

bool Fail(std::string* why, const std::string& m) {
  if (why) *why = m;
  return false;
}

// v expressed in the body control frame (yaw only) from the local frame.
std::array<double, 3> LocalToBody(const std::array<double, 3>& v, double yaw) {
  const double c = std::cos(yaw), s = std::sin(yaw);
  return {c * v[0] + s * v[1], -s * v[0] + c * v[1], v[2]};
}

}  // namespace

PaperControllerParams PaperControllerParams::Default(double deck_from_front_m,
                                                     double legs_below_body_m) {
  // Keep in step with deck::sim::ScenarioParams::Default().
  PaperControllerParams p;
  IbvsParams& ib = p.ibvs;
  ib.lambda = 7.0;
  ib.control_yaw = false;
  ib.landing_gimbal.pitch_rad = -80.0 * M_PI / 180.0;
  ib.limits.max_vertical_m_s = 0.8;
  ib.deck_radius_m = 0.525;
  p.gimbal.max_pitch_rad = -0.35;
  MissionParams& m = p.mission;
  m.laser_trigger = true;
  m.deck_ahead_at_trigger_m = -deck_from_front_m;
  m.sensing_delay_s = 0.05;
  m.command_delay_s = 0.1;
  m.accel_m_s2 = 3.0;
  m.catch_up_extra_speed_m_s = 2.5;
  m.blind_height_m = 1.2;
  m.blind_periods = 10;
  m.touchdown_height_m = 0.8;
  m.touchdown_descent_m_s = 2.0;
  m.contact_height_m = legs_below_body_m + 0.03;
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
  if (!K.IsValid(&w)) {
    if (why) *why = "camera intrinsics: " + w;
    return nullptr;
  }
  std::unique_ptr<Ibvs> ibvs = Ibvs::Create(params.ibvs, K, &w);
  if (!ibvs) {
    if (why) *why = "ibvs: " + w;
    return nullptr;
  }
  return std::unique_ptr<PaperController>(new PaperController(params, K, std::move(ibvs)));
}

PaperController::PaperController(const PaperControllerParams& p, const CameraIntrinsics& K,
                                 std::unique_ptr<Ibvs> ibvs)
    : p_(p),
      K_(K),
      tracker_(p.tracker),
      ibvs_(std::move(ibvs)),
      gimbal_(p.gimbal, K),
      mission_(p.mission),
      lasers_(p.lasers) {
  gimbal_.SetDesiredCenterPx(ibvs_->DesiredEllipse().cx, ibvs_->DesiredEllipse().cy);
}

PaperController::~PaperController() = default;

void PaperController::OnLasers(const LaserReading& reading) noexcept { lasers_.Update(reading); }

void PaperController::Reset() noexcept {
  tracker_.Reset();
  mission_.Reset();
  lasers_.Reset();
  track_ = TrackedDeck{};
  last_frame_t_s_ = -1.0;
}

ControllerOutput PaperController::OnFrame(const OnboardInputs& in) noexcept {
  ControllerOutput out;
  track_ = tracker_.Track(in.image, in.t_exposure_s);
  const bool detected = track_.status == TrackStatus::kDetected;
  const bool have =
      detected || (p_.servo_on_prediction && track_.status == TrackStatus::kPredicted);
  out.deck_valid = have;
  out.deck_px = track_.ellipse;

  const std::array<double, 3> v_ff_body = LocalToBody(in.v_target_local_m_s, in.yaw_rad);
  ServoCommand sc;
  sc.status = ServoStatus::kInvalidEllipse;
  GimbalCommand gc;
  if (have) {
    IbvsInput ii;
    ii.deck_px = track_.ellipse;
    ii.gimbal = in.gimbal;
    ii.v_ff_body_m_s = v_ff_body;
    ii.yaw_rate_ff_rad_s = in.yaw_rate_target_rad_s;
    sc = ibvs_->Compute(ii);
    const double gdt = last_frame_t_s_ >= 0 && in.t_exposure_s > last_frame_t_s_
                           ? in.t_exposure_s - last_frame_t_s_
                           : 1.0 / 30.0;
    gc = gimbal_.Compute(track_.ellipse, in.gimbal.pitch_rad, gdt);
  }
  last_frame_t_s_ = in.t_exposure_s;

  const double nadir = in.laser_range_m[kNadirLaser];
  const double altitude = -in.p_local_m[2];
  MissionInput mi;
  mi.t_s = in.t_now_s;
  mi.laser_triggered = lasers_.last().triggered;
  mi.nadir_range_m = nadir;
  mi.altitude_m = altitude;
  mi.deck_detected = detected;
  mi.servo_ok = have && sc.ok();
  mi.servo_v_body_m_s = sc.cmd.v_body_m_s;
  mi.servo_yaw_rate_rad_s = sc.cmd.yaw_rate_rad_s;
  mi.servo_error_norm = sc.error_norm;
  mi.v_vehicle_body_m_s = v_ff_body;
  mi.v_uav_body_m_s = LocalToBody(in.v_local_m_s, in.yaw_rad);
  const MissionOutput mo = mission_.Step(mi);
  out.state = mo.state;
  out.abort_reason = mo.abort_reason;
  out.command_valid = true;
  out.v_body_m_s = mo.v_body_m_s;
  out.yaw_rate_rad_s = mo.yaw_rate_rad_s;
  out.motors_off = mo.motors_off;

  const bool servo_phase = mo.state == MissionState::kServo || mo.state == MissionState::kBlind ||
                           mo.state == MissionState::kTouchdown;
  const bool over_vehicle = std::isfinite(nadir) && std::isfinite(altitude) &&
                            nadir < altitude - p_.gimbal_fix_above_ground_m;
  if (p_.gimbal_mode == PaperGimbalMode::kFixedInServo && servo_phase && over_vehicle) {
    out.gimbal_valid = true;
    out.gimbal_pitch_rad = p_.ibvs.landing_gimbal.pitch_rad;
  } else if (gc.ok) {
    out.gimbal_valid = true;
    out.gimbal_pitch_rad = gc.pitch_setpoint_rad;
  } else if (track_.status == TrackStatus::kLost && !servo_phase) {
    out.gimbal_valid = true;
    out.gimbal_pitch_rad = p_.hover_pitch_rad;
  }
  return out;
}

}  // namespace deck::flight
