"""Helpers shared by ``deck run`` and ``deck eval`` on bags: options, progress, problems,
outputs."""

from __future__ import annotations

import argparse
import collections
import json
import sys
from typing import Any, Dict, Iterable, List, Optional

from ._common import CliError, Exit

#: Problems of one kind printed one by one before they are only counted.
MAX_PRINTED = 20


def add_bag_options(p: argparse.ArgumentParser, positional: bool = True) -> None:
    if positional:
        p.add_argument("bag", help="ROS 1 .bag, ROS 2 .db3 / .mcap file or rosbag2 folder")
    p.add_argument("--topic", help="image topic (default: the bag's only image topic)")
    p.add_argument("--track", action="store_true",
                   help="track the deck over the frames in order (header stamps as time)")
    p.add_argument("--camera", metavar="FILE",
                   help="calibration (OpenCV YAML/XML or ROS camera_info YAML): detection "
                   "through its distortion and the deck's position in metres")
    p.add_argument("--camera-info", metavar="TOPIC",
                   help="camera_info topic to use (default: the one beside the image topic)")
    p.add_argument("--no-camera-info", action="store_true",
                   help="ignore the bag's camera_info (pixels only, unless --camera)")
    p.add_argument("--gravity", nargs=3, type=float, metavar=("GX", "GY", "GZ"),
                   help="gravity direction in the camera frame, to settle the pose's "
                   "ambiguity when the cross is not decisive (level deck)")
    p.add_argument("--gap-factor", type=float, default=2.5,
                   help="a pause longer than this many typical frame periods is a gap "
                   "(default %(default)s)")
    p.add_argument("--quiet", action="store_true", help="no progress bar")


def pick_topic(bag: str, topic: Optional[str]) -> str:
    from .. import bags

    if topic:
        return topic
    images = [t for t in bags.list_topics(bag) if t.kind in ("image", "compressed")]
    if len(images) == 1:
        return images[0].topic
    names = ", ".join(t.topic for t in images) or "none"
    raise CliError(f"{bag}: give --topic (image topics: {names})", Exit.USAGE)


def run_options(args: argparse.Namespace, topic: str):
    from ..bagrun import RunOptions

    if args.gap_factor <= 1:
        raise CliError(f"--gap-factor must be > 1 (got {args.gap_factor})", Exit.USAGE)
    return RunOptions(
        topic=topic,
        track=args.track,
        camera_file=args.camera,
        camera_info_topic=args.camera_info,
        use_camera_info=not args.no_camera_info,
        gravity_cam=tuple(args.gravity) if args.gravity else None,
        gap_factor=args.gap_factor,
    )


class Progress:
    """tqdm when installed and standard error is a terminal; else nothing."""

    def __init__(self, label: str, total: int, quiet: bool, unit: str = "frame"):
        self.bar = None
        if quiet or not sys.stderr.isatty():
            return
        try:
            from tqdm import tqdm
        except ImportError:
            return
        self.bar = tqdm(total=total, desc=label, unit=unit, file=sys.stderr, leave=False)
        self.done = 0

    def __call__(self, n: int) -> None:
        if self.bar is not None:
            self.bar.update(n - self.done)
            self.done = n

    def close(self) -> None:
        if self.bar is not None:
            self.bar.close()


def topic_count(bag: str, topic: str) -> int:
    from .. import bags

    for t in bags.list_topics(bag):
        if t.topic == topic:
            return t.count
    return 0


def report_problems(command: str, problems: Iterable[Any]) -> Dict[str, int]:
    """Prints each problem (the first MAX_PRINTED of each kind) on standard error; returns the
    counts by kind."""
    counts: Dict[str, int] = collections.Counter()
    for p in problems:
        counts[p.kind] += 1
        if counts[p.kind] <= MAX_PRINTED:
            print(f"deck {command}: warning: {p}", file=sys.stderr)
    for kind, n in counts.items():
        if n > MAX_PRINTED:
            print(f"deck {command}: warning: ... {n - MAX_PRINTED} more '{kind}' problems",
                  file=sys.stderr)
    return dict(counts)


def write_output(path: str, text: str) -> None:
    if path == "-":
        sys.stdout.write(text)
        return
    try:
        with open(path, "w") as f:
            f.write(text)
    except OSError as e:
        raise CliError(f"{path}: cannot write ({e.strerror})", Exit.OUTPUT) from None


def camera_json(camera: Any, source: str) -> Optional[Dict[str, Any]]:
    if camera is None:
        return None
    k = camera.K
    return {"source": source, "model": camera.model.name.lower(), "fx": k.fx, "fy": k.fy,
            "cx": k.cx, "cy": k.cy, "width": k.width, "height": k.height,
            "coeffs": list(camera.coeffs)}


def dumps(doc: Dict[str, Any]) -> str:
    return json.dumps(doc, indent=1, allow_nan=False) + "\n"
