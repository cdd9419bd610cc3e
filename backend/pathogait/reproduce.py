"""``pathogait reproduce``: the paper's experiments — Figures 2–5 (HTML + CSV) and REPORT.md of its claims."""

from __future__ import annotations

from pathlib import Path

import pandas as pd

from .analysis import AnalysisRequest, analyse
from .claims import CLAIMS, evaluate
from .figures import cycle_figure
from .gaits import GaitParameters

CASES = ("normal", "myelodysplasia", "poliomyelitis", "poliomyelitis_hyperextension")
#: (file stem, title, curves, cases, with the human band)
FIGURES = (
    ("figure2_normal", "Figure 2 — normal gait: model vs healthy adults",
     ("ankle_dorsiflexion_deg", "knee_flexion_deg", "hip_flexion_deg"), ("normal",), True),
    ("figure3_myelodysplasia", "Figure 3 — myelodysplasia vs the model's normal gait",
     ("knee_flexion_deg", "hip_flexion_deg"), ("normal", "myelodysplasia"), False),
    ("figure4_poliomyelitis", "Figure 4 — poliomyelitis (affected leg) vs the model's normal gait",
     ("knee_flexion_deg", "hip_flexion_deg"), ("normal", "poliomyelitis"), False),
    ("figure5_polio_torques", "Figure 5 — polio torques of the affected leg: knee and hip",
     ("knee_moment_nm", "hip_moment_nm"), ("normal", "poliomyelitis", "poliomyelitis_hyperextension"), False),
)


def run_cases(gait: GaitParameters = GaitParameters(), side: str = "right", max_steps: int = 40,
              cases: tuple[str, ...] = CASES, severity_pct: float = 100.0) -> dict[str, dict]:
    """Analyse each preset at the paper's severity on ``side`` against the adults."""
    return {name: analyse(AnalysisRequest(gait=gait, preset=name, severity_pct=severity_pct, side=side,
                                          max_steps=max_steps)) for name in cases}


def _figure_csv(curves, cases: dict[str, dict], path: Path, reference: dict | None) -> None:
    first = next(iter(cases.values()))
    table = {"percent": first["cycle"]["percent"]}
    for name, case in cases.items():
        leg = case["cycle"]["legs"][case["cycle"]["reference_side"]]
        table.update({f"{name}.{c}": leg[c] for c in curves})
    if reference is not None:
        for c in curves:
            ref = reference["angle"][c.split("_")[0]]
            table[f"human_mean.{c}"], table[f"human_sd.{c}"] = ref["mean"], ref["sd"]
    pd.DataFrame(table).to_csv(path, index=False, float_format="%.10g")


def write_outputs(cases: dict[str, dict], out: Path) -> list[dict]:
    """Write the figures that can be drawn, their CSVs and REPORT.md; return the claim verdicts."""
    out.mkdir(parents=True, exist_ok=True)
    drawn = []
    for stem, title, curves, names, band in FIGURES:
        chosen = {n: cases[n] for n in names if n in cases and cases[n]["cycle"] is not None}
        if not chosen or names[-1] not in chosen:
            continue
        reference = cases["normal"]["reference_curves"] if band else None
        cycle_figure(title, curves, chosen, reference).write_html(out / f"{stem}.html", include_plotlyjs="directory")
        _figure_csv(curves, chosen, out / f"{stem}.csv", reference)
        drawn.append(stem)
    verdicts = evaluate(cases, CLAIMS)
    (out / "REPORT.md").write_text(report_markdown(cases, verdicts, drawn))
    return verdicts


def report_markdown(cases: dict[str, dict], verdicts: list[dict], drawn: list[str]) -> str:
    gait = next(iter(cases.values()))["input"]["gait"]
    lines = ["# pathogait — the paper's experiments reproduced", "",
             f"Ephanov & Hurmuzlu (2001), §4. Gait: SL {gait['step_length_m']} m ({gait['step_length_reading']} "
             f"reading), Vp {gait['speed_m_s']} m/s, Hm {gait['clearance_m']} m, σ {gait['knee_bias_rad']} rad. "
             "Phases for the claims are placed from the model's own events.", "", "## Cases", "",
             "| case | status | step time (s) | sagittal GPS vs adults (°) |", "|---|---|---|---|"]
    for name, case in cases.items():
        st = case["spatiotemporal"]
        gps = case["comparison"]["reference"]["sagittal_gps"] if case["comparison"] else None
        step = "—" if st is None else f"{st['step_time_s']:.3f}"
        score = "—" if gps is None else f"{gps:.1f}"
        lines.append(f"| {name} | {case['status']}: {case['message']} | {step} | {score} |")
    lines += ["", "## Claims", "", "| § | claim | verdict | the numbers | likely cause if not |", "|---|---|---|---|---|"]
    for v in verdicts:
        lines.append(f"| {v['section']} | {v['claim']} | **{v['verdict']}** | {v['evidence']} | {v['likely_cause']} |")
    lines += ["", "## Figures", ""] + [f"- [{stem}]({stem}.html) ([csv]({stem}.csv))" for stem in drawn]
    return "\n".join(lines) + "\n"
