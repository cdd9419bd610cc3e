#!/usr/bin/env python3
"""Where the time of one analysis goes: simulation, cycle extraction, comparisons, the rest, its answer (issue 12).

    python benchmarks/profile_request.py [--preset myelodysplasia --severity 100] [--max-steps 40] [--repeats 5]
                                         [--api]

Times each part of :func:`pathogait.analysis.analyse.analyse` in this process (median of --repeats runs after a
warm-up, so the model's normal gait and the reference curves are cached as in a server's worker): the
simulation of the request's walk, both legs' cycles, the comparisons with the reference and the normal gait,
the rest of the analysis (summary, phases, effort, stick figure), and the worker's answer (the lean JSON body,
gzipped, and the analysis pickled: :func:`pathogait.api.lean.answer`); for
each of the compiled engine's full-state methods (BDF, the default, and Dormand–Prince), runs alternating. With
--api it also prints the timeline of one request through the server (2 workers, loopback, bench_api's uncached
requests over one kept-alive connection): an instrumented `pathogait serve` stamps, on the machine-wide
perf_counter clock, the client's send, the HTTP parse, the route, the cache key, the reference check, the pool
call, the worker's parts (walks, cycles, effort, comparisons, stick figure, lean body, gzip), the reply and the
response; per point, the median ms since the client sent the request and since the point before.
"""

from __future__ import annotations

import argparse
import contextlib
import dataclasses
import shlex
import signal
import statistics
import subprocess
import sys
import time
from pathlib import Path

import httpx

import pathogait.analysis.analyse as analyse_module
from pathogait.analysis.request import AnalysisRequest
from pathogait.analysis.sweep import summarise
from pathogait.api.lean import answer
from pathogait.engine.options import SimulationOptions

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


# --- --api: one request's timeline through an instrumented server -------------------------------------------------
# Every point is time.perf_counter(), a clock shared by the processes of one machine, so the client's, the
# server's and the worker's points fall on one axis.
_EVENTS: list[tuple[str, float]] = []  # the server process' points of the request in progress
#: The parts of the worker's job stamped where they start and end (names in pathogait.analysis.analyse, then
#: in pathogait.api.lean).
WORKER_PARTS = {"normal_walk": "normal walk", "simulate": "pathological walk", "normal_cycles": "normal cycles",
                "both_legs": "cycles", "effort": "effort", "_comparisons": "comparisons",
                "stick_figure": "stick figure", "ground_reaction": "ground reaction",
                "failure_timeline": "failure timeline", "spatiotemporal": "spatiotemporal"}
ANSWER_PARTS = {"lean_body": "lean body (round, JSON)", "gzipped": "lean body gzipped"}


def _stamped(label: str, func, events: list):
    def wrapper(*args, **kwargs):
        events.append((label + " starts", time.perf_counter()))
        try:
            return func(*args, **kwargs)
        finally:
            events.append((label + " done", time.perf_counter()))

    return wrapper


_WORKER_EVENTS: list[tuple[str, float]] = []  # a worker's points of its call in progress


def timed_answer(request: AnalysisRequest, data_dir):
    """The worker's job (pathogait.api.services.worker.simulate_answer) with its parts stamped: (points, answer)."""
    from pathogait.api import lean
    from pathogait.api.services import worker

    events = _WORKER_EVENTS
    if not events and not getattr(analyse_module, "_stamped", False):  # the first call patches this worker
        for module, parts in ((analyse_module, WORKER_PARTS), (lean, ANSWER_PARTS)):
            for name, label in parts.items():
                setattr(module, name, _stamped("worker: " + label, getattr(module, name), events))
        worker.answer = _stamped("worker: answer", worker.answer, events)
        analyse_module._stamped = True
    events.clear()
    events.append(("worker starts the job", time.perf_counter()))
    out = worker.simulate_answer(request, data_dir)
    events.append(("worker returns the job", time.perf_counter()))
    return list(events), out


