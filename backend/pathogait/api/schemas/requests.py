"""Request bodies: every field typed, ranged from the core's own limits, described with its unit.

Models are strict (no "0.8" for 0.8, no true for 1), reject unknown fields and NaN/inf, and convert to the
core's :class:`~pathogait.analysis.AnalysisRequest` with :meth:`SimulateIn.to_core`.
"""

from __future__ import annotations

from typing import Annotated, Literal

from pydantic import BaseModel, ConfigDict, Field, ValidationInfo, field_validator, model_validator

from pathogait.analysis.atlas import AXES, Axis, axis_range
from pathogait.analysis.request import AnalysisRequest
from pathogait.clinical.measured import MeasuredCycle, measured_cycle
from pathogait.clinical.norms import HIP_OPTIONS
from pathogait.clinical.pathology import ACTIONS, MuscleModifier
from pathogait.clinical.presets import PRESETS
from pathogait.control.constraints import GAIT_RANGES, GaitParameters, StepLengthReading
from pathogait.control.sliding_mode import GAIN_RANGES, GAIN_UNITS, LAWS, ControllerGains
from pathogait.engine.contact import CONTACT_MODELS
from pathogait.engine.options import STEPS_RANGE
from pathogait.errors import InputError, PathogaitError
from pathogait.vocabulary import JOINTS, SIDES

#: The most steps a walk may be asked for (SimulationOptions' range).
MAX_STEPS = STEPS_RANGE[1]
#: One modifier per muscle group at most.
MAX_CUSTOM = len(JOINTS) * len(ACTIONS) * len(SIDES)
#: A sweep evaluates at most this many listed severities (then bisects).
MAX_SEVERITIES = 21
MAX_SEVERITY_PCT = max(p.max_severity_pct for p in PRESETS.values())

_CORE = AnalysisRequest()
_GAIT = GaitParameters()
_GAINS = ControllerGains()


class _Strict(BaseModel):
    model_config = ConfigDict(strict=True, extra="forbid", allow_inf_nan=False)


def _ranged(core_name: str, unit: str, description: str):
    lo, hi = GAIT_RANGES[core_name]
    return Field(getattr(_GAIT, core_name), ge=lo, le=hi, description=f"{description} ({unit})",
                 json_schema_extra={"unit": unit})


def check_severity(preset: str, severity: float) -> float:
    """Reject a severity beyond the preset's own maximum (the schema bound is the largest of all presets)."""
    limit = PRESETS[preset].max_severity_pct
    if severity > limit:
        raise ValueError(f"must be at most {limit:.1f} % for {preset}, got {severity:g}")
    return severity


class GaitIn(_Strict):
    """The paper's gait parameters (§4.1 normal gait by default)."""

    step_length: float = _ranged("step_length_m", "m", "step length SL, read as step_length_reading says")
    speed: float = _ranged("speed_m_s", "m/s", "torso progression speed Vp")
    clearance: float = _ranged("clearance_m", "m", "peak swing-tip height Hm")
    knee_bias: float = _ranged("knee_bias_rad", "rad", "stance-knee bias σ, negative = hyperextension")
    step_length_reading: Literal[tuple(r.value for r in StepLengthReading)] = Field(
        _GAIT.step_length_reading.value,
        description="foot_separation: SL is the distance between the feet at touchdown; printed: eq. 5 as printed")

    def to_core(self) -> GaitParameters:
        return GaitParameters(self.step_length, self.speed, self.clearance, self.knee_bias,
                              StepLengthReading(self.step_length_reading))


