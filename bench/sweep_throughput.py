#!/usr/bin/env python3
"""Throughput of deck sweep on this machine: 1 worker, 2 local processes, Ray with 2 CPUs.

The same grid (truck.speed_kmh 15 and 30 x --runs seeds, the default scenario) runs three
times into fresh folders; the tables must be equal row for row (measured-time columns apart),
and for each backend the script reports runs per second, the mean run time in the worker (wall
and CPU), the overhead per run (worker time not spent in a run: elapsed x workers / runs - mean
run time, which counts scheduling, transfer, worker start-up and idle workers at the end) and,
for Ray, the worker time per empty task (its scheduling cost alone) and the time ray.init took
(kept out of the throughput).

Ray's overhead per run, the issue's bar (at most 10% of a run's cost), is defined from the
elapsed times of this one invocation, with N the runs of each backend and W = 2 the workers:

    ray_overhead_per_run_s = W x (T_ray - T_2proc) / N      (worker time Ray adds to a run
                                                            over 2 local processes)
    run_cost_s             = T_1 / N                        (one worker, in process: a run's
                                                            cost with no backend at all)
    ray_overhead_fraction  = ray_overhead_per_run_s / run_cost_s      (bar: <= 0.10)

T_ray excludes ray.init (reported apart as the time to start Ray); T_2proc includes starting
the process pool (the local backend's own start-up). The same quantity for the local
processes against one worker, W x T_2proc / N - T_1 / N, is reported as
local_overhead_per_run_s.

Quiet rerun on the quadrotor default (ScenarioParams.for_speed, as deck sweep's default base):

    nice .venv/bin/python bench/sweep_throughput.py --runs 30 --json bench/results/sweep_throughput_xeon-2vcpu_quiet.json

Needs deck installed (scripts/python_tests.sh does it) and ray for the third line.
"""

from __future__ import annotations

import argparse
import json
import math
import os
import platform
import shutil
import sys
import tempfile
import time
from pathlib import Path
from typing import Any, Dict, List

from deck import scale, sim, sweep


def tiny_task_cost(backend: scale.Backend, n: int) -> float:
    """Worker time per task of `n` empty tasks (math.factorial(1)): the backend's scheduling
    and transfer cost alone, without a run or the worker start-up (warmed first)."""
    if backend.kind == "ray":
        with scale.RaySession(backend) as session:
            scale.map_items(math.factorial, [1] * (2 * session.cpus), backend)  # warm workers
            t0 = time.perf_counter()
            scale.map_items(math.factorial, [1] * n, backend)
            return (time.perf_counter() - t0) * session.cpus / n
    t0 = time.perf_counter()
    scale.map_items(math.factorial, [1] * n, backend)
    return (time.perf_counter() - t0) * backend.jobs / n


def bar_figures(results: List[Dict[str, Any]]) -> Dict[str, Any]:
    """The issue's figures from one invocation's backends (1 worker, 2 processes[, Ray]): see
    the module docstring for the definitions."""
    one, procs = results[0], results[1]
    n, w = one["new_runs"], procs["workers"]
    cost = one["elapsed_s"] / n
    out: Dict[str, Any] = {
        "definition": "ray_overhead_per_run_s = W x (T_ray - T_2proc) / N; run_cost_s = T_1 / N; "
                      "ray_overhead_fraction = ray_overhead_per_run_s / run_cost_s (bar <= 0.10); "
                      "T_ray without ray.init",
        "runs": n, "workers": w, "run_cost_s": cost,
        "local_overhead_per_run_s": w * procs["elapsed_s"] / n - cost,
    }
    lines = [f"run cost (1 worker, in process): T_1 / N = {cost:.3f} s; 2 local processes add "
             f"{1000 * out['local_overhead_per_run_s']:.0f} ms of worker time per run"]
    if len(results) > 2:
        ray = results[2]
        over = w * (ray["elapsed_s"] - procs["elapsed_s"]) / n
        out.update(ray_overhead_per_run_s=over, ray_overhead_fraction=over / cost,
                   ray_overhead_bar_met=over / cost <= 0.10, ray_init_s=ray["ray_init_s"],
                   ray_tiny_task_s=ray.get("tiny_task_s"))
        lines.append(f"Ray's overhead per run: W x (T_ray - T_2proc) / N = {w} x "
                     f"({ray['elapsed_s']:.1f} - {procs['elapsed_s']:.1f}) s / {n} = "
                     f"{1000 * over:.0f} ms, {100 * over / cost:.1f}% of a run's cost (bar 10%: "
                     f"{'met' if over / cost <= 0.10 else 'NOT met'}); Ray started in "
                     f"{ray['ray_init_s']:.1f} s")
    out["lines"] = lines
    return out


