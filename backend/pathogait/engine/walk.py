"""Step-by-step walking simulation: integrate, detect touchdown, impact, switch legs, repeat.

Each step integrates ``M q̈ + C q̇ + G = T_applied`` from the controller's commanded torque (modified by an
optional :class:`TorqueModifier`) until the swing tip reaches the ground going down. A failed walk is a
result (status ``fell`` or ``failed`` with a cause), never an exception. ``SimulationOptions.contact`` says
whether a pulling ground ends the walk (``unilateral``) or is only recorded (``pinned``,
:mod:`pathogait.engine.contact`).
"""

from __future__ import annotations

from typing import Protocol

import numpy as np

from pathogait.control.actuation import TorqueLimits
from pathogait.control.constraints import ConstraintTargets, GaitParameters, constrained_velocity, initial_configuration
from pathogait.control.sliding_mode import ControllerGains
from pathogait.engine.compiled import step as compiled
from pathogait.engine.contact import friction_ratio
from pathogait.engine.options import SimulationOptions
from pathogait.engine.results import Failure, SimulationResult, Status, StepSummary, Trajectory
from pathogait.engine.scipy_step import run_scipy_step
from pathogait.engine.steps import StepStop
from pathogait.physics.dynamics import total_energy
from pathogait.physics.impact import impact
from pathogait.physics.model import BipedParameters, point_position
from pathogait.vocabulary import other_side

_UNLIMITED = TorqueLimits.unlimited()


class TorqueModifier(Protocol):
    """What the muscles deliver of the commanded torque (see :mod:`pathogait.clinical.pathology`)."""

    def torque_limits(self, stance_side: str) -> TorqueLimits:
        """Strength kept and caps of T1..T5 while ``stance_side`` is the stance leg."""

    def knee_bias(self, side: str, default: float) -> float:
        """Stance-knee bias σ (rad) of the physical leg ``side``."""


def simulate(
    gait: GaitParameters = GaitParameters(),
    *,
    modifier: TorqueModifier | None = None,
    params: BipedParameters = BipedParameters(),
    gains: ControllerGains = ControllerGains(),
    options: SimulationOptions = SimulationOptions(),
) -> SimulationResult:
    """Walk the biped under the paper's controller from a state consistent with the constraints."""

    def sigma_of(side: str) -> float:
        return modifier.knee_bias(side, gait.knee_bias_rad) if modifier else gait.knee_bias_rad

    integrate, note = _engine(options.engine)
    side = options.first_stance
    q = initial_configuration(gait, sigma_of(side), params)
    records: list[dict] = []
    steps: list[StepSummary] = []
    starts: list[np.ndarray] = []
    t_offset = 0.0

    def result(status: Status, message: str, converged=False, period=None, failure=None) -> SimulationResult:
        return SimulationResult(status, message + note, gait, tuple(steps), _join(records), converged, period,
                                failure, tuple(starts))

    if q is None:
        msg = "no configuration satisfies the gait constraints at step start (step length too long for the legs?)"
        return result(Status.FAILED, msg, failure=Failure("infeasible", 0, 0.0, msg))
    dq = constrained_velocity(q, gait, sigma_of(side), params)

    for k in range(options.max_steps):
        starts.append(np.concatenate([q, dq]))
        try:
            record, summary, (q, dq) = _step(k, side, q, dq, ConstraintTargets.for_step(gait, sigma_of(side)),
                                             gait, modifier, params, gains, options, t_offset, integrate)
        except StepStop as stop:
            status = Status.FELL if stop.cause.startswith(("fall", "strike", "scuff")) else Status.FAILED
            message = f"{status.value} at step {k + 1} (t = {t_offset + stop.time:.3f} s): {stop.message}"
            if stop.record is not None:
                records.append(stop.record)
            return result(status, message, failure=Failure(stop.cause, k + 1, t_offset + stop.time, stop.message))
        records.append(record)
        steps.append(summary)
        t_offset += summary.duration_s
        side = other_side(side)
        period = _period(starts + [np.concatenate([q, dq])], options.convergence_tol)
        if period and options.stop_on_convergence and len(steps) >= options.min_steps:
            return result(Status.WALKING_CONVERGED, f"converged to a period-{period} gait after {len(steps)} steps",
                          True, period)
    period = _period(starts + [np.concatenate([q, dq])], options.convergence_tol)
    if period:
        return result(Status.WALKING_CONVERGED, f"walked {len(steps)} steps; converged to a period-{period} gait",
                      True, period)
    return result(Status.WALKING_NOT_CONVERGED, f"walked {len(steps)} steps without converging")


def _engine(name: str):
    """The engine's step integrator, and a note for the result message when the compiled one is unavailable."""
    if name == "compiled" and not compiled.AVAILABLE:
        return run_scipy_step, f" [scipy engine: {compiled.UNAVAILABLE_REASON}]"
    return (compiled.run_compiled_step if name == "compiled" else run_scipy_step), ""


