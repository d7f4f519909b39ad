"""deck.sim bindings: seeded truck passes are deterministic, Monte Carlo is job-independent."""

from __future__ import annotations

import numpy as np
import pytest

from deck import mission, sim

SEED = 7
# Measured wall time: the only field that is not a function of (params, seed).
WALL = "mean_pipeline_ms"


def scored(r: sim.RunResult) -> dict:
    d = r.to_dict()
    d.pop(WALL)
    return d


@pytest.fixture(scope="module")
def params():
    p = sim.ScenarioParams.for_speed(15.0)
    assert p.is_valid(), p.why_invalid()
    return p


@pytest.fixture(scope="module")
def run(params):
    return sim.run_truck_pass(params, SEED)


def test_params_defaults_and_nested_edit():
    p = sim.ScenarioParams.default()
    assert p.truck.speed_kmh == pytest.approx(15.0)
    p.truck.speed_kmh = 30.0
    p.pipeline.use_tracker = False
    assert p.truck.speed_kmh == 30.0 and not p.pipeline.use_tracker
    assert sim.ScenarioParams.for_speed(5.0).truck.speed_kmh == pytest.approx(5.0)
    assert "ScenarioParams(road=RoadParams(" in repr(p)
    d = p.to_dict()
    assert d["truck"]["speed_kmh"] == 30.0
    assert sim.ScenarioParams(**d) == p


def test_one_run_has_a_defined_outcome(run):
    assert run.seed == SEED
    assert run.outcome in (sim.Outcome.LANDED, sim.Outcome.ABORTED, sim.Outcome.MISSED,
                           sim.Outcome.TIMEOUT)
    assert isinstance(run.final_state, mission.MissionState)
    assert run.frames > 0 and 0.0 <= run.detection_rate <= 1.0
    if run.outcome == sim.Outcome.LANDED:
        assert run.landed() and run.time_to_land_s > 0.0
        assert 0.0 <= run.touchdown_error_m < 1.0
    assert "RunResult(seed=7, outcome=" in repr(run)


def test_run_repeats_identically_and_trace_matches(params, run):
    r2, trace = sim.run_truck_pass_traced(params, SEED, sample_every=10)
    assert scored(r2) == scored(run)
    n, m = len(trace.t_s), len(trace.frame_t_s)
    assert n > 10 and m == run.frames and len(trace) == n
    assert trace.uav_w.shape == (n, 3) and trace.deck_w.shape == (n, 3)
    assert trace.state.shape == (n,) and trace.uav_in_deck_m.shape == (m, 3)
    assert trace.servo_ok.dtype == np.bool_
    assert np.all(np.diff(trace.t_s) > 0) and trace.t_s[-1] <= run.t_end_s + 1e-9
    assert trace.uav_w[0, 2] < 0.0  # z down: the UAV starts above the ground
    assert set(trace.to_dict()) >= {"t_s", "uav_w", "deck_w", "frame_t_s"}
    assert repr(trace) == f"Trace(samples={n}, frames={m})"


def test_monte_carlo_independent_of_jobs(params, run):
    one = sim.run_monte_carlo(params, SEED, 2, jobs=1)
    two = sim.run_monte_carlo(params, SEED, 2, jobs=2)
    assert [r.seed for r in one] == [SEED, SEED + 1]
    assert [scored(r) for r in one] == [scored(r) for r in two]
    assert scored(one[0]) == scored(run)
    s = sim.summarize(one)
    assert s.runs == 2 and s.landed + s.aborted + s.missed + s.timeout == 2
    assert sum(c for _, c in s.by_detail) == 2
    assert s.to_dict()["runs"] == 2


def test_bad_params_raise_value_error_naming_the_field(params):
    p = sim.ScenarioParams.default()
    p.truck.speed_kmh = -1.0
    assert not p.is_valid() and "speed_kmh" in p.why_invalid()
    with pytest.raises(ValueError, match="speed_kmh"):
        sim.run_truck_pass(p, 1)
    with pytest.raises(ValueError, match="speed_kmh"):
        sim.run_monte_carlo(p, 1, 2, jobs=2)
    q = sim.ScenarioParams.default()
    q.physics_dt_s = 0.5
    with pytest.raises(ValueError, match="physics_dt_s"):
        sim.run_truck_pass_traced(q, 1)
    with pytest.raises(ValueError, match="runs"):
        sim.run_monte_carlo(params, 1, 0)
    with pytest.raises(ValueError, match="sample_every"):
        sim.run_truck_pass_traced(params, 1, sample_every=0)
