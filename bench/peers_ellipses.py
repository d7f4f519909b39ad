#!/usr/bin/env python3
"""Peers and deck on the shared MBZIRC frames, measured in one run.

Every (method, sequence) pair runs in its own process pinned to one core with `taskset`
(OpenCV's TBB build spreads work over every core otherwise), and the methods are interleaved
per sequence (the order rotates from one sequence to the next), so that a drift in the
machine's load falls on every method alike. Methods:

  * deck: `deckbench eval SEQ --jobs 1 --csv F`, the latency of each detection call;
  * findEllipses: cv.ximgproc.findEllipses (contrib), highest-score ellipse per frame
    (Python rows are (x, y, semi-major, semi-minor, score, angle_rad));
  * findEllipses_largest: the same, keeping its largest ellipse;
  * canny_contours: Canny + findContours + fitEllipseAMS, the largest ellipse that fits its
    contour well (median radial residual <= 3%) with a plausible size and aspect.

AAMED (one peer in earlier measurements) is not on PyPI or in Debian, so it is not here.
Every method is scored with the authors' rule (centre within 0.1*min(W,H) of the truth, width
and height each within 10%, both normalised to width <= height; rows with all -1 are left
out; one detection per frame); latency is the median per frame of the detection call alone
(time.perf_counter around the OpenCV calls; deckbench's own timer for deck).

Usage (project venv with opencv-contrib-python-headless, a built deckbench):
  .venv/bin/python bench/peers_ellipses.py --deckbench build/tools/deckbench \\
      --json bench/results/peers_ellipses_MACHINE.json --markdown peers.md [--core 0]
"""
from __future__ import annotations

import argparse
import csv
import json
import math
import os
import platform
import statistics
import subprocess
import sys
import tempfile
import time

PEERS = ("findEllipses", "findEllipses_largest", "canny_contours")
METHODS = ("deck",) + PEERS


def read_truth(seq_dir: str) -> list[tuple[str, list[float]]]:
    """(file name, [has, cx, cy, w, h, angle]) rows of a sequence's ground_truth.txt."""
    rows = []
    with open(os.path.join(seq_dir, "ground_truth.txt")) as f:
        next(f)
        for line in f:
            p = line.split()
            if len(p) < 7:
                continue
            rows.append((p[0], [float(x) for x in p[1:7]]))
    return rows


def normalise(cx: float, cy: float, w: float, h: float, ang_deg: float) -> tuple:
    """Width <= height, angle in [0, 180)."""
    w, h = abs(w), abs(h)
    if w > h:
        w, h, ang_deg = h, w, ang_deg + 90.0
    return cx, cy, w, h, ang_deg % 180.0


def matches(det: tuple, truth: tuple) -> tuple[bool, float]:
    """The authors' rule; returns (match, centre error px)."""
    cx, cy, w, h, _ = normalise(*det)
    tx, ty, tw, th, _ = normalise(*truth)
    err = math.hypot(cx - tx, cy - ty)
    return (err <= 0.1 * min(tw, th) and abs(w - tw) <= 0.1 * tw and abs(h - th) <= 0.1 * th), err


# --- the peers (run inside a worker process) ------------------------------------------------
def _find_ellipses_rows(cv, np, gray):
    res = cv.ximgproc.findEllipses(gray, scoreThreshold=0.7, reliabilityThreshold=0.5,
                                   centerDistanceThreshold=0.05)
    if res is None or len(res) == 0:
        return None
    return np.asarray(res).reshape(-1, 6)


def _row_to_det(row) -> tuple:
    x, y, a, b, _score, ang = row
    return (float(x), float(y), 2.0 * float(a), 2.0 * float(b), math.degrees(float(ang)))


def find_ellipses(cv, np, gray):
    rows = _find_ellipses_rows(cv, np, gray)
    return None if rows is None else _row_to_det(rows[int(np.argmax(rows[:, 4]))])


def find_ellipses_largest(cv, np, gray):
    rows = _find_ellipses_rows(cv, np, gray)
    return None if rows is None else _row_to_det(rows[int(np.argmax(rows[:, 2] * rows[:, 3]))])


def _fit_residual(np, points, ellipse) -> float:
    """Median |r - 1| of contour points in the ellipse's normalised frame."""
    (x, y), (w, h), ang = ellipse
    if w <= 0 or h <= 0:
        return float("inf")
    t = math.radians(ang)
    c, s = math.cos(t), math.sin(t)
    p = points.reshape(-1, 2).astype(np.float64) - (x, y)
    u = (c * p[:, 0] + s * p[:, 1]) / (w / 2)
    v = (-s * p[:, 0] + c * p[:, 1]) / (h / 2)
    return float(np.median(np.abs(np.hypot(u, v) - 1.0)))


