"""An atlas of any size on ``dask.distributed``: cells batched per task, each batch streamed to disk as it ends.

Batches are written to ``<out>.parts/batch-NNNNN.parquet`` (next to ``spec.json``, the atlas' canonical input)
as soon as they finish. A lost worker's batches are re-run by the scheduler; a run that stops altogether (client
or machine lost) leaves the parts and resumes without redoing them. When every batch is there they are joined
into ``out`` (.parquet or .csv) and the parts folder is removed. Each cell is
:func:`~pathogait.analysis.atlas.evaluate_cell`, exactly as in one process, so both give identical frames.
"""

from __future__ import annotations

import json
import shutil
import time
from dataclasses import dataclass
from pathlib import Path

import pandas as pd

from pathogait.analysis.atlas import Axis, Cell, atlas_input, cells, evaluate_cell, export, frame, row
from pathogait.analysis.request import AnalysisRequest
from pathogait.errors import PathogaitError

#: Cells per task when not given: large enough that scheduling (about 1 ms a task) stays a small share of a
#: batch (cells take 20–500 ms), small enough to spread a 21 × 21 grid over many workers.
DEFAULT_BATCH = 8


@dataclass(frozen=True)
class AtlasRun:
    """What a distributed run did: the frame, its batches, the cells computed now (the rest were on disk) and
    the wall-clock time (s; starting a LocalCluster included)."""

    frame: pd.DataFrame
    batches: int
    computed: int
    seconds: float


def run_batch(batch: list[Cell], x: Axis, y: Axis, data_dir=None) -> list[dict]:
    """The frame rows of a batch of cells (runs on a worker)."""
    return [row(c, x, y, evaluate_cell(c.request, data_dir)) for c in batch]


def _parts_dir(out: Path) -> Path:
    return out.with_name(out.name + ".parts")


def _claim(parts: Path, spec: dict) -> None:
    """Create the parts folder for ``spec``, or check that the one there belongs to the same atlas."""
    parts.mkdir(parents=True, exist_ok=True)
    path = parts / "spec.json"
    if path.exists():
        if json.loads(path.read_text()) != spec:
            raise PathogaitError("out", f"{parts} holds the parts of another atlas; remove it or choose another --out")
    else:
        path.write_text(json.dumps(spec, sort_keys=True))


def _write_part(path: Path, rows: list[dict], x: Axis, y: Axis) -> None:
    tmp = path.with_suffix(".tmp")
    frame(rows, x, y).to_parquet(tmp, index=False)
    tmp.replace(path)  # atomic: a part on disk is always whole


def run_atlas(base: AnalysisRequest, x: Axis, y: Axis, out: str | Path, *, client=None, scheduler: str | None = None,
              workers: int = 2, batch: int | None = None, data_dir=None, progress=None) -> AtlasRun:
    """Compute the atlas on a Dask cluster, streaming batches to disk, and write it to ``out``.

    client: an existing ``distributed.Client``; else ``scheduler`` (``tcp://host:port``) to connect to, else a
    LocalCluster of ``workers`` single-threaded processes on loopback, closed at the end. batch: cells per
    task (default :data:`DEFAULT_BATCH`). ``progress(done, total)``
    is called as batches finish (cells).
    """
    try:
        from distributed import Client, LocalCluster, as_completed
    except ImportError:
        raise PathogaitError("dask", "the atlas on a cluster needs dask.distributed: pip install 'pathogait[atlas]'")

    out = Path(out)
    if out.suffix not in (".parquet", ".csv"):
        raise PathogaitError("out", f"write .parquet or .csv, got {out.name!r}")
    batch = DEFAULT_BATCH if batch is None else batch
    if batch < 1:
        raise PathogaitError("batch", f"must be at least 1, got {batch!r}")
    grid = cells(base, x, y)
    batches = [grid[i:i + batch] for i in range(0, len(grid), batch)]
    parts = _parts_dir(out)
    _claim(parts, {**atlas_input(base, x, y), "batch": batch})
    todo = [k for k in range(len(batches)) if not (parts / f"batch-{k:05d}.parquet").exists()]
    start = time.perf_counter()
    if todo:
        made, cluster = client is None, None
        if made:
            if scheduler is None:
                cluster = LocalCluster(n_workers=workers, threads_per_worker=1, processes=True, host="127.0.0.1",
                                       dashboard_address=None)
            client = Client(cluster or scheduler)
        try:
            futures = {client.submit(run_batch, batches[k], x, y, data_dir, pure=False): k for k in todo}
            done = sum(len(b) for k, b in enumerate(batches) if k not in futures.values())
            for future in as_completed(futures):
                k = futures[future]
                _write_part(parts / f"batch-{k:05d}.parquet", future.result(), x, y)
                done += len(batches[k])
                if progress:
                    progress(done, len(grid))
        finally:
            if made:
                client.close()
            if cluster is not None:
                cluster.close()
    df = pd.concat([pd.read_parquet(parts / f"batch-{k:05d}.parquet") for k in range(len(batches))],
                   ignore_index=True)
    df = frame(df.to_dict("records"), x, y)
    export(df, out)
    shutil.rmtree(parts)
    return AtlasRun(df, len(batches), sum(len(batches[k]) for k in todo), time.perf_counter() - start)
