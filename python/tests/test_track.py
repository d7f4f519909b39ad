"""DeckTracker on a drawn deck moving across the frame."""

from __future__ import annotations

import numpy as np

import deck
from conftest import drawn_deck


def test_tracks_moving_deck():
    tracker = deck.DeckTracker()
    statuses = []
    for k in range(8):
        img, truth = drawn_deck(cx_offset_m=-0.6 + 0.15 * k)
        t = tracker.track(img, k / 30.0)
        statuses.append(t.status)
        if t.status != deck.TrackStatus.LOST:
            assert abs(t.ellipse.cx - truth.cx) < 2.0 and abs(t.ellipse.cy - truth.cy) < 2.0
    assert statuses[0] == deck.TrackStatus.DETECTED
    assert all(s == deck.TrackStatus.DETECTED for s in statuses)
    assert tracker.counters.frames == 8 and tracker.counters.acquisitions == 1
    cov = t.covariance_matrix()
    assert cov.shape == (5, 5) and np.allclose(cov, cov.T)


def test_lost_on_blank_frames(blank_image):
    tracker = deck.DeckTracker(deck.DeckTrackerParams(max_coast_frames=2))
    for k in range(4):
        t = tracker.track(blank_image, k / 30.0)
    assert t.status == deck.TrackStatus.LOST
    tracker.reset()
    assert tracker.counters.frames == 0
