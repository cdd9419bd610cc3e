"""The compiled BDF of the full state: its pieces against direct computation, and whole steps and walks against
Dormand–Prince and the scipy engine."""

import numpy as np
import pytest
import scipy.integrate

from pathogait.analysis.analyse import pathology_for
from pathogait.analysis.normal import normal_walk
from pathogait.analysis.request import AnalysisRequest
from pathogait.control.constraints import ConstraintTargets
from pathogait.control.sliding_mode import ControllerGains
from pathogait.engine.compiled import bdf
from pathogait.engine.compiled import kernel as fk
from pathogait.engine.compiled import step as fast
from pathogait.engine.options import SimulationOptions
from pathogait.engine.walk import simulate
from pathogait.errors import PathogaitError
from pathogait.physics.model import BipedParameters

needs_numba = pytest.mark.skipif(not fast.AVAILABLE, reason=f"compiled engine unavailable: {fast.UNAVAILABLE_REASON}")
RNG = np.random.default_rng(1997)


def _differences(values: np.ndarray, order: int) -> np.ndarray:
    """Backward differences ∇^k of the newest value, k = 0..order (values newest first, (order + 1, 10))."""
    out, current = np.empty((order + 1, values.shape[1])), values.copy()
    for k in range(order + 1):
        out[k] = current[0]
        current = current[:-1] - current[1:]
    return out


def _poly(coef: np.ndarray, t: np.ndarray) -> np.ndarray:
    """(len(t), 10) values of ten polynomials with coefficients coef (degree + 1, 10), highest first."""
    return np.stack([np.polyval(coef[:, i], t) for i in range(coef.shape[1])], axis=1)


@pytest.mark.parametrize("order, factor", [(1, 0.5), (2, 2.0), (3, 0.3), (4, 1.7), (5, 0.8)])
def test_change_spacing_is_exact_on_polynomials_of_the_order(order, factor):
    coef, t_n, h = RNG.normal(size=(order + 1, 10)), 0.3, 0.01
    d = np.zeros((bdf.MAX_ORDER + 3, 10))
    d[:order + 1] = _differences(_poly(coef, t_n - h * np.arange(order + 1)), order)
    bdf.change_spacing(d, order, factor, np.empty((2, 6, 6)), np.empty((6, 10)))
    expected = _differences(_poly(coef, t_n - factor * h * np.arange(order + 1)), order)
    np.testing.assert_allclose(d[:order + 1], expected, rtol=1e-9, atol=1e-12)


@pytest.mark.parametrize("order", range(1, bdf.MAX_ORDER + 1))
def test_stored_segment_is_the_interpolant_through_the_last_points(order):
    coef, t_n, h = RNG.normal(size=(order + 1, 10)), 0.3, 0.01
    d = np.zeros((bdf.MAX_ORDER + 3, 10))
    d[:order + 1] = _differences(_poly(coef, t_n - h * np.arange(order + 1)), order)
    seg = (np.empty(1), np.empty(1), np.empty((1, 10)), np.empty((1, 10, bdf.MAX_ORDER)))
    bdf.store_segment(seg, 0, t_n - h, h, d, order)
    sigma = np.linspace(0.0, 1.0, 7)
    dense = seg[2][0] + h * np.stack([seg[3][0] @ s ** np.arange(1, bdf.MAX_ORDER + 1) for s in sigma])
    np.testing.assert_allclose(dense, _poly(coef, t_n - h + sigma * h), rtol=1e-9, atol=1e-12)


def test_lu_solves_like_numpy():
    a = RNG.normal(size=(10, 10))
    b = RNG.normal(size=10)
    lu, piv, x = a.copy(), np.empty(10), b.copy()
    assert bdf.lu_factor(lu, piv)
    bdf.lu_solve(lu, piv, x)
    np.testing.assert_allclose(x, np.linalg.solve(a, b), rtol=1e-10)
    assert not bdf.lu_factor(np.zeros((10, 10)), piv)


def test_newton_solve_is_that_of_the_full_newton_matrix():
    # J = [[0, I], [A, B]] as bdf.jacobian fills it; the Schur complement's solve equals the 10 × 10 one
    jac = np.zeros((10, 10))
    jac[:5, 5:] = np.eye(5)
    jac[5:] = RNG.normal(scale=3000.0, size=(5, 10))
    b, c = RNG.normal(size=10), 2e-4
    a, piv, x, r = np.empty((5, 5)), np.empty(5), b.copy(), np.empty(5)
    assert bdf.newton_matrix(jac, c, a, piv)
    bdf.newton_solve(jac, c, a, piv, x, r)
    np.testing.assert_allclose(x, np.linalg.solve(np.eye(10) - c * jac, b), rtol=1e-10)