def main() -> int:
    ap = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    ap.add_argument("--runs", type=int, default=30, help="seeds per cell (2 cells)")
    ap.add_argument("--speeds", default="15,30", help="truck.speed_kmh values")
    ap.add_argument("--json", help="write the figures here")
    ap.add_argument("--no-ray", action="store_true")
    ap.add_argument("--tiny-tasks", type=int, default=400,
                    help="empty tasks timed on Ray (its scheduling cost alone)")
    args = ap.parse_args()

    speeds = [float(v) for v in args.speeds.split(",")]
    spec = sweep.SweepSpec(grid={"truck.speed_kmh": speeds}, seeds=range(1, args.runs + 1))
    backends = [("1 worker (in process)", scale.Backend(jobs=1)),
                ("2 local processes", scale.Backend(jobs=2))]
    if not args.no_ray:
        backends.append(("Ray, 2 CPUs (ray.init here)", scale.Backend.ray("local", 2)))
    load0 = os.getloadavg()
    tmp = Path(tempfile.mkdtemp(prefix="deck_sweep_bench_"))
    results = []
    tables = []
    try:
        for i, (name, backend) in enumerate(backends):
            t0 = time.perf_counter()
            res = sweep.run_sweep(spec, tmp / str(i), backend, progress=False, plots=False,
                                  fresh=True)
            total = time.perf_counter() - t0
            t = res.timing()
            t.update(backend=name, wall_total_s=total)
            results.append(t)
            tables.append([{k: v for k, v in r.items() if k not in sweep.MEASURED_COLUMNS}
                           for r in res.rows])
            if backend.kind == "ray":
                t["tiny_task_s"] = tiny_task_cost(backend, args.tiny_tasks)
            print(f"{name:<30} {t['new_runs']:3d} runs in {t['elapsed_s']:6.1f} s: "
                  f"{t['runs_per_s']:.3f} runs/s, {t['mean_run_s']:.2f} s per run "
                  f"({t['mean_run_cpu_s']:.2f} s CPU), overhead {1000 * t['overhead_per_run_s']:.0f}"
                  f" ms per run ({100 * t['overhead_fraction']:.1f}%)"
                  + (f", ray.init {t['ray_init_s']:.1f} s" if t["ray_init_s"] else "")
                  + (f"; empty task {1000 * t['tiny_task_s']:.2f} ms of a worker"
                     if "tiny_task_s" in t else ""),
                  flush=True)
    finally:
        shutil.rmtree(tmp, ignore_errors=True)
    same = all(tb == tables[0] for tb in tables)
    print("tables identical across backends:", same)
    bars = bar_figures(results)
    for line in bars.pop("lines"):
        print(line)
    load1 = os.getloadavg()
    print(f"load average before {load0[0]:.1f}, after {load1[0]:.1f} (2 cores: above ~2 means "
          "other work shared the machine)")
    if args.json:
        Path(args.json).write_text(json.dumps({
            "machine": platform.node(), "cpus": os.cpu_count(), "python": sys.version.split()[0],
            "load_before": load0, "load_after": load1, "grid": spec.to_json(),
            "vehicle": sim.ScenarioParams.for_speed(speeds[0]).vehicle.name.lower(),
            "tables_identical": same, "backends": results, "bars": bars}, indent=2) + "\n")
    return 0 if same else 1


if __name__ == "__main__":
    sys.exit(main())
