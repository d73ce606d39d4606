"""Job progress events for websocket watchers (`/ws/jobs/{id}`).

The service's writer thread publishes a snapshot of a job each time it changes; each watcher has a
small bounded asyncio queue on its own event loop. Snapshots supersede each other, so when a
watcher falls behind the oldest one is dropped: the newest (and the final one) always arrives.
"""

from __future__ import annotations

import asyncio
import threading
from collections import defaultdict
from typing import Any

WATCHER_QUEUE = 64


class JobWatch:
    def __init__(self, events: JobEvents, job_id: int):
        self.events, self.job_id = events, job_id
        self.loop = asyncio.get_running_loop()
        self.queue: asyncio.Queue[dict[str, Any]] = asyncio.Queue(WATCHER_QUEUE)

    def _put(self, event: dict[str, Any]) -> None:
        if self.queue.full():
            self.queue.get_nowait()
        self.queue.put_nowait(event)

    async def next(self) -> dict[str, Any]:
        return await self.queue.get()

    def close(self) -> None:
        self.events._remove(self)


class JobEvents:
    def __init__(self) -> None:
        self._lock = threading.Lock()
        self._watches: dict[int, set[JobWatch]] = defaultdict(set)

    def watch(self, job_id: int) -> JobWatch:
        """Subscribe the calling event loop to `job_id`; close() the watch when done."""
        watch = JobWatch(self, job_id)
        with self._lock:
            self._watches[job_id].add(watch)
        return watch

    def _remove(self, watch: JobWatch) -> None:
        with self._lock:
            watches = self._watches.get(watch.job_id)
            if watches is not None:
                watches.discard(watch)
                if not watches:
                    del self._watches[watch.job_id]

    def publish(self, job_id: int, event: dict[str, Any]) -> None:
        """Thread-safe: hand `event` to every watcher of `job_id` on its own loop."""
        with self._lock:
            watches = list(self._watches.get(job_id, ()))
        for watch in watches:
            try:
                watch.loop.call_soon_threadsafe(watch._put, event)
            except RuntimeError:  # that loop is closed: the watcher is gone
                self._remove(watch)
