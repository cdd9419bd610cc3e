"""What one step's integration hands back to the walk loop, whichever engine ran it."""

from __future__ import annotations

import math
from typing import NamedTuple

import numpy as np

from pathogait.engine.options import SimulationOptions


class StepRun(NamedTuple):
    """One step from an engine: the event that ended it (None: none by t_max), end time (s) and state, and
    samples at ``ts`` (s since step start): x (N, 10), torques commanded, applied (N, 5), em (N, 4), grf (N, 2)."""

    cause: str | None
    t_end: float
    x_end: np.ndarray
    ts: np.ndarray
    samples: tuple


class StepStop(Exception):
    """A step ended in a fall or failure; ``record`` is what was simulated of it."""

    def __init__(self, cause: str, message: str, time: float, record: dict | None = None):
        self.cause, self.message, self.time, self.record = cause, message, time, record


def sample_times(t_end: float, options: SimulationOptions) -> np.ndarray:
    """Uniform grid of the stored trajectory over [0, t_end] (s), both ends included."""
    return np.linspace(0.0, t_end, max(2, math.ceil(t_end / options.sample_dt_s) + 1))

