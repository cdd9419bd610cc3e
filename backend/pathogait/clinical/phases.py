"""Rancho Los Amigos phases: the human standard and the same phases placed from the model's own events."""

from __future__ import annotations

from types import MappingProxyType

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


def model_phases(events: dict[str, float]) -> dict[str, tuple[float, float]]:
    """Rancho phases placed from the model's events.

    The model has no double support, heel rise or opposite toe-off, so the five stance phases keep their
    human proportions of stance (standard boundaries × toe-off / 62 %); the swing phases are bounded by the
    model's own toe-off, feet-adjacent and tibia-vertical events (standard swing proportions where an event
    is missing, or where the tibia is vertical before the feet are adjacent — e.g. a leg hyperextended in
    stance swings its shank past vertical early — so that no phase is empty).
    """
    toe_off = events["toe_off"]
    scale = toe_off / HUMAN_TOE_OFF_PCT
    out = {name: (a * scale, b * scale) for name, (a, b) in RANCHO_PHASES.items() if b <= HUMAN_TOE_OFF_PCT}
    swing = 100.0 - toe_off

    def standard(p):
        return toe_off + (p - HUMAN_TOE_OFF_PCT) / (100 - HUMAN_TOE_OFF_PCT) * swing

    adjacent = events.get("feet_adjacent", standard(75.0))
    vertical = events.get("tibia_vertical", standard(87.0))
    if not toe_off < adjacent < vertical < 100.0:
        adjacent, vertical = standard(75.0), standard(87.0)
    out.update({"ISw": (toe_off, adjacent), "MSw": (adjacent, vertical), "TSw": (vertical, 100.0)})
    return out
