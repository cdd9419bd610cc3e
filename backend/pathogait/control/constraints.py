"""Gait parameters and the paper's five motion constraints (paper §2.1, eqs. 2–9; docs/design.md §2).

Constraints, with the stance foot at the origin:
(1) erect torso ``q1 + q2 + q3 = 0`` (eq. 2); (2) torso progression ``ẋ3 = Vp`` (eq. 3);
(3) swing-tip parabola ``y_T = c1 x_T² + c3`` with ``c2 = 0``, ``c3 = Hm`` (eqs. 4–7);
(4) stance-knee bias ``q2 = σ`` (eq. 8); (5) coordination ``x_T = 2 x3`` (eq. 9).

Step-length reading (the paper's ambiguity, docs/design.md §2):
* ``foot_separation`` (default, human-like): SL is the distance between the feet at touchdown,
  ``c1 = −Hm/SL²`` so the parabola's zeros are at ±SL; the step lasts SL/Vp ≈ 0.57 s.
* ``printed``: eq. 5 as printed, ``c1 = −4Hm/SL²``, zeros at ±SL/2, so the feet are SL/2 apart at touchdown
  and the step lasts SL/(2Vp) ≈ 0.29 s.
"""

from __future__ import annotations

import math
from dataclasses import dataclass
from enum import Enum

import numpy as np
from scipy.optimize import fsolve

from pathogait.errors import PathogaitError
from pathogait.physics.model import BipedParameters, point_jacobian, point_jacobian_rate, point_position


class StepLengthReading(str, Enum):
    FOOT_SEPARATION = "foot_separation"
    PRINTED = "printed"


#: Accepted ranges (inclusive) of the gait parameters: wide enough to let the model fail on its own.
GAIT_RANGES = {
    "step_length_m": (0.1, 1.6),
    "speed_m_s": (0.2, 3.0),
    "clearance_m": (0.0, 1.0),
    "knee_bias_rad": (-0.5, 1.0),
}


@dataclass(frozen=True)
class GaitParameters:
    """The paper's four gait parameters (normal gait, §4.1) and the step-length reading.

    step_length_m SL (m), speed_m_s Vp (m/s), clearance_m Hm (m, peak swing-tip height),
    knee_bias_rad σ (rad, stance-knee flexion; negative = hyperextension).
    """

    step_length_m: float = 0.8
    speed_m_s: float = 1.4
    clearance_m: float = 0.05
    knee_bias_rad: float = 0.2
    step_length_reading: StepLengthReading = StepLengthReading.FOOT_SEPARATION

    def __post_init__(self) -> None:
        for name, (lo, hi) in GAIT_RANGES.items():
            value = getattr(self, name)
            if not isinstance(value, (int, float)) or not math.isfinite(value) or not lo <= value <= hi:
                raise PathogaitError(name, f"must be a number in [{lo}, {hi}], got {value!r}")
        try:
            object.__setattr__(self, "step_length_reading", StepLengthReading(self.step_length_reading))
        except ValueError:
            choices = ", ".join(r.value for r in StepLengthReading)
            raise PathogaitError("step_length_reading", f"must be one of {choices}, got {self.step_length_reading!r}")

    @property
    def touchdown_separation_m(self) -> float:
        """Distance between the feet at touchdown (m): SL, or SL/2 in the printed reading."""
        if self.step_length_reading is StepLengthReading.PRINTED:
            return self.step_length_m / 2
        return self.step_length_m

    @property
    def parabola_c1(self) -> float:
        """c1 of eq. 4 (1/m): −Hm / D² with D the touchdown separation (= −4Hm/SL² when printed)."""
        return -self.clearance_m / self.touchdown_separation_m**2

    @property
    def nominal_step_time_s(self) -> float:
        """The torso covers the touchdown separation at Vp in one step."""
        return self.touchdown_separation_m / self.speed_m_s


