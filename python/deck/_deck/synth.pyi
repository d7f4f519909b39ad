"""
Seeded synthesis of annotated MBZIRC-like deck frames.
"""
from __future__ import annotations
import collections.abc
import deck._deck
import numpy
import typing
__all__: list[str] = ['CloseRangeParams', 'DeckPaint', 'DeckPatternSpec', 'DeckShading', 'FrameTruth', 'SynthFrame', 'SynthParams', 'Synthesizer', 'homography_from_pose', 'paint_at', 'project_circle', 'project_point', 'render_deck', 'render_deck_pattern', 'write_synth_set']
class DeckPatternSpec:
    """
    Proportions of the deck pattern, deck-plane metres.
    """
    __hash__: typing.ClassVar[None] = None
    _fields: typing.ClassVar[tuple] = ('square_side_m', 'ring_outer_radius_m', 'ring_inner_ratio', 'cross_arm_width_m', 'cross_half_length_m', 'cross_angle_rad', 'border_width_m', 'center_square_side_m')
    @staticmethod
    def standard() -> DeckPatternSpec:
        """
        The standard MBZIRC deck.
        """
    @staticmethod
    def thin() -> DeckPatternSpec:
        """
        The thin gascola variant.
        """
    def __copy__(self) -> DeckPatternSpec:
        ...
    def __deepcopy__(self, memo: typing.Any) -> DeckPatternSpec:
        ...
    def __eq__(self, other: typing.Any) -> typing.Any:
        ...
    def __init__(self, square_side_m: float = ..., ring_outer_radius_m: float = ..., ring_inner_ratio: float = ..., cross_arm_width_m: float = ..., cross_half_length_m: float = ..., cross_angle_rad: float = ..., border_width_m: float = ..., center_square_side_m: float = ...) -> None:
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
    def outer_half_side(self) -> float:
        ...
    def ring_inner_radius(self) -> float:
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
    def border_width_m(self) -> float:
        """
        dark band around the square, m
        """
    @border_width_m.setter
    def border_width_m(self, arg0: typing.SupportsFloat | typing.SupportsIndex) -> None:
        ...
    @property
    def center_square_side_m(self) -> float:
        """
        central marker placeholder side, m (0: none)
        """
    @center_square_side_m.setter
    def center_square_side_m(self, arg0: typing.SupportsFloat | typing.SupportsIndex) -> None:
        ...
    @property
    def cross_angle_rad(self) -> float:
        """
        arm direction from deck x, rad
        """
    @cross_angle_rad.setter
    def cross_angle_rad(self, arg0: typing.SupportsFloat | typing.SupportsIndex) -> None:
        ...
    @property
    def cross_arm_width_m(self) -> float:
        """
        full width of a cross arm, m
        """
    @cross_arm_width_m.setter
    def cross_arm_width_m(self, arg0: typing.SupportsFloat | typing.SupportsIndex) -> None:
        ...
    @property
    def cross_half_length_m(self) -> float:
        """
        centre to arm end, m
        """
    @cross_half_length_m.setter
    def cross_half_length_m(self, arg0: typing.SupportsFloat | typing.SupportsIndex) -> None:
        ...
    @property
    def ring_inner_ratio(self) -> float:
        """
        inner / outer radius, (0, 1)
        """
    @ring_inner_ratio.setter
    def ring_inner_ratio(self, arg0: typing.SupportsFloat | typing.SupportsIndex) -> None:
        ...
    @property
    def ring_outer_radius_m(self) -> float:
        """
        outer radius of the ring, m
        """
    @ring_outer_radius_m.setter
    def ring_outer_radius_m(self, arg0: typing.SupportsFloat | typing.SupportsIndex) -> None:
        ...
    @property
    def square_side_m(self) -> float:
        """
        side of the white square, m
        """
    @square_side_m.setter
    def square_side_m(self, arg0: typing.SupportsFloat | typing.SupportsIndex) -> None:
        ...
