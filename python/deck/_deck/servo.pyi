"""
Image-based visual servoing and the gimbal law.
"""
from __future__ import annotations
import collections.abc
import deck._deck
import numpy
import numpy.typing
import typing
__all__: list[str] = ['BodyVelocity', 'GimbalAngles', 'GimbalCommand', 'GimbalController', 'GimbalLaw', 'GimbalParams', 'Ibvs', 'IbvsFeatures', 'IbvsInput', 'IbvsParams', 'Pose3', 'ServoCommand', 'ServoStatus', 'VelocityLimits', 'body_from_camera', 'body_from_camera_rotation', 'camera_from_body_twist', 'ellipse_moment_features', 'five_point_features', 'project_circle', 'saturate']
class GimbalAngles:
    """
    Gimbal angles relative to the levelled body frame, rad (R = Rz(yaw) Ry(pitch) Rx(roll); pitch -pi/2 looks down).
    """
    __hash__: typing.ClassVar[None] = None
    _fields: typing.ClassVar[tuple] = ('roll_rad', 'pitch_rad', 'yaw_rad')
    def __copy__(self) -> GimbalAngles:
        ...
    def __deepcopy__(self, memo: typing.Any) -> GimbalAngles:
        ...
    def __eq__(self, other: typing.Any) -> typing.Any:
        ...
    def __init__(self, roll_rad: float = ..., pitch_rad: float = ..., yaw_rad: float = ...) -> None:
        """
        Fields by position (declaration order) or keyword; the others keep their documented defaults.
        """
    def __reduce__(self) -> tuple[type, tuple]:
        ...
    def __repr__(self) -> str:
        ...
    def is_finite(self) -> bool:
        ...
    def to_dict(self) -> dict:
        """
        The fields as a dict (nested structs as dicts); `Type(**d)` rebuilds it.
        """
    @property
    def pitch_rad(self) -> float:
        """
        positive raises the optical axis
        """
    @pitch_rad.setter
    def pitch_rad(self, arg0: typing.SupportsFloat | typing.SupportsIndex) -> None:
        ...
    @property
    def roll_rad(self) -> float:
        ...
    @roll_rad.setter
    def roll_rad(self, arg0: typing.SupportsFloat | typing.SupportsIndex) -> None:
        ...
    @property
    def yaw_rad(self) -> float:
        ...
    @yaw_rad.setter
    def yaw_rad(self, arg0: typing.SupportsFloat | typing.SupportsIndex) -> None:
        ...
class Pose3:
    """
    Rigid transform T_a_b: p_a = R p_b + t (R row-major, 9 values).
    """
    __hash__: typing.ClassVar[None] = None
    _fields: typing.ClassVar[tuple] = ('R', 't')
    @staticmethod
    def from_matrix(matrix: typing.Annotated[numpy.typing.ArrayLike, numpy.float64]) -> Pose3:
        ...
    def __copy__(self) -> Pose3:
        ...
    def __deepcopy__(self, memo: typing.Any) -> Pose3:
        ...
    def __eq__(self, other: typing.Any) -> typing.Any:
        ...
    def __init__(self, R: typing.Annotated[list[float], "FixedSize(9)"] = ..., t: typing.Annotated[list[float], "FixedSize(3)"] = ...) -> None:
        """
        Fields by position (declaration order) or keyword; the others keep their documented defaults.
        """
    def __reduce__(self) -> tuple[type, tuple]:
        ...
    def __repr__(self) -> str:
        ...
    def matrix(self) -> numpy.typing.NDArray[numpy.float64]:
        """
        The 4x4 homogeneous matrix.
        """
    def to_dict(self) -> dict:
        """
        The fields as a dict (nested structs as dicts); `Type(**d)` rebuilds it.
        """
    @property
    def R(self) -> typing.Annotated[list[float], "FixedSize(9)"]:
        """
        rotation, row-major list of 9
        """
    @R.setter
    def R(self, arg0: typing.Annotated[collections.abc.Sequence[typing.SupportsFloat | typing.SupportsIndex], "FixedSize(9)"]) -> None:
        ...
    @property
    def t(self) -> typing.Annotated[list[float], "FixedSize(3)"]:
        """
        translation, list of 3
        """
    @t.setter
    def t(self, arg0: typing.Annotated[collections.abc.Sequence[typing.SupportsFloat | typing.SupportsIndex], "FixedSize(3)"]) -> None:
        ...
