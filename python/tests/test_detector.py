"""DeckDetector through numpy: results, None on no deck, input checks, zero copy, threads."""

from __future__ import annotations

import threading

import numpy as np
import pytest

import deck
from deck import _deck


def test_detects_drawn_deck(deck_image):
    img, truth = deck_image
    d = deck.DeckDetector().detect(img)
    assert d is not None
    assert isinstance(d, deck.DeckDetection)
    m = deck.match_ellipses(d.to_annotation(), truth.to_annotation())
    assert m.match, (d, truth, m)
    assert m.center_error_px < 1.5
    assert 0.5 <= d.confidence <= 1.0
    assert not d.border_cut


def test_none_on_blank(blank_image):
    assert deck.DeckDetector().detect(blank_image) is None


def test_none_on_empty_image():
    assert deck.DeckDetector().detect(np.zeros((0, 0), np.uint8)) is None


def test_detection_is_plain_data(deck_image):
    img, _ = deck_image
    d = deck.DeckDetector().detect(img)
    dd = d.to_dict()
    assert set(dd) == {"found", "ellipse", "ellipse_undistorted", "confidence", "support", "border_cut",
                       "completed_from_pattern", "pattern_homography"}
    assert not d.completed_from_pattern and list(d.pattern_homography) == [0.0] * 9
    assert set(dd["ellipse"]) == {"cx", "cy", "a", "b", "theta_rad"}
    assert deck.DeckDetection(**dd) == d
    assert repr(d).startswith("DeckDetection(found=True, ellipse=Ellipse(cx=")
    arr = d.ellipse.to_array()
    assert arr.shape == (5,) and arr.dtype == np.float64
    assert arr[0] == pytest.approx(d.ellipse.cx)


def test_detect_with_stats_and_roi(deck_image):
    img, truth = deck_image
    det = deck.DeckDetector()
    d, stats = det.detect_with_stats(img)
    assert d is not None and stats.total_ms >= 0.0 and stats.candidates >= 1
    assert det.last_stats.candidates == stats.candidates
    x0, y0 = int(truth.cx - 120), int(truth.cy - 100)
    roi = deck.RectI(x0, y0, 240, 200)
    d_roi = det.detect(img, roi)
    assert d_roi is not None
    assert abs(d_roi.ellipse.cx - truth.cx) < 2.0  # full-image coordinates
    assert det.detect(img, deck.RectI(0, 0, 60, 60)) is None


@pytest.mark.parametrize("dtype", [np.float32, np.float64, np.int32, np.uint16, np.int8, bool])
def test_wrong_dtype_is_type_error(dtype):
    img = np.zeros((100, 100), dtype=dtype)
    with pytest.raises(TypeError, match="uint8"):
        deck.DeckDetector().detect(img)


def test_not_an_array_is_type_error():
    with pytest.raises(TypeError, match="numpy.ndarray"):
        deck.DeckDetector().detect([[0, 1], [2, 3]])


@pytest.mark.parametrize("shape", [(100,), (10, 10, 2), (10, 10, 5), (2, 10, 10, 1)])
def test_wrong_shape_is_value_error(shape):
    with pytest.raises(ValueError, match="shape"):
        deck.DeckDetector().detect(np.zeros(shape, np.uint8))


def test_column_stride_is_value_error(deck_image):
    img, _ = deck_image
    with pytest.raises(ValueError, match="ascontiguousarray"):
        deck.DeckDetector().detect(img[:, ::2])
    with pytest.raises(ValueError, match="strides"):
        deck.DeckDetector().detect(np.asfortranarray(img))


def test_zero_copy_contiguous(deck_image):
    img, _ = deck_image
    addr, w, h, stride, copied = _deck._image_view_info(img)
    assert addr == img.ctypes.data
    assert (w, h, stride, copied) == (640, 360, 640, False)


def test_zero_copy_row_strided_crop(deck_image):
    img, truth = deck_image
    crop = img[20:340, 10:600]  # rows keep the parent's stride
    assert not crop.flags["C_CONTIGUOUS"]
    addr, w, h, stride, copied = _deck._image_view_info(crop)
    assert addr == crop.ctypes.data
    assert (w, h, stride, copied) == (590, 320, 640, False)
    d = deck.DeckDetector().detect(crop)
    assert d is not None
    assert d.ellipse.cx == pytest.approx(truth.cx - 10, abs=1.5)


def test_read_only_array_accepted(deck_image):
    img, _ = deck_image
    ro = img.copy()
    ro.setflags(write=False)
    assert deck.DeckDetector().detect(ro) is not None


