"""The compact time series of a result: the ground reaction of every walk and the timeline of a failure,
cross-checked against the step summaries, the failure and the stick-figure geometry."""

from __future__ import annotations

from dataclasses import replace

import numpy as np
import pytest

from pathogait.analysis.timeline import MAX_SAMPLES, failure_timeline, ground_reaction
from pathogait.clinical.cycle import ANGLES, MOMENTS, both_legs
from pathogait.control.constraints import GaitParameters
from pathogait.engine.options import SimulationOptions
from pathogait.engine.results import Status
from pathogait.engine.walk import simulate
from pathogait.physics.model import BipedParameters, positions


@pytest.fixture(scope="module")
def walk():
    return simulate(GaitParameters(), options=SimulationOptions(max_steps=6))


@pytest.fixture(scope="module")
def failure():
    """A 0.5 m swing-tip parabola cannot be walked: the walk stops during its first steps."""
    return simulate(GaitParameters(clearance_m=0.5), options=SimulationOptions(max_steps=6))


def test_ground_reaction_keeps_the_smallest_normal_force_and_the_walk_span(walk):
    g = ground_reaction(walk)
    assert len(g["time_s"]) <= MAX_SAMPLES + 2
    assert min(g["normal_n"]) == pytest.approx(min(s.min_normal_force_n for s in walk.steps), abs=0.01)
    assert g["time_s"][0] == pytest.approx(walk.trajectory.t[0]) and g["time_s"][-1] == pytest.approx(
        walk.trajectory.t[-1], abs=1e-4)
    assert np.all(np.diff(g["time_s"]) >= 0) and set(g["step"]) == set(range(len(walk.steps)))
    assert len(g["normal_n"]) == len(g["tangential_n"]) == len(g["step"]) == len(g["time_s"])


def test_a_walking_result_has_no_failure_timeline(walk):
    assert walk.walking and failure_timeline(walk, "right") is None


def test_failure_timeline_ends_at_the_failure(failure):
    assert not failure.walking and failure.failure is not None
    t = failure_timeline(failure, "right")
    assert t["failure_time_s"] == failure.failure.time_s
    assert t["time_s"][-1] == pytest.approx(failure.trajectory.t[-1], abs=1e-4)
    assert t["time_s"][-1] <= failure.failure.time_s + 1e-9
    n = len(t["time_s"])
    assert all(len(t[key]) == n for key in ANGLES + MOMENTS)
    assert all(np.isfinite(t[key]).all() for key in ANGLES + MOMENTS)


def test_failure_timeline_geometry_and_angles_match_the_model(failure):
    t = failure_timeline(failure, "right")
    tr = failure.trajectory
    q0 = tr.q[0]
    expected = positions(q0, BipedParameters())
    for name in ("hip", "torso_top", "swing_tip"):
        assert t["points"][name]["x"][0] == pytest.approx(expected[name][0], abs=1e-4)
        assert t["points"][name]["y"][0] == pytest.approx(expected[name][1], abs=1e-4)
    # stance knee flexion is q2 in degrees (docs/design.md §5) while the right leg is in stance
    assert tr.stance_side[0] == "right"
    assert t["knee_flexion_deg"][0] == pytest.approx(np.degrees(q0[1]), abs=1e-3)


def test_timeline_curves_agree_with_the_gait_cycle_of_the_same_walk(walk):
    """On a walk with a cycle, the same conversion as the cycle: the knee angle at the cycle's first sample."""
    cycle = both_legs(walk, "right")["right"]
    t = failure_timeline(replace(walk, status=Status.FAILED), "right")
    k = cycle.steps[0]
    start = walk.trajectory.t[walk.trajectory.step == k][0]
    i = t["step"].index(k) + 3  # a few samples into the cycle's stance step
    pct = 100 * (t["time_s"][i] - start) / cycle.duration_s
    assert t["knee_flexion_deg"][i] == pytest.approx(np.interp(pct, np.linspace(0, 100, 101),
                                                                 cycle.curves["knee_flexion_deg"]), abs=0.5)
