"""The model's normal gait, the baseline of every analysis: simulated once per process and parameter set."""

from __future__ import annotations

from functools import lru_cache

from pathogait.clinical.cycle import both_legs
from pathogait.control.constraints import GaitParameters
from pathogait.control.sliding_mode import ControllerGains
from pathogait.engine.contact import DEFAULT_CONTACT
from pathogait.engine.options import SimulationOptions
from pathogait.engine.results import SimulationResult
from pathogait.engine.walk import simulate


@lru_cache(maxsize=32)
def normal_walk(gait: GaitParameters, gains: ControllerGains, max_steps: int,
                contact: str = DEFAULT_CONTACT) -> SimulationResult:
    """The model's normal gait for these gait parameters, gains and contact model (cached per process)."""
    return simulate(gait, gains=gains, options=SimulationOptions(max_steps=max_steps, contact=contact))


@lru_cache(maxsize=32)
def normal_cycles(gait: GaitParameters, gains: ControllerGains, max_steps: int, side: str,
                  contact: str = DEFAULT_CONTACT) -> dict | None:
    """Both legs' cycles of the normal gait, leg ``side`` first (None if it did not walk 3 steps)."""
    normal = normal_walk(gait, gains, max_steps, contact)
    return both_legs(normal, side) if normal.walking and len(normal.steps) >= 3 else None
