"""Compiled integrator of one step: Dormand–Prince 5(4) with dense output and terminal events.

Step-size control, first-step selection, event detection and root finding follow scipy's ``solve_ivp``
(``RK45``; events active on a sign change between accepted steps, touchdown only going down, root found by
Brent's method on the dense output to 4 ε, the earliest terminal event ends the step and the final state is
the dense output there), so the compiled engine ends a step exactly where the scipy engine does. The integration
is compiled as a whole with numba: no Python call per right-hand-side evaluation.

The two entry points are compiled on first use with ``cache=True``. numba keys a cached function on its own
file only, so they close over a digest of the kernel modules they inline: editing those recompiles them.
"""

from __future__ import annotations

import functools
import hashlib
import inspect
import math

import numpy as np

from pathogait.engine.compiled import _generated, bdf, kernel
from pathogait.engine.compiled.kernel import (
    accelerations,
    com_acceleration,
    control_law,
    event_values,
    events_of_terms,
    exact_singular_margin,
    jit,
    jit_nrt,
    limit_margin,
    numba,
    rhs,
    start_errors,
    surface_state,
    torque_margin,
    workspace,
)

# Dormand & Prince (1980) RK5(4)7M tableau, error weights and Shampine's dense output (as scipy.integrate.RK45).
RK_C = np.array([0.0, 1 / 5, 3 / 10, 4 / 5, 8 / 9, 1.0, 1.0])  # with the FSAL stage
RK_A = np.array([
    [0.0, 0.0, 0.0, 0.0, 0.0],
    [1 / 5, 0.0, 0.0, 0.0, 0.0],
    [3 / 40, 9 / 40, 0.0, 0.0, 0.0],
    [44 / 45, -56 / 15, 32 / 9, 0.0, 0.0],
    [19372 / 6561, -25360 / 2187, 64448 / 6561, -212 / 729, 0.0],
    [9017 / 3168, -355 / 33, 46732 / 5247, 49 / 176, -5103 / 18656],
])
RK_B = np.array([35 / 384, 0.0, 500 / 1113, 125 / 192, -2187 / 6784, 11 / 84])
RK_E = np.array([-71 / 57600, 0.0, 71 / 16695, -71 / 1920, 17253 / 339200, -22 / 525, 1 / 40])
# rows 1..5: the tableau; row 6: the solution weights (stage 6 is f at the new solution)
RK_AB = np.zeros((7, 6))
RK_AB[1:6, :5] = RK_A[1:]
RK_AB[6] = RK_B
RK_P = np.array([
    [1.0, -8048581381 / 2820520608, 8663915743 / 2820520608, -12715105075 / 11282082432],
    [0.0, 0.0, 0.0, 0.0],
    [0.0, 131558114200 / 32700410799, -68118460800 / 10900136933, 87487479700 / 32700410799],
    [0.0, -1754552775 / 470086768, 14199869525 / 1410260304, -10690763975 / 1880347072],
    [0.0, 127303824393 / 49829197408, -318862633887 / 49829197408, 701980252875 / 199316789632],
    [0.0, -282668133 / 205662961, 2019193451 / 616988883, -1453857185 / 822651844],
    [0.0, 40617522 / 29380423, -110615467 / 29380423, 69997945 / 29380423],
])
SAFETY, MIN_FACTOR, MAX_FACTOR = 0.9, 0.2, 10.0
Q_SIZE = bdf.MAX_ORDER  # dense-output coefficients per component: quartic (Dormand–Prince) or up to quintic (BDF)
EPS = float(np.finfo(float).eps)
MAX_SEGMENTS = 1_000_000  # accepted steps before giving up (the scipy engine has no such limit)
REACHED_END, EVENT, STEP_TOO_SMALL, SINGULAR, TOO_MANY_STEPS, RUNNING = 0, 1, -1, -2, -3, 2  # statuses
LIMIT_BINDS = 5  # the event after simulate's five: a muscle limit starts to bind (watched on the sliding surface)
SURFACE_REGAINED = 6  # no limit binds and s is within the tolerances (watched in the full state)


