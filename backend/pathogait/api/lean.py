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


def _shortened(values: np.ndarray):
    """``(k, n, doubtful, shortened)``: ``float(f"{v:.6g}")`` of every value (6 = SIGNIFICANT_DIGITS), to the
    last bit, vectorised, as k / 10**n, the values whose k may be off, and the shortened doubles themselves.

    The shortened value is k / 10**n for the integer k = v × 10**n rounded half to even, with n such that k has
    SIGNIFICANT_DIGITS digits; one correctly rounded division (or product, for n < 0) of the exact k and 10**n
    is the double nearest to that decimal, as Python's parsing gives. v × 10**n itself is rounded once (an error
    below 2e-10 for k < 10**6), so k is exact unless v × 10**n lies that close to a half integer: those few
    values ("doubtful"), and those whose 10**n is not a double, are shortened by Python. (Where log10 puts n one
    off, v is so close to a power of ten that k / 10**n is that power either way.)
    """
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
    return k, decimals, doubtful, out


def _shortened_float(value: float) -> float:
    return float(f"{value:.{SIGNIFICANT_DIGITS}g}")


#: Python writes a float in positional notation when its decimal point lies this many places after the first
#: digit: -4 < place <= 16 (``repr``); up to _POSITIONAL_PLACES they are written here, vectorised.
_POSITIONAL_PLACES = 12
#: Most fraction digits of a shortened value written positionally: 6 digits after up to 3 zeros (0.000123456).
_FRACTION_DIGITS = SIGNIFICANT_DIGITS + 3
_POWERS = 10.0 ** np.arange(_POSITIONAL_PLACES + _FRACTION_DIGITS + 1)  # exact
_ZERO = ord("0")


def _last_digit(integers: np.ndarray) -> tuple[np.ndarray, np.ndarray]:
    """``(integers // 10, their last digits as ASCII characters)``, for integers (doubles) below 2**53."""
    tenth = np.floor(integers / 10)
    return tenth, (integers - 10 * tenth + _ZERO).astype(np.uint8)


def shortened_json(values: np.ndarray) -> tuple[str, np.ndarray]:
    """``(text, ends)``: ``repr(float(f"{v:.6g}"))`` of every finite value (6 = SIGNIFICANT_DIGITS), as JSON
    writes it, each followed by a comma, and where each value's comma ends (value i is
    ``text[ends[i - 1]:ends[i] - 1]``, from 0 for the first).

    The shortened double is the one nearest to the decimal k / 10**n (:func:`_shortened`), so Python's repr, the
    shortest decimal that parses back to it, is k's digits without trailing zeros, with the point placed by n.
    Each value is a row of a table of characters (sign, integer digits, point, fraction digits, comma), written
    a column at a time and read row by row; values not written positionally by Python, or whose k is
    doubtful, are formatted by Python into their row. The integers (below 10**13) are doubles, divided by
    powers of ten and floored: exact, as every quotient lies at least 10**-13 of itself from the next integer.
    """
    values = np.asarray(values, dtype=float)
    k, decimals, doubtful, out = _shortened(values)
    digits = np.where(doubtful, 0.0, k)  # a doubtful k may be out of reach: Python formats those
    fraction = decimals.copy()  # fraction digits of digits / 10**fraction, trailing zeros stripped below
    for _ in range(SIGNIFICANT_DIGITS):  # k <= 10**6 has at most 6 of them
        tenth = np.floor(digits / 10)
        zero = (tenth * 10 == digits) & (digits > 0)
        if not zero.any():
            break
        digits = np.where(zero, tenth, digits)
        fraction -= zero
    length = 1 + np.searchsorted(_POWERS[1:SIGNIFICANT_DIGITS + 1], digits, side="right")
    place = length - fraction  # where the point lies after the first digit (Python's "decpt")
    python = [(i, repr(float(out[i])).encode()) for i in
              np.flatnonzero(doubtful | (place <= -4) | (place > _POSITIONAL_PLACES))]
    place[[i for i, _ in python]] = 1
    fraction = np.clip(fraction, 0, _FRACTION_DIGITS).astype(np.intp)
    shift = _POWERS[fraction]
    integer = np.where(fraction > 0, np.floor(digits / shift), digits * _POWERS[np.maximum(place - length, 0)
                                                                               .astype(np.intp)])
    decimal = np.where(fraction > 0, digits - integer * shift, 0.0)
    width = np.maximum(fraction, 1)  # of the fraction, "0" at least
    place = np.maximum(place, 1).astype(np.intp)  # integer digits, "0" at least
    longest = max((len(text) for _, text in python), default=0)
    fraction_columns = int(width.max(initial=1))
    integer_columns = max(int(place.max(initial=1)), longest - fraction_columns - 1)  # a Python row fits
    left_aligned = decimal * _POWERS[fraction_columns - width]
    rows, columns = len(values), integer_columns + fraction_columns + 3
    chars = np.empty((rows, columns), np.uint8)
    kept = np.ones((rows, columns), bool)
    chars[:, 0], kept[:, 0] = ord("-"), np.signbit(values)
    point = integer_columns + 1
    for c in range(integer_columns):  # from the units up
        integer, digit = _last_digit(integer)
        chars[:, point - 1 - c], kept[:, point - 1 - c] = digit, c < place
    chars[:, point] = ord(".")
    for c in range(fraction_columns - 1, -1, -1):  # from the last column
        left_aligned, digit = _last_digit(left_aligned)
        chars[:, point + 1 + c], kept[:, point + 1 + c] = digit, c < width
    chars[:, -1] = ord(",")
    lengths = kept[:, 0] + place + width + 2
    for i, text in python:
        chars[i, :len(text)] = np.frombuffer(text, np.uint8)
        kept[i, :-1] = np.arange(columns - 1) < len(text)
        lengths[i] = len(text) + 1
    return chars[kept].tobytes().decode("ascii"), np.cumsum(lengths)


