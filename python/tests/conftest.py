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
