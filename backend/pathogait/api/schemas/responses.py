"""Response bodies: what openapi.json declares comes back (simulation bodies are encoded in the workers as the
core produced them; the tests validate them against these models)."""

from __future__ import annotations

from typing import Literal

from pydantic import BaseModel, ConfigDict, Field, create_model

from pathogait.clinical.phases import RANCHO_PHASES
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
    id: str | None = Field(description="of a 500: the id under which the server logged the error")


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


class _Out(BaseModel):
    """A response part: every key declared (an undeclared one fails validation)."""

    model_config = ConfigDict(extra="forbid")


class GaitOut(_Out):
    step_length_m: float
    speed_m_s: float
    clearance_m: float
    knee_bias_rad: float
    step_length_reading: str
    touchdown_separation_m: float = Field(description="distance between the feet at touchdown (m)")
    parabola_c1_per_m: float = Field(description="swing-tip parabola coefficient c1 (1/m)")


class ModifierOut(_Out):
    joint: str
    action: str
    side: str
    strength: float = Field(description="fraction of the commanded torque kept")
    max_torque_nm: float | None = Field(description="cap on the torque magnitude (N m), null if none")


class GainsOut(_Out):
    law: str
    alpha: list[float]
    lam: list[float]
    k: float
    boundary: float
    kd: float


class ModelOut(_Out):
    contact: str = Field(description="contact model of the stance foot")
    controller: GainsOut


class _InputCommon(_Out):
    gait: GaitOut
    preset: str
    side: str
    custom: list[ModifierOut]
    reference: str
    hip: str
    max_steps: int
    gains: GainsOut | None = Field(None, description="controller gains (older layout; see model)")
    model: ModelOut | None = Field(None, description="contact model and controller")


class InputOut(_InputCommon):
    """The canonical request (defaults filled in): what the result depends on, and its cache key."""

    severity_pct: float


class PathologyOut(_Out):
    modifiers: list[ModifierOut]
    knee_bias_rad: dict[str, float] = Field(description="physical leg → stance-knee bias σ (rad) it walks with")


class FailureOut(_Out):
    cause: str = Field(description="machine-readable: fall-hip, fall-torso, strike-behind, scuff, flight, ...")
    step: int
    time_s: float
    message: str


class StepOut(_Out):
    index: int
    stance_side: str
    duration_s: float
    step_length_m: float
    speed_m_s: float
    impulse_ns: list[float] = Field(description="ground impulse on the landing tip (tangential, normal), N s")
    trailing_lift_off_m_s: float
    energy_before_j: float
    energy_after_j: float
    max_tracking_error: list[float]
    peak_torque_nm: list[float]
    min_normal_force_n: float
    max_friction_ratio: float


class NormalOut(_Out):
    status: Literal[STATUSES]
    message: str


class CurvesOut(_Out):
    """The six clinical curves of a leg, 101 samples over 0..100 % of its cycle."""

    hip_flexion_deg: list[float]
    knee_flexion_deg: list[float]
    ankle_dorsiflexion_deg: list[float]
    hip_moment_nm: list[float]
    knee_moment_nm: list[float]
    ankle_moment_nm: list[float]


class LegCurvesOut(CurvesOut):
    toe_off_pct: float


class CycleOut(CurvesOut):
    percent: list[float]
    side: str = Field(description="the leg of the curves at this level")
    legs: dict[str, LegCurvesOut] = Field(description="both legs' cycles")
    normal: dict[str, LegCurvesOut] | None = Field(description="the model's normal gait, null if it does not walk")
    events_pct: dict[str, float]


class PlacedPhaseOut(_Out):
    name: str
    start_pct: float
    end_pct: float = Field(description="equal to start_pct for an empty phase (clinical.phases)")


class PhasesOut(_Out):
    standard: list[PlacedPhaseOut]
    model: list[PlacedPhaseOut] = Field(description="placed from the model's events")
    model_toe_off_pct: float
    human_toe_off_pct: float


