"""Sliding-mode controller with modified tracking errors (paper §2.1 eq. 10, §3.1 eqs. 10–16; docs/design.md §3).

At the start of every step (t reset to 0 after each impact) the errors e0 and their rates ė0 are frozen;
the modified errors ``ẽm = em − γm`` with ``γm = e^{−At}[(I + At) e0 + t ė0]`` start at zero with zero
rate, which removes the reaching phase. With Γ = [Γm; Γl]:

    q̇r = Γ⁻¹ [γ̇m − Λ ẽm ; Vp + γl],       γl = el0 e^{−α5 t},  el = Γl q̇ − Vp
    q̈r = Γ⁻¹ ([γ̈m − Λ dẽm/dt ; γ̇l] − Γ̇ q̇r)
    s  = q̇ − q̇r                                         (eq. 12)

and one of two variable-structure laws with a boundary layer (``ControllerGains.law``):

    computed_torque:  T = M (q̈r − K sat(s/Φ)) + C q̇ + G                       (docs/design.md §3)
    slotine_li:       T = M (q̈r − K sat(s/Φ)) + C q̇r + G − kd diag(M) s       (Slotine & Li 1987)

Both give the same torque when s = 0, so the unmodified gait is identical under either; they differ in how
they respond when the muscles do not deliver the commanded torque (s ≠ 0). The Slotine–Li form adds joint
damping on s scaled by each joint's own inertia, which keeps the weakened gaits of the paper walking
(README, "Controller law").
"""

from __future__ import annotations

from dataclasses import dataclass
from typing import NamedTuple

import numpy as np

from pathogait.control.constraints import ConstraintTargets, constraint_kinematics
from pathogait.errors import PathogaitError
from pathogait.physics import _generated_dynamics as gen
from pathogait.physics.model import BipedParameters

LAWS = ("slotine_li", "computed_torque")

#: Accepted ranges (inclusive) of the gains, and their units: wide enough to let the controller fail on its own.
GAIN_RANGES = {
    "alpha": (0.5, 200.0),
    "lam": (0.5, 200.0),
    "k": (0.1, 1000.0),
    "boundary": (0.001, 10.0),
    "kd": (0.0, 500.0),
}
GAIN_UNITS = {"alpha": "1/s", "lam": "1/s", "k": "rad/s^2", "boundary": "rad/s", "kd": "1/s"}


@dataclass(frozen=True)
class ControllerGains:
    """Gains of the sliding-mode law (ranges and units: ``GAIN_RANGES``, ``GAIN_UNITS``).

    alpha (1/s): decay rates α1..α4 of γm and α5 of γl; lam (1/s): sliding-surface slopes Λ = diag(λ1..λ4);
    k (rad/s^2): switching gain K; boundary (rad/s): boundary-layer thickness Φ of sat(s/Φ);
    law: "slotine_li" or "computed_torque"; kd (1/s): damping of the Slotine–Li law, K_D = kd diag(M).
    The defaults are the one set of assumptions of every preset, chosen by ``scripts/explore_assumptions.py``
    (docs/assumptions.md): Λ = 30 1/s, the others as first chosen.
    """

    alpha: tuple[float, float, float, float, float] = (10.0, 10.0, 10.0, 10.0, 10.0)
    lam: tuple[float, float, float, float] = (30.0, 30.0, 30.0, 30.0)
    k: float = 20.0
    boundary: float = 0.1
    law: str = "slotine_li"
    kd: float = 20.0

    def __post_init__(self) -> None:
        if self.law not in LAWS:
            raise PathogaitError("gains.law", f"must be one of {', '.join(LAWS)}, got {self.law!r}")
        for name, size in (("alpha", 5), ("lam", 4)):
            try:
                values = tuple(float(v) for v in getattr(self, name))
            except (TypeError, ValueError):
                values = ()
            if len(values) != size or not all(_within(name, v) for v in values):
                lo, hi = GAIN_RANGES[name]
                raise PathogaitError(f"gains.{name}", f"must be {size} numbers in [{lo:g}, {hi:g}] "
                                                      f"{GAIN_UNITS[name]}, got {getattr(self, name)!r}")
            object.__setattr__(self, name, values)
        for name in ("k", "boundary", "kd"):
            value = getattr(self, name)
            if not _within(name, value):
                lo, hi = GAIN_RANGES[name]
                raise PathogaitError(f"gains.{name}", f"must be a number in [{lo:g}, {hi:g}] {GAIN_UNITS[name]}, "
                                                      f"got {value!r}")

    def as_dict(self) -> dict:
        """JSON-ready: law, alpha and lam as lists, k, boundary, kd."""
        return {"law": self.law, "alpha": list(self.alpha), "lam": list(self.lam), "k": self.k,
                "boundary": self.boundary, "kd": self.kd}


