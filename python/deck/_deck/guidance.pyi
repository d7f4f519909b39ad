"""
Rendezvous and landing guidance, level-feature servo, landing mission.
"""
from __future__ import annotations
import deck._deck
import deck._deck.estimate
import numpy
import numpy.typing
import typing
__all__: list[str] = ['GoAroundReason', 'GuidanceCommand', 'GuidanceInput', 'GuidancePhase', 'LandingAbortReason', 'LandingState', 'LevelServoCommand', 'LevelServoInput', 'LevelServoParams', 'RendezvousMission', 'RendezvousMissionInput', 'RendezvousMissionOutput', 'RendezvousMissionParams', 'RendezvousParams', 'approach_height', 'closing_velocity', 'compute_guidance', 'compute_level_servo', 'descent_speed', 'gimbal_aim_pitch', 'target_offset']
class RendezvousParams:
    """
    Rendezvous and landing guidance settings.
    """
    __hash__: typing.ClassVar[None] = None
    _fields: typing.ClassVar[tuple] = ('position_gain_1_s', 'brake_accel_m_s2', 'response_lag_s', 'max_closing_speed_m_s', 'accel_feedforward_s', 'target_offset_m', 'approach_behind_m', 'integral_gain_1_s2', 'max_integral_m_s', 'integral_radius_m', 'integral_leak_s', 'approach_height_m', 'view_elevation_rad', 'max_approach_height_m', 'height_gain_1_s', 'climb_speed_m_s', 'cone_radius_m', 'cone_slope', 'cone_slowdown_above_m', 'commit_height_m', 'align_speed_m_s', 'align_speed_slope_1_s', 'descent_speed_m_s', 'contact_speed_m_s', 'flare_gain_1_s', 'descent_lead_s', 'contact_height_m', 'yaw_gain_1_s', 'max_horizontal_m_s', 'max_vertical_m_s', 'max_yaw_rate_rad_s')
    def __copy__(self) -> RendezvousParams:
        ...
    def __deepcopy__(self, memo: typing.Any) -> RendezvousParams:
        ...
    def __eq__(self, other: typing.Any) -> typing.Any:
        ...
    def __init__(self, position_gain_1_s: float = ..., brake_accel_m_s2: float = ..., response_lag_s: float = ..., max_closing_speed_m_s: float = ..., accel_feedforward_s: float = ..., target_offset_m: typing.Annotated[numpy.typing.NDArray[numpy.float64], "[2, 1]"] = ..., approach_behind_m: float = ..., integral_gain_1_s2: float = ..., max_integral_m_s: float = ..., integral_radius_m: float = ..., integral_leak_s: float = ..., approach_height_m: float = ..., view_elevation_rad: float = ..., max_approach_height_m: float = ..., height_gain_1_s: float = ..., climb_speed_m_s: float = ..., cone_radius_m: float = ..., cone_slope: float = ..., cone_slowdown_above_m: float = ..., commit_height_m: float = ..., align_speed_m_s: float = ..., align_speed_slope_1_s: float = ..., descent_speed_m_s: float = ..., contact_speed_m_s: float = ..., flare_gain_1_s: float = ..., descent_lead_s: float = ..., contact_height_m: float = ..., yaw_gain_1_s: float = ..., max_horizontal_m_s: float = ..., max_vertical_m_s: float = ..., max_yaw_rate_rad_s: float = ...) -> None:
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
    def accel_feedforward_s(self) -> float:
        """
        s
        """
    @accel_feedforward_s.setter
    def accel_feedforward_s(self, arg0: typing.SupportsFloat | typing.SupportsIndex) -> None:
        ...
    @property
    def align_speed_m_s(self) -> float:
        """
        m/s
        """
    @align_speed_m_s.setter
    def align_speed_m_s(self, arg0: typing.SupportsFloat | typing.SupportsIndex) -> None:
        ...
    @property
    def align_speed_slope_1_s(self) -> float:
        """
        1/s
        """
    @align_speed_slope_1_s.setter
    def align_speed_slope_1_s(self, arg0: typing.SupportsFloat | typing.SupportsIndex) -> None:
        ...
    @property
    def approach_behind_m(self) -> float:
        """
        m
        """
    @approach_behind_m.setter
    def approach_behind_m(self, arg0: typing.SupportsFloat | typing.SupportsIndex) -> None:
        ...
    @property
    def approach_height_m(self) -> float:
        """
        m
        """
    @approach_height_m.setter
    def approach_height_m(self, arg0: typing.SupportsFloat | typing.SupportsIndex) -> None:
        ...
    @property
    def brake_accel_m_s2(self) -> float:
        """
        m/s^2
        """
    @brake_accel_m_s2.setter
    def brake_accel_m_s2(self, arg0: typing.SupportsFloat | typing.SupportsIndex) -> None:
        ...
    @property
    def climb_speed_m_s(self) -> float:
        """
        m/s
        """
    @climb_speed_m_s.setter
    def climb_speed_m_s(self, arg0: typing.SupportsFloat | typing.SupportsIndex) -> None:
        ...
    @property
    def commit_height_m(self) -> float:
        """
        m
        """
    @commit_height_m.setter
    def commit_height_m(self, arg0: typing.SupportsFloat | typing.SupportsIndex) -> None:
        ...
    @property
    def cone_radius_m(self) -> float:
        """
        m
        """
    @cone_radius_m.setter
    def cone_radius_m(self, arg0: typing.SupportsFloat | typing.SupportsIndex) -> None:
        ...
    @property
    def cone_slope(self) -> float:
        ...
    @cone_slope.setter
    def cone_slope(self, arg0: typing.SupportsFloat | typing.SupportsIndex) -> None:
        ...
    @property
    def cone_slowdown_above_m(self) -> float:
        """
        m
        """
    @cone_slowdown_above_m.setter
    def cone_slowdown_above_m(self, arg0: typing.SupportsFloat | typing.SupportsIndex) -> None:
        ...
    @property
    def contact_height_m(self) -> float:
        """
        m
        """
    @contact_height_m.setter
    def contact_height_m(self, arg0: typing.SupportsFloat | typing.SupportsIndex) -> None:
        ...
    @property
    def contact_speed_m_s(self) -> float:
        """
        m/s
        """
    @contact_speed_m_s.setter
    def contact_speed_m_s(self, arg0: typing.SupportsFloat | typing.SupportsIndex) -> None:
        ...
    @property
    def descent_lead_s(self) -> float:
        """
        s
        """
    @descent_lead_s.setter
    def descent_lead_s(self, arg0: typing.SupportsFloat | typing.SupportsIndex) -> None:
        ...
    @property
    def descent_speed_m_s(self) -> float:
        """
        m/s
        """
    @descent_speed_m_s.setter
    def descent_speed_m_s(self, arg0: typing.SupportsFloat | typing.SupportsIndex) -> None:
        ...
    @property
    def flare_gain_1_s(self) -> float:
        """
        1/s
        """
    @flare_gain_1_s.setter
    def flare_gain_1_s(self, arg0: typing.SupportsFloat | typing.SupportsIndex) -> None:
        ...
    @property
    def height_gain_1_s(self) -> float:
        """
        1/s
        """
    @height_gain_1_s.setter
    def height_gain_1_s(self, arg0: typing.SupportsFloat | typing.SupportsIndex) -> None:
        ...
    @property
    def integral_gain_1_s2(self) -> float:
        """
        1/s^2
        """
    @integral_gain_1_s2.setter
    def integral_gain_1_s2(self, arg0: typing.SupportsFloat | typing.SupportsIndex) -> None:
        ...
    @property
    def integral_leak_s(self) -> float:
        """
        s
        """
    @integral_leak_s.setter
    def integral_leak_s(self, arg0: typing.SupportsFloat | typing.SupportsIndex) -> None:
        ...
    @property
    def integral_radius_m(self) -> float:
        """
        m
        """
    @integral_radius_m.setter
    def integral_radius_m(self, arg0: typing.SupportsFloat | typing.SupportsIndex) -> None:
        ...
    @property
    def max_approach_height_m(self) -> float:
        """
        m
        """
    @max_approach_height_m.setter
    def max_approach_height_m(self, arg0: typing.SupportsFloat | typing.SupportsIndex) -> None:
        ...
    @property
    def max_closing_speed_m_s(self) -> float:
        """
        m/s
        """
    @max_closing_speed_m_s.setter
    def max_closing_speed_m_s(self, arg0: typing.SupportsFloat | typing.SupportsIndex) -> None:
        ...
    @property
    def max_horizontal_m_s(self) -> float:
        """
        m/s
        """
    @max_horizontal_m_s.setter
    def max_horizontal_m_s(self, arg0: typing.SupportsFloat | typing.SupportsIndex) -> None:
        ...
    @property
    def max_integral_m_s(self) -> float:
        """
        m/s
        """
    @max_integral_m_s.setter
    def max_integral_m_s(self, arg0: typing.SupportsFloat | typing.SupportsIndex) -> None:
        ...
    @property
    def max_vertical_m_s(self) -> float:
        """
        m/s
        """
    @max_vertical_m_s.setter
    def max_vertical_m_s(self, arg0: typing.SupportsFloat | typing.SupportsIndex) -> None:
        ...
    @property
    def max_yaw_rate_rad_s(self) -> float:
        """
        rad/s
        """
    @max_yaw_rate_rad_s.setter
    def max_yaw_rate_rad_s(self, arg0: typing.SupportsFloat | typing.SupportsIndex) -> None:
        ...
    @property
    def position_gain_1_s(self) -> float:
        """
        1/s
        """
    @position_gain_1_s.setter
    def position_gain_1_s(self, arg0: typing.SupportsFloat | typing.SupportsIndex) -> None:
        ...
    @property
    def response_lag_s(self) -> float:
        """
        s
        """
    @response_lag_s.setter
    def response_lag_s(self, arg0: typing.SupportsFloat | typing.SupportsIndex) -> None:
        ...
    @property
    def target_offset_m(self) -> typing.Annotated[numpy.typing.NDArray[numpy.float64], "[2, 1]"]:
        """
        from the deck centre, m
        """
    @target_offset_m.setter
    def target_offset_m(self, arg0: typing.Annotated[numpy.typing.ArrayLike, numpy.float64, "[2, 1]"]) -> None:
        ...
    @property
    def view_elevation_rad(self) -> float:
        """
        rad
        """
    @view_elevation_rad.setter
    def view_elevation_rad(self, arg0: typing.SupportsFloat | typing.SupportsIndex) -> None:
        ...
    @property
    def yaw_gain_1_s(self) -> float:
        """
        1/s
        """
    @yaw_gain_1_s.setter
    def yaw_gain_1_s(self, arg0: typing.SupportsFloat | typing.SupportsIndex) -> None:
        ...
