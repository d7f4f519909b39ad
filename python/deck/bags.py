"""Recorded flights as users keep them: ROS 1 ``.bag``, ROS 2 ``.db3`` and ``.mcap`` files.

Reading goes through `rosbags <https://pypi.org/project/rosbags/>`_ (pure Python, no ROS
install), an optional extra: ``pip install 'deck[bags]'``. Functions here import it when
called, so ``import deck`` works without it.

* :func:`list_topics` -- every topic with its type, message count and rate; image topics
  (``sensor_msgs/Image``, ``sensor_msgs/CompressedImage``) and ``sensor_msgs/CameraInfo``
  are marked.
* :func:`iter_frames` -- the frames of one image topic as 8-bit grayscale numpy arrays with
  their header stamps, in recording order. Every problem is reported in the ``problems`` list
  (never silently): corrupt messages (cannot be deserialized), undecodable or unsupported
  images (16-bit and other non-8-bit encodings are refused with a message), missing stamps,
  stamps out of order or repeated, gaps (more than ``gap_factor`` times the typical period),
  and a frame size that changes. A bad frame is yielded with ``image = None`` and its error,
  so a long bag goes on.
* :func:`camera_from_info` / :func:`find_camera_info` -- a :class:`deck.CameraModel` from
  ``sensor_msgs/CameraInfo`` messages (plumb_bob, rational_polynomial, equidistant).
* :class:`ResultsWriter` -- detections, track and pose written back as a ROS 2 bag in MCAP
  storage (``rosbag2`` layout: ``OUT/metadata.yaml`` and ``OUT/OUT_0.mcap``), beside a copy of
  the image topic, with message types that Foxglove draws over the images and ROS 2 tools
  replay (see ``docs/bags.md``):

  - ``<prefix>/annotations``: ``foxglove_msgs/msg/ImageAnnotations`` -- the ring's outline
    (detection red, track blue, predicted track orange), its centre and a label;
  - ``<prefix>/detections`` and ``<prefix>/track``: ``vision_msgs/msg/Detection2DArray``
    (vision_msgs 4, ROS 2 Humble and later) -- the ellipse as its circumscribed rotated box
    (``bbox.center`` = centre, ``theta`` = angle in rad, ``size_x``/``size_y`` = full axes,
    exactly the annotation convention), the confidence as the hypothesis score, and with a
    camera the deck's pose with covariance;
  - ``<prefix>/pose``: ``geometry_msgs/msg/PoseWithCovarianceStamped`` -- the deck in the
    camera's optical frame (the image's ``frame_id``): position in m, orientation turning the
    optical z axis onto the deck normal (towards the camera), with a camera only.

  Every message carries the image's header stamp; its log time is the image's log time.

Pixel conventions: deck's ellipses have pixel centres at integer coordinates (OpenCV);
Foxglove's image annotations put the origin at the top-left *corner* of the top-left pixel,
so annotation points are shifted by +0.5 px. The ``vision_msgs`` boxes keep deck's convention.
"""

from __future__ import annotations

import math
import statistics
from dataclasses import dataclass, field
from pathlib import Path
from typing import Any, Dict, Iterator, List, Optional, Sequence, Tuple

import numpy as np

from ._deck import CameraModel, camera_model_from_camera_info, imdecode, to_gray

__all__ = [
    "IMAGE_TYPES",
    "CAMERA_INFO_TYPE",
    "BagProblem",
    "BagFrame",
    "TopicSummary",
    "open_bag",
    "list_topics",
    "iter_frames",
    "image_to_gray",
    "camera_from_info",
    "find_camera_info",
    "read_camera_info",
    "ResultsWriter",
    "FOXGLOVE_MSGS",
    "VISION_MSGS",
]

IMAGE_TYPES = {
    "sensor_msgs/msg/Image": "image",
    "sensor_msgs/msg/CompressedImage": "compressed",
}
CAMERA_INFO_TYPE = "sensor_msgs/msg/CameraInfo"

_EXTRA = "bags"


def _rosbags():
    from .cli._common import require

    require("rosbags", _EXTRA)
    from rosbags.highlevel import AnyReader  # noqa: F401
    from rosbags.typesys import Stores, get_typestore

    return AnyReader, Stores, get_typestore


# --- problems and frames ----------------------------------------------------------------------


