"""
Passing-vehicle laser sensing and the landing state machine.
"""
from __future__ import annotations
import collections.abc
import typing
__all__: list[str] = ['AbortReason', 'CatchUpSwitch', 'CommandCandidates', 'CommandSource', 'LaserEvent', 'LaserParams', 'LaserReading', 'Mission', 'MissionInput', 'MissionOutput', 'MissionParams', 'MissionState', 'NADIR_LASER', 'NUM_LASERS', 'PassingVehicleDetector', 'TriggerSource', 'compute_catch_up_hold', 'compute_catch_up_time', 'multiplex', 'source_for']
class LaserParams:
    """
    Passing-vehicle laser detector.
    """
    __hash__: typing.ClassVar[None] = None
    _fields: typing.ClassVar[tuple] = ('drop_threshold_m', 'window_s', 'min_range_m', 'max_range_m', 'confirm_samples', 'capacity')
    def __copy__(self) -> LaserParams:
        ...
    def __deepcopy__(self, memo: typing.Any) -> LaserParams:
        ...
    def __eq__(self, other: typing.Any) -> typing.Any:
        ...
    def __init__(self, drop_threshold_m: float = ..., window_s: float = ..., min_range_m: float = ..., max_range_m: float = ..., confirm_samples: int = ..., capacity: int = ...) -> None:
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
    def capacity(self) -> int:
        """
        samples kept per laser
        """
    @capacity.setter
    def capacity(self, arg0: typing.SupportsInt | typing.SupportsIndex) -> None:
        ...
    @property
    def confirm_samples(self) -> int:
        ...
    @confirm_samples.setter
    def confirm_samples(self, arg0: typing.SupportsInt | typing.SupportsIndex) -> None:
        ...
    @property
    def drop_threshold_m(self) -> float:
        """
        range drop, m
        """
    @drop_threshold_m.setter
    def drop_threshold_m(self, arg0: typing.SupportsFloat | typing.SupportsIndex) -> None:
        ...
    @property
    def max_range_m(self) -> float:
        ...
    @max_range_m.setter
    def max_range_m(self, arg0: typing.SupportsFloat | typing.SupportsIndex) -> None:
        ...
    @property
    def min_range_m(self) -> float:
        ...
    @min_range_m.setter
    def min_range_m(self, arg0: typing.SupportsFloat | typing.SupportsIndex) -> None:
        ...
    @property
    def window_s(self) -> float:
        """
        look-back window, s
        """
    @window_s.setter
    def window_s(self, arg0: typing.SupportsFloat | typing.SupportsIndex) -> None:
        ...
class LaserReading:
    """
    Ranges of the three lasers (left, nadir, right), m.
    """
    __hash__: typing.ClassVar[None] = None
    _fields: typing.ClassVar[tuple] = ('t_s', 'range_m')
    def __copy__(self) -> LaserReading:
        ...
    def __deepcopy__(self, memo: typing.Any) -> LaserReading:
        ...
    def __eq__(self, other: typing.Any) -> typing.Any:
        ...
    def __init__(self, t_s: float = ..., range_m: typing.Annotated[list[float], "FixedSize(3)"] = ...) -> None:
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
    def range_m(self) -> typing.Annotated[list[float], "FixedSize(3)"]:
        """
        [left, nadir, right], m (NaN: none)
        """
    @range_m.setter
    def range_m(self, arg0: typing.Annotated[collections.abc.Sequence[typing.SupportsFloat | typing.SupportsIndex], "FixedSize(3)"]) -> None:
        ...
    @property
    def t_s(self) -> float:
        """
        monotonic time, s
        """
    @t_s.setter
    def t_s(self, arg0: typing.SupportsFloat | typing.SupportsIndex) -> None:
        ...
