"""Muscle weakness as torque modifiers between controller and body (paper §4.2–4.4; docs/design.md §4).

Each joint torque is classified anatomically by joint, side (the physical leg it acts on) and action from its
sign and whether its leg is in stance or swing:

==========  ===================  ===================
torque      extensor             flexor
==========  ===================  ===================
T1 ankle    T1 > 0 (plantarflex)  T1 < 0 (stance leg)
T2 knee     T2 < 0               T2 > 0 (stance leg)
T3 hip      T3 > 0               T3 < 0 (stance leg)
T4 hip      T4 < 0               T4 > 0 (swing leg)
T5 knee     T5 < 0               T5 > 0 (swing leg)
==========  ===================  ===================

(The paper's Table 2 fits no single sign convention, so the table above follows anatomy.) A
:class:`MuscleModifier` keeps a fraction ``strength`` of the torques of one (joint, action, side) and/or caps
their magnitude at ``max_torque_nm``; several modifiers of the same group multiply strengths and take the
smallest cap.
"""

from __future__ import annotations

import math
from dataclasses import dataclass

import numpy as np

from pathogait.control.actuation import TorqueLimits
from pathogait.errors import PathogaitError
from pathogait.vocabulary import JOINTS, SIDES, other_side

ACTIONS = ("extensor", "flexor")

#: (joint, leg role, action of a positive torque) for T1..T5.
TORQUE_ROLES = (
    ("ankle", "stance", "extensor"),
    ("knee", "stance", "flexor"),
    ("hip", "stance", "extensor"),
    ("hip", "swing", "flexor"),
    ("knee", "swing", "flexor"),
)


def classify(index: int, torque: float, stance_side: str) -> tuple[str, str, str]:
    """(joint, action, side) of torque T_{index+1} with the given sign while ``stance_side`` is in stance."""
    joint, role, positive_action = TORQUE_ROLES[index]
    side = stance_side if role == "stance" else other_side(stance_side)
    action = positive_action if torque > 0 else ACTIONS[1 - ACTIONS.index(positive_action)]
    return joint, action, side


@dataclass(frozen=True)
class MuscleModifier:
    """Weakness (strength kept, 0–1) and/or saturation (max |torque|, N m) of one muscle group."""

    joint: str
    action: str
    side: str
    strength: float = 1.0
    max_torque_nm: float | None = None

    def __post_init__(self) -> None:
        for name, allowed in (("joint", JOINTS), ("action", ACTIONS), ("side", SIDES)):
            if getattr(self, name) not in allowed:
                raise PathogaitError(name, f"must be one of {', '.join(allowed)}, got {getattr(self, name)!r}")
        if not (isinstance(self.strength, (int, float)) and math.isfinite(self.strength)
                and 0 <= self.strength <= 1):
            raise PathogaitError("strength", f"must be a fraction kept in [0, 1], got {self.strength!r}")
        cap = self.max_torque_nm
        if cap is not None and not (isinstance(cap, (int, float)) and math.isfinite(cap) and cap >= 0):
            raise PathogaitError("max_torque_nm", f"must be a non-negative number of N m, got {cap!r}")

    def matches(self, joint: str, action: str, side: str) -> bool:
        return (self.joint, self.action, self.side) == (joint, action, side)


@dataclass(frozen=True)
class Pathology:
    """A set of muscle modifiers and per-leg stance-knee biases; implements simulate.TorqueModifier."""

    modifiers: tuple[MuscleModifier, ...] = ()
    knee_bias_rad: tuple[tuple[str, float], ...] = ()  # (side, σ) pairs overriding the gait's σ

    def __post_init__(self) -> None:
        for side, sigma in self.knee_bias_rad:
            if side not in SIDES:
                raise PathogaitError("side", f"must be right or left, got {side!r}")
            if not (math.isfinite(sigma) and -0.5 <= sigma <= 1.0):
                raise PathogaitError("knee_bias_rad", f"must be in [-0.5, 1.0] rad, got {sigma!r}")

    def knee_bias(self, side: str, default: float) -> float:
        return dict(self.knee_bias_rad).get(side, default)

    def group_limits(self, joint: str, action: str, side: str) -> tuple[float, float]:
        """(strength kept, cap in N m) of one muscle group."""
        strength, cap = 1.0, math.inf
        for m in self.modifiers:
            if m.matches(joint, action, side):
                strength *= m.strength
                if m.max_torque_nm is not None:
                    cap = min(cap, m.max_torque_nm)
        return strength, cap

    def torque_limits(self, stance_side: str) -> TorqueLimits:
        arrays = np.ones(5), np.ones(5), np.full(5, np.inf), np.full(5, np.inf)
        for i in range(5):
            for sign, (strengths, caps) in ((1.0, (arrays[0], arrays[2])), (-1.0, (arrays[1], arrays[3]))):
                strengths[i], caps[i] = self.group_limits(*classify(i, sign, stance_side))
        return TorqueLimits(*arrays)

    @property
    def is_normal(self) -> bool:
        return not self.knee_bias_rad and all(m.strength == 1 and m.max_torque_nm is None for m in self.modifiers)
