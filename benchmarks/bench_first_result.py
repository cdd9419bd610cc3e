"""Time to the first result on a fresh install: `pathogait serve` with an empty compiled-kernel cache.

    python benchmarks/bench_first_result.py [--workers 2] [--timeout 600]

Each run starts a server on a free loopback port with NUMBA_CACHE_DIR set to a folder of its own (empty at the
first start: nothing compiled, as after `pip install`), waits until GET / answers (the dashboard), then posts
the page's first request (POST /api/simulate, the normal gait) and times it. Side by side, in this order:

* *request builds*: the application without warm-up (``uvicorn --factory pathogait.api.app:create_app``): the
  first request builds the kernels in its worker, the page shows "Simulating…" meanwhile;
* *serve, warm-up*: ``pathogait serve``, which builds them at start-up (/api/health "warming"; the page says
  "preparing the simulator (first start only)");
* *serve, cached*: ``pathogait serve`` again on the cache the previous run filled (every later start).

Prints per run: seconds from the process start to the dashboard's answer and to the first result, the CPU
seconds the server and its workers used (to the end of the run), and what /api/health said when the dashboard
answered. Bounded by --timeout per run.
"""

from __future__ import annotations

import argparse
import json
import os
import resource
import shlex
import socket
import subprocess
import sys
import tempfile
import time
import urllib.request


def _free_port() -> int:
    with socket.socket() as s:
        s.bind(("127.0.0.1", 0))
        return s.getsockname()[1]


def _get(url: str) -> bytes | None:
    try:
        with urllib.request.urlopen(url, timeout=2) as r:
            return r.read()
    except OSError:
        return None


def _children_cpu_s() -> float:
    """CPU seconds of the ended child processes (a server counts with the workers it has joined)."""
    usage = resource.getrusage(resource.RUSAGE_CHILDREN)
    return usage.ru_utime + usage.ru_stime


def run(command: list[str], cache_dir: str, workers: int, timeout_s: float) -> dict:
    port = _free_port()
    env = {**os.environ, "NUMBA_CACHE_DIR": cache_dir, "PATHOGAIT_WORKERS": str(workers),
           "PATHOGAIT_PORT": str(port), "PATHOGAIT_HOST": "127.0.0.1", "PATHOGAIT_SIM_TIMEOUT_S": str(timeout_s)}
    url = f"http://127.0.0.1:{port}"
    cpu_before = _children_cpu_s()
    started = time.perf_counter()
    server = subprocess.Popen(command + ["--port", str(port)], env=env, stdout=subprocess.DEVNULL,
                              stderr=subprocess.DEVNULL)
    try:
        deadline = started + timeout_s
        while _get(url + "/") is None:
            if time.perf_counter() > deadline or server.poll() is not None:
                raise RuntimeError("the server did not answer GET /")
            time.sleep(0.1)
        page_s = time.perf_counter() - started
        health = json.loads(_get(url + "/api/health"))
        request = urllib.request.Request(url + "/api/simulate", b"{}", {"Content-Type": "application/json"})
        with urllib.request.urlopen(request, timeout=timeout_s) as r:
            status = json.load(r)["status"]
        first_s = time.perf_counter() - started
    finally:
        server.terminate()
        server.wait(30)
    return {"page_s": page_s, "first_s": first_s, "cpu_s": _children_cpu_s() - cpu_before, "status": status,
            "health_at_page": health["status"]}


def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--workers", type=int, default=2)
    parser.add_argument("--timeout", type=float, default=600.0, help="limit of one run (s)")
    args = parser.parse_args()
    print("$", shlex.join([sys.executable] + sys.argv), flush=True)
    uvicorn = [sys.executable, "-m", "uvicorn", "--factory", "pathogait.api.app:create_app", "--host", "127.0.0.1"]
    serve = [sys.executable, "-m", "pathogait", "serve", "--host", "127.0.0.1"]
    with tempfile.TemporaryDirectory() as fresh_a, tempfile.TemporaryDirectory() as fresh_b:
        runs = [("request builds (no warm-up), empty cache", uvicorn, fresh_a),
                ("pathogait serve (warm-up), empty cache", serve, fresh_b),
                ("pathogait serve (warm-up), cached", serve, fresh_b)]
        print(f"{'run':44s} {'GET / s':>8s} {'first result s':>15s} {'CPU s':>7s}  health at page load")
        for name, command, cache in runs:
            r = run(command, cache, args.workers, args.timeout)
            print(f"{name:44s} {r['page_s']:8.1f} {r['first_s']:15.1f} {r['cpu_s']:7.1f}  {r['health_at_page']} "
                  f"({r['status']})", flush=True)


if __name__ == "__main__":
    main()
