"""Compiled right-hand side of the compiled engine: sliding-mode law, muscle limits, forward dynamics, events.

The same computation as :func:`pathogait.control.sliding_mode.commanded_torque` (paper eqs. 10–16, both laws),
:func:`pathogait.control.actuation.apply_limits` and ``q̈ = M⁻¹ (T_applied − C q̇ − G)``, written on scalars and
preallocated arrays so that numba compiles it to machine code; the terms come from the generated module
:mod:`pathogait.engine.compiled._generated`. With the computed-torque law and no muscle limit, q̈ = a = q̈r − K sat(s/Φ)
exactly, so M is then not needed. tests/test_compiled_kernel.py checks every output against the readable modules.

Per-step constants travel in one float64 vector ``w`` (indices below); muscle limits in ``lim`` (4, 5):
rows strength kept for T > 0, for T < 0, cap (N m) for T > 0, for T < 0; event thresholds in ``ev`` (4,);
scratch arrays in the tuple made by :func:`workspace` (indices ``WS_*``).
"""

from __future__ import annotations

import math

import numpy as np

from pathogait.engine.compiled import _generated as gen

try:
    import numba
except ImportError as exc:  # pragma: no cover - exercised only where numba is missing
    numba = None
    UNAVAILABLE_REASON: str | None = f"numba is not importable ({exc})"
else:
    UNAVAILABLE_REASON = None

# w: constraint targets; gains; errors at step start (control.StepStart); flags
C1, C3, SIGMA, SPEED = 0, 1, 2, 3
ALPHA, LAM, K, PHI, KD = 4, 9, 13, 14, 15  # ALPHA: 5 values, LAM: 4 values
E0, DE0, EL0 = 16, 20, 24  # E0, DE0: 4 values each
UNLIMITED, SLOTINE_LI = 25, 26  # 1.0: no muscle limit applies; 1.0: Slotine–Li law, 0.0: computed torque
W_SIZE = 27
# ev: event thresholds (simulate.SimulationOptions)
HIP_MIN, TORSO_LIMIT, SIGMA_MIN, MAX_RATE = 0, 1, 2, 3
# workspace: e (7: errors, x3, swing-tip and hip heights), Γ, Γ̇, LDLᵀ factors of M, M, h = C q̇ + G,
# C s, right-hand sides of q̇r and q̈r, q̇r, q̈r, a = q̈r − K sat(s/Φ), s, spare vector, spare matrix, and the
# link sines and cosines (10) that constraint_terms leaves for mass_and_bias
WS_E, WS_GAM, WS_GAMD, WS_LDL, WS_M, WS_H, WS_CS = 0, 1, 2, 3, 4, 5, 6
WS_RB, WS_RC, WS_DQR, WS_DDQR, WS_ACC, WS_S, WS_VEC, WS_MAT, WS_SC = 7, 8, 9, 10, 11, 12, 13, 14, 15


def jit(func):
    """``numba.njit`` for functions that allocate nothing, compiled without the runtime's reference counting
    (``_nrt=False``): counting every array argument at every call makes a right-hand-side evaluation about
    2.5 times slower. No cache: ode's cached entry points compile what they call. Identity without numba."""
    return numba.njit(error_model="numpy", _nrt=False)(func) if numba is not None else func


def jit_nrt(func):
    """``numba.njit`` for functions that allocate arrays (identity without numba)."""
    return numba.njit(error_model="numpy")(func) if numba is not None else func


constraint_terms = jit(gen.constraint_terms)
mass_and_bias = jit(gen.mass_and_bias)
com_acceleration = jit(gen.com_acceleration)


@jit_nrt
def workspace():
    """Scratch arrays (indices WS_*)."""
    v = np.empty((10, 7))
    m = np.empty((5, 5, 5))
    return (v[0], m[0], m[1], m[2], m[3], v[1], v[2], v[3], v[4], v[5], v[6], v[7], v[8], v[9], m[4], np.empty(10))


@jit
def ldl_factor(a, ldl):
    """LDLᵀ factors of the symmetric (5, 5) matrix a into ldl (unit L below the diagonal, D on it); False unless
    every pivot is positive (M is symmetric positive definite)."""
    for j in range(5):
        d = a[j, j]
        for k in range(j):
            d -= ldl[j, k] * ldl[j, k] * ldl[k, k]
        if not d > 0.0:
            return False
        ldl[j, j] = d
        for i in range(j + 1, 5):
            v = a[i, j]
            for k in range(j):
                v -= ldl[i, k] * ldl[j, k] * ldl[k, k]
            ldl[i, j] = v / d
    return True


