"""deck.sweep / `deck sweep` / deck.scale on local processes: fields by path, errors naming the
field, tables identical for any worker count, resumption after a kill, plots, Ray optional."""

from __future__ import annotations

import json
import math
import os
import signal
import subprocess
import sys
import time
from pathlib import Path

import pytest

from conftest import (SMALL_ARGS, SMALL_FIXED, SMALL_GRID, SMALL_SEEDS, assert_eval_json_equal,
                      deckbench, scored_rows, small_spec)
import deck
from deck import cli, datasets, scale, sim, sweep
from deck.cli._common import Exit


# --- fields by dotted path --------------------------------------------------------------------


def test_field_paths_reach_every_nested_leaf():
    paths = dict(sweep.field_paths())
    assert paths["truck.speed_kmh"] == pytest.approx(15.0)
    assert "pipeline.tracker.detector.min_confidence" in paths
    assert "uav.limits.max_horizontal_m_s" in paths
    assert isinstance(paths["pipeline.gimbal_mode"], sim.GimbalMode)
    assert not any(sweep._is_struct(v) for v in paths.values())
    p = sim.ScenarioParams.default()
    assert sweep.set_field(p, "pipeline.gimbal_mode", "track_always") == \
        sim.GimbalMode.TRACK_ALWAYS
    assert p.pipeline.gimbal_mode == sim.GimbalMode.TRACK_ALWAYS
    assert sweep.set_field(p, "camera.jpeg_quality", "70") == 70
    assert sweep.set_field(p, "pipeline.use_tracker", "false") is False
    assert sweep.get_field(p, "uav.limits.max_vertical_m_s") == p.uav.limits.max_vertical_m_s


class _FakeResult:
    """A bound-struct look-alike with an Eigen vector field (bound as a numpy array)."""

    _fields = ("t_s", "wind_w_m_s", "outcome", "events")

    def __init__(self):
        import numpy as np

        self.t_s, self.wind_w_m_s = 1.5, np.array([1.0, -2.0, 0.5])
        self.outcome = sim.Outcome.MISSED
        self.events = [sim.Quantiles(n=2, median=0.5)]  # a list of structs, any length

    def to_dict(self):
        return {k: getattr(self, k) for k in self._fields}


def test_results_flatten_vectors_and_enums_to_plain_columns():
    flat = sweep._result_plain(_FakeResult())
    events = flat.pop("events")
    assert flat == {"t_s": 1.5, "wind_w_m_s.0": 1.0, "wind_w_m_s.1": -2.0, "wind_w_m_s.2": 0.5,
                    "outcome": "MISSED"}
    assert json.loads(events)[0]["n"] == 2 and json.loads(events)[0]["median"] == 0.5
    assert all(type(v) in (float, str) for v in flat.values())
    json.dumps(flat)


def test_unknown_field_is_named_with_the_fields_that_exist():
    with pytest.raises(sweep.SweepError) as e:
        sweep.SweepSpec(grid={"truck.sped_kmh": [10]})
    msg = str(e.value)
    assert "unknown field 'truck.sped_kmh'" in msg and "TruckParams" in msg
    assert "did you mean speed_kmh" in msg
    with pytest.raises(sweep.SweepError, match="'truck.speed_kmh' is a float value"):
        sweep.SweepSpec(grid={"truck.speed_kmh.x": [1]})
    with pytest.raises(sweep.SweepError, match="ScenarioParams has no field 'wheels'"):
        sweep.SweepSpec(grid={"wheels": [1]})
    with pytest.raises(sweep.SweepError, match="it is a DeckTrackerParams; set one of its fields"):
        sweep.SweepSpec(grid={"pipeline.tracker": [1]})


def test_bad_values_name_the_field_and_the_problem():
    fps = sweep.get_field(sim.ScenarioParams.default(), "camera.fps")
    with pytest.raises(sweep.SweepError, match="camera.fps: bad value 'fast': "):
        sweep.parse_values("camera.fps", "15,fast", fps)
    with pytest.raises(sweep.SweepError, match="camera.jpeg_quality: bad value 2.5: not an int"):
        sweep.SweepSpec(grid={"camera.jpeg_quality": [2.5]})
    with pytest.raises(sweep.SweepError, match="bad value 'maybe': not a boolean"):
        sweep.SweepSpec(grid={"pipeline.use_tracker": ["maybe"]})
    with pytest.raises(sweep.SweepError, match="not one of TRACK_ALWAYS, FIXED_IN_SERVO"):
        sweep.SweepSpec(grid={"pipeline.gimbal_mode": ["sideways"]})
    with pytest.raises(sweep.SweepError, match="list fields cannot be set"):
        sweep.SweepSpec(grid={"gimbal.t_body_cam_m": [0.1]})
    with pytest.raises(sweep.SweepError, match="the range step must be > 0"):
        sweep.parse_values("camera.fps", "5:50:0", fps)
    with pytest.raises(sweep.SweepError, match="a value repeats"):
        sweep.SweepSpec(grid={"camera.fps": [15, 15.0]})
    with pytest.raises(sweep.SweepError, match="both swept and fixed"):
        sweep.SweepSpec(grid={"camera.fps": [15]}, fixed={"camera.fps": 30})


