"""Detection, tracking and evaluation over the image topic of a bag (``deck run`` / ``deck
eval``), as plain functions.

* :func:`run_bag` runs the detector (or the tracker) over one image topic and returns a
  :class:`BagRunResult`: one :class:`FrameRecord` per message (stamps, ellipse in frame px,
  with a camera the undistorted ellipse and the deck's pose in metres) and every problem met.
* :func:`evaluate_bag` is the per-sequence work of ``deck eval``: one :class:`EvalSpec` (bag,
  topic, truth) in, one picklable :class:`EvalSequenceResult` out, mergeable with
  :func:`merge_results`: so that a pool of workers (local processes or Ray) can map it over
  many sequences and merge the results into the same figures as one process.

The camera: ``--camera FILE`` (OpenCV YAML/XML or ROS camera_info YAML), else the bag's
``camera_info`` topic beside the image topic when there is one (ROS 1 ``K``/``D`` or ROS 2
``k``/``d``), else none (pixels only).
"""

from __future__ import annotations

import csv
import io
import math
import sys
import time
from dataclasses import dataclass, field
from pathlib import Path
from typing import Any, Callable, Dict, Iterable, List, Optional, Sequence, Tuple

from . import bags
from ._deck import (
    AnnotatedEllipse,
    CameraModel,
    DeckDetector,
    DeckDetectorParams,
    DeckPoseParams,
    DeckTracker,
    DeckTrackerParams,
    FrameOutcome,
    MatchResult,
    MetricsAccumulator,
    Truth,
    classify,
    estimate_deck_pose,
    from_annotation,
    inside_image,
    load_camera_model,
    match_ellipses,
    to_annotation,
)

__all__ = [
    "RunOptions",
    "FrameRecord",
    "BagRunResult",
    "resolve_camera",
    "run_bag",
    "TruthRow",
    "read_truth_csv",
    "EvalSpec",
    "EvalSequenceResult",
    "evaluate_bag",
    "merge_results",
]


@dataclass
class RunOptions:
    """What ``deck run`` / ``deck eval`` do on a topic."""

    topic: str
    track: bool = False
    camera_file: Optional[str] = None  #: calibration file; wins over camera_info
    camera_info_topic: Optional[str] = None  #: None: the one beside the image topic, if any
    use_camera_info: bool = True
    gravity_cam: Optional[Tuple[float, float, float]] = None  #: for the pose's ambiguity
    gap_factor: float = 2.5
    params: DeckDetectorParams = field(default_factory=DeckDetectorParams)


@dataclass
class FrameRecord:
    """One message of the image topic after detection."""

    file: str  #: "<bag>:<topic>#<index>"
    index: int
    stamp_ns: int
    log_time_ns: int
    found: bool = False
    ellipse: Optional[AnnotatedEllipse] = None  #: frame px, annotation convention
    ellipse_undistorted: Optional[AnnotatedEllipse] = None  #: with a camera
    confidence: float = 0.0
    ms: float = 0.0
    error: str = ""  #: a BagProblem kind when the frame could not be used
    error_message: str = ""
    track_status: str = ""  #: with --track: detected | predicted | lost | skipped
    pose: Any = None  #: DeckPose with a camera when found
    width: int = 0  #: frame size (0 when the frame could not be decoded)
    height: int = 0
    #: FrameError of an image file or a video frame (deck.evaluation); None for a bag's frame,
    #: whose `error` is a BagProblem kind
    decode_error: Any = None

    @property
    def t_s(self) -> float:
        return self.stamp_ns / 1e9


@dataclass
class BagRunResult:
    bag: str
    topic: str
    records: List[FrameRecord]
    problems: List[bags.BagProblem]
    camera: Optional[CameraModel]
    camera_source: str  #: "file PATH", "camera_info TOPIC" or ""
    seconds: float = 0.0


def resolve_camera(bag: str, opt: RunOptions,
                   problems: List[bags.BagProblem]) -> Tuple[Optional[CameraModel], str]:
    """The camera for a run (see the module docstring). Raises ValueError / FileNotFoundError
    on a bad calibration file or camera_info topic named explicitly."""
    if opt.camera_file:
        return load_camera_model(opt.camera_file), f"file {opt.camera_file}"
    if not opt.use_camera_info:
        return None, ""
    topic = opt.camera_info_topic or bags.find_camera_info(bag, opt.topic)
    if topic is None:
        return None, ""
    try:
        return bags.read_camera_info(bag, topic, problems), f"camera_info {topic}"
    except ValueError as e:
        if opt.camera_info_topic:
            raise
        problems.append(bags.BagProblem("camera_info", topic, -1, -1, f"not used: {e}"))
        return None, ""


