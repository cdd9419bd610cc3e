"""Human reference gait curves from ``data/reference/`` (built by ``scripts/build_reference.py``).

Every curve is on the gait-cycle grid ``PERCENT = linspace(0, 100, 101)`` (0 % = initial contact).
Angles are in deg (hip and knee + = flexion, ankle + = dorsiflexion), moments in N.m/kg (internal; hip and
knee + = extensor, ankle + = plantarflexor), the children's powers in W/kg. Provenance, licences and the
derivations are in ``data/PROVENANCE.md``. Nothing is read at import time; loaded references are cached per
process, keyed on the resolved data folder and the options.
"""

from __future__ import annotations

import functools
import os
import threading
from dataclasses import dataclass, field, replace
from pathlib import Path
from types import MappingProxyType
from typing import Mapping

import numpy as np
import pandas as pd

from pathogait.errors import PathogaitError
from pathogait.resources import FOLDERS, shipped_folder
from pathogait.vocabulary import SIDES

PERCENT = np.linspace(0.0, 100.0, 101)
PERCENT.setflags(write=False)
HIP_OPTIONS = ("flexion", "thigh_inclination")
#: Which side's band a curve is: both legs averaged per subject, or one leg.
NORM_SIDES = ("both",) + SIDES
#: The codes of those sides in the data tables (as the source dataset writes them).
DATA_SIDE = {"both": "both", "right": "R", "left": "L"}
CATALOGUE = "catalogue.csv"


@dataclass(frozen=True, eq=False)
class Curve:
    """One reference curve on ``PERCENT``.

    mean, sd : (101,) float arrays in ``unit`` (SD between subjects, ddof = 1).
    n : (101,) int array, subjects contributing to each sample (fewer where the source has NaN).
    subjects : (n_subjects, 101) per-subject curves in ``Norms.subject_ids`` order, or None.
    """

    unit: str
    convention: str
    mean: np.ndarray
    sd: np.ndarray
    n: np.ndarray
    subjects: np.ndarray | None = None


@dataclass(frozen=True, eq=False)
class Norms:
    """A normative data set: labels, citation and licence, and curves keyed by ``(joint, quantity)``.

    ``group`` is "adults" or "children"; ``side`` is the band used ("both": sides averaged per subject,
    the default; "right"/"left": one side); ``hip`` tells whether ``("hip", "angle")`` is hip flexion or thigh
    inclination (hip flexion minus anterior pelvic tilt, adults only).
    """

    id: str
    title: str
    group: str
    population: str
    condition: str
    description: str
    n: int
    source: str
    licence: str
    side: str
    hip: str
    curves: Mapping[tuple[str, str], Curve]
    subject_ids: tuple[str, ...] = ()
    percent: np.ndarray = field(default_factory=lambda: PERCENT)  # read-only, shared

    def curve(self, joint: str, quantity: str) -> Curve:
        """The ``(joint, quantity)`` curve; PathogaitError naming the field if absent."""
        if (joint, quantity) in self.curves:
            return self.curves[(joint, quantity)]
        name = "quantity" if any(j == joint for j, _ in self.curves) else "joint"
        raise PathogaitError(name, f"reference '{self.id}' has no {joint} {quantity}; available: "
                                    + ", ".join(f"{j} {q}" for j, q in self.curves))


def resolve_data_dir(data_dir: str | os.PathLike | None = None) -> Path:
    """``data_dir``, else env ``PATHOGAIT_DATA_DIR``, else the data shipped with the package (or the checkout's
    ``data/``, :func:`pathogait.resources.shipped_folder`); resolved to an absolute path.

    Cached per argument, environment variable and working directory (a search of the package and a resolution
    of the path, about 0.1 ms, on every request otherwise): the folders are taken not to move while the
    process runs."""
    return _resolved(None if data_dir is None else os.fspath(data_dir), os.environ.get(FOLDERS["data"]),
                     os.getcwd())


@functools.lru_cache(maxsize=64)
def _resolved(data_dir: str | None, override: str | None, cwd: str) -> Path:
    """:func:`resolve_data_dir`'s answer; ``override`` and ``cwd`` are what it depends on besides ``data_dir``
    (shipped_folder reads the variable itself)."""
    return shipped_folder("data") if data_dir is None else Path(data_dir).resolve()


def _catalogue(root: Path) -> pd.DataFrame:
    path = root / "reference" / CATALOGUE
    if not path.is_file():
        raise PathogaitError("data_dir", f"no reference catalogue at {path}")
    return pd.read_csv(path, keep_default_na=False, index_col="id")


def list_norms(data_dir: str | os.PathLike | None = None) -> list[dict]:
    """Descriptions of the available references (JSON-ready; reads only the catalogue).

    Each: id, title, group, population, condition, n, quantities, hip options, sides, per-subject curves.
    """
    rows = []
    for ref_id, row in _catalogue(resolve_data_dir(data_dir)).iterrows():
        adults = bool(row["subjects_table"])
        rows.append({"id": ref_id, "title": row["title"], "group": row["group"],
                     "population": row["population"], "condition": row["condition"], "n": int(row["n"]),
                     "quantities": row["quantities"].split(), "joints": ["hip", "knee", "ankle"],
                     "hip": list(HIP_OPTIONS) if adults else ["flexion"],
                     "sides": list(NORM_SIDES) if adults else ["both"], "per_subject": adults})
    return rows


