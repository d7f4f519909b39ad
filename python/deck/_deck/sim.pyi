"""
Seeded closed-loop truck-pass simulation: the real pipeline on rendered frames.
"""
from __future__ import annotations
import collections.abc
import deck._deck
import deck._deck.estimate
import deck._deck.guidance
import deck._deck.mission
import deck._deck.servo
import numpy
import numpy.typing
import typing
__all__: list[str] = ['AttitudeSetpoint', 'CameraSimParams', 'Controller', 'GimbalAxes', 'GimbalMode', 'GimbalSimParams', 'KinematicParams', 'KinematicVehicle', 'LaserSimParams', 'MonteCarloSummary', 'OursPipelineParams', 'Outcome', 'PipelineParams', 'QuadrotorParams', 'QuadrotorVehicle', 'Quantiles', 'RoadParams', 'RunResult', 'ScenarioParams', 'Trace', 'TruckEvent', 'TruckEventKind', 'TruckEventParams', 'TruckParams', 'Turbulence', 'UavParams', 'VehicleEnvironment', 'VehicleKind', 'VehicleModel', 'VehicleState', 'VelocityController', 'VelocityControllerParams', 'VelocitySetpoint', 'WindParams', 'make_vehicle', 'run_monte_carlo', 'run_truck_pass', 'run_truck_pass_traced', 'summarize']
class VehicleState:
    """
    True state of a vehicle: world frame x along the road, y right, z down; body FRD; q_w_body as (w, x, y, z).
    """
    def __init__(self) -> None:
        ...
    def __repr__(self) -> str:
        ...
    def copy(self) -> VehicleState:
        ...
    def roll_pitch(self) -> tuple[float, float]:
        """
        (roll, pitch) z-y-x Euler angles of q_w_body, rad
        """
    @property
    def a_w_m_s2(self) -> typing.Annotated[numpy.typing.NDArray[numpy.float64], "[3, 1]"]:
        """
        acceleration, world, m/s^2 (3,)
        """
    @a_w_m_s2.setter
    def a_w_m_s2(self, arg0: typing.Annotated[numpy.typing.ArrayLike, numpy.float64, "[3, 1]"]) -> None:
        ...
    @property
    def omega_body_rad_s(self) -> typing.Annotated[numpy.typing.NDArray[numpy.float64], "[3, 1]"]:
        """
        body rates, rad/s (3,)
        """
    @omega_body_rad_s.setter
    def omega_body_rad_s(self, arg0: typing.Annotated[numpy.typing.ArrayLike, numpy.float64, "[3, 1]"]) -> None:
        ...
    @property
    def p_w_m(self) -> typing.Annotated[numpy.typing.NDArray[numpy.float64], "[3, 1]"]:
        """
        body origin, world, m (3,)
        """
    @p_w_m.setter
    def p_w_m(self, arg0: typing.Annotated[numpy.typing.ArrayLike, numpy.float64, "[3, 1]"]) -> None:
        ...
    @property
    def q_w_body(self) -> numpy.typing.NDArray[numpy.float64]:
        """
        attitude R_w_body as a unit quaternion (w, x, y, z)
        """
    @q_w_body.setter
    def q_w_body(self, arg1: collections.abc.Sequence[typing.SupportsFloat | typing.SupportsIndex]) -> None:
        ...
    @property
    def v_w_m_s(self) -> typing.Annotated[numpy.typing.NDArray[numpy.float64], "[3, 1]"]:
        """
        velocity, world, m/s (3,)
        """
    @v_w_m_s.setter
    def v_w_m_s(self, arg0: typing.Annotated[numpy.typing.ArrayLike, numpy.float64, "[3, 1]"]) -> None:
        ...
    @property
    def yaw_rad(self) -> float:
        """
        heading, unwrapped, rad
        """
    @yaw_rad.setter
    def yaw_rad(self, arg0: typing.SupportsFloat | typing.SupportsIndex) -> None:
        ...
class VelocitySetpoint:
    """
    The autopilot's input: velocity (levelled body frame FRD) and yaw rate, optional acceleration feed-forward, or motors off.
    """
    motors_off: bool
    def __init__(self) -> None:
        ...
    @property
    def a_ff_control_m_s2(self) -> typing.Annotated[numpy.typing.NDArray[numpy.float64], "[3, 1]"]:
        """
        m/s^2 (3,)
        """
    @a_ff_control_m_s2.setter
    def a_ff_control_m_s2(self, arg0: typing.Annotated[numpy.typing.ArrayLike, numpy.float64, "[3, 1]"]) -> None:
        ...
    @property
    def v_control_m_s(self) -> typing.Annotated[numpy.typing.NDArray[numpy.float64], "[3, 1]"]:
        """
        m/s (3,)
        """
    @v_control_m_s.setter
    def v_control_m_s(self, arg0: typing.Annotated[numpy.typing.ArrayLike, numpy.float64, "[3, 1]"]) -> None:
        ...
    @property
    def yaw_rate_rad_s(self) -> float:
        """
        rad/s
        """
    @yaw_rate_rad_s.setter
    def yaw_rate_rad_s(self, arg0: typing.SupportsFloat | typing.SupportsIndex) -> None:
        ...
class VehicleEnvironment:
    """
    Wind and height above the surface.
    """
    def __init__(self) -> None:
        ...
    @property
    def height_above_surface_m(self) -> float:
        """
        body origin above the surface below, m (inf: unknown)
        """
    @height_above_surface_m.setter
    def height_above_surface_m(self, arg0: typing.SupportsFloat | typing.SupportsIndex) -> None:
        ...
    @property
    def wind_w_m_s(self) -> typing.Annotated[numpy.typing.NDArray[numpy.float64], "[3, 1]"]:
        """
        air velocity, world, m/s
        """
    @wind_w_m_s.setter
    def wind_w_m_s(self, arg0: typing.Annotated[numpy.typing.ArrayLike, numpy.float64, "[3, 1]"]) -> None:
        ...
class VehicleModel:
    """
    A UAV model in the simulator's loop. Subclass it in Python (define reset(state), step(setpoint, env, dt), state() -> VehicleState and name() -> str) and pass the instance to run_truck_pass(..., vehicle=...).
    """
    def __init__(self) -> None:
        ...
    def name(self) -> str:
        ...
    def reset(self, initial: VehicleState) -> None:
        ...
    def state(self) -> VehicleState:
        ...
    def step(self, setpoint: VelocitySetpoint, env: VehicleEnvironment, dt_s: typing.SupportsFloat | typing.SupportsIndex) -> None:
        ...
    def thrust_over_weight(self) -> float:
        ...
class KinematicParams:
    """
    The first simulator's kinematic UAV.
    """
    __hash__: typing.ClassVar[None] = None
    _fields: typing.ClassVar[tuple] = ('tau_xy_s', 'tau_z_s', 'tau_yaw_s', 'max_accel_m_s2', 'limits')
    def __copy__(self) -> KinematicParams:
        ...
    def __deepcopy__(self, memo: typing.Any) -> KinematicParams:
        ...
    def __eq__(self, other: typing.Any) -> typing.Any:
        ...
    def __init__(self, tau_xy_s: float = ..., tau_z_s: float = ..., tau_yaw_s: float = ..., max_accel_m_s2: float = ..., limits: deck._deck.servo.VelocityLimits = ...) -> None:
        """
        Fields by position (declaration order) or keyword; the others keep their documented defaults.
        """
    def __reduce__(self) -> tuple[type, tuple]:
        ...
    def __repr__(self) -> str:
        ...
    def is_valid(self) -> bool:
        """
        True when every field is in range.
        """
    def to_dict(self) -> dict:
        """
        The fields as a dict (nested structs as dicts); `Type(**d)` rebuilds it.
        """
    def why_invalid(self) -> str:
        """
        Empty when valid, else the field and the rule it breaks.
        """
    @property
    def limits(self) -> deck._deck.servo.VelocityLimits:
        """
        servo.VelocityLimits
        """
    @limits.setter
    def limits(self, arg0: deck._deck.servo.VelocityLimits) -> None:
        ...
    @property
    def max_accel_m_s2(self) -> float:
        """
        m/s^2, > 0
        """
    @max_accel_m_s2.setter
    def max_accel_m_s2(self, arg0: typing.SupportsFloat | typing.SupportsIndex) -> None:
        ...
    @property
    def tau_xy_s(self) -> float:
        """
        s, > 0
        """
    @tau_xy_s.setter
    def tau_xy_s(self, arg0: typing.SupportsFloat | typing.SupportsIndex) -> None:
        ...
    @property
    def tau_yaw_s(self) -> float:
        """
        s, > 0
        """
    @tau_yaw_s.setter
    def tau_yaw_s(self, arg0: typing.SupportsFloat | typing.SupportsIndex) -> None:
        ...
    @property
    def tau_z_s(self) -> float:
        """
        s, > 0
        """
    @tau_z_s.setter
    def tau_z_s(self, arg0: typing.SupportsFloat | typing.SupportsIndex) -> None:
        ...
class VelocityControllerParams:
    """
    PX4-like velocity controller (mc_pos_control): gains and limits.
    """
    __hash__: typing.ClassVar[None] = None
    _fields: typing.ClassVar[tuple] = ('limits', 'kp_xy', 'ki_xy', 'kd_xy', 'kp_z', 'ki_z', 'kd_z', 'accel_filter_tau_s', 'max_tilt_rad', 'thrust_min', 'thrust_max', 'max_integrator_m_s2', 'yaw_p')
    def __copy__(self) -> VelocityControllerParams:
        ...
    def __deepcopy__(self, memo: typing.Any) -> VelocityControllerParams:
        ...
    def __eq__(self, other: typing.Any) -> typing.Any:
        ...
    def __init__(self, limits: deck._deck.servo.VelocityLimits = ..., kp_xy: float = ..., ki_xy: float = ..., kd_xy: float = ..., kp_z: float = ..., ki_z: float = ..., kd_z: float = ..., accel_filter_tau_s: float = ..., max_tilt_rad: float = ..., thrust_min: float = ..., thrust_max: float = ..., max_integrator_m_s2: float = ..., yaw_p: float = ...) -> None:
        """
        Fields by position (declaration order) or keyword; the others keep their documented defaults.
        """
    def __reduce__(self) -> tuple[type, tuple]:
        ...
    def __repr__(self) -> str:
        ...
    def is_valid(self) -> bool:
        """
        True when every field is in range.
        """
    def to_dict(self) -> dict:
        """
        The fields as a dict (nested structs as dicts); `Type(**d)` rebuilds it.
        """
    def why_invalid(self) -> str:
        """
        Empty when valid, else the field and the rule it breaks.
        """
    @property
    def accel_filter_tau_s(self) -> float:
        """
        D-term acceleration low-pass, s
        """
    @accel_filter_tau_s.setter
    def accel_filter_tau_s(self, arg0: typing.SupportsFloat | typing.SupportsIndex) -> None:
        ...
    @property
    def kd_xy(self) -> float:
        """
        MPC_XY_VEL_D_ACC
        """
    @kd_xy.setter
    def kd_xy(self, arg0: typing.SupportsFloat | typing.SupportsIndex) -> None:
        ...
    @property
    def kd_z(self) -> float:
        """
        MPC_Z_VEL_D_ACC
        """
    @kd_z.setter
    def kd_z(self, arg0: typing.SupportsFloat | typing.SupportsIndex) -> None:
        ...
    @property
    def ki_xy(self) -> float:
        """
        MPC_XY_VEL_I_ACC
        """
    @ki_xy.setter
    def ki_xy(self, arg0: typing.SupportsFloat | typing.SupportsIndex) -> None:
        ...
    @property
    def ki_z(self) -> float:
        """
        MPC_Z_VEL_I_ACC
        """
    @ki_z.setter
    def ki_z(self, arg0: typing.SupportsFloat | typing.SupportsIndex) -> None:
        ...
    @property
    def kp_xy(self) -> float:
        """
        MPC_XY_VEL_P_ACC
        """
    @kp_xy.setter
    def kp_xy(self, arg0: typing.SupportsFloat | typing.SupportsIndex) -> None:
        ...
    @property
    def kp_z(self) -> float:
        """
        MPC_Z_VEL_P_ACC
        """
    @kp_z.setter
    def kp_z(self, arg0: typing.SupportsFloat | typing.SupportsIndex) -> None:
        ...
    @property
    def limits(self) -> deck._deck.servo.VelocityLimits:
        """
        servo.VelocityLimits (set-point saturation)
        """
    @limits.setter
    def limits(self, arg0: deck._deck.servo.VelocityLimits) -> None:
        ...
    @property
    def max_integrator_m_s2(self) -> float:
        """
        integrator bound, m/s^2
        """
    @max_integrator_m_s2.setter
    def max_integrator_m_s2(self, arg0: typing.SupportsFloat | typing.SupportsIndex) -> None:
        ...
    @property
    def max_tilt_rad(self) -> float:
        """
        MPC_TILTMAX_AIR, rad
        """
    @max_tilt_rad.setter
    def max_tilt_rad(self, arg0: typing.SupportsFloat | typing.SupportsIndex) -> None:
        ...
    @property
    def thrust_max(self) -> float:
        """
        MPC_THR_MAX, fraction
        """
    @thrust_max.setter
    def thrust_max(self, arg0: typing.SupportsFloat | typing.SupportsIndex) -> None:
        ...
    @property
    def thrust_min(self) -> float:
        """
        MPC_THR_MIN, fraction
        """
    @thrust_min.setter
    def thrust_min(self, arg0: typing.SupportsFloat | typing.SupportsIndex) -> None:
        ...
    @property
    def yaw_p(self) -> float:
        """
        MC_YAW_P, 1/s
        """
    @yaw_p.setter
    def yaw_p(self, arg0: typing.SupportsFloat | typing.SupportsIndex) -> None:
        ...
