// Bindings of deck/sim: the seeded closed-loop truck-pass simulator (params, one run with an
// optional trace recorded in C++ and returned as numpy arrays, Monte Carlo, summary), and the
// vehicle models with a trampoline so that a Python object (RotorPy) can be the vehicle.
#include <pybind11/eigen.h>
#include <pybind11/functional.h>
#include <pybind11/numpy.h>
#include <pybind11/pybind11.h>
#include <pybind11/stl.h>

#include <array>
#include <cstdint>
#include <string>
#include <utility>
#include <vector>

#include "bind_util.hpp"
#include "deck/sim/truck_pass.hpp"

namespace deck::py_bind {

namespace {

using namespace deck::sim;

// Trace of one run, recorded by a C++ RunObserver (no Python call per sample).
struct PyTrace {
  // Physics samples (true states, world frame).
  std::vector<double> t_s;
  std::vector<std::array<double, 3>> uav_w, deck_w;
  std::vector<int> state;
  std::vector<double> roll_rad, pitch_rad, truck_speed_m_s;
  std::vector<std::array<double, 3>> wind_w_m_s;
  // Processed frames.
  std::vector<double> frame_t_s, gimbal_pitch_rad, height_above_deck_m;
  std::vector<std::array<double, 3>> uav_in_deck_m, v_rel_w_m_s;
  std::vector<int> track_status, mission_state;
  std::vector<std::uint8_t> servo_ok;
};

py::array_t<double> Vec(const std::vector<double>& v) {
  py::array_t<double> out(static_cast<py::ssize_t>(v.size()));
  std::copy(v.begin(), v.end(), out.mutable_data());
  return out;
}

py::array_t<double> Vec3(const std::vector<std::array<double, 3>>& v) {
  py::array_t<double> out({static_cast<py::ssize_t>(v.size()), py::ssize_t{3}});
  double* d = out.mutable_data();
  for (const auto& a : v) d = std::copy(a.begin(), a.end(), d);
  return out;
}

template <class T>
py::array_t<T> VecT(const std::vector<T>& v) {
  py::array_t<T> out(static_cast<py::ssize_t>(v.size()));
  std::copy(v.begin(), v.end(), out.mutable_data());
  return out;
}

const std::vector<std::string> kTraceArrays = {"t_s",
                                               "uav_w",
                                               "deck_w",
                                               "state",
                                               "roll_rad",
                                               "pitch_rad",
                                               "wind_w_m_s",
                                               "truck_speed_m_s",
                                               "frame_t_s",
                                               "gimbal_pitch_rad",
                                               "height_above_deck_m",
                                               "uav_in_deck_m",
                                               "v_rel_w_m_s",
                                               "track_status",
                                               "mission_state",
                                               "servo_ok"};

py::array TraceArray(const PyTrace& t, const std::string& name) {
  if (name == "t_s") return Vec(t.t_s);
  if (name == "uav_w") return Vec3(t.uav_w);
  if (name == "deck_w") return Vec3(t.deck_w);
  if (name == "state") return VecT(t.state);
  if (name == "roll_rad") return Vec(t.roll_rad);
  if (name == "pitch_rad") return Vec(t.pitch_rad);
  if (name == "wind_w_m_s") return Vec3(t.wind_w_m_s);
  if (name == "truck_speed_m_s") return Vec(t.truck_speed_m_s);
  if (name == "frame_t_s") return Vec(t.frame_t_s);
  if (name == "gimbal_pitch_rad") return Vec(t.gimbal_pitch_rad);
  if (name == "height_above_deck_m") return Vec(t.height_above_deck_m);
  if (name == "uav_in_deck_m") return Vec3(t.uav_in_deck_m);
  if (name == "v_rel_w_m_s") return Vec3(t.v_rel_w_m_s);
  if (name == "track_status") return VecT(t.track_status);
  if (name == "mission_state") return VecT(t.mission_state);
  if (name == "servo_ok") return VecT(t.servo_ok).attr("astype")("bool").cast<py::array>();
  throw py::key_error(name);
}

void RequireRunArgs(const ScenarioParams& p) { RequireValid(p, "ScenarioParams"); }

std::array<double, 3> A3(const Eigen::Vector3d& v) { return {v[0], v[1], v[2]}; }

// Quaternions cross as (w, x, y, z).
py::array_t<double> QuatOut(const Eigen::Quaterniond& q) {
  py::array_t<double> out(4);
  double* d = out.mutable_data();
  d[0] = q.w(), d[1] = q.x(), d[2] = q.y(), d[3] = q.z();
  return out;
}
Eigen::Quaterniond QuatIn(const std::vector<double>& v, const char* what) {
  if (v.size() != 4) throw py::value_error(std::string(what) + " must be (w, x, y, z)");
  Eigen::Quaterniond q(v[0], v[1], v[2], v[3]);
  const double n = q.norm();
  if (!(n > 0.5 && n < 2.0))
    throw py::value_error(std::string(what) + " must be a unit quaternion");
  return q.normalized();
}

// A VehicleModel implemented in Python: subclass deck.sim.VehicleModel and define reset(state),
// step(setpoint, env, dt), state() and name(). The loop calls it with the GIL re-acquired.
class PyVehicleModel : public VehicleModel {
 public:
  void Reset(const VehicleState& initial) override {
    PYBIND11_OVERRIDE_PURE_NAME(void, VehicleModel, "reset", Reset, initial);
  }
  void Step(const VelocitySetpoint& sp, const VehicleEnvironment& env, double dt_s) override {
    PYBIND11_OVERRIDE_PURE_NAME(void, VehicleModel, "step", Step, sp, env, dt_s);
  }
  const VehicleState& state() const override {
    py::gil_scoped_acquire gil;
    py::function f = py::get_override(static_cast<const VehicleModel*>(this), "state");
    if (!f) throw py::type_error("VehicleModel subclass must define state()");
    cached_ = f().cast<VehicleState>();
    return cached_;
  }
  std::string_view name() const override {
    py::gil_scoped_acquire gil;
    py::function f = py::get_override(static_cast<const VehicleModel*>(this), "name");
    name_ = f ? f().cast<std::string>() : std::string("python");
    return name_;
  }
  double thrust_over_weight() const override {
    PYBIND11_OVERRIDE_NAME(double, VehicleModel, "thrust_over_weight", thrust_over_weight);
  }

