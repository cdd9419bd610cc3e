"""A measured gait: one averaged cycle from a gait lab, validated, scored like a simulation and compared with one.

The format (columns of a CSV, or the ``curves`` of POST /api/score and /api/fit): ``percent`` 0…100 on 101
rows (1 % apart) or 51 rows (2 % apart), the angles ``hip_flexion_deg``, ``knee_flexion_deg``,
``ankle_dorsiflexion_deg`` (deg, flexion/dorsiflexion positive) and optionally the moments
``hip_moment_nm_kg``, ``knee_moment_nm_kg``, ``ankle_moment_nm_kg`` (internal, N m/kg, hip and knee extensor
and ankle plantarflexor positive: the conventions of :mod:`pathogait.clinical.norms`). Rows are numbered
from 1 (the header not counted). Nothing here is stored.
"""

from __future__ import annotations

from collections.abc import Mapping, Sequence
from dataclasses import dataclass

import numpy as np

from pathogait.clinical.norms import Norms
from pathogait.clinical.scores import compare_cycle, gait_variable_score, gps_percentile, sagittal_gait_profile_score
from pathogait.errors import PathogaitError

#: Angle columns → joint.
ANGLE_COLUMNS = {"hip_flexion_deg": "hip", "knee_flexion_deg": "knee", "ankle_dorsiflexion_deg": "ankle"}
#: Optional moment columns (N m/kg) → joint.
MOMENT_COLUMNS = {"hip_moment_nm_kg": "hip", "knee_moment_nm_kg": "knee", "ankle_moment_nm_kg": "ankle"}
COLUMNS = ("percent",) + tuple(ANGLE_COLUMNS) + tuple(MOMENT_COLUMNS)
#: Accepted cycle lengths (rows): 1 % or 2 % apart.
ROWS = (101, 51)
#: Largest plausible |angle| (deg) and |moment| (N m/kg; human peaks are about 2).
ANGLE_LIMIT_DEG = 120.0
MOMENT_LIMIT_NM_KG = 10.0
#: How far a percent value may sit from its grid point (%).
PERCENT_TOLERANCE = 0.01


@dataclass(frozen=True)
class MeasuredCycle:
    """A validated measured cycle: angles (deg) and optional moments (N m/kg) by joint, on ``percent``."""

    percent: np.ndarray
    angles: Mapping[str, np.ndarray]
    moments: Mapping[str, np.ndarray] | None


def _where(column: str, row: int, percent: float | None = None) -> str:
    at = "" if percent is None or not np.isfinite(percent) else f" (percent {percent:g})"
    return f"column {column}, row {row}{at}"


def _column(values: Sequence, column: str, percent: np.ndarray | None, limit: float | None) -> np.ndarray:
    field = f"curves.{column}"
    if len(values) not in ROWS:
        raise PathogaitError(field, f"column {column} has {len(values)} rows; a cycle has 101 rows (0, 1, …, 100 %) "
                                    "or 51 rows (0, 2, …, 100 %)")
    if percent is not None and len(values) != len(percent):
        raise PathogaitError(field, f"column {column} has {len(values)} rows but percent has {len(percent)}")
    array = np.array([np.nan if v is None else v for v in values], dtype=float)
    for i, value in enumerate(array):
        at = None if percent is None else percent[i]
        if not np.isfinite(value):
            raise PathogaitError(field, f"{_where(column, i + 1, at)}: not a number")
        if limit is not None and abs(value) > limit:
            raise PathogaitError(field, f"{_where(column, i + 1, at)}: {value:g} is beyond ±{limit:g}")
    return array


def _percent(values: Sequence) -> np.ndarray:
    percent = _column(values, "percent", None, None)
    for i in range(1, len(percent)):
        if percent[i] <= percent[i - 1]:
            raise PathogaitError("curves.percent", f"{_where('percent', i + 1)}: {percent[i]:g} does not increase "
                                                   f"(row {i} has {percent[i - 1]:g})")
    grid = np.linspace(0.0, 100.0, len(percent))
    off = np.flatnonzero(np.abs(percent - grid) > PERCENT_TOLERANCE)
    if len(off):
        i = int(off[0])
        raise PathogaitError("curves.percent", f"{_where('percent', i + 1)}: {percent[i]:g}, expected {grid[i]:g} "
                                               f"({100 / (len(percent) - 1):g} % apart from 0 to 100)")
    return grid


def measured_cycle(curves: Mapping[str, Sequence[float | None]]) -> MeasuredCycle:
    """Validate a measured cycle (missing cells as None); PathogaitError naming ``curves.<column>`` and the row."""
    unknown = [c for c in curves if c not in COLUMNS]
    if unknown:
        raise PathogaitError(f"curves.{unknown[0]}", f"unknown column {unknown[0]!r}; columns: {', '.join(COLUMNS)}")
    for column in ("percent",) + tuple(ANGLE_COLUMNS):
        if column not in curves:
            raise PathogaitError(f"curves.{column}", f"missing column {column} (required: percent, "
                                                     + ", ".join(ANGLE_COLUMNS) + ")")
    percent = _percent(curves["percent"])
    angles = {joint: _column(curves[c], c, percent, ANGLE_LIMIT_DEG) for c, joint in ANGLE_COLUMNS.items()}
    given = [c for c in MOMENT_COLUMNS if c in curves]
    if given and len(given) < len(MOMENT_COLUMNS):
        missing = next(c for c in MOMENT_COLUMNS if c not in curves)
        raise PathogaitError(f"curves.{missing}", f"missing column {missing}: give all three moments or none")
    moments = {joint: _column(curves[c], c, percent, MOMENT_LIMIT_NM_KG) for c, joint in MOMENT_COLUMNS.items()
               if c in curves} or None
    return MeasuredCycle(percent, angles, moments)


def distance_deg(model_angles: Mapping[str, np.ndarray], measured: MeasuredCycle) -> float:
    """Sagittal GPS (deg) between a model cycle's angles and the measured ones: RMS over the joints of the GVS
    (RMS over the cycle of model − measured; Baker et al. 2009), on the coarser of the two grids."""
    return sagittal_gait_profile_score({joint: gait_variable_score(model_angles[joint], curve)
                                        for joint, curve in measured.angles.items()})


def score_measured(measured: MeasuredCycle, reference: Norms) -> dict:
    """The measured cycle scored as a simulation is (JSON-ready): angles against the reference (GVS, sagittal
    GPS, phase deviations), the GPS percentile among the reference's adults (None for other groups), and the
    moments (N m/kg) against the reference's when given."""
    comparison = compare_cycle(measured.angles, reference, "angle")
    gps = comparison["sagittal_gps"]
    return {
        "reference": comparison,
        "reference_moments": None if measured.moments is None else compare_cycle(measured.moments, reference,
                                                                                 "moment"),
        "percentile": gps_percentile(gps, reference) if reference.group == "adults" and gps is not None else None,
    }


def subject_columns(reference: Norms, subject: str) -> dict[str, list[float]]:
    """One reference subject's averaged cycle (both sides, per ``reference.side``) in the measured format."""
    if subject not in reference.subject_ids:
        raise PathogaitError("subject", f"unknown subject {subject!r} of {reference.id}; subjects: "
                                        + ", ".join(reference.subject_ids))
    row = reference.subject_ids.index(subject)
    columns = {"percent": reference.percent.tolist()}
    for names, quantity in ((ANGLE_COLUMNS, "angle"), (MOMENT_COLUMNS, "moment")):
        for column, joint in names.items():
            columns[column] = [round(float(v), 6) for v in reference.curve(joint, quantity).subjects[row]]
    return columns
