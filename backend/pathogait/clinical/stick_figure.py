"""Joint positions over a gait cycle for the dashboard's stick-figure animation (m, world frame)."""

from __future__ import annotations

import numpy as np

from pathogait.clinical.cycle import PERCENT, LegCycle
from pathogait.engine.results import SimulationResult
from pathogait.physics.model import BipedParameters, point_positions

POINTS = ("stance_foot", "stance_knee", "hip", "torso_top", "swing_knee", "swing_tip")


def stick_figure(result: SimulationResult, cycle: LegCycle, params: BipedParameters = BipedParameters()) -> dict:
    """Per cycle sample: x and y of each point, the stance foot of the cycle's first step at x = 0.

    Returns {"percent", "stance_side", "points": name -> {"x": [...], "y": [...]}}; "stance_foot" and
    "swing_tip" refer to the leg in stance at that sample.
    """
    tr = result.trajectory
    k_stance, k_swing = cycle.steps
    times = PERCENT / 100 * cycle.duration_s
    xs = {name: np.empty(len(times)) for name in POINTS}
    ys = {name: np.empty(len(times)) for name in POINTS}
    sides = np.empty(len(times), dtype=object)
    foot_x = 0.0
    for k, in_step, local in ((k_stance, times <= cycle.stance_s, times),
                              (k_swing, times > cycle.stance_s, times - cycle.stance_s)):
        m = tr.step == k
        t_step = tr.t[m] - tr.t[m][0]
        qs = np.stack([np.interp(local[in_step], t_step, tr.q[m][:, i]) for i in range(5)], axis=1)
        for name in POINTS:
            xy = np.zeros((len(qs), 2)) if name == "stance_foot" else point_positions(params.points[name], qs)
            xs[name][in_step] = xy[:, 0] + foot_x
            ys[name][in_step] = xy[:, 1]
        sides[in_step] = str(tr.stance_side[m][0])
        foot_x = result.steps[k_stance].step_length_m
    return {"percent": PERCENT.tolist(), "stance_side": sides.tolist(),
            "points": {name: {"x": xs[name].tolist(), "y": ys[name].tolist()} for name in POINTS}}
