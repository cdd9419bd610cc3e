"""What a walk returns: its status, per-step summaries, the dense trajectory and the failure, if any."""

from __future__ import annotations

from dataclasses import dataclass, field
from enum import Enum

import numpy as np

from pathogait.control.constraints import GaitParameters


class Status(str, Enum):
    WALKING_CONVERGED = "walking-converged"
    WALKING_NOT_CONVERGED = "walking-not-converged"
    FELL = "fell"
    FAILED = "failed"


#: Status values of a walk that is still walking (converged or not).
WALKING_STATUSES = (Status.WALKING_CONVERGED.value, Status.WALKING_NOT_CONVERGED.value)


@dataclass(frozen=True)
class StepSummary:
    """One step: from the impact that started it to the touchdown that ended it."""

    index: int
    stance_side: str
    duration_s: float
    step_length_m: float  # swing-tip x at touchdown = distance between the feet
    speed_m_s: float  # mean torso progression speed over the step
    impulse_ns: tuple[float, float]  # ground impulse on the landing tip (tangential, normal)
    trailing_lift_off_m_s: float  # vertical velocity of the old stance foot just after impact
    energy_before_j: float  # total energy just before impact
    energy_after_j: float  # total energy just after impact (kinetic energy lost in the impact)
    max_tracking_error: tuple[float, float, float, float]  # max |em| per constraint (rad, m, rad, m)
    peak_torque_nm: tuple[float, float, float, float, float]  # max |applied torque| per joint
    min_normal_force_n: float
    max_friction_ratio: float  # max |Fx/Fy| of the stance-foot reaction


@dataclass(frozen=True)
class Trajectory:
    """Dense record, sampled every ``sample_dt_s`` within each step (both ends included).

    t (N,) s since the walk began; step (N,) step index; stance_side (N,); q, dq (N, 5) before any impact
    in the step's own labelling; torque_commanded, torque_applied (N, 5) N m; grf (N, 2) N on the stance foot.
    """

    t: np.ndarray
    step: np.ndarray
    stance_side: np.ndarray
    q: np.ndarray
    dq: np.ndarray
    torque_commanded: np.ndarray
    torque_applied: np.ndarray
    grf: np.ndarray


@dataclass(frozen=True)
class Failure:
    cause: str  # machine-readable: fall-hip, fall-torso, strike-behind, scuff, no-lift-off, ...
    step: int
    time_s: float  # since the walk began
    message: str


@dataclass(frozen=True)
class SimulationResult:
    status: Status
    message: str
    gait: GaitParameters
    steps: tuple[StepSummary, ...]
    trajectory: Trajectory
    converged: bool
    period: int | None  # 1 or 2 steps when converged
    failure: Failure | None = None
    step_starts: tuple[np.ndarray, ...] = field(default=(), repr=False)  # post-impact (q, q̇) per step

    @property
    def walking(self) -> bool:
        return self.status.value in WALKING_STATUSES

