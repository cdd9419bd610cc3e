"""Step-by-step walking simulation: integrate, detect touchdown, impact, switch legs, repeat.

Each step integrates ``M q̈ + C q̇ + G = T_applied`` from the controller's commanded torque (modified by an
optional :class:`TorqueModifier`) until the swing tip reaches the ground going down. A failed walk is a
result (status ``fell`` or ``failed`` with a cause), never an exception.
"""

from __future__ import annotations

import math
from dataclasses import dataclass, field
from enum import Enum
from typing import NamedTuple, Protocol

import numpy as np
from scipy.integrate import solve_ivp

from . import fast
from .actuation import TorqueLimits, apply_limits
from .control import ControllerGains, StepReference, control
from .dynamics import total_energy
from .errors import PathogaitError
from .gaits import (ConstraintTargets, GaitParameters, constrained_velocity, constraint_kinematics,
                    initial_configuration)
from .impact import impact
from .model import BipedParameters, point_jacobian, point_jacobian_rate, point_position

SIDES = ("right", "left")
ENGINES = ("fast", "reference")
#: The terminal events of a step, in the order both engines report them.
EVENTS = ("touchdown", "fall-hip", "fall-torso", "singular", "diverged")
_UNLIMITED = TorqueLimits.unlimited()


class Status(str, Enum):
    WALKING_CONVERGED = "walking-converged"
    WALKING_NOT_CONVERGED = "walking-not-converged"
    FELL = "fell"
    FAILED = "failed"


#: Status values of a walk that is still walking (converged or not).
WALKING_STATUSES = (Status.WALKING_CONVERGED.value, Status.WALKING_NOT_CONVERGED.value)


class TorqueModifier(Protocol):
    """What the muscles deliver of the commanded torque (see :mod:`pathogait.pathology`)."""

    def torque_limits(self, stance_side: str) -> TorqueLimits:
        """Strength kept and caps of T1..T5 while ``stance_side`` is the stance leg."""

    def knee_bias(self, side: str, default: float) -> float:
        """Stance-knee bias σ (rad) of the physical leg ``side``."""


@dataclass(frozen=True)
class SimulationOptions:
    """Integration, stopping and failure-detection settings.

    max_steps: steps to simulate at most; stop_on_convergence: stop once converged (after min_steps);
    convergence_tol: max |Δ| of the post-impact state (rad, rad/s) between steps one (period-1) or two
    (period-2) apart; first_stance: physical leg in stance at step 1; rtol/atol: integrator tolerances;
    sample_dt_s: spacing of the stored trajectory; max_step_factor: a step longer than this × the nominal
    step time never ends; hip_min_fraction: fall when the hip drops below this × leg length;
    torso_limit_rad: fall when |torso angle| exceeds it; min_step_fraction: a touchdown closer than this ×
    the touchdown separation is a scuff; gamma_sigma_min: smallest singular value of Γ treated as singular;
    max_joint_rate: a joint rate above this (rad/s) is divergence; engine: "fast" (compiled, :mod:`pathogait.fast`;
    without numba it falls back to "reference", saying so in the message) or "reference" (scipy ``solve_ivp``
    with ``method``, ``rtol``, ``atol``); fast_rtol/fast_atol: the fast engine's tolerances on the full state,
    surface_rtol/surface_atol: on q alone, integrated on the sliding surface until a muscle limit binds;
    limit_watch_step_s: the fast engine's largest step (s) on the surface while a limit could start to bind.
    A binding is found at the ends of steps, so an excursion beyond a limit that begins and ends within one
    step would go unseen: the torques' margin from the limits, m (N m), can dip by at most h² |m̈| / 8 within
    a step of h. So the steps are also kept below √(2 m / |m̈|) with |m̈| estimated from the last three margins
    (fast_ode._watch_step), which matters in the last milliseconds before touchdown, where q̈r and with it
    |T̈| grow to 2e8 N m/s² as the swing knee straightens (below 1e5 over most of a step). Checked against
    the full state throughout (tests/test_fast_simulate.py; 40 poliomyelitis walks, 5–100 %: same statuses,
    steps and periods, periods within 2e-9 s, applied torques within 1.2e-3 N m).
    """

    max_steps: int = 40
    stop_on_convergence: bool = True
    min_steps: int = 4
    convergence_tol: float = 1e-6
    first_stance: str = "right"
    rtol: float = 1e-8
    atol: float = 1e-9
    sample_dt_s: float = 0.005
    max_step_factor: float = 4.0
    hip_min_fraction: float = 0.5
    torso_limit_rad: float = 0.8
    min_step_fraction: float = 0.25
    gamma_sigma_min: float = 1e-3
    max_joint_rate: float = 60.0
    method: str = "DOP853"
    engine: str = "fast"
    fast_rtol: float = 1e-9
    fast_atol: float = 1e-10
    surface_rtol: float = 1e-8
    surface_atol: float = 1e-9
    limit_watch_step_s: float = 1e-3

    def __post_init__(self) -> None:
        if self.engine not in ENGINES:
            raise PathogaitError("engine", f"must be one of {', '.join(ENGINES)}, got {self.engine!r}")
        if not isinstance(self.max_steps, int) or not 1 <= self.max_steps <= 500:
            raise PathogaitError("max_steps", f"must be an integer in [1, 500], got {self.max_steps!r}")
        if self.first_stance not in SIDES:
            raise PathogaitError("first_stance", f"must be 'right' or 'left', got {self.first_stance!r}")


