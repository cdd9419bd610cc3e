"""The contact models: pinned walks on where unilateral contact fails, and the contact block's numbers are the
trajectory's own ground reaction (cross-checked by momentum balance and by an independent recount)."""

import numpy as np
import pytest

from pathogait.analysis.analyse import analyse, pathology_for
from pathogait.analysis.normal import normal_walk
from pathogait.analysis.request import AnalysisRequest
from pathogait.control.constraints import GaitParameters
from pathogait.control.sliding_mode import ControllerGains
from pathogait.engine.contact import CONTACT_MODELS, contact_block
from pathogait.engine.options import SimulationOptions
from pathogait.engine.results import Failure, SimulationResult, Status, Trajectory
from pathogait.engine.walk import simulate
from pathogait.errors import PathogaitError
from pathogait.physics import dynamics
from pathogait.physics.model import BipedParameters, point_jacobian, point_jacobian_rate

PARAMS = BipedParameters()
STEPS = 12


def _walk(preset: str, contact: str, steps: int = STEPS):
    request = AnalysisRequest(preset=preset, max_steps=steps, contact=contact)
    normal = normal_walk(request.gait, request.gains, steps, contact)
    return simulate(request.gait, modifier=pathology_for(request, normal), gains=request.gains,
                    options=SimulationOptions(max_steps=steps, contact=contact))


@pytest.fixture(scope="module")
def polio():
    """Poliomyelitis at 100 % under the default controller: the ground must pull the pinned foot at times."""
    return {contact: _walk("poliomyelitis", contact) for contact in CONTACT_MODELS}


def test_pinned_walks_on_where_unilateral_contact_ends_the_walk_at_the_first_violation(polio):
    pinned, unilateral = polio["pinned"], polio["unilateral"]
    block = contact_block(pinned, "pinned")
    assert pinned.walking and block["violated"] and block["min_normal_force_n"] < 0
    first = block["first_violation"]
    assert unilateral.status.value == "failed" and unilateral.failure.cause == "flight"
    assert unilateral.failure.step == first["step"]
    # identical physics until the unilateral walk stops: same samples, same steps
    n = len(unilateral.trajectory.t)
    np.testing.assert_array_equal(unilateral.trajectory.q, pinned.trajectory.q[:n])
    assert unilateral.steps == pinned.steps[:len(unilateral.steps)]
    assert contact_block(unilateral, "unilateral")["first_violation"] == first


def test_ground_reaction_is_newtons_law_on_the_centre_of_mass_of_the_stored_motion(polio):
    """F = m (a_com + g ŷ) with a_com = J q̈ + J̇ q̇ and q̈ from the readable dynamics under the stored applied
    torque, sample by sample (independent of the engine that computed Trajectory.grf)."""
    tr = polio["pinned"].trajectory
    m, g, com = PARAMS.total_mass_kg, PARAMS.gravity_m_s2, PARAMS.com_total
    for q, dq, torque, f in list(zip(tr.q, tr.dq, tr.torque_applied, tr.grf))[::7]:
        ddq = dynamics.forward_dynamics(q, dq, torque, PARAMS)
        a = point_jacobian(com, q) @ ddq + point_jacobian_rate(com, q, dq) @ dq
        np.testing.assert_allclose(f, m * a + [0.0, m * g], rtol=1e-6, atol=1e-6 * m * g)


def _recount(tr):
    """The contact numbers recomputed step by step with numpy's trapezoid rule (no shared code)."""
    negative = above = total = 0.0
    ratios = []
    for k in np.unique(tr.step):
        i = tr.step == k
        t, fx, fy = tr.t[i], tr.grf[i, 0], tr.grf[i, 1]
        ratio = np.array([abs(a) / b if b > 0 else 0.0 for a, b in zip(fx, fy)])
        ratios.append(ratio.max())
        negative += np.trapezoid((fy < 0).astype(float), t)
        above += np.trapezoid((ratio > 1).astype(float), t)
        total += t[-1] - t[0]
    below = np.flatnonzero(tr.grf[:, 1] < 0)
    first = None if not below.size else {"step": int(tr.step[below[0]]) + 1, "time_s": float(tr.t[below[0]])}
    return {"min_normal_force_n": float(min(tr.grf[:, 1])), "negative_normal_share_pct": 100 * negative / total,
            "max_friction_ratio": float(max(ratios)), "friction_above_1_share_pct": 100 * above / total,
            "first_violation": first}


@pytest.mark.parametrize("contact", CONTACT_MODELS)
def test_contact_block_matches_an_independent_count_from_the_trajectory(polio, contact):
    result = polio[contact]
    block = contact_block(result, contact)
    expected = _recount(result.trajectory)
    assert block["model"] == contact and block["violated"] is (expected["first_violation"] is not None)
    assert block["first_violation"] == expected.pop("first_violation")
    for key, value in expected.items():
        assert block[key] == pytest.approx(value, rel=1e-9, abs=1e-9), key
    assert 0 < block["negative_normal_share_pct"] < 100


def test_the_analysis_carries_the_contact_block_and_each_step_its_ground_numbers():
    out = analyse(AnalysisRequest(preset="poliomyelitis", max_steps=STEPS))
    block = out["contact"]
    assert set(block) == {"model", "violated", "min_normal_force_n", "negative_normal_share_pct",
                          "first_violation", "max_friction_ratio", "friction_above_1_share_pct"}
    assert block["model"] == "pinned" and block["violated"]
    assert block["min_normal_force_n"] == pytest.approx(min(s["min_normal_force_n"] for s in out["steps"]))
    assert block["max_friction_ratio"] == pytest.approx(max(s["max_friction_ratio"] for s in out["steps"]))


def test_the_normal_gait_never_needs_a_pulling_ground_and_is_the_same_under_both_models():
    a, b = (simulate(options=SimulationOptions(max_steps=STEPS, contact=c)) for c in CONTACT_MODELS)
    for result, contact in ((a, "pinned"), (b, "unilateral")):
        block = contact_block(result, contact)
        assert not block["violated"] and block["negative_normal_share_pct"] == 0 and block["min_normal_force_n"] > 100
    np.testing.assert_array_equal(a.trajectory.q, b.trajectory.q)
    assert a.status == b.status and a.steps == b.steps


def test_a_walk_that_never_started_reports_no_numbers():
    empty = Trajectory(np.empty(0), np.empty(0, int), np.empty(0, "<U5"), *(np.empty((0, 5)),) * 4,
                       np.empty((0, 2)))
    result = SimulationResult(Status.FAILED, "no posture", GaitParameters(), (), empty, False, None,
                              Failure("infeasible", 0, 0.0, "no posture"))
    block = contact_block(result, "pinned")
    assert block == {"model": "pinned", "violated": False, "first_violation": None, "min_normal_force_n": None,
                     "negative_normal_share_pct": None, "max_friction_ratio": None,
                     "friction_above_1_share_pct": None}


def test_an_unknown_contact_model_is_refused_by_name():
    with pytest.raises(PathogaitError, match="contact"):
        SimulationOptions(contact="sticky")
    with pytest.raises(PathogaitError, match="model.contact"):
        AnalysisRequest(contact="sticky")
    with pytest.raises(PathogaitError, match="gains.lam"):
        ControllerGains(lam=(10.0, 10.0, 10.0, 1000.0))
