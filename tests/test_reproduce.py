"""The report generator: the normal gait's claims, Figure 2 and its CSV on a small case; every claim, Figure 5
and the controller's effect at the paper's 100 % under the default assumptions."""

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
    write_outputs(normal_cases, tmp_path, effect=False)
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


@pytest.fixture(scope="module")
def paper_cases():
    """The four cases at the paper's 100 % under the default assumptions."""
    return run_cases()


def test_every_claim_is_evaluated_at_the_paper_severity_under_the_default(paper_cases):
    verdicts = evaluate(paper_cases)
    assert {v["key"] for v in verdicts} == {c.key for c in CLAIMS}
    assert NOT_ASSESSABLE not in {v["verdict"] for v in verdicts}
    for v in verdicts:
        assert v["evidence"] and (v["verdict"] == REPRODUCED or v["likely_cause"]), v


def test_the_report_at_100_draws_figure_5_and_the_controller_effect(paper_cases, tmp_path):
    write_outputs(paper_cases, tmp_path)
    report = (tmp_path / "REPORT.md").read_text()
    assert "not assessable" not in report and "largest severity that walks" not in report
    assert "contact pinned, slotine_li" in report and "## How much the controller hides" in report
    fig5 = pd.read_csv(tmp_path / "figure5_polio_torques.csv")
    assert len(fig5) == 101 and "poliomyelitis_hyperextension.knee_moment_nm" in fig5
    assert fig5["poliomyelitis_hyperextension.knee_moment_nm"].iloc[10] == pytest.approx(
        paper_cases["poliomyelitis_hyperextension"]["cycle"]["legs"]["right"]["knee_moment_nm"][10])
    effect = pd.read_csv(tmp_path / "controller_effect.csv")
    assert set(effect["preset"]) == {"myelodysplasia", "poliomyelitis", "poliomyelitis_hyperextension"}
    assert (tmp_path / "controller_effect.html").exists()
