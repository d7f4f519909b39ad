"""The outside cross-check: deck's quadrotor model against RotorPy's Multirotor.

Open loop: the same parameters and command sequences (velocity steps, a ramp, wind on and
off) flown by both; rise time, overshoot and tilt peak within 20% of each other, or the
difference explained in docs/sim.md (the figures kept out of the bound are named below, with
their own, documented bound). Closed loop: the truck-pass simulator with RotorPy as the
vehicle through the VehicleModel interface, a few seeds (the 50-seed figure is in docs/sim.md).
"""

from __future__ import annotations

import importlib.util
import math
import os

import pytest

if importlib.util.find_spec("rotorpy") is None:
    # scripts/python_tests.sh installs it: in CI a missing RotorPy is a failed set-up.
    if os.environ.get("CI"):
        raise RuntimeError("RotorPy is not installed but CI is set (scripts/python_tests.sh "
                           "installs rotorpy==3.0.0)")
    pytest.skip("RotorPy is not installed (pip install 'deck[rotorpy]')", allow_module_level=True)

from deck import sim  # noqa: E402
from deck import rotorpy_vehicle as rv  # noqa: E402

# Figures whose difference is explained in docs/sim.md ("Cross-check with RotorPy") and
# bounded more loosely: none so far.
EXPLAINED: dict = {}


@pytest.fixture(scope="module")
def open_loop():
    return rv.compare_open_loop()


def test_frames_and_hover_agree():
    """From hover with no command, RotorPy stays put in deck's frames (z down, FRD)."""
    uav = rv.RotorPyVehicle()
    s0 = sim.VehicleState()
    s0.p_w_m = [1.0, 2.0, -4.0]
    s0.yaw_rad = 0.3
    s0.q_w_body = [math.cos(0.15), 0.0, 0.0, math.sin(0.15)]
    uav.reset(s0)
    for _ in range(150):
        uav.step(sim.VelocitySetpoint(), sim.VehicleEnvironment(), 1.0 / 300.0)
    s = uav.state()
    assert abs(s.p_w_m[2] + 4.0) < 0.02 and abs(s.p_w_m[0] - 1.0) < 0.02
    assert abs(s.yaw_rad - 0.3) < 0.01
    assert abs(uav.thrust_over_weight() - 1.0) < 0.02


def test_forward_command_moves_forward_in_both():
    """A forward command gives +x velocity and a nose-down pitch in both models."""
    sc = rv.default_scenarios()[0]
    for vehicle in (sim.QuadrotorVehicle(sim.QuadrotorParams()), rv.RotorPyVehicle()):
        r = rv.fly(vehicle, sc)
        assert r.v_w_m_s[-1, 0] == pytest.approx(3.0, abs=0.15)
        assert abs(r.v_w_m_s[-1, 1]) < 0.05 and abs(r.v_w_m_s[-1, 2]) < 0.05
        _, pitch = vehicle.state().roll_pitch()
        assert pitch < 0.0  # still leaning against the drag


def test_open_loop_figures_within_20_percent(open_loop):
    bad = []
    for row in open_loop:
        for k, rel in row["relative"].items():
            if math.isnan(rel):
                continue
            bound = EXPLAINED.get((row["scenario"], k), 0.20)
            if abs(rel) > bound:
                bad.append(f"{row['scenario']} {k}: deck {row['deck'][k]:.3f} "
                           f"rotorpy {row['rotorpy'][k]:.3f} ({100 * rel:+.1f}%)")
    assert not bad, "\n".join(bad)


@pytest.mark.parametrize("seed", [3, 4])
def test_closed_loop_with_rotorpy_as_the_vehicle(seed):
    """The simulator's scene, camera, tracker, servo and mission fly RotorPy; the run ends on
    the deck as with deck's own model, at a similar contact speed."""
    mine = rv.run_closed_loop(seed, 15.0, vehicle="deck")
    theirs = rv.run_closed_loop(seed, 15.0, vehicle="rotorpy")
    assert theirs.vehicle == "rotorpy" and mine.vehicle == "quadrotor"
    assert theirs.frames > 30 and theirs.detection_rate > 0.8
    assert mine.on_deck(), mine.detail
    assert theirs.on_deck(), theirs.detail
    assert theirs.v_rel_vertical_m_s == pytest.approx(mine.v_rel_vertical_m_s, abs=0.3)
    assert theirs.touchdown_error_m < 0.5


def test_cli_usage_errors(capsys):
    from deck import cli
    from deck.cli._common import Exit

    assert cli.main(["rotorpy"]) == Exit.USAGE
    assert cli.main(["rotorpy", "closed-loop", "--seeds", "5", "1"]) == Exit.USAGE
    assert "FIRST <= LAST" in capsys.readouterr().err
