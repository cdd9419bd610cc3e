"""Functions the worker processes run (importable by name, so that the pool can send them)."""

from __future__ import annotations

import json

import numpy as np

from pathogait.analysis.analyse import analyse
from pathogait.analysis.request import AnalysisRequest
from pathogait.analysis.sweep import summarise
from pathogait.control.constraints import GaitParameters
from pathogait.control.actuation import TorqueLimits
from pathogait.engine.compiled import kernel, ode
from pathogait.engine.options import SimulationOptions
from pathogait.engine.walk import simulate
from pathogait.physics.model import BipedParameters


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


def sampler_signature() -> tuple:
    """The numba argument types with which a step's sampling calls the compiled engine's sampler
    (``ode.kernels()[1]``: times, end state, flag, segment count and store, the kernel's p, w and limits, flag)."""
    x, seg = np.zeros(10), (np.zeros(1), np.zeros(1), np.zeros((1, 10)), np.zeros((1, 10, ode.Q_SIZE)))
    args = (x, x, True, 1, seg, np.array(BipedParameters().vector), np.zeros(kernel.W_SIZE),
            np.array(TorqueLimits.unlimited(), dtype=float), True)
    return tuple(kernel.numba.typeof(a) for a in args)


def build_sampler() -> None:
    """Build the compiled engine's sampler alone (about a fifth of :func:`warm_up`'s CPU) without integrating a
    step: run beside :func:`warm_up` in another process, it takes that part of the build to a second core, and
    :func:`warm_up` then loads the sampler from numba's cache (or builds it, if it gets there first). Nothing
    without numba."""
    kernels = ode.kernels()
    if kernels is not None:
        kernels[1].compile(sampler_signature())