class QuadrotorParams:
    """
    Rigid-body quadrotor (DJI M100-like) with PX4-like inner loops.
    """
    __hash__: typing.ClassVar[None] = None
    _fields: typing.ClassVar[tuple] = ('mass_kg', 'inertia_kg_m2', 'arm_length_m', 'rotor_radius_m', 'thrust_to_weight', 'yaw_moment_per_n', 'motor_tau_s', 'attitude_p', 'max_rate_rad_s', 'rate_tau_s', 'linear_drag', 'quadratic_drag', 'ground_effect', 'rotor_above_body_m', 'max_substep_s', 'control')
    def __copy__(self) -> QuadrotorParams:
        ...
    def __deepcopy__(self, memo: typing.Any) -> QuadrotorParams:
        ...
    def __eq__(self, other: typing.Any) -> typing.Any:
        ...
    def __init__(self, mass_kg: float = ..., inertia_kg_m2: typing.Annotated[list[float], "FixedSize(3)"] = ..., arm_length_m: float = ..., rotor_radius_m: float = ..., thrust_to_weight: float = ..., yaw_moment_per_n: float = ..., motor_tau_s: float = ..., attitude_p: typing.Annotated[list[float], "FixedSize(3)"] = ..., max_rate_rad_s: typing.Annotated[list[float], "FixedSize(3)"] = ..., rate_tau_s: float = ..., linear_drag: typing.Annotated[list[float], "FixedSize(3)"] = ..., quadratic_drag: typing.Annotated[list[float], "FixedSize(3)"] = ..., ground_effect: bool = ..., rotor_above_body_m: float = ..., max_substep_s: float = ..., control: VelocityControllerParams = ...) -> None:
        """
        Fields by position (declaration order) or keyword; the others keep their documented defaults.
        """
    def __reduce__(self) -> tuple[type, tuple]:
        ...
    def __repr__(self) -> str:
        ...
    def is_valid(self) -> bool:
        """
        True when every field is in range.
        """
    def max_angular_accel_rad_s2(self) -> typing.Annotated[list[float], "FixedSize(3)"]:
        ...
    def max_thrust_n(self) -> float:
        ...
    def to_dict(self) -> dict:
        """
        The fields as a dict (nested structs as dicts); `Type(**d)` rebuilds it.
        """
    def why_invalid(self) -> str:
        """
        Empty when valid, else the field and the rule it breaks.
        """
    @property
    def arm_length_m(self) -> float:
        """
        centre to rotor, m
        """
    @arm_length_m.setter
    def arm_length_m(self, arg0: typing.SupportsFloat | typing.SupportsIndex) -> None:
        ...
    @property
    def attitude_p(self) -> typing.Annotated[list[float], "FixedSize(3)"]:
        """
        MC_ROLL_P, MC_PITCH_P, MC_YAW_P, 1/s
        """
    @attitude_p.setter
    def attitude_p(self, arg0: typing.Annotated[collections.abc.Sequence[typing.SupportsFloat | typing.SupportsIndex], "FixedSize(3)"]) -> None:
        ...
    @property
    def control(self) -> VelocityControllerParams:
        """
        VelocityControllerParams
        """
    @control.setter
    def control(self, arg0: VelocityControllerParams) -> None:
        ...
    @property
    def ground_effect(self) -> bool:
        """
        Cheeseman-Bennett ground effect
        """
    @ground_effect.setter
    def ground_effect(self, arg0: bool) -> None:
        ...
    @property
    def inertia_kg_m2(self) -> typing.Annotated[list[float], "FixedSize(3)"]:
        """
        principal moments x, y, z, kg m^2
        """
    @inertia_kg_m2.setter
    def inertia_kg_m2(self, arg0: typing.Annotated[collections.abc.Sequence[typing.SupportsFloat | typing.SupportsIndex], "FixedSize(3)"]) -> None:
        ...
    @property
    def linear_drag(self) -> typing.Annotated[list[float], "FixedSize(3)"]:
        """
        body x, y, z, N/(m/s)
        """
    @linear_drag.setter
    def linear_drag(self, arg0: typing.Annotated[collections.abc.Sequence[typing.SupportsFloat | typing.SupportsIndex], "FixedSize(3)"]) -> None:
        ...
    @property
    def mass_kg(self) -> float:
        """
        kg
        """
    @mass_kg.setter
    def mass_kg(self, arg0: typing.SupportsFloat | typing.SupportsIndex) -> None:
        ...
    @property
    def max_rate_rad_s(self) -> typing.Annotated[list[float], "FixedSize(3)"]:
        """
        body-rate limits, rad/s
        """
    @max_rate_rad_s.setter
    def max_rate_rad_s(self, arg0: typing.Annotated[collections.abc.Sequence[typing.SupportsFloat | typing.SupportsIndex], "FixedSize(3)"]) -> None:
        ...
    @property
    def max_substep_s(self) -> float:
        """
        internal step, s
        """
    @max_substep_s.setter
    def max_substep_s(self, arg0: typing.SupportsFloat | typing.SupportsIndex) -> None:
        ...
    @property
    def motor_tau_s(self) -> float:
        """
        thrust response, s
        """
    @motor_tau_s.setter
    def motor_tau_s(self, arg0: typing.SupportsFloat | typing.SupportsIndex) -> None:
        ...
    @property
    def quadratic_drag(self) -> typing.Annotated[list[float], "FixedSize(3)"]:
        """
        body x, y, z, N/(m/s)^2
        """
    @quadratic_drag.setter
    def quadratic_drag(self, arg0: typing.Annotated[collections.abc.Sequence[typing.SupportsFloat | typing.SupportsIndex], "FixedSize(3)"]) -> None:
        ...
    @property
    def rate_tau_s(self) -> float:
        """
        closed rate loop, s
        """
    @rate_tau_s.setter
    def rate_tau_s(self, arg0: typing.SupportsFloat | typing.SupportsIndex) -> None:
        ...
    @property
    def rotor_above_body_m(self) -> float:
        """
        m
        """
    @rotor_above_body_m.setter
    def rotor_above_body_m(self, arg0: typing.SupportsFloat | typing.SupportsIndex) -> None:
        ...
    @property
    def rotor_radius_m(self) -> float:
        """
        m (ground effect)
        """
    @rotor_radius_m.setter
    def rotor_radius_m(self, arg0: typing.SupportsFloat | typing.SupportsIndex) -> None:
        ...
    @property
    def thrust_to_weight(self) -> float:
        """
        > 1
        """
    @thrust_to_weight.setter
    def thrust_to_weight(self, arg0: typing.SupportsFloat | typing.SupportsIndex) -> None:
        ...
    @property
    def yaw_moment_per_n(self) -> float:
        """
        rotor drag torque per N, m
        """
    @yaw_moment_per_n.setter
    def yaw_moment_per_n(self, arg0: typing.SupportsFloat | typing.SupportsIndex) -> None:
        ...
class AttitudeSetpoint:
    """
    The velocity controller's output.
    """
    @property
    def a_sp_w_m_s2(self) -> typing.Annotated[numpy.typing.NDArray[numpy.float64], "[3, 1]"]:
        """
        acceleration set-point
        """
    @property
    def q_w_body(self) -> numpy.typing.NDArray[numpy.float64]:
        """
        desired attitude (w, x, y, z)
        """
    @property
    def saturated(self) -> bool:
        """
        tilt or thrust limit active
        """
    @property
    def thrust_n(self) -> float:
        """
        collective thrust, N
        """
    @property
    def yaw_rate_ff_rad_s(self) -> float:
        """
        rad/s
        """
class VelocityController:
    """
    The quadrotor's PX4-like velocity controller on its own (to fly another plant, e.g. RotorPy, with the same code).
    """
    def __init__(self, params: VelocityControllerParams, mass_kg: typing.SupportsFloat | typing.SupportsIndex, max_thrust_n: typing.SupportsFloat | typing.SupportsIndex) -> None:
        ...
    def reset(self, state: VehicleState) -> None:
        ...
    def update(self, setpoint: VelocitySetpoint, state: VehicleState, dt_s: typing.SupportsFloat | typing.SupportsIndex) -> AttitudeSetpoint:
        ...
class KinematicVehicle(VehicleModel):
    """
    The kinematic UAV model.
    """
    def __init__(self, params: KinematicParams) -> None:
        ...
class QuadrotorVehicle(VehicleModel):
    """
    The rigid-body quadrotor.
    """
    def __init__(self, params: QuadrotorParams) -> None:
        ...
    def drag_force(self, v_air_w_m_s: typing.Annotated[numpy.typing.ArrayLike, numpy.float64, "[3, 1]"]) -> typing.Annotated[numpy.typing.NDArray[numpy.float64], "[3, 1]"]:
        ...
    def ground_effect_factor(self, height_above_surface_m: typing.SupportsFloat | typing.SupportsIndex) -> float:
        ...
    def last_setpoint(self) -> AttitudeSetpoint:
        ...
class VehicleKind:
    """
    Which UAV model a run uses.
    
    Members:
    
      QUADROTOR : rigid body, PX4-like inner loops (default)
    
      KINEMATIC : the first simulator's first-order model
    """
    KINEMATIC: typing.ClassVar[VehicleKind]
    QUADROTOR: typing.ClassVar[VehicleKind]
    __members__: typing.ClassVar[dict[str, VehicleKind]]
    @typing.overload
    def __eq__(self, other: VehicleKind) -> bool:
        ...
    @typing.overload
    def __eq__(self, other: typing.Any) -> bool:
        ...
    def __getstate__(self) -> int:
        ...
    def __hash__(self) -> int:
        ...
    def __index__(self) -> int:
        ...
    def __init__(self, value: typing.SupportsInt | typing.SupportsIndex) -> None:
        ...
    def __int__(self) -> int:
        ...
    @typing.overload
    def __ne__(self, other: VehicleKind) -> bool:
        ...
    @typing.overload
    def __ne__(self, other: typing.Any) -> bool:
        ...
    def __repr__(self) -> str:
        ...
    def __setstate__(self, state: typing.SupportsInt | typing.SupportsIndex) -> None:
        ...
    def __str__(self) -> str:
        ...
    @property
    def name(self) -> str:
        ...
    @property
    def value(self) -> int:
        ...
class Turbulence:
    """
    Dryden turbulence level (MIL-F-8785C W20).
    
    Members:
    
      OFF
    
      LIGHT : W20 = 15 kt
    
      MODERATE : W20 = 30 kt
    
      SEVERE : W20 = 45 kt
    """
    LIGHT: typing.ClassVar[Turbulence]
    MODERATE: typing.ClassVar[Turbulence]
    OFF: typing.ClassVar[Turbulence]
    SEVERE: typing.ClassVar[Turbulence]
    __members__: typing.ClassVar[dict[str, Turbulence]]
    @typing.overload
    def __eq__(self, other: Turbulence) -> bool:
        ...
    @typing.overload
    def __eq__(self, other: typing.Any) -> bool:
        ...
    def __getstate__(self) -> int:
        ...
    def __hash__(self) -> int:
        ...
    def __index__(self) -> int:
        ...
    def __init__(self, value: typing.SupportsInt | typing.SupportsIndex) -> None:
        ...
    def __int__(self) -> int:
        ...
    @typing.overload
    def __ne__(self, other: Turbulence) -> bool:
        ...
    @typing.overload
    def __ne__(self, other: typing.Any) -> bool:
        ...
    def __repr__(self) -> str:
        ...
    def __setstate__(self, state: typing.SupportsInt | typing.SupportsIndex) -> None:
        ...
    def __str__(self) -> str:
        ...
    @property
    def name(self) -> str:
        ...
    @property
    def value(self) -> int:
        ...
class GimbalAxes:
    """
    Which camera axes the gimbal stabilises.
    
    Members:
    
      PITCH : pitch only (default)
    
      PITCH_ROLL : 2-axis
    
      THREE_AXIS : 3-axis
    """
    PITCH: typing.ClassVar[GimbalAxes]
    PITCH_ROLL: typing.ClassVar[GimbalAxes]
    THREE_AXIS: typing.ClassVar[GimbalAxes]
    __members__: typing.ClassVar[dict[str, GimbalAxes]]
    @typing.overload
    def __eq__(self, other: GimbalAxes) -> bool:
        ...
    @typing.overload
    def __eq__(self, other: typing.Any) -> bool:
        ...
    def __getstate__(self) -> int:
        ...
    def __hash__(self) -> int:
        ...
    def __index__(self) -> int:
        ...
    def __init__(self, value: typing.SupportsInt | typing.SupportsIndex) -> None:
        ...
    def __int__(self) -> int:
        ...
    @typing.overload
    def __ne__(self, other: GimbalAxes) -> bool:
        ...
    @typing.overload
    def __ne__(self, other: typing.Any) -> bool:
        ...
    def __repr__(self) -> str:
        ...
    def __setstate__(self, state: typing.SupportsInt | typing.SupportsIndex) -> None:
        ...
    def __str__(self) -> str:
        ...
    @property
    def name(self) -> str:
        ...
    @property
    def value(self) -> int:
        ...
