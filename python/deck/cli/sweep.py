"""``deck sweep``: closed-loop runs over a grid of ScenarioParams fields x seeds.

Example (the README's grid; add ``--ray auto`` to run it on the cluster this machine joined)::

    deck sweep --grid truck.speed_kmh=5:50:5 --grid uav.command_latency_s=0.05,0.1,0.2 \\
        --runs 50 --out out/sweep --jobs 2

See :mod:`deck.sweep` for the outputs and docs/scale.md for clusters.
"""

from __future__ import annotations

import argparse
import signal
import sys
from typing import Any, Dict, List, Optional, Tuple

from ._common import CliError, Exit, require

EPILOG = """\
Fields are named by their dotted path into ScenarioParams (deck sweep --list-fields shows
them all with their defaults). VALUES is a comma list (5,10,20 / true,false / an enum's
names) or an inclusive range START:STOP:STEP (5:50:5). Every cell runs the seeds
SEED..SEED+RUNS-1. A sweep restarted with the same --out reuses the finished runs of its
journal (runs.jsonl): a killed sweep resumes, and a changed grid runs only the new cells.

Outputs in --out: runs.parquet (or runs.csv without pyarrow; one row per run), summary.csv
and summary.json (per cell: landed rate with its 95% interval, outcomes, quantiles),
heatmap.png, outcomes.png, sweep.json.
"""


def register(subparsers: argparse._SubParsersAction) -> None:
    p = subparsers.add_parser(
        "sweep",
        help="closed-loop runs over a grid of scenario parameters x seeds (local or Ray)",
        description="Run deck.sim.run_truck_pass over every cell of a grid of ScenarioParams "
        "fields, each with the same seeds, on local processes (--jobs) or on Ray (--ray); "
        "results are identical whatever the backend and worker count.",
        epilog=EPILOG,
        formatter_class=argparse.RawDescriptionHelpFormatter,
    )
    p.add_argument("--grid", action="append", default=[], metavar="FIELD=VALUES",
                   help="a swept field and its values (repeat for more fields; the product "
                   "is run)")
    p.add_argument("--set", action="append", default=[], metavar="FIELD=VALUE", dest="fixed",
                   help="a field set in every cell (repeatable)")
    p.add_argument("--runs", type=int, default=10, help="seeds per cell (default 10)")
    p.add_argument("--seed", type=int, default=1, help="first seed (default 1)")
    p.add_argument("--base", choices=["for_speed", "default", "legacy"], default="for_speed",
                   help="for_speed (default): each cell starts from ScenarioParams.for_speed("
                   "its truck.speed_kmh), the trigger deckbench sim uses for the speed; "
                   "default: ScenarioParams.default(); legacy: for_speed with "
                   "disable_new_effects() (the first simulator: kinematic UAV, no wind, no "
                   "camera latency)")
    p.add_argument("--out", "-o", help="output folder (resumed when it holds a journal)")
    p.add_argument("--jobs", "-j", type=int, default=0,
                   help="local worker processes (default: the CPUs available; 1 = in this "
                   "process); with --ray local, the CPUs of the Ray started")
    p.add_argument("--ray", metavar="auto|local|ADDRESS",
                   help="run on Ray: auto = the running cluster (ray start), local = start "
                   "Ray here, or the head's HOST:PORT / ray://HOST:10001")
    p.add_argument("--format", choices=["auto", "parquet", "csv"], default="auto",
                   help="table format (auto: Parquet when pyarrow is installed, else CSV)")
    p.add_argument("--heatmap", metavar="X,Y",
                   help="the two swept fields of heatmap.png (default: the first two)")
    p.add_argument("--heatmap-metric", default="landed_rate",
                   choices=["landed_rate", "on_deck_rate"],
                   help="the summary's rate shown by heatmap.png: landed_rate (default; soft "
                   "landings where the simulator has a landing-gear limit) or on_deck_rate "
                   "(landed or hard)")
    p.add_argument("--no-plots", action="store_true", help="no PNGs (no matplotlib needed)")
    p.add_argument("--fresh", action="store_true",
                   help="ignore and delete the folder's journal (rerun everything)")
    p.add_argument("--quiet", "-q", action="store_true", help="no progress bar, no table")
    p.add_argument("--list-fields", nargs="?", const="", metavar="PREFIX",
                   help="list the settable fields (under PREFIX) with type and default, "
                   "and exit")
    p.set_defaults(func=run)


def _list_fields(prefix: str) -> int:
    from .. import sim, sweep

    rows = [(path, v) for path, v in sweep.field_paths(sim.ScenarioParams.default())
            if path.startswith(prefix)]
    if not rows:
        raise CliError(f"no field starts with '{prefix}'")
    w = max(len(p) for p, _ in rows)
    for path, v in rows:
        shown = v.name if sweep._is_enum(v) else v
        print(f"{path:<{w}}  {sweep._type_name(v):<12}  {shown}")
    return Exit.OK


def _spec(args: argparse.Namespace):
    from .. import sim, sweep

    probe = sim.ScenarioParams.default()
    grid: Dict[str, List[Any]] = {}
    for text in args.grid:
        path, values = sweep.parse_assignment(text)
        if path in grid:
            raise CliError(f"--grid {path} is given twice")
        grid[path] = sweep.parse_values(path, values, sweep.get_field(probe, path))
    fixed: Dict[str, Any] = {}
    for text in args.fixed:
        path, value = sweep.parse_assignment(text)
        if path in fixed:
            raise CliError(f"--set {path} is given twice")
        fixed[path] = sweep.coerce_value(path, sweep.get_field(probe, path), value)
    if not grid:
        raise CliError("nothing to sweep: give at least one --grid FIELD=VALUES")
    if args.runs < 1:
        raise CliError(f"--runs must be >= 1, got {args.runs}")
    if args.seed < 0:
        raise CliError(f"--seed must be >= 0, got {args.seed}")
    return sweep.SweepSpec(grid=grid, seeds=range(args.seed, args.seed + args.runs),
                           fixed=fixed, base=args.base)


