"""ROS bags and MCAP: real bags of all three formats written with rosbags' own writers from the
shared frames; `deck run BAG` equals `deckbench run FOLDER` frame for frame; problems are
reported; results read back by independent readers; the camera_info and the deck in metres."""

from __future__ import annotations

import csv
import json
import math
import os
import shutil
import subprocess
import sys
from pathlib import Path

import numpy as np
import pytest

import deck
from deck import cli

STAMP0 = 1_700_000_000_000_000_000  # ns
PERIOD = 33_333_333  # 30 Hz
TOPIC = "/cam/image"


def _need(module: str):
    try:
        return __import__(module)
    except ImportError:
        if os.environ.get("CI"):
            pytest.fail(f"the 'bags' extra ({module}) is required in CI (scripts/python_tests.sh installs it)")
        pytest.skip(f"{module} not installed (pip install 'deck[bags]')")


@pytest.fixture(scope="module")
def rb():
    _need("rosbags")
    _need("mcap")
    _need("mcap_ros2")
    from rosbags.typesys import Stores, get_typestore

    return {"ros1": get_typestore(Stores.ROS1_NOETIC), "ros2": get_typestore(Stores.ROS2_HUMBLE)}


@pytest.fixture(scope="module")
def deckbench():
    root = Path(os.environ.get("DECK_REPO_ROOT", Path(__file__).resolve().parents[2]))
    exe = Path(os.environ.get("DECKBENCH", root / "build" / "tools" / "deckbench"))
    if not exe.is_file():
        if os.environ.get("CI"):
            pytest.fail(f"{exe} not built (scripts/test.sh builds it before the Python tests)")
        pytest.skip(f"{exe} not built (cmake --build build)")
    return exe


