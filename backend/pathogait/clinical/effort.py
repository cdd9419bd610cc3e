"""Control effort of a leg over its cycle and per phase: RMS torque, absolute impulse, mechanical work."""

from __future__ import annotations

import numpy as np

from pathogait.clinical.cycle import LegCycle
from pathogait.clinical.phases import RANCHO_PHASES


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