def test_ranges_are_inclusive_and_decimal():
    assert sweep.parse_values("uav.command_latency_s", "0:0.3:0.1", 0.05) == [0.0, 0.1, 0.2, 0.3]
    assert sweep.parse_values("truck.speed_kmh", "5:50:5", 15.0) == [5.0 * k for k in range(1, 11)]
    assert sweep.parse_values("camera.jpeg_quality", "50:90:20", 85) == [50, 70, 90]
    assert sweep.parse_values("pipeline.use_tracker", "true,false", True) == [True, False]


def test_invalid_cell_is_refused_before_anything_runs(tmp_path):
    out = tmp_path / "never"
    spec = sweep.SweepSpec(grid={"truck.speed_kmh": [15, 150]}, seeds=[1])
    with pytest.raises(sweep.SweepError) as e:
        sweep.run_sweep(spec, out, progress=False)
    assert "truck.speed_kmh=150.0" in str(e.value) and "speed_kmh" in str(e.value)
    assert not out.exists()


def test_base_for_speed_takes_the_cells_speed():
    spec = sweep.SweepSpec(grid={"truck.speed_kmh": [5, 15]}, seeds=[1],
                           fixed={"uav.command_latency_s": 0.1})
    slow, fast = (spec.params_for(c) for c in spec.cells())
    ref = sim.ScenarioParams.for_speed(5.0)
    ref.uav.command_latency_s = 0.1
    assert slow == ref
    assert fast.pipeline.mission.laser_trigger and not slow.pipeline.mission.laser_trigger


def test_base_legacy_is_for_speed_without_the_new_effects():
    spec = sweep.SweepSpec(grid={"truck.speed_kmh": [30]}, seeds=[1], base="legacy")
    (p,) = (spec.params_for(c) for c in spec.cells())
    ref = sim.ScenarioParams.for_speed(30.0)
    assert p != ref
    ref.disable_new_effects()
    assert p == ref
    with pytest.raises(sweep.SweepError, match="unknown base 'old'.*legacy"):
        sweep.SweepSpec(grid={"truck.speed_kmh": [30]}, seeds=[1], base="old")


def test_unknown_heatmap_metric_is_refused_before_anything_runs(tmp_path):
    out = tmp_path / "never"
    spec = sweep.SweepSpec(grid={"truck.speed_kmh": [15, 30], "camera.fps": [15]}, seeds=[1])
    with pytest.raises(sweep.SweepError, match="unknown heatmap metric 'landed'.*on_deck_rate"):
        sweep.run_sweep(spec, out, progress=False, heatmap_metric="landed")
    assert not out.exists()


# --- running --------------------------------------------------------------------------------


def test_table_identical_for_one_and_two_workers(small_sweep_reference, tmp_path):
    ref, ref_rows = small_sweep_reference
    cells = len(SMALL_GRID["truck.speed_kmh"]) * len(SMALL_GRID["uav.command_latency_s"])
    assert len(ref.rows) == cells * len(SMALL_SEEDS) and ref.new_runs == len(ref.rows)
    assert [(r["truck.speed_kmh"], r["uav.command_latency_s"], r["seed"]) for r in ref.rows] == [
        (v, lat, s) for v in SMALL_GRID["truck.speed_kmh"]
        for lat in SMALL_GRID["uav.command_latency_s"] for s in SMALL_SEEDS]
    assert len({r["outcome"] for r in ref.rows}) >= 2, "the small grid should not all land"
    one = sweep.run_sweep(small_spec(), tmp_path, scale.Backend(jobs=1), progress=False,
                          plots=False)
    assert scored_rows(one.rows) == ref_rows
    # The file holds the same rows (Parquet keeps the types).
    assert scored_rows(sweep.read_table(one.table)) == ref_rows
    # The same runs as deck.sim directly.
    p = small_spec().params_for({"truck.speed_kmh": 50.0, "uav.command_latency_s": 0.5})
    direct = sim.run_truck_pass(p, 2)
    row = one.rows[-1]
    assert row["outcome"] == direct.outcome.name and row["detail"] == direct.detail
    assert row["touchdown_error_m"] == direct.touchdown_error_m
    assert row["t_end_s"] == direct.t_end_s


