"""Rancho Los Amigos phases: the human standard and the same phases placed from the model's own events.

One rule for every consumer (comparison, effort, the result's JSON): a phase ``(start, end)`` in % of the
cycle, 0 <= start <= end <= 100, holds the instants ``start <= p < end`` (a phase ending at 100 % also holds
100 %); a phase with ``start == end`` is **empty** — it is still listed, at the instant it was placed, and every
measure over it is NaN (null in JSON), never zero.
"""

from __future__ import annotations

from types import MappingProxyType

import numpy as np

from pathogait.errors import PathogaitError

#: Rancho Los Amigos phases, human standard (% of the cycle).
RANCHO_PHASES = MappingProxyType({
    "IC": (0.0, 2.0), "LR": (2.0, 12.0), "MSt": (12.0, 31.0), "TSt": (31.0, 50.0),
    "PSw": (50.0, 62.0), "ISw": (62.0, 75.0), "MSw": (75.0, 87.0), "TSw": (87.0, 100.0),
})
#: The phases' long names (Perry 1992), in the order of RANCHO_PHASES.
PHASE_LONG_NAMES = MappingProxyType({
    "IC": "initial contact", "LR": "loading response", "MSt": "mid stance", "TSt": "terminal stance",
    "PSw": "pre-swing", "ISw": "initial swing", "MSw": "mid swing", "TSw": "terminal swing",
})
#: Human toe-off (% of the cycle) of the standard phases.
HUMAN_TOE_OFF_PCT = 62.0


def is_empty(bounds: tuple[float, float]) -> bool:
    """Whether the phase ``(start %, end %)`` holds no instant (start == end)."""
    return bounds[0] == bounds[1]


def check_phase(name: str, bounds: tuple[float, float]) -> None:
    """Raise PathogaitError naming ``phases`` unless 0 <= start <= end <= 100."""
    if not 0.0 <= bounds[0] <= bounds[1] <= 100.0:
        raise PathogaitError("phases", f"phase '{name}' must satisfy 0 <= start <= end <= 100, got {bounds}")


def phase_mask(percent: np.ndarray, bounds: tuple[float, float]) -> np.ndarray:
    """The samples at ``percent`` (% of the cycle) inside the phase ``bounds`` (all False if it is empty)."""
    if is_empty(bounds):
        return np.zeros(len(percent), dtype=bool)
    start, end = bounds
    return (percent >= start) & ((percent < end) | ((end >= 100.0) & (percent == 100.0)))


def model_phases(events: dict[str, float]) -> dict[str, tuple[float, float]]:
    """Rancho phases placed from the model's events (% of the cycle).

    The model has no double support, heel rise or opposite toe-off, so the five stance phases keep their
    human proportions of stance (standard boundaries × toe-off / 62 %); the swing phases are bounded by the
    model's own toe-off, feet-adjacent and tibia-vertical events (standard swing proportions where an event
    is missing). When the tibia passes vertical before the feet are adjacent, mid swing is empty
    ``(adjacent, adjacent)`` and terminal swing starts at feet adjacent.
    """
    toe_off = float(events["toe_off"])

    def stance(p):  # exactly toe_off at the human toe-off, so that stance and swing phases meet
        return toe_off if p == HUMAN_TOE_OFF_PCT else p * toe_off / HUMAN_TOE_OFF_PCT

    out = {name: (stance(a), stance(b)) for name, (a, b) in RANCHO_PHASES.items() if b <= HUMAN_TOE_OFF_PCT}
    swing = 100.0 - toe_off

    def standard(p):
        return toe_off + (p - HUMAN_TOE_OFF_PCT) / (100 - HUMAN_TOE_OFF_PCT) * swing

    adjacent = float(events.get("feet_adjacent", standard(75.0)))
    vertical = max(float(events.get("tibia_vertical", standard(87.0))), adjacent)
    out.update({"ISw": (toe_off, adjacent), "MSw": (adjacent, vertical), "TSw": (vertical, 100.0)})
    return out
