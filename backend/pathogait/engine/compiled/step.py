"""Compiled engine: one step of :func:`pathogait.engine.walk.simulate` integrated by numba-compiled code.

``simulate`` keeps everything around the integration (impact, post-step checks, summaries, convergence)
for both engines; this module only replaces the step's integration and the sampling of its trajectory:
the controller, muscle limits and forward dynamics of :mod:`pathogait.engine.compiled.kernel` integrated by
the integrators of :mod:`pathogait.engine.compiled.ode`.

Every step starts on the sliding surface s = 0, and both laws keep it there while the applied torque is the
commanded one: the motion is then q̇ = q̇r(q, t) (kernel.surface_state), a non-stiff ODE in q alone.
A step is therefore integrated on the surface until a muscle limit starts to bind (kernel.limit_margin,
watched at steps of at most ``SimulationOptions.limit_watch_step_s`` and short enough that the margin cannot
cross zero and back unseen), and in the full state (q, q̇) from there on — stiff (Slotine–Li damping,
eigenvalues near −3000 1/s), so several times the work per second — until no limit binds and s has decayed
within the tolerances. Each of these integrations is a :class:`Stretch`. Without numba (``AVAILABLE`` false,
``UNAVAILABLE_REASON`` says why) simulate falls back to the scipy engine.
"""

from __future__ import annotations

from typing import NamedTuple

import numpy as np

from pathogait.control.actuation import TorqueLimits
from pathogait.control.constraints import ConstraintTargets
from pathogait.control.sliding_mode import ControllerGains
from pathogait.engine.compiled import kernel as fk
from pathogait.engine.compiled import ode, store
from pathogait.engine.compiled.events import LIMIT_BINDS, SURFACE_REGAINED
from pathogait.engine.options import EVENTS
from pathogait.engine.steps import StepRun, StepStop, sample_times
from pathogait.physics.model import BipedParameters

AVAILABLE = fk.UNAVAILABLE_REASON is None
UNAVAILABLE_REASON = fk.UNAVAILABLE_REASON
SINGULAR = store.SINGULAR

FAILURES = {
    store.STEP_TOO_SMALL: "Required step size is less than spacing between numbers.",
    store.SINGULAR: "linear algebra failed (Γ or M exactly singular)",
    store.TOO_MANY_STEPS: f"more than {store.MAX_SEGMENTS} integration steps",
}


class Stretch(NamedTuple):
    """One integration of a step: start time (s), number of segments and segment store of ode, and
    whether it ran on the sliding surface."""

    t0: float
    n: int
    segments: tuple
    surface: bool


class CompiledStep(NamedTuple):
    """One integrated step: status (ode codes), index of the event that ended it (−1: none), end time (s)
    and state (10,), its stretches (one, or surface then full state) and the kernel's per-step arrays (p, w, lim)
    for :func:`sample`, and right-hand-side evaluations and rejected steps."""

    status: int
    event: int
    t_end: float
    x_end: np.ndarray
    stretches: tuple[Stretch, ...]
    arrays: tuple
    nfev: int
    rejected: int

    @property
    def failure(self) -> str | None:
        """Why the integration failed, or None."""
        return FAILURES.get(self.status)


def step_constants(targets: ConstraintTargets, gains: ControllerGains, unlimited: bool) -> np.ndarray:
    """The kernel's per-step vector w (layout in kernel); the errors at step start are filled there."""
    w = np.zeros(fk.W_SIZE)
    w[[fk.C1, fk.C3, fk.SIGMA, fk.SPEED]] = targets.c1, targets.c3, targets.sigma, targets.speed
    w[fk.ALPHA:fk.ALPHA + 5] = gains.alpha
    w[fk.LAM:fk.LAM + 4] = gains.lam
    w[fk.K], w[fk.PHI], w[fk.KD] = gains.k, gains.boundary, gains.kd
    w[fk.UNLIMITED], w[fk.SLOTINE_LI] = float(unlimited), float(gains.law == "slotine_li")
    return w


