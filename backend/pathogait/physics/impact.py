"""Plastic, no-slip impact of the swing tip and the relabelling of legs (docs/design.md §1; Hurmuzlu 1993).

Extended coordinates qe = (q, x0, y0) add the stance-foot position. With the extended inertia matrix
``Me = [[M, A], [Aᵀ, m I]]``, ``A = Σ_k m_k J_kᵀ = m J_Gᵀ`` (J_k the Jacobian of link k's centre of mass, J_G
that of the whole body's: Jacobians are linear in the points' coefficient vectors) and the
tip Jacobian ``E = [J_tip, I]``, the impact solves (Westervelt et al. 2007, §3.4)

    [Me  −Eᵀ] [q̇e⁺]   [Me q̇e⁻]
    [E    0 ] [F  ] = [  0   ]

for the post-impact velocities and the impulse F (N s) on the tip; q̇e⁻ = (q̇⁻, 0, 0). Then the legs swap:
``q⁺ = R q⁻``, ``q̇⁺ = R q̇e⁺[:5]``, R an involution.
"""

from __future__ import annotations

from typing import NamedTuple

import numpy as np

from pathogait.physics.dynamics import mass_matrix
from pathogait.physics.model import BipedParameters, point_jacobian

#: Relabelling of coordinates when the legs swap roles (R = R⁻¹).
R = np.array(
    [
        [1, 1, 1, 1, -1],
        [0, 0, 0, 0, 1],
        [0, 0, 0, -1, 0],
        [0, 0, -1, 0, 0],
        [0, 1, 0, 0, 0],
    ],
    dtype=float,
)


class ImpactResult(NamedTuple):
    q: np.ndarray  # (5,) relabelled configuration for the next step
    dq: np.ndarray  # (5,) relabelled velocities for the next step (rad/s)
    impulse: np.ndarray  # (2,) ground impulse on the landing tip, (tangential, normal) N s
    trailing_foot_velocity: np.ndarray  # (2,) velocity of the old stance foot just after impact (m/s)
    dq_after_unlabelled: np.ndarray  # (5,) post-impact q̇ in the pre-impact labelling


def extended_mass_matrix(q: np.ndarray, params: BipedParameters) -> np.ndarray:
    """(7, 7) inertia matrix in (q, x0, y0)."""
    a = params.total_mass_kg * point_jacobian(params.com_total, q).T
    me = np.zeros((7, 7))
    me[:5, :5] = mass_matrix(q, params)
    me[:5, 5:] = a
    me[5:, :5] = a.T
    me[5:, 5:] = params.total_mass_kg * np.eye(2)
    return me


def impact(q: np.ndarray, dq: np.ndarray, params: BipedParameters) -> ImpactResult:
    """Impact map at swing-tip touchdown: impulse, post-impact velocities and relabelled state."""
    me = extended_mass_matrix(q, params)
    e = np.hstack([point_jacobian(params.points["swing_tip"], q), np.eye(2)])
    lhs = np.zeros((9, 9))
    lhs[:7, :7] = me
    lhs[:7, 7:] = -e.T
    lhs[7:, :7] = e
    rhs = np.concatenate([me @ np.concatenate([dq, np.zeros(2)]), np.zeros(2)])
    sol = np.linalg.solve(lhs, rhs)
    dqe_plus, impulse = sol[:7], sol[7:]
    return ImpactResult(R @ q, R @ dqe_plus[:5], impulse, dqe_plus[5:], dqe_plus[:5])