class GuidancePhase:
    """
    Members:
    
      APPROACH
    
      DESCEND
    
      GO_AROUND
    """
    APPROACH: typing.ClassVar[GuidancePhase]
    DESCEND: typing.ClassVar[GuidancePhase]
    GO_AROUND: typing.ClassVar[GuidancePhase]
    __members__: typing.ClassVar[dict[str, GuidancePhase]]
    @typing.overload
    def __eq__(self, other: GuidancePhase) -> bool:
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
    def __ne__(self, other: GuidancePhase) -> bool:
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
class GuidanceInput:
    """
    One guidance step's input.
    """
    __hash__: typing.ClassVar[None] = None
    _fields: typing.ClassVar[tuple] = ('estimate', 'v_uav_w_m_s', 'yaw_rad', 'v_integral_w_m_s')
    def __copy__(self) -> GuidanceInput:
        ...
    def __deepcopy__(self, memo: typing.Any) -> GuidanceInput:
        ...
    def __eq__(self, other: typing.Any) -> typing.Any:
        ...
    def __init__(self, estimate: deck._deck.estimate.DeckEstimate = ..., v_uav_w_m_s: typing.Annotated[numpy.typing.NDArray[numpy.float64], "[3, 1]"] = ..., yaw_rad: float = ..., v_integral_w_m_s: typing.Annotated[numpy.typing.NDArray[numpy.float64], "[2, 1]"] = ...) -> None:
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
    def estimate(self) -> deck._deck.estimate.DeckEstimate:
        """
        deck.estimate.DeckEstimate
        """
    @estimate.setter
    def estimate(self, arg0: deck._deck.estimate.DeckEstimate) -> None:
        ...
    @property
    def v_integral_w_m_s(self) -> typing.Annotated[numpy.typing.NDArray[numpy.float64], "[2, 1]"]:
        """
        m/s
        """
    @v_integral_w_m_s.setter
    def v_integral_w_m_s(self, arg0: typing.Annotated[numpy.typing.ArrayLike, numpy.float64, "[2, 1]"]) -> None:
        ...
    @property
    def v_uav_w_m_s(self) -> typing.Annotated[numpy.typing.NDArray[numpy.float64], "[3, 1]"]:
        """
        odometry, world, m/s
        """
    @v_uav_w_m_s.setter
    def v_uav_w_m_s(self, arg0: typing.Annotated[numpy.typing.ArrayLike, numpy.float64, "[3, 1]"]) -> None:
        ...
    @property
    def yaw_rad(self) -> float:
        """
        odometry yaw
        """
    @yaw_rad.setter
    def yaw_rad(self, arg0: typing.SupportsFloat | typing.SupportsIndex) -> None:
        ...
