"""Five-link biped: link parameters (paper Table 1) and planar kinematics (docs/design.md §1).

Frame: x forward, y up, origin at the stance foot. Absolute link angles θi are measured from the upward
vertical, counter-clockwise positive, with ``u(θ) = (−sin θ, cos θ)``. Generalized coordinates are relative:
``q1 = θ1``, ``q2 = θ2 − θ1``, ``q3 = θ3 − θ2``, ``q4 = θ4 − θ3``, ``q5 = θ4 − θ5``, i.e. ``θ = B q``.

Every point of the biped is a linear combination ``P = Σ c_i u(θ_i)`` of the link unit vectors; its
Jacobian and the Jacobian's time derivative follow in closed form (``u' = (−cos, −sin)``, ``u'' = −u``).
"""

from __future__ import annotations

from dataclasses import dataclass, field
from functools import cached_property

import numpy as np

from pathogait.errors import PathogaitError

#: θ = B q (absolute link angles from relative coordinates).
B = np.array(
    [
        [1, 0, 0, 0, 0],
        [1, 1, 0, 0, 0],
        [1, 1, 1, 0, 0],
        [1, 1, 1, 1, 0],
        [1, 1, 1, 1, -1],
    ],
    dtype=float,
)


@dataclass(frozen=True)
class Link:
    """One rigid link.

    mass_kg, length_m, inertia_kgm2 (about its own centre of mass), com_m: distance of the centre of mass
    from the link's distal joint (shank: from the foot; thigh: from the knee; torso: from the hip).
    """

    mass_kg: float
    length_m: float
    inertia_kgm2: float
    com_m: float

    def validate(self, name: str) -> None:
        for attr in ("mass_kg", "length_m", "inertia_kgm2"):
            value = getattr(self, attr)
            if not (np.isfinite(value) and value > 0):
                raise PathogaitError(f"{name}.{attr}", f"must be a positive finite number, got {value!r}")
        if not (np.isfinite(self.com_m) and 0 <= self.com_m <= self.length_m):
            raise PathogaitError(f"{name}.com_m", f"must lie on the link (0..{self.length_m} m), got {self.com_m!r}")


@dataclass(frozen=True)
class BipedParameters:
    """Link parameters of the biped (SI units). Defaults: paper Table 1, centres of mass at mid-link.

    Both legs are identical (shank, thigh): after each impact the legs swap roles, so members 1/5 and 2/4 of
    Table 1 must be the same link.
    """

    shank: Link = field(default_factory=lambda: Link(5.0, 0.5, 0.5, 0.25))
    thigh: Link = field(default_factory=lambda: Link(5.0, 0.5, 0.5, 0.25))
    torso: Link = field(default_factory=lambda: Link(20.0, 1.0, 4.0, 0.5))
    gravity_m_s2: float = 9.81

    def __post_init__(self) -> None:
        for name in ("shank", "thigh", "torso"):
            getattr(self, name).validate(name)
        if not (np.isfinite(self.gravity_m_s2) and self.gravity_m_s2 > 0):
            raise PathogaitError("gravity_m_s2", f"must be positive, got {self.gravity_m_s2!r}")

    @property
    def links(self) -> tuple[Link, Link, Link, Link, Link]:
        """Members 1..5: stance shank, stance thigh, torso, swing thigh, swing shank."""
        return (self.shank, self.thigh, self.torso, self.thigh, self.shank)

    @property
    def total_mass_kg(self) -> float:
        return float(sum(link.mass_kg for link in self.links))

    @property
    def leg_length_m(self) -> float:
        return self.shank.length_m + self.thigh.length_m

    @cached_property
    def vector(self) -> tuple[float, ...]:
        """Flat parameter tuple in the order the generated dynamics expects (see scripts/generate_dynamics.py)."""
        s, t, b = self.shank, self.thigh, self.torso
        return (
            s.mass_kg, s.length_m, s.inertia_kgm2, s.com_m,
            t.mass_kg, t.length_m, t.inertia_kgm2, t.com_m,
            b.mass_kg, b.inertia_kgm2, b.com_m,
            self.gravity_m_s2,
        )

    @cached_property
    def points(self) -> dict[str, np.ndarray]:
        """Coefficient vectors c (P = Σ c_i u(θ_i)) of the named points, relative to the stance foot."""
        s, t, b = self.shank, self.thigh, self.torso
        ls, lt = s.length_m, t.length_m
        return {
            "stance_knee": np.array([ls, 0, 0, 0, 0]),
            "hip": np.array([ls, lt, 0, 0, 0]),
            "torso_top": np.array([ls, lt, b.length_m, 0, 0]),
            "swing_knee": np.array([ls, lt, 0, -lt, 0]),
            "swing_tip": np.array([ls, lt, 0, -lt, -ls]),
            "com_stance_shank": np.array([s.com_m, 0, 0, 0, 0]),
            "com_stance_thigh": np.array([ls, t.com_m, 0, 0, 0]),
            "com_torso": np.array([ls, lt, b.com_m, 0, 0]),
            "com_swing_thigh": np.array([ls, lt, 0, -(lt - t.com_m), 0]),
            "com_swing_shank": np.array([ls, lt, 0, -lt, -(ls - s.com_m)]),
        }

    @cached_property
    def com_points(self) -> np.ndarray:
        """(5, 5) coefficient rows of the five link centres of mass, members 1..5."""
        p = self.points
        return np.array([p[k] for k in ("com_stance_shank", "com_stance_thigh", "com_torso",
                                        "com_swing_thigh", "com_swing_shank")])

    @cached_property
    def masses(self) -> np.ndarray:
        return np.array([link.mass_kg for link in self.links])

    @cached_property
    def inertias(self) -> np.ndarray:
        return np.array([link.inertia_kgm2 for link in self.links])

    @cached_property
    def com_total(self) -> np.ndarray:
        """Coefficient vector of the whole-body centre of mass."""
        return self.masses @ self.com_points / self.total_mass_kg


