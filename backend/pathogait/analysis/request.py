"""What one analysis depends on, validated, and its canonical form (the echo in every result, the cache key)."""

from __future__ import annotations

from dataclasses import dataclass, field

from pathogait.analysis.serialise import gait_dict
from pathogait.clinical.pathology import MuscleModifier
from pathogait.clinical.presets import PAPER_SEVERITY_PCT, PRESETS
from pathogait.control.constraints import GaitParameters
from pathogait.control.sliding_mode import ControllerGains
from pathogait.engine.contact import CONTACT_MODELS, DEFAULT_CONTACT
from pathogait.engine.options import SimulationOptions
from pathogait.errors import PathogaitError
from pathogait.vocabulary import SIDES

DEFAULT_REFERENCE = "fukuchi2018-adults"


@dataclass(frozen=True)
class AnalysisRequest:
    """Everything one analysis depends on (the canonical input echoed in the result)."""

    gait: GaitParameters = field(default_factory=GaitParameters)
    preset: str = "normal"
    severity_pct: float = PAPER_SEVERITY_PCT
    side: str = "right"  # affected leg of a one-sided preset; the leg whose cycle is plotted first
    custom: tuple[MuscleModifier, ...] = ()
    reference: str = DEFAULT_REFERENCE
    hip: str = "flexion"  # or "thigh_inclination" (adults only)
    max_steps: int = SimulationOptions.max_steps
    gains: ControllerGains = field(default_factory=ControllerGains)
    contact: str = DEFAULT_CONTACT  # stance-foot contact model (pathogait.engine.contact)

    def __post_init__(self) -> None:
        if self.preset not in PRESETS:
            raise PathogaitError("preset", f"unknown preset {self.preset!r}; available: {', '.join(PRESETS)}")
        if self.side not in SIDES:
            raise PathogaitError("side", f"must be right or left, got {self.side!r}")
        if self.contact not in CONTACT_MODELS:
            raise PathogaitError("model.contact", f"must be one of {', '.join(CONTACT_MODELS)}, got {self.contact!r}")

    def canonical(self) -> dict:
        return {
            "gait": gait_dict(self.gait), "preset": self.preset, "severity_pct": self.severity_pct,
            "side": self.side, "custom": [vars(m) for m in self.custom], "reference": self.reference,
            "hip": self.hip, "max_steps": self.max_steps,
            "model": {"contact": self.contact, "controller": self.gains.as_dict()},
        }
