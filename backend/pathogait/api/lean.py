"""The default body of POST /api/simulate: the analysis without what the page already has, floats shortened.

``?detail=full`` answers the analysis exactly as :func:`pathogait.analysis.analyse.analyse` returns it. The lean
body drops ``reference_curves`` (the human curves, which GET /api/references/{id} gives once per reference and
which the page fetches from there) and prints every float to ``SIGNIFICANT_DIGITS`` significant digits,
except in ``input`` (the canonical request, echoed exactly). Six digits are an error of at most 5e-7 of a value,
far below what a plot resolves (about 1/1000 of its axis) and what the page prints (at most 4 digits).
"""

from __future__ import annotations

import hashlib
import json

from pathogait.api.services.worker import encode

SIGNIFICANT_DIGITS = 6
DROPPED = ("reference_curves",)
EXACT = ("input",)


def _shortened(value):
    if isinstance(value, float):
        return float(f"{value:.{SIGNIFICANT_DIGITS}g}")
    if isinstance(value, list):
        return [_shortened(v) for v in value]
    if isinstance(value, dict):
        return {k: _shortened(v) for k, v in value.items()}
    return value


def fingerprint(full: bytes) -> str:
    """The key of a full body's lean body in the lean cache (its BLAKE2b digest): a lean body can then never
    outlive, or belong to another than, the full body it was made from."""
    return hashlib.blake2b(full, digest_size=16).hexdigest()


def lean_body(full: bytes) -> bytes:
    """The lean body of a full analysis body (both compact JSON)."""
    analysis = json.loads(full)
    return encode({k: v if k in EXACT else _shortened(v) for k, v in analysis.items() if k not in DROPPED})
