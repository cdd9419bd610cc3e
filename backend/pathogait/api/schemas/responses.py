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


class AtlasAxisRangeOut(BaseModel):
    name: str
    unit: str
    description: str
    lo: float = Field(description="smallest value accepted")
    hi: float = Field(description="largest value accepted")


class AtlasAxisOut(BaseModel):
    name: str
    lo: float
    hi: float
    n: int
    unit: str
    values: list[float]


class AtlasCellOut(BaseModel):
    """One cell (the columns of :data:`pathogait.analysis.atlas.MEASURES`; the two axis values by name)."""

    model_config = ConfigDict(extra="allow")
    ix: int
    iy: int
    status: str = Field(description="simulation status, timeout, or undefined (the analysis is not defined)")
    walking: bool
    cause: str | None = Field(description="failure cause (fall-hip, flight, ...), or the undefined field")
    failure_step: int | None
    steps: int = Field(description="completed steps")
    step_time_s: float | None
    sagittal_gps_deg: float | None = Field(description="sagittal GPS against the human reference (deg)")
    sagittal_gps_normal_deg: float | None = Field(description="sagittal GPS against the model's normal gait (deg)")
    min_normal_force_n: float | None = Field(description="smallest normal ground reaction, completed steps (N)")
    message: str


class AtlasOut(BaseModel):
    id: str
    state: Literal["running", "done", "cancelled", "timeout", "error"]
    message: str
    input: dict[str, Any]
    x: AtlasAxisOut
    y: AtlasAxisOut
    total: int
    done: int
    elapsed_s: float
    since: int
    cells: list[AtlasCellOut] = Field(description="cells from index since on, in finishing order; also "
                                                  "gvs_normal_<joint>_deg, effort_<joint>_nms, effort_total_nms")
    boundary: list[dict[str, float]] | None = Field(description="walkable boundary segments {x0, y0, x1, y1} "
                                                                "once the job has ended")


class HealthOut(BaseModel):
    status: Literal["ok"] = "ok"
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


class SweepPointOut(BaseModel):
    severity_pct: float
    status: Literal[STATUSES]
    message: str
    walking: bool
    sagittal_gps_deg: float | None
    effort_abs_impulse_nms: dict[str, float] | None = Field(description="∫|τ| dt per joint and total (N m s)")
    step_time_s: float | None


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
    summary: SweepPointOut = Field(description="what a sweep reports of this analysis (analysis.sweep.summarise)")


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


class ScoreOut(BaseModel):
    """A measured cycle scored like a simulation (same shapes as a simulation's ``comparison``)."""

    reference: dict[str, Any] = Field(description="angles against the reference: GVS, sagittal GPS, phases")
    reference_moments: dict[str, Any] | None = Field(description="moments (N m/kg) against the reference's")
    percentile: dict[str, Any] | None = Field(description="sagittal GPS among the reference's adults")


class FitEvaluationOut(BaseModel):
    severity_pct: float
    distance_deg: float | None = Field(description="sagittal GPS to the measured angles; null: does not walk")


class FitRowOut(BaseModel):
    rank: int
    preset: str
    title: str
    severity_pct: float | None = Field(description="closest severity (%); null for normal or if none walks")
    distance_deg: float | None = Field(description="sagittal GPS between its cycle and the measured one (deg)")
    walking_between_pct: list[float] | None = Field(description="lowest and highest severity seen walking")
    evaluated: int = Field(description="severities simulated")
    complete: bool = Field(description="false if the time limit stopped this preset's search")
    evaluations: list[FitEvaluationOut]


class FitOut(BaseModel):
    side: str
    ranking: list[FitRowOut] = Field(description="closest preset first; presets that never walk last")
    ties: list[str] = Field(description="presets not told apart from the closest (within tie_deg)")
    tie_deg: float = Field(description="SD of healthy adults' leave-one-out sagittal GPS (deg)")
    complete: bool
    note: str
