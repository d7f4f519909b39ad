"""Plain-data protocol of the bound structs and the ellipse conventions."""

from __future__ import annotations

import copy
import math

import numpy as np
import pytest

import deck


def test_ellipse_constructors_and_repr():
    e = deck.Ellipse(320.0, 180.0, 50.0, 30.0, 0.2)
    assert (e.cx, e.cy, e.a, e.b, e.theta_rad) == (320.0, 180.0, 50.0, 30.0, 0.2)
    assert deck.Ellipse(cx=320.0, cy=180.0, a=50.0, b=30.0, theta_rad=0.2) == e
    assert deck.Ellipse() == deck.Ellipse(0, 0, 0, 0, 0)
    assert repr(e) == "Ellipse(cx=320, cy=180, a=50, b=30, theta_rad=0.2)"
    with pytest.raises(TypeError, match="unexpected keyword"):
        deck.Ellipse(radius=3.0)
    with pytest.raises(TypeError, match="at most 5"):
        deck.Ellipse(1, 2, 3, 4, 5, 6)


def test_ellipse_array_dict_copy():
    e = deck.Ellipse(1.0, 2.0, 3.0, 4.0, 0.5)
    np.testing.assert_allclose(e.to_array(), [1, 2, 3, 4, 0.5])
    assert deck.Ellipse.from_array(e.to_array()) == e
    assert deck.Ellipse(**e.to_dict()) == e
    c = copy.deepcopy(e)
    c.cx = 9.0
    assert e.cx == 1.0
    with pytest.raises(ValueError):
        deck.Ellipse.from_array([1, 2, 3])


def test_annotation_convention():
    e = deck.Ellipse(320.0, 180.0, 50.0, 30.0, 0.2)
    a = e.to_annotation()
    assert a.width <= a.height
    assert {a.width, a.height} == {60.0, 100.0}
    back = a.to_ellipse().canonical()
    assert back.a == pytest.approx(50.0) and back.b == pytest.approx(30.0)
    assert back.theta_rad == pytest.approx(0.2)
    assert deck.from_annotation(deck.to_annotation(e)).canonical().cx == pytest.approx(320.0)


def test_conic_round_trip():
    e = deck.Ellipse(100.0, 50.0, 20.0, 10.0, 0.7)
    c = e.to_conic()
    back = c.to_ellipse().canonical()
    np.testing.assert_allclose(back.to_array(), e.canonical().to_array(), atol=1e-9)
    M = c.to_matrix()
    x, y = e.point_at(1.0)
    p = np.array([x, y, 1.0])
    assert abs(p @ M @ p) < 1e-6 * abs(M).max() * 1e4
    assert deck.Conic(A=1.0, C=1.0, F=1.0).to_ellipse() is None  # x^2 + y^2 = -1


def test_points_and_geometry():
    e = deck.Ellipse(0.0, 0.0, 2.0, 1.0, 0.0)
    pts = e.points(8)
    assert pts.shape == (8, 2)
    for x, y in pts:
        assert e.normalized_radius(x, y) == pytest.approx(1.0)
    box = e.bounding_box()
    assert (box.x0, box.x1, box.y0, box.y1) == pytest.approx((-2, 2, -1, 1))
    assert not e.inside_image(10, 10)
    d, _ = deck.signed_distance_to_ellipse(e, 3.0, 0.0)
    assert d == pytest.approx(1.0)
    assert math.isclose(deck.Ellipse(0, 0, 1, 1, 0).scaled(2.0).a, 2.0)


def test_camera_intrinsics():
    K = deck.CameraIntrinsics(380.0, 380.0, 320.0, 180.0, 640, 360)
    assert K.is_valid() and K.why_invalid() == ""
    np.testing.assert_allclose(K.matrix(), [[380, 0, 320], [0, 380, 180], [0, 0, 1]])
    assert "fx" in deck.CameraIntrinsics().why_invalid()


def test_version():
    assert deck.__version__.count(".") == 2


def test_stubs_and_py_typed_installed():
    from pathlib import Path

    pkg = Path(deck.__file__).parent
    assert (pkg / "py.typed").is_file()
    stub = (pkg / "_deck" / "__init__.pyi").read_text()
    public = [n for n in dir(deck._deck) if not n.startswith("_")]
    missing = [n for n in public if f"class {n}" not in stub and f"def {n}(" not in stub
               and f"{n}:" not in stub and f"import {n}" not in stub]
    assert not missing, f"stale stubs (run python/generate_stubs.py): {missing}"
    for sub in ("servo", "mission", "synth", "sim"):
        text = (pkg / "_deck" / f"{sub}.pyi").read_text()
        mod = getattr(deck._deck, sub)
        gone = [n for n in dir(mod) if not n.startswith("_") and n not in text]
        assert not gone, f"stale {sub}.pyi: {gone}"


def test_docstrings_present():
    for name in ("DeckDetector", "imread", "Ellipse", "load_dataset", "to_gray"):
        assert getattr(deck, name).__doc__
    assert "luma" in deck.to_gray.__doc__ and "BGR" in deck.DeckDetector.__doc__
