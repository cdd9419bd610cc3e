"""Impact map: momentum about the impact point, impulse direction, lift-off, energy loss, relabelling."""

import numpy as np
import pytest

from pathogait.control.constraints import GaitParameters, constrained_velocity, initial_configuration
from pathogait.physics.impact import R, extended_mass_matrix, impact
from pathogait.physics.model import (
    B,
    BipedParameters,
    kinetic_energy_from_links,
    point_jacobian,
    point_position,
    positions,
)

PARAMS = BipedParameters()


def _pre_impact_state():
    """A touchdown configuration: the mirror image of the step-start posture, tip SL ahead, moving down."""
    gait = GaitParameters()
    q_start = initial_configuration(gait, gait.knee_bias_rad, PARAMS)
    q = R @ q_start  # the same posture with the legs swapped: the swing tip is now SL ahead
    dq = constrained_velocity(q, gait, gait.knee_bias_rad, PARAMS)
    dq = dq + np.array([0.0, 0.0, 0.0, -0.5, 1.0])  # the tip comes down at touchdown
    assert point_position(PARAMS.points["swing_tip"], q) == pytest.approx([gait.step_length_m, 0.0], abs=1e-9)
    assert (point_jacobian(PARAMS.points["swing_tip"], q) @ dq)[1] < 0
    return q, dq


def _angular_momentum_about(point, q, dq, foot_velocity):
    """Σ (r_k − point) × m_k v_k + J_k ω_k with the stance foot moving at foot_velocity."""
    total = float(PARAMS.inertias @ (B @ dq))
    for m, c in zip(PARAMS.masses, PARAMS.com_points):
        r = point_position(c, q) - point
        v = point_jacobian(c, q) @ dq + foot_velocity
        total += m * (r[0] * v[1] - r[1] * v[0])
    return total


def test_relabelling_is_an_involution():
    np.testing.assert_array_equal(R @ R, np.eye(5))


def test_relabelling_moves_origin_to_swing_tip():
    q = np.array([0.2, 0.3, -0.4, 0.6, 0.5])
    old = positions(q, PARAMS)
    new = positions(R @ q, PARAMS)
    tip = old["swing_tip"]
    # after relabelling the old swing tip is the origin and the old stance foot is the new swing tip
    np.testing.assert_allclose(new["swing_tip"] + tip, old["stance_foot"], atol=1e-12)
    np.testing.assert_allclose(new["hip"] + tip, old["hip"], atol=1e-12)
    np.testing.assert_allclose(new["swing_knee"] + tip, old["stance_knee"], atol=1e-12)
    np.testing.assert_allclose(new["stance_knee"] + tip, old["swing_knee"], atol=1e-12)
    np.testing.assert_allclose(new["torso_top"] + tip, old["torso_top"], atol=1e-12)


def test_impact_conserves_angular_momentum_about_impact_point():
    q, dq = _pre_impact_state()
    hit = impact(q, dq, PARAMS)
    tip = point_position(PARAMS.points["swing_tip"], q)
    before = _angular_momentum_about(tip, q, dq, np.zeros(2))
    after = _angular_momentum_about(tip, q, hit.dq_after_unlabelled, hit.trailing_foot_velocity)
    assert after == pytest.approx(before, rel=1e-10)


def test_impact_impulse_lift_off_and_energy_loss():
    q, dq = _pre_impact_state()
    hit = impact(q, dq, PARAMS)
    assert hit.impulse[1] > 0
    assert hit.trailing_foot_velocity[1] > 0
    me = extended_mass_matrix(q, PARAMS)
    before, after = np.r_[dq, 0, 0], np.r_[hit.dq_after_unlabelled, hit.trailing_foot_velocity]
    ke_before, ke_after = 0.5 * before @ me @ before, 0.5 * after @ me @ after
    assert ke_before == pytest.approx(kinetic_energy_from_links(q, dq, PARAMS), rel=1e-12)
    assert ke_after < ke_before


def test_landing_tip_is_at_rest_and_new_state_is_relabelled():
    q, dq = _pre_impact_state()
    hit = impact(q, dq, PARAMS)
    tip_velocity = point_jacobian(PARAMS.points["swing_tip"], q) @ hit.dq_after_unlabelled + hit.trailing_foot_velocity
    np.testing.assert_allclose(tip_velocity, 0, atol=1e-12)
    np.testing.assert_allclose(hit.q, R @ q)
    np.testing.assert_allclose(hit.dq, R @ hit.dq_after_unlabelled)
    # linear momentum change equals the impulse
    m = PARAMS.masses
    p_before = sum(mk * point_jacobian(c, q) @ dq for mk, c in zip(m, PARAMS.com_points))
    p_after = sum(mk * (point_jacobian(c, q) @ hit.dq_after_unlabelled + hit.trailing_foot_velocity)
                  for mk, c in zip(m, PARAMS.com_points))
    np.testing.assert_allclose(p_after - p_before, hit.impulse, atol=1e-10)

