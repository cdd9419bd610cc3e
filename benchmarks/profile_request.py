#!/usr/bin/env python3
"""Where the time of one analysis goes: simulation, cycle extraction, comparisons, the rest, JSON (issue 12).

    python benchmarks/profile_request.py [--preset myelodysplasia --severity 100] [--repeats 5] [--api]

Times each part of :func:`pathogait.analysis.analyse.analyse` in this process (median of --repeats runs after a
warm-up, so the model's normal gait and the reference curves are cached as in a server's worker): the
simulation of the request's walk, both legs' cycles, the comparisons with the reference and the normal gait,
the rest of the analysis (summary, phases, effort, stick figure), and the JSON encoding of the body. With
--api it also starts `pathogait serve` (2 workers, loopback) and times the same request end to end (median,
each request new: its severity moved by 1e-6 %), so the difference is the server's own share (HTTP, pool).
"""

from __future__ import annotations

import argparse
import shlex
import signal
import statistics
import sys
import time

import httpx

import pathogait.analysis.analyse as analyse_module
from pathogait.analysis.request import AnalysisRequest
from pathogait.api.services.worker import encode

PARTS = {"simulation": ("simulate",), "cycles": ("both_legs", "normal_cycles"), "comparisons": ("_comparisons",)}


def _timed(name: str, func, spent: dict):
    def wrapper(*args, **kwargs):
        t = time.perf_counter()
        try:
            return func(*args, **kwargs)
        finally:
            spent[name] = spent.get(name, 0.0) + time.perf_counter() - t

    return wrapper


def in_process(request: AnalysisRequest, repeats: int) -> dict[str, float]:
    """Median ms per part over ``repeats`` analyses (after one warm-up)."""
    encode(analyse_module.analyse(request))
    originals = {name: getattr(analyse_module, name) for names in PARTS.values() for name in names}
    runs = []
    try:
        for _ in range(repeats):
            spent: dict[str, float] = {}
            for part, names in PARTS.items():
                for name in names:
                    setattr(analyse_module, name, _timed(part, originals[name], spent))
            t = time.perf_counter()
            body = analyse_module.analyse(request)
            spent["analysis"] = time.perf_counter() - t
            t = time.perf_counter()
            encode(body)
            spent["json"] = time.perf_counter() - t
            runs.append(spent)
    finally:
        for name, func in originals.items():
            setattr(analyse_module, name, func)
    out = {part: 1000 * statistics.median(r.get(part, 0.0) for r in runs) for part in (*PARTS, "analysis", "json")}
    out["rest"] = out["analysis"] - sum(out[p] for p in PARTS)
    return out


def through_api(body_of, repeats: int) -> float:
    """Median ms of POST /api/simulate on a fresh local server (2 workers), each request new."""
    sys.path.insert(0, str(__import__("pathlib").Path(__file__).parent))
    from bench_api import start_server  # noqa: E402 (the benchmark next to this one)

    process, url = start_server(2)
    try:
        for i in range(4):  # load both workers' kernels and caches
            httpx.post(url + "/api/simulate", json=body_of(-1 - i), timeout=600)
        times = []
        for i in range(repeats):
            t = time.perf_counter()
            httpx.post(url + "/api/simulate", json=body_of(i), timeout=600).raise_for_status()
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
    parts = in_process(AnalysisRequest(preset=args.preset, severity_pct=args.severity), args.repeats)
    total = parts["analysis"] + parts["json"]
    print(f"{args.preset} {args.severity:g} %, in process (median of {args.repeats}), ms:")
    for part in (*PARTS, "rest", "json"):
        print(f"  {part:12s} {parts[part]:7.1f}  ({100 * parts[part] / total:4.1f} %)")
    print(f"  {'total':12s} {total:7.1f}")
    if args.api:
        def body_of(i):
            return {"pathology": {"preset": args.preset, "severity": args.severity - 1e-6 * (i + 5)}}

        api_ms = through_api(body_of, args.repeats)
        print(f"  through the API (2 workers, median of {args.repeats}): {api_ms:.1f} ms, "
              f"server's own share {api_ms - total:.1f} ms")
    return 0


if __name__ == "__main__":
    sys.exit(main())