class TruckEventKind:
    """
    A driver event.
    
    Members:
    
      BRAKE
    
      ACCELERATE
    
      LANE_CHANGE
    """
    ACCELERATE: typing.ClassVar[TruckEventKind]
    BRAKE: typing.ClassVar[TruckEventKind]
    LANE_CHANGE: typing.ClassVar[TruckEventKind]
    __members__: typing.ClassVar[dict[str, TruckEventKind]]
    @typing.overload
    def __eq__(self, other: TruckEventKind) -> bool:
        ...
    @typing.overload
    def __eq__(self, other: typing.Any) -> bool:
        ...
    def __getstate__(self) -> int:
        ...
    def __hash__(self) -> int:
        ...
    def __index__(self) -> int:
        ...
    def __init__(self, value: typing.SupportsInt | typing.SupportsIndex) -> None:
        ...
    def __int__(self) -> int:
        ...
    @typing.overload
    def __ne__(self, other: TruckEventKind) -> bool:
        ...
    @typing.overload
    def __ne__(self, other: typing.Any) -> bool:
        ...
    def __repr__(self) -> str:
        ...
    def __setstate__(self, state: typing.SupportsInt | typing.SupportsIndex) -> None:
        ...
    def __str__(self) -> str:
        ...
    @property
    def name(self) -> str:
        ...
    @property
    def value(self) -> int:
        ...
class WindParams:
    """
    Mean wind, Dryden turbulence and discrete gusts.
    """
    __hash__: typing.ClassVar[None] = None
    _fields: typing.ClassVar[tuple] = ('mean_m_s', 'speed_spread', 'direction_deg', 'direction_spread_deg', 'turbulence', 'min_altitude_m', 'min_airspeed_m_s', 'gusts', 'gust_rate_per_s', 'gust_max_m_s', 'gust_min_length_s', 'gust_max_length_s')
    def __copy__(self) -> WindParams:
        ...
    def __deepcopy__(self, memo: typing.Any) -> WindParams:
        ...
    def __eq__(self, other: typing.Any) -> typing.Any:
        ...
    def __init__(self, mean_m_s: float = ..., speed_spread: float = ..., direction_deg: float = ..., direction_spread_deg: float = ..., turbulence: Turbulence = ..., min_altitude_m: float = ..., min_airspeed_m_s: float = ..., gusts: bool = ..., gust_rate_per_s: float = ..., gust_max_m_s: float = ..., gust_min_length_s: float = ..., gust_max_length_s: float = ...) -> None:
        """
        Fields by position (declaration order) or keyword; the others keep their documented defaults.
        """
    def __reduce__(self) -> tuple[type, tuple]:
        ...
    def __repr__(self) -> str:
        ...
    def is_valid(self) -> bool:
        """
        True when every field is in range.
        """
    def to_dict(self) -> dict:
        """
        The fields as a dict (nested structs as dicts); `Type(**d)` rebuilds it.
        """
    def why_invalid(self) -> str:
        """
        Empty when valid, else the field and the rule it breaks.
        """
    @property
    def direction_deg(self) -> float:
        """
        direction it blows from (0: from +x), deg
        """
    @direction_deg.setter
    def direction_deg(self, arg0: typing.SupportsFloat | typing.SupportsIndex) -> None:
        ...
    @property
    def direction_spread_deg(self) -> float:
        """
        +- deg, [0, 180]
        """
    @direction_spread_deg.setter
    def direction_spread_deg(self, arg0: typing.SupportsFloat | typing.SupportsIndex) -> None:
        ...
    @property
    def gust_max_length_s(self) -> float:
        """
        s
        """
    @gust_max_length_s.setter
    def gust_max_length_s(self, arg0: typing.SupportsFloat | typing.SupportsIndex) -> None:
        ...
    @property
    def gust_max_m_s(self) -> float:
        """
        amplitude up to, m/s
        """
    @gust_max_m_s.setter
    def gust_max_m_s(self, arg0: typing.SupportsFloat | typing.SupportsIndex) -> None:
        ...
    @property
    def gust_min_length_s(self) -> float:
        """
        s
        """
    @gust_min_length_s.setter
    def gust_min_length_s(self, arg0: typing.SupportsFloat | typing.SupportsIndex) -> None:
        ...
    @property
    def gust_rate_per_s(self) -> float:
        """
        mean gusts per second
        """
    @gust_rate_per_s.setter
    def gust_rate_per_s(self, arg0: typing.SupportsFloat | typing.SupportsIndex) -> None:
        ...
    @property
    def gusts(self) -> bool:
        """
        discrete 1-cosine gusts
        """
    @gusts.setter
    def gusts(self, arg0: bool) -> None:
        ...
    @property
    def mean_m_s(self) -> float:
        """
        mean speed, m/s, [0, 20]
        """
    @mean_m_s.setter
    def mean_m_s(self, arg0: typing.SupportsFloat | typing.SupportsIndex) -> None:
        ...
    @property
    def min_airspeed_m_s(self) -> float:
        """
        airspeed floor, m/s
        """
    @min_airspeed_m_s.setter
    def min_airspeed_m_s(self, arg0: typing.SupportsFloat | typing.SupportsIndex) -> None:
        ...
    @property
    def min_altitude_m(self) -> float:
        """
        height floor of the formulas, m
        """
    @min_altitude_m.setter
    def min_altitude_m(self, arg0: typing.SupportsFloat | typing.SupportsIndex) -> None:
        ...
    @property
    def speed_spread(self) -> float:
        """
        per-run speed spread, fraction, [0, 1]
        """
    @speed_spread.setter
    def speed_spread(self, arg0: typing.SupportsFloat | typing.SupportsIndex) -> None:
        ...
    @property
    def turbulence(self) -> Turbulence:
        """
        Turbulence
        """
    @turbulence.setter
    def turbulence(self, arg0: Turbulence) -> None:
        ...
class TruckEventParams:
    """
    Braking, accelerating and lane-change events.
    """
    __hash__: typing.ClassVar[None] = None
    _fields: typing.ClassVar[tuple] = ('enabled', 'events_per_run', 'window_start_s', 'window_end_s', 'brake_probability', 'accelerate_probability', 'min_accel_m_s2', 'max_accel_m_s2', 'speed_change_min', 'speed_change_max', 'hold_min_s', 'hold_max_s', 'lane_change_m', 'lane_change_min_s', 'lane_change_max_s')
    def __copy__(self) -> TruckEventParams:
        ...
    def __deepcopy__(self, memo: typing.Any) -> TruckEventParams:
        ...
    def __eq__(self, other: typing.Any) -> typing.Any:
        ...
    def __init__(self, enabled: bool = ..., events_per_run: int = ..., window_start_s: float = ..., window_end_s: float = ..., brake_probability: float = ..., accelerate_probability: float = ..., min_accel_m_s2: float = ..., max_accel_m_s2: float = ..., speed_change_min: float = ..., speed_change_max: float = ..., hold_min_s: float = ..., hold_max_s: float = ..., lane_change_m: float = ..., lane_change_min_s: float = ..., lane_change_max_s: float = ...) -> None:
        """
        Fields by position (declaration order) or keyword; the others keep their documented defaults.
        """
    def __reduce__(self) -> tuple[type, tuple]:
        ...
    def __repr__(self) -> str:
        ...
    def is_valid(self) -> bool:
        """
        True when every field is in range.
        """
    def to_dict(self) -> dict:
        """
        The fields as a dict (nested structs as dicts); `Type(**d)` rebuilds it.
        """
    def why_invalid(self) -> str:
        """
        Empty when valid, else the field and the rule it breaks.
        """
    @property
    def accelerate_probability(self) -> float:
        """
        else lane change
        """
    @accelerate_probability.setter
    def accelerate_probability(self, arg0: typing.SupportsFloat | typing.SupportsIndex) -> None:
        ...
    @property
    def brake_probability(self) -> float:
        ...
    @brake_probability.setter
    def brake_probability(self, arg0: typing.SupportsFloat | typing.SupportsIndex) -> None:
        ...
    @property
    def enabled(self) -> bool:
        """
        off by default
        """
    @enabled.setter
    def enabled(self, arg0: bool) -> None:
        ...
    @property
    def events_per_run(self) -> int:
        """
        [1, 10]
        """
    @events_per_run.setter
    def events_per_run(self, arg0: typing.SupportsInt | typing.SupportsIndex) -> None:
        ...
    @property
    def hold_max_s(self) -> float:
        """
        s
        """
    @hold_max_s.setter
    def hold_max_s(self, arg0: typing.SupportsFloat | typing.SupportsIndex) -> None:
        ...
    @property
    def hold_min_s(self) -> float:
        """
        s
        """
    @hold_min_s.setter
    def hold_min_s(self, arg0: typing.SupportsFloat | typing.SupportsIndex) -> None:
        ...
    @property
    def lane_change_m(self) -> float:
        """
        lateral shift, m
        """
    @lane_change_m.setter
    def lane_change_m(self, arg0: typing.SupportsFloat | typing.SupportsIndex) -> None:
        ...
    @property
    def lane_change_max_s(self) -> float:
        """
        s
        """
    @lane_change_max_s.setter
    def lane_change_max_s(self, arg0: typing.SupportsFloat | typing.SupportsIndex) -> None:
        ...
    @property
    def lane_change_min_s(self) -> float:
        """
        s
        """
    @lane_change_min_s.setter
    def lane_change_min_s(self, arg0: typing.SupportsFloat | typing.SupportsIndex) -> None:
        ...
    @property
    def max_accel_m_s2(self) -> float:
        """
        m/s^2, <= 3
        """
    @max_accel_m_s2.setter
    def max_accel_m_s2(self, arg0: typing.SupportsFloat | typing.SupportsIndex) -> None:
        ...
    @property
    def min_accel_m_s2(self) -> float:
        """
        m/s^2
        """
    @min_accel_m_s2.setter
    def min_accel_m_s2(self, arg0: typing.SupportsFloat | typing.SupportsIndex) -> None:
        ...
    @property
    def speed_change_max(self) -> float:
        """
        fraction, <= 0.7
        """
    @speed_change_max.setter
    def speed_change_max(self, arg0: typing.SupportsFloat | typing.SupportsIndex) -> None:
        ...
    @property
    def speed_change_min(self) -> float:
        """
        fraction of the nominal speed
        """
    @speed_change_min.setter
    def speed_change_min(self, arg0: typing.SupportsFloat | typing.SupportsIndex) -> None:
        ...
    @property
    def window_end_s(self) -> float:
        """
        ... to, s
        """
    @window_end_s.setter
    def window_end_s(self, arg0: typing.SupportsFloat | typing.SupportsIndex) -> None:
        ...
    @property
    def window_start_s(self) -> float:
        """
        start times from, s
        """
    @window_start_s.setter
    def window_start_s(self, arg0: typing.SupportsFloat | typing.SupportsIndex) -> None:
        ...
class TruckEvent:
    """
    One drawn truck event.
    """
    __hash__: typing.ClassVar[None] = None
    _fields: typing.ClassVar[tuple] = ('kind', 't_start_s', 'accel_m_s2', 'speed_change_m_s', 'hold_s', 'lateral_m', 'duration_s')
    def __copy__(self) -> TruckEvent:
        ...
    def __deepcopy__(self, memo: typing.Any) -> TruckEvent:
        ...
    def __eq__(self, other: typing.Any) -> typing.Any:
        ...
    def __init__(self, kind: TruckEventKind = ..., t_start_s: float = ..., accel_m_s2: float = ..., speed_change_m_s: float = ..., hold_s: float = ..., lateral_m: float = ..., duration_s: float = ...) -> None:
        """
        Fields by position (declaration order) or keyword; the others keep their documented defaults.
        """
    def __reduce__(self) -> tuple[type, tuple]:
        ...
    def __repr__(self) -> str:
        ...
    def to_dict(self) -> dict:
        """
        The fields as a dict (nested structs as dicts); `Type(**d)` rebuilds it.
        """
    @property
    def accel_m_s2(self) -> float:
        """
        speed events, m/s^2
        """
    @accel_m_s2.setter
    def accel_m_s2(self, arg0: typing.SupportsFloat | typing.SupportsIndex) -> None:
        ...
    @property
    def duration_s(self) -> float:
        """
        lane change, s
        """
    @duration_s.setter
    def duration_s(self, arg0: typing.SupportsFloat | typing.SupportsIndex) -> None:
        ...
    @property
    def hold_s(self) -> float:
        """
        s
        """
    @hold_s.setter
    def hold_s(self, arg0: typing.SupportsFloat | typing.SupportsIndex) -> None:
        ...
    @property
    def kind(self) -> TruckEventKind:
        """
        TruckEventKind
        """
    @kind.setter
    def kind(self, arg0: TruckEventKind) -> None:
        ...
    @property
    def lateral_m(self) -> float:
        """
        lane change, signed, m
        """
    @lateral_m.setter
    def lateral_m(self, arg0: typing.SupportsFloat | typing.SupportsIndex) -> None:
        ...
    @property
    def speed_change_m_s(self) -> float:
        """
        signed, m/s
        """
    @speed_change_m_s.setter
    def speed_change_m_s(self, arg0: typing.SupportsFloat | typing.SupportsIndex) -> None:
        ...
    @property
    def t_start_s(self) -> float:
        """
        s
        """
    @t_start_s.setter
    def t_start_s(self, arg0: typing.SupportsFloat | typing.SupportsIndex) -> None:
        ...
