"""Functions the worker processes run (importable by name, so that the pool can send them)."""

from __future__ import annotations

import json

from pathogait.analysis.analyse import analyse
from pathogait.analysis.request import AnalysisRequest
from pathogait.analysis.sweep import summarise
from pathogait.control.constraints import GaitParameters
from pathogait.engine.options import SimulationOptions
from pathogait.engine.walk import simulate


def encode(data) -> bytes:
    """Compact JSON (no NaN) as bytes: a response body."""
    return json.dumps(data, allow_nan=False, separators=(",", ":")).encode()


def simulate_json(request: AnalysisRequest, data_dir) -> bytes:
    """The analysis of ``request`` and its ``summary`` (a sweep point's) as a response body, encoded in the worker."""
    out = analyse(request, data_dir)
    return encode({**out, "summary": summarise(out)})


def warm_up() -> None:
    """Build the compiled engine's kernels in this process (numba compiles them, about 40 s of CPU, the first
    time; later it loads them from its on-disk cache in about a second) by simulating one normal step."""
    simulate(GaitParameters(), options=SimulationOptions(max_steps=1))