@dataclass
class BagProblem:
    """One problem met while reading a topic.

    ``kind`` is one of ``corrupt`` (the message cannot be deserialized), ``undecodable`` (the
    image bytes do not decode), ``unsupported`` (an encoding deck does not read, e.g. 16-bit),
    ``no_stamp`` (header stamp zero: the log time is used), ``out_of_order`` (stamp earlier
    than the previous frame's), ``duplicate_stamp``, ``gap`` (a pause longer than
    ``gap_factor`` typical periods), ``size_change`` (the frame size differs from the first
    frame's), ``camera_info`` (calibration messages missing, inconsistent or invalid).
    """

    kind: str
    topic: str
    index: int  #: 0-based message index on the topic (-1: not tied to one message)
    stamp_ns: int  #: the message's header stamp (or log time), ns; -1 when unknown
    message: str

    def __str__(self) -> str:
        where = f"{self.topic}" + (f" #{self.index}" if self.index >= 0 else "")
        if self.stamp_ns >= 0:
            where += f" (t={self.stamp_ns / 1e9:.6f} s)"
        return f"{where}: {self.kind}: {self.message}"

    def to_dict(self) -> Dict[str, Any]:
        return {
            "kind": self.kind,
            "topic": self.topic,
            "index": self.index,
            "stamp_ns": self.stamp_ns,
            "message": self.message,
        }


@dataclass
class BagFrame:
    """One message of an image topic."""

    index: int  #: 0-based message index on the topic
    stamp_ns: int  #: header stamp (the log time when the header has none), ns
    log_time_ns: int  #: when the message was recorded, ns
    frame_id: str
    image: Optional[np.ndarray]  #: (H, W) uint8, None when the frame is unusable
    error: str = ""  #: a BagProblem kind when the frame is unusable, else ""
    error_message: str = ""
    msgtype: str = ""
    msg: Any = None  #: the deserialized message (for copying it to a results file)

    @property
    def t_s(self) -> float:
        return self.stamp_ns / 1e9


@dataclass
class TopicSummary:
    """A topic of a bag."""

    topic: str
    msgtype: str
    count: int
    kind: str  #: "image", "compressed", "camera_info" or "" (any other type)
    rate_hz: Optional[float]  #: median message rate from log times (None: fewer than 2)
    duration_s: float

    def to_dict(self) -> Dict[str, Any]:
        return dict(self.__dict__)


# --- opening ------------------------------------------------------------------------------------


def _bag_path(path: Path) -> Path:
    """What rosbags opens: a ROS 1 file, a rosbag2 folder, or a bare .mcap / .db3 file."""
    path = Path(path)
    if not path.exists():
        raise FileNotFoundError(2, f"{path}: no such file or folder", str(path))
    return path


def open_bag(path) -> Any:
    """An opened ``rosbags.highlevel.AnyReader`` (use as a context manager). ROS 2 types
    missing from the bag come from the Humble type store. Raises FileNotFoundError, or
    ValueError naming the file when it is not a bag rosbags can read."""
    AnyReader, Stores, get_typestore = _rosbags()
    p = _bag_path(path)
    reader = AnyReader([p], default_typestore=get_typestore(Stores.ROS2_HUMBLE))
    try:
        reader.open()
    except Exception as e:  # rosbags raises its own errors (ReaderError, ...)
        raise ValueError(f"{p}: not a readable bag ({type(e).__name__}: {e})") from None
    return reader


def _kind(msgtype: str) -> str:
    if msgtype in IMAGE_TYPES:
        return IMAGE_TYPES[msgtype]
    if msgtype == CAMERA_INFO_TYPE:
        return "camera_info"
    return ""


def list_topics(path) -> List[TopicSummary]:
    """Every topic of the bag with its type, message count and median rate (from log times;
    only image and camera_info topics are scanned for the rate)."""
    reader = open_bag(path)
    try:
        out = []
        for topic, info in sorted(reader.topics.items()):
            kind = _kind(info.msgtype)
            rate, duration = None, 0.0
            if kind and info.msgcount > 1:
                times = [t for _, t, _ in reader.messages(connections=info.connections)]
                dts = [b - a for a, b in zip(times, times[1:]) if b > a]
                if dts:
                    rate = 1e9 / statistics.median(dts)
                duration = (times[-1] - times[0]) / 1e9
            out.append(TopicSummary(topic, info.msgtype, info.msgcount, kind, rate, duration))
        return out
    finally:
        reader.close()


# --- images -------------------------------------------------------------------------------------

_CHANNELS_8BIT = {
    "mono8": 1,
    "8uc1": 1,
    "bgr8": 3,
    "rgb8": 3,
    "8uc3": 3,
    "bgra8": 4,
    "rgba8": 4,
    "8uc4": 4,
}