class DeckShading:
    """
    Intensities and quality of a render.
    """
    __hash__: typing.ClassVar[None] = None
    _fields: typing.ClassVar[tuple] = ('white_level', 'black_level', 'border_level', 'marker_level', 'supersample')
    def __copy__(self) -> DeckShading:
        ...
    def __deepcopy__(self, memo: typing.Any) -> DeckShading:
        ...
    def __eq__(self, other: typing.Any) -> typing.Any:
        ...
    def __init__(self, white_level: float = ..., black_level: float = ..., border_level: float = ..., marker_level: float = ..., supersample: int = ...) -> None:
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
    def black_level(self) -> float:
        """
        0..255
        """
    @black_level.setter
    def black_level(self, arg0: typing.SupportsFloat | typing.SupportsIndex) -> None:
        ...
    @property
    def border_level(self) -> float:
        """
        0..255
        """
    @border_level.setter
    def border_level(self, arg0: typing.SupportsFloat | typing.SupportsIndex) -> None:
        ...
    @property
    def marker_level(self) -> float:
        """
        0..255
        """
    @marker_level.setter
    def marker_level(self, arg0: typing.SupportsFloat | typing.SupportsIndex) -> None:
        ...
    @property
    def supersample(self) -> int:
        """
        samples per pixel per axis, 1..16
        """
    @supersample.setter
    def supersample(self, arg0: typing.SupportsInt | typing.SupportsIndex) -> None:
        ...
    @property
    def white_level(self) -> float:
        """
        0..255
        """
    @white_level.setter
    def white_level(self, arg0: typing.SupportsFloat | typing.SupportsIndex) -> None:
        ...
class DeckPaint:
    """
    Members:
    
      NONE
    
      WHITE
    
      BLACK
    
      BORDER
    
      MARKER
    """
    BLACK: typing.ClassVar[DeckPaint]
    BORDER: typing.ClassVar[DeckPaint]
    MARKER: typing.ClassVar[DeckPaint]
    NONE: typing.ClassVar[DeckPaint]
    WHITE: typing.ClassVar[DeckPaint]
    __members__: typing.ClassVar[dict[str, DeckPaint]]
    @typing.overload
    def __eq__(self, other: DeckPaint) -> bool:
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
    def __ne__(self, other: DeckPaint) -> bool:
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
class CloseRangeParams:
    """
    Camera path of a close-range descent.
    """
    __hash__: typing.ClassVar[None] = None
    _fields: typing.ClassVar[tuple] = ('start_distance_m', 'end_distance_m', 'start_offset_m', 'max_tilt_deg', 'deck_height_m')
    def __copy__(self) -> CloseRangeParams:
        ...
    def __deepcopy__(self, memo: typing.Any) -> CloseRangeParams:
        ...
    def __eq__(self, other: typing.Any) -> typing.Any:
        ...
    def __init__(self, start_distance_m: float = ..., end_distance_m: float = ..., start_offset_m: float = ..., max_tilt_deg: float = ..., deck_height_m: float = ...) -> None:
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
    def deck_height_m(self) -> float:
        ...
    @deck_height_m.setter
    def deck_height_m(self, arg0: typing.SupportsFloat | typing.SupportsIndex) -> None:
        ...
    @property
    def end_distance_m(self) -> float:
        ...
    @end_distance_m.setter
    def end_distance_m(self, arg0: typing.SupportsFloat | typing.SupportsIndex) -> None:
        ...
    @property
    def max_tilt_deg(self) -> float:
        ...
    @max_tilt_deg.setter
    def max_tilt_deg(self, arg0: typing.SupportsFloat | typing.SupportsIndex) -> None:
        ...
    @property
    def start_distance_m(self) -> float:
        ...
    @start_distance_m.setter
    def start_distance_m(self, arg0: typing.SupportsFloat | typing.SupportsIndex) -> None:
        ...
    @property
    def start_offset_m(self) -> float:
        ...
    @start_offset_m.setter
    def start_offset_m(self, arg0: typing.SupportsFloat | typing.SupportsIndex) -> None:
        ...
