"""Variable-order backward differentiation (orders 1–5) for the compiled engine's full-state stretches.

The numerical differentiation formulas of Shampine & Reichelt (1997, "The MATLAB ODE Suite", §2; scipy's
``BDF``): the solution is held as backward differences D (rows 0..order+2) on an equal spacing h, the
prediction is Σ D_j, the corrector a modified Newton iteration on (I − c J) d = c f − ψ − d with
c = h / α_k, the local error error_const_k · d, and a step-size change re-spaces D with the matrices R(h'/h) U.
The stiff linear term of the Slotine–Li law (−kd diag(M) s, eigenvalues near −3000 1/s) is what makes this
cheaper than the explicit Dormand–Prince pairs there: about 1.8 right-hand-side evaluations per step instead
of 6, at a similar step (the full state is accuracy-, not stability-limited at rtol 1e-9).

The Newton matrix I − c J has the structure of a second-order system, J = [[0, I], [A, B]] (q̇ is the
second half of the state): eliminating the first half leaves the 5 × 5 matrix I − c B − c² A (its Schur
complement), so each factorisation and each solve is of size 5, not 10.

The step loop with events lives in :mod:`pathogait.engine.compiled.bdf_steps`; here are its pieces, allocation-free.
"""

from __future__ import annotations

import math

import numpy as np

from pathogait.engine.compiled.kernel import jit, rhs

MAX_ORDER = 5
NEWTON_MAXITER = 4
# The corrector's convergence tolerance in units of the error tolerance (rms_scaled): its remaining error then
# stays within 3 % of what the error test allows. scipy's BDF takes 0.03 only for rtol ≥ 1e-3 and √rtol below
# (3e-5 at the full state's 1e-9, where it fails the corrector, and with it the Jacobian, more often); CVODE
# takes 0.1.
NEWTON_TOL = 0.03
MIN_FACTOR, MAX_FACTOR = 0.2, 10.0
# NDF coefficients κ (Shampine & Reichelt 1997, Table 1; 0 at order 5), γ_k = Σ_{j≤k} 1/j
KAPPA = np.array([0.0, -0.1850, -1 / 9, -0.0823, -0.0415, 0.0])
GAMMA = np.concatenate([[0.0], np.cumsum(1.0 / np.arange(1, MAX_ORDER + 1))])
ALPHA = (1.0 - KAPPA) * GAMMA
ERROR_CONST = KAPPA * GAMMA + 1.0 / np.arange(1, MAX_ORDER + 2)


def _interpolant_powers() -> np.ndarray:
    """PC[k, c]: coefficient of σ^c in Π_{m<k} (σ + m − 1)/(m + 1), the k-th backward-difference term of the
    interpolant over the last step, σ = (t − t_old)/h ∈ [0, 1] (σ = 1 at the new point)."""
    pc = np.zeros((MAX_ORDER + 1, MAX_ORDER + 1))
    pc[0, 0] = 1.0
    for k in range(1, MAX_ORDER + 1):
        m = k - 1
        pc[k, 1:] = pc[k - 1, :-1] / (m + 1)
        pc[k] += pc[k - 1] * (m - 1) / (m + 1)
    return pc


PC = _interpolant_powers()


@jit
def rms_scaled(v, y, rtol, atol):
    """√(mean (v_i / (atol + rtol |y_i|))²) over the 10 components."""
    total = 0.0
    for i in range(10):
        total += (v[i] / (atol + rtol * abs(y[i]))) ** 2
    return math.sqrt(total / 10)


@jit
def _r_matrix(order, factor, out):
    """R(factor) (order+1)² into out: R[0, j] = 1, R[i, 0] = 0, R[i, j] = Π_{k=1..i} (k − 1 − factor j)/k."""
    for j in range(order + 1):
        out[0, j] = 1.0
    for i in range(1, order + 1):
        out[i, 0] = 0.0
        for j in range(1, order + 1):
            out[i, j] = out[i - 1, j] * (i - 1 - factor * j) / i


def _u_matrices() -> np.ndarray:
    """U[order] = R(1) of each order (MAX_ORDER + 1, 6, 6): the constant half of a re-spacing (by _r_matrix's
    Python function: nothing is compiled at import)."""
    u = np.zeros((MAX_ORDER + 1, MAX_ORDER + 1, MAX_ORDER + 1))
    for order in range(MAX_ORDER + 1):
        getattr(_r_matrix, "py_func", _r_matrix)(order, 1.0, u[order])
    return u


U = _u_matrices()


@jit
def change_spacing(d, order, factor, mats, tmp):
    """Re-space the differences d[:order+1] from h to factor · h: D ← (R U)ᵀ D, R = R(factor), U = R(1) (the
    product formed first: (order+1)³ products instead of a second pass over D); mats (2, 6, 6), tmp (6, 10):
    scratch."""
    r, ru, u, rows = mats[0], mats[1], U[order], order + 1
    _r_matrix(order, factor, r)
    for i in range(rows):
        for j in range(rows):
            acc = 0.0
            for k in range(rows):
                acc += r[i, k] * u[k, j]
            ru[i, j] = acc
    for j in range(rows):
        for c in range(10):
            acc = 0.0
            for i in range(rows):
                acc += ru[i, j] * d[i, c]
            tmp[j, c] = acc
    for j in range(rows):
        for c in range(10):
            d[j, c] = tmp[j, c]


