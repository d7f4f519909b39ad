// The paper's onboard pipeline: tracker -> IBVS + gimbal law -> mission (+ lasers).
#include "deck/sim/pipeline.hpp"

#include <cmath>

#include "deck/core/status.hpp"
#include "deck/detector.hpp"

namespace deck::sim {
namespace {

bool Fail(std::string* why, const std::string& m) {
  if (why) *why = m;
  return false;
}
bool NonNeg(double x) { return std::isfinite(x) && x >= 0; }

// World vector -> levelled body (control) frame of heading `yaw` (Rz(yaw)^T v, written out in
// the first simulator's order).
std::array<double, 3> ToControl(double yaw, const Eigen::Vector3d& v) {
  const double c = std::cos(yaw), s = std::sin(yaw);
  return {c * v[0] + s * v[1] + 0.0 * v[2], -s * v[0] + c * v[1] + 0.0 * v[2],
          0.0 * v[0] + 0.0 * v[1] + 1.0 * v[2]};
}

}  // namespace

bool PipelineParams::IsValid(std::string* why) const {
  std::string w;
  if (use_tracker && !tracker.IsValid(&w)) return Fail(why, "PipelineParams.tracker: " + w);
  if (!use_tracker && !tracker.detector.IsValid(&w))
    return Fail(why, "PipelineParams.tracker.detector: " + w);
  if (!gimbal.IsValid(&w)) return Fail(why, "PipelineParams.gimbal: " + w);
  if (!mission.IsValid(&w)) return Fail(why, "PipelineParams.mission: " + w);
  if (!lasers.IsValid(&w)) return Fail(why, "PipelineParams.lasers: " + w);
  if (!(NonNeg(processing_delay_s) && processing_delay_s < 1))
    return Fail(why, "PipelineParams.processing_delay_s must be in [0, 1)");
  if (!NonNeg(processing_delay_jitter_s))
    return Fail(why, "PipelineParams.processing_delay_jitter_s must be >= 0");
  return true;
}

PipelineParams PipelineParams::ForTarget(double target_speed_kmh, double deck_from_front_m,
                                         double legs_below_body_m) {
  PipelineParams p;
  IbvsParams& ib = p.ibvs;
  ib.lambda = 7.0;
  ib.control_yaw = false;
  ib.landing_gimbal.pitch_rad = -80.0 * M_PI / 180.0;
  // Descend no faster than this under IBVS: a UAV trailing a fast truck otherwise dives
  // along the line of sight and loses the deck at a grazing angle.
  ib.limits.max_vertical_m_s = 0.8;
  // The pitch law may raise the camera to 20 deg below the horizon, not to grazing views.
  p.gimbal.max_pitch_rad = -0.35;
  MissionParams& m = p.mission;
  m.laser_trigger = true;  // the cab trips the lasers first, deck_from_front_m ahead of the deck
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
  if (target_speed_kmh < 10.0) {
    // Slow vehicle: trigger on the deck seen below. On the cab-triggered lasers the catch-up
    // starts while the deck is still behind and the UAV flies away from it.
    m.laser_trigger = false;
    m.deck_ahead_at_trigger_m = 0.0;
  }
  return p;
}

struct PaperPipeline::Impl {
  PipelineParams P;
  PipelineSetup S;
  IbvsParams ibp;
  std::unique_ptr<DeckTracker> tracker;
  std::unique_ptr<DeckDetector> detector;
  std::unique_ptr<Ibvs> ibvs;
  std::unique_ptr<GimbalController> gimbal;
  std::unique_ptr<Mission> mission;
  std::unique_ptr<PassingVehicleDetector> laser_det;
  std::array<double, kNumLasers> laser_last{std::nan(""), std::nan(""), std::nan("")};
  double last_frame_t = -1.0;
};

PaperPipeline::PaperPipeline(const PipelineParams& params, const PipelineSetup& setup)
    : impl_(std::make_unique<Impl>()) {
  Impl& m = *impl_;
  m.P = params;
  m.S = setup;
  if (m.P.use_tracker) {
    m.tracker = setup.camera.K.width > 0 ? std::make_unique<DeckTracker>(m.P.tracker, setup.camera)
                                         : std::make_unique<DeckTracker>(m.P.tracker);
  } else {
    m.detector = setup.camera.K.width > 0
                     ? std::make_unique<DeckDetector>(m.P.tracker.detector, setup.camera)
                     : std::make_unique<DeckDetector>(m.P.tracker.detector);
  }
  m.ibp = m.P.ibvs;
  m.ibp.deck_radius_m = setup.deck.ring_outer_radius_m;
  m.ibp.t_body_cam_m = setup.t_body_cam_m;
  std::string why;
  m.ibvs = Ibvs::Create(m.ibp, setup.K, &why);
  DECK_ENSURE(m.ibvs != nullptr, "PaperPipeline: IBVS rejected the params");
  m.gimbal = std::make_unique<GimbalController>(m.P.gimbal, setup.K);
  m.gimbal->SetDesiredCenterPx(m.ibvs->DesiredEllipse().cx, m.ibvs->DesiredEllipse().cy);
  m.mission = std::make_unique<Mission>(m.P.mission);
  m.laser_det = std::make_unique<PassingVehicleDetector>(m.P.lasers);
}

PaperPipeline::~PaperPipeline() = default;

void PaperPipeline::OnLaser(const LaserReading& r) {
  impl_->laser_last = r.range_m;
  impl_->laser_det->Update(r);
}

PipelineOutput PaperPipeline::OnFrame(const CameraFrame& f, const OnboardInput& in) {
  Impl& m = *impl_;
  PipelineOutput out;
  const double t = f.t_exposure_s;
  TrackedDeck td;
  if (m.tracker) {
    td = m.tracker->Track(f.image, t);
  } else {
    td.detection = m.detector->Detect(f.image);
    td.status = td.detection.found ? TrackStatus::kDetected : TrackStatus::kLost;
    td.ellipse = td.detection.ellipse;
    td.undistorted_valid = td.detection.found && m.S.camera.K.width > 0;
    td.ellipse_undistorted = td.detection.ellipse_undistorted;
  }
  // The servo and the gimbal law work in the pinhole image of K: through a lens, the ring
  // in undistorted px.
  const Ellipse& ring = td.undistorted_valid ? td.ellipse_undistorted : td.ellipse;
  const bool detected = td.status == TrackStatus::kDetected;
  const bool have = detected || (m.P.servo_on_prediction && td.status == TrackStatus::kPredicted);
  // The camera's pitch relative to the horizon: encoder (relative to the body) + IMU pitch.
  const double pitch_meas = f.gimbal_encoder_rad.pitch_rad + in.odometry.pitch_rad;
  const double yaw_odom = in.odometry.yaw_rad;
  const Eigen::Vector3d& p_odom = in.odometry.p_w_m;
  const std::array<double, 3> v_ff_body = ToControl(yaw_odom, in.v_vehicle_nominal_w_m_s);
  ServoCommand sc_cmd;
  sc_cmd.status = ServoStatus::kInvalidEllipse;
  GimbalCommand gc;
  if (have) {
    IbvsInput ii;
    ii.deck_px = ring;
    ii.gimbal = GimbalAngles{0.0, pitch_meas, 0.0};
    ii.v_ff_body_m_s = v_ff_body;
    ii.yaw_rate_ff_rad_s = in.yaw_rate_nominal_rad_s;
    sc_cmd = m.ibvs->Compute(ii);
    const double gdt = m.last_frame_t >= 0 ? t - m.last_frame_t : m.S.frame_period_s;
    gc = m.gimbal->Compute(ring, pitch_meas, gdt);
  }
  MissionInput mi;
  mi.t_s = in.t_decision_s;
  mi.laser_triggered = m.laser_det->last().triggered;
  mi.nadir_range_m = m.laser_last[kNadirLaser];
  mi.altitude_m = -p_odom[2];
  mi.deck_detected = detected;
  mi.servo_ok = have && sc_cmd.ok();
  mi.servo_v_body_m_s = sc_cmd.cmd.v_body_m_s;
  mi.servo_yaw_rate_rad_s = sc_cmd.cmd.yaw_rate_rad_s;
  mi.servo_error_norm = sc_cmd.error_norm;
  mi.v_vehicle_body_m_s = v_ff_body;
  mi.v_uav_body_m_s = ToControl(yaw_odom, in.odometry.v_w_m_s);
  const MissionOutput mo = m.mission->Step(mi);

  out.setpoint.v_control_m_s = {mo.v_body_m_s[0], mo.v_body_m_s[1], mo.v_body_m_s[2]};
  out.setpoint.yaw_rate_rad_s = mo.yaw_rate_rad_s;
  out.setpoint.motors_off = mo.motors_off;
  const bool servo_phase = mo.state == MissionState::kServo || mo.state == MissionState::kBlind ||
                           mo.state == MissionState::kTouchdown;
  // Over the vehicle: the nadir laser sees a surface well above the ground.
  const double nadir = m.laser_last[kNadirLaser];
  const bool over_truck =
      std::isfinite(nadir) && nadir < -p_odom[2] - m.P.gimbal_fix_above_ground_m;
  if (m.P.gimbal_mode == GimbalMode::kFixedInServo && servo_phase && over_truck) {
    out.gimbal = {true, GimbalAngles{0.0, m.ibp.landing_gimbal.pitch_rad, 0.0}};
  } else if (gc.ok) {
    out.gimbal = {true, GimbalAngles{0.0, gc.pitch_setpoint_rad, 0.0}};
  } else if (td.status == TrackStatus::kLost && !servo_phase) {
    out.gimbal = {true, GimbalAngles{0.0, m.S.gimbal_search_pitch_rad, 0.0}};  // searching
  }
  out.status.state = mo.state;
  out.status.abort_reason = mo.abort_reason;
  out.status.trigger = mo.trigger;
  out.status.t_trigger_s = mo.trigger != TriggerSource::kNone ? mo.t_trigger_s : -1.0;
  out.status.deck_detected = detected;
  out.track = td;
  out.servo_ok = mi.servo_ok;
  out.servo = sc_cmd;
  out.mission = mo;
  m.last_frame_t = t;
  return out;
}

}  // namespace deck::sim