@jit
def _rms(v, scale, dim):
    """Root mean square of v / scale over the first dim entries."""
    total = 0.0
    for i in range(dim):
        total += (v[i] / scale[i]) ** 2
    return math.sqrt(total / dim)


@jit
def _f(surface, t, y, p, w, lim, ws, cmd, app, x, out):
    """The integrated right-hand side: (q̇, q̈) of the full state, or q̇r(q, t) on the sliding surface."""
    if not surface:
        return rhs(t, y, p, w, lim, ws, cmd, app, out)
    if not surface_state(t, y, p, w, ws, x):
        return False
    for i in range(5):
        out[i], out[5 + i] = x[5 + i], 0.0
    return True


@jit
def _state(surface, t, y, p, w, ws, x):
    """The full state (q, q̇) (10,) into x from the integrated one."""
    if surface:
        return surface_state(t, y, p, w, ws, x)
    for i in range(10):
        x[i] = y[i]
    return True


@jit
def _dense(seg_t, seg_h, seg_y, seg_q, j, t, out):
    """State at time t from segment j's interpolant y_old + h Q [σ, …, σ⁵], σ = (t − t_old)/h (Dormand–Prince's
    is quartic: its fifth coefficient is 0)."""
    h = seg_h[j]
    s = (t - seg_t[j]) / h
    p1, p2 = s, s * s
    p3 = p2 * s
    p4 = p3 * s
    p5 = p4 * s
    for i in range(10):
        out[i] = seg_y[j, i] + h * (seg_q[j, i, 0] * p1 + seg_q[j, i, 1] * p2 + seg_q[j, i, 2] * p3
                                    + seg_q[j, i, 3] * p4 + seg_q[j, i, 4] * p5)


@jit
def _events(t, x, p, w, lim, ev, ws, g, watch, scratch, terms_ready):
    """The event values g at the full state x: simulate's five, and the limit margin when watching the
    sliding surface. terms_ready: ws holds the constraint terms of x's configuration already (those of the
    right-hand-side evaluation just made there)."""
    if terms_ready:
        events_of_terms(x, ev, ws, g)
    else:
        event_values(x, p, w, ev, ws, g)
    exact_singular_margin(ws, ev, g)
    if watch:
        g[LIMIT_BINDS] = limit_margin(t, x, p, w, lim, ws, scratch[0], scratch[1], scratch[2])


@jit
def _event_at(t, k, j, seg, p, w, lim, ev, ws, x, g, surface, watch, y, scratch):
    _dense(seg[0], seg[1], seg[2], seg[3], j, t, y)
    _state(surface, t, y, p, w, ws, x)
    _events(t, x, p, w, lim, ev, ws, g, watch and surface, scratch, False)
    return g[k]


@jit
def _brent(k, j, a, b, fa, fb, seg, p, w, lim, ev, ws, x, g, surface, watch, y, scratch):
    """Root of event k on [a, b] along segment j (Brent's method, as scipy.optimize.brentq, xtol = rtol = 4 ε)."""
    xtol = rtol = 4 * EPS
    if fa == 0.0:
        return a
    if fb == 0.0:
        return b
    xpre, xcur, fpre, fcur = a, b, fa, fb
    xblk = fblk = spre = scur = 0.0
    for _ in range(100):
        if fpre != 0.0 and fcur != 0.0 and (fpre < 0.0) != (fcur < 0.0):
            xblk, fblk = xpre, fpre
            spre = scur = xcur - xpre
        if abs(fblk) < abs(fcur):
            xpre, xcur, xblk = xcur, xblk, xcur
            fpre, fcur, fblk = fcur, fblk, fcur
        delta = (xtol + rtol * abs(xcur)) / 2
        sbis = (xblk - xcur) / 2
        if fcur == 0.0 or abs(sbis) < delta:
            return xcur
        if abs(spre) > delta and abs(fcur) < abs(fpre):
            if xpre == xblk:
                stry = -fcur * (xcur - xpre) / (fcur - fpre)
            else:
                dpre = (fpre - fcur) / (xpre - xcur)
                dblk = (fblk - fcur) / (xblk - xcur)
                stry = -fcur * (fblk * dblk - fpre * dpre) / (dblk * dpre * (fblk - fpre))
            if 2 * abs(stry) < min(abs(spre), 3 * abs(sbis) - delta):
                spre, scur = scur, stry
            else:
                spre = scur = sbis
        else:
            spre = scur = sbis
        xpre, fpre = xcur, fcur
        xcur += scur if abs(scur) > delta else (delta if sbis > 0 else -delta)
        fcur = _event_at(xcur, k, j, seg, p, w, lim, ev, ws, x, g, surface, watch, y, scratch)
    return xcur


