"""Atlas speed: a 21 × 21 atlas through the dashboard's API, and the CLI's Dask throughput against one process.

    python benchmarks/bench_atlas.py [--preset poliomyelitis] [--n 21] [--workers 2] [--steps 40]
                                     [--cli-n 6] [--skip-api] [--skip-cli]

* **API** (what the dashboard does): starts `pathogait serve --workers W` on a free loopback port with an empty
  cache, warms each worker with one simulation, then POSTs an n × n atlas (severity 0 → the preset's maximum ×
  speed 1.0 → 1.8 m/s) and polls GET /api/atlas/{id} every 0.25 s until it has ended: seconds and cells/s.
* **CLI** (`pathogait atlas`): the same preset on a cli-n × cli-n grid, once in this process
  (:func:`pathogait.analysis.atlas.atlas`) and once on a LocalCluster of W single-threaded worker processes
  (:func:`pathogait.analysis.atlas_dask.run_atlas`), each warmed first (compiled kernels loaded, the normal gait
  at the grid's first speed simulated); cells/s side by side and their ratio, and the frames compared.

Bounded: the atlas stops at the server's time limit (600 s); the CLI grid is at most 12 × 12.
"""

from __future__ import annotations

import argparse
import shlex
import sys
import tempfile
import time
from pathlib import Path

import httpx
import pandas as pd

from bench_api import start_server

from pathogait.analysis.atlas import Axis, atlas, evaluate_cell
from pathogait.analysis.atlas_dask import run_atlas
from pathogait.analysis.request import AnalysisRequest
from pathogait.clinical.presets import PRESETS
from pathogait.control.constraints import GaitParameters

SPEEDS = (1.0, 1.8)


def axes(preset: str, n: int) -> tuple[Axis, Axis]:
    return Axis("severity", 0.0, PRESETS[preset].max_severity_pct, n), Axis("speed", *SPEEDS, n)


def bench_api(preset: str, n: int, workers: int, steps: int) -> dict:
    process, url = start_server(workers)
    try:
        with httpx.Client(base_url=url, timeout=600) as client:
            for i in range(workers):  # one simulation per worker: kernels loaded (not part of an atlas' time)
                client.post("/api/simulate", json={"gait": {"speed": 1.39 - 0.01 * i}, "max_steps": 3})
            x, y = axes(preset, n)
            body = {"preset": preset, "max_steps": steps, "x": vars(x), "y": vars(y)}
            start = time.perf_counter()
            job = client.post("/api/atlas", json=body).json()
            while job["state"] == "running":
                time.sleep(0.25)
                job = client.get(f"/api/atlas/{job['id']}", params={"since": job["done"]}).json()
            seconds = time.perf_counter() - start
    finally:
        process.terminate()
        process.wait()
    return {"state": job["state"], "cells": job["done"], "seconds": seconds, "cells_per_s": job["done"] / seconds}


def _warm(request: AnalysisRequest) -> None:
    evaluate_cell(request)


def bench_cli(preset: str, n: int, workers: int, steps: int) -> dict:
    from distributed import Client, LocalCluster

    base = AnalysisRequest(preset=preset, max_steps=steps)
    x, y = axes(preset, n)
    warm = AnalysisRequest(preset="normal", max_steps=steps, gait=GaitParameters(speed_m_s=SPEEDS[0]))
    _warm(warm)
    start = time.perf_counter()
    alone = atlas(base, x, y)
    one = time.perf_counter() - start
    with LocalCluster(n_workers=workers, threads_per_worker=1, processes=True, host="127.0.0.1",
                      dashboard_address=None) as cluster, Client(cluster) as client:
        client.run(_warm, warm)
        with tempfile.TemporaryDirectory() as tmp:
            run = run_atlas(base, x, y, Path(tmp) / "atlas.parquet", client=client)
    pd.testing.assert_frame_equal(run.frame, alone)
    cells = n * n
    return {"cells": cells, "one_process_s": one, "cluster_s": run.seconds, "one_process_cells_per_s": cells / one,
            "cluster_cells_per_s": cells / run.seconds, "ratio": one / run.seconds, "batches": run.batches}


def main() -> int:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--preset", default="poliomyelitis", choices=list(PRESETS))
    parser.add_argument("--n", type=int, default=21, help="values per axis of the API atlas (≤ 21)")
    parser.add_argument("--workers", type=int, default=2)
    parser.add_argument("--steps", type=int, default=40)
    parser.add_argument("--cli-n", type=int, default=6, help="values per axis of the CLI comparison (≤ 12)")
    parser.add_argument("--skip-api", action="store_true")
    parser.add_argument("--skip-cli", action="store_true")
    args = parser.parse_args()
    print("$ python " + " ".join(shlex.quote(a) for a in sys.argv))
    if not args.skip_api:
        r = bench_api(args.preset, min(args.n, 21), args.workers, args.steps)
        print(f"API atlas {args.n} x {args.n} {args.preset} (severity x speed), {args.workers} workers: "
              f"{r['state']}, {r['cells']} cells in {r['seconds']:.1f} s = {r['cells_per_s']:.1f} cells/s")
    if not args.skip_cli:
        r = bench_cli(args.preset, min(args.cli_n, 12), args.workers, args.steps)
        print(f"CLI atlas {args.cli_n} x {args.cli_n} {args.preset}: one process {r['one_process_s']:.1f} s "
              f"({r['one_process_cells_per_s']:.2f} cells/s) | LocalCluster {args.workers} workers "
              f"{r['cluster_s']:.1f} s ({r['cluster_cells_per_s']:.2f} cells/s, {r['batches']} batches) | "
              f"ratio {r['ratio']:.2f}x; frames identical")
    return 0


if __name__ == "__main__":
    sys.exit(main())