class GuidanceCommand:
    """
    One guidance step's output.
    """
    __hash__: typing.ClassVar[None] = None
    _fields: typing.ClassVar[tuple] = ('ok', 'v_w_m_s', 'v_body_m_s', 'yaw_rate_rad_s', 'error_w_m', 'horizontal_error_m', 'height_above_deck_m', 'relative_speed_m_s', 'cone_radius_m', 'in_cone', 'target_height_m', 'saturated')
    in_cone: bool
    ok: bool
    saturated: bool
    def __copy__(self) -> GuidanceCommand:
        ...
    def __deepcopy__(self, memo: typing.Any) -> GuidanceCommand:
        ...
    def __eq__(self, other: typing.Any) -> typing.Any:
        ...
    def __init__(self, ok: typing.Any = ..., v_w_m_s: typing.Annotated[numpy.typing.NDArray[numpy.float64], "[3, 1]"] = ..., v_body_m_s: typing.Annotated[numpy.typing.NDArray[numpy.float64], "[3, 1]"] = ..., yaw_rate_rad_s: float = ..., error_w_m: typing.Annotated[numpy.typing.NDArray[numpy.float64], "[2, 1]"] = ..., horizontal_error_m: float = ..., height_above_deck_m: float = ..., relative_speed_m_s: float = ..., cone_radius_m: float = ..., in_cone: typing.Any = ..., target_height_m: float = ..., saturated: typing.Any = ...) -> None:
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
    def cone_radius_m(self) -> float:
        """
        m
        """
    @cone_radius_m.setter
    def cone_radius_m(self, arg0: typing.SupportsFloat | typing.SupportsIndex) -> None:
        ...
    @property
    def error_w_m(self) -> typing.Annotated[numpy.typing.NDArray[numpy.float64], "[2, 1]"]:
        """
        target - UAV, m
        """
    @error_w_m.setter
    def error_w_m(self, arg0: typing.Annotated[numpy.typing.ArrayLike, numpy.float64, "[2, 1]"]) -> None:
        ...
    @property
    def height_above_deck_m(self) -> float:
        """
        m
        """
    @height_above_deck_m.setter
    def height_above_deck_m(self, arg0: typing.SupportsFloat | typing.SupportsIndex) -> None:
        ...
    @property
    def horizontal_error_m(self) -> float:
        """
        m
        """
    @horizontal_error_m.setter
    def horizontal_error_m(self, arg0: typing.SupportsFloat | typing.SupportsIndex) -> None:
        ...
    @property
    def relative_speed_m_s(self) -> float:
        """
        m/s
        """
    @relative_speed_m_s.setter
    def relative_speed_m_s(self, arg0: typing.SupportsFloat | typing.SupportsIndex) -> None:
        ...
    @property
    def target_height_m(self) -> float:
        """
        m
        """
    @target_height_m.setter
    def target_height_m(self, arg0: typing.SupportsFloat | typing.SupportsIndex) -> None:
        ...
    @property
    def v_body_m_s(self) -> typing.Annotated[numpy.typing.NDArray[numpy.float64], "[3, 1]"]:
        """
        levelled body, m/s
        """
    @v_body_m_s.setter
    def v_body_m_s(self, arg0: typing.Annotated[numpy.typing.ArrayLike, numpy.float64, "[3, 1]"]) -> None:
        ...
    @property
    def v_w_m_s(self) -> typing.Annotated[numpy.typing.NDArray[numpy.float64], "[3, 1]"]:
        """
        world, m/s
        """
    @v_w_m_s.setter
    def v_w_m_s(self, arg0: typing.Annotated[numpy.typing.ArrayLike, numpy.float64, "[3, 1]"]) -> None:
        ...
    @property
    def yaw_rate_rad_s(self) -> float:
        ...
    @yaw_rate_rad_s.setter
    def yaw_rate_rad_s(self, arg0: typing.SupportsFloat | typing.SupportsIndex) -> None:
        ...
