"""deck.estimate and deck.guidance bindings: level view, estimator, guidance, landing mission."""

from __future__ import annotations

import math

import numpy as np
import pytest

import deck
from deck import estimate, guidance, servo

K = deck.CameraIntrinsics(380.0, 380.0, 320.0, 180.0, 640, 360)


def _view(p_rel, roll=0.05, pitch=-0.1, gimbal_pitch=-0.9):
    R_w_body = estimate.body_attitude(roll, pitch, 0.0)
    R_w_cam = estimate.camera_attitude(R_w_body, servo.GimbalAngles(0.0, gimbal_pitch, 0.0))
    e = estimate.project_level_circle(np.asarray(p_rel, float), 0.525, K, R_w_cam)
    return e, R_w_cam, R_w_body


def test_level_view_recovers_the_deck_position():
    q = np.array([2.0, 0.3, 2.5])
    e, R_w_cam, _ = _view(q)
    assert e is not None
    c = estimate.derotate_ellipse(e, K, R_w_cam)
    assert c.x == pytest.approx(q[0] / q[2], abs=1e-7)
    assert c.radius == pytest.approx(0.525 / q[2], abs=1e-7)
    cov = estimate.ellipse_noise_covariance(e, estimate.EllipseNoiseParams())
    assert cov.shape == (5, 5)
    for method in (estimate.DeckFixMethod.AREA_RADIUS, estimate.DeckFixMethod.LEVEL_CIRCLE_FIT):
        fix = estimate.deck_fix_from_ellipse(e, cov, K, R_w_cam, np.full(3, 0.005), 0.525, method)
        assert fix.ok
        assert np.allclose(fix.p_cam_deck_w_m, q, atol=1e-6)
        assert fix.cov_m2.shape == (3, 3) and np.all(np.linalg.eigvalsh(fix.cov_m2) > 0)
    # A camera looking at the horizon: a ring at the top of its image is above it, no fix.
    level = estimate.camera_attitude(np.eye(3), servo.GimbalAngles(0.0, 0.0, 0.0))
    assert estimate.derotate_ellipse(deck.Ellipse(320, 10, 30, 5, 0), K, level) is None


def test_estimator_learns_the_velocity_and_round_trips_its_params():
    p = estimate.DeckEstimatorParams(ring_radius_m=0.525)
    assert p.is_valid() and estimate.DeckEstimatorParams(**p.to_dict()) == p
    with pytest.raises(ValueError, match="ring_radius_m"):
        estimate.DeckEstimator(estimate.DeckEstimatorParams(ring_radius_m=-1.0))
    est = estimate.DeckEstimator(p)
    v_deck = np.array([3.0, 0.0, 0.0])
    t_bc = np.asarray(p.t_body_cam_m)
    first = None
    for k in range(45):
        t = k / 30.0
        est.predict(t, np.zeros(3))
        q = np.array([-1.0, 0.2, 2.5]) + v_deck * t  # deck - body origin
        R_w_body = estimate.body_attitude(0.0, 0.0, 0.0)
        R_w_cam = estimate.camera_attitude(R_w_body, servo.GimbalAngles(0.0, -math.pi / 2, 0.0))
        e = estimate.project_level_circle(q - R_w_body @ t_bc, 0.525, K, R_w_cam)
        r = est.update_ellipse(e, 1.0, R_w_cam, R_w_body)
        first = first or r.status
        assert r.used()
    assert first == estimate.EstimatorUpdate.INITIALIZED
    s = est.estimate()
    assert s.valid and s.covariance.shape == (9, 9)
    assert np.allclose(s.v_deck_w_m_s, v_deck, atol=0.1)
    later = est.predict_at(2.0, np.zeros(3))
    assert later.t_s == pytest.approx(2.0) and later.p_rel_w_m[0] > s.p_rel_w_m[0]
    assert est.counters.fixes == 45


def test_guidance_and_mission_land_on_a_scripted_estimate():
    rp = guidance.RendezvousParams()
    assert rp.is_valid()
    assert np.linalg.norm(guidance.closing_velocity(rp, np.array([5.0, 0.0]))) <= rp.max_closing_speed_m_s
    assert guidance.descent_speed(rp, rp.contact_height_m) == pytest.approx(rp.contact_speed_m_s)
    m = guidance.RendezvousMission(guidance.RendezvousMissionParams())
    v = np.array([6.0, 0.0, 0.0])
    states = []
    for k in range(200):
        h = max(0.16, 2.0 - 0.02 * max(0, k - 15))
        e = estimate.DeckEstimate(initialized=True, valid=True, t_s=k / 30.0, tracked_s=1.0,
                                  p_rel_w_m=np.array([0.0, 0.0, h]), v_deck_w_m_s=v)
        out = m.step(guidance.RendezvousMissionInput(t_s=k / 30.0, estimate=e, v_uav_w_m_s=v,
                                                     nadir_range_m=h))
        states.append(out.state)
        if out.state == guidance.LandingState.LANDED:
            break
    assert guidance.LandingState.APPROACH in states and guidance.LandingState.DESCEND in states
    assert states[-1] == guidance.LandingState.LANDED and m.last.motors_off
    assert m.last.to_dict()["state"] == "LANDED"  # to_dict gives enums by name (#12)


def test_mission_holds_its_search_point_when_asked():
    def search_command(gain: float) -> np.ndarray:
        mp = guidance.RendezvousMissionParams(hold_gain_1_s=gain, hold_max_speed_m_s=1.5)
        assert mp.is_valid(), mp.why_invalid()
        m = guidance.RendezvousMission(mp)
        out = None
        for k, x in enumerate((0.0, 0.2, 0.6, 3.0)):  # drifting along +x, no deck in view
            out = m.step(guidance.RendezvousMissionInput(t_s=k / 30.0, v_uav_w_m_s=np.zeros(3),
                                                         p_uav_w_m=np.array([x, 0.0, 10.0])))
            assert out.state == guidance.LandingState.SEARCH
        return np.asarray(out.v_body_m_s)

    np.testing.assert_allclose(search_command(0.0), 0.0)  # off: a zero-velocity hover
    v = search_command(1.0)  # 3 m from the hold point, capped at 1.5 m/s back towards it
    assert v[0] == pytest.approx(-1.5) and abs(v[1]) < 1e-12
    assert not guidance.RendezvousMissionParams(hold_gain_1_s=-1.0).is_valid()


def test_level_servo_points_towards_the_deck():
    e, R_w_cam, R_w_body = _view([2.0, 0.0, 2.5], gimbal_pitch=-0.7)
    c = guidance.compute_level_servo(
        guidance.LevelServoParams(ring_radius_m=0.525), K,
        guidance.LevelServoInput(deck_px=e, R_w_cam=R_w_cam, R_w_body=R_w_body))
    assert c.ok and c.v_body_m_s[0] > 0.0 and c.v_body_m_s[2] > 0.0