def _period(starts: list[np.ndarray], tol: float) -> int | None:
    """1 or 2 if the newest post-impact state repeats the one 1 or 2 steps earlier within tol."""
    for p in (1, 2):
        if len(starts) > p + 1 and np.max(np.abs(starts[-1] - starts[-1 - p])) < tol:
            return p
    return None


def _step(k, side, q0, dq0, targets, gait, modifier, params, gains, options, t_offset, integrate):
    """Integrate one step; return (trajectory record, summary, relabelled post-impact state)."""
    hip_min = options.hip_min_fraction * params.leg_length_m
    limits = modifier.torque_limits(side) if modifier else _UNLIMITED
    t_max = options.max_step_factor * gait.nominal_step_time_s
    run = integrate(q0, dq0, targets, limits, params, gains, options, t_max)
    xs, cmd, app, err, grf = run.samples
    n = len(run.ts)
    record = {"t": run.ts + t_offset, "step": np.full(n, k), "stance_side": np.full(n, side), "q": xs[:, :5],
              "dq": xs[:, 5:], "torque_commanded": cmd, "torque_applied": app, "grf": grf, "error": err}
    t_end, q, dq, cause = run.t_end, run.x_end[:5], run.x_end[5:], run.cause
    if cause is None:
        raise StepStop("never-ends", f"the swing tip did not touch down within {t_max:.2f} s", t_end, record)
    if cause == "fall-hip":
        raise StepStop(cause, f"the hip dropped below {hip_min:.2f} m", t_end, record)
    if cause == "fall-torso":
        raise StepStop(cause, f"the torso tilted beyond {options.torso_limit_rad:.2f} rad", t_end, record)
    if cause == "singular":
        raise StepStop(cause, "the constraint Jacobian Γ became singular (swing knee straight)", t_end, record)
    if cause == "diverged":
        raise StepStop(cause, f"a joint rate exceeded {options.max_joint_rate:g} rad/s", t_end, record)
    x_tip = float(point_position(params.points["swing_tip"], q)[0])
    separation = gait.touchdown_separation_m
    if x_tip <= 0:
        raise StepStop("strike-behind", f"the swing tip struck the ground behind the stance foot (x = {x_tip:.3f} m)",
                    t_end, record)
    if x_tip < options.min_step_fraction * separation:
        raise StepStop("scuff", f"the swing tip scuffed the ground early (x = {x_tip:.3f} m)", t_end, record)
    unilateral = options.contact == "unilateral"
    if unilateral and np.min(record["grf"][:, 1]) < 0:
        i = int(np.argmin(record["grf"][:, 1]))
        raise StepStop("flight", f"the normal ground reaction became negative ({record['grf'][i, 1]:.1f} N): "
                    "the stance foot would leave the ground", float(record["t"][i] - t_offset), record)
    hit = impact(q, dq, params)
    if unilateral and hit.impulse[1] <= 0:
        raise StepStop("impulse", f"the impact impulse has a non-positive normal component ({hit.impulse[1]:.3f} N s)",
                    t_end, record)
    if hit.trailing_foot_velocity[1] <= 0:
        raise StepStop("no-lift-off", "the trailing foot does not lift off at impact "
                    f"(vertical velocity {hit.trailing_foot_velocity[1]:.3f} m/s)", t_end, record)
    x3 = params.points["com_torso"]
    grf = record["grf"]
    summary = StepSummary(
        index=k,
        stance_side=side,
        duration_s=t_end,
        step_length_m=x_tip,
        speed_m_s=float((point_position(x3, q)[0] - point_position(x3, q0)[0]) / t_end),
        impulse_ns=(float(hit.impulse[0]), float(hit.impulse[1])),
        trailing_lift_off_m_s=float(hit.trailing_foot_velocity[1]),
        energy_before_j=total_energy(q, dq, params),
        energy_after_j=total_energy(q, hit.dq_after_unlabelled, params),
        max_tracking_error=tuple(float(v) for v in np.max(np.abs(record["error"]), axis=0)),
        peak_torque_nm=tuple(float(v) for v in np.max(np.abs(record["torque_applied"]), axis=0)),
        min_normal_force_n=float(np.min(grf[:, 1])),
        max_friction_ratio=float(np.max(friction_ratio(grf))),
    )
    return record, summary, (hit.q, hit.dq)



def _join(records: list[dict]) -> Trajectory:
    keys = ("t", "step", "stance_side", "q", "dq", "torque_commanded", "torque_applied", "grf")
    if not records:
        empty = {"t": np.empty(0), "step": np.empty(0, int), "stance_side": np.empty(0, "<U5")}
        return Trajectory(**empty, **{k: np.empty((0, 5)) for k in keys[3:7]}, grf=np.empty((0, 2)))
    return Trajectory(**{key: np.concatenate([r[key] for r in records]) for key in keys})

