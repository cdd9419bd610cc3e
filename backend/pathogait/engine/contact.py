"""Stance-foot contact: the two models, and what the ground did in a walk (docs/assumptions.md, "Contact model").

* ``pinned`` (default, the paper's model): the stance foot is a pin joint. The ground supplies whatever
  reaction the motion needs, pulling as well as pushing, and so does the landing impulse. A negative
  normal reaction, or a non-positive normal impulse at touchdown, is reported as a violation of
  unilateral contact; the walk goes on.
* ``unilateral``: the ground can only push. A negative normal reaction ends the walk as ``failed`` (cause
  ``flight``), a non-positive normal impulse as ``failed`` (cause ``impulse``).

Under both, a trailing foot that does not lift off at impact still fails the walk (``no-lift-off``): that
foot is not the pinned one, and the paper's impact model itself assumes it leaves the ground.

The ground reaction is the trajectory's own, ``Trajectory.grf`` = m (a_com + g ŷ) on the stance foot.
Shares are of stance time, each sample weighted by the trapezoid rule within its step.
"""

from __future__ import annotations

import numpy as np

from pathogait.engine.results import SimulationResult, Trajectory

CONTACT_MODELS = ("pinned", "unilateral")
DEFAULT_CONTACT = "pinned"


def time_weights(t: np.ndarray, step: np.ndarray) -> np.ndarray:
    """Trapezoid weights (s) of each sample within its own step: half of each neighbouring interval."""
    w = np.zeros(len(t))
    if len(t) < 2:
        return w
    dt = np.diff(t)
    same = step[1:] == step[:-1]
    half = np.where(same, dt / 2, 0.0)
    w[:-1] += half
    w[1:] += half
    return w


def friction_ratio(grf: np.ndarray) -> np.ndarray:
    """|Fx| / Fy per sample where the ground pushes (Fy > 0); 0 where it does not (no friction can act there)."""
    fy = grf[:, 1]
    return np.where(fy > 0, np.abs(grf[:, 0]) / np.where(fy > 0, fy, 1.0), 0.0)


def contact_block(result: SimulationResult, model: str) -> dict:
    """The ``contact`` block of an analysis: what the ground did over the whole walk simulated.

    min_normal_force_n (N), negative_normal_share_pct (% of stance time with Fy < 0), first_violation (step,
    1-based as ``failure.step``, and time since the walk began, s) of unilateral contact — the first sample
    with Fy < 0 or the touchdown of a step with a non-positive normal impulse, whichever is first —,
    max_friction_ratio (|Fx|/Fy where Fy > 0) and friction_above_1_share_pct (% of stance time with
    |Fx| > Fy > 0). The numbers are None when nothing was simulated.
    """
    tr = result.trajectory
    first = _first_violation(tr, result)
    block = {"model": model, "violated": first is not None, "first_violation": first}
    if len(tr.t) == 0:
        return {**block, "min_normal_force_n": None, "negative_normal_share_pct": None,
                "max_friction_ratio": None, "friction_above_1_share_pct": None}
    w = time_weights(tr.t, tr.step)
    total = w.sum() or 1.0
    ratio = friction_ratio(tr.grf)
    return {**block, "min_normal_force_n": float(tr.grf[:, 1].min()),
            "negative_normal_share_pct": float(100 * w[tr.grf[:, 1] < 0].sum() / total),
            "max_friction_ratio": float(ratio.max()),
            "friction_above_1_share_pct": float(100 * w[ratio > 1].sum() / total)}


def _first_violation(tr: Trajectory, result: SimulationResult) -> dict | None:
    """Earliest negative normal reaction or non-positive landing impulse, as {step (1-based), time_s}."""
    events = []
    negative = np.flatnonzero(tr.grf[:, 1] < 0)
    if negative.size:
        i = int(negative[0])
        events.append((float(tr.t[i]), int(tr.step[i]) + 1))
    if result.failure is not None and result.failure.cause == "impulse":
        events.append((result.failure.time_s, result.failure.step))
    t_end = 0.0
    for s in result.steps:
        t_end += s.duration_s
        if s.impulse_ns[1] <= 0:
            events.append((t_end, s.index + 1))
            break
    if not events:
        return None
    time_s, step = min(events)
    return {"step": step, "time_s": time_s}