def image_to_gray(msg: Any, msgtype: str, what: str) -> np.ndarray:
    """The 8-bit grayscale pixels of a ``sensor_msgs/Image`` or ``CompressedImage``.

    Raw encodings mono8/8UC1 are taken as they are; bgr8, rgb8, bgra8, rgba8 (and 8UC3/8UC4,
    taken as BGR) are converted with OpenCV's luma weights; 16-bit, float, Bayer and YUV
    encodings are refused. Compressed images are decoded like image files (``deck.imdecode``);
    ``compressedDepth`` is refused. Raises ValueError naming ``what`` and the problem (the
    message starts with ``unsupported:`` or ``undecodable:``).
    """
    if msgtype == "sensor_msgs/msg/CompressedImage":
        fmt = str(getattr(msg, "format", "")).lower()
        if "compresseddepth" in fmt:
            raise ValueError(
                f"unsupported: {what}: compressedDepth images (format '{msg.format}') hold "
                "depth, not an 8-bit camera image"
            )
        try:
            return imdecode(bytes(msg.data), what)
        except ValueError as e:
            text = str(e)
            kind = "unsupported" if "unsupported" in text else "undecodable"
            raise ValueError(f"{kind}: {text}") from None
    enc = str(msg.encoding)
    key = enc.lower()
    h, w, step = int(msg.height), int(msg.width), int(msg.step)
    if key not in _CHANNELS_8BIT:
        if any(s in key for s in ("16", "32", "64")):
            reason = "deck reads 8-bit images only (convert to mono8 or bgr8 first)"
            raise ValueError(f"unsupported: {what}: {h}x{w} image with 16/32-bit encoding '{enc}'; {reason}")
        raise ValueError(
            f"unsupported: {what}: image encoding '{enc}' is not supported (mono8, bgr8, rgb8, "
            "bgra8, rgba8)"
        )
    ch = _CHANNELS_8BIT[key]
    data = np.frombuffer(bytes(msg.data) if not isinstance(msg.data, np.ndarray) else msg.data,
                         dtype=np.uint8)
    if h <= 0 or w <= 0:
        raise ValueError(f"undecodable: {what}: empty image ({w}x{h})")
    if step < w * ch:
        raise ValueError(f"undecodable: {what}: step {step} is smaller than width x channels = {w * ch}")
    if data.size < step * (h - 1) + w * ch:
        raise ValueError(
            f"undecodable: {what}: {data.size} bytes of data for a {w}x{h} {enc} image "
            f"(step {step}) that needs {step * h}"
        )
    if data.size < step * h:
        data = np.concatenate([data, np.zeros(step * h - data.size, np.uint8)])
    rows = data[: step * h].reshape(h, step)
    px = rows[:, : w * ch]
    if ch == 1:
        return np.ascontiguousarray(px)
    img = px.reshape(h, w, ch)
    order = "rgb" if key.startswith("rgb") else "bgr"
    return to_gray(img, order)


def _stamp_ns(msg: Any) -> int:
    hdr = getattr(msg, "header", None)
    st = getattr(hdr, "stamp", None)
    if st is None:
        return 0
    sec = int(getattr(st, "sec", getattr(st, "secs", 0)))
    nsec = int(getattr(st, "nanosec", getattr(st, "nsec", getattr(st, "nsecs", 0))))
    return sec * 1_000_000_000 + nsec