class SpatiotemporalOut(_Out):
    step_time_s: float
    stance_step_time_s: float
    swing_step_time_s: float
    stride_time_s: float
    cadence_steps_per_min: float
    step_length_m: float
    stride_length_m: float
    speed_m_s: float
    stance_pct: float


class EffortOut(_Out):
    """Effort over a window; null over an empty phase."""

    rms_nm: float | None
    abs_impulse_nms: float | None
    positive_work_j: float | None
    negative_work_j: float | None


JointEffortOut = create_model(
    "JointEffortOut", __base__=_Out,
    cycle=(EffortOut, ...), change_from_normal_pct=(float | None, ...),
    **{name: (EffortOut, ...) for name in RANCHO_PHASES})


class PhaseDeviationOut(_Out):
    start: float
    end: float
    mean_deviation: float | None
    mean_deviation_sd: float | None


class JointScoresOut(_Out):
    samples: int
    gvs: float | None
    correlation: float | None
    timing_shift_percent: float | None
    within_1sd_percent: float | None
    phases: dict[str, PhaseDeviationOut]


class CurveComparisonOut(_Out):
    joints: dict[str, JointScoresOut]
    sagittal_gps: float | None
    notes: list[str] = Field(description="what could not be computed (reported as null) and why")


class ReferenceLabelOut(_Out):
    id: str
    title: str
    group: str
    population: str
    side: str
    hip: str


class ReferenceComparisonOut(CurveComparisonOut):
    reference: ReferenceLabelOut
    quantity: str
    units: dict[str, str]
    conventions: dict[str, str]


class PercentileOut(_Out):
    score: float
    percentile: float
    z: float
    normal_mean: float
    normal_sd: float
    n_normal: int
    n_excluded: int
    quantity: str
    joints: list[str]
    method: str


class ComparisonOut(_Out):
    reference: ReferenceComparisonOut
    reference_moments: ReferenceComparisonOut
    model_normal: CurveComparisonOut | None = Field(description="null if the model's normal gait does not walk")
    model_normal_moments: CurveComparisonOut | None
    percentile: PercentileOut | None = Field(description="null for children or a null sagittal GPS")


class PointPathOut(_Out):
    x: list[float]
    y: list[float]


class StickFigureOut(_Out):
    percent: list[float]
    stance_side: list[str]
    points: dict[str, PointPathOut]


class ReferenceCurveOut(_Out):
    mean: list[float | None]
    sd: list[float | None]
    unit: str
    convention: str


class ReferenceCurvesOut(BaseModel):
    """The reference's labels, and per quantity (angle, moment, power…) its curves by joint."""

    model_config = ConfigDict(extra="allow")
    __pydantic_extra__: dict[str, dict[str, ReferenceCurveOut]]

    id: str
    title: str
    group: str
    population: str
    n: int


class FirstViolationOut(_Out):
    step: int
    time_s: float


class ContactOut(_Out):
    """How the walk used the ground (present when the contact model reports it)."""

    model: str
    violated: bool
    min_normal_force_n: float | None = Field(description="smallest normal reaction (N); null: nothing simulated")
    negative_normal_share_pct: float | None = Field(description="share of stance time pulled (%)")
    first_violation: FirstViolationOut | None
    max_friction_ratio: float | None = Field(description="largest |Fx/Fy| where the ground pushes")
    friction_above_1_share_pct: float | None = Field(description="share of stance time with |Fx/Fy| > 1 (%)")


class SweepPointOut(_Out):
    severity_pct: float
    status: Literal[STATUSES]
    message: str
    walking: bool
    sagittal_gps_deg: float | None
    gvs_normal_deg: dict[str, float | None] | None = Field(description="GVS per joint against the model's "
                                                                       "normal gait (deg)")
    effort_abs_impulse_nms: dict[str, float | None] | None = Field(description="∫|τ| dt per joint and total "
                                                                               "(N m s)")
    effort_change_pct: dict[str, float | None] | None = Field(description="its change from the model's normal "
                                                                          "gait per joint and total (%)")
    step_time_s: float | None


class GroundReactionOut(_Out):
    """The stance foot's reaction over the walk (at most 600 samples, the smallest normal force kept)."""

    time_s: list[float]
    step: list[int]
    normal_n: list[float]
    tangential_n: list[float]


