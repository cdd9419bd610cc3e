"""One full analysis: simulate a preset, extract gait cycles, compare with humans and the model's normal gait.

This is what the CLI's ``--json`` and the REST API return; everything is JSON-ready (no NaN).
"""

from __future__ import annotations

from dataclasses import dataclass, field, replace
from functools import lru_cache

import numpy as np

from .compare import compare_curves, compare_cycle, gps_percentile, scale_moments
from .control import ControllerGains
from .errors import PathogaitError
from .gaitcycle import (ANGLES, MOMENTS, PERCENT, RANCHO_PHASES, LegCycle, both_legs, effort, model_phases,
                        spatiotemporal)
from .gaits import GaitParameters
from .model import BipedParameters
from .pathology import SIDES, MuscleModifier, Pathology
from .presets import PRESETS, build_pathology, knee_extension_peak_nm
from .reference import load_reference
from .report import gait_dict, simulation_summary
from .simulate import SimulationOptions, SimulationResult, simulate
from .stickfigure import stick_figure

DEFAULT_REFERENCE = "fukuchi2018-adults"
JOINT_OF = {"hip_flexion_deg": "hip", "knee_flexion_deg": "knee", "ankle_dorsiflexion_deg": "ankle",
            "hip_moment_nm": "hip", "knee_moment_nm": "knee", "ankle_moment_nm": "ankle"}


@dataclass(frozen=True)
class AnalysisRequest:
    """Everything one analysis depends on (the canonical input echoed in the result)."""

    gait: GaitParameters = field(default_factory=GaitParameters)
    preset: str = "normal"
    severity_pct: float = 100.0
    side: str = "right"  # affected leg of a one-sided preset; the reference leg of the cycle
    custom: tuple[MuscleModifier, ...] = ()
    reference: str = DEFAULT_REFERENCE
    hip: str = "flexion"  # or "thigh_inclination" (adults only)
    max_steps: int = 40
    gains: ControllerGains = field(default_factory=ControllerGains)

    def __post_init__(self) -> None:
        if self.preset not in PRESETS:
            raise PathogaitError("preset", f"unknown preset {self.preset!r}; available: {', '.join(PRESETS)}")
        if self.side not in SIDES:
            raise PathogaitError("side", f"must be right or left, got {self.side!r}")

    def canonical(self) -> dict:
        return {
            "gait": gait_dict(self.gait), "preset": self.preset, "severity_pct": self.severity_pct,
            "side": self.side, "custom": [vars(m) for m in self.custom], "reference": self.reference,
            "hip": self.hip, "max_steps": self.max_steps,
            "gains": {"alpha": list(self.gains.alpha), "lam": list(self.gains.lam), "k": self.gains.k,
                      "boundary": self.gains.boundary},
        }


@lru_cache(maxsize=32)
def normal_walk(gait: GaitParameters, gains: ControllerGains, max_steps: int) -> SimulationResult:
    """The model's normal gait for these gait parameters (cached per process)."""
    return simulate(gait, gains=gains, options=SimulationOptions(max_steps=max_steps))


@lru_cache(maxsize=32)
def normal_cycles(gait: GaitParameters, gains: ControllerGains, max_steps: int, side: str) -> dict | None:
    """Both legs' cycles of the normal gait, reference leg ``side`` first (None if it did not walk 3 steps)."""
    normal = normal_walk(gait, gains, max_steps)
    return both_legs(normal, side) if normal.walking and len(normal.steps) >= 3 else None


def pathology_for(request: AnalysisRequest, normal: SimulationResult) -> Pathology:
    """The request's preset at its severity plus the custom modifiers."""
    peak = knee_extension_peak_nm(normal) if normal.steps else None
    base = build_pathology(request.preset, request.severity_pct, request.side,
                           knee_bias_rad=request.gait.knee_bias_rad, knee_extension_peak=peak)
    return replace(base, modifiers=base.modifiers + tuple(request.custom))


def _curves(cycle: LegCycle) -> dict:
    return {key: cycle.curves[key].tolist() for key in ANGLES + MOMENTS}


def _by_joint(cycle: LegCycle, keys) -> dict[str, np.ndarray]:
    return {JOINT_OF[k]: cycle.curves[k] for k in keys}


def _effort_with_change(path: dict, normal: dict | None) -> dict:
    out = {}
    for joint, windows in path.items():
        cyc = windows["cycle"]
        ref = None if normal is None else normal[joint]["cycle"]
        change = None if not ref or ref["abs_impulse_nms"] == 0 else \
            100.0 * (cyc["abs_impulse_nms"] / ref["abs_impulse_nms"] - 1)
        out[joint] = {**windows, "change_from_normal_pct": change}
    return out


