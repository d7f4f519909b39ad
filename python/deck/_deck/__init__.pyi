"""
Private compiled module of the `deck` package (import `deck` instead). C++17 library for finding, tracking and landing on the MBZIRC deck.
"""
from __future__ import annotations
import collections.abc
import numpy
import numpy.typing
import typing
from . import servo
from . import mission
from . import estimate
from . import guidance
from . import synth
from . import sim
__all__: list[str] = ['ANNOTATION_FILE', 'AnnotatedEllipse', 'ArcParams', 'Box', 'CameraIntrinsics', 'CameraModel', 'CenterCandidate', 'CenterSource', 'CirclePoseSolution', 'CloseRangeEstimate', 'Conic', 'Dataset', 'DeckDetection', 'DeckDetector', 'DeckDetectorParams', 'DeckPattern', 'DeckPose', 'DeckPoseParams', 'DeckTracker', 'DeckTrackerParams', 'DeckVerification', 'DeckVerifier', 'DecodeReport', 'DetectionStats', 'DistortionModel', 'EVAL_COLUMNS', 'EdgeParams', 'EdgePolarity', 'Ellipse', 'EllipseDetector', 'EllipseDetectorParams', 'EllipseFilterParams', 'EllipseRefiner', 'EllipseRefinerParams', 'EvalRecord', 'FitParams', 'FrameEntry', 'FrameError', 'FrameInput', 'FrameOutcome', 'GroupParams', 'LatencySummary', 'MatchResult', 'MatchRule', 'MetricRecord', 'Metrics', 'MetricsAccumulator', 'OutcomeKind', 'Polarity', 'PoseAmbiguity', 'Problem', 'RUN_COLUMNS', 'RectI', 'RefineSummary', 'RobustLoss', 'RunRecord', 'RunSummary', 'ScoredEllipse', 'Sequence', 'TrackStatus', 'TrackedDeck', 'TrackerCounters', 'Truth', 'ValidationParams', 'VerifyParams', 'VideoReader', 'camera_info_yaml', 'camera_model_from_camera_info', 'classify', 'csv_header', 'csv_row', 'dataset_dir_from_env', 'decode_gray', 'estimate', 'estimate_deck_pose', 'explain_mismatch', 'explain_outcome', 'frame_error_name', 'from_annotation', 'guidance', 'imdecode', 'imread', 'inside_image', 'is_image_file', 'json_fields', 'load_camera_model', 'load_dataset', 'load_gray', 'load_sequence', 'looks_like_video', 'match_ellipses', 'mission', 'natural_sort', 'parse_annotations', 'read_annotations', 'save_camera_model', 'servo', 'signed_distance_to_ellipse', 'sim', 'solve_circle_pose', 'summarize_latency', 'synth', 'to_annotation', 'to_gray', 'visible_fraction']
class Ellipse:
    """
    An ellipse in image pixels (x right, y down). `a` is the semi-axis along `theta_rad` (from +x towards +y, clockwise on screen), `b` the one across it. No ordering of a and b is implied.
    """
    __hash__: typing.ClassVar[None] = None
    _fields: typing.ClassVar[tuple] = ('cx', 'cy', 'a', 'b', 'theta_rad')
    @staticmethod
    def from_array(values: typing.Annotated[numpy.typing.ArrayLike, numpy.float64]) -> Ellipse:
        """
        Ellipse from [cx, cy, a, b, theta_rad].
        """
    def __copy__(self) -> Ellipse:
        ...
    def __deepcopy__(self, memo: typing.Any) -> Ellipse:
        ...
    def __eq__(self, other: typing.Any) -> typing.Any:
        ...
    def __init__(self, cx: float = ..., cy: float = ..., a: float = ..., b: float = ..., theta_rad: float = ...) -> None:
        """
        Fields by position (declaration order) or keyword; the others keep their documented defaults.
        """
    def __reduce__(self) -> tuple[type, tuple]:
        ...
    def __repr__(self) -> str:
        ...
    def bounding_box(self) -> Box:
        """
        Axis-aligned bounding box, px.
        """
    def canonical(self) -> Ellipse:
        """
        Same ellipse with a >= b, theta in [0, pi).
        """
    def inside_image(self, width: typing.SupportsInt | typing.SupportsIndex, height: typing.SupportsInt | typing.SupportsIndex) -> bool:
        """
        True when the ellipse lies wholly inside a width x height image.
        """
    def is_valid(self) -> bool:
        """
        True when finite with both semi-axes positive.
        """
    def normalized_radius(self, x: typing.SupportsFloat | typing.SupportsIndex, y: typing.SupportsFloat | typing.SupportsIndex) -> float:
        """
        1 on the ellipse, < 1 inside.
        """
    def point_at(self, t: typing.SupportsFloat | typing.SupportsIndex) -> tuple[float, float]:
        """
        Point (x, y) on the ellipse at parameter t, rad.
        """
    def points(self, n: typing.SupportsInt | typing.SupportsIndex = 128) -> numpy.typing.NDArray[numpy.float64]:
        """
        n points evenly spaced in the parameter, as an (n, 2) array.
        """
    def scaled(self, s: typing.SupportsFloat | typing.SupportsIndex) -> Ellipse:
        """
        Same ellipse scaled about its centre.
        """
    def to_annotation(self) -> AnnotatedEllipse:
        """
        The annotation convention (full axes, degrees), as the MBZIRC files.
        """
    def to_array(self) -> numpy.typing.NDArray[numpy.float64]:
        """
        numpy array [cx, cy, a, b, theta_rad].
        """
    def to_conic(self) -> Conic:
        """
        Conic coefficients A x^2 + B xy + C y^2 + D x + E y + F.
        """
    def to_dict(self) -> dict:
        """
        The fields as a dict (nested structs as dicts); `Type(**d)` rebuilds it.
        """
    @property
    def a(self) -> float:
        """
        semi-axis along theta_rad, px
        """
    @a.setter
    def a(self, arg0: typing.SupportsFloat | typing.SupportsIndex) -> None:
        ...
    @property
    def b(self) -> float:
        """
        semi-axis across theta_rad, px
        """
    @b.setter
    def b(self, arg0: typing.SupportsFloat | typing.SupportsIndex) -> None:
        ...
    @property
    def cx(self) -> float:
        """
        centre x, px
        """
    @cx.setter
    def cx(self, arg0: typing.SupportsFloat | typing.SupportsIndex) -> None:
        ...
    @property
    def cy(self) -> float:
        """
        centre y, px
        """
    @cy.setter
    def cy(self, arg0: typing.SupportsFloat | typing.SupportsIndex) -> None:
        ...
    @property
    def theta_rad(self) -> float:
        """
        orientation of axis a, rad
        """
    @theta_rad.setter
    def theta_rad(self, arg0: typing.SupportsFloat | typing.SupportsIndex) -> None:
        ...
class Box:
    """
    Axis-aligned box, px.
    """
    __hash__: typing.ClassVar[None] = None
    _fields: typing.ClassVar[tuple] = ('x0', 'y0', 'x1', 'y1')
    def __copy__(self) -> Box:
        ...
    def __deepcopy__(self, memo: typing.Any) -> Box:
        ...
    def __eq__(self, other: typing.Any) -> typing.Any:
        ...
    def __init__(self, x0: float = ..., y0: float = ..., x1: float = ..., y1: float = ...) -> None:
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
    def x0(self) -> float:
        """
        left, px
        """
    @x0.setter
    def x0(self, arg0: typing.SupportsFloat | typing.SupportsIndex) -> None:
        ...
    @property
    def x1(self) -> float:
        """
        right, px
        """
    @x1.setter
    def x1(self, arg0: typing.SupportsFloat | typing.SupportsIndex) -> None:
        ...
    @property
    def y0(self) -> float:
        """
        top, px
        """
    @y0.setter
    def y0(self, arg0: typing.SupportsFloat | typing.SupportsIndex) -> None:
        ...
    @property
    def y1(self) -> float:
        """
        bottom, px
        """
    @y1.setter
    def y1(self, arg0: typing.SupportsFloat | typing.SupportsIndex) -> None:
        ...
class AnnotatedEllipse:
    """
    The annotation convention: an OpenCV RotatedRect as cv.fitEllipse returns it. Full axis lengths in px, angle in degrees (image y down); width is the axis along angle.
    """
    __hash__: typing.ClassVar[None] = None
    _fields: typing.ClassVar[tuple] = ('cx', 'cy', 'width', 'height', 'angle_deg')
    def __copy__(self) -> AnnotatedEllipse:
        ...
    def __deepcopy__(self, memo: typing.Any) -> AnnotatedEllipse:
        ...
    def __eq__(self, other: typing.Any) -> typing.Any:
        ...
    def __init__(self, cx: float = ..., cy: float = ..., width: float = ..., height: float = ..., angle_deg: float = ...) -> None:
        """
        Fields by position (declaration order) or keyword; the others keep their documented defaults.
        """
    def __reduce__(self) -> tuple[type, tuple]:
        ...
    def __repr__(self) -> str:
        ...
    def normalized(self) -> AnnotatedEllipse:
        """
        Same ellipse with width <= height and angle in [0, 180).
        """
    def to_array(self) -> numpy.typing.NDArray[numpy.float64]:
        """
        numpy array [cx, cy, width, height, angle_deg].
        """
    def to_dict(self) -> dict:
        """
        The fields as a dict (nested structs as dicts); `Type(**d)` rebuilds it.
        """
    def to_ellipse(self) -> Ellipse:
        """
        The same ellipse as an `Ellipse` (semi-axes, rad).
        """
    @property
    def angle_deg(self) -> float:
        """
        angle of the width axis, deg
        """
    @angle_deg.setter
    def angle_deg(self, arg0: typing.SupportsFloat | typing.SupportsIndex) -> None:
        ...
    @property
    def cx(self) -> float:
        """
        centre x, px
        """
    @cx.setter
    def cx(self, arg0: typing.SupportsFloat | typing.SupportsIndex) -> None:
        ...
    @property
    def cy(self) -> float:
        """
        centre y, px
        """
    @cy.setter
    def cy(self, arg0: typing.SupportsFloat | typing.SupportsIndex) -> None:
        ...
    @property
    def height(self) -> float:
        """
        full axis across angle_deg, px
        """
    @height.setter
    def height(self, arg0: typing.SupportsFloat | typing.SupportsIndex) -> None:
        ...
    @property
    def width(self) -> float:
        """
        full axis along angle_deg, px
        """
    @width.setter
    def width(self, arg0: typing.SupportsFloat | typing.SupportsIndex) -> None:
        ...
class Conic:
    """
    A x^2 + B x y + C y^2 + D x + E y + F = 0.
    """
    __hash__: typing.ClassVar[None] = None
    _fields: typing.ClassVar[tuple] = ('A', 'B', 'C', 'D', 'E', 'F')
    def __copy__(self) -> Conic:
        ...
    def __deepcopy__(self, memo: typing.Any) -> Conic:
        ...
    def __eq__(self, other: typing.Any) -> typing.Any:
        ...
    def __init__(self, A: float = ..., B: float = ..., C: float = ..., D: float = ..., E: float = ..., F: float = ...) -> None:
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
    def to_ellipse(self) -> Ellipse | None:
        """
        The ellipse, or None when the conic is not a real ellipse.
        """
    def to_matrix(self) -> numpy.typing.NDArray[numpy.float64]:
        """
        Symmetric 3x3 matrix of the conic (p^T M p = 0 for p = (x, y, 1)).
        """
    @property
    def A(self) -> float:
        ...
    @A.setter
    def A(self, arg0: typing.SupportsFloat | typing.SupportsIndex) -> None:
        ...
    @property
    def B(self) -> float:
        ...
    @B.setter
    def B(self, arg0: typing.SupportsFloat | typing.SupportsIndex) -> None:
        ...
    @property
    def C(self) -> float:
        ...
    @C.setter
    def C(self, arg0: typing.SupportsFloat | typing.SupportsIndex) -> None:
        ...
    @property
    def D(self) -> float:
        ...
    @D.setter
    def D(self, arg0: typing.SupportsFloat | typing.SupportsIndex) -> None:
        ...
    @property
    def E(self) -> float:
        ...
    @E.setter
    def E(self, arg0: typing.SupportsFloat | typing.SupportsIndex) -> None:
        ...
    @property
    def F(self) -> float:
        ...
    @F.setter
    def F(self, arg0: typing.SupportsFloat | typing.SupportsIndex) -> None:
        ...
class RectI:
    """
    Integer pixel rectangle, half-open: [x, x+width) x [y, y+height).
    """
    __hash__: typing.ClassVar[None] = None
    _fields: typing.ClassVar[tuple] = ('x', 'y', 'width', 'height')
    def __copy__(self) -> RectI:
        ...
    def __deepcopy__(self, memo: typing.Any) -> RectI:
        ...
    def __eq__(self, other: typing.Any) -> typing.Any:
        ...
    def __init__(self, x: int = ..., y: int = ..., width: int = ..., height: int = ...) -> None:
        """
        Fields by position (declaration order) or keyword; the others keep their documented defaults.
        """
    def __reduce__(self) -> tuple[type, tuple]:
        ...
    def __repr__(self) -> str:
        ...
    def empty(self) -> bool:
        """
        True when width or height is not positive.
        """
    def to_dict(self) -> dict:
        """
        The fields as a dict (nested structs as dicts); `Type(**d)` rebuilds it.
        """
    @property
    def height(self) -> int:
        """
        px
        """
    @height.setter
    def height(self, arg0: typing.SupportsInt | typing.SupportsIndex) -> None:
        ...
    @property
    def width(self) -> int:
        """
        px
        """
    @width.setter
    def width(self, arg0: typing.SupportsInt | typing.SupportsIndex) -> None:
        ...
    @property
    def x(self) -> int:
        """
        left, px
        """
    @x.setter
    def x(self, arg0: typing.SupportsInt | typing.SupportsIndex) -> None:
        ...
    @property
    def y(self) -> int:
        """
        top, px
        """
    @y.setter
    def y(self, arg0: typing.SupportsInt | typing.SupportsIndex) -> None:
        ...