def iter_frames(
    path,
    topic: str,
    problems: Optional[List[BagProblem]] = None,
    gap_factor: float = 2.5,
    keep_messages: bool = False,
) -> Iterator[BagFrame]:
    """The frames of image topic ``topic`` in recording order (see the module docstring for the
    problems reported into ``problems``). ``keep_messages`` keeps the deserialized message on
    each frame (for :class:`ResultsWriter`). Raises ValueError when the topic is missing or not
    an image topic (the message lists the image topics there are)."""
    problems = problems if problems is not None else []
    reader = open_bag(path)
    try:
        info = reader.topics.get(topic)
        if info is None or info.msgtype not in IMAGE_TYPES:
            images = [t for t, i in reader.topics.items() if i.msgtype in IMAGE_TYPES]
            have = ", ".join(sorted(images)) or "none"
            what = "no topic" if info is None else f"topic of type {info.msgtype}, not an image"
            raise ValueError(f"{path}: {topic}: {what} (image topics: {have})")
        msgtype = info.msgtype
        prev_stamp: Optional[int] = None
        dts: List[int] = []
        size: Optional[Tuple[int, int]] = None
        for index, (conn, log_ns, raw) in enumerate(reader.messages(connections=info.connections)):
            what = f"{path}:{topic}#{index}"
            try:
                msg = reader.deserialize(raw, conn.msgtype)
            except Exception as e:
                text = f"cannot deserialize the {conn.msgtype} message ({type(e).__name__}: {e})"
                problems.append(BagProblem("corrupt", topic, index, log_ns, text))
                yield BagFrame(index, log_ns, log_ns, "", None, "corrupt", text, msgtype)
                continue
            stamp = _stamp_ns(msg)
            if stamp <= 0:
                problems.append(
                    BagProblem("no_stamp", topic, index, log_ns, "header stamp is zero; the log time is used")
                )
                stamp = log_ns
            if prev_stamp is not None:
                dt = stamp - prev_stamp
                if dt < 0:
                    problems.append(
                        BagProblem(
                            "out_of_order",
                            topic,
                            index,
                            stamp,
                            f"stamp {stamp / 1e9:.6f} s is {-dt / 1e6:.3f} ms before the previous "
                            f"frame's ({prev_stamp / 1e9:.6f} s)",
                        )
                    )
                elif dt == 0:
                    problems.append(
                        BagProblem("duplicate_stamp", topic, index, stamp, "same stamp as the previous frame")
                    )
                else:
                    if len(dts) >= 5:
                        typical = statistics.median(dts[-50:])
                        if dt > gap_factor * typical:
                            missing = round(dt / typical) - 1
                            problems.append(
                                BagProblem(
                                    "gap",
                                    topic,
                                    index,
                                    stamp,
                                    f"{dt / 1e9:.3f} s since the previous frame (typical period "
                                    f"{typical / 1e6:.1f} ms: about {missing} frames missing)",
                                )
                            )
                    dts.append(dt)
            prev_stamp = stamp if prev_stamp is None else max(prev_stamp, stamp)
            frame_id = str(getattr(getattr(msg, "header", None), "frame_id", ""))
            try:
                img = image_to_gray(msg, msgtype, what)
            except ValueError as e:
                kind, _, text = str(e).partition(": ")
                kind = kind if kind in ("unsupported", "undecodable") else "undecodable"
                problems.append(BagProblem(kind, topic, index, stamp, text))
                yield BagFrame(index, stamp, log_ns, frame_id, None, kind, text, msgtype,
                               msg if keep_messages else None)
                continue
            if size is None:
                size = (img.shape[1], img.shape[0])
            elif (img.shape[1], img.shape[0]) != size:
                problems.append(
                    BagProblem(
                        "size_change",
                        topic,
                        index,
                        stamp,
                        f"frame is {img.shape[1]}x{img.shape[0]}, the first was {size[0]}x{size[1]}",
                    )
                )
            yield BagFrame(index, stamp, log_ns, frame_id, img, "", "", msgtype,
                           msg if keep_messages else None)
    finally:
        reader.close()


# --- camera_info --------------------------------------------------------------------------------


def camera_from_info(msg: Any, what: str = "camera_info") -> CameraModel:
    """A CameraModel from a ``sensor_msgs/CameraInfo`` message (ROS 1 names K, D or ROS 2
    names k, d). Raises ValueError naming ``what`` and the field."""
    K = getattr(msg, "k", None)
    if K is None:
        K = getattr(msg, "K")
    D = getattr(msg, "d", None)
    if D is None:
        D = getattr(msg, "D")
    bx = int(getattr(msg, "binning_x", 0) or 0)
    by = int(getattr(msg, "binning_y", 0) or 0)
    if bx > 1 or by > 1:
        raise ValueError(f"{what}: binning_x/binning_y = {bx}/{by}: binned camera_info is not supported")
    roi = getattr(msg, "roi", None)
    if roi is not None and int(getattr(roi, "width", 0) or 0) not in (0, int(msg.width)):
        raise ValueError(f"{what}: roi is set ({roi.width}x{roi.height}): cropped camera_info is not supported")
    return camera_model_from_camera_info(
        int(msg.width),
        int(msg.height),
        str(msg.distortion_model),
        [float(v) for v in K],
        [float(v) for v in D],
        what,
    )


