"""Walkability atlas: a preset over a grid of two parameters, one analysis per cell, and the walkable boundary.

The axes are any two of :data:`AXES` (the others stay as in the base request); each axis' range is the one
source of that range: severity from the preset (``Preset.max_severity_pct``), the gait parameters from
``GAIT_RANGES``, Λ and K from ``GAIN_RANGES``. Each cell is the analysis of :func:`~pathogait.analysis.analyse`
summarised by :func:`~pathogait.analysis.sweep.summarise` plus what a map needs (:func:`cell_summary`).

Walkable boundary (:func:`walkable_boundary`): the edges shared by two grid neighbours (left/right or
below/above) of which one walks and the other fell or failed; a cell without a walk (timeout, undefined)
draws no edge. An edge lies half-way between the two cell centres and spans the cell in the other axis.
"""

from __future__ import annotations

from dataclasses import dataclass, replace
from pathlib import Path
from typing import Callable, Sequence

import numpy as np
import pandas as pd

from pathogait.analysis.analyse import analyse
from pathogait.analysis.request import AnalysisRequest
from pathogait.analysis.sweep import summarise
from pathogait.clinical.presets import PRESETS
from pathogait.control.constraints import GAIT_RANGES
from pathogait.control.sliding_mode import GAIN_RANGES
from pathogait.engine.results import WALKING_STATUSES, Status
from pathogait.errors import PathogaitError
from pathogait.vocabulary import JOINTS

Evaluate = Callable[[list[AnalysisRequest]], list[dict]]


@dataclass(frozen=True)
class AxisKind:
    """What an axis varies: its unit, description and where its range is defined."""

    unit: str
    description: str
    source: str  # "preset" | a GaitParameters field | a ControllerGains field


AXES = {
    "severity": AxisKind("%", "pathology severity (0 normal, 100 the paper's case)", "preset"),
    "step_length": AxisKind("m", "step length SL", "step_length_m"),
    "speed": AxisKind("m/s", "torso progression speed Vp", "speed_m_s"),
    "clearance": AxisKind("m", "peak swing-tip height Hm", "clearance_m"),
    "knee_bias": AxisKind("rad", "stance-knee bias σ", "knee_bias_rad"),
    "lam": AxisKind("1/s", "sliding-surface slope Λ = λ I of the controller", "lam"),
    "k": AxisKind("rad/s²", "switching gain K of the controller", "k"),
}
#: Statuses that count as "not walking" for the boundary (a timeout or an undefined cell says nothing).
NOT_WALKING = (Status.FELL.value, Status.FAILED.value)
#: Status of a cell whose analysis is not defined (see :func:`undefined_cell`).
UNDEFINED = "undefined"
#: Decimals kept of each axis value (so that 0.1 + 0.2 is 0.3 in the requests, the cache keys and the URL).
VALUE_DECIMALS = 10


def axis_range(name: str, preset: str) -> tuple[float, float]:
    """The inclusive range of axis ``name`` for ``preset`` (unit: ``AXES[name].unit``)."""
    if name not in AXES:
        raise PathogaitError("axis", f"unknown axis {name!r}; available: {', '.join(AXES)}")
    source = AXES[name].source
    if source == "preset":
        return 0.0, float(PRESETS[preset].max_severity_pct)
    return tuple(map(float, (GAIT_RANGES.get(source) or GAIN_RANGES[source])))


@dataclass(frozen=True)
class Axis:
    """``n`` evenly spaced values of parameter ``name`` from ``lo`` to ``hi`` (both included; n ≥ 2)."""

    name: str
    lo: float
    hi: float
    n: int

    def __post_init__(self) -> None:
        if self.name not in AXES:
            raise PathogaitError("axis", f"unknown axis {self.name!r}; available: {', '.join(AXES)}")
        if not (isinstance(self.n, int) and self.n >= 2):
            raise PathogaitError(f"{self.name}.n", f"need at least 2 values, got {self.n!r}")
        if not (np.isfinite(self.lo) and np.isfinite(self.hi) and self.lo < self.hi):
            raise PathogaitError(f"{self.name}.lo", f"need finite lo < hi, got {self.lo!r}, {self.hi!r}")

    @property
    def values(self) -> list[float]:
        return [round(float(v), VALUE_DECIMALS) for v in np.linspace(self.lo, self.hi, self.n)]

    def check(self, preset: str) -> None:
        """Raise PathogaitError unless the axis lies within its range for ``preset``."""
        lo, hi = axis_range(self.name, preset)
        if self.lo < lo or self.hi > hi:
            raise PathogaitError(f"{self.name}", f"must lie in [{lo:g}, {hi:g}] {AXES[self.name].unit} for "
                                                 f"{preset}, got [{self.lo:g}, {self.hi:g}]")

    def canonical(self) -> dict:
        return {"name": self.name, "lo": float(self.lo), "hi": float(self.hi), "n": self.n}