class SynthParams:
    """
    Everything the synthesizer draws (seeded).
    """
    __hash__: typing.ClassVar[None] = None
    _fields: typing.ClassVar[tuple] = ('seed', 'frames', 'width', 'height', 'hfov_deg', 'negative_probability', 'border_cut_probability', 'partial_probability', 'thin_pattern_probability', 'min_ring_radius_px', 'max_ring_radius_px', 'max_tilt_deg', 'noise_sigma_min', 'noise_sigma_max', 'blur_sigma_max', 'motion_blur_probability', 'motion_blur_max_px', 'brightness_min', 'brightness_max', 'contrast_min', 'contrast_max', 'glare_probability', 'shadow_probability', 'jpeg_quality', 'close_range', 'close_range_params', 'camera', 'apply_distortion')
    def __copy__(self) -> SynthParams:
        ...
    def __deepcopy__(self, memo: typing.Any) -> SynthParams:
        ...
    def __eq__(self, other: typing.Any) -> typing.Any:
        ...
    def __init__(self, seed: int = ..., frames: int = ..., width: int = ..., height: int = ..., hfov_deg: float = ..., negative_probability: float = ..., border_cut_probability: float = ..., partial_probability: float = ..., thin_pattern_probability: float = ..., min_ring_radius_px: float = ..., max_ring_radius_px: float = ..., max_tilt_deg: float = ..., noise_sigma_min: float = ..., noise_sigma_max: float = ..., blur_sigma_max: float = ..., motion_blur_probability: float = ..., motion_blur_max_px: float = ..., brightness_min: float = ..., brightness_max: float = ..., contrast_min: float = ..., contrast_max: float = ..., glare_probability: float = ..., shadow_probability: float = ..., jpeg_quality: int = ..., close_range: bool = ..., close_range_params: CloseRangeParams = ..., camera: deck._deck.CameraModel = ..., apply_distortion: bool = ...) -> None:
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
    def apply_distortion(self) -> bool:
        """
        False: the same scenes through the pinhole of camera.K
        """
    @apply_distortion.setter
    def apply_distortion(self, arg0: bool) -> None:
        ...
    @property
    def blur_sigma_max(self) -> float:
        ...
    @blur_sigma_max.setter
    def blur_sigma_max(self, arg0: typing.SupportsFloat | typing.SupportsIndex) -> None:
        ...
    @property
    def border_cut_probability(self) -> float:
        ...
    @border_cut_probability.setter
    def border_cut_probability(self, arg0: typing.SupportsFloat | typing.SupportsIndex) -> None:
        ...
    @property
    def brightness_max(self) -> float:
        ...
    @brightness_max.setter
    def brightness_max(self, arg0: typing.SupportsFloat | typing.SupportsIndex) -> None:
        ...
    @property
    def brightness_min(self) -> float:
        ...
    @brightness_min.setter
    def brightness_min(self, arg0: typing.SupportsFloat | typing.SupportsIndex) -> None:
        ...
    @property
    def camera(self) -> deck._deck.CameraModel:
        """
        CameraModel; K.width > 0: its intrinsics and frame size replace hfov_deg, and with apply_distortion frames go through its lens
        """
    @camera.setter
    def camera(self, arg0: deck._deck.CameraModel) -> None:
        ...
    @property
    def close_range(self) -> bool:
        """
        render one descent sequence
        """
    @close_range.setter
    def close_range(self, arg0: bool) -> None:
        ...
    @property
    def close_range_params(self) -> CloseRangeParams:
        """
        CloseRangeParams
        """
    @close_range_params.setter
    def close_range_params(self, arg0: CloseRangeParams) -> None:
        ...
    @property
    def contrast_max(self) -> float:
        ...
    @contrast_max.setter
    def contrast_max(self, arg0: typing.SupportsFloat | typing.SupportsIndex) -> None:
        ...
    @property
    def contrast_min(self) -> float:
        ...
    @contrast_min.setter
    def contrast_min(self, arg0: typing.SupportsFloat | typing.SupportsIndex) -> None:
        ...
    @property
    def frames(self) -> int:
        ...
    @frames.setter
    def frames(self, arg0: typing.SupportsInt | typing.SupportsIndex) -> None:
        ...
    @property
    def glare_probability(self) -> float:
        ...
    @glare_probability.setter
    def glare_probability(self, arg0: typing.SupportsFloat | typing.SupportsIndex) -> None:
        ...
    @property
    def height(self) -> int:
        """
        px
        """
    @height.setter
    def height(self, arg0: typing.SupportsInt | typing.SupportsIndex) -> None:
        ...
    @property
    def hfov_deg(self) -> float:
        ...
    @hfov_deg.setter
    def hfov_deg(self, arg0: typing.SupportsFloat | typing.SupportsIndex) -> None:
        ...
    @property
    def jpeg_quality(self) -> int:
        ...
    @jpeg_quality.setter
    def jpeg_quality(self, arg0: typing.SupportsInt | typing.SupportsIndex) -> None:
        ...
    @property
    def max_ring_radius_px(self) -> float:
        ...
    @max_ring_radius_px.setter
    def max_ring_radius_px(self, arg0: typing.SupportsFloat | typing.SupportsIndex) -> None:
        ...
    @property
    def max_tilt_deg(self) -> float:
        ...
    @max_tilt_deg.setter
    def max_tilt_deg(self, arg0: typing.SupportsFloat | typing.SupportsIndex) -> None:
        ...
    @property
    def min_ring_radius_px(self) -> float:
        ...
    @min_ring_radius_px.setter
    def min_ring_radius_px(self, arg0: typing.SupportsFloat | typing.SupportsIndex) -> None:
        ...
    @property
    def motion_blur_max_px(self) -> float:
        ...
    @motion_blur_max_px.setter
    def motion_blur_max_px(self, arg0: typing.SupportsFloat | typing.SupportsIndex) -> None:
        ...
    @property
    def motion_blur_probability(self) -> float:
        ...
    @motion_blur_probability.setter
    def motion_blur_probability(self, arg0: typing.SupportsFloat | typing.SupportsIndex) -> None:
        ...
    @property
    def negative_probability(self) -> float:
        ...
    @negative_probability.setter
    def negative_probability(self, arg0: typing.SupportsFloat | typing.SupportsIndex) -> None:
        ...
    @property
    def noise_sigma_max(self) -> float:
        ...
    @noise_sigma_max.setter
    def noise_sigma_max(self, arg0: typing.SupportsFloat | typing.SupportsIndex) -> None:
        ...
    @property
    def noise_sigma_min(self) -> float:
        ...
    @noise_sigma_min.setter
    def noise_sigma_min(self, arg0: typing.SupportsFloat | typing.SupportsIndex) -> None:
        ...
    @property
    def partial_probability(self) -> float:
        ...
    @partial_probability.setter
    def partial_probability(self, arg0: typing.SupportsFloat | typing.SupportsIndex) -> None:
        ...
    @property
    def seed(self) -> int:
        """
        all randomness derives from it
        """
    @seed.setter
    def seed(self, arg0: typing.SupportsInt | typing.SupportsIndex) -> None:
        ...
    @property
    def shadow_probability(self) -> float:
        ...
    @shadow_probability.setter
    def shadow_probability(self, arg0: typing.SupportsFloat | typing.SupportsIndex) -> None:
        ...
    @property
    def thin_pattern_probability(self) -> float:
        ...
    @thin_pattern_probability.setter
    def thin_pattern_probability(self, arg0: typing.SupportsFloat | typing.SupportsIndex) -> None:
        ...
    @property
    def width(self) -> int:
        """
        px
        """
    @width.setter
    def width(self, arg0: typing.SupportsInt | typing.SupportsIndex) -> None:
        ...
