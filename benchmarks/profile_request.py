#!/usr/bin/env python3
"""Where the time of one analysis goes: simulation, cycle extraction, comparisons, the rest, its answer (issue 12).

    python benchmarks/profile_request.py [--preset myelodysplasia --severity 100] [--repeats 5] [--api]

Times each part of :func:`pathogait.analysis.analyse.analyse` in this process (median of --repeats runs after a
warm-up, so the model's normal gait and the reference curves are cached as in a server's worker): the
simulation of the request's walk, both legs' cycles, the comparisons with the reference and the normal gait,
the rest of the analysis (summary, phases, effort, stick figure), and the worker's answer (the lean JSON body,
gzipped, and the analysis pickled: :func:`pathogait.api.lean.answer`); for
each of the compiled engine's full-state methods (BDF, the default, and Dormand–Prince), runs alternating. With
--api it also starts `pathogait serve` (2 workers, loopback) and times the same request end to end (median,
each request new: its severity moved by 1e-6 %), so the difference is the server's own share (HTTP, pool).
"""

from __future__ import annotations

import argparse
import dataclasses
import shlex
import signal
import statistics
import sys
import time

import httpx

import pathogait.analysis.analyse as analyse_module
from pathogait.analysis.request import AnalysisRequest
from pathogait.analysis.sweep import summarise
from pathogait.api.lean import answer

PARTS = {"simulation": ("simulate",), "cycles": ("both_legs", "normal_cycles"), "comparisons": ("_comparisons",)}


def _timed(name: str, func, spent: dict):
    def wrapper(*args, **kwargs):
        t = time.perf_counter()
        try:
            return func(*args, **kwargs)
        finally:
            spent[name] = spent.get(name, 0.0) + time.perf_counter() - t

    return wrapper


def in_process(request: AnalysisRequest, repeats: int, methods=("bdf", "rk45")) -> dict[str, dict[str, float]]:
    """Per full-state method: median ms per part over ``repeats`` analyses (after one warm-up), alternating."""
    originals = {name: getattr(analyse_module, name) for names in PARTS.values() for name in names}

    def simulate_by(method):
        def simulate(*args, options, **kwargs):
            return originals["simulate"](*args, options=dataclasses.replace(options, full_state_method=method),
                                         **kwargs)
        return simulate

    runs = {method: [] for method in methods}
    try:
        for i in range(repeats + 1):
            for method in methods:
                spent: dict[str, float] = {}
                for part, names in PARTS.items():
                    for name in names:
                        func = simulate_by(method) if name == "simulate" else originals[name]
                        setattr(analyse_module, name, _timed(part, func, spent))
                t = time.perf_counter()
                body = analyse_module.analyse(request)
                spent["analysis"] = time.perf_counter() - t
                t = time.perf_counter()
                answer({**body, "summary": summarise(body)})  # as the worker's job ends
                spent["answer"] = time.perf_counter() - t
                if i:  # the first round warms up
                    runs[method].append(spent)
    finally:
        for name, func in originals.items():
            setattr(analyse_module, name, func)
    out = {}
    for method, rows in runs.items():
        parts = {part: 1000 * statistics.median(r.get(part, 0.0) for r in rows)
                 for part in (*PARTS, "analysis", "answer")}
        parts["rest"] = parts["analysis"] - sum(parts[p] for p in PARTS)
        out[method] = parts
    return out


def through_api(body_of, repeats: int) -> float:
    """Median ms of POST /api/simulate on a fresh local server (2 workers), each request new, over one
    kept-alive connection (as a browser's; a new httpx client per request adds its own set-up, ~20 ms)."""
    sys.path.insert(0, str(__import__("pathlib").Path(__file__).parent))
    from bench_api import start_server

    process, url = start_server(2)
    try:
        with httpx.Client(base_url=url, timeout=600) as client:
            for i in range(4):  # load both workers' kernels and caches
                client.post("/api/simulate", json=body_of(-1 - i))
            times = []
            for i in range(repeats):
                t = time.perf_counter()
                client.post("/api/simulate", json=body_of(i)).raise_for_status()
                times.append(1000 * (time.perf_counter() - t))
    finally:
        process.send_signal(signal.SIGINT)
        process.wait(timeout=30)
    return statistics.median(times)


def main() -> int:
    parser = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    parser.add_argument("--preset", default="myelodysplasia")
    parser.add_argument("--severity", type=float, default=100.0)
    parser.add_argument("--repeats", type=int, default=5)
    parser.add_argument("--api", action="store_true", help="also time the request through a local server")
    args = parser.parse_args()
    print("command:", shlex.join(["python", *sys.argv]))
    by_method = in_process(AnalysisRequest(preset=args.preset, severity_pct=args.severity), args.repeats)
    print(f"{args.preset} {args.severity:g} %, in process (median of {args.repeats}), ms, full state by:")
    print(f"  {'':12s} {'BDF':>14s} {'Dormand–Prince':>16s}")
    for part in (*PARTS, "rest", "answer", "total"):
        cells = []
        for method in ("bdf", "rk45"):
            parts = by_method[method]
            total = parts["analysis"] + parts["answer"]
            value = total if part == "total" else parts[part]
            cells.append(f"{value:7.1f} ({100 * value / total:4.1f} %)")
        print(f"  {part:12s} {cells[0]:>14s} {cells[1]:>16s}")
    total = by_method["bdf"]["analysis"] + by_method["bdf"]["answer"]
    if args.api:
        def body_of(i):
            return {"pathology": {"preset": args.preset, "severity": args.severity - 1e-6 * (i + 5)}}

        api_ms = through_api(body_of, args.repeats)
        print(f"  through the API (2 workers, median of {args.repeats}): {api_ms:.1f} ms, "
              f"server's own share {api_ms - total:.1f} ms")
    return 0


if __name__ == "__main__":
    sys.exit(main())
