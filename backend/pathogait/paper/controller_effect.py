"""How much the controller hides: a weakness moved out of the joint angles and into the torques as Λ and K grow.

Each pathological case is re-analysed with the sliding-surface slope Λ and the switching gain K varied (the
other assumptions kept). The model's normal gait does not depend on Λ or K (s ≡ 0 there), so every row is
compared with the same normal gait: the GVS per joint of the affected leg's angles against it (deg), their
sagittal GPS, and the change of effort ∫|τ|dt per joint from it (%).
"""

from __future__ import annotations

from dataclasses import replace

import plotly.graph_objects as go
from plotly.subplots import make_subplots

from pathogait.analysis.analyse import analyse
from pathogait.analysis.request import AnalysisRequest
from pathogait.engine.results import WALKING_STATUSES
from pathogait.vocabulary import JOINTS

LAMS = (20.0, 30.0, 40.0, 60.0)
KS = (10.0, 20.0, 50.0)


def controller_effect(requests: list[AnalysisRequest], lams=LAMS, ks=KS) -> list[dict]:
    """One row per request × Λ (the same for all four constraints) × K: status, GVS and effort change per joint."""
    rows = []
    for base in requests:
        for lam in lams:
            for k in ks:
                gains = replace(base.gains, lam=(lam,) * 4, k=k)
                out = analyse(replace(base, gains=gains))
                rows.append(_row(out, lam, k))
    return rows


def _row(out: dict, lam: float, k: float) -> dict:
    row = {"preset": out["preset"], "severity_pct": out["severity_pct"], "lam": lam, "k": k,
           "status": out["status"], "walking": out["status"] in WALKING_STATUSES, "gps_vs_normal_deg": None}
    row.update({f"gvs_{j}_deg": None for j in JOINTS})
    row.update({f"effort_change_{j}_pct": None for j in JOINTS})
    versus = out["comparison"]["model_normal"] if out["comparison"] else None
    if versus is None:
        return row
    side = out["input"]["side"]
    row["gps_vs_normal_deg"] = versus["sagittal_gps"]
    for j in JOINTS:
        row[f"gvs_{j}_deg"] = versus["joints"][j]["gvs"]
        row[f"effort_change_{j}_pct"] = out["effort"][side][j]["change_from_normal_pct"]
    return row


def _num(v, fmt: str) -> str:
    return "—" if v is None else format(v, fmt)


def effect_table(rows: list[dict]) -> list[str]:
    """Markdown lines: the rows, and what they show."""
    lines = ["Each case at its severity, Λ (all four constraints) and K varied, the other assumptions kept; "
             "against the model's own normal gait (the same for every Λ and K, s ≡ 0 there): GVS of the "
             "affected leg's angles (°) and the change of its effort ∫|τ|dt (%). The spread over the grid, per "
             "case: how far the controller's strength moves the weakness between the angles and the torques."]
    lines += [""]
    for preset in dict.fromkeys(r["preset"] for r in rows):
        walked = [r for r in rows if r["preset"] == preset and r["gps_vs_normal_deg"] is not None]
        if not walked:
            lines.append(f"- {preset}: no Λ, K of the grid walks a cycle")
            continue
        gps = [r["gps_vs_normal_deg"] for r in walked]
        spans = ", ".join(f"{j} {min(r[f'effort_change_{j}_pct'] for r in walked):+.0f}…"
                          f"{max(r[f'effort_change_{j}_pct'] for r in walked):+.0f} %" for j in JOINTS)
        lines.append(f"- {preset}: {len(walked)} of {sum(r['preset'] == preset for r in rows)} walk; GPS vs normal "
                     f"{min(gps):.2f}–{max(gps):.2f}°; effort change {spans}")
    lines += ["", "| case | Λ (1/s) | K (rad/s²) | status | GPS vs normal (°) | GVS hip / knee / ankle (°) | "
              "effort change hip / knee / ankle (%) |", "|---|---|---|---|---|---|---|"]
    for r in rows:
        gvs = " / ".join(_num(r[f"gvs_{j}_deg"], ".2f") for j in JOINTS)
        eff = " / ".join(_num(r[f"effort_change_{j}_pct"], "+.1f") for j in JOINTS)
        lines.append(f"| {r['preset']} {r['severity_pct']:g} % | {r['lam']:g} | {r['k']:g} | {r['status']} | "
                     f"{_num(r['gps_vs_normal_deg'], '.2f')} | {gvs} | {eff} |")
    return lines


def effect_figure(rows: list[dict]):
    """GPS against the normal gait (top) and the knee's and hip's effort change (bottom) against Λ, per case and K."""
    fig = make_subplots(rows=3, cols=1, shared_xaxes=True, vertical_spacing=0.06,
                        subplot_titles=["Sagittal GPS vs the model's normal gait (deg)",
                                        "Knee effort change from normal (%)", "Hip effort change from normal (%)"])
    dashes = ("dot", "solid", "dash", "dashdot")
    colours = ("#D55E00", "#009E73", "#CC79A7", "#0072B2")
    presets = list(dict.fromkeys(r["preset"] for r in rows))
    ks = list(dict.fromkeys(r["k"] for r in rows))
    for pi, preset in enumerate(presets):
        for ki, k in enumerate(ks):
            sel = [r for r in rows if r["preset"] == preset and r["k"] == k]
            x = [r["lam"] for r in sel]
            for row, key in ((1, "gps_vs_normal_deg"), (2, "effort_change_knee_pct"), (3, "effort_change_hip_pct")):
                fig.add_trace(go.Scatter(x=x, y=[r[key] for r in sel], mode="lines+markers",
                                         line={"color": colours[pi % 4], "dash": dashes[ki % 4]},
                                         name=f"{preset}, K = {k:g}", legendgroup=f"{preset}{k}",
                                         showlegend=row == 1), row=row, col=1)
    fig.update_xaxes(title_text="Sliding-surface slope Λ (1/s)", row=3, col=1)
    fig.update_layout(title="How much the controller hides: weakness in the angles vs in the torques",
                      height=900, template="plotly_white")
    return fig
