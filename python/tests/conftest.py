"""Shared fixtures: a drawn deck (exact truth), a blank frame, the real dataset when present."""

from __future__ import annotations

import math
import os

import numpy as np
import pytest

import deck
from deck import synth


def drawn_deck(distance_m: float = 4.0, tilt_rad: float = 0.3, cx_offset_m: float = 0.3,
               background: int = 90, size=(360, 640)):
    """(image, truth Ellipse): the standard deck rendered by deck.synth under a tilted view."""
    h, w = size
    c, s = math.cos(tilt_rad), math.sin(tilt_rad)
    H = synth.homography_from_pose(500.0, 500.0, w / 2.0, h / 2.0, [1.0, 0.0, 0.0], [0.0, c, s],
                                   [cx_offset_m, 0.0, distance_m])
    img = np.full((h, w), background, dtype=np.uint8)
    synth.render_deck(synth.DeckPatternSpec(), H, synth.DeckShading(), img)
    truth = synth.project_circle(H, synth.DeckPatternSpec().ring_outer_radius_m)
    assert truth is not None
    return img, truth


@pytest.fixture(scope="session")
def deck_image():
    return drawn_deck()


@pytest.fixture
def blank_image():
    return np.full((360, 640), 128, dtype=np.uint8)


@pytest.fixture(scope="session")
def dataset_dir():
    try:
        return deck.datasets.default_dataset_dir()
    except deck.datasets.DatasetNotFoundError as e:
        if os.environ.get("CI"):
            pytest.fail(f"real frames not found ({e}); required in CI")
        pytest.skip(f"real frames not found ({e})")


# A small sweep shared by the sweep and Ray tests: mixed outcomes (landed, aborted, missed) at
# about 0.5 s CPU a run (15 fps, no supersampling, no JPEG round trip).
SMALL_GRID = {"truck.speed_kmh": [15.0, 50.0], "uav.command_latency_s": [0.05, 0.5]}
SMALL_FIXED = {"camera.fps": 15.0, "camera.deck_supersample": 1, "camera.jpeg_quality": 0}
SMALL_SEEDS = [1, 2]
SMALL_ARGS = ["--grid", "truck.speed_kmh=15,50", "--grid", "uav.command_latency_s=0.05,0.5",
              "--set", "camera.fps=15", "--set", "camera.deck_supersample=1",
              "--set", "camera.jpeg_quality=0", "--runs", "2", "--seed", "1"]


def small_spec():
    from deck import sweep

    return sweep.SweepSpec(grid=SMALL_GRID, seeds=SMALL_SEEDS, fixed=SMALL_FIXED)


def scored_rows(rows):
    """Table rows without the measured-time columns (the rest is a function of the seed)."""
    from deck import sweep

    return [{k: v for k, v in r.items() if k not in sweep.MEASURED_COLUMNS} for r in rows]


@pytest.fixture(scope="session")
def small_sweep_reference(tmp_path_factory):
    """The small sweep on two local processes: (SweepResult, scored rows)."""
    from deck import scale, sweep

    res = sweep.run_sweep(small_spec(), tmp_path_factory.mktemp("sweep_ref"),
                          scale.Backend(jobs=2), progress=False, plots=False)
    return res, scored_rows(res.rows)


def require_module(name: str):
    """An optional dependency the tests need: skipped with a message when absent, a failure
    in CI (scripts/python_tests.sh installs it)."""
    try:
        return __import__(name)
    except ImportError:
        msg = f"the Python package '{name}' is not installed (scripts/python_tests.sh installs it)"
        if os.environ.get("CI"):
            pytest.fail(msg + "; required in CI")
        pytest.skip(msg)


def deckbench() -> str:
    """The built deckbench (build/tools/deckbench of the repository), skipped when absent,
    a failure in CI."""
    from pathlib import Path

    root = Path(os.environ.get("DECK_REPO_ROOT", Path(__file__).resolve().parents[2]))
    exe = root / "build" / "tools" / "deckbench"
    if not exe.is_file():
        msg = f"{exe} not built (bash scripts/setup.sh build)"
        if os.environ.get("CI"):
            pytest.fail(msg)
        pytest.skip(msg)
    return str(exe)


@pytest.fixture(scope="session")
def deckbench_eval_json(dataset_dir, tmp_path_factory):
    """`deckbench eval --json` of the real frames."""
    import json
    import subprocess

    out = tmp_path_factory.mktemp("deckbench_eval") / "eval.json"
    r = subprocess.run([deckbench(), "eval", str(dataset_dir), "--json", str(out), "--jobs", "2"],
                       capture_output=True, text=True, check=False)
    assert r.returncode == 0, r.stderr
    return json.loads(out.read_text())


