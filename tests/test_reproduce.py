"""The report generator on a small case: the normal gait's claims, Figure 2 and its CSV."""

import pandas as pd
import pytest

from pathogait.paper.claims import CLAIMS, NOT_ASSESSABLE, REPRODUCED, evaluate
from pathogait.paper.reproduce import run_cases, write_outputs


@pytest.fixture(scope="module")
def normal_cases():
    return run_cases(cases=("normal",), max_steps=8)


def test_normal_claims_that_hold(normal_cases):
    verdicts = {v["key"]: v for v in evaluate(normal_cases)}
    assert set(verdicts) == {c.key for c in CLAIMS if c.needs == ("normal",)}
    # the paper's §4.1 findings that the model reproduces (a regression shows here)
    for key in ("hip_best", "no_late_stance_knee_flexion", "ankle_differs"):
        assert verdicts[key]["verdict"] == REPRODUCED, verdicts[key]
    for v in verdicts.values():
        assert v["evidence"]


def test_report_generator_writes_figure_csv_and_report(normal_cases, tmp_path):
    write_outputs(normal_cases, tmp_path)
    html = (tmp_path / "figure2_normal.html").read_text()
    assert "plotly.min.js" in html and "cdn" not in html.lower()
    assert (tmp_path / "plotly.min.js").stat().st_size > 1_000_000
    table = pd.read_csv(tmp_path / "figure2_normal.csv")
    assert len(table) == 101 and "normal.knee_flexion_deg" in table and "human_mean.knee_flexion_deg" in table
    assert table["normal.hip_flexion_deg"].iloc[0] == pytest.approx(
        normal_cases["normal"]["cycle"]["legs"]["right"]["hip_flexion_deg"][0])
    report = (tmp_path / "REPORT.md").read_text()
    assert "the best agreement among the profiles was observed at the hip joint" in report
    assert "**reproduced**" in report


def test_claims_of_a_fallen_case_are_not_assessable(normal_cases):
    fallen = dict(normal_cases["normal"], status="fell", message="fell at step 2", cycle=None)
    verdicts = evaluate({"normal": fallen})
    assert {v["verdict"] for v in verdicts} == {NOT_ASSESSABLE}
