"""A walk over time, compactly, for the dashboard: the stance foot's ground reaction of every walk, and for a
walk that failed the plotted leg's angles and moments and the stick figure up to the failure.

Both are the stored trajectory (sampled every ``SimulationOptions.sample_dt_s``) thinned to at most
``MAX_SAMPLES`` samples by a fixed stride; the last sample (the failure) is always kept, and so is the sample
of the smallest normal reaction in ``ground_reaction``. Angles and moments follow docs/design.md §5 (the
conventions of :mod:`pathogait.clinical.cycle`).
"""

from __future__ import annotations

import numpy as np

from pathogait.clinical.cycle import ANGLES, MOMENTS, leg_signals
from pathogait.clinical.stick_figure import POINTS
from pathogait.engine.results import SimulationResult
from pathogait.physics.model import BipedParameters, point_positions

MAX_SAMPLES = 600


def _thinned(n: int, keep: tuple[int, ...] = ()) -> np.ndarray:
    """Indices 0, s, 2s, … of ``n`` samples (at most MAX_SAMPLES), the last and ``keep`` included."""
    stride = max(1, -(-n // MAX_SAMPLES))
    return np.unique(np.concatenate([np.arange(0, n, stride), [n - 1], keep])).astype(int)


def _values(array: np.ndarray, digits: int = 4) -> list[float]:
    return np.round(array.astype(float), digits).tolist()


def ground_reaction(result: SimulationResult) -> dict | None:
    """The stance foot's reaction (N) over the walk: time_s since it began, step, normal_n (up positive) and
    tangential_n (forward positive); None if nothing was simulated."""
    tr = result.trajectory
    if not len(tr.t):
        return None
    i = _thinned(len(tr.t), (int(np.argmin(tr.grf[:, 1])),))
    return {"time_s": _values(tr.t[i]), "step": tr.step[i].tolist(), "normal_n": _values(tr.grf[i, 1], 2),
            "tangential_n": _values(tr.grf[i, 0], 2)}


def failure_timeline(result: SimulationResult, side: str, params: BipedParameters = BipedParameters()) -> dict | None:
    """What a walk that did not keep walking did, up to its end: per sample time_s, step, stance_side, the
    six clinical curves of leg ``side`` (ANGLES in deg, MOMENTS in N m, as in a gait cycle) and the stick
    figure's points (m, the first stance foot at x = 0); failure_time_s. None for a walking result or an
    empty trajectory."""
    tr = result.trajectory
    if result.walking or not len(tr.t):
        return None
    i = _thinned(len(tr.t))
    q, dq, torque, steps, stance = tr.q[i], tr.dq[i], tr.torque_applied[i], tr.step[i], tr.stance_side[i]
    curves = {key: np.empty(len(i)) for key in ANGLES + MOMENTS}
    for role, rows in (("stance", stance == side), ("swing", stance != side)):
        angle, moment, _ = leg_signals(q[rows], dq[rows], torque[rows], role)
        for joint, a_key, m_key in zip(("hip", "knee", "ankle"), ANGLES, MOMENTS):
            curves[a_key][rows] = angle[joint]
            curves[m_key][rows] = moment[joint]
    lengths = np.array([s.step_length_m for s in result.steps])
    foot_x = np.array([lengths[:k].sum() for k in steps])
    points = {}
    for name in POINTS:
        xy = np.zeros((len(i), 2)) if name == "stance_foot" else point_positions(params.points[name], q)
        points[name] = {"x": _values(xy[:, 0] + foot_x), "y": _values(xy[:, 1])}
    end = result.failure.time_s if result.failure else float(tr.t[-1])
    return {"time_s": _values(tr.t[i]), "step": steps.tolist(), "stance_side": [str(s) for s in stance],
            **{key: _values(c, 3) for key, c in curves.items()}, "points": points, "failure_time_s": end}
