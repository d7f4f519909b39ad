"""deck: find, track and land on the MBZIRC landing deck on a moving vehicle.

Python bindings of the C++17 library (the compiled module ``deck._deck`` is private; use
the names re-exported here). Images are numpy ``uint8`` arrays:

* ``(H, W)`` grayscale is passed to C++ without a copy when each row is contiguous (any
  positive row stride, e.g. a crop ``img[y0:y1, x0:x1]``);
* ``(H, W, 3)`` / ``(H, W, 4)`` colour is taken as BGR(A), as ``cv2.imread`` returns it, and
  converted with OpenCV's BGR2GRAY luma weights (``Y = 0.299 R + 0.587 G + 0.114 B``); use
  :func:`to_gray` with ``order="rgb"`` for RGB arrays (matplotlib, PIL);
* another dtype raises ``TypeError``, another shape or a non-unit column stride ``ValueError``.

The GIL is released while C++ works.

Example::

    import deck
    img = deck.imread("frame0001.jpg")          # (H, W) uint8, via deck::LoadGray
    det = deck.DeckDetector()                   # MBZIRC defaults
    d = det.detect(img)                         # None when no deck is found
    if d is not None:
        print(d.ellipse, d.to_annotation(), d.to_dict())

Submodules: :mod:`deck.servo` (IBVS, gimbal law), :mod:`deck.mission` (laser trigger, landing
state machine), :mod:`deck.estimate` (the ring in a virtual level camera, the deck motion
estimator), :mod:`deck.guidance` (rendezvous guidance, level-feature servo, the estimator-driven
landing mission), :mod:`deck.synth` (seeded synthetic frames), :mod:`deck.sim` (closed-loop
truck-pass simulation), :mod:`deck.datasets` (dataset location and evaluation helpers),
:mod:`deck.results` (the run/eval results files, the same columns and keys as deckbench's),
:mod:`deck.bags` (ROS 1 / ROS 2 bags and MCAP through the optional ``rosbags``: image topics
in, results out), :mod:`deck.bagrun` (detection and evaluation over a bag topic),
:mod:`deck.evaluation` (``deck eval``'s tasks: one per folder, video or bag sequence),
:mod:`deck.sweep` (grids of closed-loop runs, the ``deck sweep`` command) and :mod:`deck.scale`
(local processes or Ray); import the last two explicitly.

Cameras with lens distortion: :class:`CameraModel` (plumb_bob, rational polynomial,
equidistant fisheye), :func:`load_camera_model` (OpenCV YAML/XML, ROS camera_info YAML),
``DeckDetector(camera=...)`` (detections with ``ellipse`` in frame px and
``ellipse_undistorted``) and :func:`estimate_deck_pose` (the deck in metres, camera frame).
"""

from ._deck import (  # noqa: F401
    ANNOTATION_FILE,
    AnnotatedEllipse,
    ArcParams,
    Box,
    CameraIntrinsics,
    CameraModel,
    CirclePoseSolution,
    CenterCandidate,
    CenterSource,
    CloseRangeEstimate,
    Conic,
    Dataset,
    DeckDetection,
    DeckDetector,
    DeckDetectorParams,
    DeckTracker,
    DeckTrackerParams,
    DeckPattern,
    DeckPose,
    DeckPoseParams,
    DeckVerification,
    DeckVerifier,
    DecodeReport,
    DetectionStats,
    DistortionModel,
    EdgeParams,
    EdgePolarity,
    Ellipse,
    EllipseDetector,
    EllipseDetectorParams,
    EllipseFilterParams,
    EllipseRefiner,
    EllipseRefinerParams,
    EVAL_COLUMNS,
    EvalRecord,
    FitParams,
    FrameEntry,
    FrameError,
    FrameInput,
    FrameOutcome,
    GroupParams,
    LatencySummary,
    MatchResult,
    MatchRule,
    Metrics,
    MetricsAccumulator,
    OutcomeKind,
    Polarity,
    PoseAmbiguity,
    Problem,
    RectI,
    RefineSummary,
    RobustLoss,
    RUN_COLUMNS,
    RunRecord,
    RunSummary,
    ScoredEllipse,
    Sequence,
    TrackStatus,
    TrackedDeck,
    TrackerCounters,
    Truth,
    ValidationParams,
    VerifyParams,
    VideoReader,
    __version__,
    camera_info_yaml,
    camera_model_from_camera_info,
    classify,
    csv_header,
    csv_row,
    dataset_dir_from_env,
    decode_gray,
    estimate_deck_pose,
    explain_mismatch,
    explain_outcome,
    frame_error_name,
    from_annotation,
    imdecode,
    imread,
    inside_image,
    is_image_file,
    json_fields,
    load_camera_model,
    load_dataset,
    load_gray,
    load_sequence,
    looks_like_video,
    match_ellipses,
    natural_sort,
    parse_annotations,
    read_annotations,
    save_camera_model,
    signed_distance_to_ellipse,
    solve_circle_pose,
    summarize_latency,
    to_annotation,
    to_gray,
    visible_fraction,
)
from . import bagrun, bags, datasets, estimate, evaluation, guidance, mission, results, servo, sim, synth  # noqa: E402,F401,E501

__all__ = [name for name in dir() if not name.startswith("_")] + ["__version__"]
