"""The canonical requests an answer echoes (defaults filled in): what it depends on, and its cache key."""

from __future__ import annotations

from pydantic import Field

from pathogait.api.schemas.base import StrictOut


class GaitOut(StrictOut):
    step_length_m: float
    speed_m_s: float
    clearance_m: float
    knee_bias_rad: float
    step_length_reading: str
    touchdown_separation_m: float = Field(description="distance between the feet at touchdown (m)")
    parabola_c1_per_m: float = Field(description="swing-tip parabola coefficient c1 (1/m)")


class ModifierOut(StrictOut):
    joint: str
    action: str
    side: str
    strength: float = Field(description="fraction of the commanded torque kept")
    max_torque_nm: float | None = Field(description="cap on the torque magnitude (N m), null if none")


class GainsOut(StrictOut):
    law: str
    alpha: list[float]
    lam: list[float]
    k: float
    boundary: float
    kd: float


class ModelOut(StrictOut):
    contact: str = Field(description="contact model of the stance foot")
    controller: GainsOut


class InputCommonOut(StrictOut):
    gait: GaitOut
    preset: str
    side: str
    custom: list[ModifierOut]
    reference: str
    hip: str
    max_steps: int
    gains: GainsOut | None = Field(None, description="controller gains (older layout; see model)")
    model: ModelOut | None = Field(None, description="contact model and controller")


class InputOut(InputCommonOut):
    """The canonical request (defaults filled in): what the result depends on, and its cache key."""

    severity_pct: float


class SweepInputOut(InputCommonOut):
    """The canonical sweep request: the common request and the severities (%)."""

    severities: list[float]


class AtlasAxisInputOut(StrictOut):
    name: str
    lo: float
    hi: float
    n: int


class AtlasInputOut(InputOut):
    """The canonical atlas request (its cache key and resume check): the base request and both axes."""

    x: AtlasAxisInputOut
    y: AtlasAxisInputOut
