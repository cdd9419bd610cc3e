"""Integration, stopping and failure-detection settings of a walk (one source for their defaults)."""

from __future__ import annotations

from dataclasses import dataclass

from pathogait.engine.contact import CONTACT_MODELS, DEFAULT_CONTACT
from pathogait.errors import PathogaitError
from pathogait.vocabulary import SIDES

ENGINES = ("compiled", "scipy")
#: Steps a walk may be asked to simulate (inclusive).
STEPS_RANGE = (1, 500)
#: How the compiled engine integrates the full state: variable-order BDF (compiled.bdf) or Dormand–Prince 5(4).
FULL_STATE_METHODS = ("bdf", "rk45")
#: The terminal events of a step, in the order both engines report them.
EVENTS = ("touchdown", "fall-hip", "fall-torso", "singular", "diverged")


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
    max_joint_rate: a joint rate above this (rad/s) is divergence; engine: "compiled" (:mod:`pathogait.engine.compiled`;
    without numba it falls back to "scipy", saying so in the message) or "scipy" (scipy ``solve_ivp``
    with ``method``, ``rtol``, ``atol``); compiled_rtol/compiled_atol: the compiled engine's tolerances on the full state,
    surface_rtol/surface_atol: on q alone, integrated on the sliding surface until a muscle limit binds;
    contact: "pinned" (the paper's: the stance foot holds whatever the sign of its reaction; violations of
    unilateral contact are reported) or "unilateral" (a negative normal reaction ends the walk,
    :mod:`pathogait.engine.contact`);
    full_state_method: how the compiled engine integrates the full state (a step where a muscle limit binds):
    "bdf" (variable-order BDF, about 2.5 right-hand-side evaluations per step against the stiff Slotine–Li
    damping) or "rk45" (Dormand–Prince 5(4), as on the surface; 6 per step);
    limit_watch_step_s: the compiled engine's largest step (s) on the surface while a limit could start to bind.
    A binding is found at the ends of steps, so an excursion beyond a limit that begins and ends within one
    step would go unseen: the torques' margin from the limits, m (N m), can dip by at most h² |m̈| / 8 within
    a step of h. So the steps are also kept below √(2 m / |m̈|) with |m̈| estimated from the last three margins
    (engine.compiled.events.watch_step), which matters in the last milliseconds before touchdown, where q̈r and with it
    |T̈| grow to 2e8 N m/s² as the swing knee straightens (below 1e5 over most of a step). Checked against
    the full state throughout (tests/test_engines_agree.py; 40 poliomyelitis walks, 5–100 %: same statuses,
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
    engine: str = "compiled"
    compiled_rtol: float = 1e-9
    compiled_atol: float = 1e-10
    surface_rtol: float = 1e-8
    surface_atol: float = 1e-9
    full_state_method: str = "bdf"
    limit_watch_step_s: float = 1e-3
    contact: str = DEFAULT_CONTACT

    def __post_init__(self) -> None:
        if self.engine not in ENGINES:
            raise PathogaitError("engine", f"must be one of {', '.join(ENGINES)}, got {self.engine!r}")
        if self.full_state_method not in FULL_STATE_METHODS:
            raise PathogaitError("full_state_method",
                                 f"must be one of {', '.join(FULL_STATE_METHODS)}, got {self.full_state_method!r}")
        lo, hi = STEPS_RANGE
        if not isinstance(self.max_steps, int) or not lo <= self.max_steps <= hi:
            raise PathogaitError("max_steps", f"must be an integer in [{lo}, {hi}], got {self.max_steps!r}")
        if self.contact not in CONTACT_MODELS:
            raise PathogaitError("contact", f"must be one of {', '.join(CONTACT_MODELS)}, got {self.contact!r}")
        if self.first_stance not in SIDES:
            raise PathogaitError("first_stance", f"must be 'right' or 'left', got {self.first_stance!r}")