@jit
def ldl_solve(ldl, b):
    """Solve in place with the factors of ldl_factor."""
    for i in range(5):
        for k in range(i):
            b[i] -= ldl[i, k] * b[k]
    for i in range(5):
        b[i] /= ldl[i, i]
    for i in range(4, -1, -1):
        for k in range(i + 1, 5):
            b[i] -= ldl[k, i] * b[k]


@jit
def gamma_solve(gam, b, out):
    """Solve Γ v = b into out; False if Γ is singular. Γ's structure makes it a substitution and one 2×2
    system: rows 0 (q1 + q2 + q3) and 2 (q2) are constant and row 4 (x3) does not depend on the swing leg."""
    piv4 = gam[4, 0] - gam[4, 2]
    det2 = gam[1, 3] * gam[3, 4] - gam[1, 4] * gam[3, 3]
    if piv4 == 0.0 or det2 == 0.0:
        return False
    v1 = b[2]
    v0 = (b[4] - gam[4, 2] * b[0] - (gam[4, 1] - gam[4, 2]) * v1) / piv4
    v2 = b[0] - v0 - v1
    r1 = b[1] - gam[1, 0] * v0 - gam[1, 1] * v1 - gam[1, 2] * v2
    r3 = b[3] - gam[3, 0] * v0 - gam[3, 1] * v1 - gam[3, 2] * v2
    out[0], out[1], out[2] = v0, v1, v2
    out[3] = (r1 * gam[3, 4] - gam[1, 4] * r3) / det2
    out[4] = (gam[1, 3] * r3 - gam[3, 3] * r1) / det2
    return True


@jit
def start_errors(x0, p, w, ws):
    """Store em, ėm and el = ẋ3 − Vp at the step start in w (control.StepStart.at_step_start)."""
    e, gam = ws[WS_E], ws[WS_GAM]
    constraint_terms(x0, p, w[C1], w[C3], w[SIGMA], e, gam, ws[WS_GAMD], ws[WS_SC])
    for i in range(5):
        rate = 0.0
        for j in range(5):
            rate += gam[i, j] * x0[5 + j]
        if i < 4:
            w[E0 + i] = e[i]
            w[DE0 + i] = rate
        else:
            w[EL0] = rate - w[SPEED]


@jit
def reference_velocity(t, x, p, w, ws):
    """Fill e, Γ, Γ̇, q̇r and [γ̈m − Λ dẽm/dt ; γ̇l] (q̈r's right-hand side before − Γ̇ q̇r) in ws at time t
    (s) since the step start; False if Γ is singular."""
    e, gam, gamd, rb, rc, dqr = ws[WS_E], ws[WS_GAM], ws[WS_GAMD], ws[WS_RB], ws[WS_RC], ws[WS_DQR]
    constraint_terms(x, p, w[C1], w[C3], w[SIGMA], e, gam, gamd, ws[WS_SC])
    a_prev, decay = np.nan, 0.0
    for i in range(4):  # modified errors γm and their rates (control.error_trajectory)
        a, e0, de0, lam = w[ALPHA + i], w[E0 + i], w[DE0 + i], w[LAM + i]
        if a != a_prev:  # the rates are usually equal: one exponential
            a_prev, decay = a, math.exp(-a * t)
        g = decay * ((1.0 + a * t) * e0 + t * de0)
        dg = decay * (de0 * (1.0 - a * t) - a * a * t * e0)
        ddg = decay * (a * a * t * de0 - 2.0 * a * de0 + a * a * a * t * e0 - a * a * e0)
        dem = 0.0
        for j in range(5):
            dem += gam[i, j] * x[5 + j]
        rb[i] = dg - lam * (e[i] - g)
        rc[i] = ddg - lam * (dem - dg)
    a5 = w[ALPHA + 4]
    gl = w[EL0] * (decay if a5 == a_prev else math.exp(-a5 * t))
    rb[4] = w[SPEED] + gl
    rc[4] = -a5 * gl
    return gamma_solve(gam, rb, dqr)