def canny_contours(cv, np, gray):
    """Canny, contours, fitEllipseAMS; the largest ellipse that fits its contour well (median
    radial residual <= 3%) and has a plausible size and aspect."""
    edges = cv.Canny(gray, 50, 150)
    contours, _ = cv.findContours(edges, cv.RETR_LIST, cv.CHAIN_APPROX_NONE)
    best, best_area = None, 0.0
    rows, cols = gray.shape
    for c in contours:
        if len(c) < 30:
            continue
        e = cv.fitEllipseAMS(c)
        (x, y), (w, h), ang = e
        if not (np.isfinite(w) and np.isfinite(h)) or min(w, h) < 12:
            continue
        if min(w, h) / max(w, h) < 0.3 or max(w, h) > 3 * max(rows, cols):
            continue
        if _fit_residual(np, c, e) > 0.03:
            continue
        if w * h > best_area:
            best_area, best = w * h, (x, y, w, h, ang)
    return best


def run_worker(method: str, seq_dir: str) -> dict:
    """Runs one peer over one sequence: per frame, the detection (or None) and its latency."""
    import cv2 as cv
    import numpy as np

    cv.setNumThreads(1)
    fn = {"findEllipses": find_ellipses, "findEllipses_largest": find_ellipses_largest,
          "canny_contours": canny_contours}[method]
    frames = {}
    for fname, _v in read_truth(seq_dir):
        gray = cv.imread(os.path.join(seq_dir, fname), cv.IMREAD_GRAYSCALE)
        if gray is None:
            continue
        t0 = time.perf_counter()
        det = fn(cv, np, gray)
        ms = (time.perf_counter() - t0) * 1e3
        frames[fname] = {"det": det, "ms": ms}
    return frames


# --- the driver ------------------------------------------------------------------------------
def run_pinned(cmd: list[str], core: int) -> None:
    subprocess.run(["taskset", "-c", str(core)] + cmd, check=True, stdout=subprocess.DEVNULL)


def run_deck(deckbench: str, seq_dir: str, core: int, tmp: str) -> dict:
    out = os.path.join(tmp, "deck.csv")
    run_pinned([deckbench, "eval", seq_dir, "--jobs", "1", "--quiet", "--csv", out], core)
    frames = {}
    with open(out) as f:
        for r in csv.DictReader(f):
            det = None
            if r["found"] == "1":
                det = tuple(float(r[k]) for k in ("cx", "cy", "width", "height", "angle_deg"))
            frames[r["file"]] = {"det": det, "ms": float(r["ms"])}
    return frames


def run_peer(method: str, seq_dir: str, core: int, tmp: str) -> dict:
    out = os.path.join(tmp, method + ".json")
    run_pinned([sys.executable, os.path.abspath(__file__), "--worker", method, "--sequence",
                seq_dir, "--out", out], core)
    with open(out) as f:
        return json.load(f)


def score(results: dict, truth: dict) -> dict:
    """Counts with the authors' rule over the annotated frames of every sequence."""
    tp = fp = fn = tn = fp_empty = 0
    lat, cerr = [], []
    for (seq, fname), t in truth.items():
        r = results.get((seq, fname))
        if r is None:
            continue
        lat.append(r["ms"])
        det = r["det"]
        if t[0] > 0.5:
            ok, ce = matches(det, tuple(t[1:6])) if det is not None else (False, 0.0)
            if ok:
                tp += 1
                cerr.append(ce)
            else:
                fn += 1
                fp += det is not None
        elif det is not None:
            fp += 1
            fp_empty += 1
        else:
            tn += 1
    lat.sort()
    return {"tp": tp, "fp": fp, "fn": fn, "tn": tn, "fp_on_empty_frames": fp_empty,
            "f1": 2 * tp / max(1, 2 * tp + fp + fn),
            "median_ms": statistics.median(lat) if lat else float("nan"),
            "p95_ms": lat[min(len(lat) - 1, int(0.95 * len(lat)))] if lat else float("nan"),
            "centre_err_median_px": statistics.median(cerr) if cerr else float("nan"),
            "frames": len(lat)}


def machine_name() -> str:
    model = platform.processor() or platform.machine()
    try:
        with open("/proc/cpuinfo") as f:
            for line in f:
                if line.startswith("model name"):
                    model = line.split(":", 1)[1].strip()
                    break
    except OSError:
        pass
    return f"{model}, {os.cpu_count()} logical CPUs, {platform.system()} {platform.release()}"


