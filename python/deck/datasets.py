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
from typing import Iterable, List, Optional

from ._deck import (
    DeckDetection,
    DeckDetector,
    FrameEntry,
    FrameOutcome,
    Metrics,
    MetricsAccumulator,
    Sequence,
    Truth,
    imread,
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