def run_bag(
    bag: str,
    opt: RunOptions,
    on_frame: Optional[Callable[[bags.BagFrame, FrameRecord, Any, Any], None]] = None,
    progress: Optional[Callable[[int], None]] = None,
    keep_messages: bool = False,
) -> BagRunResult:
    """Detection (or tracking) over one image topic. ``on_frame(frame, record, detection,
    tracked)`` is called after each frame (e.g. a :class:`deck.bags.ResultsWriter`);
    ``progress(n)`` with the number of frames done."""
    t0 = time.perf_counter()
    problems: List[bags.BagProblem] = []
    camera, source = resolve_camera(bag, opt, problems)
    detector = DeckDetector(opt.params, camera) if camera is not None else DeckDetector(opt.params)
    tracker = None
    if opt.track:
        if camera is not None and camera.has_distortion():
            raise ValueError(
                "--track with a distorting camera is not supported yet (the tracker works in "
                "frame px without the lens); run without --track, or with a pinhole calibration"
            )
        tp = DeckTrackerParams()
        tp.detector = opt.params
        tracker = DeckTracker(tp)
    pose_params = DeckPoseParams()
    records: List[FrameRecord] = []
    last_t: Optional[float] = None
    for n, fr in enumerate(bags.iter_frames(bag, opt.topic, problems, opt.gap_factor, keep_messages)):
        rec = FrameRecord(f"{bag}:{opt.topic}#{fr.index}", fr.index, fr.stamp_ns, fr.log_time_ns,
                          error=fr.error, error_message=fr.error_message)
        det = None
        tracked = None
        if fr.image is not None:
            img = fr.image
            rec.height, rec.width = img.shape[:2]
            if camera is not None and (img.shape[1], img.shape[0]) != (camera.K.width, camera.K.height):
                rec.error = "camera_size"
                rec.error_message = (
                    f"frame is {img.shape[1]}x{img.shape[0]} but the camera ({source}) is "
                    f"{camera.K.width}x{camera.K.height}"
                )
                if not any(p.kind == "camera_size" for p in problems):
                    problems.append(bags.BagProblem("camera_size", opt.topic, fr.index, fr.stamp_ns,
                                                    rec.error_message + " (frames of that size are not searched)"))
            elif tracker is not None:
                t_s = fr.stamp_ns / 1e9
                if last_t is not None and not t_s > last_t:
                    # Out-of-order or repeated stamp (already reported): the tracker needs time
                    # to increase, so this frame is detected alone.
                    c0 = time.perf_counter()
                    det = detector.detect(img)
                    rec.ms = (time.perf_counter() - c0) * 1e3
                    rec.track_status = "skipped"
                else:
                    c0 = time.perf_counter()
                    tracked = tracker.track(img, t_s)
                    rec.ms = (time.perf_counter() - c0) * 1e3
                    last_t = t_s
                    rec.track_status = tracked.status.name.lower()
                    if tracked.status.name != "LOST":
                        rec.found = True
                        rec.ellipse = to_annotation(tracked.ellipse)
                        rec.confidence = tracked.detection.confidence if tracked.detection.found else 0.0
                        if camera is not None:
                            rec.ellipse_undistorted = rec.ellipse
                            rec.pose = estimate_deck_pose(img, tracked.ellipse, camera, pose_params,
                                                          opt.gravity_cam)
                    if tracked.detection.found:
                        det = tracked.detection
            else:
                c0 = time.perf_counter()
                det = detector.detect(img)
                rec.ms = (time.perf_counter() - c0) * 1e3
            if tracker is None or rec.track_status == "skipped":
                if det is not None:
                    rec.found = True
                    rec.ellipse = det.to_annotation()
                    rec.confidence = det.confidence
                    if camera is not None:
                        rec.ellipse_undistorted = to_annotation(det.ellipse_undistorted)
                        rec.pose = estimate_deck_pose(img, det.ellipse_undistorted, camera, pose_params,
                                                      opt.gravity_cam)
        records.append(rec)
        if on_frame is not None:
            on_frame(fr, rec, det, tracked)
        if progress is not None:
            progress(n + 1)
    return BagRunResult(bag, opt.topic, records, problems, camera, source, time.perf_counter() - t0)


