"""The compiled engine's kernels agree with the readable modules they replace (compiled, or plain Python without numba)."""


import numpy as np
import pytest
import scipy.integrate
from pathogait.control.actuation import TorqueLimits, apply_limits
from pathogait.control.constraints import (
    ConstraintTargets,
    GaitParameters,
    constrained_velocity,
    constraint_kinematics,
    initial_configuration,
)
from pathogait.control.sliding_mode import ControllerGains, StepStart, commanded_torque
from pathogait.engine.compiled import dopri, events
from pathogait.engine.compiled import kernel as fk
from pathogait.engine.compiled import step as fast
from pathogait.physics import dynamics
from pathogait.physics.model import (
    BipedParameters,
    point_jacobian,
    point_jacobian_rate,
    point_position,
)

PARAMS = BipedParameters()
P = np.array(PARAMS.vector)
GAIT = GaitParameters()
TARGETS = ConstraintTargets.for_step(GAIT, GAIT.knee_bias_rad)
RNG = np.random.default_rng(2001)
# a knee-extension cap of 25 N m and hip extensors at 75 % (right leg in stance)
LIMITED = TorqueLimits(np.array([1, 1, 0.75, 1, 1.0]), np.array([1, 1, 1, 0.75, 1.0]),
                       np.full(5, np.inf), np.array([np.inf, 25.0, np.inf, np.inf, np.inf]))


def _start():
    q = initial_configuration(GAIT, GAIT.knee_bias_rad, PARAMS)
    return np.concatenate([q, constrained_velocity(q, GAIT, GAIT.knee_bias_rad, PARAMS)])


def _states(n, scale):
    x0 = _start()
    return [x0 + RNG.normal(scale=scale, size=10) for _ in range(n)]


def test_tableau_is_scipys_rk45():
    rk = scipy.integrate.RK45
    for mine, theirs in ((dopri.RK_C[:6], rk.C), (dopri.RK_A, rk.A), (dopri.RK_B, rk.B),
                         (dopri.RK_E, rk.E), (dopri.RK_P, rk.P)):
        np.testing.assert_allclose(mine, theirs, rtol=1e-15, atol=1e-15)
    assert dopri.RK_C[6] == 1.0  # the FSAL stage
    np.testing.assert_array_equal(dopri.RK_AB[1:6, :5], rk.A[1:])
    np.testing.assert_array_equal(dopri.RK_AB[6], rk.B)


@pytest.mark.parametrize("x", _states(6, 0.5))
def test_generated_terms_match_model_and_dynamics(x):
    q, dq = x[:5], x[5:]
    ws = fk.workspace()
    e, gam, gamd, M, h, cv = ws[fk.WS_E], ws[fk.WS_GAM], ws[fk.WS_GAMD], ws[fk.WS_M], ws[fk.WS_H], ws[fk.WS_CS]
    sc = ws[fk.WS_SC]
    fk.constraint_terms(x, P, TARGETS.c1, TARGETS.c3, TARGETS.sigma, e, gam, gamd, sc)
    theta = np.cumsum(q * [1, 1, 1, 1, -1])  # absolute link angles θ = B q
    np.testing.assert_allclose(sc, np.concatenate([np.sin(theta), np.cos(theta)]), atol=1e-15)
    e_ref, gam_ref, gamd_ref = constraint_kinematics(q, dq, TARGETS, PARAMS)
    np.testing.assert_allclose(e[:5], e_ref, atol=1e-14)
    np.testing.assert_allclose(gam, gam_ref, atol=1e-14)
    np.testing.assert_allclose(gamd, gamd_ref, atol=1e-13)
    assert e[5] == pytest.approx(point_position(PARAMS.points["swing_tip"], q)[1], abs=1e-15)
    assert e[6] == pytest.approx(point_position(PARAMS.points["hip"], q)[1], abs=1e-15)
    v = RNG.normal(size=5)
    fk.mass_and_bias(x, sc, P, v, M, h, cv)
    np.testing.assert_allclose(M, dynamics.mass_matrix(q, PARAMS), atol=1e-12)
    np.testing.assert_allclose(h[:5], dynamics.bias_forces(q, dq, PARAMS), atol=1e-11)
    np.testing.assert_allclose(cv[:5], dynamics.coriolis_matrix(q, dq, PARAMS) @ v, atol=1e-12)
    ddq = RNG.normal(size=5)
    com = PARAMS.com_total
    acc = point_jacobian(com, q) @ ddq + point_jacobian_rate(com, q, dq) @ dq
    np.testing.assert_allclose(fk.com_acceleration(x, ddq, P), acc, atol=1e-13)


@pytest.mark.parametrize("x", _states(4, 0.5))
def test_gamma_solve_and_singular_bound(x):
    ws = fk.workspace()
    gam = ws[fk.WS_GAM]
    fk.constraint_terms(x, P, TARGETS.c1, TARGETS.c3, TARGETS.sigma, ws[fk.WS_E], gam, ws[fk.WS_GAMD], ws[fk.WS_SC])
    b, out = RNG.normal(size=5), np.empty(5)
    assert fk.gamma_solve(gam, b, out)
    np.testing.assert_allclose(out, np.linalg.solve(gam, b), rtol=1e-10, atol=1e-12)
    sigma = np.linalg.svd(gam, compute_uv=False)[-1]
    bound = fk.singular_bound(gam.copy(), ws)
    assert bound <= sigma * (1 + 1e-12) and sigma <= np.sqrt(5) * bound * (1 + 1e-12)