class RoadParams:
    """
    The road: straight or a constant-curvature arc.
    """
    __hash__: typing.ClassVar[None] = None
    _fields: typing.ClassVar[tuple] = ('width_m', 'curvature_1_m')
    def __copy__(self) -> RoadParams:
        ...
    def __deepcopy__(self, memo: typing.Any) -> RoadParams:
        ...
    def __eq__(self, other: typing.Any) -> typing.Any:
        ...
    def __init__(self, width_m: float = ..., curvature_1_m: float = ...) -> None:
        """
        Fields by position (declaration order) or keyword; the others keep their documented defaults.
        """
    def __reduce__(self) -> tuple[type, tuple]:
        ...
    def __repr__(self) -> str:
        ...
    def is_valid(self) -> bool:
        """
        True when every field is in range.
        """
    def to_dict(self) -> dict:
        """
        The fields as a dict (nested structs as dicts); `Type(**d)` rebuilds it.
        """
    def why_invalid(self) -> str:
        """
        Empty when valid, else the field and the rule it breaks.
        """
    @property
    def curvature_1_m(self) -> float:
        """
        centreline curvature, 1/m, |k| <= 0.02 (positive turns right)
        """
    @curvature_1_m.setter
    def curvature_1_m(self, arg0: typing.SupportsFloat | typing.SupportsIndex) -> None:
        ...
    @property
    def width_m(self) -> float:
        """
        asphalt width, m, > 0
        """
    @width_m.setter
    def width_m(self, arg0: typing.SupportsFloat | typing.SupportsIndex) -> None:
        ...
class TruckParams:
    """
    The truck carrying the deck on its rear.
    """
    __hash__: typing.ClassVar[None] = None
    _fields: typing.ClassVar[tuple] = ('speed_kmh', 'speed_bias', 'speed_variation', 'speed_variation_tau_s', 'length_m', 'width_m', 'height_m', 'deck_from_front_m', 'lateral_offset_max_m', 'lead_time_s', 'lead_time_jitter_s', 'events')
    def __copy__(self) -> TruckParams:
        ...
    def __deepcopy__(self, memo: typing.Any) -> TruckParams:
        ...
    def __eq__(self, other: typing.Any) -> typing.Any:
        ...
    def __init__(self, speed_kmh: float = ..., speed_bias: float = ..., speed_variation: float = ..., speed_variation_tau_s: float = ..., length_m: float = ..., width_m: float = ..., height_m: float = ..., deck_from_front_m: float = ..., lateral_offset_max_m: float = ..., lead_time_s: float = ..., lead_time_jitter_s: float = ..., events: TruckEventParams = ...) -> None:
        """
        Fields by position (declaration order) or keyword; the others keep their documented defaults.
        """
    def __reduce__(self) -> tuple[type, tuple]:
        ...
    def __repr__(self) -> str:
        ...
    def is_valid(self) -> bool:
        """
        True when every field is in range.
        """
    def to_dict(self) -> dict:
        """
        The fields as a dict (nested structs as dicts); `Type(**d)` rebuilds it.
        """
    def why_invalid(self) -> str:
        """
        Empty when valid, else the field and the rule it breaks.
        """
    @property
    def deck_from_front_m(self) -> float:
        """
        deck centre behind the front of the body, m, (0, length_m)
        """
    @deck_from_front_m.setter
    def deck_from_front_m(self, arg0: typing.SupportsFloat | typing.SupportsIndex) -> None:
        ...
    @property
    def events(self) -> TruckEventParams:
        """
        TruckEventParams (off by default)
        """
    @events.setter
    def events(self, arg0: TruckEventParams) -> None:
        ...
    @property
    def height_m(self) -> float:
        """
        deck height above the ground, m
        """
    @height_m.setter
    def height_m(self, arg0: typing.SupportsFloat | typing.SupportsIndex) -> None:
        ...
    @property
    def lateral_offset_max_m(self) -> float:
        """
        lane offset, +-, m, >= 0
        """
    @lateral_offset_max_m.setter
    def lateral_offset_max_m(self, arg0: typing.SupportsFloat | typing.SupportsIndex) -> None:
        ...
    @property
    def lead_time_jitter_s(self) -> float:
        """
        +- this, s, [0, lead_time_s)
        """
    @lead_time_jitter_s.setter
    def lead_time_jitter_s(self, arg0: typing.SupportsFloat | typing.SupportsIndex) -> None:
        ...
    @property
    def lead_time_s(self) -> float:
        """
        front passes under the hover point after this, s, > 0
        """
    @lead_time_s.setter
    def lead_time_s(self, arg0: typing.SupportsFloat | typing.SupportsIndex) -> None:
        ...
    @property
    def length_m(self) -> float:
        """
        body length, m
        """
    @length_m.setter
    def length_m(self, arg0: typing.SupportsFloat | typing.SupportsIndex) -> None:
        ...
    @property
    def speed_bias(self) -> float:
        """
        per-run mean offset, +- fraction, [0, 0.5)
        """
    @speed_bias.setter
    def speed_bias(self, arg0: typing.SupportsFloat | typing.SupportsIndex) -> None:
        ...
    @property
    def speed_kmh(self) -> float:
        """
        nominal speed, known to the UAV, km/h, (0, 100]
        """
    @speed_kmh.setter
    def speed_kmh(self, arg0: typing.SupportsFloat | typing.SupportsIndex) -> None:
        ...
    @property
    def speed_variation(self) -> float:
        """
        Ornstein-Uhlenbeck std-dev, fraction, [0, 0.5)
        """
    @speed_variation.setter
    def speed_variation(self, arg0: typing.SupportsFloat | typing.SupportsIndex) -> None:
        ...
    @property
    def speed_variation_tau_s(self) -> float:
        """
        correlation time, s, > 0
        """
    @speed_variation_tau_s.setter
    def speed_variation_tau_s(self, arg0: typing.SupportsFloat | typing.SupportsIndex) -> None:
        ...
    @property
    def width_m(self) -> float:
        """
        body width, m
        """
    @width_m.setter
    def width_m(self, arg0: typing.SupportsFloat | typing.SupportsIndex) -> None:
        ...
class UavParams:
    """
    The UAV: start, limits, legs, odometry, landing gear, and the kinematic model's response.
    """
    __hash__: typing.ClassVar[None] = None
    _fields: typing.ClassVar[tuple] = ('tau_xy_s', 'tau_z_s', 'tau_yaw_s', 'max_accel_m_s2', 'command_latency_s', 'command_latency_jitter_s', 'limits', 'hover_altitude_m', 'hover_altitude_jitter_m', 'hover_lateral_max_m', 'yaw_offset_max_rad', 'legs_below_body_m', 'odom_pos_noise_m', 'odom_pos_walk_m_sqrt_s', 'odom_yaw_noise_rad', 'odom_yaw_bias_max_rad', 'odom_attitude_noise_rad', 'odom_gyro_noise_rad_s', 'gear_max_vertical_m_s', 'gear_check')
    def __copy__(self) -> UavParams:
        ...
    def __deepcopy__(self, memo: typing.Any) -> UavParams:
        ...
    def __eq__(self, other: typing.Any) -> typing.Any:
        ...
    def __init__(self, tau_xy_s: float = ..., tau_z_s: float = ..., tau_yaw_s: float = ..., max_accel_m_s2: float = ..., command_latency_s: float = ..., command_latency_jitter_s: float = ..., limits: deck._deck.servo.VelocityLimits = ..., hover_altitude_m: float = ..., hover_altitude_jitter_m: float = ..., hover_lateral_max_m: float = ..., yaw_offset_max_rad: float = ..., legs_below_body_m: float = ..., odom_pos_noise_m: float = ..., odom_pos_walk_m_sqrt_s: float = ..., odom_yaw_noise_rad: float = ..., odom_yaw_bias_max_rad: float = ..., odom_attitude_noise_rad: float = ..., odom_gyro_noise_rad_s: float = ..., gear_max_vertical_m_s: float = ..., gear_check: bool = ...) -> None:
        """
        Fields by position (declaration order) or keyword; the others keep their documented defaults.
        """
    def __reduce__(self) -> tuple[type, tuple]:
        ...
    def __repr__(self) -> str:
        ...
    def is_valid(self) -> bool:
        """
        True when every field is in range.
        """
    def to_dict(self) -> dict:
        """
        The fields as a dict (nested structs as dicts); `Type(**d)` rebuilds it.
        """
    def why_invalid(self) -> str:
        """
        Empty when valid, else the field and the rule it breaks.
        """
    @property
    def command_latency_jitter_s(self) -> float:
        """
        + uniform [0, this), s
        """
    @command_latency_jitter_s.setter
    def command_latency_jitter_s(self, arg0: typing.SupportsFloat | typing.SupportsIndex) -> None:
        ...
    @property
    def command_latency_s(self) -> float:
        """
        command to actuation, s, >= 0
        """
    @command_latency_s.setter
    def command_latency_s(self, arg0: typing.SupportsFloat | typing.SupportsIndex) -> None:
        ...
    @property
    def gear_check(self) -> bool:
        """
        score hard contacts
        """
    @gear_check.setter
    def gear_check(self, arg0: bool) -> None:
        ...
    @property
    def gear_max_vertical_m_s(self) -> float:
        """
        faster deck contact is 'hard', m/s
        """
    @gear_max_vertical_m_s.setter
    def gear_max_vertical_m_s(self, arg0: typing.SupportsFloat | typing.SupportsIndex) -> None:
        ...
    @property
    def hover_altitude_jitter_m(self) -> float:
        """
        uniform +-, m
        """
    @hover_altitude_jitter_m.setter
    def hover_altitude_jitter_m(self, arg0: typing.SupportsFloat | typing.SupportsIndex) -> None:
        ...
    @property
    def hover_altitude_m(self) -> float:
        """
        above ground, m
        """
    @hover_altitude_m.setter
    def hover_altitude_m(self, arg0: typing.SupportsFloat | typing.SupportsIndex) -> None:
        ...
    @property
    def hover_lateral_max_m(self) -> float:
        """
        off the road centre, +-, m
        """
    @hover_lateral_max_m.setter
    def hover_lateral_max_m(self, arg0: typing.SupportsFloat | typing.SupportsIndex) -> None:
        ...
    @property
    def legs_below_body_m(self) -> float:
        """
        legs below the body origin, m
        """
    @legs_below_body_m.setter
    def legs_below_body_m(self, arg0: typing.SupportsFloat | typing.SupportsIndex) -> None:
        ...
    @property
    def limits(self) -> deck._deck.servo.VelocityLimits:
        """
        servo.VelocityLimits of the flight controller
        """
    @limits.setter
    def limits(self, arg0: deck._deck.servo.VelocityLimits) -> None:
        ...
    @property
    def max_accel_m_s2(self) -> float:
        """
        horizontal acceleration limit, m/s^2
        """
    @max_accel_m_s2.setter
    def max_accel_m_s2(self, arg0: typing.SupportsFloat | typing.SupportsIndex) -> None:
        ...
    @property
    def odom_attitude_noise_rad(self) -> float:
        """
        IMU roll/pitch, rad
        """
    @odom_attitude_noise_rad.setter
    def odom_attitude_noise_rad(self, arg0: typing.SupportsFloat | typing.SupportsIndex) -> None:
        ...
    @property
    def odom_gyro_noise_rad_s(self) -> float:
        """
        gyro noise, rad/s
        """
    @odom_gyro_noise_rad_s.setter
    def odom_gyro_noise_rad_s(self, arg0: typing.SupportsFloat | typing.SupportsIndex) -> None:
        ...
    @property
    def odom_pos_noise_m(self) -> float:
        """
        white position noise, m
        """
    @odom_pos_noise_m.setter
    def odom_pos_noise_m(self, arg0: typing.SupportsFloat | typing.SupportsIndex) -> None:
        ...
    @property
    def odom_pos_walk_m_sqrt_s(self) -> float:
        """
        position bias random walk, m/sqrt(s)
        """
    @odom_pos_walk_m_sqrt_s.setter
    def odom_pos_walk_m_sqrt_s(self, arg0: typing.SupportsFloat | typing.SupportsIndex) -> None:
        ...
    @property
    def odom_yaw_bias_max_rad(self) -> float:
        """
        constant yaw bias, +-, rad
        """
    @odom_yaw_bias_max_rad.setter
    def odom_yaw_bias_max_rad(self, arg0: typing.SupportsFloat | typing.SupportsIndex) -> None:
        ...
    @property
    def odom_yaw_noise_rad(self) -> float:
        """
        white yaw noise, rad
        """
    @odom_yaw_noise_rad.setter
    def odom_yaw_noise_rad(self, arg0: typing.SupportsFloat | typing.SupportsIndex) -> None:
        ...
    @property
    def tau_xy_s(self) -> float:
        """
        horizontal velocity response, s, > 0
        """
    @tau_xy_s.setter
    def tau_xy_s(self, arg0: typing.SupportsFloat | typing.SupportsIndex) -> None:
        ...
    @property
    def tau_yaw_s(self) -> float:
        """
        yaw rate, s, > 0
        """
    @tau_yaw_s.setter
    def tau_yaw_s(self, arg0: typing.SupportsFloat | typing.SupportsIndex) -> None:
        ...
    @property
    def tau_z_s(self) -> float:
        """
        vertical, s, > 0
        """
    @tau_z_s.setter
    def tau_z_s(self, arg0: typing.SupportsFloat | typing.SupportsIndex) -> None:
        ...
    @property
    def yaw_offset_max_rad(self) -> float:
        """
        initial yaw offset, +-, rad
        """
    @yaw_offset_max_rad.setter
    def yaw_offset_max_rad(self, arg0: typing.SupportsFloat | typing.SupportsIndex) -> None:
        ...
