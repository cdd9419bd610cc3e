"""`pathogait serve` under uvicorn on a free loopback port, for the tests that speak real HTTP."""

from __future__ import annotations

import contextlib
import os
import signal
import socket
import subprocess
import sys
import threading
import time
from collections import deque

import httpx


def _free_port() -> int:
    with socket.socket() as s:
        s.bind(("127.0.0.1", 0))
        return s.getsockname()[1]


@contextlib.contextmanager
def live_server(frontend_dir, workers: int = 1, **env: str):
    """Yield ``(url, banner)`` of a server with ``PATHOGAIT_*`` settings ``env``; stopped with Ctrl-C after.

    The server's output is read all along (its last lines kept in ``log``): a pipe nobody reads fills up after
    some 64 kB of access log, and the server then blocks in its logger with every request in flight."""
    port = _free_port()
    env = {**os.environ, "PATHOGAIT_FRONTEND_DIR": str(frontend_dir), **env}
    process = subprocess.Popen([sys.executable, "-m", "pathogait.cli", "serve", "--host", "127.0.0.1", "--port",
                                str(port), "--workers", str(workers)], stdout=subprocess.PIPE,
                               stderr=subprocess.STDOUT, text=True, env=env)
    try:
        banner = process.stdout.readline()
        log: deque[str] = deque(maxlen=200)
        threading.Thread(target=lambda: log.extend(process.stdout), daemon=True).start()
        url = f"http://127.0.0.1:{port}"
        for _ in range(300):
            try:
                if httpx.get(url + "/api/health", timeout=1).status_code == 200:
                    break
            except httpx.TransportError:
                time.sleep(0.1)
        yield url, banner
    finally:
        process.send_signal(signal.SIGINT)
        try:
            process.wait(timeout=20)
        except subprocess.TimeoutExpired:
            process.kill()
            process.wait()
