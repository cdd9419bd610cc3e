"""Fast simulation engine: one step of :func:`pathogait.simulate.simulate` integrated by compiled code.

``simulate`` keeps everything around the integration (impact, post-step checks, summaries, convergence)
for both engines; this module only replaces the step's integration and the sampling of its trajectory:
the controller, muscle limits and forward dynamics of :mod:`pathogait.fast_kernel` integrated by the
Dormand–Prince 5(4) method of :mod:`pathogait.fast_ode`, all compiled with numba. A step without muscle
limits is integrated on the sliding surface s = 0 (q̇ = q̇r(q, t), see fast_kernel.surface_state), where
the reference's solution stays; a step with limits, in the full state (q, q̇). Without numba
(``AVAILABLE`` false, ``UNAVAILABLE_REASON`` says why) simulate falls back to the reference engine.
"""

from __future__ import annotations

from typing import NamedTuple

import numpy as np

from . import fast_kernel as fk
from . import fast_ode
from .actuation import TorqueLimits
from .control import ControllerGains
from .gaits import ConstraintTargets
from .model import BipedParameters

AVAILABLE = fk.UNAVAILABLE_REASON is None
UNAVAILABLE_REASON = fk.UNAVAILABLE_REASON
SINGULAR = fast_ode.SINGULAR

FAILURES = {
    fast_ode.STEP_TOO_SMALL: "Required step size is less than spacing between numbers.",
    fast_ode.SINGULAR: "linear algebra failed (Γ or M exactly singular)",
    fast_ode.TOO_MANY_STEPS: f"more than {fast_ode.MAX_SEGMENTS} integration steps",
}


class FastStep(NamedTuple):
    """One integrated step: status (fast_ode codes), index of the event that ended it (−1: none), end time (s)
    and state (10,), the dense output for :func:`sample`, and right-hand-side evaluations and rejected steps."""

    status: int
    event: int
    t_end: float
    x_end: np.ndarray
    dense: tuple
    nfev: int
    rejected: int

    @property
    def failure(self) -> str | None:
        """Why the integration failed, or None."""
        return FAILURES.get(self.status)


def step_constants(targets: ConstraintTargets, gains: ControllerGains, unlimited: bool) -> np.ndarray:
    """The kernel's per-step vector w (layout in fast_kernel); the errors at step start are filled there."""
    w = np.zeros(fk.W_SIZE)
    w[[fk.C1, fk.C3, fk.SIGMA, fk.SPEED]] = targets.c1, targets.c3, targets.sigma, targets.speed
    w[fk.ALPHA:fk.ALPHA + 5] = gains.alpha
    w[fk.LAM:fk.LAM + 4] = gains.lam
    w[fk.K], w[fk.PHI], w[fk.KD] = gains.k, gains.boundary, gains.kd
    w[fk.UNLIMITED], w[fk.SLOTINE_LI] = float(unlimited), float(gains.law == "slotine_li")
    return w


def integrate_step(q0: np.ndarray, dq0: np.ndarray, targets: ConstraintTargets, limits: TorqueLimits,
                   params: BipedParameters, gains: ControllerGains, options, t_max: float,
                   surface: bool | None = None) -> FastStep:
    """Integrate from (q0, q̇0) until the first terminal event or t_max (s).

    options: the simulate.SimulationOptions (event thresholds, tolerances). surface: integrate q̇ = q̇r(q, t)
    on the sliding surface (fast_kernel.surface_state) instead of the full state; by default when no muscle
    limit applies, the only case where the walk stays on the surface. The tolerances are the options'
    surface_rtol/surface_atol there (they bound q only) and fast_rtol/fast_atol on the full state.
    """
    integrate, _ = fast_ode.kernels()
    lim = np.array(limits, dtype=float)
    unlimited = bool((lim[:2] == 1.0).all() and np.isinf(lim[2:]).all())  # TorqueLimits.is_unlimited
    surface = unlimited if surface is None else bool(surface)
    rtol, atol = (options.surface_rtol, options.surface_atol) if surface else (options.fast_rtol, options.fast_atol)
    events = np.array([options.hip_min_fraction * params.leg_length_m, options.torso_limit_rad,
                       options.gamma_sigma_min, options.max_joint_rate])
    p, w, stats = np.array(params.vector), step_constants(targets, gains, unlimited), np.zeros(2, dtype=np.int64)
    status, event, t_end, x_end, n, seg = integrate(np.concatenate([q0, dq0]), float(t_max), float(rtol),
                                                    float(atol), p, w, lim, events, surface, stats)
    return FastStep(int(status), int(event), float(t_end), x_end, (n, seg, p, w, lim, surface), int(stats[0]),
                    int(stats[1]))


def sample(step: FastStep, ts: np.ndarray):
    """(x (N, 10), commanded and applied torque (N, 5) N m, errors em (N, 4), ground reaction (N, 2) N) at ts (s)."""
    _, sample_kernel = fast_ode.kernels()
    n, seg, p, w, lim, surface = step.dense
    return sample_kernel(np.ascontiguousarray(ts, dtype=float), step.x_end, n, seg, p, w, lim, surface)
