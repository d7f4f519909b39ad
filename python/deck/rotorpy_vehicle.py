"""RotorPy as the simulator's vehicle: the outside cross-check of deck's quadrotor model.

`RotorPy <https://pypi.org/project/rotorpy/>`_ (UPenn) integrates a multirotor's rigid body with
first-order rotor dynamics, rotor (H-force) drag and parasitic drag. :class:`RotorPyVehicle`
puts its ``Multirotor`` behind :class:`deck.sim.VehicleModel`, so that the truck-pass
simulator's scene, camera, tracker, servo and mission run unchanged with RotorPy as the
vehicle (``deck.sim.run_truck_pass(params, seed, vehicle=RotorPyVehicle(...))``).

What is shared and what is not (docs/sim.md, "Cross-check with RotorPy"):

* the *same* PX4-like velocity controller (:class:`deck.sim.VelocityController`, deck's C++
  code) turns the velocity set-point into a collective thrust and an attitude set-point;
* RotorPy's own attitude controller (``cmd_ctatt``), mixer, rotor dynamics and aerodynamics
  then fly its rigid body; its attitude gains are set to the same bandwidth as deck's
  attitude loop (``kp_att = P / tau_rate``, ``kd_att = 1 / tau_rate``), its mass, inertia,
  thrust limit, motor time constant and drag to deck's :class:`deck.sim.QuadrotorParams`.

Frames: deck's world is x along the road, y right, z down and its body FRD; RotorPy's world
is z up and its body FLU. Both are turned by ``C = diag(1, -1, -1)``.

RotorPy is an optional dependency (``pip install 'deck[rotorpy]'``); this module imports it
when a vehicle is made.
"""

from __future__ import annotations

import copy
import math
from dataclasses import dataclass, field
from typing import Dict, List, Optional, Sequence

import numpy as np

from . import sim
from . import servo

_C = np.diag([1.0, -1.0, -1.0])


def _rot_from_quat_wxyz(q: Sequence[float]) -> np.ndarray:
    w, x, y, z = q
    return np.array(
        [
            [1 - 2 * (y * y + z * z), 2 * (x * y - w * z), 2 * (x * z + w * y)],
            [2 * (x * y + w * z), 1 - 2 * (x * x + z * z), 2 * (y * z - w * x)],
            [2 * (x * z - w * y), 2 * (y * z + w * x), 1 - 2 * (x * x + y * y)],
        ]
    )


def _quat_wxyz_from_rot(R: np.ndarray) -> np.ndarray:
    from scipy.spatial.transform import Rotation

    x, y, z, w = Rotation.from_matrix(R).as_quat()
    return np.array([w, x, y, z])


def rotorpy_quad_params(q: sim.QuadrotorParams, rotor_speed_max: float = 900.0) -> Dict:
    """RotorPy ``quad_params`` with the mass, inertia, thrust limit, motor response, drag and
    attitude bandwidth of deck's quadrotor ``q`` (X layout, arm ``q.arm_length_m``).

    Deck's linear drag is RotorPy's rotor drag ``k_d`` (per rotor, proportional to the rotor
    speed) at hover: ``4 k_d w_hover = linear_drag``; deck's quadratic drag is RotorPy's
    parasitic ``c_D``. Translational lift and flapping are off (deck has neither).
    """
    g = 9.81
    t_max_rotor = q.thrust_to_weight * q.mass_kg * g / 4.0
    k_eta = t_max_rotor / rotor_speed_max**2
    w_hover = math.sqrt(q.mass_kg * g / (4.0 * k_eta))
    d = q.arm_length_m / math.sqrt(2.0)
    kp = [q.attitude_p[i] / q.rate_tau_s for i in range(3)]
    return {
        "mass": q.mass_kg,
        "Ixx": q.inertia_kg_m2[0],
        "Iyy": q.inertia_kg_m2[1],
        "Izz": q.inertia_kg_m2[2],
        "Ixy": 0.0,
        "Iyz": 0.0,
        "Ixz": 0.0,
        "num_rotors": 4,
        "rotor_radius": q.rotor_radius_m,
        "rotor_pos": {
            "r1": np.array([d, d, 0.0]),
            "r2": np.array([d, -d, 0.0]),
            "r3": np.array([-d, -d, 0.0]),
            "r4": np.array([-d, d, 0.0]),
        },
        "rotor_directions": np.array([1, -1, 1, -1]),
        "rI": np.array([0.0, 0.0, 0.0]),
        "c_Dx": q.quadratic_drag[0],
        "c_Dy": q.quadratic_drag[1],
        "c_Dz": q.quadratic_drag[2],
        "k_eta": k_eta,
        "k_m": q.yaw_moment_per_n * k_eta,
        "k_d": q.linear_drag[0] / (4.0 * w_hover),
        "k_z": q.linear_drag[2] / (4.0 * w_hover),
        "k_h": 0.0,
        "k_flap": 0.0,
        "tau_m": q.motor_tau_s,
        "rotor_speed_min": 0.0,
        "rotor_speed_max": rotor_speed_max,
        "motor_noise_std": 0.0,
        "k_w": 1.0,
        "k_v": 10.0,
        # Roll/pitch bandwidth of deck's attitude loop (P then a first-order rate loop):
        # J (-kp e - kd w) gives s^2 + kd s + kp = tau s^2 + s + P scaled by 1 / tau.
        "kp_att": kp[0],
        "kd_att": 1.0 / q.rate_tau_s,
    }