def serve_timed(port: int) -> None:
    """`pathogait serve` (2 workers) with the request's points stamped; GET /timeline gives the last request's."""
    import json
    from multiprocessing.connection import Connection

    import uvicorn

    from pathogait.api.app import create_app
    from pathogait.api.routes import simulate as route
    from pathogait.api.schemas.requests import SimulateIn
    from pathogait.api.services import dispatch, pool, worker
    from pathogait.api.settings import Settings

    def point(label):
        _EVENTS.append((label, time.perf_counter()))

    def after(label, func):
        def wrapper(*args, **kwargs):
            out = func(*args, **kwargs)
            point(label)
            return out
        return wrapper

    to_core = SimulateIn.to_core
    SimulateIn.to_core = lambda self: (point("route starts (body read, validated)"), to_core(self))[1]
    route.runs.cache_key = after("cache key made", dispatch.cache_key)
    check = dispatch.check_reference

    async def check_reference(*args):
        point("reference check starts")
        await check(*args)
        point("reference checked")

    dispatch.check_reference = check_reference
    run = pool.WorkerPool.run

    async def pool_run(self, func, *args, **kwargs):
        if func is not worker.simulate_answer:
            return await run(self, func, *args, **kwargs)
        point("pool.run called")
        events, out = await run(self, timed_answer, *args, **kwargs)
        point("pool.run returns")
        _EVENTS.extend(events)
        return out

    pool.WorkerPool.run = pool_run
    send, recv = Connection.send, Connection.recv
    Connection.send = lambda self, obj: (point("pickling the call"), send(self, obj), point("call sent"))[1]
    Connection.recv = lambda self: (out := recv(self), point("reply received and unpickled"))[0]
    app = create_app(Settings(workers=2), warm_up=True)

    async def timed(scope, receive, sent):
        if scope["type"] == "http" and scope["path"] == "/timeline":
            body = json.dumps(_EVENTS).encode()
            await sent({"type": "http.response.start", "status": 200,
                        "headers": [(b"content-type", b"application/json")]})
            return await sent({"type": "http.response.body", "body": body})
        if scope["type"] == "http" and scope["path"] == "/api/simulate":
            _EVENTS.clear()
            point("app called (HTTP parsed)")

            async def stamped(message):
                if message["type"] == "http.response.start":
                    point("response starts")
                await sent(message)
                if message["type"] == "http.response.body" and not message.get("more_body"):
                    point("response sent")

            return await app(scope, receive, stamped)
        await app(scope, receive, sent)

    uvicorn.run(timed, host="127.0.0.1", port=port, log_level="warning")


def timeline(body_of, repeats: int) -> list[tuple[str, float, float]]:
    """One request's points through the instrumented server, each request new, over one kept-alive connection
    (as a browser's): per point, its label, the median ms since the client sent the request and the median ms
    since the point before (the points in time order)."""
    from bench_api import _free_port

    port = _free_port()
    process = subprocess.Popen([sys.executable, __file__, "--serve-timed", str(port)])
    runs = []
    try:
        with httpx.Client(base_url=f"http://127.0.0.1:{port}", timeout=600) as client:
            for _ in range(600):
                with contextlib.suppress(httpx.TransportError):
                    if client.get("/api/health").json()["status"] == "ok":
                        break
                time.sleep(0.2)
            for i in range(repeats + 4):  # the first four load both workers' kernels and caches
                began = time.perf_counter()
                client.post("/api/simulate", json=body_of(i)).raise_for_status()
                ended = time.perf_counter()
                events = [("client sends", began), *client.get("/timeline").json(), ("client has the answer", ended)]
                if i >= 4:
                    runs.append(sorted(events, key=lambda e: e[1]))
    finally:
        process.send_signal(signal.SIGINT)
        process.wait(timeout=30)
    labels = [label for label, _ in runs[0]]
    rows = []
    for k, label in enumerate(labels):
        same = [r for r in runs if [lab for lab, _ in r] == labels]
        since = statistics.median(1000 * (r[k][1] - r[0][1]) for r in same)
        step = statistics.median(1000 * (r[k][1] - r[k - 1][1]) for r in same) if k else 0.0
        rows.append((label, since, step))
    return rows


def main() -> int:
    parser = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    parser.add_argument("--preset", default="myelodysplasia")
    parser.add_argument("--severity", type=float, default=100.0)
    parser.add_argument("--max-steps", type=int, default=SimulationOptions.max_steps)
    parser.add_argument("--repeats", type=int, default=5)
    parser.add_argument("--api", action="store_true", help="also time the request through a local server")
    parser.add_argument("--serve-timed", type=int, metavar="PORT", help=argparse.SUPPRESS)  # --api's server
    args = parser.parse_args()
    if args.serve_timed:
        serve_timed(args.serve_timed)
        return 0
    print("command:", shlex.join(["python", *sys.argv]))
    request = AnalysisRequest(preset=args.preset, severity_pct=args.severity, max_steps=args.max_steps)
    by_method = in_process(request, args.repeats)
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
    if args.api:
        sys.path.insert(0, str(Path(__file__).parent))
        from bench_api import bodies

        rows = timeline(bodies(args.preset, args.severity, args.max_steps)[0], args.repeats)
        print(f"through the API (2 workers, bench_api's uncached requests, median of {args.repeats}): ms since the "
              "client sent it, ms since the point before")
        for label, since, step in rows:
            print(f"  {label:45s} {since:7.2f} {step:7.2f}")
    return 0


if __name__ == "__main__":
    sys.exit(main())
