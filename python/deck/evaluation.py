"""``deck eval`` over many sequences -- dataset folders, videos and ROS bags -- one task per
sequence, on local processes or on Ray (:mod:`deck.scale`).

* :func:`plan_inputs` turns the command line's paths into :class:`SequenceSpec` tasks: a folder
  of sequences (or one sequence folder with its ``ground_truth.txt``) gives one task per
  sequence, in ``deckbench eval``'s order and with its unique names; a video or a bag gives one
  task, scored against a truth CSV (:func:`deck.bagrun.read_truth_csv`; for a video the key is
  ``index``, the 0-based frame number, or ``stamp_s``, the frame's presentation time).
* :func:`evaluate_spec` is the task: a module-level function of one picklable spec, returning
  one picklable :class:`deck.bagrun.EvalSequenceResult` (per-frame records and outcomes).
* :func:`deck.bagrun.merge_results` merges the tasks' outcomes into counts (never an average of
  per-sequence ratios), so the merged metrics are ``deckbench eval``'s over the same frames,
  whatever the backend and the worker count.

Folders are scored as ``deckbench eval`` scores them: the default detector on every frame, a
frame that cannot be decoded counted as failed, a sequence without ``ground_truth.txt`` run
but left out of the per-sequence metrics (its frames still count in the overall line).
"""

from __future__ import annotations

import time
from dataclasses import dataclass
from pathlib import Path
from typing import Any, Dict, List, Optional, Sequence as Seq, Tuple

from . import bagrun
from ._deck import (
    DeckDetector,
    FrameError,
    Truth,
    from_annotation,
    inside_image,
    load_dataset,
    load_gray,
    load_sequence,
    looks_like_video,
    match_ellipses,
)

__all__ = [
    "InputProblem",
    "SequenceSpec",
    "input_kind",
    "unique_names",
    "plan_inputs",
    "evaluate_spec",
]

#: File suffixes read as bags (a folder with metadata.yaml is a rosbag2 bag too).
BAG_SUFFIXES = (".bag", ".db3", ".mcap")


@dataclass
class InputProblem:
    """A problem met reading a folder or a video (the interface of :class:`deck.bags.BagProblem`:
    ``kind``, ``str()`` and ``to_dict()``)."""

    kind: str  #: "annotation", or a FrameError name (unreadable, truncated, corrupt, ...)
    where: str  #: the file
    index: int  #: frame index (-1: not tied to one frame)
    message: str

    def __str__(self) -> str:
        return f"{self.where}" + (f" #{self.index}" if self.index >= 0 else "") + \
            f": {self.kind}: {self.message}"

    def to_dict(self) -> Dict[str, Any]:
        return {"kind": self.kind, "where": self.where, "index": self.index,
                "message": self.message}


@dataclass
class SequenceSpec:
    """One task of ``deck eval``: a sequence folder, a video or a bag topic."""

    kind: str  #: "folder", "video" or "bag"
    path: str
    name: str
    truth_csv: Optional[str] = None  #: video and bag
    options: Optional[bagrun.RunOptions] = None  #: bag


def input_kind(path: str) -> str:
    """"bag", "video" or "folder" for a path (ValueError naming it otherwise)."""
    p = Path(path)
    if p.is_dir():
        return "bag" if (p / "metadata.yaml").is_file() else "folder"
    if not p.exists():
        raise FileNotFoundError(2, f"{path}: no such file or folder")
    if p.suffix.lower() in BAG_SUFFIXES:
        return "bag"
    if looks_like_video(str(p)):
        return "video"
    raise ValueError(f"{path}: not a folder of frames, a video or a bag (.bag, .db3, .mcap)")