@dataclass(frozen=True)
class ConstraintTargets:
    """Everything the constraints of one step need: c1, c3 = Hm (m), σ of the stance leg (rad), Vp (m/s)."""

    c1: float
    c3: float
    sigma: float
    speed: float

    @classmethod
    def for_step(cls, gait: GaitParameters, sigma: float) -> "ConstraintTargets":
        return cls(gait.parabola_c1, gait.clearance_m, sigma, gait.speed_m_s)


def constraint_kinematics(q: np.ndarray, dq: np.ndarray, targets: ConstraintTargets, params: BipedParameters):
    """Constraint errors and their Jacobians (paper eqs. 2–9, 11, 16).

    Returns ``(e, Gamma, Gamma_dot)``: ``e`` (5,) — the four errors φ(q) − [0, 0, σ, 0] followed by x3 (m);
    ``Gamma`` (5, 5) = [Γm; Γl] = ∂[φ; x3]/∂q; ``Gamma_dot`` = Σ_k ∂Γ/∂q_k q̇_k.
    """
    pts = params.points
    tip, torso = pts["swing_tip"], pts["com_torso"]
    xt, yt = point_position(tip, q)
    x3 = point_position(torso, q)[0]
    jt, jt_dot = point_jacobian(tip, q), point_jacobian_rate(tip, q, dq)
    j3, j3_dot = point_jacobian(torso, q)[0], point_jacobian_rate(torso, q, dq)[0]
    c1 = targets.c1
    xt_dot = jt[0] @ dq
    e = np.array([q[0] + q[1] + q[2], yt - c1 * xt**2 - targets.c3, q[1] - targets.sigma, xt - 2 * x3, x3])
    gamma = np.array([
        [1.0, 1.0, 1.0, 0.0, 0.0],
        jt[1] - 2 * c1 * xt * jt[0],
        [0.0, 1.0, 0.0, 0.0, 0.0],
        jt[0] - 2 * j3,
        j3,
    ])
    gamma_dot = np.array([
        np.zeros(5),
        jt_dot[1] - 2 * c1 * (xt_dot * jt[0] + xt * jt_dot[0]),
        np.zeros(5),
        jt_dot[0] - 2 * j3_dot,
        j3_dot,
    ])
    return e, gamma, gamma_dot


def initial_configuration(gait: GaitParameters, sigma: float, params: BipedParameters) -> np.ndarray | None:
    """Configuration at the start of a step that satisfies every constraint (or None if there is none).

    The trailing tip is on the ground one touchdown separation behind the stance foot (x_T = −D, y_T = 0),
    the torso upright, the stance knee at σ, and x3 = x_T / 2; the swing knee is flexed (q5 > 0).
    """
    d = gait.touchdown_separation_m
    tip, torso = params.points["swing_tip"], params.points["com_torso"]

    def residual(q):
        xt, yt = point_position(tip, q)
        x3 = point_position(torso, q)[0]
        return [q[0] + q[1] + q[2], q[1] - sigma, xt + d, yt, xt - 2 * x3]

    reach = np.clip(d / 2 / params.leg_length_m, -1, 1)
    a = math.asin(reach)
    guess = np.array([a - sigma / 2, sigma, -a - sigma / 2, -a, 0.3])
    q, _, ok, _ = fsolve(residual, guess, full_output=True, xtol=1e-13)
    if ok != 1 or np.max(np.abs(residual(q))) > 1e-9 or q[4] <= 0:
        return None
    return q


def constrained_velocity(q: np.ndarray, gait: GaitParameters, sigma: float, params: BipedParameters) -> np.ndarray:
    """q̇ with every constraint rate zero and ẋ3 = Vp: solve Γ q̇ = [0, 0, 0, 0, Vp]."""
    _, gamma, _ = constraint_kinematics(q, np.zeros(5), ConstraintTargets.for_step(gait, sigma), params)
    return np.linalg.solve(gamma, np.array([0.0, 0.0, 0.0, 0.0, gait.speed_m_s]))
