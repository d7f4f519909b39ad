#!/usr/bin/env python3
"""Markdown results table from the JSON files of scripts/sim_table.sh (standard library only).

    python3 scripts/sim_table.py build/sim_table

"Landed" counts deck contacts at most at the landing-gear limit (1.0 m/s vertical), also for
the first simulator (--legacy scores every deck contact as landed; its own column is
"on deck"). Touchdown figures are over the deck contacts.
"""

from __future__ import annotations

import json
import sys
from pathlib import Path

SETUPS = [
    ("kinematic", "kinematic (first simulator, `--legacy`)"),
    ("quad", "quadrotor, no wind"),
    ("wind", "quadrotor, 5 m/s wind + moderate turbulence"),
    ("events", "quadrotor, truck events"),
]
SPEEDS = [5, 15, 30, 50]
GEAR_LIMIT_M_S = 1.0


def pct(x: float) -> str:
    return f"{100.0 * x:.1f}%"


def quantile(v: list, f: float) -> float:
    if not v:
        return float("nan")
    v = sorted(v)
    pos = f * (len(v) - 1)
    i = int(pos)
    j = min(i + 1, len(v) - 1)
    return v[i] + (pos - i) * (v[j] - v[i])


def main(folder: str) -> int:
    d = Path(folder)
    print("| set-up | truck speed | runs | landed (<= 1 m/s) | on deck (any speed) | "
          "contact v_z med / p95 (m/s) | touchdown error med / p95 (m) | time to land med (s) | "
          "v_rel horiz. med (m/s) | outcomes other than on deck |")
    print("|---|---|---|---|---|---|---|---|---|---|")
    for key, label in SETUPS:
        for v in SPEEDS:
            f = d / f"{key}_{v}.json"
            if not f.exists():
                continue
            j = json.loads(f.read_text())
            runs = j["per_run"]
            deck = [r for r in runs if r["outcome"] in ("landed", "hard")]
            soft = [r for r in deck if r["v_rel_vertical_m_s"] <= GEAR_LIMIT_M_S]
            vz = [r["v_rel_vertical_m_s"] for r in deck]
            err = [r["touchdown_error_m"] for r in deck]
            ttl = [r["time_to_land_s"] for r in deck if r["time_to_land_s"] >= 0]
            vh = [r["v_rel_horizontal_m_s"] for r in deck]
            other = {}
            for r in runs:
                if r["outcome"] not in ("landed", "hard"):
                    k = f"{r['outcome']}: {r['detail']}"
                    other[k] = other.get(k, 0) + 1
            others = ", ".join(f"{k} {n}" for k, n in sorted(other.items())) or "-"
            n = len(runs)
            print(f"| {label} | {v} km/h | {n} | {pct(len(soft) / n)} | {pct(len(deck) / n)} | "
                  f"{quantile(vz, 0.5):.2f} / {quantile(vz, 0.95):.2f} | "
                  f"{quantile(err, 0.5):.3f} / {quantile(err, 0.95):.3f} | "
                  f"{quantile(ttl, 0.5):.2f} | {quantile(vh, 0.5):.2f} | {others} |")
    return 0


if __name__ == "__main__":
    sys.exit(main(sys.argv[1] if len(sys.argv) > 1 else "build/sim_table"))
