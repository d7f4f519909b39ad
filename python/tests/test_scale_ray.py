"""deck.scale and `deck sweep` on a local Ray (ray.init(num_cpus=2), one per module): the same
table as the local processes row for row, input order, errors, and the dataset evaluation
merged as deckbench eval's JSON."""

from __future__ import annotations

import math

import pytest

from conftest import (SMALL_ARGS, assert_eval_json_equal, assert_eval_matches_deckbench,
                      require_module, scored_eval, scored_rows, small_spec)
import deck
from deck import cli, datasets, scale, sweep
from deck.cli._common import Exit


@pytest.fixture(scope="module", autouse=True)
def ray_local():
    ray = require_module("ray")
    ray.init(num_cpus=2, include_dashboard=False, logging_level="WARNING")
    yield ray
    ray.shutdown()


def test_cli_sweep_on_ray_equals_local_processes(small_sweep_reference, tmp_path, capsys):
    _, ref_rows = small_sweep_reference
    out = tmp_path / "ray"
    assert cli.main(["sweep", *SMALL_ARGS, "--ray", "auto", "--out", str(out), "--no-plots",
                     "--quiet"]) == Exit.OK
    assert "8 run now, 0 from the journal" in capsys.readouterr().out
    rows = sweep.read_table(out)
    assert scored_rows(rows) == ref_rows
    m = deck_manifest(out)
    assert m["timing"]["workers"] == 2 and m["backend"] == "ray (auto)"
    assert all(node.startswith("ray:") for node in m["timing"]["runs_per_node"])


def deck_manifest(folder):
    import json

    return json.loads((folder / "sweep.json").read_text())


def test_ray_map_items_in_input_order_and_errors(ray_local):
    items = list(range(30, 0, -1))
    assert scale.map_items(math.factorial, items, scale.Backend.ray("auto")) == \
        [math.factorial(i) for i in items]
    with pytest.raises(scale.TaskError) as e:
        scale.map_items(math.sqrt, [1.0, 4.0, -1.0], scale.Backend.ray("auto"))
    assert e.value.index == 2 and "math domain error" in str(e.value)
    assert ray_local.is_initialized()  # a session it did not start is left running


def test_ray_evaluation_per_sequence_equals_deckbench_eval(dataset_dir, deckbench_eval_json):
    dirs = [s.dir for s in deck.load_dataset(str(dataset_dir)).sequences]
    per_seq = scale.map_items(datasets.evaluate_sequence_dir, dirs, scale.Backend.ray("auto"))
    assert [r.dir for r in per_seq] == dirs
    assert_eval_json_equal(datasets.merge_evaluations(per_seq), deckbench_eval_json)


def test_cli_eval_on_ray_equals_local_processes(eval_corpus, eval_local_doc, tmp_path):
    """`deck eval --ray` over folders, a video and a bag: one Ray task per sequence, the same
    merged JSON (every frame too) as the local processes, and deckbench eval's metrics."""
    import json

    out = tmp_path / "ray.json"
    assert cli.main(["eval", *eval_corpus["args"], "--ray", "auto", "--json", str(out),
                     "--quiet"]) == Exit.OK
    doc = json.loads(out.read_text())
    assert doc["backend"] == "ray (auto)"
    assert scored_eval(doc) == scored_eval(eval_local_doc)
    assert_eval_matches_deckbench(doc, eval_corpus)