def with_value(request: AnalysisRequest, name: str, value: float) -> AnalysisRequest:
    """``request`` with parameter ``name`` set to ``value`` (Λ sets all four slopes λ1..λ4)."""
    source = AXES[name].source
    if source == "preset":
        return replace(request, severity_pct=value)
    if source in GAIT_RANGES:
        return replace(request, gait=replace(request.gait, **{source: value}))
    gain = (value,) * len(request.gains.lam) if source == "lam" else value
    return replace(request, gains=replace(request.gains, **{source: gain}))


@dataclass(frozen=True)
class Cell:
    """One grid cell: its indices along x and y, its axis values and its request."""

    ix: int
    iy: int
    x: float
    y: float
    request: AnalysisRequest


def check_axes(base: AnalysisRequest, x: Axis, y: Axis) -> None:
    if x.name == y.name:
        raise PathogaitError("y", f"the two axes must differ, both are {x.name!r}")
    x.check(base.preset)
    y.check(base.preset)


def cells(base: AnalysisRequest, x: Axis, y: Axis) -> list[Cell]:
    """Every cell of the grid, row by row (y outer, x inner)."""
    check_axes(base, x, y)
    return [Cell(ix, iy, xv, yv, with_value(with_value(base, x.name, xv), y.name, yv))
            for iy, yv in enumerate(y.values) for ix, xv in enumerate(x.values)]


def atlas_input(base: AnalysisRequest, x: Axis, y: Axis) -> dict:
    """The canonical input of an atlas: the base request and the two axes (the cache key, the resume check)."""
    return {**base.canonical(), "x": x.canonical(), "y": y.canonical()}


def cell_summary(out: dict) -> dict:
    """What an atlas cell keeps of one analysis result (JSON-ready; metrics None without a gait cycle).

    :func:`~pathogait.analysis.sweep.summarise`'s fields plus cause and failure_step of a failure, steps
    (completed steps), gvs_normal (GVS per joint against the model's normal gait, deg), sagittal_gps_normal_deg
    and min_normal_force_n (smallest normal ground reaction over the completed steps, N).
    """
    if out.get("pathology_note"):  # the preset is not defined here (a timeout has no note: it stays a timeout)
        return undefined_cell(out)
    summary = summarise(out)
    failure = out.get("failure")
    normal = None if out["comparison"] is None else out["comparison"]["model_normal"]
    steps = out["steps"]
    return {
        **summary,
        "cause": None if failure is None else failure["cause"],
        "failure_step": None if failure is None else failure["step"],
        "steps": len(steps),
        "gvs_normal": None if normal is None else {j: normal["joints"][j]["gvs"] for j in JOINTS},
        "sagittal_gps_normal_deg": None if normal is None else normal["sagittal_gps"],
        "min_normal_force_n": min((s["min_normal_force_n"] for s in steps), default=None),
    }


def undefined_cell(out: dict) -> dict:
    """The summary of a cell whose preset is not defined there (the analysis has no pathology: a polio cap
    relative to a normal gait that completes no step at these parameters): status ``undefined``, the
    analysis' pathology_note as message, the missing knee-extension peak as cause."""
    keys = ("sagittal_gps_deg", "effort_abs_impulse_nms", "step_time_s", "failure_step", "gvs_normal",
            "sagittal_gps_normal_deg", "min_normal_force_n")
    return {"severity_pct": out["severity_pct"], "status": UNDEFINED, "message": out["pathology_note"],
            "walking": False, "cause": "knee_extension_peak", "steps": 0, **dict.fromkeys(keys)}


def evaluate_cell(request: AnalysisRequest, data_dir=None) -> dict:
    """Analyse one cell's request and summarise it for the atlas."""
    return cell_summary(analyse(request, data_dir))


