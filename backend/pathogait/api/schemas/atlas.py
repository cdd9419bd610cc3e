"""POST/GET /api/atlas: a preset over a grid of two parameters, its axes and cells."""

from __future__ import annotations

from typing import Literal

from pydantic import BaseModel, ConfigDict, Field

from pathogait.api.schemas.inputs import AtlasInputOut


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
