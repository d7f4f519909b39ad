"""imread, dataset readers (on a synthesized set and on the real frames), matching, metrics."""

from __future__ import annotations

import numpy as np
import pytest

import deck
from deck import synth


def test_imread_missing_file_names_it(tmp_path):
    p = tmp_path / "no_such_frame.jpg"
    with pytest.raises(FileNotFoundError) as ei:
        deck.imread(p)
    assert "no_such_frame.jpg" in str(ei.value)
    assert ei.value.filename == str(p)


def test_imread_bad_file_names_it(tmp_path):
    p = tmp_path / "broken.png"
    p.write_bytes(b"this is not a png")
    with pytest.raises(OSError) as ei:
        deck.imread(str(p))
    assert "broken.png" in str(ei.value)


@pytest.fixture(scope="module")
def synth_set(tmp_path_factory):
    d = tmp_path_factory.mktemp("synthset") / "seq_a"
    params = synth.SynthParams(seed=11, frames=6, negative_probability=0.3)
    positives, _ = synth.write_synth_set(params, str(d))
    return d, positives


def test_imread_gray_jpeg(synth_set):
    d, _ = synth_set
    img = deck.imread(d / "frame0000.jpg" if (d / "frame0000.jpg").exists() else
                      sorted(d.glob("*.jpg"))[0])
    assert img.dtype == np.uint8 and img.ndim == 2 and img.shape == (360, 640)
    assert img.flags["C_CONTIGUOUS"]


def test_load_dataset_synth(synth_set):
    d, positives = synth_set
    data = deck.load_dataset(str(d.parent))
    assert len(data.sequences) == 1
    seq = data.sequences[0]
    assert seq.name == "seq_a" and seq.annotated and len(seq) == 6
    assert [f.name for f in seq.frames] == deck.natural_sort([f.name for f in seq.frames])
    assert sum(f.truth == deck.Truth.POSITIVE for f in seq.frames) == positives
    assert not data.problems
    # The same folder as one sequence, by pathlib path.
    assert len(deck.load_dataset(d).sequences[0].frames) == 6


def test_load_dataset_missing_path(tmp_path):
    with pytest.raises(OSError) as ei:
        deck.load_dataset(tmp_path / "absent")
    assert "absent" in str(ei.value)


def test_parse_annotations_problems():
    text = ("Filename\tHasTarget\tTargetCenterX\tTargetCenterY\tTargetWidth\tTargetHeight\t"
            "TargetAngle\n"
            "frame0001.jpg\t1\t100.0\t50.0\t20.0\t30.0\t10.0\n"
            "frame0002.jpg\t0\t0\t0\t0\t0\t0\n"
            "frame0003.jpg\t1\t-1.000\t-1.000\t-1.000\t-1.000\t-1.000\n"
            "frame0004.jpg\tbad row\n")
    rows, problems = deck.parse_annotations(text, "gt.txt")
    assert [r.truth for r in rows] == [deck.Truth.POSITIVE, deck.Truth.NEGATIVE,
                                       deck.Truth.UNANNOTATED]
    assert rows[0].ellipse.cx == 100.0 and rows[0].ellipse.height == 30.0
    assert len(problems) == 1 and problems[0].file == "gt.txt" and problems[0].line == 5
    assert "gt.txt" in str(problems[0])


def test_match_rule():
    t = deck.AnnotatedEllipse(100.0, 100.0, 40.0, 60.0, 10.0)
    assert deck.match_ellipses(t, t).match
    off = deck.AnnotatedEllipse(100.0 + 5.0, 100.0, 40.0, 60.0, 10.0)  # > 0.1 * 40
    m = deck.match_ellipses(off, t)
    assert not m.match and m.center_error_px == pytest.approx(5.0)
    swapped = deck.AnnotatedEllipse(100.0, 100.0, 60.0, 40.0, 100.0)  # same ellipse
    assert deck.match_ellipses(swapped, t).match
    loose = deck.MatchRule(center_fraction=0.2)
    assert deck.match_ellipses(off, t, loose).match


def test_metrics_counts():
    acc = deck.MetricsAccumulator()
    ok = deck.MatchResult(match=True, center_error_px=1.0, axis_error_pct=2.0)
    bad = deck.MatchResult(match=False)
    acc.add(deck.FrameOutcome(truth=deck.Truth.POSITIVE, detected=True, match=ok, latency_ms=1.0))
    acc.add(deck.FrameOutcome(truth=deck.Truth.POSITIVE, detected=False, latency_ms=2.0))
    acc.add(deck.FrameOutcome(truth=deck.Truth.POSITIVE, detected=True, match=bad, latency_ms=3.0))
    acc.add(deck.FrameOutcome(truth=deck.Truth.NEGATIVE, detected=True, latency_ms=4.0))
    acc.add(deck.FrameOutcome(truth=deck.Truth.NEGATIVE, detected=False, latency_ms=5.0))
    acc.add(deck.FrameOutcome(truth=deck.Truth.UNANNOTATED, detected=True))
    m = acc.compute()
    assert (m.tp, m.fp, m.fn, m.tn) == (1, 2, 2, 1)
    assert m.frames == 5 and m.frames_unannotated == 1 and m.detected_unannotated == 1
    assert m.precision == pytest.approx(1 / 3) and m.recall == pytest.approx(1 / 3)
    assert m.f1 == pytest.approx(1 / 3)
    assert deck.classify(acc.outcomes[2]) == deck.OutcomeKind.FP_AND_FN
    assert len(acc) == 6
    assert m.to_dict()["latency_ms"]["max"] >= 4.0


def test_summarize_latency():
    s = deck.summarize_latency(np.arange(1, 101, dtype=float))
    assert s.median == pytest.approx(50.5) and s.max == 100.0
    assert s.p99 == pytest.approx(99.01)
    assert deck.summarize_latency([]).max == 0.0


def test_evaluate_synth_set(synth_set):
    d, positives = synth_set
    seq = deck.load_dataset(d).sequences[0]
    res = deck.datasets.evaluate_sequence(seq)
    assert len(res.frames) == 6
    assert res.metrics.positives == positives


def test_real_frames(dataset_dir):
    data = deck.load_dataset(dataset_dir)
    assert len(data.sequences) >= 1
    seq = data.sequences[0]
    assert seq.annotated
    pos = [f for f in seq.frames if f.truth == deck.Truth.POSITIVE]
    assert pos
    img = deck.imread(pos[0].path)
    assert img.shape == (360, 640) and img.dtype == np.uint8
    res = deck.datasets.evaluate_sequence(seq, step=max(1, len(seq.frames) // 20))
    assert res.metrics.frames > 0 and 0.0 <= res.metrics.f1 <= 1.0
