"""Compiled integrator of one step: Dormand–Prince 5(4) (:mod:`~pathogait.engine.compiled.dopri`) on the sliding
surface, and it or the variable-order BDF (:mod:`~pathogait.engine.compiled.bdf_steps`) in the full state, with
dense output and terminal events (:mod:`~pathogait.engine.compiled.events`) in one segment store
(:mod:`~pathogait.engine.compiled.store`, read by :mod:`~pathogait.engine.compiled.sampling`).

Step-size control, first-step selection, event detection and root finding follow scipy's ``solve_ivp``
(``RK45``; events active on a sign change between accepted steps, touchdown only going down, root found by
Brent's method on the dense output to 4 ε, the earliest terminal event ends the step and the final state is
the dense output there), so the compiled engine ends a step exactly where the scipy engine does. The integration
is compiled as a whole with numba: no Python call per right-hand-side evaluation.

The two entry points are compiled on first use with ``cache=True``. numba keys a cached function on its own
file only, so they close over a digest of the modules they inline: editing those recompiles them.
"""

from __future__ import annotations

import functools
import hashlib
import inspect

import numpy as np

from pathogait.engine.compiled import (
    _generated,
    bdf,
    bdf_steps,
    dopri,
    events,
    kernel,
    sampling,
    store,
)
from pathogait.engine.compiled.bdf_steps import advance_bdf, start_bdf
from pathogait.engine.compiled.dopri import advance_dopri
from pathogait.engine.compiled.events import LIMIT_BINDS, step_events
from pathogait.engine.compiled.kernel import (
    jit,
    jit_nrt,
    numba,
    start_errors,
    workspace,
)
from pathogait.engine.compiled.sampling import sample_step
from pathogait.engine.compiled.store import (
    EVENT,
    Q_SIZE,
    RUNNING,
    SINGULAR,
    copy_into,
    dense,
    derivative,
    full_state,
    rms,
)


@jit_nrt
def _grow(seg, n):
    """Double the capacity of the segment store (t_old, h, y_old, Q) when full."""
    if n < seg[0].size:
        return seg
    cap = 2 * seg[0].size
    new = (np.empty(cap), np.empty(cap), np.empty((cap, 10)), np.empty((cap, 10, Q_SIZE)))
    copy_into(seg[0], new[0], n)
    copy_into(seg[1], new[1], n)
    copy_into(seg[2].ravel(), new[2].ravel(), 10 * n)
    copy_into(seg[3].ravel(), new[3].ravel(), 10 * Q_SIZE * n)
    return new


@jit_nrt
def _integrate(x0, t0, t_max, h_max, rtol, atol, p, w, lim, ev, surface, watch, use_bdf, stats):
    """Integrate one step from x0 (10,) at t0 until an event or t_max (s since the step start), with steps of at
    most h_max (s): the full state, or only q on the sliding surface (kernel.surface_state; valid while no
    muscle limit binds). watch: on the surface, also stop when a limit starts to bind (event LIMIT_BINDS, at t0
    already if it binds there); in the full state, at the end of the first accepted step where no limit binds
    and every |s_i| is within the tolerance atol + rtol |q̇_i| (event SURFACE_REGAINED). use_bdf: the full
    state by the variable-order BDF of :mod:`pathogait.engine.compiled.bdf` (advance_bdf) instead of
    Dormand–Prince. Fills w's step-start errors when t0 = 0, and stats (2,) with the number of
    right-hand-side evaluations and of rejected steps.

    Returns (status, event index or −1, t_end, x_end (10,), number of segments, segments (t_old, h, y_old, Q)).
    This allocates; the steps are taken by the allocation-free advance_dopri (reference counting the arrays of
    every call would cost about a third of the time), which returns here to enlarge the segment store.
    """
    ws, cmd, app, kst, scratch = workspace(), np.empty(5), np.empty(5), np.empty((7, 10)), np.empty((3, 5))
    vec = np.empty((7, 10))  # y, y_new, x, y_end, and the event values g, g_new, g_try in rows 4..6
    y, y_new, x, y_end = vec[0], vec[1], vec[2], vec[3]
    g, g_new, g_try = vec[4], vec[5], vec[6]
    seg = (np.empty(256), np.empty(256), np.empty((256, 10)), np.empty((256, 10, Q_SIZE)))
    # t, h_abs, number of segments, status, first event, watch_step's history (4), BDF order and equal steps
    state = np.full(11, np.nan)
    use_bdf = use_bdf and not surface
    _start(x0, t0, t_max, h_max, rtol, atol, p, w, lim, ev, surface, watch, stats, ws, cmd, app, kst, y, y_new, x,
           g, state, scratch, 1 if use_bdf else 4)
    if use_bdf:
        # differences (8, 10); J; LU of the Newton matrix's Schur complement; pivots; R and R U; spare
        # differences; seven vectors; the corrector's contraction rate with the current matrix and step
        bd = (np.zeros((bdf.MAX_ORDER + 3, 10)), np.empty((10, 10)), np.empty((5, 5)), np.empty(5),
              np.empty((2, bdf.MAX_ORDER + 1, bdf.MAX_ORDER + 1)), np.empty((bdf.MAX_ORDER + 1, 10)),
              np.empty((7, 10)), np.full(1, -1.0))
        if state[3] == RUNNING:
            start_bdf(t0, y, kst[0], p, w, lim, ws, cmd, app, stats, state, bd)
    while state[3] == RUNNING:
        seg = _grow(seg, int(state[2]))
        if use_bdf:
            advance_bdf(t_max, h_max, rtol, atol, p, w, lim, ev, watch, stats, ws, cmd, app, y, y_new, x, y_end, g,
                         g_new, g_try, seg, state, scratch, bd)
        else:
            advance_dopri(t_max, h_max, rtol, atol, p, w, lim, ev, surface, watch, stats, ws, cmd, app, kst, y, y_new,
                     x, y_end, g, g_new, g_try, seg, state, scratch)
    t, n, status, first = state[0], int(state[2]), int(state[3]), int(state[4])
    if n == 0:
        return status, first, t, x0.copy(), n, seg  # a limit binds at t0 (or the start failed)
    if status == EVENT:
        dense(seg[0], seg[1], seg[2], seg[3], n - 1, t, y_end)
    else:
        copy_into(y, y_end, 10)
    if not full_state(surface, t, y_end, p, w, ws, x):
        for i in range(10):
            x[i] = np.nan  # Γ singular there: the status says why
    return status, first, t, x.copy(), n, seg


