"""Joint positions over a gait cycle for the dashboard's stick-figure animation (m, world frame)."""

from __future__ import annotations

import numpy as np

from .gaitcycle import PERCENT, LegCycle
from .model import BipedParameters, positions
from .simulate import SimulationResult

POINTS = ("stance_foot", "stance_knee", "hip", "torso_top", "swing_knee", "swing_tip")


def stick_figure(result: SimulationResult, cycle: LegCycle, params: BipedParameters = BipedParameters()) -> dict:
    """Per cycle sample: x and y of each point, the stance foot of the cycle's first step at x = 0.

    Returns {"percent", "stance_side", "points": name -> {"x": [...], "y": [...]}}; "stance_foot" and
    "swing_tip" refer to the leg in stance at that sample.
    """
    tr = result.trajectory
    k_stance, k_swing = cycle.steps
    foot_x = {k_stance: 0.0, k_swing: result.steps[k_stance].step_length_m}
    times = PERCENT / 100 * cycle.duration_s
    xs = {name: [] for name in POINTS}
    ys = {name: [] for name in POINTS}
    sides = []
    for t in times:
        k = k_stance if t <= cycle.stance_s else k_swing
        local = t if k == k_stance else t - cycle.stance_s
        m = tr.step == k
        t_step = tr.t[m] - tr.t[m][0]
        q = np.array([np.interp(local, t_step, tr.q[m][:, i]) for i in range(5)])
        pts = positions(q, params)
        for name in POINTS:
            xs[name].append(float(pts[name][0] + foot_x[k]))
            ys[name].append(float(pts[name][1]))
        sides.append(str(tr.stance_side[m][0]))
    return {"percent": PERCENT.tolist(), "stance_side": sides,
            "points": {name: {"x": xs[name], "y": ys[name]} for name in POINTS}}