class LaserEvent:
    """
    Output of the laser detector.
    """
    __hash__: typing.ClassVar[None] = None
    _fields: typing.ClassVar[tuple] = ('triggered', 'laser', 'drop_m', 't_s', 'valid_mask')
    def __copy__(self) -> LaserEvent:
        ...
    def __deepcopy__(self, memo: typing.Any) -> LaserEvent:
        ...
    def __eq__(self, other: typing.Any) -> typing.Any:
        ...
    def __init__(self, triggered: bool = ..., laser: int = ..., drop_m: float = ..., t_s: float = ..., valid_mask: int = ...) -> None:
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
    def drop_m(self) -> float:
        ...
    @drop_m.setter
    def drop_m(self, arg0: typing.SupportsFloat | typing.SupportsIndex) -> None:
        ...
    @property
    def laser(self) -> int:
        """
        -1 if none
        """
    @laser.setter
    def laser(self, arg0: typing.SupportsInt | typing.SupportsIndex) -> None:
        ...
    @property
    def t_s(self) -> float:
        ...
    @t_s.setter
    def t_s(self, arg0: typing.SupportsFloat | typing.SupportsIndex) -> None:
        ...
    @property
    def triggered(self) -> bool:
        """
        latched
        """
    @triggered.setter
    def triggered(self, arg0: bool) -> None:
        ...
    @property
    def valid_mask(self) -> int:
        ...
    @valid_mask.setter
    def valid_mask(self, arg0: typing.SupportsInt | typing.SupportsIndex) -> None:
        ...
class PassingVehicleDetector:
    """
    Triggers when a vehicle passes below the lasers.
    """
    def __init__(self, params: LaserParams = ...) -> None:
        ...
    def is_valid_range(self, range_m: typing.SupportsFloat | typing.SupportsIndex) -> bool:
        ...
    def reset(self) -> None:
        ...
    def update(self, reading: LaserReading) -> LaserEvent:
        ...
    @property
    def last(self) -> LaserEvent:
        ...