class LevelServoParams:
    """
    Level-feature servo.
    """
    __hash__: typing.ClassVar[None] = None
    _fields: typing.ClassVar[tuple] = ('ring_radius_m', 't_body_cam_m', 'lambda_1_s', 'landing_height_m', 'max_horizontal_m_s', 'max_vertical_m_s')
    def __copy__(self) -> LevelServoParams:
        ...
    def __deepcopy__(self, memo: typing.Any) -> LevelServoParams:
        ...
    def __eq__(self, other: typing.Any) -> typing.Any:
        ...
    def __init__(self, ring_radius_m: float = ..., t_body_cam_m: typing.Annotated[numpy.typing.NDArray[numpy.float64], "[3, 1]"] = ..., lambda_1_s: float = ..., landing_height_m: float = ..., max_horizontal_m_s: float = ..., max_vertical_m_s: float = ...) -> None:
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
    def lambda_1_s(self) -> float:
        """
        gain, 1/s
        """
    @lambda_1_s.setter
    def lambda_1_s(self, arg0: typing.SupportsFloat | typing.SupportsIndex) -> None:
        ...
    @property
    def landing_height_m(self) -> float:
        """
        m
        """
    @landing_height_m.setter
    def landing_height_m(self, arg0: typing.SupportsFloat | typing.SupportsIndex) -> None:
        ...
    @property
    def max_horizontal_m_s(self) -> float:
        """
        m/s
        """
    @max_horizontal_m_s.setter
    def max_horizontal_m_s(self, arg0: typing.SupportsFloat | typing.SupportsIndex) -> None:
        ...
    @property
    def max_vertical_m_s(self) -> float:
        """
        m/s
        """
    @max_vertical_m_s.setter
    def max_vertical_m_s(self, arg0: typing.SupportsFloat | typing.SupportsIndex) -> None:
        ...
    @property
    def ring_radius_m(self) -> float:
        """
        m
        """
    @ring_radius_m.setter
    def ring_radius_m(self, arg0: typing.SupportsFloat | typing.SupportsIndex) -> None:
        ...
    @property
    def t_body_cam_m(self) -> typing.Annotated[numpy.typing.NDArray[numpy.float64], "[3, 1]"]:
        """
        m
        """
    @t_body_cam_m.setter
    def t_body_cam_m(self, arg0: typing.Annotated[numpy.typing.ArrayLike, numpy.float64, "[3, 1]"]) -> None:
        ...
class LevelServoInput:
    """
    """
    __hash__: typing.ClassVar[None] = None
    _fields: typing.ClassVar[tuple] = ('deck_px', 'R_w_cam', 'R_w_body', 'v_ff_body_m_s')
    def __copy__(self) -> LevelServoInput:
        ...
    def __deepcopy__(self, memo: typing.Any) -> LevelServoInput:
        ...
    def __eq__(self, other: typing.Any) -> typing.Any:
        ...
    def __init__(self, deck_px: deck._deck.Ellipse = ..., R_w_cam: typing.Annotated[numpy.typing.NDArray[numpy.float64], "[3, 3]"] = ..., R_w_body: typing.Annotated[numpy.typing.NDArray[numpy.float64], "[3, 3]"] = ..., v_ff_body_m_s: typing.Annotated[numpy.typing.NDArray[numpy.float64], "[3, 1]"] = ...) -> None:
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
    def R_w_body(self) -> typing.Annotated[numpy.typing.NDArray[numpy.float64], "[3, 3]"]:
        """
        3x3
        """
    @R_w_body.setter
    def R_w_body(self, arg0: typing.Annotated[numpy.typing.ArrayLike, numpy.float64, "[3, 3]"]) -> None:
        ...
    @property
    def R_w_cam(self) -> typing.Annotated[numpy.typing.NDArray[numpy.float64], "[3, 3]"]:
        """
        3x3
        """
    @R_w_cam.setter
    def R_w_cam(self, arg0: typing.Annotated[numpy.typing.ArrayLike, numpy.float64, "[3, 3]"]) -> None:
        ...
    @property
    def deck_px(self) -> deck._deck.Ellipse:
        """
        ring ellipse, px
        """
    @deck_px.setter
    def deck_px(self, arg0: deck._deck.Ellipse) -> None:
        ...
    @property
    def v_ff_body_m_s(self) -> typing.Annotated[numpy.typing.NDArray[numpy.float64], "[3, 1]"]:
        """
        m/s
        """
    @v_ff_body_m_s.setter
    def v_ff_body_m_s(self, arg0: typing.Annotated[numpy.typing.ArrayLike, numpy.float64, "[3, 1]"]) -> None:
        ...
