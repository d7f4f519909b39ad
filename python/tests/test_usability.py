"""What a new user trips over in Python: type errors that name the field, JSON-serialisable
to_dict, the real signature of detect, tracker time stamps, the dataset location."""

from __future__ import annotations

import json
import math
import os
import subprocess
import sys
from pathlib import Path

import pytest

import deck
from conftest import drawn_deck


def test_wrong_type_on_a_params_field_names_the_field_and_the_type():
    p = deck.DeckDetectorParams()
    with pytest.raises(TypeError) as e:
        p.ellipses.edges.low_threshold = "forty"
    msg = str(e.value)
    assert msg == "EdgeParams.low_threshold: expected int, got str ('forty')", msg
    assert "incompatible function arguments" not in msg
    with pytest.raises(TypeError) as e:
        deck.DeckTrackerParams(max_coast_frames=2.5)
    assert "DeckTrackerParams.max_coast_frames: expected int, got float" in str(e.value)
    with pytest.raises(TypeError) as e:
        deck.DeckTrackerParams(fast_path="yes")
    assert "fast_path" in str(e.value) and "expected bool" in str(e.value)
    with pytest.raises(AttributeError):
        p.no_such_field = 1
    with pytest.raises(TypeError) as e:
        deck.EllipseFilterParams(center_sigma_px=[1.0])
    assert "EllipseFilterParams.center_sigma_px: expected float, got list" in str(e.value)
    f = deck.EllipseFilterParams(center_sigma_px=2)  # an int where a float goes is fine
    assert f.center_sigma_px == 2.0


def every_struct():
    for name in dir(deck) + [f"sim.{n}" for n in dir(deck.sim)] + [f"servo.{n}" for n in dir(deck.servo)] + [f"mission.{n}" for n in dir(deck.mission)] + [f"synth.{n}" for n in dir(deck.synth)]:
        obj = deck
        for part in name.split("."):
            obj = getattr(obj, part)
        if isinstance(obj, type) and hasattr(obj, "_fields"):
            yield name, obj


@pytest.mark.parametrize("name,cls", list(every_struct()), ids=lambda x: x if isinstance(x, str) else "")
def test_to_dict_is_json_serialisable_and_rebuilds(name, cls):
    obj = cls()
    text = json.dumps(obj.to_dict())  # enums as their names, nested structs as dicts
    assert json.dumps(cls(**json.loads(text)).to_dict()) == text, name


def test_enum_fields_serialise_as_names():
    t = deck.TrackedDeck(status=deck.TrackStatus.PREDICTED)
    d = t.to_dict()
    assert d["status"] == "PREDICTED" and d["input"] == "ACCEPTED"
    assert deck.TrackedDeck(**d).status == deck.TrackStatus.PREDICTED
    with pytest.raises(ValueError) as e:
        deck.TrackedDeck(status="FLYING")
    assert "TrackedDeck.status" in str(e.value) and "DETECTED" in str(e.value)


def test_help_of_detect_shows_the_real_return_type():
    doc = deck.DeckDetector.detect.__doc__
    assert "-> deck._deck.DeckDetection | None" in doc or "-> DeckDetection | None" in doc, doc
    assert "DeckDetection | None" in deck.DeckDetector.detect_with_stats.__doc__
    text = (Path(deck.__file__).parent / "_deck" / "__init__.pyi").read_text()
    assert "def detect(self, image: typing.Any, roi: RectI | None = None) -> DeckDetection | None" in text


def test_tracker_rejects_repeated_decreasing_and_nan_stamps(deck_image):
    img, _ = deck_image
    tr = deck.DeckTracker()
    assert tr.track(img, 0.0).status == deck.TrackStatus.DETECTED
    assert tr.track(img, 0.1).input == deck.FrameInput.ACCEPTED
    for bad in (0.1, 0.05, float("nan"), float("inf")):
        with pytest.raises(ValueError) as e:
            tr.track(img, bad)
        assert "t_s" in str(e.value) and "not processed" in str(e.value)
    assert tr.last_time_s == pytest.approx(0.1)
    assert tr.counters.frames == 2 and tr.counters.rejected == 4
    assert tr.track(img, 0.2).status == deck.TrackStatus.DETECTED  # goes on
    tr.reset()
    assert math.isnan(tr.last_time_s)
    tr.track(img, 0.0)


def test_default_dataset_dir_in_an_installed_package_says_none_is_configured(tmp_path):
    env = {k: v for k, v in os.environ.items() if k not in ("DECK_DATASET_DIR", "DECK_REPO_ROOT")}
    code = ("import deck\n"
            "try:\n    print('PATH', deck.datasets.default_dataset_dir())\n"
            "except deck.datasets.DatasetNotFoundError as e:\n    print('ERROR', e)\n"
            "print('FIND', deck.datasets.find_dataset_dir())\n")
    r = subprocess.run([sys.executable, "-c", code], cwd=tmp_path, env=env, capture_output=True,
                       text=True, check=True)
    out = r.stdout
    if out.startswith("PATH"):  # only when the package is used in place in a checkout
        assert os.path.isdir(out.split()[1]), out
    else:
        assert "no dataset is configured: set DECK_DATASET_DIR" in out, out
        assert "FIND None" in out
    env["DECK_DATASET_DIR"] = str(tmp_path / "absent")
    r = subprocess.run([sys.executable, "-c", code], cwd=tmp_path, env=env, capture_output=True,
                       text=True, check=True)
    assert "ERROR DECK_DATASET_DIR is set to" in r.stdout and "absent" in r.stdout


def test_repo_root_is_none_outside_a_checkout(tmp_path):
    env = {k: v for k, v in os.environ.items() if k != "DECK_REPO_ROOT"}
    r = subprocess.run([sys.executable, "-c", "import deck; print(deck.datasets.repo_root())"],
                       cwd=tmp_path, env=env, capture_output=True, text=True, check=True)
    assert r.stdout.strip() == "None" or "site-packages" not in deck.__file__
