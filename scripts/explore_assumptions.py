#!/usr/bin/env python3
"""Which one set of model assumptions walks every preset at the paper's severity (evidence for docs/assumptions.md).

    python scripts/explore_assumptions.py [--steps 40] [--procs 2] [--write]

Grid: contact model × controller law × α × Λ × K (α and Λ the same for every constraint; Φ = 0.1 rad/s and
kd = 20 1/s fixed). Each of the four presets is analysed at 100 % (right leg affected) and reported with its
status, steps, period, smallest normal ground reaction, sagittal GPS against the adults, and knee and hip
effort ∫|τ|dt of the affected leg's cycle.

The default is chosen by this criterion: (1) all four presets walk at 100 % under the paper's contact model
(pinned), and the ground never has to pull the pinned foot down with more than the body's weight
(min Fy ≥ −m g = −392 N; added after the first run, whose choice, Λ = 25 1/s, walked poliomyelitis only with
a pull of 13.7 kN); (2) among those, the set closest to the gains first
chosen (Slotine–Li, α = Λ = 10 1/s, K = 20 rad/s²): Slotine–Li before computed-torque, then the smallest
|ln α/10| + |ln Λ/10| + |ln K/20|; (3) tie-break: the largest smallest normal reaction over the four presets
(the least the ground must pull). For the chosen set the script then bisects, under both contact models, the
largest severity at which each preset walks, and walks the hyperextension preset's severity axis in 10 % steps
both ways: σ = −0.15 rad at every severity above 0 (the preset) and σ moved linearly with the cap (before).

``--write`` replaces the generated part of docs/assumptions.md (between its ``scan`` markers); without it the
tables are printed. Bounded: 1008 analyses of at most ``--steps`` steps plus about 130 for the sweeps and the axis,
about five minutes on two processes.
"""

from __future__ import annotations

import argparse
import itertools
import math
import time
from dataclasses import replace
from multiprocessing import Pool
from pathlib import Path

from pathogait.analysis.analyse import analyse, pathology_for
from pathogait.analysis.normal import normal_walk
from pathogait.analysis.request import AnalysisRequest
from pathogait.analysis.sweep import sweep
from pathogait.clinical.presets import POLIO_HYPEREXTENSION_SIGMA, PRESETS
from pathogait.control.sliding_mode import LAWS, ControllerGains
from pathogait.engine.contact import CONTACT_MODELS, contact_block
from pathogait.engine.options import SimulationOptions
from pathogait.engine.results import WALKING_STATUSES
from pathogait.engine.walk import simulate
from pathogait.errors import PathogaitError
from pathogait.physics.model import BipedParameters

PRESET_NAMES = tuple(PRESETS)
ALPHAS = (5.0, 10.0, 20.0)
LAMS = (10.0, 15.0, 20.0, 25.0, 30.0, 40.0, 60.0)
KS = (10.0, 20.0, 50.0)
FIRST = {"law": "slotine_li", "alpha": 10.0, "lam": 10.0, "k": 20.0}
_BODY = BipedParameters()
#: Criterion (1): the largest pull (N) the ground may exert on the pinned foot, the body's weight.
MAX_PULL_N = _BODY.total_mass_kg * _BODY.gravity_m_s2
DOC = Path(__file__).resolve().parents[1] / "docs" / "assumptions.md"
BEGIN, END = "<!-- scan:begin (scripts/explore_assumptions.py --write) -->", "<!-- scan:end -->"


def gains_of(law: str, alpha: float, lam: float, k: float) -> ControllerGains:
    return ControllerGains(alpha=(alpha,) * 5, lam=(lam,) * 4, k=k, law=law)


def row_of(out: dict) -> dict:
    """The scan's numbers of one analysis."""
    side = out["input"]["side"]
    effort = out["effort"][side] if out["effort"] else None
    return {"status": out["status"], "walking": out["status"] in WALKING_STATUSES, "steps": len(out["steps"]),
            "period": out["period_steps"], "cause": out["failure"]["cause"] if out["failure"] else None,
            "min_fy": out["contact"]["min_normal_force_n"],
            "gps": out["comparison"]["reference"]["sagittal_gps"] if out["comparison"] else None,
            "knee": effort["knee"]["cycle"]["abs_impulse_nms"] if effort else None,
            "hip": effort["hip"]["cycle"]["abs_impulse_nms"] if effort else None}


def analysed_row(request: AnalysisRequest) -> dict:
    """row_of the analysis; an analysis that raises (a bug outside the walk, e.g. degenerate model phases) is
    a row of its own, status "analysis-error", counted as not walking."""
    try:
        return row_of(analyse(request))
    except PathogaitError as exc:
        return {"status": "analysis-error", "walking": False, "steps": 0, "period": None, "cause": str(exc),
                "min_fy": None, "gps": None, "knee": None, "hip": None}


