"""The worker pool on its own: results, errors, crashes, timeouts, admission (stdlib functions as work)."""

from __future__ import annotations

import asyncio
import math
import os
import signal
import time

import pytest

from pathogait.api.services.pool import CallTimeout, PoolFull, WorkerDied, WorkerError, WorkerPool
from pathogait.control.constraints import GaitParameters


async def _with_pool(body, size=1, queue_size=0, timeout_s=30.0):
    pool = WorkerPool(size, queue_size, timeout_s)
    await pool.start()
    try:
        return await body(pool)
    finally:
        await pool.close()


def test_runs_calls_in_other_processes_and_reports_their_exceptions_as_worker_errors():
    async def body(pool):
        assert await pool.run(math.hypot, 3.0, 4.0) == 5.0
        assert await pool.run(os.getpid) != os.getpid()
        with pytest.raises(WorkerError, match="PathogaitError: step_length_m"):  # a core error in a worker: a bug
            await pool.run(GaitParameters, 5.0)
        with pytest.raises(WorkerError, match="ZeroDivisionError"):
            await pool.run(divmod, 1, 0)
        return pool.replaced

    assert asyncio.run(_with_pool(body)) == 0  # errors leave the worker alive


def test_a_dying_worker_fails_its_call_and_is_replaced():
    async def body(pool):
        first = await pool.run(os.getpid)
        with pytest.raises(WorkerDied, match="exit code 3"):
            await pool.run(os._exit, 3)
        second = await pool.run(os.getpid)
        assert second != first and pool.replaced == 1

    asyncio.run(_with_pool(body))


def _kill_and_wait(pid: int) -> None:
    """Kill a worker and wait until it is a zombie (dead, not yet reaped by the pool)."""
    os.kill(pid, signal.SIGKILL)
    deadline = time.monotonic() + 10
    while time.monotonic() < deadline:
        with open(f"/proc/{pid}/stat") as stat:
            if stat.read().rsplit(") ", 1)[1].startswith("Z"):
                return
        time.sleep(0.01)
    raise AssertionError(f"worker {pid} did not die")


def test_workers_that_died_while_idle_are_replaced_before_a_call_reaches_them():
    async def body(pool):
        pids = {await pool.run(os.getpid) for _ in range(4)}  # both workers served
        assert len(pids) == 2
        for pid in pids:
            _kill_and_wait(pid)
        fresh = [await pool.run(os.getpid) for _ in range(2)]  # nothing of these calls was lost: no 503
        assert not set(fresh) & pids and pool.replaced == 2

    asyncio.run(_with_pool(body, size=2))


def test_a_call_that_kills_its_worker_is_answered_once_not_retried():
    async def body(pool):
        await pool.run(os.getpid)
        with pytest.raises(WorkerDied):
            await pool.run(os._exit, 9)
        assert pool.replaced == 1  # one worker lost, not both
        assert await pool.run(abs, -3) == 3

    asyncio.run(_with_pool(body, size=2))


def test_a_call_past_the_limit_is_stopped_and_its_worker_replaced():
    async def body(pool):
        await pool.run(os.getpid)  # started
        began = time.monotonic()
        with pytest.raises(CallTimeout, match="0.5 s limit"):
            await pool.run(time.sleep, 30)
        assert time.monotonic() - began < 5
        assert await pool.run(abs, -2) == 2 and pool.replaced == 1

    asyncio.run(_with_pool(body, timeout_s=0.5))


def test_admission_is_bounded_by_workers_plus_queue():
    async def body(pool):
        async def slow():
            async with pool.admission():
                return await pool.run(time.sleep, 0.5)

        tasks = [asyncio.create_task(slow()) for _ in range(3)]  # 2 workers + 1 queued
        await asyncio.sleep(0)
        assert pool.admitted == 3
        with pytest.raises(PoolFull):
            async with pool.admission():
                pass
        await asyncio.gather(*tasks)
        assert pool.admitted == 0
        async with pool.admission():
            assert pool.admitted == 1

    asyncio.run(_with_pool(body, size=2, queue_size=1))
