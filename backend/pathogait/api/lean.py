"""The bodies of one analysis: the lean default body of POST /api/simulate, gzipped, and the full one, on demand.

``?detail=full`` answers the analysis exactly as :func:`pathogait.analysis.analyse.analyse` returns it. The lean
body drops ``reference_curves`` (the human curves, which GET /api/references/{id} gives once per reference and
which the page fetches from there) and prints every float to ``SIGNIFICANT_DIGITS`` significant digits,
except in ``input`` (the canonical request, echoed exactly). Six digits are an error of at most 5e-7 of a value,
far below what a plot resolves (about 1/1000 of its axis) and what the page prints (at most 4 digits).

A worker makes an :class:`Answer` of each analysis: the lean body, gzipped as the server's GZip middleware would
(so a cached answer is never compressed again), and the analysis itself pickled (a fifth of the time of its JSON),
from which the full body, the CSV, a sweep's or an atlas' reading are made only when they are asked for.
"""

from __future__ import annotations

import json
import pickle
import zlib
from dataclasses import dataclass
from functools import cached_property

import numpy as np

SIGNIFICANT_DIGITS = 6
DROPPED = ("reference_curves",)
EXACT = ("input",)
#: gzip level of every compressed response (the GZip middleware's and the lean bodies'): the fastest, a lean
#: normal-gait answer 13 kB instead of 11 kB at level 6, in a quarter of the CPU time (0.2 against 0.9 ms;
#: Plotly.js 125 against 248 ms).
GZIP_LEVEL = 1
_GZIP_WBITS = 16 + zlib.MAX_WBITS  # a gzip stream (header and trailer, mtime 0), as the middleware writes it
#: 10**n, exactly, for every n whose power of ten is a double (|n| <= 22).
_EXACT_POWER = 22


def encode(data) -> bytes:
    """Compact JSON (no NaN) as bytes: a response body."""
    return json.dumps(data, allow_nan=False, separators=(",", ":")).encode()


def rounded(values: np.ndarray) -> np.ndarray:
    """``float(f"{v:.6g}")`` of every value (6 = SIGNIFICANT_DIGITS), vectorised, to the last bit.

    The shortened value is k / 10**n for the integer k = v × 10**n rounded half to even, with n such that k has
    SIGNIFICANT_DIGITS digits; one correctly rounded division (or product, for n < 0) of the exact k and 10**n
    is the double nearest to that decimal, as Python's parsing gives. v × 10**n itself is rounded once (an error
    below 2e-10 for k < 10**6), so k is exact unless v × 10**n lies that close to a half integer: those few
    values, and those whose 10**n is not a double, are formatted by Python. (Where log10 puts n one off, v is
    so close to a power of ten that k / 10**n is that power either way.)
    """
    values = np.asarray(values, dtype=float)
    magnitude = np.abs(values)
    ordinary = np.isfinite(values) & (magnitude > 0)
    with np.errstate(all="ignore"):  # zeros, and the exponents out of reach, are dealt with below
        decimals = np.where(ordinary, SIGNIFICANT_DIGITS - 1 - np.floor(np.log10(magnitude)), 0.0)
        power = 10.0 ** np.abs(decimals)
        scaled = np.where(decimals >= 0, magnitude * power, magnitude / power)
        k = np.rint(scaled)
        out = np.copysign(np.where(decimals >= 0, k / power, k * power), values)
        doubtful = ordinary & ((np.abs(scaled - np.floor(scaled) - 0.5) < 1e-8) | (np.abs(decimals) > _EXACT_POWER))
    out[~ordinary] = values[~ordinary]  # zeros (with their sign), and nothing else: a body has no NaN
    for i in np.flatnonzero(doubtful):
        out[i] = _shortened_float(float(values[i]))
    return out


def _shortened_float(value: float) -> float:
    return float(f"{value:.{SIGNIFICANT_DIGITS}g}")


#: The types of JSON's leaves other than floats: a list of only these is kept as it is.
_OTHER_LEAVES = frozenset({str, int, bool, type(None)})


def _shortened(tree: dict) -> dict:
    """``tree`` with every float shortened, all in one :func:`rounded`; tuples become lists, as in JSON.

    One walk copies the tree and notes where each float goes (a dict's or list's item, or a whole list of
    floats); the shortened floats are then put there.
    """
    found: list[float] = []
    items: list[tuple] = []  # (container, key, index in found) of each float that is an item
    runs: list[tuple] = []  # (list, index in found) of each list of floats

    def copied(value):
        if isinstance(value, dict):
            out = {}
            for k, v in value.items():
                out[k] = item(out, k, v)
            return out
        types = set(map(type, value))
        if types == {float}:
            runs.append((out := list(value), len(found)))
            found.extend(value)
            return out
        if types <= _OTHER_LEAVES:
            return list(value)
        out = []
        for i, v in enumerate(value):
            out.append(item(out, i, v))
        return out

    def item(container, key, value):
        if isinstance(value, float):
            items.append((container, key, len(found)))
            found.append(value)
            return value
        return copied(value) if isinstance(value, (dict, list, tuple)) else value

    out = copied(tree)
    short = rounded(np.array(found)).tolist()
    for container, key, at in items:
        container[key] = short[at]
    for floats, at in runs:
        floats[:] = short[at:at + len(floats)]
    return out


def lean_body(analysis: dict) -> bytes:
    """The lean body (compact JSON) of an analysis."""
    kept = {k: v for k, v in analysis.items() if k not in DROPPED}
    short = _shortened({k: v for k, v in kept.items() if k not in EXACT})
    return encode({k: v if k in EXACT else short[k] for k, v in kept.items()})


def gzipped(body: bytes) -> bytes:
    compressor = zlib.compressobj(GZIP_LEVEL, zlib.DEFLATED, _GZIP_WBITS)
    return compressor.compress(body) + compressor.flush()


def gunzipped(body: bytes) -> bytes:
    return zlib.decompress(body, _GZIP_WBITS)


@dataclass
class Answer:
    """One analysis as the cache keeps it: ``lean_gz``, its lean body gzipped, and ``pickled``, the analysis."""

    lean_gz: bytes
    pickled: bytes

    def analysis(self) -> dict:
        """The analysis (a new copy each time: the caller may change it)."""
        return pickle.loads(self.pickled)

    @cached_property
    def full(self) -> bytes:
        """The full body (compact JSON), made on the first request for it."""
        return encode(self.analysis())


def answer(analysis: dict) -> Answer:
    """The :class:`Answer` of an analysis (JSON-ready; a worker makes it)."""
    return Answer(gzipped(lean_body(analysis)), pickle.dumps(analysis, protocol=pickle.HIGHEST_PROTOCOL))