def assert_eval_json_equal(ours: dict, theirs: dict):
    """Every metric deckbench writes is equal in ours (latency apart: a measured time)."""
    def check(a: dict, b: dict, where: str):
        for k, v in b.items():
            if k == "latency_ms":
                continue
            assert k in a, f"{where}: no '{k}'"
            if v is None:  # a metric without a denominator has no value (null), in both
                assert a[k] is None, f"{where}.{k}"
            else:
                assert a[k] == pytest.approx(v, rel=1e-12, abs=1e-12), f"{where}.{k}"

    check(ours["overall"], theirs["overall"], "overall")
    assert set(ours["sequences"]) == set(theirs["sequences"])
    for name, m in theirs["sequences"].items():
        check(ours["sequences"][name], m, name)


# --- deck eval over folders, a video and a bag (test_eval_many.py, test_scale_ray.py) ----------

#: Small real sequences, evaluated as they are (77 frames).
EVAL_FOLDERS = ("2017-01-29-18-11-10-01", "dji_2017-02-28-17-42-26", "dji_2017-03-14-04-45-03_0-02")


def write_mjpeg_avi(path, jpegs, width: int, height: int, fps: int = 30) -> None:
    """A minimal MJPEG AVI (RIFF with an idx1 index) holding `jpegs` as they are: a video whose
    frames are the dataset's own JPEG files, with no re-encoding."""
    import struct

    def chunk(fourcc: bytes, data: bytes) -> bytes:
        return fourcc + struct.pack("<I", len(data)) + data + (b"\0" if len(data) % 2 else b"")

    def lst(kind: bytes, data: bytes) -> bytes:
        return chunk(b"LIST", kind + data)

    n, big = len(jpegs), max(len(j) for j in jpegs)
    avih = struct.pack("<10I4I", 1_000_000 // fps, big * fps, 0, 0x10, n, 0, 1, big, width, height,
                       0, 0, 0, 0)
    strh = b"vidsMJPG" + struct.pack("<IHHIIIIIIiI4h", 0, 0, 0, 0, 1, fps, 0, n, big, -1, 0, 0, 0,
                                     width, height)
    strf = struct.pack("<IiiHH4sIiiII", 40, width, height, 1, 24, b"MJPG", width * height * 3, 0, 0,
                       0, 0)
    hdrl = lst(b"hdrl", chunk(b"avih", avih) + lst(b"strl", chunk(b"strh", strh) + chunk(b"strf", strf)))
    frames, index, offset = b"", b"", 4
    for j in jpegs:
        c = chunk(b"00dc", j)
        index += b"00dc" + struct.pack("<III", 0x10, offset, len(j))
        frames += c
        offset += len(c)
    body = b"AVI " + hdrl + lst(b"movi", frames) + chunk(b"idx1", index)
    path.write_bytes(b"RIFF" + struct.pack("<I", len(body)) + body)


def _gt_rows(folder):
    lines = (folder / "ground_truth.txt").read_text().splitlines()
    return lines[0], {ln.split("\t")[0]: ln.split("\t")[1:] for ln in lines[1:] if ln.strip()}