@jit
def _combine(y, h, coef, stages, kst, out):
    """out = y + h Σ_r coef[r] k_r over the first ``stages`` stages."""
    for i in range(10):
        acc = 0.0
        for r in range(stages):
            acc += coef[r] * kst[r, i]
        out[i] = y[i] + h * acc


@jit
def _copy(src, dst, n):
    """dst[:n] = src[:n] on flat views (explicit loops compile much faster than numba's slice assignment)."""
    for i in range(n):
        dst[i] = src[i]


@jit_nrt
def _grow(seg, n):
    """Double the capacity of the segment store (t_old, h, y_old, Q) when full."""
    if n < seg[0].size:
        return seg
    cap = 2 * seg[0].size
    new = (np.empty(cap), np.empty(cap), np.empty((cap, 10)), np.empty((cap, 10, Q_SIZE)))
    _copy(seg[0], new[0], n)
    _copy(seg[1], new[1], n)
    _copy(seg[2].ravel(), new[2].ravel(), 10 * n)
    _copy(seg[3].ravel(), new[3].ravel(), 10 * Q_SIZE * n)
    return new


@jit_nrt
def _integrate(x0, t0, t_max, h_max, rtol, atol, p, w, lim, ev, surface, watch, use_bdf, stats):
    """Integrate one step from x0 (10,) at t0 until an event or t_max (s since the step start), with steps of at
    most h_max (s): the full state, or only q on the sliding surface (kernel.surface_state; valid while no
    muscle limit binds). watch: on the surface, also stop when a limit starts to bind (event LIMIT_BINDS, at t0
    already if it binds there); in the full state, at the end of the first accepted step where no limit binds
    and every |s_i| is within the tolerance atol + rtol |q̇_i| (event SURFACE_REGAINED). use_bdf: the full
    state by the variable-order BDF of :mod:`pathogait.engine.compiled.bdf` (_advance_bdf) instead of
    Dormand–Prince. Fills w's step-start errors when t0 = 0, and stats (2,) with the number of
    right-hand-side evaluations and of rejected steps.

    Returns (status, event index or −1, t_end, x_end (10,), number of segments, segments (t_old, h, y_old, Q)).
    This allocates; the steps are taken by the allocation-free _advance (reference counting the arrays of
    every call would cost about a third of the time), which returns here to enlarge the segment store.
    """
    ws, cmd, app, kst, scratch = workspace(), np.empty(5), np.empty(5), np.empty((7, 10)), np.empty((3, 5))
    vec = np.empty((7, 10))  # y, y_new, x, y_end, and the event values g, g_new, g_try in rows 4..6
    y, y_new, x, y_end = vec[0], vec[1], vec[2], vec[3]
    g, g_new, g_try = vec[4], vec[5], vec[6]
    seg = (np.empty(256), np.empty(256), np.empty((256, 10)), np.empty((256, 10, Q_SIZE)))
    # t, h_abs, number of segments, status, first event, _watch_step's history (4), BDF order and equal steps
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
            _start_bdf(t0, y, kst[0], p, w, lim, ws, cmd, app, stats, state, bd)
    while state[3] == RUNNING:
        seg = _grow(seg, int(state[2]))
        if use_bdf:
            _advance_bdf(t_max, h_max, rtol, atol, p, w, lim, ev, watch, stats, ws, cmd, app, y, y_new, x, y_end, g,
                         g_new, g_try, seg, state, scratch, bd)
        else:
            _advance(t_max, h_max, rtol, atol, p, w, lim, ev, surface, watch, stats, ws, cmd, app, kst, y, y_new,
                     x, y_end, g, g_new, g_try, seg, state, scratch)
    t, n, status, first = state[0], int(state[2]), int(state[3]), int(state[4])
    if n == 0:
        return status, first, t, x0.copy(), n, seg  # a limit binds at t0 (or the start failed)
    if status == EVENT:
        _dense(seg[0], seg[1], seg[2], seg[3], n - 1, t, y_end)
    else:
        _copy(y, y_end, 10)
    if not _state(surface, t, y_end, p, w, ws, x):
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
    _events(t0, x0, p, w, lim, ev, ws, g, watch and surface, scratch, False)
    state[0], state[2], state[3], state[4] = t0, 0, RUNNING, -1
    if watch and surface and g[LIMIT_BINDS] <= 0.0:
        state[3], state[4] = EVENT, LIMIT_BINDS
        return
    scale, diff = kst[5], kst[4]  # stage rows are free until the first step
    for i in range(10):
        scale[i] = atol + abs(y[i]) * rtol
    h0, d0, d1 = 0.0, _rms(y, scale, dim), 0.0
    for probe in range(2):  # f(0, y0), then f(h0, y0 + h0 f0)
        for i in range(10):
            y_new[i] = y[i] + h0 * kst[0, i] if probe else y[i]
        if not _f(surface, t0 + h0, y_new, p, w, lim, ws, cmd, app, x, kst[6 * probe]):
            state[3] = SINGULAR
            return
        if probe == 0:
            d1 = _rms(kst[0], scale, dim)
            h0 = min(1e-6 if d0 < 1e-5 or d1 < 1e-5 else 0.01 * d0 / d1, t_max - t0)
    for i in range(10):
        diff[i] = kst[6, i] - kst[0, i]
    d2 = _rms(diff, scale, dim) / h0
    h1 = max(1e-6, h0 * 1e-3) if d1 <= 1e-15 and d2 <= 1e-15 else (0.01 / max(d1, d2)) ** (1.0 / (error_order + 1))
    state[1] = min(100 * h0, h1, t_max - t0, h_max)


