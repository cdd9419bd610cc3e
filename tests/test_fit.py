"""A measured gait (clinical.measured) and the closest simulated pathology (analysis.fit).

Validation names the column and row; scores cross-check against clinical.scores; the search finds a known
minimum of a stand-in landscape; the model's own poliomyelitis 60 % cycle is found again; a real adult's
curves get a distance to every preset.
"""

from __future__ import annotations

import itertools
import math

import numpy as np
import pytest
from hypothesis import given, settings
from hypothesis import strategies as st

from pathogait.analysis import fit
from pathogait.analysis.analyse import analyse
from pathogait.analysis.request import AnalysisRequest
from pathogait.clinical.measured import (ANGLE_COLUMNS, ANGLE_LIMIT_DEG, MOMENT_COLUMNS, distance_deg,
                                         measured_cycle, score_measured, subject_columns)
from pathogait.clinical.norms import load_norms
from pathogait.clinical.presets import PRESETS
from pathogait.clinical.scores import compare_cycle, gps_percentile
from pathogait.errors import PathogaitError


@pytest.fixture(scope="module")
def adults():
    return load_norms("fukuchi2018-adults")


@pytest.fixture(scope="module")
def subject(adults):
    return subject_columns(adults, "WBDS01")


def _error(curves) -> PathogaitError:
    with pytest.raises(PathogaitError) as info:
        measured_cycle(curves)
    return info.value


def test_a_stored_adult_is_a_valid_measured_cycle_on_both_grids(adults, subject):
    cycle = measured_cycle(subject)
    assert set(cycle.angles) == {"hip", "knee", "ankle"} and set(cycle.moments) == {"hip", "knee", "ankle"}
    row = adults.subject_ids.index("WBDS01")
    np.testing.assert_allclose(cycle.angles["knee"], adults.curve("knee", "angle").subjects[row], atol=1e-6)
    coarse = measured_cycle({k: v[::2] for k, v in subject.items()})
    assert len(coarse.percent) == 51 and coarse.percent[1] == 2.0
    angles_only = measured_cycle({k: v for k, v in subject.items() if k not in MOMENT_COLUMNS})
    assert angles_only.moments is None


@given(rows=st.sampled_from([101, 51]), data=st.data())
@settings(max_examples=25, deadline=None)
def test_any_cycle_within_the_limits_is_accepted_as_given(rows, data):
    angle = st.floats(-ANGLE_LIMIT_DEG, ANGLE_LIMIT_DEG, allow_nan=False)
    curves = {c: data.draw(st.lists(angle, min_size=rows, max_size=rows)) for c in ANGLE_COLUMNS}
    percent = [100.0 * i / (rows - 1) for i in range(rows)]
    cycle = measured_cycle({"percent": percent, **curves})
    assert cycle.percent.tolist() == percent and cycle.moments is None
    for column, joint in ANGLE_COLUMNS.items():
        assert cycle.angles[joint].tolist() == curves[column]


@pytest.mark.parametrize("column", ["percent", *ANGLE_COLUMNS])
def test_a_wrong_length_names_the_column(subject, column):
    bad = {**subject, column: subject[column][:60]}
    error = _error(bad)
    assert error.field == f"curves.{column}" and "60 rows" in error.detail


def test_a_missing_cell_names_column_row_and_percent(subject):
    knee = list(subject["knee_flexion_deg"])
    knee[12] = None
    error = _error({**subject, "knee_flexion_deg": knee})
    assert error.field == "curves.knee_flexion_deg"
    assert "row 13" in error.detail and "percent 12" in error.detail and "not a number" in error.detail
    knee[12] = math.nan
    assert "row 13" in _error({**subject, "knee_flexion_deg": knee}).detail


def test_a_percent_that_does_not_increase_names_the_row(subject):
    percent = list(subject["percent"])
    percent[40], percent[41] = percent[41], percent[40]
    error = _error({**subject, "percent": percent})
    assert error.field == "curves.percent" and "row 42" in error.detail and "does not increase" in error.detail
    shifted = [p + 0.5 for p in subject["percent"]]
    assert "row 1" in _error({**subject, "percent": shifted}).detail