def find_camera_info(path, image_topic: str) -> Optional[str]:
    """The camera_info topic beside ``image_topic`` (same namespace, e.g. ``/cam/image_raw`` ->
    ``/cam/camera_info``), or the only camera_info topic of the bag; None when there is none."""
    reader = open_bag(path)
    try:
        infos = [t for t, i in reader.topics.items() if i.msgtype == CAMERA_INFO_TYPE]
    finally:
        reader.close()
    ns = image_topic.rsplit("/", 1)[0]
    # /cam/image_raw/compressed -> /cam
    for cand in (ns + "/camera_info", ns.rsplit("/", 1)[0] + "/camera_info"):
        if cand in infos:
            return cand
    return infos[0] if len(infos) == 1 else None


def read_camera_info(path, topic: str, problems: Optional[List[BagProblem]] = None) -> CameraModel:
    """The camera of a camera_info topic: its first valid message; later messages that differ
    are reported (``camera_info`` problems). Raises ValueError when no message is usable."""
    problems = problems if problems is not None else []
    reader = open_bag(path)
    try:
        info = reader.topics.get(topic)
        if info is None or info.msgtype != CAMERA_INFO_TYPE:
            raise ValueError(f"{path}: {topic}: no sensor_msgs/CameraInfo topic of that name")
        cam: Optional[CameraModel] = None
        first_err = ""
        differs = 0
        for index, (conn, log_ns, raw) in enumerate(reader.messages(connections=info.connections)):
            what = f"{path}:{topic}#{index}"
            try:
                msg = reader.deserialize(raw, conn.msgtype)
                c = camera_from_info(msg, what)
            except Exception as e:
                first_err = first_err or str(e)
                problems.append(BagProblem("camera_info", topic, index, log_ns, str(e)))
                continue
            if cam is None:
                cam = c
            elif c.to_dict() != cam.to_dict():
                differs += 1
                if differs == 1:
                    problems.append(
                        BagProblem("camera_info", topic, index, log_ns,
                                   "calibration differs from the first message's (the first is used)")
                    )
        if cam is None:
            raise ValueError(first_err or f"{path}: {topic}: no camera_info message")
        return cam
    finally:
        reader.close()


# --- results ------------------------------------------------------------------------------------

FOXGLOVE_MSGS = {
    "foxglove_msgs/msg/Point2": "float64 x\nfloat64 y\n",
    "foxglove_msgs/msg/Color": "float64 r\nfloat64 g\nfloat64 b\nfloat64 a\n",
    "foxglove_msgs/msg/CircleAnnotation": (
        "builtin_interfaces/Time timestamp\nfoxglove_msgs/Point2 position\nfloat64 diameter\n"
        "float64 thickness\nfoxglove_msgs/Color fill_color\nfoxglove_msgs/Color outline_color\n"
    ),
    "foxglove_msgs/msg/PointsAnnotation": (
        "uint8 UNKNOWN=0\nuint8 POINTS=1\nuint8 LINE_LOOP=2\nuint8 LINE_STRIP=3\nuint8 LINE_LIST=4\n"
        "builtin_interfaces/Time timestamp\nuint8 type\nfoxglove_msgs/Point2[] points\n"
        "foxglove_msgs/Color outline_color\nfoxglove_msgs/Color[] outline_colors\n"
        "foxglove_msgs/Color fill_color\nfloat64 thickness\n"
    ),
    "foxglove_msgs/msg/TextAnnotation": (
        "builtin_interfaces/Time timestamp\nfoxglove_msgs/Point2 position\nstring text\n"
        "float64 font_size\nfoxglove_msgs/Color text_color\nfoxglove_msgs/Color background_color\n"
    ),
    "foxglove_msgs/msg/ImageAnnotations": (
        "foxglove_msgs/CircleAnnotation[] circles\nfoxglove_msgs/PointsAnnotation[] points\n"
        "foxglove_msgs/TextAnnotation[] texts\n"
    ),
}
"""ROS 2 definitions of the Foxglove image-annotation schemas (package ``foxglove_msgs``)."""

VISION_MSGS = {
    "vision_msgs/msg/Point2D": "float64 x\nfloat64 y\n",
    "vision_msgs/msg/Pose2D": "vision_msgs/Point2D position\nfloat64 theta\n",
    "vision_msgs/msg/BoundingBox2D": "vision_msgs/Pose2D center\nfloat64 size_x\nfloat64 size_y\n",
    "vision_msgs/msg/ObjectHypothesis": "string class_id\nfloat64 score\n",
    "vision_msgs/msg/ObjectHypothesisWithPose": (
        "vision_msgs/ObjectHypothesis hypothesis\ngeometry_msgs/PoseWithCovariance pose\n"
    ),
    "vision_msgs/msg/Detection2D": (
        "std_msgs/Header header\nvision_msgs/ObjectHypothesisWithPose[] results\n"
        "vision_msgs/BoundingBox2D bbox\nstring id\n"
    ),
    "vision_msgs/msg/Detection2DArray": "std_msgs/Header header\nvision_msgs/Detection2D[] detections\n",
}
"""ROS 2 definitions of the ``vision_msgs`` 4.x detection messages (ROS 2 Humble and later)."""


