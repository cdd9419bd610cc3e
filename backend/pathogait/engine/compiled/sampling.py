"""The stored trajectory of an integrated step: states, torques, errors and ground reaction at given times
from the segment store."""

from __future__ import annotations

import numpy as np

from pathogait.engine.compiled import kernel
from pathogait.engine.compiled.kernel import (
    accelerations,
    com_acceleration,
    jit,
    jit_nrt,
    workspace,
)
from pathogait.engine.compiled.store import dense, full_state


@jit_nrt
def sample_step(ts, x_end, end_last, n, seg, p, w, lim, surface):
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
    """The rows of sample's outputs (allocation-free, so without reference counting)."""
    j = 0
    for i in range(len(ts)):
        while j < n - 1 and seg_t[j + 1] < ts[i]:
            j += 1
        _sample_at(i, ts[i], j, end_last and i == len(ts) - 1, x_end, seg_t, seg_h, seg_y, seg_q, p, w, lim, surface,
                   ws, scratch, xs, cmd, app, err, grf)


@jit
def _sample_at(i, t, j, last, x_end, seg_t, seg_h, seg_y, seg_q, p, w, lim, surface, ws, scratch, xs, cmd, app, err,
               grf):
    """Row i of sample's outputs, at time t on segment j (x_end if last)."""
    y, x, tc, ta, ddq = scratch[0], scratch[1], scratch[2], scratch[3], scratch[4]
    if last:
        for c in range(10):
            x[c] = x_end[c]
    else:
        dense(seg_t, seg_h, seg_y, seg_q, j, t, y)
        full_state(surface, t, y, p, w, ws, x)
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
