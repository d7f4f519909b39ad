"""``deck plot RUN.json``: the plots a person studies, drawn with matplotlib from deckbench's
JSON results.

What it draws depends on the file:

* ``deckbench sim --json`` of one speed (with ``--plot``, the JSON holds the plotted runs'
  traces): top view of the UAV's and the deck's paths with the truck's body at touchdown,
  height above the road versus time with the mission phases shaded, the trigger and the
  touchdown marked, the touchdown points in the deck frame, and the touchdown speeds (relative
  to the deck, vertical and horizontal) in the title;
* ``deckbench sim --sweep ... --json``: landed rate, touchdown error, touchdown speeds and time
  to land against the truck's speed;
* ``deckbench sim --compare-features --json``: the same figures side by side per feature set;
* ``deckbench eval --json`` and ``deckbench run --json``: a histogram of the per-frame latency
  (log scale) per sequence, with the median and p99 marked.

``deckbench sim --plot`` calls this command when the package is installed (its OpenCV plot is
the fallback). matplotlib comes with the extra ``plot``: ``pip install 'deck[plot]'``.
"""

from __future__ import annotations

import argparse
import json
import math
from pathlib import Path
from typing import Any, Dict, List, Optional, Sequence

from ._common import CliError, Exit, require

#: Colours of the run outcomes and of the mission phases.
OUTCOME_COLORS = {"landed": "tab:green", "aborted": "tab:red", "missed": "tab:purple",
                  "timeout": "tab:gray"}
PHASE_COLORS = {"HOVER": "#f2f2f2", "TRIGGERED": "#fde0c5", "CATCH_UP": "#fff3b0",
                "SERVO": "#d8ecff", "BLIND": "#e5d8ff", "TOUCHDOWN": "#d9f2d9", "DONE": "#ffffff",
                "ABORT": "#ffd6d6"}