def unique_names(paths: Seq[str]) -> List[str]:
    """Names that tell the paths apart, as ``deckbench`` gives them: the last component, then
    as many parents as needed (``parent_name``) for the paths whose names clash; the same path
    twice gets ``_2``, ``_3``."""
    import os

    def parts(path: str) -> List[str]:
        a = os.path.normpath(os.path.abspath(path))
        p = [c for c in a.split(os.sep) if c and c != "."]
        return list(reversed(p)) or ["input"]

    comps = [parts(p) for p in paths]
    depth = [1] * len(paths)

    def name_at(i: int) -> str:
        return "_".join(reversed(comps[i][:min(depth[i], len(comps[i]))]))

    changed = True
    while changed:
        changed = False
        groups: Dict[str, List[int]] = {}
        for i in range(len(paths)):
            groups.setdefault(name_at(i), []).append(i)
        for group in groups.values():
            if len(group) < 2 or len({tuple(comps[i]) for i in group}) < 2:
                continue
            for i in group:
                if depth[i] < len(comps[i]):
                    depth[i] += 1
                    changed = True
    used: Dict[str, int] = {}
    out = []
    for i in range(len(paths)):
        s = name_at(i)
        used[s] = used.get(s, 0) + 1
        out.append(s if used[s] == 1 else f"{s}_{used[s]}")
    return out


def plan_inputs(paths: Seq[str], truths: Seq[str] = (),
                bag_options: Optional[Any] = None) -> Tuple[List[SequenceSpec], List[str]]:
    """The tasks of ``deck eval PATH...``: folders expand to their sequences (deckbench eval's
    order and names), each video or bag takes the next truth CSV of `truths` (in the order of
    the videos and bags). ``bag_options(path) -> RunOptions`` gives a bag's options (its image
    topic). Returns (tasks, the problems met listing the folders). Raises FileNotFoundError /
    ValueError naming the path."""
    kinds = [input_kind(p) for p in paths]
    n_truth = sum(k != "folder" for k in kinds)
    if len(truths) != n_truth:
        raise ValueError(f"give one --truth CSV per video or bag, in their order ({n_truth} "
                         f"videos/bags, {len(truths)} truth files)")
    folders = [p for p, k in zip(paths, kinds) if k == "folder"]
    seq_dirs: List[str] = []
    listed: List[str] = []
    if folders:
        data = load_dataset(folders)
        seq_dirs = [s.dir for s in data.sequences]
        # The sequences' own problems are reported by their tasks; the rest here.
        own = {str(p) for s in data.sequences for p in s.problems}
        listed = [str(p) for p in data.problems if str(p) not in own]
    folder_names = iter(unique_names(seq_dirs))
    dirs = iter(seq_dirs)
    truth_it = iter(truths)
    specs: List[SequenceSpec] = []
    folder_done = False
    for p, k in zip(paths, kinds):
        if k == "folder":
            # load_dataset gives the sequences of all folders in input order: take them at the
            # first folder (deckbench lists them all before anything else is named).
            if not folder_done:
                specs.extend(SequenceSpec("folder", d, n) for d, n in zip(dirs, folder_names))
                folder_done = True
            continue
        t = next(truth_it)
        if not Path(t).is_file():
            raise FileNotFoundError(2, f"{t}: no such truth file")
        if k == "video":
            specs.append(SequenceSpec("video", p, Path(p).name, t))
        else:
            if bag_options is None:
                raise ValueError(f"{p}: a bag needs its image topic")
            opt = bag_options(p)
            specs.append(SequenceSpec("bag", p, f"{Path(p).name}:{opt.topic}", t, opt))
    return specs, listed


def evaluate_spec(spec: SequenceSpec) -> bagrun.EvalSequenceResult:
    """One task: detection over the sequence, scored with the authors' rule (the matching rule
    and metrics of ``deckbench eval``). Plain data in, plain data out (for any worker)."""
    if spec.kind == "bag":
        return bagrun.evaluate_bag(bagrun.EvalSpec(spec.path, spec.truth_csv, spec.options,
                                                   spec.name))
    if spec.kind == "video":
        return _evaluate_video(spec)
    if spec.kind == "folder":
        return _evaluate_folder(spec)
    raise ValueError(f"unknown sequence kind '{spec.kind}'")


def _detect(det: DeckDetector, img: Any, rec: bagrun.FrameRecord) -> None:
    t0 = time.perf_counter()
    d = det.detect(img)
    rec.ms = (time.perf_counter() - t0) * 1e3
    if d is not None:
        rec.found = True
        rec.ellipse = d.to_annotation()
        rec.confidence = d.confidence


