"""One full analysis: simulate a preset, extract gait cycles, compare with humans and the model's normal gait.

This is what the CLI's ``--json`` and the REST API return; everything is JSON-ready (no NaN).
"""

from __future__ import annotations

from dataclasses import replace

import numpy as np

from pathogait.analysis.normal import normal_cycles, normal_walk
from pathogait.analysis.request import AnalysisRequest
from pathogait.analysis.serialise import cycle_curves, norms_block, phase_list, simulation_summary
from pathogait.analysis.timeline import failure_timeline, ground_reaction
from pathogait.clinical.cycle import ANGLES, MOMENTS, PERCENT, LegCycle, both_legs
from pathogait.clinical.effort import effort
from pathogait.clinical.norms import load_norms
from pathogait.clinical.pathology import Pathology
from pathogait.clinical.phases import HUMAN_TOE_OFF_PCT, RANCHO_PHASES, model_phases
from pathogait.clinical.presets import build_pathology, knee_extension_peak_nm
from pathogait.clinical.scores import compare_curves, compare_cycle, gps_percentile, scale_moments
from pathogait.clinical.spatiotemporal import spatiotemporal
from pathogait.clinical.stick_figure import stick_figure
from pathogait.engine.contact import contact_block
from pathogait.engine.options import SimulationOptions
from pathogait.engine.results import SimulationResult
from pathogait.engine.walk import simulate
from pathogait.errors import PathogaitError
from pathogait.physics.model import BipedParameters

JOINT_OF = {"hip_flexion_deg": "hip", "knee_flexion_deg": "knee", "ankle_dorsiflexion_deg": "ankle",
            "hip_moment_nm": "hip", "knee_moment_nm": "knee", "ankle_moment_nm": "ankle"}


def pathology_for(request: AnalysisRequest, normal: SimulationResult) -> Pathology | None:
    """The request's preset at its severity plus the custom modifiers; None if the preset is defined from the
    normal gait's knee-extension peak (the polio presets) and the normal gait completed no step."""
    peak = knee_extension_peak_nm(normal) if normal.steps else None
    try:
        base = build_pathology(request.preset, request.severity_pct, request.side, knee_extension_peak=peak)
    except PathogaitError as exc:
        if exc.field != "knee_extension_peak":
            raise
        return None
    return replace(base, modifiers=base.modifiers + tuple(request.custom))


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


def analyse(request: AnalysisRequest, data_dir=None, params: BipedParameters = BipedParameters()) -> dict:
    """Simulate, normalise, compare; a walk that falls is reported with what was simulated."""
    reference = load_norms(request.reference, data_dir, hip=request.hip)
    normal = normal_walk(request.gait, request.gains, request.max_steps, request.contact)
    pathology = pathology_for(request, normal)
    if pathology is None or pathology.is_normal:
        result = normal
    else:
        result = simulate(request.gait, modifier=pathology, gains=request.gains,
                          options=SimulationOptions(max_steps=request.max_steps, contact=request.contact))
    side = request.side
    out = {
        "input": request.canonical(),
        "preset": request.preset,
        "severity_pct": request.severity_pct,
        "pathology": None if pathology is None else {"modifiers": [vars(m) for m in pathology.modifiers],
                                                     "knee_bias_rad": dict(pathology.knee_bias_rad)},
        "pathology_note": None,
        **simulation_summary(result),
        "contact": contact_block(result, request.contact),
        "normal": {"status": normal.status.value, "message": normal.message},
        "cycle": None, "cycle_note": None, "phases": None, "spatiotemporal": None, "effort": None,
        "comparison": None, "stick_figure": None,
        "reference_curves": norms_block(request.reference, data_dir, request.hip, params.total_mass_kg),
        "ground_reaction": ground_reaction(result), "timeline": failure_timeline(result, side, params),
    }
    if pathology is None:
        out["pathology_note"] = out["message"] = (
            f"{request.preset} is not simulated: its knee-extension cap is a fraction of the normal gait's peak, "
            f"and the normal gait at these gait parameters completes no step ({normal.message})")
    normal_legs = normal_cycles(request.gait, request.gains, request.max_steps, side, request.contact)
    try:  # the normal gait's cycles are cached: a normal walk's are not extracted twice
        legs = normal_legs if result is normal and normal_legs is not None else both_legs(result, side)
    except PathogaitError as exc:
        out["cycle_note"] = exc.detail
        return out
    cycle = legs[side]
    if not result.walking:
        out["cycle_note"] = "the last complete gait cycle before the walk failed"
    std, own = dict(RANCHO_PHASES), model_phases(cycle.events_pct)
    out["cycle"] = {
        "percent": PERCENT.tolist(), "side": side, **cycle_curves(cycle),
        "legs": {side: {**cycle_curves(leg), "toe_off_pct": leg.toe_off_pct} for side, leg in legs.items()},
        "normal": None if normal_legs is None else {
            side: {**cycle_curves(leg), "toe_off_pct": leg.toe_off_pct} for side, leg in normal_legs.items()},
        "events_pct": cycle.events_pct,
    }
    out["phases"] = {"standard": phase_list(std), "model": phase_list(own),
                     "model_toe_off_pct": cycle.toe_off_pct, "human_toe_off_pct": HUMAN_TOE_OFF_PCT}
    out["spatiotemporal"] = spatiotemporal(result, cycle)
    efforts = {side: effort(leg, own) for side, leg in legs.items()}
    if normal_legs is None:
        normal_efforts = dict.fromkeys(legs)
    elif normal_legs is legs:  # the normal walk itself: its efforts are those just computed
        normal_efforts = efforts
    else:
        normal_efforts = {side: effort(leg, own) for side, leg in normal_legs.items()}
    out["effort"] = {side: _effort_with_change(efforts[side], normal_efforts[side]) for side in legs}
    out["comparison"] = _comparisons(cycle, None if normal_legs is None else normal_legs[side], reference,
                                     params, own)
    out["stick_figure"] = stick_figure(result, cycle, params)
    return out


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
