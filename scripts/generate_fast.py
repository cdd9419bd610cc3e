#!/usr/bin/env python3
"""Generate straight-line scalar code for the compiled engine's right-hand side
(backend/pathogait/engine/compiled/_generated.py).

    python scripts/generate_fast.py            # writes the module
    python scripts/generate_fast.py --check    # exit 1 if the committed module is out of date

Everything is written in the sines S_i, cosines C_i and rates W_i = θ̇_i of the absolute link angles θ = B q
(docs/design.md §1): constraint_terms and com_acceleration call sin/cos ten times each, and constraint_terms stores
them in ``sc`` for mass_and_bias at the same state (one right-hand-side evaluation needs both). A point
P = Σ c_i u(θ_i) has ∂/∂θ_i acting as ``D_i f = C_i ∂f/∂S_i − S_i ∂f/∂C_i`` and d/dt as ``Σ_i W_i D_i``. With
``a_ij = Σ_k m_k c_ki c_kj`` the equations of motion in absolute angles are
``M_θ[i, j] = a_ij cos(θ_i − θ_j) + δ_ij J_i``, velocity terms ``Σ_j a_ij sin(θ_i − θ_j) W_j²`` and gravity
``−g Σ_k m_k c_ki S_i``; in q: ``M = Bᵀ M_θ B``, ``C q̇ + G = Bᵀ (h_θ + G_θ)``. The constraint Jacobians
are those of gaits.constraint_kinematics (paper eqs. 2–9, 11, 16). Common-subexpression elimination keeps
the code short; tests/test_compiled_kernel.py checks it against the readable modules.
"""

from __future__ import annotations

import sys
from pathlib import Path

import sympy as sp
from codegen_cli import run
from sympy.printing.pycode import PythonCodePrinter

OUT = Path(__file__).resolve().parents[1] / "backend" / "pathogait" / "engine" / "compiled" / "_generated.py"

S = sp.symbols("S1:6")
C = sp.symbols("C1:6")
W = sp.symbols("W1:6")
V = sp.symbols("v1:6")
DDQ = sp.symbols("ddq1:6")
m_s, l_s, J_s, d_s, m_t, l_t, J_t, d_t, m_b, J_b, d_b, g = PARAMS = sp.symbols(
    "m_s l_s J_s d_s m_t l_t J_t d_t m_b J_b d_b g")
c1, c3, sigma = sp.symbols("c1 c3 sigma")
B = sp.Matrix([[1, 0, 0, 0, 0], [1, 1, 0, 0, 0], [1, 1, 1, 0, 0], [1, 1, 1, 1, 0], [1, 1, 1, 1, -1]])
MASSES = (m_s, m_t, m_b, m_t, m_s)
INERTIAS = (J_s, J_t, J_b, J_t, J_s)
# coefficient vectors c (P = Σ c_i u(θ_i)), as in model.BipedParameters.points
COM = ((d_s, 0, 0, 0, 0), (l_s, d_t, 0, 0, 0), (l_s, l_t, d_b, 0, 0), (l_s, l_t, 0, -(l_t - d_t), 0),
       (l_s, l_t, 0, -l_t, -(l_s - d_s)))
TIP = (l_s, l_t, 0, -l_t, -l_s)
HIP = (l_s, l_t, 0, 0, 0)
TORSO = COM[2]