@given(row=st.integers(0, 100), excess=st.floats(1e-3, 1e3), sign=st.sampled_from([-1, 1]),
       column=st.sampled_from(list(ANGLE_COLUMNS)))
@settings(max_examples=30, deadline=None)
def test_an_angle_beyond_the_limit_names_its_row(subject, row, excess, sign, column):
    values = list(subject[column])
    values[row] = sign * (ANGLE_LIMIT_DEG + excess)
    error = _error({**subject, column: values})
    assert error.field == f"curves.{column}" and f"row {row + 1} " in error.detail and "beyond" in error.detail


def test_missing_unknown_and_partial_columns_are_named(subject):
    assert _error({k: v for k, v in subject.items() if k != "ankle_dorsiflexion_deg"}).field == \
        "curves.ankle_dorsiflexion_deg"
    assert _error({**subject, "pelvis_tilt_deg": subject["percent"]}).field == "curves.pelvis_tilt_deg"
    assert _error({k: v for k, v in subject.items() if k != "knee_moment_nm_kg"}).field == "curves.knee_moment_nm_kg"


def test_scoring_a_measured_cycle_is_scoring_a_simulation(adults, subject):
    cycle = measured_cycle(subject)
    scored = score_measured(cycle, adults)
    direct = compare_cycle(cycle.angles, adults, "angle")
    assert scored["reference"] == direct
    assert scored["percentile"] == gps_percentile(direct["sagittal_gps"], adults)
    assert scored["reference_moments"]["units"] == {"hip": "N.m/kg", "knee": "N.m/kg", "ankle": "N.m/kg"}
    assert set(scored["reference"]["joints"]["knee"]["phases"]) == {"IC", "LR", "MSt", "TSt", "PSw", "ISw",
                                                                    "MSw", "TSw"}
    mean = measured_cycle({"percent": subject["percent"], **{c: adults.curve(j, "angle").mean.tolist()
                                                             for c, j in ANGLE_COLUMNS.items()}})
    assert score_measured(mean, adults)["percentile"]["percentile"] == 0.0


def test_distance_is_the_sagittal_gps_between_the_curves(adults, subject):
    cycle = measured_cycle(subject)
    assert distance_deg(cycle.angles, cycle) == 0.0
    shifted = {j: c + 3.0 for j, c in cycle.angles.items()}
    assert distance_deg(shifted, cycle) == pytest.approx(3.0)
    means = {j: adults.curve(j, "angle").mean for j in cycle.angles}
    assert distance_deg(means, cycle) == pytest.approx(compare_cycle(cycle.angles, adults)["sagittal_gps"])
    coarse = measured_cycle({k: v[::2] for k, v in subject.items()})
    assert distance_deg(shifted, coarse) == pytest.approx(3.0)


def test_unknown_subject_is_named(adults):
    with pytest.raises(PathogaitError) as info:
        subject_columns(adults, "WBDS99")
    assert info.value.field == "subject"


# --- the search, on a stand-in landscape: preset p at severity s is the measured cycle + (s - target[p]) · k°
TARGET = {"myelodysplasia": 37.0, "poliomyelitis": 52.5, "poliomyelitis_hyperextension": 8.0}
WALKS_UP_TO = {"myelodysplasia": 103.0, "poliomyelitis": 71.0, "poliomyelitis_hyperextension": 16.0}
SLOPE = {"myelodysplasia": 0.05, "poliomyelitis": 0.2, "poliomyelitis_hyperextension": 1.0}


def _stand_in(measured, calls):
    def evaluate(requests):
        calls.extend(requests)
        out = []
        for r in requests:
            if r.preset == "normal":
                out.append({j: c + 10.0 for j, c in measured.angles.items()})
            elif r.severity_pct > WALKS_UP_TO[r.preset]:
                out.append(None)
            else:
                off = 0.5 + abs(r.severity_pct - TARGET[r.preset]) * SLOPE[r.preset]
                out.append({j: c + off for j, c in measured.angles.items()})
        return out
    return evaluate