def test_colour_is_bgr_luma(deck_image):
    img, _ = deck_image
    rng = np.random.default_rng(1)
    bgr = rng.integers(0, 256, size=(7, 9, 3), dtype=np.uint8)
    b, g, r = (bgr[..., i].astype(np.int64) for i in range(3))
    expected = ((4899 * r + 9617 * g + 1868 * b + 8192) >> 14).astype(np.uint8)
    np.testing.assert_array_equal(deck.to_gray(bgr), expected)
    np.testing.assert_array_equal(deck.to_gray(bgr[..., ::-1].copy(), order="rgb"), expected)
    np.testing.assert_array_equal(deck.to_gray(bgr[..., ::-1], order="rgb"), expected)
    addr, _, _, _, copied = _deck._image_view_info(bgr)
    assert copied
    colour = np.repeat(img[..., None], 3, axis=2)
    assert deck.DeckDetector().detect(colour) is not None
    with pytest.raises(ValueError, match="order"):
        deck.to_gray(bgr, order="hsv")


def test_invalid_params_name_the_field():
    p = deck.DeckDetectorParams()
    p.min_confidence = 2.0
    assert not p.is_valid()
    assert "min_confidence" in p.why_invalid()
    with pytest.raises(ValueError, match="min_confidence"):
        deck.DeckDetector(p)
    p = deck.DeckDetectorParams()
    p.ellipses.edges.high_threshold = 10  # nested structs are edited in place
    assert "high_threshold" in p.why_invalid()


def test_params_round_trip():
    p = deck.DeckDetectorParams(min_semi_axis_px=8.0)
    assert p.min_semi_axis_px == 8.0
    assert deck.DeckDetectorParams(**p.to_dict()) == p
    det = deck.DeckDetector(p)
    assert det.params == p
    names = dict(p.to_list())
    assert names  # flat report list


def test_threads_share_a_detector(deck_image):
    img, _ = deck_image
    det = deck.DeckDetector()
    results = []

    def work():
        for _ in range(5):
            results.append(det.detect(img) is not None)

    threads = [threading.Thread(target=work) for _ in range(4)]
    for t in threads:
        t.start()
    for t in threads:
        t.join()
    assert results == [True] * 20


def test_ellipse_detector_and_verifier(deck_image):
    img, truth = deck_image
    p = deck.EllipseDetectorParams(polarity=int(deck.Polarity.DARK_INSIDE))
    found = deck.EllipseDetector(p).detect(img)
    assert found and all(isinstance(s, deck.ScoredEllipse) for s in found)
    v = deck.DeckVerifier().verify(img, truth)
    assert v.accepted and v.confidence > 0.5
    assert not deck.DeckVerifier().verify(img, truth.scaled(0.5)).accepted


def test_verify_projective_matches_the_affine_verifier(deck_image):
    """Through the homography of the ellipse's own affine frame the two verifiers agree."""
    img, truth = deck_image
    c, s = np.cos(truth.theta_rad), np.sin(truth.theta_rad)
    H = [truth.a * c, -truth.b * s, truth.cx, truth.a * s, truth.b * c, truth.cy, 0.0, 0.0, 1.0]
    ver = deck.DeckVerifier()
    a, p = ver.verify(img, truth), ver.verify_projective(img, H)
    assert p.accepted and p.visible_rays == a.visible_rays
    assert p.confidence == pytest.approx(a.confidence, abs=0.02)
    shrunk = [0.5 * v for v in H[:2]] + [H[2]] + [0.5 * v for v in H[3:5]] + H[5:]
    assert not ver.verify_projective(img, shrunk).accepted


def test_new_params_reach_python():
    v = deck.VerifyParams(max_occluded_fraction=0.0, max_occluded_sectors=1)
    assert v.max_occluded_fraction == 0.0 and v.min_ring_fraction_hidden == pytest.approx(0.85)
    assert v.is_valid()
    assert not deck.VerifyParams(min_occluded_sector_rays=0).is_valid()
    p = deck.DeckDetectorParams(pattern_fit=False, pattern_fit_candidates=2)
    assert not p.pattern_fit and p.pattern_fit_candidates == 2 and p.ring_refine
    assert deck.DeckPattern().square_half_side_ratio == pytest.approx(1.43)
    assert not deck.DeckDetectorParams(pattern_fit_candidates=0).is_valid()
    _, stats = deck.DeckDetector(p).detect_with_stats(np.full((360, 640), 128, np.uint8))
    assert stats.pattern_fits == 0


def test_refiner_on_image(deck_image):
    img, truth = deck_image
    init = deck.Ellipse(truth.cx + 2.0, truth.cy - 1.5, truth.a * 1.03, truth.b, truth.theta_rad)
    refined, summary = deck.EllipseRefiner().refine_on_image(img, init)
    assert summary.usable, summary.brief_report()
    assert abs(refined.cx - truth.cx) < 0.5 and abs(refined.cy - truth.cy) < 0.5
    pts = deck.EllipseRefiner().last_points()
    assert pts.shape[1] == 2
    on = truth.points(64)
    fitted, s2 = deck.EllipseRefiner().refine(init, on)
    assert s2.usable and abs(fitted.cx - truth.cx) < 1e-3