class FrameTruth:
    """
    Exact truth of one synthesized frame.
    """
    __hash__: typing.ClassVar[None] = None
    _fields: typing.ClassVar[tuple] = ('has_target', 'annotated', 'ring_outer', 'ring_outer_undistorted', 'annotation', 'center_valid', 'center_x_px', 'center_y_px', 'border_cut', 'occluded', 'thin_pattern', 'distance_m', 'p_cam_deck_m', 'n_cam_deck', 'H_img_deck')
    annotated: bool
    border_cut: bool
    center_valid: bool
    has_target: bool
    occluded: bool
    thin_pattern: bool
    def __copy__(self) -> FrameTruth:
        ...
    def __deepcopy__(self, memo: typing.Any) -> FrameTruth:
        ...
    def __eq__(self, other: typing.Any) -> typing.Any:
        ...
    def __init__(self, has_target: typing.Any = ..., annotated: typing.Any = ..., ring_outer: deck._deck.Ellipse = ..., ring_outer_undistorted: deck._deck.Ellipse = ..., annotation: deck._deck.AnnotatedEllipse = ..., center_valid: typing.Any = ..., center_x_px: float = ..., center_y_px: float = ..., border_cut: typing.Any = ..., occluded: typing.Any = ..., thin_pattern: typing.Any = ..., distance_m: float = ..., p_cam_deck_m: typing.Annotated[list[float], "FixedSize(3)"] = ..., n_cam_deck: typing.Annotated[list[float], "FixedSize(3)"] = ..., H_img_deck: typing.Annotated[list[float], "FixedSize(9)"] = ...) -> None:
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
    def H_img_deck(self) -> typing.Annotated[list[float], "FixedSize(9)"]:
        """
        deck metres -> px, row-major 9
        """
    @H_img_deck.setter
    def H_img_deck(self, arg0: typing.Annotated[collections.abc.Sequence[typing.SupportsFloat | typing.SupportsIndex], "FixedSize(9)"]) -> None:
        ...
    @property
    def annotation(self) -> deck._deck.AnnotatedEllipse:
        """
        AnnotatedEllipse (W <= H, degrees)
        """
    @annotation.setter
    def annotation(self, arg0: deck._deck.AnnotatedEllipse) -> None:
        ...
    @property
    def center_x_px(self) -> float:
        """
        image of the deck centre
        """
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
    def distance_m(self) -> float:
        ...
    @distance_m.setter
    def distance_m(self, arg0: typing.SupportsFloat | typing.SupportsIndex) -> None:
        ...
    @property
    def n_cam_deck(self) -> typing.Annotated[list[float], "FixedSize(3)"]:
        """
        deck normal towards the camera
        """
    @n_cam_deck.setter
    def n_cam_deck(self, arg0: typing.Annotated[collections.abc.Sequence[typing.SupportsFloat | typing.SupportsIndex], "FixedSize(3)"]) -> None:
        ...
    @property
    def p_cam_deck_m(self) -> typing.Annotated[list[float], "FixedSize(3)"]:
        """
        deck centre, camera frame, m
        """
    @p_cam_deck_m.setter
    def p_cam_deck_m(self, arg0: typing.Annotated[collections.abc.Sequence[typing.SupportsFloat | typing.SupportsIndex], "FixedSize(3)"]) -> None:
        ...
    @property
    def ring_outer(self) -> deck._deck.Ellipse:
        """
        Ellipse of the ring's outer edge, frame px (through a lens: the least-squares ellipse of its distorted outline)
        """
    @ring_outer.setter
    def ring_outer(self, arg0: deck._deck.Ellipse) -> None:
        ...
    @property
    def ring_outer_undistorted(self) -> deck._deck.Ellipse:
        """
        the exact ellipse in undistorted px
        """
    @ring_outer_undistorted.setter
    def ring_outer_undistorted(self, arg0: deck._deck.Ellipse) -> None:
        ...
