"""CSV export of a simulation's gait cycle: one row per percent of the cycle, one column per leg and curve,
and the human reference's mean and SD per curve."""

from __future__ import annotations

import csv
import io

from pathogait.analysis.analyse import JOINT_OF
from pathogait.clinical.cycle import ANGLES, MOMENTS


def cycle_columns(out: dict) -> dict[str, list]:
    """``percent`` then ``<side>_<curve>`` for both legs, ``normal_<side>_<curve>`` for the model's normal
    gait when it has a cycle, and ``human_mean_<curve>``, ``human_sd_<curve>`` of the reference (moments
    scaled to the model's mass, as in ``reference_curves``; empty cells where it has no data); empty if the
    simulation has no gait cycle (it fell before completing one)."""
    cycle = out.get("cycle")
    if cycle is None:
        return {}
    columns = {"percent": cycle["percent"]}
    groups = [("", cycle["legs"])] + ([("normal_", cycle["normal"])] if cycle["normal"] else [])
    for prefix, legs in groups:
        for side, curves in legs.items():
            columns.update({f"{prefix}{side}_{key}": curves[key] for key in ANGLES + MOMENTS})
    reference = out.get("reference_curves") or {}
    for key in ANGLES + MOMENTS:
        curve = reference.get("angle" if key in ANGLES else "moment", {}).get(JOINT_OF[key])
        if curve is not None:
            columns[f"human_mean_{key}"] = curve["mean"]
            columns[f"human_sd_{key}"] = curve["sd"]
    return columns


def cycle_csv(out: dict) -> str:
    """The columns of :func:`cycle_columns` as CSV text (only the header ``percent`` without a cycle)."""
    return columns_csv(cycle_columns(out) or {"percent": []})


def columns_csv(columns: dict[str, list]) -> str:
    """Equal-length columns as CSV text: a header row of their names, then one row per sample."""
    buffer = io.StringIO()
    writer = csv.writer(buffer, lineterminator="\n")
    writer.writerow(columns)
    writer.writerows(zip(*columns.values()))
    return buffer.getvalue()
