"""``deck rotorpy``: the outside cross-check of deck's quadrotor model against RotorPy.

* ``deck rotorpy open-loop [--json F] [--plot F.png]``: velocity steps, a ramp and wind on and
  off flown by deck's quadrotor and by RotorPy's ``Multirotor`` with the same parameters and
  the same velocity controller; prints rise time, overshoot and tilt peak side by side and
  exits 4 (``--max-relative``) when a figure differs by more than the bound.
* ``deck rotorpy closed-loop --seeds 1 50 [--speed-kmh 15] [--jobs 2] [--json F]``: the
  truck-pass simulation with RotorPy as the vehicle and with deck's quadrotor on the same
  seeds; prints both landing rates.

Needs the optional dependency ``rotorpy`` (``pip install 'deck[rotorpy]'``).
"""

from __future__ import annotations

import argparse
import json
import math
from typing import Dict, List

from ._common import CliError, Exit, require


def register(subparsers) -> None:
    p = subparsers.add_parser(
        "rotorpy",
        help="cross-check deck's quadrotor model against RotorPy (open loop and closed loop)",
        description=__doc__,
        formatter_class=argparse.RawDescriptionHelpFormatter,
    )
    sub = p.add_subparsers(dest="mode", metavar="MODE")
    o = sub.add_parser("open-loop", help="step, ramp and wind responses side by side")
    o.add_argument("--json", help="write the figures here")
    o.add_argument("--plot", help="PNG of the velocity and tilt responses")
    o.add_argument(
        "--max-relative",
        type=float,
        default=-1.0,
        help="exit 4 when a rise time, overshoot or tilt peak differs by more (e.g. 0.2)",
    )
    o.set_defaults(func=_open_loop)
    c = sub.add_parser("closed-loop", help="truck passes with RotorPy as the vehicle")
    c.add_argument("--seeds", type=int, nargs=2, default=[1, 10], metavar=("FIRST", "LAST"))
    c.add_argument("--speed-kmh", type=float, default=15.0)
    c.add_argument("--jobs", type=int, default=1, help="worker processes")
    c.add_argument("--json", help="write per-run results and the rates here")
    c.set_defaults(func=_closed_loop)
    p.set_defaults(func=lambda a: (p.print_help(), Exit.USAGE)[1])


def _open_loop(args: argparse.Namespace) -> int:
    require("rotorpy", "rotorpy")
    from .. import rotorpy_vehicle as rv

    rows = rv.compare_open_loop()
    worst = 0.0
    print(f"{'scenario':44s} {'figure':14s} {'deck':>9s} {'rotorpy':>9s} {'rel':>7s}")
    for r in rows:
        for k, dv in r["deck"].items():
            rel = r["relative"].get(k, float("nan"))
            if not math.isnan(rel):
                worst = max(worst, abs(rel))
            rel_s = f"{100 * rel:+6.1f}%" if not math.isnan(rel) else "      -"
            print(f"{r['scenario']:44s} {k:14s} {dv:9.3f} {r['rotorpy'].get(k, float('nan')):9.3f} "
                  f"{rel_s}")
    print(f"largest relative difference: {100 * worst:.1f}%")
    if args.json:
        try:
            with open(args.json, "w") as f:
                json.dump({"scenarios": rows, "largest_relative": worst}, f, indent=2)
        except OSError as e:
            raise CliError(f"cannot write {args.json}: {e}", Exit.OUTPUT) from None
    if args.plot:
        _plot(rv, args.plot)
    if args.max_relative >= 0.0 and worst > args.max_relative:
        print(f"deck rotorpy: {100 * worst:.1f}% above --max-relative {100 * args.max_relative:.1f}%")
        return Exit.THRESHOLD
    return Exit.OK


