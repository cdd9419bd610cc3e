"""The whole documented input space, with the real engine: every valid request answers 200 with a declared body.

Seeded (derandomised) and bounded: 40 simulation requests and 8 sweeps of short walks drawn from the request
schema's own ranges (strategies.py), through the API's worker pool.
"""

from __future__ import annotations

from hypothesis import HealthCheck, event, given, settings
from strategies import simulate_bodies, sweep_bodies

from pathogait.api.schemas.simulate import SimulateOut
from pathogait.api.schemas.sweep import SweepOut
from pathogait.clinical.phases import is_empty

SEEDED = dict(deadline=None, derandomize=True, database=None,
              suppress_health_check=[HealthCheck.function_scoped_fixture, HealthCheck.too_slow])


def _check_phases(out: SimulateOut) -> None:
    """Model phases tile 0..100 % with start <= end; an empty one has null deviations and null effort."""
    phases = out.phases.model
    assert phases[0].start_pct == 0.0 and phases[-1].end_pct == 100.0
    for before, after in zip(phases, phases[1:]):
        assert before.end_pct == after.start_pct
    for phase in phases:
        assert phase.start_pct <= phase.end_pct
        if not is_empty((phase.start_pct, phase.end_pct)):
            continue
        event(f"empty model phase {phase.name}")
        for leg in out.effort.values():
            windows = [getattr(joint, phase.name).model_dump() for joint in leg.values()]
            assert all(value is None for window in windows for value in window.values())
        normal = out.comparison.model_normal
        if normal is not None:
            assert all(j.phases[phase.name].mean_deviation is None for j in normal.joints.values())
            assert any(phase.name in note for note in normal.notes)


def _answer(client, path: str, body: dict, model):
    """The 200 answer to ``body``, validated against the declared response ``model``."""
    r = client.post(path, json=body)
    assert r.status_code == 200, (body, r.text)
    return model.model_validate_json(r.content)


@settings(max_examples=40, **SEEDED)
@given(body=simulate_bodies())
def test_every_valid_simulation_answers_200_with_a_declared_body(client, body):
    out = _answer(client, "/api/simulate", body, SimulateOut)
    event(f"status {out.status}")  # pytest --hypothesis-show-statistics lists what the examples covered
    event("pathology not defined" if out.pathology is None else "with a cycle" if out.cycle else "no cycle")
    assert (out.input.preset, out.input.side, out.input.reference, out.input.hip, out.input.max_steps) == (
        body["pathology"]["preset"], body["pathology"]["side"], body["reference"], body["hip"], body["max_steps"])
    assert (out.cycle is None) == (out.cycle_note is not None) or not out.status.startswith("walking")
    assert (out.pathology is None) == (out.pathology_note is not None)
    if out.phases is not None:
        _check_phases(out)


@settings(max_examples=8, **SEEDED)
@given(body=sweep_bodies())
def test_every_valid_sweep_answers_200_with_a_declared_body(client, body):
    out = _answer(client, "/api/sweep", body, SweepOut)
    assert [p.severity_pct for p in out.points] == sorted(set(body["severities"]))
