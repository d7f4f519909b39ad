#!/usr/bin/env python3
"""Peer comparison of the deck detector on the shared MBZIRC frames.

Evaluates two OpenCV baselines with the authors' matching rule (centre within
0.1*min(W,H) of the truth, width and height each within 10%, both normalised to
width <= height; rows with all -1 are left out; one detection per frame):

  * findEllipses: cv.ximgproc.findEllipses (contrib), highest-score ellipse per frame.
    Python rows are (x, y, semi-major, semi-minor, score, angle_rad).
  * findEllipses_largest: the same, keeping its largest ellipse.
  * canny_contours: Canny + findContours + fitEllipseAMS, the largest ellipse that fits its
    contour well (median radial residual <= 3%) with a plausible size and aspect.

and compares them with ours, read from a deckbench JSON (`deckbench eval ... --json F`).

Usage (project venv with opencv-contrib-python-headless):
  .venv/bin/python bench/peers_ellipses.py --ours-json build-det/eval.json [--stride 1]
Latency: single thread (cv.setNumThreads(1)), median per frame, time.perf_counter.
"""
import argparse
import json
import math
import os
import statistics
import sys
import time

import cv2 as cv
import numpy as np


def read_truth(seq_dir):
    rows = []
    with open(os.path.join(seq_dir, "ground_truth.txt")) as f:
        next(f)
        for line in f:
            p = line.split()
            if len(p) < 7:
                continue
            v = [float(x) for x in p[1:7]]
            rows.append((p[0], v))
    return rows


def normalise(cx, cy, w, h, ang_deg):
    w, h = abs(w), abs(h)
    if w > h:
        w, h, ang_deg = h, w, ang_deg + 90.0
    return cx, cy, w, h, ang_deg % 180.0


def matches(det, truth):
    cx, cy, w, h, _ = normalise(*det)
    tx, ty, tw, th, _ = normalise(*truth)
    return (math.hypot(cx - tx, cy - ty) <= 0.1 * min(tw, th) and abs(w - tw) <= 0.1 * tw
            and abs(h - th) <= 0.1 * th), math.hypot(cx - tx, cy - ty)


def _find_ellipses_rows(gray):
    res = cv.ximgproc.findEllipses(gray, scoreThreshold=0.7, reliabilityThreshold=0.5,
                                   centerDistanceThreshold=0.05)
    if res is None or len(res) == 0:
        return None
    return np.asarray(res).reshape(-1, 6)


def _row_to_det(row):
    x, y, a, b, _score, ang = row
    return (float(x), float(y), 2.0 * float(a), 2.0 * float(b), math.degrees(float(ang)))


def find_ellipses(gray):
    rows = _find_ellipses_rows(gray)
    return None if rows is None else _row_to_det(rows[int(np.argmax(rows[:, 4]))])


def find_ellipses_largest(gray):
    rows = _find_ellipses_rows(gray)
    return None if rows is None else _row_to_det(rows[int(np.argmax(rows[:, 2] * rows[:, 3]))])


def _fit_residual(points, ellipse):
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


def canny_contours(gray):
    """The common recipe: Canny, contours, fitEllipseAMS; keep the largest ellipse that fits
    its contour well (median radial residual <= 3%) and has a plausible size and aspect."""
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
        if _fit_residual(c, e) > 0.03:
            continue
        if w * h > best_area:
            best_area, best = w * h, (x, y, w, h, ang)
    return best


def evaluate(name, fn, frames):
    tp = fp = fn_ = tn = 0
    lat, cerr = [], []
    for gray, has, truth in frames:
        t0 = time.perf_counter()
        det = fn(gray)
        lat.append((time.perf_counter() - t0) * 1e3)
        if has:
            ok, ce = matches(det, truth) if det is not None else (False, 0.0)
            if ok:
                tp += 1
                cerr.append(ce)
            else:
                fn_ += 1
                fp += det is not None
        else:
            if det is not None:
                fp += 1
            else:
                tn += 1
    f1 = 2 * tp / max(1, 2 * tp + fp + fn_)
    return {"name": name, "tp": tp, "fp": fp, "fn": fn_, "tn": tn, "f1": f1,
            "median_ms": statistics.median(lat),
            "centre_err_median_px": statistics.median(cerr) if cerr else float("nan")}


def main():
    ap = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    ap.add_argument("--dataset", default=os.environ.get(
        "DECK_DATASET_DIR", os.path.join(os.path.dirname(__file__), "..", "..", "shared",
                                         "datasets", "mbzirc")))
    ap.add_argument("--ours-json", help="deckbench eval --json output")
    ap.add_argument("--stride", type=int, default=1, help="use every N-th frame")
    ap.add_argument("--json", help="write the results here")
    args = ap.parse_args()
    cv.setNumThreads(1)
    frames = []
    for seq in sorted(os.listdir(args.dataset)):
        d = os.path.join(args.dataset, seq)
        if not os.path.isfile(os.path.join(d, "ground_truth.txt")):
            continue
        for i, (fname, v) in enumerate(read_truth(d)):
            if i % args.stride:
                continue
            if v[1] == -1 and v[2] == -1 and v[3] == -1:
                continue  # never annotated
            gray = cv.imread(os.path.join(d, fname), cv.IMREAD_GRAYSCALE)
            frames.append((gray, v[0] > 0.5, tuple(v[1:6])))
    if not frames:
        sys.exit("no frames under " + args.dataset)
    results = [evaluate("findEllipses", find_ellipses, frames),
               evaluate("findEllipses_largest", find_ellipses_largest, frames),
               evaluate("canny_contours", canny_contours, frames)]
    ours = None
    if args.ours_json:
        with open(args.ours_json) as f:
            j = json.load(f)
        o = j["overall"]
        ours = {"name": "deck (ours)", "f1": o["f1"], "median_ms": o["latency_ms"]["median"]}
    print(f"frames: {len(frames)} (stride {args.stride})")
    print(f"{'method':<22} {'F1':>7} {'median ms':>10} {'TP':>5} {'FP':>5} {'FN':>5} "
          f"{'ours faster x':>14}")
    for r in results:
        ratio = r["median_ms"] / ours["median_ms"] if ours else float("nan")
        print(f"{r['name']:<22} {r['f1']:7.4f} {r['median_ms']:10.3f} {r['tp']:5d} "
              f"{r['fp']:5d} {r['fn']:5d} {ratio:14.1f}")
    if ours:
        print(f"{ours['name']:<22} {ours['f1']:7.4f} {ours['median_ms']:10.3f}")
    if args.json:
        with open(args.json, "w") as f:
            json.dump({"peers": results, "ours": ours}, f, indent=2)


if __name__ == "__main__":
    main()
