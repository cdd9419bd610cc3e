"""One gait cycle of a leg, normalised to 0–100 %, in clinical conventions (DESIGN.md §5).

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
from types import MappingProxyType

import numpy as np

from .errors import PathogaitError
from .model import B, BipedParameters, point_positions
from .pathology import SIDES, other_side
from .simulate import SimulationResult

PERCENT = np.linspace(0.0, 100.0, 101)

#: Rancho Los Amigos phases, human standard (% of the cycle).
RANCHO_PHASES = MappingProxyType({
    "IC": (0.0, 2.0), "LR": (2.0, 12.0), "MSt": (12.0, 31.0), "TSt": (31.0, 50.0),
    "PSw": (50.0, 62.0), "ISw": (62.0, 75.0), "MSw": (75.0, 87.0), "TSw": (87.0, 100.0),
})
#: Human toe-off (% of the cycle) of the standard phases.
HUMAN_TOE_OFF_PCT = 62.0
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
    raise PathogaitError("reference_side", f"the walk has no complete gait cycle of the {side} leg "
                                           f"({len(steps)} steps walked)")


def _step_samples(result: SimulationResult, k: int):
    tr = result.trajectory
    m = tr.step == k
    return tr.t[m] - tr.t[m][0], tr.q[m], tr.dq[m], tr.torque_applied[m]


def _leg_signals(q, dq, torque, role: str) -> tuple[dict, dict, dict]:
    """Clinical angle (deg), moment (N m) and extension rate (rad/s) per joint of one leg in one step."""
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
        raise PathogaitError("reference_side", f"must be right or left, got {side!r}")
    k_stance, k_swing = _last_cycle_steps(result, side)
    parts = []
    for k, role in ((k_stance, "stance"), (k_swing, "swing")):
        t, q, dq, torque = _step_samples(result, k)
        parts.append((t, q, dq, _leg_signals(q, dq, torque, role)))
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


def model_phases(events: dict[str, float]) -> dict[str, tuple[float, float]]:
    """Rancho phases placed from the model's events.

    The model has no double support, heel rise or opposite toe-off, so the five stance phases keep their
    human proportions of stance (standard boundaries × toe-off / 62 %); the swing phases are bounded by the
    model's own toe-off, feet-adjacent and tibia-vertical events (standard swing proportions where an event
    is missing).
    """
    toe_off = events["toe_off"]
    scale = toe_off / HUMAN_TOE_OFF_PCT
    out = {name: (a * scale, b * scale) for name, (a, b) in RANCHO_PHASES.items() if b <= HUMAN_TOE_OFF_PCT}
    swing = 100.0 - toe_off

    def standard(p):
        return toe_off + (p - HUMAN_TOE_OFF_PCT) / (100 - HUMAN_TOE_OFF_PCT) * swing

    adjacent = events.get("feet_adjacent", standard(75.0))
    vertical = events.get("tibia_vertical", standard(87.0))
    vertical = max(vertical, adjacent)
    out.update({"ISw": (toe_off, adjacent), "MSw": (adjacent, vertical), "TSw": (vertical, 100.0)})
    return out


def spatiotemporal(result: SimulationResult, cycle: LegCycle) -> dict[str, float]:
    """Step and stride time (s), cadence (steps/min), step and stride length (m), speed (m/s), stance (%)."""
    a, b = (result.steps[k] for k in cycle.steps)
    stride = cycle.duration_s
    return {
        "step_time_s": stride / 2,
        "stance_step_time_s": a.duration_s,
        "swing_step_time_s": b.duration_s,
        "stride_time_s": stride,
        "cadence_steps_per_min": 120.0 / stride,
        "step_length_m": (a.step_length_m + b.step_length_m) / 2,
        "stride_length_m": a.step_length_m + b.step_length_m,
        "speed_m_s": (a.step_length_m + b.step_length_m) / stride,
        "stance_pct": cycle.toe_off_pct,
    }


def effort(cycle: LegCycle, phases: dict[str, tuple[float, float]] | None = None) -> dict:
    """Control effort per joint, over the cycle and per phase.

    RMS torque (N m), ∫|τ| dt (N m s), positive and negative mechanical work ∫ max(P, 0) dt,
    ∫ min(P, 0) dt (J) with joint power P = moment × joint rate (both in the extension-positive convention).
    """
    phases = RANCHO_PHASES if phases is None else phases
    t = cycle.time_s
    pct = 100 * t / cycle.duration_s
    windows = {"cycle": (0, len(t) - 1)}
    for name, (a, b) in phases.items():
        inside = np.flatnonzero((pct >= a) & (pct <= b))  # contiguous: t ascends
        windows[name] = (inside[0], inside[-1]) if len(inside) else (0, 0)
    half_dt = 0.5 * np.diff(t)
    out = {}
    for joint, tau in cycle.torque_nm.items():
        power = tau * cycle.rate_rad_s[joint]
        integrands = np.stack([tau**2, np.abs(tau), np.maximum(power, 0), np.minimum(power, 0)])
        # cumulative trapezoidal integrals: a window's integral is the difference at its ends
        cumulative = np.zeros_like(integrands)
        np.cumsum((integrands[:, 1:] + integrands[:, :-1]) * half_dt, axis=1, out=cumulative[:, 1:])
        out[joint] = {name: _effort(t, cumulative, i, j) for name, (i, j) in windows.items()}
    return out


def _effort(t, cumulative, i, j) -> dict[str, float]:
    """The effort measures over samples i..j from the cumulative integrals of τ², |τ|, max(P, 0), min(P, 0)."""
    if j <= i:
        return {"rms_nm": 0.0, "abs_impulse_nms": 0.0, "positive_work_j": 0.0, "negative_work_j": 0.0}
    squared, absolute, positive, negative = cumulative[:, j] - cumulative[:, i]
    return {
        "rms_nm": float(np.sqrt(squared / (t[j] - t[i]))),
        "abs_impulse_nms": float(absolute),
        "positive_work_j": float(positive),
        "negative_work_j": float(negative),
    }


def both_legs(result: SimulationResult, reference_side: str) -> dict[str, LegCycle]:
    """Cycles of the reference leg and of the other leg."""
    return {side: leg_cycle(result, side) for side in (reference_side, other_side(reference_side))}
