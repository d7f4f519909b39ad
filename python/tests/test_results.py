"""Results files (one schema with deckbench), decoder reports, dataset loading results."""

from __future__ import annotations

import csv
import io
import json
import os
import subprocess
from pathlib import Path

import numpy as np
import pytest

import deck
from deck import results, synth


def deckbench() -> Path:
    """The built deckbench next to this checkout (CI builds it before the Python tests)."""
    root = Path(os.environ.get("DECK_REPO_ROOT", Path(__file__).resolve().parents[2]))
    exe = root / "build" / "tools" / "deckbench"
    if not exe.is_file():
        if os.environ.get("CI"):
            pytest.fail(f"{exe} not built; CI builds it before the Python tests")
        pytest.skip(f"{exe} not built (cmake --build build)")
    return exe


@pytest.fixture(scope="module")
def seq(tmp_path_factory):
    d = tmp_path_factory.mktemp("results") / "seq"
    synth.write_synth_set(synth.SynthParams(seed=4, frames=5), str(d))
    return d


def test_run_columns_are_deckbenchs_and_rows_follow_them():
    assert deck.RUN_COLUMNS[:10] == ["file", "found", "cx", "cy", "width", "height", "angle_deg",
                                     "confidence", "ms", "error"]
    r = deck.RunRecord(file="a.jpg", sequence="s", frame=2, error=deck.FrameError.TRUNCATED,
                       error_message="a.jpg: Premature end of JPEG file")
    row = next(csv.DictReader(io.StringIO(results.run_csv([r]))))
    assert list(row) == deck.RUN_COLUMNS
    assert row["error"] == "truncated" and row["frame"] == "2" and row["cx"] == ""
    j = deck.json_fields(r)
    assert list(j) == deck.RUN_COLUMNS and j["cx"] is None and j["error"] == "truncated"
    assert deck.frame_error_name(deck.FrameError.CORRUPT) == "corrupt"


def test_python_run_document_has_the_keys_of_deckbench_run(seq, tmp_path):
    out = tmp_path / "run.json"
    subprocess.run([str(deckbench()), "run", str(seq), "--quiet", "--json", str(out)],
                   check=True, capture_output=True)
    ours = json.loads(out.read_text())
    recs = []
    for f in ours["frames"]:  # rebuilt from deckbench's own values
        r = deck.RunRecord(file=f["file"], found=f["found"], ms=f["ms"], sequence=f["sequence"],
                           frame=f["frame"])
        if f["found"]:
            r.ellipse = deck.AnnotatedEllipse(f["cx"], f["cy"], f["width"], f["height"],
                                              f["angle_deg"])
            r.confidence = f["confidence"]
        recs.append(r)
    doc = results.run_document(recs, inputs=ours["inputs"])
    assert set(doc) == set(ours)  # (deckbench's JSON has its keys sorted)
    assert doc["detector"] == ours["detector"]
    assert set(doc["summary"]) == set(ours["summary"])
    for mine, theirs in zip(doc["frames"], ours["frames"]):
        assert set(mine) == set(theirs) == set(deck.RUN_COLUMNS)
        assert mine["found"] == theirs["found"] and mine["file"] == theirs["file"]
    assert doc["summary"]["frames"] == ours["summary"]["frames"] == 5
    # The CSV too, cell for cell.
    out_csv = tmp_path / "run.csv"
    subprocess.run([str(deckbench()), "run", str(seq), "--quiet", "--csv", str(out_csv)],
                   check=True, capture_output=True)
    theirs_rows = list(csv.reader(io.StringIO(out_csv.read_text())))
    mine_rows = list(csv.reader(io.StringIO(results.run_csv(recs))))
    assert mine_rows[0] == theirs_rows[0]
    for a, b in zip(mine_rows[1:], theirs_rows[1:]):
        assert a[:8] == b[:8] and a[9:] == b[9:]  # all but ms (rounded the same way)


def test_metrics_without_a_denominator_are_none_and_json_null():
    m = deck.MetricsAccumulator().compute()
    for k in ("precision", "recall", "f1", "fp_rate_no_target", "recall_border_cut",
              "center_error_px_median"):
        assert getattr(m, k) is None, k
    j = deck.json_fields(m)
    assert j["f1"] is None and j["latency_ms"]["median"] is None
    json.dumps(j, allow_nan=False)
    acc = deck.MetricsAccumulator()
    acc.add(deck.FrameOutcome(truth=deck.Truth.NEGATIVE, detected=False))
    m = acc.compute()
    assert m.f1 is None and m.fp_rate_no_target == 0.0
    assert deck.explain_outcome(deck.FrameOutcome(truth=deck.Truth.POSITIVE)) == "not found"


def test_decoder_reports_name_the_file(seq, tmp_path):
    src = sorted(seq.glob("*.jpg"))[0].read_bytes()
    cut = tmp_path / "cut.jpg"
    cut.write_bytes(src[: len(src) // 2])
    img, rep = deck.load_gray(cut)
    assert img is not None and img.dtype == np.uint8
    assert rep.error == deck.FrameError.TRUNCATED and str(cut) in rep.message
    img, rep = deck.decode_gray(b"not an image", "msg#3")
    assert img is None and rep.error == deck.FrameError.UNREADABLE and "msg#3" in rep.message
    img, rep = deck.decode_gray(src, "ok")
    assert img is not None and rep.error == deck.FrameError.NONE and rep.message == ""


def test_load_sequence_and_load_dataset_return_the_same_kind_of_result(seq, tmp_path):
    d = tmp_path / "partial"
    d.mkdir()
    for f in sorted(seq.glob("*.jpg")):
        (d / f.name).write_bytes(f.read_bytes())
    lines = (seq / deck.ANNOTATION_FILE).read_text().splitlines()
    (d / deck.ANNOTATION_FILE).write_text("\n".join(lines[:3]) + "\nbroken row\n")
    s = deck.load_sequence(d)
    data = deck.load_dataset(d)
    assert isinstance(s, deck.Sequence)
    assert s.problems and [str(p) for p in s.problems] == [str(p) for p in data.problems]
    assert [str(p) for p in data.sequences[0].problems] == [str(p) for p in s.problems]
    assert len(s) == 2  # the two annotated frames
    everything = deck.load_sequence(d, annotations=False)
    assert len(everything) == 5 and not everything.problems and not everything.annotated