def register(subparsers: argparse._SubParsersAction) -> None:
    p = subparsers.add_parser(
        "plot", help="plot deckbench results (sim runs, sweeps, latency) with matplotlib",
        description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    p.add_argument("json", help="a JSON file written by deckbench sim, eval or run (--json)")
    p.add_argument("-o", "--out", help="the picture to write (PNG, SVG, PDF, ... by extension); "
                   "default: the JSON's name with .png")
    p.add_argument("--dpi", type=int, default=110, help="resolution of raster pictures")
    p.set_defaults(func=run)


def kind_of(doc: Dict[str, Any]) -> str:
    """What a deckbench JSON holds: 'sweep', 'features', 'sim', 'eval' or 'run'."""
    if "sweep" in doc:
        return "sweep"
    if "features" in doc and isinstance(doc["features"], dict):
        return "features"
    if "per_run" in doc or "traces" in doc:
        return "sim"
    if doc.get("command") == "eval" or ("overall" in doc and "sequences" in doc):
        return "eval"
    if doc.get("command") == "run" or "frames" in doc:
        return "run"
    raise CliError("not a deckbench sim, eval or run JSON (no sweep, per_run, overall or "
                   "frames key)", Exit.INPUT)


def run(args: argparse.Namespace) -> int:
    path = Path(args.json)
    try:
        doc = json.loads(path.read_text())
    except FileNotFoundError:
        raise CliError(f"{path}: no such file", Exit.INPUT) from None
    except (OSError, ValueError) as e:
        raise CliError(f"{path}: cannot read it as JSON ({e})", Exit.INPUT) from None
    if not isinstance(doc, dict):
        raise CliError(f"{path}: not a deckbench JSON object", Exit.INPUT)
    matplotlib = require("matplotlib", "plot")
    matplotlib.use("Agg")
    import matplotlib.pyplot as plt  # noqa: E402 (after the backend)

    kind = kind_of(doc)
    draw = {"sim": plot_sim, "sweep": plot_sweep, "features": plot_features,
            "eval": plot_latency, "run": plot_latency}[kind]
    fig = draw(plt, doc, path.name)
    out = Path(args.out) if args.out else path.with_suffix(".png")
    try:
        fig.savefig(out, dpi=args.dpi)
    except (OSError, ValueError) as e:
        raise CliError(f"{out}: cannot write the plot ({e})", Exit.OUTPUT) from None
    finally:
        plt.close(fig)
    print(f"deck plot: {kind} -> {out}")
    return Exit.OK


# --- sim runs --------------------------------------------------------------------------------

def _median(v: Sequence[float]) -> Optional[float]:
    v = sorted(x for x in v if x is not None and math.isfinite(x))
    if not v:
        return None
    n = len(v)
    return v[n // 2] if n % 2 else 0.5 * (v[n // 2 - 1] + v[n // 2])


def _speeds_text(runs: List[Dict[str, Any]]) -> str:
    touched = [r for r in runs if r.get("touchdown_error_m", -1) is not None
               and r.get("touchdown_error_m", -1) >= 0]
    vv = _median([r["v_rel_vertical_m_s"] for r in touched])
    vh = _median([r["v_rel_horizontal_m_s"] for r in touched])
    if vv is None:
        return "no touchdown"
    return (f"touchdown speed rel. to the deck: vertical {vv:.2f} m/s, horizontal {vh:.2f} m/s "
            f"(median of {len(touched)})")


def _truck_outline(deck_xy, heading_xy, truck: Dict[str, float]):
    """Corners of the truck's body (top view) from the deck centre and the heading."""
    hx, hy = heading_xy
    n = math.hypot(hx, hy)
    if n < 1e-9:
        return None
    hx, hy = hx / n, hy / n
    fx = deck_xy[0] + truck["deck_from_front_m"] * hx
    fy = deck_xy[1] + truck["deck_from_front_m"] * hy
    L, W = truck["length_m"], truck["width_m"]
    pts = []
    for u, v in ((0, -W / 2), (0, W / 2), (-L, W / 2), (-L, -W / 2), (0, -W / 2)):
        pts.append((fx + u * hx - v * hy, fy + u * hy + v * hx))
    return pts


def plot_sim(plt, doc: Dict[str, Any], name: str):
    traces = (doc.get("traces") or {}).get("runs", [])
    runs = doc.get("per_run") or traces
    speed = (doc.get("config") or {}).get("speed_kmh")
    fig = plt.figure(figsize=(13, 8.5), constrained_layout=True)
    grid = fig.add_gridspec(2, 3)
    top = fig.add_subplot(grid[0, :])
    height = fig.add_subplot(grid[1, :2])
    touch = fig.add_subplot(grid[1, 2])
    title = f"{name}: " + (f"{speed:g} km/h, " if speed is not None else "")
    landed = sum(r.get("outcome") == "landed" for r in runs)
    title += f"{len(runs)} runs, {landed} landed; " + _speeds_text(runs)
    fig.suptitle(title)

    truck = (doc.get("traces") or {}).get("truck")
    for i, tr in enumerate(traces):
        s = tr["samples"]
        t = s["t_s"]
        uav, dk = s["uav_w"], s["deck_w"]
        c = OUTCOME_COLORS.get(tr.get("outcome"), "black")
        top.plot([p[0] for p in dk], [p[1] for p in dk], color="0.6", lw=1,
                 label="deck centre" if i == 0 else None)
        top.plot([p[0] for p in uav], [p[1] for p in uav], color=c, lw=1.2,
                 label=f"UAV ({tr.get('outcome')})" if i == 0 else None)
        height.plot(t, [-p[2] for p in dk], color="0.6", lw=1, label="deck" if i == 0 else None)
        height.plot(t, [-p[2] for p in uav], color=c, lw=1.2, label="UAV" if i == 0 else None)

        def at(time_s: float) -> int:
            return min(range(len(t)), key=lambda k: abs(t[k] - time_s))

        if tr.get("t_trigger_s", -1) >= 0:
            k = at(tr["t_trigger_s"])
            top.plot(uav[k][0], uav[k][1], "^", color=c, ms=8,
                     label="trigger" if i == 0 else None)
            height.plot(t[k], -uav[k][2], "^", color=c, ms=8)
        if tr.get("touchdown_error_m", -1) >= 0:
            k = at(tr["t_end_s"])
            top.plot(uav[k][0], uav[k][1], "x", color=c, ms=9, mew=2,
                     label="touchdown" if i == 0 else None)
            height.plot(t[k], -uav[k][2], "x", color=c, ms=9, mew=2)
            if truck and k > 0:
                j = max(0, k - 3)
                body = _truck_outline(dk[k], (dk[k][0] - dk[j][0], dk[k][1] - dk[j][1]), truck)
                if body:
                    top.plot([p[0] for p in body], [p[1] for p in body], color="0.35", lw=0.8,
                             label="truck at touchdown" if i == 0 else None)
        if i == 0:  # the mission phases of the first run, shaded
            phases = tr.get("phases", [])
            for a, b in zip(phases, phases[1:] + [{"t_s": t[-1], "state": None}]):
                height.axvspan(a["t_s"], b["t_s"], color=PHASE_COLORS.get(a["state"], "white"),
                               zorder=0)
                height.text(a["t_s"], 0.02, a["state"], rotation=90, fontsize=7, va="bottom",
                            transform=height.get_xaxis_transform())
    if not traces:
        top.text(0.5, 0.5, "no traces in this JSON (run deckbench sim with --plot and --json)",
                 ha="center", va="center", transform=top.transAxes)
    top.set_xlabel("x along the road (m)")
    top.set_ylabel("y across the road, right (m)")
    top.invert_yaxis()  # y to the right of the direction of travel: drawn as seen from above
    top.set_aspect("equal", adjustable="datalim")
    top.set_title("top view (world frame)")
    top.legend(loc="upper left", fontsize=8, ncol=3)
    height.set_xlabel("time (s)")
    height.set_ylabel("height above the road (m)")
    height.set_title("height; mission phases of the first run shaded, ^ trigger, x touchdown")
    height.legend(loc="upper right", fontsize=8)

    for r in runs:
        if r.get("touchdown_error_m", -1) is not None and r.get("touchdown_error_m", -1) >= 0:
            touch.plot(r["touchdown_dx_m"], r["touchdown_dy_m"], "o", ms=4,
                       color=OUTCOME_COLORS.get(r.get("outcome"), "black"))
    half = 0.75  # the deck's 1.5 m square
    touch.plot([-half, half, half, -half, -half], [-half, -half, half, half, -half], color="0.4")
    touch.set_xlabel("touchdown dx, forward (m)")
    touch.set_ylabel("touchdown dy, right (m)")
    touch.set_aspect("equal")
    touch.set_title("touchdown points, deck frame")
    return fig


# --- sweeps and comparisons ------------------------------------------------------------------

def _q(s: Dict[str, Any], key: str, stat: str) -> float:
    v = (s.get(key) or {}).get(stat)
    return float("nan") if v is None else float(v)


def _summary_axes(plt, fig, x, labels, sums, xlabel: str):
    axes = fig.subplots(2, 2)
    (a, b), (c, d) = axes
    a.plot(x, [100 * s["landed_rate"] for s in sums], "o-")
    a.set_ylabel("landed (%)")
    a.set_ylim(0, 105)
    b.plot(x, [_q(s, "touchdown_error_m", "median") for s in sums], "o-", label="median")
    b.plot(x, [_q(s, "touchdown_error_m", "p95") for s in sums], "s--", label="p95")
    b.set_ylabel("touchdown error (m)")
    b.legend()
    c.plot(x, [_q(s, "v_rel_vertical_m_s", "median") for s in sums], "o-", label="vertical")
    c.plot(x, [_q(s, "v_rel_horizontal_m_s", "median") for s in sums], "s-", label="horizontal")
    c.set_ylabel("touchdown speed rel. to the deck,\nmedian (m/s)")
    c.legend()
    d.plot(x, [_q(s, "time_to_land_s", "median") for s in sums], "o-", label="median")
    d.plot(x, [_q(s, "time_to_land_s", "p95") for s in sums], "s--", label="p95")
    d.set_ylabel("time to land (s)")
    d.legend()
    for ax in (a, b, c, d):
        ax.set_xlabel(xlabel)
        ax.grid(alpha=0.3)
        if labels is not None:
            ax.set_xticks(x)
            ax.set_xticklabels(labels)
    return axes


def plot_sweep(plt, doc: Dict[str, Any], name: str):
    sums = sorted(doc["sweep"], key=lambda s: s.get("speed_kmh", 0))
    fig = plt.figure(figsize=(11, 8), constrained_layout=True)
    runs = ", ".join(str(s["runs"]) for s in sums)
    fig.suptitle(f"{name}: closed-loop landings against the truck's speed (runs per speed: {runs})")
    _summary_axes(plt, fig, [s["speed_kmh"] for s in sums], None, sums, "truck speed (km/h)")
    return fig


def plot_features(plt, doc: Dict[str, Any], name: str):
    names = list(doc["features"].keys())
    sums = [doc["features"][n] for n in names]
    fig = plt.figure(figsize=(11, 8), constrained_layout=True)
    fig.suptitle(f"{name}: IBVS features compared on the same seeds")
    _summary_axes(plt, fig, list(range(len(names))), names, sums, "features")
    return fig


# --- latency ---------------------------------------------------------------------------------

def plot_latency(plt, doc: Dict[str, Any], name: str):
    import numpy as np  # a dependency of the package

    frames = doc.get("frames") or []
    by_seq: Dict[str, List[float]] = {}
    for f in frames:
        ms = f.get("ms")
        if ms is not None and ms > 0:
            by_seq.setdefault(f.get("sequence") or "frames", []).append(ms)
    if not by_seq:
        raise CliError(f"{name}: no per-frame latency in this JSON (its 'frames' have no 'ms')",
                       Exit.INPUT)
    all_ms = np.array([v for vs in by_seq.values() for v in vs])
    lo, hi = max(all_ms.min(), 1e-3), all_ms.max()
    bins = np.logspace(np.log10(lo) - 0.05, np.log10(hi) + 0.05, 50)
    fig, ax = plt.subplots(figsize=(10, 5.5), constrained_layout=True)
    seqs = sorted(by_seq, key=lambda s: -len(by_seq[s]))
    if len(seqs) > 8:  # the largest sequences apart, the rest together
        rest_name = f"{len(seqs) - 7} more sequences"
        rest = [v for s in seqs[7:] for v in by_seq[s]]
        by_seq = {**{s: by_seq[s] for s in seqs[:7]}, rest_name: rest}
        seqs = seqs[:7] + [rest_name]
    ax.hist([by_seq[s] for s in seqs], bins=bins, stacked=True, label=seqs)
    med, p99 = float(np.median(all_ms)), float(np.percentile(all_ms, 99))
    ax.axvline(med, color="k", ls="--", lw=1)
    ax.axvline(p99, color="k", ls=":", lw=1)
    ax.text(med, 0.98, f" median {med:.2f} ms", transform=ax.get_xaxis_transform(), va="top")
    ax.text(p99, 0.90, f" p99 {p99:.2f} ms", transform=ax.get_xaxis_transform(), va="top")
    ax.set_xscale("log")
    ax.set_xlabel("time per frame (ms, log scale)")
    ax.set_ylabel("frames")
    what = "track" if (doc.get("track") or any(f.get("track_status") for f in frames)) else "detector"
    ax.set_title(f"{name}: {what} latency per frame, {len(all_ms)} frames "
                 f"(deckbench {doc.get('command', 'eval')}, jobs {doc.get('jobs', 1)})")
    ax.legend(fontsize=8)
    ax.grid(alpha=0.3, which="both")
    return fig
