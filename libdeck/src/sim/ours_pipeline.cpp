// "ours": tracker -> deck motion estimator -> rendezvous guidance and landing mission.
#include "deck/sim/ours_pipeline.hpp"

#include <algorithm>
#include <cmath>

#include <Eigen/Geometry>

#include "deck/core/status.hpp"
#include "deck/estimate/level_view.hpp"

namespace deck::sim {
namespace {

bool Fail(std::string* why, const std::string& m) {
  if (why) *why = m;
  return false;
}
bool NonNeg(double x) { return std::isfinite(x) && x >= 0; }
bool Pos(double x) { return std::isfinite(x) && x > 0; }

// Laser samples wait here until a frame exposed after them has been processed (the estimator
// runs forward in time only). Fixed capacity: when full, the oldest is applied at once.
constexpr int kLaserQueue = 64;
// Odometry of the last frames: the camera's exposure and the lasers precede the odometry that
// comes with a frame by the camera latency (30-60 ms), during which a manoeuvring UAV changes
// its velocity by a_uav x latency; fed with the later velocity the estimator would take that
// for the deck's (and the command, which feeds the estimate forward, would chase its own
// acceleration). So the velocity and attitude are interpolated at the measurement's time.
constexpr int kOdomHistory = 16;
struct OdomSample {
  double t_s = 0.0;
  Eigen::Vector3d v_w = Eigen::Vector3d::Zero();
  Eigen::Matrix3d R_w_body = Eigen::Matrix3d::Identity();
  Eigen::Vector3d omega_body = Eigen::Vector3d::Zero();
};

}  // namespace

const char* ToString(Controller c) {
  switch (c) {
    case Controller::kPaper:
      return "paper";
    case Controller::kOurs:
      return "ours";
  }
  return "?";
}

bool OursPipelineParams::IsValid(std::string* why) const {
  std::string w;
  if (!tracker.IsValid(&w)) return Fail(why, "OursPipelineParams.tracker: " + w);
  if (!estimator.IsValid(&w)) return Fail(why, "OursPipelineParams.estimator: " + w);
  if (!mission.IsValid(&w)) return Fail(why, "OursPipelineParams.mission: " + w);
  if (!lasers.IsValid(&w)) return Fail(why, "OursPipelineParams.lasers: " + w);
  if (!NonNeg(command_latency_s))
    return Fail(why, "OursPipelineParams.command_latency_s must be >= 0");
  if (!Pos(legs_below_body_m)) return Fail(why, "OursPipelineParams.legs_below_body_m must be > 0");
  if (!NonNeg(contact_range_margin_m))
    return Fail(why, "OursPipelineParams.contact_range_margin_m must be >= 0");
  if (!std::isfinite(prior_velocity_sigma_m_s))
    return Fail(why, "OursPipelineParams.prior_velocity_sigma_m_s must be finite");
  if (!Pos(center_sigma_px)) return Fail(why, "OursPipelineParams.center_sigma_px must be > 0");
  if (!NonNeg(velocity_boost_1_s))
    return Fail(why, "OursPipelineParams.velocity_boost_1_s must be >= 0");
  return true;
}

MissionState ToMissionState(LandingState s, bool laser_started) {
  switch (s) {
    case LandingState::kSearch:
      return laser_started ? MissionState::kTriggered : MissionState::kHover;
    case LandingState::kApproach:
    case LandingState::kGoAround:
      return MissionState::kCatchUp;
    case LandingState::kDescend:
      return MissionState::kServo;
    case LandingState::kLanded:
      return MissionState::kDone;
    case LandingState::kAbort:
      return MissionState::kAbort;
  }
  return MissionState::kHover;
}

namespace {
AbortReason ToAbortReason(LandingAbortReason r) {
  switch (r) {
    case LandingAbortReason::kNone:
      return AbortReason::kNone;
    case LandingAbortReason::kTooManyAttempts:
      return AbortReason::kTooManyAttempts;
    case LandingAbortReason::kTimeBudget:
      return AbortReason::kTimeBudget;
    case LandingAbortReason::kCommanded:
      return AbortReason::kCommanded;
  }
  return AbortReason::kNone;
}
}  // namespace

struct OursPipeline::Impl {
  OursPipelineParams P;
  PipelineSetup S;
  CameraModel camera;  // the lens calibration (K.width == 0: none)
  std::unique_ptr<DeckTracker> tracker;
  std::unique_ptr<DeckEstimator> estimator;
  std::unique_ptr<RendezvousMission> mission;
  std::unique_ptr<PassingVehicleDetector> laser_det;
  std::array<double, kNumLasers> laser_last{std::nan(""), std::nan(""), std::nan("")};
  std::array<LaserReading, kLaserQueue> queue{};
  int q_head = 0, q_size = 0;
  std::array<OdomSample, kOdomHistory> odom{};
  int odom_count = 0, odom_next = 0;  // ring buffer, newest at odom_next - 1
  bool first_track_reported = false;