class IbvsFeatures:
    """
    Which image features drive the servo.
    
    Members:
    
      FIVE_POINTS : centre + 4 bounding-box corners
    
      ELLIPSE_MOMENTS : xc, yc, n20, n11, n02
    """
    ELLIPSE_MOMENTS: typing.ClassVar[IbvsFeatures]
    FIVE_POINTS: typing.ClassVar[IbvsFeatures]
    __members__: typing.ClassVar[dict[str, IbvsFeatures]]
    @typing.overload
    def __eq__(self, other: IbvsFeatures) -> bool:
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
    def __ne__(self, other: IbvsFeatures) -> bool:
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
class ServoStatus:
    """
    Why a command was withheld.
    
    Members:
    
      OK
    
      INVALID_ELLIPSE
    
      INVALID_GIMBAL
    
      INVALID_FEED_FORWARD
    
      NON_FINITE_OUTPUT
    
      VISP_ERROR
    """
    INVALID_ELLIPSE: typing.ClassVar[ServoStatus]
    INVALID_FEED_FORWARD: typing.ClassVar[ServoStatus]
    INVALID_GIMBAL: typing.ClassVar[ServoStatus]
    NON_FINITE_OUTPUT: typing.ClassVar[ServoStatus]
    OK: typing.ClassVar[ServoStatus]
    VISP_ERROR: typing.ClassVar[ServoStatus]
    __members__: typing.ClassVar[dict[str, ServoStatus]]
    @typing.overload
    def __eq__(self, other: ServoStatus) -> bool:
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
    def __ne__(self, other: ServoStatus) -> bool:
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
class VelocityLimits:
    """
    Platform limits on commands.
    """
    __hash__: typing.ClassVar[None] = None
    _fields: typing.ClassVar[tuple] = ('max_horizontal_m_s', 'max_vertical_m_s', 'max_yaw_rate_rad_s')
    def __copy__(self) -> VelocityLimits:
        ...
    def __deepcopy__(self, memo: typing.Any) -> VelocityLimits:
        ...
    def __eq__(self, other: typing.Any) -> typing.Any:
        ...
    def __init__(self, max_horizontal_m_s: float = ..., max_vertical_m_s: float = ..., max_yaw_rate_rad_s: float = ...) -> None:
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
    def max_horizontal_m_s(self) -> float:
        """
        max norm of (vx, vy), m/s
        """
    @max_horizontal_m_s.setter
    def max_horizontal_m_s(self, arg0: typing.SupportsFloat | typing.SupportsIndex) -> None:
        ...
    @property
    def max_vertical_m_s(self) -> float:
        """
        max |vz|, m/s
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
class BodyVelocity:
    """
    A body-frame (FRD) velocity command.
    """
    __hash__: typing.ClassVar[None] = None
    _fields: typing.ClassVar[tuple] = ('v_body_m_s', 'yaw_rate_rad_s')
    def __copy__(self) -> BodyVelocity:
        ...
    def __deepcopy__(self, memo: typing.Any) -> BodyVelocity:
        ...
    def __eq__(self, other: typing.Any) -> typing.Any:
        ...
    def __init__(self, v_body_m_s: typing.Annotated[list[float], "FixedSize(3)"] = ..., yaw_rate_rad_s: float = ...) -> None:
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
    def v_body_m_s(self) -> typing.Annotated[list[float], "FixedSize(3)"]:
        """
        [vx, vy, vz], m/s
        """
    @v_body_m_s.setter
    def v_body_m_s(self, arg0: typing.Annotated[collections.abc.Sequence[typing.SupportsFloat | typing.SupportsIndex], "FixedSize(3)"]) -> None:
        ...
    @property
    def yaw_rate_rad_s(self) -> float:
        """
        about body z, rad/s
        """
    @yaw_rate_rad_s.setter
    def yaw_rate_rad_s(self, arg0: typing.SupportsFloat | typing.SupportsIndex) -> None:
        ...
class IbvsParams:
    """
    Parameters of the IBVS law.
    """
    __hash__: typing.ClassVar[None] = None
    _fields: typing.ClassVar[tuple] = ('features', 'lam', 'adaptive_gain', 'gain_at_zero', 'gain_at_infinity', 'slope_at_zero', 'deck_radius_m', 'landing_height_m', 'landing_gimbal', 't_body_cam_m', 'control_yaw', 'limits')
    def __copy__(self) -> IbvsParams:
        ...
    def __deepcopy__(self, memo: typing.Any) -> IbvsParams:
        ...
    def __eq__(self, other: typing.Any) -> typing.Any:
        ...
    def __init__(self, features: IbvsFeatures = ..., lam: float = ..., adaptive_gain: bool = ..., gain_at_zero: float = ..., gain_at_infinity: float = ..., slope_at_zero: float = ..., deck_radius_m: float = ..., landing_height_m: float = ..., landing_gimbal: GimbalAngles = ..., t_body_cam_m: typing.Annotated[list[float], "FixedSize(3)"] = ..., control_yaw: bool = ..., limits: VelocityLimits = ...) -> None:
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
    def adaptive_gain(self) -> bool:
        """
        use ViSP's adaptive gain
        """
    @adaptive_gain.setter
    def adaptive_gain(self, arg0: bool) -> None:
        ...
    @property
    def control_yaw(self) -> bool:
        """
        command the yaw rate
        """
    @control_yaw.setter
    def control_yaw(self, arg0: bool) -> None:
        ...
    @property
    def deck_radius_m(self) -> float:
        """
        radius of the tracked circle (outer ring edge), m
        """
    @deck_radius_m.setter
    def deck_radius_m(self, arg0: typing.SupportsFloat | typing.SupportsIndex) -> None:
        ...
    @property
    def features(self) -> IbvsFeatures:
        """
        IbvsFeatures
        """
    @features.setter
    def features(self, arg0: IbvsFeatures) -> None:
        ...
    @property
    def gain_at_infinity(self) -> float:
        """
        1/s
        """
    @gain_at_infinity.setter
    def gain_at_infinity(self, arg0: typing.SupportsFloat | typing.SupportsIndex) -> None:
        ...
    @property
    def gain_at_zero(self) -> float:
        """
        1/s
        """
    @gain_at_zero.setter
    def gain_at_zero(self, arg0: typing.SupportsFloat | typing.SupportsIndex) -> None:
        ...
    @property
    def lam(self) -> float:
        """
        constant gain lambda, 1/s, > 0
        """
    @lam.setter
    def lam(self, arg0: typing.SupportsFloat | typing.SupportsIndex) -> None:
        ...
    @property
    def landing_gimbal(self) -> GimbalAngles:
        """
        GimbalAngles at landing
        """
    @landing_gimbal.setter
    def landing_gimbal(self, arg0: GimbalAngles) -> None:
        ...
    @property
    def landing_height_m(self) -> float:
        """
        body origin above the deck centre at landing, m
        """
    @landing_height_m.setter
    def landing_height_m(self, arg0: typing.SupportsFloat | typing.SupportsIndex) -> None:
        ...
    @property
    def limits(self) -> VelocityLimits:
        """
        VelocityLimits
        """
    @limits.setter
    def limits(self, arg0: VelocityLimits) -> None:
        ...
    @property
    def slope_at_zero(self) -> float:
        ...
    @slope_at_zero.setter
    def slope_at_zero(self, arg0: typing.SupportsFloat | typing.SupportsIndex) -> None:
        ...
    @property
    def t_body_cam_m(self) -> typing.Annotated[list[float], "FixedSize(3)"]:
        """
        camera centre in the body frame, m
        """
    @t_body_cam_m.setter
    def t_body_cam_m(self, arg0: typing.Annotated[collections.abc.Sequence[typing.SupportsFloat | typing.SupportsIndex], "FixedSize(3)"]) -> None:
        ...
class IbvsInput:
    """
    One frame of servo input.
    """
    __hash__: typing.ClassVar[None] = None
    _fields: typing.ClassVar[tuple] = ('deck_px', 'gimbal', 'v_ff_body_m_s', 'yaw_rate_ff_rad_s')
    def __copy__(self) -> IbvsInput:
        ...
    def __deepcopy__(self, memo: typing.Any) -> IbvsInput:
        ...
    def __eq__(self, other: typing.Any) -> typing.Any:
        ...
    def __init__(self, deck_px: deck._deck.Ellipse = ..., gimbal: GimbalAngles = ..., v_ff_body_m_s: typing.Annotated[list[float], "FixedSize(3)"] = ..., yaw_rate_ff_rad_s: float = ...) -> None:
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
    def deck_px(self) -> deck._deck.Ellipse:
        """
        tracked deck ellipse, px
        """
    @deck_px.setter
    def deck_px(self, arg0: deck._deck.Ellipse) -> None:
        ...
    @property
    def gimbal(self) -> GimbalAngles:
        """
        current GimbalAngles
        """
    @gimbal.setter
    def gimbal(self, arg0: GimbalAngles) -> None:
        ...
    @property
    def v_ff_body_m_s(self) -> typing.Annotated[list[float], "FixedSize(3)"]:
        """
        feed-forward: vehicle velocity in the body frame, m/s
        """
    @v_ff_body_m_s.setter
    def v_ff_body_m_s(self, arg0: typing.Annotated[collections.abc.Sequence[typing.SupportsFloat | typing.SupportsIndex], "FixedSize(3)"]) -> None:
        ...
    @property
    def yaw_rate_ff_rad_s(self) -> float:
        """
        rad/s
        """
    @yaw_rate_ff_rad_s.setter
    def yaw_rate_ff_rad_s(self, arg0: typing.SupportsFloat | typing.SupportsIndex) -> None:
        ...
class ServoCommand:
    """
    Result of one Ibvs.compute.
    """
    __hash__: typing.ClassVar[None] = None
    _fields: typing.ClassVar[tuple] = ('status', 'cmd', 'feedback', 'saturated', 'error_norm', 'lam')
    saturated: bool
    def __copy__(self) -> ServoCommand:
        ...
    def __deepcopy__(self, memo: typing.Any) -> ServoCommand:
        ...
    def __eq__(self, other: typing.Any) -> typing.Any:
        ...
    def __init__(self, status: ServoStatus = ..., cmd: BodyVelocity = ..., feedback: BodyVelocity = ..., saturated: typing.Any = ..., error_norm: float = ..., lam: float = ...) -> None:
        """
        Fields by position (declaration order) or keyword; the others keep their documented defaults.
        """
    def __reduce__(self) -> tuple[type, tuple]:
        ...
    def __repr__(self) -> str:
        ...
    def ok(self) -> bool:
        ...
    def to_dict(self) -> dict:
        """
        The fields as a dict (nested structs as dicts); `Type(**d)` rebuilds it.
        """
    @property
    def cmd(self) -> BodyVelocity:
        """
        saturated BodyVelocity to send
        """
    @cmd.setter
    def cmd(self, arg0: BodyVelocity) -> None:
        ...
    @property
    def error_norm(self) -> float:
        """
        |s - s*|, normalised units
        """
    @error_norm.setter
    def error_norm(self, arg0: typing.SupportsFloat | typing.SupportsIndex) -> None:
        ...
    @property
    def feedback(self) -> BodyVelocity:
        """
        -lambda J^+ e
        """
    @feedback.setter
    def feedback(self, arg0: BodyVelocity) -> None:
        ...
    @property
    def lam(self) -> float:
        """
        gain used, 1/s
        """
    @lam.setter
    def lam(self, arg0: typing.SupportsFloat | typing.SupportsIndex) -> None:
        ...
    @property
    def status(self) -> ServoStatus:
        """
        ServoStatus; OK to send
        """
    @status.setter
    def status(self, arg0: ServoStatus) -> None:
        ...
class Ibvs:
    """
    The IBVS controller (one per control loop).
    """
    def __init__(self, params: IbvsParams, K: deck._deck.CameraIntrinsics) -> None:
        """
        Raises ValueError with the reason on bad input.
        """
    def compute(self, input: IbvsInput) -> ServoCommand:
        """
        One control step (never raises; see ServoCommand.status).
        """
    def desired_depth_m(self) -> float:
        ...
    def desired_ellipse(self) -> deck._deck.Ellipse:
        """
        Deck ellipse at the landing pose, px.
        """
    def desired_features(self) -> numpy.typing.NDArray[numpy.float64]:
        """
        s* as an array.
        """
    def feature_dim(self) -> int:
        ...
    @property
    def intrinsics(self) -> deck._deck.CameraIntrinsics:
        ...
    @property
    def params(self) -> IbvsParams:
        ...
class GimbalLaw:
    """
    Members:
    
      VERTICAL : signed vertical error (default)
    
      PAPER_NORM : paper Eq. 3 magnitude, signed
    """
    PAPER_NORM: typing.ClassVar[GimbalLaw]
    VERTICAL: typing.ClassVar[GimbalLaw]
    __members__: typing.ClassVar[dict[str, GimbalLaw]]
    @typing.overload
    def __eq__(self, other: GimbalLaw) -> bool:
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
    def __ne__(self, other: GimbalLaw) -> bool:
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
class GimbalParams:
    """
    Proportional gimbal pitch law.
    """
    __hash__: typing.ClassVar[None] = None
    _fields: typing.ClassVar[tuple] = ('law', 'k_1_s', 'max_pitch_rate_rad_s', 'min_pitch_rad', 'max_pitch_rad', 'desired_offset_x_px', 'desired_offset_y_px')
    def __copy__(self) -> GimbalParams:
        ...
    def __deepcopy__(self, memo: typing.Any) -> GimbalParams:
        ...
    def __eq__(self, other: typing.Any) -> typing.Any:
        ...
    def __init__(self, law: GimbalLaw = ..., k_1_s: float = ..., max_pitch_rate_rad_s: float = ..., min_pitch_rad: float = ..., max_pitch_rad: float = ..., desired_offset_x_px: float = ..., desired_offset_y_px: float = ...) -> None:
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
    def desired_offset_x_px(self) -> float:
        ...
    @desired_offset_x_px.setter
    def desired_offset_x_px(self, arg0: typing.SupportsFloat | typing.SupportsIndex) -> None:
        ...
    @property
    def desired_offset_y_px(self) -> float:
        ...
    @desired_offset_y_px.setter
    def desired_offset_y_px(self, arg0: typing.SupportsFloat | typing.SupportsIndex) -> None:
        ...
    @property
    def k_1_s(self) -> float:
        """
        gain, 1/s
        """
    @k_1_s.setter
    def k_1_s(self, arg0: typing.SupportsFloat | typing.SupportsIndex) -> None:
        ...
    @property
    def law(self) -> GimbalLaw:
        """
        GimbalLaw
        """
    @law.setter
    def law(self, arg0: GimbalLaw) -> None:
        ...
    @property
    def max_pitch_rad(self) -> float:
        ...
    @max_pitch_rad.setter
    def max_pitch_rad(self, arg0: typing.SupportsFloat | typing.SupportsIndex) -> None:
        ...
    @property
    def max_pitch_rate_rad_s(self) -> float:
        ...
    @max_pitch_rate_rad_s.setter
    def max_pitch_rate_rad_s(self, arg0: typing.SupportsFloat | typing.SupportsIndex) -> None:
        ...
    @property
    def min_pitch_rad(self) -> float:
        ...
    @min_pitch_rad.setter
    def min_pitch_rad(self, arg0: typing.SupportsFloat | typing.SupportsIndex) -> None:
        ...
class GimbalCommand:
    """
    One gimbal step.
    """
    __hash__: typing.ClassVar[None] = None
    _fields: typing.ClassVar[tuple] = ('ok', 'pitch_rate_rad_s', 'pitch_setpoint_rad', 'error_y_norm', 'saturated')
    saturated: bool
    def __copy__(self) -> GimbalCommand:
        ...
    def __deepcopy__(self, memo: typing.Any) -> GimbalCommand:
        ...
    def __eq__(self, other: typing.Any) -> typing.Any:
        ...
    def __init__(self, ok: bool = ..., pitch_rate_rad_s: float = ..., pitch_setpoint_rad: float = ..., error_y_norm: float = ..., saturated: typing.Any = ...) -> None:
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
    def error_y_norm(self) -> float:
        ...
    @error_y_norm.setter
    def error_y_norm(self, arg0: typing.SupportsFloat | typing.SupportsIndex) -> None:
        ...
    @property
    def ok(self) -> bool:
        """
        false: hold
        """
    @ok.setter
    def ok(self, arg0: bool) -> None:
        ...
    @property
    def pitch_rate_rad_s(self) -> float:
        ...
    @pitch_rate_rad_s.setter
    def pitch_rate_rad_s(self, arg0: typing.SupportsFloat | typing.SupportsIndex) -> None:
        ...
    @property
    def pitch_setpoint_rad(self) -> float:
        ...
    @pitch_setpoint_rad.setter
    def pitch_setpoint_rad(self, arg0: typing.SupportsFloat | typing.SupportsIndex) -> None:
        ...
class GimbalController:
    """
    Gimbal pitch controller.
    """
    def __init__(self, params: GimbalParams, K: deck._deck.CameraIntrinsics) -> None:
        ...
    def compute(self, deck_px: deck._deck.Ellipse, current_pitch_rad: typing.SupportsFloat | typing.SupportsIndex, dt_s: typing.SupportsFloat | typing.SupportsIndex) -> GimbalCommand:
        ...
    def set_desired_center_px(self, u: typing.SupportsFloat | typing.SupportsIndex, v: typing.SupportsFloat | typing.SupportsIndex) -> None:
        ...
    @property
    def desired_u_px(self) -> float:
        ...
    @property
    def desired_v_px(self) -> float:
        ...
def body_from_camera(gimbal: GimbalAngles, t_body_cam_m: typing.Annotated[collections.abc.Sequence[typing.SupportsFloat | typing.SupportsIndex], "FixedSize(3)"]) -> Pose3:
    """
    T_body_cam from gimbal angles and the camera centre in the body frame (m).
    """
def body_from_camera_rotation(gimbal: GimbalAngles) -> numpy.typing.NDArray[numpy.float64]:
    """
    3x3 rotation from the camera frame to the body frame.
    """
def camera_from_body_twist(T_body_cam: Pose3) -> numpy.typing.NDArray[numpy.float64]:
    """
    The 6x6 twist matrix cVb (body twist -> camera twist).
    """
def ellipse_moment_features(ellipse_px: deck._deck.Ellipse, K: deck._deck.CameraIntrinsics) -> numpy.typing.NDArray[numpy.float64]:
    """
    xc, yc, n20, n11, n02, normalised.
    """
def five_point_features(ellipse_px: deck._deck.Ellipse, K: deck._deck.CameraIntrinsics) -> numpy.typing.NDArray[numpy.float64]:
    """
    Centre + 4 image-aligned box corners, normalised (10 values).
    """
def project_circle(K: deck._deck.CameraIntrinsics, T_cam_deck: Pose3, r_m: typing.SupportsFloat | typing.SupportsIndex) -> deck._deck.Ellipse | None:
    """
    Image (px) of the deck-plane circle of radius r_m, or None when not imaged.
    """
def saturate(limits: VelocityLimits, velocity: BodyVelocity) -> tuple[BodyVelocity, bool]:
    """
    (saturated velocity, changed).
    """
