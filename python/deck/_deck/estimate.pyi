"""
The deck ring in a virtual level camera and the deck motion estimator.
"""
from __future__ import annotations
import deck._deck
import deck._deck.servo
import numpy
import numpy.typing
import typing
__all__: list[str] = ['DeckEstimate', 'DeckEstimator', 'DeckEstimatorCounters', 'DeckEstimatorParams', 'DeckFix', 'DeckFixMethod', 'EllipseNoiseParams', 'EstimatorUpdate', 'EstimatorUpdateResult', 'LevelCircle', 'body_attitude', 'camera_attitude', 'deck_fix_from_ellipse', 'derotate_ellipse', 'ellipse_noise_covariance', 'project_level_circle']
class LevelCircle:
    """
    The ring in the virtual level camera (normalised).
    """
    __hash__: typing.ClassVar[None] = None
    _fields: typing.ClassVar[tuple] = ('x', 'y', 'radius', 'axis_ratio')
    def __copy__(self) -> LevelCircle:
        ...
    def __deepcopy__(self, memo: typing.Any) -> LevelCircle:
        ...
    def __eq__(self, other: typing.Any) -> typing.Any:
        ...
    def __init__(self, x: float = ..., y: float = ..., radius: float = ..., axis_ratio: float = ...) -> None:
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
    def axis_ratio(self) -> float:
        """
        minor/major of the conic
        """
    @axis_ratio.setter
    def axis_ratio(self, arg0: typing.SupportsFloat | typing.SupportsIndex) -> None:
        ...
    @property
    def radius(self) -> float:
        """
        area-equivalent radius, r/Z
        """
    @radius.setter
    def radius(self, arg0: typing.SupportsFloat | typing.SupportsIndex) -> None:
        ...
    @property
    def x(self) -> float:
        """
        centre X/Z
        """
    @x.setter
    def x(self, arg0: typing.SupportsFloat | typing.SupportsIndex) -> None:
        ...
    @property
    def y(self) -> float:
        """
        centre Y/Z
        """
    @y.setter
    def y(self, arg0: typing.SupportsFloat | typing.SupportsIndex) -> None:
        ...
class EllipseNoiseParams:
    """
    Pixel noise of a detected ring ellipse.
    """
    __hash__: typing.ClassVar[None] = None
    _fields: typing.ClassVar[tuple] = ('center_sigma_px', 'axis_sigma_px', 'angle_sigma_rad', 'angle_roundness_rad_px', 'border_cut_gain')
    def __copy__(self) -> EllipseNoiseParams:
        ...
    def __deepcopy__(self, memo: typing.Any) -> EllipseNoiseParams:
        ...
    def __eq__(self, other: typing.Any) -> typing.Any:
        ...
    def __init__(self, center_sigma_px: float = ..., axis_sigma_px: float = ..., angle_sigma_rad: float = ..., angle_roundness_rad_px: float = ..., border_cut_gain: float = ...) -> None:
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
    def angle_roundness_rad_px(self) -> float:
        """
        angle noise added for round ellipses, rad px
        """
    @angle_roundness_rad_px.setter
    def angle_roundness_rad_px(self, arg0: typing.SupportsFloat | typing.SupportsIndex) -> None:
        ...
    @property
    def angle_sigma_rad(self) -> float:
        """
        rad
        """
    @angle_sigma_rad.setter
    def angle_sigma_rad(self, arg0: typing.SupportsFloat | typing.SupportsIndex) -> None:
        ...
    @property
    def axis_sigma_px(self) -> float:
        """
        px
        """
    @axis_sigma_px.setter
    def axis_sigma_px(self, arg0: typing.SupportsFloat | typing.SupportsIndex) -> None:
        ...
    @property
    def border_cut_gain(self) -> float:
        """
        sigmas x (1 + gain (1 - visible fraction))
        """
    @border_cut_gain.setter
    def border_cut_gain(self, arg0: typing.SupportsFloat | typing.SupportsIndex) -> None:
        ...
    @property
    def center_sigma_px(self) -> float:
        """
        px
        """
    @center_sigma_px.setter
    def center_sigma_px(self, arg0: typing.SupportsFloat | typing.SupportsIndex) -> None:
        ...
