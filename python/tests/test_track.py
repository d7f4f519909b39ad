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


def test_close_range_centre_carries_the_track():
    # A synthesized descent: near its end the ring leaves the view and the cross carries the
    # track (PREDICTED with the filter updated by the close-range centre).
    s = deck.synth.Synthesizer(deck.synth.SynthParams(seed=1, frames=60, close_range=True))
    tracker = deck.DeckTracker()
    carried = []
    for k in range(60):
        f = s.render(k)
        t = tracker.track(f.image, k / 10.0)
        if t.close_range_updated:
            assert t.status == deck.TrackStatus.PREDICTED
            assert t.close_range.found and t.close_range.center_std_px > 0
            assert t.center_source != deck.CenterSource.RING
            carried.append(np.hypot(t.center_x_px - f.truth.center_x_px,
                                    t.center_y_px - f.truth.center_y_px))
    assert len(carried) >= 3
    assert float(np.median(carried)) < 3.0
    assert tracker.counters.close_range_updates == len(carried)
    assert 0.0 <= t.visible_fraction <= 1.0


def test_close_range_sources_are_exposed():
    s = deck.synth.Synthesizer(deck.synth.SynthParams(seed=2, frames=60, close_range=True))
    tracker = deck.DeckTracker()
    seen_sources = set()
    for k in range(60):
        t = tracker.track(s.render(k).image, k / 10.0)
        if t.close_range_ran and t.close_range.found:
            e = t.close_range
            for src in (deck.CenterSource.CROSS, deck.CenterSource.SQUARE, deck.CenterSource.RING):
                if e.used(src):
                    seen_sources.add(src)
                    c = e.candidate(src)
                    assert c.available and c.std_px > 0
            assert e.sources_used & (1 << int(e.source))
    assert deck.CenterSource.CROSS in seen_sources