class GimbalSimParams:
    """
    Stabilised gimbal (pitch-only by default).
    """
    __hash__: typing.ClassVar[None] = None
    _fields: typing.ClassVar[tuple] = ('max_rate_rad_s', 'hover_pitch_rad', 'encoder_noise_rad', 't_body_cam_m', 'axes', 'lag_s', 'stabilisation_lag_s', 'heading_follow_s')
    def __copy__(self) -> GimbalSimParams:
        ...
    def __deepcopy__(self, memo: typing.Any) -> GimbalSimParams:
        ...
    def __eq__(self, other: typing.Any) -> typing.Any:
        ...
    def __init__(self, max_rate_rad_s: float = ..., hover_pitch_rad: float = ..., encoder_noise_rad: float = ..., t_body_cam_m: typing.Annotated[list[float], "FixedSize(3)"] = ..., axes: GimbalAxes = ..., lag_s: float = ..., stabilisation_lag_s: float = ..., heading_follow_s: float = ...) -> None:
        """
        Fields by position (declaration order) or keyword; the others keep their documented defaults.
        """
    def __reduce__(self) -> tuple[type, tuple]:
        ...
    def __repr__(self) -> str:
        ...
    def is_valid(self) -> bool:
        """
        True when every field is in range.
        """
    def to_dict(self) -> dict:
        """
        The fields as a dict (nested structs as dicts); `Type(**d)` rebuilds it.
        """
    def why_invalid(self) -> str:
        """
        Empty when valid, else the field and the rule it breaks.
        """
    @property
    def axes(self) -> GimbalAxes:
        """
        GimbalAxes
        """
    @axes.setter
    def axes(self, arg0: GimbalAxes) -> None:
        ...
    @property
    def encoder_noise_rad(self) -> float:
        """
        reported angle noise, rad
        """
    @encoder_noise_rad.setter
    def encoder_noise_rad(self, arg0: typing.SupportsFloat | typing.SupportsIndex) -> None:
        ...
    @property
    def heading_follow_s(self) -> float:
        """
        3-axis heading follow, s
        """
    @heading_follow_s.setter
    def heading_follow_s(self, arg0: typing.SupportsFloat | typing.SupportsIndex) -> None:
        ...
    @property
    def hover_pitch_rad(self) -> float:
        """
        pitch while hovering, rad
        """
    @hover_pitch_rad.setter
    def hover_pitch_rad(self, arg0: typing.SupportsFloat | typing.SupportsIndex) -> None:
        ...
    @property
    def lag_s(self) -> float:
        """
        set-point response lag, s (0: pure slew)
        """
    @lag_s.setter
    def lag_s(self, arg0: typing.SupportsFloat | typing.SupportsIndex) -> None:
        ...
    @property
    def max_rate_rad_s(self) -> float:
        """
        pitch slew-rate limit, rad/s, > 0
        """
    @max_rate_rad_s.setter
    def max_rate_rad_s(self, arg0: typing.SupportsFloat | typing.SupportsIndex) -> None:
        ...
    @property
    def stabilisation_lag_s(self) -> float:
        """
        s (0: perfect)
        """
    @stabilisation_lag_s.setter
    def stabilisation_lag_s(self, arg0: typing.SupportsFloat | typing.SupportsIndex) -> None:
        ...
    @property
    def t_body_cam_m(self) -> typing.Annotated[list[float], "FixedSize(3)"]:
        """
        camera centre in the body frame, m
        """
    @t_body_cam_m.setter
    def t_body_cam_m(self, arg0: typing.Annotated[collections.abc.Sequence[typing.SupportsFloat | typing.SupportsIndex], "FixedSize(3)"]) -> None:
        ...
class LaserSimParams:
    """
    Three point lasers (nadir and +-side angle).
    """
    __hash__: typing.ClassVar[None] = None
    _fields: typing.ClassVar[tuple] = ('rate_hz', 'side_angle_rad', 'noise_m', 'dropout_probability', 'max_range_m')
    def __copy__(self) -> LaserSimParams:
        ...
    def __deepcopy__(self, memo: typing.Any) -> LaserSimParams:
        ...
    def __eq__(self, other: typing.Any) -> typing.Any:
        ...
    def __init__(self, rate_hz: float = ..., side_angle_rad: float = ..., noise_m: float = ..., dropout_probability: float = ..., max_range_m: float = ...) -> None:
        """
        Fields by position (declaration order) or keyword; the others keep their documented defaults.
        """
    def __reduce__(self) -> tuple[type, tuple]:
        ...
    def __repr__(self) -> str:
        ...
    def is_valid(self) -> bool:
        """
        True when every field is in range.
        """
    def to_dict(self) -> dict:
        """
        The fields as a dict (nested structs as dicts); `Type(**d)` rebuilds it.
        """
    def why_invalid(self) -> str:
        """
        Empty when valid, else the field and the rule it breaks.
        """
    @property
    def dropout_probability(self) -> float:
        """
        [0, 1)
        """
    @dropout_probability.setter
    def dropout_probability(self, arg0: typing.SupportsFloat | typing.SupportsIndex) -> None:
        ...
    @property
    def max_range_m(self) -> float:
        """
        no return beyond, m
        """
    @max_range_m.setter
    def max_range_m(self, arg0: typing.SupportsFloat | typing.SupportsIndex) -> None:
        ...
    @property
    def noise_m(self) -> float:
        """
        range noise std-dev, m
        """
    @noise_m.setter
    def noise_m(self, arg0: typing.SupportsFloat | typing.SupportsIndex) -> None:
        ...
    @property
    def rate_hz(self) -> float:
        """
        sample rate, Hz, (0, 1000]
        """
    @rate_hz.setter
    def rate_hz(self, arg0: typing.SupportsFloat | typing.SupportsIndex) -> None:
        ...
    @property
    def side_angle_rad(self) -> float:
        """
        outward skew of the side lasers, rad
        """
    @side_angle_rad.setter
    def side_angle_rad(self, arg0: typing.SupportsFloat | typing.SupportsIndex) -> None:
        ...
class CameraSimParams:
    """
    Onboard camera and image effects.
    """
    __hash__: typing.ClassVar[None] = None
    _fields: typing.ClassVar[tuple] = ('K', 'fps', 'exposure_s', 'noise_sigma_min', 'noise_sigma_max', 'illumination_min', 'illumination_max', 'illumination_drift', 'glare_probability', 'glare_max_level', 'shadow', 'jpeg_quality', 'deck_supersample', 'apriltag_placeholder', 'latency_min_s', 'latency_max_s', 'latency_jitter_s', 'frame_drop_probability', 'frame_drop_burst', 'distortion', 'distortion_coeffs', 'pipeline_knows_distortion')
    def __copy__(self) -> CameraSimParams:
        ...
    def __deepcopy__(self, memo: typing.Any) -> CameraSimParams:
        ...
    def __eq__(self, other: typing.Any) -> typing.Any:
        ...
    def __init__(self, K: deck._deck.CameraIntrinsics = ..., fps: float = ..., exposure_s: float = ..., noise_sigma_min: float = ..., noise_sigma_max: float = ..., illumination_min: float = ..., illumination_max: float = ..., illumination_drift: float = ..., glare_probability: float = ..., glare_max_level: float = ..., shadow: bool = ..., jpeg_quality: int = ..., deck_supersample: int = ..., apriltag_placeholder: bool = ..., latency_min_s: float = ..., latency_max_s: float = ..., latency_jitter_s: float = ..., frame_drop_probability: float = ..., frame_drop_burst: float = ..., distortion: deck._deck.DistortionModel = ..., distortion_coeffs: typing.Annotated[list[float], "FixedSize(8)"] = ..., pipeline_knows_distortion: bool = ...) -> None:
        """
        Fields by position (declaration order) or keyword; the others keep their documented defaults.
        """
    def __reduce__(self) -> tuple[type, tuple]:
        ...
    def __repr__(self) -> str:
        ...
    def is_valid(self) -> bool:
        """
        True when every field is in range.
        """
    def lens(self) -> deck._deck.CameraModel:
        """
        The lens as a CameraModel (OpenCV's pixel-centre convention: K.cx, K.cy - 0.5).
        """
    def to_dict(self) -> dict:
        """
        The fields as a dict (nested structs as dicts); `Type(**d)` rebuilds it.
        """
    def why_invalid(self) -> str:
        """
        Empty when valid, else the field and the rule it breaks.
        """
    @property
    def K(self) -> deck._deck.CameraIntrinsics:
        """
        CameraIntrinsics (640x360 by default)
        """
    @K.setter
    def K(self, arg0: deck._deck.CameraIntrinsics) -> None:
        ...
    @property
    def apriltag_placeholder(self) -> bool:
        """
        grey square in the centre
        """
    @apriltag_placeholder.setter
    def apriltag_placeholder(self, arg0: bool) -> None:
        ...
    @property
    def deck_supersample(self) -> int:
        """
        [1, 8]
        """
    @deck_supersample.setter
    def deck_supersample(self, arg0: typing.SupportsInt | typing.SupportsIndex) -> None:
        ...
    @property
    def distortion(self) -> deck._deck.DistortionModel:
        """
        DistortionModel the frames are rendered through (NONE: a pinhole)
        """
    @distortion.setter
    def distortion(self, arg0: deck._deck.DistortionModel) -> None:
        ...
    @property
    def distortion_coeffs(self) -> typing.Annotated[list[float], "FixedSize(8)"]:
        """
        8 coefficients in the model's order (CameraModel.coeffs)
        """
    @distortion_coeffs.setter
    def distortion_coeffs(self, arg0: typing.Annotated[collections.abc.Sequence[typing.SupportsFloat | typing.SupportsIndex], "FixedSize(8)"]) -> None:
        ...
    @property
    def exposure_s(self) -> float:
        """
        exposure for motion blur, s (0 = none)
        """
    @exposure_s.setter
    def exposure_s(self, arg0: typing.SupportsFloat | typing.SupportsIndex) -> None:
        ...
    @property
    def fps(self) -> float:
        """
        frame rate, Hz, (0, 240]
        """
    @fps.setter
    def fps(self, arg0: typing.SupportsFloat | typing.SupportsIndex) -> None:
        ...
    @property
    def frame_drop_burst(self) -> float:
        """
        mean burst length, frames, >= 1
        """
    @frame_drop_burst.setter
    def frame_drop_burst(self, arg0: typing.SupportsFloat | typing.SupportsIndex) -> None:
        ...
    @property
    def frame_drop_probability(self) -> float:
        """
        [0, 1)
        """
    @frame_drop_probability.setter
    def frame_drop_probability(self, arg0: typing.SupportsFloat | typing.SupportsIndex) -> None:
        ...
    @property
    def glare_max_level(self) -> float:
        """
        grey levels
        """
    @glare_max_level.setter
    def glare_max_level(self, arg0: typing.SupportsFloat | typing.SupportsIndex) -> None:
        ...
    @property
    def glare_probability(self) -> float:
        """
        glossy deck probability
        """
    @glare_probability.setter
    def glare_probability(self, arg0: typing.SupportsFloat | typing.SupportsIndex) -> None:
        ...
    @property
    def illumination_drift(self) -> float:
        """
        [0, 0.5]
        """
    @illumination_drift.setter
    def illumination_drift(self, arg0: typing.SupportsFloat | typing.SupportsIndex) -> None:
        ...
    @property
    def illumination_max(self) -> float:
        ...
    @illumination_max.setter
    def illumination_max(self, arg0: typing.SupportsFloat | typing.SupportsIndex) -> None:
        ...
    @property
    def illumination_min(self) -> float:
        """
        global gain range, > 0
        """
    @illumination_min.setter
    def illumination_min(self, arg0: typing.SupportsFloat | typing.SupportsIndex) -> None:
        ...
    @property
    def jpeg_quality(self) -> int:
        """
        [1, 100]; 0 = no JPEG round trip
        """
    @jpeg_quality.setter
    def jpeg_quality(self, arg0: typing.SupportsInt | typing.SupportsIndex) -> None:
        ...
    @property
    def latency_jitter_s(self) -> float:
        """
        + per frame, s
        """
    @latency_jitter_s.setter
    def latency_jitter_s(self, arg0: typing.SupportsFloat | typing.SupportsIndex) -> None:
        ...
    @property
    def latency_max_s(self) -> float:
        """
        ... to, s
        """
    @latency_max_s.setter
    def latency_max_s(self, arg0: typing.SupportsFloat | typing.SupportsIndex) -> None:
        ...
    @property
    def latency_min_s(self) -> float:
        """
        exposure to available, per run from, s
        """
    @latency_min_s.setter
    def latency_min_s(self, arg0: typing.SupportsFloat | typing.SupportsIndex) -> None:
        ...
    @property
    def noise_sigma_max(self) -> float:
        """
        grey levels, >= min
        """
    @noise_sigma_max.setter
    def noise_sigma_max(self, arg0: typing.SupportsFloat | typing.SupportsIndex) -> None:
        ...
    @property
    def noise_sigma_min(self) -> float:
        """
        grey levels
        """
    @noise_sigma_min.setter
    def noise_sigma_min(self, arg0: typing.SupportsFloat | typing.SupportsIndex) -> None:
        ...
    @property
    def pipeline_knows_distortion(self) -> bool:
        """
        the pipeline is given the calibration (False: it sees the frames as a pinhole's)
        """
    @pipeline_knows_distortion.setter
    def pipeline_knows_distortion(self, arg0: bool) -> None:
        ...
    @property
    def shadow(self) -> bool:
        """
        draw the UAV's shadow
        """
    @shadow.setter
    def shadow(self, arg0: bool) -> None:
        ...
