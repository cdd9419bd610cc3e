"""A walk's gait cycle as a gait lab reports it: curves, phases, spatiotemporal parameters, effort."""

from __future__ import annotations

from pydantic import Field, create_model

from pathogait.api.schemas.base import StrictOut
from pathogait.clinical.cycle import ANGLES, MOMENTS
from pathogait.clinical.phases import RANCHO_PHASES

#: The six clinical curves of a leg as fields (clinical.cycle's names; angles in deg, moments in N m).
CURVE_FIELDS = {key: (list[float], ...) for key in ANGLES + MOMENTS}

CurvesOut = create_model(
    "CurvesOut", __base__=StrictOut, __doc__="The six clinical curves of a leg, 101 samples over 0..100 % of its cycle.",
    **CURVE_FIELDS)


class LegCurvesOut(CurvesOut):
    toe_off_pct: float


class CycleOut(CurvesOut):
    percent: list[float]
    side: str = Field(description="the leg of the curves at this level")
    legs: dict[str, LegCurvesOut] = Field(description="both legs' cycles")
    normal: dict[str, LegCurvesOut] | None = Field(description="the model's normal gait, null if it does not walk")
    events_pct: dict[str, float]


class PlacedPhaseOut(StrictOut):
    name: str
    start_pct: float
    end_pct: float = Field(description="equal to start_pct for an empty phase (clinical.phases)")


class PhasesOut(StrictOut):
    standard: list[PlacedPhaseOut]
    model: list[PlacedPhaseOut] = Field(description="placed from the model's events")
    model_toe_off_pct: float
    human_toe_off_pct: float


class SpatiotemporalOut(StrictOut):
    step_time_s: float
    stance_step_time_s: float
    swing_step_time_s: float
    stride_time_s: float
    cadence_steps_per_min: float
    step_length_m: float
    stride_length_m: float
    speed_m_s: float
    stance_pct: float


class EffortOut(StrictOut):
    """Effort over a window; null over an empty phase."""

    rms_nm: float | None
    abs_impulse_nms: float | None
    positive_work_j: float | None
    negative_work_j: float | None


JointEffortOut = create_model(
    "JointEffortOut", __base__=StrictOut,
    cycle=(EffortOut, ...), change_from_normal_pct=(float | None, ...),
    **{name: (EffortOut, ...) for name in RANCHO_PHASES})
