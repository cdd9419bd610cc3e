"""The full state's steps by the variable-order BDF of :mod:`pathogait.engine.compiled.bdf` for
:mod:`pathogait.engine.compiled.ode`: scipy's ``BDF`` step (corrector, error test, order selection), with the
same events, surface test and segment store as the Dormand–Prince steps."""

from __future__ import annotations

import numpy as np

from pathogait.engine.compiled import bdf, kernel
from pathogait.engine.compiled.events import (
    LIMIT_BINDS,
    SURFACE_REGAINED,
    first_event,
    s_within,
)
from pathogait.engine.compiled.kernel import control_law, jit, limit_margin, rhs
from pathogait.engine.compiled.store import (
    EPS,
    EVENT,
    MAX_SEGMENTS,
    REACHED_END,
    RUNNING,
    SINGULAR,
    STEP_TOO_SMALL,
    TOO_MANY_STEPS,
    copy_into,
)


@jit
def start_bdf(t0, y, f0, p, w, lim, ws, cmd, app, stats, state, bd):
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
def advance_bdf(t_max, h_max, rtol, atol, p, w, lim, ev, watch, stats, ws, cmd, app, y, y_new, x, y_end, g, g_new,
                 g_try, seg, state, scratch, bd):
    """dopri.advance_dopri for the full state by BDF (scipy's BDF step: corrector, error test, order selection after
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
        first, t_first = first_event(t, t_new, y_new, n, g, g_new, seg, p, w, lim, ev, ws, x, g_try, False, watch,
                                      y_end, scratch)
        if first >= 0:
            t = t_first
            state[3], state[4] = EVENT, first
            break
        regained = watch and s_within(y_new, ws[kernel.WS_S], rtol, atol) and limit_margin(
            t_new, y_new, p, w, lim, ws, scratch[0], scratch[1], scratch[2]) > 0.0
        t = t_new
        copy_into(y_new, y, 10)
        if regained:
            state[3], state[4] = EVENT, SURFACE_REGAINED
            break
        copy_into(g_new, g, LIMIT_BINDS)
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
