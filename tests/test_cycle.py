"""Gait-cycle normalisation, clinical conventions, phases, spatiotemporal parameters and effort."""

import numpy as np
import pytest

from pathogait.clinical.cycle import ANGLES, PERCENT, leg_cycle
from pathogait.clinical.effort import effort
from pathogait.clinical.phases import RANCHO_PHASES, model_phases
from pathogait.clinical.spatiotemporal import spatiotemporal
from pathogait.control.constraints import GaitParameters
from pathogait.engine.options import SimulationOptions
from pathogait.engine.results import SimulationResult, Status, StepSummary, Trajectory
from pathogait.engine.walk import simulate


def _synthetic(durations, q_of_t, torque_of_t=lambda k, t: np.zeros((len(t), 5))):
    """A hand-made walk whose step k has q = q_of_t(k, t): right, left, right, ... in stance."""
    steps, parts, t0 = [], [], 0.0
    for k, d in enumerate(durations):
        side = "right" if k % 2 == 0 else "left"
        t = np.linspace(0, d, 301)
        q = q_of_t(k, t)
        parts.append(dict(t=t + t0, step=np.full(len(t), k), stance_side=np.full(len(t), side), q=q,
                          dq=np.gradient(q, t, axis=0), torque_commanded=torque_of_t(k, t),
                          torque_applied=torque_of_t(k, t), grf=np.ones((len(t), 2))))
        steps.append(StepSummary(k, side, d, 0.5 + 0.1 * k, 0.5 / d, (0, 1), 0.1, 1, 0.5, (0,) * 4, (0,) * 5, 1, 0))
        t0 += d
    traj = Trajectory(**{key: np.concatenate([p[key] for p in parts]) for key in parts[0]})
    return SimulationResult(Status.WALKING_CONVERGED, "synthetic", GaitParameters(), tuple(steps), traj, True, 2)


def test_constants_and_ramps_are_exact():
    # stance step: q3 ramps (hip), q2 constant (knee); swing step: q4 ramps, q5 constant
    def q_of_t(k, t):
        q = np.zeros((len(t), 5))
        q[:, 0] = -0.1
        q[:, 1] = 0.2 if k == 0 else 0.3
        q[:, 2] = 0.5 * t
        q[:, 3] = -0.2 + 1.0 * t
        q[:, 4] = 0.7
        return q

    result = _synthetic([0.6, 0.4, 0.5], q_of_t)
    cycle = leg_cycle(result, "right")
    assert cycle.steps == (0, 1) and cycle.toe_off_pct == pytest.approx(60.0)
    t = PERCENT / 100 * 1.0
    stance, swing = PERCENT <= 60, PERCENT > 60
    hip, knee, ankle = (cycle.curves[k] for k in ANGLES)
    np.testing.assert_allclose(hip[stance], np.degrees(-0.5 * t[stance]), atol=1e-9)
    np.testing.assert_allclose(hip[swing], np.degrees(-0.2 + (t[swing] - 0.6)), atol=1e-9)
    np.testing.assert_allclose(knee[stance], np.degrees(0.2), atol=1e-9)
    np.testing.assert_allclose(knee[swing], np.degrees(0.7), atol=1e-9)
    np.testing.assert_allclose(ankle[stance], np.degrees(0.1), atol=1e-9)
    # the left leg's cycle starts at its own contact (step 1)
    assert leg_cycle(result, "left").steps == (1, 2)


def test_moments_follow_clinical_sign_convention():
    def torque(k, t):
        return np.tile([30.0, -20.0, 15.0, -12.0, -8.0], (len(t), 1))

    result = _synthetic([0.5, 0.5, 0.5], lambda k, t: np.full((len(t), 5), 0.1), torque)
    c = leg_cycle(result, "right").curves
    stance, swing = PERCENT < 50, PERCENT > 50
    # stance: ankle plantarflexor T1 > 0, knee extensor T2 < 0, hip extensor T3 > 0 → all positive
    np.testing.assert_allclose(c["ankle_moment_nm"][stance], 30)
    np.testing.assert_allclose(c["knee_moment_nm"][stance], 20)
    np.testing.assert_allclose(c["hip_moment_nm"][stance], 15)
    # swing: extensor T4 < 0, T5 < 0 → positive; no ankle torque
    np.testing.assert_allclose(c["hip_moment_nm"][swing], 12)
    np.testing.assert_allclose(c["knee_moment_nm"][swing], 8)
    np.testing.assert_allclose(c["ankle_moment_nm"][swing], 0)


def test_effort_of_a_constant_torque():
    def torque(k, t):
        return np.tile([30.0, 0, 0, 0, 0], (len(t), 1))

    def q_of_t(k, t):
        q = np.zeros((len(t), 5))
        q[:, 0] = 0.4 * t  # plantarflexing at 0.4 rad/s during stance
        return q

    cycle = leg_cycle(_synthetic([0.5, 0.5, 0.5], q_of_t, torque), "right")
    ankle = effort(cycle)["ankle"]["cycle"]
    assert ankle["abs_impulse_nms"] == pytest.approx(30 * 0.5, rel=2e-3)
    assert ankle["positive_work_j"] == pytest.approx(30 * 0.4 * 0.5, rel=2e-3)
    assert ankle["rms_nm"] == pytest.approx(30 / np.sqrt(2), rel=2e-3)


@pytest.fixture(scope="module")
def normal_cycle():
    result = simulate(options=SimulationOptions(max_steps=10))
    return result, leg_cycle(result, "right")


def test_periodic_closure_of_angles(normal_cycle):
    _, cycle = normal_cycle
    for key in ANGLES:
        assert cycle.curves[key][-1] == pytest.approx(cycle.curves[key][0], abs=1e-3)


def test_normal_model_events_and_phases(normal_cycle):
    result, cycle = normal_cycle
    ev = cycle.events_pct
    assert ev["toe_off"] == pytest.approx(50, abs=1e-3)
    assert 50 < ev["feet_adjacent"] < ev["tibia_vertical"] < 100
    phases = model_phases(ev)
    assert list(phases) == list(RANCHO_PHASES)
    bounds = [b for a, b in phases.values()]
    starts = [a for a, b in phases.values()]
    assert starts[0] == 0 and bounds[-1] == 100
    assert all(b0 == pytest.approx(a1) for b0, a1 in zip(bounds[:-1], starts[1:]))
    assert phases["PSw"][1] == pytest.approx(ev["toe_off"]) and phases["ISw"][1] == pytest.approx(ev["feet_adjacent"])
    st = spatiotemporal(result, cycle)
    assert st["cadence_steps_per_min"] == pytest.approx(120 / st["stride_time_s"])
    assert st["stance_pct"] == pytest.approx(50, abs=1e-3)
    assert 0.5 < st["step_time_s"] < 0.7


def test_normal_gait_is_human_like(normal_cycle):
    _, cycle = normal_cycle
    hip, knee = cycle.curves["hip_flexion_deg"], cycle.curves["knee_flexion_deg"]
    # hip flexed at contact, extended at toe-off; the knee flexes more in swing than in stance
    assert hip[0] > 20 and hip[50] < -10
    assert np.max(knee[55:]) > np.max(knee[:45]) + 15