class CameraIntrinsics:
    """
    Pinhole intrinsics of an undistorted image (px; x right, y down).
    """
    __hash__: typing.ClassVar[None] = None
    _fields: typing.ClassVar[tuple] = ('fx', 'fy', 'cx', 'cy', 'width', 'height')
    def __copy__(self) -> CameraIntrinsics:
        ...
    def __deepcopy__(self, memo: typing.Any) -> CameraIntrinsics:
        ...
    def __eq__(self, other: typing.Any) -> typing.Any:
        ...
    def __init__(self, fx: float = ..., fy: float = ..., cx: float = ..., cy: float = ..., width: int = ..., height: int = ...) -> None:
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
    def matrix(self) -> numpy.typing.NDArray[numpy.float64]:
        """
        The 3x3 camera matrix K.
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
    def cx(self) -> float:
        """
        principal point x, px
        """
    @cx.setter
    def cx(self, arg0: typing.SupportsFloat | typing.SupportsIndex) -> None:
        ...
    @property
    def cy(self) -> float:
        """
        principal point y, px
        """
    @cy.setter
    def cy(self, arg0: typing.SupportsFloat | typing.SupportsIndex) -> None:
        ...
    @property
    def fx(self) -> float:
        """
        focal length along x, px (> 0)
        """
    @fx.setter
    def fx(self, arg0: typing.SupportsFloat | typing.SupportsIndex) -> None:
        ...
    @property
    def fy(self) -> float:
        """
        focal length along y, px (> 0)
        """
    @fy.setter
    def fy(self, arg0: typing.SupportsFloat | typing.SupportsIndex) -> None:
        ...
    @property
    def height(self) -> int:
        """
        image height, px (> 0)
        """
    @height.setter
    def height(self, arg0: typing.SupportsInt | typing.SupportsIndex) -> None:
        ...
    @property
    def width(self) -> int:
        """
        image width, px (> 0)
        """
    @width.setter
    def width(self, arg0: typing.SupportsInt | typing.SupportsIndex) -> None:
        ...
class DistortionModel:
    """
    Lens distortion models (ROS camera_info names).
    
    Members:
    
      NONE : ideal pinhole
    
      PLUMB_BOB : radial-tangential k1 k2 p1 p2 k3
    
      RATIONAL_POLYNOMIAL : k1 k2 p1 p2 k3 k4 k5 k6
    
      EQUIDISTANT : fisheye k1 k2 k3 k4
    """
    EQUIDISTANT: typing.ClassVar[DistortionModel]
    NONE: typing.ClassVar[DistortionModel]
    PLUMB_BOB: typing.ClassVar[DistortionModel]
    RATIONAL_POLYNOMIAL: typing.ClassVar[DistortionModel]
    __members__: typing.ClassVar[dict[str, DistortionModel]]
    @typing.overload
    def __eq__(self, other: DistortionModel) -> bool:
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
    def __ne__(self, other: DistortionModel) -> bool:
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
class CameraModel:
    """
    Intrinsics and lens distortion of one camera (OpenCV conventions: x right, y down, pixel centres at integers). 'Undistorted px' is the ideal pinhole image of the same K, where the ring is an exact ellipse; 'frame px' the original (distorted) frame.
    """
    __hash__: typing.ClassVar[None] = None
    _fields: typing.ClassVar[tuple] = ('K', 'model', 'coeffs')
    @staticmethod
    def pinhole(K: CameraIntrinsics) -> CameraModel:
        """
        A camera without distortion.
        """
    def __copy__(self) -> CameraModel:
        ...
    def __deepcopy__(self, memo: typing.Any) -> CameraModel:
        ...
    def __eq__(self, other: typing.Any) -> typing.Any:
        ...
    def __init__(self, K: CameraIntrinsics = ..., model: DistortionModel = ..., coeffs: typing.Annotated[list[float], "FixedSize(8)"] = ...) -> None:
        """
        Fields by position (declaration order) or keyword; the others keep their documented defaults.
        """
    def __reduce__(self) -> tuple[type, tuple]:
        ...
    def __repr__(self) -> str:
        ...
    def distort_pixel(self, u: typing.SupportsFloat | typing.SupportsIndex, v: typing.SupportsFloat | typing.SupportsIndex) -> tuple[float, float]:
        """
        Undistorted px -> frame px, (u, v).
        """
    def has_distortion(self) -> bool:
        ...
    def is_valid(self) -> bool:
        """
        True when every field is in range.
        """
    def max_undistorted_radius(self) -> float:
        """
        Normalised radius where the radial distortion folds back (1e9: never).
        """
    def to_dict(self) -> dict:
        """
        The fields as a dict (nested structs as dicts); `Type(**d)` rebuilds it.
        """
    def undistort_pixel(self, u: typing.SupportsFloat | typing.SupportsIndex, v: typing.SupportsFloat | typing.SupportsIndex) -> typing.Any:
        """
        Frame px -> undistorted px, (u, v); None past the model's valid domain.
        """
    def why_invalid(self) -> str:
        """
        Empty when valid, else the field and the rule it breaks.
        """
    @property
    def K(self) -> CameraIntrinsics:
        """
        CameraIntrinsics (fx, fy, cx, cy, width, height)
        """
    @K.setter
    def K(self, arg0: CameraIntrinsics) -> None:
        ...
    @property
    def coeffs(self) -> typing.Annotated[list[float], "FixedSize(8)"]:
        """
        8 coefficients in the model's order (unused ones 0)
        """
    @coeffs.setter
    def coeffs(self, arg0: typing.Annotated[collections.abc.Sequence[typing.SupportsFloat | typing.SupportsIndex], "FixedSize(8)"]) -> None:
        ...
    @property
    def model(self) -> DistortionModel:
        """
        DistortionModel
        """
    @model.setter
    def model(self, arg0: DistortionModel) -> None:
        ...
class PoseAmbiguity:
    """
    How the circle pose's two-fold ambiguity was settled.
    
    Members:
    
      UNIQUE : the two solutions agree
    
      CROSS : the cross's point symmetry
    
      GRAVITY : gravity (level deck)
    
      UNRESOLVED : no test was decisive
    """
    CROSS: typing.ClassVar[PoseAmbiguity]
    GRAVITY: typing.ClassVar[PoseAmbiguity]
    UNIQUE: typing.ClassVar[PoseAmbiguity]
    UNRESOLVED: typing.ClassVar[PoseAmbiguity]
    __members__: typing.ClassVar[dict[str, PoseAmbiguity]]
    @typing.overload
    def __eq__(self, other: PoseAmbiguity) -> bool:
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
    def __ne__(self, other: PoseAmbiguity) -> bool:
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
class CirclePoseSolution:
    """
    One plane solution of the circle pose.
    """
    __hash__: typing.ClassVar[None] = None
    _fields: typing.ClassVar[tuple] = ('p_cam_m', 'n_cam')
    def __copy__(self) -> CirclePoseSolution:
        ...
    def __deepcopy__(self, memo: typing.Any) -> CirclePoseSolution:
        ...
    def __eq__(self, other: typing.Any) -> typing.Any:
        ...
    def __init__(self, p_cam_m: typing.Annotated[list[float], "FixedSize(3)"] = ..., n_cam: typing.Annotated[list[float], "FixedSize(3)"] = ...) -> None:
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
    def n_cam(self) -> typing.Annotated[list[float], "FixedSize(3)"]:
        """
        unit normal towards the camera
        """
    @n_cam.setter
    def n_cam(self, arg0: typing.Annotated[collections.abc.Sequence[typing.SupportsFloat | typing.SupportsIndex], "FixedSize(3)"]) -> None:
        ...
    @property
    def p_cam_m(self) -> typing.Annotated[list[float], "FixedSize(3)"]:
        """
        circle centre in the camera frame, m
        """
    @p_cam_m.setter
    def p_cam_m(self, arg0: typing.Annotated[collections.abc.Sequence[typing.SupportsFloat | typing.SupportsIndex], "FixedSize(3)"]) -> None:
        ...
class DeckPoseParams:
    """
    Parameters of the deck pose.
    """
    __hash__: typing.ClassVar[None] = None
    _fields: typing.ClassVar[tuple] = ('ring_outer_radius_m', 'ring_inner_ratio', 'edge_noise_px', 'unique_angle_deg', 'cross_min_margin', 'cross_samples')
    def __copy__(self) -> DeckPoseParams:
        ...
    def __deepcopy__(self, memo: typing.Any) -> DeckPoseParams:
        ...
    def __eq__(self, other: typing.Any) -> typing.Any:
        ...
    def __init__(self, ring_outer_radius_m: float = ..., ring_inner_ratio: float = ..., edge_noise_px: float = ..., unique_angle_deg: float = ..., cross_min_margin: float = ..., cross_samples: int = ...) -> None:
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
    def cross_min_margin(self) -> float:
        ...
    @cross_min_margin.setter
    def cross_min_margin(self, arg0: typing.SupportsFloat | typing.SupportsIndex) -> None:
        ...
    @property
    def cross_samples(self) -> int:
        """
        [8, 128]
        """
    @cross_samples.setter
    def cross_samples(self, arg0: typing.SupportsInt | typing.SupportsIndex) -> None:
        ...
    @property
    def edge_noise_px(self) -> float:
        """
        std of one edge position, frame px, for the covariance
        """
    @edge_noise_px.setter
    def edge_noise_px(self, arg0: typing.SupportsFloat | typing.SupportsIndex) -> None:
        ...
    @property
    def ring_inner_ratio(self) -> float:
        """
        (0, 1)
        """
    @ring_inner_ratio.setter
    def ring_inner_ratio(self, arg0: typing.SupportsFloat | typing.SupportsIndex) -> None:
        ...
    @property
    def ring_outer_radius_m(self) -> float:
        """
        outer radius of the black ring, m (MBZIRC 0.525)
        """
    @ring_outer_radius_m.setter
    def ring_outer_radius_m(self, arg0: typing.SupportsFloat | typing.SupportsIndex) -> None:
        ...
    @property
    def unique_angle_deg(self) -> float:
        ...
    @unique_angle_deg.setter
    def unique_angle_deg(self, arg0: typing.SupportsFloat | typing.SupportsIndex) -> None:
        ...
class DeckPose:
    """
    The deck in metres, camera frame (x right, y down, z forward): centre, normal towards the camera, covariances, the other solution and how the ambiguity was settled.
    """
    __hash__: typing.ClassVar[None] = None
    _fields: typing.ClassVar[tuple] = ('valid', 'p_cam_deck_m', 'n_cam_deck', 'cov_p_m2', 'cov_n', 'other', 'resolved_by', 'cross_asymmetry', 'cross_asymmetry_other', 'range_m', 'position_std_m')
    valid: bool
    def __copy__(self) -> DeckPose:
        ...
    def __deepcopy__(self, memo: typing.Any) -> DeckPose:
        ...
    def __eq__(self, other: typing.Any) -> typing.Any:
        ...
    def __init__(self, valid: typing.Any = ..., p_cam_deck_m: typing.Annotated[list[float], "FixedSize(3)"] = ..., n_cam_deck: typing.Annotated[list[float], "FixedSize(3)"] = ..., cov_p_m2: typing.Annotated[list[float], "FixedSize(9)"] = ..., cov_n: typing.Annotated[list[float], "FixedSize(9)"] = ..., other: CirclePoseSolution = ..., resolved_by: PoseAmbiguity = ..., cross_asymmetry: float = ..., cross_asymmetry_other: float = ..., range_m: float = ..., position_std_m: float = ...) -> None:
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
    def cov_n(self) -> typing.Annotated[list[float], "FixedSize(9)"]:
        """
        covariance of the normal, row-major 3x3
        """
    @cov_n.setter
    def cov_n(self, arg0: typing.Annotated[collections.abc.Sequence[typing.SupportsFloat | typing.SupportsIndex], "FixedSize(9)"]) -> None:
        ...
    @property
    def cov_p_m2(self) -> typing.Annotated[list[float], "FixedSize(9)"]:
        """
        covariance of the centre, row-major 3x3, m^2
        """
    @cov_p_m2.setter
    def cov_p_m2(self, arg0: typing.Annotated[collections.abc.Sequence[typing.SupportsFloat | typing.SupportsIndex], "FixedSize(9)"]) -> None:
        ...
    @property
    def cross_asymmetry(self) -> float:
        """
        -1 when not tested
        """
    @cross_asymmetry.setter
    def cross_asymmetry(self, arg0: typing.SupportsFloat | typing.SupportsIndex) -> None:
        ...
    @property
    def cross_asymmetry_other(self) -> float:
        ...
    @cross_asymmetry_other.setter
    def cross_asymmetry_other(self, arg0: typing.SupportsFloat | typing.SupportsIndex) -> None:
        ...
    @property
    def n_cam_deck(self) -> typing.Annotated[list[float], "FixedSize(3)"]:
        """
        unit deck normal towards the camera
        """
    @n_cam_deck.setter
    def n_cam_deck(self, arg0: typing.Annotated[collections.abc.Sequence[typing.SupportsFloat | typing.SupportsIndex], "FixedSize(3)"]) -> None:
        ...
    @property
    def other(self) -> CirclePoseSolution:
        """
        CirclePoseSolution not chosen
        """
    @other.setter
    def other(self, arg0: CirclePoseSolution) -> None:
        ...
    @property
    def p_cam_deck_m(self) -> typing.Annotated[list[float], "FixedSize(3)"]:
        """
        deck centre [x, y, z], m
        """
    @p_cam_deck_m.setter
    def p_cam_deck_m(self, arg0: typing.Annotated[collections.abc.Sequence[typing.SupportsFloat | typing.SupportsIndex], "FixedSize(3)"]) -> None:
        ...
    @property
    def position_std_m(self) -> float:
        """
        sqrt of the largest eigenvalue of cov_p_m2
        """
    @position_std_m.setter
    def position_std_m(self, arg0: typing.SupportsFloat | typing.SupportsIndex) -> None:
        ...
    @property
    def range_m(self) -> float:
        ...
    @range_m.setter
    def range_m(self, arg0: typing.SupportsFloat | typing.SupportsIndex) -> None:
        ...
    @property
    def resolved_by(self) -> PoseAmbiguity:
        """
        PoseAmbiguity
        """
    @resolved_by.setter
    def resolved_by(self, arg0: PoseAmbiguity) -> None:
        ...
class Polarity:
    """
    Which side of a curve is darker.
    
    Members:
    
      BRIGHT_INSIDE : bright inside, dark outside
    
      ANY : either
    
      DARK_INSIDE : dark inside (outer edge of the black ring)
    """
    ANY: typing.ClassVar[Polarity]
    BRIGHT_INSIDE: typing.ClassVar[Polarity]
    DARK_INSIDE: typing.ClassVar[Polarity]
    __members__: typing.ClassVar[dict[str, Polarity]]
    @typing.overload
    def __eq__(self, other: Polarity) -> bool:
        ...
    @typing.overload
    def __eq__(self, other: typing.SupportsInt | typing.SupportsIndex) -> bool:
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
    def __ne__(self, other: Polarity) -> bool:
        ...
    @typing.overload
    def __ne__(self, other: typing.SupportsInt | typing.SupportsIndex) -> bool:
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
class EdgeParams:
    """
    Edge stage: Sobel + hysteresis + chaining.
    """
    __hash__: typing.ClassVar[None] = None
    _fields: typing.ClassVar[tuple] = ('low_threshold', 'high_threshold', 'presmooth', 'min_chain_pixels')
    def __copy__(self) -> EdgeParams:
        ...
    def __deepcopy__(self, memo: typing.Any) -> EdgeParams:
        ...
    def __eq__(self, other: typing.Any) -> typing.Any:
        ...
    def __init__(self, low_threshold: int = ..., high_threshold: int = ..., presmooth: bool = ..., min_chain_pixels: int = ...) -> None:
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
    def high_threshold(self) -> int:
        """
        hysteresis high threshold (seeds), >= low_threshold
        """
    @high_threshold.setter
    def high_threshold(self, arg0: typing.SupportsInt | typing.SupportsIndex) -> None:
        ...
    @property
    def low_threshold(self) -> int:
        """
        hysteresis low threshold on |gx|+|gy| (0..2040); lower for low contrast
        """
    @low_threshold.setter
    def low_threshold(self, arg0: typing.SupportsInt | typing.SupportsIndex) -> None:
        ...
    @property
    def min_chain_pixels(self) -> int:
        """
        shorter chains are dropped, >= 2
        """
    @min_chain_pixels.setter
    def min_chain_pixels(self, arg0: typing.SupportsInt | typing.SupportsIndex) -> None:
        ...
    @property
    def presmooth(self) -> bool:
        """
        binomial 3x3 smoothing before the gradient (suppresses texture)
        """
    @presmooth.setter
    def presmooth(self, arg0: bool) -> None:
        ...
class ArcParams:
    """
    Arc stage: polylines split into smooth arcs.
    """
    __hash__: typing.ClassVar[None] = None
    _fields: typing.ClassVar[tuple] = ('polyline_tolerance_px', 'max_turn_rad', 'corner_sagitta_factor', 'min_corner_turn_rad', 'inflection_min_turn_rad', 'min_length_px', 'min_total_turn_rad', 'min_gradient_consistency')
    def __copy__(self) -> ArcParams:
        ...
    def __deepcopy__(self, memo: typing.Any) -> ArcParams:
        ...
    def __eq__(self, other: typing.Any) -> typing.Any:
        ...
    def __init__(self, polyline_tolerance_px: float = ..., max_turn_rad: float = ..., corner_sagitta_factor: float = ..., min_corner_turn_rad: float = ..., inflection_min_turn_rad: float = ..., min_length_px: float = ..., min_total_turn_rad: float = ..., min_gradient_consistency: float = ...) -> None:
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
    def corner_sagitta_factor(self) -> float:
        """
        corner test factor
        """
    @corner_sagitta_factor.setter
    def corner_sagitta_factor(self, arg0: typing.SupportsFloat | typing.SupportsIndex) -> None:
        ...
    @property
    def inflection_min_turn_rad(self) -> float:
        """
        smallest turn counted for an inflection, rad
        """
    @inflection_min_turn_rad.setter
    def inflection_min_turn_rad(self, arg0: typing.SupportsFloat | typing.SupportsIndex) -> None:
        ...
    @property
    def max_turn_rad(self) -> float:
        """
        largest turn at a vertex, rad
        """
    @max_turn_rad.setter
    def max_turn_rad(self, arg0: typing.SupportsFloat | typing.SupportsIndex) -> None:
        ...
    @property
    def min_corner_turn_rad(self) -> float:
        """
        long-segment corner test applies above this turn, rad
        """
    @min_corner_turn_rad.setter
    def min_corner_turn_rad(self, arg0: typing.SupportsFloat | typing.SupportsIndex) -> None:
        ...
    @property
    def min_gradient_consistency(self) -> float:
        """
        smallest share of gradients agreeing with the arc's polarity
        """
    @min_gradient_consistency.setter
    def min_gradient_consistency(self, arg0: typing.SupportsFloat | typing.SupportsIndex) -> None:
        ...
    @property
    def min_length_px(self) -> float:
        """
        shortest arc kept, px
        """
    @min_length_px.setter
    def min_length_px(self, arg0: typing.SupportsFloat | typing.SupportsIndex) -> None:
        ...
    @property
    def min_total_turn_rad(self) -> float:
        """
        smallest total turn of an arc, rad
        """
    @min_total_turn_rad.setter
    def min_total_turn_rad(self, arg0: typing.SupportsFloat | typing.SupportsIndex) -> None:
        ...
    @property
    def polyline_tolerance_px(self) -> float:
        """
        Douglas-Peucker tolerance, px, (0, 5]
        """
    @polyline_tolerance_px.setter
    def polyline_tolerance_px(self, arg0: typing.SupportsFloat | typing.SupportsIndex) -> None:
        ...
class GroupParams:
    """
    Arc grouping stage.
    """
    __hash__: typing.ClassVar[None] = None
    _fields: typing.ClassVar[tuple] = ('max_arcs', 'max_groups', 'single_arc_min_turn_rad', 'chord_tolerance_px', 'max_pair_distance_px')
    def __copy__(self) -> GroupParams:
        ...
    def __deepcopy__(self, memo: typing.Any) -> GroupParams:
        ...
    def __eq__(self, other: typing.Any) -> typing.Any:
        ...
    def __init__(self, max_arcs: int = ..., max_groups: int = ..., single_arc_min_turn_rad: float = ..., chord_tolerance_px: float = ..., max_pair_distance_px: float = ...) -> None:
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
    def chord_tolerance_px(self) -> float:
        """
        chord test tolerance, px
        """
    @chord_tolerance_px.setter
    def chord_tolerance_px(self, arg0: typing.SupportsFloat | typing.SupportsIndex) -> None:
        ...
    @property
    def max_arcs(self) -> int:
        """
        longest arcs considered
        """
    @max_arcs.setter
    def max_arcs(self, arg0: typing.SupportsInt | typing.SupportsIndex) -> None:
        ...
    @property
    def max_groups(self) -> int:
        """
        groups formed at most
        """
    @max_groups.setter
    def max_groups(self, arg0: typing.SupportsInt | typing.SupportsIndex) -> None:
        ...
    @property
    def max_pair_distance_px(self) -> float:
        """
        largest distance between paired arcs, px
        """
    @max_pair_distance_px.setter
    def max_pair_distance_px(self, arg0: typing.SupportsFloat | typing.SupportsIndex) -> None:
        ...
    @property
    def single_arc_min_turn_rad(self) -> float:
        """
        a single arc is fitted alone when it turns at least this, rad
        """
    @single_arc_min_turn_rad.setter
    def single_arc_min_turn_rad(self, arg0: typing.SupportsFloat | typing.SupportsIndex) -> None:
        ...
class FitParams:
    """
    Direct least-squares ellipse fit.
    """
    __hash__: typing.ClassVar[None] = None
    _fields: typing.ClassVar[tuple] = ('min_points', 'max_rms_residual_px', 'min_axis_ratio')
    def __copy__(self) -> FitParams:
        ...
    def __deepcopy__(self, memo: typing.Any) -> FitParams:
        ...
    def __eq__(self, other: typing.Any) -> typing.Any:
        ...
    def __init__(self, min_points: int = ..., max_rms_residual_px: float = ..., min_axis_ratio: float = ...) -> None:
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
    def max_rms_residual_px(self) -> float:
        """
        largest RMS residual of a fit, px
        """
    @max_rms_residual_px.setter
    def max_rms_residual_px(self, arg0: typing.SupportsFloat | typing.SupportsIndex) -> None:
        ...
    @property
    def min_axis_ratio(self) -> float:
        """
        smallest b/a of a candidate
        """
    @min_axis_ratio.setter
    def min_axis_ratio(self, arg0: typing.SupportsFloat | typing.SupportsIndex) -> None:
        ...
    @property
    def min_points(self) -> int:
        """
        fewest points fitted
        """
    @min_points.setter
    def min_points(self, arg0: typing.SupportsInt | typing.SupportsIndex) -> None:
        ...
class ValidationParams:
    """
    Support validation, refit and merging of candidates.
    """
    __hash__: typing.ClassVar[None] = None
    _fields: typing.ClassVar[tuple] = ('sample_spacing_px', 'refine_spacing_px', 'search_px', 'max_gradient_angle_rad', 'min_support', 'min_visible_fraction', 'min_coverage', 'refine_iterations', 'merge_centre_factor', 'merge_axis_tolerance')
    def __copy__(self) -> ValidationParams:
        ...
    def __deepcopy__(self, memo: typing.Any) -> ValidationParams:
        ...
    def __eq__(self, other: typing.Any) -> typing.Any:
        ...
    def __init__(self, sample_spacing_px: float = ..., refine_spacing_px: float = ..., search_px: float = ..., max_gradient_angle_rad: float = ..., min_support: float = ..., min_visible_fraction: float = ..., min_coverage: float = ..., refine_iterations: int = ..., merge_centre_factor: float = ..., merge_axis_tolerance: float = ...) -> None:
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
    def max_gradient_angle_rad(self) -> float:
        """
        gradient vs normal, rad, (0, pi/2]
        """
    @max_gradient_angle_rad.setter
    def max_gradient_angle_rad(self, arg0: typing.SupportsFloat | typing.SupportsIndex) -> None:
        ...
    @property
    def merge_axis_tolerance(self) -> float:
        """
        duplicate axis agreement (relative)
        """
    @merge_axis_tolerance.setter
    def merge_axis_tolerance(self, arg0: typing.SupportsFloat | typing.SupportsIndex) -> None:
        ...
    @property
    def merge_centre_factor(self) -> float:
        """
        duplicate centre distance / smaller semi-minor axis
        """
    @merge_centre_factor.setter
    def merge_centre_factor(self, arg0: typing.SupportsFloat | typing.SupportsIndex) -> None:
        ...
    @property
    def min_coverage(self) -> float:
        """
        smallest share of visible sectors (of 16) with support, [0, 1]
        """
    @min_coverage.setter
    def min_coverage(self, arg0: typing.SupportsFloat | typing.SupportsIndex) -> None:
        ...
    @property
    def min_support(self) -> float:
        """
        smallest supported share of visible samples, (0, 1]
        """
    @min_support.setter
    def min_support(self, arg0: typing.SupportsFloat | typing.SupportsIndex) -> None:
        ...
    @property
    def min_visible_fraction(self) -> float:
        """
        smallest share of the ellipse inside the region, (0, 1]
        """
    @min_visible_fraction.setter
    def min_visible_fraction(self, arg0: typing.SupportsFloat | typing.SupportsIndex) -> None:
        ...
    @property
    def refine_iterations(self) -> int:
        """
        refits, [0, 5]
        """
    @refine_iterations.setter
    def refine_iterations(self, arg0: typing.SupportsInt | typing.SupportsIndex) -> None:
        ...
    @property
    def refine_spacing_px(self) -> float:
        """
        refit point spacing, px, [0.5, 10]
        """
    @refine_spacing_px.setter
    def refine_spacing_px(self, arg0: typing.SupportsFloat | typing.SupportsIndex) -> None:
        ...
    @property
    def sample_spacing_px(self) -> float:
        """
        support sample spacing, px, [0.5, 10]
        """
    @sample_spacing_px.setter
    def sample_spacing_px(self, arg0: typing.SupportsFloat | typing.SupportsIndex) -> None:
        ...
    @property
    def search_px(self) -> float:
        """
        search across the curve, px, [0, 5]
        """
    @search_px.setter
    def search_px(self, arg0: typing.SupportsFloat | typing.SupportsIndex) -> None:
        ...
class EllipseDetectorParams:
    """
    The general-purpose ellipse detector's stages.
    """
    __hash__: typing.ClassVar[None] = None
    _fields: typing.ClassVar[tuple] = ('edges', 'arcs', 'grouping', 'fit', 'validation', 'min_semi_minor_px', 'max_semi_major_px', 'polarity', 'max_results', 'downscale', 'full_res_refine', 'refine_search_px')
    def __copy__(self) -> EllipseDetectorParams:
        ...
    def __deepcopy__(self, memo: typing.Any) -> EllipseDetectorParams:
        ...
    def __eq__(self, other: typing.Any) -> typing.Any:
        ...
    def __init__(self, edges: EdgeParams = ..., arcs: ArcParams = ..., grouping: GroupParams = ..., fit: FitParams = ..., validation: ValidationParams = ..., min_semi_minor_px: float = ..., max_semi_major_px: float = ..., polarity: int = ..., max_results: int = ..., downscale: int = ..., full_res_refine: bool = ..., refine_search_px: float = ...) -> None:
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
    def arcs(self) -> ArcParams:
        """
        ArcParams
        """
    @arcs.setter
    def arcs(self, arg0: ArcParams) -> None:
        ...
    @property
    def downscale(self) -> int:
        """
        stages run on the image reduced by 1 or 2 (results in full-image px)
        """
    @downscale.setter
    def downscale(self, arg0: typing.SupportsInt | typing.SupportsIndex) -> None:
        ...
    @property
    def edges(self) -> EdgeParams:
        """
        EdgeParams
        """
    @edges.setter
    def edges(self, arg0: EdgeParams) -> None:
        ...
    @property
    def fit(self) -> FitParams:
        """
        FitParams
        """
    @fit.setter
    def fit(self, arg0: FitParams) -> None:
        ...
    @property
    def full_res_refine(self) -> bool:
        """
        refit each result on full-resolution gradient maxima
        """
    @full_res_refine.setter
    def full_res_refine(self, arg0: bool) -> None:
        ...
    @property
    def grouping(self) -> GroupParams:
        """
        GroupParams
        """
    @grouping.setter
    def grouping(self, arg0: GroupParams) -> None:
        ...
    @property
    def max_results(self) -> int:
        """
        most ellipses returned
        """
    @max_results.setter
    def max_results(self, arg0: typing.SupportsInt | typing.SupportsIndex) -> None:
        ...
    @property
    def max_semi_major_px(self) -> float:
        """
        largest semi-major axis reported, px
        """
    @max_semi_major_px.setter
    def max_semi_major_px(self, arg0: typing.SupportsFloat | typing.SupportsIndex) -> None:
        ...
    @property
    def min_semi_minor_px(self) -> float:
        """
        smallest semi-minor axis reported, px
        """
    @min_semi_minor_px.setter
    def min_semi_minor_px(self, arg0: typing.SupportsFloat | typing.SupportsIndex) -> None:
        ...
    @property
    def polarity(self) -> int:
        """
        Polarity.DARK_INSIDE, BRIGHT_INSIDE or ANY (as int)
        """
    @polarity.setter
    def polarity(self, arg0: typing.SupportsInt | typing.SupportsIndex) -> None:
        ...
    @property
    def refine_search_px(self) -> float:
        """
        half-width of the full-resolution search, px, [1, 8]
        """
    @refine_search_px.setter
    def refine_search_px(self, arg0: typing.SupportsFloat | typing.SupportsIndex) -> None:
        ...
    @property
    def validation(self) -> ValidationParams:
        """
        ValidationParams
        """
    @validation.setter
    def validation(self, arg0: ValidationParams) -> None:
        ...
class DeckPattern:
    """
    Geometry of the landing pattern, in outer-ring radii.
    """
    __hash__: typing.ClassVar[None] = None
    _fields: typing.ClassVar[tuple] = ('ring_inner_ratio', 'cross_arm_width_ratio', 'surround_ratio', 'min_cross_angle_rad', 'square_half_side_ratio')
    @staticmethod
    def mbzirc() -> DeckPattern:
        """
        The MBZIRC 2017 deck (default).
        """
    @staticmethod
    def thin_ring() -> DeckPattern:
        """
        The thin gascola variant.
        """
    def __copy__(self) -> DeckPattern:
        ...
    def __deepcopy__(self, memo: typing.Any) -> DeckPattern:
        ...
    def __eq__(self, other: typing.Any) -> typing.Any:
        ...
    def __init__(self, ring_inner_ratio: float = ..., cross_arm_width_ratio: float = ..., surround_ratio: float = ..., min_cross_angle_rad: float = ..., square_half_side_ratio: float = ...) -> None:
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
    def cross_arm_width_ratio(self) -> float:
        """
        cross arm width / outer radius (informative)
        """
    @cross_arm_width_ratio.setter
    def cross_arm_width_ratio(self, arg0: typing.SupportsFloat | typing.SupportsIndex) -> None:
        ...
    @property
    def min_cross_angle_rad(self) -> float:
        """
        smallest angle between the cross lines, rad, (0, pi/2]
        """
    @min_cross_angle_rad.setter
    def min_cross_angle_rad(self, arg0: typing.SupportsFloat | typing.SupportsIndex) -> None:
        ...
    @property
    def ring_inner_ratio(self) -> float:
        """
        inner / outer edge of the black ring (MBZIRC 0.81)
        """
    @ring_inner_ratio.setter
    def ring_inner_ratio(self, arg0: typing.SupportsFloat | typing.SupportsIndex) -> None:
        ...
    @property
    def square_half_side_ratio(self) -> float:
        """
        half side of the white square / outer radius (MBZIRC 1.43), (1, 3]; used by the pattern fit
        """
    @square_half_side_ratio.setter
    def square_half_side_ratio(self, arg0: typing.SupportsFloat | typing.SupportsIndex) -> None:
        ...
    @property
    def surround_ratio(self) -> float:
        """
        white surround extent, outer radii, (1, 2]
        """
    @surround_ratio.setter
    def surround_ratio(self, arg0: typing.SupportsFloat | typing.SupportsIndex) -> None:
        ...
class VerifyParams:
    """
    Thresholds of the deck verifier.
    """
    __hash__: typing.ClassVar[None] = None
    _fields: typing.ClassVar[tuple] = ('rays', 'cross_angles', 'min_contrast', 'min_relative_contrast', 'min_ring_fraction', 'min_visible_fraction', 'min_cross_score', 'min_ring_only_fraction', 'max_occluded_fraction', 'min_ring_fraction_hidden', 'min_cross_score_hidden', 'min_occlusion_contrast', 'min_judged_fraction', 'min_occluded_sector_rays', 'max_occluded_sectors')
    def __copy__(self) -> VerifyParams:
        ...
    def __deepcopy__(self, memo: typing.Any) -> VerifyParams:
        ...
    def __eq__(self, other: typing.Any) -> typing.Any:
        ...
    def __init__(self, rays: int = ..., cross_angles: int = ..., min_contrast: float = ..., min_relative_contrast: float = ..., min_ring_fraction: float = ..., min_visible_fraction: float = ..., min_cross_score: float = ..., min_ring_only_fraction: float = ..., max_occluded_fraction: float = ..., min_ring_fraction_hidden: float = ..., min_cross_score_hidden: float = ..., min_occlusion_contrast: float = ..., min_judged_fraction: float = ..., min_occluded_sector_rays: int = ..., max_occluded_sectors: int = ...) -> None:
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
    def cross_angles(self) -> int:
        """
        angles per circle of the cross test, [32, 1024]
        """
    @cross_angles.setter
    def cross_angles(self, arg0: typing.SupportsInt | typing.SupportsIndex) -> None:
        ...
    @property
    def max_occluded_fraction(self) -> float:
        """
        largest share of visible rays left out as hidden, [0, 1); 0 judges every ray
        """
    @max_occluded_fraction.setter
    def max_occluded_fraction(self, arg0: typing.SupportsFloat | typing.SupportsIndex) -> None:
        ...
    @property
    def max_occluded_sectors(self) -> int:
        """
        most hidden sectors left out, >= 0
        """
    @max_occluded_sectors.setter
    def max_occluded_sectors(self, arg0: typing.SupportsInt | typing.SupportsIndex) -> None:
        ...
    @property
    def min_contrast(self) -> float:
        """
        white - ring contrast, grey levels, >= 0
        """
    @min_contrast.setter
    def min_contrast(self, arg0: typing.SupportsFloat | typing.SupportsIndex) -> None:
        ...
    @property
    def min_cross_score(self) -> float:
        """
        [0, 1]
        """
    @min_cross_score.setter
    def min_cross_score(self, arg0: typing.SupportsFloat | typing.SupportsIndex) -> None:
        ...
    @property
    def min_cross_score_hidden(self) -> float:
        """
        cross score when some rays were hidden, [0, 1]
        """
    @min_cross_score_hidden.setter
    def min_cross_score_hidden(self, arg0: typing.SupportsFloat | typing.SupportsIndex) -> None:
        ...
    @property
    def min_judged_fraction(self) -> float:
        """
        share of visible rays left to judge after the hidden ones, (0, 1]
        """
    @min_judged_fraction.setter
    def min_judged_fraction(self, arg0: typing.SupportsFloat | typing.SupportsIndex) -> None:
        ...
    @property
    def min_occluded_sector_rays(self) -> int:
        """
        shortest run of hidden rays taken as a sector, [1, rays]
        """
    @min_occluded_sector_rays.setter
    def min_occluded_sector_rays(self, arg0: typing.SupportsInt | typing.SupportsIndex) -> None:
        ...
    @property
    def min_occlusion_contrast(self) -> float:
        """
        hidden sectors only when the median ring contrast is at least this share of the white, [0, 1]
        """
    @min_occlusion_contrast.setter
    def min_occlusion_contrast(self, arg0: typing.SupportsFloat | typing.SupportsIndex) -> None:
        ...
    @property
    def min_relative_contrast(self) -> float:
        """
        contrast / white, [0, 1)
        """
    @min_relative_contrast.setter
    def min_relative_contrast(self, arg0: typing.SupportsFloat | typing.SupportsIndex) -> None:
        ...
    @property
    def min_ring_fraction(self) -> float:
        """
        share of visible rays showing the ring, (0, 1]
        """
    @min_ring_fraction.setter
    def min_ring_fraction(self, arg0: typing.SupportsFloat | typing.SupportsIndex) -> None:
        ...
    @property
    def min_ring_fraction_hidden(self) -> float:
        """
        ring fraction of the rays judged when some were hidden, (0, 1]
        """
    @min_ring_fraction_hidden.setter
    def min_ring_fraction_hidden(self, arg0: typing.SupportsFloat | typing.SupportsIndex) -> None:
        ...
    @property
    def min_ring_only_fraction(self) -> float:
        """
        ring fraction when the cross region is out of the image, (0, 1]
        """
    @min_ring_only_fraction.setter
    def min_ring_only_fraction(self, arg0: typing.SupportsFloat | typing.SupportsIndex) -> None:
        ...
    @property
    def min_visible_fraction(self) -> float:
        """
        share of rays inside the image, (0, 1]
        """
    @min_visible_fraction.setter
    def min_visible_fraction(self, arg0: typing.SupportsFloat | typing.SupportsIndex) -> None:
        ...
    @property
    def rays(self) -> int:
        """
        rays around the ring, [16, 512]
        """
    @rays.setter
    def rays(self, arg0: typing.SupportsInt | typing.SupportsIndex) -> None:
        ...
class DeckDetectorParams:
    """
    Parameters of the deck detector; defaults suit the MBZIRC deck in 640x360 frames.
    """
    __hash__: typing.ClassVar[None] = None
    _fields: typing.ClassVar[tuple] = ('reference_size_px', 'min_semi_axis_px', 'min_confidence', 'max_verified', 'ellipses', 'pattern', 'verify', 'min_support', 'full_res_fallback', 'fallback_max_edge_fraction', 'fallback_max_groups', 'ring_refine', 'pattern_fit', 'pattern_fit_candidates')
    def __copy__(self) -> DeckDetectorParams:
        ...
    def __deepcopy__(self, memo: typing.Any) -> DeckDetectorParams:
        ...
    def __eq__(self, other: typing.Any) -> typing.Any:
        ...
    def __init__(self, reference_size_px: float = ..., min_semi_axis_px: float = ..., min_confidence: float = ..., max_verified: int = ..., ellipses: EllipseDetectorParams = ..., pattern: DeckPattern = ..., verify: VerifyParams = ..., min_support: float = ..., full_res_fallback: bool = ..., fallback_max_edge_fraction: float = ..., fallback_max_groups: int = ..., ring_refine: bool = ..., pattern_fit: bool = ..., pattern_fit_candidates: int = ...) -> None:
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
    def to_list(self) -> list[tuple[str, float]]:
        """
        Flat list of (name, value) pairs, as in deckbench reports.
        """
    def why_invalid(self) -> str:
        """
        Empty when valid, else the field and the rule it breaks.
        """
    @property
    def ellipses(self) -> EllipseDetectorParams:
        """
        EllipseDetectorParams (min_semi_minor_px and polarity are overridden)
        """
    @ellipses.setter
    def ellipses(self, arg0: EllipseDetectorParams) -> None:
        ...
    @property
    def fallback_max_edge_fraction(self) -> float:
        """
        skip that fallback above this edge-pixel share, (0, 1]
        """
    @fallback_max_edge_fraction.setter
    def fallback_max_edge_fraction(self, arg0: typing.SupportsFloat | typing.SupportsIndex) -> None:
        ...
    @property
    def fallback_max_groups(self) -> int:
        """
        arc groups fitted by that fallback, >= 1
        """
    @fallback_max_groups.setter
    def fallback_max_groups(self, arg0: typing.SupportsInt | typing.SupportsIndex) -> None:
        ...
    @property
    def full_res_fallback(self) -> bool:
        """
        search again without the 2x2 reduction when no deck is found
        """
    @full_res_fallback.setter
    def full_res_fallback(self, arg0: bool) -> None:
        ...
    @property
    def max_verified(self) -> int:
        """
        candidates verified per frame, >= 1
        """
    @max_verified.setter
    def max_verified(self, arg0: typing.SupportsInt | typing.SupportsIndex) -> None:
        ...
    @property
    def min_confidence(self) -> float:
        """
        lowest verification confidence reported, [0, 1]
        """
    @min_confidence.setter
    def min_confidence(self, arg0: typing.SupportsFloat | typing.SupportsIndex) -> None:
        ...
    @property
    def min_semi_axis_px(self) -> float:
        """
        smallest outer-ring semi-minor axis reported, px of the reference frame; lower for far decks
        """
    @min_semi_axis_px.setter
    def min_semi_axis_px(self, arg0: typing.SupportsFloat | typing.SupportsIndex) -> None:
        ...
    @property
    def min_support(self) -> float:
        """
        smallest edge support of a reported deck (hidden sectors left out), (0, 1]
        """
    @min_support.setter
    def min_support(self, arg0: typing.SupportsFloat | typing.SupportsIndex) -> None:
        ...
    @property
    def pattern(self) -> DeckPattern:
        """
        DeckPattern
        """
    @pattern.setter
    def pattern(self, arg0: DeckPattern) -> None:
        ...
    @property
    def pattern_fit(self) -> bool:
        """
        complete decks mostly out of view from the planar pattern fit (ring edges and the white square) when the ring search finds none
        """
    @pattern_fit.setter
    def pattern_fit(self, arg0: bool) -> None:
        ...
    @property
    def pattern_fit_candidates(self) -> int:
        """
        border-cut candidates tried by the pattern fit per frame, >= 1
        """
    @pattern_fit_candidates.setter
    def pattern_fit_candidates(self, arg0: typing.SupportsInt | typing.SupportsIndex) -> None:
        ...
    @property
    def reference_size_px(self) -> float:
        """
        longer image side, px, that the size-like params refer to (scaled by max(width, height) / this), [64, 8192]
        """
    @reference_size_px.setter
    def reference_size_px(self, arg0: typing.SupportsFloat | typing.SupportsIndex) -> None:
        ...
    @property
    def ring_refine(self) -> bool:
        """
        refit border-cut decks jointly with the ring's inner edge
        """
    @ring_refine.setter
    def ring_refine(self, arg0: bool) -> None:
        ...
    @property
    def verify(self) -> VerifyParams:
        """
        VerifyParams
        """
    @verify.setter
    def verify(self, arg0: VerifyParams) -> None:
        ...
class DeckDetection:
    """
    One deck found in a frame.
    """
    __hash__: typing.ClassVar[None] = None
    _fields: typing.ClassVar[tuple] = ('found', 'ellipse', 'ellipse_undistorted', 'confidence', 'support', 'border_cut', 'completed_from_pattern', 'pattern_homography')
    def __copy__(self) -> DeckDetection:
        ...
    def __deepcopy__(self, memo: typing.Any) -> DeckDetection:
        ...
    def __eq__(self, other: typing.Any) -> typing.Any:
        ...
    def __init__(self, found: bool = ..., ellipse: Ellipse = ..., ellipse_undistorted: Ellipse = ..., confidence: float = ..., support: float = ..., border_cut: bool = ..., completed_from_pattern: bool = ..., pattern_homography: typing.Annotated[list[float], "FixedSize(9)"] = ...) -> None:
        """
        Fields by position (declaration order) or keyword; the others keep their documented defaults.
        """
    def __reduce__(self) -> tuple[type, tuple]:
        ...
    def __repr__(self) -> str:
        ...
    def to_annotation(self) -> AnnotatedEllipse:
        """
        The ellipse in the annotation convention (full axes, degrees).
        """
    def to_dict(self) -> dict:
        """
        The fields as a dict (nested structs as dicts); `Type(**d)` rebuilds it.
        """
    @property
    def border_cut(self) -> bool:
        """
        True when the ellipse is not wholly inside the image
        """
    @border_cut.setter
    def border_cut(self, arg0: bool) -> None:
        ...
    @property
    def completed_from_pattern(self) -> bool:
        """
        True when the ring's ellipse was completed from the planar pattern fit (too little ring in view for the ring search)
        """
    @completed_from_pattern.setter
    def completed_from_pattern(self, arg0: bool) -> None:
        ...
    @property
    def confidence(self) -> float:
        """
        verification confidence, [0, 1]
        """
    @confidence.setter
    def confidence(self, arg0: typing.SupportsFloat | typing.SupportsIndex) -> None:
        ...
    @property
    def ellipse(self) -> Ellipse:
        """
        outer edge of the black ring, frame px (the edge the annotations use; through a lens the least-squares ellipse of its distorted outline)
        """
    @ellipse.setter
    def ellipse(self, arg0: Ellipse) -> None:
        ...
    @property
    def ellipse_undistorted(self) -> Ellipse:
        """
        the same edge in undistorted px (exact ellipse; equal to ellipse without a camera or distortion): the input of estimate_deck_pose
        """
    @ellipse_undistorted.setter
    def ellipse_undistorted(self, arg0: Ellipse) -> None:
        ...
    @property
    def found(self) -> bool:
        """
        always True for a returned detection
        """
    @found.setter
    def found(self, arg0: bool) -> None:
        ...
    @property
    def pattern_homography(self) -> typing.Annotated[list[float], "FixedSize(9)"]:
        """
        with completed_from_pattern: row-major 3x3, deck plane in outer-ring radii (square sides along the axes) -> frame px; zeros otherwise
        """
    @pattern_homography.setter
    def pattern_homography(self, arg0: typing.Annotated[collections.abc.Sequence[typing.SupportsFloat | typing.SupportsIndex], "FixedSize(9)"]) -> None:
        ...
    @property
    def support(self) -> float:
        """
        edge support of the ellipse, [0, 1]
        """
    @support.setter
    def support(self, arg0: typing.SupportsFloat | typing.SupportsIndex) -> None:
        ...
class DetectionStats:
    """
    Per-frame counts and times (ms) of each stage.
    """
    __hash__: typing.ClassVar[None] = None
    _fields: typing.ClassVar[tuple] = ('total_ms', 'reduce_ms', 'working_factor', 'edges_ms', 'arcs_ms', 'grouping_ms', 'fitting_ms', 'verify_ms', 'validation_ms', 'edge_pixels', 'chains', 'arcs', 'groups', 'candidates', 'verified', 'frame_size_mismatch', 'used_fallback', 'pattern_fits')
    def __copy__(self) -> DetectionStats:
        ...
    def __deepcopy__(self, memo: typing.Any) -> DetectionStats:
        ...
    def __eq__(self, other: typing.Any) -> typing.Any:
        ...
    def __init__(self, total_ms: float = ..., reduce_ms: float = ..., working_factor: int = ..., edges_ms: float = ..., arcs_ms: float = ..., grouping_ms: float = ..., fitting_ms: float = ..., verify_ms: float = ..., validation_ms: float = ..., edge_pixels: int = ..., chains: int = ..., arcs: int = ..., groups: int = ..., candidates: int = ..., verified: int = ..., frame_size_mismatch: bool = ..., used_fallback: bool = ..., pattern_fits: int = ...) -> None:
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
    def arcs(self) -> int:
        ...
    @arcs.setter
    def arcs(self, arg0: typing.SupportsInt | typing.SupportsIndex) -> None:
        ...
    @property
    def arcs_ms(self) -> float:
        ...
    @arcs_ms.setter
    def arcs_ms(self, arg0: typing.SupportsFloat | typing.SupportsIndex) -> None:
        ...
    @property
    def candidates(self) -> int:
        ...
    @candidates.setter
    def candidates(self, arg0: typing.SupportsInt | typing.SupportsIndex) -> None:
        ...
    @property
    def chains(self) -> int:
        ...
    @chains.setter
    def chains(self, arg0: typing.SupportsInt | typing.SupportsIndex) -> None:
        ...
    @property
    def edge_pixels(self) -> int:
        ...
    @edge_pixels.setter
    def edge_pixels(self, arg0: typing.SupportsInt | typing.SupportsIndex) -> None:
        ...
    @property
    def edges_ms(self) -> float:
        ...
    @edges_ms.setter
    def edges_ms(self, arg0: typing.SupportsFloat | typing.SupportsIndex) -> None:
        ...
    @property
    def fitting_ms(self) -> float:
        ...
    @fitting_ms.setter
    def fitting_ms(self, arg0: typing.SupportsFloat | typing.SupportsIndex) -> None:
        ...
    @property
    def frame_size_mismatch(self) -> bool:
        """
        the frame's size differs from the camera's: not searched
        """
    @frame_size_mismatch.setter
    def frame_size_mismatch(self, arg0: bool) -> None:
        ...
    @property
    def grouping_ms(self) -> float:
        ...
    @grouping_ms.setter
    def grouping_ms(self, arg0: typing.SupportsFloat | typing.SupportsIndex) -> None:
        ...
    @property
    def groups(self) -> int:
        ...
    @groups.setter
    def groups(self, arg0: typing.SupportsInt | typing.SupportsIndex) -> None:
        ...
    @property
    def pattern_fits(self) -> int:
        """
        border-cut candidates fitted as the planar pattern
        """
    @pattern_fits.setter
    def pattern_fits(self, arg0: typing.SupportsInt | typing.SupportsIndex) -> None:
        ...
    @property
    def reduce_ms(self) -> float:
        """
        box reduction to the working image (0 at factor 1)
        """
    @reduce_ms.setter
    def reduce_ms(self, arg0: typing.SupportsFloat | typing.SupportsIndex) -> None:
        ...
    @property
    def total_ms(self) -> float:
        ...
    @total_ms.setter
    def total_ms(self, arg0: typing.SupportsFloat | typing.SupportsIndex) -> None:
        ...
    @property
    def used_fallback(self) -> bool:
        """
        the pass without the 2x2 reduction ran
        """
    @used_fallback.setter
    def used_fallback(self, arg0: bool) -> None:
        ...
    @property
    def validation_ms(self) -> float:
        """
        support validation, refit and merging
        """
    @validation_ms.setter
    def validation_ms(self, arg0: typing.SupportsFloat | typing.SupportsIndex) -> None:
        ...
    @property
    def verified(self) -> int:
        ...
    @verified.setter
    def verified(self, arg0: typing.SupportsInt | typing.SupportsIndex) -> None:
        ...
    @property
    def verify_ms(self) -> float:
        ...
    @verify_ms.setter
    def verify_ms(self, arg0: typing.SupportsFloat | typing.SupportsIndex) -> None:
        ...
    @property
    def working_factor(self) -> int:
        """
        the frame was box-reduced by this factor for the search
        """
    @working_factor.setter
    def working_factor(self, arg0: typing.SupportsInt | typing.SupportsIndex) -> None:
        ...
class DeckDetector:
    """
    Finds the MBZIRC landing deck in one grayscale frame. Images are numpy uint8 arrays: (H, W) grayscale are used in place (no copy) when each row is contiguous; (H, W, 3) colour is taken as BGR and converted with OpenCV's luma weights (use deck.to_gray(img, 'rgb') for RGB). The GIL is released while detecting; one detector may be shared by threads (calls are serialised), use one per thread for parallelism.
    """
    def __init__(self, params: DeckDetectorParams | None = None, camera: CameraModel | None = None) -> None:
        """
        Raises ValueError naming the field when the params (or the camera) are invalid. With `camera` (a CameraModel) detection works through its distortion: frames must have its size, and detections carry ellipse (frame px) and ellipse_undistorted.
        """
    def __repr__(self) -> str:
        ...
    def detect(self, image: typing.Any, roi: RectI | None = None) -> DeckDetection | None:
        """
        The deck in `image` (optionally only in `roi`, a RectI, full-image coordinates kept), or None when no deck is found.
        """
    def detect_with_stats(self, image: typing.Any, roi: RectI | None = None) -> tuple[DeckDetection | None, DetectionStats]:
        """
        (detection or None, DetectionStats).
        """
    @property
    def camera(self) -> typing.Any:
        """
        The CameraModel given at construction, or None.
        """
    @property
    def last_stats(self) -> DetectionStats:
        """
        DetectionStats of the last call.
        """
    @property
    def params(self) -> DeckDetectorParams:
        """
        A copy of the params.
        """
class ScoredEllipse:
    """
    One validated ellipse.
    """
    __hash__: typing.ClassVar[None] = None
    _fields: typing.ClassVar[tuple] = ('ellipse', 'score', 'support', 'coverage', 'visible_fraction', 'polarity', 'points')
    def __copy__(self) -> ScoredEllipse:
        ...
    def __deepcopy__(self, memo: typing.Any) -> ScoredEllipse:
        ...
    def __eq__(self, other: typing.Any) -> typing.Any:
        ...
    def __init__(self, ellipse: Ellipse = ..., score: float = ..., support: float = ..., coverage: float = ..., visible_fraction: float = ..., polarity: int = ..., points: int = ...) -> None:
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
    def coverage(self) -> float:
        """
        share of visible sectors with support
        """
    @coverage.setter
    def coverage(self, arg0: typing.SupportsFloat | typing.SupportsIndex) -> None:
        ...
    @property
    def ellipse(self) -> Ellipse:
        """
        canonical, full-image px
        """
    @ellipse.setter
    def ellipse(self, arg0: Ellipse) -> None:
        ...
    @property
    def points(self) -> int:
        """
        supporting points of the final fit
        """
    @points.setter
    def points(self, arg0: typing.SupportsInt | typing.SupportsIndex) -> None:
        ...
    @property
    def polarity(self) -> int:
        """
        Polarity as int
        """
    @polarity.setter
    def polarity(self, arg0: typing.SupportsInt | typing.SupportsIndex) -> None:
        ...
    @property
    def score(self) -> float:
        """
        support x sqrt(coverage), [0, 1]
        """
    @score.setter
    def score(self, arg0: typing.SupportsFloat | typing.SupportsIndex) -> None:
        ...
    @property
    def support(self) -> float:
        """
        share of visible samples with support
        """
    @support.setter
    def support(self, arg0: typing.SupportsFloat | typing.SupportsIndex) -> None:
        ...
    @property
    def visible_fraction(self) -> float:
        """
        share of the ellipse inside the processed region
        """
    @visible_fraction.setter
    def visible_fraction(self, arg0: typing.SupportsFloat | typing.SupportsIndex) -> None:
        ...
class EllipseDetector:
    """
    General-purpose ellipse detector (the detector's first stages).
    """
    def __init__(self, params: EllipseDetectorParams | None = None) -> None:
        ...
    def detect(self, image: typing.Any, roi: RectI | None = None) -> list[ScoredEllipse]:
        """
        Validated ellipses, best first (list of ScoredEllipse).
        """
    @property
    def params(self) -> EllipseDetectorParams:
        ...
class DeckVerification:
    """
    Result of verifying one candidate ellipse.
    """
    __hash__: typing.ClassVar[None] = None
    _fields: typing.ClassVar[tuple] = ('accepted', 'confidence', 'ring_score', 'cross_score', 'ring_contrast', 'cross_angle_rad', 'visible_rays', 'occluded_rays', 'hidden_rays')
    accepted: bool
    def __copy__(self) -> DeckVerification:
        ...
    def __deepcopy__(self, memo: typing.Any) -> DeckVerification:
        ...
    def __eq__(self, other: typing.Any) -> typing.Any:
        ...
    def __init__(self, accepted: typing.Any = ..., confidence: float = ..., ring_score: float = ..., cross_score: float = ..., ring_contrast: float = ..., cross_angle_rad: float = ..., visible_rays: int = ..., occluded_rays: int = ..., hidden_rays: int = ...) -> None:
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
    def confidence(self) -> float:
        """
        [0, 1]: mean of ring and cross scores
        """
    @confidence.setter
    def confidence(self, arg0: typing.SupportsFloat | typing.SupportsIndex) -> None:
        ...
    @property
    def cross_angle_rad(self) -> float:
        """
        strongest cross line, normalised frame, rad
        """
    @cross_angle_rad.setter
    def cross_angle_rad(self, arg0: typing.SupportsFloat | typing.SupportsIndex) -> None:
        ...
    @property
    def cross_score(self) -> float:
        """
        [0, 1]
        """
    @cross_score.setter
    def cross_score(self, arg0: typing.SupportsFloat | typing.SupportsIndex) -> None:
        ...
    @property
    def hidden_rays(self) -> int:
        """
        all rays left out as hidden (outline or inner disc)
        """
    @hidden_rays.setter
    def hidden_rays(self, arg0: typing.SupportsInt | typing.SupportsIndex) -> None:
        ...
    @property
    def occluded_rays(self) -> int:
        """
        visible rays left out because the ring's outline is hidden there
        """
    @occluded_rays.setter
    def occluded_rays(self, arg0: typing.SupportsInt | typing.SupportsIndex) -> None:
        ...
    @property
    def ring_contrast(self) -> float:
        """
        median white - ring, grey levels
        """
    @ring_contrast.setter
    def ring_contrast(self, arg0: typing.SupportsFloat | typing.SupportsIndex) -> None:
        ...
    @property
    def ring_score(self) -> float:
        """
        share of visible rays showing the dark ring
        """
    @ring_score.setter
    def ring_score(self, arg0: typing.SupportsFloat | typing.SupportsIndex) -> None:
        ...
    @property
    def visible_rays(self) -> int:
        ...
    @visible_rays.setter
    def visible_rays(self, arg0: typing.SupportsInt | typing.SupportsIndex) -> None:
        ...
class DeckVerifier:
    """
    Is this ellipse the outer edge of the deck's black ring?
    """
    def __init__(self, pattern: DeckPattern | None = None, params: VerifyParams | None = None) -> None:
        ...
    def verify(self, image: typing.Any, outer: Ellipse) -> DeckVerification:
        """
        Verifies `outer` (candidate outer ring edge, px) on `image`.
        """
    def verify_projective(self, image: typing.Any, H: typing.Annotated[collections.abc.Sequence[typing.SupportsFloat | typing.SupportsIndex], "FixedSize(9)"]) -> DeckVerification:
        """
        The same tests through H (9 numbers, row-major): the deck plane in outer-ring radii -> image px.
        """
    @property
    def params(self) -> VerifyParams:
        ...
    @property
    def pattern(self) -> DeckPattern:
        ...
class FrameError:
    """
    What reading a frame met; the `error` column of run/eval results.
    
    Members:
    
      NONE : read cleanly
    
      UNREADABLE : missing, empty or not decodable: no pixels
    
      UNSUPPORTED : a pixel format the rule rejects
    
      TRUNCATED : data ends early; the rest filled with grey
    
      CORRUPT : corrupt data the decoder recovered from
    """
    CORRUPT: typing.ClassVar[FrameError]
    NONE: typing.ClassVar[FrameError]
    TRUNCATED: typing.ClassVar[FrameError]
    UNREADABLE: typing.ClassVar[FrameError]
    UNSUPPORTED: typing.ClassVar[FrameError]
    __members__: typing.ClassVar[dict[str, FrameError]]
    @typing.overload
    def __eq__(self, other: FrameError) -> bool:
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
    def __ne__(self, other: FrameError) -> bool:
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
class DecodeReport:
    """
    How one frame was decoded.
    """
    __hash__: typing.ClassVar[None] = None
    _fields: typing.ClassVar[tuple] = ('error', 'warnings', 'message')
    def __copy__(self) -> DecodeReport:
        ...
    def __deepcopy__(self, memo: typing.Any) -> DecodeReport:
        ...
    def __eq__(self, other: typing.Any) -> typing.Any:
        ...
    def __init__(self, error: FrameError = ..., warnings: int = ..., message: str = ...) -> None:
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
    def error(self) -> FrameError:
        """
        FrameError
        """
    @error.setter
    def error(self, arg0: FrameError) -> None:
        ...
    @property
    def message(self) -> str:
        """
        the error, or the first warning, naming the file; empty if none
        """
    @message.setter
    def message(self, arg0: str) -> None:
        ...
    @property
    def warnings(self) -> int:
        """
        decoder warnings met on this frame
        """
    @warnings.setter
    def warnings(self, arg0: typing.SupportsInt | typing.SupportsIndex) -> None:
        ...
class VideoReader:
    """
    Frames of a video file as grayscale (H, W) uint8 arrays; iterable. Read with FFmpeg; damaged packets are skipped and listed in `warnings`; a frame whose size differs from the declared one stops the stream (OSError).
    """
    def __init__(self, path: typing.Any) -> None:
        ...
    def __iter__(self) -> typing.Any:
        ...
    def __next__(self) -> numpy.ndarray:
        ...
    @property
    def announced_frames(self) -> int:
        ...
    @property
    def fps(self) -> float:
        ...
    @property
    def frame_index(self) -> int:
        ...
    @property
    def frame_time_s(self) -> float:
        """
        presentation time of the last frame, s (nan when the stream gives none)
        """
    @property
    def height(self) -> int:
        ...
    @property
    def last_report(self) -> DecodeReport:
        """
        DecodeReport of the last frame returned
        """
    @property
    def warnings(self) -> list[str]:
        """
        decoder problems met so far (skipped packets, FFmpeg warnings), naming the file
        """
    @property
    def width(self) -> int:
        ...
class Truth:
    """
    What the annotations say about a frame.
    
    Members:
    
      NONE : the sequence has no annotations
    
      POSITIVE : HasTarget=1 with an ellipse
    
      NEGATIVE : HasTarget=0
    
      UNANNOTATED : HasTarget=1 but never annotated: excluded from metrics
    """
    NEGATIVE: typing.ClassVar[Truth]
    NONE: typing.ClassVar[Truth]
    POSITIVE: typing.ClassVar[Truth]
    UNANNOTATED: typing.ClassVar[Truth]
    __members__: typing.ClassVar[dict[str, Truth]]
    @typing.overload
    def __eq__(self, other: Truth) -> bool:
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
    def __ne__(self, other: Truth) -> bool:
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
class FrameEntry:
    """
    One frame of a sequence.
    """
    __hash__: typing.ClassVar[None] = None
    _fields: typing.ClassVar[tuple] = ('path', 'name', 'truth', 'ellipse', 'line')
    def __copy__(self) -> FrameEntry:
        ...
    def __deepcopy__(self, memo: typing.Any) -> FrameEntry:
        ...
    def __eq__(self, other: typing.Any) -> typing.Any:
        ...
    def __init__(self, path: str = ..., name: str = ..., truth: Truth = ..., ellipse: AnnotatedEllipse = ..., line: int = ...) -> None:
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
    def ellipse(self) -> AnnotatedEllipse:
        """
        truth (AnnotatedEllipse), meaningful for Truth.POSITIVE
        """
    @ellipse.setter
    def ellipse(self, arg0: AnnotatedEllipse) -> None:
        ...
    @property
    def line(self) -> int:
        """
        1-based line in ground_truth.txt, or 0
        """
    @line.setter
    def line(self, arg0: typing.SupportsInt | typing.SupportsIndex) -> None:
        ...
    @property
    def name(self) -> str:
        """
        file name inside the sequence folder
        """
    @name.setter
    def name(self, arg0: str) -> None:
        ...
    @property
    def path(self) -> str:
        """
        full path of the image file
        """
    @path.setter
    def path(self, arg0: str) -> None:
        ...
    @property
    def truth(self) -> Truth:
        """
        Truth
        """
    @truth.setter
    def truth(self, arg0: Truth) -> None:
        ...
class Problem:
    """
    A problem found while reading.
    """
    __hash__: typing.ClassVar[None] = None
    _fields: typing.ClassVar[tuple] = ('file', 'line', 'message')
    file: str
    message: str
    def __copy__(self) -> Problem:
        ...
    def __deepcopy__(self, memo: typing.Any) -> Problem:
        ...
    def __eq__(self, other: typing.Any) -> typing.Any:
        ...
    def __init__(self, file: typing.Any = ..., line: int = ..., message: typing.Any = ...) -> None:
        """
        Fields by position (declaration order) or keyword; the others keep their documented defaults.
        """
    def __reduce__(self) -> tuple[type, tuple]:
        ...
    def __repr__(self) -> str:
        ...
    def __str__(self) -> str:
        ...
    def to_dict(self) -> dict:
        """
        The fields as a dict (nested structs as dicts); `Type(**d)` rebuilds it.
        """
    @property
    def line(self) -> int:
        """
        1-based, 0 when not a line
        """
    @line.setter
    def line(self, arg0: typing.SupportsInt | typing.SupportsIndex) -> None:
        ...
class Sequence:
    """
    A folder of frames.
    """
    __hash__: typing.ClassVar[None] = None
    _fields: typing.ClassVar[tuple] = ('name', 'dir', 'annotated', 'frames', 'problems')
    def __copy__(self) -> Sequence:
        ...
    def __deepcopy__(self, memo: typing.Any) -> Sequence:
        ...
    def __eq__(self, other: typing.Any) -> typing.Any:
        ...
    def __init__(self, name: str = ..., dir: str = ..., annotated: bool = ..., frames: list[FrameEntry] = ..., problems: list[Problem] = ...) -> None:
        """
        Fields by position (declaration order) or keyword; the others keep their documented defaults.
        """
    def __len__(self) -> int:
        ...
    def __reduce__(self) -> tuple[type, tuple]:
        ...
    def __repr__(self) -> str:
        ...
    def to_dict(self) -> dict:
        """
        The fields as a dict (nested structs as dicts); `Type(**d)` rebuilds it.
        """
    @property
    def annotated(self) -> bool:
        """
        has a ground_truth.txt
        """
    @annotated.setter
    def annotated(self, arg0: bool) -> None:
        ...
    @property
    def dir(self) -> str:
        """
        folder path
        """
    @dir.setter
    def dir(self, arg0: str) -> None:
        ...
    @property
    def frames(self) -> list[FrameEntry]:
        """
        list of FrameEntry, natural order
        """
    @frames.setter
    def frames(self, arg0: collections.abc.Sequence[FrameEntry]) -> None:
        ...
    @property
    def name(self) -> str:
        """
        folder name
        """
    @name.setter
    def name(self, arg0: str) -> None:
        ...
    @property
    def problems(self) -> list[Problem]:
        """
        list of Problem met reading this folder and its annotations
        """
    @problems.setter
    def problems(self, arg0: collections.abc.Sequence[Problem]) -> None:
        ...
class Dataset:
    """
    Sequences and the problems met reading them.
    """
    __hash__: typing.ClassVar[None] = None
    _fields: typing.ClassVar[tuple] = ('sequences', 'problems')
    def __copy__(self) -> Dataset:
        ...
    def __deepcopy__(self, memo: typing.Any) -> Dataset:
        ...
    def __eq__(self, other: typing.Any) -> typing.Any:
        ...
    def __init__(self, sequences: list[Sequence] = ..., problems: list[Problem] = ...) -> None:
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
    def problems(self) -> list[Problem]:
        """
        list of Problem
        """
    @problems.setter
    def problems(self, arg0: collections.abc.Sequence[Problem]) -> None:
        ...
    @property
    def sequences(self) -> list[Sequence]:
        """
        list of Sequence
        """
    @sequences.setter
    def sequences(self, arg0: collections.abc.Sequence[Sequence]) -> None:
        ...
class MatchRule:
    """
    Tolerances of the matching rule (the authors' defaults).
    """
    __hash__: typing.ClassVar[None] = None
    _fields: typing.ClassVar[tuple] = ('center_fraction', 'axis_fraction')
    def __copy__(self) -> MatchRule:
        ...
    def __deepcopy__(self, memo: typing.Any) -> MatchRule:
        ...
    def __eq__(self, other: typing.Any) -> typing.Any:
        ...
    def __init__(self, center_fraction: float = ..., axis_fraction: float = ...) -> None:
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
    def axis_fraction(self) -> float:
        """
        width and height tolerance, fraction of W and H
        """
    @axis_fraction.setter
    def axis_fraction(self, arg0: typing.SupportsFloat | typing.SupportsIndex) -> None:
        ...
    @property
    def center_fraction(self) -> float:
        """
        centre tolerance as a fraction of min(W, H)
        """
    @center_fraction.setter
    def center_fraction(self, arg0: typing.SupportsFloat | typing.SupportsIndex) -> None:
        ...
class MatchResult:
    """
    Outcome of the matching rule.
    """
    __hash__: typing.ClassVar[None] = None
    _fields: typing.ClassVar[tuple] = ('match', 'center_error_px', 'width_error_pct', 'height_error_pct', 'axis_error_pct', 'center_tolerance_px', 'axis_tolerance_pct')
    match: bool
    def __copy__(self) -> MatchResult:
        ...
    def __deepcopy__(self, memo: typing.Any) -> MatchResult:
        ...
    def __eq__(self, other: typing.Any) -> typing.Any:
        ...
    def __init__(self, match: typing.Any = ..., center_error_px: float = ..., width_error_pct: float = ..., height_error_pct: float = ..., axis_error_pct: float = ..., center_tolerance_px: float = ..., axis_tolerance_pct: float = ...) -> None:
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
    def axis_error_pct(self) -> float:
        """
        mean of the two relative axis errors, %
        """
    @axis_error_pct.setter
    def axis_error_pct(self, arg0: typing.SupportsFloat | typing.SupportsIndex) -> None:
        ...
    @property
    def axis_tolerance_pct(self) -> float:
        """
        the rule's width and height tolerance, %
        """
    @axis_tolerance_pct.setter
    def axis_tolerance_pct(self, arg0: typing.SupportsFloat | typing.SupportsIndex) -> None:
        ...
    @property
    def center_error_px(self) -> float:
        """
        distance of centres, px
        """
    @center_error_px.setter
    def center_error_px(self, arg0: typing.SupportsFloat | typing.SupportsIndex) -> None:
        ...
    @property
    def center_tolerance_px(self) -> float:
        """
        the rule's centre tolerance for this truth, px
        """
    @center_tolerance_px.setter
    def center_tolerance_px(self, arg0: typing.SupportsFloat | typing.SupportsIndex) -> None:
        ...
    @property
    def height_error_pct(self) -> float:
        """
        |h - H| / H * 100
        """
    @height_error_pct.setter
    def height_error_pct(self, arg0: typing.SupportsFloat | typing.SupportsIndex) -> None:
        ...
    @property
    def width_error_pct(self) -> float:
        """
        |w - W| / W * 100
        """
    @width_error_pct.setter
    def width_error_pct(self, arg0: typing.SupportsFloat | typing.SupportsIndex) -> None:
        ...
class FrameOutcome:
    """
    What happened on one frame.
    """
    __hash__: typing.ClassVar[None] = None
    _fields: typing.ClassVar[tuple] = ('truth', 'border_cut', 'detected', 'match', 'latency_ms', 'failed')
    detected: bool
    def __copy__(self) -> FrameOutcome:
        ...
    def __deepcopy__(self, memo: typing.Any) -> FrameOutcome:
        ...
    def __eq__(self, other: typing.Any) -> typing.Any:
        ...
    def __init__(self, truth: Truth = ..., border_cut: bool = ..., detected: typing.Any = ..., match: MatchResult = ..., latency_ms: float = ..., failed: bool = ...) -> None:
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
    def border_cut(self) -> bool:
        """
        positive frame whose truth leaves the image
        """
    @border_cut.setter
    def border_cut(self, arg0: bool) -> None:
        ...
    @property
    def failed(self) -> bool:
        """
        the frame could not be read
        """
    @failed.setter
    def failed(self, arg0: bool) -> None:
        ...
    @property
    def latency_ms(self) -> float:
        """
        time of the detection call
        """
    @latency_ms.setter
    def latency_ms(self, arg0: typing.SupportsFloat | typing.SupportsIndex) -> None:
        ...
    @property
    def match(self) -> MatchResult:
        """
        MatchResult (positive and detected)
        """
    @match.setter
    def match(self, arg0: MatchResult) -> None:
        ...
    @property
    def truth(self) -> Truth:
        """
        Truth of the frame
        """
    @truth.setter
    def truth(self, arg0: Truth) -> None:
        ...
class OutcomeKind:
    """
    Classification of one outcome.
    
    Members:
    
      TP
    
      FN
    
      FP_AND_FN
    
      FP
    
      TN
    
      UNANNOTATED
    
      UNSCORED
    """
    FN: typing.ClassVar[OutcomeKind]
    FP: typing.ClassVar[OutcomeKind]
    FP_AND_FN: typing.ClassVar[OutcomeKind]
    TN: typing.ClassVar[OutcomeKind]
    TP: typing.ClassVar[OutcomeKind]
    UNANNOTATED: typing.ClassVar[OutcomeKind]
    UNSCORED: typing.ClassVar[OutcomeKind]
    __members__: typing.ClassVar[dict[str, OutcomeKind]]
    @typing.overload
    def __eq__(self, other: OutcomeKind) -> bool:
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
    def __ne__(self, other: OutcomeKind) -> bool:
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
class LatencySummary:
    """
    Latency percentiles, ms.
    """
    __hash__: typing.ClassVar[None] = None
    _fields: typing.ClassVar[tuple] = ('median', 'p95', 'p99', 'max', 'samples')
    def __copy__(self) -> LatencySummary:
        ...
    def __deepcopy__(self, memo: typing.Any) -> LatencySummary:
        ...
    def __eq__(self, other: typing.Any) -> typing.Any:
        ...
    def __init__(self, median: float = ..., p95: float = ..., p99: float = ..., max: float = ..., samples: int = ...) -> None:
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
    def median(self) -> float:
        ...
    @median.setter
    def median(self, arg0: typing.SupportsFloat | typing.SupportsIndex) -> None:
        ...
    @property
    def p95(self) -> float:
        ...
    @p95.setter
    def p95(self, arg0: typing.SupportsFloat | typing.SupportsIndex) -> None:
        ...
    @property
    def p99(self) -> float:
        ...
    @p99.setter
    def p99(self, arg0: typing.SupportsFloat | typing.SupportsIndex) -> None:
        ...
    @property
    def samples(self) -> int:
        """
        frames timed (0: the figures are n/a)
        """
    @samples.setter
    def samples(self, arg0: typing.SupportsInt | typing.SupportsIndex) -> None:
        ...
class Metrics:
    """
    Detection metrics over frames. A ratio whose denominator is zero (precision without detections, recall without positives, F1 without TP/FP/FN, border-cut recall without border-cut frames, the medians without a TP) is None, never 0 or 1.
    """
    __hash__: typing.ClassVar[None] = None
    _fields: typing.ClassVar[tuple] = ('frames', 'tp', 'fp', 'fn', 'tn', 'positives', 'negatives', 'precision', 'recall', 'f1', 'fp_rate_no_target', 'center_error_px_median', 'axis_error_pct_median', 'frames_border_cut', 'tp_border_cut', 'recall_border_cut', 'frames_unannotated', 'detected_unannotated', 'frames_failed', 'latency_ms')
    def __copy__(self) -> Metrics:
        ...
    def __deepcopy__(self, memo: typing.Any) -> Metrics:
        ...
    def __eq__(self, other: typing.Any) -> typing.Any:
        ...
    def __init__(self, frames: int = ..., tp: int = ..., fp: int = ..., fn: int = ..., tn: int = ..., positives: int = ..., negatives: int = ..., precision: float | None = ..., recall: float | None = ..., f1: float | None = ..., fp_rate_no_target: float | None = ..., center_error_px_median: float | None = ..., axis_error_pct_median: float | None = ..., frames_border_cut: int = ..., tp_border_cut: int = ..., recall_border_cut: float | None = ..., frames_unannotated: int = ..., detected_unannotated: int = ..., frames_failed: int = ..., latency_ms: LatencySummary = ...) -> None:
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
    def axis_error_pct_median(self) -> float | None:
        """
        over TPs
        """
    @axis_error_pct_median.setter
    def axis_error_pct_median(self, arg0: typing.SupportsFloat | typing.SupportsIndex | None) -> None:
        ...
    @property
    def center_error_px_median(self) -> float | None:
        """
        over TPs
        """
    @center_error_px_median.setter
    def center_error_px_median(self, arg0: typing.SupportsFloat | typing.SupportsIndex | None) -> None:
        ...
    @property
    def detected_unannotated(self) -> int:
        ...
    @detected_unannotated.setter
    def detected_unannotated(self, arg0: typing.SupportsInt | typing.SupportsIndex) -> None:
        ...
    @property
    def f1(self) -> float | None:
        """
        2 tp / (2 tp + fp + fn), or None
        """
    @f1.setter
    def f1(self, arg0: typing.SupportsFloat | typing.SupportsIndex | None) -> None:
        ...
    @property
    def fn(self) -> int:
        ...
    @fn.setter
    def fn(self, arg0: typing.SupportsInt | typing.SupportsIndex) -> None:
        ...
    @property
    def fp(self) -> int:
        ...
    @fp.setter
    def fp(self, arg0: typing.SupportsInt | typing.SupportsIndex) -> None:
        ...
    @property
    def fp_rate_no_target(self) -> float | None:
        """
        FP on negatives / negatives
        """
    @fp_rate_no_target.setter
    def fp_rate_no_target(self, arg0: typing.SupportsFloat | typing.SupportsIndex | None) -> None:
        ...
    @property
    def frames(self) -> int:
        """
        scored frames: positives + negatives
        """
    @frames.setter
    def frames(self, arg0: typing.SupportsInt | typing.SupportsIndex) -> None:
        ...
    @property
    def frames_border_cut(self) -> int:
        ...
    @frames_border_cut.setter
    def frames_border_cut(self, arg0: typing.SupportsInt | typing.SupportsIndex) -> None:
        ...
    @property
    def frames_failed(self) -> int:
        """
        frames that could not be read
        """
    @frames_failed.setter
    def frames_failed(self, arg0: typing.SupportsInt | typing.SupportsIndex) -> None:
        ...
    @property
    def frames_unannotated(self) -> int:
        ...
    @frames_unannotated.setter
    def frames_unannotated(self, arg0: typing.SupportsInt | typing.SupportsIndex) -> None:
        ...
    @property
    def latency_ms(self) -> LatencySummary:
        """
        LatencySummary
        """
    @latency_ms.setter
    def latency_ms(self, arg0: LatencySummary) -> None:
        ...
    @property
    def negatives(self) -> int:
        ...
    @negatives.setter
    def negatives(self, arg0: typing.SupportsInt | typing.SupportsIndex) -> None:
        ...
    @property
    def positives(self) -> int:
        ...
    @positives.setter
    def positives(self, arg0: typing.SupportsInt | typing.SupportsIndex) -> None:
        ...
    @property
    def precision(self) -> float | None:
        """
        tp / (tp + fp), or None
        """
    @precision.setter
    def precision(self, arg0: typing.SupportsFloat | typing.SupportsIndex | None) -> None:
        ...
    @property
    def recall(self) -> float | None:
        """
        tp / (tp + fn), or None
        """
    @recall.setter
    def recall(self, arg0: typing.SupportsFloat | typing.SupportsIndex | None) -> None:
        ...
    @property
    def recall_border_cut(self) -> float | None:
        """
        tp_border_cut / frames_border_cut, or None
        """
    @recall_border_cut.setter
    def recall_border_cut(self, arg0: typing.SupportsFloat | typing.SupportsIndex | None) -> None:
        ...
    @property
    def tn(self) -> int:
        ...
    @tn.setter
    def tn(self, arg0: typing.SupportsInt | typing.SupportsIndex) -> None:
        ...
    @property
    def tp(self) -> int:
        ...
    @tp.setter
    def tp(self, arg0: typing.SupportsInt | typing.SupportsIndex) -> None:
        ...
    @property
    def tp_border_cut(self) -> int:
        ...
    @tp_border_cut.setter
    def tp_border_cut(self, arg0: typing.SupportsInt | typing.SupportsIndex) -> None:
        ...
class MetricsAccumulator:
    """
    Collects one FrameOutcome per frame; compute() the metrics.
    """
    def __init__(self) -> None:
        ...
    def __len__(self) -> int:
        ...
    def add(self, outcome: FrameOutcome) -> None:
        ...
    def compute(self) -> Metrics:
        ...
    def merge(self, other: MetricsAccumulator) -> None:
        ...
    @property
    def outcomes(self) -> list[FrameOutcome]:
        ...
class MetricRecord:
    """
    The metric columns of a run/eval record (with a camera): a bag message's header stamp, the ring in undistorted px and the deck in metres, camera frame (x right, y down, z forward; docs/camera.md).
    """
    __hash__: typing.ClassVar[None] = None
    _fields: typing.ClassVar[tuple] = ('stamp_ns', 'undistorted', 'ellipse_undistorted', 'pose', 'p_cam_deck_m', 'n_cam_deck', 'position_std_m', 'pose_ambiguity')
    def __copy__(self) -> MetricRecord:
        ...
    def __deepcopy__(self, memo: typing.Any) -> MetricRecord:
        ...
    def __eq__(self, other: typing.Any) -> typing.Any:
        ...
    def __init__(self, stamp_ns: int = ..., undistorted: bool = ..., ellipse_undistorted: AnnotatedEllipse = ..., pose: bool = ..., p_cam_deck_m: typing.Annotated[list[float], "FixedSize(3)"] = ..., n_cam_deck: typing.Annotated[list[float], "FixedSize(3)"] = ..., position_std_m: float = ..., pose_ambiguity: str = ...) -> None:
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
    def ellipse_undistorted(self) -> AnnotatedEllipse:
        """
        AnnotatedEllipse, undistorted px
        """
    @ellipse_undistorted.setter
    def ellipse_undistorted(self, arg0: AnnotatedEllipse) -> None:
        ...
    @property
    def n_cam_deck(self) -> typing.Annotated[list[float], "FixedSize(3)"]:
        """
        unit deck normal towards the camera
        """
    @n_cam_deck.setter
    def n_cam_deck(self, arg0: typing.Annotated[collections.abc.Sequence[typing.SupportsFloat | typing.SupportsIndex], "FixedSize(3)"]) -> None:
        ...
    @property
    def p_cam_deck_m(self) -> typing.Annotated[list[float], "FixedSize(3)"]:
        """
        deck centre (x, y, z), m
        """
    @p_cam_deck_m.setter
    def p_cam_deck_m(self, arg0: typing.Annotated[collections.abc.Sequence[typing.SupportsFloat | typing.SupportsIndex], "FixedSize(3)"]) -> None:
        ...
    @property
    def pose(self) -> bool:
        """
        the pose fields are set
        """
    @pose.setter
    def pose(self, arg0: bool) -> None:
        ...
    @property
    def pose_ambiguity(self) -> str:
        """
        how the two-fold ambiguity was settled: unique | cross | gravity | unresolved
        """
    @pose_ambiguity.setter
    def pose_ambiguity(self, arg0: str) -> None:
        ...
    @property
    def position_std_m(self) -> float:
        """
        sqrt of the largest eigenvalue of the position covariance, m
        """
    @position_std_m.setter
    def position_std_m(self, arg0: typing.SupportsFloat | typing.SupportsIndex) -> None:
        ...
    @property
    def stamp_ns(self) -> int:
        """
        a bag message's header stamp, ns; -1: none
        """
    @stamp_ns.setter
    def stamp_ns(self, arg0: typing.SupportsInt | typing.SupportsIndex) -> None:
        ...
    @property
    def undistorted(self) -> bool:
        """
        ellipse_undistorted is set
        """
    @undistorted.setter
    def undistorted(self, arg0: bool) -> None:
        ...
class RunRecord:
    """
    One frame of `deckbench run` / `deck run` (README: Results files); write it with csv_row / json_fields.
    """
    __hash__: typing.ClassVar[None] = None
    _fields: typing.ClassVar[tuple] = ('file', 'found', 'ellipse', 'confidence', 'ms', 'error', 'sequence', 'frame', 't_s', 'track_status', 'error_message', 'metric')
    found: bool
    def __copy__(self) -> RunRecord:
        ...
    def __deepcopy__(self, memo: typing.Any) -> RunRecord:
        ...
    def __eq__(self, other: typing.Any) -> typing.Any:
        ...
    def __init__(self, file: str = ..., found: typing.Any = ..., ellipse: AnnotatedEllipse = ..., confidence: float = ..., ms: float = ..., error: FrameError = ..., sequence: str = ..., frame: int = ..., t_s: float = ..., track_status: str = ..., error_message: str = ..., metric: MetricRecord = ...) -> None:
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
    def confidence(self) -> float:
        """
        when found, [0, 1]
        """
    @confidence.setter
    def confidence(self, arg0: typing.SupportsFloat | typing.SupportsIndex) -> None:
        ...
    @property
    def ellipse(self) -> AnnotatedEllipse:
        """
        AnnotatedEllipse, when found
        """
    @ellipse.setter
    def ellipse(self, arg0: AnnotatedEllipse) -> None:
        ...
    @property
    def error(self) -> FrameError:
        """
        FrameError
        """
    @error.setter
    def error(self, arg0: FrameError) -> None:
        ...
    @property
    def error_message(self) -> str:
        """
        naming the file
        """
    @error_message.setter
    def error_message(self, arg0: str) -> None:
        ...
    @property
    def file(self) -> str:
        """
        image path, or '<video>#<index>'
        """
    @file.setter
    def file(self, arg0: str) -> None:
        ...
    @property
    def frame(self) -> int:
        """
        0-based index in the sequence or video
        """
    @frame.setter
    def frame(self, arg0: typing.SupportsInt | typing.SupportsIndex) -> None:
        ...
    @property
    def metric(self) -> MetricRecord:
        """
        MetricRecord: with a camera, and a bag message's stamp
        """
    @metric.setter
    def metric(self, arg0: MetricRecord) -> None:
        ...
    @property
    def ms(self) -> float:
        """
        time of the detection or tracking call, ms
        """
    @ms.setter
    def ms(self, arg0: typing.SupportsFloat | typing.SupportsIndex) -> None:
        ...
    @property
    def sequence(self) -> str:
        """
        the input's unique name
        """
    @sequence.setter
    def sequence(self, arg0: str) -> None:
        ...
    @property
    def t_s(self) -> float:
        """
        frame time, s (nan: none)
        """
    @t_s.setter
    def t_s(self, arg0: typing.SupportsFloat | typing.SupportsIndex) -> None:
        ...
    @property
    def track_status(self) -> str:
        """
        with tracking: 'detected', 'predicted' or 'lost'
        """
    @track_status.setter
    def track_status(self, arg0: str) -> None:
        ...
class EvalRecord:
    """
    One frame of `deckbench eval` / `deck eval`.
    """
    __hash__: typing.ClassVar[None] = None
    _fields: typing.ClassVar[tuple] = ('sequence', 'file', 'truth', 'border_cut', 'found', 'ellipse', 'confidence', 'outcome', 'scored_match', 'center_error_px', 'axis_error_pct', 'ms', 'track_status', 'reason', 'error', 'error_message', 'metric')
    border_cut: bool
    error_message: str
    file: str
    found: bool
    sequence: str
    track_status: str
    def __copy__(self) -> EvalRecord:
        ...
    def __deepcopy__(self, memo: typing.Any) -> EvalRecord:
        ...
    def __eq__(self, other: typing.Any) -> typing.Any:
        ...
    def __init__(self, sequence: typing.Any = ..., file: typing.Any = ..., truth: Truth = ..., border_cut: typing.Any = ..., found: typing.Any = ..., ellipse: AnnotatedEllipse = ..., confidence: float = ..., outcome: OutcomeKind = ..., scored_match: bool = ..., center_error_px: float = ..., axis_error_pct: float = ..., ms: float = ..., track_status: typing.Any = ..., reason: str = ..., error: FrameError = ..., error_message: typing.Any = ..., metric: MetricRecord = ...) -> None:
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
    def axis_error_pct(self) -> float:
        ...
    @axis_error_pct.setter
    def axis_error_pct(self, arg0: typing.SupportsFloat | typing.SupportsIndex) -> None:
        ...
    @property
    def center_error_px(self) -> float:
        ...
    @center_error_px.setter
    def center_error_px(self, arg0: typing.SupportsFloat | typing.SupportsIndex) -> None:
        ...
    @property
    def confidence(self) -> float:
        ...
    @confidence.setter
    def confidence(self, arg0: typing.SupportsFloat | typing.SupportsIndex) -> None:
        ...
    @property
    def ellipse(self) -> AnnotatedEllipse:
        """
        AnnotatedEllipse, when found
        """
    @ellipse.setter
    def ellipse(self, arg0: AnnotatedEllipse) -> None:
        ...
    @property
    def error(self) -> FrameError:
        """
        FrameError
        """
    @error.setter
    def error(self, arg0: FrameError) -> None:
        ...
    @property
    def metric(self) -> MetricRecord:
        """
        MetricRecord: with a camera, and a bag message's stamp
        """
    @metric.setter
    def metric(self, arg0: MetricRecord) -> None:
        ...
    @property
    def ms(self) -> float:
        ...
    @ms.setter
    def ms(self, arg0: typing.SupportsFloat | typing.SupportsIndex) -> None:
        ...
    @property
    def outcome(self) -> OutcomeKind:
        """
        OutcomeKind
        """
    @outcome.setter
    def outcome(self, arg0: OutcomeKind) -> None:
        ...
    @property
    def reason(self) -> str:
        """
        why a wrong frame is wrong (explain_outcome)
        """
    @reason.setter
    def reason(self, arg0: str) -> None:
        ...
    @property
    def scored_match(self) -> bool:
        """
        found on a positive frame: the two errors are set
        """
    @scored_match.setter
    def scored_match(self, arg0: bool) -> None:
        ...
    @property
    def truth(self) -> Truth:
        """
        Truth
        """
    @truth.setter
    def truth(self, arg0: Truth) -> None:
        ...
class RunSummary:
    """
    Counts over the frames of a run.
    """
    __hash__: typing.ClassVar[None] = None
    _fields: typing.ClassVar[tuple] = ('inputs', 'inputs_unusable', 'frames', 'found', 'unreadable', 'unsupported', 'truncated', 'corrupt', 'decoder_warnings', 'ms')
    def __copy__(self) -> RunSummary:
        ...
    def __deepcopy__(self, memo: typing.Any) -> RunSummary:
        ...
    def __eq__(self, other: typing.Any) -> typing.Any:
        ...
    def __init__(self, inputs: int = ..., inputs_unusable: int = ..., frames: int = ..., found: int = ..., unreadable: int = ..., unsupported: int = ..., truncated: int = ..., corrupt: int = ..., decoder_warnings: int = ..., ms: list[float] = ...) -> None:
        """
        Fields by position (declaration order) or keyword; the others keep their documented defaults.
        """
    def __reduce__(self) -> tuple[type, tuple]:
        ...
    def __repr__(self) -> str:
        ...
    def add(self, record: RunRecord, warnings: typing.SupportsInt | typing.SupportsIndex = 0) -> None:
        """
        Counts one record (and its decoder warnings).
        """
    def to_dict(self) -> dict:
        """
        The fields as a dict (nested structs as dicts); `Type(**d)` rebuilds it.
        """
    def usable(self) -> int:
        """
        frames that had pixels
        """
    @property
    def corrupt(self) -> int:
        ...
    @corrupt.setter
    def corrupt(self, arg0: typing.SupportsInt | typing.SupportsIndex) -> None:
        ...
    @property
    def decoder_warnings(self) -> int:
        ...
    @decoder_warnings.setter
    def decoder_warnings(self, arg0: typing.SupportsInt | typing.SupportsIndex) -> None:
        ...
    @property
    def found(self) -> int:
        ...
    @found.setter
    def found(self, arg0: typing.SupportsInt | typing.SupportsIndex) -> None:
        ...
    @property
    def frames(self) -> int:
        """
        records
        """
    @frames.setter
    def frames(self, arg0: typing.SupportsInt | typing.SupportsIndex) -> None:
        ...
    @property
    def inputs(self) -> int:
        """
        paths given
        """
    @inputs.setter
    def inputs(self, arg0: typing.SupportsInt | typing.SupportsIndex) -> None:
        ...
    @property
    def inputs_unusable(self) -> int:
        """
        paths that gave no frame at all
        """
    @inputs_unusable.setter
    def inputs_unusable(self, arg0: typing.SupportsInt | typing.SupportsIndex) -> None:
        ...
    @property
    def ms(self) -> list[float]:
        """
        per frame with pixels
        """
    @ms.setter
    def ms(self, arg0: collections.abc.Sequence[typing.SupportsFloat | typing.SupportsIndex]) -> None:
        ...
    @property
    def truncated(self) -> int:
        ...
    @truncated.setter
    def truncated(self, arg0: typing.SupportsInt | typing.SupportsIndex) -> None:
        ...
    @property
    def unreadable(self) -> int:
        ...
    @unreadable.setter
    def unreadable(self, arg0: typing.SupportsInt | typing.SupportsIndex) -> None:
        ...
    @property
    def unsupported(self) -> int:
        ...
    @unsupported.setter
    def unsupported(self, arg0: typing.SupportsInt | typing.SupportsIndex) -> None:
        ...
class RobustLoss:
    """
    Robust loss on the orthogonal distance.
    
    Members:
    
      NONE : plain least squares
    
      HUBER : quadratic then linear
    
      CAUCHY : log(1 + (d/s)^2)
    """
    CAUCHY: typing.ClassVar[RobustLoss]
    HUBER: typing.ClassVar[RobustLoss]
    NONE: typing.ClassVar[RobustLoss]
    __members__: typing.ClassVar[dict[str, RobustLoss]]
    @typing.overload
    def __eq__(self, other: RobustLoss) -> bool:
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
    def __ne__(self, other: RobustLoss) -> bool:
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
class EdgePolarity:
    """
    Intensity step across the refined edge.
    
    Members:
    
      DARK_INSIDE : outer edge of the black ring
    
      BRIGHT_INSIDE : inner edge of the ring
    
      ANY : strongest gradient
    """
    ANY: typing.ClassVar[EdgePolarity]
    BRIGHT_INSIDE: typing.ClassVar[EdgePolarity]
    DARK_INSIDE: typing.ClassVar[EdgePolarity]
    __members__: typing.ClassVar[dict[str, EdgePolarity]]
    @typing.overload
    def __eq__(self, other: EdgePolarity) -> bool:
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
    def __ne__(self, other: EdgePolarity) -> bool:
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
class EllipseRefinerParams:
    """
    Parameters of the ellipse refiner.
    """
    __hash__: typing.ClassVar[None] = None
    _fields: typing.ClassVar[tuple] = ('loss', 'loss_scale_px', 'max_iterations', 'min_points', 'min_semi_axis_px', 'search_band_px', 'refine_band_px', 'passes', 'num_normals', 'profile_step_px', 'min_gradient', 'max_normal_angle_deg', 'polarity')
    def __copy__(self) -> EllipseRefinerParams:
        ...
    def __deepcopy__(self, memo: typing.Any) -> EllipseRefinerParams:
        ...
    def __eq__(self, other: typing.Any) -> typing.Any:
        ...
    def __init__(self, loss: RobustLoss = ..., loss_scale_px: float = ..., max_iterations: int = ..., min_points: int = ..., min_semi_axis_px: float = ..., search_band_px: float = ..., refine_band_px: float = ..., passes: int = ..., num_normals: int = ..., profile_step_px: float = ..., min_gradient: float = ..., max_normal_angle_deg: float = ..., polarity: EdgePolarity = ...) -> None:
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
    def loss(self) -> RobustLoss:
        """
        RobustLoss
        """
    @loss.setter
    def loss(self, arg0: RobustLoss) -> None:
        ...
    @property
    def loss_scale_px(self) -> float:
        """
        scale of the loss, px, > 0
        """
    @loss_scale_px.setter
    def loss_scale_px(self, arg0: typing.SupportsFloat | typing.SupportsIndex) -> None:
        ...
    @property
    def max_iterations(self) -> int:
        """
        Ceres iterations per solve, [1, 1000]
        """
    @max_iterations.setter
    def max_iterations(self, arg0: typing.SupportsInt | typing.SupportsIndex) -> None:
        ...
    @property
    def max_normal_angle_deg(self) -> float:
        """
        deg, (0, 90]
        """
    @max_normal_angle_deg.setter
    def max_normal_angle_deg(self, arg0: typing.SupportsFloat | typing.SupportsIndex) -> None:
        ...
    @property
    def min_gradient(self) -> float:
        """
        grey levels per px, >= 0
        """
    @min_gradient.setter
    def min_gradient(self, arg0: typing.SupportsFloat | typing.SupportsIndex) -> None:
        ...
    @property
    def min_points(self) -> int:
        """
        points needed for a usable result
        """
    @min_points.setter
    def min_points(self, arg0: typing.SupportsInt | typing.SupportsIndex) -> None:
        ...
    @property
    def min_semi_axis_px(self) -> float:
        """
        semi-axis lower bound, px
        """
    @min_semi_axis_px.setter
    def min_semi_axis_px(self, arg0: typing.SupportsFloat | typing.SupportsIndex) -> None:
        ...
    @property
    def num_normals(self) -> int:
        """
        normals sampled, [8, 4096]
        """
    @num_normals.setter
    def num_normals(self, arg0: typing.SupportsInt | typing.SupportsIndex) -> None:
        ...
    @property
    def passes(self) -> int:
        """
        collect-and-solve passes, [1, 5]
        """
    @passes.setter
    def passes(self, arg0: typing.SupportsInt | typing.SupportsIndex) -> None:
        ...
    @property
    def polarity(self) -> EdgePolarity:
        """
        EdgePolarity
        """
    @polarity.setter
    def polarity(self, arg0: EdgePolarity) -> None:
        ...
    @property
    def profile_step_px(self) -> float:
        """
        profile spacing, px, [0.1, 2]
        """
    @profile_step_px.setter
    def profile_step_px(self, arg0: typing.SupportsFloat | typing.SupportsIndex) -> None:
        ...
    @property
    def refine_band_px(self) -> float:
        """
        half-width for later passes, px
        """
    @refine_band_px.setter
    def refine_band_px(self, arg0: typing.SupportsFloat | typing.SupportsIndex) -> None:
        ...
    @property
    def search_band_px(self) -> float:
        """
        half-width of the first edge search along normals, px
        """
    @search_band_px.setter
    def search_band_px(self, arg0: typing.SupportsFloat | typing.SupportsIndex) -> None:
        ...
class RefineSummary:
    """
    What one refinement did.
    """
    __hash__: typing.ClassVar[None] = None
    _fields: typing.ClassVar[tuple] = ('usable', 'iterations', 'initial_cost', 'final_cost', 'rms_px', 'points_found', 'points_used', 'passes', 'message')
    message: str
    def __copy__(self) -> RefineSummary:
        ...
    def __deepcopy__(self, memo: typing.Any) -> RefineSummary:
        ...
    def __eq__(self, other: typing.Any) -> typing.Any:
        ...
    def __init__(self, usable: bool = ..., iterations: int = ..., initial_cost: float = ..., final_cost: float = ..., rms_px: float = ..., points_found: int = ..., points_used: int = ..., passes: int = ..., message: typing.Any = ...) -> None:
        """
        Fields by position (declaration order) or keyword; the others keep their documented defaults.
        """
    def __reduce__(self) -> tuple[type, tuple]:
        ...
    def __repr__(self) -> str:
        ...
    def brief_report(self) -> str:
        ...
    def to_dict(self) -> dict:
        """
        The fields as a dict (nested structs as dicts); `Type(**d)` rebuilds it.
        """
    @property
    def final_cost(self) -> float:
        ...
    @final_cost.setter
    def final_cost(self, arg0: typing.SupportsFloat | typing.SupportsIndex) -> None:
        ...
    @property
    def initial_cost(self) -> float:
        ...
    @initial_cost.setter
    def initial_cost(self, arg0: typing.SupportsFloat | typing.SupportsIndex) -> None:
        ...
    @property
    def iterations(self) -> int:
        """
        Ceres iterations, all passes
        """
    @iterations.setter
    def iterations(self, arg0: typing.SupportsInt | typing.SupportsIndex) -> None:
        ...
    @property
    def passes(self) -> int:
        ...
    @passes.setter
    def passes(self, arg0: typing.SupportsInt | typing.SupportsIndex) -> None:
        ...
    @property
    def points_found(self) -> int:
        ...
    @points_found.setter
    def points_found(self, arg0: typing.SupportsInt | typing.SupportsIndex) -> None:
        ...
    @property
    def points_used(self) -> int:
        ...
    @points_used.setter
    def points_used(self, arg0: typing.SupportsInt | typing.SupportsIndex) -> None:
        ...
    @property
    def rms_px(self) -> float:
        """
        RMS orthogonal distance at the result, px
        """
    @rms_px.setter
    def rms_px(self, arg0: typing.SupportsFloat | typing.SupportsIndex) -> None:
        ...
    @property
    def usable(self) -> bool:
        """
        the result can replace the initial ellipse
        """
    @usable.setter
    def usable(self, arg0: bool) -> None:
        ...
class EllipseRefiner:
    """
    Geometric (orthogonal-distance) ellipse refinement with Ceres.
    """
    def __init__(self, params: EllipseRefinerParams | None = None) -> None:
        ...
    def last_points(self) -> numpy.typing.NDArray[numpy.float64]:
        """
        Edge points of the last refine_on_image pass, (N, 2) array.
        """
    def refine(self, init: Ellipse, points: typing.Annotated[numpy.typing.ArrayLike, numpy.float64]) -> tuple[Ellipse, RefineSummary]:
        """
        (ellipse, RefineSummary) refined on (N, 2) points; the initial ellipse when not usable.
        """
    def refine_on_image(self, image: typing.Any, init: Ellipse) -> tuple[Ellipse, RefineSummary]:
        """
        (ellipse, RefineSummary): edge points searched along the normals of `init`.
        """
    @property
    def params(self) -> EllipseRefinerParams:
        ...
class EllipseFilterParams:
    """
    Constant-velocity Kalman filter on (cx, cy, a, b, theta).
    """
    __hash__: typing.ClassVar[None] = None
    _fields: typing.ClassVar[tuple] = ('center_accel_px_s2', 'axis_accel_px_s2', 'angle_accel_rad_s2', 'center_sigma_px', 'axis_sigma_px', 'angle_sigma_rad', 'angle_roundness_rad_px', 'init_rate_sigma_px_s', 'init_angle_rate_sigma_rad_s', 'max_dt_s')
    def __copy__(self) -> EllipseFilterParams:
        ...
    def __deepcopy__(self, memo: typing.Any) -> EllipseFilterParams:
        ...
    def __eq__(self, other: typing.Any) -> typing.Any:
        ...
    def __init__(self, center_accel_px_s2: float = ..., axis_accel_px_s2: float = ..., angle_accel_rad_s2: float = ..., center_sigma_px: float = ..., axis_sigma_px: float = ..., angle_sigma_rad: float = ..., angle_roundness_rad_px: float = ..., init_rate_sigma_px_s: float = ..., init_angle_rate_sigma_rad_s: float = ..., max_dt_s: float = ...) -> None:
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
    def angle_accel_rad_s2(self) -> float:
        """
        process noise, rad/s^2
        """
    @angle_accel_rad_s2.setter
    def angle_accel_rad_s2(self, arg0: typing.SupportsFloat | typing.SupportsIndex) -> None:
        ...
    @property
    def angle_roundness_rad_px(self) -> float:
        """
        angle noise growth for near-circles
        """
    @angle_roundness_rad_px.setter
    def angle_roundness_rad_px(self, arg0: typing.SupportsFloat | typing.SupportsIndex) -> None:
        ...
    @property
    def angle_sigma_rad(self) -> float:
        """
        measurement noise, rad
        """
    @angle_sigma_rad.setter
    def angle_sigma_rad(self, arg0: typing.SupportsFloat | typing.SupportsIndex) -> None:
        ...
    @property
    def axis_accel_px_s2(self) -> float:
        """
        process noise, px/s^2
        """
    @axis_accel_px_s2.setter
    def axis_accel_px_s2(self, arg0: typing.SupportsFloat | typing.SupportsIndex) -> None:
        ...
    @property
    def axis_sigma_px(self) -> float:
        """
        measurement noise, px
        """
    @axis_sigma_px.setter
    def axis_sigma_px(self, arg0: typing.SupportsFloat | typing.SupportsIndex) -> None:
        ...
    @property
    def center_accel_px_s2(self) -> float:
        """
        process noise, px/s^2
        """
    @center_accel_px_s2.setter
    def center_accel_px_s2(self, arg0: typing.SupportsFloat | typing.SupportsIndex) -> None:
        ...
    @property
    def center_sigma_px(self) -> float:
        """
        measurement noise, px
        """
    @center_sigma_px.setter
    def center_sigma_px(self, arg0: typing.SupportsFloat | typing.SupportsIndex) -> None:
        ...
    @property
    def init_angle_rate_sigma_rad_s(self) -> float:
        ...
    @init_angle_rate_sigma_rad_s.setter
    def init_angle_rate_sigma_rad_s(self, arg0: typing.SupportsFloat | typing.SupportsIndex) -> None:
        ...
    @property
    def init_rate_sigma_px_s(self) -> float:
        ...
    @init_rate_sigma_px_s.setter
    def init_rate_sigma_px_s(self, arg0: typing.SupportsFloat | typing.SupportsIndex) -> None:
        ...
    @property
    def max_dt_s(self) -> float:
        """
        longest prediction step, s (larger gaps use it)
        """
    @max_dt_s.setter
    def max_dt_s(self, arg0: typing.SupportsFloat | typing.SupportsIndex) -> None:
        ...
class DeckTrackerParams:
    """
    Tracker parameters (the commonly tuned fields are bound; the others keep their C++ defaults, see deck/track/deck_tracker.hpp).
    """
    __hash__: typing.ClassVar[None] = None
    _fields: typing.ClassVar[tuple] = ('detector', 'filter', 'gate_mahalanobis_sq', 'gate_max_axis_ratio', 'max_coast_frames', 'reacquire_after_outliers', 'roi_scale', 'roi_margin_px', 'roi_sigmas', 'roi_max_area_fraction', 'fast_path', 'close_range', 'close_range_update', 'close_range_gate_mahalanobis_sq', 'close_range_max_frames', 'cut_noise_gain', 'refine', 'refiner')
    def __copy__(self) -> DeckTrackerParams:
        ...
    def __deepcopy__(self, memo: typing.Any) -> DeckTrackerParams:
        ...
    def __eq__(self, other: typing.Any) -> typing.Any:
        ...
    def __init__(self, detector: DeckDetectorParams = ..., filter: EllipseFilterParams = ..., gate_mahalanobis_sq: float = ..., gate_max_axis_ratio: float = ..., max_coast_frames: int = ..., reacquire_after_outliers: int = ..., roi_scale: float = ..., roi_margin_px: float = ..., roi_sigmas: float = ..., roi_max_area_fraction: float = ..., fast_path: bool = ..., close_range: bool = ..., close_range_update: bool = ..., close_range_gate_mahalanobis_sq: float = ..., close_range_max_frames: int = ..., cut_noise_gain: float = ..., refine: bool = ..., refiner: EllipseRefinerParams = ...) -> None:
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
    def close_range(self) -> bool:
        """
        run the close-range estimator (cross, square, tag) when the ring is big, cut or lost
        """
    @close_range.setter
    def close_range(self, arg0: bool) -> None:
        ...
    @property
    def close_range_gate_mahalanobis_sq(self) -> float:
        """
        gate on the close-range centre (2 dof), > 0
        """
    @close_range_gate_mahalanobis_sq.setter
    def close_range_gate_mahalanobis_sq(self, arg0: typing.SupportsFloat | typing.SupportsIndex) -> None:
        ...
    @property
    def close_range_max_frames(self) -> int:
        """
        frames carried by close-range centres since the last ring, [0, 100000]
        """
    @close_range_max_frames.setter
    def close_range_max_frames(self, arg0: typing.SupportsInt | typing.SupportsIndex) -> None:
        ...
    @property
    def close_range_update(self) -> bool:
        """
        feed close-range centres into the filter; they carry the track while the ring is out of view
        """
    @close_range_update.setter
    def close_range_update(self, arg0: bool) -> None:
        ...
    @property
    def cut_noise_gain(self) -> float:
        """
        noise factor growth for border-cut rings, >= 0 (0: off)
        """
    @cut_noise_gain.setter
    def cut_noise_gain(self, arg0: typing.SupportsFloat | typing.SupportsIndex) -> None:
        ...
    @property
    def detector(self) -> DeckDetectorParams:
        """
        DeckDetectorParams of the default source
        """
    @detector.setter
    def detector(self, arg0: DeckDetectorParams) -> None:
        ...
    @property
    def fast_path(self) -> bool:
        """
        ring-edge probe before any detector call
        """
    @fast_path.setter
    def fast_path(self, arg0: bool) -> None:
        ...
    @property
    def filter(self) -> EllipseFilterParams:
        """
        EllipseFilterParams
        """
    @filter.setter
    def filter(self, arg0: EllipseFilterParams) -> None:
        ...
    @property
    def gate_mahalanobis_sq(self) -> float:
        """
        gate on the squared Mahalanobis innovation (5 dof), > 0
        """
    @gate_mahalanobis_sq.setter
    def gate_mahalanobis_sq(self, arg0: typing.SupportsFloat | typing.SupportsIndex) -> None:
        ...
    @property
    def gate_max_axis_ratio(self) -> float:
        """
        a candidate whose semi-axes differ from the prediction's by more than this factor fails the gate, >= 1 (0: off)
        """
    @gate_max_axis_ratio.setter
    def gate_max_axis_ratio(self, arg0: typing.SupportsFloat | typing.SupportsIndex) -> None:
        ...
    @property
    def max_coast_frames(self) -> int:
        """
        missed frames coasted, [0, 1000]
        """
    @max_coast_frames.setter
    def max_coast_frames(self, arg0: typing.SupportsInt | typing.SupportsIndex) -> None:
        ...
    @property
    def reacquire_after_outliers(self) -> int:
        """
        [0, 100]
        """
    @reacquire_after_outliers.setter
    def reacquire_after_outliers(self, arg0: typing.SupportsInt | typing.SupportsIndex) -> None:
        ...
    @property
    def refine(self) -> bool:
        """
        refine accepted detections with EllipseRefiner
        """
    @refine.setter
    def refine(self, arg0: bool) -> None:
        ...
    @property
    def refiner(self) -> EllipseRefinerParams:
        """
        EllipseRefinerParams
        """
    @refiner.setter
    def refiner(self, arg0: EllipseRefinerParams) -> None:
        ...
    @property
    def roi_margin_px(self) -> float:
        """
        >= 0
        """
    @roi_margin_px.setter
    def roi_margin_px(self, arg0: typing.SupportsFloat | typing.SupportsIndex) -> None:
        ...
    @property
    def roi_max_area_fraction(self) -> float:
        """
        (0, 1]
        """
    @roi_max_area_fraction.setter
    def roi_max_area_fraction(self, arg0: typing.SupportsFloat | typing.SupportsIndex) -> None:
        ...
    @property
    def roi_scale(self) -> float:
        """
        >= 1
        """
    @roi_scale.setter
    def roi_scale(self, arg0: typing.SupportsFloat | typing.SupportsIndex) -> None:
        ...
    @property
    def roi_sigmas(self) -> float:
        """
        >= 0
        """
    @roi_sigmas.setter
    def roi_sigmas(self, arg0: typing.SupportsFloat | typing.SupportsIndex) -> None:
        ...
class FrameInput:
    """
    Whether DeckTracker processed a frame.
    
    Members:
    
      ACCEPTED : processed
    
      TIME_NOT_FINITE : t_s is NaN or infinite
    
      TIME_NOT_INCREASING : t_s is not after the last accepted frame's
    """
    ACCEPTED: typing.ClassVar[FrameInput]
    TIME_NOT_FINITE: typing.ClassVar[FrameInput]
    TIME_NOT_INCREASING: typing.ClassVar[FrameInput]
    __members__: typing.ClassVar[dict[str, FrameInput]]
    @typing.overload
    def __eq__(self, other: FrameInput) -> bool:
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
    def __ne__(self, other: FrameInput) -> bool:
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
class TrackStatus:
    """
    Members:
    
      DETECTED : a gated detection updated the track
    
      PREDICTED : coasting on the prediction
    
      LOST : no track
    """
    DETECTED: typing.ClassVar[TrackStatus]
    LOST: typing.ClassVar[TrackStatus]
    PREDICTED: typing.ClassVar[TrackStatus]
    __members__: typing.ClassVar[dict[str, TrackStatus]]
    @typing.overload
    def __eq__(self, other: TrackStatus) -> bool:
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
    def __ne__(self, other: TrackStatus) -> bool:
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
class CenterSource:
    """
    Members:
    
      NONE
    
      CROSS
    
      RING
    
      APRILTAG
    
      SQUARE
    """
    APRILTAG: typing.ClassVar[CenterSource]
    CROSS: typing.ClassVar[CenterSource]
    NONE: typing.ClassVar[CenterSource]
    RING: typing.ClassVar[CenterSource]
    SQUARE: typing.ClassVar[CenterSource]
    __members__: typing.ClassVar[dict[str, CenterSource]]
    @typing.overload
    def __eq__(self, other: CenterSource) -> bool:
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
    def __ne__(self, other: CenterSource) -> bool:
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
class CenterCandidate:
    """
    One close-range source's centre.
    """
    __hash__: typing.ClassVar[None] = None
    _fields: typing.ClassVar[tuple] = ('available', 'x_px', 'y_px', 'std_px')
    available: bool
    def __copy__(self) -> CenterCandidate:
        ...
    def __deepcopy__(self, memo: typing.Any) -> CenterCandidate:
        ...
    def __eq__(self, other: typing.Any) -> typing.Any:
        ...
    def __init__(self, available: typing.Any = ..., x_px: float = ..., y_px: float = ..., std_px: float = ...) -> None:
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
    def std_px(self) -> float:
        """
        1-sigma, px
        """
    @std_px.setter
    def std_px(self, arg0: typing.SupportsFloat | typing.SupportsIndex) -> None:
        ...
    @property
    def x_px(self) -> float:
        ...
    @x_px.setter
    def x_px(self, arg0: typing.SupportsFloat | typing.SupportsIndex) -> None:
        ...
    @property
    def y_px(self) -> float:
        ...
    @y_px.setter
    def y_px(self, arg0: typing.SupportsFloat | typing.SupportsIndex) -> None:
        ...
class CloseRangeEstimate:
    """
    The deck centre found close to the deck (cross, square, ring, tag).
    """
    __hash__: typing.ClassVar[None] = None
    _fields: typing.ClassVar[tuple] = ('found', 'center_x_px', 'center_y_px', 'center_std_px', 'source', 'cross_found', 'cross_x_px', 'cross_y_px', 'cross_arms', 'square_sides', 'square_corners', 'sources_used', 'sources_rejected', 'time_ms')
    cross_found: bool
    found: bool
    def __copy__(self) -> CloseRangeEstimate:
        ...
    def __deepcopy__(self, memo: typing.Any) -> CloseRangeEstimate:
        ...
    def __eq__(self, other: typing.Any) -> typing.Any:
        ...
    def __init__(self, found: typing.Any = ..., center_x_px: float = ..., center_y_px: float = ..., center_std_px: float = ..., source: CenterSource = ..., cross_found: typing.Any = ..., cross_x_px: float = ..., cross_y_px: float = ..., cross_arms: int = ..., square_sides: int = ..., square_corners: int = ..., sources_used: int = ..., sources_rejected: int = ..., time_ms: float = ...) -> None:
        """
        Fields by position (declaration order) or keyword; the others keep their documented defaults.
        """
    def __reduce__(self) -> tuple[type, tuple]:
        ...
    def __repr__(self) -> str:
        ...
    def candidate(self, source: CenterSource) -> CenterCandidate:
        """
        The centre this source gave on its own (CenterCandidate).
        """
    def to_dict(self) -> dict:
        """
        The fields as a dict (nested structs as dicts); `Type(**d)` rebuilds it.
        """
    def used(self, source: CenterSource) -> bool:
        """
        This source was fused.
        """
    @property
    def center_std_px(self) -> float:
        """
        1-sigma of the centre, px
        """
    @center_std_px.setter
    def center_std_px(self, arg0: typing.SupportsFloat | typing.SupportsIndex) -> None:
        ...
    @property
    def center_x_px(self) -> float:
        ...
    @center_x_px.setter
    def center_x_px(self, arg0: typing.SupportsFloat | typing.SupportsIndex) -> None:
        ...
    @property
    def center_y_px(self) -> float:
        ...
    @center_y_px.setter
    def center_y_px(self, arg0: typing.SupportsFloat | typing.SupportsIndex) -> None:
        ...
    @property
    def cross_arms(self) -> int:
        ...
    @cross_arms.setter
    def cross_arms(self, arg0: typing.SupportsInt | typing.SupportsIndex) -> None:
        ...
    @property
    def cross_x_px(self) -> float:
        ...
    @cross_x_px.setter
    def cross_x_px(self, arg0: typing.SupportsFloat | typing.SupportsIndex) -> None:
        ...
    @property
    def cross_y_px(self) -> float:
        ...
    @cross_y_px.setter
    def cross_y_px(self, arg0: typing.SupportsFloat | typing.SupportsIndex) -> None:
        ...
    @property
    def source(self) -> CenterSource:
        """
        CenterSource with the largest weight
        """
    @source.setter
    def source(self, arg0: CenterSource) -> None:
        ...
    @property
    def sources_rejected(self) -> int:
        """
        bit per source dropped as inconsistent
        """
    @sources_rejected.setter
    def sources_rejected(self, arg0: typing.SupportsInt | typing.SupportsIndex) -> None:
        ...
    @property
    def sources_used(self) -> int:
        """
        bit (1 << CenterSource) per source fused
        """
    @sources_used.setter
    def sources_used(self, arg0: typing.SupportsInt | typing.SupportsIndex) -> None:
        ...
    @property
    def square_corners(self) -> int:
        ...
    @square_corners.setter
    def square_corners(self, arg0: typing.SupportsInt | typing.SupportsIndex) -> None:
        ...
    @property
    def square_sides(self) -> int:
        ...
    @square_sides.setter
    def square_sides(self, arg0: typing.SupportsInt | typing.SupportsIndex) -> None:
        ...
    @property
    def time_ms(self) -> float:
        ...
    @time_ms.setter
    def time_ms(self, arg0: typing.SupportsFloat | typing.SupportsIndex) -> None:
        ...
class TrackedDeck:
    """
    Per-frame tracker output.
    """
    __hash__: typing.ClassVar[None] = None
    _fields: typing.ClassVar[tuple] = ('input', 'status', 'ellipse', 'undistorted_valid', 'ellipse_undistorted', 'covariance', 'age_frames', 'missed_frames', 'detection', 'innovation_mahalanobis_sq', 'roi_searched', 'full_frame_searched', 'reacquired', 'refined', 'fast_path', 'roi', 'center_valid', 'center_x_px', 'center_y_px', 'center_source', 'visible_fraction', 'close_range_ran', 'close_range_updated', 'close_range', 'time_ms')
    close_range_ran: bool
    fast_path: bool
    full_frame_searched: bool
    reacquired: bool
    refined: bool
    roi_searched: bool
    def __copy__(self) -> TrackedDeck:
        ...
    def __deepcopy__(self, memo: typing.Any) -> TrackedDeck:
        ...
    def __eq__(self, other: typing.Any) -> typing.Any:
        ...
    def __init__(self, input: FrameInput = ..., status: TrackStatus = ..., ellipse: Ellipse = ..., undistorted_valid: bool = ..., ellipse_undistorted: Ellipse = ..., covariance: typing.Annotated[list[float], "FixedSize(25)"] = ..., age_frames: int = ..., missed_frames: int = ..., detection: DeckDetection = ..., innovation_mahalanobis_sq: float = ..., roi_searched: typing.Any = ..., full_frame_searched: typing.Any = ..., reacquired: typing.Any = ..., refined: typing.Any = ..., fast_path: typing.Any = ..., roi: RectI = ..., center_valid: bool = ..., center_x_px: float = ..., center_y_px: float = ..., center_source: CenterSource = ..., visible_fraction: float = ..., close_range_ran: typing.Any = ..., close_range_updated: bool = ..., close_range: CloseRangeEstimate = ..., time_ms: float = ...) -> None:
        """
        Fields by position (declaration order) or keyword; the others keep their documented defaults.
        """
    def __reduce__(self) -> tuple[type, tuple]:
        ...
    def __repr__(self) -> str:
        ...
    def covariance_matrix(self) -> numpy.typing.NDArray[numpy.float64]:
        """
        The covariance as a 5x5 array.
        """
    def to_dict(self) -> dict:
        """
        The fields as a dict (nested structs as dicts); `Type(**d)` rebuilds it.
        """
    @property
    def age_frames(self) -> int:
        ...
    @age_frames.setter
    def age_frames(self, arg0: typing.SupportsInt | typing.SupportsIndex) -> None:
        ...
    @property
    def center_source(self) -> CenterSource:
        """
        CenterSource of the centre
        """
    @center_source.setter
    def center_source(self, arg0: CenterSource) -> None:
        ...
    @property
    def center_valid(self) -> bool:
        """
        deck centre estimate available
        """
    @center_valid.setter
    def center_valid(self, arg0: bool) -> None:
        ...
    @property
    def center_x_px(self) -> float:
        ...
    @center_x_px.setter
    def center_x_px(self, arg0: typing.SupportsFloat | typing.SupportsIndex) -> None:
        ...
    @property
    def center_y_px(self) -> float:
        ...
    @center_y_px.setter
    def center_y_px(self, arg0: typing.SupportsFloat | typing.SupportsIndex) -> None:
        ...
    @property
    def close_range(self) -> CloseRangeEstimate:
        """
        CloseRangeEstimate (when close_range_ran)
        """
    @close_range.setter
    def close_range(self, arg0: CloseRangeEstimate) -> None:
        ...
    @property
    def close_range_updated(self) -> bool:
        """
        the close-range centre updated the filter this frame
        """
    @close_range_updated.setter
    def close_range_updated(self, arg0: bool) -> None:
        ...
    @property
    def covariance(self) -> typing.Annotated[list[float], "FixedSize(25)"]:
        """
        25 values, row-major 5x5 covariance of (cx, cy, a, b, theta)
        """
    @covariance.setter
    def covariance(self, arg0: typing.Annotated[collections.abc.Sequence[typing.SupportsFloat | typing.SupportsIndex], "FixedSize(25)"]) -> None:
        ...
    @property
    def detection(self) -> DeckDetection:
        """
        accepted raw DeckDetection (found=False if none)
        """
    @detection.setter
    def detection(self, arg0: DeckDetection) -> None:
        ...
    @property
    def ellipse(self) -> Ellipse:
        """
        outer ring ellipse, canonical (unless LOST)
        """
    @ellipse.setter
    def ellipse(self, arg0: Ellipse) -> None:
        ...
    @property
    def ellipse_undistorted(self) -> Ellipse:
        """
        the ring in undistorted px (tracker with a distorting camera: a detected frame measured again and fitted in undistorted px, a prediction mapped); equal to ellipse without a lens
        """
    @ellipse_undistorted.setter
    def ellipse_undistorted(self, arg0: Ellipse) -> None:
        ...
    @property
    def innovation_mahalanobis_sq(self) -> float:
        ...
    @innovation_mahalanobis_sq.setter
    def innovation_mahalanobis_sq(self, arg0: typing.SupportsFloat | typing.SupportsIndex) -> None:
        ...
    @property
    def input(self) -> FrameInput:
        """
        FrameInput: ACCEPTED, or why the frame was not processed
        """
    @input.setter
    def input(self, arg0: FrameInput) -> None:
        ...
    @property
    def missed_frames(self) -> int:
        ...
    @missed_frames.setter
    def missed_frames(self, arg0: typing.SupportsInt | typing.SupportsIndex) -> None:
        ...
    @property
    def roi(self) -> RectI:
        """
        RectI searched
        """
    @roi.setter
    def roi(self, arg0: RectI) -> None:
        ...
    @property
    def status(self) -> TrackStatus:
        """
        TrackStatus
        """
    @status.setter
    def status(self, arg0: TrackStatus) -> None:
        ...
    @property
    def time_ms(self) -> float:
        """
        wall time of this call, ms
        """
    @time_ms.setter
    def time_ms(self, arg0: typing.SupportsFloat | typing.SupportsIndex) -> None:
        ...
    @property
    def undistorted_valid(self) -> bool:
        """
        ellipse_undistorted is set (not LOST, and the outline could be mapped)
        """
    @undistorted_valid.setter
    def undistorted_valid(self, arg0: bool) -> None:
        ...
    @property
    def visible_fraction(self) -> float:
        """
        fraction of the accepted ellipse's outline inside the image
        """
    @visible_fraction.setter
    def visible_fraction(self, arg0: typing.SupportsFloat | typing.SupportsIndex) -> None:
        ...
class TrackerCounters:
    """
    Counters since reset.
    """
    __hash__: typing.ClassVar[None] = None
    _fields: typing.ClassVar[tuple] = ('frames', 'detected', 'predicted', 'lost', 'fast_hits', 'roi_searches', 'full_searches', 'gate_rejections', 'track_losses', 'acquisitions', 'close_range_runs', 'close_range_updates', 'rejected')
    def __copy__(self) -> TrackerCounters:
        ...
    def __deepcopy__(self, memo: typing.Any) -> TrackerCounters:
        ...
    def __eq__(self, other: typing.Any) -> typing.Any:
        ...
    def __init__(self, frames: int = ..., detected: int = ..., predicted: int = ..., lost: int = ..., fast_hits: int = ..., roi_searches: int = ..., full_searches: int = ..., gate_rejections: int = ..., track_losses: int = ..., acquisitions: int = ..., close_range_runs: int = ..., close_range_updates: int = ..., rejected: int = ...) -> None:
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
    def acquisitions(self) -> int:
        ...
    @acquisitions.setter
    def acquisitions(self, arg0: typing.SupportsInt | typing.SupportsIndex) -> None:
        ...
    @property
    def close_range_runs(self) -> int:
        ...
    @close_range_runs.setter
    def close_range_runs(self, arg0: typing.SupportsInt | typing.SupportsIndex) -> None:
        ...
    @property
    def close_range_updates(self) -> int:
        ...
    @close_range_updates.setter
    def close_range_updates(self, arg0: typing.SupportsInt | typing.SupportsIndex) -> None:
        ...
    @property
    def detected(self) -> int:
        ...
    @detected.setter
    def detected(self, arg0: typing.SupportsInt | typing.SupportsIndex) -> None:
        ...
    @property
    def fast_hits(self) -> int:
        ...
    @fast_hits.setter
    def fast_hits(self, arg0: typing.SupportsInt | typing.SupportsIndex) -> None:
        ...
    @property
    def frames(self) -> int:
        ...
    @frames.setter
    def frames(self, arg0: typing.SupportsInt | typing.SupportsIndex) -> None:
        ...
    @property
    def full_searches(self) -> int:
        ...
    @full_searches.setter
    def full_searches(self, arg0: typing.SupportsInt | typing.SupportsIndex) -> None:
        ...
    @property
    def gate_rejections(self) -> int:
        ...
    @gate_rejections.setter
    def gate_rejections(self, arg0: typing.SupportsInt | typing.SupportsIndex) -> None:
        ...
    @property
    def lost(self) -> int:
        ...
    @lost.setter
    def lost(self, arg0: typing.SupportsInt | typing.SupportsIndex) -> None:
        ...
    @property
    def predicted(self) -> int:
        ...
    @predicted.setter
    def predicted(self, arg0: typing.SupportsInt | typing.SupportsIndex) -> None:
        ...
    @property
    def rejected(self) -> int:
        """
        frames not processed for their time stamp (C++ callers)
        """
    @rejected.setter
    def rejected(self, arg0: typing.SupportsInt | typing.SupportsIndex) -> None:
        ...
    @property
    def roi_searches(self) -> int:
        ...
    @roi_searches.setter
    def roi_searches(self, arg0: typing.SupportsInt | typing.SupportsIndex) -> None:
        ...
    @property
    def track_losses(self) -> int:
        ...
    @track_losses.setter
    def track_losses(self, arg0: typing.SupportsInt | typing.SupportsIndex) -> None:
        ...
class DeckTracker:
    """
    Temporal tracking of the deck ellipse: feed frames in time order.
    """
    def __init__(self, params: DeckTrackerParams | None = None, camera: CameraModel | None = None) -> None:
        """
        Raises ValueError naming the field when the params (or the camera) are invalid. With `camera` (a CameraModel) the detector works through its distortion (frames must have its size); the track stays in frame px and each TrackedDeck also carries ellipse_undistorted.
        """
    def reset(self) -> None:
        """
        Forgets the track, the counters and the last time stamp.
        """
    def track(self, image: typing.Any, t_s: typing.SupportsFloat | typing.SupportsIndex) -> TrackedDeck:
        """
        Next frame, taken at t_s (seconds, strictly increasing). Raises ValueError for a NaN/infinite t_s or one not after the previous frame's; the track is then unchanged.
        """
    @property
    def counters(self) -> TrackerCounters:
        ...
    @property
    def last_time_s(self) -> float:
        """
        time of the last accepted frame, s (nan before the first)
        """
    @property
    def params(self) -> DeckTrackerParams:
        ...
def _image_view_info(image: typing.Any) -> tuple[int, int, int, int, bool]:
    """
    Debug helper: (data address, width, height, row stride, copied) of the grayscale view the C++ side would see for `image`.
    """
def camera_info_yaml(camera: CameraModel, camera_name: str = 'camera') -> str:
    """
    The camera as ROS camera_info YAML text (camera_calibration_parsers layout).
    """
def camera_model_from_camera_info(width: typing.SupportsInt | typing.SupportsIndex, height: typing.SupportsInt | typing.SupportsIndex, distortion_model: str, K: collections.abc.Sequence[typing.SupportsFloat | typing.SupportsIndex], D: collections.abc.Sequence[typing.SupportsFloat | typing.SupportsIndex], what: str = 'camera_info') -> CameraModel:
    """
    A CameraModel from the fields of a sensor_msgs/CameraInfo message (row-major 3x3 K, coefficients D). ValueError names `what` and the field.
    """
def classify(outcome: FrameOutcome) -> OutcomeKind:
    """
    OutcomeKind of a FrameOutcome.
    """
def csv_header(columns: collections.abc.Sequence[str]) -> str:
    """
    One CSV line (with newline) of column names, e.g. csv_header(RUN_COLUMNS).
    """
@typing.overload
def csv_row(record: RunRecord) -> str:
    """
    One CSV line (with newline) of a RunRecord, in RUN_COLUMNS order.
    """
@typing.overload
def csv_row(record: EvalRecord) -> str:
    """
    One CSV line (with newline) of an EvalRecord, in EVAL_COLUMNS order.
    """
def dataset_dir_from_env(fallback: str) -> str:
    """
    $DECK_DATASET_DIR when set, else `fallback`.
    """
def decode_gray(data: bytes, name: str = '<bytes>') -> tuple:
    """
    (image or None, DecodeReport) of an encoded image in memory (e.g. a compressed image message); `name` names it in messages.
    """
def estimate_deck_pose(image: typing.Any, ring_undistorted: Ellipse, camera: CameraModel, params: DeckPoseParams | None = None, gravity_cam: typing.Annotated[collections.abc.Sequence[typing.SupportsFloat | typing.SupportsIndex], "FixedSize(3)"] | None = None) -> DeckPose:
    """
    The deck's pose from the ring's undistorted ellipse (DeckDetection.ellipse_undistorted). `image` is the frame (for the cross test; None skips it), `gravity_cam` the gravity direction in the camera frame when known (gimbal or IMU).
    """
def explain_mismatch(match: MatchResult) -> str:
    """
    Why a detection does not match, in words (centre off by N px, width/height off by N%); empty when it matches.
    """
def explain_outcome(outcome: FrameOutcome) -> str:
    """
    Why a frame was scored wrong, in words ('not found', the mismatch, ...); empty when it was right.
    """
def frame_error_name(error: FrameError) -> str:
    """
    The name written in the `error` column: '', 'unreadable', 'unsupported', 'truncated', 'corrupt'.
    """
def from_annotation(annotation: AnnotatedEllipse) -> Ellipse:
    """
    Annotation convention -> Ellipse (semi-axes, radians).
    """
def imdecode(data: bytes, what: str = 'image') -> numpy.ndarray:
    """
    Decodes compressed image bytes (JPEG, PNG, ...) to an 8-bit grayscale (H, W) array by the same rule as imread (the file reader of deckbench). ValueError names `what`.
    """
def imread(path: typing.Any) -> numpy.ndarray:
    """
    Reads an image file as an 8-bit grayscale (H, W) numpy array with deck::LoadGray: grayscale is taken as is, 8-bit BGR/BGRA is converted with OpenCV's luma weights, other depths are rejected. Raises FileNotFoundError / OSError whose message names the file.
    """
def inside_image(ellipse: Ellipse, width: typing.SupportsInt | typing.SupportsIndex, height: typing.SupportsInt | typing.SupportsIndex) -> bool:
    """
    True when the ellipse lies wholly inside a width x height image (the border-cut rule of deckbench eval).
    """
def is_image_file(path: str) -> bool:
    """
    True for the image extensions read.
    """
@typing.overload
def json_fields(record: RunRecord) -> dict:
    """
    A RunRecord as its JSON object (the `frames` entries of run JSON).
    """
@typing.overload
def json_fields(record: EvalRecord) -> dict:
    """
    An EvalRecord as its JSON object.
    """
@typing.overload
def json_fields(record: RunSummary) -> dict:
    """
    A RunSummary as the `summary` object of run JSON.
    """
@typing.overload
def json_fields(record: Metrics) -> dict:
    """
    Metrics as the `overall` / `sequences` objects of eval JSON.
    """
def load_camera_model(path: typing.Any) -> CameraModel:
    """
    Reads an OpenCV YAML/XML (cv::FileStorage) or ROS camera_info YAML calibration file. Raises FileNotFoundError, or ValueError whose message names the file and the field.
    """
def load_dataset(paths: typing.Any, annotations: bool = True) -> Dataset:
    """
    Loads a path (or a list of paths), each one sequence folder or a folder of sequences. Raises FileNotFoundError / OSError naming the path; problems inside files are listed in Dataset.problems (and each Sequence.problems) and the rest is loaded. annotations=False: every image is a frame and ground_truth.txt is not read (what `run` does).
    """
def load_gray(path: typing.Any) -> tuple:
    """
    (image or None, DecodeReport): like imread, but never raises for a bad file; the report says what the decoder met (truncated, corrupt, ...), naming the file.
    """
def load_sequence(dir: typing.Any, annotations: bool = True) -> Sequence:
    """
    One sequence folder as a Sequence; the problems met are in Sequence.problems (as load_dataset gives Dataset.problems). Raises FileNotFoundError / OSError naming it.
    """
def looks_like_video(path: str) -> bool:
    """
    True when the extension names a video file.
    """
def match_ellipses(detection: AnnotatedEllipse, truth: AnnotatedEllipse, rule: MatchRule = ...) -> MatchResult:
    """
    The authors' rule between two AnnotatedEllipse: centre within 0.1 min(W, H), width and height within 10% (both brought to width <= height first).
    """
def natural_sort(names: collections.abc.Sequence[str]) -> list[str]:
    """
    Names sorted with digit runs compared by value (frame2 < frame10).
    """
def parse_annotations(text: str, file: str = '<string>') -> tuple[list[FrameEntry], list[Problem]]:
    """
    (rows, problems) parsed from ground_truth.txt text; `file` names it in problems.
    """
def read_annotations(path: typing.Any) -> tuple[list[FrameEntry], list[Problem]]:
    """
    (rows, problems) of an annotation file.
    """
def save_camera_model(path: typing.Any, camera: CameraModel) -> None:
    """
    Writes an OpenCV YAML/XML calibration file.
    """
def signed_distance_to_ellipse(ellipse: Ellipse, x: typing.SupportsFloat | typing.SupportsIndex, y: typing.SupportsFloat | typing.SupportsIndex) -> tuple[float, float]:
    """
    (signed orthogonal distance px, positive outside; ellipse parameter of the foot point).
    """
def solve_circle_pose(undistorted: Ellipse, K: CameraIntrinsics, radius_m: typing.SupportsFloat | typing.SupportsIndex) -> list[CirclePoseSolution]:
    """
    Both plane solutions for the image (undistorted px) of a circle of known radius.
    """
def summarize_latency(samples_ms: typing.Annotated[numpy.typing.ArrayLike, numpy.float64]) -> LatencySummary:
    """
    Median, p95, p99, max by linear interpolation between order statistics.
    """
def to_annotation(ellipse: Ellipse) -> AnnotatedEllipse:
    """
    Ellipse -> annotation convention (full axes, degrees).
    """
def to_gray(image: typing.Any, order: str = 'bgr') -> numpy.typing.NDArray[numpy.uint8]:
    """
    8-bit grayscale copy of `image`: a (H, W) or (H, W, 1) uint8 array is copied as is; an (H, W, 3) or (H, W, 4) uint8 array is converted with OpenCV's BGR2GRAY luma weights (Y = 0.299 R + 0.587 G + 0.114 B, fixed point), its channels read in `order` ('bgr' as cv2.imread gives, or 'rgb' as matplotlib / PIL give); alpha is ignored.
    """
def visible_fraction(ellipse: Ellipse, width: typing.SupportsInt | typing.SupportsIndex, height: typing.SupportsInt | typing.SupportsIndex, samples: typing.SupportsInt | typing.SupportsIndex = 72) -> float:
    """
    Fraction of the ellipse's outline inside a width x height image.
    """
ANNOTATION_FILE: str = 'ground_truth.txt'
EVAL_COLUMNS: list = ['sequence', 'file', 'truth', 'border_cut', 'found', 'cx', 'cy', 'width', 'height', 'angle_deg', 'confidence', 'outcome', 'center_error_px', 'axis_error_pct', 'ms', 'track_status', 'reason', 'error', 'error_message', 'stamp_ns', 'cx_undist', 'cy_undist', 'width_undist', 'height_undist', 'angle_deg_undist', 'x_m', 'y_m', 'z_m', 'normal_x', 'normal_y', 'normal_z', 'position_std_m', 'pose_ambiguity', 'completed_from_pattern']
RUN_COLUMNS: list = ['file', 'found', 'cx', 'cy', 'width', 'height', 'angle_deg', 'confidence', 'ms', 'error', 'sequence', 'frame', 't_s', 'track_status', 'error_message', 'stamp_ns', 'cx_undist', 'cy_undist', 'width_undist', 'height_undist', 'angle_deg_undist', 'x_m', 'y_m', 'z_m', 'normal_x', 'normal_y', 'normal_z', 'position_std_m', 'pose_ambiguity', 'completed_from_pattern']
__version__: str = '0.1.0'