@jit
def _advance(t_max, h_max, rtol, atol, p, w, lim, ev, surface, watch, stats, ws, cmd, app, kst, y, y_new, x, y_end,
             g, g_new, g_try, seg, state, scratch):
    """Accepted steps until an event, t_max, a failure or a full segment store; state (t, h_abs, segments,
    status, first event) carries over between calls."""
    dim = 5 if surface else 10
    t, h_abs, n = state[0], state[1], int(state[2])
    while n < seg[0].size:
        min_step = 10 * (np.nextafter(t, np.inf) - t)
        h_abs = min(h_abs, h_max)
        if watch and surface:
            h_abs = min(h_abs, _watch_step(state, t, g[LIMIT_BINDS]))
        h_abs = max(h_abs, min_step)
        rejected = False
        while True:  # attempts at one step
            if h_abs < min_step:
                state[3] = STEP_TOO_SMALL
                break
            t_new = min(t + h_abs, t_max)
            h = t_new - t
            stats[0] += 6
            for s in range(1, 7):  # stage 6 is the new solution (FSAL)
                _combine(y, h, RK_AB[s], s, kst, y_new)
                if not _f(surface, t + RK_C[s] * h, y_new, p, w, lim, ws, cmd, app, x, kst[s]):
                    state[3] = SINGULAR
                    break
            if state[3] != RUNNING:
                break
            err = 0.0
            for i in range(dim):
                e = 0.0
                for r in range(7):
                    e += kst[r, i] * RK_E[r]
                e *= h / (atol + max(abs(y[i]), abs(y_new[i])) * rtol)
                err += e * e
            err = math.sqrt(err / dim)
            if err < 1.0:
                factor = MAX_FACTOR if err == 0.0 else min(MAX_FACTOR, SAFETY * err ** -0.2)
                h_abs *= min(1.0, factor) if rejected else factor
                break
            h_abs *= max(MIN_FACTOR, SAFETY * err ** -0.2) if err == err else MIN_FACTOR
            rejected = True
            stats[1] += 1
        if state[3] != RUNNING:
            break
        regained = watch and not surface and _on_surface(y_new, ws[kernel.WS_S], cmd, lim, rtol, atol)
        if n >= MAX_SEGMENTS:
            state[3] = TOO_MANY_STEPS
            break
        _store(seg, n, t, h, y, kst)
        n += 1
        # the events at the new solution (as scipy), from the terms of its evaluation there (stage 6, FSAL)
        first, t_first = _first_event(t, t_new, x if surface else y_new, n, g, g_new, seg, p, w, lim, ev, ws, x, g_try,
                                      surface, watch, y_end, scratch)
        if first >= 0:
            t = t_first
            state[3], state[4] = EVENT, first
            break
        if watch and surface:  # the margins seen, for _watch_step
            state[5], state[6], state[7], state[8] = state[7], state[8], t, g[LIMIT_BINDS]
        t = t_new
        _copy(y_new, y, 10)
        if regained:
            state[3], state[4] = EVENT, SURFACE_REGAINED
            break
        _copy(g_new, g, LIMIT_BINDS + 1)
        _copy(kst[6], kst[0], 10)
        if t >= t_max:
            state[3] = REACHED_END
            break
    state[0], state[1], state[2] = t, h_abs, n