class GimbalMode:
    """
    How the gimbal is driven during the servo phase.
    
    Members:
    
      TRACK_ALWAYS : pitch law keeps the deck centred
    
      FIXED_IN_SERVO : fixed landing pitch once over the vehicle in SERVO
    """
    FIXED_IN_SERVO: typing.ClassVar[GimbalMode]
    TRACK_ALWAYS: typing.ClassVar[GimbalMode]
    __members__: typing.ClassVar[dict[str, GimbalMode]]
    @typing.overload
    def __eq__(self, other: GimbalMode) -> bool:
        ...
    @typing.overload
    def __eq__(self, other: typing.Any) -> bool:
        ...
    def __getstate__(self) -> int:
        ...
    def __hash__(self) -> int:
        ...
    def __index__(self) -> int:
        ...
    def __init__(self, value: typing.SupportsInt | typing.SupportsIndex) -> None:
        ...
    def __int__(self) -> int:
        ...
    @typing.overload
    def __ne__(self, other: GimbalMode) -> bool:
        ...
    @typing.overload
    def __ne__(self, other: typing.Any) -> bool:
        ...
    def __repr__(self) -> str:
        ...
    def __setstate__(self, state: typing.SupportsInt | typing.SupportsIndex) -> None:
        ...
    def __str__(self) -> str:
        ...
    @property
    def name(self) -> str:
        ...
    @property
    def value(self) -> int:
        ...
class PipelineParams:
    """
    The pipeline under test and its timing model.
    """
    __hash__: typing.ClassVar[None] = None
    _fields: typing.ClassVar[tuple] = ('gimbal_mode', 'gimbal_fix_above_ground_m', 'use_tracker', 'tracker', 'ibvs', 'gimbal', 'mission', 'lasers', 'servo_on_prediction', 'processing_delay_s', 'processing_delay_jitter_s', 'use_measured_delay')
    def __copy__(self) -> PipelineParams:
        ...
    def __deepcopy__(self, memo: typing.Any) -> PipelineParams:
        ...
    def __eq__(self, other: typing.Any) -> typing.Any:
        ...
    def __init__(self, gimbal_mode: GimbalMode = ..., gimbal_fix_above_ground_m: float = ..., use_tracker: bool = ..., tracker: deck._deck.DeckTrackerParams = ..., ibvs: deck._deck.servo.IbvsParams = ..., gimbal: deck._deck.servo.GimbalParams = ..., mission: deck._deck.mission.MissionParams = ..., lasers: deck._deck.mission.LaserParams = ..., servo_on_prediction: bool = ..., processing_delay_s: float = ..., processing_delay_jitter_s: float = ..., use_measured_delay: bool = ...) -> None:
        """
        Fields by position (declaration order) or keyword; the others keep their documented defaults.
        """
    def __reduce__(self) -> tuple[type, tuple]:
        ...
    def __repr__(self) -> str:
        ...
    def is_valid(self) -> bool:
        """
        True when every field is in range.
        """
    def to_dict(self) -> dict:
        """
        The fields as a dict (nested structs as dicts); `Type(**d)` rebuilds it.
        """
    def why_invalid(self) -> str:
        """
        Empty when valid, else the field and the rule it breaks.
        """
    @property
    def gimbal(self) -> deck._deck.servo.GimbalParams:
        """
        servo.GimbalParams
        """
    @gimbal.setter
    def gimbal(self, arg0: deck._deck.servo.GimbalParams) -> None:
        ...
    @property
    def gimbal_fix_above_ground_m(self) -> float:
        """
        m, > 0
        """
    @gimbal_fix_above_ground_m.setter
    def gimbal_fix_above_ground_m(self, arg0: typing.SupportsFloat | typing.SupportsIndex) -> None:
        ...
    @property
    def gimbal_mode(self) -> GimbalMode:
        """
        GimbalMode
        """
    @gimbal_mode.setter
    def gimbal_mode(self, arg0: GimbalMode) -> None:
        ...
    @property
    def ibvs(self) -> deck._deck.servo.IbvsParams:
        """
        servo.IbvsParams (radius and camera offset overwritten)
        """
    @ibvs.setter
    def ibvs(self, arg0: deck._deck.servo.IbvsParams) -> None:
        ...
    @property
    def lasers(self) -> deck._deck.mission.LaserParams:
        """
        mission.LaserParams
        """
    @lasers.setter
    def lasers(self, arg0: deck._deck.mission.LaserParams) -> None:
        ...
    @property
    def mission(self) -> deck._deck.mission.MissionParams:
        """
        mission.MissionParams
        """
    @mission.setter
    def mission(self, arg0: deck._deck.mission.MissionParams) -> None:
        ...
    @property
    def processing_delay_jitter_s(self) -> float:
        """
        + uniform, s
        """
    @processing_delay_jitter_s.setter
    def processing_delay_jitter_s(self, arg0: typing.SupportsFloat | typing.SupportsIndex) -> None:
        ...
    @property
    def processing_delay_s(self) -> float:
        """
        modelled per-frame delay, s, [0, 1)
        """
    @processing_delay_s.setter
    def processing_delay_s(self, arg0: typing.SupportsFloat | typing.SupportsIndex) -> None:
        ...
    @property
    def servo_on_prediction(self) -> bool:
        """
        servo on the tracker's coasted predictions too
        """
    @servo_on_prediction.setter
    def servo_on_prediction(self, arg0: bool) -> None:
        ...
    @property
    def tracker(self) -> deck._deck.DeckTrackerParams:
        """
        DeckTrackerParams
        """
    @tracker.setter
    def tracker(self, arg0: deck._deck.DeckTrackerParams) -> None:
        ...
    @property
    def use_measured_delay(self) -> bool:
        """
        measured wall time instead (non-deterministic)
        """
    @use_measured_delay.setter
    def use_measured_delay(self, arg0: bool) -> None:
        ...
    @property
    def use_tracker(self) -> bool:
        """
        DeckTracker (True) or DeckDetector per frame
        """
    @use_tracker.setter
    def use_tracker(self, arg0: bool) -> None:
        ...
class Controller:
    """
    Which onboard pipeline a run flies.
    
    Members:
    
      PAPER : the paper's pipeline (PipelineParams; default)
    
      OURS : tracker -> deck motion estimator -> rendezvous guidance (OursPipelineParams)
    """
    OURS: typing.ClassVar[Controller]
    PAPER: typing.ClassVar[Controller]
    __members__: typing.ClassVar[dict[str, Controller]]
    @typing.overload
    def __eq__(self, other: Controller) -> bool:
        ...
    @typing.overload
    def __eq__(self, other: typing.Any) -> bool:
        ...
    def __getstate__(self) -> int:
        ...
    def __hash__(self) -> int:
        ...
    def __index__(self) -> int:
        ...
    def __init__(self, value: typing.SupportsInt | typing.SupportsIndex) -> None:
        ...
    def __int__(self) -> int:
        ...
    @typing.overload
    def __ne__(self, other: Controller) -> bool:
        ...
    @typing.overload
    def __ne__(self, other: typing.Any) -> bool:
        ...
    def __repr__(self) -> str:
        ...
    def __setstate__(self, state: typing.SupportsInt | typing.SupportsIndex) -> None:
        ...
    def __str__(self) -> str:
        ...
    @property
    def name(self) -> str:
        ...
    @property
    def value(self) -> int:
        ...
class OursPipelineParams:
    """
    Our controller (deckbench sim --controller ours): estimator, rendezvous mission, lasers.
    """
    __hash__: typing.ClassVar[None] = None
    _fields: typing.ClassVar[tuple] = ('tracker', 'own_tracker', 'estimator', 'mission', 'lasers', 'command_latency_s', 'legs_below_body_m', 'contact_range_margin_m', 'prior_velocity_sigma_m_s', 'velocity_boost_1_s', 'center_sigma_px')
    def __copy__(self) -> OursPipelineParams:
        ...
    def __deepcopy__(self, memo: typing.Any) -> OursPipelineParams:
        ...
    def __eq__(self, other: typing.Any) -> typing.Any:
        ...
    def __init__(self, tracker: deck._deck.DeckTrackerParams = ..., own_tracker: bool = ..., estimator: deck._deck.estimate.DeckEstimatorParams = ..., mission: deck._deck.guidance.RendezvousMissionParams = ..., lasers: deck._deck.mission.LaserParams = ..., command_latency_s: float = ..., legs_below_body_m: float = ..., contact_range_margin_m: float = ..., prior_velocity_sigma_m_s: float = ..., velocity_boost_1_s: float = ..., center_sigma_px: float = ...) -> None:
        """
        Fields by position (declaration order) or keyword; the others keep their documented defaults.
        """
    def __reduce__(self) -> tuple[type, tuple]:
        ...
    def __repr__(self) -> str:
        ...
    def is_valid(self) -> bool:
        """
        True when every field is in range.
        """
    def to_dict(self) -> dict:
        """
        The fields as a dict (nested structs as dicts); `Type(**d)` rebuilds it.
        """
    def why_invalid(self) -> str:
        """
        Empty when valid, else the field and the rule it breaks.
        """
    @property
    def center_sigma_px(self) -> float:
        """
        close-range centre noise, px, > 0
        """
    @center_sigma_px.setter
    def center_sigma_px(self, arg0: typing.SupportsFloat | typing.SupportsIndex) -> None:
        ...
    @property
    def command_latency_s(self) -> float:
        """
        latency the estimate is predicted over, s, >= 0
        """
    @command_latency_s.setter
    def command_latency_s(self, arg0: typing.SupportsFloat | typing.SupportsIndex) -> None:
        ...
    @property
    def contact_range_margin_m(self) -> float:
        """
        m, >= 0
        """
    @contact_range_margin_m.setter
    def contact_range_margin_m(self, arg0: typing.SupportsFloat | typing.SupportsIndex) -> None:
        ...
    @property
    def estimator(self) -> deck._deck.estimate.DeckEstimatorParams:
        """
        estimate.DeckEstimatorParams (ring radius and lever arm overwritten)
        """
    @estimator.setter
    def estimator(self, arg0: deck._deck.estimate.DeckEstimatorParams) -> None:
        ...
    @property
    def lasers(self) -> deck._deck.mission.LaserParams:
        """
        mission.LaserParams
        """
    @lasers.setter
    def lasers(self, arg0: deck._deck.mission.LaserParams) -> None:
        ...
    @property
    def legs_below_body_m(self) -> float:
        """
        contact height, m, > 0
        """
    @legs_below_body_m.setter
    def legs_below_body_m(self, arg0: typing.SupportsFloat | typing.SupportsIndex) -> None:
        ...
    @property
    def mission(self) -> deck._deck.guidance.RendezvousMissionParams:
        """
        guidance.RendezvousMissionParams
        """
    @mission.setter
    def mission(self, arg0: deck._deck.guidance.RendezvousMissionParams) -> None:
        ...
    @property
    def own_tracker(self) -> bool:
        """
        use `tracker`; else the paper pipeline's pipeline.tracker
        """
    @own_tracker.setter
    def own_tracker(self, arg0: bool) -> None:
        ...
    @property
    def prior_velocity_sigma_m_s(self) -> float:
        """
        nominal truck velocity as prior (1-sigma, m/s); <= 0: none
        """
    @prior_velocity_sigma_m_s.setter
    def prior_velocity_sigma_m_s(self, arg0: typing.SupportsFloat | typing.SupportsIndex) -> None:
        ...
    @property
    def tracker(self) -> deck._deck.DeckTrackerParams:
        """
        DeckTrackerParams (used when own_tracker)
        """
    @tracker.setter
    def tracker(self, arg0: deck._deck.DeckTrackerParams) -> None:
        ...
    @property
    def velocity_boost_1_s(self) -> float:
        """
        acceleration feed-forward gain, 1/s, >= 0
        """
    @velocity_boost_1_s.setter
    def velocity_boost_1_s(self, arg0: typing.SupportsFloat | typing.SupportsIndex) -> None:
        ...