class MissionState:
    """
    Members:
    
      HOVER
    
      TRIGGERED
    
      CATCH_UP
    
      SERVO
    
      BLIND
    
      TOUCHDOWN
    
      DONE
    
      ABORT
    """
    ABORT: typing.ClassVar[MissionState]
    BLIND: typing.ClassVar[MissionState]
    CATCH_UP: typing.ClassVar[MissionState]
    DONE: typing.ClassVar[MissionState]
    HOVER: typing.ClassVar[MissionState]
    SERVO: typing.ClassVar[MissionState]
    TOUCHDOWN: typing.ClassVar[MissionState]
    TRIGGERED: typing.ClassVar[MissionState]
    __members__: typing.ClassVar[dict[str, MissionState]]
    @typing.overload
    def __eq__(self, other: MissionState) -> bool:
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
    def __ne__(self, other: MissionState) -> bool:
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
class TriggerSource:
    """
    Members:
    
      NONE
    
      LASER
    
      VISION
    """
    LASER: typing.ClassVar[TriggerSource]
    NONE: typing.ClassVar[TriggerSource]
    VISION: typing.ClassVar[TriggerSource]
    __members__: typing.ClassVar[dict[str, TriggerSource]]
    @typing.overload
    def __eq__(self, other: TriggerSource) -> bool:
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
    def __ne__(self, other: TriggerSource) -> bool:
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
class AbortReason:
    """
    Members:
    
      NONE
    
      TARGET_LOST
    
      BLIND_TIMEOUT
    
      CATCH_UP_TIMEOUT
    
      UNSAFE_HEIGHT
    
      DIVERGENCE
    
      COMMANDED
    
      TOO_MANY_ATTEMPTS
    
      TIME_BUDGET
    """
    BLIND_TIMEOUT: typing.ClassVar[AbortReason]
    CATCH_UP_TIMEOUT: typing.ClassVar[AbortReason]
    COMMANDED: typing.ClassVar[AbortReason]
    DIVERGENCE: typing.ClassVar[AbortReason]
    NONE: typing.ClassVar[AbortReason]
    TARGET_LOST: typing.ClassVar[AbortReason]
    TIME_BUDGET: typing.ClassVar[AbortReason]
    TOO_MANY_ATTEMPTS: typing.ClassVar[AbortReason]
    UNSAFE_HEIGHT: typing.ClassVar[AbortReason]
    __members__: typing.ClassVar[dict[str, AbortReason]]
    @typing.overload
    def __eq__(self, other: AbortReason) -> bool:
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
    def __ne__(self, other: AbortReason) -> bool:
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
class CommandSource:
    """
    Members:
    
      HOVER
    
      CATCH_UP
    
      SERVO
    
      HOLD_VEHICLE
    
      TOUCHDOWN
    
      MOTORS_OFF
    
      ABORT_CLIMB
    """
    ABORT_CLIMB: typing.ClassVar[CommandSource]
    CATCH_UP: typing.ClassVar[CommandSource]
    HOLD_VEHICLE: typing.ClassVar[CommandSource]
    HOVER: typing.ClassVar[CommandSource]
    MOTORS_OFF: typing.ClassVar[CommandSource]
    SERVO: typing.ClassVar[CommandSource]
    TOUCHDOWN: typing.ClassVar[CommandSource]
    __members__: typing.ClassVar[dict[str, CommandSource]]
    @typing.overload
    def __eq__(self, other: CommandSource) -> bool:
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
    def __ne__(self, other: CommandSource) -> bool:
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
class CatchUpSwitch:
    """
    Members:
    
      VISION
    
      TIMED
    
      FIRST
    """
    FIRST: typing.ClassVar[CatchUpSwitch]
    TIMED: typing.ClassVar[CatchUpSwitch]
    VISION: typing.ClassVar[CatchUpSwitch]
    __members__: typing.ClassVar[dict[str, CatchUpSwitch]]
    @typing.overload
    def __eq__(self, other: CatchUpSwitch) -> bool:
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
    def __ne__(self, other: CatchUpSwitch) -> bool:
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
class MissionParams:
    """
    Landing mission parameters (see mission.hpp).
    """
    __hash__: typing.ClassVar[None] = None
    _fields: typing.ClassVar[tuple] = ('laser_trigger', 'vision_trigger', 'vision_trigger_frames', 'catch_up_switch', 'catch_up_extra_speed_m_s', 'sensing_delay_s', 'command_delay_s', 'accel_m_s2', 'deck_ahead_at_trigger_m', 't_a_margin_s', 'redetect_frames', 'redetect_max_gain_m', 'max_catch_up_s', 'loss_timeout_s', 'blind_height_m', 'blind_periods', 'divergence_ratio', 'divergence_min_error', 'divergence_frames', 'touchdown_height_m', 'touchdown_descent_m_s', 'contact_height_m', 'touchdown_max_s', 'min_altitude_m', 'max_altitude_m', 'abort_climb_m_s', 'max_horizontal_m_s', 'max_vertical_m_s', 'max_yaw_rate_rad_s')
    laser_trigger: bool
    vision_trigger: bool
    def __copy__(self) -> MissionParams:
        ...
    def __deepcopy__(self, memo: typing.Any) -> MissionParams:
        ...
    def __eq__(self, other: typing.Any) -> typing.Any:
        ...
    def __init__(self, laser_trigger: typing.Any = ..., vision_trigger: typing.Any = ..., vision_trigger_frames: int = ..., catch_up_switch: CatchUpSwitch = ..., catch_up_extra_speed_m_s: float = ..., sensing_delay_s: float = ..., command_delay_s: float = ..., accel_m_s2: float = ..., deck_ahead_at_trigger_m: float = ..., t_a_margin_s: float = ..., redetect_frames: int = ..., redetect_max_gain_m: float = ..., max_catch_up_s: float = ..., loss_timeout_s: float = ..., blind_height_m: float = ..., blind_periods: int = ..., divergence_ratio: float = ..., divergence_min_error: float = ..., divergence_frames: int = ..., touchdown_height_m: float = ..., touchdown_descent_m_s: float = ..., contact_height_m: float = ..., touchdown_max_s: float = ..., min_altitude_m: float = ..., max_altitude_m: float = ..., abort_climb_m_s: float = ..., max_horizontal_m_s: float = ..., max_vertical_m_s: float = ..., max_yaw_rate_rad_s: float = ...) -> None:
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
        ...
    @abort_climb_m_s.setter
    def abort_climb_m_s(self, arg0: typing.SupportsFloat | typing.SupportsIndex) -> None:
        ...
    @property
    def accel_m_s2(self) -> float:
        ...
    @accel_m_s2.setter
    def accel_m_s2(self, arg0: typing.SupportsFloat | typing.SupportsIndex) -> None:
        ...
    @property
    def blind_height_m(self) -> float:
        ...
    @blind_height_m.setter
    def blind_height_m(self, arg0: typing.SupportsFloat | typing.SupportsIndex) -> None:
        ...
    @property
    def blind_periods(self) -> int:
        ...
    @blind_periods.setter
    def blind_periods(self, arg0: typing.SupportsInt | typing.SupportsIndex) -> None:
        ...
    @property
    def catch_up_extra_speed_m_s(self) -> float:
        ...
    @catch_up_extra_speed_m_s.setter
    def catch_up_extra_speed_m_s(self, arg0: typing.SupportsFloat | typing.SupportsIndex) -> None:
        ...
    @property
    def catch_up_switch(self) -> CatchUpSwitch:
        """
        CatchUpSwitch
        """
    @catch_up_switch.setter
    def catch_up_switch(self, arg0: CatchUpSwitch) -> None:
        ...
    @property
    def command_delay_s(self) -> float:
        ...
    @command_delay_s.setter
    def command_delay_s(self, arg0: typing.SupportsFloat | typing.SupportsIndex) -> None:
        ...
    @property
    def contact_height_m(self) -> float:
        ...
    @contact_height_m.setter
    def contact_height_m(self, arg0: typing.SupportsFloat | typing.SupportsIndex) -> None:
        ...
    @property
    def deck_ahead_at_trigger_m(self) -> float:
        ...
    @deck_ahead_at_trigger_m.setter
    def deck_ahead_at_trigger_m(self, arg0: typing.SupportsFloat | typing.SupportsIndex) -> None:
        ...
    @property
    def divergence_frames(self) -> int:
        ...
    @divergence_frames.setter
    def divergence_frames(self, arg0: typing.SupportsInt | typing.SupportsIndex) -> None:
        ...
    @property
    def divergence_min_error(self) -> float:
        ...
    @divergence_min_error.setter
    def divergence_min_error(self, arg0: typing.SupportsFloat | typing.SupportsIndex) -> None:
        ...
    @property
    def divergence_ratio(self) -> float:
        ...
    @divergence_ratio.setter
    def divergence_ratio(self, arg0: typing.SupportsFloat | typing.SupportsIndex) -> None:
        ...
    @property
    def loss_timeout_s(self) -> float:
        ...
    @loss_timeout_s.setter
    def loss_timeout_s(self, arg0: typing.SupportsFloat | typing.SupportsIndex) -> None:
        ...
    @property
    def max_altitude_m(self) -> float:
        ...
    @max_altitude_m.setter
    def max_altitude_m(self, arg0: typing.SupportsFloat | typing.SupportsIndex) -> None:
        ...
    @property
    def max_catch_up_s(self) -> float:
        ...
    @max_catch_up_s.setter
    def max_catch_up_s(self, arg0: typing.SupportsFloat | typing.SupportsIndex) -> None:
        ...
    @property
    def max_horizontal_m_s(self) -> float:
        ...
    @max_horizontal_m_s.setter
    def max_horizontal_m_s(self, arg0: typing.SupportsFloat | typing.SupportsIndex) -> None:
        ...
    @property
    def max_vertical_m_s(self) -> float:
        ...
    @max_vertical_m_s.setter
    def max_vertical_m_s(self, arg0: typing.SupportsFloat | typing.SupportsIndex) -> None:
        ...
    @property
    def max_yaw_rate_rad_s(self) -> float:
        ...
    @max_yaw_rate_rad_s.setter
    def max_yaw_rate_rad_s(self, arg0: typing.SupportsFloat | typing.SupportsIndex) -> None:
        ...
    @property
    def min_altitude_m(self) -> float:
        ...
    @min_altitude_m.setter
    def min_altitude_m(self, arg0: typing.SupportsFloat | typing.SupportsIndex) -> None:
        ...
    @property
    def redetect_frames(self) -> int:
        ...
    @redetect_frames.setter
    def redetect_frames(self, arg0: typing.SupportsInt | typing.SupportsIndex) -> None:
        ...
    @property
    def redetect_max_gain_m(self) -> float:
        """
        vision hand-over armed once the deck can gain at most this on the UAV, m
        """
    @redetect_max_gain_m.setter
    def redetect_max_gain_m(self, arg0: typing.SupportsFloat | typing.SupportsIndex) -> None:
        ...
    @property
    def sensing_delay_s(self) -> float:
        ...
    @sensing_delay_s.setter
    def sensing_delay_s(self, arg0: typing.SupportsFloat | typing.SupportsIndex) -> None:
        ...
    @property
    def t_a_margin_s(self) -> float:
        ...
    @t_a_margin_s.setter
    def t_a_margin_s(self, arg0: typing.SupportsFloat | typing.SupportsIndex) -> None:
        ...
    @property
    def touchdown_descent_m_s(self) -> float:
        ...
    @touchdown_descent_m_s.setter
    def touchdown_descent_m_s(self, arg0: typing.SupportsFloat | typing.SupportsIndex) -> None:
        ...
    @property
    def touchdown_height_m(self) -> float:
        ...
    @touchdown_height_m.setter
    def touchdown_height_m(self, arg0: typing.SupportsFloat | typing.SupportsIndex) -> None:
        ...
    @property
    def touchdown_max_s(self) -> float:
        ...
    @touchdown_max_s.setter
    def touchdown_max_s(self, arg0: typing.SupportsFloat | typing.SupportsIndex) -> None:
        ...
    @property
    def vision_trigger_frames(self) -> int:
        ...
    @vision_trigger_frames.setter
    def vision_trigger_frames(self, arg0: typing.SupportsInt | typing.SupportsIndex) -> None:
        ...