class LevelServoCommand:
    """
    """
    __hash__: typing.ClassVar[None] = None
    _fields: typing.ClassVar[tuple] = ('ok', 'v_body_m_s', 'features_m', 'error_m', 'saturated')
    ok: bool
    saturated: bool
    def __copy__(self) -> LevelServoCommand:
        ...
    def __deepcopy__(self, memo: typing.Any) -> LevelServoCommand:
        ...
    def __eq__(self, other: typing.Any) -> typing.Any:
        ...
    def __init__(self, ok: typing.Any = ..., v_body_m_s: typing.Annotated[numpy.typing.NDArray[numpy.float64], "[3, 1]"] = ..., features_m: typing.Annotated[numpy.typing.NDArray[numpy.float64], "[3, 1]"] = ..., error_m: typing.Annotated[numpy.typing.NDArray[numpy.float64], "[3, 1]"] = ..., saturated: typing.Any = ...) -> None:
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
    def error_m(self) -> typing.Annotated[numpy.typing.NDArray[numpy.float64], "[3, 1]"]:
        """
        s - s*, m
        """
    @error_m.setter
    def error_m(self, arg0: typing.Annotated[numpy.typing.ArrayLike, numpy.float64, "[3, 1]"]) -> None:
        ...
    @property
    def features_m(self) -> typing.Annotated[numpy.typing.NDArray[numpy.float64], "[3, 1]"]:
        """
        s, m
        """
    @features_m.setter
    def features_m(self, arg0: typing.Annotated[numpy.typing.ArrayLike, numpy.float64, "[3, 1]"]) -> None:
        ...
    @property
    def v_body_m_s(self) -> typing.Annotated[numpy.typing.NDArray[numpy.float64], "[3, 1]"]:
        """
        m/s
        """
    @v_body_m_s.setter
    def v_body_m_s(self, arg0: typing.Annotated[numpy.typing.ArrayLike, numpy.float64, "[3, 1]"]) -> None:
        ...
