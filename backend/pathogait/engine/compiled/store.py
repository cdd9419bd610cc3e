"""What the integrators of :mod:`pathogait.engine.compiled.ode` share: their statuses, the segment store's
interpolant, the integrated state (only q on the sliding surface, or the full state) and small helpers."""

from __future__ import annotations

import math

import numpy as np

from pathogait.engine.compiled import bdf
from pathogait.engine.compiled.kernel import jit, rhs, surface_state

Q_SIZE = bdf.MAX_ORDER  # dense-output coefficients per component: quartic (Dormand–Prince) or up to quintic (BDF)
EPS = float(np.finfo(float).eps)
MAX_SEGMENTS = 1_000_000  # accepted steps before giving up (the scipy engine has no such limit)
REACHED_END, EVENT, STEP_TOO_SMALL, SINGULAR, TOO_MANY_STEPS, RUNNING = 0, 1, -1, -2, -3, 2  # statuses


@jit
def rms(v, scale, dim):
    """Root mean square of v / scale over the first dim entries."""
    total = 0.0
    for i in range(dim):
        total += (v[i] / scale[i]) ** 2
    return math.sqrt(total / dim)


@jit
def derivative(surface, t, y, p, w, lim, ws, cmd, app, x, out):
    """The integrated right-hand side: (q̇, q̈) of the full state, or q̇r(q, t) on the sliding surface."""
    if not surface:
        return rhs(t, y, p, w, lim, ws, cmd, app, out)
    if not surface_state(t, y, p, w, ws, x):
        return False
    for i in range(5):
        out[i], out[5 + i] = x[5 + i], 0.0
    return True


@jit
def full_state(surface, t, y, p, w, ws, x):
    """The full state (q, q̇) (10,) into x from the integrated one."""
    if surface:
        return surface_state(t, y, p, w, ws, x)
    for i in range(10):
        x[i] = y[i]
    return True


@jit
def dense(seg_t, seg_h, seg_y, seg_q, j, t, out):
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
def copy_into(src, dst, n):
    """dst[:n] = src[:n] on flat views (explicit loops compile much faster than numba's slice assignment)."""
    for i in range(n):
        dst[i] = src[i]