class ModifierIn(_Strict):
    """Weakness and/or saturation of one muscle group; give strength, max_torque_nm or both."""

    joint: Literal[JOINTS] = Field(description="joint of the muscle group")
    action: Literal[ACTIONS] = Field(description="extensor or flexor")
    side: Literal[SIDES] = Field(description="physical leg")
    strength: float | None = Field(None, ge=0, le=1, description="fraction of the commanded torque kept (1)",
                                   json_schema_extra={"unit": "1"})
    max_torque_nm: float | None = Field(None, ge=0, description="cap on the torque magnitude (N m)",
                                        json_schema_extra={"unit": "N m"})

    @model_validator(mode="after")
    def _changes_something(self):
        if self.strength is None and self.max_torque_nm is None:
            raise ValueError("give strength, max_torque_nm or both")
        return self

    def to_core(self) -> MuscleModifier:
        strength = 1.0 if self.strength is None else self.strength
        return MuscleModifier(self.joint, self.action, self.side, strength, self.max_torque_nm)


class PathologyIn(_Strict):
    """A preset at a severity, plus custom muscle modifiers."""

    preset: Literal[tuple(PRESETS)] = Field(_CORE.preset, description="pathology preset (GET /api/presets)")
    severity: float = Field(_CORE.severity_pct, ge=0, le=MAX_SEVERITY_PCT,
                            description="0 = normal, 100 = the paper's case, up to the preset's max_severity_pct (%)",
                            json_schema_extra={"unit": "%"})
    side: Literal[SIDES] = Field(_CORE.side, description="affected leg of a one-sided preset; leg of the cycle")
    custom: list[ModifierIn] = Field(default_factory=list, max_length=MAX_CUSTOM,
                                     description="extra muscle modifiers, applied after the preset's")

    @field_validator("severity")
    @classmethod
    def _within_preset(cls, severity: float, info: ValidationInfo) -> float:
        return check_severity(info.data["preset"], severity) if "preset" in info.data else severity


def _gain(name: str, description: str, size: int | None = None):
    """A gain's field: its default, range and unit from the core (``GAIN_RANGES``, ``GAIN_UNITS``)."""
    lo, hi = GAIN_RANGES[name]
    unit, default = GAIN_UNITS[name], getattr(_GAINS, name)
    if size is None:
        return Field(default, ge=lo, le=hi, description=f"{description} ({unit})", json_schema_extra={"unit": unit})
    item = Annotated[float, Field(ge=lo, le=hi)]
    return Field(list(default), min_length=size, max_length=size, description=f"{description} ({unit}), "
                 f"{size} values in [{lo:g}, {hi:g}]", json_schema_extra={"unit": unit}), list[item]


_ALPHA_FIELD, _ALPHA = _gain("alpha", "decay rates α1..α4 of the modified errors and α5 of the speed error", 5)
_LAM_FIELD, _LAM = _gain("lam", "sliding-surface slopes Λ = diag(λ1..λ4)", 4)


class ControllerIn(_Strict):
    """The sliding-mode controller (paper §3.1; README "Controller law"); defaults: the one set of every preset."""

    law: Literal[LAWS] = Field(_GAINS.law, description="slotine_li or computed_torque (identical when s = 0)")
    alpha: _ALPHA = _ALPHA_FIELD
    lam: _LAM = _LAM_FIELD
    k: float = _gain("k", "switching gain K")
    boundary: float = _gain("boundary", "boundary-layer thickness Φ of sat(s/Φ)")
    kd: float = _gain("kd", "damping of the Slotine–Li law, K_D = kd diag(M)")

    def to_core(self) -> ControllerGains:
        return ControllerGains(alpha=tuple(self.alpha), lam=tuple(self.lam), k=self.k, boundary=self.boundary,
                               law=self.law, kd=self.kd)


class ModelIn(_Strict):
    """The model's assumptions: the stance-foot contact and the controller."""

    contact: Literal[CONTACT_MODELS] = Field(_CORE.contact, description="pinned: the stance foot holds whatever "
                                             "the sign of its reaction (the paper's model; violations reported); "
                                             "unilateral: a negative normal reaction ends the walk")
    controller: ControllerIn = Field(default_factory=ControllerIn)