def _within(name: str, value) -> bool:
    lo, hi = GAIN_RANGES[name]
    return isinstance(value, (int, float)) and bool(np.isfinite(value)) and lo <= value <= hi


@dataclass(frozen=True)
class StepStart:
    """Per-step constants of the modified errors: the targets and the errors at t = 0."""

    targets: ConstraintTargets
    e0: np.ndarray  # (4,) em at t = 0
    de0: np.ndarray  # (4,) ėm at t = 0
    el0: float  # el = ẋ3 − Vp at t = 0 (m/s)

    @classmethod
    def of(cls, q, dq, targets: ConstraintTargets, params: BipedParameters) -> "StepStart":
        e, gamma, _ = constraint_kinematics(q, dq, targets, params)
        rates = gamma @ dq
        return cls(targets, e[:4].copy(), rates[:4].copy(), float(rates[4] - targets.speed))


class ControlOutput(NamedTuple):
    torque: np.ndarray  # (5,) commanded joint torques T (N m)
    sliding: np.ndarray  # (5,) s = q̇ − q̇r (rad/s)
    error: np.ndarray  # (4,) constraint errors em = φ(q) − targets (rad, m, rad, m)
    gamma: np.ndarray  # (5, 5) Γ
    mass: np.ndarray  # (5, 5) M(q)
    bias: np.ndarray  # (5,) C(q, q̇) q̇ + G(q)


def error_trajectory(t: float, ref: StepStart, alpha: np.ndarray):
    """γm(t), γ̇m(t), γ̈m(t) (4,) and γl(t), γ̇l(t) (paper eq. after 9)."""
    a, a5 = alpha[:4], alpha[4]
    decay = np.exp(-a * t)
    e0, de0 = ref.e0, ref.de0
    g = decay * ((1 + a * t) * e0 + t * de0)
    dg = decay * (de0 * (1 - a * t) - a * a * t * e0)
    ddg = decay * (a * a * t * de0 - 2 * a * de0 + a**3 * t * e0 - a * a * e0)
    gl = ref.el0 * np.exp(-a5 * t)
    return g, dg, ddg, gl, -a5 * gl


def commanded_torque(t: float, q: np.ndarray, dq: np.ndarray, ref: StepStart, gains: ControllerGains,
            params: BipedParameters) -> ControlOutput:
    """Commanded torque of the sliding-mode law at time t since the step started (s)."""
    e, gamma, gamma_dot = constraint_kinematics(q, dq, ref.targets, params)
    alpha, lam = np.asarray(gains.alpha), np.asarray(gains.lam)
    g, dg, ddg, gl, dgl = error_trajectory(t, ref, alpha)
    em = e[:4]
    dem = gamma[:4] @ dq
    e_tilde, de_tilde = em - g, dem - dg
    gamma_inv = np.linalg.inv(gamma)
    dqr = gamma_inv @ np.append(dg - lam * e_tilde, ref.targets.speed + gl)
    ddqr = gamma_inv @ (np.append(ddg - lam * de_tilde, dgl) - gamma_dot @ dqr)
    s = dq - dqr
    p = params.vector
    M = gen.mass_matrix(q, p)
    C = gen.coriolis_matrix(q, dq, p)
    G = gen.gravity_vector(q, p)
    bias = C @ dq + G
    torque = M @ (ddqr - gains.k * np.clip(s / gains.boundary, -1.0, 1.0))
    if gains.law == "slotine_li":
        torque += C @ dqr + G - gains.kd * np.diag(M) * s
    else:
        torque += bias
    return ControlOutput(torque, s, em, gamma, M, bias)
