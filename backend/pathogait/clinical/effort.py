"""Control effort of a leg over its cycle and per phase: RMS torque, absolute impulse, mechanical work."""

from __future__ import annotations

import numpy as np

from pathogait.clinical.cycle import LegCycle
from pathogait.clinical.phases import RANCHO_PHASES, check_phase, is_empty

MEASURES = ("rms_nm", "abs_impulse_nms", "positive_work_j", "negative_work_j")


def effort(cycle: LegCycle, phases: dict[str, tuple[float, float]] | None = None) -> dict:
    """Control effort per joint, over the cycle and per phase (bounds in % of the cycle).

    RMS torque (N m), ∫|τ| dt (N m s), positive and negative mechanical work ∫ max(P, 0) dt,
    ∫ min(P, 0) dt (J) with joint power P = moment × joint rate (both in the extension-positive convention).
    A phase covers the time between its bounds (clinical.phases); an empty phase gives None for every measure.
    """
    phases = RANCHO_PHASES if phases is None else phases
    for name, bounds in phases.items():
        check_phase(name, bounds)
    windows = {"cycle": (0.0, 100.0), **phases}
    empty = [is_empty(bounds) for bounds in windows.values()]
    start, end = (np.array([bounds[i] for bounds in windows.values()]) / 100.0 * cycle.duration_s for i in (0, 1))
    t = cycle.time_s
    half_dt = 0.5 * np.diff(t)
    out = {}
    for joint, tau in cycle.torque_nm.items():
        power = tau * cycle.rate_rad_s[joint]
        integrands = np.stack([tau**2, np.abs(tau), np.maximum(power, 0), np.minimum(power, 0)])
        # cumulative trapezoidal integrals: a window's integral is the difference at its ends
        cumulative = np.zeros_like(integrands)
        np.cumsum((integrands[:, 1:] + integrands[:, :-1]) * half_dt, axis=1, out=cumulative[:, 1:])
        squared, absolute, positive, negative = (np.interp(end, t, c) - np.interp(start, t, c) for c in cumulative)
        with np.errstate(divide="ignore", invalid="ignore"):  # empty windows (no time) are None below
            rms = np.sqrt(np.maximum(squared, 0.0) / (end - start))
        measures = zip(rms.tolist(), absolute.tolist(), positive.tolist(), negative.tolist())
        out[joint] = {name: dict.fromkeys(MEASURES) if none else dict(zip(MEASURES, values))
                      for name, none, values in zip(windows, empty, measures)}
    return out
