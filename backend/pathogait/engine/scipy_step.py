"""The readable engine: one step of the sliding-mode law integrated by scipy's ``solve_ivp``."""

from __future__ import annotations

import numpy as np
from scipy.integrate import solve_ivp

from pathogait.control.actuation import apply_limits
from pathogait.control.constraints import constraint_kinematics
from pathogait.control.sliding_mode import StepStart, commanded_torque
from pathogait.engine.options import EVENTS
from pathogait.engine.steps import StepRun, StepStop, sample_times
from pathogait.physics.model import point_jacobian, point_jacobian_rate, point_position


def run_scipy_step(q0, dq0, targets, limits, params, gains, options, t_max) -> StepRun:
    """The readable engine: :func:`pathogait.control.sliding_mode.commanded_torque` integrated by scipy's ``solve_ivp``."""
    ref = StepStart.of(q0, dq0, targets, params)
    tip, hip = params.points["swing_tip"], params.points["hip"]
    hip_min = options.hip_min_fraction * params.leg_length_m
    unlimited = limits.is_unlimited

    def torques(t, q, dq):
        out = commanded_torque(t, q, dq, ref, gains, params)
        return out, (out.torque if unlimited else apply_limits(out.torque, limits))

    def rhs(t, x):
        out, applied = torques(t, x[:5], x[5:])
        return np.concatenate([x[5:], np.linalg.solve(out.mass, applied - out.bias)])

    def touchdown(t, x):
        return point_position(tip, x[:5])[1]

    def hip_low(t, x):
        return point_position(hip, x[:5])[1] - hip_min

    def torso_tilt(t, x):
        return options.torso_limit_rad - abs(x[0] + x[1] + x[2])

    def singular(t, x):
        _, gamma, _ = constraint_kinematics(x[:5], x[5:], targets, params)
        return np.linalg.svd(gamma, compute_uv=False)[-1] - options.gamma_sigma_min

    def diverging(t, x):
        return options.max_joint_rate - np.max(np.abs(x[5:]))

    events = [touchdown, hip_low, torso_tilt, singular, diverging]
    for ev in events:
        ev.terminal = True
    touchdown.direction = -1.0
    try:
        sol = solve_ivp(rhs, (0.0, t_max), np.concatenate([q0, dq0]), method=options.method, rtol=options.rtol,
                        atol=options.atol, events=events, dense_output=True)
    except np.linalg.LinAlgError as exc:
        raise StepStop("singular", f"linear algebra failed ({exc})", 0.0) from exc
    t_end = float(sol.t[-1])
    if sol.status == -1 or not np.all(np.isfinite(sol.y)):
        raise StepStop("integration", f"integration failed: {sol.message}", t_end)
    ts = sample_times(t_end, options)
    fired = [name for name, te in zip(EVENTS, sol.t_events) if len(te)]
    return StepRun(fired[0] if fired else None, t_end, sol.y[:, -1], ts, _samples(sol, ts, torques, params))



def _samples(sol, ts, torques, params):
    """The scipy engine's samples at ts: states, torques, tracking errors and ground reaction."""
    n = len(ts)
    xs = sol.sol(ts).T
    xs[-1] = sol.y[:, -1]
    com = params.com_total
    m, g = params.total_mass_kg, params.gravity_m_s2
    cmd, app, err, grf = (np.empty((n, 5)), np.empty((n, 5)), np.empty((n, 4)), np.empty((n, 2)))
    for i, (t, x) in enumerate(zip(ts, xs)):
        q, dq = x[:5], x[5:]
        out, applied = torques(t, q, dq)
        ddq = np.linalg.solve(out.mass, applied - out.bias)
        acc = point_jacobian(com, q) @ ddq + point_jacobian_rate(com, q, dq) @ dq
        cmd[i], app[i], err[i] = out.torque, applied, out.error
        grf[i] = m * acc + np.array([0.0, m * g])
    return xs, cmd, app, err, grf

