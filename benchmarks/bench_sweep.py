#!/usr/bin/env python3
"""A 21-point severity sweep through the API, cold, for every pathological preset (issue 12: ≤ 1 s on 2 workers).

    python benchmarks/bench_sweep.py [--workers 2] [--points 21] [--steps 40]

Starts `pathogait serve --workers W` on a free loopback port, warms each worker with one simulation (kernels
loaded: not part of a sweep's time), then POSTs /api/sweep for each pathological preset with ``points``
severities from 0 to the preset's maximum, each preset new to the server's cache (cold): seconds, points
walking, the bisection's probes and the walkable threshold. Then the same sweep again (the whole sweep a cache
hit). Each sweep is everything the dashboard's "Run sweep" waits for (the points and the threshold).
"""

from __future__ import annotations

import argparse
import os
import shlex
import sys
import time

import httpx

from bench_api import start_server

from pathogait.clinical.presets import PRESETS


def main() -> int:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--workers", type=int, default=2)
    parser.add_argument("--points", type=int, default=21)
    parser.add_argument("--steps", type=int, default=40)
    args = parser.parse_args()
    process, url = start_server(args.workers)
    try:
        with httpx.Client(base_url=url, timeout=600) as client:
            for i in range(args.workers):
                client.post("/api/simulate", json={"gait": {"speed": 1.39 - 0.01 * i}, "max_steps": 3})
            print(f"21-point sweeps through POST /api/sweep, {args.workers} workers, max_steps {args.steps}")
            for preset, spec in PRESETS.items():
                if preset == "normal":
                    continue
                top = spec.max_severity_pct
                body = {"preset": preset, "max_steps": args.steps,
                        "severities": [round(top * k / (args.points - 1), 6) for k in range(args.points)]}
                for phase in ("cold", "cached"):
                    start = time.perf_counter()
                    response = client.post("/api/sweep", json=body)
                    seconds = time.perf_counter() - start
                    response.raise_for_status()
                    out = response.json()
                    walking = sum(p["walking"] for p in out["points"])
                    threshold = out["threshold"]
                    print(f"  {preset:30s} {phase:6s} {seconds * 1e3:7.1f} ms  {walking}/{len(out['points'])} walking, "
                          f"{len(threshold['probes'])} probes, walks up to {threshold['walkable_up_to_pct']} %")
    finally:
        process.terminate()
        process.wait()
    print(f"cpu: {os.cpu_count()} cores, load average {os.getloadavg()[0]:.2f} at the end")
    print("command: python " + " ".join(shlex.quote(a) for a in sys.argv))
    return 0


if __name__ == "__main__":
    sys.exit(main())
