"""``pathogait reproduce``: the paper's experiments — Figures 2–5 (HTML + CSV) and REPORT.md of its claims."""

from __future__ import annotations

from pathlib import Path

import pandas as pd

from pathogait.analysis.analyse import analyse
from pathogait.analysis.request import AnalysisRequest
from pathogait.analysis.sweep import WALKING, sweep
from pathogait.control.constraints import GaitParameters
from pathogait.control.sliding_mode import ControllerGains
from pathogait.engine.contact import DEFAULT_CONTACT
from pathogait.paper.claims import CLAIMS, evaluate
from pathogait.paper.controller_effect import controller_effect, effect_figure, effect_table
from pathogait.paper.figures import cycle_figure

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
              cases: tuple[str, ...] = CASES, severity_pct: float = 100.0, gains: ControllerGains = ControllerGains(),
              contact: str = DEFAULT_CONTACT) -> dict[str, dict]:
    """Analyse each preset at the paper's severity on ``side`` against the adults, under one set of assumptions."""
    return {name: analyse(AnalysisRequest(gait=gait, preset=name, severity_pct=severity_pct, side=side,
                                          max_steps=max_steps, gains=gains, contact=contact)) for name in cases}


def assumptions_text(case: dict) -> str:
    """The model assumptions of a case's canonical input, in one line."""
    m = case["input"]["model"]
    c = m["controller"]

    def values(v):
        return f"{v[0]:g}" if len(set(v)) == 1 else "(" + ", ".join(f"{x:g}" for x in v) + ")"

    return (f"contact {m['contact']}, {c['law']}, α = {values(c['alpha'])} 1/s, Λ = {values(c['lam'])} 1/s, "
            f"K = {c['k']:g} rad/s², Φ = {c['boundary']:g} rad/s, kd = {c['kd']:g} 1/s")


def at_walkable_threshold(cases: dict[str, dict]) -> dict[str, dict]:
    """The cases, each preset that does not walk replaced by its run at the largest severity that walks.

    Returns only the replaced cases (name → analysis, with ``threshold`` from the sweep); the threshold is
    bisected to 1 % between 0 and the case's severity.
    """
    out = {}
    for name, case in cases.items():
        if case["status"] in WALKING or name == "normal":
            continue
        request = _request_of(case)
        t = sweep(request, [0.0, request.severity_pct])["threshold"]
        if t["walkable_up_to_pct"] is None:
            continue
        out[name] = {**analyse(_request_of(case, t["walkable_up_to_pct"])), "threshold": t}
    return out


def _request_of(case: dict, severity_pct: float | None = None) -> AnalysisRequest:
    i = case["input"]
    gait = GaitParameters(i["gait"]["step_length_m"], i["gait"]["speed_m_s"], i["gait"]["clearance_m"],
                          i["gait"]["knee_bias_rad"], i["gait"]["step_length_reading"])
    c = i["model"]["controller"]
    gains = ControllerGains(alpha=tuple(c["alpha"]), lam=tuple(c["lam"]), k=c["k"], boundary=c["boundary"],
                            law=c["law"], kd=c["kd"])
    return AnalysisRequest(gait=gait, preset=i["preset"], side=i["side"], max_steps=i["max_steps"],
                           severity_pct=i["severity_pct"] if severity_pct is None else severity_pct,
                           gains=gains, contact=i["model"]["contact"])


def _figure_csv(curves, cases: dict[str, dict], path: Path, reference: dict | None) -> None:
    first = next(iter(cases.values()))
    table = {"percent": first["cycle"]["percent"]}
    for name, case in cases.items():
        leg = case["cycle"]["legs"][case["cycle"]["side"]]
        table.update({f"{name}.{c}": leg[c] for c in curves})
    if reference is not None:
        for c in curves:
            ref = reference["angle"][c.split("_")[0]]
            table[f"human_mean.{c}"], table[f"human_sd.{c}"] = ref["mean"], ref["sd"]
    pd.DataFrame(table).to_csv(path, index=False, float_format="%.10g")


