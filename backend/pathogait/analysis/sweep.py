"""Severity sweep of a pathology preset: each severity's status and summary metrics, and the walkable threshold.

The threshold is the largest severity at which the model still walks, bisected to ``tolerance_pct``
(percentage points of severity) between the largest walking and the smallest non-walking severity of the
sweep. Bisection assumes one threshold; ``monotone`` says whether the listed severities agreed with that.
Evaluation is pluggable (``evaluate`` maps a list of requests to their summaries) so that a caller can spread
the analyses over processes.
"""

from __future__ import annotations

from dataclasses import replace
from typing import Callable, Sequence

from pathogait.analysis.analyse import analyse
from pathogait.analysis.request import AnalysisRequest
from pathogait.clinical.presets import PRESETS
from pathogait.engine.results import WALKING_STATUSES as WALKING
from pathogait.errors import PathogaitError

TOLERANCE_PCT = 1.0

Evaluate = Callable[[list[AnalysisRequest]], list[dict]]


def summarise(out: dict) -> dict:
    """Summary of one :func:`~pathogait.analysis.analyse` result (metrics None without a gait cycle).

    sagittal_gps_deg: sagittal GPS against the reference (deg); gvs_normal_deg: GVS per joint against the
    model's normal gait (deg); effort_abs_impulse_nms: ∫|τ| dt over the cycle per joint of the cycle's leg and
    their total (N m s); effort_change_pct: its change from the model's normal gait per joint and in total (%);
    step_time_s: half the stride time (s).
    """
    side = out["input"]["side"]
    effort = change = None
    if out["effort"] is not None:
        windows = out["effort"][side]
        per_joint = {joint: w["cycle"]["abs_impulse_nms"] for joint, w in windows.items()}
        effort = {**per_joint, "total": sum(per_joint.values())}
        change = _effort_change(windows)
    normal = None if out["comparison"] is None else out["comparison"]["model_normal"]
    return {
        "severity_pct": out["severity_pct"], "status": out["status"], "message": out["message"],
        "walking": out["status"] in WALKING,
        "sagittal_gps_deg": None if out["comparison"] is None else out["comparison"]["reference"]["sagittal_gps"],
        "gvs_normal_deg": None if normal is None else {j: v["gvs"] for j, v in normal["joints"].items()},
        "effort_abs_impulse_nms": effort,
        "effort_change_pct": change,
        "step_time_s": None if out["spatiotemporal"] is None else out["spatiotemporal"]["step_time_s"],
    }


def _effort_change(windows: dict) -> dict:
    """∫|τ| dt change from the model's normal gait (%) per joint and in total (None where normal is zero)."""
    out = {joint: w["change_from_normal_pct"] for joint, w in windows.items()}
    if any(v is None or v <= -100 for v in out.values()):  # a normal impulse of zero cannot be recovered
        return {**out, "total": None}
    total = sum(w["cycle"]["abs_impulse_nms"] for w in windows.values())
    normal = sum(w["cycle"]["abs_impulse_nms"] / (1 + w["change_from_normal_pct"] / 100) for w in windows.values())
    return {**out, "total": 100 * (total / normal - 1) if normal > 0 else None}


def evaluate_point(request: AnalysisRequest, data_dir=None) -> dict:
    """Analyse one request and summarise it."""
    return summarise(analyse(request, data_dir))


def sweep(base: AnalysisRequest, severities: Sequence[float], *, tolerance_pct: float = TOLERANCE_PCT,
          data_dir=None, evaluate: Evaluate | None = None) -> dict:
    """``base`` at each severity (%), then the walkable threshold; JSON-ready.

    Returns preset, side, points (one summary per severity, ascending) and threshold (see
    :func:`walkable_threshold`). ``evaluate`` defaults to :func:`evaluate_point` in this process.
    """
    limit = PRESETS[base.preset].max_severity_pct
    values = sorted(set(float(s) for s in severities))
    if not values or values[0] < 0 or values[-1] > limit:
        raise PathogaitError("severities", f"need at least one severity, each in [0, {limit:.1f}] % for "
                                           f"{base.preset}, got {list(severities)!r}")
    if not tolerance_pct > 0:
        raise PathogaitError("tolerance_pct", f"must be positive, got {tolerance_pct!r}")
    if evaluate is None:
        def evaluate(requests):
            return [evaluate_point(r, data_dir) for r in requests]

    def run(values: list[float]) -> list[dict]:
        return evaluate([replace(base, severity_pct=v) for v in values])

    points = run(values)
    return {"preset": base.preset, "side": base.side, "points": points,
            "threshold": walkable_threshold(points, limit, lambda s: run([s])[0], tolerance_pct)}


def walkable_threshold(points: list[dict], limit_pct: float, probe: Callable[[float], dict],
                       tolerance_pct: float = TOLERANCE_PCT) -> dict:
    """Bisect between the largest walking and the smallest non-walking severity of ``points``.

    ``probe(severity)`` evaluates one more severity. Probes 0 and ``limit_pct`` first when the points do not
    bracket a threshold. Returns walkable_up_to_pct (None if the model does not walk even at 0 %),
    fails_at_pct (None if it walks up to ``limit_pct``), tolerance_pct, monotone and the probes made.
    """
    seen = {p["severity_pct"]: p["walking"] for p in points}
    probes: list[dict] = []

    def walks(severity: float) -> bool:
        if severity not in seen:
            probes.append(probe(severity))
            seen[severity] = probes[-1]["walking"]
        return seen[severity]

    failing = [s for s, ok in seen.items() if not ok]
    hi = min(failing) if failing else None
    monotone = hi is None or not any(ok and s > hi for s, ok in seen.items())
    result = {"walkable_up_to_pct": None, "fails_at_pct": hi, "tolerance_pct": tolerance_pct,
              "monotone": monotone, "probes": probes}
    if hi is None:
        if walks(limit_pct):
            return {**result, "walkable_up_to_pct": limit_pct}
        hi = limit_pct
    below = [s for s, ok in seen.items() if ok and s < hi]
    if not below and not walks(0.0):
        return {**result, "fails_at_pct": 0.0}
    lo = max(below, default=0.0)
    while hi - lo > tolerance_pct:
        mid = (lo + hi) / 2
        if walks(mid):
            lo = mid
        else:
            hi = mid
    return {**result, "walkable_up_to_pct": lo, "fails_at_pct": hi}
