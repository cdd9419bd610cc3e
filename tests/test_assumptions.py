"""The one default set of assumptions (docs/assumptions.md): every preset walks at the paper's severity, and the
sliding-surface slope, switching gain and law leave the normal gait unchanged (s ≡ 0 there)."""

import numpy as np
import pytest

from pathogait.analysis.analyse import analyse
from pathogait.analysis.request import AnalysisRequest
from pathogait.clinical.presets import PRESETS
from pathogait.control.sliding_mode import GAIN_RANGES, ControllerGains
from pathogait.engine.contact import DEFAULT_CONTACT
from pathogait.engine.options import SimulationOptions
from pathogait.engine.walk import simulate
from pathogait.errors import PathogaitError


@pytest.mark.parametrize("gains", [ControllerGains(lam=(10.0,) * 4), ControllerGains(lam=(60.0, 10.0, 200.0, 1.0)),
                                   ControllerGains(k=500.0, boundary=0.01), ControllerGains(law="computed_torque"),
                                   ControllerGains(kd=0.0)])
def test_the_normal_gait_does_not_depend_on_lambda_k_or_the_law(gains):
    """K, Φ, kd and the law drop out exactly (s ≡ 0); Λ multiplies ẽm ≡ 0, so it only damps the integrator's
    own drift from the surface differently: equal within its tolerance (measured 7e-7 rad, 6e-4 N m, against
    0.86 rad and 0.017 s for a change of α)."""
    options = SimulationOptions(max_steps=6)
    default, other = simulate(options=options), simulate(gains=gains, options=options)
    assert other.status == default.status and len(other.steps) == len(default.steps)
    for a, b in zip(other.steps, default.steps):
        assert a.duration_s == pytest.approx(b.duration_s, abs=1e-6)
    np.testing.assert_allclose(other.trajectory.q, default.trajectory.q, atol=1e-5)
    np.testing.assert_allclose(other.trajectory.torque_applied, default.trajectory.torque_applied, atol=1e-2)


def test_alpha_does_change_the_normal_gait():
    """α shapes the decay of the post-impact errors, so it is not free: the cross-check has teeth."""
    options = SimulationOptions(max_steps=6)
    a, b = simulate(options=options), simulate(gains=ControllerGains(alpha=(20.0,) * 5), options=options)
    assert abs(a.steps[-1].duration_s - b.steps[-1].duration_s) > 1e-3


@pytest.mark.parametrize("preset", list(PRESETS))
def test_every_preset_walks_at_the_paper_severity_under_the_default(preset):
    out = analyse(AnalysisRequest(preset=preset, severity_pct=100.0))
    assert out["status"] == "walking-converged", out["message"]
    assert out["input"]["model"]["contact"] == DEFAULT_CONTACT == "pinned"
    assert out["cycle"]["percent"] == list(range(101)) and len(out["cycle"]["hip_moment_nm"]) == 101
    assert out["comparison"]["model_normal"] is not None and out["contact"]["model"] == "pinned"


def test_the_canonical_input_carries_every_gain():
    gains = ControllerGains(alpha=(1.0, 2.0, 3.0, 4.0, 5.0), lam=(6.0, 7.0, 8.0, 9.0), k=11.0, boundary=0.2,
                            law="computed_torque", kd=3.0)
    model = AnalysisRequest(gains=gains, contact="unilateral").canonical()["model"]
    assert model == {"contact": "unilateral", "controller": {"law": "computed_torque", "alpha": [1.0, 2.0, 3.0, 4.0, 5.0],
                                                             "lam": [6.0, 7.0, 8.0, 9.0], "k": 11.0, "boundary": 0.2,
                                                             "kd": 3.0}}
    assert set(model["controller"]) == set(GAIN_RANGES) | {"law"}


@pytest.mark.parametrize("name", list(GAIN_RANGES))
def test_each_gain_is_refused_just_outside_its_range_and_accepted_at_its_ends(name):
    lo, hi = GAIN_RANGES[name]
    size = {"alpha": 5, "lam": 4}.get(name)
    for value in (lo, hi):
        ControllerGains(**{name: (value,) * size if size else value})
    for value in (lo - 1e-3, hi * 1.001, float("nan")):
        with pytest.raises(PathogaitError, match=f"gains.{name}"):
            ControllerGains(**{name: (value,) * size if size else value})
