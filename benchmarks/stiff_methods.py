#!/usr/bin/env python3
"""Evaluations per method on one torque-limited step in the full state (why the compiled engine uses BDF there).

    python benchmarks/stiff_methods.py [--preset myelodysplasia --severity 100 --step 4] [--rtol 1e-9]

Integrates the step's full state (q, q̇) from its post-impact state over its duration with scipy's RK45,
DOP853, LSODA, BDF and Radau on the compiled right-hand side (step.full_state_rhs), at rtol and
atol = rtol / 10 as the compiled engine's full state, and prints steps, right-hand-side evaluations,
Jacobians and the error at the end against DOP853 at rtol 1e-13; then the compiled engine's own counts for
the same step with its full state by BDF and by Dormand–Prince. Takes about a minute (scipy's BDF is slow in
Python; its evaluations are what counts).
"""

from __future__ import annotations

import argparse
import shlex
import sys

import numpy as np
from scipy.integrate import solve_ivp

from pathogait.analysis.analyse import pathology_for
from pathogait.analysis.normal import normal_walk
from pathogait.analysis.request import AnalysisRequest
from pathogait.control.constraints import ConstraintTargets
from pathogait.control.sliding_mode import ControllerGains
from pathogait.engine.compiled import step as fast
from pathogait.engine.options import SimulationOptions
from pathogait.engine.walk import simulate
from pathogait.physics.model import BipedParameters

METHODS = ("RK45", "DOP853", "LSODA", "BDF", "Radau")


def main() -> int:
    parser = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    parser.add_argument("--preset", default="myelodysplasia")
    parser.add_argument("--severity", type=float, default=100.0)
    parser.add_argument("--step", type=int, default=4, help="index of the step (from 0)")
    parser.add_argument("--rtol", type=float, default=1e-9)
    args = parser.parse_args()
    print("command:", shlex.join(["python", *sys.argv]))
    request = AnalysisRequest(preset=args.preset, severity_pct=args.severity)
    modifier = pathology_for(request, normal_walk(request.gait, request.gains, request.max_steps))
    walk = simulate(request.gait, modifier=modifier,
                    options=SimulationOptions(max_steps=args.step + 1, stop_on_convergence=False))
    if len(walk.steps) <= args.step:
        print(f"the walk has {len(walk.steps)} steps: {walk.message}")
        return 1
    x0, side, duration = walk.step_starts[args.step], walk.steps[args.step].stance_side, walk.steps[args.step].duration_s
    targets = ConstraintTargets.for_step(request.gait, modifier.knee_bias(side, request.gait.knee_bias_rad))
    limits, params, gains = modifier.torque_limits(side), BipedParameters(), ControllerGains()
    f = fast.full_state_rhs(x0, targets, limits, params, gains)
    end = solve_ivp(f, (0.0, duration), x0, method="DOP853", rtol=1e-13, atol=1e-14).y[:, -1]
    print(f"{args.preset} {args.severity:g} %, step {args.step} ({duration:.4f} s), rtol {args.rtol:g}")
    print(f"{'method':8s} {'steps':>6s} {'evals':>7s} {'Jacobians':>9s} {'|Δq| end':>9s} {'|Δq̇| end':>9s}")
    for method in METHODS:
        sol = solve_ivp(f, (0.0, duration), x0, method=method, rtol=args.rtol, atol=args.rtol / 10)
        dq, ddq = (float(np.max(np.abs(sol.y[sl, -1] - end[sl]))) for sl in (slice(0, 5), slice(5, 10)))
        print(f"{method:8s} {len(sol.t) - 1:6d} {sol.nfev:7d} {sol.njev:9d} {dq:9.1e} {ddq:9.1e}")
    for method in ("bdf", "rk45"):
        options = SimulationOptions(full_state_method=method, compiled_rtol=args.rtol, compiled_atol=args.rtol / 10)
        step = fast.integrate_step(x0[:5], x0[5:], targets, limits, params, gains, options, 2.0)
        print(f"compiled engine, full state by {method}: {step.nfev} evaluations, {step.rejected} rejected steps, "
              f"stretches {['surface' if s.surface else 'full' for s in step.stretches]}")
    return 0


if __name__ == "__main__":
    sys.exit(main())
