"""Each preset at its paper severity: status, what the muscles delivered, and the paper's claims that hold.

Under the default assumptions (pinned stance foot, Λ = 30 1/s; docs/assumptions.md) and, pinned as well, under
the assumptions before it (unilateral contact, Λ = 10 1/s: ``BEFORE``).
"""

import numpy as np
import pytest

from pathogait.analysis.analyse import analyse, pathology_for
from pathogait.analysis.normal import normal_walk
from pathogait.analysis.request import AnalysisRequest
from pathogait.analysis.sweep import sweep
from pathogait.clinical.pathology import classify
from pathogait.control.sliding_mode import ControllerGains
from pathogait.engine.options import SimulationOptions
from pathogait.engine.walk import simulate
from pathogait.paper.claims import REPRODUCED, evaluate

STEPS = 20
#: The assumptions before the default of docs/assumptions.md: unilateral contact, Λ = 10 1/s.
BEFORE = {"contact": "unilateral", "gains": ControllerGains(lam=(10.0,) * 4)}


@pytest.fixture(scope="module")
def cases():
    runs = {"normal": ("normal", 100), "myelodysplasia": ("myelodysplasia", 100),
            "poliomyelitis": ("poliomyelitis", 50)}
    return {name: analyse(AnalysisRequest(preset=p, severity_pct=s, max_steps=STEPS)) for name, (p, s) in runs.items()}


def test_myelodysplasia_walks_with_quicker_steps(cases):
    myelo, normal = cases["myelodysplasia"], cases["normal"]
    assert myelo["status"] == "walking-converged"
    # weak hip extensors and soleus: the model walks with quicker, slightly shorter-cycle steps
    assert myelo["spatiotemporal"]["step_time_s"] < normal["spatiotemporal"]["step_time_s"] - 0.01
    assert myelo["comparison"]["model_normal"]["sagittal_gps"] > 0.5


def test_weak_muscles_deliver_their_fraction_of_the_command():
    request = AnalysisRequest(preset="myelodysplasia", severity_pct=100, max_steps=3)
    normal = normal_walk(request.gait, request.gains, request.max_steps)
    result = simulate(modifier=pathology_for(request, normal), options=SimulationOptions(max_steps=3))
    tr = result.trajectory
    checked = 0
    for t_cmd, t_app, side in zip(tr.torque_commanded, tr.torque_applied, tr.stance_side):
        for i in range(5):
            joint, action, _ = classify(i, t_cmd[i], side)
            kept = {("hip", "extensor"): 0.25, ("ankle", "extensor"): 0.90}.get((joint, action), 1.0)
            assert t_app[i] == pytest.approx(kept * t_cmd[i], abs=1e-9)
            checked += kept != 1.0
    assert checked > 100


def test_poliomyelitis_at_half_severity_walks_asymmetrically_with_a_flexed_stance_knee(cases):
    polio = cases["poliomyelitis"]
    assert polio["status"] == "walking-converged" and polio["period_steps"] == 2
    verdicts = {v["key"]: v["verdict"] for v in evaluate(cases)}
    assert verdicts["polio_no_hyperextension"] == REPRODUCED
    cap = polio["pathology"]["modifiers"][0]["max_torque_nm"]
    assert np.max(polio["cycle"]["legs"]["right"]["knee_moment_nm"]) <= cap + 1e-9


def test_poliomyelitis_at_the_paper_severity_fails_and_says_why_under_the_assumptions_before():
    out = analyse(AnalysisRequest(preset="poliomyelitis", severity_pct=100, max_steps=STEPS, **BEFORE))
    assert out["status"] == "failed" and out["failure"]["cause"] == "diverged" and out["failure"]["step"] == 1
    assert out["failure"]["message"] in out["message"]


def test_hyperextension_loses_ground_contact_at_the_end_of_the_first_step_under_the_assumptions_before():
    out = analyse(AnalysisRequest(preset="poliomyelitis_hyperextension", severity_pct=100, max_steps=STEPS,
                                  **BEFORE))
    assert out["status"] == "failed" and out["failure"]["cause"] == "flight" and out["failure"]["step"] == 1
    assert out["contact"]["violated"] and out["contact"]["first_violation"]["step"] == 1
    # nothing is invented for a walk that never completed a cycle
    assert out["cycle"] is None and out["cycle_note"]


@pytest.mark.parametrize("preset", ["poliomyelitis", "poliomyelitis_hyperextension"])
def test_the_polio_presets_walk_at_the_paper_severity_under_the_default_and_say_what_the_ground_did(preset):
    out = analyse(AnalysisRequest(preset=preset, severity_pct=100, max_steps=40))
    assert out["status"] == "walking-converged" and len(out["cycle"]["knee_flexion_deg"]) == 101
    c = out["contact"]
    # the pinned foot was pulled down at times: a walk, and it says so
    assert c["model"] == "pinned" and c["violated"] and c["min_normal_force_n"] < 0
    assert 0 < c["negative_normal_share_pct"] < 50


def test_severity_sweep_finds_the_polio_threshold_under_the_assumptions_before():
    out = sweep(AnalysisRequest(preset="poliomyelitis", max_steps=STEPS, **BEFORE), [0, 50, 100])
    t = out["threshold"]
    assert [p["walking"] for p in out["points"]] == [True, True, False]
    assert 50 <= t["walkable_up_to_pct"] < t["fails_at_pct"] <= 100
    assert t["fails_at_pct"] - t["walkable_up_to_pct"] <= 1
