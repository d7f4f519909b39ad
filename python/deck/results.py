"""The results files of ``deck run`` / ``deck eval``: the same CSV columns and JSON keys as
``deckbench run`` / ``deckbench eval`` (README, "Results files").

The columns and keys are defined once, in C++ (``deck/io/results.hpp``), and bound here: a
Python writer builds :class:`deck.RunRecord` / :class:`deck.EvalRecord` objects and writes
them with :func:`run_csv` / :func:`run_document`, so that its files match deckbench's.

Example::

    import deck
    from deck import results
    rec = deck.RunRecord(file="bag.mcap#12", sequence="bag.mcap", frame=12, t_s=0.4)
    d = deck.DeckDetector().detect(img)
    if d is not None:
        rec.found, rec.ellipse, rec.confidence = True, d.to_annotation(), d.confidence
    results.write_text("out.csv", results.run_csv([rec]))
"""

from __future__ import annotations

import json
import sys
from pathlib import Path
from typing import Any, Dict, Iterable, List, Mapping, Optional, Sequence, Union

from ._deck import (
    EVAL_COLUMNS,
    RUN_COLUMNS,
    DeckDetectorParams,
    EvalRecord,
    FrameError,
    RunRecord,
    RunSummary,
    __version__,
    csv_header,
    csv_row,
    json_fields,
)

__all__ = [
    "RUN_COLUMNS",
    "EVAL_COLUMNS",
    "RunRecord",
    "EvalRecord",
    "RunSummary",
    "FrameError",
    "run_csv",
    "eval_csv",
    "summarize",
    "run_document",
    "write_text",
]


def run_csv(records: Iterable[RunRecord]) -> str:
    """The CSV text of `run` records: the header, then one line per record."""
    return csv_header(RUN_COLUMNS) + "".join(csv_row(r) for r in records)


def eval_csv(records: Iterable[EvalRecord]) -> str:
    """The CSV text of `eval` records."""
    return csv_header(EVAL_COLUMNS) + "".join(csv_row(r) for r in records)


def summarize(records: Iterable[RunRecord], warnings: Optional[Sequence[int]] = None,
              inputs: int = 0, inputs_unusable: int = 0) -> RunSummary:
    """The :class:`RunSummary` of records (and their decoder warnings, one count per record)."""
    s = RunSummary(inputs=inputs, inputs_unusable=inputs_unusable)
    records = list(records)
    for i, r in enumerate(records):
        s.add(r, warnings[i] if warnings is not None else 0)
    return s


def _detector_json(params: DeckDetectorParams) -> Dict[str, float]:
    return {name: value for name, value in params.to_list()}


def run_document(records: Sequence[RunRecord], summary: Optional[RunSummary] = None, *,
                 inputs: Sequence[Mapping[str, Any]] = (), warnings: Sequence[str] = (),
                 track: Optional[Mapping[str, Any]] = None,
                 detector: Optional[DeckDetectorParams] = None,
                 command: str = "run") -> Dict[str, Any]:
    """The JSON document ``deckbench run --json`` writes, with the same keys: version,
    command, detector, track (with tracking only), summary, inputs, warnings, frames."""
    doc: Dict[str, Any] = {
        "version": __version__,
        "command": command,
        "detector": _detector_json(detector if detector is not None else DeckDetectorParams()),
    }
    if track is not None:
        doc["track"] = dict(track)
    doc["summary"] = json_fields(summary if summary is not None else summarize(records))
    doc["inputs"] = [dict(i) for i in inputs]
    doc["warnings"] = list(warnings)
    doc["frames"] = [json_fields(r) for r in records]
    return doc


def write_text(path: Union[str, Path], text: str) -> None:
    """Writes text to a file, or to standard output for "-" (as deckbench does)."""
    if str(path) == "-":
        sys.stdout.write(text)
        sys.stdout.flush()
    else:
        Path(path).write_text(text)


def dumps(doc: Mapping[str, Any]) -> str:
    """A document as deckbench writes it (JSON, NaN written as null)."""
    return json.dumps(doc, indent=1, allow_nan=False) + "\n"
