"""Hypothesis strategies for valid requests, with every range read from the request schema itself.

A number is drawn from its documented [minimum, maximum] with both corners as likely picks; every preset (up to
its own maximum severity), side, reference and the hip options each reference has; custom modifiers of every
joint, action and side. Most of the documented gait box does not walk, so half the gaits are drawn from a
smaller box around the paper's normal gait (:data:`WALKABLE`, inside the documented one), where walks with
gait cycles, phases and comparisons are common. ``max_steps`` is kept small: each example is one short walk.
"""

from __future__ import annotations

from hypothesis import strategies as st

from pathogait.api.schemas.requests import MAX_CUSTOM, SimulateIn, SweepIn
from pathogait.clinical.norms import list_norms
from pathogait.clinical.presets import PRESETS

SCHEMA = SimulateIn.model_json_schema()
DEFS = SCHEMA["$defs"]
#: Steps simulated at most per example (the schema allows 1..500): short walks, corners 1 and 2 included.
MAX_STEPS = 6
#: Gait parameters near the paper's normal gait (SL 0.8 m, Vp 1.4 m/s, Hm 0.05 m, σ 0.2 rad), where it walks.
WALKABLE = {"step_length": (0.5, 1.0), "speed": (0.6, 1.8), "clearance": (0.01, 0.1), "knee_bias": (-0.15, 0.4)}


def number(spec: dict, lo: float | None = None, hi: float | None = None) -> st.SearchStrategy[float]:
    """A float in the schema's [minimum, maximum] (``lo``, ``hi`` narrow it), corners included."""
    lo = spec["minimum"] if lo is None else max(lo, spec["minimum"])
    hi = spec["maximum"] if hi is None else min(hi, spec["maximum"])
    return st.one_of(st.sampled_from([float(lo), float(hi)]), st.floats(lo, hi, allow_nan=False))


def enum(spec: dict) -> st.SearchStrategy[str]:
    return st.sampled_from(spec["enum"])


def gait() -> st.SearchStrategy[dict]:
    fields = DEFS["GaitIn"]["properties"]
    return st.one_of(*(st.fixed_dictionaries({name: enum(spec) if "enum" in spec else number(spec, *box.get(name, ()))
                                              for name, spec in fields.items()}) for box in ({}, WALKABLE)))


def modifier() -> st.SearchStrategy[dict]:
    fields = DEFS["ModifierIn"]["properties"]
    strength = number(fields["strength"]["anyOf"][0])
    cap = st.one_of(st.just(0.0), st.floats(0.0, 300.0, allow_nan=False))  # no schema maximum: ≥ 0 N m
    base = {name: enum(fields[name]) for name in ("joint", "action", "side")}
    return st.one_of(st.fixed_dictionaries({**base, "strength": strength}),
                     st.fixed_dictionaries({**base, "max_torque_nm": cap}),
                     st.fixed_dictionaries({**base, "strength": strength, "max_torque_nm": cap}))


@st.composite
def pathology(draw) -> dict:
    fields = DEFS["PathologyIn"]["properties"]
    preset = draw(enum(fields["preset"]))
    return {"preset": preset, "severity": draw(number(fields["severity"], hi=PRESETS[preset].max_severity_pct)),
            "side": draw(enum(fields["side"])),
            "custom": draw(st.lists(modifier(), max_size=min(2, MAX_CUSTOM)))}


@st.composite
def reference_and_hip(draw) -> dict:
    reference = draw(st.sampled_from(list_norms()))
    return {"reference": reference["id"], "hip": draw(st.sampled_from(reference["hip"]))}


def max_steps() -> st.SearchStrategy[int]:
    spec = SCHEMA["properties"]["max_steps"]
    return st.integers(spec["minimum"], min(MAX_STEPS, spec["maximum"]))


@st.composite
def simulate_bodies(draw) -> dict:
    return {"gait": draw(gait()), "pathology": draw(pathology()), **draw(reference_and_hip()),
            "max_steps": draw(max_steps())}


@st.composite
def sweep_bodies(draw) -> dict:
    fields = SweepIn.model_json_schema()["properties"]
    preset = draw(enum(fields["preset"]))
    severity = number(fields["severities"]["items"], hi=PRESETS[preset].max_severity_pct)
    return {"preset": preset, "side": draw(enum(fields["side"])), "gait": draw(gait()),
            "severities": draw(st.lists(severity, min_size=1, max_size=3)), **draw(reference_and_hip()),
            "max_steps": draw(st.integers(1, 3))}
