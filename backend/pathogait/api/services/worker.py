"""Functions the worker processes run (importable by name, so that the pool can send them)."""

from __future__ import annotations

from pathogait.analysis.analyse import analyse
from pathogait.analysis.request import AnalysisRequest
from pathogait.analysis.sweep import summarise
from pathogait.api.lean import Answer, answer
from pathogait.control.constraints import GaitParameters
from pathogait.engine.options import SimulationOptions
from pathogait.engine.walk import simulate


def simulate_answer(request: AnalysisRequest, data_dir) -> Answer:
    """The analysis of ``request`` and its ``summary`` (a sweep point's) as the cache keeps it: the lean body is
    made here, in the worker, and the full one only when it is asked for (:class:`pathogait.api.lean.Answer`)."""
    out = analyse(request, data_dir)
    return answer({**out, "summary": summarise(out)})


def warm_up() -> None:
    """Build the compiled engine's kernels in this process (numba compiles them, about 40 s of CPU, the first
    time; later it loads them from its on-disk cache in about a second) by simulating one normal step."""
    simulate(GaitParameters(), options=SimulationOptions(max_steps=1))
