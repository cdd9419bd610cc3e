"""A pool of simulation worker processes with admission control, a wall-clock limit and self-repair.

Each worker is a spawned process serving ``func(*args)`` calls over its own pipe, one at a time, once it has
imported the ``preload`` modules (its start-up does not count against the limit of its first call). Requests are
admitted while fewer than ``size + queue_size`` are in the pool (else :class:`PoolFull`); a call that runs past
``timeout_s`` kills its worker (:class:`CallTimeout`); a worker that dies during a call fails that call
(:class:`WorkerDied`, not retried: a call that kills its worker would kill the next one too). Either way the
worker is replaced. A worker found dead when a call is about to be sent to it (it died while idle) is replaced
first, so the call, which lost nothing, runs on the fresh worker. An exception raised by the call becomes
:class:`WorkerError` carrying the worker's traceback; the worker lives on.
Workers are spawned (not forked), so the program's main module must be importable without side effects
(``if __name__ == "__main__":``), as with any spawned multiprocessing.
"""

from __future__ import annotations

import asyncio
import contextlib
import importlib
import multiprocessing
import signal
import traceback
from concurrent.futures import ThreadPoolExecutor
from typing import Any, Callable

_CONTEXT = multiprocessing.get_context("spawn")  # no fork of a threaded server
#: A worker that has not imported its preload modules by then is treated as dead.
STARTUP_TIMEOUT_S = 120.0


class PoolFull(Exception):
    """Every worker is busy and the queue is full."""


class CallTimeout(Exception):
    """The call ran past the wall-clock limit; its worker was killed and replaced."""


class WorkerDied(Exception):
    """The worker process exited during the call; it was replaced."""


class WorkerError(Exception):
    """The call raised an unexpected exception in the worker (``args[0]`` is its traceback)."""


def _serve(conn, preload: tuple[str, ...]) -> None:
    """Worker main loop: run each ``(func, args)`` received and send back ``(kind, payload)``."""
    signal.signal(signal.SIGINT, signal.SIG_IGN)  # the server handles Ctrl-C and stops the workers
    for name in preload:
        importlib.import_module(name)
    conn.send(("ready", None))
    while (message := conn.recv()) is not None:
        func, args = message
        try:
            reply = ("ok", func(*args))
        except Exception:  # reported to the caller, the worker lives on
            reply = ("error", traceback.format_exc())
        conn.send(reply)


class _Worker:
    def __init__(self, preload: tuple[str, ...]):
        self.conn, child = _CONTEXT.Pipe()
        self.process = _CONTEXT.Process(target=_serve, args=(child, preload), daemon=True)
        self.process.start()
        child.close()
        self.ready = False

    def stop(self, grace_s: float = 0.0) -> None:
        if grace_s and self.process.is_alive():
            with contextlib.suppress(OSError):
                self.conn.send(None)
            self.process.join(grace_s)
        if self.process.is_alive():
            self.process.kill()
        self.process.join()
        self.conn.close()


class WorkerPool:
    """``size`` worker processes; start with :meth:`start`, stop with :meth:`close`.

    preload: modules each worker imports before its first call (so a fresh worker is warm).
    """

    def __init__(self, size: int, queue_size: int, timeout_s: float, preload: tuple[str, ...] = ()):
        self.size, self.queue_size, self.timeout_s, self.preload = size, queue_size, timeout_s, preload
        self.admitted = 0
        self.replaced = 0
        self._idle: asyncio.Queue[_Worker] | None = None
        self._workers: set[_Worker] = set()
        self._readers = ThreadPoolExecutor(max_workers=size, thread_name_prefix="pool-recv")

    async def start(self) -> None:
        self._idle = asyncio.Queue()
        for _ in range(self.size):
            self._idle.put_nowait(self._spawn())

    async def close(self) -> None:
        workers, self._workers = list(self._workers), set()

        def stop_all() -> None:
            for worker in workers:
                worker.stop(grace_s=2.0)

        await asyncio.get_running_loop().run_in_executor(None, stop_all)
        self._readers.shutdown(wait=False, cancel_futures=True)

    @property
    def busy(self) -> int:
        return self.size - (self._idle.qsize() if self._idle else 0)

    @contextlib.asynccontextmanager
    async def admission(self):
        """Hold one of the ``size + queue_size`` places for a request, or raise :class:`PoolFull`."""
        if self.admitted >= self.size + self.queue_size:
            raise PoolFull(f"{self.admitted} requests in progress or queued")
        self.admitted += 1
        try:
            yield
        finally:
            self.admitted -= 1

    async def run(self, func: Callable, *args, timeout_s: float | None = None) -> Any:
        """``func(*args)`` in a worker (``func`` must be importable by name), within ``timeout_s`` (by default
        the pool's)."""
        worker = await self._idle.get()
        try:
            if worker.process.exitcode is not None:  # died while idle: nothing of this call is lost
                worker = await self._replace(worker)
            kind, payload = await self._call(worker, func, args, timeout_s or self.timeout_s)
        except BaseException:
            worker = await self._replace(worker)
            raise
        finally:
            self._idle.put_nowait(worker)
        if kind == "error":
            raise WorkerError(payload)
        return payload

    async def _call(self, worker: _Worker, func: Callable, args: tuple, timeout_s: float) -> tuple[str, Any]:
        loop = asyncio.get_running_loop()
        try:
            if not worker.ready:
                await asyncio.wait_for(loop.run_in_executor(self._readers, worker.conn.recv), STARTUP_TIMEOUT_S)
                worker.ready = True
            worker.conn.send((func, args))
            reply = loop.run_in_executor(self._readers, worker.conn.recv)
            return await asyncio.wait_for(reply, timeout_s)
        except asyncio.TimeoutError:
            if not worker.ready:
                raise WorkerDied(f"the worker did not start within {STARTUP_TIMEOUT_S:g} s") from None
            raise CallTimeout(f"the call ran past the {timeout_s:g} s limit") from None
        except (EOFError, OSError):
            await loop.run_in_executor(None, worker.process.join, 1.0)
            raise WorkerDied(f"the worker process exited (exit code {worker.process.exitcode})") from None

    async def _replace(self, worker: _Worker) -> _Worker:
        """Stop ``worker`` (if it still runs) and return a fresh one in its place."""
        self._workers.discard(worker)
        await asyncio.get_running_loop().run_in_executor(None, worker.stop)
        self.replaced += 1
        return self._spawn()

    def _spawn(self) -> _Worker:
        worker = _Worker(self.preload)
        self._workers.add(worker)
        return worker