@jit
def _start_bdf(t0, y, f0, p, w, lim, ws, cmd, app, stats, state, bd):
    """BDF's start at (t0, y) with f0 = f(t0, y) and the first step h = state[1]: order 1, differences
    D0 = y, D1 = h f0, and the Jacobian there."""
    d, jac, vec = bd[0], bd[1], bd[6]
    for i in range(10):
        d[0, i], d[1, i] = y[i], state[1] * f0[i]
    state[9], state[10] = 1.0, 0.0
    stats[0] += 10
    if not bdf.jacobian(t0, y, f0, p, w, lim, ws, cmd, app, jac, vec[5], vec[6]):
        state[3] = SINGULAR


@jit
def _advance_bdf(t_max, h_max, rtol, atol, p, w, lim, ev, watch, stats, ws, cmd, app, y, y_new, x, y_end, g, g_new,
                 g_try, seg, state, scratch, bd):
    """_advance for the full state by BDF (scipy's BDF step: corrector, error test, order selection after
    order + 1 equal steps), with the same events, surface test and segment store; state carries t, h_abs,
    segments, status, first event, order and equal steps between calls (the LU is redone on each call)."""
    d_, jac, a, piv, mats, tmp, vec, rate = bd
    y_pred, psi, d, dy, f, f0 = vec[0], vec[1], vec[2], vec[3], vec[4], vec[5]
    t, h_abs, n = state[0], state[1], int(state[2])
    order, n_equal = int(state[9]), int(state[10])
    lu_ok = False
    newton_tol = max(10 * EPS / rtol, bdf.NEWTON_TOL)
    while n < seg[0].size:
        min_step = 10 * (np.nextafter(t, np.inf) - t)
        if h_abs > h_max or h_abs < min_step:
            target = h_max if h_abs > h_max else min_step
            bdf.change_spacing(d_, order, target / h_abs, mats, tmp)
            h_abs, n_equal, lu_ok = target, 0, False
        jac_current = False
        iters, err = 0, 0.0
        while True:  # attempts at one step
            if h_abs < min_step:
                state[3] = STEP_TOO_SMALL
                break
            t_new = t + h_abs
            if t_new >= t_max:
                t_new = t_max
                bdf.change_spacing(d_, order, (t_new - t) / h_abs, mats, tmp)
                n_equal, lu_ok = 0, False
            h = t_new - t
            h_abs = h
            for i in range(10):
                acc, ps = d_[0, i], 0.0
                for j in range(1, order + 1):
                    acc += d_[j, i]
                    ps += bdf.GAMMA[j] * d_[j, i]
                y_pred[i], psi[i] = acc, ps / bdf.ALPHA[order]
            c = h / bdf.ALPHA[order]
            while True:  # the corrector, with a fresh Jacobian if it fails with an old one
                if not lu_ok:
                    if not bdf.newton_matrix(jac, c, a, piv):
                        state[3] = SINGULAR
                        break
                    lu_ok, rate[0] = True, -1.0
                iters = bdf.corrector(t_new, y_pred, c, psi, jac, a, piv, rtol, atol, newton_tol, p, w, lim, ws, cmd,
                                      app, y_new, d, dy, f, vec[6], rate, stats)
                if iters > 0 or jac_current:
                    break
                stats[0] += 11
                if not (rhs(t_new, y_pred, p, w, lim, ws, cmd, app, f0)
                        and bdf.jacobian(t_new, y_pred, f0, p, w, lim, ws, cmd, app, jac, dy, f)):
                    state[3] = SINGULAR
                    break
                jac_current, lu_ok = True, False
            if state[3] != RUNNING:
                break
            if iters <= 0:
                h_abs *= 0.5
                bdf.change_spacing(d_, order, 0.5, mats, tmp)
                n_equal, lu_ok = 0, False
                stats[1] += 1
                continue
            for i in range(10):
                dy[i] = bdf.ERROR_CONST[order] * d[i]
            err = bdf.rms_scaled(dy, y_new, rtol, atol)
            if err <= 1.0:
                break
            factor = max(bdf.MIN_FACTOR, _bdf_safety(iters) * err ** (-1.0 / (order + 1)))
            h_abs *= factor
            bdf.change_spacing(d_, order, factor, mats, tmp)
            n_equal, rate[0] = 0, -1.0  # the LU is kept (as scipy), but c changes: its rate is not known
            stats[1] += 1
        if state[3] != RUNNING:
            break
        for i in range(10):  # the differences at t_new
            d_[order + 2, i] = d[i] - d_[order + 1, i]
            d_[order + 1, i] = d[i]
        for k in range(order, -1, -1):
            for i in range(10):
                d_[k, i] += d_[k + 1, i]
        if n >= MAX_SEGMENTS:
            state[3] = TOO_MANY_STEPS
            break
        bdf.store_segment(seg, n, t, h, d_, order)
        n += 1
        # the events at the new solution, from the constraint terms (and s) of the control law there
        if not control_law(t_new, y_new, p, w, ws):
            state[3] = SINGULAR
            break
        first, t_first = _first_event(t, t_new, y_new, n, g, g_new, seg, p, w, lim, ev, ws, x, g_try, False, watch,
                                      y_end, scratch)
        if first >= 0:
            t = t_first
            state[3], state[4] = EVENT, first
            break
        regained = watch and _s_within(y_new, ws[kernel.WS_S], rtol, atol) and limit_margin(
            t_new, y_new, p, w, lim, ws, scratch[0], scratch[1], scratch[2]) > 0.0
        t = t_new
        _copy(y_new, y, 10)
        if regained:
            state[3], state[4] = EVENT, SURFACE_REGAINED
            break
        _copy(g_new, g, LIMIT_BINDS)
        if t >= t_max:
            state[3] = REACHED_END
            break
        n_equal += 1
        if n_equal >= order + 1:  # choose the order (and the step) from the errors at orders k − 1, k, k + 1
            best, change = _order_factor(err, order, 0), 0
            if order > 1:
                for i in range(10):
                    dy[i] = bdf.ERROR_CONST[order - 1] * d_[order, i]
                lower = _order_factor(bdf.rms_scaled(dy, y_new, rtol, atol), order, -1)
                if lower > best:
                    best, change = lower, -1
            if order < bdf.MAX_ORDER:
                for i in range(10):
                    dy[i] = bdf.ERROR_CONST[order + 1] * d_[order + 2, i]
                higher = _order_factor(bdf.rms_scaled(dy, y_new, rtol, atol), order, 1)
                if higher > best:
                    best, change = higher, 1
            order += change
            factor = min(bdf.MAX_FACTOR, _bdf_safety(iters) * best)
            h_abs *= factor
            bdf.change_spacing(d_, order, factor, mats, tmp)
            n_equal, lu_ok = 0, False
    state[0], state[1], state[2], state[9], state[10] = t, h_abs, n, order, n_equal