def run_one(job: tuple) -> tuple:
    contact, law, alpha, lam, k, preset, severity, steps = job
    request = AnalysisRequest(preset=preset, severity_pct=severity, max_steps=steps, contact=contact,
                              gains=gains_of(law, alpha, lam, k))
    return job[:7], analysed_row(request)


def grid_jobs(steps: int) -> list[tuple]:
    """Every set and preset at 100 % under both contact models."""
    return [(c, law, a, lam, k, p, 100.0, steps) for c, law, a, lam, k, p in
            itertools.product(CONTACT_MODELS, LAWS, ALPHAS, LAMS, KS, PRESET_NAMES)]


def distance(law: str, alpha: float, lam: float, k: float) -> tuple:
    """Criterion (2): law first, then the log-distance from the gains first chosen."""
    return (law != FIRST["law"], abs(math.log(alpha / FIRST["alpha"])) + abs(math.log(lam / FIRST["lam"]))
            + abs(math.log(k / FIRST["k"])))


def choose(rows: dict) -> tuple:
    """The default by the stated criterion: (law, α, Λ, K) or None."""
    walking = []
    for law, alpha, lam, k in itertools.product(LAWS, ALPHAS, LAMS, KS):
        cells = [rows[("pinned", law, alpha, lam, k, p, 100.0)] for p in PRESET_NAMES]
        if all(c["walking"] for c in cells) and min(c["min_fy"] for c in cells) >= -MAX_PULL_N:
            smallest = min(c["min_fy"] for c in cells)
            walking.append((distance(law, alpha, lam, k), -smallest, (law, alpha, lam, k)))
    return min(walking)[2] if walking else None, len(walking)


def _cell(c: dict) -> str:
    if c["status"] == "analysis-error":
        return f"analysis error ({c['cause']})"
    if not c["walking"]:
        return f"{c['status']} ({c['cause']}, step {c['steps'] + 1})"
    period = f"P{c['period']}" if c["period"] else "n.c."
    gps = "—" if c["gps"] is None else f"{c['gps']:.1f}°"
    knee = "—" if c["knee"] is None else f"{c['knee']:.0f}"
    hip = "—" if c["hip"] is None else f"{c['hip']:.0f}"
    return f"walks {c['steps']} {period}, Fy≥{c['min_fy']:.0f} N, GPS {gps}, knee {knee}, hip {hip}"


def scan_table(rows: dict) -> list[str]:
    head = "| contact | law | α | Λ | K | " + " | ".join(PRESET_NAMES) + " |"
    lines = [head, "|" + "---|" * (5 + len(PRESET_NAMES))]
    for contact, law, alpha, lam, k in itertools.product(CONTACT_MODELS, LAWS, ALPHAS, LAMS, KS):
        cells = [_cell(rows[(contact, law, alpha, lam, k, p, 100.0)]) for p in PRESET_NAMES]
        lines.append(f"| {contact} | {law} | {alpha:g} | {lam:g} | {k:g} | " + " | ".join(cells) + " |")
    return lines


def thresholds(gains: ControllerGains, steps: int, pool: Pool) -> list[str]:
    """Largest walkable severity of each preset under both contact models (analysis.sweep bisection to 1 %)."""
    lines = ["| preset | " + " | ".join(f"{c}: walks up to" for c in CONTACT_MODELS) + " |",
             "|---|" + "---|" * len(CONTACT_MODELS)]

    def evaluate(requests):
        return [row | {"severity_pct": r.severity_pct}
                for r, (_, row) in zip(requests, pool.map(_run_request, requests))]

    for preset in PRESET_NAMES[1:]:
        cells = []
        for contact in CONTACT_MODELS:
            base = AnalysisRequest(preset=preset, max_steps=steps, contact=contact, gains=gains)
            t = sweep(base, [0, 25, 50, 75, 100], evaluate=evaluate)["threshold"]
            up = t["walkable_up_to_pct"]
            fails = "" if t["fails_at_pct"] is None else f", fails at {t['fails_at_pct']:.1f} %"
            mono = "" if t["monotone"] else " (not monotone)"
            cells.append(("none" if up is None else f"{up:.1f} %") + fails + mono)
        lines.append(f"| {preset} | " + " | ".join(cells) + " |")
    return lines


def _run_request(request: AnalysisRequest) -> tuple:
    return request.severity_pct, analysed_row(request)