@jit
def control_law(t, x, p, w, ws):
    """Fill e, q̇r, q̈r, s = q̇ − q̇r and a = q̈r − K sat(s/Φ) in ws at time t (s) since the step start;
    False if Γ is singular."""
    if not reference_velocity(t, x, p, w, ws):
        return False
    gam, gamd, rc, dqr = ws[WS_GAM], ws[WS_GAMD], ws[WS_RC], ws[WS_DQR]
    ddqr, acc, s = ws[WS_DDQR], ws[WS_ACC], ws[WS_S]
    for i in range(5):
        for j in range(5):
            rc[i] -= gamd[i, j] * dqr[j]
    gamma_solve(gam, rc, ddqr)
    for i in range(5):
        s[i] = x[5 + i] - dqr[i]
        acc[i] = ddqr[i] - w[K] * min(max(s[i] / w[PHI], -1.0), 1.0)
    return True


@jit
def limit(torque, lim, out):
    """actuation.apply_limits: scale by the strength kept, then cap the magnitude, by the sign of each torque."""
    for i in range(5):
        t = torque[i]
        if t > 0.0:
            out[i] = min(t * lim[0, i], lim[2, i])
        else:
            out[i] = max(t * lim[1, i], -lim[3, i])


@jit
def accelerations(t, x, p, w, lim, ws, cmd, app, out, at, with_torque):
    """q̈ (rad/s^2) into out[at:at + 5] under the applied torque; commanded and applied torques (N m) into
    cmd and app unless the shortcut q̈ = a applies and not with_torque. False if Γ or M is singular."""
    if not control_law(t, x, p, w, ws):
        return False
    acc, s = ws[WS_ACC], ws[WS_S]
    if w[UNLIMITED] == 1.0 and w[SLOTINE_LI] == 0.0 and not with_torque:
        for i in range(5):
            out[at + i] = acc[i]
        return True
    M, h, cs, ldl, b = ws[WS_M], ws[WS_H], ws[WS_CS], ws[WS_LDL], ws[WS_VEC]
    mass_and_bias(x, ws[WS_SC], p, s, M, h, cs)  # the sines and cosines of control_law's constraint_terms
    for i in range(5):  # T = M a + C q̇ + G, less C s + kd diag(M) s for Slotine–Li (C q̇r = C q̇ − C s)
        total = h[i]
        for j in range(5):
            total += M[i, j] * acc[j]
        if w[SLOTINE_LI] == 1.0:
            total -= cs[i] + w[KD] * M[i, i] * s[i]
        cmd[i] = total
    if w[UNLIMITED] == 1.0:
        on_surface = True
        for i in range(5):
            app[i] = cmd[i]
            on_surface = on_surface and s[i] == 0.0
        if on_surface:  # applied = M a + C q̇ + G exactly: q̈ = a (the sliding-surface samples)
            for i in range(5):
                out[at + i] = acc[i]
            return True
    else:
        limit(cmd, lim, app)
    for i in range(5):
        b[i] = app[i] - h[i]
    if not ldl_factor(M, ldl):
        return False
    ldl_solve(ldl, b)
    for i in range(5):
        out[at + i] = b[i]
    return True


@jit
def torque_margin(cmd, lim):
    """How far (N m) the commanded torques cmd (5,) are from a muscle limit that would change them. A torque
    passes unchanged inside (lo, hi): hi is 0 where less than full strength is kept for positive torques, else
    their cap (∞ without one), lo likewise for negative torques. The margin is the smallest distance to those
    bounds over the five torques: continuous in the torques, ≤ 0 once a limit binds."""
    margin = np.inf
    for i in range(5):
        hi = 0.0 if lim[0, i] < 1.0 else lim[2, i]
        lo = 0.0 if lim[1, i] < 1.0 else -lim[3, i]
        margin = min(margin, hi - cmd[i], cmd[i] - lo)
    return margin


@jit
def limit_margin(t, x, p, w, lim, ws, cmd, app, ddq):
    """torque_margin of the commanded torques at (t, x) (−1 if Γ or M is singular); cmd, app, ddq (5,): scratch."""
    if not accelerations(t, x, p, w, lim, ws, cmd, app, ddq, 0, True):
        return -1.0
    return torque_margin(cmd, lim)


@jit
def rhs(t, x, p, w, lim, ws, cmd, app, dx):
    """dx = (q̇, q̈) at state x (10,); False if a matrix is singular."""
    for i in range(5):
        dx[i] = x[5 + i]
    return accelerations(t, x, p, w, lim, ws, cmd, app, dx, 5, False)


