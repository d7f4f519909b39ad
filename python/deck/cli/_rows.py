"""Rows and documents of ``deck run`` / ``deck eval`` on bags, through :mod:`deck.results`.

The columns and JSON keys are not defined here: a bag frame becomes a :class:`deck.RunRecord`
/ :class:`deck.EvalRecord` (the C++ records of ``deck/io/results.hpp``) and is written by the
same functions as ``deckbench run`` / ``deckbench eval``'s files. What is a bag's own goes into
the fields those records have for it: the message's header stamp (``stamp_ns``), the ring in
undistorted px and the deck in metres (``metric``), and a bag problem's kind at the head of
``error_message`` when it is not one of the ``error`` names.
"""

from __future__ import annotations

from pathlib import Path
from typing import Any, Dict, List, Optional, Sequence

from .. import results
from .._deck import __version__
from .._deck import (
    DeckDetectorParams,
    EvalRecord,
    FrameError,
    MetricRecord,
    RunRecord,
    Truth,
    explain_outcome,
    json_fields,
)

#: A bag problem that makes a frame unusable -> the `error` value deckbench uses for it.
_ERROR_OF_KIND = {
    "corrupt": FrameError.UNREADABLE,  # the message cannot be deserialized: no pixels
    "undecodable": FrameError.UNREADABLE,  # the image bytes do not decode
    "unsupported": FrameError.UNSUPPORTED,  # 16-bit, float, Bayer, compressedDepth
    "camera_size": FrameError.UNSUPPORTED,  # not searched: the calibration is for another size
}


def frame_error(kind: str) -> FrameError:
    """The `error` value of a bag problem kind that made a frame unusable ("" -> NONE)."""
    if not kind:
        return FrameError.NONE
    return _ERROR_OF_KIND.get(kind, FrameError.UNREADABLE)


def _error(rec: Any) -> FrameError:
    """The `error` value of a frame: its decode error (a file or a video frame), else the one
    of its bag problem kind."""
    de = getattr(rec, "decode_error", None)
    return de if de is not None else frame_error(rec.error)


def _message(rec: Any) -> str:
    if getattr(rec, "decode_error", None) is not None:  # a file or a video frame: as deckbench
        return rec.error_message
    if not rec.error:
        return rec.error_message
    # The bag's kind first when deckbench has no name for it (e.g. "camera_size: frame is ...").
    if rec.error in ("unsupported",):
        return rec.error_message
    return f"{rec.error}: {rec.error_message}" if rec.error_message else rec.error


def metric_of(rec: Any) -> MetricRecord:
    """The metric columns of a bag frame: its stamp, and with a camera the undistorted ellipse
    and the pose."""
    m = MetricRecord(stamp_ns=rec.stamp_ns)
    if rec.found and rec.ellipse_undistorted is not None:
        m.undistorted = True
        m.ellipse_undistorted = rec.ellipse_undistorted
    p = rec.pose
    if rec.found and p is not None and p.valid:
        m.pose = True
        m.p_cam_deck_m = list(p.p_cam_deck_m)
        m.n_cam_deck = list(p.n_cam_deck)
        m.position_std_m = p.position_std_m
        m.pose_ambiguity = p.resolved_by.name.lower()
    return m


def sequence_name(bag: str, topic: str) -> str:
    return f"{Path(bag).name}:{topic}"


def run_record(rec: Any, sequence: str) -> RunRecord:
    """A bag frame (deck.bagrun.FrameRecord) as the record `deckbench run` writes."""
    r = RunRecord(file=rec.file, found=rec.found, ms=rec.ms, error=_error(rec),
                  sequence=sequence, frame=rec.index, t_s=rec.t_s,
                  track_status=rec.track_status, error_message=_message(rec))
    if rec.found and rec.ellipse is not None:
        r.ellipse = rec.ellipse
        r.confidence = rec.confidence
    r.metric = metric_of(rec)
    return r


def run_records(res: Any) -> List[RunRecord]:
    seq = sequence_name(res.bag, res.topic)
    return [run_record(r, seq) for r in res.records]


def run_csv(res: Any) -> str:
    return results.run_csv(run_records(res))