def results_typestore():
    """The ROS 2 Humble type store with foxglove_msgs and vision_msgs registered."""
    _, Stores, get_typestore = _rosbags()
    from rosbags.typesys import get_types_from_msg

    ts = get_typestore(Stores.ROS2_HUMBLE)
    types: Dict[str, Any] = {}
    for defs in (FOXGLOVE_MSGS, VISION_MSGS):
        for name, text in defs.items():
            types.update(get_types_from_msg(text, name))
    ts.register(types)
    return ts


def _quat_z_to(n: Sequence[float]) -> Tuple[float, float, float, float]:
    """(x, y, z, w) of the shortest rotation taking +z onto unit vector n."""
    nx, ny, nz = n
    if nz < -0.999999:
        return (1.0, 0.0, 0.0, 0.0)
    w = 1.0 + nz
    q = (-ny, nx, 0.0, w)
    s = math.sqrt(sum(c * c for c in q))
    return tuple(c / s for c in q)  # type: ignore[return-value]


def ellipse_outline(e: Any, n: int = 72, camera: Optional[CameraModel] = None) -> List[Tuple[float, float]]:
    """Points of an ellipse's outline (frame px). With ``camera`` and an undistorted ellipse,
    the exact distorted outline (each point through the lens)."""
    pts = []
    for k in range(n):
        x, y = e.point_at(2 * math.pi * k / n)
        if camera is not None:
            x, y = camera.distort_pixel(x, y)
        pts.append((x, y))
    return pts