def _fmt(v: Any, digits: int = 2) -> str:
    if isinstance(v, float):
        return f"{v:.{digits}f}" if v == v else "-"
    return str(v)


def _print_summary(spec, summary: List[Dict[str, Any]]) -> None:
    paths = spec.paths
    heads = [p.split(".")[-1] for p in paths]
    cols = [("runs", "runs", 0), ("landed %", "landed_rate", 1), ("95% interval", None, 0)]
    if any("on_deck_rate" in row for row in summary):
        cols += [("on deck %", "on_deck_rate", 1), ("95% interval", None, 0)]
    cols += [("t land med", "time_to_land_s.median", 2), ("p95", "time_to_land_s.p95", 2),
             ("err med m", "touchdown_error_m.median", 3), ("p95", "touchdown_error_m.p95", 3)]
    widths = [max(len(h), 8) for h in heads]
    line = "  ".join(f"{h:>{w}}" for h, w in zip(heads, widths))
    line += "  " + "  ".join(f"{c[0]:>12}" if c[1] is None else f"{c[0]:>10}" for c in cols)
    print(line)
    print("-" * len(line))
    for row in summary:
        vals = [f"{format(row[p], 'g') if isinstance(row[p], float) else row[p]:>{w}}"
                for p, w in zip(paths, widths)]
        rate = "landed_rate"
        for title, key, d in cols:
            if key is None:  # the interval of the rate before it
                lo, hi = row.get(rate + "_low"), row.get(rate + "_high")
                vals.append(f"{100 * lo:5.1f}-{100 * hi:5.1f}%" if lo is not None else
                            f"{'-':>12}")
                continue
            rate = key
            if key in ("landed_rate", "on_deck_rate"):
                vals.append(f"{100 * row[key]:>10.{d}f}" if key in row else f"{'-':>10}")
            elif key == "runs":
                vals.append(f"{row.get(key, 0):>10d}")
            else:
                v = row.get(key)
                n = row.get(key.split(".")[0] + ".n", 0)
                vals.append(f"{_fmt(v, d) if n else '-':>10}")
        print("  ".join(vals))


def _heatmap_arg(text: Optional[str]) -> Optional[Tuple[str, str]]:
    if text is None:
        return None
    parts = [t.strip() for t in text.split(",")]
    if len(parts) != 2 or not all(parts):
        raise CliError(f"--heatmap wants two fields X,Y, got '{text}'")
    return parts[0], parts[1]


def _stop(signum, frame) -> None:
    raise KeyboardInterrupt


def run(args: argparse.Namespace) -> int:
    if args.list_fields is not None:
        return _list_fields(args.list_fields)
    from .. import scale, sweep

    # A batch system's stop (SIGTERM) ends the sweep as Ctrl-C does: the pool is shut down
    # and the journal keeps every finished run for the restart.
    signal.signal(signal.SIGTERM, _stop)
    if not args.out:
        raise CliError("--out FOLDER is required (the table, summary, plots and journal)")
    if args.jobs < 0:
        raise CliError(f"--jobs must be >= 0, got {args.jobs}")
    if args.ray is not None:
        require("ray", "ray")
        backend = scale.Backend.ray(args.ray, args.jobs)
    else:
        backend = scale.Backend("local", args.jobs or scale.default_jobs())
    if not args.no_plots:
        require("matplotlib", "plot")
    if args.format == "parquet":
        require("pyarrow", "sweep")
    try:
        spec = _spec(args)
        heatmap = _heatmap_arg(args.heatmap)
        res = sweep.run_sweep(spec, args.out, backend, progress=not args.quiet,
                              table_format=args.format, heatmap=heatmap,
                              plots=not args.no_plots, fresh=args.fresh,
                              heatmap_metric=args.heatmap_metric)
    except sweep.SweepError as e:
        msg = str(e)
        code = Exit.OUTPUT if "cannot write" in msg or "another sweep" in msg else Exit.USAGE
        raise CliError(msg, code) from None
    except scale.ScaleError as e:
        raise CliError(str(e), Exit.USAGE) from None
    if not args.quiet:
        _print_summary(spec, res.summary)
    t = res.timing()
    where = backend.describe() if backend.kind == "local" else f"Ray, {res.workers} CPUs"
    msg = (f"{len(res.rows)} runs ({res.new_runs} run now, {res.reused_runs} from the journal)")
    if res.new_runs:
        msg += (f" in {res.elapsed_s:.1f} s on {where}: {t['runs_per_s']:.3f} runs/s, "
                f"{t['mean_run_s']:.2f} s per run in its worker, overhead "
                f"{1000 * t['overhead_per_run_s']:.0f} ms per run "
                f"({100 * t['overhead_fraction']:.1f}%)")
        if res.ray_init_s > 0:
            msg += f"; Ray started in {res.ray_init_s:.1f} s"
    print(msg)
    print("wrote " + ", ".join(str(p) for p in res.files))
    sys.stdout.flush()
    return Exit.OK
