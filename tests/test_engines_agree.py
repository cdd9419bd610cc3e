"""Whole walks: the compiled engine agrees with the scipy engine (steps, impacts, trajectories, failures)."""

import functools

import numpy as np
import pytest

from pathogait.clinical.pathology import MuscleModifier, Pathology
from pathogait.clinical.presets import build_pathology
from pathogait.control.constraints import GaitParameters
from pathogait.control.sliding_mode import ControllerGains
from pathogait.engine import walk as sim
from pathogait.engine.compiled import kernel as fk
from pathogait.engine.compiled import step as fast
from pathogait.engine.options import SimulationOptions
from pathogait.engine.walk import simulate
from pathogait.errors import PathogaitError

needs_numba = pytest.mark.skipif(not fast.AVAILABLE, reason=f"compiled engine unavailable: {fast.UNAVAILABLE_REASON}")
# poliomyelitis-like: right knee extension capped at 25 N m, hip extensors of both legs at 75 % strength
WEAK = Pathology((MuscleModifier("knee", "extensor", "right", max_torque_nm=25.0),
                  MuscleModifier("hip", "extensor", "right", strength=0.75),
                  MuscleModifier("hip", "extensor", "left", strength=0.75)))


def _pair(gait=GaitParameters(), steps=6, modifier=None, gains=ControllerGains(), **fast_options):
    opts = dict(max_steps=steps, stop_on_convergence=False)
    ref = simulate(gait, modifier=modifier, gains=gains, options=SimulationOptions(engine="scipy", **opts))
    out = simulate(gait, modifier=modifier, gains=gains, options=SimulationOptions(engine="compiled", **opts,
                                                                                   **fast_options))
    return ref, out


def _assert_walks_agree(ref, out, period_tol, state_tol, torque_tol):
    assert (out.status, out.message, out.converged, out.period) == (ref.status, ref.message, ref.converged, ref.period)
    assert len(out.steps) == len(ref.steps)
    for a, b in zip(ref.steps, out.steps):
        assert b.stance_side == a.stance_side
        assert b.duration_s == pytest.approx(a.duration_s, abs=period_tol)
        assert b.step_length_m == pytest.approx(a.step_length_m, abs=state_tol)
        np.testing.assert_allclose(b.impulse_ns, a.impulse_ns, atol=100 * state_tol)
        assert b.trailing_lift_off_m_s == pytest.approx(a.trailing_lift_off_m_s, abs=100 * state_tol)
        assert b.energy_before_j == pytest.approx(a.energy_before_j, abs=1000 * state_tol)
        assert b.energy_after_j == pytest.approx(a.energy_after_j, abs=1000 * state_tol)
        np.testing.assert_allclose(b.peak_torque_nm, a.peak_torque_nm, atol=torque_tol)
    for a, b in zip(ref.step_starts, out.step_starts):  # post-impact states (q, q̇)
        np.testing.assert_allclose(b, a, atol=100 * state_tol)
    ta, tb = ref.trajectory, out.trajectory
    assert tb.t.shape == ta.t.shape
    np.testing.assert_allclose(tb.t, ta.t, atol=period_tol)
    np.testing.assert_array_equal(tb.step, ta.step)
    np.testing.assert_array_equal(tb.stance_side, ta.stance_side)
    np.testing.assert_allclose(tb.q, ta.q, atol=state_tol)
    np.testing.assert_allclose(tb.dq, ta.dq, atol=100 * state_tol)
    np.testing.assert_allclose(tb.torque_commanded, ta.torque_commanded, atol=torque_tol)
    np.testing.assert_allclose(tb.torque_applied, ta.torque_applied, atol=torque_tol)
    np.testing.assert_allclose(tb.grf, ta.grf, atol=10 * torque_tol)


@pytest.fixture(scope="module")
def normal_pair():
    return _pair()


@needs_numba
def test_normal_gait_agrees_at_default_tolerances(normal_pair):
    # the compiled engine's default tolerances: periods within 1e-7 s, angles within 1e-6 rad
    _assert_walks_agree(*normal_pair, period_tol=1e-7, state_tol=1e-6, torque_tol=0.05)


@needs_numba
def test_normal_gait_agrees_tightly_at_tight_tolerances(normal_pair):
    ref, _ = normal_pair
    out = simulate(options=SimulationOptions(engine="compiled", max_steps=6, stop_on_convergence=False,
                                             surface_rtol=1e-11, surface_atol=1e-12))
    _assert_walks_agree(ref, out, period_tol=1e-9, state_tol=1e-8, torque_tol=1e-3)


