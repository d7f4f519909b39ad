"""deck.sim bindings: seeded truck passes are deterministic, Monte Carlo is job-independent."""

from __future__ import annotations

import numpy as np
import pytest

from deck import mission, sim

SEED = 7
# Measured wall time: the only field that is not a function of (params, seed).
WALL = "mean_pipeline_ms"


def scored(r: sim.RunResult) -> dict:
    d = r.to_dict()
    d.pop(WALL)
    return d


@pytest.fixture(scope="module")
def params():
    p = sim.ScenarioParams.for_speed(15.0)
    assert p.is_valid(), p.why_invalid()
    return p


@pytest.fixture(scope="module")
def run(params):
    return sim.run_truck_pass(params, SEED)


def test_params_defaults_and_nested_edit():
    p = sim.ScenarioParams.default()
    assert p.truck.speed_kmh == pytest.approx(15.0)
    p.truck.speed_kmh = 30.0
    p.pipeline.use_tracker = False
    assert p.truck.speed_kmh == 30.0 and not p.pipeline.use_tracker
    assert sim.ScenarioParams.for_speed(5.0).truck.speed_kmh == pytest.approx(5.0)
    assert "ScenarioParams(road=RoadParams(" in repr(p)
    d = p.to_dict()
    assert d["truck"]["speed_kmh"] == 30.0
    assert sim.ScenarioParams(**d) == p


def test_one_run_has_a_defined_outcome(params, run):
    assert run.seed == SEED
    assert run.outcome in (sim.Outcome.LANDED, sim.Outcome.ABORTED, sim.Outcome.MISSED,
                           sim.Outcome.TIMEOUT, sim.Outcome.HARD)
    assert run.vehicle == "quadrotor" and run.pipeline == "paper"
    assert isinstance(run.final_state, mission.MissionState)
    assert run.frames > 0 and 0.0 <= run.detection_rate <= 1.0
    if run.on_deck():
        assert run.time_to_land_s > 0.0
        assert run.landed() == (run.v_rel_vertical_m_s <= params.uav.gear_max_vertical_m_s)
        assert 0.0 <= run.touchdown_error_m < 1.0
    assert "RunResult(seed=7, outcome=" in repr(run)


def test_run_repeats_identically_and_trace_matches(params, run):
    r2, trace = sim.run_truck_pass_traced(params, SEED, sample_every=10)
    assert scored(r2) == scored(run)
    n, m = len(trace.t_s), len(trace.frame_t_s)
    assert n > 10 and m == run.frames and len(trace) == n
    assert trace.uav_w.shape == (n, 3) and trace.deck_w.shape == (n, 3)
    assert trace.state.shape == (n,) and trace.uav_in_deck_m.shape == (m, 3)
    assert trace.servo_ok.dtype == np.bool_
    assert np.all(np.diff(trace.t_s) > 0) and trace.t_s[-1] <= run.t_end_s + 1e-9
    assert trace.uav_w[0, 2] < 0.0  # z down: the UAV starts above the ground
    assert set(trace.to_dict()) >= {"t_s", "uav_w", "deck_w", "frame_t_s", "roll_rad", "wind_w_m_s"}
    assert trace.wind_w_m_s.shape == (n, 3) and np.all(trace.wind_w_m_s == 0.0)  # no wind
    assert np.max(np.abs(trace.roll_rad)) > 1e-4  # the quadrotor tilts
    assert repr(trace) == f"Trace(samples={n}, frames={m})"


def test_monte_carlo_independent_of_jobs(params, run):
    one = sim.run_monte_carlo(params, SEED, 2, jobs=1)
    two = sim.run_monte_carlo(params, SEED, 2, jobs=2)
    assert [r.seed for r in one] == [SEED, SEED + 1]
    assert [scored(r) for r in one] == [scored(r) for r in two]
    assert scored(one[0]) == scored(run)
    s = sim.summarize(one)
    assert s.runs == 2 and s.landed + s.hard + s.aborted + s.missed + s.timeout == 2
    assert sum(c for _, c in s.by_detail) == 2
    assert s.to_dict()["runs"] == 2


def test_bad_params_raise_value_error_naming_the_field(params):
    p = sim.ScenarioParams.default()
    p.truck.speed_kmh = -1.0
    assert not p.is_valid() and "speed_kmh" in p.why_invalid()
    with pytest.raises(ValueError, match="speed_kmh"):
        sim.run_truck_pass(p, 1)
    with pytest.raises(ValueError, match="speed_kmh"):
        sim.run_monte_carlo(p, 1, 2, jobs=2)
    q = sim.ScenarioParams.default()
    q.physics_dt_s = 0.5
    with pytest.raises(ValueError, match="physics_dt_s"):
        sim.run_truck_pass_traced(q, 1)
    with pytest.raises(ValueError, match="runs"):
        sim.run_monte_carlo(params, 1, 0)
    with pytest.raises(ValueError, match="sample_every"):
        sim.run_truck_pass_traced(params, 1, sample_every=0)


