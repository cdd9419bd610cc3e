"""Latency and throughput of POST /api/simulate: N concurrent clients for T seconds, uncached then cached.

    python benchmarks/bench_api.py [--clients 4] [--seconds 10] [--workers 2] [--max-steps 3] [--url URL]
                                   [--preset myelodysplasia --severity 50]
    python benchmarks/bench_api.py --preset all --severities 25,50,75,100 --clients 1 --seconds 3 --max-steps 40

Starts `pathogait serve` on a free loopback port (or uses --url, which must be loopback), then runs two phases
per preset and severity: *uncached* (every request new, so every one simulates: the normal preset varies the
gait speed by 1e-6 m/s per request, a pathological preset its severity by 1e-6 %, as a slider does, so that
the model's normal gait stays cached in the worker) and *cached* (one request repeated after a warm-up).
Prints the command, then per phase: requests, errors (non-200), throughput (requests/s) and the p50/p95/p99
latency (ms), against the goals of issue 12 (uncached p50 ≤ 50 ms, normal ≤ 15 ms). Bounded: at most 64
clients and 300 s per phase.
"""

from __future__ import annotations

import argparse
import asyncio
import collections
import itertools
import os
import shlex
import signal
import socket
import subprocess
import sys
import time
from urllib.parse import urlparse

import httpx
import numpy as np

LOOPBACK = {"127.0.0.1", "::1", "localhost"}


def _free_port() -> int:
    with socket.socket() as s:
        s.bind(("127.0.0.1", 0))
        return s.getsockname()[1]


def start_server(workers: int, queue_size: int = 64) -> tuple[subprocess.Popen, str]:
    """`pathogait serve` on a free loopback port, once it answers; ``(process, url)``."""
    port = _free_port()
    process = subprocess.Popen([sys.executable, "-m", "pathogait.cli", "serve", "--host", "127.0.0.1", "--port",
                                str(port), "--workers", str(workers)], stdout=subprocess.DEVNULL,
                               stderr=subprocess.DEVNULL, env={**os.environ, "PATHOGAIT_QUEUE_SIZE": str(queue_size)})
    url = f"http://127.0.0.1:{port}"
    for _ in range(600):
        try:
            if httpx.get(url + "/api/health", timeout=1).status_code == 200:
                return process, url
        except httpx.TransportError:
            time.sleep(0.1)
    process.kill()
    raise SystemExit("the server did not start")


async def phase(url: str, clients: int, seconds: float, body_of) -> dict:
    """``clients`` loops posting ``body_of(i)`` until ``seconds`` have passed; latencies in ms.

    ``statuses`` counts the answers by HTTP status ("transport" for none); ``no_retry_after`` the 503s without
    a Retry-After header; ``ok_p50``… the percentiles of the 200s alone.
    """
    latencies: list[float] = []
    ok_latencies: list[float] = []
    statuses: collections.Counter = collections.Counter()
    no_retry_after = 0
    counter = itertools.count()
    deadline = time.perf_counter() + seconds

    async def client(http: httpx.AsyncClient):
        nonlocal no_retry_after
        while time.perf_counter() < deadline:
            began = time.perf_counter()
            try:
                r = await http.post(url + "/api/simulate", json=body_of(next(counter)))
                status = r.status_code
                no_retry_after += status == 503 and "retry-after" not in r.headers
            except httpx.HTTPError:
                status = "transport"
            latencies.append(1000 * (time.perf_counter() - began))
            statuses[status] += 1
            if status == 200:
                ok_latencies.append(latencies[-1])

    began = time.perf_counter()
    async with httpx.AsyncClient(timeout=600) as http:
        await asyncio.gather(*(client(http) for _ in range(clients)))
    elapsed = time.perf_counter() - began
    p50, p95, p99 = np.percentile(latencies, [50, 95, 99]) if latencies else (float("nan"),) * 3
    ok50, ok95, ok99 = np.percentile(ok_latencies, [50, 95, 99]) if ok_latencies else (float("nan"),) * 3
    return {"requests": len(latencies), "errors": len(latencies) - statuses[200],
            "throughput": len(latencies) / elapsed, "p50": p50, "p95": p95, "p99": p99,
            "statuses": dict(statuses), "no_retry_after": no_retry_after, "elapsed_s": elapsed, "ok_p50": ok50, "ok_p95": ok95, "ok_p99": ok99}


