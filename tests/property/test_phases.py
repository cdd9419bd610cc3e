"""The one phase rule (clinical.phases) over every placement of the model's events, and its consumers."""

from __future__ import annotations

import numpy as np
import pytest
from hypothesis import given, settings
from hypothesis import strategies as st

from pathogait.clinical.phases import check_phase, is_empty, model_phases, phase_mask
from pathogait.clinical.scores import phase_deviations
from pathogait.errors import PathogaitError

PERCENT = np.linspace(0.0, 100.0, 101)


@st.composite
def events(draw) -> dict:
    """Toe-off in (0, 100); feet-adjacent and tibia-vertical anywhere in swing, in either order, or missing."""
    toe_off = draw(st.floats(20.0, 80.0))
    swing = st.floats(toe_off, 100.0)
    out = {"toe_off": toe_off}
    for name in ("feet_adjacent", "tibia_vertical"):
        if draw(st.booleans()):
            out[name] = draw(swing)
    return out


@settings(max_examples=200, deadline=None, derandomize=True, database=None)
@given(placed=events())
def test_model_phases_tile_the_cycle_and_every_sample_is_in_exactly_one(placed):
    phases = model_phases(placed)
    bounds = list(phases.values())
    assert bounds[0][0] == 0.0 and bounds[-1][1] == 100.0
    assert all(a[1] == b[0] for a, b in zip(bounds, bounds[1:]))
    for name, b in phases.items():
        check_phase(name, b)  # 0 <= start <= end <= 100
    membership = np.sum([phase_mask(PERCENT, b) for b in bounds], axis=0)
    assert (membership == 1).all()
    assert not any(phase_mask(PERCENT, b).any() for b in bounds if is_empty(b))


def test_tibia_vertical_before_feet_adjacent_empties_mid_swing():
    phases = model_phases({"toe_off": 50.0, "feet_adjacent": 80.0, "tibia_vertical": 70.0})
    assert phases["MSw"] == (80.0, 80.0) and is_empty(phases["MSw"]) and phases["TSw"] == (80.0, 100.0)


def test_an_empty_phase_has_null_deviation_and_a_reversed_one_is_an_argument_error():
    curve = np.linspace(0.0, 10.0, 101)
    out = phase_deviations(curve + 1.0, curve, phases={"empty": (40.0, 40.0), "rest": (40.0, 100.0)})
    assert np.isnan(out["empty"]["mean_deviation"]) and out["rest"]["mean_deviation"] == pytest.approx(1.0)
    with pytest.raises(PathogaitError) as err:
        phase_deviations(curve, curve, phases={"reversed": (60.0, 40.0)})
    assert err.value.field == "phases"