#: The types of JSON's leaves other than floats: a list of only these is kept as it is.
_OTHER_LEAVES = frozenset({str, int, bool, type(None)})
#: A float's, or a list of floats', place in the skeleton of a lean body, and how JSON writes it.
_PLACE = "\0"
_PLACE_JSON = json.dumps(_PLACE)


def _skeleton(tree: dict) -> tuple[dict, list[float], list[int]]:
    """``(skeleton, floats, sizes)``: ``tree`` with each float and each list of only floats replaced by _PLACE
    (tuples are lists, as in JSON), every float in the order JSON writes them, and per place the number of
    floats of its list (0: a single float)."""
    found: list[float] = []
    sizes: list[int] = []

    def place(value: float) -> str:
        found.append(value)
        sizes.append(0)
        return _PLACE

    def item(value):
        """A dict's value or a list's item in the skeleton."""
        if isinstance(value, float):
            return place(value)
        return copied(value) if isinstance(value, (dict, list, tuple)) else value

    def copied(value):
        if isinstance(value, dict):
            return {k: item(v) for k, v in value.items()}
        types = set(map(type, value))
        if types == {float}:
            found.extend(value)
            sizes.append(len(value))
            return _PLACE
        if types <= _OTHER_LEAVES:
            return value
        return [item(v) for v in value]

    return copied(tree), found, sizes


def lean_body(analysis: dict) -> bytes:
    """The lean body (compact JSON) of an analysis: its skeleton written by ``json``, its floats shortened and
    written by :func:`shortened_json` (a fifth of the time json takes to write them), in their places."""
    kept = {k: v for k, v in analysis.items() if k not in DROPPED}
    skeleton, floats, sizes = _skeleton({k: v for k, v in kept.items() if k not in EXACT})
    values = np.array(floats, dtype=float)
    if not np.isfinite(values).all():
        raise ValueError("Out of range float values are not JSON compliant")
    pieces = json.dumps({k: v if k in EXACT else skeleton[k] for k, v in kept.items()}, allow_nan=False,
                        separators=(",", ":")).split(_PLACE_JSON)
    if len(pieces) != len(sizes) + 1:
        raise ValueError("a string of the analysis holds NUL, the lean body's placeholder")
    text, ends = shortened_json(values)
    ends = [0, *ends[np.cumsum(np.maximum(sizes, 1), dtype=np.intp) - 1].tolist()] if sizes else [0]
    out = [pieces[0]]
    for size, begin, end, piece in zip(sizes, ends, ends[1:], pieces[1:]):
        out.append(f"[{text[begin:end - 1]}]" if size else text[begin:end - 1])
        out.append(piece)
    return "".join(out).encode()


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