def absolute_angles(q: np.ndarray) -> np.ndarray:
    """θ = B q (rad)."""
    return B @ q


def unit_vectors(theta: np.ndarray) -> np.ndarray:
    """(2, 5): column i is u(θ_i) = (−sin θ_i, cos θ_i)."""
    return np.array([-np.sin(theta), np.cos(theta)])


def point_position(c: np.ndarray, q: np.ndarray) -> np.ndarray:
    """Position (m) of the point with coefficient vector ``c`` (2,)."""
    return unit_vectors(B @ q) @ c


def point_jacobian(c: np.ndarray, q: np.ndarray) -> np.ndarray:
    """(2, 5) Jacobian ∂P/∂q = U'(θ) diag(c) B with U' columns u'(θ_i) = (−cos θ_i, −sin θ_i)."""
    theta = B @ q
    du = np.array([-np.cos(theta), -np.sin(theta)])
    return (du * c) @ B


def point_jacobian_rate(c: np.ndarray, q: np.ndarray, dq: np.ndarray) -> np.ndarray:
    """(2, 5) time derivative of the Jacobian, Σ_k ∂J/∂q_k q̇_k = −U(θ) diag(c ∘ θ̇) B."""
    theta = B @ q
    return -(unit_vectors(theta) * (c * (B @ dq))) @ B


def point_positions(c: np.ndarray, qs: np.ndarray) -> np.ndarray:
    """Positions (m) of the point with coefficient vector ``c`` at many configurations ``qs`` (n, 5) → (n, 2)."""
    theta = qs @ B.T
    return np.stack([-np.sin(theta) @ c, np.cos(theta) @ c], axis=1)


def positions(q: np.ndarray, params: BipedParameters) -> dict[str, np.ndarray]:
    """All named points (m, relative to the stance foot), plus ``stance_foot`` at the origin."""
    u = unit_vectors(B @ q)
    out = {name: u @ c for name, c in params.points.items()}
    out["stance_foot"] = np.zeros(2)
    return out


def kinetic_energy_from_links(q: np.ndarray, dq: np.ndarray, params: BipedParameters) -> float:
    """Kinetic energy (J) summed link by link, independently of the generated mass matrix."""
    theta_dot = B @ dq
    total = 0.5 * float(params.inertias @ theta_dot**2)
    for m, c in zip(params.masses, params.com_points):
        v = point_jacobian(c, q) @ dq
        total += 0.5 * m * float(v @ v)
    return total


def potential_energy(q: np.ndarray, params: BipedParameters) -> float:
    """Gravitational potential energy (J), zero at ground level."""
    y = unit_vectors(B @ q)[1] @ params.com_points.T
    return params.gravity_m_s2 * float(params.masses @ y)
