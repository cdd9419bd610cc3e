"""What the muscles deliver of the controller's torque: per-joint scaling and caps by torque sign.

For one step (a fixed stance leg) a pathology reduces to, per joint torque T_i, a strength kept and a cap
for each sign: ``applied_i = sign(T_i) · min(|T_i| · strength_i±, cap_i±)`` — weakness scales first, then
saturation caps the magnitude (paper §4.2).
"""

from __future__ import annotations

from typing import NamedTuple

import numpy as np


class TorqueLimits(NamedTuple):
    """(5,) arrays for T1..T5: strength kept (0–1) and cap (N m, inf = none), for T > 0 and for T < 0."""

    strength_pos: np.ndarray
    strength_neg: np.ndarray
    cap_pos: np.ndarray
    cap_neg: np.ndarray

    @classmethod
    def unlimited(cls) -> "TorqueLimits":
        return cls(np.ones(5), np.ones(5), np.full(5, np.inf), np.full(5, np.inf))

    @property
    def is_unlimited(self) -> bool:
        return bool(np.all(self.strength_pos == 1) and np.all(self.strength_neg == 1)
                    and np.all(np.isinf(self.cap_pos)) and np.all(np.isinf(self.cap_neg)))


def apply_limits(torque: np.ndarray, limits: TorqueLimits) -> np.ndarray:
    """Applied torque (N m) from the commanded one under the step's limits."""
    positive = torque > 0
    scaled = torque * np.where(positive, limits.strength_pos, limits.strength_neg)
    return np.where(positive, np.minimum(scaled, limits.cap_pos), np.maximum(scaled, -limits.cap_neg))