class RotorPyVehicle(sim.VehicleModel):
    """RotorPy's ``Multirotor`` flown by deck's PX4-like velocity controller.

    ``params``: deck's quadrotor parameters (mass, inertia, thrust, drag, controller);
    ``limits``: the flight controller's velocity limits (``ScenarioParams.uav.limits``);
    ``aero``: RotorPy's drag on (off: no drag at all).
    """

    def __init__(
        self,
        params: Optional[sim.QuadrotorParams] = None,
        limits: Optional[servo.VelocityLimits] = None,
        aero: bool = True,
        integrator_kwargs: Optional[Dict] = None,
    ):
        super().__init__()
        from rotorpy.vehicles.multirotor import Multirotor

        self.params = copy.copy(params) if params is not None else sim.QuadrotorParams()
        ctrl_params = copy.copy(self.params.control)
        if limits is not None:
            ctrl_params.limits = limits
        self.quad_params = rotorpy_quad_params(self.params)
        self._mass = self.params.mass_kg
        self._ctrl = sim.VelocityController(
            ctrl_params, self.params.mass_kg, self.params.max_thrust_n()
        )
        self._w_hover = math.sqrt(self._mass * 9.81 / (4.0 * self.quad_params["k_eta"]))
        self._mr = Multirotor(
            self.quad_params,
            initial_state=self._rp_state(sim.VehicleState()),
            control_abstraction="cmd_ctatt",
            aero=aero,
            enable_ground=False,
            integrator_kwargs=integrator_kwargs,
        )
        self._state = sim.VehicleState()
        self._rp = self._rp_state(self._state)
        self._thrust_n = self._mass * 9.81

    # --- frame conversions ---
    def _rp_state(self, s: sim.VehicleState) -> Dict:
        R = _C @ _rot_from_quat_wxyz(s.q_w_body) @ _C
        w, x, y, z = _quat_wxyz_from_rot(R)
        return {
            "x": _C @ np.asarray(s.p_w_m),
            "v": _C @ np.asarray(s.v_w_m_s),
            "q": np.array([x, y, z, w]),
            "w": _C @ np.asarray(s.omega_body_rad_s),
            "wind": np.zeros(3),
            "rotor_speeds": np.full(4, getattr(self, "_w_hover", 0.0)),
        }

    def _deck_state(self, rp: Dict, prev: sim.VehicleState, dt: float) -> sim.VehicleState:
        s = sim.VehicleState()
        s.p_w_m = _C @ rp["x"]
        s.v_w_m_s = _C @ rp["v"]
        s.a_w_m_s2 = (np.asarray(s.v_w_m_s) - np.asarray(prev.v_w_m_s)) / dt
        x, y, z, w = rp["q"]
        R = _C @ _rot_from_quat_wxyz([w, x, y, z]) @ _C
        s.q_w_body = list(_quat_wxyz_from_rot(R))
        s.omega_body_rad_s = _C @ rp["w"]
        yaw = math.atan2(R[1, 0], R[0, 0])
        s.yaw_rad = prev.yaw_rad + math.remainder(yaw - prev.yaw_rad, 2.0 * math.pi)
        return s

    # --- VehicleModel ---
    def reset(self, initial: sim.VehicleState) -> None:
        self._state = initial.copy()
        self._state.a_w_m_s2 = np.zeros(3)
        self._rp = self._rp_state(self._state)
        self._ctrl.reset(self._state)
        self._thrust_n = self._mass * 9.81

    def step(self, setpoint: sim.VelocitySetpoint, env: sim.VehicleEnvironment, dt_s: float) -> None:
        if setpoint.motors_off:
            thrust, q_sp = 0.0, self._state.q_w_body
        else:
            att = self._ctrl.update(setpoint, self._state, dt_s)
            thrust, q_sp = att.thrust_n, att.q_w_body
        R_sp = _C @ _rot_from_quat_wxyz(q_sp) @ _C
        w, x, y, z = _quat_wxyz_from_rot(R_sp)
        self._rp["wind"] = _C @ np.asarray(env.wind_w_m_s)
        self._rp = self._mr.step(
            self._rp, {"cmd_thrust": thrust, "cmd_q": np.array([x, y, z, w])}, dt_s
        )
        self._thrust_n = float(self.quad_params["k_eta"] * np.sum(self._rp["rotor_speeds"] ** 2))
        self._state = self._deck_state(self._rp, self._state, dt_s)

    def state(self) -> sim.VehicleState:
        return self._state

    def name(self) -> str:
        return "rotorpy"

    def thrust_over_weight(self) -> float:
        return self._thrust_n / (self._mass * 9.81)