def test_lens_fields_reach_the_run():
    import deck

    p = sim.ScenarioParams.for_speed(15.0)
    cam = p.camera
    assert cam.distortion == deck.DistortionModel.NONE and cam.pipeline_knows_distortion
    cam.distortion_coeffs = [0.05, 0, 0, 0, 0, 0, 0, 0]
    assert not cam.is_valid() and "distortion_coeffs" in cam.why_invalid()
    cam.distortion = deck.DistortionModel.EQUIDISTANT
    cam.distortion_coeffs = [0.08, -0.02, 0.004, 0.0, 0, 0, 0, 0]
    assert cam.is_valid(), cam.why_invalid()
    lens = cam.lens()
    assert lens.model == deck.DistortionModel.EQUIDISTANT
    assert lens.K.cx == pytest.approx(cam.K.cx - 0.5) and lens.K.cy == pytest.approx(cam.K.cy - 0.5)
    assert list(lens.coeffs)[:3] == pytest.approx([0.08, -0.02, 0.004])
    p.camera = cam
    assert p.is_valid(), p.why_invalid()
    pinhole = sim.run_truck_pass(sim.ScenarioParams.for_speed(15.0), 3)
    through = sim.run_truck_pass(p, 3)
    assert scored(through) != scored(pinhole)  # the frames were rendered through the lens
    assert scored(through) == scored(sim.run_truck_pass(p, 3))


class PyKinematic(sim.VehicleModel):
    """A vehicle written in Python: velocity follows the command at first order, level."""

    def __init__(self):
        super().__init__()
        self.s = sim.VehicleState()
        self.steps = 0

    def reset(self, initial):
        self.s = initial.copy()

    def step(self, setpoint, env, dt_s):
        self.steps += 1
        v = np.asarray(self.s.v_w_m_s)
        c, s_ = np.cos(self.s.yaw_rad), np.sin(self.s.yaw_rad)
        b = np.asarray(setpoint.v_control_m_s)
        v_cmd = np.array([c * b[0] - s_ * b[1], s_ * b[0] + c * b[1], b[2]])
        if setpoint.motors_off:
            v_cmd = v + np.array([0.0, 0.0, 9.81 * 0.35])
        v = v + (v_cmd - v) * (dt_s / 0.35)
        self.s.v_w_m_s = v
        self.s.p_w_m = np.asarray(self.s.p_w_m) + v * dt_s

    def state(self):
        return self.s

    def name(self):
        return "py-kinematic"


def test_python_vehicle_flies_the_loop():
    p = sim.ScenarioParams.for_speed(15.0)
    p.max_time_s = 12.0
    uav = PyKinematic()
    r = sim.run_truck_pass(p, 5, vehicle=uav)
    assert r.vehicle == "py-kinematic"
    assert uav.steps > 300  # the loop stepped the Python object
    assert r.frames > 30 and r.t_trigger_s > 0.0


def test_cpp_vehicle_passed_in_equals_the_built_in_one():
    p = sim.ScenarioParams.for_speed(15.0).disable_new_effects()
    assert p.vehicle == sim.VehicleKind.KINEMATIC and not p.uav.gear_check
    kp = sim.KinematicParams(tau_xy_s=p.uav.tau_xy_s, tau_z_s=p.uav.tau_z_s,
                             tau_yaw_s=p.uav.tau_yaw_s, max_accel_m_s2=p.uav.max_accel_m_s2,
                             limits=p.uav.limits)
    a = sim.run_truck_pass(p, 2)
    b = sim.run_truck_pass(p, 2, vehicle=sim.KinematicVehicle(kp))
    assert scored(a) == scored(b)
    assert isinstance(sim.make_vehicle(sim.ScenarioParams()), sim.QuadrotorVehicle)


def test_vehicle_models_from_python():
    q = sim.QuadrotorParams()
    assert q.is_valid() and q.max_thrust_n() == pytest.approx(2 * q.mass_kg * 9.81)
    uav = sim.QuadrotorVehicle(q)
    s0 = sim.VehicleState()
    s0.p_w_m = [0.0, 0.0, -4.0]
    uav.reset(s0)
    sp = sim.VelocitySetpoint()
    sp.v_control_m_s = [2.0, 0.0, 0.0]
    for _ in range(600):
        uav.step(sp, sim.VehicleEnvironment(), 1.0 / 300.0)
    st = uav.state()
    assert st.v_w_m_s[0] == pytest.approx(2.0, abs=0.2)
    assert len(st.q_w_body) == 4 and uav.last_setpoint().thrust_n > 0.0
    ctrl = sim.VelocityController(q.control, q.mass_kg, q.max_thrust_n())
    ctrl.reset(s0)
    att = ctrl.update(sp, s0, 1.0 / 300.0)
    assert att.thrust_n > q.mass_kg * 9.81 * 0.9 and att.q_w_body[0] < 1.0  # tilts forward
    bad = sim.QuadrotorParams(thrust_to_weight=0.5)
    with pytest.raises(ValueError, match="thrust_to_weight"):
        sim.QuadrotorVehicle(bad)


def test_run_records_wind_events_and_contact():
    p = sim.ScenarioParams.for_speed(15.0)
    p.wind.mean_m_s = 5.0
    p.wind.turbulence = sim.Turbulence.MODERATE
    p.truck.events.enabled = True
    assert p.is_valid(), p.why_invalid()
    r = sim.run_truck_pass(p, 4)
    assert 4.0 <= r.wind_speed_m_s <= 6.0 and r.turbulence == sim.Turbulence.MODERATE
    assert len(r.truck_events) == 2
    assert all(isinstance(e.kind, sim.TruckEventKind) for e in r.truck_events)
    d = r.to_dict()
    assert "contact_tilt_rad" in d and "truck_events" in d
    p.wind.mean_m_s = 50.0
    assert not p.is_valid() and "mean_m_s" in p.why_invalid()