def main() -> None:
    ap = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    ap.add_argument("--dataset", default=os.environ.get(
        "DECK_DATASET_DIR", os.path.join(os.path.dirname(os.path.abspath(__file__)), "..", "..",
                                         "shared", "datasets", "mbzirc")))
    ap.add_argument("--deckbench", default=os.path.join(
        os.path.dirname(os.path.abspath(__file__)), "..", "build", "tools", "deckbench"))
    ap.add_argument("--core", type=int, default=0, help="core every process is pinned to")
    ap.add_argument("--methods", nargs="+", default=list(METHODS), choices=METHODS)
    ap.add_argument("--json", help="write the results here")
    ap.add_argument("--markdown", help="write the README table here")
    ap.add_argument("--machine", help="machine name for the table (default: from /proc/cpuinfo)")
    ap.add_argument("--worker", help=argparse.SUPPRESS)
    ap.add_argument("--sequence", help=argparse.SUPPRESS)
    ap.add_argument("--out", help=argparse.SUPPRESS)
    args = ap.parse_args()
    if args.worker:
        with open(args.out, "w") as f:
            json.dump(run_worker(args.worker, args.sequence), f)
        return
    if "deck" in args.methods and not os.access(args.deckbench, os.X_OK):
        sys.exit(f"{args.deckbench}: not an executable deckbench (build it, or --deckbench)")
    seqs = [s for s in sorted(os.listdir(args.dataset))
            if os.path.isfile(os.path.join(args.dataset, s, "ground_truth.txt"))]
    if not seqs:
        sys.exit("no sequences under " + args.dataset)
    truth = {}
    for s in seqs:
        for fname, v in read_truth(os.path.join(args.dataset, s)):
            if v[1] == -1 and v[2] == -1 and v[3] == -1:
                continue  # never annotated
            truth[(s, fname)] = v
    results = {m: {} for m in args.methods}
    order = list(args.methods)
    t_start = time.time()
    with tempfile.TemporaryDirectory() as tmp:
        for i, s in enumerate(seqs):
            d = os.path.join(args.dataset, s)
            rot = order[i % len(order):] + order[:i % len(order)]  # interleave per sequence
            for m in rot:
                frames = (run_deck(args.deckbench, d, args.core, tmp) if m == "deck"
                          else run_peer(m, d, args.core, tmp))
                for fname, r in frames.items():
                    results[m][(s, fname)] = r
            print(f"[{i + 1}/{len(seqs)}] {s} ({time.time() - t_start:.0f} s)", file=sys.stderr)
    scores = {m: score(results[m], truth) for m in args.methods}
    machine = args.machine or machine_name()
    deck_ms = scores["deck"]["median_ms"] if "deck" in scores else float("nan")
    print(f"machine: {machine}; each process pinned to core {args.core} (taskset)")
    print(f"{'method':<22} {'F1':>7} {'median ms':>10} {'p95 ms':>8} {'TP':>5} {'FP':>5} "
          f"{'FN':>5} {'FP empty':>9} {'deck faster':>12}")
    for m in args.methods:
        r = scores[m]
        ratio = r["median_ms"] / deck_ms if m != "deck" else float("nan")
        print(f"{m:<22} {r['f1']:7.4f} {r['median_ms']:10.3f} {r['p95_ms']:8.3f} {r['tp']:5d} "
              f"{r['fp']:5d} {r['fn']:5d} {r['fp_on_empty_frames']:9d} {ratio:12.1f}")
    labels = {"deck": "**deck**", "findEllipses": "OpenCV contrib `findEllipses` (best score)",
              "findEllipses_largest": "`findEllipses`, largest ellipse",
              "canny_contours": "Canny + contours + `fitEllipseAMS`, largest well-fitting"}
    if args.markdown:
        lines = [f"Machine: {machine}; every process pinned to one core (`taskset -c "
                 f"{args.core}`), methods interleaved per sequence.", "",
                 "| method | F1 | median ms | p95 ms | FP on empty frames | deck faster |",
                 "|---|---|---|---|---|---|"]
        for m in [x for x in args.methods if x != "deck"] + (["deck"] if "deck" in scores else []):
            r = scores[m]
            ratio = f"{r['median_ms'] / deck_ms:.1f}x" if m != "deck" else ""
            f1 = f"**{r['f1']:.4f}**" if m == "deck" else f"{r['f1']:.4f}"
            lines.append(f"| {labels[m]} | {f1} | {r['median_ms']:.2f} | {r['p95_ms']:.2f} | "
                         f"{r['fp_on_empty_frames']} | {ratio} |")
        with open(args.markdown, "w") as f:
            f.write("\n".join(lines) + "\n")
    if args.json:
        with open(args.json, "w") as f:
            json.dump({"machine": machine, "core": args.core, "interleaved": True,
                       "results": scores}, f, indent=2)


if __name__ == "__main__":
    main()