@jit
def _bdf_safety(iters):
    """scipy's BDF safety factor: 0.9, less when the corrector needed more iterations."""
    return 0.9 * (2 * bdf.NEWTON_MAXITER + 1) / (2 * bdf.NEWTON_MAXITER + iters)


@jit
def _order_factor(err, order, change):
    """err^(−1/(order + change + 1)): the step factor the error at that order allows (∞ for err = 0)."""
    return np.inf if err == 0.0 else err ** (-1.0 / (order + change + 1))


@jit
def _s_within(y, s, rtol, atol):
    """Whether every |s_i| ≤ atol + rtol |q̇_i| at the full state y: projecting onto s = 0 then moves q̇ by less
    than one step's tolerated error."""
    for i in range(5):
        if abs(s[i]) > atol + rtol * abs(y[5 + i]):
            return False
    return True


@jit
def _first_event(t, t_new, x_new, n, g, g_new, seg, p, w, lim, ev, ws, x, g_try, surface, watch, y_end, scratch):
    """(index, time) of the earliest event whose value changed sign over the last segment (n − 1, from t to
    t_new), located by Brent's method; (−1, ∞) if none. g: the values at t; g_new gets those at the full
    state x_new, from the constraint terms that ws holds for it. Touchdown and a limit binding (watched on
    the surface only) count only going down."""
    _events(t_new, x_new, p, w, lim, ev, ws, g_new, watch and surface, scratch, True)
    t_first, first = np.inf, -1
    for k in range(LIMIT_BINDS + 1 if watch and surface else LIMIT_BINDS):
        up = g[k] <= 0.0 and g_new[k] >= 0.0
        down = g[k] >= 0.0 and g_new[k] <= 0.0
        if down or (up and k != 0 and k != LIMIT_BINDS):
            root = _brent(k, n - 1, t, t_new, g[k], g_new[k], seg, p, w, lim, ev, ws, x, g_try, surface, watch,
                          y_end, scratch)
            if root < t_first:
                first, t_first = k, root
    return first, t_first