class SynthFrame:
    """
    One rendered frame (arrays are copies).
    """
    def __repr__(self) -> str:
        ...
    @property
    def deck_coverage(self) -> numpy.ndarray:
        """
        (H, W) uint8
        """
    @property
    def image(self) -> numpy.ndarray:
        """
        (H, W) uint8
        """
    @property
    def occlusion_mask(self) -> numpy.ndarray:
        """
        (H, W) uint8
        """
    @property
    def truth(self) -> FrameTruth:
        """
        FrameTruth
        """
class Synthesizer:
    """
    Renders annotated frames for SynthParams.
    """
    def __init__(self, params: SynthParams) -> None:
        ...
    def __len__(self) -> int:
        ...
    def render(self, index: typing.SupportsInt | typing.SupportsIndex) -> SynthFrame:
        """
        Frame `index` (depends only on seed and index).
        """
    @property
    def params(self) -> SynthParams:
        ...
def homography_from_pose(fx: typing.SupportsFloat | typing.SupportsIndex, fy: typing.SupportsFloat | typing.SupportsIndex, cx: typing.SupportsFloat | typing.SupportsIndex, cy: typing.SupportsFloat | typing.SupportsIndex, r1: typing.Annotated[collections.abc.Sequence[typing.SupportsFloat | typing.SupportsIndex], "FixedSize(3)"], r2: typing.Annotated[collections.abc.Sequence[typing.SupportsFloat | typing.SupportsIndex], "FixedSize(3)"], t: typing.Annotated[collections.abc.Sequence[typing.SupportsFloat | typing.SupportsIndex], "FixedSize(3)"]) -> typing.Annotated[list[float], "FixedSize(9)"]:
    """
    H = K [r1 r2 t] (row-major 9 values).
    """
