"""Curves scored against the human reference and the model's normal gait (GVS, GPS, phases, percentile)."""

from __future__ import annotations

from pydantic import Field

from pathogait.api.schemas.base import StrictOut


class PhaseDeviationOut(StrictOut):
    start: float
    end: float
    mean_deviation: float | None
    mean_deviation_sd: float | None


class JointScoresOut(StrictOut):
    samples: int
    gvs: float | None
    correlation: float | None
    timing_shift_percent: float | None
    within_1sd_percent: float | None
    phases: dict[str, PhaseDeviationOut]


class CurveComparisonOut(StrictOut):
    joints: dict[str, JointScoresOut]
    sagittal_gps: float | None
    notes: list[str] = Field(description="what could not be computed (reported as null) and why")


class ReferenceLabelOut(StrictOut):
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


class PercentileOut(StrictOut):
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


class ComparisonOut(StrictOut):
    reference: ReferenceComparisonOut
    reference_moments: ReferenceComparisonOut
    model_normal: CurveComparisonOut | None = Field(description="null if the model's normal gait does not walk")
    model_normal_moments: CurveComparisonOut | None
    percentile: PercentileOut | None = Field(description="null for children or a null sagittal GPS")