@pytest.fixture(scope="module")
def frames(dataset_dir):
    """48 real frames (16 from each of three sequences, deck and no deck), in order."""
    out = []
    for seq in ("2017-03-13-06-49-06", "dji_2017-03-14-04-45-03_0-02", "new_target_1"):
        names = deck.natural_sort([p.name for p in (dataset_dir / seq).glob("*.jpg")])
        step = max(1, len(names) // 16)
        out += [dataset_dir / seq / n for n in names[::step][:16]]
    return out


def _header(ts, kind: str, i: int, stamp=None):
    T = ts.types
    st = STAMP0 + i * PERIOD if stamp is None else stamp
    time = T["builtin_interfaces/msg/Time"](sec=st // 10**9, nanosec=st % 10**9)
    if kind == "ros1":
        return T["std_msgs/msg/Header"](seq=i, stamp=time, frame_id="cam_optical")
    return T["std_msgs/msg/Header"](stamp=time, frame_id="cam_optical")


def _image_msg(ts, kind, i, gray: np.ndarray, encoding="mono8", stamp=None):
    T = ts.types
    if encoding == "bgr8":
        data = np.repeat(gray[:, :, None], 3, axis=2)
        step = gray.shape[1] * 3
    elif encoding == "mono16":
        data = gray.astype(np.uint16) * 256
        step = gray.shape[1] * 2
    else:
        data, step = gray, gray.shape[1]
    return T["sensor_msgs/msg/Image"](
        header=_header(ts, kind, i, stamp), height=gray.shape[0], width=gray.shape[1],
        encoding=encoding, is_bigendian=0, step=step,
        data=np.frombuffer(np.ascontiguousarray(data).tobytes(), np.uint8))


def _compressed_msg(ts, kind, i, jpeg: bytes):
    T = ts.types
    return T["sensor_msgs/msg/CompressedImage"](header=_header(ts, kind, i), format="jpeg",
                                                data=np.frombuffer(jpeg, np.uint8))


def write_bag(path: Path, fmt: str, rb, messages):
    """messages: list of (topic, msgtype, t_ns, msg or raw bytes). fmt: bag | db3 | mcap."""
    if fmt == "bag":
        from rosbags.rosbag1 import Writer

        ts = rb["ros1"]
        with Writer(path) as w:
            conns = {}
            for topic, msgtype, t, msg in messages:
                if topic not in conns:
                    conns[topic] = w.add_connection(topic, msgtype, typestore=ts)
                raw = msg if isinstance(msg, bytes) else ts.serialize_ros1(msg, msgtype)
                w.write(conns[topic], t, raw)
        return path
    from rosbags.rosbag2 import StoragePlugin, Writer

    ts = rb["ros2"]
    plugin = StoragePlugin.MCAP if fmt == "mcap" else StoragePlugin.SQLITE3
    with Writer(path, version=9, storage_plugin=plugin) as w:
        conns = {}
        for topic, msgtype, t, msg in messages:
            if topic not in conns:
                conns[topic] = w.add_connection(topic, msgtype, typestore=ts)
            raw = msg if isinstance(msg, bytes) else ts.serialize_cdr(msg, msgtype)
            w.write(conns[topic], t, raw)
    return path


def _frames_bag(tmp: Path, fmt: str, rb, frames):
    kind = "ros1" if fmt == "bag" else "ros2"
    ts = rb[kind]
    msgs = []
    for i, f in enumerate(frames):
        t = STAMP0 + i * PERIOD + 1000  # log time a little after the stamp
        if fmt == "db3":
            msgs.append((TOPIC, "sensor_msgs/msg/CompressedImage", t, _compressed_msg(ts, kind, i, f.read_bytes())))
        else:
            enc = "mono8" if fmt == "bag" else "bgr8"
            msgs.append((TOPIC, "sensor_msgs/msg/Image", t, _image_msg(ts, kind, i, deck.imread(f), enc)))
    return write_bag(tmp / f"flight.{fmt}" if fmt == "bag" else tmp / f"flight_{fmt}", fmt, rb, msgs)


def _deck(*args) -> int:
    return cli.main([str(a) for a in args])


def _rows(path: Path):
    with open(path) as f:
        return list(csv.DictReader(f))


@pytest.fixture(scope="module")
def reference(tmp_path_factory, frames, deckbench):
    """`deckbench run FOLDER` on the same frames (copied in order into one folder)."""
    d = tmp_path_factory.mktemp("folder") / "frames"
    d.mkdir()
    for i, f in enumerate(frames):
        shutil.copyfile(f, d / f"frame{i:04d}.jpg")
    out = d.parent / "ref.csv"
    r = subprocess.run([str(deckbench), "run", str(d), "--csv", str(out), "--quiet"],
                       capture_output=True, text=True, check=False)
    assert r.returncode == 0, r.stderr
    return d, _rows(out)


@pytest.mark.parametrize("fmt", ["bag", "db3", "mcap"])
def test_deck_run_bag_equals_deckbench_run_folder(tmp_path, rb, frames, reference, fmt, capsys):
    bag = _frames_bag(tmp_path, fmt, rb, frames)
    out = tmp_path / "out.csv"
    assert _deck("run", bag, "--topic", TOPIC, "--csv", out, "--quiet") == 0
    got, ref = _rows(out), reference[1]
    assert len(got) == len(ref) == len(frames)
    found = 0
    for i, (g, r) in enumerate(zip(got, ref)):
        assert g["found"] == r["found"], f"{fmt} frame {i}"
        for k in ("cx", "cy", "width", "height", "angle_deg", "confidence"):
            assert g[k] == r[k], f"{fmt} frame {i} {k}: {g[k]} vs {r[k]}"
        assert int(g["stamp_ns"]) == STAMP0 + i * PERIOD
        found += g["found"] == "1"
    assert 10 < found < len(frames)  # decks and empty frames both present
    assert "deck found" in capsys.readouterr().out
    # One schema: deckbench run's header, and the same cells but for the bag's own (file,
    # sequence, time, stamp) and the time taken.
    with open(out) as f, open(reference[0].parent / "ref.csv") as g:
        assert f.readline() == g.readline()
    for g, r in zip(got, ref):
        for k in set(deck.RUN_COLUMNS) - {"file", "sequence", "t_s", "stamp_ns", "ms"}:
            assert g[k] == r[k], k


def test_deck_run_bag_through_a_lens_equals_deckbench_run_folder_with_camera(tmp_path, rb, deckbench):
    """Synthesized frames through the barrel lens, as CompressedImage messages (the JPEG bytes):
    `deck run BAG --camera` and `deckbench run FOLDER --camera` give the same rows, the deck in
    metres included."""
    root = Path(os.environ.get("DECK_REPO_ROOT", Path(__file__).resolve().parents[2]))
    lens = root / "bench" / "cameras" / "plumb_bob_k1_-0.3.yaml"
    folder = tmp_path / "lens"
    subprocess.run([str(deckbench), "synth", "--out", str(folder), "--frames", "16", "--seed", "1613",
                    "--camera", str(lens)], check=True, capture_output=True)
    jpgs = sorted(folder.glob("frame*.jpg"))
    ts = rb["ros2"]
    msgs = [(TOPIC, "sensor_msgs/msg/CompressedImage", STAMP0 + i * PERIOD,
             _compressed_msg(ts, "ros2", i, f.read_bytes())) for i, f in enumerate(jpgs)]
    bag = write_bag(tmp_path / "lens_bag", "mcap", rb, msgs)
    out, ref = tmp_path / "bag.csv", tmp_path / "ref.csv"
    assert _deck("run", bag, "--topic", TOPIC, "--camera", lens, "--csv", out, "--quiet") == 0
    subprocess.run([str(deckbench), "run", str(folder), "--camera", str(lens), "--csv", str(ref),
                    "--quiet"], check=True, capture_output=True)
    got, want = _rows(out), _rows(ref)
    assert list(got[0]) == list(want[0]) == deck.RUN_COLUMNS
    assert len(got) == len(want) == 16
    metres = 0
    for i, (g, r) in enumerate(zip(got, want)):
        for k in set(deck.RUN_COLUMNS) - {"file", "sequence", "t_s", "stamp_ns", "ms"}:
            assert g[k] == r[k], f"frame {i} {k}: {g[k]} vs {r[k]}"
        metres += g["x_m"] != ""
    assert metres >= 8  # the deck in metres on most frames


def test_deck_run_bag_tracks_through_a_lens(tmp_path, rb, deckbench):
    """`deck run BAG --camera FISHEYE --track`: the tracker works through the lens. On each
    detected frame the undistorted ellipse and the deck in metres agree with the per-frame
    detection of `deckbench run FOLDER --camera` (the same frames, the same lens), and differ
    from the frame ellipse (the lens is not ignored)."""
    root = Path(os.environ.get("DECK_REPO_ROOT", Path(__file__).resolve().parents[2]))
    lens = root / "bench" / "cameras" / "fisheye_150deg.yaml"
    folder = tmp_path / "fisheye"
    subprocess.run([str(deckbench), "synth", "--out", str(folder), "--frames", "12", "--seed", "1614",
                    "--camera", str(lens), "--close-range"], check=True, capture_output=True)
    jpgs = sorted(folder.glob("frame*.jpg"))
    ts = rb["ros2"]
    msgs = [(TOPIC, "sensor_msgs/msg/CompressedImage", STAMP0 + i * PERIOD,
             _compressed_msg(ts, "ros2", i, f.read_bytes())) for i, f in enumerate(jpgs)]
    bag = write_bag(tmp_path / "fisheye_bag", "mcap", rb, msgs)
    out, ref = tmp_path / "bag.csv", tmp_path / "ref.csv"
    assert _deck("run", bag, "--topic", TOPIC, "--camera", lens, "--track", "--csv", out, "--quiet") == 0
    subprocess.run([str(deckbench), "run", str(folder), "--camera", str(lens), "--csv", str(ref),
                    "--quiet"], check=True, capture_output=True)
    got, want = _rows(out), _rows(ref)
    assert len(got) == len(want) == 12
    compared = stretched = 0
    for i, (g, r) in enumerate(zip(got, want)):
        if g["track_status"] != "detected" or r["found"] != "1":
            continue
        compared += 1
        for k in ("cx_undist", "cy_undist", "width_undist", "height_undist"):
            assert abs(float(g[k]) - float(r[k])) < 0.1, f"frame {i} {k}: {g[k]} vs {r[k]}"
        assert abs(float(g["z_m"]) - float(r["z_m"])) < 0.01 * float(r["z_m"]), f"frame {i}"
        stretched += abs(float(g["width_undist"]) - float(g["width"])) > 0.01 * float(g["width"])
    assert compared >= 8
    assert stretched >= compared // 2  # the undistorted ring is not the frame's


def test_topics_lists_image_topics_with_counts_and_rates(tmp_path, rb, frames, capsys):
    bag = _frames_bag(tmp_path, "mcap", rb, frames[:12])
    js = tmp_path / "t.json"
    assert _deck("topics", bag, "--json", js) == 0
    printed = capsys.readouterr().out
    assert TOPIC in printed and "sensor_msgs/msg/Image" in printed
    t = json.loads(js.read_text())["topics"]
    assert [x["topic"] for x in t] == [TOPIC]
    assert t[0]["count"] == 12 and abs(t[0]["rate_hz"] - 30.0) < 0.01


def test_bag_problems_are_reported_and_the_run_goes_on(tmp_path, rb, frames, capsys):
    ts = rb["ros2"]
    g = deck.imread(frames[0])
    msgs = []
    t = STAMP0
    for i in range(8):  # regular frames
        msgs.append((TOPIC, "sensor_msgs/msg/Image", STAMP0 + i * PERIOD, _image_msg(ts, "ros2", i, g)))
    gap = STAMP0 + 40 * PERIOD  # 32 frames missing
    msgs.append((TOPIC, "sensor_msgs/msg/Image", gap, _image_msg(ts, "ros2", 8, g, stamp=gap)))
    early = STAMP0 + 20 * PERIOD  # stamp earlier than the previous one
    msgs.append((TOPIC, "sensor_msgs/msg/Image", gap + PERIOD, _image_msg(ts, "ros2", 9, g, stamp=early)))
    msgs.append((TOPIC, "sensor_msgs/msg/Image", gap + 2 * PERIOD, b"\x00\x01\x00\x00garbage"))  # corrupt
    msgs.append((TOPIC, "sensor_msgs/msg/Image", gap + 3 * PERIOD,
                 _image_msg(ts, "ros2", 11, g, "mono16", stamp=gap + 3 * PERIOD)))
    msgs.append((TOPIC, "sensor_msgs/msg/Image", gap + 4 * PERIOD, _image_msg(ts, "ros2", 12, g, stamp=0)))
    msgs.append((TOPIC, "sensor_msgs/msg/Image", gap + 5 * PERIOD,
                 _image_msg(ts, "ros2", 13, g, stamp=gap + 5 * PERIOD)))
    bag = write_bag(tmp_path / "bad", "mcap", rb, msgs)
    out, js = tmp_path / "o.csv", tmp_path / "o.json"
    assert _deck("run", bag, "--topic", TOPIC, "--csv", out, "--json", js, "--quiet") == 0
    err = capsys.readouterr().err
    doc = json.loads(js.read_text())
    kinds = {p["kind"]: p for p in doc["problems"]}
    assert set(kinds) >= {"gap", "out_of_order", "corrupt", "unsupported", "no_stamp"}
    gaps = [p["message"] for p in doc["problems"] if p["kind"] == "gap"]
    assert any("about 32 frames missing" in m for m in gaps), gaps
    assert "16" in kinds["unsupported"]["message"] and "mono16" in kinds["unsupported"]["message"]
    for k in ("gap", "out_of_order", "corrupt", "unsupported", "no_stamp"):
        assert f": {k}: " in err, k
    rows = _rows(out)
    assert len(rows) == len(msgs)  # every message is a row
    # `error` has deckbench's values; the bag's kind leads the message.
    assert rows[10]["error"] == "unreadable" and rows[10]["error_message"].startswith("corrupt")
    assert rows[11]["error"] == "unsupported" and "mono16" in rows[11]["error_message"]
    assert rows[13]["found"] == rows[0]["found"]  # frames after the bad ones are still detected


def test_missing_topic_and_missing_bag_are_clear_errors(tmp_path, rb, frames, capsys):
    bag = _frames_bag(tmp_path, "mcap", rb, frames[:2])
    assert _deck("run", bag, "--topic", "/nope") == cli.Exit.INPUT
    err = capsys.readouterr().err
    assert "/nope" in err and TOPIC in err
    assert _deck("run", tmp_path / "none.bag", "--topic", TOPIC) == cli.Exit.INPUT
    assert "none.bag" in capsys.readouterr().err


def test_results_mcap_read_back_by_independent_readers(tmp_path, rb, frames):
    from mcap.reader import make_reader
    from mcap_ros2.decoder import DecoderFactory

    bag = _frames_bag(tmp_path, "db3", rb, frames[:20])
    out, res = tmp_path / "r.csv", tmp_path / "results"
    assert _deck("run", bag, "--topic", TOPIC, "--csv", out, "--out", res, "--track", "--quiet") == 0
    rows = _rows(out)
    files = list(res.glob("*.mcap"))
    assert len(files) == 1 and (res / "metadata.yaml").is_file()
    got = {}
    with open(files[0], "rb") as f:
        reader = make_reader(f, decoder_factories=[DecoderFactory()])
        for schema, channel, message, ros_msg in reader.iter_decoded_messages():
            got.setdefault(channel.topic, []).append((schema.name, message.log_time, ros_msg))
    assert set(got) >= {TOPIC, "/deck/annotations", "/deck/detections", "/deck/track"}
    assert got["/deck/annotations"][0][0] == "foxglove_msgs/msg/ImageAnnotations"
    assert got["/deck/detections"][0][0] == "vision_msgs/msg/Detection2DArray"
    assert len(got[TOPIC]) == len(got["/deck/track"]) == len(rows) == 20
    for (_, t, img), (_, t2, tr) in zip(got[TOPIC], got["/deck/track"]):
        assert t == t2  # same log time as the image
        assert (tr.header.stamp.sec, tr.header.stamp.nanosec) == (img.header.stamp.sec, img.header.stamp.nanosec)
    n_found = 0
    for row, (_, _, arr), (_, _, ann) in zip(rows, got["/deck/track"], got["/deck/annotations"]):
        if row["found"] == "1":
            n_found += 1
            d = arr.detections[0]
            assert d.results[0].hypothesis.class_id == "deck"
            assert f"{d.bbox.center.position.x:.3f}" == row["cx"]
            assert f"{d.bbox.center.position.y:.3f}" == row["cy"]
            assert f"{d.bbox.size_x:.3f}" == row["width"]
            assert f"{d.bbox.size_y:.3f}" == row["height"]
            assert f"{math.degrees(d.bbox.center.theta):.3f}" == row["angle_deg"]
            assert d.id == "track:" + row["track_status"]
            loops = [p for p in ann.points if p.type == 2]
            assert loops and len(loops[-1].points) == 72
        else:
            assert list(arr.detections) == []
    assert n_found > 5
    # rosbags reads the same folder as a ROS 2 bag.
    from rosbags.highlevel import AnyReader

    with AnyReader([res], default_typestore=deck.bags.results_typestore()) as r:
        counts = {c.topic: c.msgcount for c in r.connections}
    assert counts["/deck/detections"] == 20


def test_camera_info_gives_the_deck_in_metres(tmp_path, rb):
    """Frames synthesized through a plumb_bob lens, with its camera_info in the bag: the
    detector works through the distortion and x_m, y_m, z_m match the exact truth."""
    from deck import synth

    cam = deck.load_camera_model(Path(os.environ.get("DECK_REPO_ROOT", Path(__file__).resolve().parents[2]))
                                 / "bench" / "cameras" / "plumb_bob_k1_-0.3.yaml")
    p = synth.SynthParams(seed=16, frames=24, camera=cam, width=640, height=360,
                          negative_probability=0.0, border_cut_probability=0.0,
                          partial_probability=0.0, min_ring_radius_px=25, max_ring_radius_px=90)
    s = synth.Synthesizer(p)
    ts = rb["ros2"]
    T = ts.types
    msgs, truth = [], []
    for i in range(p.frames):
        f = s.render(i)
        truth.append(f.truth)
        t = STAMP0 + i * PERIOD
        msgs.append((TOPIC, "sensor_msgs/msg/Image", t, _image_msg(ts, "ros2", i, f.image)))
        info = T["sensor_msgs/msg/CameraInfo"](
            header=_header(ts, "ros2", i), height=360, width=640, distortion_model="plumb_bob",
            d=np.array(list(cam.coeffs[:5])), k=np.array([cam.K.fx, 0, cam.K.cx, 0, cam.K.fy, cam.K.cy, 0, 0, 1.0]),
            r=np.eye(3).reshape(9), p=np.zeros(12), binning_x=0, binning_y=0,
            roi=T["sensor_msgs/msg/RegionOfInterest"](x_offset=0, y_offset=0, height=0, width=0, do_rectify=False))
        msgs.append(("/cam/camera_info", "sensor_msgs/msg/CameraInfo", t, info))
    bag = write_bag(tmp_path / "lens", "mcap", rb, msgs)
    out, js, res = tmp_path / "o.csv", tmp_path / "o.json", tmp_path / "res"
    assert _deck("run", bag, "--topic", TOPIC, "--csv", out, "--json", js, "--out", res, "--quiet") == 0
    doc = json.loads(js.read_text())
    assert doc["camera"]["source"] == "camera_info /cam/camera_info"
    assert doc["camera"]["model"] == "plumb_bob"
    errs = []
    for row, t in zip(_rows(out), truth):
        if row["found"] != "1" or not t.annotated:
            continue
        est = np.array([float(row["x_m"]), float(row["y_m"]), float(row["z_m"])])
        true = np.array(t.p_cam_deck_m)
        errs.append(np.linalg.norm(est - true) / np.linalg.norm(true))
    assert len(errs) >= 18
    assert float(np.median(errs)) < 0.01
    # The pose topic is there, in the image's frame.
    from mcap.reader import make_reader
    from mcap_ros2.decoder import DecoderFactory

    with open(next(res.glob("*.mcap")), "rb") as f:
        poses = [m for _, c, _, m in make_reader(f, decoder_factories=[DecoderFactory()]).iter_decoded_messages()
                 if c.topic == "/deck/pose"]
    assert poses and poses[0].header.frame_id == "cam_optical"
    # A calibration for another frame size is refused frame by frame, named.
    small = tmp_path / "small.yaml"
    small.write_text(deck.camera_info_yaml(deck.CameraModel.pinhole(deck.CameraIntrinsics(300, 300, 160, 120, 320, 240))))
    assert _deck("run", bag, "--topic", TOPIC, "--camera", small, "--csv", out, "--quiet") == cli.Exit.OK
    assert all(r["error"] == "unsupported" and r["error_message"].startswith("camera_size: ")
               for r in _rows(out))


def test_deck_eval_bag_scores_like_deckbench_eval(tmp_path, rb, frames, reference, deckbench, dataset_dir):
    folder = reference[0]
    # Truth rows of the chosen frames, keyed by stamp (deck eval) and by name (deckbench eval).
    seq_rows = {}
    for f in frames:
        if f.parent not in seq_rows:
            lines = (f.parent / "ground_truth.txt").read_text().splitlines()[1:]
            seq_rows[f.parent] = {ln.split("\t")[0]: ln.split("\t")[1:] for ln in lines if ln.strip()}
    truth_csv = tmp_path / "truth.csv"
    with open(truth_csv, "w") as tf, open(folder / "ground_truth.txt", "w") as gf:
        tf.write("stamp_ns,has_target,cx,cy,width,height,angle_deg\n")
        gf.write("Filename\tHasTarget\tTargetCenterX\tTargetCenterY\tTargetWidth\tTargetHeight\tTargetAngle\n")
        for i, f in enumerate(frames):
            v = seq_rows[f.parent].get(f.name)
            if v is None:
                continue
            tf.write(f"{STAMP0 + i * PERIOD}," + ",".join(v) + "\n")
            gf.write(f"frame{i:04d}.jpg\t" + "\t".join(v) + "\n")
    bag = _frames_bag(tmp_path, "mcap", rb, frames)
    js, ref = tmp_path / "e.json", tmp_path / "ref.json"
    assert _deck("eval", bag, "--topic", TOPIC, "--truth", truth_csv, "--json", js, "--quiet") == 0
    r = subprocess.run([str(deckbench), "eval", str(folder), "--json", str(ref), "--quiet"],
                       capture_output=True, text=True, check=False)
    assert r.returncode == 0, r.stderr
    mine, theirs = json.loads(js.read_text())["overall"], json.loads(ref.read_text())["overall"]
    for k in ("frames", "tp", "fp", "fn", "tn", "precision", "recall", "f1", "frames_border_cut"):
        assert mine[k] == theirs[k], k
    assert set(theirs) <= set(mine)  # the same keys as deckbench eval
    # ... and the same per-frame CSV columns and outcomes.
    csv_mine, csv_ref = tmp_path / "e.csv", tmp_path / "ref_e.csv"
    assert _deck("eval", bag, "--topic", TOPIC, "--truth", truth_csv, "--csv", csv_mine, "--quiet") == 0
    subprocess.run([str(deckbench), "eval", str(folder), "--csv", str(csv_ref), "--quiet"], check=True,
                   capture_output=True)
    with open(csv_mine) as f, open(csv_ref) as g:
        assert f.readline() == g.readline()
    a, b = _rows(csv_mine), _rows(csv_ref)
    assert [x["outcome"] for x in a] == [x["outcome"] for x in b]
    assert [x["center_error_px"] for x in a] == [x["center_error_px"] for x in b]
