"""Load and faults against a local server (loopback only, bounded in count and time).

    python benchmarks/load.py [--clients 32] [--seconds 60] [--workers 2] [--max-steps 3]

1. *Load*: ``--clients`` concurrent clients for ``--seconds``, uncached (every request a new gait speed, so every
   one simulates) then cached (one request repeated), on a server with the default queue
   (PATHOGAIT_QUEUE_SIZE): answers by status, 503s lacking Retry-After, p50/p95/p99 of all answers and of the 200s.
   Pass: nothing but 200 and 503-with-Retry-After.
2. *Faults*, each on its own fresh server:
   * a worker killed in mid-request: that request answers 503 ``worker_died``, the next one 200;
   * a request that kills every worker it meets (a watcher kills any worker that starts computing while the
     request is open): answered once (one 503, one worker killed), not retried on the others;
   * every worker killed while idle: the next requests (as many as workers) all answer 200;
3. *Restart*: identical requests before and after a server restart give byte-identical bodies.

Prints the command and one line per check; exits 1 if any check fails.
"""

from __future__ import annotations

import argparse
import asyncio
import os
import shlex
import signal
import sys
import threading
import time
from pathlib import Path

import httpx

from bench_api import phase, start_server

from pathogait.api.settings import Settings

QUEUE_SIZE = Settings.model_fields["queue_size"].default
#: A request that simulates for a while (an uncached myelodysplasia walk of many steps).
LONG = {"pathology": {"preset": "myelodysplasia", "severity": 50}, "max_steps": 500}
#: Distinct requests for the restart check: every preset, a failure and a custom modifier.
RESTART = [{"max_steps": 6}, {"pathology": {"preset": "myelodysplasia", "severity": 50}, "max_steps": 6},
           {"pathology": {"preset": "poliomyelitis", "severity": 50, "side": "left"}, "max_steps": 6},
           {"pathology": {"preset": "poliomyelitis_hyperextension", "severity": 10}, "max_steps": 6},
           {"gait": {"clearance": 0.5}},
           {"pathology": {"custom": [{"joint": "knee", "action": "extensor", "side": "right", "strength": 0.5}]},
            "reference": "schwartz2008-children-free", "max_steps": 6}]


def workers_of(server_pid: int) -> list[int]:
    """PIDs of the server's simulation workers (its spawned multiprocessing children)."""
    children = []
    for task in Path(f"/proc/{server_pid}/task").iterdir():
        children += [int(p) for p in (task / "children").read_text().split()]
    return [pid for pid in children if b"spawn_main" in Path(f"/proc/{pid}/cmdline").read_bytes()]


def cpu_ticks(pid: int) -> int:
    fields = Path(f"/proc/{pid}/stat").read_text().rsplit(") ", 1)[1].split()
    return int(fields[11]) + int(fields[12])  # utime + stime


def wait_dead(pid: int, timeout_s: float = 10.0) -> None:
    """Until ``pid`` is gone or a zombie."""
    deadline = time.monotonic() + timeout_s
    while time.monotonic() < deadline:
        try:
            if Path(f"/proc/{pid}/stat").read_text().rsplit(") ", 1)[1].startswith("Z"):
                return
        except FileNotFoundError:
            return
        time.sleep(0.01)
    raise RuntimeError(f"process {pid} did not die")


def stop(process) -> None:
    process.send_signal(signal.SIGINT)
    process.wait(timeout=30)


def kill_computing_workers(server_pid: int, done: threading.Event, killed: list[int]) -> None:
    """Until ``done``: kill every worker whose CPU time grows (it is computing), recording its pid."""
    seen = {}
    while not done.is_set():
        for pid in workers_of(server_pid):
            try:
                ticks = cpu_ticks(pid)
            except FileNotFoundError:
                continue
            if pid in seen and ticks > seen[pid] and pid not in killed:
                os.kill(pid, signal.SIGKILL)
                killed.append(pid)
            seen[pid] = ticks
        time.sleep(0.05)


def post_while_killing(url: str, server_pid: int, body: dict) -> tuple[httpx.Response, list[int]]:
    done, killed = threading.Event(), []
    watcher = threading.Thread(target=kill_computing_workers, args=(server_pid, done, killed))
    watcher.start()
    try:
        r = httpx.post(url + "/api/simulate", json=body, timeout=120)
    finally:
        done.set()
        watcher.join()
    return r, killed


def check(results: list, name: str, ok: bool, detail: str) -> None:
    results.append(ok)
    print(f"{'PASS' if ok else 'FAIL'}  {name}: {detail}")