@dataclass(frozen=True)
class StepSummary:
    """One step: from the impact that started it to the touchdown that ended it."""

    index: int
    stance_side: str
    duration_s: float
    step_length_m: float  # swing-tip x at touchdown = distance between the feet
    speed_m_s: float  # mean torso progression speed over the step
    impulse_ns: tuple[float, float]  # ground impulse on the landing tip (tangential, normal)
    trailing_lift_off_m_s: float  # vertical velocity of the old stance foot just after impact
    energy_before_j: float  # total energy just before impact
    energy_after_j: float  # total energy just after impact (kinetic energy lost in the impact)
    max_tracking_error: tuple[float, float, float, float]  # max |em| per constraint (rad, m, rad, m)
    peak_torque_nm: tuple[float, float, float, float, float]  # max |applied torque| per joint
    min_normal_force_n: float
    max_friction_ratio: float  # max |Fx/Fy| of the stance-foot reaction


@dataclass(frozen=True)
class Trajectory:
    """Dense record, sampled every ``sample_dt_s`` within each step (both ends included).

    t (N,) s since the walk began; step (N,) step index; stance_side (N,); q, dq (N, 5) before any impact
    in the step's own labelling; torque_commanded, torque_applied (N, 5) N m; grf (N, 2) N on the stance foot.
    """

    t: np.ndarray
    step: np.ndarray
    stance_side: np.ndarray
    q: np.ndarray
    dq: np.ndarray
    torque_commanded: np.ndarray
    torque_applied: np.ndarray
    grf: np.ndarray


@dataclass(frozen=True)
class Failure:
    cause: str  # machine-readable: fall-hip, fall-torso, strike-behind, scuff, no-lift-off, ...
    step: int
    time_s: float  # since the walk began
    message: str


@dataclass(frozen=True)
class SimulationResult:
    status: Status
    message: str
    gait: GaitParameters
    steps: tuple[StepSummary, ...]
    trajectory: Trajectory
    converged: bool
    period: int | None  # 1 or 2 steps when converged
    failure: Failure | None = None
    step_starts: tuple[np.ndarray, ...] = field(default=(), repr=False)  # post-impact (q, q̇) per step

    @property
    def walking(self) -> bool:
        return self.status.value in WALKING_STATUSES


class _StepRun(NamedTuple):
    """One step from an engine: the event that ended it (None: none by t_max), end time (s) and state, and
    samples at ``ts`` (s since step start): x (N, 10), torques commanded, applied (N, 5), em (N, 4), grf (N, 2)."""

    cause: str | None
    t_end: float
    x_end: np.ndarray
    ts: np.ndarray
    samples: tuple


class _Stop(Exception):
    """A step ended in a fall or failure; ``record`` is what was simulated of it."""

    def __init__(self, cause: str, message: str, time: float, record: dict | None = None):
        self.cause, self.message, self.time, self.record = cause, message, time, record