@lru_cache(maxsize=32)
def _reference_block(ref_id: str, data_dir, hip: str, body_mass_kg: float) -> dict:
    """A result's ``reference_curves``: the reference's description and curves as JSON-ready lists (None where
    there is no data), moments scaled to ``body_mass_kg``. Cached and shared between results: do not mutate."""
    reference = load_reference(ref_id, data_dir, hip=hip)
    return {"id": reference.id, "title": reference.title, "group": reference.group,
            "population": reference.population, "n": reference.n,
            **_reference_curves(scale_moments(reference, body_mass_kg))}


def _reference_curves(reference) -> dict:
    out = {}
    for (joint, quantity), curve in reference.curves.items():
        out.setdefault(quantity, {})[joint] = {
            "mean": [None if np.isnan(v) else float(v) for v in curve.mean],
            "sd": [None if np.isnan(v) else float(v) for v in curve.sd],
            "unit": curve.unit, "convention": curve.convention}
    return out


def analyse(request: AnalysisRequest, data_dir=None, params: BipedParameters = BipedParameters()) -> dict:
    """Simulate, normalise, compare; a walk that falls is reported with what was simulated."""
    reference = load_reference(request.reference, data_dir, hip=request.hip)
    normal = normal_walk(request.gait, request.gains, request.max_steps)
    pathology = pathology_for(request, normal)
    result = normal if pathology.is_normal else simulate(
        request.gait, modifier=pathology, gains=request.gains, options=SimulationOptions(max_steps=request.max_steps))
    ref_side = request.side
    out = {
        "input": request.canonical(),
        "preset": request.preset,
        "severity_pct": request.severity_pct,
        "pathology": {"modifiers": [vars(m) for m in pathology.modifiers],
                      "knee_bias_rad": dict(pathology.knee_bias_rad)},
        **simulation_summary(result),
        "normal": {"status": normal.status.value, "message": normal.message},
        "cycle": None, "cycle_note": None, "phases": None, "spatiotemporal": None, "effort": None,
        "comparison": None, "stick_figure": None,
        "reference_curves": _reference_block(request.reference, data_dir, request.hip, params.total_mass_kg),
    }
    try:
        legs = both_legs(result, ref_side)
    except PathogaitError as exc:
        out["cycle_note"] = exc.detail
        return out
    normal_legs = normal_cycles(request.gait, request.gains, request.max_steps, ref_side)
    cycle = legs[ref_side]
    if not result.walking:
        out["cycle_note"] = "the last complete gait cycle before the walk failed"
    std, own = dict(RANCHO_PHASES), model_phases(cycle.events_pct)
    out["cycle"] = {
        "percent": PERCENT.tolist(), "reference_side": ref_side, **_curves(cycle),
        "legs": {side: {**_curves(leg), "toe_off_pct": leg.toe_off_pct} for side, leg in legs.items()},
        "normal": None if normal_legs is None else {
            side: {**_curves(leg), "toe_off_pct": leg.toe_off_pct} for side, leg in normal_legs.items()},
        "events_pct": cycle.events_pct,
    }
    out["phases"] = {"standard": _phase_list(std), "model": _phase_list(own),
                     "model_toe_off_pct": cycle.toe_off_pct, "human_toe_off_pct": 62.0}
    out["spatiotemporal"] = spatiotemporal(result, cycle)
    out["effort"] = {side: _effort_with_change(effort(leg, own),
                                               None if normal_legs is None else effort(normal_legs[side], own))
                     for side, leg in legs.items()}
    out["comparison"] = _comparisons(cycle, None if normal_legs is None else normal_legs[ref_side], reference,
                                     params, own)
    out["stick_figure"] = stick_figure(result, cycle, params)
    return out


def _phase_list(phases: dict) -> list[dict]:
    return [{"name": name, "start_pct": float(a), "end_pct": float(b)} for name, (a, b) in phases.items()]


def _comparisons(cycle: LegCycle, normal: LegCycle | None, reference, params, model_phase_bounds) -> dict:
    angles = _by_joint(cycle, ANGLES)
    out = {"reference": compare_cycle(angles, reference, "angle"),
           "reference_moments": compare_cycle(_by_joint(cycle, MOMENTS),
                                              scale_moments(reference, params.total_mass_kg), "moment"),
           "model_normal": None, "model_normal_moments": None, "percentile": None}
    gps = out["reference"]["sagittal_gps"]
    if reference.group == "adults" and gps is not None:
        out["percentile"] = gps_percentile(gps, reference)
    if normal is not None:
        out["model_normal"] = compare_curves(angles, _by_joint(normal, ANGLES), phases=model_phase_bounds)
        out["model_normal_moments"] = compare_curves(_by_joint(cycle, MOMENTS), _by_joint(normal, MOMENTS),
                                                     phases=model_phase_bounds)
    return out