@jit
def surface_state(t, y, p, w, ws, x):
    """x = (q, q̇r(q, t)) with q = y[:5]: the state on the sliding surface s = 0; False if Γ is singular.

    Without muscle limits both laws give ṡ = −K sat(s/Φ) − M⁻¹ (C + K_D) s (K_D = 0 for computed torque), and
    s = 0 at every step start (the modified errors start at zero with zero rate), so the walk stays on the
    surface: q̇ = q̇r(q, t) is then the whole motion, a non-stiff ODE in q alone."""
    for i in range(5):
        x[i] = y[i]
        x[5 + i] = 0.0  # q̇ does not enter q̇r
    if not reference_velocity(t, x, p, w, ws):
        return False
    for i in range(5):
        x[5 + i] = ws[WS_DQR][i]
    return True


@jit
def singular_bound(gam, ws):
    """A lower bound 1/‖Γ⁻¹‖_F ≤ σ_min(Γ) ≤ √5/‖Γ⁻¹‖_F (0 if Γ is exactly singular)."""
    unit, col = ws[WS_RB], ws[WS_VEC]
    fro = 0.0
    for j in range(5):
        for i in range(5):
            unit[i] = 1.0 if i == j else 0.0
        if not gamma_solve(gam, unit, col):
            return 0.0
        for i in range(5):
            fro += col[i] * col[i]
    return 1.0 / math.sqrt(fro)


@jit
def event_values(x, p, w, ev, ws, g):
    """The reference's event functions at x, in its order: touchdown (swing-tip height), hip height margin,
    torso-tilt margin, Γ's smallest-singular-value margin, joint-rate margin.

    For the singular-value margin the cheaper lower bound stands in where it exceeds the threshold by 1 %
    (then σ_min does too: the sign, which is all that decides the event, is the same); near it,
    :func:`exact_singular_margin` must follow."""
    constraint_terms(x, p, w[C1], w[C3], w[SIGMA], ws[WS_E], ws[WS_GAM], ws[WS_GAMD], ws[WS_SC])
    events_of_terms(x, ev, ws, g)


@jit
def events_of_terms(x, ev, ws, g):
    """event_values from the constraint terms (e, Γ) that ws holds for the configuration of x."""
    e, gam = ws[WS_E], ws[WS_GAM]
    g[0] = e[5]
    g[1] = e[6] - ev[HIP_MIN]
    g[2] = ev[TORSO_LIMIT] - abs(x[0] + x[1] + x[2])
    g[3] = singular_bound(gam, ws) - ev[SIGMA_MIN]
    rate = 0.0
    for i in range(5, 10):
        rate = max(rate, abs(x[i]))
    g[4] = ev[MAX_RATE] - rate


@jit
def exact_singular_margin(ws, ev, g):
    """Replace a singular-value margin g[3] near zero by σ_min(Γ) − threshold (Γ as left by event_values)."""
    if g[3] <= 0.01 * ev[SIGMA_MIN]:
        g[3] = smallest_singular_value(ws[WS_GAM], ws[WS_MAT]) - ev[SIGMA_MIN]


@jit
def smallest_singular_value(a, work):
    """σ_min of the (5, 5) matrix a by one-sided Jacobi rotations (Hestenes), in work; allocation-free."""
    for i in range(5):
        for j in range(5):
            work[i, j] = a[i, j]
    for _ in range(60):
        rotated = False
        for i in range(4):
            for j in range(i + 1, 5):
                alpha = beta = gamma = 0.0
                for k in range(5):
                    alpha += work[k, i] * work[k, i]
                    beta += work[k, j] * work[k, j]
                    gamma += work[k, i] * work[k, j]
                if gamma == 0.0 or abs(gamma) <= 1e-16 * math.sqrt(alpha * beta):
                    continue
                rotated = True
                zeta = (beta - alpha) / (2.0 * gamma)
                t = (1.0 if zeta >= 0.0 else -1.0) / (abs(zeta) + math.sqrt(1.0 + zeta * zeta))
                c = 1.0 / math.sqrt(1.0 + t * t)
                s = c * t
                for k in range(5):
                    wi, wj = work[k, i], work[k, j]
                    work[k, i], work[k, j] = c * wi - s * wj, s * wi + c * wj
        if not rotated:
            break
    smallest = np.inf
    for j in range(5):
        norm = 0.0
        for k in range(5):
            norm += work[k, j] * work[k, j]
        smallest = min(smallest, math.sqrt(norm))
    return smallest
