"""A bounded LRU cache of finished results that also shares computations in flight.

Keys are canonical request strings; values are whatever ``compute`` returned (encoded response bodies).
Only values that ``keep`` accepts are stored; an exception from ``compute`` reaches every caller waiting on
it and is not kept.
"""

from __future__ import annotations

import asyncio
from collections import OrderedDict
from typing import Any, Awaitable, Callable


class ResultCache:
    """At most ``size`` results, least recently used evicted first (``size`` 0 stores nothing)."""

    def __init__(self, size: int):
        self.size = size
        self._items: OrderedDict[str, Any] = OrderedDict()
        self._inflight: dict[str, asyncio.Task] = {}
        self.hits = self.misses = 0

    def __len__(self) -> int:
        return len(self._items)

    def get(self, key: str) -> Any | None:
        if key not in self._items:
            return None
        self._items.move_to_end(key)
        return self._items[key]

    def put(self, key: str, value: Any) -> None:
        if self.size == 0:
            return
        self._items[key] = value
        self._items.move_to_end(key)
        while len(self._items) > self.size:
            self._items.popitem(last=False)

    async def get_or_compute(self, key: str, compute: Callable[[], Awaitable[Any]],
                             keep: Callable[[Any], bool] = lambda value: True) -> tuple[Any, bool]:
        """``(value, hit)``: the cached value, else that of an identical call in flight, else ``compute()``.

        The computation runs as its own task, so one caller giving up does not cancel it for the others.
        """
        value = self.get(key)
        if value is not None:
            self.hits += 1
            return value, True
        self.misses += 1
        task = self._inflight.get(key)
        if task is None:
            task = self._inflight[key] = asyncio.ensure_future(compute())
            task.add_done_callback(lambda done: self._finish(key, done, keep))
        return await asyncio.shield(task), False

    def _finish(self, key: str, task: asyncio.Task, keep: Callable[[Any], bool]) -> None:
        del self._inflight[key]
        if not task.cancelled() and task.exception() is None and keep(task.result()):
            self.put(key, task.result())