def integrate_step(q0: np.ndarray, dq0: np.ndarray, targets: ConstraintTargets, limits: TorqueLimits,
                   params: BipedParameters, gains: ControllerGains, options, t_max: float,
                   surface: bool | None = None) -> CompiledStep:
    """Integrate from (q0, q̇0) until the first terminal event or t_max (s).

    options: the engine.options.SimulationOptions (event thresholds, tolerances). surface: None (default) for the
    surface while no limit binds and the full state while one does (and until s has decayed within the
    tolerances, events.SURFACE_REGAINED); True for the surface throughout (exact only without muscle
    limits), False for the full state throughout. The tolerances are the options'
    surface_rtol/surface_atol on the surface (they bound q only) and compiled_rtol/compiled_atol on the full state,
    integrated by the options' full_state_method.
    """
    integrate, _ = ode.kernels()
    lim = np.array(limits, dtype=float)
    unlimited = bool((lim[:2] == 1.0).all() and np.isinf(lim[2:]).all())  # TorqueLimits.is_unlimited
    events = np.array([options.hip_min_fraction * params.leg_length_m, options.torso_limit_rad,
                       options.gamma_sigma_min, options.max_joint_rate])
    p, w, stats = np.array(params.vector), step_constants(targets, gains, unlimited), np.zeros(2, dtype=np.int64)
    watch = surface is None and not unlimited
    use_bdf = options.full_state_method == "bdf"
    on_surface = surface is not False
    x, t0, stretches, nfev, rejected = np.concatenate([q0, dq0]), 0.0, [], 0, 0
    while True:
        rtol, atol = (options.surface_rtol, options.surface_atol) if on_surface else (options.compiled_rtol,
                                                                                       options.compiled_atol)
        h_max = options.limit_watch_step_s if watch and on_surface else np.inf
        status, event, t_end, x, n, seg = integrate(x, t0, float(t_max), h_max, rtol, atol, p, w, lim, events,
                                                    on_surface, watch, use_bdf, stats)
        nfev, rejected = nfev + int(stats[0]), rejected + int(stats[1])
        if n:
            stretches.append(Stretch(t0, n, seg, on_surface))
        if event not in (LIMIT_BINDS, SURFACE_REGAINED):
            return CompiledStep(int(status), int(event), float(t_end), x, tuple(stretches), (p, w, lim), nfev, rejected)
        t0, on_surface = float(t_end), event == SURFACE_REGAINED


def full_state_rhs(x0: np.ndarray, targets: ConstraintTargets, limits: TorqueLimits, params: BipedParameters,
                   gains: ControllerGains):
    """The compiled full-state right-hand side f(t, x) → ẋ (10,) of the step starting at x0 (q, q̇), as a
    Python function (for scipy's integrators: cross-checks and benchmarks). Raises ArithmeticError where
    Γ or M is singular."""
    p, lim = np.array(params.vector), np.array(limits, dtype=float)
    w, ws = step_constants(targets, gains, False), fk.workspace()
    fk.start_errors(np.asarray(x0, dtype=float), p, w, ws)
    cmd, app = np.empty(5), np.empty(5)

    def f(t, x):
        dx = np.empty(10)
        if not fk.rhs(t, np.asarray(x, dtype=float), p, w, lim, ws, cmd, app, dx):
            raise ArithmeticError("Γ or M is singular")
        return dx

    return f


def sample(step: CompiledStep, ts: np.ndarray):
    """(x (N, 10), commanded and applied torque (N, 5) N m, errors em (N, 4), ground reaction (N, 2) N) at ts (s),
    ascending; the last sample is the step's end state."""
    _, sample_kernel = ode.kernels()
    ts = np.ascontiguousarray(ts, dtype=float)
    if len(step.stretches) == 1:  # most steps: no split and join (about 3 % of a normal step)
        stretch = step.stretches[0]
        return sample_kernel(ts, step.x_end, True, stretch.n, stretch.segments, *step.arrays, stretch.surface)
    starts = [stretch.t0 for stretch in step.stretches[1:]]
    parts = np.split(ts, np.searchsorted(ts, starts, side="right"))
    outs = [sample_kernel(part, step.x_end, stretch is step.stretches[-1], stretch.n, stretch.segments, *step.arrays,
                          stretch.surface) for part, stretch in zip(parts, step.stretches)]
    return tuple(np.concatenate(column) for column in zip(*outs))


def run_compiled_step(q0, dq0, targets, limits, params, gains, options, t_max) -> StepRun:
    """One step for the walk loop: the same events and samples as :func:`pathogait.engine.scipy_step.run_scipy_step`."""
    step = integrate_step(q0, dq0, targets, limits, params, gains, options, t_max)
    if step.failure or not np.all(np.isfinite(step.x_end)):
        cause = "singular" if step.status == SINGULAR else "integration"
        raise StepStop(cause, f"integration failed: {step.failure or 'non-finite state'}", step.t_end)
    ts = sample_times(step.t_end, options)
    return StepRun(EVENTS[step.event] if step.event >= 0 else None, step.t_end, step.x_end, ts, sample(step, ts))