def _plot(rv, path: str) -> None:
    plt = require("matplotlib.pyplot", "test")
    from .. import sim

    scs = rv.default_scenarios()
    fig, axes = plt.subplots(2, len(scs), figsize=(4 * len(scs), 6), squeeze=False)
    q = sim.QuadrotorParams()
    q.ground_effect = False
    for j, sc in enumerate(scs):
        d = rv.fly(sim.QuadrotorVehicle(q), sc)
        r = rv.fly(rv.RotorPyVehicle(q), sc)
        for resp, name, style in ((d, "deck", "-"), (r, "RotorPy", "--")):
            axes[0][j].plot(resp.t_s, resp.v_w_m_s[:, sc.axis], style, label=name)
            axes[1][j].plot(resp.t_s, [math.degrees(x) for x in resp.tilt_rad], style, label=name)
        axes[0][j].set_title(sc.name, fontsize=9)
        axes[0][j].set_ylabel("velocity (m/s)")
        axes[1][j].set_ylabel("tilt (deg)")
        axes[1][j].set_xlabel("t (s)")
        axes[0][j].legend(fontsize=8)
    fig.tight_layout()
    try:
        fig.savefig(path, dpi=90)
    except OSError as e:
        raise CliError(f"cannot write {path}: {e}", Exit.OUTPUT) from None


def _one_seed(job) -> Dict:
    seed, speed = job
    from .. import rotorpy_vehicle as rv

    out = {"seed": seed}
    for name in ("deck", "rotorpy"):
        r = rv.run_closed_loop(seed, speed, vehicle=name)
        out[name] = {
            "outcome": str(r.outcome).split(".")[-1].lower(),
            "detail": r.detail,
            "touchdown_error_m": r.touchdown_error_m,
            "v_rel_vertical_m_s": r.v_rel_vertical_m_s,
            "v_rel_horizontal_m_s": r.v_rel_horizontal_m_s,
            "contact_tilt_deg": math.degrees(r.contact_tilt_rad),
            "time_to_land_s": r.time_to_land_s,
        }
    return out


def _closed_loop(args: argparse.Namespace) -> int:
    require("rotorpy", "rotorpy")
    first, last = args.seeds
    if last < first or args.jobs < 1:
        raise CliError("--seeds FIRST LAST with FIRST <= LAST, --jobs >= 1")
    jobs = [(s, args.speed_kmh) for s in range(first, last + 1)]
    rows: List[Dict] = []
    if args.jobs == 1:
        for j in jobs:
            rows.append(_one_seed(j))
            print(f"seed {j[0]}: deck {rows[-1]['deck']['outcome']}, "
                  f"rotorpy {rows[-1]['rotorpy']['outcome']}", flush=True)
    else:
        import multiprocessing as mp

        with mp.get_context("spawn").Pool(args.jobs) as pool:
            for row in pool.imap(_one_seed, jobs):
                rows.append(row)
                print(f"seed {row['seed']}: deck {row['deck']['outcome']}, "
                      f"rotorpy {row['rotorpy']['outcome']}", flush=True)
    summary = {}
    for name in ("deck", "rotorpy"):
        n = len(rows)
        landed = sum(r[name]["outcome"] == "landed" for r in rows)
        on_deck = sum(r[name]["outcome"] in ("landed", "hard") for r in rows)
        errs = sorted(r[name]["touchdown_error_m"] for r in rows
                      if r[name]["outcome"] in ("landed", "hard"))
        vz = sorted(r[name]["v_rel_vertical_m_s"] for r in rows
                    if r[name]["outcome"] in ("landed", "hard"))
        med = lambda v: v[len(v) // 2] if v else float("nan")  # noqa: E731
        summary[name] = {"runs": n, "landed_rate": landed / n, "on_deck_rate": on_deck / n,
                         "touchdown_error_median_m": med(errs), "contact_vz_median_m_s": med(vz)}
        print(f"{name:8s} runs {n}  landed {100 * landed / n:5.1f}%  on deck "
              f"{100 * on_deck / n:5.1f}%  error med {med(errs):.3f} m  v_z med {med(vz):.2f} m/s")
    if args.json:
        try:
            with open(args.json, "w") as f:
                json.dump({"speed_kmh": args.speed_kmh, "summary": summary, "per_run": rows}, f,
                          indent=2)
        except OSError as e:
            raise CliError(f"cannot write {args.json}: {e}", Exit.OUTPUT) from None
    return Exit.OK
