"""``deck eval BAG --topic T --truth CSV``: the detector scored on the image topic of a bag."""

from __future__ import annotations

import argparse
import sys
from pathlib import Path

from ._common import CliError, Exit, require
from . import _bagcommon as bc


def register(sub: "argparse._SubParsersAction") -> None:
    p = sub.add_parser(
        "eval",
        help="score the detector on the image topic of a ROS bag or MCAP file against a truth CSV",
        description="Detect the deck on an image topic and score it with the authors' rule (the "
        "matching rule and metrics of `deckbench eval`, same JSON keys). The truth CSV has a key "
        "column (stamp_ns: header stamp in ns, stamp_s: seconds, or index: message index on the "
        "topic) and has_target, cx, cy, width, height, angle_deg in the annotation convention "
        "(the columns of ground_truth.txt; -1 everywhere = never annotated). Several bags take "
        "one --truth each, in order. Needs the 'bags' extra: pip install 'deck[bags]'.",
    )
    bc.add_bag_options(p)
    p.add_argument("more_bags", nargs="*", metavar="BAG", help="further bags (same --topic)")
    p.add_argument("--truth", nargs="+", required=True, metavar="CSV",
                   help="truth CSV per bag, in the order of the bags")
    p.add_argument("--json", metavar="FILE", help="metrics as deckbench eval's JSON ('-': stdout)")
    p.add_argument("--csv", metavar="FILE", help="one row per frame ('-': stdout)")
    p.add_argument("--jobs", type=int, default=1,
                   help="sequences evaluated in parallel processes (results identical)")
    p.add_argument("--min-f1", type=float, help="exit with code 4 when the overall F1 is lower")
    p.set_defaults(func=run)


def _eval_one(spec):
    from ..bagrun import evaluate_bag

    return evaluate_bag(spec)


def run(args: argparse.Namespace) -> int:
    require("rosbags", "bags")
    from ..bagrun import EvalSpec, merge_results
    from . import _rows

    bags_in = [args.bag] + list(args.more_bags)
    if len(args.truth) != len(bags_in):
        raise CliError(f"give one --truth per bag ({len(bags_in)} bags, {len(args.truth)} truth files)")
    if args.jobs < 1:
        raise CliError(f"--jobs must be >= 1 (got {args.jobs})")
    if args.min_f1 is not None and not 0 <= args.min_f1 <= 1:
        raise CliError(f"--min-f1 must be in [0, 1] (got {args.min_f1})")
    specs = []
    try:
        for b, t in zip(bags_in, args.truth):
            if not Path(t).is_file():
                raise CliError(f"{t}: no such truth file", Exit.INPUT)
            topic = bc.pick_topic(b, args.topic)
            specs.append(EvalSpec(b, t, bc.run_options(args, topic)))
        if args.jobs == 1 or len(specs) == 1:
            results = []
            for s in specs:
                progress = bc.Progress(Path(s.bag).name, bc.topic_count(s.bag, s.options.topic), args.quiet)
                try:
                    results.append(_eval_one(s))
                finally:
                    progress.close()
        else:
            from concurrent.futures import ProcessPoolExecutor

            with ProcessPoolExecutor(max_workers=args.jobs) as pool:
                results = list(pool.map(_eval_one, specs))
    except FileNotFoundError as e:
        raise CliError(f"{e.strerror or e}", Exit.INPUT) from None
    except ValueError as e:
        raise CliError(str(e), Exit.INPUT) from None
    counts = bc.report_problems("eval", [p for r in results for p in r.problems])
    overall, per = merge_results(results)
    _rows.print_eval_table(per, overall)
    if counts:
        print("problems: " + ", ".join(f"{v} {k}" for k, v in sorted(counts.items())))
    if args.json:
        bc.write_output(args.json, bc.dumps(_rows.eval_document(results, overall, per, counts)))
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
