"""``deck topics BAG``: the image topics of a ROS 1 / ROS 2 bag or MCAP file."""

from __future__ import annotations

import argparse
import json
import sys

from ._common import CliError, Exit, require


def register(sub: "argparse._SubParsersAction") -> None:
    p = sub.add_parser(
        "topics",
        help="list the image topics of a bag (.bag, .db3, .mcap or a rosbag2 folder)",
        description="List the image topics (sensor_msgs/Image, sensor_msgs/CompressedImage) of a "
        "ROS 1 .bag, a ROS 2 bag (.db3 or .mcap, or its folder) with their message counts, "
        "rates and durations, and the camera_info topics. Needs the 'bags' extra: "
        "pip install 'deck[bags]'.",
    )
    p.add_argument("bag", help="bag file or rosbag2 folder")
    p.add_argument("--all", action="store_true", help="list every topic, not only images")
    p.add_argument("--json", metavar="FILE", help="write the list as JSON ('-': standard output)")
    p.set_defaults(func=run)


def run(args: argparse.Namespace) -> int:
    require("rosbags", "bags")
    from .. import bags

    try:
        topics = bags.list_topics(args.bag)
    except FileNotFoundError as e:
        raise CliError(str(e.strerror or e), Exit.INPUT) from None
    except ValueError as e:
        raise CliError(str(e), Exit.INPUT) from None
    shown = [t for t in topics if args.all or t.kind]
    if args.json:
        text = json.dumps({"bag": args.bag, "topics": [t.to_dict() for t in shown]}, indent=1)
        if args.json == "-":
            print(text)
            return Exit.OK
        try:
            with open(args.json, "w") as f:
                f.write(text + "\n")
        except OSError as e:
            raise CliError(f"{args.json}: cannot write ({e.strerror})", Exit.OUTPUT) from None
    width = max([len(t.topic) for t in shown] + [5])
    print(f"{'topic':<{width}}  {'type':<31} {'messages':>8} {'rate_hz':>8} {'duration_s':>10}")
    for t in shown:
        rate = f"{t.rate_hz:.2f}" if t.rate_hz else "-"
        print(f"{t.topic:<{width}}  {t.msgtype:<31} {t.count:>8} {rate:>8} {t.duration_s:>10.2f}")
    images = [t for t in topics if t.kind in ("image", "compressed")]
    if not images:
        print(f"deck topics: {args.bag}: no image topic", file=sys.stderr)
        return Exit.INPUT
    return Exit.OK