# --- eval ---------------------------------------------------------------------------------------


@dataclass
class TruthRow:
    truth: str  #: "positive", "negative" or "unannotated"
    ellipse: Optional[AnnotatedEllipse] = None


_ALIASES = {
    "cx": ("cx", "targetcenterx", "center_x"),
    "cy": ("cy", "targetcentery", "center_y"),
    "width": ("width", "targetwidth", "w"),
    "height": ("height", "targetheight", "h"),
    "angle_deg": ("angle_deg", "targetangle", "angle"),
    "has_target": ("has_target", "hastarget", "found"),
}


def read_truth_csv(path: str) -> Tuple[str, Dict[Any, TruthRow]]:
    """The truth of a bag's frames: a CSV (comma, tab or semicolon) with a header naming a key
    column -- ``stamp_ns`` (header stamp, ns), ``stamp_s`` (s, matched to the nearest frame
    within 0.5 ms) or ``index`` (0-based message index on the topic) -- and ``has_target,
    cx, cy, width, height, angle_deg`` (the annotation convention of ground_truth.txt; its
    column names TargetCenterX... are accepted too). A positive row whose numbers are all -1
    was never annotated (left out of the metrics, as in the dataset files). Returns (key kind,
    rows). Raises ValueError naming the file and line."""
    text = Path(path).read_text()
    try:
        dialect = csv.Sniffer().sniff(text.split("\n", 1)[0], delimiters=",\t;")
    except csv.Error:
        dialect = csv.excel
    rows = list(csv.reader(io.StringIO(text), dialect))
    if not rows:
        raise ValueError(f"{path}: empty truth file")
    head = [h.strip().lower() for h in rows[0]]
    key = next((k for k in ("stamp_ns", "stamp_s", "index") if k in head), None)
    if key is None:
        raise ValueError(f"{path}:1: the header needs a key column: stamp_ns, stamp_s or index (got {rows[0]})")
    col: Dict[str, int] = {}
    for name, aliases in _ALIASES.items():
        for a in aliases:
            if a in head:
                col[name] = head.index(a)
                break
        else:
            raise ValueError(f"{path}:1: no '{name}' column (got {rows[0]})")
    out: Dict[Any, TruthRow] = {}
    for ln, row in enumerate(rows[1:], start=2):
        if not row or all(not c.strip() for c in row):
            continue
        try:
            k_raw = row[head.index(key)].strip()
            k: Any = float(k_raw) if key == "stamp_s" else int(k_raw)
            has = int(float(row[col["has_target"]]))
            vals = [float(row[col[c]]) for c in ("cx", "cy", "width", "height", "angle_deg")]
        except (ValueError, IndexError) as e:
            raise ValueError(f"{path}:{ln}: unreadable row ({e})") from None
        if k in out:
            raise ValueError(f"{path}:{ln}: {key} {k_raw} is listed twice")
        if has == 0:
            out[k] = TruthRow("negative")
        elif all(v == -1 for v in vals):
            out[k] = TruthRow("unannotated")
        elif vals[2] <= 0 or vals[3] <= 0:
            raise ValueError(f"{path}:{ln}: width and height must be > 0 for a positive row")
        else:
            out[k] = TruthRow("positive", AnnotatedEllipse(*vals))
    return key, out


@dataclass
class EvalSpec:
    """One sequence of ``deck eval``: a bag's image topic and its truth."""

    bag: str
    truth_csv: str
    options: RunOptions
    name: str = ""  #: sequence name in the report (default: the bag's name + topic)


@dataclass
class _Outcome:
    # Plain fields of a FrameOutcome (picklable; rebuilt on merge).
    truth: str
    border_cut: bool
    detected: bool
    failed: bool
    latency_ms: float
    match: Tuple[Any, ...]  #: MatchResult's field values in its field order (_match_values)


