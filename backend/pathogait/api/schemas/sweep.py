"""POST /api/sweep: what a sweep reports of each analysis, and the walkable threshold it bisects."""

from __future__ import annotations

from typing import Literal

from pydantic import Field

from pathogait.api.schemas.base import STATUSES, StrictOut
from pathogait.api.schemas.inputs import SweepInputOut


class SweepPointOut(StrictOut):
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


class ThresholdOut(StrictOut):
    walkable_up_to_pct: float | None = Field(description="largest severity found walking (None: not even 0 %)")
    fails_at_pct: float | None = Field(description="smallest severity found not walking (None: walks at max)")
    tolerance_pct: float
    monotone: bool = Field(description="whether the listed severities agree with a single threshold")
    probes: list[SweepPointOut] = Field(description="the bisection's extra evaluations")


class SweepOut(StrictOut):
    input: SweepInputOut
    preset: str
    side: str
    points: list[SweepPointOut]
    threshold: ThresholdOut