@jit
def _watch_step(state, t, margin):
    """Largest step (s) over which the limit margin (N m, at t) cannot dip below zero and recover unseen:
    √(2 margin / K), a quarter of the parabola's bound √(8 margin / K), with K = |margin''| estimated from the
    last three margins (the two before t in state[5:9]); unbounded until they are known or if K is 0."""
    t_a, m_a, t_b, m_b = state[5], state[6], state[7], state[8]
    curvature = abs(2.0 * ((margin - m_b) / (t - t_b) - (m_b - m_a) / (t_b - t_a)) / (t - t_a))
    if not curvature > 0.0:  # NaN before three margins are known
        return np.inf
    return math.sqrt(2.0 * margin / curvature)


@jit
def _on_surface(y, s, cmd, lim, rtol, atol):
    """Whether no limit binds (commanded torques cmd) and s is within the tolerances (_s_within)."""
    return torque_margin(cmd, lim) > 0.0 and _s_within(y, s, rtol, atol)


@jit
def _store(seg, n, t, h, y, kst):
    """Segment n: start time, step, start state and dense-output coefficients Q = Kᵀ P."""
    seg[0][n], seg[1][n] = t, h
    for i in range(10):
        seg[2][n, i] = y[i]
        for c in range(4):
            acc = 0.0
            for r in range(7):
                acc += kst[r, i] * RK_P[r, c]
            seg[3][n, i, c] = acc
        seg[3][n, i, 4] = 0.0


