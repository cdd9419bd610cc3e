"""pathogait: pathological gait from a five-link biped walking simulator (Ephanov & Hurmuzlu 2001).

The public API for research in Python (the names of ``__all__``; each is imported on first use, so
``import pathogait`` stays light and compiles nothing):

* ``simulate(gait, modifier=None, gains=ControllerGains(), options=SimulationOptions())`` → ``SimulationResult``:
  one walk integrated under the sliding-mode controller (status, per-step summaries, dense trajectory).
* ``analyse(AnalysisRequest(...))`` → dict: a walk normalised to the gait cycle and compared with a human
  reference and with the model's normal gait (JSON-ready; what ``POST /api/simulate`` returns).
* ``sweep(request, severities_pct)`` → dict: a preset at several severities (%) and the walkable threshold.
* ``atlas(request, Axis(...), Axis(...))`` → pandas DataFrame: one row per cell of a two-parameter grid;
  ``walkable_boundary(frame, x, y)`` its boundary; ``run_atlas(..., out)`` the same on a Dask cluster.
* ``AnalysisRequest``, ``GaitParameters`` (SL m, Vp m/s, Hm m, σ rad), ``ControllerGains`` (Λ 1/s, K rad/s²),
  ``SimulationOptions``, ``Axis`` (name, lo, hi, n), ``AXES`` (atlas parameters with units).
* ``PRESETS`` (pathology presets by name), ``list_references()`` and ``load_reference(id)`` (human norms).
"""

from __future__ import annotations

import importlib

__version__ = "0.1.0"

#: Public name → the module that defines it (imported on first access).
_EXPORTS = {
    "simulate": "pathogait.engine.walk",
    "SimulationOptions": "pathogait.engine.options",
    "GaitParameters": "pathogait.control.constraints",
    "ControllerGains": "pathogait.control.sliding_mode",
    "AnalysisRequest": "pathogait.analysis.request",
    "analyse": "pathogait.analysis.analyse",
    "sweep": "pathogait.analysis.sweep",
    "atlas": "pathogait.analysis.atlas",
    "Axis": "pathogait.analysis.atlas",
    "AXES": "pathogait.analysis.atlas",
    "walkable_boundary": "pathogait.analysis.atlas",
    "run_atlas": "pathogait.analysis.atlas_dask",
    "PRESETS": "pathogait.clinical.presets",
    "list_references": "pathogait.clinical.norms",
    "load_reference": "pathogait.clinical.norms",
}
#: Public names whose defining function is named differently.
_RENAMED = {"list_references": "list_norms", "load_reference": "load_norms"}

__all__ = ["__version__", *_EXPORTS]


def __getattr__(name: str):
    if name not in _EXPORTS:
        raise AttributeError(f"module 'pathogait' has no attribute {name!r}")
    value = getattr(importlib.import_module(_EXPORTS[name]), _RENAMED.get(name, name))
    globals()[name] = value
    return value


def __dir__() -> list[str]:
    return sorted(set(globals()) | set(_EXPORTS))