class _Common(_Strict):
    gait: GaitIn = Field(default_factory=GaitIn)
    model: ModelIn = Field(default_factory=ModelIn)
    reference: str = Field(_CORE.reference, min_length=1, max_length=64, pattern=r"^[A-Za-z0-9_.-]+$",
                           description="human reference dataset id (GET /api/references)")
    hip: Literal[HIP_OPTIONS] = Field(_CORE.hip, description="compare the hip as flexion or thigh inclination "
                                                             "(thigh_inclination: adults only)")
    max_steps: int = Field(_CORE.max_steps, ge=STEPS_RANGE[0], le=MAX_STEPS, description="steps to simulate at most")


class SimulateIn(_Common):
    """POST /api/simulate: every part optional; an empty body is the normal gait."""

    pathology: PathologyIn = Field(default_factory=PathologyIn)

    def to_core(self) -> AnalysisRequest:
        p = self.pathology
        return AnalysisRequest(gait=self.gait.to_core(), preset=p.preset, severity_pct=p.severity, side=p.side,
                               custom=tuple(m.to_core() for m in p.custom), reference=self.reference,
                               hip=self.hip, max_steps=self.max_steps, gains=self.model.controller.to_core(),
                               contact=self.model.contact)


class SweepIn(_Common):
    """POST /api/sweep: one preset at several severities, and the walkable threshold."""

    preset: Literal[tuple(PRESETS)] = Field(description="pathology preset (GET /api/presets)")
    side: Literal[SIDES] = Field(_CORE.side, description="affected leg of a one-sided preset; leg of the cycle")
    severities: list[Annotated[float, Field(ge=0, le=MAX_SEVERITY_PCT)]] = Field(
        min_length=1, max_length=MAX_SEVERITIES,
                                    description="severities to evaluate (%), each within the preset's range",
                                    json_schema_extra={"unit": "%"})

    @field_validator("severities")
    @classmethod
    def _within_preset(cls, severities: list[float], info: ValidationInfo) -> list[float]:
        for value in severities:
            if "preset" in info.data:
                check_severity(info.data["preset"], value)
        return sorted(set(severities))

    def to_core(self) -> AnalysisRequest:
        """The common request; the sweep sets each severity."""
        return AnalysisRequest(gait=self.gait.to_core(), preset=self.preset, side=self.side,
                               reference=self.reference, hip=self.hip, max_steps=self.max_steps,
                               gains=self.model.controller.to_core(), contact=self.model.contact)


#: An atlas in the dashboard has at most this many values per axis (the CLI has no limit).
MAX_ATLAS_VALUES = 21


class AtlasAxisIn(_Strict):
    """One axis of an atlas: ``n`` evenly spaced values from ``lo`` to ``hi``, within the parameter's range."""

    name: Literal[tuple(AXES)] = Field(description="parameter: " + "; ".join(
        f"{name} ({kind.unit}) {kind.description}" for name, kind in AXES.items()))
    lo: float = Field(description="first value (the parameter's unit)")
    hi: float = Field(description="last value, above lo (the parameter's unit)")
    n: int = Field(ge=2, le=MAX_ATLAS_VALUES, description="number of values")

    @model_validator(mode="after")
    def _ordered(self):
        if not self.lo < self.hi:
            raise ValueError(f"lo must be below hi, got {self.lo:g} and {self.hi:g}")
        return self

    def to_core(self) -> Axis:
        return Axis(self.name, self.lo, self.hi, self.n)