@jit_nrt
def _sample(ts, x_end, end_last, n, seg, p, w, lim, surface):
    """States, commanded and applied torques (N m), errors em and ground reaction (N) at the times ts (s).

    With end_last the last sample is x_end (as the scipy engine does with the solver's final state).
    """
    m = len(ts)
    out = (np.empty((m, 10)), np.empty((m, 5)), np.empty((m, 5)), np.empty((m, 4)), np.empty((m, 2)))
    _sample_rows(ts, x_end, end_last, n, seg[0], seg[1], seg[2], seg[3], p, w, lim, surface, workspace(),
                 np.empty((5, 10)), *out)
    return out


@jit
def _sample_rows(ts, x_end, end_last, n, seg_t, seg_h, seg_y, seg_q, p, w, lim, surface, ws, scratch, xs, cmd, app,
                 err, grf):
    """The rows of _sample's outputs (allocation-free, so without reference counting)."""
    j = 0
    for i in range(len(ts)):
        while j < n - 1 and seg_t[j + 1] < ts[i]:
            j += 1
        _sample_at(i, ts[i], j, end_last and i == len(ts) - 1, x_end, seg_t, seg_h, seg_y, seg_q, p, w, lim, surface,
                   ws, scratch, xs, cmd, app, err, grf)


@jit
def _sample_at(i, t, j, last, x_end, seg_t, seg_h, seg_y, seg_q, p, w, lim, surface, ws, scratch, xs, cmd, app, err,
               grf):
    """Row i of _sample's outputs, at time t on segment j (x_end if last)."""
    y, x, tc, ta, ddq = scratch[0], scratch[1], scratch[2], scratch[3], scratch[4]
    if last:
        for c in range(10):
            x[c] = x_end[c]
    else:
        _dense(seg_t, seg_h, seg_y, seg_q, j, t, y)
        _state(surface, t, y, p, w, ws, x)
    accelerations(t, x, p, w, lim, ws, tc, ta, ddq, 0, True)
    for c in range(10):
        xs[i, c] = x[c]
    for c in range(5):
        cmd[i, c], app[i, c] = tc[c], ta[c]
    for c in range(4):
        err[i, c] = ws[kernel.WS_E][c]
    ax, ay = com_acceleration(x, ddq, p)
    mass = 2 * p[0] + 2 * p[4] + p[8]
    grf[i, 0] = mass * ax
    grf[i, 1] = mass * (ay + p[11])


def _entry_points(digest):
    """Cacheable wrappers of _integrate and _sample whose closure holds digest (part of numba's cache key)."""

    def integrate(x0, t0, t_max, h_max, rtol, atol, p, w, lim, ev, surface, watch, use_bdf, stats):
        if digest == "":
            raise ValueError("kernel digest missing")
        return _integrate(x0, t0, t_max, h_max, rtol, atol, p, w, lim, ev, surface, watch, use_bdf, stats)

    def sample(ts, x_end, end_last, n, seg, p, w, lim, surface):
        if digest == "":
            raise ValueError("kernel digest missing")
        return _sample(ts, x_end, end_last, n, seg, p, w, lim, surface)

    return integrate, sample


@functools.cache
def kernels():
    """(integrate, sample) compiled with numba's on-disk cache, or None when numba is not importable."""
    if numba is None:
        return None
    source = "".join(inspect.getsource(mod) for mod in (_generated, kernel, bdf))
    digest = hashlib.sha256(source.encode()).hexdigest()
    return tuple(numba.njit(cache=True, error_model="numpy")(f) for f in _entry_points(digest))
