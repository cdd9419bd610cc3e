#!/usr/bin/env python3
"""Which full-state tolerance can the compiled engine take? (issue 12; docs/speed.md, session 6)

    python benchmarks/tolerance_scan.py                       # the scan quoted in docs/speed.md (~5 min)
    python benchmarks/tolerance_scan.py --candidates 1e-8 --contacts pinned --scipy-cases 0

Simulates the analysis' walk (the preset's pathology against the model's normal gait, as ``analyse`` does) of
every preset at severities 0–100 % in steps of 10, for each contact model, with the compiled engine's full state
(``SimulationOptions.compiled_rtol``, ``compiled_atol`` = rtol / 10) at each candidate tolerance and at the
reference rtol 1e-12. The criterion for a candidate: in every case the same status, number of steps and period
as the reference (so the 1e-6 convergence test fires at the same step), and on each case the scipy engine
(DOP853, rtol 1e-8, the readable reference; ~1.3 s a step, so a few pinned cases only) is run on, its largest
error against the reference — in the step durations (s) and in the post-impact states (rad, rad/s) — below the
scipy engine's own. Prints each case with the candidates that change its outcome, the errors on the scipy
cases, each candidate's largest errors over all cases and its verdict, and the exact command.
"""

from __future__ import annotations

import argparse
import shlex
import sys

import numpy as np

from pathogait.analysis.analyse import pathology_for
from pathogait.analysis.normal import normal_walk
from pathogait.analysis.request import AnalysisRequest
from pathogait.clinical.presets import PRESETS
from pathogait.engine.contact import CONTACT_MODELS
from pathogait.engine.options import SimulationOptions
from pathogait.engine.walk import simulate

REFERENCE_RTOL = 1e-12
SCIPY_CASES = (("myelodysplasia", 100), ("poliomyelitis", 100), ("poliomyelitis_hyperextension", 100),
               ("poliomyelitis_hyperextension", 50), ("poliomyelitis_hyperextension", 40))


def walk(preset: str, severity: float, contact: str, **options):
    """The analysis' walk of preset at severity (%) under contact, with the given SimulationOptions fields."""
    request = AnalysisRequest(preset=preset, severity_pct=severity, contact=contact)
    normal = normal_walk(request.gait, request.gains, request.max_steps, request.contact)
    return simulate(request.gait, modifier=pathology_for(request, normal), gains=request.gains,
                    options=SimulationOptions(max_steps=request.max_steps, contact=contact, **options))


def compiled_walk(preset: str, severity: float, contact: str, rtol: float):
    """walk by the compiled engine with full-state tolerances rtol, rtol / 10."""
    return walk(preset, severity, contact, compiled_rtol=rtol, compiled_atol=rtol / 10)


def outcome(result) -> tuple:
    """(status, steps, period): what a tolerance must not change."""
    return result.status.value, len(result.steps), result.period


def errors(result, reference) -> tuple[float, float]:
    """Largest |Δ| of the step durations (s) and of the post-impact states (rad, rad/s) against reference, over
    the steps both have."""
    pairs = list(zip(result.steps, reference.steps))
    starts = list(zip(result.step_starts, reference.step_starts))
    duration = max((abs(a.duration_s - b.duration_s) for a, b in pairs), default=0.0)
    state = max((float(np.max(np.abs(a - b))) for a, b in starts), default=0.0)
    return duration, state


def cases(contacts):
    """(preset, severity %, contact): normal once per contact, every other preset at 10–100 %."""
    for contact in contacts:
        yield "normal", 0, contact
        for preset in PRESETS:
            if preset != "normal":
                for severity in range(10, 101, 10):
                    yield preset, severity, contact


def main(argv=None) -> int:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--candidates", type=float, nargs="+", default=[1e-9, 2e-9, 3e-9, 5e-9, 1e-8],
                        help="full-state rtol values to check (atol = rtol / 10)")
    parser.add_argument("--contacts", nargs="+", choices=CONTACT_MODELS, default=list(CONTACT_MODELS))
    parser.add_argument("--scipy-cases", type=int, default=len(SCIPY_CASES),
                        help=f"how many of {SCIPY_CASES} to run by the scipy engine (pinned contact; ~1.3 s a step)")
    args = parser.parse_args(argv)

    results, broken = {}, {rtol: 0 for rtol in args.candidates}
    print("case | reference (status, steps, period) | candidates that change it", flush=True)
    for case in cases(args.contacts):
        reference = compiled_walk(*case, REFERENCE_RTOL)
        results[case] = reference, {rtol: compiled_walk(*case, rtol) for rtol in args.candidates}
        changed = [f"rtol {rtol:g}: {outcome(r)}" for rtol, r in results[case][1].items()
                   if outcome(r) != outcome(reference)]
        for rtol, r in results[case][1].items():
            broken[rtol] += outcome(r) != outcome(reference)
        print(f"{' '.join(map(str, case))} | {outcome(reference)} | {'; '.join(changed) or '-'}", flush=True)

    beaten = {rtol: 0 for rtol in args.candidates}
    print("\nerrors against the reference (durations s / post-impact states), scipy engine first:")
    for preset, severity in SCIPY_CASES[:args.scipy_cases]:
        case = preset, severity, "pinned"
        reference, candidates = results[case]
        scipy_result = walk(*case, engine="scipy")
        bound = errors(scipy_result, reference)
        same = "" if outcome(scipy_result) == outcome(reference) else f" (outcome {outcome(scipy_result)})"
        line = f"  {preset} {severity} %: scipy{same} {bound[0]:.1e} / {bound[1]:.1e}"
        for rtol, r in candidates.items():
            e = errors(r, reference)
            beaten[rtol] += not (e[0] < bound[0] and e[1] < bound[1])
            line += f" | {rtol:g}: {e[0]:.1e} / {e[1]:.1e}"
        print(line, flush=True)

    print("\nrtol | cases changed | scipy cases not beaten | largest errors over all cases (s / states) | meets")
    for rtol in args.candidates:
        worst = np.max([errors(r[rtol], ref) for ref, r in results.values()], axis=0)
        ok = broken[rtol] == 0 and beaten[rtol] == 0
        print(f"{rtol:g} | {broken[rtol]} | {beaten[rtol]} | {worst[0]:.1e} / {worst[1]:.1e} | {'yes' if ok else 'no'}")
    print("\ncommand: python " + shlex.join(["benchmarks/tolerance_scan.py", *(argv or sys.argv[1:])]))
    return 0


if __name__ == "__main__":
    sys.exit(main())