class AtlasIn(_Common):
    """POST /api/atlas: one preset over a grid of two parameters (the others as given here)."""

    preset: Literal[tuple(PRESETS)] = Field(description="pathology preset (GET /api/presets)")
    severity: float = Field(_CORE.severity_pct, ge=0, le=MAX_SEVERITY_PCT, json_schema_extra={"unit": "%"},
                            description="severity when it is not an axis (%), within the preset's range")
    side: Literal[SIDES] = Field(_CORE.side, description="affected leg of a one-sided preset; leg of the cycle")
    x: AtlasAxisIn = Field(description="the first axis (columns of the map)")
    y: AtlasAxisIn = Field(description="the second axis (rows of the map), another parameter than x")

    @field_validator("severity")
    @classmethod
    def _severity_within_preset(cls, severity: float, info: ValidationInfo) -> float:
        return check_severity(info.data["preset"], severity) if "preset" in info.data else severity

    @field_validator("x", "y")
    @classmethod
    def _axis_within_range(cls, axis: AtlasAxisIn, info: ValidationInfo) -> AtlasAxisIn:
        if "preset" in info.data:
            lo, hi = axis_range(axis.name, info.data["preset"])
            if axis.lo < lo or axis.hi > hi:
                raise ValueError(f"{axis.name} must lie in [{lo:g}, {hi:g}] {AXES[axis.name].unit}, "
                                 f"got [{axis.lo:g}, {axis.hi:g}]")
        if info.field_name == "y" and "x" in info.data and info.data["x"].name == axis.name:
            raise ValueError(f"y must vary another parameter than x ({axis.name})")
        return axis

    def to_core(self) -> tuple[AnalysisRequest, Axis, Axis]:
        """The base request (axes applied per cell) and the two axes."""
        base = AnalysisRequest(gait=self.gait.to_core(), preset=self.preset, severity_pct=self.severity,
                               side=self.side, reference=self.reference, hip=self.hip, max_steps=self.max_steps,
                               gains=self.model.controller.to_core(), contact=self.model.contact)
        return base, self.x.to_core(), self.y.to_core()


#: Longest column accepted by the schema; the core then requires 101 or 51 rows and names the column.
MAX_MEASURED_ROWS = 1000
_Column = list[float | None]


def _measured_column(description: str, unit: str, required: bool = True):
    return Field(... if required else None, max_length=MAX_MEASURED_ROWS, description=f"{description} ({unit})",
                 json_schema_extra={"unit": unit})


class CurvesIn(_Strict):
    """One averaged measured cycle, the CSV's columns (README, "A measured gait"); null = an empty cell."""

    percent: _Column = _measured_column("0…100 of the cycle on 101 rows (1 % apart) or 51 rows (2 % apart)", "%")
    hip_flexion_deg: _Column = _measured_column("hip flexion, + flexion", "deg")
    knee_flexion_deg: _Column = _measured_column("knee flexion, + flexion", "deg")
    ankle_dorsiflexion_deg: _Column = _measured_column("ankle dorsiflexion, + dorsiflexion", "deg")
    hip_moment_nm_kg: _Column | None = _measured_column("internal hip moment, + extensor", "N m/kg", False)
    knee_moment_nm_kg: _Column | None = _measured_column("internal knee moment, + extensor", "N m/kg", False)
    ankle_moment_nm_kg: _Column | None = _measured_column("internal ankle moment, + plantarflexor", "N m/kg", False)

    def to_core(self) -> MeasuredCycle:
        """The validated :class:`~pathogait.clinical.measured.MeasuredCycle`; a cycle the core rejects is an
        input error naming ``curves.<column>`` and the row."""
        try:
            return measured_cycle(self.model_dump(exclude_none=True))
        except PathogaitError as exc:
            raise InputError(exc.field, exc.detail) from exc


class ScoreIn(_Strict):
    """POST /api/score: a measured cycle scored against a human reference like a simulation."""

    curves: CurvesIn
    reference: str = _Common.model_fields["reference"]
    hip: Literal[HIP_OPTIONS] = _Common.model_fields["hip"]


class FitIn(_Strict):
    """POST /api/fit: the closest simulated severity of every preset to a measured cycle."""

    curves: CurvesIn
    side: Literal[SIDES] = Field(_CORE.side, description="the measured leg, simulated as the affected one")