def _match_values(m: Optional[MatchResult] = None) -> Tuple[Any, ...]:
    """A MatchResult as plain values (its tolerances too: the outcome's reason names them)."""
    m = m if m is not None else MatchResult()
    return tuple(getattr(m, f) for f in MatchResult._fields)


def _to_outcome(o: _Outcome) -> FrameOutcome:
    f = FrameOutcome()
    f.truth = {"positive": Truth.POSITIVE, "negative": Truth.NEGATIVE,
               "unannotated": Truth.UNANNOTATED, "none": Truth.NONE}[o.truth]
    f.border_cut = o.border_cut
    f.detected = o.detected
    f.failed = o.failed
    f.latency_ms = o.latency_ms
    f.match = MatchResult(*o.match)
    return f


@dataclass
class EvalSequenceResult:
    """What one sequence of ``deck eval`` gives: picklable and mergeable."""

    name: str
    records: List[FrameRecord]
    truths: List[Optional[TruthRow]]
    outcomes: List[_Outcome]
    problems: List[bags.BagProblem]
    unmatched_truth: int  #: truth rows naming no frame of the topic
    seconds: float = 0.0
    #: False for a folder without ground_truth.txt: its frames count in the overall metrics
    #: only, as in deckbench eval
    annotated: bool = True

    def accumulator(self) -> MetricsAccumulator:
        acc = MetricsAccumulator()
        for o in self.outcomes:
            acc.add(_to_outcome(o))
        return acc

    def outcome_names(self) -> List[str]:
        return [classify(_to_outcome(o)).name for o in self.outcomes]


def evaluate_bag(spec: EvalSpec) -> EvalSequenceResult:
    """Detection over one bag topic scored against its truth with the authors' rule (the same
    matching rule and metrics as ``deckbench eval``). A plain function of one sequence, for
    mapping over a pool of workers."""
    key, truth = read_truth_csv(spec.truth_csv)
    res = run_bag(spec.bag, spec.options)
    name = spec.name or f"{Path(spec.bag).name}:{spec.options.topic}"
    truths: List[Optional[TruthRow]] = []
    outcomes: List[_Outcome] = []
    used = set()
    stamps_s = None
    if key == "stamp_s":
        stamps_s = sorted(truth.keys())
    for r in res.records:
        t: Optional[TruthRow] = None
        if key == "index":
            t = truth.get(r.index)
            k = r.index
        elif key == "stamp_ns":
            t = truth.get(r.stamp_ns)
            k = r.stamp_ns
        else:
            import bisect

            s = r.stamp_ns / 1e9
            i = bisect.bisect_left(stamps_s, s)
            k = None
            for j in (i - 1, i):
                if 0 <= j < len(stamps_s) and abs(stamps_s[j] - s) <= 5e-4:
                    k = stamps_s[j]
            t = truth.get(k) if k is not None else None
        if t is not None:
            used.add(k)
        truths.append(t)
        failed = r.error not in ("",)
        kind = t.truth if t is not None else "none"
        match = _match_values()
        border_cut = False
        if t is not None and t.truth == "positive" and t.ellipse is not None:
            if r.width > 0:
                border_cut = not inside_image(from_annotation(t.ellipse), r.width, r.height)
            if r.found and r.ellipse is not None:
                match = _match_values(match_ellipses(r.ellipse, t.ellipse))
        outcomes.append(_Outcome(kind, border_cut, r.found, failed, r.ms, match))
    unmatched = len(truth) - len(used)
    if unmatched:
        res.problems.append(
            bags.BagProblem("truth", spec.options.topic, -1, -1,
                            f"{unmatched} rows of {spec.truth_csv} name no frame of the topic (by {key})")
        )
    return EvalSequenceResult(name, res.records, truths, outcomes, res.problems, unmatched, res.seconds)


def merge_results(results: Sequence[EvalSequenceResult]) -> Tuple[Any, Dict[str, Any]]:
    """(overall Metrics, {sequence name: Metrics}) of sequences evaluated apart: the frames'
    outcomes counted together (never an average of per-sequence ratios); unannotated
    sequences count in the overall metrics only, as in deckbench eval."""
    overall = MetricsAccumulator()
    per: Dict[str, Any] = {}
    for r in results:
        acc = r.accumulator()
        if r.annotated:
            per[r.name] = acc.compute()
        overall.merge(acc)
    return overall.compute(), per
