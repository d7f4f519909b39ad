"""Dataset location and evaluation helpers on top of the C++ readers and metrics.

The real annotated frames live outside the repository, behind one environment variable:
``DECK_DATASET_DIR`` (default ``../shared/datasets/mbzirc`` relative to the repository
root, the same rule as the C++ tests).
"""

from __future__ import annotations

import os
import time
from dataclasses import dataclass, field
from pathlib import Path
from typing import Any, Dict, Iterable, List, Optional

from ._deck import (
    DeckDetection,
    DeckDetector,
    FrameEntry,
    FrameOutcome,
    Metrics,
    MetricsAccumulator,
    Sequence,
    Truth,
    __version__,
    imread,
    load_sequence,
    match_ellipses,
    to_annotation,
)

__all__ = [
    "repo_root",
    "default_dataset_dir",
    "FrameResult",
    "SequenceResult",
    "evaluate_sequence",
    "evaluate",
    "SequenceOutcomes",
    "evaluate_sequence_dir",
    "metrics_json",
    "merge_evaluations",
]


def repo_root() -> Path:
    """The repository root when running from a checkout (the folder with pyproject.toml),
    given by $DECK_REPO_ROOT or found from the current directory upwards; else the current
    directory."""
    env = os.environ.get("DECK_REPO_ROOT")
    if env:
        return Path(env)
    here = Path.cwd().resolve()
    for p in (here, *here.parents):
        if (p / "pyproject.toml").is_file() and (p / "libdeck").is_dir():
            return p
    return here


def default_dataset_dir() -> Path:
    """$DECK_DATASET_DIR when set, else ``<repo root>/../shared/datasets/mbzirc``."""
    env = os.environ.get("DECK_DATASET_DIR")
    if env:
        return Path(env)
    return (repo_root() / ".." / "shared" / "datasets" / "mbzirc").resolve()


@dataclass
class FrameResult:
    """One frame: its entry, the detection (or None), the outcome scored against truth."""

    entry: FrameEntry
    detection: Optional[DeckDetection]
    outcome: FrameOutcome
    latency_ms: float


@dataclass
class SequenceResult:
    name: str
    frames: List[FrameResult] = field(default_factory=list)
    metrics: Optional[Metrics] = None
    accumulator: MetricsAccumulator = field(default_factory=MetricsAccumulator)


def _outcome(entry: FrameEntry, det: Optional[DeckDetection], width: int, height: int,
             latency_ms: float) -> FrameOutcome:
    o = FrameOutcome(truth=entry.truth, detected=det is not None, latency_ms=latency_ms)
    if entry.truth == Truth.POSITIVE:
        o.border_cut = not entry.ellipse.to_ellipse().inside_image(width, height)
        if det is not None:
            o.match = match_ellipses(to_annotation(det.ellipse), entry.ellipse)
    return o


def evaluate_sequence(seq: Sequence, detector: Optional[DeckDetector] = None,
                      max_frames: Optional[int] = None, step: int = 1) -> SequenceResult:
    """Runs the detector on every `step`-th frame (at most `max_frames`) of a sequence and
    scores it with the authors' matching rule. Latency is the wall time of ``detect``."""
    det = detector if detector is not None else DeckDetector()
    out = SequenceResult(seq.name)
    frames = seq.frames[::step]
    if max_frames is not None:
        frames = frames[:max_frames]
    for entry in frames:
        try:
            img = imread(entry.path)
        except OSError:
            o = FrameOutcome(truth=entry.truth, failed=True)
            out.accumulator.add(o)
            out.frames.append(FrameResult(entry, None, o, 0.0))
            continue
        t0 = time.perf_counter()
        d = det.detect(img)
        ms = (time.perf_counter() - t0) * 1e3
        o = _outcome(entry, d, img.shape[1], img.shape[0], ms)
        out.accumulator.add(o)
        out.frames.append(FrameResult(entry, d, o, ms))
    out.metrics = out.accumulator.compute()
    return out


def evaluate(sequences: Iterable[Sequence], detector: Optional[DeckDetector] = None,
             max_frames: Optional[int] = None, step: int = 1) -> List[SequenceResult]:
    """`evaluate_sequence` over several sequences (one shared detector)."""
    det = detector if detector is not None else DeckDetector()
    return [evaluate_sequence(s, det, max_frames, step) for s in sequences]


@dataclass
class SequenceOutcomes:
    """One sequence's per-frame outcomes as plain data (picklable: what a worker process or a
    Ray task sends back). ``outcomes[i]`` is ``FrameOutcome.to_dict()`` of frame i."""

    name: str
    dir: str
    annotated: bool
    outcomes: List[Dict[str, Any]]
    problems: List[str]


def evaluate_sequence_dir(path: str) -> SequenceOutcomes:
    """Loads the sequence folder `path` and runs the default DeckDetector on every frame
    (one task of a parallel evaluation: see :func:`merge_evaluations` and
    :func:`deck.scale.map_items`)."""
    seq, problems = load_sequence(str(path))
    res = evaluate_sequence(seq)
    return SequenceOutcomes(seq.name, seq.dir, seq.annotated,
                            [f.outcome.to_dict() for f in res.frames],
                            [str(p) for p in problems])


def metrics_json(m: Metrics) -> Dict[str, Any]:
    """A Metrics as the JSON of ``deckbench eval`` (its keys, plus ``tp_border_cut``)."""
    return m.to_dict()


def merge_evaluations(results: Iterable[SequenceOutcomes]) -> Dict[str, Any]:
    """The merged metrics of per-sequence results, in the schema of ``deckbench eval
    --json``: ``{"version", "overall", "sequences": {name: metrics}}``; ``overall`` counts
    every frame (unannotated sequences too, as deckbench does), ``sequences`` the annotated
    ones. The same results give the same JSON whatever order the tasks finished in, as long
    as `results` is in input order."""
    overall = MetricsAccumulator()
    sequences: Dict[str, Any] = {}
    for r in results:
        acc = MetricsAccumulator()
        for d in r.outcomes:
            o = FrameOutcome(**d)
            acc.add(o)
            overall.add(o)
        if r.annotated:
            sequences[r.name] = metrics_json(acc.compute())
    return {"version": __version__, "overall": metrics_json(overall.compute()),
            "sequences": sequences}