class DeckFixMethod:
    """
    How a ring image becomes a position.
    
    Members:
    
      AREA_RADIUS : closed form, sqrt(a b) radius
    
      LEVEL_CIRCLE_FIT : weighted least squares
    """
    AREA_RADIUS: typing.ClassVar[DeckFixMethod]
    LEVEL_CIRCLE_FIT: typing.ClassVar[DeckFixMethod]
    __members__: typing.ClassVar[dict[str, DeckFixMethod]]
    @typing.overload
    def __eq__(self, other: DeckFixMethod) -> bool:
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
    def __ne__(self, other: DeckFixMethod) -> bool:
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
class DeckFix:
    """
    Deck centre relative to the camera, one image.
    """
    __hash__: typing.ClassVar[None] = None
    _fields: typing.ClassVar[tuple] = ('ok', 'p_cam_deck_w_m', 'cov_m2', 'd_p_d_attitude', 'level', 'fit_chi2', 'iterations')
    ok: bool
    def __copy__(self) -> DeckFix:
        ...
    def __deepcopy__(self, memo: typing.Any) -> DeckFix:
        ...
    def __eq__(self, other: typing.Any) -> typing.Any:
        ...
    def __init__(self, ok: typing.Any = ..., p_cam_deck_w_m: typing.Annotated[numpy.typing.NDArray[numpy.float64], "[3, 1]"] = ..., cov_m2: typing.Annotated[numpy.typing.NDArray[numpy.float64], "[3, 3]"] = ..., d_p_d_attitude: typing.Annotated[numpy.typing.NDArray[numpy.float64], "[3, 3]"] = ..., level: LevelCircle = ..., fit_chi2: float = ..., iterations: int = ...) -> None:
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
    def cov_m2(self) -> typing.Annotated[numpy.typing.NDArray[numpy.float64], "[3, 3]"]:
        """
        3x3 covariance, m^2
        """
    @cov_m2.setter
    def cov_m2(self, arg0: typing.Annotated[numpy.typing.ArrayLike, numpy.float64, "[3, 3]"]) -> None:
        ...
    @property
    def d_p_d_attitude(self) -> typing.Annotated[numpy.typing.NDArray[numpy.float64], "[3, 3]"]:
        """
        sensitivity, m/rad
        """
    @d_p_d_attitude.setter
    def d_p_d_attitude(self, arg0: typing.Annotated[numpy.typing.ArrayLike, numpy.float64, "[3, 3]"]) -> None:
        ...
    @property
    def fit_chi2(self) -> float:
        """
        fit residual (2 dof)
        """
    @fit_chi2.setter
    def fit_chi2(self, arg0: typing.SupportsFloat | typing.SupportsIndex) -> None:
        ...
    @property
    def iterations(self) -> int:
        ...
    @iterations.setter
    def iterations(self, arg0: typing.SupportsInt | typing.SupportsIndex) -> None:
        ...
    @property
    def level(self) -> LevelCircle:
        """
        the de-rotated ring
        """
    @level.setter
    def level(self, arg0: LevelCircle) -> None:
        ...
    @property
    def p_cam_deck_w_m(self) -> typing.Annotated[numpy.typing.NDArray[numpy.float64], "[3, 1]"]:
        """
        deck - camera, world, m
        """
    @p_cam_deck_w_m.setter
    def p_cam_deck_w_m(self, arg0: typing.Annotated[numpy.typing.ArrayLike, numpy.float64, "[3, 1]"]) -> None:
        ...
