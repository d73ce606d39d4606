"""The executor seam: where job functions run. Two implementations of one small interface:

- `LocalExecutor`: a small pool of worker processes on this machine (the default);
- `DaskExecutor`: a Dask distributed cluster, when the settings name its scheduler (`DD_DASK_SCHEDULER`).

Both run the same function, `backend.jobs.kinds.run_job`, and report progress the same way: the job
calls `progress(fraction, message)`, the executor carries it back to this process and calls the
`on_progress(job_id, fraction, message)` it was built with (from another thread).

Stopping is cooperative: `cancel(job_id)` raises a flag the worker sees, and the job's next
progress() call raises JobCancelled inside the job (or JobFailed once it is over its time limit),
so the job function unwinds through its own `finally` blocks (temporary files, monitoring streams).
Local workers read the flag from shared memory, Dask workers from a distributed Event.
"""

from __future__ import annotations

import logging
import math
import multiprocessing
import threading
import time
from abc import ABC, abstractmethod
from collections.abc import Callable
from concurrent.futures import Future, ProcessPoolExecutor
from concurrent.futures.process import BrokenProcessPool
from ctypes import Array, c_longlong
from multiprocessing.queues import Queue
from typing import Any

from backend.jobs.kinds import run_job
from backend.jobs.limits import over_limit
from backend.jobs.spec import JobCancelled, JobOutcome, JobSpec

logger = logging.getLogger(__name__)

OnProgress = Callable[[int, float, str], None]

# A job reports at most this often; a simulation calls progress() every 50 cycles.
PROGRESS_INTERVAL_S = 0.1
DEFAULT_WORKERS = 2


class Executor(ABC):
    """Runs JobSpecs somewhere and hands back a concurrent.futures.Future of the JobOutcome."""

    name: str

    def __init__(self, on_progress: OnProgress):
        self.on_progress = on_progress

    @abstractmethod
    def submit(self, spec: JobSpec) -> Future[JobOutcome]: ...

    @abstractmethod
    def cancel(self, job_id: int) -> None:
        """Ask job `job_id` to stop: queued, it stops before its first step; running, at its next
        progress report. Thread-safe; the job's future then fails with JobCancelled."""

    @abstractmethod
    def forget(self, job_id: int) -> None:
        """Drop what `cancel(job_id)` left behind, once the job's future is done."""

    @abstractmethod
    def shutdown(self) -> None: ...


class _Reporter:
    """The progress(fraction, message) a job function gets. It stops the job (raises inside it)
    once the job is cancelled or over its time limit, then forwards the first and last report and
    at most one every PROGRESS_INTERVAL_S in between."""

    def __init__(self, spec: JobSpec, send: Callable[[float, str], None], cancelled: Callable[[], bool]):
        self.spec, self.send, self.cancelled, self.last = spec, send, cancelled, 0.0
        self.deadline = time.monotonic() + spec.time_limit if spec.time_limit else None

    def __call__(self, fraction: float, message: str) -> None:
        if self.cancelled():
            raise JobCancelled()
        now = time.monotonic()
        if self.deadline is not None and now > self.deadline:
            raise over_limit(self.spec)
        if fraction <= 0.0 or fraction >= 1.0 or now - self.last >= PROGRESS_INTERVAL_S:
            self.last = now
            self.send(max(0.0, min(1.0, float(fraction))), str(message))


# --- local worker processes ---------------------------------------------------------------------

# Cancelled job ids in shared memory, job `j` in slot j % CANCEL_SLOTS: one aligned read per
# progress call. A cancel is lost only if job j + k * CANCEL_SLOTS is cancelled before job j
# reaches its next report; the job row says cancelled either way (the service decides that).
CANCEL_SLOTS = 4096

# Set in each pool process by _init_worker: where progress goes, and the cancel flags by slot.
_worker_queue: Queue[Any] | None = None
_worker_cancelled: Array[c_longlong] | None = None


def _init_worker(queue: Queue[Any], cancelled: Array[c_longlong]) -> None:
    global _worker_queue, _worker_cancelled
    _worker_queue, _worker_cancelled = queue, cancelled


def _run_local(spec: JobSpec) -> JobOutcome:
    """Entry point in a worker process: progress goes back over the pool's queue."""
    queue, cancelled, slot = _worker_queue, _worker_cancelled, spec.job_id % CANCEL_SLOTS
    assert queue is not None and cancelled is not None  # the pool's initializer ran

    def send(fraction: float, message: str) -> None:
        queue.put((spec.job_id, fraction, message))

    return run_job(spec, _Reporter(spec, send, lambda: cancelled[slot] == spec.job_id))