# ----------------------------------------------------------------- open-loop responses ----


@dataclass
class Response:
    """A recorded response: time, velocity (world, m/s) and tilt (rad) per step."""

    t_s: np.ndarray
    v_w_m_s: np.ndarray
    tilt_rad: np.ndarray


@dataclass
class Scenario:
    """A command sequence: the set-point (control frame, m/s) and wind (world, m/s) over time."""

    name: str
    duration_s: float
    setpoint: "callable"  # t -> (vx, vy, vz)
    wind: "callable" = field(default=lambda t: (0.0, 0.0, 0.0))
    axis: int = 0  # the velocity component the figures are taken on


def default_scenarios() -> List[Scenario]:
    """Velocity steps (forward, lateral, climb), a ramp, and wind switched on and off."""
    return [
        Scenario("step forward 3 m/s", 6.0, lambda t: (3.0, 0.0, 0.0), axis=0),
        Scenario("step right 2 m/s", 6.0, lambda t: (0.0, 2.0, 0.0), axis=1),
        Scenario("climb 1 m/s", 4.0, lambda t: (0.0, 0.0, -1.0), axis=2),
        Scenario("ramp 0-6 m/s in 3 s", 6.0, lambda t: (min(2.0 * t, 6.0), 0.0, 0.0), axis=0),
        Scenario(
            "hover, wind 5 m/s on at 0.5 s, off at 4 s",
            7.0,
            lambda t: (0.0, 0.0, 0.0),
            wind=lambda t: (0.0, 5.0, 0.0) if 0.5 <= t < 4.0 else (0.0, 0.0, 0.0),
            axis=1,
        ),
    ]


def fly(vehicle: sim.VehicleModel, scenario: Scenario, dt_s: float = 1.0 / 300.0) -> Response:
    """Runs `scenario` open loop on `vehicle` from hover at 4 m."""
    s0 = sim.VehicleState()
    s0.p_w_m = [0.0, 0.0, -4.0]
    vehicle.reset(s0)
    n = int(round(scenario.duration_s / dt_s))
    t = np.zeros(n)
    v = np.zeros((n, 3))
    tilt = np.zeros(n)
    sp = sim.VelocitySetpoint()
    env = sim.VehicleEnvironment()
    for i in range(n):
        ti = i * dt_s
        sp.v_control_m_s = list(scenario.setpoint(ti))
        env.wind_w_m_s = list(scenario.wind(ti))
        vehicle.step(sp, env, dt_s)
        st = vehicle.state()
        t[i] = ti + dt_s
        v[i] = st.v_w_m_s
        R = _rot_from_quat_wxyz(st.q_w_body)
        tilt[i] = math.acos(max(-1.0, min(1.0, R[2, 2])))
    return Response(t, v, tilt)