def run_document(res: Any, counts: Dict[str, int], track: bool = False) -> Dict[str, Any]:
    """``deckbench run``'s JSON document for a bag topic, plus the bag's own keys: the camera
    used, every problem met and their counts."""
    from ._bagcommon import camera_json

    recs = run_records(res)
    doc = results.run_document(
        recs,
        inputs=[{"path": res.bag, "name": sequence_name(res.bag, res.topic), "kind": "bag",
                 "topic": res.topic, "frames": len(recs), "error": None}],
        warnings=[str(p) for p in res.problems],
        track={"dt_s": "bag header stamps"} if track else None,
    )
    doc["camera"] = camera_json(res.camera, res.camera_source)
    doc["problems"] = [p.to_dict() for p in res.problems]
    doc["problem_counts"] = counts
    doc["seconds"] = res.seconds
    return doc


_TRUTH = {"positive": Truth.POSITIVE, "negative": Truth.NEGATIVE, "unannotated": Truth.UNANNOTATED,
          "none": Truth.NONE}


def eval_records(res: Any) -> List[EvalRecord]:
    """One bag sequence of ``deck eval`` (deck.bagrun.EvalSequenceResult) as `deckbench eval`'s
    records."""
    from ..bagrun import _to_outcome
    from .._deck import classify

    out = []
    for rec, o in zip(res.records, res.outcomes):
        fo = _to_outcome(o)
        e = EvalRecord(sequence=res.name, file=rec.file, truth=_TRUTH[o.truth],
                       border_cut=o.border_cut, found=rec.found, outcome=classify(fo),
                       ms=rec.ms, track_status=rec.track_status, reason=explain_outcome(fo),
                       error=_error(rec), error_message=_message(rec))
        if rec.found and rec.ellipse is not None:
            e.ellipse = rec.ellipse
            e.confidence = rec.confidence
        if rec.found and o.truth == "positive":
            e.scored_match = True
            e.center_error_px = o.match[1]
            e.axis_error_pct = o.match[4]
        e.metric = metric_of(rec)
        out.append(e)
    return out


def eval_csv(seqs: Sequence[Any]) -> str:
    return results.eval_csv([r for s in seqs for r in eval_records(s)])


def eval_document(seqs, overall, per, counts) -> Dict[str, Any]:
    """``deckbench eval``'s JSON document (the same keys: version, command, overall,
    sequences, detector, jobs, decoding, frames), plus the bags' inputs and problems."""
    recs = [r for s in seqs for r in eval_records(s)]
    decoding = {"unreadable": 0, "unsupported": 0, "truncated": 0, "corrupt": 0, "decoder_warnings": 0}
    for r in recs:
        if r.error != FrameError.NONE:
            decoding[r.error.name.lower()] += 1
    return {
        "version": __version__,
        "command": "eval",
        "overall": json_fields(overall),
        "sequences": {name: json_fields(m) for name, m in per.items()},
        "detector": {name: value for name, value in DeckDetectorParams().to_list()},
        "jobs": 1,
        "decoding": decoding,
        "frames": [json_fields(r) for r in recs],
        "inputs": [{"sequence": s.name, "frames": len(s.records)} for s in seqs],
        "problems": [p.to_dict() for s in seqs for p in s.problems],
        "problem_counts": counts,
    }


def _ratio(v: Optional[float], digits: int = 3) -> str:
    return "n/a" if v is None else f"{v:.{digits}f}"


def print_eval_table(per: Dict[str, Any], overall: Any) -> None:
    head = (f"{'sequence':<30} {'frames':>6} {'TP':>5} {'FP':>4} {'FN':>4} {'TN':>4} {'prec':>6} "
            f"{'recall':>6} {'F1':>6} {'ctr_px':>7} {'ms_med':>7}")
    print(head)

    def line(name, m):
        print(f"{name[:30]:<30} {m.frames:>6} {m.tp:>5} {m.fp:>4} {m.fn:>4} {m.tn:>4} "
              f"{_ratio(m.precision):>6} {_ratio(m.recall):>6} {_ratio(m.f1):>6} "
              f"{_ratio(m.center_error_px_median, 2):>7} {m.latency_ms.median:>7.2f}")

    for name, m in per.items():
        line(name, m)
    print("-" * len(head))
    line("overall", overall)