class LocalExecutor(Executor):
    """A pool of `workers` processes. forkserver, not fork: the server has threads (a forked
    child could inherit a held lock) and spawn would re-import everything for each worker."""

    name = "local"

    def __init__(self, on_progress: OnProgress, workers: int | None = None):
        super().__init__(on_progress)
        self.workers = workers or DEFAULT_WORKERS
        self._context = multiprocessing.get_context("forkserver")
        self._context.set_forkserver_preload(["backend.jobs.kinds"])
        self._queue = self._context.Queue()
        # lock=False: single aligned int64 writes and reads, and no semaphore to leak at exit
        self._cancelled = self._context.Array("q", CANCEL_SLOTS, lock=False)
        self._futures: dict[int, Future[JobOutcome]] = {}
        self._lock = threading.Lock()
        self._pool = self._new_pool()
        self._drain = threading.Thread(target=self._forward_progress, name="dd-job-progress", daemon=True)
        self._drain.start()

    def _new_pool(self) -> ProcessPoolExecutor:
        return ProcessPoolExecutor(
            self.workers,
            mp_context=self._context,
            initializer=_init_worker,
            initargs=(self._queue, self._cancelled),
        )

    def _forward_progress(self) -> None:
        while True:
            item = self._queue.get()
            if item is None:
                return
            try:
                self.on_progress(*item)
            except Exception:
                logger.exception("progress handler failed")

    def submit(self, spec: JobSpec) -> Future[JobOutcome]:
        with self._lock:
            try:
                future = self._pool.submit(_run_local, spec)
            except BrokenProcessPool:
                # A worker died (killed, out of memory); its job failed with it. Start afresh.
                logger.warning("the job worker pool was broken; starting a new one")
                self._pool.shutdown(wait=False, cancel_futures=True)
                self._pool = self._new_pool()
                future = self._pool.submit(_run_local, spec)
            self._futures[spec.job_id] = future
        future.add_done_callback(lambda _done: self._futures.pop(spec.job_id, None))
        return future

    def cancel(self, job_id: int) -> None:
        self._cancelled[job_id % CANCEL_SLOTS] = job_id
        future = self._futures.get(job_id)
        if future is not None:
            # Still in the pool's own queue: it never reaches a worker. Already handed to one (the
            # pool passes a job on before a worker is free), it stops at its first report.
            future.cancel()

    def forget(self, job_id: int) -> None:
        slot = job_id % CANCEL_SLOTS
        if self._cancelled[slot] == job_id:
            self._cancelled[slot] = 0

    def shutdown(self) -> None:
        """Cancel queued jobs and stop running ones: a server that stops does not wait for them."""
        with self._lock:
            pool = self._pool
            terminate = getattr(pool, "terminate_workers", None)  # Python 3.14
            if terminate is not None:
                terminate()
            else:
                # Before 3.14 the pool cannot kill its workers; its process table is the only handle.
                workers = list((getattr(pool, "_processes", None) or {}).values())
                pool.shutdown(wait=False, cancel_futures=True)
                for process in workers:
                    process.terminate()
            pool.shutdown(wait=True, cancel_futures=True)
            del self._pool  # see below: the pool's call queue holds semaphores too
        self._queue.put(None)
        self._drain.join(timeout=5)
        self._queue.close()
        self._queue.join_thread()
        # Drop the queues now: their semaphores are released when they are collected, and uvicorn
        # ends the process by re-raising SIGTERM, with no collection at exit; the resource tracker
        # would then warn about "leaked semaphore objects".
        del self._queue


# --- Dask distributed ---------------------------------------------------------------------------

DASK_TOPIC = "dd-job-progress"


def cancel_event_name(job_id: int) -> str:
    return f"dd-job-cancel-{job_id}"


class _DaskCancelled:
    """Whether the job's distributed Event is set; asked of the scheduler at most every
    PROGRESS_INTERVAL_S, since each question is a round trip."""

    def __init__(self, job_id: int):
        from distributed import Event

        self.event, self.last, self.answer = Event(cancel_event_name(job_id)), -math.inf, False

    def __call__(self) -> bool:
        now = time.monotonic()
        if not self.answer and now - self.last >= PROGRESS_INTERVAL_S:
            self.last = now
            self.answer = bool(self.event.is_set())
        return self.answer


def _run_dask(spec: JobSpec) -> JobOutcome:
    """Entry point on a Dask worker: progress goes back as worker events on DASK_TOPIC."""
    from distributed import get_worker

    worker = get_worker()

    def send(fraction: float, message: str) -> None:
        worker.log_event(DASK_TOPIC, {"job": spec.job_id, "progress": fraction, "message": message})

    return run_job(spec, _Reporter(spec, send, _DaskCancelled(spec.job_id)))


class DaskExecutor(Executor):
    """Jobs go to the scheduler at `address`; results come back through distributed futures."""

    name = "dask"

    def __init__(self, on_progress: OnProgress, address: str):
        super().__init__(on_progress)
        from distributed import Client

        self.address = address
        self.client = Client(address, set_as_default=False, timeout="10s")
        self.client.subscribe_topic(DASK_TOPIC, self._event)

    def _event(self, event) -> None:
        _timestamp, message = event
        try:
            self.on_progress(int(message["job"]), float(message["progress"]), str(message["message"]))
        except Exception:
            logger.exception("progress handler failed")

    def submit(self, spec: JobSpec) -> Future[JobOutcome]:
        done: Future[JobOutcome] = Future()
        done.set_running_or_notify_cancel()
        # pure=False: two jobs with equal specs are still two runs.
        remote = self.client.submit(_run_dask, spec, pure=False, key=f"dd-job-{spec.job_id}-{time.time_ns()}")

        def copy(finished) -> None:
            try:
                done.set_result(finished.result())
            except BaseException as exc:
                done.set_exception(exc)

        remote.add_done_callback(copy)
        return done

    def cancel(self, job_id: int) -> None:
        # Not client.cancel(): a running Dask task cannot be interrupted, and a queued one that
        # starts stops at its first report anyway.
        from distributed import Event

        Event(cancel_event_name(job_id), client=self.client).set()

    def forget(self, job_id: int) -> None:
        from distributed import Event

        Event(cancel_event_name(job_id), client=self.client).clear()  # clearing deletes it

    def shutdown(self) -> None:
        self.client.unsubscribe_topic(DASK_TOPIC)
        self.client.close()


def make_executor(
    on_progress: OnProgress, *, workers: int | None = None, dask_scheduler: str | None = None
) -> Executor:
    """A DaskExecutor on `dask_scheduler` (e.g. tcp://10.0.0.5:8786) when there is one, else
    `workers` local processes; the service passes Settings.job_workers and .dask_scheduler."""
    if dask_scheduler:
        return DaskExecutor(on_progress, dask_scheduler)
    return LocalExecutor(on_progress, workers)