@jit
def _start(x0, t0, t_max, h_max, rtol, atol, p, w, lim, ev, surface, watch, stats, ws, cmd, app, kst, y, y_new, x, g,
           state, scratch, error_order):
    """Step-start errors (at t0 = 0), events at t0, f(t0, y0) into kst[0] and the first step size into state
    (scipy's select_initial_step for an error estimator of error_order: 4 for Dormand–Prince, 1 for BDF)."""
    if t0 == 0.0:
        start_errors(x0, p, w, ws)
    stats[0], stats[1] = 2, 0
    dim = 5 if surface else 10
    for i in range(10):
        y[i] = 0.0 if surface and i >= 5 else x0[i]
    step_events(t0, x0, p, w, lim, ev, ws, g, watch and surface, scratch, False)
    state[0], state[2], state[3], state[4] = t0, 0, RUNNING, -1
    if watch and surface and g[LIMIT_BINDS] <= 0.0:
        state[3], state[4] = EVENT, LIMIT_BINDS
        return
    scale, diff = kst[5], kst[4]  # stage rows are free until the first step
    for i in range(10):
        scale[i] = atol + abs(y[i]) * rtol
    h0, d0, d1 = 0.0, rms(y, scale, dim), 0.0
    for probe in range(2):  # f(0, y0), then f(h0, y0 + h0 f0)
        for i in range(10):
            y_new[i] = y[i] + h0 * kst[0, i] if probe else y[i]
        if not derivative(surface, t0 + h0, y_new, p, w, lim, ws, cmd, app, x, kst[6 * probe]):
            state[3] = SINGULAR
            return
        if probe == 0:
            d1 = rms(kst[0], scale, dim)
            h0 = min(1e-6 if d0 < 1e-5 or d1 < 1e-5 else 0.01 * d0 / d1, t_max - t0)
    for i in range(10):
        diff[i] = kst[6, i] - kst[0, i]
    d2 = rms(diff, scale, dim) / h0
    h1 = max(1e-6, h0 * 1e-3) if d1 <= 1e-15 and d2 <= 1e-15 else (0.01 / max(d1, d2)) ** (1.0 / (error_order + 1))
    state[1] = min(100 * h0, h1, t_max - t0, h_max)


def _entry_points(digest):
    """Cacheable wrappers of _integrate and sampling.sample_step whose closure holds digest (part of numba's cache
    key)."""

    def integrate(x0, t0, t_max, h_max, rtol, atol, p, w, lim, ev, surface, watch, use_bdf, stats):
        if digest == "":
            raise ValueError("kernel digest missing")
        return _integrate(x0, t0, t_max, h_max, rtol, atol, p, w, lim, ev, surface, watch, use_bdf, stats)

    def sample(ts, x_end, end_last, n, seg, p, w, lim, surface):
        if digest == "":
            raise ValueError("kernel digest missing")
        return sample_step(ts, x_end, end_last, n, seg, p, w, lim, surface)

    return integrate, sample


@functools.cache
def kernels():
    """(integrate, sample) compiled with numba's on-disk cache, or None when numba is not importable."""
    if numba is None:
        return None
    inlined = (_generated, kernel, bdf, store, events, dopri, bdf_steps, sampling)
    source = "".join(inspect.getsource(mod) for mod in inlined)
    digest = hashlib.sha256(source.encode()).hexdigest()
    return tuple(numba.njit(cache=True, error_model="numpy")(f) for f in _entry_points(digest))