@jit
def lu_factor(a, piv):
    """In-place LU of the square matrix a with partial pivoting (row swaps in piv); False if singular."""
    n = a.shape[0]
    for k in range(n):
        p, best = k, abs(a[k, k])
        for i in range(k + 1, n):
            if abs(a[i, k]) > best:
                p, best = i, abs(a[i, k])
        if best == 0.0:
            return False
        piv[k] = p
        if p != k:
            for j in range(n):
                a[k, j], a[p, j] = a[p, j], a[k, j]
        inv = 1.0 / a[k, k]
        for i in range(k + 1, n):
            a[i, k] *= inv
            f = a[i, k]
            if f != 0.0:
                for j in range(k + 1, n):
                    a[i, j] -= f * a[k, j]
    return True


@jit
def lu_solve(a, piv, b):
    """Solve in place with the factors of lu_factor (b[:n] for a of n × n)."""
    n = a.shape[0]
    for k in range(n):
        p = int(piv[k])
        if p != k:
            b[k], b[p] = b[p], b[k]
    for i in range(n):
        for k in range(i):
            b[i] -= a[i, k] * b[k]
    for i in range(n - 1, -1, -1):
        for k in range(i + 1, n):
            b[i] -= a[i, k] * b[k]
        b[i] /= a[i, i]


@jit
def jacobian(t, y, f0, p, w, lim, ws, cmd, app, jac, yp, fp):
    """∂f/∂x (10, 10) into jac by forward differences around (t, y) with f0 = f(t, y); rows 0–4 are exact
    (q̇ = the last five states). False if the right-hand side fails. Ten evaluations."""
    for i in range(10):
        yp[i] = y[i]
    for j in range(10):
        delta = 1.5e-8 * max(1.0, abs(y[j]))
        yp[j] = y[j] + delta
        if not rhs(t, yp, p, w, lim, ws, cmd, app, fp):
            return False
        for i in range(5, 10):
            jac[i, j] = (fp[i] - f0[i]) / delta
        yp[j] = y[j]
    for i in range(5):
        for j in range(10):
            jac[i, j] = 1.0 if j == 5 + i else 0.0
    return True


@jit
def newton_matrix(jac, c, a, piv):
    """LU of the Schur complement I − c B − c² A (5, 5) of I − c J, J = [[0, I], [A, B]], into (a, piv);
    False if singular (then I − c J is too)."""
    for i in range(5):
        for j in range(5):
            a[i, j] = (1.0 if i == j else 0.0) - c * jac[5 + i, 5 + j] - c * c * jac[5 + i, j]
    return lu_factor(a, piv)


@jit
def newton_solve(jac, c, a, piv, b, r):
    """Solve (I − c J) x = b in place with the factors of newton_matrix: the second half from
    (I − c B − c² A) x₂ = b₂ + c A b₁, then x₁ = b₁ + c x₂; r (5,): scratch."""
    for i in range(5):
        acc = b[5 + i]
        for j in range(5):
            acc += c * jac[5 + i, j] * b[j]
        r[i] = acc
    lu_solve(a, piv, r)
    for i in range(5):
        b[5 + i] = r[i]
        b[i] += c * r[i]


@jit
def corrector(t_new, y_pred, c, psi, jac, a, piv, rtol, atol, tol, p, w, lim, ws, cmd, app, y, d, dy, f, r, rate,
              stats):
    """Modified Newton iteration for y = y_pred + d, d − c f(t_new, y) + ψ = 0 (jac, a, piv: newton_matrix's;
    r (5,): scratch). rate (1,): the contraction rate measured with the same matrix on an earlier step (< 0:
    none yet), with which the first iterate can pass the convergence test (as in CVODE); updated with the rate
    measured here. Returns the iterations used, or −(iterations) when it did not converge (rate ≥ 1 or too
    slow to reach tol, or a failed evaluation)."""
    for i in range(10):
        y[i], d[i] = y_pred[i], 0.0
    dy_norm_old = -1.0
    for k in range(NEWTON_MAXITER):
        stats[0] += 1
        if not rhs(t_new, y, p, w, lim, ws, cmd, app, f):
            return -(k + 1)
        for i in range(10):
            dy[i] = c * f[i] - psi[i] - d[i]
        newton_solve(jac, c, a, piv, dy, r)
        dy_norm = rms_scaled(dy, y_pred, rtol, atol)
        if dy_norm_old > 0.0:
            rate[0] = dy_norm / dy_norm_old
            if rate[0] >= 1.0 or rate[0] ** (NEWTON_MAXITER - k) / (1.0 - rate[0]) * dy_norm > tol:
                return -(k + 1)
        for i in range(10):
            y[i] += dy[i]
            d[i] += dy[i]
        if dy_norm == 0.0 or (0.0 <= rate[0] < 1.0 and rate[0] / (1.0 - rate[0]) * dy_norm < tol):
            return k + 1
        dy_norm_old = dy_norm
    return -NEWTON_MAXITER


@jit
def store_segment(seg, n, t, h, d, order):
    """Segment n of the store (t_old, h, y_old, Q) from the differences d just updated at t + h: the
    interpolant Σ_k D_k Π_{m<k} (σ + m − 1)/(m + 1) in powers of σ = (t' − t)/h (y_old + h Σ_c Q_c σ^(c+1))."""
    seg[0][n], seg[1][n] = t, h
    inv_h = 1.0 / h
    for i in range(10):
        seg[2][n, i] = d[0, i] - d[1, i]  # PC[k, 0] is 1, −1, 0, … (σ = 0 is the point before)
        for c in range(1, MAX_ORDER + 1):
            acc = 0.0
            for k in range(c, order + 1):  # PC[k, c] = 0 for c > k
                acc += d[k, i] * PC[k, c]
            seg[3][n, i, c - 1] = acc * inv_h