def paint_at(spec: DeckPatternSpec, x_m: typing.SupportsFloat | typing.SupportsIndex, y_m: typing.SupportsFloat | typing.SupportsIndex) -> DeckPaint:
    ...
def project_circle(H: typing.Annotated[collections.abc.Sequence[typing.SupportsFloat | typing.SupportsIndex], "FixedSize(9)"], radius_m: typing.SupportsFloat | typing.SupportsIndex) -> deck._deck.Ellipse | None:
    """
    Exact image of the deck-plane circle, or None.
    """
def project_point(H: typing.Annotated[collections.abc.Sequence[typing.SupportsFloat | typing.SupportsIndex], "FixedSize(9)"], x_m: typing.SupportsFloat | typing.SupportsIndex, y_m: typing.SupportsFloat | typing.SupportsIndex) -> tuple | None:
    """
    (u, v) px, or None behind the camera.
    """
def render_deck(spec: DeckPatternSpec, H_img_deck: typing.Annotated[collections.abc.Sequence[typing.SupportsFloat | typing.SupportsIndex], "FixedSize(9)"], shading: DeckShading, image: numpy.ndarray) -> numpy.ndarray:
    """
    Renders the deck in place into `image` (2-D uint8 or float32) through the row-major homography H (deck metres -> px); returns the coverage (uint8 0..255).
    """
def render_deck_pattern(spec: DeckPatternSpec = ..., size_px: typing.SupportsInt | typing.SupportsIndex = 512, shading: DeckShading = ..., background: typing.SupportsFloat | typing.SupportsIndex = 0.0) -> numpy.ndarray:
    """
    The flat deck as a size_px x size_px uint8 image.
    """
def write_synth_set(params: SynthParams, dir: str) -> tuple[int, int]:
    """
    Writes frameNNNN.jpg + ground_truth.txt into `dir`; returns (positives, border_cut).
    """