def test_the_search_finds_each_presets_minimum_and_ranks_them(subject):
    measured = measured_cycle(subject)
    calls = []
    out = fit.fit(measured, AnalysisRequest(side="left"), _stand_in(measured, calls), tie_deg=0.1)
    rows = {r["preset"]: r for r in out["ranking"]}
    assert set(rows) == set(PRESETS) and out["complete"] and out["side"] == "left"
    for preset, target in TARGET.items():
        assert abs(rows[preset]["severity_pct"] - target) <= fit.REFINE_TOLERANCE_PCT, rows[preset]
        assert rows[preset]["distance_deg"] == pytest.approx(0.5, abs=fit.REFINE_TOLERANCE_PCT * SLOPE[preset])
        assert rows[preset]["walking_between_pct"][1] <= WALKS_UP_TO[preset]
        assert all(e["distance_deg"] is None for e in rows[preset]["evaluations"]
                   if e["severity_pct"] > WALKS_UP_TO[preset])
    assert rows["normal"]["distance_deg"] == pytest.approx(10.0) and rows["normal"]["rank"] == 4
    assert [r["rank"] for r in out["ranking"]] == [1, 2, 3, 4]
    distances = [r["distance_deg"] for r in out["ranking"]]
    assert distances == sorted(distances)
    assert all(r.side == "left" for r in calls)
    assert all(0 <= r.severity_pct <= PRESETS[r.preset].max_severity_pct for r in calls)
    assert len(calls) == sum(r["evaluated"] for r in out["ranking"])  # nothing evaluated twice


def test_presets_closer_than_the_threshold_are_ties(subject):
    measured = measured_cycle(subject)
    out = fit.fit(measured, AnalysisRequest(), _stand_in(measured, []), tie_deg=1.0)
    assert set(out["ties"]) == set(TARGET) - {out["ranking"][0]["preset"]}
    assert "cannot tell them apart" in out["note"]


def test_the_time_limit_stops_the_search_and_says_so(subject):
    measured = measured_cycle(subject)
    calls, ticks = [], itertools.count()  # every clock reading 1 s later (thread-safe)
    out = fit.fit(measured, AnalysisRequest(), _stand_in(measured, calls), tie_deg=0.1, budget_s=0.5,
                  clock=lambda: next(ticks))
    assert not out["complete"] and "time limit" in out["note"]
    assert len(calls) < 4 * fit.COARSE_POINTS


def test_the_models_own_polio_60_cycle_is_found_again():
    out = analyse(AnalysisRequest(preset="poliomyelitis", severity_pct=60.0))
    leg = out["cycle"]["legs"]["right"]
    measured = measured_cycle({"percent": out["cycle"]["percent"], **{c: leg[c] for c in ANGLE_COLUMNS}})
    result = fit.fit(measured, AnalysisRequest(), lambda rs: [fit.walking_angles(analyse(r)) for r in rs],
                     tie_deg=fit.tie_threshold_deg())
    first = result["ranking"][0]
    assert first["preset"] == "poliomyelitis" and abs(first["severity_pct"] - 60.0) <= 3.0, first
    assert first["distance_deg"] < 0.1


def test_a_real_adult_gets_a_distance_to_every_preset(subject):
    measured = measured_cycle(subject)
    result = fit.fit(measured, AnalysisRequest(), lambda rs: [fit.walking_angles(analyse(r)) for r in rs],
                     tie_deg=fit.tie_threshold_deg())
    assert {r["preset"] for r in result["ranking"]} == set(PRESETS)
    assert all(r["distance_deg"] is not None and r["distance_deg"] > 0 for r in result["ranking"])
    normal = next(r for r in result["ranking"] if r["preset"] == "normal")
    assert all(r["distance_deg"] <= normal["distance_deg"] + 1e-9 for r in result["ranking"])  # 0 % is normal
    assert result["tie_deg"] == pytest.approx(gps_percentile(5.0, load_norms("fukuchi2018-adults"))["normal_sd"])
