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
