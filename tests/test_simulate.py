"""Walking: the normal gait converges to a human-like period; impossible gaits fail with a status."""

import json
import subprocess
import sys

import numpy as np
import pytest

from pathogait.control.constraints import GaitParameters
from pathogait.engine.options import SimulationOptions
from pathogait.engine.results import Status
from pathogait.engine.walk import simulate
from pathogait.physics.model import BipedParameters, point_position


@pytest.fixture(scope="module")
def normal_walk():
    return simulate(options=SimulationOptions(max_steps=20, stop_on_convergence=False))


def test_normal_gait_walks_twenty_steps_and_converges(normal_walk):
    r = normal_walk
    assert r.status is Status.WALKING_CONVERGED and r.converged
    assert len(r.steps) == 20
    period = r.steps[-1].duration_s
    assert 0.5 < period < 0.7
    # legs alternate and the steady step is symmetric (period-1 in the relabelled state)
    assert [s.stance_side for s in r.steps[:4]] == ["right", "left", "right", "left"]
    assert r.steps[-1].duration_s == pytest.approx(r.steps[-2].duration_s, abs=1e-6)


def test_each_impact_is_physical(normal_walk):
    for s in normal_walk.steps:
        assert s.impulse_ns[1] > 0
        assert s.trailing_lift_off_m_s > 0
        assert s.energy_after_j < s.energy_before_j
        assert s.min_normal_force_n > 0


def test_first_step_tracks_constraints_exactly(normal_walk):
    # the walk starts on the constraint manifold, so the first step has (numerically) zero tracking error
    assert max(normal_walk.steps[0].max_tracking_error) < 1e-5
    assert normal_walk.steps[0].step_length_m == pytest.approx(0.8, abs=1e-4)
    assert normal_walk.steps[0].duration_s == pytest.approx(0.8 / 1.4, abs=1e-4)


def test_trajectory_is_dense_and_finite(normal_walk):
    tr = normal_walk.trajectory
    assert np.all(np.isfinite(tr.q)) and np.all(np.isfinite(tr.torque_applied))
    assert np.all(np.diff(tr.t) >= 0)
    # every step ends with the swing tip on the ground
    params = BipedParameters()
    for i in np.flatnonzero(np.diff(tr.step)):
        assert point_position(params.points["swing_tip"], tr.q[i])[1] == pytest.approx(0, abs=1e-8)
    assert np.all(tr.grf[:, 1] > 0)


def test_ground_reaction_matches_total_force_balance(normal_walk):
    # over a periodic step the vertical momentum returns to its start: ∫Fy dt + impulse = m g T
    params = BipedParameters()
    tr = normal_walk.trajectory
    step = normal_walk.steps[-1]
    m = tr.step == step.index
    mean_fy = np.trapezoid(tr.grf[m, 1], tr.t[m]) / step.duration_s
    expected = params.total_mass_kg * params.gravity_m_s2 - step.impulse_ns[1] / step.duration_s
    assert mean_fy == pytest.approx(expected, rel=2e-3)


def test_impossible_clearance_returns_failure_not_exception():
    r = simulate(GaitParameters(clearance_m=0.8), options=SimulationOptions(max_steps=5))
    assert r.status in (Status.FAILED, Status.FELL)
    assert r.failure is not None and r.failure.step == 1
    assert r.failure.cause in r.message or r.failure.message in r.message


def test_too_long_step_is_infeasible():
    r = simulate(GaitParameters(step_length_m=1.6, step_length_reading="foot_separation"),
                 options=SimulationOptions(max_steps=3))
    assert not r.walking and r.failure is not None


def test_cli_simulate_json():
    out = subprocess.run([sys.executable, "-m", "pathogait.cli", "simulate", "--json", "--steps", "6"],
                         capture_output=True, text=True, check=True)
    data = json.loads(out.stdout)
    for key in ("status", "message", "converged", "steps", "step_period_s", "cadence_steps_per_min",
                "speed_m_s", "step_length_m"):
        assert key in data
    assert data["status"].startswith("walking")
    assert len(data["steps"]) == 6 and "duration_s" in data["steps"][0]
    assert data["gait"]["step_length_reading"] == "foot_separation"
    assert data["cadence_steps_per_min"] == pytest.approx(60 / data["step_period_s"])


def test_cli_rejects_bad_input_naming_the_field():
    out = subprocess.run([sys.executable, "-m", "pathogait.cli", "simulate", "--speed", "nan"],
                         capture_output=True, text=True)
    assert out.returncode == 2 and "speed_m_s" in out.stderr