UNPACK = [
    "    q1, q2, q3, q4, q5, dq1, dq2, dq3, dq4, dq5 = x[0], x[1], x[2], x[3], x[4], x[5], x[6], x[7], x[8], x[9]",
    "    m_s, l_s, J_s, d_s, m_t, l_t, J_t, d_t, m_b, J_b, d_b, g = "
    "p[0], p[1], p[2], p[3], p[4], p[5], p[6], p[7], p[8], p[9], p[10], p[11]",
]
PRELUDE = UNPACK + [
    "    th1 = q1", "    th2 = th1 + q2", "    th3 = th2 + q3", "    th4 = th3 + q4", "    th5 = th4 - q5",
    *[f"    S{i} = math.sin(th{i})" for i in range(1, 6)],
    *[f"    C{i} = math.cos(th{i})" for i in range(1, 6)],
]
TRIG = ", ".join([f"S{i}" for i in range(1, 6)] + [f"C{i}" for i in range(1, 6)])
STORE_TRIG = [f"    sc[0], sc[1], sc[2], sc[3], sc[4], sc[5], sc[6], sc[7], sc[8], sc[9] = {TRIG}"]
LOAD_TRIG = UNPACK + [f"    {TRIG} = sc[0], sc[1], sc[2], sc[3], sc[4], sc[5], sc[6], sc[7], sc[8], sc[9]"]
RATES = ["    W1 = dq1", "    W2 = W1 + dq2", "    W3 = W2 + dq3", "    W4 = W3 + dq4", "    W5 = W4 - dq5"]


def position(c):
    return (sum(-ci * s for ci, s in zip(c, S)), sum(ci * co for ci, co in zip(c, C)))


def d_theta(f, i):
    return C[i] * sp.diff(f, S[i]) - S[i] * sp.diff(f, C[i])


def d_time(f):
    return sum(W[i] * d_theta(f, i) for i in range(5))


def jacobian_q(f):
    """Row ∂f/∂q (5 entries) of a function of the S_i, C_i."""
    return list(sp.Matrix([[d_theta(f, i) for i in range(5)]]) * B)


def constraint_terms():
    """e (7,): errors, x3, swing-tip and hip heights; Γ rows 1, 3, 4 and Γ̇ rows 1, 3, 4 (rows 0, 2 constant)."""
    xt, yt = position(TIP)
    x3 = position(TORSO)[0]
    jxt, jyt, j3 = jacobian_q(xt), jacobian_q(yt), jacobian_q(x3)
    rows = {1: [a - 2 * c1 * xt * b for a, b in zip(jyt, jxt)], 3: [a - 2 * b for a, b in zip(jxt, j3)], 4: j3}
    e = {1: yt - c1 * xt**2 - c3, 3: xt - 2 * x3, 4: x3, 5: yt, 6: position(HIP)[1]}
    outs = [(f"e[{i}]", v) for i, v in e.items()]
    outs += [(f"gam[{r}, {j}]", v) for r, row in rows.items() for j, v in enumerate(row)]
    outs += [(f"gamd[{r}, {j}]", d_time(v)) for r, row in rows.items() for j, v in enumerate(row)]
    return outs


def mass_and_bias():
    """M (upper triangle, mirrored), h = C q̇ + G and C v.

    In absolute angles the Christoffel matrix is C_θ[i, j] = a_ij sin(θ_i − θ_j) θ̇_j, and C = Bᵀ C_θ B."""
    a = [[sum(m * c[i] * c[j] for m, c in zip(MASSES, COM)) for j in range(5)] for i in range(5)]
    m_theta = sp.Matrix(5, 5, lambda i, j: a[i][j] * (C[i] * C[j] + S[i] * S[j]) + (INERTIAS[i] if i == j else 0))
    c_theta = sp.Matrix(5, 5, lambda i, j: a[i][j] * (S[i] * C[j] - C[i] * S[j]) * W[j] if i != j else 0)
    g_theta = sp.Matrix([-g * sum(m * c[i] for m, c in zip(MASSES, COM)) * S[i] for i in range(5)])
    M = B.T * m_theta * B
    h = B.T * (c_theta * sp.Matrix(W) + g_theta)
    cv = B.T * (c_theta * (B * sp.Matrix(V)))
    outs = [(f"M[{i}, {j}]", M[i, j]) for i in range(5) for j in range(i, 5)]
    return outs + [(f"h[{i}]", h[i]) for i in range(5)] + [(f"cv[{i}]", cv[i]) for i in range(5)]