@pytest.fixture(scope="session")
def eval_corpus(dataset_dir, tmp_path_factory):
    """Inputs of `deck eval` made from the shared frames -- three sequence folders as they are,
    a video (MJPEG AVI of 12 frames' JPEG bytes) and, with rosbags installed, a ROS 1 bag (12
    frames) with their truth CSVs -- and `deckbench eval` of the same pixels: the folders, the
    video's frames as decoded by deck.VideoReader (lossless PNGs) and the bag's frames. Returns
    a dict: args (deck eval's arguments), reference (deckbench's JSON), names (deck eval's
    sequence name -> deckbench's)."""
    import json
    import subprocess

    root = tmp_path_factory.mktemp("eval_corpus")
    folders = [dataset_dir / f for f in EVAL_FOLDERS]
    names = {f: f for f in EVAL_FOLDERS}
    inputs, truths, ref_dirs = [str(f) for f in folders], [], [str(f) for f in folders]

    def pick(seq: str, n: int = 12):
        folder = dataset_dir / seq
        head, rows = _gt_rows(folder)
        files = deck.natural_sort([p.name for p in folder.glob("*.jpg")])
        step = max(1, len(files) // n)
        return head, rows, [folder / f for f in files[::step][:n]]

    def truth_files(stem: str, head: str, rows, frames, ref_names):
        csv_path = root / f"{stem}_truth.csv"
        ref = root / f"{stem}_frames"
        ref.mkdir()
        with open(csv_path, "w") as tf, open(ref / "ground_truth.txt", "w") as gf:
            tf.write("index,has_target,cx,cy,width,height,angle_deg\n")
            gf.write(head + "\n")
            for i, (f, rn) in enumerate(zip(frames, ref_names)):
                v = rows.get(f.name)
                if v is not None:
                    tf.write(f"{i}," + ",".join(v) + "\n")
                    gf.write(rn + "\t" + "\t".join(v) + "\n")
        return csv_path, ref

    # The video: the JPEG bytes in an AVI; deckbench sees the frames deck.VideoReader decodes.
    from PIL import Image

    head, rows, frames = pick("2017-03-13-06-49-06")
    avi = root / "clip.avi"
    with Image.open(frames[0]) as im:
        w, h = im.size
    write_mjpeg_avi(avi, [f.read_bytes() for f in frames], w, h)
    csv_path, ref = truth_files("clip", head, rows, frames, [f"v{i:04d}.png" for i in range(len(frames))])
    decoded = list(deck.VideoReader(str(avi)))
    assert len(decoded) == len(frames)
    for i, img in enumerate(decoded):
        Image.fromarray(img).save(ref / f"v{i:04d}.png")
    inputs.append(str(avi))
    truths.append(str(csv_path))
    ref_dirs.append(str(ref))
    names["clip.avi"] = ref.name

    # The bag (mono8 from deck.imread: the pixels deckbench reads from the JPEG copies).
    try:
        from rosbags.rosbag1 import Writer
        from rosbags.typesys import Stores, get_typestore
    except ImportError:
        if os.environ.get("CI"):
            pytest.fail("rosbags is required in CI (scripts/python_tests.sh installs it)")
    else:
        import shutil

        ts = get_typestore(Stores.ROS1_NOETIC)
        T = ts.types
        head, rows, frames = pick("new_target_1")
        bag = root / "flight.bag"
        with Writer(bag) as wr:
            conn = wr.add_connection("/cam/image", "sensor_msgs/msg/Image", typestore=ts)
            for i, f in enumerate(frames):
                img = deck.imread(str(f))
                st = 1_700_000_000_000_000_000 + i * 33_333_333
                stamp = T["builtin_interfaces/msg/Time"](sec=st // 10**9, nanosec=st % 10**9)
                msg = T["sensor_msgs/msg/Image"](
                    header=T["std_msgs/msg/Header"](seq=i, stamp=stamp, frame_id="cam"),
                    height=img.shape[0], width=img.shape[1], encoding="mono8", is_bigendian=0,
                    step=img.shape[1], data=np.frombuffer(img.tobytes(), np.uint8))
                wr.write(conn, st, ts.serialize_ros1(msg, "sensor_msgs/msg/Image"))
        csv_path, ref = truth_files("flight", head, rows, frames, [f.name for f in frames])
        for f in frames:
            shutil.copy(f, ref / f.name)
        inputs.append(str(bag))
        truths.append(str(csv_path))
        ref_dirs.append(str(ref))
        names["flight.bag:/cam/image"] = ref.name

    out = root / "deckbench.json"
    r = subprocess.run([deckbench(), "eval", *ref_dirs, "--json", str(out), "--quiet"],
                       capture_output=True, text=True, check=False)
    assert r.returncode == 0, r.stderr
    return {"args": [*inputs, "--truth", *truths], "reference": json.loads(out.read_text()),
            "names": names, "root": root}


@pytest.fixture(scope="session")
def eval_local_doc(eval_corpus, tmp_path_factory):
    """`deck eval --jobs 2 --json` of the corpus on local processes."""
    import json

    from deck import cli

    out = tmp_path_factory.mktemp("eval_local") / "eval.json"
    assert cli.main(["eval", *eval_corpus["args"], "--jobs", "2", "--json", str(out),
                     "--quiet"]) == 0
    return json.loads(out.read_text())


def scored_eval(doc: dict) -> dict:
    """An eval JSON without what is measured (latencies, frame times) or names the backend."""
    def strip(m):
        return {k: v for k, v in m.items() if k != "latency_ms"}

    out = {k: v for k, v in doc.items() if k not in ("jobs", "backend", "seconds")}
    out["overall"] = strip(doc["overall"])
    out["sequences"] = {n: strip(m) for n, m in doc["sequences"].items()}
    out["frames"] = [{k: v for k, v in f.items() if k != "ms"} for f in doc["frames"]]
    return out


def assert_eval_matches_deckbench(doc: dict, corpus: dict):
    """deck eval's JSON of the corpus has deckbench eval's metrics, sequence by sequence."""
    renamed = dict(doc)
    renamed["sequences"] = {corpus["names"][n]: m for n, m in doc["sequences"].items()}
    assert_eval_json_equal(renamed, corpus["reference"])
