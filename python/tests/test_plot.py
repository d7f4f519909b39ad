"""`deck plot`: matplotlib pictures of deckbench's sim, sweep, eval and run JSON."""

from __future__ import annotations

import json
import os
import shutil
import subprocess
import sys
from pathlib import Path

import pytest

from deck import cli
from deck.cli import plot
from deck.cli._common import Exit

from test_results import deckbench


def png_size(path: Path):
    data = path.read_bytes()
    assert data[:8] == b"\x89PNG\r\n\x1a\n", f"{path} is not a PNG"
    return int.from_bytes(data[16:20], "big"), int.from_bytes(data[20:24], "big")


def sim_doc():
    def run(seed, outcome, t_trig, t_end):
        t = [0.1 * k for k in range(50)]
        return {"seed": seed, "outcome": outcome, "t_trigger_s": t_trig, "t_end_s": t_end,
                "touchdown_error_m": 0.1 if outcome == "landed" else -1.0,
                "touchdown_dx_m": 0.05, "touchdown_dy_m": -0.08, "v_rel_vertical_m_s": 1.7,
                "v_rel_horizontal_m_s": 0.2,
                "samples": {"t_s": t, "uav_w": [[0.2 * x, 0.0, -4 + 0.05 * x] for x in range(50)],
                            "deck_w": [[-8 + 0.4 * x, 0.1, -1.5] for x in range(50)]},
                "phases": [{"t_s": 0.0, "state": "HOVER"}, {"t_s": t_trig, "state": "SERVO"},
                           {"t_s": t_end - 0.5, "state": "TOUCHDOWN"}]}
    runs = [run(1, "landed", 1.5, 4.5), run(2, "aborted", 1.6, 4.0)]
    return {"runs": 2, "landed_rate": 0.5, "per_run": runs, "config": {"speed_kmh": 15},
            "traces": {"truck": {"length_m": 3.0, "width_m": 1.5, "height_m": 1.5,
                                 "deck_from_front_m": 2.2}, "runs": runs}}


def summary(speed, landed):
    q = {"n": 10, "median": 0.1, "p95": 0.2, "mean": 0.1, "max": 0.3}
    return {"speed_kmh": speed, "runs": 10, "landed_rate": landed, "touchdown_error_m": q,
            "time_to_land_s": q, "v_rel_vertical_m_s": q, "v_rel_horizontal_m_s": q}


@pytest.mark.parametrize("kind,doc", [
    ("sim", sim_doc()),
    ("sweep", {"sweep": [summary(5, 1.0), summary(15, 0.9), summary(30, 0.5)]}),
    ("features", {"features": {"points": summary(15, 1.0), "moments": summary(15, 0.7)}}),
    ("eval", {"command": "eval", "overall": {}, "sequences": {},
              "frames": [{"sequence": "a" if k % 2 else "b", "ms": 0.5 + 0.01 * k}
                         for k in range(100)]}),
])
def test_each_kind_of_json_gives_a_picture(tmp_path, kind, doc):
    src = tmp_path / f"{kind}.json"
    src.write_text(json.dumps(doc))
    assert plot.kind_of(doc) == kind
    out = tmp_path / f"{kind}.png"
    assert cli.main(["plot", str(src), "-o", str(out)]) == Exit.OK
    w, h = png_size(out)
    assert w > 600 and h > 400


def test_bad_input_is_a_clear_error(tmp_path, capsys):
    assert cli.main(["plot", str(tmp_path / "absent.json")]) == Exit.INPUT
    assert "absent.json: no such file" in capsys.readouterr().err
    (tmp_path / "x.json").write_text('{"hello": 1}')
    assert cli.main(["plot", str(tmp_path / "x.json")]) == Exit.INPUT
    assert "not a deckbench" in capsys.readouterr().err


def test_deckbench_sim_plot_draws_with_matplotlib_when_the_package_is_installed(tmp_path):
    exe = deckbench()
    bindir = Path(sys.executable).parent
    assert shutil.which("deck", path=str(bindir)), "the deck console script is not installed"
    env = dict(os.environ, PATH=f"{bindir}{os.pathsep}{os.environ.get('PATH', '')}")
    out, js = tmp_path / "sim.png", tmp_path / "sim.json"
    r = subprocess.run([str(exe), "sim", "--runs", "2", "--seed", "1", "--plot", str(out),
                        "--json", str(js)], env=env, capture_output=True, text=True, check=True)
    assert "(matplotlib, deck plot)" in r.stdout, r.stdout + r.stderr
    assert png_size(out)[0] > 600
    doc = json.loads(js.read_text())
    assert len(doc["traces"]["runs"]) == 2 and doc["traces"]["runs"][0]["phases"]
    # The same sim's plot without Python: OpenCV's quick PNG.
    r = subprocess.run([str(exe), "sim", "--runs", "2", "--seed", "1", "--plot", str(out),
                        "--plot-opencv"], capture_output=True, text=True, check=True)
    assert "(OpenCV)" in r.stdout
    # And deck plot on deckbench eval's JSON: the latency histogram.
    ev = tmp_path / "e.json"
    subprocess.run([str(exe), "synth", "--out", str(tmp_path / "s"), "--frames", "6", "--seed", "2"],
                   check=True, capture_output=True)
    subprocess.run([str(exe), "eval", str(tmp_path / "s"), "--quiet", "--json", str(ev)],
                   check=True, capture_output=True)
    assert cli.main(["plot", str(ev), "-o", str(tmp_path / "lat.png")]) == Exit.OK