#: The columns of an atlas frame after the two axis columns (units in docs/atlas.md).
MEASURES = (["status", "walking", "cause", "failure_step", "steps", "step_time_s", "sagittal_gps_deg"]
            + [f"gvs_normal_{j}_deg" for j in JOINTS] + ["sagittal_gps_normal_deg"]
            + [f"effort_{j}_nms" for j in JOINTS] + ["effort_total_nms", "min_normal_force_n", "message"])


def row(cell: Cell, x: Axis, y: Axis, summary: dict) -> dict:
    """One frame row: indices, axis values and the cell summary flattened."""
    gvs, effort = summary.get("gvs_normal") or {}, summary.get("effort_abs_impulse_nms") or {}
    flat = {**summary, **{f"gvs_normal_{j}_deg": gvs.get(j) for j in JOINTS},
            **{f"effort_{j}_nms": effort.get(j) for j in JOINTS}, "effort_total_nms": effort.get("total")}
    return {"ix": cell.ix, "iy": cell.iy, x.name: cell.x, y.name: cell.y, **{k: flat.get(k) for k in MEASURES}}


def frame(rows: Sequence[dict], x: Axis, y: Axis) -> pd.DataFrame:
    """Rows as a DataFrame with fixed columns and dtypes, sorted by (iy, ix)."""
    columns = ["ix", "iy", x.name, y.name, *MEASURES]
    df = pd.DataFrame(list(rows), columns=columns)
    counts = ["ix", "iy", "steps"]
    numeric = [c for c in columns if c not in ("status", "walking", "cause", "message", "failure_step", *counts)]
    df[numeric] = df[numeric].astype("float64")
    df[counts] = df[counts].astype("int64")
    df["failure_step"] = df["failure_step"].astype("Int64")
    df["walking"] = df["walking"].astype("boolean")
    for c in ("status", "cause", "message"):
        df[c] = df[c].astype("string")
    return df.sort_values(["iy", "ix"], ignore_index=True)


def atlas(base: AnalysisRequest, x: Axis, y: Axis, *, data_dir=None, evaluate: Evaluate | None = None
          ) -> pd.DataFrame:
    """``base`` at every cell of the x × y grid, as a DataFrame (one row per cell; see :data:`MEASURES`).

    ``evaluate`` maps requests to their :func:`cell_summary` (default: :func:`evaluate_cell` in this process).
    """
    grid = cells(base, x, y)
    if evaluate is None:
        def evaluate(requests):
            return [evaluate_cell(r, data_dir) for r in requests]
    summaries = evaluate([c.request for c in grid])
    return frame([row(c, x, y, s) for c, s in zip(grid, summaries)], x, y)


def _edges(values: list[float]) -> list[float]:
    """Cell edges of evenly spaced centres: half-way between centres, half a spacing beyond the ends."""
    mids = [(a + b) / 2 for a, b in zip(values, values[1:])]
    return [values[0] - (mids[0] - values[0])] + mids + [values[-1] + (values[-1] - mids[-1])]


def walkable_boundary(df: pd.DataFrame, x: Axis, y: Axis) -> list[dict]:
    """The walkable boundary as segments {x0, y0, x1, y1} in axis units (rule in the module docstring)."""
    state = {}
    for ix, iy, status in zip(df["ix"], df["iy"], df["status"]):
        state[(int(ix), int(iy))] = True if status in WALKING_STATUSES else False if status in NOT_WALKING else None
    xe, ye = _edges(x.values), _edges(y.values)
    segments = []
    for (ix, iy), walks in sorted(state.items()):
        for dx, dy in ((1, 0), (0, 1)):
            other = state.get((ix + dx, iy + dy))
            if walks is None or other is None or walks == other:
                continue
            if dx:
                segments.append({"x0": xe[ix + 1], "y0": ye[iy], "x1": xe[ix + 1], "y1": ye[iy + 1]})
            else:
                segments.append({"x0": xe[ix], "y0": ye[iy + 1], "x1": xe[ix + 1], "y1": ye[iy + 1]})
    return segments


def export(df: pd.DataFrame, path: str | Path) -> Path:
    """Write the frame as Parquet (``.parquet``) or CSV (``.csv``), by the file's suffix."""
    path = Path(path)
    if path.suffix == ".parquet":
        df.to_parquet(path, index=False)
    elif path.suffix == ".csv":
        df.to_csv(path, index=False)
    else:
        raise PathogaitError("out", f"write .parquet or .csv, got {path.name!r}")
    return path
