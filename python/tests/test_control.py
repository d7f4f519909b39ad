"""deck.servo and deck.mission bindings: IBVS at and off the landing pose, gimbal, mission."""

from __future__ import annotations

import math

import numpy as np
import pytest

import deck
from deck import mission, servo

K = deck.CameraIntrinsics(380.0, 380.0, 320.0, 180.0, 640, 360)


def test_ibvs_zero_error_at_landing_pose():
    ibvs = servo.Ibvs(servo.IbvsParams(), K)
    s_star = ibvs.desired_ellipse()
    assert ibvs.feature_dim() == 10 and ibvs.desired_features().shape == (10,)
    cmd = ibvs.compute(servo.IbvsInput(deck_px=s_star, gimbal=servo.IbvsParams().landing_gimbal))
    assert cmd.ok() and cmd.status == servo.ServoStatus.OK
    assert cmd.error_norm == pytest.approx(0.0, abs=1e-9)
    assert np.allclose(cmd.cmd.v_body_m_s, 0.0, atol=1e-9)


def test_ibvs_descends_towards_a_small_deck():
    ibvs = servo.Ibvs(servo.IbvsParams(), K)
    far = deck.Ellipse(320.0, 180.0, 20.0, 20.0, 0.0)  # far below: small ring in the centre
    cmd = ibvs.compute(servo.IbvsInput(deck_px=far, gimbal=servo.IbvsParams().landing_gimbal))
    assert cmd.ok()
    assert cmd.cmd.v_body_m_s[2] > 0.0  # z down: descend


def test_ibvs_bad_input_status_and_bad_params():
    ibvs = servo.Ibvs(servo.IbvsParams(), K)
    cmd = ibvs.compute(servo.IbvsInput(deck_px=deck.Ellipse(1, 1, -1, 1, 0)))
    assert not cmd.ok() and cmd.status == servo.ServoStatus.INVALID_ELLIPSE
    with pytest.raises(ValueError, match="Ibvs"):
        servo.Ibvs(servo.IbvsParams(lam=-1.0), K)


def test_frames_and_projection():
    g = servo.GimbalAngles(0.0, -math.pi / 2, 0.0)
    R = servo.body_from_camera_rotation(g)
    assert R.shape == (3, 3)
    np.testing.assert_allclose(R @ R.T, np.eye(3), atol=1e-12)
    T = servo.body_from_camera(g, [0.1, 0.0, 0.1])
    assert T.matrix().shape == (4, 4)
    assert servo.Pose3.from_matrix(T.matrix()) == T
    assert servo.camera_from_body_twist(T).shape == (6, 6)
    T_cam_deck = servo.Pose3(t=[0.0, 0.0, 5.0])
    e = servo.project_circle(K, T_cam_deck, 0.6)
    assert e is not None and e.a == pytest.approx(380.0 * 0.6 / 5.0, rel=1e-6)
    assert servo.five_point_features(e, K).shape == (10,)


def test_gimbal_and_saturate():
    gc = servo.GimbalController(servo.GimbalParams(), K)
    c = gc.compute(deck.Ellipse(320.0, 300.0, 20.0, 20.0, 0.0), -0.5, 1 / 30)
    assert c.ok and c.pitch_rate_rad_s < 0.0  # deck below the desired row: pitch down
    v, changed = servo.saturate(servo.VelocityLimits(), servo.BodyVelocity([30.0, 0.0, 0.0], 0.0))
    assert changed and v.v_body_m_s[0] == pytest.approx(17.0)


def test_laser_trigger_and_mission():
    det = mission.PassingVehicleDetector(mission.LaserParams())
    ev = None
    for i in range(20):
        r = 10.0 if i < 10 else 8.5
        ev = det.update(mission.LaserReading(t_s=i * 0.02, range_m=[r, r, r]))
    assert ev.triggered and ev.drop_m == pytest.approx(1.5)
    m = mission.Mission()
    out = m.step(mission.MissionInput(t_s=0.0, altitude_m=5.0, nadir_range_m=5.0))
    assert out.state == mission.MissionState.HOVER
    out = m.step(mission.MissionInput(t_s=0.05, altitude_m=5.0, nadir_range_m=3.5,
                                      laser_triggered=True))
    assert out.state == mission.MissionState.TRIGGERED and out.transitioned
    assert mission.compute_catch_up_time(mission.MissionParams(), 5.0) > 0.0
    behind = mission.MissionParams(deck_ahead_at_trigger_m=-2.2)
    assert mission.compute_catch_up_hold(behind, 5.0 / 3.6) > 0.0  # slow vehicle, deck behind
    assert mission.compute_catch_up_hold(mission.MissionParams(), 50.0 / 3.6) == 0.0
    assert out.t_redetect_armed_s == -1.0 and np.isnan(mission.MissionInput().v_uav_body_m_s[0])
    with pytest.raises(ValueError, match="MissionParams"):
        mission.Mission(mission.MissionParams(accel_m_s2=-1.0))


def test_synth_render_is_seeded():
    s = deck.synth.Synthesizer(deck.synth.SynthParams(seed=5, frames=3))
    a, b = s.render(1), s.render(1)
    np.testing.assert_array_equal(a.image, b.image)
    assert a.truth == b.truth
    with pytest.raises(IndexError):
        s.render(3)
    flat = deck.synth.render_deck_pattern(size_px=64)
    assert flat.shape == (64, 64) and flat.dtype == np.uint8