class ScenarioParams:
    """
    A truck-pass scenario. The plain constructor gives the C++ field defaults; ScenarioParams.default() the tuned set-up.
    """
    __hash__: typing.ClassVar[None] = None
    _fields: typing.ClassVar[tuple] = ('road', 'truck', 'wind', 'vehicle', 'quadrotor', 'uav', 'gimbal', 'lasers', 'camera', 'deck', 'pipeline', 'controller', 'ours', 'physics_dt_s', 'max_time_s', 'randomize')
    @staticmethod
    def default() -> ScenarioParams:
        """
        The paper's set-up with the sim's tuned pipeline (15 km/h).
        """
    @staticmethod
    def for_speed(speed_kmh: typing.SupportsFloat | typing.SupportsIndex) -> ScenarioParams:
        """
        default() at speed_kmh with the suggested trigger (lasers from 10 km/h up, the camera below).
        """
    def __copy__(self) -> ScenarioParams:
        ...
    def __deepcopy__(self, memo: typing.Any) -> ScenarioParams:
        ...
    def __eq__(self, other: typing.Any) -> typing.Any:
        ...
    def __init__(self, road: RoadParams = ..., truck: TruckParams = ..., wind: WindParams = ..., vehicle: VehicleKind = ..., quadrotor: QuadrotorParams = ..., uav: UavParams = ..., gimbal: GimbalSimParams = ..., lasers: LaserSimParams = ..., camera: CameraSimParams = ..., deck: deck._deck.synth.DeckPatternSpec = ..., pipeline: PipelineParams = ..., controller: Controller = ..., ours: OursPipelineParams = ..., physics_dt_s: float = ..., max_time_s: float = ..., randomize: bool = ...) -> None:
        """
        Fields by position (declaration order) or keyword; the others keep their documented defaults.
        """
    def __reduce__(self) -> tuple[type, tuple]:
        ...
    def __repr__(self) -> str:
        ...
    def disable_new_effects(self) -> ScenarioParams:
        """
        Every effect added after the first simulator off (kinematic UAV, no camera latency or drops, no gimbal lag, no IMU noise, no hard outcome, no wind or truck events); returns self.
        """
    def is_valid(self) -> bool:
        """
        True when every field is in range.
        """
    def to_dict(self) -> dict:
        """
        The fields as a dict (nested structs as dicts); `Type(**d)` rebuilds it.
        """
    def why_invalid(self) -> str:
        """
        Empty when valid, else the field and the rule it breaks.
        """
    @property
    def camera(self) -> CameraSimParams:
        """
        CameraSimParams
        """
    @camera.setter
    def camera(self, arg0: CameraSimParams) -> None:
        ...
    @property
    def controller(self) -> Controller:
        """
        Controller (PAPER by default; OURS = deckbench sim --controller ours)
        """
    @controller.setter
    def controller(self, arg0: Controller) -> None:
        ...
    @property
    def deck(self) -> deck._deck.synth.DeckPatternSpec:
        """
        synth.DeckPatternSpec
        """
    @deck.setter
    def deck(self, arg0: deck._deck.synth.DeckPatternSpec) -> None:
        ...
    @property
    def gimbal(self) -> GimbalSimParams:
        """
        GimbalSimParams
        """
    @gimbal.setter
    def gimbal(self, arg0: GimbalSimParams) -> None:
        ...
    @property
    def lasers(self) -> LaserSimParams:
        """
        LaserSimParams
        """
    @lasers.setter
    def lasers(self, arg0: LaserSimParams) -> None:
        ...
    @property
    def max_time_s(self) -> float:
        """
        run time-out, s, > 0
        """
    @max_time_s.setter
    def max_time_s(self, arg0: typing.SupportsFloat | typing.SupportsIndex) -> None:
        ...
    @property
    def ours(self) -> OursPipelineParams:
        """
        OursPipelineParams (with controller OURS)
        """
    @ours.setter
    def ours(self, arg0: OursPipelineParams) -> None:
        ...
    @property
    def physics_dt_s(self) -> float:
        """
        integration step, s, (0, 0.01]
        """
    @physics_dt_s.setter
    def physics_dt_s(self, arg0: typing.SupportsFloat | typing.SupportsIndex) -> None:
        ...
    @property
    def pipeline(self) -> PipelineParams:
        """
        PipelineParams
        """
    @pipeline.setter
    def pipeline(self, arg0: PipelineParams) -> None:
        ...
    @property
    def quadrotor(self) -> QuadrotorParams:
        """
        QuadrotorParams
        """
    @quadrotor.setter
    def quadrotor(self, arg0: QuadrotorParams) -> None:
        ...
    @property
    def randomize(self) -> bool:
        """
        randomise the ranges from the seed
        """
    @randomize.setter
    def randomize(self, arg0: bool) -> None:
        ...
    @property
    def road(self) -> RoadParams:
        """
        RoadParams
        """
    @road.setter
    def road(self, arg0: RoadParams) -> None:
        ...
    @property
    def truck(self) -> TruckParams:
        """
        TruckParams (speed_kmh sets the speed)
        """
    @truck.setter
    def truck(self, arg0: TruckParams) -> None:
        ...
    @property
    def uav(self) -> UavParams:
        """
        UavParams
        """
    @uav.setter
    def uav(self, arg0: UavParams) -> None:
        ...
    @property
    def vehicle(self) -> VehicleKind:
        """
        VehicleKind (QUADROTOR by default)
        """
    @vehicle.setter
    def vehicle(self, arg0: VehicleKind) -> None:
        ...
    @property
    def wind(self) -> WindParams:
        """
        WindParams (off by default)
        """
    @wind.setter
    def wind(self, arg0: WindParams) -> None:
        ...
class Outcome:
    """
    How a run ended.
    
    Members:
    
      LANDED : legs touched the deck square
    
      ABORTED : the mission aborted (see abort_reason)
    
      MISSED : contact elsewhere (roof, side, ground)
    
      TIMEOUT : nothing happened before max_time_s
    
      HARD : on the deck, faster than the landing gear allows
    """
    ABORTED: typing.ClassVar[Outcome]
    HARD: typing.ClassVar[Outcome]
    LANDED: typing.ClassVar[Outcome]
    MISSED: typing.ClassVar[Outcome]
    TIMEOUT: typing.ClassVar[Outcome]
    __members__: typing.ClassVar[dict[str, Outcome]]
    @typing.overload
    def __eq__(self, other: Outcome) -> bool:
        ...
    @typing.overload
    def __eq__(self, other: typing.Any) -> bool:
        ...
    def __getstate__(self) -> int:
        ...
    def __hash__(self) -> int:
        ...
    def __index__(self) -> int:
        ...
    def __init__(self, value: typing.SupportsInt | typing.SupportsIndex) -> None:
        ...
    def __int__(self) -> int:
        ...
    @typing.overload
    def __ne__(self, other: Outcome) -> bool:
        ...
    @typing.overload
    def __ne__(self, other: typing.Any) -> bool:
        ...
    def __repr__(self) -> str:
        ...
    def __setstate__(self, state: typing.SupportsInt | typing.SupportsIndex) -> None:
        ...
    def __str__(self) -> str:
        ...
    @property
    def name(self) -> str:
        ...
    @property
    def value(self) -> int:
        ...
class RunResult:
    """
    Score of one run (ground truth used here only).
    """
    __hash__: typing.ClassVar[None] = None
    _fields: typing.ClassVar[tuple] = ('seed', 'outcome', 'abort_reason', 'detail', 'final_state', 'trigger', 't_trigger_s', 't_first_detection_s', 't_end_s', 'time_to_land_s', 'touchdown_dx_m', 'touchdown_dy_m', 'touchdown_error_m', 'v_rel_horizontal_m_s', 'v_rel_vertical_m_s', 'contact_roll_rad', 'contact_pitch_rad', 'contact_tilt_rad', 'frames', 'frames_skipped', 'frames_dropped', 'frames_deck_visible', 'frames_detected', 'detection_rate', 'truck_speed_mean_m_s', 'mean_pipeline_ms', 'vehicle', 'pipeline', 'wind_speed_m_s', 'wind_from_deg', 'turbulence', 'gusts', 'camera_latency_s', 'truck_events')
    def __copy__(self) -> RunResult:
        ...
    def __deepcopy__(self, memo: typing.Any) -> RunResult:
        ...
    def __eq__(self, other: typing.Any) -> typing.Any:
        ...
    def __init__(self, seed: int = ..., outcome: Outcome = ..., abort_reason: deck._deck.mission.AbortReason = ..., detail: str = ..., final_state: deck._deck.mission.MissionState = ..., trigger: deck._deck.mission.TriggerSource = ..., t_trigger_s: float = ..., t_first_detection_s: float = ..., t_end_s: float = ..., time_to_land_s: float = ..., touchdown_dx_m: float = ..., touchdown_dy_m: float = ..., touchdown_error_m: float = ..., v_rel_horizontal_m_s: float = ..., v_rel_vertical_m_s: float = ..., contact_roll_rad: float = ..., contact_pitch_rad: float = ..., contact_tilt_rad: float = ..., frames: int = ..., frames_skipped: int = ..., frames_dropped: int = ..., frames_deck_visible: int = ..., frames_detected: int = ..., detection_rate: float = ..., truck_speed_mean_m_s: float = ..., mean_pipeline_ms: float = ..., vehicle: str = ..., pipeline: str = ..., wind_speed_m_s: float = ..., wind_from_deg: float = ..., turbulence: Turbulence = ..., gusts: int = ..., camera_latency_s: float = ..., truck_events: list[TruckEvent] = ...) -> None:
        """
        Fields by position (declaration order) or keyword; the others keep their documented defaults.
        """
    def __reduce__(self) -> tuple[type, tuple]:
        ...
    def __repr__(self) -> str:
        ...
    def landed(self) -> bool:
        ...
    def on_deck(self) -> bool:
        ...
    def to_dict(self) -> dict:
        """
        The fields as a dict (nested structs as dicts); `Type(**d)` rebuilds it.
        """
    @property
    def abort_reason(self) -> deck._deck.mission.AbortReason:
        """
        mission.AbortReason
        """
    @abort_reason.setter
    def abort_reason(self, arg0: deck._deck.mission.AbortReason) -> None:
        ...
    @property
    def camera_latency_s(self) -> float:
        """
        run's camera latency, s
        """
    @camera_latency_s.setter
    def camera_latency_s(self, arg0: typing.SupportsFloat | typing.SupportsIndex) -> None:
        ...
    @property
    def contact_pitch_rad(self) -> float:
        ...
    @contact_pitch_rad.setter
    def contact_pitch_rad(self, arg0: typing.SupportsFloat | typing.SupportsIndex) -> None:
        ...
    @property
    def contact_roll_rad(self) -> float:
        """
        attitude at contact, rad
        """
    @contact_roll_rad.setter
    def contact_roll_rad(self, arg0: typing.SupportsFloat | typing.SupportsIndex) -> None:
        ...
    @property
    def contact_tilt_rad(self) -> float:
        """
        body z from vertical, rad
        """
    @contact_tilt_rad.setter
    def contact_tilt_rad(self, arg0: typing.SupportsFloat | typing.SupportsIndex) -> None:
        ...
    @property
    def detail(self) -> str:
        """
        e.g. 'deck', 'truck roof', 'ground', abort reason
        """
    @detail.setter
    def detail(self, arg0: str) -> None:
        ...
    @property
    def detection_rate(self) -> float:
        """
        detected / visible
        """
    @detection_rate.setter
    def detection_rate(self, arg0: typing.SupportsFloat | typing.SupportsIndex) -> None:
        ...
    @property
    def final_state(self) -> deck._deck.mission.MissionState:
        """
        mission.MissionState
        """
    @final_state.setter
    def final_state(self, arg0: deck._deck.mission.MissionState) -> None:
        ...
    @property
    def frames(self) -> int:
        """
        frames processed
        """
    @frames.setter
    def frames(self, arg0: typing.SupportsInt | typing.SupportsIndex) -> None:
        ...
    @property
    def frames_deck_visible(self) -> int:
        ...
    @frames_deck_visible.setter
    def frames_deck_visible(self, arg0: typing.SupportsInt | typing.SupportsIndex) -> None:
        ...
    @property
    def frames_detected(self) -> int:
        ...
    @frames_detected.setter
    def frames_detected(self, arg0: typing.SupportsInt | typing.SupportsIndex) -> None:
        ...
    @property
    def frames_dropped(self) -> int:
        """
        lost in transport
        """
    @frames_dropped.setter
    def frames_dropped(self, arg0: typing.SupportsInt | typing.SupportsIndex) -> None:
        ...
    @property
    def frames_skipped(self) -> int:
        """
        dropped while busy
        """
    @frames_skipped.setter
    def frames_skipped(self, arg0: typing.SupportsInt | typing.SupportsIndex) -> None:
        ...
    @property
    def gusts(self) -> int:
        """
        gusts drawn
        """
    @gusts.setter
    def gusts(self, arg0: typing.SupportsInt | typing.SupportsIndex) -> None:
        ...
    @property
    def mean_pipeline_ms(self) -> float:
        """
        measured wall time per frame (not deterministic)
        """
    @mean_pipeline_ms.setter
    def mean_pipeline_ms(self, arg0: typing.SupportsFloat | typing.SupportsIndex) -> None:
        ...
    @property
    def outcome(self) -> Outcome:
        """
        Outcome
        """
    @outcome.setter
    def outcome(self, arg0: Outcome) -> None:
        ...
    @property
    def pipeline(self) -> str:
        """
        OnboardPipeline name
        """
    @pipeline.setter
    def pipeline(self, arg0: str) -> None:
        ...
    @property
    def seed(self) -> int:
        ...
    @seed.setter
    def seed(self, arg0: typing.SupportsInt | typing.SupportsIndex) -> None:
        ...
    @property
    def t_end_s(self) -> float:
        """
        contact, abort or time-out, s
        """
    @t_end_s.setter
    def t_end_s(self, arg0: typing.SupportsFloat | typing.SupportsIndex) -> None:
        ...
    @property
    def t_first_detection_s(self) -> float:
        """
        s (-1: none)
        """
    @t_first_detection_s.setter
    def t_first_detection_s(self, arg0: typing.SupportsFloat | typing.SupportsIndex) -> None:
        ...
    @property
    def t_trigger_s(self) -> float:
        """
        s (-1: none)
        """
    @t_trigger_s.setter
    def t_trigger_s(self, arg0: typing.SupportsFloat | typing.SupportsIndex) -> None:
        ...
    @property
    def time_to_land_s(self) -> float:
        """
        first detection to touchdown (landed only, else -1), s
        """
    @time_to_land_s.setter
    def time_to_land_s(self, arg0: typing.SupportsFloat | typing.SupportsIndex) -> None:
        ...
    @property
    def touchdown_dx_m(self) -> float:
        """
        body origin in the deck frame, m
        """
    @touchdown_dx_m.setter
    def touchdown_dx_m(self, arg0: typing.SupportsFloat | typing.SupportsIndex) -> None:
        ...
    @property
    def touchdown_dy_m(self) -> float:
        ...
    @touchdown_dy_m.setter
    def touchdown_dy_m(self, arg0: typing.SupportsFloat | typing.SupportsIndex) -> None:
        ...
    @property
    def touchdown_error_m(self) -> float:
        """
        horizontal distance, m (contact only, else -1)
        """
    @touchdown_error_m.setter
    def touchdown_error_m(self, arg0: typing.SupportsFloat | typing.SupportsIndex) -> None:
        ...
    @property
    def trigger(self) -> deck._deck.mission.TriggerSource:
        """
        mission.TriggerSource
        """
    @trigger.setter
    def trigger(self, arg0: deck._deck.mission.TriggerSource) -> None:
        ...
    @property
    def truck_events(self) -> list[TruckEvent]:
        """
        list of TruckEvent
        """
    @truck_events.setter
    def truck_events(self, arg0: collections.abc.Sequence[TruckEvent]) -> None:
        ...
    @property
    def truck_speed_mean_m_s(self) -> float:
        ...
    @truck_speed_mean_m_s.setter
    def truck_speed_mean_m_s(self, arg0: typing.SupportsFloat | typing.SupportsIndex) -> None:
        ...
    @property
    def turbulence(self) -> Turbulence:
        """
        Turbulence
        """
    @turbulence.setter
    def turbulence(self, arg0: Turbulence) -> None:
        ...
    @property
    def v_rel_horizontal_m_s(self) -> float:
        """
        UAV minus truck velocity at contact, horizontal norm, m/s
        """
    @v_rel_horizontal_m_s.setter
    def v_rel_horizontal_m_s(self, arg0: typing.SupportsFloat | typing.SupportsIndex) -> None:
        ...
    @property
    def v_rel_vertical_m_s(self) -> float:
        """
        vertical (down +), m/s
        """
    @v_rel_vertical_m_s.setter
    def v_rel_vertical_m_s(self, arg0: typing.SupportsFloat | typing.SupportsIndex) -> None:
        ...
    @property
    def vehicle(self) -> str:
        """
        VehicleModel name
        """
    @vehicle.setter
    def vehicle(self, arg0: str) -> None:
        ...
    @property
    def wind_from_deg(self) -> float:
        """
        its direction (from), deg
        """
    @wind_from_deg.setter
    def wind_from_deg(self, arg0: typing.SupportsFloat | typing.SupportsIndex) -> None:
        ...
    @property
    def wind_speed_m_s(self) -> float:
        """
        mean wind drawn, m/s
        """
    @wind_speed_m_s.setter
    def wind_speed_m_s(self, arg0: typing.SupportsFloat | typing.SupportsIndex) -> None:
        ...