class LandingState:
    """
    Members:
    
      SEARCH
    
      APPROACH
    
      DESCEND
    
      GO_AROUND
    
      LANDED
    
      ABORT
    """
    ABORT: typing.ClassVar[LandingState]
    APPROACH: typing.ClassVar[LandingState]
    DESCEND: typing.ClassVar[LandingState]
    GO_AROUND: typing.ClassVar[LandingState]
    LANDED: typing.ClassVar[LandingState]
    SEARCH: typing.ClassVar[LandingState]
    __members__: typing.ClassVar[dict[str, LandingState]]
    @typing.overload
    def __eq__(self, other: LandingState) -> bool:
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
    def __ne__(self, other: LandingState) -> bool:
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
class GoAroundReason:
    """
    Members:
    
      NONE
    
      LOST
    
      OFF_CONE
    
      UNSAFE_HEIGHT
    
      BLIND_TOO_LONG
    """
    BLIND_TOO_LONG: typing.ClassVar[GoAroundReason]
    LOST: typing.ClassVar[GoAroundReason]
    NONE: typing.ClassVar[GoAroundReason]
    OFF_CONE: typing.ClassVar[GoAroundReason]
    UNSAFE_HEIGHT: typing.ClassVar[GoAroundReason]
    __members__: typing.ClassVar[dict[str, GoAroundReason]]
    @typing.overload
    def __eq__(self, other: GoAroundReason) -> bool:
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
    def __ne__(self, other: GoAroundReason) -> bool:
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
class LandingAbortReason:
    """
    Members:
    
      NONE
    
      TOO_MANY_ATTEMPTS
    
      TIME_BUDGET
    
      COMMANDED
    """
    COMMANDED: typing.ClassVar[LandingAbortReason]
    NONE: typing.ClassVar[LandingAbortReason]
    TIME_BUDGET: typing.ClassVar[LandingAbortReason]
    TOO_MANY_ATTEMPTS: typing.ClassVar[LandingAbortReason]
    __members__: typing.ClassVar[dict[str, LandingAbortReason]]
    @typing.overload
    def __eq__(self, other: LandingAbortReason) -> bool:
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
    def __ne__(self, other: LandingAbortReason) -> bool:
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
class RendezvousMissionParams:
    """
    The estimator-driven landing mission.
    """
    __hash__: typing.ClassVar[None] = None
    _fields: typing.ClassVar[tuple] = ('guidance', 'laser_start', 'deck_behind_at_trigger_m', 'laser_start_accel_m_s2', 'min_track_s', 'align_hold_s', 'go_around_cone_factor', 'go_around_check_height_m', 'lost_goaround_s', 'max_blind_s', 'lost_search_s', 'max_attempts', 'max_mission_s', 'contact_range_m', 'contact_confirm', 'contact_estimate_margin_m', 'min_altitude_m', 'abort_climb_m_s', 'hold_gain_1_s', 'hold_max_speed_m_s', 'search_pitch_rad', 'look_down_height_m', 'look_down_error_m', 'min_pitch_rad', 'max_pitch_rad', 't_body_cam_m')
    def __copy__(self) -> RendezvousMissionParams:
        ...
    def __deepcopy__(self, memo: typing.Any) -> RendezvousMissionParams:
        ...
    def __eq__(self, other: typing.Any) -> typing.Any:
        ...
    def __init__(self, guidance: RendezvousParams = ..., laser_start: bool = ..., deck_behind_at_trigger_m: float = ..., laser_start_accel_m_s2: float = ..., min_track_s: float = ..., align_hold_s: float = ..., go_around_cone_factor: float = ..., go_around_check_height_m: float = ..., lost_goaround_s: float = ..., max_blind_s: float = ..., lost_search_s: float = ..., max_attempts: int = ..., max_mission_s: float = ..., contact_range_m: float = ..., contact_confirm: int = ..., contact_estimate_margin_m: float = ..., min_altitude_m: float = ..., abort_climb_m_s: float = ..., hold_gain_1_s: float = ..., hold_max_speed_m_s: float = ..., search_pitch_rad: float = ..., look_down_height_m: float = ..., look_down_error_m: float = ..., min_pitch_rad: float = ..., max_pitch_rad: float = ..., t_body_cam_m: typing.Annotated[numpy.typing.NDArray[numpy.float64], "[3, 1]"] = ...) -> None:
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
    def abort_climb_m_s(self) -> float:
        """
        m/s
        """
    @abort_climb_m_s.setter
    def abort_climb_m_s(self, arg0: typing.SupportsFloat | typing.SupportsIndex) -> None:
        ...
    @property
    def align_hold_s(self) -> float:
        """
        s
        """
    @align_hold_s.setter
    def align_hold_s(self, arg0: typing.SupportsFloat | typing.SupportsIndex) -> None:
        ...
    @property
    def contact_confirm(self) -> int:
        ...
    @contact_confirm.setter
    def contact_confirm(self, arg0: typing.SupportsInt | typing.SupportsIndex) -> None:
        ...
    @property
    def contact_estimate_margin_m(self) -> float:
        """
        m
        """
    @contact_estimate_margin_m.setter
    def contact_estimate_margin_m(self, arg0: typing.SupportsFloat | typing.SupportsIndex) -> None:
        ...
    @property
    def contact_range_m(self) -> float:
        """
        m
        """
    @contact_range_m.setter
    def contact_range_m(self, arg0: typing.SupportsFloat | typing.SupportsIndex) -> None:
        ...
    @property
    def deck_behind_at_trigger_m(self) -> float:
        """
        m
        """
    @deck_behind_at_trigger_m.setter
    def deck_behind_at_trigger_m(self, arg0: typing.SupportsFloat | typing.SupportsIndex) -> None:
        ...
    @property
    def go_around_check_height_m(self) -> float:
        """
        m
        """
    @go_around_check_height_m.setter
    def go_around_check_height_m(self, arg0: typing.SupportsFloat | typing.SupportsIndex) -> None:
        ...
    @property
    def go_around_cone_factor(self) -> float:
        ...
    @go_around_cone_factor.setter
    def go_around_cone_factor(self, arg0: typing.SupportsFloat | typing.SupportsIndex) -> None:
        ...
    @property
    def guidance(self) -> RendezvousParams:
        """
        RendezvousParams
        """
    @guidance.setter
    def guidance(self, arg0: RendezvousParams) -> None:
        ...
    @property
    def hold_gain_1_s(self) -> float:
        """
        position hold while waiting, 1/s (0: off, a zero-velocity hover)
        """
    @hold_gain_1_s.setter
    def hold_gain_1_s(self, arg0: typing.SupportsFloat | typing.SupportsIndex) -> None:
        ...
    @property
    def hold_max_speed_m_s(self) -> float:
        """
        m/s
        """
    @hold_max_speed_m_s.setter
    def hold_max_speed_m_s(self, arg0: typing.SupportsFloat | typing.SupportsIndex) -> None:
        ...
    @property
    def laser_start(self) -> bool:
        """
        laser hand-off with a prior speed
        """
    @laser_start.setter
    def laser_start(self, arg0: bool) -> None:
        ...
    @property
    def laser_start_accel_m_s2(self) -> float:
        """
        m/s^2
        """
    @laser_start_accel_m_s2.setter
    def laser_start_accel_m_s2(self, arg0: typing.SupportsFloat | typing.SupportsIndex) -> None:
        ...
    @property
    def look_down_error_m(self) -> float:
        """
        m
        """
    @look_down_error_m.setter
    def look_down_error_m(self, arg0: typing.SupportsFloat | typing.SupportsIndex) -> None:
        ...
    @property
    def look_down_height_m(self) -> float:
        """
        m
        """
    @look_down_height_m.setter
    def look_down_height_m(self, arg0: typing.SupportsFloat | typing.SupportsIndex) -> None:
        ...
    @property
    def lost_goaround_s(self) -> float:
        """
        s
        """
    @lost_goaround_s.setter
    def lost_goaround_s(self, arg0: typing.SupportsFloat | typing.SupportsIndex) -> None:
        ...
    @property
    def lost_search_s(self) -> float:
        """
        s
        """
    @lost_search_s.setter
    def lost_search_s(self, arg0: typing.SupportsFloat | typing.SupportsIndex) -> None:
        ...
    @property
    def max_attempts(self) -> int:
        ...
    @max_attempts.setter
    def max_attempts(self, arg0: typing.SupportsInt | typing.SupportsIndex) -> None:
        ...
    @property
    def max_blind_s(self) -> float:
        """
        s
        """
    @max_blind_s.setter
    def max_blind_s(self, arg0: typing.SupportsFloat | typing.SupportsIndex) -> None:
        ...
    @property
    def max_mission_s(self) -> float:
        """
        s
        """
    @max_mission_s.setter
    def max_mission_s(self, arg0: typing.SupportsFloat | typing.SupportsIndex) -> None:
        ...
    @property
    def max_pitch_rad(self) -> float:
        """
        rad
        """
    @max_pitch_rad.setter
    def max_pitch_rad(self, arg0: typing.SupportsFloat | typing.SupportsIndex) -> None:
        ...
    @property
    def min_altitude_m(self) -> float:
        """
        m
        """
    @min_altitude_m.setter
    def min_altitude_m(self, arg0: typing.SupportsFloat | typing.SupportsIndex) -> None:
        ...
    @property
    def min_pitch_rad(self) -> float:
        """
        rad
        """
    @min_pitch_rad.setter
    def min_pitch_rad(self, arg0: typing.SupportsFloat | typing.SupportsIndex) -> None:
        ...
    @property
    def min_track_s(self) -> float:
        """
        s
        """
    @min_track_s.setter
    def min_track_s(self, arg0: typing.SupportsFloat | typing.SupportsIndex) -> None:
        ...
    @property
    def search_pitch_rad(self) -> float:
        """
        rad
        """
    @search_pitch_rad.setter
    def search_pitch_rad(self, arg0: typing.SupportsFloat | typing.SupportsIndex) -> None:
        ...
    @property
    def t_body_cam_m(self) -> typing.Annotated[numpy.typing.NDArray[numpy.float64], "[3, 1]"]:
        """
        m
        """
    @t_body_cam_m.setter
    def t_body_cam_m(self, arg0: typing.Annotated[numpy.typing.ArrayLike, numpy.float64, "[3, 1]"]) -> None:
        ...
