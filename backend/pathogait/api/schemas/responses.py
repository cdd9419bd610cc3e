"""Response bodies, for the OpenAPI description (simulation bodies are sent as the core produced them)."""

from __future__ import annotations

from typing import Any, Literal

from pydantic import BaseModel, ConfigDict, Field

from pathogait.engine.results import Status

#: Statuses of a simulation: the simulator's, and the server's wall-clock limit.
TIMEOUT = "timeout"
STATUSES = tuple(s.value for s in Status) + (TIMEOUT,)


class FieldError(BaseModel):
    field: str = Field(description="dotted path into the body, or the query/path parameter's name")
    message: str


class ErrorOut(BaseModel):
    """The body of every error response."""

    ok: Literal[False] = False
    status: int = Field(description="the HTTP status code")
    error: str = Field(description="machine-readable code: invalid_input, overloaded, worker_died, not_found, ...")
    message: str
    errors: list[FieldError] = Field(description="the offending fields (empty if none)")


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


class ReferenceSummaryOut(BaseModel):
    id: str
    title: str
    group: str
    population: str
    condition: str
    n: int = Field(description="subjects")
    quantities: list[str]
    joints: list[str]
    hip: list[str] = Field(description="hip options available")
    sides: list[str] = Field(description="side options available")
    per_subject: bool


class CurveOut(BaseModel):
    unit: str
    convention: str
    mean: list[float | None] = Field(description="101 samples at 0..100 % of the cycle; null where no data")
    sd: list[float | None] = Field(description="between-subject SD (ddof 1)")
    n: list[int] = Field(description="subjects contributing to each sample")


class ReferenceOut(BaseModel):
    id: str
    title: str
    group: str
    population: str
    condition: str
    description: str
    n: int
    source: str = Field(description="citation (provenance: data/PROVENANCE.md)")
    licence: str
    side: str
    hip: str
    percent: list[float]
    subjects: int = Field(description="per-subject curves available (0 if none)")
    curves: dict[str, dict[str, CurveOut]] = Field(description="quantity → joint → curve")


class SimulateOut(BaseModel):
    """Main keys of a simulation (see README): more keys are present, as pathogait.analysis.analyse returns."""

    model_config = ConfigDict(extra="allow")

    status: Literal[STATUSES]
    message: str
    input: dict[str, Any] = Field(description="the full canonical input the result depends on")
    cycle: dict[str, Any] | None = Field(description="both legs' angles (deg) and moments (N m) on 0..100 %")
    phases: dict[str, Any] | None
    spatiotemporal: dict[str, Any] | None
    comparison: dict[str, Any] | None = Field(description="against the reference and the model's normal gait")
    effort: dict[str, Any] | None
    steps: list[dict[str, Any]] = Field(description="per-step summaries")


class SweepPointOut(BaseModel):
    severity_pct: float
    status: Literal[STATUSES]
    message: str
    walking: bool
    sagittal_gps_deg: float | None
    effort_abs_impulse_nms: dict[str, float] | None = Field(description="∫|τ| dt per joint and total (N m s)")
    step_time_s: float | None


class ThresholdOut(BaseModel):
    walkable_up_to_pct: float | None = Field(description="largest severity found walking (None: not even 0 %)")
    fails_at_pct: float | None = Field(description="smallest severity found not walking (None: walks at max)")
    tolerance_pct: float
    monotone: bool = Field(description="whether the listed severities agree with a single threshold")
    probes: list[SweepPointOut] = Field(description="the bisection's extra evaluations")


class SweepOut(BaseModel):
    input: dict[str, Any]
    preset: str
    side: str
    points: list[SweepPointOut]
    threshold: ThresholdOut