@needs_numba
@pytest.mark.parametrize("law", ["slotine_li", "computed_torque"])
def test_sliding_surface_and_full_state_integrations_agree(law):
    # without muscle limits the compiled engine integrates q̇ = q̇r(q, t) alone; the full state must end the same,
    # and with the same explicit method (Dormand–Prince) the surface needs fewer evaluations (the default BDF's
    # own economy in the stiff full state is pinned in tests/test_compiled_bdf.py)
    gait, params, gains = GaitParameters(), sim.BipedParameters(), ControllerGains(law=law)
    options = SimulationOptions(compiled_rtol=1e-9, compiled_atol=1e-10, surface_rtol=1e-11, surface_atol=1e-12,
                                full_state_method="rk45")
    q0 = sim.initial_configuration(gait, gait.knee_bias_rad, params)
    dq0 = sim.constrained_velocity(q0, gait, gait.knee_bias_rad, params)
    targets = sim.ConstraintTargets.for_step(gait, gait.knee_bias_rad)
    t_max = options.max_step_factor * gait.nominal_step_time_s
    a, b = (fast.integrate_step(q0, dq0, targets, sim._UNLIMITED, params, gains, options, t_max, surface=surface)
            for surface in (True, False))
    assert a.event == b.event == 0 and a.t_end == pytest.approx(b.t_end, abs=1e-7)
    np.testing.assert_allclose(a.x_end, b.x_end, atol=1e-6)
    assert a.nfev < b.nfev
    ts = np.linspace(0.0, a.t_end, 50)
    for xa, xb in zip(fast.sample(a, ts), fast.sample(b, ts)):  # states, torques, errors, ground reaction
        np.testing.assert_allclose(xa, xb, atol=1e-3)


def _polio_step(severity_pct=20.0, index=2):
    """(q0, q̇0, targets, limits, t_max) of step ``index`` of the poliomyelitis preset (right knee cap)."""
    gait, options = GaitParameters(), SimulationOptions(max_steps=index + 1, stop_on_convergence=False)
    modifier = build_pathology("poliomyelitis", severity_pct, knee_extension_peak=102.0)
    walk = simulate(gait, modifier=modifier, options=options)
    side = walk.steps[index].stance_side
    x0 = walk.step_starts[index]
    targets = sim.ConstraintTargets.for_step(gait, modifier.knee_bias(side, gait.knee_bias_rad))
    return x0[:5], x0[5:], targets, modifier.torque_limits(side), options.max_step_factor * gait.nominal_step_time_s


@needs_numba
def test_limited_step_leaves_the_sliding_surface_only_while_a_limit_binds():
    # right stance at 20 %: the knee cap binds after impact and releases mid-stance; the default integrates the
    # surface, then the full state from the binding until s has decayed, then the surface again
    q0, dq0, targets, limits, t_max = _polio_step()
    params, gains, options = sim.BipedParameters(), ControllerGains(), SimulationOptions()
    hybrid, full = (fast.integrate_step(q0, dq0, targets, limits, params, gains, options, t_max, surface=surface)
                    for surface in (None, False))
    assert [p.surface for p in hybrid.stretches] == [True, False, True] and len(full.stretches) == 1
    assert hybrid.event == full.event == 0 and hybrid.t_end == pytest.approx(full.t_end, abs=1e-7)
    np.testing.assert_allclose(hybrid.x_end, full.x_end, atol=1e-6)
    # with one explicit method throughout, the surface saves evaluations; BDF needs fewer still in the full state
    explicit = SimulationOptions(full_state_method="rk45")
    hybrid_rk, full_rk = (fast.integrate_step(q0, dq0, targets, limits, params, gains, explicit, t_max,
                                              surface=surface) for surface in (None, False))
    assert hybrid_rk.nfev < 0.9 * full_rk.nfev
    assert full.nfev < 0.5 * full_rk.nfev and hybrid.nfev < hybrid_rk.nfev
    binds, regained = hybrid.stretches[1].t0, hybrid.stretches[2].t0
    ts = np.linspace(0.0, hybrid.t_end, 400)
    (xa, cmd, app, _, grf), (xb, cmd_b, app_b, _, grf_b) = fast.sample(hybrid, ts), fast.sample(full, ts)
    np.testing.assert_allclose(xa, xb, atol=1e-5)
    np.testing.assert_allclose(app, app_b, atol=0.05)
    np.testing.assert_allclose(grf, grf_b, atol=0.5)
    changed = np.any(app != cmd, axis=1)
    assert not changed[ts < binds].any() and changed[(ts > binds) & (ts < binds + 0.01)].all()
    assert not changed[ts > regained].any()
    # where it switches to the full state, the commanded torque has just reached a limit
    commanded = fast.sample(hybrid, np.array([binds, binds + 1e-3]))[1][0]
    assert fk.torque_margin(commanded, np.array(limits, dtype=float)) == pytest.approx(0.0, abs=1e-6)


