#!/usr/bin/env python3
"""Simulator speed and accuracy: the compiled engine beside the scipy engine (issues 7 and 12).

    python benchmarks/bench_simulate.py                     # everything (a few minutes)
    python benchmarks/bench_simulate.py --accuracy-steps 0  # skip the slow tight-tolerance reference run

Prints, for the normal gait on one thread: simulated steps per second and microseconds per right-hand-side
evaluation (integration time / evaluations, integrator included) of both engines side by side and their
ratio; for torque-limited walks (free steps on the sliding surface, limited ones in the full state): ms per
simulated step of the compiled engine with its full state by BDF and by Dormand–Prince, and of the scipy
engine, side by side in the same run, with the statuses; the compiled engine's accuracy against a
tight-tolerance reference run (step periods, gait-cycle angles);
the cold start of a fresh process (import + first simulation, compiled kernels loaded from numba's cache);
the 21-point severity sweep of each pathological preset over 2 processes (myelodysplasia also with the full
state by Dormand–Prince); peak memory. Then the exact command that produced them.
"""

from __future__ import annotations

import argparse
import multiprocessing
import os
import resource
import shlex
import subprocess
import sys
import time

import numpy as np

from pathogait.clinical import cycle as gaitcycle
from pathogait.clinical.presets import PRESETS, build_pathology, knee_extension_peak_nm
from pathogait.control.sliding_mode import ControllerGains
from pathogait.engine import scipy_step
from pathogait.engine.compiled import step as fast
from pathogait.engine.options import SimulationOptions
from pathogait.engine.walk import simulate

COLD = ("import time, resource; t = time.perf_counter(); from pathogait.engine.walk import simulate; r = simulate(); "
        "print(time.perf_counter() - t, resource.getrusage(resource.RUSAGE_SELF).ru_maxrss / 1024, r.status.value)")


class _Counter:
    """Counts the scipy engine's right-hand-side evaluations and its integration time (s)."""

    def __init__(self):
        self.nfev, self.seconds, self._solve = 0, 0.0, scipy_step.solve_ivp

    def __call__(self, *args, **kwargs):
        t = time.perf_counter()
        sol = self._solve(*args, **kwargs)
        self.seconds += time.perf_counter() - t
        self.nfev += sol.nfev
        return sol


def _fast_counts(steps: int):
    """(steps/s, µs per RHS evaluation) of the compiled engine over ``steps`` steps, best of 5 runs."""
    options = SimulationOptions(engine="compiled", max_steps=steps, stop_on_convergence=False)
    simulate(options=options)  # load the compiled kernels
    nfev, seconds, original = [0], [0.0], fast.integrate_step

    def counting(*args):
        t = time.perf_counter()
        step = original(*args)
        seconds[0] += time.perf_counter() - t
        nfev[0] += step.nfev
        return step

    best = np.inf
    fast.integrate_step = counting
    try:
        for _ in range(5):
            nfev[0], seconds[0] = 0, 0.0
            t = time.perf_counter()
            simulate(options=options)
            wall = time.perf_counter() - t
            if wall < best:
                best, per_eval = wall, seconds[0] / nfev[0]
    finally:
        fast.integrate_step = original
    return steps / best, per_eval * 1e6


def _reference_counts(steps: int):
    counter = _Counter()
    scipy_step.solve_ivp = counter
    try:
        t = time.perf_counter()
        simulate(options=SimulationOptions(engine="scipy", max_steps=steps, stop_on_convergence=False))
        wall = time.perf_counter() - t
    finally:
        scipy_step.solve_ivp = counter._solve
    return steps / wall, counter.seconds / counter.nfev * 1e6


