"""Equations of motion M(q) q̈ + C(q, q̇) q̇ + G(q) = T (paper eq. 1), from the generated module.

T are the joint torques, which are the generalized forces conjugate to the relative coordinates q
(docs/design.md §1): T1 stance ankle (+ plantarflexion), T2 stance knee (+ flexion), T3 stance hip (+ extension),
T4 swing hip (+ flexion), T5 swing knee (+ flexion).
"""

from __future__ import annotations

import numpy as np

from pathogait.physics import _generated_dynamics as gen
from pathogait.physics.model import BipedParameters, potential_energy


def mass_matrix(q: np.ndarray, params: BipedParameters) -> np.ndarray:
    """M(q), (5, 5) kg m^2, symmetric positive definite."""
    return gen.mass_matrix(q, params.vector)


def coriolis_matrix(q: np.ndarray, dq: np.ndarray, params: BipedParameters) -> np.ndarray:
    """C(q, q̇), (5, 5) kg m^2/s, from Christoffel symbols (Ṁ − 2C is skew-symmetric)."""
    return gen.coriolis_matrix(q, dq, params.vector)


def gravity_vector(q: np.ndarray, params: BipedParameters) -> np.ndarray:
    """G(q) = ∂V/∂q, (5,) N m."""
    return gen.gravity_vector(q, params.vector)


def bias_forces(q: np.ndarray, dq: np.ndarray, params: BipedParameters) -> np.ndarray:
    """C(q, q̇) q̇ + G(q), (5,) N m."""
    p = params.vector
    return gen.coriolis_matrix(q, dq, p) @ dq + gen.gravity_vector(q, p)


def forward_dynamics(q: np.ndarray, dq: np.ndarray, torque: np.ndarray, params: BipedParameters) -> np.ndarray:
    """q̈ = M⁻¹ (T − C q̇ − G), rad/s^2."""
    return np.linalg.solve(mass_matrix(q, params), torque - bias_forces(q, dq, params))


def total_energy(q: np.ndarray, dq: np.ndarray, params: BipedParameters) -> float:
    """Kinetic ½ q̇ᵀ M q̇ plus potential energy (J)."""
    return 0.5 * float(dq @ mass_matrix(q, params) @ dq) + potential_energy(q, params)