GOAL_MS = {"normal": 15.0}  # uncached p50 goals of issue 12; every other preset 50 ms
GOAL_DEFAULT_MS = 50.0


def bodies(preset: str, severity: float, max_steps: int):
    """(uncached body of request i, cached body) for one preset and severity."""
    base = {"max_steps": max_steps}
    if preset == "normal":
        return (lambda i: {**base, "gait": {"speed": 1.3 + (i % 100_000) * 1e-6}}), base
    base["pathology"] = {"preset": preset, "severity": severity}
    step = -1e-6 if severity > 50 else 1e-6

    def uncached(i):
        return {**base, "pathology": {"preset": preset, "severity": severity + step * (1 + i % 100_000)}}

    return uncached, base


def main(argv: list[str] | None = None) -> int:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--clients", type=int, default=4)
    parser.add_argument("--seconds", type=float, default=10.0)
    parser.add_argument("--workers", type=int, default=os.cpu_count() or 1, help="server's worker processes")
    parser.add_argument("--max-steps", type=int, default=3, help="steps per simulation")
    parser.add_argument("--url", help="a running server on loopback (default: start one)")
    parser.add_argument("--preset", default="normal", help="pathology preset of every request, or 'all'")
    parser.add_argument("--severity", type=float, default=100.0, help="its severity (%%)")
    parser.add_argument("--severities", help="comma-separated severities (%%) instead of --severity")
    args = parser.parse_args(argv)
    if not 1 <= args.clients <= 64 or not 0 < args.seconds <= 300:
        parser.error("--clients must be in 1..64 and --seconds in (0, 300]")
    if args.url and urlparse(args.url).hostname not in LOOPBACK:
        parser.error("--url must be a loopback address")
    print("command:", shlex.join([sys.executable, *sys.argv]))
    severities = [float(v) for v in args.severities.split(",")] if args.severities else [args.severity]
    process, url = (None, args.url.rstrip("/")) if args.url else start_server(args.workers)
    try:
        presets = [p["name"] for p in httpx.get(url + "/api/presets", timeout=60).json()] \
            if args.preset == "all" else [args.preset]
        cases = [(p, s) for p in presets for s in ([100.0] if p == "normal" else severities)]
        # warm every worker (kernels loaded, normal gait and reference curves cached) before measuring
        asyncio.run(phase(url, max(args.workers, args.clients), min(args.seconds, 3.0),
                          lambda i: {"max_steps": args.max_steps, "gait": {"speed": 1.2 + i * 1e-6}}))
        for preset, severity in cases:
            httpx.post(url + "/api/simulate", json=bodies(preset, severity, args.max_steps)[1], timeout=600)
        rows = []
        for preset, severity in cases:
            uncached_body, cached_body = bodies(preset, severity, args.max_steps)
            uncached = asyncio.run(phase(url, args.clients, args.seconds, uncached_body))
            httpx.post(url + "/api/simulate", json=cached_body, timeout=600)  # warm the cache
            cached = asyncio.run(phase(url, args.clients, args.seconds, lambda i, body=cached_body: body))
            status = httpx.post(url + "/api/simulate", json=cached_body, timeout=600).json()["status"]
            rows.append((preset, severity, status, uncached, cached))
    finally:
        if process is not None:
            process.send_signal(signal.SIGINT)
            process.wait(timeout=30)
    print(f"server {url}, {args.clients} clients, {args.seconds:g} s per phase, max_steps {args.max_steps}")
    print(f"{'preset':29s} {'sev %':>5s} {'status':20s} {'phase':9s} {'requests':>8s} {'errors':>6s} {'req/s':>8s} "
          f"{'p50 ms':>8s} {'p95 ms':>8s} {'p99 ms':>8s} {'goal p50':>8s}")
    for preset, severity, status, uncached, cached in rows:
        goal = GOAL_MS.get(preset, GOAL_DEFAULT_MS)
        for name, r in (("uncached", uncached), ("cached", cached)):
            mark = f"{goal:8.0f}" if name == "uncached" else ""
            print(f"{preset:29s} {severity:5.0f} {status:20s} {name:9s} {r['requests']:8d} {r['errors']:6d} "
                  f"{r['throughput']:8.2f} {r['p50']:8.1f} {r['p95']:8.1f} {r['p99']:8.1f} {mark}")
    print(f"cpu: {os.cpu_count()} cores, load average {os.getloadavg()[0]:.2f} at the end")
    return 0


if __name__ == "__main__":
    sys.exit(main())
