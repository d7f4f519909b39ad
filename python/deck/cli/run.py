"""``deck run BAG --topic T``: the detector (or tracker) over the image topic of a bag."""

from __future__ import annotations

import argparse
import sys

from ._common import CliError, Exit, require
from . import _bagcommon as bc


def register(sub: "argparse._SubParsersAction") -> None:
    p = sub.add_parser(
        "run",
        help="detect (or track) the deck on the image topic of a ROS bag or MCAP file",
        description="Detect the deck on every message of an image topic (sensor_msgs/Image "
        "mono8/bgr8/rgb8/bgra8/rgba8 or sensor_msgs/CompressedImage) of a ROS 1 .bag, ROS 2 .db3 "
        "or .mcap file, with the messages' header stamps as frame times. Outputs use the columns "
        "and keys of `deckbench run`; with a camera (--camera or the bag's camera_info) also the "
        "undistorted ellipse and the deck's position in metres (x_m, y_m, z_m: camera frame, "
        "x right, y down, z forward). Gaps, out-of-order stamps and corrupt messages are reported "
        "and the run goes on. Needs the 'bags' extra: pip install 'deck[bags]'.",
    )
    bc.add_bag_options(p)
    p.add_argument("--csv", metavar="FILE", help="one row per frame ('-': standard output)")
    p.add_argument("--json", metavar="FILE", help="frames, problems and summary ('-': stdout)")
    p.add_argument("--out", metavar="DIR",
                   help="write the results as a ROS 2 bag in MCAP storage (a new folder): the "
                   "image topic, foxglove_msgs/ImageAnnotations, vision_msgs/Detection2DArray "
                   "and geometry_msgs/PoseWithCovarianceStamped (docs/bags.md)")
    p.add_argument("--no-images", action="store_true", help="with --out: do not copy the images")
    p.add_argument("--prefix", default="/deck", help="with --out: topic prefix (default /deck)")
    p.set_defaults(func=run)


def run(args: argparse.Namespace) -> int:
    require("rosbags", "bags")
    from .. import bags
    from ..bagrun import run_bag
    from . import _rows

    try:
        topic = bc.pick_topic(args.bag, args.topic)
        opt = bc.run_options(args, topic)
        total = bc.topic_count(args.bag, topic)
        progress = bc.Progress(topic, total, args.quiet)
        writer = None
        on_frame = None
        if args.out:
            from ..bagrun import resolve_camera

            camera, _ = resolve_camera(args.bag, opt, [])
            msgtype = next(t.msgtype for t in bags.list_topics(args.bag) if t.topic == topic)
            try:
                writer = bags.ResultsWriter(args.out, topic, msgtype, not args.no_images,
                                            args.prefix, camera, args.track)
            except (OSError, FileExistsError) as e:
                raise CliError(f"--out: {e.strerror or e}", Exit.OUTPUT) from None

            def on_frame(fr, rec, det, tracked):
                writer.write(fr, det, rec.pose, tracked)

        try:
            res = run_bag(args.bag, opt, on_frame, progress, keep_messages=writer is not None)
        finally:
            progress.close()
            if writer is not None:
                writer.close()
    except FileNotFoundError as e:
        raise CliError(f"{e.strerror or e}", Exit.INPUT) from None
    except ValueError as e:
        raise CliError(str(e), Exit.INPUT) from None
    counts = bc.report_problems("run", res.problems)
    n = len(res.records)
    found = sum(r.found for r in res.records)
    unusable = sum(1 for r in res.records if r.error and r.width == 0)
    ms = sorted(r.ms for r in res.records if r.width > 0)
    med = ms[len(ms) // 2] if ms else float("nan")
    cam = f", camera: {res.camera_source}" if res.camera is not None else ""
    print(f"{args.bag} {topic}: frames: {n}, deck found: {found}, unusable: {unusable}, "
          f"median {med:.2f} ms{cam}")
    if counts:
        print("problems: " + ", ".join(f"{v} {k}" for k, v in sorted(counts.items())))
    if args.csv:
        bc.write_output(args.csv, _rows.run_csv(res))
    if args.json:
        bc.write_output(args.json, bc.dumps(_rows.run_document(res, counts, args.track)))
    if args.out:
        print(f"results: {args.out} (topics {', '.join(t for t in writer.topics.values() if t)})")
    if n == 0 or n == unusable:
        print(f"deck run: {args.bag}: no usable frame on {topic}", file=sys.stderr)
        return Exit.INPUT
    return Exit.OK