def test_controller_ours_equals_deckbench_sim_controller_ours(tmp_path):
    """`--grid controller=ours,paper` flies both pipelines; the ours run is deckbench sim
    --controller ours's run for the same seed (both start from ScenarioParams.for_speed)."""
    seed = 3
    out = tmp_path / "sweep"
    assert cli.main(["sweep", "--grid", "controller=ours,paper", "--runs", "1", "--seed",
                     str(seed), "--jobs", "1", "--out", str(out), "--no-plots",
                     "--quiet"]) == Exit.OK
    rows = {r["controller"]: r for r in sweep.read_table(out)}
    assert set(rows) == {"OURS", "PAPER"}
    assert rows["OURS"]["pipeline"] == "ours" and rows["PAPER"]["pipeline"] != "ours"
    bench_json = tmp_path / "sim.json"
    r = subprocess.run([deckbench(), "sim", "--controller", "ours", "--speed-kmh", "15",
                        "--runs", "1", "--seed", str(seed), "--json", str(bench_json)],
                       capture_output=True, text=True, check=False)
    assert r.returncode == 0, r.stderr
    theirs = json.loads(bench_json.read_text())["per_run"][0]
    ours = rows["OURS"]
    assert theirs["seed"] == ours["seed"] == seed
    assert ours["outcome"].lower() == theirs["outcome"] and ours["detail"] == theirs["detail"]
    for k in ("t_end_s", "frames", "frames_dropped", "frames_skipped", "touchdown_dx_m",
              "touchdown_dy_m", "touchdown_error_m", "v_rel_vertical_m_s", "t_trigger_s"):
        assert ours[k] == pytest.approx(theirs[k], rel=1e-12, abs=1e-12), k
    # The Python parameters fly the same run directly too.
    p = sim.ScenarioParams.for_speed(15.0)
    p.controller = sim.Controller.OURS
    assert sim.run_truck_pass(p, seed).touchdown_error_m == ours["touchdown_error_m"]


def test_summary_per_cell(small_sweep_reference):
    ref, _ = small_sweep_reference
    assert len(ref.summary) == 4
    for cell in ref.summary:
        rows = [r for r in ref.rows if r["truck.speed_kmh"] == cell["truck.speed_kmh"] and
                r["uav.command_latency_s"] == cell["uav.command_latency_s"]]
        landed = sum(r["outcome"] == "LANDED" for r in rows)
        assert cell["runs"] == len(rows) and cell["landed"] == landed
        assert cell["landed_rate"] == pytest.approx(landed / len(rows))
        assert cell["landed_rate_low"] <= cell["landed_rate"] <= cell["landed_rate_high"]
        assert sum(cell["by_detail"].values()) == len(rows)
        on_deck = [r for r in rows if r["outcome"] in ("LANDED", "HARD")]
        assert cell["hard"] == len(on_deck) - landed
        assert cell["on_deck_rate"] == pytest.approx(len(on_deck) / len(rows))
        assert cell["on_deck_rate_low"] <= cell["on_deck_rate"] <= cell["on_deck_rate_high"]
        times = sorted(r["time_to_land_s"] for r in on_deck)  # deck contacts, as deckbench sim
        assert cell["time_to_land_s.n"] == len(times)
        if times:
            assert cell["time_to_land_s.max"] == pytest.approx(times[-1])
    saved = json.loads((ref.folder / "summary.json").read_text())
    assert [c["landed"] for c in saved] == [c["landed"] for c in ref.summary]
    m = json.loads((ref.folder / "sweep.json").read_text())
    assert m["status"] == "done" and m["runs"] == 8 and m["fixed"] == SMALL_FIXED
    assert m["timing"]["new_runs"] == 8 and m["timing"]["runs_per_s"] > 0


