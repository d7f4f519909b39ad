"""Dataset location and evaluation helpers on top of the C++ readers and metrics.

The real annotated frames live outside the repository, behind one environment variable:
``DECK_DATASET_DIR`` (default ``../shared/datasets/mbzirc`` relative to the repository
root, the same rule as the C++ tests). An installed package has no repository around it:
there the variable is the only setting, and :func:`default_dataset_dir` says so when it is
not set rather than returning a folder that does not exist.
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
    "DatasetNotFoundError",
    "repo_root",
    "find_dataset_dir",
    "default_dataset_dir",
    "FrameResult",
    "SequenceResult",
    "evaluate_sequence",
    "evaluate",
]


class DatasetNotFoundError(FileNotFoundError):
    """No dataset folder is configured, or the configured one does not exist."""


def _checkout(start: Path) -> Optional[Path]:
    for p in (start, *start.parents):
        if (p / "pyproject.toml").is_file() and (p / "libdeck").is_dir():
            return p
    return None


def repo_root() -> Optional[Path]:
    """The root of the deck checkout being used (the folder with pyproject.toml and libdeck/):
    $DECK_REPO_ROOT when set, else found from the current directory upwards, else from this
    package's own location when it is used in place (not installed into site-packages). None
    for an installed package used outside a checkout."""
    env = os.environ.get("DECK_REPO_ROOT")
    if env:
        return Path(env)
    here = Path(__file__).resolve().parent
    in_place = not any(p.name in ("site-packages", "dist-packages") for p in here.parents)
    return _checkout(Path.cwd().resolve()) or (_checkout(here) if in_place else None)


def find_dataset_dir() -> Optional[Path]:
    """The dataset folder when one is configured and exists, else None (see
    :func:`default_dataset_dir` for the rule)."""
    try:
        return default_dataset_dir()
    except DatasetNotFoundError:
        return None


def default_dataset_dir() -> Path:
    """The folder of the real annotated frames: $DECK_DATASET_DIR when set, else
    ``<checkout>/../shared/datasets/mbzirc`` when running from a deck checkout. The folder
    returned exists; otherwise :class:`DatasetNotFoundError` (a FileNotFoundError) says what
    was tried and what to set."""
    env = os.environ.get("DECK_DATASET_DIR")
    if env:
        p = Path(env)
        if not p.is_dir():
            raise DatasetNotFoundError(
                f"DECK_DATASET_DIR is set to {env}, which is not a folder; set it to the "
                "folder of annotated sequences (e.g. the MBZIRC frames, see datasets/README.md)")
        return p
    root = repo_root()
    if root is None:
        raise DatasetNotFoundError(
            "no dataset is configured: set DECK_DATASET_DIR to the folder of annotated "
            "sequences (an installed deck package has no repository default; see "
            "datasets/README.md)")
    p = (root / ".." / "shared" / "datasets" / "mbzirc").resolve()
    if not p.is_dir():
        raise DatasetNotFoundError(
            f"no dataset at the checkout's default {p}; set DECK_DATASET_DIR to the folder "
            "of annotated sequences")
    return p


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
