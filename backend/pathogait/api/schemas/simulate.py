"""POST /api/simulate: one analysis (simulation bodies are encoded in the workers as the core produced them;
the tests validate them against these models)."""

from __future__ import annotations

from typing import Literal

from pydantic import Field, create_model

from pathogait.api.schemas.base import STATUSES, StrictOut
from pathogait.api.schemas.comparison import ComparisonOut
from pathogait.api.schemas.cycle import CURVE_FIELDS, CycleOut, JointEffortOut, PhasesOut, SpatiotemporalOut
from pathogait.api.schemas.inputs import GaitOut, InputOut, ModifierOut
from pathogait.api.schemas.references import ReferenceCurvesOut
from pathogait.api.schemas.sweep import SweepPointOut


class PathologyOut(StrictOut):
    modifiers: list[ModifierOut]
    knee_bias_rad: dict[str, float] = Field(description="physical leg → stance-knee bias σ (rad) it walks with")


class FailureOut(StrictOut):
    cause: str = Field(description="machine-readable: fall-hip, fall-torso, strike-behind, scuff, flight, ...")
    step: int
    time_s: float
    message: str


class StepOut(StrictOut):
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


class NormalOut(StrictOut):
    status: Literal[STATUSES]
    message: str


class PointPathOut(StrictOut):
    x: list[float]
    y: list[float]


class StickFigureOut(StrictOut):
    percent: list[float]
    stance_side: list[str]
    points: dict[str, PointPathOut]


class FirstViolationOut(StrictOut):
    step: int
    time_s: float


class ContactOut(StrictOut):
    """How the walk used the ground (present when the contact model reports it)."""

    model: str
    violated: bool
    min_normal_force_n: float | None = Field(description="smallest normal reaction (N); null: nothing simulated")
    negative_normal_share_pct: float | None = Field(description="share of stance time pulled (%)")
    first_violation: FirstViolationOut | None
    max_friction_ratio: float | None = Field(description="largest |Fx/Fy| where the ground pushes")
    friction_above_1_share_pct: float | None = Field(description="share of stance time with |Fx/Fy| > 1 (%)")


class GroundReactionOut(StrictOut):
    """The stance foot's reaction over the walk (at most 600 samples, the smallest normal force kept)."""

    time_s: list[float]
    step: list[int]
    normal_n: list[float]
    tangential_n: list[float]


TimelineOut = create_model(
    "TimelineOut", __base__=StrictOut,
    __doc__="A walk that did not keep walking, up to its end: the plotted leg's curves and the stick figure.",
    time_s=(list[float], ...), step=(list[int], ...), stance_side=(list[str], ...), **CURVE_FIELDS,
    points=(dict[str, PointPathOut], ...), failure_time_s=(float, ...))


class SimulateOut(StrictOut):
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