class DeckEstimatorParams:
    """
    Deck estimator settings.
    """
    __hash__: typing.ClassVar[None] = None
    _fields: typing.ClassVar[tuple] = ('K', 'ring_radius_m', 't_body_cam_m', 'ellipse_noise', 'fix_method', 'attitude_sigma_rad', 'attitude_bias_sigma_rad', 'attitude_bias_tau_s', 'laser_sigma_m', 'laser_max_offset_m', 'accel_sigma_m_s2', 'vertical_accel_sigma_m_s2', 'accel_tau_s', 'odom_velocity_sigma_m_s', 'odom_velocity_tau_s', 'init_velocity_sigma_m_s', 'init_accel_sigma_m_s2', 'gate_fix_chi2', 'gate_bearing_chi2', 'gate_laser_chi2', 'max_rejected_fixes', 'keep_velocity_on_reacquire', 'max_coast_s', 'max_dt_s')
    ellipse_noise: EllipseNoiseParams
    fix_method: DeckFixMethod
    keep_velocity_on_reacquire: bool
    def __copy__(self) -> DeckEstimatorParams:
        ...
    def __deepcopy__(self, memo: typing.Any) -> DeckEstimatorParams:
        ...
    def __eq__(self, other: typing.Any) -> typing.Any:
        ...
    def __init__(self, K: deck._deck.CameraIntrinsics = ..., ring_radius_m: float = ..., t_body_cam_m: typing.Annotated[numpy.typing.NDArray[numpy.float64], "[3, 1]"] = ..., ellipse_noise: typing.Any = ..., fix_method: typing.Any = ..., attitude_sigma_rad: typing.Annotated[numpy.typing.NDArray[numpy.float64], "[3, 1]"] = ..., attitude_bias_sigma_rad: typing.Annotated[numpy.typing.NDArray[numpy.float64], "[3, 1]"] = ..., attitude_bias_tau_s: float = ..., laser_sigma_m: float = ..., laser_max_offset_m: float = ..., accel_sigma_m_s2: float = ..., vertical_accel_sigma_m_s2: float = ..., accel_tau_s: float = ..., odom_velocity_sigma_m_s: float = ..., odom_velocity_tau_s: float = ..., init_velocity_sigma_m_s: float = ..., init_accel_sigma_m_s2: float = ..., gate_fix_chi2: float = ..., gate_bearing_chi2: float = ..., gate_laser_chi2: float = ..., max_rejected_fixes: int = ..., keep_velocity_on_reacquire: typing.Any = ..., max_coast_s: float = ..., max_dt_s: float = ...) -> None:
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
    def K(self) -> deck._deck.CameraIntrinsics:
        """
        camera intrinsics
        """
    @K.setter
    def K(self, arg0: deck._deck.CameraIntrinsics) -> None:
        ...
    @property
    def accel_sigma_m_s2(self) -> float:
        """
        m/s^2
        """
    @accel_sigma_m_s2.setter
    def accel_sigma_m_s2(self, arg0: typing.SupportsFloat | typing.SupportsIndex) -> None:
        ...
    @property
    def accel_tau_s(self) -> float:
        """
        s
        """
    @accel_tau_s.setter
    def accel_tau_s(self, arg0: typing.SupportsFloat | typing.SupportsIndex) -> None:
        ...
    @property
    def attitude_bias_sigma_rad(self) -> typing.Annotated[numpy.typing.NDArray[numpy.float64], "[3, 1]"]:
        """
        slowly varying attitude error (a state), rad
        """
    @attitude_bias_sigma_rad.setter
    def attitude_bias_sigma_rad(self, arg0: typing.Annotated[numpy.typing.ArrayLike, numpy.float64, "[3, 1]"]) -> None:
        ...
    @property
    def attitude_bias_tau_s(self) -> float:
        """
        s
        """
    @attitude_bias_tau_s.setter
    def attitude_bias_tau_s(self, arg0: typing.SupportsFloat | typing.SupportsIndex) -> None:
        ...
    @property
    def attitude_sigma_rad(self) -> typing.Annotated[numpy.typing.NDArray[numpy.float64], "[3, 1]"]:
        """
        white attitude error about world x, y, z, rad
        """
    @attitude_sigma_rad.setter
    def attitude_sigma_rad(self, arg0: typing.Annotated[numpy.typing.ArrayLike, numpy.float64, "[3, 1]"]) -> None:
        ...
    @property
    def gate_bearing_chi2(self) -> float:
        """
        2 dof
        """
    @gate_bearing_chi2.setter
    def gate_bearing_chi2(self, arg0: typing.SupportsFloat | typing.SupportsIndex) -> None:
        ...
    @property
    def gate_fix_chi2(self) -> float:
        """
        3 dof
        """
    @gate_fix_chi2.setter
    def gate_fix_chi2(self, arg0: typing.SupportsFloat | typing.SupportsIndex) -> None:
        ...
    @property
    def gate_laser_chi2(self) -> float:
        """
        1 dof
        """
    @gate_laser_chi2.setter
    def gate_laser_chi2(self, arg0: typing.SupportsFloat | typing.SupportsIndex) -> None:
        ...
    @property
    def init_accel_sigma_m_s2(self) -> float:
        ...
    @init_accel_sigma_m_s2.setter
    def init_accel_sigma_m_s2(self, arg0: typing.SupportsFloat | typing.SupportsIndex) -> None:
        ...
    @property
    def init_velocity_sigma_m_s(self) -> float:
        ...
    @init_velocity_sigma_m_s.setter
    def init_velocity_sigma_m_s(self, arg0: typing.SupportsFloat | typing.SupportsIndex) -> None:
        ...
    @property
    def laser_max_offset_m(self) -> float:
        """
        m
        """
    @laser_max_offset_m.setter
    def laser_max_offset_m(self, arg0: typing.SupportsFloat | typing.SupportsIndex) -> None:
        ...
    @property
    def laser_sigma_m(self) -> float:
        """
        m
        """
    @laser_sigma_m.setter
    def laser_sigma_m(self, arg0: typing.SupportsFloat | typing.SupportsIndex) -> None:
        ...
    @property
    def max_coast_s(self) -> float:
        """
        s
        """
    @max_coast_s.setter
    def max_coast_s(self, arg0: typing.SupportsFloat | typing.SupportsIndex) -> None:
        ...
    @property
    def max_dt_s(self) -> float:
        """
        s
        """
    @max_dt_s.setter
    def max_dt_s(self, arg0: typing.SupportsFloat | typing.SupportsIndex) -> None:
        ...
    @property
    def max_rejected_fixes(self) -> int:
        ...
    @max_rejected_fixes.setter
    def max_rejected_fixes(self, arg0: typing.SupportsInt | typing.SupportsIndex) -> None:
        ...
    @property
    def odom_velocity_sigma_m_s(self) -> float:
        ...
    @odom_velocity_sigma_m_s.setter
    def odom_velocity_sigma_m_s(self, arg0: typing.SupportsFloat | typing.SupportsIndex) -> None:
        ...
    @property
    def odom_velocity_tau_s(self) -> float:
        """
        s
        """
    @odom_velocity_tau_s.setter
    def odom_velocity_tau_s(self, arg0: typing.SupportsFloat | typing.SupportsIndex) -> None:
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
        lever arm, body, m
        """
    @t_body_cam_m.setter
    def t_body_cam_m(self, arg0: typing.Annotated[numpy.typing.ArrayLike, numpy.float64, "[3, 1]"]) -> None:
        ...
    @property
    def vertical_accel_sigma_m_s2(self) -> float:
        """
        m/s^2
        """
    @vertical_accel_sigma_m_s2.setter
    def vertical_accel_sigma_m_s2(self, arg0: typing.SupportsFloat | typing.SupportsIndex) -> None:
        ...
class EstimatorUpdate:
    """
    Outcome of one update.
    
    Members:
    
      ACCEPTED
    
      INITIALIZED
    
      REINITIALIZED
    
      GATED
    
      NOT_INITIALIZED
    
      OUT_OF_DECK
    
      INVALID_INPUT
    """
    ACCEPTED: typing.ClassVar[EstimatorUpdate]
    GATED: typing.ClassVar[EstimatorUpdate]
    INITIALIZED: typing.ClassVar[EstimatorUpdate]
    INVALID_INPUT: typing.ClassVar[EstimatorUpdate]
    NOT_INITIALIZED: typing.ClassVar[EstimatorUpdate]
    OUT_OF_DECK: typing.ClassVar[EstimatorUpdate]
    REINITIALIZED: typing.ClassVar[EstimatorUpdate]
    __members__: typing.ClassVar[dict[str, EstimatorUpdate]]
    @typing.overload
    def __eq__(self, other: EstimatorUpdate) -> bool:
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
    def __ne__(self, other: EstimatorUpdate) -> bool:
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
class EstimatorUpdateResult:
    """
    """
    __hash__: typing.ClassVar[None] = None
    _fields: typing.ClassVar[tuple] = ('status', 'nis', 'dof')
    status: EstimatorUpdate
    def __copy__(self) -> EstimatorUpdateResult:
        ...
    def __deepcopy__(self, memo: typing.Any) -> EstimatorUpdateResult:
        ...
    def __eq__(self, other: typing.Any) -> typing.Any:
        ...
    def __init__(self, status: typing.Any = ..., nis: float = ..., dof: int = ...) -> None:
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
    def used(self) -> bool:
        ...
    @property
    def dof(self) -> int:
        ...
    @dof.setter
    def dof(self, arg0: typing.SupportsInt | typing.SupportsIndex) -> None:
        ...
    @property
    def nis(self) -> float:
        """
        normalised innovation squared
        """
    @nis.setter
    def nis(self, arg0: typing.SupportsFloat | typing.SupportsIndex) -> None:
        ...
class DeckEstimate:
    """
    The estimate at one time.
    """
    __hash__: typing.ClassVar[None] = None
    _fields: typing.ClassVar[tuple] = ('initialized', 'valid', 't_s', 'p_rel_w_m', 'v_deck_w_m_s', 'a_deck_w_m_s2', 'v_rel_w_m_s', 'covariance', 'attitude_bias_rad', 'attitude_bias_sigma_rad', 'tracked_s', 'since_vision_s')
    initialized: bool
    def __copy__(self) -> DeckEstimate:
        ...
    def __deepcopy__(self, memo: typing.Any) -> DeckEstimate:
        ...
    def __eq__(self, other: typing.Any) -> typing.Any:
        ...
    def __init__(self, initialized: typing.Any = ..., valid: bool = ..., t_s: float = ..., p_rel_w_m: typing.Annotated[numpy.typing.NDArray[numpy.float64], "[3, 1]"] = ..., v_deck_w_m_s: typing.Annotated[numpy.typing.NDArray[numpy.float64], "[3, 1]"] = ..., a_deck_w_m_s2: typing.Annotated[numpy.typing.NDArray[numpy.float64], "[3, 1]"] = ..., v_rel_w_m_s: typing.Annotated[numpy.typing.NDArray[numpy.float64], "[3, 1]"] = ..., covariance: typing.Annotated[numpy.typing.NDArray[numpy.float64], "[9, 9]"] = ..., attitude_bias_rad: typing.Annotated[numpy.typing.NDArray[numpy.float64], "[3, 1]"] = ..., attitude_bias_sigma_rad: typing.Annotated[numpy.typing.NDArray[numpy.float64], "[3, 1]"] = ..., tracked_s: float = ..., since_vision_s: float = ...) -> None:
        """
        Fields by position (declaration order) or keyword; the others keep their documented defaults.
        """
    def __reduce__(self) -> tuple[type, tuple]:
        ...
    def __repr__(self) -> str:
        ...
    def height_above_deck_m(self) -> float:
        ...
    def position_sigma_m(self) -> float:
        ...
    def to_dict(self) -> dict:
        """
        The fields as a dict (nested structs as dicts); `Type(**d)` rebuilds it.
        """
    def velocity_sigma_m_s(self) -> float:
        ...
    @property
    def a_deck_w_m_s2(self) -> typing.Annotated[numpy.typing.NDArray[numpy.float64], "[3, 1]"]:
        """
        world, m/s^2
        """
    @a_deck_w_m_s2.setter
    def a_deck_w_m_s2(self, arg0: typing.Annotated[numpy.typing.ArrayLike, numpy.float64, "[3, 1]"]) -> None:
        ...
    @property
    def attitude_bias_rad(self) -> typing.Annotated[numpy.typing.NDArray[numpy.float64], "[3, 1]"]:
        ...
    @attitude_bias_rad.setter
    def attitude_bias_rad(self, arg0: typing.Annotated[numpy.typing.ArrayLike, numpy.float64, "[3, 1]"]) -> None:
        ...
    @property
    def attitude_bias_sigma_rad(self) -> typing.Annotated[numpy.typing.NDArray[numpy.float64], "[3, 1]"]:
        ...
    @attitude_bias_sigma_rad.setter
    def attitude_bias_sigma_rad(self, arg0: typing.Annotated[numpy.typing.ArrayLike, numpy.float64, "[3, 1]"]) -> None:
        ...
    @property
    def covariance(self) -> typing.Annotated[numpy.typing.NDArray[numpy.float64], "[9, 9]"]:
        """
        9x9 of (p, v, a)
        """
    @covariance.setter
    def covariance(self, arg0: typing.Annotated[numpy.typing.ArrayLike, numpy.float64, "[9, 9]"]) -> None:
        ...
    @property
    def p_rel_w_m(self) -> typing.Annotated[numpy.typing.NDArray[numpy.float64], "[3, 1]"]:
        """
        deck - UAV, world, m
        """
    @p_rel_w_m.setter
    def p_rel_w_m(self, arg0: typing.Annotated[numpy.typing.ArrayLike, numpy.float64, "[3, 1]"]) -> None:
        ...
    @property
    def since_vision_s(self) -> float:
        ...
    @since_vision_s.setter
    def since_vision_s(self, arg0: typing.SupportsFloat | typing.SupportsIndex) -> None:
        ...
    @property
    def t_s(self) -> float:
        ...
    @t_s.setter
    def t_s(self, arg0: typing.SupportsFloat | typing.SupportsIndex) -> None:
        ...
    @property
    def tracked_s(self) -> float:
        ...
    @tracked_s.setter
    def tracked_s(self, arg0: typing.SupportsFloat | typing.SupportsIndex) -> None:
        ...
    @property
    def v_deck_w_m_s(self) -> typing.Annotated[numpy.typing.NDArray[numpy.float64], "[3, 1]"]:
        """
        world, m/s
        """
    @v_deck_w_m_s.setter
    def v_deck_w_m_s(self, arg0: typing.Annotated[numpy.typing.ArrayLike, numpy.float64, "[3, 1]"]) -> None:
        ...
    @property
    def v_rel_w_m_s(self) -> typing.Annotated[numpy.typing.NDArray[numpy.float64], "[3, 1]"]:
        """
        deck - UAV velocity
        """
    @v_rel_w_m_s.setter
    def v_rel_w_m_s(self, arg0: typing.Annotated[numpy.typing.ArrayLike, numpy.float64, "[3, 1]"]) -> None:
        ...
    @property
    def valid(self) -> bool:
        """
        vision within max_coast_s
        """
    @valid.setter
    def valid(self, arg0: bool) -> None:
        ...
class DeckEstimatorCounters:
    """
    """
    __hash__: typing.ClassVar[None] = None
    _fields: typing.ClassVar[tuple] = ('predictions', 'fixes', 'fixes_gated', 'centers', 'centers_gated', 'lasers', 'lasers_gated', 'lasers_off_deck', 'initializations', 'reinitializations', 'invalid_inputs')
    def __copy__(self) -> DeckEstimatorCounters:
        ...
    def __deepcopy__(self, memo: typing.Any) -> DeckEstimatorCounters:
        ...
    def __eq__(self, other: typing.Any) -> typing.Any:
        ...
    def __init__(self, predictions: int = ..., fixes: int = ..., fixes_gated: int = ..., centers: int = ..., centers_gated: int = ..., lasers: int = ..., lasers_gated: int = ..., lasers_off_deck: int = ..., initializations: int = ..., reinitializations: int = ..., invalid_inputs: int = ...) -> None:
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
    def centers(self) -> int:
        ...
    @centers.setter
    def centers(self, arg0: typing.SupportsInt | typing.SupportsIndex) -> None:
        ...
    @property
    def centers_gated(self) -> int:
        ...
    @centers_gated.setter
    def centers_gated(self, arg0: typing.SupportsInt | typing.SupportsIndex) -> None:
        ...
    @property
    def fixes(self) -> int:
        ...
    @fixes.setter
    def fixes(self, arg0: typing.SupportsInt | typing.SupportsIndex) -> None:
        ...
    @property
    def fixes_gated(self) -> int:
        ...
    @fixes_gated.setter
    def fixes_gated(self, arg0: typing.SupportsInt | typing.SupportsIndex) -> None:
        ...
    @property
    def initializations(self) -> int:
        ...
    @initializations.setter
    def initializations(self, arg0: typing.SupportsInt | typing.SupportsIndex) -> None:
        ...
    @property
    def invalid_inputs(self) -> int:
        ...
    @invalid_inputs.setter
    def invalid_inputs(self, arg0: typing.SupportsInt | typing.SupportsIndex) -> None:
        ...
    @property
    def lasers(self) -> int:
        ...
    @lasers.setter
    def lasers(self, arg0: typing.SupportsInt | typing.SupportsIndex) -> None:
        ...
    @property
    def lasers_gated(self) -> int:
        ...
    @lasers_gated.setter
    def lasers_gated(self, arg0: typing.SupportsInt | typing.SupportsIndex) -> None:
        ...
    @property
    def lasers_off_deck(self) -> int:
        ...
    @lasers_off_deck.setter
    def lasers_off_deck(self, arg0: typing.SupportsInt | typing.SupportsIndex) -> None:
        ...
    @property
    def predictions(self) -> int:
        ...
    @predictions.setter
    def predictions(self, arg0: typing.SupportsInt | typing.SupportsIndex) -> None:
        ...
    @property
    def reinitializations(self) -> int:
        ...
    @reinitializations.setter
    def reinitializations(self, arg0: typing.SupportsInt | typing.SupportsIndex) -> None:
        ...
class DeckEstimator:
    """
    Deck position/velocity/acceleration relative to the UAV (Kalman).
    """
    def __init__(self, params: DeckEstimatorParams = ...) -> None:
        ...
    def clear_velocity_prior(self) -> None:
        ...
    def estimate(self) -> DeckEstimate:
        ...
    def predict(self, t_s: typing.SupportsFloat | typing.SupportsIndex, v_uav_w_m_s: typing.Annotated[numpy.typing.ArrayLike, numpy.float64, "[3, 1]"]) -> bool:
        ...
    def predict_at(self, t_s: typing.SupportsFloat | typing.SupportsIndex, v_uav_w_m_s: typing.Annotated[numpy.typing.ArrayLike, numpy.float64, "[3, 1]"]) -> DeckEstimate:
        ...
    def reset(self) -> None:
        ...
    def set_velocity_prior(self, v_w_m_s: typing.Annotated[numpy.typing.ArrayLike, numpy.float64, "[3, 1]"], sigma_m_s: typing.SupportsFloat | typing.SupportsIndex) -> None:
        ...
    def update_center(self, u_px: typing.SupportsFloat | typing.SupportsIndex, v_px: typing.SupportsFloat | typing.SupportsIndex, sigma_px: typing.SupportsFloat | typing.SupportsIndex, R_w_cam: typing.Annotated[numpy.typing.ArrayLike, numpy.float64, "[3, 3]"], R_w_body: typing.Annotated[numpy.typing.ArrayLike, numpy.float64, "[3, 3]"]) -> EstimatorUpdateResult:
        ...
    def update_ellipse(self, ellipse_px: deck._deck.Ellipse, visible_fraction: typing.SupportsFloat | typing.SupportsIndex, R_w_cam: typing.Annotated[numpy.typing.ArrayLike, numpy.float64, "[3, 3]"], R_w_body: typing.Annotated[numpy.typing.ArrayLike, numpy.float64, "[3, 3]"]) -> EstimatorUpdateResult:
        """
        Ring update with the noise model's covariance.
        """
    def update_ellipse_cov(self, ellipse_px: deck._deck.Ellipse, cov_px: typing.Annotated[numpy.typing.ArrayLike, numpy.float64, "[5, 5]"], R_w_cam: typing.Annotated[numpy.typing.ArrayLike, numpy.float64, "[3, 3]"], R_w_body: typing.Annotated[numpy.typing.ArrayLike, numpy.float64, "[3, 3]"]) -> EstimatorUpdateResult:
        """
        Ring update with a given 5x5 covariance.
        """
    def update_nadir_range(self, range_m: typing.SupportsFloat | typing.SupportsIndex, R_w_body: typing.Annotated[numpy.typing.ArrayLike, numpy.float64, "[3, 3]"]) -> EstimatorUpdateResult:
        ...
    @property
    def counters(self) -> DeckEstimatorCounters:
        ...
    @property
    def initialized(self) -> bool:
        ...
    @property
    def params(self) -> DeckEstimatorParams:
        ...
def body_attitude(roll_rad: typing.SupportsFloat | typing.SupportsIndex, pitch_rad: typing.SupportsFloat | typing.SupportsIndex, yaw_rad: typing.SupportsFloat | typing.SupportsIndex) -> typing.Annotated[numpy.typing.NDArray[numpy.float64], "[3, 3]"]:
    """
    R_w_body (3x3) of an FRD body from z-y-x Euler angles.
    """
def camera_attitude(R_w_body: typing.Annotated[numpy.typing.ArrayLike, numpy.float64, "[3, 3]"], joint: deck._deck.servo.GimbalAngles) -> typing.Annotated[numpy.typing.NDArray[numpy.float64], "[3, 3]"]:
    """
    R_w_cam for gimbal joint angles relative to the airframe (GimbalAngles).
    """
def deck_fix_from_ellipse(ellipse_px: deck._deck.Ellipse, cov_px: typing.Annotated[numpy.typing.ArrayLike, numpy.float64, "[5, 5]"], K: deck._deck.CameraIntrinsics, R_w_cam: typing.Annotated[numpy.typing.ArrayLike, numpy.float64, "[3, 3]"], attitude_sigma_rad: typing.Annotated[numpy.typing.ArrayLike, numpy.float64, "[3, 1]"], ring_radius_m: typing.SupportsFloat | typing.SupportsIndex, method: DeckFixMethod = ...) -> DeckFix:
    """
    One fix (ok False on failure).
    """
def derotate_ellipse(ellipse_px: deck._deck.Ellipse, K: deck._deck.CameraIntrinsics, R_w_cam: typing.Annotated[numpy.typing.ArrayLike, numpy.float64, "[3, 3]"]) -> LevelCircle | None:
    """
    The ellipse de-rotated into the level camera; None when it cannot be.
    """
def ellipse_noise_covariance(ellipse_px: deck._deck.Ellipse, params: EllipseNoiseParams, visible_fraction: typing.SupportsFloat | typing.SupportsIndex = 1.0) -> typing.Annotated[numpy.typing.NDArray[numpy.float64], "[5, 5]"]:
    """
    5x5 covariance of (cx, cy, a, b, theta) under the noise model.
    """
def project_level_circle(p_cam_circle_w_m: typing.Annotated[numpy.typing.ArrayLike, numpy.float64, "[3, 1]"], r_m: typing.SupportsFloat | typing.SupportsIndex, K: deck._deck.CameraIntrinsics, R_w_cam: typing.Annotated[numpy.typing.ArrayLike, numpy.float64, "[3, 3]"]) -> deck._deck.Ellipse | None:
    """
    Image (px) of a level circle; None when not wholly in front of the camera.
    """