def _other(side: str) -> str:
    return "left" if side == "right" else "right"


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
        except _Stop as stop:
            status = Status.FELL if stop.cause.startswith(("fall", "strike", "scuff")) else Status.FAILED
            message = f"{status.value} at step {k + 1} (t = {t_offset + stop.time:.3f} s): {stop.message}"
            if stop.record is not None:
                records.append(stop.record)
            return result(status, message, failure=Failure(stop.cause, k + 1, t_offset + stop.time, stop.message))
        records.append(record)
        steps.append(summary)
        t_offset += summary.duration_s
        side = _other(side)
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
    """The engine's step integrator, and a note for the result message when the fast one is unavailable."""
    if name == "fast" and not fast.AVAILABLE:
        return _integrate_reference, f" [reference engine: {fast.UNAVAILABLE_REASON}]"
    return (_integrate_fast if name == "fast" else _integrate_reference), ""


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
        raise _Stop("never-ends", f"the swing tip did not touch down within {t_max:.2f} s", t_end, record)
    if cause == "fall-hip":
        raise _Stop(cause, f"the hip dropped below {hip_min:.2f} m", t_end, record)
    if cause == "fall-torso":
        raise _Stop(cause, f"the torso tilted beyond {options.torso_limit_rad:.2f} rad", t_end, record)
    if cause == "singular":
        raise _Stop(cause, "the constraint Jacobian Γ became singular (swing knee straight)", t_end, record)
    if cause == "diverged":
        raise _Stop(cause, f"a joint rate exceeded {options.max_joint_rate:g} rad/s", t_end, record)
    x_tip = float(point_position(params.points["swing_tip"], q)[0])
    separation = gait.touchdown_separation_m
    if x_tip <= 0:
        raise _Stop("strike-behind", f"the swing tip struck the ground behind the stance foot (x = {x_tip:.3f} m)",
                    t_end, record)
    if x_tip < options.min_step_fraction * separation:
        raise _Stop("scuff", f"the swing tip scuffed the ground early (x = {x_tip:.3f} m)", t_end, record)
    if np.min(record["grf"][:, 1]) < 0:
        i = int(np.argmin(record["grf"][:, 1]))
        raise _Stop("flight", f"the normal ground reaction became negative ({record['grf'][i, 1]:.1f} N): "
                    "the stance foot would leave the ground", float(record["t"][i] - t_offset), record)
    hit = impact(q, dq, params)
    if hit.impulse[1] <= 0:
        raise _Stop("impulse", f"the impact impulse has a non-positive normal component ({hit.impulse[1]:.3f} N s)",
                    t_end, record)
    if hit.trailing_foot_velocity[1] <= 0:
        raise _Stop("no-lift-off", "the trailing foot does not lift off at impact "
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
        max_friction_ratio=float(np.max(np.abs(grf[:, 0]) / np.maximum(grf[:, 1], 1e-9))),
    )
    return record, summary, (hit.q, hit.dq)


def _integrate_reference(q0, dq0, targets, limits, params, gains, options, t_max) -> _StepRun:
    """The readable engine: :func:`pathogait.control.control` integrated by scipy's ``solve_ivp``."""
    ref = StepReference.at_step_start(q0, dq0, targets, params)
    tip, hip = params.points["swing_tip"], params.points["hip"]
    hip_min = options.hip_min_fraction * params.leg_length_m
    unlimited = limits.is_unlimited

    def torques(t, q, dq):
        out = control(t, q, dq, ref, gains, params)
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
        raise _Stop("singular", f"linear algebra failed ({exc})", 0.0) from exc
    t_end = float(sol.t[-1])
    if sol.status == -1 or not np.all(np.isfinite(sol.y)):
        raise _Stop("integration", f"integration failed: {sol.message}", t_end)
    ts = _sample_times(t_end, options)
    fired = [name for name, te in zip(EVENTS, sol.t_events) if len(te)]
    return _StepRun(fired[0] if fired else None, t_end, sol.y[:, -1], ts, _sample_reference(sol, ts, torques, params))


def _integrate_fast(q0, dq0, targets, limits, params, gains, options, t_max) -> _StepRun:
    """The compiled engine (:mod:`pathogait.fast`): the same events and samples as the reference."""
    step = fast.integrate_step(q0, dq0, targets, limits, params, gains, options, t_max)
    if step.failure or not np.all(np.isfinite(step.x_end)):
        cause = "singular" if step.status == fast.SINGULAR else "integration"
        raise _Stop(cause, f"integration failed: {step.failure or 'non-finite state'}", step.t_end)
    ts = _sample_times(step.t_end, options)
    return _StepRun(EVENTS[step.event] if step.event >= 0 else None, step.t_end, step.x_end, ts, fast.sample(step, ts))


def _sample_times(t_end: float, options: SimulationOptions) -> np.ndarray:
    """Uniform grid of the stored trajectory over [0, t_end] (s), both ends included."""
    return np.linspace(0.0, t_end, max(2, math.ceil(t_end / options.sample_dt_s) + 1))


def _sample_reference(sol, ts, torques, params):
    """The reference engine's samples at ts: states, torques, tracking errors and ground reaction."""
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


def _join(records: list[dict]) -> Trajectory:
    keys = ("t", "step", "stance_side", "q", "dq", "torque_commanded", "torque_applied", "grf")
    if not records:
        empty = {"t": np.empty(0), "step": np.empty(0, int), "stance_side": np.empty(0, "<U5")}
        return Trajectory(**empty, **{k: np.empty((0, 5)) for k in keys[3:7]}, grf=np.empty((0, 2)))
    return Trajectory(**{key: np.concatenate([r[key] for r in records]) for key in keys})