def load(args, results) -> None:
    process, url = start_server(args.workers, QUEUE_SIZE)
    try:
        base = {"max_steps": args.max_steps}
        httpx.post(url + "/api/simulate", json=base, timeout=600)  # warm the workers and the cache
        phases = {"uncached": asyncio.run(phase(url, args.clients, args.seconds,
                                                lambda i: {**base, "gait": {"speed": 1.3 + (i % 100_000) * 1e-6}})),
                  "cached": asyncio.run(phase(url, args.clients, args.seconds, lambda i: base))}
    finally:
        stop(process)
    for name, r in phases.items():
        others = {s: n for s, n in r["statuses"].items() if s not in (200, 503)}
        counts = ", ".join(f"{n} × {s}" for s, n in sorted(r["statuses"].items(), key=str))
        check(results, f"load {name}", not others and r["no_retry_after"] == 0,
              f"{counts} in {r['elapsed_s']:.0f} s ({r['throughput']:.1f} req/s); all answers p50/p95/p99 "
              f"{r['p50']:.0f}/{r['p95']:.0f}/{r['p99']:.0f} ms, 200s {r['ok_p50']:.0f}/{r['ok_p95']:.0f}/"
              f"{r['ok_p99']:.0f} ms; 503 without Retry-After: {r['no_retry_after']}")


def faults(args, results) -> None:
    process, url = start_server(args.workers, QUEUE_SIZE)
    try:
        httpx.post(url + "/api/simulate", json={"max_steps": 3}, timeout=600)  # warm
        r, killed = post_while_killing(url, process.pid, {**LONG, "gait": {"speed": 1.31}})
        replaced = httpx.get(url + "/api/health").json()["workers_replaced"]
        died = r.status_code == 503 and r.json()["error"] == "worker_died" and "retry-after" in r.headers
        check(results, "worker killed mid-request", died and len(killed) == 1,
              f"that request {r.status_code} {r.json().get('error', r.json().get('status'))}, "
              f"{len(killed)} worker killed")
        check(results, "a request that kills every worker it meets", died and len(killed) == 1 and replaced == 1,
              f"answered once ({r.status_code}), {len(killed)} of {args.workers} workers met and killed, "
              f"{replaced} replaced")
        nxt = httpx.post(url + "/api/simulate", json={**LONG, "max_steps": 6}, timeout=120)
        check(results, "the next request", nxt.status_code == 200, f"{nxt.status_code} {nxt.json().get('status')}")
        idle = workers_of(process.pid)
        for pid in idle:
            os.kill(pid, signal.SIGKILL)
        for pid in idle:
            wait_dead(pid)
        after = [httpx.post(url + "/api/simulate", json={"max_steps": 3, "gait": {"speed": 1.2 + i * 0.01}},
                            timeout=120).status_code for i in range(len(idle))]
        check(results, "every worker killed while idle", after == [200] * len(idle),
              f"{len(idle)} idle workers killed, the next {len(idle)} requests: {after}")
    finally:
        stop(process)


def restart(args, results) -> None:
    bodies = []
    for _ in range(2):
        process, url = start_server(args.workers, QUEUE_SIZE)
        try:
            bodies.append([httpx.post(url + "/api/simulate", json=b, timeout=600).content for b in RESTART])
        finally:
            stop(process)
    same = sum(a == b for a, b in zip(*bodies))
    check(results, "server restart", same == len(RESTART),
          f"{same} of {len(RESTART)} distinct requests byte-identical after the restart")


def main(argv: list[str] | None = None) -> int:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--clients", type=int, default=32)
    parser.add_argument("--seconds", type=float, default=60.0, help="per load phase")
    parser.add_argument("--workers", type=int, default=2, help="server's worker processes")
    parser.add_argument("--max-steps", type=int, default=3, help="steps per load request")
    parser.add_argument("--skip-load", action="store_true", help="faults and restart only")
    args = parser.parse_args(argv)
    if not 1 <= args.clients <= 64 or not 0 < args.seconds <= 120 or not 1 <= args.workers <= 8:
        parser.error("--clients must be in 1..64, --seconds in (0, 120], --workers in 1..8")
    signal.signal(signal.SIGTERM, lambda *_: sys.exit(1))  # stopped from outside: still stop the servers
    print("command:", shlex.join([sys.executable, *sys.argv]))
    print(f"{args.workers} workers, queue {QUEUE_SIZE}, {args.clients} clients, max_steps {args.max_steps}")
    results: list[bool] = []
    if not args.skip_load:
        load(args, results)
    faults(args, results)
    restart(args, results)
    return 0 if all(results) else 1


if __name__ == "__main__":
    sys.exit(main())
