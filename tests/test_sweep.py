"""Severity sweep: summaries of real analyses, and the bisected walkable threshold (on a stand-in evaluator)."""

from __future__ import annotations

import pytest

from pathogait.analysis.analyse import analyse
from pathogait.analysis.request import AnalysisRequest
from pathogait.analysis.sweep import evaluate_point, summarise, sweep
from pathogait.clinical.presets import PRESETS
from pathogait.control.constraints import GaitParameters
from pathogait.errors import PathogaitError

POLIO = AnalysisRequest(preset="poliomyelitis", max_steps=3)
LIMIT = PRESETS["poliomyelitis"].max_severity_pct


def stand_in(threshold: float, calls: list):
    """An evaluator under which the model walks below ``threshold`` % (records the severities asked)."""
    def evaluate(requests):
        calls.extend(r.severity_pct for r in requests)
        return [{"severity_pct": r.severity_pct, "status": "walking-converged" if r.severity_pct < threshold
                 else "fell", "walking": r.severity_pct < threshold} for r in requests]
    return evaluate


def test_the_threshold_is_bisected_to_one_percent_between_the_listed_severities():
    calls = []
    out = sweep(POLIO, [100, 0, 50], evaluate=stand_in(37.3, calls))
    assert [p["severity_pct"] for p in out["points"]] == [0, 50, 100]
    t = out["threshold"]
    assert t["walkable_up_to_pct"] < 37.3 <= t["fails_at_pct"] and t["fails_at_pct"] - t["walkable_up_to_pct"] <= 1
    assert t["monotone"] and len(t["probes"]) == 6 == len(calls) - 3  # 50 → 0.78 in six halvings


def test_a_model_that_walks_at_every_listed_severity_is_probed_at_the_preset_limit():
    calls = []
    out = sweep(POLIO, [0, 50], evaluate=stand_in(1000, calls))
    assert out["threshold"]["walkable_up_to_pct"] == LIMIT and out["threshold"]["fails_at_pct"] is None
    assert calls == [0, 50, LIMIT]


def test_a_model_that_does_not_walk_at_all_has_no_walkable_severity():
    out = sweep(POLIO, [60, 80], evaluate=stand_in(-1, []))
    t = out["threshold"]
    assert t["walkable_up_to_pct"] is None and t["fails_at_pct"] == 0
    assert [p["severity_pct"] for p in t["probes"]] == [0]


def test_a_sweep_that_walks_again_above_a_failure_is_flagged_not_monotone():
    def evaluate(requests):
        return [{"severity_pct": r.severity_pct, "status": "x", "walking": r.severity_pct != 50} for r in requests]

    assert sweep(POLIO, [0, 50, 100], evaluate=evaluate)["threshold"]["monotone"] is False


@pytest.mark.parametrize("severities", [[], [-1], [LIMIT + 1]])
def test_severities_outside_the_preset_range_are_rejected(severities):
    with pytest.raises(PathogaitError) as info:
        sweep(POLIO, severities, evaluate=stand_in(50, []))
    assert info.value.field == "severities"


def test_a_summary_carries_the_analysis_metrics():
    request = AnalysisRequest(max_steps=3)
    out = analyse(request)
    point = evaluate_point(request)
    assert point == summarise(out)
    assert point["walking"] and point["status"] == out["status"]
    assert point["sagittal_gps_deg"] == out["comparison"]["reference"]["sagittal_gps"]
    assert point["step_time_s"] == out["spatiotemporal"]["step_time_s"] > 0
    effort = point["effort_abs_impulse_nms"]
    assert set(effort) == {"hip", "knee", "ankle", "total"} and effort["total"] == pytest.approx(
        sum(out["effort"]["right"][j]["cycle"]["abs_impulse_nms"] for j in ("hip", "knee", "ankle")))


def test_a_gait_that_cannot_walk_has_a_summary_without_metrics():
    point = evaluate_point(AnalysisRequest(gait=GaitParameters(clearance_m=0.5), max_steps=2))
    assert point["status"] in ("fell", "failed") and not point["walking"]
    assert point["sagittal_gps_deg"] is None and point["effort_abs_impulse_nms"] is None
