"""A measured gait: POST /api/score (scored like a simulation) and POST /api/fit (the closest simulated pathology)."""

from __future__ import annotations

from pydantic import BaseModel, Field

from pathogait.api.schemas.comparison import PercentileOut, ReferenceComparisonOut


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
