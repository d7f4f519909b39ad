"""``deck eval PATH... [--truth CSV...]``: the detector scored over many sequences -- dataset
folders, videos and ROS bags -- one task per sequence, on local processes or on Ray.

Example (the cluster this machine joined with ``ray start``; see docs/scale.md)::

    deck eval /data/flights flight7.mcap --topic /cam/image --truth flight7.csv \\
        --ray auto --json eval.json
"""

from __future__ import annotations

import argparse
import sys
from pathlib import Path

from ._common import CliError, Exit, require
from . import _bagcommon as bc


def register(sub: "argparse._SubParsersAction") -> None:
    p = sub.add_parser(
        "eval",
        help="score the detector over folders of annotated frames, videos and ROS bags "
        "(local processes or Ray)",
        description="Detect the deck in every frame and score it with the authors' rule (the "
        "matching rule and metrics of `deckbench eval`, same JSON keys and CSV columns), one "
        "task per sequence on local processes (--jobs) or on Ray (--ray); the merged metrics "
        "count every frame together (never an average of per-sequence ratios) and are the same "
        "whatever the backend and worker count. A folder is a sequence (its images and "
        "ground_truth.txt) or a folder of sequences, as for deckbench eval. A video or a bag "
        "takes one --truth CSV each, in their order: a key column (index: 0-based frame or "
        "message number; stamp_s: seconds, the video's presentation time or the message's "
        "header stamp; stamp_ns: a bag's header stamp in ns) and has_target, cx, cy, width, "
        "height, angle_deg in the annotation convention (the columns of ground_truth.txt; -1 "
        "everywhere = never annotated). Bags need the 'bags' extra (pip install 'deck[bags]'), "
        "--ray the 'ray' extra.",
    )
    p.add_argument("inputs", nargs="+", metavar="PATH",
                   help="dataset or sequence folders, videos, bags (.bag, .db3, .mcap, rosbag2 "
                   "folders)")
    p.add_argument("--truth", nargs="+", default=[], metavar="CSV",
                   help="truth CSV per video or bag, in the order of the videos and bags")
    bc.add_bag_options(p, positional=False)
    p.add_argument("--json", metavar="FILE", help="metrics as deckbench eval's JSON ('-': stdout)")
    p.add_argument("--csv", metavar="FILE", help="one row per frame ('-': stdout)")
    p.add_argument("--jobs", "-j", type=int, default=0,
                   help="local worker processes, one sequence each (default: the CPUs "
                   "available; 1 = in this process); with --ray local, the CPUs of the Ray "
                   "started. Results identical for any count")
    p.add_argument("--ray", metavar="auto|local|ADDRESS",
                   help="run the sequences as Ray tasks: auto = the running cluster (ray start), "
                   "local = start Ray here, or the head's HOST:PORT / ray://HOST:10001")
    p.add_argument("--min-f1", type=float, help="exit with code 4 when the overall F1 is lower")
    p.set_defaults(func=run)


def run(args: argparse.Namespace) -> int:
    from .. import evaluation, scale
    from ..bagrun import merge_results
    from . import _rows

    if args.jobs < 0:
        raise CliError(f"--jobs must be >= 0 (got {args.jobs})")
    if args.min_f1 is not None and not 0 <= args.min_f1 <= 1:
        raise CliError(f"--min-f1 must be in [0, 1] (got {args.min_f1})")
    if args.json and args.csv and args.json == "-" and args.csv == "-":
        raise CliError("--csv - and --json - cannot both go to standard output")
    try:
        kinds = [evaluation.input_kind(p) for p in args.inputs]
    except FileNotFoundError as e:
        raise CliError(f"{e.strerror or e}", Exit.INPUT) from None
    except ValueError as e:
        raise CliError(str(e), Exit.INPUT) from None
    if "bag" in kinds:
        require("rosbags", "bags")
    bag_only = (args.track or args.camera or args.camera_info or args.no_camera_info
                or args.gravity or args.topic)
    if bag_only and any(k != "bag" for k in kinds):
        raise CliError("--topic, --track, --camera, --camera-info, --no-camera-info and "
                       "--gravity apply to bags only (for folders use deckbench eval --track / "
                       "--camera)")
    if args.ray is not None:
        require("ray", "ray")
        backend = scale.Backend.ray(args.ray, args.jobs)
    else:
        backend = scale.Backend("local", args.jobs or scale.default_jobs())
    try:
        specs, listed = evaluation.plan_inputs(
            args.inputs, args.truth,
            lambda b: bc.run_options(args, bc.pick_topic(b, args.topic)))
    except FileNotFoundError as e:
        raise CliError(f"{e.strerror or e}", Exit.INPUT) from None
    except OSError as e:  # a folder that cannot be listed
        raise CliError(str(e), Exit.INPUT) from None
    except ValueError as e:
        raise CliError(str(e), Exit.INPUT if "--truth" not in str(e) else Exit.USAGE) from None
    for msg in listed:
        print(f"deck eval: warning: {msg}", file=sys.stderr)
    if not specs:
        raise CliError("no sequence to evaluate", Exit.INPUT)
    for s in specs:
        if s.kind == "folder" and not (Path(s.path) / "ground_truth.txt").is_file():
            print(f"deck eval: warning: {s.path}: no ground_truth.txt; its frames are run but "
                  "not scored", file=sys.stderr)
    progress = bc.Progress("sequences", len(specs), args.quiet, unit="sequence")
    try:
        results = scale.map_items(evaluation.evaluate_spec, specs, backend,
                                  progress=lambda done, total: progress(done))
    except scale.TaskError as e:
        s = specs[e.index]
        cause = e.cause
        if isinstance(cause, FileNotFoundError):
            raise CliError(f"{s.path}: {cause.strerror or cause}", Exit.INPUT) from None
        raise CliError(f"{s.path}: {type(cause).__name__}: {cause}", Exit.INPUT) from None
    except scale.ScaleError as e:
        raise CliError(str(e), Exit.USAGE) from None
    finally:
        progress.close()
    counts = bc.report_problems("eval", [p for r in results for p in r.problems])
    overall, per = merge_results(results)
    # The table goes to standard error when a results file goes to standard output.
    out = sys.stderr if "-" in (args.json, args.csv) else sys.stdout
    stdout, sys.stdout = sys.stdout, out
    try:
        _rows.print_eval_table(per, overall)
        if counts:
            print("problems: " + ", ".join(f"{v} {k}" for k, v in sorted(counts.items())))
        workers = backend.jobs if backend.kind == "local" else "ray"
        print(f"{len(specs)} sequences on {backend.describe()}")
    finally:
        sys.stdout = stdout
    if args.json:
        doc = _rows.eval_document(results, overall, per, counts)
        doc["jobs"] = workers
        doc["backend"] = backend.describe()
        bc.write_output(args.json, bc.dumps(doc))
    if args.csv:
        bc.write_output(args.csv, _rows.eval_csv(results))
    if overall.frames == 0:
        print("deck eval: no frame was scored (truth rows match no frame?)", file=sys.stderr)
        return Exit.INPUT
    if args.min_f1 is not None and (overall.f1 is None or not overall.f1 >= args.min_f1):
        f1 = "n/a" if overall.f1 is None else f"{overall.f1:.4f}"
        print(f"deck eval: overall F1 {f1} is below the required {args.min_f1:.4f}", file=sys.stderr)
        return Exit.THRESHOLD
    return Exit.OK
