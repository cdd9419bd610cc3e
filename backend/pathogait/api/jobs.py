"""Functions the worker processes run (importable by name, so that the pool can send them)."""

from __future__ import annotations

import json

from ..analysis import AnalysisRequest, analyse


def simulate_json(request: AnalysisRequest, data_dir) -> bytes:
    """The analysis of ``request`` as a compact JSON body, encoded in the worker."""
    return json.dumps(analyse(request, data_dir), allow_nan=False, separators=(",", ":")).encode()