# torque-limited walks: (label, preset, severity %, controller gains)
LIMITED_CASES = (
    ("myelodysplasia 100 %", "myelodysplasia", 100.0, ControllerGains()),
    ("myelodysplasia 50 %", "myelodysplasia", 50.0, ControllerGains()),
    ("poliomyelitis 50 %", "poliomyelitis", 50.0, ControllerGains()),
    ("poliomyelitis 70 %", "poliomyelitis", 70.0, ControllerGains()),
    ("myelodysplasia 100 %, Λ = 30", "myelodysplasia", 100.0, ControllerGains(lam=(30.0,) * 4)),
    ("poliomyelitis 60 %, Λ = 30", "poliomyelitis", 60.0, ControllerGains(lam=(30.0,) * 4)),
)


def _limited(steps: int, reference_steps: int, peak: float):
    """Per limited case: (label, {method: (ms per step, status, steps)}) for the compiled engine's full state by
    BDF and by Dormand–Prince (best of 3, alternating) and the scipy engine (one run of reference_steps)."""
    rows = []
    for label, preset, severity, gains in LIMITED_CASES:
        modifier = build_pathology(preset, severity, knee_extension_peak=peak)
        out = {}
        for _ in range(3):
            for method in ("bdf", "rk45"):
                options = SimulationOptions(max_steps=steps, full_state_method=method)
                t = time.perf_counter()
                r = simulate(modifier=modifier, gains=gains, options=options)
                ms = 1000 * (time.perf_counter() - t) / max(1, len(r.steps) + (r.failure is not None))
                if method not in out or ms < out[method][0]:
                    out[method] = (ms, r.status.value, len(r.steps))
        if reference_steps:
            options = SimulationOptions(engine="scipy", max_steps=reference_steps, stop_on_convergence=False)
            t = time.perf_counter()
            r = simulate(modifier=modifier, gains=gains, options=options)
            out["scipy"] = (1000 * (time.perf_counter() - t) / max(1, len(r.steps) + (r.failure is not None)),
                            r.status.value, len(r.steps))
        rows.append((label, out))
    return rows


def _accuracy(steps: int):
    """Largest step-period and gait-cycle-angle differences of the compiled engine from a tight reference run."""
    opts = dict(max_steps=steps, stop_on_convergence=False)
    tight = simulate(options=SimulationOptions(engine="scipy", rtol=1e-11, atol=1e-12, **opts))
    out = simulate(options=SimulationOptions(engine="compiled", **opts))
    d_period = max(abs(a.duration_s - b.duration_s) for a, b in zip(tight.steps, out.steps))
    d_angle = 0.0
    for side in ("right", "left"):
        ca, cb = gaitcycle.leg_cycle(tight, side), gaitcycle.leg_cycle(out, side)
        for key in ("hip_flexion_deg", "knee_flexion_deg", "ankle_dorsiflexion_deg"):
            d_angle = max(d_angle, float(np.max(np.abs(ca.curves[key] - cb.curves[key]))))
    return d_period, d_angle, out.steps[-1].duration_s


def _cold_start():
    out = subprocess.run([sys.executable, "-c", COLD], capture_output=True, text=True, check=True)
    seconds, rss, status = out.stdout.split()
    return float(seconds), float(rss), status


def _sweep_point(preset: str, severity: float, peak: float, method: str = "bdf") -> tuple[str, int]:
    r = simulate(modifier=build_pathology(preset, severity, knee_extension_peak=peak),
                 options=SimulationOptions(full_state_method=method))
    return r.status.value, len(r.steps)


def _sweeps(processes: int) -> dict[str, tuple[float, list]]:
    """Per pathological preset: wall time (s) of its 21-point severity sweep, 0..100 % (simulations only, one
    severity per task so that both processes stay busy), and the (status, steps) of each point."""
    peak = knee_extension_peak_nm(simulate())
    severities = np.linspace(0.0, 100.0, 21)
    out = {}
    with multiprocessing.get_context("fork").Pool(processes) as pool:
        pool.starmap(_sweep_point, [("normal", 0.0, peak)] * processes)  # start the workers
        runs = [(preset, "bdf") for preset in PRESETS if preset != "normal"] + [("myelodysplasia", "rk45")]
        for preset, method in runs:
            t = time.perf_counter()
            results = pool.starmap(_sweep_point, [(preset, float(s), peak, method) for s in severities], chunksize=1)
            out[f"{preset} ({method})"] = time.perf_counter() - t, results
    return out