class TimelineOut(_Out):
    """A walk that did not keep walking, up to its end: the plotted leg's curves and the stick figure."""

    time_s: list[float]
    step: list[int]
    stance_side: list[str]
    hip_flexion_deg: list[float]
    knee_flexion_deg: list[float]
    ankle_dorsiflexion_deg: list[float]
    hip_moment_nm: list[float]
    knee_moment_nm: list[float]
    ankle_moment_nm: list[float]
    points: dict[str, PointPathOut]
    failure_time_s: float


class SimulateOut(_Out):
    """One analysis (pathogait.analysis.analyse), or what a simulation stopped at the time limit reports.

    A part the analysis could not compute for this request is null, with the reason in ``message``,
    ``cycle_note``, ``pathology_note`` or the comparison's ``notes``.
    """

    input: InputOut
    preset: str
    severity_pct: float
    pathology: PathologyOut | None = Field(description="null if the preset is not defined at these gait "
                                                       "parameters (see pathology_note)")
    pathology_note: str | None
    status: Literal[STATUSES]
    message: str
    converged: bool
    period_steps: int | None
    failure: FailureOut | None
    gait: GaitOut | None = Field(description="the gait parameters walked (null for a timeout)")
    step_period_s: float | None
    cadence_steps_per_min: float | None
    speed_m_s: float | None
    step_length_m: float | None
    steps: list[StepOut] = Field(description="per-step summaries")
    normal: NormalOut | None = Field(description="the model's normal gait at these parameters (null: timeout)")
    cycle: CycleOut | None = Field(description="both legs' angles (deg) and moments (N m) on 0..100 %")
    cycle_note: str | None
    phases: PhasesOut | None
    spatiotemporal: SpatiotemporalOut | None
    effort: dict[str, dict[str, JointEffortOut]] | None = Field(description="leg → joint → window → effort")
    comparison: ComparisonOut | None = Field(description="against the reference and the model's normal gait")
    stick_figure: StickFigureOut | None
    reference_curves: ReferenceCurvesOut | None = Field(None, description="the human reference's curves; absent from the lean answer (?detail=full, or GET /api/references/{id})")
    contact: ContactOut | None = Field(None, description="what the ground did (null: nothing simulated)")
    ground_reaction: GroundReactionOut | None = Field(None, description="the stance foot's reaction over the walk")
    timeline: TimelineOut | None = Field(None, description="a walk that failed, on a time axis up to the failure")
    summary: SweepPointOut = Field(description="what a sweep reports of this analysis (analysis.sweep.summarise)")


class ThresholdOut(_Out):
    walkable_up_to_pct: float | None = Field(description="largest severity found walking (None: not even 0 %)")
    fails_at_pct: float | None = Field(description="smallest severity found not walking (None: walks at max)")
    tolerance_pct: float
    monotone: bool = Field(description="whether the listed severities agree with a single threshold")
    probes: list[SweepPointOut] = Field(description="the bisection's extra evaluations")


class SweepInputOut(_InputCommon):
    """The canonical sweep request: the common request and the severities (%)."""

    severities: list[float]


class SweepOut(_Out):
    input: SweepInputOut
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

    reference: ReferenceComparisonOut = Field(description="angles against the reference: GVS, sagittal GPS, "
                                                          "phases")
    reference_moments: ReferenceComparisonOut | None = Field(description="moments (N m/kg) against the "
                                                                          "reference's")
    percentile: PercentileOut | None = Field(description="sagittal GPS among the reference's adults")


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


class AtlasAxisInputOut(_Out):
    name: str
    lo: float
    hi: float
    n: int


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


class AtlasInputOut(InputOut):
    """The canonical atlas request (its cache key and resume check): the base request and both axes."""

    x: AtlasAxisInputOut
    y: AtlasAxisInputOut


class AtlasOut(BaseModel):
    id: str
    state: Literal["running", "done", "cancelled", "timeout", "error"]
    message: str
    input: AtlasInputOut = Field(description="the canonical atlas: the base request and the two axes")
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