@needs_numba
def test_corrector_converges_in_one_iteration_with_the_rate_of_an_equal_step():
    # one backward-Euler step (order 1, h = 0.1 ms) of a limited step's full state from its start
    modifier, gait = _myelodysplasia(100.0)
    x0 = simulate(gait, modifier=modifier, options=SimulationOptions(max_steps=1)).step_starts[0]
    targets = ConstraintTargets.for_step(gait, modifier.knee_bias("right", gait.knee_bias_rad))
    p, lim = np.array(BipedParameters().vector), np.array(modifier.torque_limits("right"), dtype=float)
    w, ws = fast.step_constants(targets, ControllerGains(), False), fk.workspace()
    fk.start_errors(x0, p, w, ws)
    cmd, app, f0, jac = np.empty(5), np.empty(5), np.empty(10), np.empty((10, 10))
    assert fk.rhs(0.0, x0, p, w, lim, ws, cmd, app, f0)
    assert bdf.jacobian(0.0, x0, f0, p, w, lim, ws, cmd, app, jac, np.empty(10), np.empty(10))
    h = 1e-4
    c, y_pred, psi = h / bdf.ALPHA[1], x0 + h * f0, -h * f0 / bdf.ALPHA[1]  # ψ = γ₁ D₁ / α₁, D₁ = h f0
    a, piv = np.empty((5, 5)), np.empty(5)
    assert bdf.newton_matrix(jac, c, a, piv)

    def correct(y_pred, psi, rate):
        y, work = np.empty(10), [np.empty(10) for _ in range(3)]
        iters = bdf.corrector(h, y_pred, c, psi, jac, a, piv, 1e-9, 1e-10, bdf.NEWTON_TOL, p, w, lim, ws, cmd, app,
                              y, *work, np.empty(5), rate, np.zeros(2, dtype=np.int64))
        return iters, y

    rate = np.full(1, -1.0)
    iters, y = correct(y_pred, psi, rate)
    assert iters >= 2 and 0.0 < rate[0] < 1.0  # no rate known: at least two iterates, and one measured
    # the same equation predicted at its solution (as BDF's predictor comes close on a smooth stretch): without
    # a rate still two iterates, with the one just measured (same matrix, same step) one
    y_pred, psi = y, psi + (y - y_pred)
    iters_fresh, y_fresh = correct(y_pred, psi, np.full(1, -1.0))
    iters_carried, y_carried = correct(y_pred, psi, rate)
    assert iters_fresh >= 2 and iters_carried == 1
    scale = 1e-10 + 1e-9 * np.abs(y)  # the error test's units: within the corrector's tolerance of each other
    assert np.sqrt(np.mean(((y_carried - y_fresh) / scale) ** 2)) < bdf.NEWTON_TOL


def test_ndf_coefficients_are_those_of_shampine_and_reichelt():
    # α_k = (1 − κ_k) γ_k and the error constant κ_k γ_k + 1/(k + 1); order 1 is backward Euler's 1/2
    assert bdf.ALPHA[1] == pytest.approx(1.185) and bdf.ERROR_CONST[1] == pytest.approx(0.5 - 0.185)
    assert bdf.ERROR_CONST[5] == pytest.approx(1 / 6)


def test_full_state_method_is_validated_by_name():
    with pytest.raises(PathogaitError, match="full_state_method"):
        SimulationOptions(full_state_method="euler")


def _myelodysplasia(severity_pct):
    request = AnalysisRequest(preset="myelodysplasia", severity_pct=severity_pct)
    return pathology_for(request, normal_walk(request.gait, request.gains, request.max_steps)), request.gait


@needs_numba
def test_a_limited_step_by_bdf_matches_a_tight_integration_of_the_same_step():
    # myelodysplasia 100 %: every step leaves the surface at once; step 3 from its post-impact state
    modifier, gait = _myelodysplasia(100.0)
    walk = simulate(gait, modifier=modifier, options=SimulationOptions(max_steps=4, stop_on_convergence=False))
    x0, side = walk.step_starts[3], walk.steps[3].stance_side
    targets = ConstraintTargets.for_step(gait, modifier.knee_bias(side, gait.knee_bias_rad))
    limits, params, gains = modifier.torque_limits(side), BipedParameters(), ControllerGains()
    options = SimulationOptions()
    step = fast.integrate_step(x0[:5], x0[5:], targets, limits, params, gains, options, 2.0)
    explicit = fast.integrate_step(x0[:5], x0[5:], targets, limits, params, gains,
                                   SimulationOptions(full_state_method="rk45"), 2.0)
    assert step.event == explicit.event == 0 and not step.stretches[0].surface
    assert step.t_end == pytest.approx(explicit.t_end, abs=1e-8)
    assert step.nfev < 0.5 * explicit.nfev
    # the same step by scipy's DOP853 at rtol 1e-12 on the compiled right-hand side, to the BDF's end time
    f = fast.full_state_rhs(x0, targets, limits, params, gains)
    tight = scipy.integrate.solve_ivp(f, (0.0, step.t_end), x0, method="DOP853", rtol=1e-12, atol=1e-13,
                                      dense_output=True)
    np.testing.assert_allclose(step.x_end, tight.y[:, -1], atol=2e-7)
    ts = np.linspace(0.0, step.t_end, 60)
    np.testing.assert_allclose(fast.sample(step, ts)[0][:-1], tight.sol(ts).T[:-1], atol=2e-7)


@needs_numba
@pytest.mark.parametrize("severity", [50.0, 100.0])
def test_myelodysplasia_walks_the_same_by_bdf_and_by_dormand_prince(severity):
    modifier, gait = _myelodysplasia(severity)
    a = simulate(gait, modifier=modifier)
    b = simulate(gait, modifier=modifier, options=SimulationOptions(full_state_method="rk45"))
    assert (a.status, len(a.steps), a.period) == (b.status, len(b.steps), b.period)
    for x, y in zip(a.steps, b.steps):
        assert x.duration_s == pytest.approx(y.duration_s, abs=1e-7)
    np.testing.assert_allclose(a.trajectory.q, b.trajectory.q, atol=1e-6)
    np.testing.assert_allclose(a.trajectory.torque_applied, b.trajectory.torque_applied, atol=0.05)