def _check_cycles(table: pd.DataFrame, keys: list[str], path: Path) -> None:
    """Reject any group of ``keys`` that is not one cycle of 101 samples at 0, 1, ..., 100 %."""
    for key, rows in table.groupby(keys, sort=False):
        if not np.array_equal(rows["percent"].to_numpy(dtype=float), PERCENT):
            raise PathogaitError("reference", f"{path.name}: {key} has {len(rows)} samples; a curve must have "
                                              "101 samples at 0, 1, ..., 100 % of the cycle")


def _frozen(values, dtype=float) -> np.ndarray:
    array = np.asarray(values, dtype=dtype)
    array.setflags(write=False)
    return array


def read_curves(path: str | os.PathLike, dataset: str, side: str | None = None) -> dict[tuple[str, str], Curve]:
    """Read one dataset's ``(joint, quantity)`` curves from a tidy reference table.

    The table has columns dataset, joint, quantity, unit, convention, n, percent, mean, sd (and side for
    tables with per-side bands; pass ``side`` then). Curves of any other length raise PathogaitError.
    """
    path = Path(path)
    table = pd.read_csv(path)
    rows = table[table["dataset"] == dataset]
    if side is not None:
        rows = rows[rows["side"] == side]
    _check_cycles(rows, ["joint", "quantity"], path)
    curves = {}
    for (joint, quantity), curve in rows.groupby(["joint", "quantity"], sort=False):
        curves[(joint, quantity)] = Curve(
            unit=curve["unit"].iloc[0], convention=curve["convention"].iloc[0], mean=_frozen(curve["mean"]),
            sd=_frozen(curve["sd"]), n=_frozen(curve["n"], int))
    if not curves:
        raise PathogaitError("reference", f"{path.name} has no curves for '{dataset}'")
    return curves


def subject_curves(table: pd.DataFrame, column: str, side: str) -> np.ndarray:
    """(n_subjects, 101) curves of ``column`` from a per-subject table, subjects in sorted order.

    side : a data code of :data:`DATA_SIDE` ("R", "L", or "both" = NaN-aware mean of the two sides per subject (one side where the other is
    NaN, e.g. the adults' 0 % moments of WBDS23, 37, 38 and 40)).
    """
    if side == "both":
        return np.nanmean([subject_curves(table, column, s) for s in ("R", "L")], axis=0)
    return table[table["side"] == side].pivot(index="subject", columns="percent", values=column).to_numpy()


def _load(root: Path, ref_id: str, hip: str, side: str) -> Norms:
    catalogue = _catalogue(root)
    if ref_id not in catalogue.index:
        raise PathogaitError("reference", f"unknown reference '{ref_id}'; available: " + ", ".join(catalogue.index))
    row = catalogue.loc[ref_id]
    folder = root / "reference"
    if not row["subjects_table"] and (side != "both" or hip != "flexion"):
        name = "side" if side != "both" else "hip"
        raise PathogaitError(name, f"reference '{ref_id}' has only side 'both' and hip 'flexion' (no per-side "
                                    "or pelvis data); per-side bands and thigh inclination: fukuchi2018-adults")
    curves = read_curves(folder / row["table"], ref_id, DATA_SIDE[side] if row["subjects_table"] else None)
    subject_ids: tuple[str, ...] = ()
    if row["subjects_table"]:
        path = folder / row["subjects_table"]
        table = pd.read_csv(path)
        _check_cycles(table, ["subject", "side"], path)
        subject_ids = tuple(sorted(table["subject"].unique()))
        curves = {key: replace(c, subjects=_frozen(subject_curves(table, "_".join(key), DATA_SIDE[side])))
                  for key, c in curves.items()}
    if hip == "thigh_inclination":
        curves[("hip", "angle")] = curves[("thigh", "angle")]
    return Norms(id=ref_id, title=row["title"], group=row["group"], population=row["population"],
                     condition=row["condition"], description=row["description"], n=int(row["n"]),
                     source=row["citation"], licence=row["licence"], side=side, hip=hip,
                     curves=MappingProxyType(curves), subject_ids=subject_ids)


#: The references loaded, by (data folder, id, hip, side): at most _CACHE_SIZE, the oldest forgotten first.
_CACHE_SIZE = 64
_cache: dict[tuple[Path, str, str, str], Norms] = {}
_cache_lock = threading.Lock()  # for the writers: load_norms runs in the server's threads too


def loaded(ref_id: str, data_dir: str | os.PathLike | None = None, hip: str = "flexion", side: str = "both") -> bool:
    """Whether :func:`load_norms` has these in its cache (it then answers at once, without reading a file)."""
    return (resolve_data_dir(data_dir), ref_id, hip, side) in _cache


def load_norms(ref_id: str, data_dir: str | os.PathLike | None = None, hip: str = "flexion",
               side: str = "both") -> Norms:
    """Load a reference by id (see :func:`list_norms`); cached (see :func:`loaded`).

    hip : "flexion" (thigh relative to pelvis) or "thigh_inclination" (thigh from vertical, adults only).
    side : "both" (sides averaged per subject, default), "right" or "left" (adults only).
    Unknown ids and options raise PathogaitError naming the field.
    """
    if hip not in HIP_OPTIONS:
        raise PathogaitError("hip", f"unknown hip option '{hip}'; available: {', '.join(HIP_OPTIONS)}")
    if side not in NORM_SIDES:
        raise PathogaitError("side", f"unknown side '{side}'; available: {', '.join(NORM_SIDES)}")
    key = (resolve_data_dir(data_dir), ref_id, hip, side)
    norms = _cache.get(key)
    if norms is None:
        norms = _load(*key)
        with _cache_lock:
            norms = _cache.setdefault(key, norms)  # a reference loaded twice at once: the first one kept
            while len(_cache) > _CACHE_SIZE:
                del _cache[next(iter(_cache))]
    return norms
