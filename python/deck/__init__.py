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
:mod:`deck.results` (the run/eval results files, the same columns and keys as deckbench's).
"""

from ._deck import (  # noqa: F401
    ANNOTATION_FILE,
    AnnotatedEllipse,
    ArcParams,
    Box,
    CameraIntrinsics,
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
    DeckVerification,
    DeckVerifier,
    DecodeReport,
    DetectionStats,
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
    classify,
    csv_header,
    csv_row,
    dataset_dir_from_env,
    decode_gray,
    explain_mismatch,
    explain_outcome,
    frame_error_name,
    from_annotation,
    imread,
    is_image_file,
    json_fields,
    load_dataset,
    load_gray,
    load_sequence,
    looks_like_video,
    match_ellipses,
    natural_sort,
    parse_annotations,
    read_annotations,
    signed_distance_to_ellipse,
    summarize_latency,
    to_annotation,
    to_gray,
)
from . import datasets, estimate, guidance, mission, results, servo, sim, synth  # noqa: E402,F401

__all__ = [name for name in dir() if not name.startswith("_")] + ["__version__"]