class MissionInput:
    """
    One step of mission input.
    """
    __hash__: typing.ClassVar[None] = None
    _fields: typing.ClassVar[tuple] = ('t_s', 'laser_triggered', 'nadir_range_m', 'altitude_m', 'deck_detected', 'servo_ok', 'servo_v_body_m_s', 'servo_yaw_rate_rad_s', 'servo_error_norm', 'v_vehicle_body_m_s', 'v_uav_body_m_s')
    deck_detected: bool
    laser_triggered: bool
    servo_ok: bool
    def __copy__(self) -> MissionInput:
        ...
    def __deepcopy__(self, memo: typing.Any) -> MissionInput:
        ...
    def __eq__(self, other: typing.Any) -> typing.Any:
        ...
    def __init__(self, t_s: float = ..., laser_triggered: typing.Any = ..., nadir_range_m: float = ..., altitude_m: float = ..., deck_detected: typing.Any = ..., servo_ok: typing.Any = ..., servo_v_body_m_s: typing.Annotated[list[float], "FixedSize(3)"] = ..., servo_yaw_rate_rad_s: float = ..., servo_error_norm: float = ..., v_vehicle_body_m_s: typing.Annotated[list[float], "FixedSize(3)"] = ..., v_uav_body_m_s: typing.Annotated[list[float], "FixedSize(3)"] = ...) -> None:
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
        NaN: missing
        """
    @altitude_m.setter
    def altitude_m(self, arg0: typing.SupportsFloat | typing.SupportsIndex) -> None:
        ...
    @property
    def nadir_range_m(self) -> float:
        """
        NaN: missing
        """
    @nadir_range_m.setter
    def nadir_range_m(self, arg0: typing.SupportsFloat | typing.SupportsIndex) -> None:
        ...
    @property
    def servo_error_norm(self) -> float:
        ...
    @servo_error_norm.setter
    def servo_error_norm(self, arg0: typing.SupportsFloat | typing.SupportsIndex) -> None:
        ...
    @property
    def servo_v_body_m_s(self) -> typing.Annotated[list[float], "FixedSize(3)"]:
        ...
    @servo_v_body_m_s.setter
    def servo_v_body_m_s(self, arg0: typing.Annotated[collections.abc.Sequence[typing.SupportsFloat | typing.SupportsIndex], "FixedSize(3)"]) -> None:
        ...
    @property
    def servo_yaw_rate_rad_s(self) -> float:
        ...
    @servo_yaw_rate_rad_s.setter
    def servo_yaw_rate_rad_s(self, arg0: typing.SupportsFloat | typing.SupportsIndex) -> None:
        ...
    @property
    def t_s(self) -> float:
        ...
    @t_s.setter
    def t_s(self, arg0: typing.SupportsFloat | typing.SupportsIndex) -> None:
        ...
    @property
    def v_uav_body_m_s(self) -> typing.Annotated[list[float], "FixedSize(3)"]:
        """
        UAV odometry velocity, body frame, m/s (NaN: not measured)
        """
    @v_uav_body_m_s.setter
    def v_uav_body_m_s(self, arg0: typing.Annotated[collections.abc.Sequence[typing.SupportsFloat | typing.SupportsIndex], "FixedSize(3)"]) -> None:
        ...
    @property
    def v_vehicle_body_m_s(self) -> typing.Annotated[list[float], "FixedSize(3)"]:
        ...
    @v_vehicle_body_m_s.setter
    def v_vehicle_body_m_s(self, arg0: typing.Annotated[collections.abc.Sequence[typing.SupportsFloat | typing.SupportsIndex], "FixedSize(3)"]) -> None:
        ...
class MissionOutput:
    """
    One step of mission output.
    """
    __hash__: typing.ClassVar[None] = None
    _fields: typing.ClassVar[tuple] = ('state', 'previous', 'transitioned', 'input_rejected', 'source', 'v_body_m_s', 'yaw_rate_rad_s', 'motors_off', 'abort_reason', 'trigger', 't_trigger_s', 't_a_s', 't_hold_s', 't_redetect_armed_s', 'time_in_state_s')
    abort_reason: AbortReason
    input_rejected: bool
    motors_off: bool
    previous: MissionState
    source: CommandSource
    state: MissionState
    transitioned: bool
    trigger: TriggerSource
    def __copy__(self) -> MissionOutput:
        ...
    def __deepcopy__(self, memo: typing.Any) -> MissionOutput:
        ...
    def __eq__(self, other: typing.Any) -> typing.Any:
        ...
    def __init__(self, state: typing.Any = ..., previous: typing.Any = ..., transitioned: typing.Any = ..., input_rejected: typing.Any = ..., source: typing.Any = ..., v_body_m_s: typing.Annotated[list[float], "FixedSize(3)"] = ..., yaw_rate_rad_s: float = ..., motors_off: typing.Any = ..., abort_reason: typing.Any = ..., trigger: typing.Any = ..., t_trigger_s: float = ..., t_a_s: float = ..., t_hold_s: float = ..., t_redetect_armed_s: float = ..., time_in_state_s: float = ...) -> None:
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
    def t_a_s(self) -> float:
        ...
    @t_a_s.setter
    def t_a_s(self, arg0: typing.SupportsFloat | typing.SupportsIndex) -> None:
        ...
    @property
    def t_hold_s(self) -> float:
        """
        catch-up hold at the trigger, s
        """
    @t_hold_s.setter
    def t_hold_s(self, arg0: typing.SupportsFloat | typing.SupportsIndex) -> None:
        ...
    @property
    def t_redetect_armed_s(self) -> float:
        """
        when the vision hand-over was armed, s after the trigger (-1: not yet)
        """
    @t_redetect_armed_s.setter
    def t_redetect_armed_s(self, arg0: typing.SupportsFloat | typing.SupportsIndex) -> None:
        ...
    @property
    def t_trigger_s(self) -> float:
        ...
    @t_trigger_s.setter
    def t_trigger_s(self, arg0: typing.SupportsFloat | typing.SupportsIndex) -> None:
        ...
    @property
    def time_in_state_s(self) -> float:
        ...
    @time_in_state_s.setter
    def time_in_state_s(self, arg0: typing.SupportsFloat | typing.SupportsIndex) -> None:
        ...
    @property
    def v_body_m_s(self) -> typing.Annotated[list[float], "FixedSize(3)"]:
        ...
    @v_body_m_s.setter
    def v_body_m_s(self, arg0: typing.Annotated[collections.abc.Sequence[typing.SupportsFloat | typing.SupportsIndex], "FixedSize(3)"]) -> None:
        ...
    @property
    def yaw_rate_rad_s(self) -> float:
        ...
    @yaw_rate_rad_s.setter
    def yaw_rate_rad_s(self, arg0: typing.SupportsFloat | typing.SupportsIndex) -> None:
        ...
class CommandCandidates:
    """
    One command per source.
    """
    __hash__: typing.ClassVar[None] = None
    _fields: typing.ClassVar[tuple] = ('servo_v_body_m_s', 'servo_yaw_rate_rad_s', 'v_vehicle_body_m_s', 'blind_vz_m_s')
    def __copy__(self) -> CommandCandidates:
        ...
    def __deepcopy__(self, memo: typing.Any) -> CommandCandidates:
        ...
    def __eq__(self, other: typing.Any) -> typing.Any:
        ...
    def __init__(self, servo_v_body_m_s: typing.Annotated[list[float], "FixedSize(3)"] = ..., servo_yaw_rate_rad_s: float = ..., v_vehicle_body_m_s: typing.Annotated[list[float], "FixedSize(3)"] = ..., blind_vz_m_s: float = ...) -> None:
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
    def blind_vz_m_s(self) -> float:
        ...
    @blind_vz_m_s.setter
    def blind_vz_m_s(self, arg0: typing.SupportsFloat | typing.SupportsIndex) -> None:
        ...
    @property
    def servo_v_body_m_s(self) -> typing.Annotated[list[float], "FixedSize(3)"]:
        ...
    @servo_v_body_m_s.setter
    def servo_v_body_m_s(self, arg0: typing.Annotated[collections.abc.Sequence[typing.SupportsFloat | typing.SupportsIndex], "FixedSize(3)"]) -> None:
        ...
    @property
    def servo_yaw_rate_rad_s(self) -> float:
        ...
    @servo_yaw_rate_rad_s.setter
    def servo_yaw_rate_rad_s(self, arg0: typing.SupportsFloat | typing.SupportsIndex) -> None:
        ...
    @property
    def v_vehicle_body_m_s(self) -> typing.Annotated[list[float], "FixedSize(3)"]:
        ...
    @v_vehicle_body_m_s.setter
    def v_vehicle_body_m_s(self, arg0: typing.Annotated[collections.abc.Sequence[typing.SupportsFloat | typing.SupportsIndex], "FixedSize(3)"]) -> None:
        ...
class Mission:
    """
    The landing state machine (time injected each step).
    """
    def __init__(self, params: MissionParams = ...) -> None:
        ...
    def request_abort(self) -> None:
        ...
    def reset(self) -> None:
        ...
    def step(self, input: MissionInput) -> MissionOutput:
        ...
    @property
    def last(self) -> MissionOutput:
        ...
    @property
    def params(self) -> MissionParams:
        ...
    @property
    def state(self) -> MissionState:
        ...
def compute_catch_up_hold(params: MissionParams, vehicle_speed_m_s: typing.SupportsFloat | typing.SupportsIndex) -> float:
    """
    hover before the catch-up command starts (deck still behind a slow vehicle), s
    """
def compute_catch_up_time(params: MissionParams, vehicle_speed_m_s: typing.SupportsFloat | typing.SupportsIndex) -> float:
    """
    t_a after the trigger, s (negative on invalid input).
    """
def multiplex(params: MissionParams, source: CommandSource, candidates: CommandCandidates) -> MissionOutput:
    ...
def source_for(state: MissionState, servo_ok: bool) -> CommandSource:
    ...
NADIR_LASER: int = 1
NUM_LASERS: int = 3
