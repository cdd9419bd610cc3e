"""Dormand–Prince 5(4) steps for :mod:`pathogait.engine.compiled.ode`, on the sliding surface or in the full
state: scipy's ``RK45`` step-size control, dense output and events at each accepted step."""

from __future__ import annotations

import math

import numpy as np

from pathogait.engine.compiled import kernel
from pathogait.engine.compiled.events import (
    LIMIT_BINDS,
    SURFACE_REGAINED,
    first_event,
    on_surface,
    watch_step,
)
from pathogait.engine.compiled.kernel import jit
from pathogait.engine.compiled.store import (
    EVENT,
    MAX_SEGMENTS,
    REACHED_END,
    RUNNING,
    SINGULAR,
    STEP_TOO_SMALL,
    TOO_MANY_STEPS,
    copy_into,
    derivative,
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


@jit
def _combine(y, h, coef, stages, kst, out):
    """out = y + h Σ_r coef[r] k_r over the first ``stages`` stages."""
    for i in range(10):
        acc = 0.0
        for r in range(stages):
            acc += coef[r] * kst[r, i]
        out[i] = y[i] + h * acc


@jit
def advance_dopri(t_max, h_max, rtol, atol, p, w, lim, ev, surface, watch, stats, ws, cmd, app, kst, y, y_new, x, y_end,
             g, g_new, g_try, seg, state, scratch):
    """Accepted steps until an event, t_max, a failure or a full segment store; state (t, h_abs, segments,
    status, first event) carries over between calls."""
    dim = 5 if surface else 10
    t, h_abs, n = state[0], state[1], int(state[2])
    while n < seg[0].size:
        min_step = 10 * (np.nextafter(t, np.inf) - t)
        h_abs = min(h_abs, h_max)
        if watch and surface:
            h_abs = min(h_abs, watch_step(state, t, g[LIMIT_BINDS]))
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
                if not derivative(surface, t + RK_C[s] * h, y_new, p, w, lim, ws, cmd, app, x, kst[s]):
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
        regained = watch and not surface and on_surface(y_new, ws[kernel.WS_S], cmd, lim, rtol, atol)
        if n >= MAX_SEGMENTS:
            state[3] = TOO_MANY_STEPS
            break
        _store(seg, n, t, h, y, kst)
        n += 1
        # the events at the new solution (as scipy), from the terms of its evaluation there (stage 6, FSAL)
        first, t_first = first_event(t, t_new, x if surface else y_new, n, g, g_new, seg, p, w, lim, ev, ws, x, g_try,
                                      surface, watch, y_end, scratch)
        if first >= 0:
            t = t_first
            state[3], state[4] = EVENT, first
            break
        if watch and surface:  # the margins seen, for watch_step
            state[5], state[6], state[7], state[8] = state[7], state[8], t, g[LIMIT_BINDS]
        t = t_new
        copy_into(y_new, y, 10)
        if regained:
            state[3], state[4] = EVENT, SURFACE_REGAINED
            break
        copy_into(g_new, g, LIMIT_BINDS + 1)
        copy_into(kst[6], kst[0], 10)
        if t >= t_max:
            state[3] = REACHED_END
            break
    state[0], state[1], state[2] = t, h_abs, n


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