 private:
  mutable VehicleState cached_;
  mutable std::string name_;
};

// Forwards to a vehicle owned elsewhere (the Python object passed to run_truck_pass).
class BorrowedVehicle final : public VehicleModel {
 public:
  explicit BorrowedVehicle(VehicleModel* v) : v_(v) {}
  void Reset(const VehicleState& s) override { v_->Reset(s); }
  void Step(const VelocitySetpoint& sp, const VehicleEnvironment& env, double dt) override {
    v_->Step(sp, env, dt);
  }
  const VehicleState& state() const override { return v_->state(); }
  std::string_view name() const override { return v_->name(); }
  double thrust_over_weight() const override { return v_->thrust_over_weight(); }

 private:
  VehicleModel* v_;
};

RunPlugins PluginsFor(VehicleModel* vehicle) {
  RunPlugins plugins;
  if (vehicle) plugins.vehicle = [vehicle] { return std::make_unique<BorrowedVehicle>(vehicle); };
  return plugins;
}

std::string StateRepr(const VehicleState& s) {
  char buf[256];
  std::snprintf(buf, sizeof(buf),
                "VehicleState(p_w_m=[%.3f, %.3f, %.3f], v_w_m_s=[%.3f, %.3f, %.3f], yaw_rad=%.4f)",
                s.p_w_m[0], s.p_w_m[1], s.p_w_m[2], s.v_w_m_s[0], s.v_w_m_s[1], s.v_w_m_s[2],
                s.yaw_rad);
  return buf;
}

void BindVehicles(py::module_& m) {
  py::class_<VehicleState>(m, "VehicleState",
                           "True state of a vehicle: world frame x along the road, y right, z "
                           "down; body FRD; q_w_body as (w, x, y, z).")
      .def(py::init<>())
      .def_readwrite("p_w_m", &VehicleState::p_w_m, "body origin, world, m (3,)")
      .def_readwrite("v_w_m_s", &VehicleState::v_w_m_s, "velocity, world, m/s (3,)")
      .def_readwrite("a_w_m_s2", &VehicleState::a_w_m_s2, "acceleration, world, m/s^2 (3,)")
      .def_property(
          "q_w_body", [](const VehicleState& s) { return QuatOut(s.q_w_body); },
          [](VehicleState& s, const std::vector<double>& q) { s.q_w_body = QuatIn(q, "q_w_body"); },
          "attitude R_w_body as a unit quaternion (w, x, y, z)")
      .def_readwrite("omega_body_rad_s", &VehicleState::omega_body_rad_s, "body rates, rad/s (3,)")
      .def_readwrite("yaw_rad", &VehicleState::yaw_rad, "heading, unwrapped, rad")
      .def(
          "roll_pitch",
          [](const VehicleState& s) {
            const Eigen::Vector2d rp = RollPitchOf(s.q_w_body);
            return std::make_pair(rp[0], rp[1]);
          },
          "(roll, pitch) z-y-x Euler angles of q_w_body, rad")
      .def("copy", [](const VehicleState& s) { return VehicleState(s); })
      .def("__repr__", &StateRepr);
  py::class_<VelocitySetpoint>(m, "VelocitySetpoint",
                               "The autopilot's input: velocity (levelled body frame FRD) and yaw "
                               "rate, optional acceleration feed-forward, or motors off.")
      .def(py::init<>())
      .def_readwrite("v_control_m_s", &VelocitySetpoint::v_control_m_s, "m/s (3,)")
      .def_readwrite("yaw_rate_rad_s", &VelocitySetpoint::yaw_rate_rad_s, "rad/s")
      .def_readwrite("motors_off", &VelocitySetpoint::motors_off, "")
      .def_readwrite("a_ff_control_m_s2", &VelocitySetpoint::a_ff_control_m_s2, "m/s^2 (3,)");
  py::class_<VehicleEnvironment>(m, "VehicleEnvironment", "Wind and height above the surface.")
      .def(py::init<>())
      .def_readwrite("wind_w_m_s", &VehicleEnvironment::wind_w_m_s, "air velocity, world, m/s")
      .def_readwrite("height_above_surface_m", &VehicleEnvironment::height_above_surface_m,
                     "body origin above the surface below, m (inf: unknown)");
  py::class_<VehicleModel, PyVehicleModel>(
      m, "VehicleModel",
      "A UAV model in the simulator's loop. Subclass it in Python (define reset(state), "
      "step(setpoint, env, dt), state() -> VehicleState and name() -> str) and pass the instance "
      "to run_truck_pass(..., vehicle=...).")
      .def(py::init<>())
      .def("reset", &VehicleModel::Reset, py::arg("initial"))
      .def("step", &VehicleModel::Step, py::arg("setpoint"), py::arg("env"), py::arg("dt_s"))
      .def("state", [](const VehicleModel& v) { return VehicleState(v.state()); })
      .def("name", [](const VehicleModel& v) { return std::string(v.name()); })
      .def("thrust_over_weight", &VehicleModel::thrust_over_weight);
  {
    using P = KinematicParams;
    auto c = StructBinder<P>(m, "KinematicParams", "The first simulator's kinematic UAV.")
                 .field("tau_xy_s", &P::tau_xy_s, "s, > 0")
                 .field("tau_z_s", &P::tau_z_s, "s, > 0")
                 .field("tau_yaw_s", &P::tau_yaw_s, "s, > 0")
                 .field("max_accel_m_s2", &P::max_accel_m_s2, "m/s^2, > 0")
                 .field("limits", &P::limits, "servo.VelocityLimits")
                 .done();
    AddValidity(c);
  }
  {
    using P = VelocityControllerParams;
    auto c =
        StructBinder<P>(m, "VelocityControllerParams",
                        "PX4-like velocity controller (mc_pos_control): gains and limits.")
            .field("limits", &P::limits, "servo.VelocityLimits (set-point saturation)")
            .field("kp_xy", &P::kp_xy, "MPC_XY_VEL_P_ACC")
            .field("ki_xy", &P::ki_xy, "MPC_XY_VEL_I_ACC")
            .field("kd_xy", &P::kd_xy, "MPC_XY_VEL_D_ACC")
            .field("kp_z", &P::kp_z, "MPC_Z_VEL_P_ACC")
            .field("ki_z", &P::ki_z, "MPC_Z_VEL_I_ACC")
            .field("kd_z", &P::kd_z, "MPC_Z_VEL_D_ACC")
            .field("accel_filter_tau_s", &P::accel_filter_tau_s, "D-term acceleration low-pass, s")
            .field("max_tilt_rad", &P::max_tilt_rad, "MPC_TILTMAX_AIR, rad")
            .field("thrust_min", &P::thrust_min, "MPC_THR_MIN, fraction")
            .field("thrust_max", &P::thrust_max, "MPC_THR_MAX, fraction")
            .field("max_integrator_m_s2", &P::max_integrator_m_s2, "integrator bound, m/s^2")
            .field("yaw_p", &P::yaw_p, "MC_YAW_P, 1/s")
            .done();
    AddValidity(c);
  }
  {
    using P = QuadrotorParams;
    auto c = StructBinder<P>(m, "QuadrotorParams",
                             "Rigid-body quadrotor (DJI M100-like) with PX4-like inner loops.")
                 .field("mass_kg", &P::mass_kg, "kg")
                 .field("inertia_kg_m2", &P::inertia_kg_m2, "principal moments x, y, z, kg m^2")
                 .field("arm_length_m", &P::arm_length_m, "centre to rotor, m")
                 .field("rotor_radius_m", &P::rotor_radius_m, "m (ground effect)")
                 .field("thrust_to_weight", &P::thrust_to_weight, "> 1")
                 .field("yaw_moment_per_n", &P::yaw_moment_per_n, "rotor drag torque per N, m")
                 .field("motor_tau_s", &P::motor_tau_s, "thrust response, s")
                 .field("attitude_p", &P::attitude_p, "MC_ROLL_P, MC_PITCH_P, MC_YAW_P, 1/s")
                 .field("max_rate_rad_s", &P::max_rate_rad_s, "body-rate limits, rad/s")
                 .field("rate_tau_s", &P::rate_tau_s, "closed rate loop, s")
                 .field("linear_drag", &P::linear_drag, "body x, y, z, N/(m/s)")
                 .field("quadratic_drag", &P::quadratic_drag, "body x, y, z, N/(m/s)^2")
                 .field("ground_effect", &P::ground_effect, "Cheeseman-Bennett ground effect")
                 .field("rotor_above_body_m", &P::rotor_above_body_m, "m")
                 .field("max_substep_s", &P::max_substep_s, "internal step, s")
                 .field("control", &P::control, "VelocityControllerParams")
                 .done();
    AddValidity(c);
    c.def("max_thrust_n", &P::max_thrust_n);
    c.def("max_angular_accel_rad_s2", [](const P& p) { return A3(p.max_angular_accel_rad_s2()); });
  }
  py::class_<AttitudeSetpoint>(m, "AttitudeSetpoint", "The velocity controller's output.")
      .def_property_readonly(
          "q_w_body", [](const AttitudeSetpoint& a) { return QuatOut(a.q_w_body); },
          "desired attitude (w, x, y, z)")
      .def_readonly("thrust_n", &AttitudeSetpoint::thrust_n, "collective thrust, N")
      .def_readonly("yaw_rate_ff_rad_s", &AttitudeSetpoint::yaw_rate_ff_rad_s, "rad/s")
      .def_readonly("a_sp_w_m_s2", &AttitudeSetpoint::a_sp_w_m_s2, "acceleration set-point")
      .def_readonly("saturated", &AttitudeSetpoint::saturated, "tilt or thrust limit active");
  py::class_<VelocityController>(m, "VelocityController",
                                 "The quadrotor's PX4-like velocity controller on its own (to fly "
                                 "another plant, e.g. RotorPy, with the same code).")
      .def(py::init([](const VelocityControllerParams& p, double mass_kg, double max_thrust_n) {
             RequireValid(p, "VelocityControllerParams");
             if (!(mass_kg > 0 && max_thrust_n > 0))
               throw py::value_error("mass_kg and max_thrust_n must be > 0");
             return VelocityController(p, mass_kg, max_thrust_n);
           }),
           py::arg("params"), py::arg("mass_kg"), py::arg("max_thrust_n"))
      .def("reset", &VelocityController::Reset, py::arg("state"))
      .def("update", &VelocityController::Update, py::arg("setpoint"), py::arg("state"),
           py::arg("dt_s"));
  py::class_<KinematicVehicle, VehicleModel>(m, "KinematicVehicle", "The kinematic UAV model.")
      .def(py::init([](const KinematicParams& p) {
             RequireValid(p, "KinematicParams");
             return std::make_unique<KinematicVehicle>(p);
           }),
           py::arg("params"));
  py::class_<QuadrotorVehicle, VehicleModel>(m, "QuadrotorVehicle", "The rigid-body quadrotor.")
      .def(py::init([](const QuadrotorParams& p) {
             RequireValid(p, "QuadrotorParams");
             return std::make_unique<QuadrotorVehicle>(p);
           }),
           py::arg("params"))
      .def("last_setpoint", &QuadrotorVehicle::last_setpoint)
      .def("drag_force", &QuadrotorVehicle::DragForce, py::arg("v_air_w_m_s"))
      .def("ground_effect_factor", &QuadrotorVehicle::GroundEffectFactor,
           py::arg("height_above_surface_m"));
}

}  // namespace

void BindSim(py::module_& m) {
  BindVehicles(m);
  py::enum_<VehicleKind>(m, "VehicleKind", "Which UAV model a run uses.")
      .value("QUADROTOR", VehicleKind::kQuadrotor, "rigid body, PX4-like inner loops (default)")
      .value("KINEMATIC", VehicleKind::kKinematic, "the first simulator's first-order model");
  py::enum_<Turbulence>(m, "Turbulence", "Dryden turbulence level (MIL-F-8785C W20).")
      .value("OFF", Turbulence::kOff)
      .value("LIGHT", Turbulence::kLight, "W20 = 15 kt")
      .value("MODERATE", Turbulence::kModerate, "W20 = 30 kt")
      .value("SEVERE", Turbulence::kSevere, "W20 = 45 kt");
  py::enum_<GimbalAxes>(m, "GimbalAxes", "Which camera axes the gimbal stabilises.")
      .value("PITCH", GimbalAxes::kPitch, "pitch only (default)")
      .value("PITCH_ROLL", GimbalAxes::kPitchRoll, "2-axis")
      .value("THREE_AXIS", GimbalAxes::kThreeAxis, "3-axis");
  py::enum_<TruckEventKind>(m, "TruckEventKind", "A driver event.")
      .value("BRAKE", TruckEventKind::kBrake)
      .value("ACCELERATE", TruckEventKind::kAccelerate)
      .value("LANE_CHANGE", TruckEventKind::kLaneChange);
  {
    using P = WindParams;
    auto c =
        StructBinder<P>(m, "WindParams", "Mean wind, Dryden turbulence and discrete gusts.")
            .field("mean_m_s", &P::mean_m_s, "mean speed, m/s, [0, 20]")
            .field("speed_spread", &P::speed_spread, "per-run speed spread, fraction, [0, 1]")
            .field("direction_deg", &P::direction_deg, "direction it blows from (0: from +x), deg")
            .field("direction_spread_deg", &P::direction_spread_deg, "+- deg, [0, 180]")
            .field("turbulence", &P::turbulence, "Turbulence")
            .field("min_altitude_m", &P::min_altitude_m, "height floor of the formulas, m")
            .field("min_airspeed_m_s", &P::min_airspeed_m_s, "airspeed floor, m/s")
            .field("gusts", &P::gusts, "discrete 1-cosine gusts")
            .field("gust_rate_per_s", &P::gust_rate_per_s, "mean gusts per second")
            .field("gust_max_m_s", &P::gust_max_m_s, "amplitude up to, m/s")
            .field("gust_min_length_s", &P::gust_min_length_s, "s")
            .field("gust_max_length_s", &P::gust_max_length_s, "s")
            .done();
    AddValidity(c);
  }
  {
    using P = TruckEventParams;
    auto c = StructBinder<P>(m, "TruckEventParams", "Braking, accelerating and lane-change events.")
                 .field("enabled", &P::enabled, "off by default")
                 .field("events_per_run", &P::events_per_run, "[1, 10]")
                 .field("window_start_s", &P::window_start_s, "start times from, s")
                 .field("window_end_s", &P::window_end_s, "... to, s")
                 .field("brake_probability", &P::brake_probability, "")
                 .field("accelerate_probability", &P::accelerate_probability, "else lane change")
                 .field("min_accel_m_s2", &P::min_accel_m_s2, "m/s^2")
                 .field("max_accel_m_s2", &P::max_accel_m_s2, "m/s^2, <= 3")
                 .field("speed_change_min", &P::speed_change_min, "fraction of the nominal speed")
                 .field("speed_change_max", &P::speed_change_max, "fraction, <= 0.7")
                 .field("hold_min_s", &P::hold_min_s, "s")
                 .field("hold_max_s", &P::hold_max_s, "s")
                 .field("lane_change_m", &P::lane_change_m, "lateral shift, m")
                 .field("lane_change_min_s", &P::lane_change_min_s, "s")
                 .field("lane_change_max_s", &P::lane_change_max_s, "s")
                 .done();
    AddValidity(c);
  }
  {
    using E = TruckEvent;
    auto c = StructBinder<E>(m, "TruckEvent", "One drawn truck event.")
                 .field("kind", &E::kind, "TruckEventKind")
                 .field("t_start_s", &E::t_start_s, "s")
                 .field("accel_m_s2", &E::accel_m_s2, "speed events, m/s^2")
                 .field("speed_change_m_s", &E::speed_change_m_s, "signed, m/s")
                 .field("hold_s", &E::hold_s, "s")
                 .field("lateral_m", &E::lateral_m, "lane change, signed, m")
                 .field("duration_s", &E::duration_s, "lane change, s")
                 .done();
    (void)c;
  }
  {
    using P = RoadParams;
    auto c = StructBinder<P>(m, "RoadParams", "The road: straight or a constant-curvature arc.")
                 .field("width_m", &P::width_m, "asphalt width, m, > 0")
                 .field("curvature_1_m", &P::curvature_1_m,
                        "centreline curvature, 1/m, |k| <= 0.02 (positive turns right)")
                 .done();
    AddValidity(c);
  }
  {
    using P = TruckParams;
    auto c =
        StructBinder<P>(m, "TruckParams", "The truck carrying the deck on its rear.")
            .field("speed_kmh", &P::speed_kmh, "nominal speed, known to the UAV, km/h, (0, 100]")
            .field("speed_bias", &P::speed_bias, "per-run mean offset, +- fraction, [0, 0.5)")
            .field("speed_variation", &P::speed_variation,
                   "Ornstein-Uhlenbeck std-dev, fraction, [0, 0.5)")
            .field("speed_variation_tau_s", &P::speed_variation_tau_s, "correlation time, s, > 0")
            .field("length_m", &P::length_m, "body length, m")
            .field("width_m", &P::width_m, "body width, m")
            .field("height_m", &P::height_m, "deck height above the ground, m")
            .field("deck_from_front_m", &P::deck_from_front_m,
                   "deck centre behind the front of the body, m, (0, length_m)")
            .field("lateral_offset_max_m", &P::lateral_offset_max_m, "lane offset, +-, m, >= 0")
            .field("lead_time_s", &P::lead_time_s,
                   "front passes under the hover point after this, s, > 0")
            .field("lead_time_jitter_s", &P::lead_time_jitter_s, "+- this, s, [0, lead_time_s)")
            .field("events", &P::events, "TruckEventParams (off by default)")
            .done();
    AddValidity(c);
  }
  {
    using P = UavParams;
    auto c =
        StructBinder<P>(m, "UavParams",
                        "The UAV: start, limits, legs, odometry, landing gear, and the kinematic "
                        "model's response.")
            .field("tau_xy_s", &P::tau_xy_s, "horizontal velocity response, s, > 0")
            .field("tau_z_s", &P::tau_z_s, "vertical, s, > 0")
            .field("tau_yaw_s", &P::tau_yaw_s, "yaw rate, s, > 0")
            .field("max_accel_m_s2", &P::max_accel_m_s2, "horizontal acceleration limit, m/s^2")
            .field("command_latency_s", &P::command_latency_s, "command to actuation, s, >= 0")
            .field("command_latency_jitter_s", &P::command_latency_jitter_s,
                   "+ uniform [0, this), s")
            .field("limits", &P::limits, "servo.VelocityLimits of the flight controller")
            .field("hover_altitude_m", &P::hover_altitude_m, "above ground, m")
            .field("hover_altitude_jitter_m", &P::hover_altitude_jitter_m, "uniform +-, m")
            .field("hover_lateral_max_m", &P::hover_lateral_max_m, "off the road centre, +-, m")
            .field("yaw_offset_max_rad", &P::yaw_offset_max_rad, "initial yaw offset, +-, rad")
            .field("legs_below_body_m", &P::legs_below_body_m, "legs below the body origin, m")
            .field("odom_pos_noise_m", &P::odom_pos_noise_m, "white position noise, m")
            .field("odom_pos_walk_m_sqrt_s", &P::odom_pos_walk_m_sqrt_s,
                   "position bias random walk, m/sqrt(s)")
            .field("odom_yaw_noise_rad", &P::odom_yaw_noise_rad, "white yaw noise, rad")
            .field("odom_yaw_bias_max_rad", &P::odom_yaw_bias_max_rad, "constant yaw bias, +-, rad")
            .field("odom_attitude_noise_rad", &P::odom_attitude_noise_rad, "IMU roll/pitch, rad")
            .field("odom_gyro_noise_rad_s", &P::odom_gyro_noise_rad_s, "gyro noise, rad/s")
            .field("gear_max_vertical_m_s", &P::gear_max_vertical_m_s,
                   "faster deck contact is 'hard', m/s")
            .field("gear_check", &P::gear_check, "score hard contacts")
            .done();
    AddValidity(c);
  }
  {
    using P = GimbalSimParams;
    auto c = StructBinder<P>(m, "GimbalSimParams", "Stabilised gimbal (pitch-only by default).")
                 .field("max_rate_rad_s", &P::max_rate_rad_s, "pitch slew-rate limit, rad/s, > 0")
                 .field("hover_pitch_rad", &P::hover_pitch_rad, "pitch while hovering, rad")
                 .field("encoder_noise_rad", &P::encoder_noise_rad, "reported angle noise, rad")
                 .field("t_body_cam_m", &P::t_body_cam_m, "camera centre in the body frame, m")
                 .field("axes", &P::axes, "GimbalAxes")
                 .field("lag_s", &P::lag_s, "set-point response lag, s (0: pure slew)")
                 .field("stabilisation_lag_s", &P::stabilisation_lag_s, "s (0: perfect)")
                 .field("heading_follow_s", &P::heading_follow_s, "3-axis heading follow, s")
                 .done();
    AddValidity(c);
  }
  {
    using P = LaserSimParams;
    auto c =
        StructBinder<P>(m, "LaserSimParams", "Three point lasers (nadir and +-side angle).")
            .field("rate_hz", &P::rate_hz, "sample rate, Hz, (0, 1000]")
            .field("side_angle_rad", &P::side_angle_rad, "outward skew of the side lasers, rad")
            .field("noise_m", &P::noise_m, "range noise std-dev, m")
            .field("dropout_probability", &P::dropout_probability, "[0, 1)")
            .field("max_range_m", &P::max_range_m, "no return beyond, m")
            .done();
    AddValidity(c);
  }
  {
    using P = CameraSimParams;
    auto c =
        StructBinder<P>(m, "CameraSimParams", "Onboard camera and image effects.")
            .field("K", &P::K, "CameraIntrinsics (640x360 by default)")
            .field("fps", &P::fps, "frame rate, Hz, (0, 240]")
            .field("exposure_s", &P::exposure_s, "exposure for motion blur, s (0 = none)")
            .field("noise_sigma_min", &P::noise_sigma_min, "grey levels")
            .field("noise_sigma_max", &P::noise_sigma_max, "grey levels, >= min")
            .field("illumination_min", &P::illumination_min, "global gain range, > 0")
            .field("illumination_max", &P::illumination_max, "")
            .field("illumination_drift", &P::illumination_drift, "[0, 0.5]")
            .field("glare_probability", &P::glare_probability, "glossy deck probability")
            .field("glare_max_level", &P::glare_max_level, "grey levels")
            .field("shadow", &P::shadow, "draw the UAV's shadow")
            .field("jpeg_quality", &P::jpeg_quality, "[1, 100]; 0 = no JPEG round trip")
            .field("deck_supersample", &P::deck_supersample, "[1, 8]")
            .field("apriltag_placeholder", &P::apriltag_placeholder, "grey square in the centre")
            .field("latency_min_s", &P::latency_min_s, "exposure to available, per run from, s")
            .field("latency_max_s", &P::latency_max_s, "... to, s")
            .field("latency_jitter_s", &P::latency_jitter_s, "+ per frame, s")
            .field("frame_drop_probability", &P::frame_drop_probability, "[0, 1)")
            .field("frame_drop_burst", &P::frame_drop_burst, "mean burst length, frames, >= 1")
            .field("distortion", &P::distortion,
                   "DistortionModel the frames are rendered through (NONE: a pinhole)")
            .field("distortion_coeffs", &P::distortion_coeffs,
                   "8 coefficients in the model's order (CameraModel.coeffs)")
            .field("pipeline_knows_distortion", &P::pipeline_knows_distortion,
                   "the pipeline is given the calibration (False: it sees the frames as a "
                   "pinhole's)")
            .done();
    c.def("lens", &P::Lens,
          "The lens as a CameraModel (OpenCV's pixel-centre convention: K.cx, K.cy - 0.5).");
    AddValidity(c);
  }
  py::enum_<GimbalMode>(m, "GimbalMode", "How the gimbal is driven during the servo phase.")
      .value("TRACK_ALWAYS", GimbalMode::kTrackAlways, "pitch law keeps the deck centred")
      .value("FIXED_IN_SERVO", GimbalMode::kFixedInServo,
             "fixed landing pitch once over the vehicle in SERVO");
  {
    using P = PipelineParams;
    auto c =
        StructBinder<P>(m, "PipelineParams", "The pipeline under test and its timing model.")
            .field("gimbal_mode", &P::gimbal_mode, "GimbalMode")
            .field("gimbal_fix_above_ground_m", &P::gimbal_fix_above_ground_m, "m, > 0")
            .field("use_tracker", &P::use_tracker, "DeckTracker (True) or DeckDetector per frame")
            .field("tracker", &P::tracker, "DeckTrackerParams")
            .field("ibvs", &P::ibvs, "servo.IbvsParams (radius and camera offset overwritten)")
            .field("gimbal", &P::gimbal, "servo.GimbalParams")
            .field("mission", &P::mission, "mission.MissionParams")
            .field("lasers", &P::lasers, "mission.LaserParams")
            .field("servo_on_prediction", &P::servo_on_prediction,
                   "servo on the tracker's coasted predictions too")
            .field("processing_delay_s", &P::processing_delay_s,
                   "modelled per-frame delay, s, [0, 1)")
            .field("processing_delay_jitter_s", &P::processing_delay_jitter_s, "+ uniform, s")
            .field("use_measured_delay", &P::use_measured_delay,
                   "measured wall time instead (non-deterministic)")
            .done();
    AddValidity(c);
  }
  py::enum_<Controller>(m, "Controller", "Which onboard pipeline a run flies.")
      .value("PAPER", Controller::kPaper, "the paper's pipeline (PipelineParams; default)")
      .value("OURS", Controller::kOurs,
             "tracker -> deck motion estimator -> rendezvous guidance (OursPipelineParams)");
  {
    using P = OursPipelineParams;
    auto c =
        StructBinder<P>(m, "OursPipelineParams",
                        "Our controller (deckbench sim --controller ours): estimator, rendezvous "
                        "mission, lasers.")
            .field("tracker", &P::tracker, "DeckTrackerParams (used when own_tracker)")
            .field("own_tracker", &P::own_tracker,
                   "use `tracker`; else the paper pipeline's pipeline.tracker")
            .field("estimator", &P::estimator,
                   "estimate.DeckEstimatorParams (ring radius and lever arm overwritten)")
            .field("mission", &P::mission, "guidance.RendezvousMissionParams")
            .field("lasers", &P::lasers, "mission.LaserParams")
            .field("command_latency_s", &P::command_latency_s,
                   "latency the estimate is predicted over, s, >= 0")
            .field("legs_below_body_m", &P::legs_below_body_m, "contact height, m, > 0")
            .field("contact_range_margin_m", &P::contact_range_margin_m, "m, >= 0")
            .field("prior_velocity_sigma_m_s", &P::prior_velocity_sigma_m_s,
                   "nominal truck velocity as prior (1-sigma, m/s); <= 0: none")
            .field("velocity_boost_1_s", &P::velocity_boost_1_s,
                   "acceleration feed-forward gain, 1/s, >= 0")
            .field("center_sigma_px", &P::center_sigma_px, "close-range centre noise, px, > 0")
            .done();
    AddValidity(c);
  }
  {
    using P = ScenarioParams;
    auto c = StructBinder<P>(m, "ScenarioParams",
                             "A truck-pass scenario. The plain constructor gives the C++ field "
                             "defaults; ScenarioParams.default() the tuned set-up.")
                 .field("road", &P::road, "RoadParams")
                 .field("truck", &P::truck, "TruckParams (speed_kmh sets the speed)")
                 .field("wind", &P::wind, "WindParams (off by default)")
                 .field("vehicle", &P::vehicle, "VehicleKind (QUADROTOR by default)")
                 .field("quadrotor", &P::quadrotor, "QuadrotorParams")
                 .field("uav", &P::uav, "UavParams")
                 .field("gimbal", &P::gimbal, "GimbalSimParams")
                 .field("lasers", &P::lasers, "LaserSimParams")
                 .field("camera", &P::camera, "CameraSimParams")
                 .field("deck", &P::deck, "synth.DeckPatternSpec")
                 .field("pipeline", &P::pipeline, "PipelineParams")
                 .field("controller", &P::controller,
                        "Controller (PAPER by default; OURS = deckbench sim --controller ours)")
                 .field("ours", &P::ours, "OursPipelineParams (with controller OURS)")
                 .field("physics_dt_s", &P::physics_dt_s, "integration step, s, (0, 0.01]")
                 .field("max_time_s", &P::max_time_s, "run time-out, s, > 0")
                 .field("randomize", &P::randomize, "randomise the ranges from the seed")
                 .done();
    AddValidity(c);
    c.def_static("default", &ScenarioParams::Default,
                 "The paper's set-up with the sim's tuned pipeline (15 km/h).");
    c.def(
        "disable_new_effects",
        [](ScenarioParams& p) {
          p.DisableNewEffects();
          return p;
        },
        "Every effect added after the first simulator off (kinematic UAV, no camera latency or "
        "drops, no gimbal lag, no IMU noise, no hard outcome, no wind or truck events); returns "
        "self.");
    c.def_static("for_speed", &ScenarioParams::ForSpeed, py::arg("speed_kmh"),
                 "default() at speed_kmh with the suggested trigger (lasers from 10 km/h up, "
                 "the camera below).");
  }

  py::enum_<Outcome>(m, "Outcome", "How a run ended.")
      .value("LANDED", Outcome::kLanded, "legs touched the deck square")
      .value("ABORTED", Outcome::kAborted, "the mission aborted (see abort_reason)")
      .value("MISSED", Outcome::kMissed, "contact elsewhere (roof, side, ground)")
      .value("TIMEOUT", Outcome::kTimeout, "nothing happened before max_time_s")
      .value("HARD", Outcome::kHard, "on the deck, faster than the landing gear allows");

  {
    using R = RunResult;
    auto c = StructBinder<R>(m, "RunResult", "Score of one run (ground truth used here only).")
                 .field("seed", &R::seed, "")
                 .field("outcome", &R::outcome, "Outcome")
                 .field("abort_reason", &R::abort_reason, "mission.AbortReason")
                 .field("detail", &R::detail, "e.g. 'deck', 'truck roof', 'ground', abort reason")
                 .field("final_state", &R::final_state, "mission.MissionState")
                 .field("trigger", &R::trigger, "mission.TriggerSource")
                 .field("t_trigger_s", &R::t_trigger_s, "s (-1: none)")
                 .field("t_first_detection_s", &R::t_first_detection_s, "s (-1: none)")
                 .field("t_end_s", &R::t_end_s, "contact, abort or time-out, s")
                 .field("time_to_land_s", &R::time_to_land_s,
                        "first detection to touchdown (landed only, else -1), s")
                 .field("touchdown_dx_m", &R::touchdown_dx_m, "body origin in the deck frame, m")
                 .field("touchdown_dy_m", &R::touchdown_dy_m, "")
                 .field("touchdown_error_m", &R::touchdown_error_m,
                        "horizontal distance, m (contact only, else -1)")
                 .field("v_rel_horizontal_m_s", &R::v_rel_horizontal_m_s,
                        "UAV minus truck velocity at contact, horizontal norm, m/s")
                 .field("v_rel_vertical_m_s", &R::v_rel_vertical_m_s, "vertical (down +), m/s")
                 .field("contact_roll_rad", &R::contact_roll_rad, "attitude at contact, rad")
                 .field("contact_pitch_rad", &R::contact_pitch_rad, "")
                 .field("contact_tilt_rad", &R::contact_tilt_rad, "body z from vertical, rad")
                 .field("frames", &R::frames, "frames processed")
                 .field("frames_skipped", &R::frames_skipped, "dropped while busy")
                 .field("frames_dropped", &R::frames_dropped, "lost in transport")
                 .field("frames_deck_visible", &R::frames_deck_visible, "")
                 .field("frames_detected", &R::frames_detected, "")
                 .field("detection_rate", &R::detection_rate, "detected / visible")
                 .field("truck_speed_mean_m_s", &R::truck_speed_mean_m_s, "")
                 .field("mean_pipeline_ms", &R::mean_pipeline_ms,
                        "measured wall time per frame (not deterministic)")
                 .field("vehicle", &R::vehicle, "VehicleModel name")
                 .field("pipeline", &R::pipeline, "OnboardPipeline name")
                 .field("wind_speed_m_s", &R::wind_speed_m_s, "mean wind drawn, m/s")
                 .field("wind_from_deg", &R::wind_from_deg, "its direction (from), deg")
                 .field("turbulence", &R::turbulence, "Turbulence")
                 .field("gusts", &R::gusts, "gusts drawn")
                 .field("camera_latency_s", &R::camera_latency_s, "run's camera latency, s")
                 .field("truck_events", &R::truck_events, "list of TruckEvent")
                 .done();
    c.def("landed", [](const R& r) { return r.outcome == Outcome::kLanded; });
    c.def("on_deck",
          [](const R& r) { return r.outcome == Outcome::kLanded || r.outcome == Outcome::kHard; });
  }
  {
    auto c = StructBinder<Quantiles>(m, "Quantiles", "Quantiles of a sample.")
                 .field("n", &Quantiles::n, "")
                 .field("median", &Quantiles::median, "")
                 .field("p95", &Quantiles::p95, "")
                 .field("mean", &Quantiles::mean, "")
                 .field("max", &Quantiles::max, "")
                 .done();
    (void)c;
    using S = MonteCarloSummary;
    auto s = StructBinder<S>(m, "MonteCarloSummary", "Summary of Monte Carlo runs.")
                 .field("runs", &S::runs, "")
                 .field("landed", &S::landed, "")
                 .field("aborted", &S::aborted, "")
                 .field("missed", &S::missed, "")
                 .field("timeout", &S::timeout, "")
                 .field("hard", &S::hard, "")
                 .field("landed_rate", &S::landed_rate, "landed (soft) / runs")
                 .field("on_deck_rate", &S::on_deck_rate, "(landed + hard) / runs")
                 .field("contact_v_vertical_m_s", &S::contact_v_vertical_m_s, "deck contacts")
                 .field("time_to_land_s", &S::time_to_land_s, "deck contacts")
                 .field("touchdown_error_m", &S::touchdown_error_m, "deck contacts")
                 .field("v_rel_horizontal_m_s", &S::v_rel_horizontal_m_s, "deck contacts")
                 .field("v_rel_vertical_m_s", &S::v_rel_vertical_m_s, "deck contacts")
                 .field("detection_rate", &S::detection_rate, "runs with a visible deck")
                 .field("by_detail", &S::by_detail, "(\"outcome: detail\", count), sorted")
                 .done();
    (void)s;
  }

  py::class_<PyTrace> tr(
      m, "Trace",
      "Trace of one run as numpy arrays. Physics samples (true states, world "
      "frame x forward, y right, z down, m): t_s (N,), uav_w (N, 3), deck_w "
      "(N, 3), state (N,) int MissionState, roll_rad / pitch_rad (N,), wind_w_m_s (N, 3), "
      "truck_speed_m_s (N,). Processed frames: frame_t_s (M,), "
      "gimbal_pitch_rad, height_above_deck_m, uav_in_deck_m (M, 3), "
      "v_rel_w_m_s (M, 3), track_status / mission_state (int), servo_ok (bool).");
  for (const std::string& name : kTraceArrays) {
    tr.def_property_readonly(name.c_str(),
                             [name](const PyTrace& t) { return TraceArray(t, name); });
  }
  tr.def(
      "to_dict",
      [](const PyTrace& t) {
        py::dict d;
        for (const std::string& name : kTraceArrays) d[py::str(name)] = TraceArray(t, name);
        return d;
      },
      "The arrays as a dict of numpy arrays.");
  tr.def("__len__", [](const PyTrace& t) { return t.t_s.size(); });
  tr.def("__repr__", [](const PyTrace& t) {
    return "Trace(samples=" + std::to_string(t.t_s.size()) +
           ", frames=" + std::to_string(t.frame_t_s.size()) + ")";
  });

  m.def(
      "run_truck_pass",
      [](const ScenarioParams& p, std::uint64_t seed, VehicleModel* vehicle) {
        RequireRunArgs(p);
        const RunPlugins plugins = PluginsFor(vehicle);
        py::gil_scoped_release release;
        return RunTruckPass(p, seed, nullptr, &plugins);
      },
      py::arg("params"), py::arg("seed"), py::arg("vehicle") = nullptr,
      "Runs one seeded truck pass; the result depends only on (params, seed). `vehicle` "
      "(optional) replaces the model of params.vehicle: a VehicleModel, e.g. a Python subclass "
      "(it is reset at the start). Raises ValueError naming the field for invalid params.");
  m.def(
      "run_truck_pass_traced",
      [](const ScenarioParams& p, std::uint64_t seed, int sample_every, VehicleModel* vehicle) {
        RequireRunArgs(p);
        const RunPlugins plugins = PluginsFor(vehicle);
        if (sample_every < 1) {
          throw py::value_error("sample_every must be >= 1, got " + std::to_string(sample_every));
        }
        PyTrace trace;
        RunResult r;
        {
          py::gil_scoped_release release;
          RunObserver obs;
          obs.sample_every = sample_every;
          obs.on_sample = [&trace](const TraceSample& s) {
            trace.t_s.push_back(s.t_s);
            trace.uav_w.push_back(A3(s.uav_w));
            trace.deck_w.push_back(A3(s.deck_w));
            trace.state.push_back(static_cast<int>(s.state));
            trace.roll_rad.push_back(s.roll_rad);
            trace.pitch_rad.push_back(s.pitch_rad);
            trace.wind_w_m_s.push_back(A3(s.wind_w_m_s));
            trace.truck_speed_m_s.push_back(s.truck_speed_m_s);
          };
          obs.on_frame = [&trace](const FrameRecord& f) {
            trace.frame_t_s.push_back(f.t_s);
            trace.gimbal_pitch_rad.push_back(f.gimbal_pitch_rad);
            trace.height_above_deck_m.push_back(f.height_above_deck_m);
            trace.uav_in_deck_m.push_back(A3(f.uav_in_deck_m));
            trace.v_rel_w_m_s.push_back(A3(f.v_rel_w_m_s));
            trace.track_status.push_back(static_cast<int>(f.track.status));
            trace.mission_state.push_back(static_cast<int>(f.mission.state));
            trace.servo_ok.push_back(f.servo_ok ? 1 : 0);
          };
          r = RunTruckPass(p, seed, &obs, &plugins);
        }
        return std::make_pair(std::move(r), std::move(trace));
      },
      py::arg("params"), py::arg("seed"), py::arg("sample_every") = 10,
      py::arg("vehicle") = nullptr,
      "run_truck_pass that also records a Trace (a physics sample every `sample_every` steps "
      "of physics_dt_s, and every processed frame); returns (RunResult, Trace).");
  m.def(
      "run_monte_carlo",
      [](const ScenarioParams& p, std::uint64_t first_seed, int runs, int jobs) {
        RequireRunArgs(p);
        if (runs < 1) throw py::value_error("runs must be >= 1, got " + std::to_string(runs));
        if (jobs < 1) throw py::value_error("jobs must be >= 1, got " + std::to_string(jobs));
        py::gil_scoped_release release;
        return RunMonteCarlo(p, first_seed, runs, jobs);
      },
      py::arg("params"), py::arg("first_seed"), py::arg("runs"), py::arg("jobs") = 1,
      "Runs seeds first_seed .. first_seed + runs - 1 on `jobs` threads; results in seed "
      "order, identical for any `jobs`.");
  m.def(
      "summarize",
      [](const std::vector<RunResult>& results) {
        py::gil_scoped_release release;
        return Summarize(results);
      },
      py::arg("results"), "MonteCarloSummary of a list of RunResult.");
  m.def(
      "make_vehicle",
      [](const ScenarioParams& p) {
        RequireRunArgs(p);
        return MakeVehicle(p);
      },
      py::arg("params"), "The vehicle model ScenarioParams.vehicle names, with its parameters.");
}

}  // namespace deck::py_bind