  const OdomSample& OdomAt(int age) const {  // age 0: newest
    return odom[static_cast<size_t>((odom_next - 1 - age + 2 * kOdomHistory) % kOdomHistory)];
  }
  void PushOdom(const Odometry& od) {
    OdomSample& o = odom[static_cast<size_t>(odom_next)];
    o.t_s = od.t_s;
    o.v_w = od.v_w_m_s;
    o.R_w_body = BodyAttitude(od.roll_rad, od.pitch_rad, od.yaw_rad);
    o.omega_body = od.omega_body_rad_s;
    odom_next = (odom_next + 1) % kOdomHistory;
    odom_count = std::min(odom_count + 1, kOdomHistory);
  }
  // Velocity (linear interpolation) and attitude (the first sample at or after t_s turned back
  // by its gyro rates) at t_s; outside the history, the nearest sample. False without any.
  bool Interpolate(double t_s, Eigen::Vector3d* v_w, Eigen::Matrix3d* R_w_body) const {
    if (odom_count == 0) return false;
    int later = 0;  // age of the oldest sample at or after t_s
    while (later + 1 < odom_count && OdomAt(later + 1).t_s >= t_s) ++later;
    const OdomSample& b = OdomAt(later);
    if (b.t_s < t_s || later + 1 >= odom_count) {
      *v_w = b.v_w;  // newer than all (extrapolate flat) or older than all
    } else {
      const OdomSample& a = OdomAt(later + 1);
      const double span = b.t_s - a.t_s;
      const double w = span > 1e-9 ? (t_s - a.t_s) / span : 1.0;
      *v_w = a.v_w + w * (b.v_w - a.v_w);
    }
    const double back_s = std::max(0.0, b.t_s - t_s);
    const Eigen::Vector3d dtheta = -back_s * b.omega_body;
    const double angle = dtheta.norm();
    *R_w_body = angle > 1e-12
                    ? Eigen::Matrix3d(b.R_w_body * Eigen::AngleAxisd(angle, dtheta / angle))
                    : b.R_w_body;
    return true;
  }
  void ApplyLaser(const LaserReading& r) {
    Eigen::Vector3d v;
    Eigen::Matrix3d R;
    if (!Interpolate(r.t_s, &v, &R)) return;  // no odometry yet: nothing to predict with
    estimator->Predict(r.t_s, v);
    estimator->UpdateNadirRange(r.range_m[kNadirLaser], R);
  }
  void FlushLasersUpTo(double t_s) {
    while (q_size > 0 && queue[static_cast<size_t>(q_head)].t_s <= t_s) {
      ApplyLaser(queue[static_cast<size_t>(q_head)]);
      q_head = (q_head + 1) % kLaserQueue;
      --q_size;
    }
  }
};

OursPipeline::OursPipeline(const OursPipelineParams& params, const PipelineSetup& setup)
    : impl_(std::make_unique<Impl>()) {
  Impl& m = *impl_;
  m.P = params;
  m.S = setup;
  std::string why;
  DECK_ENSURE(m.P.IsValid(&why), "OursPipeline: invalid OursPipelineParams (check IsValid)");
  const Eigen::Vector3d t_body_cam(setup.t_body_cam_m[0], setup.t_body_cam_m[1],
                                   setup.t_body_cam_m[2]);
  DeckEstimatorParams ep = m.P.estimator;
  ep.K = setup.K;
  ep.ring_radius_m = setup.deck.ring_outer_radius_m;
  ep.t_body_cam_m = t_body_cam;
  RendezvousMissionParams mp = m.P.mission;
  mp.t_body_cam_m = t_body_cam;
  mp.guidance.contact_height_m = m.P.legs_below_body_m;
  mp.contact_range_m = m.P.legs_below_body_m + m.P.contact_range_margin_m;
  mp.search_pitch_rad = setup.gimbal_search_pitch_rad;
  DECK_ENSURE(ep.IsValid(&why), "OursPipeline: the estimator rejected the set-up");
  DECK_ENSURE(mp.IsValid(&why), "OursPipeline: the mission rejected the set-up");
  m.camera = setup.camera;
  m.tracker = setup.camera.K.width > 0 ? std::make_unique<DeckTracker>(m.P.tracker, setup.camera)
                                       : std::make_unique<DeckTracker>(m.P.tracker);
  m.estimator = std::make_unique<DeckEstimator>(ep);
  m.mission = std::make_unique<RendezvousMission>(mp);
  m.laser_det = std::make_unique<PassingVehicleDetector>(m.P.lasers);
}

OursPipeline::~OursPipeline() = default;

const DeckEstimator& OursPipeline::estimator() const { return *impl_->estimator; }
const RendezvousMissionOutput& OursPipeline::mission() const { return impl_->mission->last(); }

void OursPipeline::OnLaser(const LaserReading& r) {
  Impl& m = *impl_;
  m.laser_last = r.range_m;
  m.laser_det->Update(r);
  if (m.q_size == kLaserQueue) {  // no frame for a long time: apply the oldest now
    m.ApplyLaser(m.queue[static_cast<size_t>(m.q_head)]);
    m.q_head = (m.q_head + 1) % kLaserQueue;
    --m.q_size;
  }
  m.queue[static_cast<size_t>((m.q_head + m.q_size) % kLaserQueue)] = r;
  ++m.q_size;
}

PipelineOutput OursPipeline::OnFrame(const CameraFrame& f, const OnboardInput& in) {
  const TrackedDeck td = impl_->tracker->Track(f.image, f.t_exposure_s);
  return OnTrack(td, f, in);
}

PipelineOutput OursPipeline::OnTrack(const TrackedDeck& td, const CameraFrame& f,
                                     const OnboardInput& in) {
  Impl& m = *impl_;
  PipelineOutput out;
  const double t = f.t_exposure_s;
  const Odometry& od = in.odometry;
  m.PushOdom(od);
  m.FlushLasersUpTo(t);
  // The UAV's velocity and attitude at the exposure.
  Eigen::Vector3d v_exp;
  Eigen::Matrix3d R_w_body;
  m.Interpolate(t, &v_exp, &R_w_body);

  const bool detected = td.status == TrackStatus::kDetected && td.detection.found;
  m.estimator->Predict(t, v_exp);
  const Eigen::Matrix3d R_w_cam = CameraAttitude(R_w_body, f.gimbal_encoder_rad);
  if (detected) {
    // Through a lens the estimator (pinhole K) takes the ring in undistorted px: the tracker's
    // refit of this frame's measurement (the detection's own undistorted ellipse is not set on
    // every path, e.g. a pattern completion or the tracker's probe).
    const bool lens = m.camera.K.width > 0 && td.undistorted_valid;
    m.estimator->UpdateEllipse(lens ? td.ellipse_undistorted : td.detection.ellipse,
                               td.visible_fraction, R_w_cam, R_w_body);
  } else if (td.status != TrackStatus::kLost && td.close_range_ran && td.close_range.found &&
             td.center_valid && td.center_source != CenterSource::kRing) {
    // The close-range detector's own centre (cross, square, tag); not the tracker's coasted
    // ellipse (its prediction is no measurement).
    double cu = td.center_x_px, cv = td.center_y_px;
    if (m.camera.K.width > 0 && !m.camera.UndistortPixel(cu, cv, &cu, &cv)) {
      cu = td.center_x_px;
      cv = td.center_y_px;
    }
    m.estimator->UpdateCenter(cu, cv, m.P.center_sigma_px, R_w_cam, R_w_body);
  }
  // The nominal speed: the laser hand-off's prior (and optionally the estimator's).
  if (m.P.prior_velocity_sigma_m_s > 0.0)
    m.estimator->SetVelocityPrior(in.v_vehicle_nominal_w_m_s, m.P.prior_velocity_sigma_m_s);

  RendezvousMissionInput mi;
  mi.t_s = in.t_decision_s;
  mi.estimate = m.estimator->PredictAt(in.t_decision_s + m.P.command_latency_s, od.v_w_m_s);
  mi.v_uav_w_m_s = od.v_w_m_s;
  mi.yaw_rad = od.yaw_rad;
  mi.altitude_m = -od.p_w_m.z();
  mi.nadir_range_m = m.laser_last[kNadirLaser];
  mi.laser_triggered = m.laser_det->last().triggered;
  mi.v_prior_w_m_s = in.v_vehicle_nominal_w_m_s;
  mi.p_uav_w_m = od.p_w_m;
  const RendezvousMissionOutput& mo = m.mission->Step(mi);

  out.setpoint.v_control_m_s = mo.v_body_m_s;
  out.setpoint.yaw_rate_rad_s = mo.yaw_rate_rad_s;
  out.setpoint.motors_off = mo.motors_off;
  // The boost also stiffens the position hold while waiting (in wind and turbulence).
  const bool holding = mo.state == LandingState::kSearch && m.P.mission.hold_gain_1_s > 0.0;
  if (m.P.velocity_boost_1_s > 0.0 && !mo.motors_off &&
      (mo.state == LandingState::kApproach || mo.state == LandingState::kDescend ||
       mo.state == LandingState::kGoAround || holding)) {
    // The velocity error in the levelled body frame (the set-point's).
    const double c = std::cos(od.yaw_rad), sn = std::sin(od.yaw_rad);
    const Eigen::Vector2d v_body(c * od.v_w_m_s.x() + sn * od.v_w_m_s.y(),
                                 -sn * od.v_w_m_s.x() + c * od.v_w_m_s.y());
    const Eigen::Vector2d a = m.P.velocity_boost_1_s * (mo.v_body_m_s.head<2>() - v_body);
    out.setpoint.a_ff_control_m_s2 = Eigen::Vector3d(a.x(), a.y(), 0.0);
  }
  out.gimbal = {true, GimbalAngles{0.0, mo.gimbal_pitch_rad, 0.0}};
  const bool laser_started = mo.t_laser_start_s >= 0.0;
  out.status.state = ToMissionState(mo.state, laser_started);
  out.status.abort_reason = ToAbortReason(mo.abort_reason);
  if (!m.first_track_reported && (laser_started || mo.t_first_track_s >= 0.0)) {
    m.first_track_reported = true;
    out.status.trigger = laser_started ? TriggerSource::kLaser : TriggerSource::kVision;
    out.status.t_trigger_s = laser_started ? mo.t_laser_start_s : mo.t_first_track_s;
  }
  out.status.deck_detected = detected;
  out.track = td;
  out.servo_ok = mo.guidance.ok;
  out.mission.state = out.status.state;
  out.mission.v_body_m_s = {mo.v_body_m_s[0], mo.v_body_m_s[1], mo.v_body_m_s[2]};
  out.mission.yaw_rate_rad_s = mo.yaw_rate_rad_s;
  out.mission.motors_off = mo.motors_off;
  out.mission.abort_reason = out.status.abort_reason;
  out.mission.time_in_state_s = mo.time_in_state_s;
  return out;
}

PipelineFactory MakeOursFactory(const OursPipelineParams& params) {
  return [params](const PipelineSetup& setup) {
    return std::make_unique<OursPipeline>(params, setup);
  };
}

}  // namespace deck::sim
