"""Plotly figures of the paper's Figures 2–5 from analysis results (plotting kept apart from computation)."""

from __future__ import annotations

import plotly.graph_objects as go
from plotly.subplots import make_subplots

#: Okabe–Ito colour-blind-safe palette.
COLOURS = {"human": "#999999", "normal": "#0072B2", "myelodysplasia": "#D55E00", "poliomyelitis": "#009E73",
           "poliomyelitis_hyperextension": "#CC79A7"}
LABELS = {"normal": "five-link model (normal)", "myelodysplasia": "myelodysplasia",
          "poliomyelitis": "poliomyelitis (σ = 0.2)", "poliomyelitis_hyperextension": "poliomyelitis (σ = −0.15)"}
TITLES = {"ankle_dorsiflexion_deg": "Ankle dorsiflexion (deg)", "knee_flexion_deg": "Knee flexion (deg)",
          "hip_flexion_deg": "Hip flexion (deg)", "knee_moment_nm": "Knee moment (N m, extensor +)",
          "hip_moment_nm": "Hip moment (N m, extensor +)"}


def _leg(case: dict) -> dict:
    return case["cycle"]["legs"][case["cycle"]["side"]]


def _phase_shapes(fig, case: dict, rows: int) -> None:
    for k, phase in enumerate(case["phases"]["standard"]):
        for row in range(1, rows + 1):
            fig.add_vrect(x0=phase["start_pct"], x1=phase["end_pct"], fillcolor="#000000",
                          opacity=0.04 if k % 2 else 0.0, line_width=0, row=row, col=1)
        fig.add_annotation(x=(phase["start_pct"] + phase["end_pct"]) / 2, y=1.0, yref="paper", text=phase["name"],
                           showarrow=False, font={"size": 10})


def cycle_figure(title: str, curves: tuple[str, ...], cases: dict[str, dict], reference: dict | None = None):
    """Stacked panels of ``curves`` over the gait cycle for each case (reference leg), with a human band."""
    fig = make_subplots(rows=len(curves), cols=1, shared_xaxes=True, vertical_spacing=0.05,
                        subplot_titles=[TITLES[c] for c in curves])
    first = next(iter(cases.values()))
    pct = first["cycle"]["percent"]
    for row, curve in enumerate(curves, start=1):
        if reference is not None:
            joint, quantity = curve.split("_")[0], "moment" if curve.endswith("_nm") else "angle"
            ref = reference[quantity][joint]
            upper = [m + s for m, s in zip(ref["mean"], ref["sd"])]
            lower = [m - s for m, s in zip(ref["mean"], ref["sd"])]
            fig.add_trace(go.Scatter(x=pct + pct[::-1], y=upper + lower[::-1], fill="toself", line_width=0,
                                     fillcolor="rgba(153,153,153,0.35)", name=f"human ± 1 SD ({reference['title']})",
                                     legendgroup="human", showlegend=row == 1), row=row, col=1)
            fig.add_trace(go.Scatter(x=pct, y=ref["mean"], line={"color": COLOURS["human"], "dash": "dash"},
                                     name="human (mean)", legendgroup="humanmean", showlegend=row == 1), row=row, col=1)
        for name, case in cases.items():
            fig.add_trace(go.Scatter(x=pct, y=_leg(case)[curve], line={"color": COLOURS[name], "width": 2.5},
                                     name=LABELS[name], legendgroup=name, showlegend=row == 1), row=row, col=1)
    _phase_shapes(fig, first, len(curves))
    fig.update_xaxes(title_text="Percent gait cycle", row=len(curves), col=1, range=[0, 100])
    fig.update_layout(title=title, height=300 * len(curves), template="plotly_white")
    return fig
