"""Comparison of one gait cycle with a reference: GVS, sagittal GPS, shape, timing, band and phase measures.

Curves are 1-D arrays over the gait cycle, 101 samples (0, 1, ..., 100 %) or 51 (0, 2, ..., 100 %); when one
side has 51 samples the 101-sample one is compared at every second sample. Angles are in deg; scores are in
the curves' unit. The scores follow Baker et al. (2009) — GVS = RMS over the cycle of model minus reference
mean, GPS = RMS of the joints' GVS — but over the sagittal plane only ("sagittal GPS"), so they are not
comparable with published 3-D GPS values. Missing samples are NaN and make a score NaN; :func:`compare_cycle`
reports them as null with a note, never as zero.
"""

from __future__ import annotations

import dataclasses
import functools
import math
from collections.abc import Mapping, Sequence
from types import MappingProxyType

import numpy as np

from pathogait.clinical.norms import Curve, Norms
from pathogait.clinical.phases import RANCHO_PHASES, check_phase, is_empty, phase_mask
from pathogait.errors import PathogaitError
from pathogait.vocabulary import JOINTS


def _cycle(values, name: str) -> np.ndarray:
    array = np.asarray(values, dtype=float)
    if array.ndim != 1 or len(array) not in (51, 101):
        raise PathogaitError(name, f"expected a gait cycle of 101 (or 51) samples, got shape {array.shape}")
    return array


def _aligned(*curves) -> list[np.ndarray]:
    """The curves on a common grid: all 101 samples, or all 51 if any has 51 (every second of the others)."""
    n = min(len(c) for c in curves)
    return [c if len(c) == n else c[::2] for c in curves]


def _pair(model, ref_mean) -> list[np.ndarray]:
    return _aligned(_cycle(model, "model"), _cycle(ref_mean, "ref_mean"))


# The measures of aligned curves, over their last axis: one joint's (n,) curves or several joints' (J, n) at once
# (row by row the same sums, so the same bits; the phase means are taken curve by curve).
def _gvs(deviation: np.ndarray) -> np.ndarray:
    return np.sqrt(np.mean(deviation ** 2, axis=-1))


def _correlation(model: np.ndarray, ref_mean: np.ndarray) -> np.ndarray:
    a = model - model.mean(axis=-1, keepdims=True)
    b = ref_mean - ref_mean.mean(axis=-1, keepdims=True)
    denominator = np.sqrt(np.sum(a * a, axis=-1) * np.sum(b * b, axis=-1))
    with np.errstate(divide="ignore", invalid="ignore"):  # constant or NaN curves: NaN below
        return np.where(denominator > 0, np.sum(a * b, axis=-1) / denominator, np.nan)