class RendezvousMissionInput:
    """
    One step of the mission's input.
    """
    __hash__: typing.ClassVar[None] = None
    _fields: typing.ClassVar[tuple] = ('t_s', 'estimate', 'v_uav_w_m_s', 'yaw_rad', 'altitude_m', 'nadir_range_m', 'laser_triggered', 'v_prior_w_m_s', 'p_uav_w_m')
    laser_triggered: bool
    def __copy__(self) -> RendezvousMissionInput:
        ...
    def __deepcopy__(self, memo: typing.Any) -> RendezvousMissionInput:
        ...
    def __eq__(self, other: typing.Any) -> typing.Any:
        ...
    def __init__(self, t_s: float = ..., estimate: deck._deck.estimate.DeckEstimate = ..., v_uav_w_m_s: typing.Annotated[numpy.typing.NDArray[numpy.float64], "[3, 1]"] = ..., yaw_rad: float = ..., altitude_m: float = ..., nadir_range_m: float = ..., laser_triggered: typing.Any = ..., v_prior_w_m_s: typing.Annotated[numpy.typing.NDArray[numpy.float64], "[3, 1]"] = ..., p_uav_w_m: typing.Annotated[numpy.typing.NDArray[numpy.float64], "[3, 1]"] = ...) -> None:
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
    def altitude_m(self) -> float:
        """
        above ground; NaN: none
        """
    @altitude_m.setter
    def altitude_m(self, arg0: typing.SupportsFloat | typing.SupportsIndex) -> None:
        ...
    @property
    def estimate(self) -> deck._deck.estimate.DeckEstimate:
        """
        predicted to the actuation time
        """
    @estimate.setter
    def estimate(self, arg0: deck._deck.estimate.DeckEstimate) -> None:
        ...
    @property
    def nadir_range_m(self) -> float:
        """
        NaN: none
        """
    @nadir_range_m.setter
    def nadir_range_m(self, arg0: typing.SupportsFloat | typing.SupportsIndex) -> None:
        ...
    @property
    def p_uav_w_m(self) -> typing.Annotated[numpy.typing.NDArray[numpy.float64], "[3, 1]"]:
        """
        odometry, world, m (for the hold); NaN: none
        """
    @p_uav_w_m.setter
    def p_uav_w_m(self, arg0: typing.Annotated[numpy.typing.ArrayLike, numpy.float64, "[3, 1]"]) -> None:
        ...
    @property
    def t_s(self) -> float:
        """
        s
        """
    @t_s.setter
    def t_s(self, arg0: typing.SupportsFloat | typing.SupportsIndex) -> None:
        ...
    @property
    def v_prior_w_m_s(self) -> typing.Annotated[numpy.typing.NDArray[numpy.float64], "[3, 1]"]:
        """
        NaN: none
        """
    @v_prior_w_m_s.setter
    def v_prior_w_m_s(self, arg0: typing.Annotated[numpy.typing.ArrayLike, numpy.float64, "[3, 1]"]) -> None:
        ...
    @property
    def v_uav_w_m_s(self) -> typing.Annotated[numpy.typing.NDArray[numpy.float64], "[3, 1]"]:
        """
        odometry, world, m/s
        """
    @v_uav_w_m_s.setter
    def v_uav_w_m_s(self, arg0: typing.Annotated[numpy.typing.ArrayLike, numpy.float64, "[3, 1]"]) -> None:
        ...
    @property
    def yaw_rad(self) -> float:
        """
        odometry yaw
        """
    @yaw_rad.setter
    def yaw_rad(self, arg0: typing.SupportsFloat | typing.SupportsIndex) -> None:
        ...
