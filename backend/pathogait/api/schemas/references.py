"""The human reference datasets: GET /api/references, /api/references/{id}, and a result's ``reference_curves``."""

from __future__ import annotations

from pydantic import BaseModel, ConfigDict, Field

from pathogait.api.schemas.base import StrictOut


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


class ReferenceCurveOut(StrictOut):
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
