"""Controller: along the nominal constrained motion the errors vanish and the commanded torque equals inverse dynamics."""

import numpy as np
import pytest
from scipy.optimize import fsolve

from pathogait.control.constraints import (
    ConstraintTargets,
    GaitParameters,
    StepLengthReading,
    constrained_velocity,
    constraint_kinematics,
    initial_configuration,
)
from pathogait.control.sliding_mode import LAWS, ControllerGains, StepStart, commanded_torque, error_trajectory
from pathogait.physics import dynamics
from pathogait.physics.model import BipedParameters

PARAMS = BipedParameters()
GAINS = ControllerGains()


def _nominal_motion(gait, t):
    """q, q̇, q̈ on the constraint manifold with x3 = x3(0) + Vp t, solved independently of the controller."""
    sigma = gait.knee_bias_rad
    targets = ConstraintTargets.for_step(gait, sigma)
    q0 = initial_configuration(gait, sigma, PARAMS)
    x3_0 = constraint_kinematics(q0, np.zeros(5), targets, PARAMS)[0][4]
    q = fsolve(lambda q: constraint_kinematics(q, np.zeros(5), targets, PARAMS)[0]
               - np.array([0, 0, 0, 0, x3_0 + gait.speed_m_s * t]), q0, xtol=1e-13)
    dq = constrained_velocity(q, gait, sigma, PARAMS)
    _, gamma, gamma_dot = constraint_kinematics(q, dq, targets, PARAMS)
    ddq = np.linalg.solve(gamma, -gamma_dot @ dq)
    return q0, q, dq, ddq, targets


@pytest.mark.parametrize("law", LAWS)
@pytest.mark.parametrize("reading", list(StepLengthReading))
@pytest.mark.parametrize("fraction", [0.1, 0.5, 0.9])
def test_commanded_torque_equals_inverse_dynamics_on_nominal_motion(reading, fraction, law):
    gait = GaitParameters(step_length_reading=reading)
    t = fraction * gait.nominal_step_time_s
    q0, q, dq, ddq, targets = _nominal_motion(gait, t)
    ref = StepStart.of(q0, constrained_velocity(q0, gait, gait.knee_bias_rad, PARAMS), targets, PARAMS)
    np.testing.assert_allclose(ref.e0, 0, atol=1e-9)
    np.testing.assert_allclose(ref.de0, 0, atol=1e-9)
    out = commanded_torque(t, q, dq, ref, ControllerGains(law=law), PARAMS)
    np.testing.assert_allclose(out.error, 0, atol=1e-9)
    np.testing.assert_allclose(out.sliding, 0, atol=1e-8)
    inverse = dynamics.mass_matrix(q, PARAMS) @ ddq + dynamics.bias_forces(q, dq, PARAMS)
    np.testing.assert_allclose(out.torque, inverse, rtol=1e-7, atol=1e-6)


def test_error_trajectory_starts_at_initial_errors_and_decays():
    targets = ConstraintTargets(-0.078, 0.05, 0.2, 1.4)
    ref = StepStart(targets, np.array([0.1, -0.02, 0.05, 0.01]), np.array([1.0, 0.3, -2.0, 0.5]), 0.2)
    alpha = np.array(GAINS.alpha)
    g, dg, ddg, gl, dgl = error_trajectory(0.0, ref, alpha)
    np.testing.assert_allclose(g, ref.e0)
    np.testing.assert_allclose(dg, ref.de0)
    assert gl == pytest.approx(0.2)
    # derivatives agree with central differences of γm(t)
    h, t = 1e-6, 0.13
    gp, gm = error_trajectory(t + h, ref, alpha), error_trajectory(t - h, ref, alpha)
    g, dg, ddg, gl, dgl = error_trajectory(t, ref, alpha)
    np.testing.assert_allclose(dg, (gp[0] - gm[0]) / (2 * h), rtol=1e-6)
    np.testing.assert_allclose(ddg, (gp[1] - gm[1]) / (2 * h), rtol=1e-6)
    assert dgl == pytest.approx((gp[3] - gm[3]) / (2 * h), rel=1e-6)
    assert np.all(np.abs(error_trajectory(2.0, ref, alpha)[0]) < 1e-6)


def test_gamma_dot_matches_finite_difference():
    gait = GaitParameters()
    targets = ConstraintTargets.for_step(gait, 0.2)
    rng = np.random.default_rng(7)
    q, dq = rng.uniform(-0.6, 0.6, 5), rng.uniform(-2, 2, 5)
    h = 1e-6
    gamma_dot = constraint_kinematics(q, dq, targets, PARAMS)[2]
    fd = (constraint_kinematics(q + h * dq, dq, targets, PARAMS)[1]
          - constraint_kinematics(q - h * dq, dq, targets, PARAMS)[1]) / (2 * h)
    np.testing.assert_allclose(gamma_dot, fd, atol=1e-6)


def test_gains_are_validated_by_name():
    from pathogait.errors import PathogaitError

    with pytest.raises(PathogaitError, match="gains.k"):
        ControllerGains(k=-1.0)
    with pytest.raises(PathogaitError, match="gains.lam"):
        ControllerGains(lam=(1.0, 2.0))
    with pytest.raises(PathogaitError, match="gains.law"):
        ControllerGains(law="bang_bang")


def test_slotine_li_adds_inertia_scaled_damping_off_the_surface():
    gait = GaitParameters()
    q0, q, dq, _, targets = _nominal_motion(gait, 0.2)
    ref = StepStart.of(q0, constrained_velocity(q0, gait, gait.knee_bias_rad, PARAMS), targets, PARAMS)
    kick = np.array([0.0, 0.0, 0.0, 0.05, 0.0])  # s = kick, inside the boundary layer
    ct = commanded_torque(0.2, q, dq + kick, ref, ControllerGains(law="computed_torque"), PARAMS)
    sl = commanded_torque(0.2, q, dq + kick, ref, ControllerGains(law="slotine_li", kd=20.0), PARAMS)
    np.testing.assert_allclose(ct.sliding, kick, atol=1e-8)
    M = dynamics.mass_matrix(q, PARAMS)
    C = dynamics.coriolis_matrix(q, dq + kick, PARAMS)
    # T_sl − T_ct = C (q̇r − q̇) − kd diag(M) s = −(C + kd diag(M)) s
    np.testing.assert_allclose(sl.torque - ct.torque, -(C @ kick) - 20.0 * np.diag(M) * kick, atol=1e-8)