class Quantiles:
    """
    Quantiles of a sample.
    """
    __hash__: typing.ClassVar[None] = None
    _fields: typing.ClassVar[tuple] = ('n', 'median', 'p95', 'mean', 'max')
    def __copy__(self) -> Quantiles:
        ...
    def __deepcopy__(self, memo: typing.Any) -> Quantiles:
        ...
    def __eq__(self, other: typing.Any) -> typing.Any:
        ...
    def __init__(self, n: int = ..., median: float = ..., p95: float = ..., mean: float = ..., max: float = ...) -> None:
        """
        Fields by position (declaration order) or keyword; the others keep their documented defaults.
        """
    def __reduce__(self) -> tuple[type, tuple]:
        ...
    def __repr__(self) -> str:
        ...
    def to_dict(self) -> dict:
        """
        The fields as a dict (nested structs as dicts); `Type(**d)` rebuilds it.
        """
    @property
    def max(self) -> float:
        ...
    @max.setter
    def max(self, arg0: typing.SupportsFloat | typing.SupportsIndex) -> None:
        ...
    @property
    def mean(self) -> float:
        ...
    @mean.setter
    def mean(self, arg0: typing.SupportsFloat | typing.SupportsIndex) -> None:
        ...
    @property
    def median(self) -> float:
        ...
    @median.setter
    def median(self, arg0: typing.SupportsFloat | typing.SupportsIndex) -> None:
        ...
    @property
    def n(self) -> int:
        ...
    @n.setter
    def n(self, arg0: typing.SupportsInt | typing.SupportsIndex) -> None:
        ...
    @property
    def p95(self) -> float:
        ...
    @p95.setter
    def p95(self, arg0: typing.SupportsFloat | typing.SupportsIndex) -> None:
        ...
class MonteCarloSummary:
    """
    Summary of Monte Carlo runs.
    """
    __hash__: typing.ClassVar[None] = None
    _fields: typing.ClassVar[tuple] = ('runs', 'landed', 'aborted', 'missed', 'timeout', 'hard', 'landed_rate', 'on_deck_rate', 'contact_v_vertical_m_s', 'time_to_land_s', 'touchdown_error_m', 'v_rel_horizontal_m_s', 'v_rel_vertical_m_s', 'detection_rate', 'by_detail')
    def __copy__(self) -> MonteCarloSummary:
        ...
    def __deepcopy__(self, memo: typing.Any) -> MonteCarloSummary:
        ...
    def __eq__(self, other: typing.Any) -> typing.Any:
        ...
    def __init__(self, runs: int = ..., landed: int = ..., aborted: int = ..., missed: int = ..., timeout: int = ..., hard: int = ..., landed_rate: float = ..., on_deck_rate: float = ..., contact_v_vertical_m_s: Quantiles = ..., time_to_land_s: Quantiles = ..., touchdown_error_m: Quantiles = ..., v_rel_horizontal_m_s: Quantiles = ..., v_rel_vertical_m_s: Quantiles = ..., detection_rate: Quantiles = ..., by_detail: list[tuple[str, int]] = ...) -> None:
        """
        Fields by position (declaration order) or keyword; the others keep their documented defaults.
        """
    def __reduce__(self) -> tuple[type, tuple]:
        ...
    def __repr__(self) -> str:
        ...
    def to_dict(self) -> dict:
        """
        The fields as a dict (nested structs as dicts); `Type(**d)` rebuilds it.
        """
    @property
    def aborted(self) -> int:
        ...
    @aborted.setter
    def aborted(self, arg0: typing.SupportsInt | typing.SupportsIndex) -> None:
        ...
    @property
    def by_detail(self) -> list[tuple[str, int]]:
        """
        ("outcome: detail", count), sorted
        """
    @by_detail.setter
    def by_detail(self, arg0: collections.abc.Sequence[tuple[str, typing.SupportsInt | typing.SupportsIndex]]) -> None:
        ...
    @property
    def contact_v_vertical_m_s(self) -> Quantiles:
        """
        deck contacts
        """
    @contact_v_vertical_m_s.setter
    def contact_v_vertical_m_s(self, arg0: Quantiles) -> None:
        ...
    @property
    def detection_rate(self) -> Quantiles:
        """
        runs with a visible deck
        """
    @detection_rate.setter
    def detection_rate(self, arg0: Quantiles) -> None:
        ...
    @property
    def hard(self) -> int:
        ...
    @hard.setter
    def hard(self, arg0: typing.SupportsInt | typing.SupportsIndex) -> None:
        ...
    @property
    def landed(self) -> int:
        ...
    @landed.setter
    def landed(self, arg0: typing.SupportsInt | typing.SupportsIndex) -> None:
        ...
    @property
    def landed_rate(self) -> float:
        """
        landed (soft) / runs
        """
    @landed_rate.setter
    def landed_rate(self, arg0: typing.SupportsFloat | typing.SupportsIndex) -> None:
        ...
    @property
    def missed(self) -> int:
        ...
    @missed.setter
    def missed(self, arg0: typing.SupportsInt | typing.SupportsIndex) -> None:
        ...
    @property
    def on_deck_rate(self) -> float:
        """
        (landed + hard) / runs
        """
    @on_deck_rate.setter
    def on_deck_rate(self, arg0: typing.SupportsFloat | typing.SupportsIndex) -> None:
        ...
    @property
    def runs(self) -> int:
        ...
    @runs.setter
    def runs(self, arg0: typing.SupportsInt | typing.SupportsIndex) -> None:
        ...
    @property
    def time_to_land_s(self) -> Quantiles:
        """
        deck contacts
        """
    @time_to_land_s.setter
    def time_to_land_s(self, arg0: Quantiles) -> None:
        ...
    @property
    def timeout(self) -> int:
        ...
    @timeout.setter
    def timeout(self, arg0: typing.SupportsInt | typing.SupportsIndex) -> None:
        ...
    @property
    def touchdown_error_m(self) -> Quantiles:
        """
        deck contacts
        """
    @touchdown_error_m.setter
    def touchdown_error_m(self, arg0: Quantiles) -> None:
        ...
    @property
    def v_rel_horizontal_m_s(self) -> Quantiles:
        """
        deck contacts
        """
    @v_rel_horizontal_m_s.setter
    def v_rel_horizontal_m_s(self, arg0: Quantiles) -> None:
        ...
    @property
    def v_rel_vertical_m_s(self) -> Quantiles:
        """
        deck contacts
        """
    @v_rel_vertical_m_s.setter
    def v_rel_vertical_m_s(self, arg0: Quantiles) -> None:
        ...
class Trace:
    """
    Trace of one run as numpy arrays. Physics samples (true states, world frame x forward, y right, z down, m): t_s (N,), uav_w (N, 3), deck_w (N, 3), state (N,) int MissionState, roll_rad / pitch_rad (N,), wind_w_m_s (N, 3), truck_speed_m_s (N,). Processed frames: frame_t_s (M,), gimbal_pitch_rad, height_above_deck_m, uav_in_deck_m (M, 3), v_rel_w_m_s (M, 3), track_status / mission_state (int), servo_ok (bool).
    """
    def __len__(self) -> int:
        ...
    def __repr__(self) -> str:
        ...
    def to_dict(self) -> dict:
        """
        The arrays as a dict of numpy arrays.
        """
    @property
    def deck_w(self) -> numpy.ndarray:
        ...
    @property
    def frame_t_s(self) -> numpy.ndarray:
        ...
    @property
    def gimbal_pitch_rad(self) -> numpy.ndarray:
        ...
    @property
    def height_above_deck_m(self) -> numpy.ndarray:
        ...
    @property
    def mission_state(self) -> numpy.ndarray:
        ...
    @property
    def pitch_rad(self) -> numpy.ndarray:
        ...
    @property
    def roll_rad(self) -> numpy.ndarray:
        ...
    @property
    def servo_ok(self) -> numpy.ndarray:
        ...
    @property
    def state(self) -> numpy.ndarray:
        ...
    @property
    def t_s(self) -> numpy.ndarray:
        ...
    @property
    def track_status(self) -> numpy.ndarray:
        ...
    @property
    def truck_speed_m_s(self) -> numpy.ndarray:
        ...
    @property
    def uav_in_deck_m(self) -> numpy.ndarray:
        ...
    @property
    def uav_w(self) -> numpy.ndarray:
        ...
    @property
    def v_rel_w_m_s(self) -> numpy.ndarray:
        ...
    @property
    def wind_w_m_s(self) -> numpy.ndarray:
        ...
def make_vehicle(params: ScenarioParams) -> VehicleModel:
    """
    The vehicle model ScenarioParams.vehicle names, with its parameters.
    """
def run_monte_carlo(params: ScenarioParams, first_seed: typing.SupportsInt | typing.SupportsIndex, runs: typing.SupportsInt | typing.SupportsIndex, jobs: typing.SupportsInt | typing.SupportsIndex = 1) -> list[RunResult]:
    """
    Runs seeds first_seed .. first_seed + runs - 1 on `jobs` threads; results in seed order, identical for any `jobs`.
    """
def run_truck_pass(params: ScenarioParams, seed: typing.SupportsInt | typing.SupportsIndex, vehicle: VehicleModel = None) -> RunResult:
    """
    Runs one seeded truck pass; the result depends only on (params, seed). `vehicle` (optional) replaces the model of params.vehicle: a VehicleModel, e.g. a Python subclass (it is reset at the start). Raises ValueError naming the field for invalid params.
    """
def run_truck_pass_traced(params: ScenarioParams, seed: typing.SupportsInt | typing.SupportsIndex, sample_every: typing.SupportsInt | typing.SupportsIndex = 10, vehicle: VehicleModel = None) -> tuple[RunResult, Trace]:
    """
    run_truck_pass that also records a Trace (a physics sample every `sample_every` steps of physics_dt_s, and every processed frame); returns (RunResult, Trace).
    """
def summarize(results: collections.abc.Sequence[RunResult]) -> MonteCarloSummary:
    """
    MonteCarloSummary of a list of RunResult.
    """