def write_outputs(cases: dict[str, dict], out: Path, effect: bool = True) -> list[dict]:
    """Write the figures that can be drawn, their CSVs and REPORT.md; return the claim verdicts.

    ``effect``: also vary Λ and K around the cases' controller (:mod:`pathogait.paper.controller_effect`),
    its table in REPORT.md and its figure.
    """
    out.mkdir(parents=True, exist_ok=True)
    threshold = at_walkable_threshold(cases)
    drawn = []
    for stem, title, curves, names, band in FIGURES:
        source, note = cases, ""
        if not all(n in cases and cases[n]["status"] in WALKING for n in names):
            source, note = {**cases, **threshold}, " (at the largest severity that walks)"
        if not all(n in source and source[n]["status"] in WALKING for n in names):
            continue
        chosen = {n: source[n] for n in names}
        title += note + "; " + ", ".join(f"{n} {c['severity_pct']:.1f} %" for n, c in chosen.items() if n != "normal")
        reference = cases["normal"]["reference_curves"] if band else None
        cycle_figure(title, curves, chosen, reference).write_html(out / f"{stem}.html", include_plotlyjs="directory")
        _figure_csv(curves, chosen, out / f"{stem}.csv", reference)
        drawn.append(stem)
    used = assumptions_text(next(iter(cases.values())))
    verdicts = [{**v, "assumptions": used} for v in evaluate(cases, CLAIMS)]
    extra = evaluate({**cases, **threshold}, CLAIMS) if threshold else []
    hidden = []
    pathological = [_request_of(c) for n, c in cases.items() if n != "normal"]
    if effect and pathological:
        rows = controller_effect(pathological)
        effect_figure(rows).write_html(out / "controller_effect.html", include_plotlyjs="directory")
        pd.DataFrame(rows).to_csv(out / "controller_effect.csv", index=False, float_format="%.10g")
        hidden = effect_table(rows)
        drawn.append("controller_effect")
    (out / "REPORT.md").write_text(report_markdown(cases, verdicts, drawn, threshold, extra, hidden))
    return verdicts


def _claims_table(verdicts: list[dict]) -> list[str]:
    lines = ["| § | claim | verdict | the numbers | likely cause if not |", "|---|---|---|---|---|"]
    for v in verdicts:
        lines.append(f"| {v['section']} | {v['claim']} | **{v['verdict']}** | {v['evidence']} | {v['likely_cause']} |")
    return lines


def report_markdown(cases: dict[str, dict], verdicts: list[dict], drawn: list[str],
                    threshold: dict[str, dict] | None = None, extra: list[dict] = (), hidden: list[str] = ()) -> str:
    first = next(iter(cases.values()))
    gait = first["input"]["gait"]
    lines = ["# pathogait — the paper's experiments reproduced", "",
             f"Ephanov & Hurmuzlu (2001), §4. Gait: SL {gait['step_length_m']} m ({gait['step_length_reading']} "
             f"reading), Vp {gait['speed_m_s']} m/s, Hm {gait['clearance_m']} m, σ {gait['knee_bias_rad']} rad. "
             f"Assumptions, the same for every case and claim: {assumptions_text(first)} "
             "(docs/assumptions.md). Phases for the claims are placed from the model's own events.", "",
             "## Cases", "",
             "| case | status | step time (s) | sagittal GPS vs adults (°) | ground contact |", "|---|---|---|---|---|"]
    for name, case in cases.items():
        st = case["spatiotemporal"]
        gps = case["comparison"]["reference"]["sagittal_gps"] if case["comparison"] else None
        step = "—" if st is None else f"{st['step_time_s']:.3f}"
        score = "—" if gps is None else f"{gps:.1f}"
        lines.append(f"| {name} | {case['status']}: {case['message']} | {step} | {score} | "
                     f"{_contact_words(case['contact'])} |")
    lines += ["", "## Claims at the paper's severity", "", *_claims_table(verdicts)]
    if threshold:
        lines += ["", "## Claims at the largest severity that walks", "",
                  "Each preset that does not walk at the paper's severity is re-run at the largest severity at which "
                  "it still walks (bisected to 1 %); only the claims that change case are meaningful here.", ""]
        lines += [f"- {name}: walks up to {c['threshold']['walkable_up_to_pct']:.1f} %, fails from "
                  f"{c['threshold']['fails_at_pct']:.1f} % — at the threshold: {c['status']}" for name, c in
                  threshold.items()]
        changed = {v["key"] for v in verdicts if v["verdict"] == "not assessable"}
        lines += ["", *_claims_table([v for v in extra if v["key"] in changed])]
    if hidden:
        lines += ["", "## How much the controller hides", "", *hidden]
    lines += ["", "## Figures", ""] + [f"- [{stem}]({stem}.html) ([csv]({stem}.csv))" for stem in drawn]
    return "\n".join(lines) + "\n"


def _contact_words(c: dict) -> str:
    """What the ground did, in words."""
    if c["min_normal_force_n"] is None:
        return "—"
    if not c["violated"]:
        return f"pushes throughout (≥ {c['min_normal_force_n']:.0f} N)"
    if c["min_normal_force_n"] >= 0:
        return f"a landing impulse that pulls (step {c['first_violation']['step']})"
    return (f"would have to pull the foot down with up to {-c['min_normal_force_n']:.0f} N during "
            f"{c['negative_normal_share_pct']:.1f} % of stance (first at step {c['first_violation']['step']})")