class RendezvousMissionOutput:
    """
    One step of the mission's output.
    """
    __hash__: typing.ClassVar[None] = None
    _fields: typing.ClassVar[tuple] = ('state', 'previous', 'transitioned', 'input_rejected', 'v_body_m_s', 'yaw_rate_rad_s', 'motors_off', 'gimbal_pitch_rad', 'guidance', 'attempts', 'go_arounds', 'last_go_around', 'abort_reason', 'time_in_state_s', 't_first_track_s', 't_laser_start_s')
    abort_reason: LandingAbortReason
    guidance: GuidanceCommand
    input_rejected: bool
    last_go_around: GoAroundReason
    motors_off: bool
    previous: LandingState
    state: LandingState
    transitioned: bool
    def __copy__(self) -> RendezvousMissionOutput:
        ...
    def __deepcopy__(self, memo: typing.Any) -> RendezvousMissionOutput:
        ...
    def __eq__(self, other: typing.Any) -> typing.Any:
        ...
    def __init__(self, state: typing.Any = ..., previous: typing.Any = ..., transitioned: typing.Any = ..., input_rejected: typing.Any = ..., v_body_m_s: typing.Annotated[numpy.typing.NDArray[numpy.float64], "[3, 1]"] = ..., yaw_rate_rad_s: float = ..., motors_off: typing.Any = ..., gimbal_pitch_rad: float = ..., guidance: typing.Any = ..., attempts: int = ..., go_arounds: int = ..., last_go_around: typing.Any = ..., abort_reason: typing.Any = ..., time_in_state_s: float = ..., t_first_track_s: float = ..., t_laser_start_s: float = ...) -> None:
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
    def attempts(self) -> int:
        ...
    @attempts.setter
    def attempts(self, arg0: typing.SupportsInt | typing.SupportsIndex) -> None:
        ...
    @property
    def gimbal_pitch_rad(self) -> float:
        """
        set-point
        """
    @gimbal_pitch_rad.setter
    def gimbal_pitch_rad(self, arg0: typing.SupportsFloat | typing.SupportsIndex) -> None:
        ...
    @property
    def go_arounds(self) -> int:
        ...
    @go_arounds.setter
    def go_arounds(self, arg0: typing.SupportsInt | typing.SupportsIndex) -> None:
        ...
    @property
    def t_first_track_s(self) -> float:
        ...
    @t_first_track_s.setter
    def t_first_track_s(self, arg0: typing.SupportsFloat | typing.SupportsIndex) -> None:
        ...
    @property
    def t_laser_start_s(self) -> float:
        ...
    @t_laser_start_s.setter
    def t_laser_start_s(self, arg0: typing.SupportsFloat | typing.SupportsIndex) -> None:
        ...
    @property
    def time_in_state_s(self) -> float:
        ...
    @time_in_state_s.setter
    def time_in_state_s(self, arg0: typing.SupportsFloat | typing.SupportsIndex) -> None:
        ...
    @property
    def v_body_m_s(self) -> typing.Annotated[numpy.typing.NDArray[numpy.float64], "[3, 1]"]:
        """
        levelled body, m/s
        """
    @v_body_m_s.setter
    def v_body_m_s(self, arg0: typing.Annotated[numpy.typing.ArrayLike, numpy.float64, "[3, 1]"]) -> None:
        ...
    @property
    def yaw_rate_rad_s(self) -> float:
        ...
    @yaw_rate_rad_s.setter
    def yaw_rate_rad_s(self, arg0: typing.SupportsFloat | typing.SupportsIndex) -> None:
        ...
class RendezvousMission:
    """
    Search, rendezvous, soft descent, go-around, contact.
    """
    def __init__(self, params: RendezvousMissionParams = ...) -> None:
        ...
    def request_abort(self) -> None:
        ...
    def reset(self) -> None:
        ...
    def step(self, input: RendezvousMissionInput) -> RendezvousMissionOutput:
        """
        One step; returns a copy of the output.
        """
    @property
    def last(self) -> RendezvousMissionOutput:
        ...
    @property
    def params(self) -> RendezvousMissionParams:
        ...
    @property
    def state(self) -> LandingState:
        ...
def approach_height(params: RendezvousParams, distance_m: typing.SupportsFloat | typing.SupportsIndex) -> float:
    ...
def closing_velocity(params: RendezvousParams, error_m: typing.Annotated[numpy.typing.ArrayLike, numpy.float64, "[2, 1]"]) -> typing.Annotated[numpy.typing.NDArray[numpy.float64], "[2, 1]"]:
    ...
def compute_guidance(params: RendezvousParams, phase: GuidancePhase, input: GuidanceInput) -> GuidanceCommand:
    ...
def compute_level_servo(params: LevelServoParams, K: deck._deck.CameraIntrinsics, input: LevelServoInput) -> LevelServoCommand:
    ...
def descent_speed(params: RendezvousParams, height_m: typing.SupportsFloat | typing.SupportsIndex) -> float:
    ...
def gimbal_aim_pitch(p_rel_w_m: typing.Annotated[numpy.typing.ArrayLike, numpy.float64, "[3, 1]"], yaw_rad: typing.SupportsFloat | typing.SupportsIndex, t_body_cam_m: typing.Annotated[numpy.typing.ArrayLike, numpy.float64, "[3, 1]"], min_pitch_rad: typing.SupportsFloat | typing.SupportsIndex, max_pitch_rad: typing.SupportsFloat | typing.SupportsIndex) -> float:
    ...
def target_offset(params: RendezvousParams, height_m: typing.SupportsFloat | typing.SupportsIndex, v_deck_m_s: typing.Annotated[numpy.typing.ArrayLike, numpy.float64, "[2, 1]"]) -> typing.Annotated[numpy.typing.NDArray[numpy.float64], "[2, 1]"]:
    ...