@pytest.mark.parametrize("law", ["slotine_li", "computed_torque"])
@pytest.mark.parametrize("limits", [TorqueLimits.unlimited(), LIMITED], ids=["unlimited", "limited"])
def test_control_torques_and_accelerations_match_reference(law, limits):
    gains = ControllerGains(law=law)
    x0 = _start()
    ref = StepStart.of(x0[:5], x0[5:], TARGETS, PARAMS)
    w, lim, ws = fast.step_constants(TARGETS, gains, limits.is_unlimited), np.array(limits, float), fk.workspace()
    fk.start_errors(x0, P, w, ws)
    np.testing.assert_allclose(w[fk.E0:fk.E0 + 4], ref.e0, atol=1e-14)
    np.testing.assert_allclose(w[fk.DE0:fk.DE0 + 4], ref.de0, atol=1e-14)
    assert w[fk.EL0] == pytest.approx(ref.el0, abs=1e-14)
    for t, x in zip((0.0, 0.05, 0.2, 0.45), _states(4, 0.05)):
        out = commanded_torque(t, x[:5], x[5:], ref, gains, PARAMS)
        applied = apply_limits(out.torque, limits)
        cmd, app, dx = np.empty(5), np.empty(5), np.empty(10)
        assert fk.accelerations(t, x, P, w, lim, ws, cmd, app, dx, 5, True)
        np.testing.assert_allclose(cmd, out.torque, rtol=1e-11, atol=1e-9)
        np.testing.assert_allclose(app, applied, rtol=1e-11, atol=1e-9)
        np.testing.assert_allclose(ws[fk.WS_S][:5], out.sliding, rtol=1e-11, atol=1e-11)
        np.testing.assert_allclose(ws[fk.WS_E][:4], out.error, atol=1e-14)
        ddq = dynamics.forward_dynamics(x[:5], x[5:], applied, PARAMS)
        np.testing.assert_allclose(dx[5:], ddq, rtol=1e-10, atol=1e-8)
        assert fk.rhs(t, x, P, w, lim, ws, cmd, app, dx)  # the integrator's path, without the torque outputs
        np.testing.assert_allclose(dx, np.concatenate([x[5:], ddq]), rtol=1e-10, atol=1e-8)


def test_event_values_match_reference_event_functions():
    ev = np.array([0.5, 0.8, 1e-3, 60.0])
    ws, g = fk.workspace(), np.empty(5)
    w = fast.step_constants(TARGETS, ControllerGains(), True)
    for x in _states(5, 0.3):
        fk.event_values(x, P, w, ev, ws, g)
        fk.exact_singular_margin(ws, ev, g)
        q = x[:5]
        sigma = np.linalg.svd(constraint_kinematics(q, x[5:], TARGETS, PARAMS)[1], compute_uv=False)[-1]
        assert g[0] == pytest.approx(point_position(PARAMS.points["swing_tip"], q)[1], abs=1e-15)
        assert g[1] == pytest.approx(point_position(PARAMS.points["hip"], q)[1] - 0.5, abs=1e-15)
        assert g[2] == pytest.approx(0.8 - abs(q[0] + q[1] + q[2]), abs=1e-15)
        assert np.sign(g[3]) == np.sign(sigma - 1e-3)
        assert g[4] == pytest.approx(60.0 - np.max(np.abs(x[5:])), abs=1e-13)
    # near the threshold the margin is σ_min itself
    ev[fk.SIGMA_MIN] = sigma
    fk.event_values(x, P, w, ev, ws, g)
    fk.exact_singular_margin(ws, ev, g)
    assert g[3] == pytest.approx(0.0, abs=1e-12)


@pytest.mark.parametrize("limits", [LIMITED, TorqueLimits.unlimited()])
def test_torque_margin_is_positive_exactly_where_the_limits_change_nothing(limits):
    lim = np.array(limits, dtype=float)
    for cmd in RNG.normal(0.0, 40.0, size=(400, 5)):
        unchanged = np.array_equal(apply_limits(cmd, limits), cmd)
        assert (fk.torque_margin(cmd, lim) > 0.0) == unchanged


def test_torque_margin_is_continuous_in_the_torques():
    lim = np.array(LIMITED, dtype=float)
    for cmd in RNG.normal(0.0, 40.0, size=(400, 5)):
        nudge = RNG.normal(0.0, 1.0, size=5)
        change = abs(fk.torque_margin(cmd + nudge, lim) - fk.torque_margin(cmd, lim))
        assert change <= np.max(np.abs(nudge)) + 1e-12  # 1-Lipschitz in the largest torque change


def test_watch_step_keeps_a_margin_from_dipping_below_zero_within_one_step():
    curvature, times = 4000.0, np.array([0.0, 1e-3, 2e-3])
    margins = 6.0 - 2.0 * times - 0.5 * curvature * times**2  # a margin closing on a limit, concave
    state = np.full(9, np.nan)
    assert events.watch_step(state, times[2], margins[2]) == np.inf  # history unknown
    state[5:9] = times[0], margins[0], times[1], margins[1]
    h = events.watch_step(state, times[2], margins[2])
    assert h == pytest.approx(np.sqrt(2 * margins[2] / curvature), rel=1e-9)
    assert curvature * h**2 / 8 <= 0.25 * margins[2]  # the largest dip within the step: a quarter of the margin