def _timing(model: np.ndarray, ref_mean: np.ndarray) -> np.ndarray:
    a, b = model[..., :-1], ref_mean[..., :-1]
    a, b = a - a.mean(axis=-1, keepdims=True), b - b.mean(axis=-1, keepdims=True)
    n = a.shape[-1]
    xcorr = np.fft.irfft(np.fft.rfft(a) * np.conj(np.fft.rfft(b)), n=n)  # xcorr[k] = Σ a[t] b[t-k]
    lag = np.argmax(xcorr, axis=-1)
    lag = np.where(lag > n // 2, lag - n, lag)
    return np.where(np.isnan(model).any(axis=-1) | np.isnan(ref_mean).any(axis=-1), np.nan, lag * 100.0 / n)


def _within(deviation: np.ndarray, ref_sd: np.ndarray, k: float) -> np.ndarray:
    distance = np.abs(deviation) / ref_sd
    return np.where(np.isnan(distance).any(axis=-1), np.nan, 100.0 * np.mean(distance <= k, axis=-1))


def _phase_means(values: np.ndarray, samples: tuple[slice, ...]) -> list[float]:
    """Per phase, the mean of its samples of the curve ``values``, NaN where it has none: np.mean's sum
    (pairwise, which a reduction of rows would not be) over the count, without its overhead."""
    sums, counts = [np.add.reduce(values[s]) for s in samples], [s.stop - s.start for s in samples]
    return [float(total) / count if count else float("nan") for total, count in zip(sums, counts)]


def gait_variable_score(model, ref_mean) -> float:
    """GVS: RMS over the cycle of ``model - ref_mean`` (Baker et al. 2009), in the curves' unit."""
    model, ref_mean = _pair(model, ref_mean)
    return float(_gvs(model - ref_mean))


def sagittal_gait_profile_score(gvs_by_joint: Mapping[str, float]) -> float:
    """Sagittal GPS: RMS of the joints' GVS (not comparable with the published 3-D GPS)."""
    return float(np.sqrt(np.mean(np.square(list(gvs_by_joint.values())))))


def shape_correlation(model, ref_mean) -> float:
    """Pearson correlation of the two curves over the cycle; NaN if either is constant or has NaN."""
    return float(_correlation(*_pair(model, ref_mean)))


def timing_shift(model, ref_mean) -> float:
    """Circular shift (% cycle) that best aligns the reference with the model, by cross-correlation.

    Positive = the model lags the reference: ``model(t) ≈ ref_mean(t - shift)``. Uses the unique samples
    (0 % up to one step before 100 %), so the resolution is the grid step (1 % or 2 %); range (-50, 50].
    NaN if either curve has NaN.
    """
    return float(_timing(*_pair(model, ref_mean)))


def within_band(model, ref_mean, ref_sd, k: float = 1.0) -> float:
    """Share of the cycle's samples (%) where ``|model - ref_mean| <= k * ref_sd``; NaN if any sample is NaN."""
    model, ref_mean, ref_sd = _aligned(_cycle(model, "model"), _cycle(ref_mean, "ref_mean"),
                                       _cycle(ref_sd, "ref_sd"))
    return float(_within(model - ref_mean, ref_sd, k))


@functools.lru_cache(maxsize=256)
def _phase_samples(phases: tuple[tuple[str, tuple[float, float]], ...], n: int) -> tuple[slice, ...]:
    """Per phase, its samples on an n-sample grid by :func:`~pathogait.clinical.phases.phase_mask`, a run of
    them as the phase is an interval (empty phases: none); cached, as every joint of a comparison and every
    analysis of a gait share them."""
    percent = np.linspace(0.0, 100.0, n)
    for name, bounds in phases:
        check_phase(name, bounds)
    runs = []
    for _, bounds in phases:
        inside = np.flatnonzero(phase_mask(percent, bounds))
        runs.append(slice(int(inside[0]), int(inside[-1]) + 1) if len(inside) else slice(0, 0))
    return tuple(runs)


def _null(value: float | None, nulls: list[str] | None, where: str) -> float | None:
    """``value``, or None for NaN (or an infinity) with ``where`` appended to ``nulls``; as it is without
    ``nulls``."""
    if nulls is None or value is None or math.isfinite(value):
        return value
    nulls.append(where)
    return None


def _phase_table(phases: Mapping[str, tuple[float, float]], deviation: list[float], in_sd: list[float] | None,
                 nulls: list[str] | None = None, where: str = "phases") -> dict[str, dict]:
    """Per phase its bounds (checked, so finite) and deviations; with ``nulls``, JSON-ready (:func:`_null`)."""
    return {name: {"start": float(start), "end": float(end),
                   "mean_deviation": _null(deviation[i], nulls, f"{where}.{name}.mean_deviation"),
                   "mean_deviation_sd": None if in_sd is None else _null(in_sd[i], nulls,
                                                                         f"{where}.{name}.mean_deviation_sd")}
            for i, (name, (start, end)) in enumerate(phases.items())}


def phase_deviations(model, ref_mean, ref_sd=None,
                     phases: Mapping[str, tuple[float, float]] | None = None) -> dict[str, dict]:
    """Mean of ``model - ref_mean`` per phase, in the curves' unit and (with ``ref_sd``) in SD units.

    phases : name -> (start %, end %); default :data:`RANCHO_PHASES`. Pass phases placed from the model's
    own events to use those instead. An empty phase (start == end) or one with no sample gives NaN.
    Returns name -> {"start", "end", "mean_deviation", "mean_deviation_sd" (None without ``ref_sd``)}.
    """
    phases = RANCHO_PHASES if phases is None else phases
    model, ref_mean = _pair(model, ref_mean)
    deviation = model - ref_mean
    samples = _phase_samples(tuple(phases.items()), len(deviation))
    in_sd = None if ref_sd is None else deviation / _aligned(_cycle(ref_sd, "ref_sd"), deviation)[0]
    return _phase_table(phases, _phase_means(deviation, samples),
                        None if in_sd is None else _phase_means(in_sd, samples))


def _joint_curves(curves: Mapping[str, np.ndarray], joints: Sequence[str], name: str) -> dict[str, np.ndarray]:
    """The curves of ``joints``, checked; PathogaitError naming ``name`` for a missing or misshapen one."""
    missing = [joint for joint in joints if joint not in curves]
    if missing:
        raise PathogaitError(name, f"no curve for joint(s) {', '.join(missing)}; given: {', '.join(curves)}")
    return {joint: _cycle(curves[joint], f"{name}.{joint}") for joint in joints}


def _compare(model: dict[str, np.ndarray], means: Mapping[str, np.ndarray],
             sds: Mapping[str, np.ndarray] | None, phases: Mapping[str, tuple[float, float]] | None) -> dict:
    """Per-joint measures and the sagittal GPS (JSON-ready); SD-based measures are None without ``sds``.

    The joints whose curves share one grid are measured together, as rows of (joints, samples) arrays.
    """
    per_joint, notes = {}, []
    phases = RANCHO_PHASES if phases is None else phases
    curves = {}  # joint -> its model, mean (and SD) curves on a common grid
    for joint, a in model.items():
        if np.isnan(a).any():
            notes.append(f"{joint}: {int(np.isnan(a).sum())} of {len(a)} model samples are missing (NaN)")
        given = (a, means[joint]) if sds is None else (a, means[joint], sds[joint])
        curves[joint] = _aligned(*(_cycle(c, name) for c, name in zip(given, ("model", "ref_mean", "ref_sd"))))
    grids: dict[int, list[str]] = {}
    for joint, aligned in curves.items():
        grids.setdefault(len(aligned[0]), []).append(joint)
    joint_nulls = {joint: [] for joint in model}  # each joint's, in the order of its measures
    raw_gvs = {}  # NaN where not computable
    for n, joints in grids.items():
        rows = [np.stack([curves[j][i] for j in joints]) for i in range(len(curves[joints[0]]))]
        deviation = rows[0] - rows[1]
        samples = _phase_samples(tuple(phases.items()), n)
        gvs, correlation, shift = (_gvs(deviation).tolist(), _correlation(rows[0], rows[1]).tolist(),
                                   _timing(rows[0], rows[1]).tolist())
        band = None if sds is None else _within(deviation, rows[2], 1.0).tolist()
        in_sd = None if sds is None else deviation / rows[2]
        for i, joint in enumerate(joints):
            where, null, raw_gvs[joint] = f"joints.{joint}", joint_nulls[joint], gvs[i]
            per_joint[joint] = {
                "samples": n, "gvs": _null(gvs[i], null, f"{where}.gvs"),
                "correlation": _null(correlation[i], null, f"{where}.correlation"),
                "timing_shift_percent": _null(shift[i], null, f"{where}.timing_shift_percent"),
                "within_1sd_percent": None if band is None else _null(band[i], null,
                                                                      f"{where}.within_1sd_percent"),
                "phases": _phase_table(phases, _phase_means(deviation[i], samples),
                                       None if in_sd is None else _phase_means(in_sd[i], samples), null,
                                       f"{where}.phases")}
    per_joint = {joint: per_joint[joint] for joint in model}  # in the order given
    nulls = [where for joint in model for where in joint_nulls[joint]]
    gps = sagittal_gait_profile_score({joint: raw_gvs[joint] for joint in model})
    result = {"joints": per_joint, "sagittal_gps": _null(gps, nulls, "sagittal_gps")}
    empty = [name for name, bounds in phases.items() if is_empty(bounds)]
    if empty:
        notes.append(f"empty phase(s) {', '.join(empty)} (start == end): their deviations are null")
    if nulls:
        notes.append("not computable (an empty phase, NaN samples or a constant curve), reported as null: "
                     + ", ".join(nulls))
    if sds is None:
        notes.append("the reference is a single curve without SD: SD-based measures are null")
    return {**result, "notes": notes}


def compare_cycle(model_curves: Mapping[str, np.ndarray], reference: Norms, quantity: str = "angle",
                  joints: Sequence[str] = JOINTS, phases: Mapping[str, tuple[float, float]] | None = None) -> dict:
    """Compare a model's gait cycle with a human reference (JSON-ready dict).

    model_curves : joint -> (101,) or (51,) curve, in the reference's unit and sign convention (angles deg,
        flexion/dorsiflexion positive; moments internal, extensor/plantarflexor positive).
    Returns {"reference": labels, "quantity", "units", "conventions", "joints": joint -> {"samples", "gvs",
    "correlation", "timing_shift_percent", "within_1sd_percent", "phases"}, "sagittal_gps", "notes"}; a NaN
    measure is None and listed in the notes.
    """
    curves = {joint: reference.curve(joint, quantity) for joint in joints}
    result = _compare(_joint_curves(model_curves, joints, "model_curves"), {j: c.mean for j, c in curves.items()},
                      {j: c.sd for j, c in curves.items()}, phases)
    return {"reference": {"id": reference.id, "title": reference.title, "group": reference.group,
                          "population": reference.population, "side": reference.side, "hip": reference.hip},
            "quantity": quantity, "units": {j: c.unit for j, c in curves.items()},
            "conventions": {j: c.convention for j, c in curves.items()}, **result}


def compare_curves(a: Mapping[str, np.ndarray], b: Mapping[str, np.ndarray], joints: Sequence[str] = JOINTS,
                   phases: Mapping[str, tuple[float, float]] | None = None) -> dict:
    """The measures of :func:`compare_cycle` for two model cycles, ``b`` taken as the reference mean (no SD).

    E.g. a pathological gait against the model's own normal gait. a, b : joint -> (101,) or (51,) curve.
    """
    return _compare(_joint_curves(a, joints, "a"), _joint_curves(b, joints, "b"), None, phases)


def normal_gps_distribution(reference: Norms, quantity: str = "angle",
                            joints: Sequence[str] = JOINTS) -> np.ndarray:
    """Leave-one-out sagittal GPS of each reference subject, (n_subjects,) (read-only; cached per reference).

    Each subject's curves (per ``reference.side``; default both sides averaged per subject) are scored
    against the NaN-aware mean of the other subjects. A subject with NaN samples scores NaN.
    """
    return _normal_gps_distribution(reference, quantity, tuple(joints))


@functools.lru_cache(maxsize=16)
def _normal_gps_distribution(reference: Norms, quantity: str, joints: tuple[str, ...]) -> np.ndarray:
    subjects = [reference.curve(joint, quantity).subjects for joint in joints]
    if any(s is None for s in subjects):
        raise PathogaitError("reference", f"reference '{reference.id}' has no per-subject curves; "
                                          "percentiles need one that has (fukuchi2018-adults)")
    scores = np.empty(len(subjects[0]))
    for i in range(len(scores)):
        others = [np.nanmean(np.delete(s, i, axis=0), axis=0) for s in subjects]
        scores[i] = sagittal_gait_profile_score(
            {j: gait_variable_score(s[i], m) for j, s, m in zip(joints, subjects, others)})
    scores.flags.writeable = False
    return scores


def gps_percentile(score: float, reference: Norms, quantity: str = "angle",
                   joints: Sequence[str] = JOINTS) -> dict:
    """Where a sagittal GPS lies among the reference subjects' leave-one-out scores (JSON-ready dict).

    percentile = 100 (#normal < score + ½ #normal == score) / #normal; z = (score − mean) / SD (ddof = 1).
    Subjects whose score is NaN (missing samples) are left out and counted in ``n_excluded``. Compute
    ``score`` with :func:`compare_cycle` on the same reference, quantity and joints.
    """
    if not np.isfinite(score):
        raise PathogaitError("score", f"score must be a finite number, got {score}")
    scores = normal_gps_distribution(reference, quantity, joints)
    normal = scores[np.isfinite(scores)]
    percentile = 100.0 * (np.sum(normal < score) + 0.5 * np.sum(normal == score)) / len(normal)
    mean, sd = float(np.mean(normal)), float(np.std(normal, ddof=1))
    return {"score": float(score), "percentile": float(percentile), "z": (float(score) - mean) / sd,
            "normal_mean": mean, "normal_sd": sd, "n_normal": int(len(normal)),
            "n_excluded": int(len(scores) - len(normal)), "quantity": quantity, "joints": list(joints),
            "method": (f"leave-one-out sagittal GPS of each of {reference.id}'s subjects (side: "
                       f"{reference.side}) against the mean of the others")}


@functools.lru_cache(maxsize=32)
def scale_moments(reference: Norms, body_mass_kg: float) -> Norms:
    """The reference with its moment curves (N.m/kg) multiplied by ``body_mass_kg``, in N.m.

    For comparison with model joint torques (the biped's total mass is 40 kg). The title names the mass and
    the population group ("adults" or "children"); other quantities are unchanged. Cached (per reference
    object and mass): the result is read-only, as the reference is.
    """
    if not (np.isfinite(body_mass_kg) and body_mass_kg > 0):
        raise PathogaitError("body_mass_kg", f"must be a positive number of kg, got {body_mass_kg}")

    def scaled(curve: Curve) -> Curve:
        arrays = {"mean": curve.mean, "sd": curve.sd, "subjects": curve.subjects}
        arrays = {k: None if v is None else v * body_mass_kg for k, v in arrays.items()}
        for array in arrays.values():
            if array is not None:
                array.setflags(write=False)
        return dataclasses.replace(curve, unit="N.m", **arrays)

    curves = {key: scaled(c) if key[1] == "moment" else c for key, c in reference.curves.items()}
    return dataclasses.replace(
        reference, curves=MappingProxyType(curves),
        title=f"{reference.title}; moments scaled to {body_mass_kg:g} kg body mass ({reference.group})")
