"""The atlas core: axes from the one source of each range, cells as real analyses, the boundary rule, export."""

from __future__ import annotations

from dataclasses import replace

import pandas as pd
import pytest
from hypothesis import given, settings
from hypothesis import strategies as st

from pathogait.analysis.analyse import analyse
from pathogait.analysis.atlas import (AXES, MEASURES, UNDEFINED, Axis, atlas, axis_range, cell_summary, cells,
                                      evaluate_cell, export, walkable_boundary, with_value)
from pathogait.analysis.request import AnalysisRequest
from pathogait.analysis.sweep import summarise
from pathogait.clinical.presets import PRESETS
from pathogait.control.constraints import GAIT_RANGES
from pathogait.control.sliding_mode import GAIN_RANGES
from pathogait.errors import PathogaitError

POLIO = AnalysisRequest(preset="poliomyelitis", max_steps=3)


def test_each_axis_range_is_its_one_source():
    assert axis_range("severity", "poliomyelitis") == (0.0, PRESETS["poliomyelitis"].max_severity_pct)
    assert axis_range("speed", "normal") == GAIT_RANGES["speed_m_s"]
    assert axis_range("knee_bias", "normal") == GAIT_RANGES["knee_bias_rad"]
    assert axis_range("lam", "normal") == GAIN_RANGES["lam"] and axis_range("k", "normal") == GAIN_RANGES["k"]
    assert set(AXES) == {"severity", "step_length", "speed", "clearance", "knee_bias", "lam", "k"}


@pytest.mark.parametrize("x, y, field", [
    (Axis("severity", 0, 200, 3), Axis("speed", 1, 2, 2), "severity"),
    (Axis("severity", 0, 100, 3), Axis("speed", 0.1, 2, 2), "speed"),
    (Axis("k", 0.05, 20, 3), Axis("speed", 1, 2, 2), "k"),
    (Axis("speed", 1, 2, 3), Axis("speed", 1, 2, 2), "y"),
])
def test_axes_outside_their_range_or_twice_the_same_are_refused(x, y, field):
    with pytest.raises(PathogaitError) as err:
        cells(POLIO, x, y)
    assert err.value.field == field


@pytest.mark.parametrize("args", [("speed", 1, 2, 1), ("speed", 2, 1, 3), ("speed", float("nan"), 1, 3),
                                  ("height", 0, 1, 3)])
def test_an_axis_needs_two_ordered_finite_values_of_a_known_parameter(args):
    with pytest.raises(PathogaitError):
        Axis(*args)


@settings(max_examples=60, deadline=None)
@given(name=st.sampled_from(sorted(AXES)), fraction=st.floats(0, 1))
def test_a_cell_changes_its_parameter_and_nothing_else(name, fraction):
    lo, hi = axis_range(name, POLIO.preset)
    value = lo + fraction * (hi - lo)
    before, after = POLIO.canonical(), with_value(POLIO, name, value).canonical()
    changed = {k for k in before if before[k] != after[k]}
    sections = {"gait": lambda c: c["gait"], "model": lambda c: c["model"]["controller"]}
    inner = {k for get in sections.values() for k in get(before) if get(before)[k] != get(after)[k]}
    assert before["model"]["contact"] == after["model"]["contact"]
    where = {"severity": ("severity_pct", None), "lam": ("model", "lam"), "k": ("model", "k")}.get(
        name, ("gait", AXES[name].source))
    assert changed <= {where[0]} and inner <= {where[1], "touchdown_separation_m", "parabola_c1_per_m"}
    got = after[where[0]] if where[1] is None else sections[where[0]](after)[where[1]]
    assert got == ([value] * 4 if name == "lam" else value)


def test_cells_run_row_by_row_over_the_axis_values():
    x, y = Axis("severity", 0, 100, 3), Axis("clearance", 0.04, 0.06, 2)
    grid = cells(POLIO, x, y)
    assert [(c.ix, c.iy) for c in grid] == [(0, 0), (1, 0), (2, 0), (0, 1), (1, 1), (2, 1)]
    assert [c.request.severity_pct for c in grid[:3]] == [0, 50, 100] == x.values
    assert {c.request.gait.clearance_m for c in grid[3:]} == {0.06}
    assert Axis("speed", 0.1, 0.3, 3).values == [0.1, 0.2, 0.3]  # rounded: no 0.30000000000000004