def _axis_point(job: tuple) -> tuple:
    """One severity of the hyperextension preset, σ as the preset sets it or moved linearly with the cap."""
    contact, linear, severity, gains, steps = job
    request = AnalysisRequest(preset="poliomyelitis_hyperextension", severity_pct=severity, max_steps=steps,
                              contact=contact, gains=gains)
    pathology = pathology_for(request, normal_walk(request.gait, gains, steps, contact))
    sigma = pathology.knee_bias("right", request.gait.knee_bias_rad)
    if linear:
        sigma = request.gait.knee_bias_rad + severity / 100 * (POLIO_HYPEREXTENSION_SIGMA - request.gait.knee_bias_rad)
        pathology = replace(pathology, knee_bias_rad=(("right", sigma),))
    result = simulate(request.gait, modifier=pathology, gains=gains,
                      options=SimulationOptions(max_steps=steps, contact=contact))
    block = contact_block(result, contact)
    text = (f"walks {len(result.steps)}, Fy≥{block['min_normal_force_n']:.0f} N" if result.walking else
            f"{result.status.value} ({result.failure.cause}, step {result.failure.step})")
    return job[:3], (sigma, text)


def hyperextension_axis(gains: ControllerGains, steps: int, pool: Pool) -> list[str]:
    """The hyperextension preset along its severity axis in 10 % steps: σ as the preset sets it (−0.15 rad at
    every severity > 0) and σ moved linearly with the cap (the axis before), under both contact models."""
    severities = [float(s) for s in range(0, 101, 10)]
    jobs = [(c, linear, s, gains, steps) for linear in (False, True) for c in CONTACT_MODELS for s in severities]
    out = dict(pool.map(_axis_point, jobs))
    lines = ["| severity | σ (preset) | pinned | unilateral | σ (linear, before) | pinned | unilateral |",
             "|---|---|---|---|---|---|---|"]
    for s in severities:
        cells = []
        for linear in (False, True):
            sigma = out[("pinned", linear, s)][0]
            cells += [f"{sigma:+.3f}"] + [out[(c, linear, s)][1] for c in CONTACT_MODELS]
        lines.append(f"| {s:.0f} % | " + " | ".join(cells) + " |")
    return lines


def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    parser.add_argument("--steps", type=int, default=40)
    parser.add_argument("--procs", type=int, default=2, choices=(1, 2))
    parser.add_argument("--write", action="store_true", help="rewrite the generated part of docs/assumptions.md")
    args = parser.parse_args()
    started = time.time()
    jobs = grid_jobs(args.steps)
    with Pool(args.procs) as pool:
        rows = dict(pool.imap_unordered(run_one, jobs, chunksize=4))
        chosen, n_walking = choose(rows)
        lines = [f"Generated by `python scripts/explore_assumptions.py --steps {args.steps} --write` "
                 f"({len(jobs)} analyses at 100 %, right leg affected; Φ = 0.1 rad/s, kd = 20 1/s). "
                 "Cells: status, steps simulated, period (P1/P2, n.c. = not converged), smallest normal reaction, "
                 "sagittal GPS vs adults, knee and hip ∫|τ|dt of the affected leg's cycle (N m s).", ""]
        lines += [f"Sets under which all four presets walk at 100 % with the stance foot pinned and the ground pulls "
                  f"with at most the body's weight ({MAX_PULL_N:.0f} N): {n_walking} of "
                  f"{len(LAWS) * len(ALPHAS) * len(LAMS) * len(KS)}.", ""]
        if chosen is None:
            lines += ["**No set walks all four presets**: the default is left unchanged.", ""]
        else:
            law, alpha, lam, k = chosen
            gains = gains_of(law, alpha, lam, k)
            lines += [f"**Chosen by the criterion: pinned, {law}, α = {alpha:g} 1/s, Λ = {lam:g} 1/s, "
                      f"K = {k:g} rad/s²** (`ControllerGains()` {'agrees' if gains == ControllerGains() else 'DIFFERS'}"
                      ").", "", "### Largest walkable severity under the chosen set", "",
                      *thresholds(gains, args.steps, pool), "",
                      "### The hyperextension preset along its severity axis, chosen set", "",
                      *hyperextension_axis(gains, args.steps, pool), ""]
        lines += ["### The scan", "", *scan_table(rows), "",
                  f"Run time: {time.time() - started:.0f} s on {args.procs} process(es)."]
    text = "\n".join(lines)
    if args.write:
        doc = DOC.read_text()
        head, rest = doc.split(BEGIN)
        _, tail = rest.split(END)
        DOC.write_text(f"{head}{BEGIN}\n{text}\n{END}{tail}")
        print(f"wrote {DOC}")
    else:
        print(text)


if __name__ == "__main__":
    main()
