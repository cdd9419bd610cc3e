"""The terminal events of an integration, located on the segment store's interpolant (Brent's method, as
scipy's ``solve_ivp``), and the two events of the hybrid: a muscle limit starts to bind (watched on the sliding
surface, with the largest step that cannot miss it) and the sliding surface regained (in the full state)."""

from __future__ import annotations

import math

import numpy as np

from pathogait.engine.compiled.kernel import (
    event_values,
    events_of_terms,
    exact_singular_margin,
    jit,
    limit_margin,
    torque_margin,
)
from pathogait.engine.compiled.store import EPS, dense, full_state

LIMIT_BINDS = 5  # the event after simulate's five: a muscle limit starts to bind (watched on the sliding surface)
SURFACE_REGAINED = 6  # no limit binds and s is within the tolerances (watched in the full state)


@jit
def step_events(t, x, p, w, lim, ev, ws, g, watch, scratch, terms_ready):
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
    dense(seg[0], seg[1], seg[2], seg[3], j, t, y)
    full_state(surface, t, y, p, w, ws, x)
    step_events(t, x, p, w, lim, ev, ws, g, watch and surface, scratch, False)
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
def s_within(y, s, rtol, atol):
    """Whether every |s_i| ≤ atol + rtol |q̇_i| at the full state y: projecting onto s = 0 then moves q̇ by less
    than one step's tolerated error."""
    for i in range(5):
        if abs(s[i]) > atol + rtol * abs(y[5 + i]):
            return False
    return True


@jit
def first_event(t, t_new, x_new, n, g, g_new, seg, p, w, lim, ev, ws, x, g_try, surface, watch, y_end, scratch):
    """(index, time) of the earliest event whose value changed sign over the last segment (n − 1, from t to
    t_new), located by Brent's method; (−1, ∞) if none. g: the values at t; g_new gets those at the full
    state x_new, from the constraint terms that ws holds for it. Touchdown and a limit binding (watched on
    the surface only) count only going down."""
    step_events(t_new, x_new, p, w, lim, ev, ws, g_new, watch and surface, scratch, True)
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
def watch_step(state, t, margin):
    """Largest step (s) over which the limit margin (N m, at t) cannot dip below zero and recover unseen:
    √(2 margin / K), a quarter of the parabola's bound √(8 margin / K), with K = |margin''| estimated from the
    last three margins (the two before t in state[5:9]); unbounded until they are known or if K is 0."""
    t_a, m_a, t_b, m_b = state[5], state[6], state[7], state[8]
    curvature = abs(2.0 * ((margin - m_b) / (t - t_b) - (m_b - m_a) / (t_b - t_a)) / (t - t_a))
    if not curvature > 0.0:  # NaN before three margins are known
        return np.inf
    return math.sqrt(2.0 * margin / curvature)


@jit
def on_surface(y, s, cmd, lim, rtol, atol):
    """Whether no limit binds (commanded torques cmd) and s is within the tolerances (s_within)."""
    return torque_margin(cmd, lim) > 0.0 and s_within(y, s, rtol, atol)
