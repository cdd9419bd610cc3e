"""The cache key holds every input that changes a result, and nothing else.

Changing any leaf of an :class:`AnalysisRequest` (walked through its dataclass fields, so that a field missing
from ``canonical()`` cannot hide) or of a POST /api/simulate or /api/sweep body (walked through its values, so
that a field ``to_core`` drops cannot hide) to another valid value changes the key; spelling out a default does
not.
"""

from __future__ import annotations

import dataclasses
from enum import Enum

import pytest

from pathogait.analysis.request import AnalysisRequest
from pathogait.api.schemas.requests import ModifierIn, SimulateIn, SweepIn
from pathogait.api.services.dispatch import cache_key, sweep_input
from pathogait.clinical.norms import HIP_OPTIONS, list_norms
from pathogait.clinical.pathology import ACTIONS, MuscleModifier
from pathogait.clinical.presets import PRESETS
from pathogait.control.sliding_mode import LAWS
from pathogait.engine.contact import CONTACT_MODELS
from pathogait.vocabulary import JOINTS, SIDES

#: The valid values of every string leaf, by field name (a new string field must be added here).
CHOICES = {"preset": tuple(PRESETS), "side": SIDES, "hip": HIP_OPTIONS, "law": LAWS, "contact": CONTACT_MODELS, "joint": JOINTS,
           "action": ACTIONS, "reference": tuple(r["id"] for r in list_norms())}

#: A request with a value in every field, including one custom modifier with both a strength and a cap.
BASE = AnalysisRequest(preset="poliomyelitis", severity_pct=50.0, side="left", max_steps=12,
                       custom=(MuscleModifier("knee", "flexor", "right", strength=0.5, max_torque_nm=30.0),))


def other(name: str, value):
    """Another valid value of the leaf ``name`` (the numbers stay inside every documented range)."""
    if isinstance(value, Enum):
        return next(v for v in type(value) if v is not value)
    if isinstance(value, bool):
        raise AssertionError(f"no rule for the boolean field {name}")
    if isinstance(value, str):
        assert name in CHOICES, f"no valid alternative known for the string field {name!r}"
        return next(v for v in CHOICES[name] if v != value)
    if isinstance(value, int):
        return value + 1
    if isinstance(value, float):
        return value * 0.9 if value else 0.01
    raise AssertionError(f"no rule for {name!r} = {value!r}")


def variants(value, name: str = ""):
    """``(path, changed)`` for every leaf below ``value``: ``changed`` is ``value`` with that leaf changed."""
    if dataclasses.is_dataclass(value):
        for f in dataclasses.fields(value):
            for path, changed in variants(getattr(value, f.name), f.name):
                yield (f.name, *path), dataclasses.replace(value, **{f.name: changed})
    elif isinstance(value, tuple):
        for i, item in enumerate(value):
            for path, changed in variants(item, name):
                yield (i, *path), value[:i] + (changed,) + value[i + 1:]
    else:
        yield (), other(name, value)


def key(request: AnalysisRequest) -> str:
    return cache_key("simulate", request.canonical())


def test_changing_any_field_of_the_request_changes_the_key():
    base = key(BASE)
    seen = []
    for path, changed in variants(BASE):
        seen.append(".".join(map(str, path)))
        assert key(changed) != base, f"{'.'.join(map(str, path))} does not reach the cache key"
    # every dataclass field was walked, down to the controller's gains and the modifier's cap
    assert {"gait.step_length_reading", "gains.law", "gains.kd", "gains.alpha.4", "contact", "custom.0.max_torque_nm",
            "reference", "max_steps"} <= set(seen), seen
    assert len(seen) == len(set(seen)) >= 25


def _leaves(body, path=()):
    """``(path, value)`` of every leaf of a JSON body (list items by index)."""
    if isinstance(body, dict):
        for k, v in body.items():
            yield from _leaves(v, (*path, k))
    elif isinstance(body, list):
        for i, v in enumerate(body):
            yield from _leaves(v, (*path, i))
    else:
        yield path, body


def _set(body, path, value):
    if not path:
        return value
    head, rest = path[0], path[1:]
    if isinstance(body, list):
        return [_set(v, rest, value) if i == head else v for i, v in enumerate(body)]
    return {**body, head: _set(body.get(head, {} if rest and isinstance(rest[0], str) else []), rest, value)}


def _get(body, path):
    for key in path:
        body = body[key]
    return body


def _body_other(path, value):
    name = next(p for p in reversed(path) if isinstance(p, str))
    if name == "step_length_reading":
        return "printed" if value == "foot_separation" else "foot_separation"
    if name == "severities":
        return value + 5.0
    return other(name, value)


def simulate_key(body: dict) -> str:
    return cache_key("simulate", SimulateIn.model_validate(body).to_core().canonical())


def sweep_key(body: dict) -> str:
    request = SweepIn.model_validate(body)
    return cache_key("sweep", sweep_input(request.to_core(), request.severities))


FULL_SIMULATE = SimulateIn(pathology={"preset": "poliomyelitis", "severity": 50.0, "side": "left", "custom": [
    ModifierIn(joint="knee", action="flexor", side="right", strength=0.5, max_torque_nm=30.0)]},
    max_steps=12).model_dump(mode="json")
FULL_SWEEP = SweepIn(preset="myelodysplasia", severities=[10.0, 40.0], max_steps=12).model_dump(mode="json")


@pytest.mark.parametrize(("full", "key_of"), [(FULL_SIMULATE, simulate_key), (FULL_SWEEP, sweep_key)],
                         ids=["simulate", "sweep"])
def test_changing_any_field_of_a_request_body_changes_the_key(full, key_of):
    base = key_of(full)
    walked = 0
    for path, value in _leaves(full):
        changed = _set(full, path, _body_other(path, value))
        assert key_of(changed) != base, f"{'.'.join(map(str, path))} does not reach the cache key"
        walked += 1
    assert walked >= (15 if key_of is simulate_key else 10)


@pytest.mark.parametrize(("model", "minimal", "key_of"), [
    (SimulateIn, {}, simulate_key),
    (SweepIn, {"preset": "myelodysplasia", "severities": [10.0]}, sweep_key)], ids=["simulate", "sweep"])
def test_spelling_out_a_default_keeps_the_key(model, minimal, key_of):
    base = key_of(minimal)
    defaults = model.model_validate(minimal).model_dump(mode="json")
    spelled = 0
    for path, value in _leaves(defaults):
        if isinstance(path[-1], int):  # a list item (the controller's α, Λ) is spelled out as the whole list
            path, value = path[:-1], _get(defaults, path[:-1])
        assert key_of(_set(minimal, path, value)) == base, f"{'.'.join(map(str, path))} given as its default"
        spelled += 1
    assert spelled >= 8
    assert key_of(defaults) == base  # every default at once, too
