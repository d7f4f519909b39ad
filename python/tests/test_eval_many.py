"""`deck eval` over folders, a video and a bag, one task per sequence: the merged JSON equals
`deckbench eval` over the same pixels, and is the same for any worker count (the Ray backend:
test_scale_ray.py)."""

from __future__ import annotations

import json

import pytest

from conftest import EVAL_FOLDERS, assert_eval_matches_deckbench, scored_eval
from deck import cli, evaluation
from deck.cli._common import Exit


def test_eval_of_folders_video_and_bag_equals_deckbench_eval(eval_corpus, eval_local_doc):
    doc = eval_local_doc
    assert_eval_matches_deckbench(doc, eval_corpus)
    # Merged counts, not averaged ratios: the overall line counts every sequence's frames.
    seqs = doc["sequences"].values()
    assert doc["overall"]["frames"] == sum(m["frames"] for m in seqs)
    assert doc["overall"]["tp"] == sum(m["tp"] for m in seqs)
    assert len(doc["sequences"]) == len(eval_corpus["names"])
    assert doc["jobs"] == 2 and doc["backend"] == "2 local processes"
    assert list(doc["sequences"])[:3] == list(EVAL_FOLDERS)  # deckbench's order and names
    # Every frame is in "frames", sequences in input order.
    assert len(doc["frames"]) == len(eval_corpus["reference"]["frames"])
    order = list(dict.fromkeys(f["sequence"] for f in doc["frames"]))
    assert order == list(doc["sequences"])


def test_one_worker_gives_the_same_json(eval_corpus, eval_local_doc, tmp_path):
    out = tmp_path / "one.json"
    assert cli.main(["eval", *eval_corpus["args"], "--jobs", "1", "--json", str(out),
                     "--quiet"]) == Exit.OK
    one = json.loads(out.read_text())
    assert one["backend"] == "in-process (1 worker)"
    assert scored_eval(one) == scored_eval(eval_local_doc)


def test_folder_csv_equals_deckbench_eval_csv(eval_corpus, tmp_path):
    import csv
    import subprocess

    from conftest import deckbench

    folders = eval_corpus["args"][:len(EVAL_FOLDERS)]
    mine, theirs = tmp_path / "m.csv", tmp_path / "t.csv"
    assert cli.main(["eval", *folders, "--jobs", "2", "--csv", str(mine), "--quiet"]) == Exit.OK
    subprocess.run([deckbench(), "eval", *folders, "--csv", str(theirs), "--quiet"], check=True,
                   capture_output=True)
    with open(mine) as f, open(theirs) as g:
        a, b = list(csv.DictReader(f)), list(csv.DictReader(g))
    assert a and len(a) == len(b)
    for x, y in zip(a, b):
        x.pop("ms"), y.pop("ms")
        assert x == y


def test_eval_errors_name_the_input(eval_corpus, tmp_path, capsys):
    args = eval_corpus["args"]
    video = next(a for a in args if a.endswith(".avi"))
    # A video without its truth CSV.
    assert cli.main(["eval", video, "--quiet"]) == Exit.USAGE
    assert "one --truth CSV per video or bag" in capsys.readouterr().err
    # A path that is nothing deck reads.
    junk = tmp_path / "notes.txt"
    junk.write_text("x")
    assert cli.main(["eval", str(junk), "--quiet"]) == Exit.INPUT
    assert "notes.txt: not a folder of frames, a video or a bag" in capsys.readouterr().err
    assert cli.main(["eval", str(tmp_path / "missing"), "--quiet"]) == Exit.INPUT
    assert "missing: no such file or folder" in capsys.readouterr().err
    # Bag-only options are refused for folders.
    assert cli.main(["eval", args[0], "--track", "--quiet"]) == Exit.USAGE
    assert "apply to bags only" in capsys.readouterr().err
    # A truth CSV that cannot be read is named by the failing task.
    bad = tmp_path / "bad.csv"
    bad.write_text("frame,has_target\n1,0\n")
    assert cli.main(["eval", video, "--truth", str(bad), "--jobs", "1", "--quiet"]) == Exit.INPUT
    assert "bad.csv:1: the header needs a key column" in capsys.readouterr().err


def test_unique_names_as_deckbench():
    assert evaluation.unique_names(["/a/x/s", "/b/y/s", "/c/t"]) == ["x_s", "y_s", "t"]
    assert evaluation.unique_names(["/a/s", "/a/s"]) == ["s", "s_2"]