def stand_in(walks):
    """An evaluator: cells for which ``walks(request)`` is True walk, None is undefined, the others fall."""
    def evaluate(requests):
        out = []
        for r in requests:
            ok = walks(r)
            status = UNDEFINED if ok is None else "walking-converged" if ok else "fell"
            out.append({"severity_pct": r.severity_pct, "status": status, "walking": bool(ok), "message": "",
                        "cause": None if ok else "scuff", "steps": 3, "step_time_s": 0.6 if ok else None})
        return out
    return evaluate


def test_the_boundary_is_the_edges_between_walking_and_failing_neighbours():
    x, y = Axis("severity", 0, 100, 5), Axis("speed", 1.0, 1.8, 3)  # severity step 25, speed step 0.4
    df = atlas(POLIO, x, y, evaluate=stand_in(lambda r: r.severity_pct < 60))
    assert len(df) == 15 and list(df.columns) == ["ix", "iy", "severity", "speed", *MEASURES]
    segments = walkable_boundary(df, x, y)
    # one vertical edge per row, half-way between 50 % (walks) and 75 % (falls), spanning the row's cell
    assert sorted((s["x0"], s["x1"], s["y0"], s["y1"]) for s in segments) == [
        (62.5, 62.5, 0.8, 1.2), (62.5, 62.5, 1.2, 1.6), (62.5, 62.5, 1.6, 2.0)]


def test_a_corner_region_gets_an_l_shaped_boundary_and_undefined_cells_draw_none():
    x, y = Axis("severity", 0, 100, 3), Axis("speed", 1.0, 2.0, 3)
    df = atlas(POLIO, x, y, evaluate=stand_in(lambda r: r.severity_pct == 0 and r.gait.speed_m_s == 1.0))
    edges = {(s["x0"], s["y0"], s["x1"], s["y1"]) for s in walkable_boundary(df, x, y)}
    assert edges == {(25.0, 0.75, 25.0, 1.25), (-25.0, 1.25, 25.0, 1.25)}
    undefined = atlas(POLIO, x, y, evaluate=stand_in(lambda r: None if r.severity_pct == 50 else True))
    assert walkable_boundary(undefined, x, y) == []


@pytest.fixture(scope="module")
def small_atlas():
    x, y = Axis("severity", 0, 100, 2), Axis("speed", 1.2, 1.6, 2)
    return x, y, atlas(POLIO, x, y)


def test_each_cell_is_the_real_analysis_of_its_request(small_atlas):
    x, y, df = small_atlas
    for cell, (_, r) in zip(cells(POLIO, x, y), df.iterrows()):
        out = analyse(cell.request)
        summary = cell_summary(out)
        assert {k: summary[k] for k in summarise(out)} == summarise(out)  # the sweep's summary, extended
        assert r["status"] == out["status"] and r["steps"] == len(out["steps"])
        if out["steps"]:
            assert r["min_normal_force_n"] == min(s["min_normal_force_n"] for s in out["steps"])
        if out["comparison"]:
            assert r["gvs_normal_knee_deg"] == out["comparison"]["model_normal"]["joints"]["knee"]["gvs"]
            assert r["effort_total_nms"] == pytest.approx(sum(r[f"effort_{j}_nms"] for j in ("hip", "knee", "ankle")))
        else:
            assert pd.isna(r["sagittal_gps_deg"]) and pd.isna(r["effort_total_nms"])
        if out["failure"]:
            assert r["cause"] == out["failure"]["cause"] and not r["walking"]
    # the normal end walks and the paper's case does not (README: polio walks up to 71 %)
    assert df.loc[df["severity"] == 0, "walking"].all() and not df.loc[df["severity"] == 100, "walking"].any()


def test_the_frame_round_trips_through_csv_and_parquet(small_atlas, tmp_path):
    _, _, df = small_atlas
    pd.testing.assert_frame_equal(pd.read_parquet(export(df, tmp_path / "a.parquet")), df)
    back = pd.read_csv(export(df, tmp_path / "a.csv"))
    assert back["status"].tolist() == df["status"].tolist()
    assert back["sagittal_gps_deg"].equals(df["sagittal_gps_deg"].astype(float))
    with pytest.raises(PathogaitError):
        export(df, tmp_path / "a.xlsx")


def test_a_cell_whose_pathology_is_undefined_is_a_status_not_an_exception():
    # the polio cap is relative to the normal gait's knee-extension peak; with σ = 0 that gait fails at once
    request = replace(POLIO, gait=replace(POLIO.gait, knee_bias_rad=0.0), max_steps=2)
    analysis = analyse(request)
    assert analysis["pathology"] is None and "not simulated" in analysis["pathology_note"]
    out = evaluate_cell(request)
    assert out["status"] == UNDEFINED and out["cause"] == "knee_extension_peak" and not out["walking"]