class ResultsWriter:
    """Writes a ``deck run`` over a bag as a ROS 2 bag in MCAP storage (see the module
    docstring for the topics and types). Use as a context manager; :meth:`write` once per
    frame, in order."""

    def __init__(
        self,
        out: Path,
        image_topic: str,
        image_msgtype: str,
        copy_images: bool = True,
        prefix: str = "/deck",
        camera: Optional[CameraModel] = None,
        track: bool = False,
    ):
        _rosbags()
        from rosbags.rosbag2 import StoragePlugin, Writer

        self.out = Path(out)
        if self.out.exists():
            raise FileExistsError(17, f"{self.out}: exists (rosbag2 writes a new folder)", str(self.out))
        self.ts = results_typestore()
        self.camera = camera
        self.track = track
        self.copy_images = copy_images
        self._writer = Writer(self.out, version=9, storage_plugin=StoragePlugin.MCAP)
        self._writer.open()
        w = self._writer
        self._img = w.add_connection(image_topic, image_msgtype, typestore=self.ts) if copy_images else None
        self.image_msgtype = image_msgtype
        self._ann = w.add_connection(prefix + "/annotations", "foxglove_msgs/msg/ImageAnnotations", typestore=self.ts)
        self._det = w.add_connection(prefix + "/detections", "vision_msgs/msg/Detection2DArray", typestore=self.ts)
        self._trk = (
            w.add_connection(prefix + "/track", "vision_msgs/msg/Detection2DArray", typestore=self.ts) if track else None
        )
        self._pose = (
            w.add_connection(prefix + "/pose", "geometry_msgs/msg/PoseWithCovarianceStamped", typestore=self.ts)
            if camera is not None
            else None
        )
        T = self.ts.types
        self.T = T
        self.topics = {
            "annotations": prefix + "/annotations",
            "detections": prefix + "/detections",
            "track": prefix + "/track" if track else None,
            "pose": prefix + "/pose" if camera is not None else None,
            "image": image_topic if copy_images else None,
        }

    def __enter__(self) -> "ResultsWriter":
        return self

    def __exit__(self, *exc) -> None:
        self.close()

    def close(self) -> None:
        if self._writer is not None:
            self._writer.close()
            self._writer = None

    # -- message builders --
    def _time(self, stamp_ns: int):
        return self.T["builtin_interfaces/msg/Time"](sec=stamp_ns // 1_000_000_000, nanosec=stamp_ns % 1_000_000_000)

    def _header(self, stamp_ns: int, frame_id: str):
        return self.T["std_msgs/msg/Header"](stamp=self._time(stamp_ns), frame_id=frame_id)

    def _color(self, r, g, b, a=1.0):
        return self.T["foxglove_msgs/msg/Color"](r=r, g=g, b=b, a=a)

    def _pose_cov(self, pose: Any):
        T = self.T
        if pose is None or not pose.valid:
            return T["geometry_msgs/msg/PoseWithCovariance"](
                pose=T["geometry_msgs/msg/Pose"](
                    position=T["geometry_msgs/msg/Point"](x=0.0, y=0.0, z=0.0),
                    orientation=T["geometry_msgs/msg/Quaternion"](x=0.0, y=0.0, z=0.0, w=1.0),
                ),
                covariance=np.full(36, 0.0),
            )
        p, n = pose.p_cam_deck_m, pose.n_cam_deck
        # The deck frame's z axis is its normal out of the painted side (towards the camera);
        # its x/y axes are the shortest rotation of the optical frame's (the cross's direction
        # is not estimated).
        qx, qy, qz, qw = _quat_z_to(n)
        cov = np.zeros((6, 6))
        cov[:3, :3] = np.array(pose.cov_p_m2).reshape(3, 3)
        # Rotation about the deck's own x/y axes from the normal's covariance (small angles);
        # the rotation about the normal (the cross's direction) is not estimated: a large value.
        cn = np.array(pose.cov_n).reshape(3, 3)
        tr = float(np.trace(cn))
        cov[3, 3] = cov[4, 4] = max(tr / 2.0, 1e-12)
        cov[5, 5] = 1e6
        return T["geometry_msgs/msg/PoseWithCovariance"](
            pose=T["geometry_msgs/msg/Pose"](
                position=T["geometry_msgs/msg/Point"](x=float(p[0]), y=float(p[1]), z=float(p[2])),
                orientation=T["geometry_msgs/msg/Quaternion"](x=qx, y=qy, z=qz, w=qw),
            ),
            covariance=cov.reshape(36),
        )

    def _detection(self, stamp_ns, frame_id, ellipse, score, ident, pose=None):
        from ._deck import to_annotation

        T = self.T
        a = to_annotation(ellipse)
        return T["vision_msgs/msg/Detection2D"](
            header=self._header(stamp_ns, frame_id),
            results=[
                T["vision_msgs/msg/ObjectHypothesisWithPose"](
                    hypothesis=T["vision_msgs/msg/ObjectHypothesis"](class_id="deck", score=float(score)),
                    pose=self._pose_cov(pose),
                )
            ],
            bbox=T["vision_msgs/msg/BoundingBox2D"](
                center=T["vision_msgs/msg/Pose2D"](
                    position=T["vision_msgs/msg/Point2D"](x=float(a.cx), y=float(a.cy)),
                    theta=math.radians(a.angle_deg),
                ),
                size_x=float(a.width),
                size_y=float(a.height),
            ),
            id=ident,
        )

    def _outline(self, stamp_ns, pts, color, thickness):
        T = self.T
        return T["foxglove_msgs/msg/PointsAnnotation"](
            timestamp=self._time(stamp_ns),
            type=2,  # LINE_LOOP
            points=[T["foxglove_msgs/msg/Point2"](x=x + 0.5, y=y + 0.5) for x, y in pts],
            outline_color=color,
            outline_colors=[],
            fill_color=self._color(0, 0, 0, 0),
            thickness=float(thickness),
        )

    def write(
        self,
        frame: BagFrame,
        detection: Any = None,
        pose: Any = None,
        tracked: Any = None,
    ) -> None:
        """One frame: its image (when copied), annotations, detections, track and pose.
        ``detection`` is a DeckDetection or None, ``tracked`` a TrackedDeck (with --track)."""
        T, ts, w = self.T, self.ts, self._writer
        t = frame.log_time_ns
        st = frame.stamp_ns
        if self._img is not None and frame.msg is not None:
            w.write(self._img, t, ts.serialize_cdr(_to_ros2(frame.msg, frame.msgtype, T), self.image_msgtype))
        circles, points, texts = [], [], []
        dets = []
        if detection is not None:
            if self.camera is not None and self.camera.has_distortion():
                outline = ellipse_outline(detection.ellipse_undistorted, 72, self.camera)
            else:
                outline = ellipse_outline(detection.ellipse, 72)
            points.append(self._outline(st, outline, self._color(1, 0.1, 0.1), 2))
            cx, cy = detection.ellipse.cx, detection.ellipse.cy
            circles.append(
                T["foxglove_msgs/msg/CircleAnnotation"](
                    timestamp=self._time(st),
                    position=T["foxglove_msgs/msg/Point2"](x=cx + 0.5, y=cy + 0.5),
                    diameter=6.0,
                    thickness=2.0,
                    fill_color=self._color(1, 0.1, 0.1, 1),
                    outline_color=self._color(1, 1, 1, 1),
                )
            )
            label = f"deck {detection.confidence:.2f}"
            if pose is not None and pose.valid:
                x, y, z = pose.p_cam_deck_m
                label += f"  x {x:+.2f} y {y:+.2f} z {z:.2f} m"
            texts.append(
                T["foxglove_msgs/msg/TextAnnotation"](
                    timestamp=self._time(st),
                    position=T["foxglove_msgs/msg/Point2"](x=cx + 8.5, y=cy - 8.5),
                    text=label,
                    font_size=14.0,
                    text_color=self._color(1, 1, 1, 1),
                    background_color=self._color(0, 0, 0, 0.6),
                )
            )
            dets.append(self._detection(st, frame.frame_id, detection.ellipse, detection.confidence, "ring", pose))
        w.write(
            self._det,
            t,
            ts.serialize_cdr(
                T["vision_msgs/msg/Detection2DArray"](header=self._header(st, frame.frame_id), detections=dets),
                "vision_msgs/msg/Detection2DArray",
            ),
        )
        if self._trk is not None:
            tdets = []
            status = tracked.status.name.lower() if tracked is not None else "lost"
            if tracked is not None and status != "lost":
                color = self._color(0.2, 0.5, 1) if status == "detected" else self._color(1, 0.6, 0)
                points.append(self._outline(st, ellipse_outline(tracked.ellipse, 72), color, 1))
                conf = tracked.detection.confidence if tracked.detection.found else 0.0
                tdets.append(self._detection(st, frame.frame_id, tracked.ellipse, conf, "track:" + status))
            w.write(
                self._trk,
                t,
                ts.serialize_cdr(
                    T["vision_msgs/msg/Detection2DArray"](header=self._header(st, frame.frame_id), detections=tdets),
                    "vision_msgs/msg/Detection2DArray",
                ),
            )
        if frame.error:
            texts.append(
                T["foxglove_msgs/msg/TextAnnotation"](
                    timestamp=self._time(st),
                    position=T["foxglove_msgs/msg/Point2"](x=8.0, y=24.0),
                    text=f"{frame.error}: {frame.error_message}"[:200],
                    font_size=14.0,
                    text_color=self._color(1, 0.3, 0.3, 1),
                    background_color=self._color(0, 0, 0, 0.6),
                )
            )
        w.write(
            self._ann,
            t,
            ts.serialize_cdr(
                T["foxglove_msgs/msg/ImageAnnotations"](circles=circles, points=points, texts=texts),
                "foxglove_msgs/msg/ImageAnnotations",
            ),
        )
        if self._pose is not None and pose is not None and pose.valid:
            w.write(
                self._pose,
                t,
                ts.serialize_cdr(
                    T["geometry_msgs/msg/PoseWithCovarianceStamped"](
                        header=self._header(st, frame.frame_id), pose=self._pose_cov(pose)
                    ),
                    "geometry_msgs/msg/PoseWithCovarianceStamped",
                ),
            )


def _to_ros2(msg: Any, msgtype: str, T: Dict[str, Any]) -> Any:
    """A (possibly ROS 1) image message rebuilt as the ROS 2 Humble type (the header's seq
    goes)."""
    hdr = msg.header
    st = hdr.stamp
    sec = int(getattr(st, "sec", getattr(st, "secs", 0)))
    nsec = int(getattr(st, "nanosec", getattr(st, "nsec", 0)))
    header = T["std_msgs/msg/Header"](
        stamp=T["builtin_interfaces/msg/Time"](sec=sec, nanosec=nsec), frame_id=str(hdr.frame_id)
    )
    data = np.frombuffer(bytes(msg.data), np.uint8) if not isinstance(msg.data, np.ndarray) else msg.data
    if msgtype == "sensor_msgs/msg/CompressedImage":
        return T[msgtype](header=header, format=str(msg.format), data=data)
    return T[msgtype](
        header=header,
        height=int(msg.height),
        width=int(msg.width),
        encoding=str(msg.encoding),
        is_bigendian=int(msg.is_bigendian),
        step=int(msg.step),
        data=data,
    )