def test_rerun_reuses_the_journal_and_writes_csv(small_sweep_reference, tmp_path):
    import shutil

    ref, ref_rows = small_sweep_reference
    folder = tmp_path / "again"
    shutil.copytree(ref.folder, folder)
    again = sweep.run_sweep(small_spec(), folder, scale.Backend(jobs=2), progress=False,
                            plots=True, table_format="csv",
                            heatmap=("uav.command_latency_s", "truck.speed_kmh"))
    assert again.new_runs == 0 and again.reused_runs == 8
    assert again.rows == ref.rows  # measured times too: the same journal entries
    assert again.table.name == "runs.csv"
    assert sweep.read_table(again.table) == sweep.read_table(ref.table)  # exact floats in CSV
    for name in ("heatmap.png", "outcomes.png"):
        data = (folder / name).read_bytes()
        assert data[:8] == b"\x89PNG\r\n\x1a\n" and len(data) > 10000, name
    # A new value runs only its own cells.
    wider = sweep.SweepSpec(grid={**SMALL_GRID, "truck.speed_kmh": [15.0, 50.0, 15.5]},
                            seeds=SMALL_SEEDS, fixed=SMALL_FIXED)
    n = [0]
    res = sweep.run_sweep(wider, folder, scale.Backend(jobs=1), progress=False, plots=False,
                          on_run=lambda done, total: n.__setitem__(0, n[0] + 1))
    assert res.new_runs == 4 and res.reused_runs == 8 and n[0] == 4 and len(res.rows) == 12


def _journal_lines(path: Path) -> int:
    try:
        return path.read_bytes().count(b"\n")
    except FileNotFoundError:
        return 0


def _children(pid: int) -> list:
    try:
        return [int(c) for c in Path(f"/proc/{pid}/task/{pid}/children").read_text().split()]
    except OSError:
        return []


def _alive(pid: int) -> bool:
    try:
        stat = Path(f"/proc/{pid}/stat").read_text()
    except OSError:
        return False
    return stat.rsplit(")", 1)[1].split()[0] != "Z"


def _start_and_wait(cmd, journal: Path, lines: int):
    proc = subprocess.Popen(cmd, stdout=subprocess.DEVNULL, stderr=subprocess.PIPE,
                            start_new_session=True)
    deadline = time.monotonic() + 300
    while _journal_lines(journal) < lines and proc.poll() is None and time.monotonic() < deadline:
        time.sleep(0.05)
    return proc


def test_killed_sweep_restarts_with_no_duplicate_or_missing_rows(small_sweep_reference, tmp_path):
    _, ref_rows = small_sweep_reference
    out = tmp_path / "killed"
    exe = str(Path(sys.executable).parent / "deck")
    cmd = [exe, "sweep", *SMALL_ARGS, "--out", str(out), "--no-plots", "--quiet"]
    journal = out / "runs.jsonl"
    # 1. A batch system's stop (SIGTERM to the sweep only): it exits as on Ctrl-C, and its
    #    worker processes go with it.
    proc = _start_and_wait(cmd + ["--jobs", "2"], journal, 1)
    workers = _children(proc.pid)
    proc.send_signal(signal.SIGTERM)
    try:
        assert proc.wait(timeout=120) == 130
    finally:
        if proc.poll() is None:
            os.killpg(proc.pid, signal.SIGKILL)
        proc.stderr.close()
    deadline = time.monotonic() + 30
    while any(_alive(w) for w in workers) and time.monotonic() < deadline:
        time.sleep(0.1)
    assert workers and not any(_alive(w) for w in workers), "workers left behind"
    after_stop = _journal_lines(journal)
    # 2. Restarted, then killed outright (SIGKILL to the whole group) after one more run.
    proc = _start_and_wait(cmd + ["--jobs", "1"], journal, after_stop + 1)
    os.killpg(proc.pid, signal.SIGKILL)
    proc.wait()
    proc.stderr.close()
    done_before = _journal_lines(journal)
    assert 2 <= done_before < 8, "the sweep should have been killed half-way"
    # A kill while a line was being written leaves it cut: the restart must drop it.
    with open(journal, "ab") as f:
        f.write(b'{"scenario": "cut')
    # 3. Restarted to the end.
    r = subprocess.run(cmd + ["--jobs", "2"], capture_output=True, text=True, check=False)
    assert r.returncode == 0, r.stderr
    assert f"{8 - done_before} run now, {done_before} from the journal" in r.stdout
    rows = sweep.read_table(out)
    assert scored_rows(rows) == ref_rows
    keys = [(r["truck.speed_kmh"], r["uav.command_latency_s"], r["seed"]) for r in rows]
    assert len(keys) == len(set(keys)) == 8
    assert _journal_lines(journal) == 8
    assert all(json.loads(line) for line in journal.read_text().splitlines())


# --- the command line --------------------------------------------------------------------------


