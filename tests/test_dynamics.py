"""Invariants of the generated equations of motion, cross-checked against link-by-link kinematics."""


import numpy as np
import pytest
from scipy.integrate import solve_ivp

from pathogait.physics import dynamics
from pathogait.physics.model import BipedParameters, Link, kinetic_energy_from_links, potential_energy

PARAMS = BipedParameters()
RNG = np.random.default_rng(20010212)
STATES = [(RNG.uniform(-1.2, 1.2, 5), RNG.uniform(-3, 3, 5)) for _ in range(20)]


def test_upright_inertia_about_foot():
    # Σ (J_k + m_k h_k²) for the upright biped: 2·0.8125 + 2·3.3125 + 49 = 57.25 kg m²
    assert dynamics.mass_matrix(np.zeros(5), PARAMS)[0, 0] == pytest.approx(57.25, abs=1e-12)


@pytest.mark.parametrize("q,dq", STATES)
def test_mass_matrix_symmetric_positive_definite(q, dq):
    M = dynamics.mass_matrix(q, PARAMS)
    np.testing.assert_allclose(M, M.T, atol=1e-12)
    assert np.linalg.eigvalsh(M).min() > 1e-3


@pytest.mark.parametrize("q,dq", STATES)
def test_kinetic_energy_matches_link_sum(q, dq):
    M = dynamics.mass_matrix(q, PARAMS)
    assert 0.5 * dq @ M @ dq == pytest.approx(kinetic_energy_from_links(q, dq, PARAMS), rel=1e-12)


@pytest.mark.parametrize("q,dq", STATES[:8])
def test_gravity_is_gradient_of_potential(q, dq):
    h = 1e-6
    grad = [(potential_energy(q + h * e, PARAMS) - potential_energy(q - h * e, PARAMS)) / (2 * h) for e in np.eye(5)]
    np.testing.assert_allclose(dynamics.gravity_vector(q, PARAMS), grad, atol=1e-6)


@pytest.mark.parametrize("q,dq", STATES[:8])
def test_mdot_minus_2c_is_skew_symmetric(q, dq):
    h = 1e-6
    mdot = (dynamics.mass_matrix(q + h * dq, PARAMS) - dynamics.mass_matrix(q - h * dq, PARAMS)) / (2 * h)
    N = mdot - 2 * dynamics.coriolis_matrix(q, dq, PARAMS)
    np.testing.assert_allclose(N, -N.T, atol=1e-6)


def test_overridden_parameters_change_inertia():
    heavy = BipedParameters(torso=Link(30.0, 1.0, 4.0, 0.5))
    # torso adds m h² = 10 · 1.5² more about the foot when upright
    assert dynamics.mass_matrix(np.zeros(5), heavy)[0, 0] == pytest.approx(57.25 + 22.5)


def test_energy_conserved_without_torque():
    q0 = np.array([0.1, 0.3, -0.2, 0.4, 0.5])
    dq0 = np.array([-0.5, 0.2, 0.1, 1.0, -0.3])

    def rhs(t, x):
        return np.concatenate([x[5:], dynamics.forward_dynamics(x[:5], x[5:], np.zeros(5), PARAMS)])

    sol = solve_ivp(rhs, (0, 1.0), np.concatenate([q0, dq0]), method="DOP853", rtol=1e-11, atol=1e-12,
                    dense_output=True)
    assert sol.success
    energies = [dynamics.total_energy(x[:5], x[5:], PARAMS) for x in sol.sol(np.linspace(0, 1.0, 50)).T]
    e0 = dynamics.total_energy(q0, dq0, PARAMS)
    # the motion exchanges hundreds of joules between kinetic and potential energy
    assert np.ptp([potential_energy(x[:5], PARAMS) for x in sol.y.T]) > 10
    assert max(abs(e - e0) for e in energies) < 1e-7 * 1000