def com_acceleration():
    """Whole-body centre-of-mass acceleration (ax, ay) for a given q̈."""
    total = sum(MASSES)
    c = [sum(m * ck[i] for m, ck in zip(MASSES, COM)) / total for i in range(5)]
    dd_theta = B * sp.Matrix(DDQ)
    ax = sum(c[i] * (-C[i] * dd_theta[i] + S[i] * W[i] ** 2) for i in range(5))
    ay = sum(c[i] * (-S[i] * dd_theta[i] - C[i] * W[i] ** 2) for i in range(5))
    return [("ax", ax), ("ay", ay)]


def _function(name, args, doc, prelude, outs, tail):
    replacements, reduced = sp.cse([v for _, v in outs], symbols=sp.numbered_symbols("t"), optimizations="basic")
    printer = PythonCodePrinter({"fully_qualified_modules": True})
    lines = [f"def {name}({args}):", f'    """{doc}"""', *prelude]
    lines += [f"    {sym} = {printer.doprint(val)}" for sym, val in replacements]
    lines += [f"    {target} = {printer.doprint(val)}" for (target, _), val in zip(outs, reduced)]
    return "\n".join(lines + tail) + "\n"


def generate() -> str:
    rates = PRELUDE + RATES
    const_rows = ["    e[0] = q1 + q2 + q3", "    e[2] = q2 - sigma"]
    const_rows += [f"    gam[0, {j}] = {1.0 if j < 3 else 0.0}" for j in range(5)]
    const_rows += [f"    gam[2, {j}] = {1.0 if j == 1 else 0.0}" for j in range(5)]
    const_rows += [f"    gamd[{r}, {j}] = 0.0" for r in (0, 2) for j in range(5)]
    mirror = [f"    M[{j}, {i}] = M[{i}, {j}]" for i in range(5) for j in range(i + 1, 5)]
    body = "\n\n".join([
        _function("constraint_terms", "x, p, c1, c3, sigma, e, gam, gamd, sc",
                  "Fill e (7,) = [φ − targets, x3, y_tip, y_hip], Γ and Γ̇ (5, 5) at state x (10,), and the\n"
                  "    link sines and cosines sc (10,) = [S1..S5, C1..C5], in place.",
                  rates + const_rows + STORE_TRIG, constraint_terms(), []),
        _function("mass_and_bias", "x, sc, p, v, M, h, cv",
                  "Fill M(q) (5, 5) kg m^2, h = C(q, q̇) q̇ + G (5,) N m and cv = C(q, q̇) v (5,) N m, in place;\n"
                  "    sc: the link sines and cosines at x, as constraint_terms leaves them.",
                  LOAD_TRIG + RATES + ["    v1, v2, v3, v4, v5 = v[0], v[1], v[2], v[3], v[4]"], mass_and_bias(),
                  mirror),
        _function("com_acceleration", "x, ddq, p", "Whole-body centre-of-mass acceleration (m/s^2) for q̈ = ddq.",
                  rates + ["    ddq1, ddq2, ddq3, ddq4, ddq5 = ddq[0], ddq[1], ddq[2], ddq[3], ddq[4]"],
                  com_acceleration(), ["    return ax, ay"]),
    ])
    header = (
        '"""Scalar right-hand-side terms of the compiled engine, generated by scripts/generate_fast.py. Do not edit.\n\n'
        "x is the state (q, q̇) (10,); p is BipedParameters.vector (see _generated_dynamics); c1 (1/m), c3 (m)\n"
        "and sigma (rad) are the step's constraint targets (gaits.ConstraintTargets). Plain Python on floats and\n"
        'arrays: pathogait.engine.compiled.kernel compiles it with numba.\n"""\n\n'
        "import math\n\n\n"
    )
    return header + body


def main() -> int:
    return run(generate, OUT, __doc__, "scripts/generate_fast.py")


if __name__ == "__main__":
    sys.exit(main())