def test_cli_errors_name_the_field(tmp_path, capsys):
    assert cli.main(["sweep", "--grid", "truck.speed=5,10", "--out", str(tmp_path)]) == Exit.USAGE
    err = capsys.readouterr().err
    assert "deck sweep: unknown field 'truck.speed'" in err and "speed_kmh" in err
    assert cli.main(["sweep", "--grid", "camera.fps=15,x", "--out", str(tmp_path)]) == Exit.USAGE
    assert "camera.fps: bad value 'x'" in capsys.readouterr().err
    assert cli.main(["sweep", "--grid", "camera.fps=15", "--out", str(tmp_path),
                     "--heatmap", "camera.fps,truck.speed_kmh"]) == Exit.USAGE
    assert "not swept" in capsys.readouterr().err
    assert cli.main(["sweep", "--grid", "camera.fps=15"]) == Exit.USAGE
    assert "--out" in capsys.readouterr().err
    blocker = tmp_path / "file"
    blocker.write_text("")
    assert cli.main(["sweep", "--grid", "camera.fps=15", "--out", str(blocker / "x"),
                     "--no-plots"]) == Exit.OUTPUT


def test_cli_lists_fields(capsys):
    assert cli.main(["sweep", "--list-fields", "truck."]) == Exit.OK
    out = capsys.readouterr().out
    assert "truck.speed_kmh" in out and "float" in out and "camera.fps" not in out
    assert cli.main(["sweep", "--list-fields", "pipeline.gimbal_mode"]) == Exit.OK
    assert "TRACK_ALWAYS|FIXED_IN_SERVO" in capsys.readouterr().out


def test_ray_asked_for_without_ray_says_how_to_install_it(tmp_path, capsys, monkeypatch):
    monkeypatch.setitem(sys.modules, "ray", None)  # import ray raises ImportError
    assert cli.main(["sweep", "--grid", "camera.fps=15", "--out", str(tmp_path), "--ray",
                     "auto"]) == Exit.USAGE
    err = capsys.readouterr().err
    assert "pip install 'deck[ray]'" in err and "'ray'" in err
    with pytest.raises(scale.ScaleError, match=r"pip install 'deck\[ray\]'"):
        scale.map_items(math.factorial, [1], scale.Backend.ray("local", 1))
    # Everything else works without it.
    assert scale.map_items(math.factorial, [3, 1], scale.Backend(jobs=1)) == [6, 1]


def test_without_pyarrow_and_tqdm_csv_and_a_plain_progress_line(tmp_path, capsys, monkeypatch):
    monkeypatch.setitem(sys.modules, "pyarrow", None)
    monkeypatch.setitem(sys.modules, "pyarrow.parquet", None)
    monkeypatch.setitem(sys.modules, "tqdm", None)
    assert sweep._table_path(tmp_path, "auto").name == "runs.csv"
    with pytest.raises(sweep.SweepError, match="needs pyarrow"):
        sweep._table_path(tmp_path, "parquet")
    bar = sweep._Progress(total=2, initial=0, enabled=True, desc="sweep")
    bar.update({"LANDED": 1}, done=1)
    bar.update({"LANDED": 1, "HARD": 1}, done=2)
    bar.close()
    err = capsys.readouterr().err
    assert "sweep: 1/2 runs" in err and "sweep: 2/2 runs" in err
    assert "landed 1/1\n" in err and "landed 1/2, on deck 2\n" in err


# --- deck.scale --------------------------------------------------------------------------------


def test_map_items_keeps_input_order_and_names_a_failing_item():
    items = list(range(12, 0, -1))
    assert scale.map_items(math.factorial, items, scale.Backend(jobs=2)) == \
        [math.factorial(i) for i in items]
    seen = []
    scale.map_items(math.sqrt, [4.0, 9.0], scale.Backend(jobs=1),
                    progress=lambda d, n: seen.append((d, n)))
    assert seen == [(1, 2), (2, 2)]
    with pytest.raises(scale.TaskError) as e:
        scale.map_items(math.sqrt, [4.0, -1.0, 9.0], scale.Backend(jobs=2))
    assert e.value.index == 1 and "item 1 (-1.0)" in str(e.value)
    assert "math domain error" in str(e.value)
    with pytest.raises(scale.ScaleError, match="jobs must be >= 1"):
        scale.map_items(math.sqrt, [1.0], scale.Backend(jobs=0))


def test_parallel_evaluation_equals_deckbench_eval(dataset_dir, deckbench_eval_json):
    data = deck.load_dataset(str(dataset_dir))
    dirs = [s.dir for s in data.sequences]
    per_seq = scale.map_items(datasets.evaluate_sequence_dir, dirs, scale.Backend(jobs=2))
    assert [r.dir for r in per_seq] == dirs
    assert_eval_json_equal(datasets.merge_evaluations(per_seq), deckbench_eval_json)
