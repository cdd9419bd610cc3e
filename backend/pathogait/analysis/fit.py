"""The closest simulated pathology to a measured gait: per preset, the severity whose cycle is nearest.

Distance: :func:`~pathogait.clinical.measured.distance_deg`, the sagittal GPS between the model's angles (the
cycle of the request's leg, the affected one) and the measured angles. Only gaits that walk are candidates.
Search per preset over 0…max severity: a coarse grid of ``COARSE_POINTS`` severities, then a golden-section
search between the best grid point's neighbours down to ``REFINE_TOLERANCE_PCT`` (it assumes one minimum
there; a severity that does not walk counts as infinitely far). The ``normal`` preset is its one gait.
Presets whose best distances lie within ``tie_deg`` of the closest are reported as not told apart from it.
Evaluation is pluggable (``evaluate`` maps requests to their analyses' angle cycles, None without a walking
cycle, NOT_EVALUATED when out of time; it is called from one thread per preset) so that the server can run
the analyses on its workers through its cache.
"""

from __future__ import annotations

import math
import time
from concurrent.futures import ThreadPoolExecutor
from dataclasses import replace
from typing import Callable

import numpy as np

from pathogait.analysis.request import DEFAULT_REFERENCE, AnalysisRequest
from pathogait.clinical.measured import ANGLE_COLUMNS, MeasuredCycle, distance_deg
from pathogait.clinical.norms import load_norms
from pathogait.clinical.presets import PRESETS
from pathogait.clinical.scores import normal_gps_distribution
from pathogait.engine.results import WALKING_STATUSES

COARSE_POINTS = 13
REFINE_TOLERANCE_PCT = 1.0
_GOLDEN = (math.sqrt(5) - 1) / 2
#: What ``evaluate`` answers for a request it did not run (out of time): the search is then incomplete.
NOT_EVALUATED = "not evaluated"

Angles = dict[str, np.ndarray]
Evaluate = Callable[[list[AnalysisRequest]], list["Angles | str | None"]]


def tie_threshold_deg(data_dir=None) -> float:
    """The spread of healthy adults' sagittal GPS (deg): SD (ddof 1) of the leave-one-out scores of the default
    reference's subjects. Two presets nearer each other than that are not told apart by one measured gait."""
    scores = normal_gps_distribution(load_norms(DEFAULT_REFERENCE, data_dir))
    return float(np.std(scores[np.isfinite(scores)], ddof=1))


def walking_angles(out: dict) -> Angles | None:
    """The angle curves (joint → deg) of an analysis' cycle, or None if it does not walk (or has no cycle)."""
    if out["status"] not in WALKING_STATUSES or out.get("cycle") is None:
        return None
    leg = out["cycle"]["legs"][out["input"]["side"]]  # the model's curves carry the measured columns' names
    return {joint: np.asarray(leg[column]) for column, joint in ANGLE_COLUMNS.items()}


def _severity(value: float, limit: float) -> float:
    """A probed severity to 0.001 %, never past ``limit``."""
    return min(round(float(value), 3), limit)


