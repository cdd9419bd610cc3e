"""GET /api/health, /api/meta and /api/presets: the server's state and what a request accepts."""

from __future__ import annotations

from typing import Literal

from pydantic import BaseModel, Field


class HealthOut(BaseModel):
    status: Literal["ok", "warming"] = Field(
        description="warming: the workers are building the compiled kernels (first start only); simulations wait")
    version: str
    workers: int = Field(description="simulation worker processes")
    busy: int = Field(description="workers running a simulation")
    admitted: int = Field(description="requests running or queued in the pool")
    capacity: int = Field(description="requests the pool admits before answering 503")
    workers_replaced: int = Field(description="workers replaced after a timeout or a crash")
    cache_entries: int
    cache_hits: int
    cache_misses: int


class PresetOut(BaseModel):
    name: str
    title: str
    description: str
    paper_section: str
    affected_side: str = Field(description="'both', or 'one' (the request's side; default right)")
    default_severity_pct: float
    max_severity_pct: float
    parameters: str = Field(description="what 100 % severity sets")


class ChoiceOut(BaseModel):
    value: str = Field(description="the value a request sends")
    label: str = Field(description="how the dashboard names it")


class NumberFieldOut(BaseModel):
    name: str = Field(description="the request field")
    label: str
    unit: str
    min: int | float | None = Field(description="smallest accepted value (None: unbounded)")
    max: int | float | None = Field(description="largest accepted value (None: unbounded)")
    step: int | float = Field(description="the dashboard's input step")
    default: int | float | None = Field(description="the value an omitted field takes (None: no default)")
    description: str


class PhaseOut(BaseModel):
    name: str
    long_name: str
    start_pct: float
    end_pct: float


class MetaOut(BaseModel):
    """What a client needs to build valid requests: every range, default, limit and vocabulary of the API."""

    gait: list[NumberFieldOut] = Field(description="POST /api/simulate's gait fields")
    step_length_readings: list[ChoiceOut]
    default_step_length_reading: str
    max_steps: NumberFieldOut
    severity: NumberFieldOut = Field(description="the bound of every preset (each has its own max_severity_pct)")
    paper_severity_pct: float = Field(description="the severity of the paper's case (0 % is the normal gait)")
    default_preset: str
    sides: list[ChoiceOut] = Field(description="the physical legs")
    default_side: str
    joints: list[str]
    actions: list[str] = Field(description="muscle actions of a custom modifier")
    modifier_kinds: list[NumberFieldOut] = Field(description="what a custom modifier sets (give one or both)")
    max_custom: int = Field(description="custom modifiers per request at most")
    max_sweep_severities: int = Field(description="severities per POST /api/sweep at most")
    sweep_tolerance_pct: float = Field(description="the sweep's bisection tolerance (%)")
    hip_options: list[ChoiceOut]
    default_hip: str
    default_reference: str
    phases: list[PhaseOut] = Field(description="Rancho Los Amigos phases, human standard (% of the cycle)")
    human_toe_off_pct: float
