"""One gait cycle of a leg, normalised to 0–100 %, in clinical conventions (docs/design.md §5).

A cycle is two steps of the walk: the leg's stance step, then its swing step, contact to contact; time is
normalised over the cycle's own duration (the stance share is the first step's share of the cycle, 50 % in a
symmetric gait). Clinical sagittal angles in degrees, flexion positive:

* stance: hip = −q3, knee = q2, ankle dorsiflexion = −q1 (a virtual foot perpendicular to the shank, flat);
* swing: hip = q4, knee = q5, ankle dorsiflexion = −θ5 (a virtual foot kept level).

Joint moments in N m, internal, extensor (ankle: plantarflexor) positive, as gait labs report them:
stance ankle T1, knee −T2, hip T3; swing knee −T5, hip −T4, ankle 0 (point foot).
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np

from pathogait.engine.results import SimulationResult
from pathogait.errors import PathogaitError
from pathogait.physics.model import B, BipedParameters, point_positions
from pathogait.vocabulary import SIDES, other_side

PERCENT = np.linspace(0.0, 100.0, 101)

ANGLES = ("hip_flexion_deg", "knee_flexion_deg", "ankle_dorsiflexion_deg")
MOMENTS = ("hip_moment_nm", "knee_moment_nm", "ankle_moment_nm")
#: (role, joint) → (row r with coordinate = q·r, sign a with flexion angle = a·q·r, torque index or None).
#: The moment (extensor positive) is −a·T[index] and the extension rate −a·q̇·r, so moment × rate is the
#: joint power T·q̇ of that coordinate.
_E = np.eye(5)
_JOINT_MAP = {
    ("stance", "hip"): (_E[2], -1.0, 2), ("stance", "knee"): (_E[1], 1.0, 1), ("stance", "ankle"): (_E[0], -1.0, 0),
    ("swing", "hip"): (_E[3], 1.0, 3), ("swing", "knee"): (_E[4], 1.0, 4), ("swing", "ankle"): (B[4], -1.0, None),
}


@dataclass(frozen=True)
class LegCycle:
    """One leg's cycle on ``PERCENT``: angles (deg) and moments (N m), plus the fine-grid data for effort."""

    side: str
    steps: tuple[int, int]  # indices of its stance and swing step
    stance_s: float
    swing_s: float
    curves: dict[str, np.ndarray]  # ANGLES and MOMENTS, each (101,)
    time_s: np.ndarray  # (n,) fine grid over the cycle, s since its contact
    torque_nm: dict[str, np.ndarray]  # joint → (n,) applied torque in the moment convention
    rate_rad_s: dict[str, np.ndarray]  # joint → (n,) joint angular velocity in the same convention
    events_pct: dict[str, float]

    @property
    def duration_s(self) -> float:
        return self.stance_s + self.swing_s

    @property
    def toe_off_pct(self) -> float:
        return 100.0 * self.stance_s / self.duration_s


def _last_cycle_steps(result: SimulationResult, side: str) -> tuple[int, int]:
    """Indices (stance step, swing step) of the last complete cycle of ``side``."""
    steps = result.steps
    for k in range(len(steps) - 2, -1, -1):
        if steps[k].stance_side == side:
            return k, k + 1
    raise PathogaitError("side", f"the walk has no complete gait cycle of the {side} leg "
                                           f"({len(steps)} steps walked)")


def _step_samples(result: SimulationResult, k: int):
    tr = result.trajectory
    m = tr.step == k
    return tr.t[m] - tr.t[m][0], tr.q[m], tr.dq[m], tr.torque_applied[m]


def leg_signals(q, dq, torque, role: str) -> tuple[dict, dict, dict]:
    """Clinical angle (deg), moment (N m) and extension rate (rad/s) per joint of one leg in one step, the leg
    in ``role`` ("stance" or "swing"); ``q``, ``dq`` (n, 5), ``torque`` (n, 5) applied torques."""
    angle, moment, rate = {}, {}, {}
    for joint in ("hip", "knee", "ankle"):
        r, a, index = _JOINT_MAP[(role, joint)]
        angle[joint] = np.degrees(a * (q @ r))
        moment[joint] = np.zeros(len(q)) if index is None else -a * torque[:, index]
        rate[joint] = -a * (dq @ r)
    return angle, moment, rate


def leg_cycle(result: SimulationResult, side: str, fine_points: int = 1001,
              params: BipedParameters = BipedParameters()) -> LegCycle:
    """The last complete cycle of leg ``side`` (its stance step, then its swing step)."""
    if side not in SIDES:
        raise PathogaitError("side", f"must be right or left, got {side!r}")
    k_stance, k_swing = _last_cycle_steps(result, side)
    parts = []
    for k, role in ((k_stance, "stance"), (k_swing, "swing")):
        t, q, dq, torque = _step_samples(result, k)
        parts.append((t, q, dq, leg_signals(q, dq, torque, role)))
    stance_s, swing_s = parts[0][0][-1], parts[1][0][-1]
    duration = stance_s + swing_s
    pct_t, fine_t = PERCENT / 100 * duration, np.linspace(0.0, duration, fine_points)
    curves, torque, rate = {}, {}, {}
    for joint, angle, moment in zip(("hip", "knee", "ankle"), ANGLES, MOMENTS):
        curves[angle] = _piecewise(pct_t, stance_s, parts, 0, joint)
        curves[moment] = _piecewise(pct_t, stance_s, parts, 1, joint)
        torque[joint] = _piecewise(fine_t, stance_s, parts, 1, joint)
        rate[joint] = _piecewise(fine_t, stance_s, parts, 2, joint)
    events = _events(parts, stance_s, duration, params)
    return LegCycle(side, (k_stance, k_swing), float(stance_s), float(swing_s), curves, fine_t, torque,
                    rate, events)


def _piecewise(grid, stance_s, parts, which, joint):
    """Interpolate a signal over the cycle: the stance step up to stance_s (inclusive), then the swing step."""
    (t0, *_, sig0), (t1, *_, sig1) = parts
    first = np.interp(grid, t0, sig0[which][joint])
    second = np.interp(grid - stance_s, t1, sig1[which][joint])
    return np.where(grid <= stance_s, first, second)


def _events(parts, stance_s, duration, params) -> dict[str, float]:
    """Model events (% of the cycle): toe-off (= opposite contact), feet adjacent in swing, tibia vertical."""
    t1, q1 = parts[1][0], parts[1][1]
    tip_x = point_positions(params.points["swing_tip"], q1)[:, 0]
    theta5 = q1 @ B[4]
    out = {"toe_off": 100 * stance_s / duration, "opposite_contact": 100 * stance_s / duration}
    # both signals rise through zero: the swinging tip passes the stance foot; the shank passes vertical
    for name, signal in (("feet_adjacent", tip_x), ("tibia_vertical", theta5)):
        crossing = np.flatnonzero((signal[:-1] < 0) & (signal[1:] >= 0))
        if crossing.size:
            i = crossing[0]
            tc = t1[i] + (t1[i + 1] - t1[i]) * (0 - signal[i]) / (signal[i + 1] - signal[i])
            out[name] = 100 * (stance_s + tc) / duration
    return out


def both_legs(result: SimulationResult, side: str) -> dict[str, LegCycle]:
    """Cycles of leg ``side`` (first) and of the other leg."""
    return {leg: leg_cycle(result, leg) for leg in (side, other_side(side))}