@needs_numba
@pytest.mark.parametrize("preset, severity", [("poliomyelitis", 35.0), ("poliomyelitis", 70.0),
                                              ("poliomyelitis_hyperextension", 10.0)])
def test_watching_the_limits_on_the_surface_walks_as_the_full_state(preset, severity, monkeypatch):
    # the default (surface while no limit binds) against the full state for every step: the same walk
    modifier = build_pathology(preset, severity, knee_extension_peak=102.0)
    hybrid = simulate(modifier=modifier)
    full_state = functools.partial(fast.integrate_step, surface=False)
    monkeypatch.setattr(fast, "integrate_step", full_state)
    full = simulate(modifier=modifier)
    assert (hybrid.status, len(hybrid.steps), hybrid.period) == (full.status, len(full.steps), full.period)
    for a, b in zip(hybrid.steps, full.steps):
        assert a.duration_s == pytest.approx(b.duration_s, abs=1e-7)
    np.testing.assert_allclose(hybrid.trajectory.q, full.trajectory.q, atol=1e-6)
    np.testing.assert_allclose(hybrid.trajectory.torque_applied, full.trajectory.torque_applied, atol=0.05)


@needs_numba
def test_one_sided_weakness_walk_agrees():
    # poliomyelitis at 20 %: a step fully off the surface, one on it throughout, one that leaves and regains it
    modifier = build_pathology("poliomyelitis", 20.0, knee_extension_peak=102.0)
    _assert_walks_agree(*_pair(steps=3, modifier=modifier), period_tol=1e-7, state_tol=1e-6, torque_tol=0.05)


@needs_numba
def test_computed_torque_law_agrees():
    _assert_walks_agree(*_pair(steps=4, gains=ControllerGains(law="computed_torque")), period_tol=1e-7,
                        state_tol=1e-6, torque_tol=0.05)


@needs_numba
def test_torque_limited_walk_agrees_to_its_failure():
    # Λ = 10 1/s (the gains before docs/assumptions.md): this case cannot walk, and both engines must find the
    # same failure (under the default Λ = 30 it walks: the next test)
    ref, out = _pair(steps=3, modifier=WEAK, gains=ControllerGains(lam=(10.0,) * 4))
    assert ref.failure is not None
    assert (out.failure.cause, out.failure.step) == (ref.failure.cause, ref.failure.step)
    assert out.failure.time_s == pytest.approx(ref.failure.time_s, abs=1e-5)
    ta, tb = ref.trajectory, out.trajectory
    assert tb.t.shape == ta.t.shape
    np.testing.assert_allclose(tb.q, ta.q, atol=1e-5)
    # the capped torque is the cap in both
    stance = ta.stance_side == "right"
    assert np.min(tb.torque_applied[stance, 1]) >= -25.0 - 1e-9
    np.testing.assert_allclose(tb.torque_applied, ta.torque_applied, atol=2.0)


@needs_numba
def test_torque_limited_walk_under_the_default_gains_agrees():
    ref, out = _pair(steps=3, modifier=WEAK)
    assert ref.walking
    _assert_walks_agree(ref, out, period_tol=1e-7, state_tol=1e-6, torque_tol=0.05)


@needs_numba
def test_impossible_gait_fails_the_same_way():
    ref, out = _pair(GaitParameters(clearance_m=0.8), steps=2)
    assert (out.status, out.failure.cause, out.failure.step) == (ref.status, ref.failure.cause, ref.failure.step)
    assert out.failure.time_s == pytest.approx(ref.failure.time_s, abs=1e-6)


def test_engine_option_is_validated_by_name():
    with pytest.raises(PathogaitError, match="engine"):
        SimulationOptions(engine="turbo")


def test_default_engine_is_compiled():
    assert SimulationOptions().engine == "compiled"


def test_missing_numba_falls_back_to_scipy_and_says_so(monkeypatch):
    monkeypatch.setattr(sim.compiled, "AVAILABLE", False)
    monkeypatch.setattr(sim.compiled, "UNAVAILABLE_REASON", "numba is not importable (test)")
    r = simulate(GaitParameters(clearance_m=0.8), options=SimulationOptions(max_steps=1))
    assert "[scipy engine: numba is not importable (test)]" in r.message