def rise_time(t: np.ndarray, y: np.ndarray, final: float) -> float:
    """10-90% rise time of y towards `final` (NaN if not reached)."""
    if final == 0.0:
        return float("nan")
    s = y / final
    i10 = np.argmax(s >= 0.1) if np.any(s >= 0.1) else None
    i90 = np.argmax(s >= 0.9) if np.any(s >= 0.9) else None
    if i10 is None or i90 is None:
        return float("nan")
    return float(t[i90] - t[i10])


def figures(resp: Response, scenario: Scenario) -> Dict[str, float]:
    """Rise time and overshoot of the velocity on the scenario's axis, and the tilt's peak and
    its time."""
    y = resp.v_w_m_s[:, scenario.axis]
    target = scenario.setpoint(resp.t_s[-1])[scenario.axis]
    out: Dict[str, float] = {}
    if target != 0.0:
        out["v_rise_s"] = rise_time(resp.t_s, y, target)
        out["v_overshoot"] = float(max(0.0, (np.max(y / target) - 1.0)))
    else:
        # Disturbance (wind): the largest excursion and the time to get within 10% of it back.
        k = int(np.argmax(np.abs(y)))
        out["v_peak_m_s"] = float(np.abs(y[k]))
        out["v_peak_t_s"] = float(resp.t_s[k])
    k = int(np.argmax(resp.tilt_rad))
    peak = float(resp.tilt_rad[k])
    out["tilt_peak_deg"] = math.degrees(peak)
    if peak > math.radians(1.0):
        # Rise of the tilt: 10% to 90% of its peak, on the way up to it.
        out["tilt_rise_s"] = rise_time(resp.t_s[: k + 1], resp.tilt_rad[: k + 1], peak)
        out["tilt_peak_t_s"] = float(resp.t_s[k])
    return out


def compare_open_loop(
    params: Optional[sim.QuadrotorParams] = None,
    scenarios: Optional[List[Scenario]] = None,
) -> List[Dict]:
    """Flies each scenario on deck's quadrotor (ground effect off: RotorPy has none) and on
    RotorPy with the same parameters; returns per scenario both figure sets and their
    relative differences ``(rotorpy - deck) / deck``."""
    q = copy.copy(params) if params is not None else sim.QuadrotorParams()
    q.ground_effect = False
    out = []
    for sc in scenarios or default_scenarios():
        d = figures(fly(sim.QuadrotorVehicle(q), sc), sc)
        r = figures(fly(RotorPyVehicle(q), sc), sc)
        # Figures compared: rise times, overshoots, peaks and the time of the tilt peak (a
        # wind switched on or off at a fixed time makes v_peak_t_s no dynamic figure).
        rel = {
            k: (r[k] - d[k]) / d[k] if d[k] and k in r else float("nan")
            for k in d
            if k != "v_peak_t_s"
        }
        out.append({"scenario": sc.name, "deck": d, "rotorpy": r, "relative": rel})
    return out


# ------------------------------------------------------------------------ closed loop ----


def closed_loop_params(speed_kmh: float = 15.0) -> sim.ScenarioParams:
    """The scenario both vehicles fly in the closed-loop comparison: the default at
    `speed_kmh`, ground effect off (RotorPy has none)."""
    p = sim.ScenarioParams.for_speed(speed_kmh)
    p.quadrotor.ground_effect = False
    return p


def run_closed_loop(seed: int, speed_kmh: float = 15.0, vehicle: str = "rotorpy") -> sim.RunResult:
    """One truck pass with RotorPy (``vehicle="rotorpy"``) or deck's quadrotor (``"deck"``)
    as the vehicle, on the same scenario and seed."""
    p = closed_loop_params(speed_kmh)
    if vehicle == "deck":
        return sim.run_truck_pass(p, seed)
    uav = RotorPyVehicle(p.quadrotor, p.uav.limits)
    return sim.run_truck_pass(p, seed, vehicle=uav)