def main() -> int:
    parser = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    parser.add_argument("--steps", type=int, default=40, help="steps per fast-engine run")
    parser.add_argument("--reference-steps", type=int, default=3, help="steps of the reference run")
    parser.add_argument("--accuracy-steps", type=int, default=6, help="steps of the accuracy runs (0: skip)")
    parser.add_argument("--processes", type=int, default=2, help="processes of the severity sweep")
    parser.add_argument("--limited-steps", type=int, default=40, help="steps at most per torque-limited walk")
    parser.add_argument("--limited-reference-steps", type=int, default=1,
                        help="steps of the scipy engine per torque-limited walk (0: skip)")
    args = parser.parse_args()
    if not fast.AVAILABLE:
        print(f"compiled engine unavailable: {fast.UNAVAILABLE_REASON}")
        return 1
    cold_s, cold_rss, cold_status = _cold_start()
    fast_rate, fast_us = _fast_counts(args.steps)
    ref_rate, ref_us = _reference_counts(args.reference_steps)
    print(f"normal gait, one thread         {'fast':>12} {'reference':>12} {'ratio':>8}")
    print(f"simulated steps/s               {fast_rate:12.1f} {ref_rate:12.3f} {fast_rate / ref_rate:8.0f}")
    print(f"µs per RHS evaluation           {fast_us:12.3f} {ref_us:12.1f} {ref_us / fast_us:8.0f}")
    peak = knee_extension_peak_nm(simulate())
    print(f"torque-limited walks, ms per step   {'BDF':>8} {'RK45':>8} {'scipy':>9} {'RK45/BDF':>8} "
          f"{'scipy/BDF':>9}  status (steps)")
    for label, out in _limited(args.limited_steps, args.limited_reference_steps, peak):
        bdf_ms, rk_ms = out["bdf"][0], out["rk45"][0]
        ref_ms = out["scipy"][0] if "scipy" in out else float("nan")
        same = "" if out["bdf"][1:] == out["rk45"][1:] else f" | RK45: {out['rk45'][1]} ({out['rk45'][2]})"
        print(f"{label:34s} {bdf_ms:8.2f} {rk_ms:8.2f} {ref_ms:9.0f} {rk_ms / bdf_ms:8.2f} {ref_ms / bdf_ms:9.0f}  "
              f"{out['bdf'][1]} ({out['bdf'][2]}){same}")
    if args.accuracy_steps:
        d_period, d_angle, period = _accuracy(args.accuracy_steps)
        print(f"accuracy vs reference at rtol 1e-11 ({args.accuracy_steps} steps): step period within {d_period:.2e} s "
              f"(step {args.accuracy_steps}: {period:.9f} s), gait-cycle angles within {d_angle:.2e} deg")
    print(f"cold start (fresh process: import + first simulation, cached kernels): {cold_s:.2f} s, "
          f"peak RSS {cold_rss:.0f} MB ({cold_status})")
    for preset, (wall, results) in _sweeps(args.processes).items():
        walking = sum(status.startswith("walking") for status, _ in results)
        print(f"21-point {preset} severity sweep (simulate, {args.processes} processes): {wall:.2f} s "
              f"({walking} walking, {sum(n for _, n in results)} steps)")
    children = resource.getrusage(resource.RUSAGE_CHILDREN).ru_maxrss / 1024
    main_rss = resource.getrusage(resource.RUSAGE_SELF).ru_maxrss / 1024
    print(f"peak RSS: this process {main_rss:.0f} MB, largest child process (sweep worker, cold start) "
          f"{children:.0f} MB")
    print(f"cpu: {os.cpu_count()} cores, load average {os.getloadavg()[0]:.2f} at the end")
    print("command: " + " ".join(shlex.quote(a) for a in ["python", *sys.argv]))
    return 0


if __name__ == "__main__":
    sys.exit(main())