class _Search:
    """One preset's evaluations (severity → distance, inf when it does not walk), within a deadline."""

    def __init__(self, base: AnalysisRequest, preset: str, measured: MeasuredCycle, evaluate: Evaluate,
                 deadline: float, clock: Callable[[], float]):
        self.base, self.preset, self.measured, self.evaluate = base, preset, measured, evaluate
        self.deadline, self.clock = deadline, clock
        self.seen: dict[float, float] = {}
        self.complete = True

    def distances(self, severities: list[float]) -> list[float]:
        new = [s for s in dict.fromkeys(severities) if s not in self.seen]
        if new:
            if self.clock() > self.deadline:
                self.complete = False
                return [self.seen.get(s, math.inf) for s in severities]
            cycles = self.evaluate([replace(self.base, preset=self.preset, severity_pct=s) for s in new])
            for s, angles in zip(new, cycles):
                if angles is NOT_EVALUATED:
                    self.complete = False
                else:
                    self.seen[s] = math.inf if angles is None else distance_deg(angles, self.measured)
        return [self.seen.get(s, math.inf) for s in severities]

    def golden(self, lo: float, hi: float) -> None:
        """Golden-section search of [lo, hi] down to REFINE_TOLERANCE_PCT (pairs of probes evaluated together)."""
        a, b = lo + (1 - _GOLDEN) * (hi - lo), lo + _GOLDEN * (hi - lo)
        fa, fb = self.distances([_severity(a, hi), _severity(b, hi)])
        while hi - lo > REFINE_TOLERANCE_PCT and self.complete:
            if fa <= fb:
                hi, b, fb = b, a, fa
                a = lo + (1 - _GOLDEN) * (hi - lo)
                fa = self.distances([_severity(a, hi)])[0]
            else:
                lo, a, fa = a, b, fb
                b = lo + _GOLDEN * (hi - lo)
                fb = self.distances([_severity(b, hi)])[0]

    def result(self) -> dict:
        best = min(self.seen, key=lambda s: (self.seen[s], s), default=None)
        walking = sorted(s for s, d in self.seen.items() if math.isfinite(d))
        distance = math.inf if best is None else self.seen[best]
        return {"preset": self.preset, "title": PRESETS[self.preset].title,
                "severity_pct": best if math.isfinite(distance) else None,
                "distance_deg": distance if math.isfinite(distance) else None,
                "walking_between_pct": [walking[0], walking[-1]] if walking else None,
                "evaluated": len(self.seen), "complete": self.complete,
                "evaluations": [{"severity_pct": s, "distance_deg": d if math.isfinite(d) else None}
                                for s, d in sorted(self.seen.items())]}


def fit_preset(base: AnalysisRequest, preset: str, measured: MeasuredCycle, evaluate: Evaluate,
               deadline: float = math.inf, clock: Callable[[], float] = time.monotonic) -> dict:
    """The severity of ``preset`` closest to ``measured``: coarse grid, then golden section around the best."""
    search = _Search(base, preset, measured, evaluate, deadline, clock)
    if preset == "normal":
        search.distances([0.0])
        return {**search.result(), "severity_pct": None}
    limit = PRESETS[preset].max_severity_pct
    grid = [_severity(s, limit) for s in np.linspace(0.0, limit, COARSE_POINTS)]
    distances = search.distances(grid)
    i = int(np.argmin(distances))
    if math.isfinite(distances[i]):
        search.golden(grid[max(i - 1, 0)], grid[min(i + 1, len(grid) - 1)])
    return search.result()


def fit(measured: MeasuredCycle, base: AnalysisRequest, evaluate: Evaluate, tie_deg: float,
        budget_s: float = math.inf, clock: Callable[[], float] = time.monotonic) -> dict:
    """Every preset's closest severity and distance, ranked (JSON-ready).

    tie_deg : presets whose best distance is within this of the closest one are listed in ``ties`` (deg).
    budget_s : wall-clock budget; past it no new severities are evaluated and ``complete`` is false.
    Returns side, ranking (closest first; presets with no walking severity last), ties, tie_deg, complete, note.
    """
    deadline = clock() + budget_s
    with ThreadPoolExecutor(len(PRESETS), thread_name_prefix="fit") as presets:  # searches overlap on the workers
        rows = list(presets.map(lambda name: fit_preset(base, name, measured, evaluate, deadline, clock), PRESETS))
    rows.sort(key=lambda r: (r["distance_deg"] is None, r["distance_deg"] or 0.0))
    for rank, row in enumerate(rows, 1):
        row["rank"] = rank
    best = rows[0]["distance_deg"]
    ties = [] if best is None else [r["preset"] for r in rows[1:]
                                    if r["distance_deg"] is not None and r["distance_deg"] - best < tie_deg]
    complete = all(r["complete"] for r in rows)
    if best is None:
        note = "no walking gait was found" + ("" if complete else " before the time limit") + ": nothing to compare"
    elif ties:
        note = (f"{rows[0]['preset']} and {', '.join(ties)} are within {tie_deg:.2f}° of each other: "
                "the measured gait cannot tell them apart")
    else:
        note = f"{rows[0]['preset']} is closest, by more than {tie_deg:.2f}° over the next preset"
    if not complete and best is not None:
        note += "; the time limit stopped the search early (distances are the best found so far)"
    return {"side": base.side, "ranking": rows, "ties": ties, "tie_deg": tie_deg, "complete": complete,
            "note": note}
