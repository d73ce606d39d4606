"""The run hub: live monitoring runs and the clients watching them, with back-pressure.

A source (an ingest websocket) publishes frames into a `Run`; every client of the run has a
`Subscriber` with a bounded queue of encoded frames. Publishing never waits for a client: when a
client's queue is full, its oldest queued frame is dropped and counted, so a slow client costs
the service at most `capacity` frames of memory and never slows the source or the other clients.
Each client's sender task takes everything queued as one batch (frames.batch_message).

Runs, subscribers and publishing live on the server's event loop; `open` and `close_soon` may be
called from other threads (a job route opens the run of a simulation job before it starts).
"""

from __future__ import annotations

import asyncio
import json
import re
import secrets
import threading
import time
from collections import deque
from datetime import UTC, datetime
from typing import Any

from backend.monitoring.frames import batch_message, encode_frame, robot_widths

QUEUE_FRAMES = 64  # per client: about 1.3 s of a 50 Hz stream
MAX_BATCH = 50  # frames per outgoing message


MAX_RUNS = 100  # live runs at once: pushing one takes only a signed-in user
RUN_NAME = re.compile(r"^[A-Za-z0-9][A-Za-z0-9_.-]{0,99}$")


class RunConflict(Exception):
    """A run of that name already has a live source."""


class RunRefused(Exception):
    """A source may not push this run: (HTTP-like status, reason)."""

    def __init__(self, status: int, reason: str):
        super().__init__(reason)
        self.status, self.reason = status, reason


class Subscriber:
    """One client's view of a run: a bounded queue and drop counters."""

    def __init__(self, run: Run, capacity: int):
        self.run, self.capacity = run, capacity
        self.queue: deque[str] = deque()
        self.dropped = 0  # since the last batch taken
        self.dropped_total = 0
        self.high_water = 0  # the longest the queue ever was
        self.sent_description = False
        self.finished = False  # the end message was sent
        self.wake = asyncio.Event()

    def offer(self, fragment: str) -> None:
        if len(self.queue) >= self.capacity:
            self.queue.popleft()
            self.dropped += 1
            self.dropped_total += 1
        self.queue.append(fragment)
        self.high_water = max(self.high_water, len(self.queue))
        self.wake.set()

    async def next_message(self, max_batch: int = MAX_BATCH) -> str | None:
        """The next message for this client (description, a batch, the end), None after the end."""
        while True:
            run = self.run
            if not self.sent_description and run.description is not None:
                self.sent_description = True
                return json.dumps({"type": "describe", "run": run.name, "description": run.description})
            if self.queue:
                n = min(len(self.queue), max_batch)
                fragments = [self.queue.popleft() for _ in range(n)]
                dropped, self.dropped = self.dropped, 0
                return batch_message(run.name, fragments, dropped, self.dropped_total)
            if run.ended:
                if self.finished:
                    return None
                self.finished = True
                return json.dumps({"type": "end", "run": run.name, "frames": run.seq})
            self.wake.clear()
            await self.wake.wait()


class Run:
    def __init__(self, name: str, *, source: str, model_id: int | None, key: str | None):
        self.name, self.source, self.model_id, self.key = name, source, model_id, key
        self.description: dict[str, Any] | None = None
        self.widths: list[int] = []
        self.subscribers: set[Subscriber] = set()
        self.seq = 0  # frames published so far
        self.started_at = datetime.now(UTC)
        self.attached = False  # a source is connected
        self.ended = False

    def describe(self, description: dict[str, Any]) -> None:
        self.widths = robot_widths(description)
        self.description = description
        for sub in self.subscribers:
            sub.wake.set()

    def publish(self, frame: dict[str, Any]) -> None:
        """Queue one checked frame (frames.parse_frames) for every client; never blocks."""
        fragment = encode_frame(self.seq, frame, time.time())
        self.seq += 1
        for sub in self.subscribers:
            sub.offer(fragment)

    def subscribe(self, capacity: int = QUEUE_FRAMES) -> Subscriber:
        sub = Subscriber(self, capacity)
        self.subscribers.add(sub)
        return sub

    def unsubscribe(self, sub: Subscriber) -> None:
        self.subscribers.discard(sub)

    def end(self) -> None:
        self.ended = True
        for sub in self.subscribers:
            sub.wake.set()


class RunHub:
    """The live runs of this server, by name."""

    def __init__(self, queue_frames: int = QUEUE_FRAMES):
        self.queue_frames = queue_frames
        self._runs: dict[str, Run] = {}
        self._lock = threading.Lock()
        self.loop: asyncio.AbstractEventLoop | None = None

    def open(self, name: str, *, source: str, model_id: int | None = None, with_key: bool = False) -> Run:
        """A new run waiting for its source; RunConflict if one of that name is live."""
        with self._lock:
            return self._open(name, source, model_id, with_key)

    def _open(self, name: str, source: str, model_id: int | None, with_key: bool) -> Run:
        old = self._runs.get(name)
        if old is not None and not old.ended:
            raise RunConflict(name)
        if not RUN_NAME.match(name):
            raise RunRefused(422, "a run name is 1 to 100 letters, digits, '_', '.' or '-'")
        if len(self._runs) >= MAX_RUNS:
            raise RunRefused(429, f"{MAX_RUNS} runs are live already")
        key = secrets.token_urlsafe(24) if with_key else None
        run = self._runs[name] = Run(name, source=source, model_id=model_id, key=key)
        return run

    def attach(self, name: str, *, key: str | None, signed_in: bool) -> Run:
        """The run a source connecting to /ws/ingest/NAME pushes, marked attached: a job's run
        if the key is its key, else a new run for a signed-in user. RunConflict if NAME has a
        source already, RunRefused otherwise."""
        with self._lock:
            run = self._runs.get(name)
            if run is not None and not run.ended and run.key is not None:
                if not secrets.compare_digest(key or "", run.key):
                    raise RunRefused(403, f"run {name} belongs to a job; its key is wrong")
                if run.attached:
                    raise RunConflict(name)
            else:
                if not signed_in:
                    raise RunRefused(401, "sign in or send an API token to push a run")
                run = self._open(name, "ingest", None, False)
            run.attached = True
            return run

    def get(self, name: str) -> Run | None:
        with self._lock:
            return self._runs.get(name)

    def runs(self) -> list[Run]:
        with self._lock:
            return sorted(self._runs.values(), key=lambda r: r.started_at)

    def close(self, run: Run) -> None:
        """End `run` for its clients and forget it (on the event loop)."""
        run.end()
        with self._lock:
            if self._runs.get(run.name) is run:
                del self._runs[run.name]

    def close_soon(self, name: str) -> None:
        """Thread-safe close of the run `name` if it never got a source (a job that failed early)."""
        run = self.get(name)
        if run is None or run.attached:
            return
        if self.loop is not None and self.loop.is_running():
            self.loop.call_soon_threadsafe(self.close, run)
        else:
            self.close(run)
