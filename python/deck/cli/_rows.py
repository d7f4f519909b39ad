"""Rows and documents of ``deck run`` / ``deck eval`` on bags."""

from __future__ import annotations

import csv
import io
import math
from typing import Any, Dict, List, Optional, Sequence, Tuple

from .. import __version__

RUN_COLUMNS = [
    "file", "found", "cx", "cy", "width", "height", "angle_deg", "confidence", "ms", "error",
    "sequence", "frame", "t_s", "track_status", "error_message", "stamp_ns",
    "cx_undist", "cy_undist", "width_undist", "height_undist", "angle_deg_undist",
    "x_m", "y_m", "z_m", "normal_x", "normal_y", "normal_z", "position_std_m", "pose_ambiguity",
]


def _f(v: Optional[float], digits: int = 3) -> str:
    if v is None or (isinstance(v, float) and not math.isfinite(v)):
        return ""
    return f"{v:.{digits}f}"


def run_fields(rec: Any, sequence: str) -> List[Tuple[str, Any]]:
    e, u, p = rec.ellipse, rec.ellipse_undistorted, rec.pose
    pose = p is not None and p.valid
    return [
        ("file", rec.file), ("found", rec.found),
        ("cx", e.cx if e else None), ("cy", e.cy if e else None),
        ("width", e.width if e else None), ("height", e.height if e else None),
        ("angle_deg", e.angle_deg if e else None),
        ("confidence", rec.confidence if rec.found else None), ("ms", rec.ms),
        ("error", rec.error), ("sequence", sequence), ("frame", rec.index), ("t_s", rec.t_s),
        ("track_status", rec.track_status), ("error_message", rec.error_message),
        ("stamp_ns", rec.stamp_ns),
        ("cx_undist", u.cx if u else None), ("cy_undist", u.cy if u else None),
        ("width_undist", u.width if u else None), ("height_undist", u.height if u else None),
        ("angle_deg_undist", u.angle_deg if u else None),
        ("x_m", p.p_cam_deck_m[0] if pose else None), ("y_m", p.p_cam_deck_m[1] if pose else None),
        ("z_m", p.p_cam_deck_m[2] if pose else None),
        ("normal_x", p.n_cam_deck[0] if pose else None), ("normal_y", p.n_cam_deck[1] if pose else None),
        ("normal_z", p.n_cam_deck[2] if pose else None),
        ("position_std_m", p.position_std_m if pose else None),
        ("pose_ambiguity", p.resolved_by.name.lower() if pose else None),
    ]


def _cell(name: str, v: Any) -> str:
    if v is None:
        return ""
    if isinstance(v, bool):
        return "1" if v else "0"
    if isinstance(v, int):
        return str(v)
    if isinstance(v, float):
        digits = 6 if name in ("t_s",) else 4 if name.startswith(("x_m", "y_m", "z_m", "normal", "position")) else 3
        return _f(v, digits)
    return str(v)


def run_csv(records: Sequence[Any], sequence: str = "") -> str:
    out = io.StringIO()
    w = csv.writer(out, lineterminator="\n")
    w.writerow(RUN_COLUMNS)
    for r in records:
        w.writerow([_cell(n, v) for n, v in run_fields(r, sequence)])
    return out.getvalue()


def _json_value(v: Any) -> Any:
    if isinstance(v, float) and not math.isfinite(v):
        return None
    if v == "":
        return None
    return v


def run_document(res: Any, counts: Dict[str, int]) -> Dict[str, Any]:
    from ._bagcommon import camera_json

    frames = [{n: _json_value(v) for n, v in run_fields(r, res.topic)} for r in res.records]
    for f, r in zip(frames, res.records):
        if r.pose is not None and r.pose.valid:
            f["position_cov_m2"] = list(r.pose.cov_p_m2)
    return {
        "version": __version__,
        "inputs": [{"bag": res.bag, "topic": res.topic}],
        "camera": camera_json(res.camera, res.camera_source),
        "frames": frames,
        "problems": [p.to_dict() for p in res.problems],
        "problem_counts": counts,
        "summary": {
            "frames": len(res.records),
            "found": sum(r.found for r in res.records),
            "seconds": res.seconds,
        },
    }


EVAL_COLUMNS = [
    "sequence", "file", "truth", "border_cut", "found", "cx", "cy", "width", "height",
    "angle_deg", "confidence", "outcome", "center_error_px", "axis_error_pct", "ms",
    "track_status", "stamp_ns", "error", "x_m", "y_m", "z_m", "pose_ambiguity",
]


def eval_csv(results: Sequence[Any]) -> str:
    out = io.StringIO()
    w = csv.writer(out, lineterminator="\n")
    w.writerow(EVAL_COLUMNS)
    for res in results:
        names = res.outcome_names()
        for rec, truth, o, outcome in zip(res.records, res.truths, res.outcomes, names):
            e, p = rec.ellipse, rec.pose
            pose = p is not None and p.valid
            matched = rec.found and o.truth == "positive"
            row = [
                res.name, rec.file, o.truth, o.border_cut, rec.found,
                e.cx if e else None, e.cy if e else None, e.width if e else None,
                e.height if e else None, e.angle_deg if e else None,
                rec.confidence if rec.found else None, outcome,
                o.match[1] if matched else None, o.match[4] if matched else None, rec.ms,
                rec.track_status, rec.stamp_ns, rec.error,
                p.p_cam_deck_m[0] if pose else None, p.p_cam_deck_m[1] if pose else None,
                p.p_cam_deck_m[2] if pose else None,
                p.resolved_by.name.lower() if pose else None,
            ]
            w.writerow([_cell(n, v) for n, v in zip(EVAL_COLUMNS, row)])
    return out.getvalue()


def metrics_json(m: Any) -> Dict[str, Any]:
    d = m.to_dict()
    return {k: _json_value(v) if not isinstance(v, dict) else v for k, v in d.items()}


def eval_document(results, overall, per, counts) -> Dict[str, Any]:
    from .._deck import DeckDetectorParams

    return {
        "overall": metrics_json(overall),
        "sequences": {name: metrics_json(m) for name, m in per.items()},
        "detector": {name: value for name, value in DeckDetectorParams().to_list()},
        "version": __version__,
        "inputs": [{"sequence": r.name, "frames": len(r.records)} for r in results],
        "problems": [p.to_dict() for r in results for p in r.problems],
        "problem_counts": counts,
    }


def print_eval_table(per: Dict[str, Any], overall: Any) -> None:
    head = (f"{'sequence':<30} {'frames':>6} {'TP':>5} {'FP':>4} {'FN':>4} {'TN':>4} {'prec':>6} "
            f"{'recall':>6} {'F1':>6} {'ctr_px':>7} {'ms_med':>7}")
    print(head)

    def line(name, m):
        print(f"{name[:30]:<30} {m.frames:>6} {m.tp:>5} {m.fp:>4} {m.fn:>4} {m.tn:>4} "
              f"{m.precision:>6.3f} {m.recall:>6.3f} {m.f1:>6.3f} {m.center_error_px_median:>7.2f} "
              f"{m.latency_ms.median:>7.2f}")

    for name, m in per.items():
        line(name, m)
    print("-" * len(head))
    line("overall", overall)
