"""Atlas jobs of the server: the cells of one atlas run on the worker pool while the client polls their progress.

A job holds one admission place of the pool for its whole run (:class:`~pathogait.api.services.pool.PoolFull`
when none is free), runs at most ``pool.size`` cells at a time so that other requests interleave, takes each
cell from (and into) the /api/simulate cache, and stops at ``time_limit_s`` (state ``timeout``, with the cells
done so far) or when cancelled (state ``cancelled``). Identical atlases share one job while it is kept; the
last ``keep`` jobs are kept.
"""

from __future__ import annotations

import asyncio
import contextlib
import logging
import time
import uuid
from collections import OrderedDict

from pathogait.analysis.atlas import (AXES, Axis, atlas_input, cell_summary, cells, frame, row,
                                      walkable_boundary)
from pathogait.analysis.request import AnalysisRequest
from pathogait.api.services import dispatch as runs
from pathogait.api.services.cache import ResultCache
from pathogait.api.services.pool import WorkerPool

log = logging.getLogger("pathogait.api")

#: Wall-clock limit of one atlas (s): a 21 × 21 grid of slow cells (0.5 s each) on 2 workers takes about 110 s.
TIME_LIMIT_S = 600.0
#: Jobs kept (finished or not) for polling and sharing.
KEEP_JOBS = 8
RUNNING, DONE, CANCELLED, TIMED_OUT, ERROR = "running", "done", "cancelled", "timeout", "error"


class AtlasJob:
    """One atlas: its canonical input, the rows finished so far (in finishing order), its state."""

    def __init__(self, key: str, base: AnalysisRequest, x: Axis, y: Axis):
        self.id, self.key, self.base, self.x, self.y = uuid.uuid4().hex, key, base, x, y
        self.input = atlas_input(base, x, y)
        self.grid = cells(base, x, y)
        self.rows: list[dict] = []
        self.state, self.message, self.boundary = RUNNING, "", None
        self.started, self.ended = time.monotonic(), None
        self.task: asyncio.Task | None = None

    def finish(self, state: str, message: str) -> None:
        self.state, self.message, self.ended = state, message, time.monotonic()
        self.boundary = walkable_boundary(frame(self.rows, self.x, self.y), self.x, self.y)

    def snapshot(self, since: int = 0) -> dict:
        """JSON-ready progress: the rows from index ``since`` on, and the boundary once the job has ended."""
        def axis(a: Axis) -> dict:
            return {**a.canonical(), "unit": AXES[a.name].unit, "values": a.values}

        return {"id": self.id, "state": self.state, "message": self.message, "input": self.input,
                "x": axis(self.x), "y": axis(self.y), "total": len(self.grid), "done": len(self.rows),
                "elapsed_s": (self.ended or time.monotonic()) - self.started, "since": since,
                "cells": self.rows[since:], "boundary": self.boundary}


class AtlasJobs:
    """The server's atlas jobs (one instance per application)."""

    def __init__(self, time_limit_s: float = TIME_LIMIT_S, keep: int = KEEP_JOBS):
        self.time_limit_s, self.keep = time_limit_s, keep
        self._jobs: OrderedDict[str, AtlasJob] = OrderedDict()

    def get(self, job_id: str) -> AtlasJob | None:
        return self._jobs.get(job_id)

    async def start(self, pool: WorkerPool, cache: ResultCache, base: AnalysisRequest, x: Axis, y: Axis,
                    data_dir) -> AtlasJob:
        """The running or finished job of this atlas, else a new one (PoolFull if no admission place)."""
        key = runs.cache_key("atlas", atlas_input(base, x, y))
        for job in self._jobs.values():
            if job.key == key and job.state in (RUNNING, DONE):
                return job
        await runs.check_reference(base, data_dir)
        job = AtlasJob(key, base, x, y)
        place = contextlib.AsyncExitStack()
        await place.enter_async_context(pool.admission())
        job.task = asyncio.ensure_future(self._run(job, pool, cache, data_dir, place))
        self._jobs[job.id] = job
        while len(self._jobs) > self.keep:
            oldest = next(iter(self._jobs.values()))
            if oldest.state == RUNNING:
                break
            del self._jobs[oldest.id]
        return job

    def cancel(self, job: AtlasJob) -> None:
        if job.state == RUNNING and job.task is not None:
            job.task.cancel()

    async def _run(self, job: AtlasJob, pool: WorkerPool, cache: ResultCache, data_dir,
                   place: contextlib.AsyncExitStack) -> None:
        slots = asyncio.Semaphore(pool.size)

        async def one(cell) -> None:
            async with slots:
                summary = cell_summary(await runs.cached_analysis(pool, cache, cell.request, data_dir))
            job.rows.append(row(cell, job.x, job.y, summary))

        tasks = [asyncio.ensure_future(one(c)) for c in job.grid]
        try:
            done, pending = await asyncio.wait(tasks, timeout=self.time_limit_s,
                                               return_when=asyncio.FIRST_EXCEPTION)
            failed = [t.exception() for t in done if t.exception() is not None]
            if failed:
                raise failed[0]
            if pending:
                job.finish(TIMED_OUT, f"stopped at the {self.time_limit_s:g} s limit with {len(job.rows)} of "
                                      f"{len(job.grid)} cells")
            else:
                job.finish(DONE, f"{len(job.rows)} cells")
        except asyncio.CancelledError:
            job.finish(CANCELLED, f"cancelled with {len(job.rows)} of {len(job.grid)} cells")
        except Exception as exc:  # a bug or a dead worker: logged with the job's id, reported in the job
            log.error("atlas job %s failed: %s", job.id, exc, exc_info=exc)
            job.finish(ERROR, f"internal error (job {job.id}): {exc}")
        finally:
            for task in tasks:
                task.cancel()
            await asyncio.gather(*tasks, return_exceptions=True)
            await place.aclose()