def _score(rec: bagrun.FrameRecord, truth: Optional[bagrun.TruthRow]) -> bagrun._Outcome:
    kind = truth.truth if truth is not None else "none"
    match = bagrun._match_values()
    border_cut = False
    if truth is not None and truth.truth == "positive" and truth.ellipse is not None:
        if rec.width > 0:
            border_cut = not inside_image(from_annotation(truth.ellipse), rec.width, rec.height)
        if rec.found and rec.ellipse is not None:
            match = bagrun._match_values(match_ellipses(rec.ellipse, truth.ellipse))
    return bagrun._Outcome(kind, border_cut, rec.found, rec.error != "", rec.ms, match)


_TRUTH_KIND = {Truth.POSITIVE: "positive", Truth.NEGATIVE: "negative",
               Truth.UNANNOTATED: "unannotated"}


def _evaluate_folder(spec: SequenceSpec) -> bagrun.EvalSequenceResult:
    t0 = time.perf_counter()
    seq = load_sequence(spec.path)
    problems: List[Any] = [InputProblem("annotation", p.file, p.line, p.message)
                           for p in seq.problems]
    det = DeckDetector()
    records, truths, outcomes = [], [], []
    for i, f in enumerate(seq.frames):
        rec = bagrun.FrameRecord(f.name, i, -1, 0)  # file, stamp_ns: as deckbench eval
        img, report = load_gray(f.path)
        rec.decode_error = report.error
        if report.error != FrameError.NONE:
            rec.error_message = report.message
        if img is None:
            rec.error = report.error.name.lower()
            problems.append(InputProblem(rec.error, f.path, -1, report.message))
        else:
            rec.height, rec.width = img.shape[:2]
            _detect(det, img, rec)
        t = None
        if seq.annotated and f.truth in _TRUTH_KIND:
            t = bagrun.TruthRow(_TRUTH_KIND[f.truth],
                                f.ellipse if f.truth == Truth.POSITIVE else None)
        records.append(rec)
        truths.append(t)
        outcomes.append(_score(rec, t))
    return bagrun.EvalSequenceResult(spec.name, records, truths, outcomes, problems, 0,
                                     time.perf_counter() - t0, annotated=seq.annotated)


def _evaluate_video(spec: SequenceSpec) -> bagrun.EvalSequenceResult:
    import bisect
    import math

    from ._deck import VideoReader

    t0 = time.perf_counter()
    key, truth = bagrun.read_truth_csv(spec.truth_csv)
    if key == "stamp_ns":
        raise ValueError(f"{spec.truth_csv}: a video's truth is keyed by index (frame number) or "
                         "stamp_s (presentation time, s), not stamp_ns")
    stamps = sorted(truth) if key == "stamp_s" else []
    det = DeckDetector()
    reader = VideoReader(spec.path)
    records, truths, outcomes = [], [], []
    problems: List[Any] = []
    used = set()
    for i, img in enumerate(reader):
        t_s = reader.frame_time_s
        rec = bagrun.FrameRecord(f"{spec.path}#{i}", i, -1, 0)  # stamp_ns: bags only
        rec.decode_error = reader.last_report.error
        rec.height, rec.width = img.shape[:2]
        _detect(det, img, rec)
        k: Any = i
        if key == "stamp_s":
            k = None
            j = bisect.bisect_left(stamps, t_s) if math.isfinite(t_s) else -1
            for c in (j - 1, j):
                if 0 <= c < len(stamps) and abs(stamps[c] - t_s) <= 5e-4:
                    k = stamps[c]
        t = truth.get(k) if k is not None else None
        if t is not None:
            used.add(k)
        records.append(rec)
        truths.append(t)
        outcomes.append(_score(rec, t))
    problems += [InputProblem("decoder", spec.path, -1, w) for w in reader.warnings]
    unmatched = len(truth) - len(used)
    if unmatched:
        problems.append(InputProblem("truth", spec.path, -1, f"{unmatched} rows of "
                                     f"{spec.truth_csv} name no frame of the video (by {key})"))
    return bagrun.EvalSequenceResult(spec.name, records, truths, outcomes, problems, unmatched,
                                     time.perf_counter() - t0)
