"""`JobService`: job rows in, work out to the executor, progress and outcomes back into the database.

All writes of a running job go through one writer thread (progress from the executor's threads,
outcomes from future callbacks), so that SQLite sees one writer for jobs and events keep their
order. A job belongs to the server, not to the client that created it: a client may disconnect
and come back to `GET /api/jobs/{id}`. The app keeps one service (`app.state.jobs`).

One server process runs the jobs of a database: at startup, queued and running jobs are what a
previous process left behind, and `recover()` fails them with RESTARTED.

`cancel()` goes through the writer thread too: a queued job is cancelled at once, a running one
is asked to stop (executor.cancel) and becomes "cancelled" when its worker has stopped it.
"""

from __future__ import annotations

import logging
import math
import queue
import threading
from collections.abc import Callable
from concurrent.futures import CancelledError, Future
from concurrent.futures.process import BrokenProcessPool
from dataclasses import dataclass
from typing import Any

from sqlalchemy import select, update
from sqlalchemy.orm import Session

from backend.artifacts import store_blob
from backend.core.config import JobLimits
from backend.core.db import Database
from backend.jobs.events import JobEvents
from backend.jobs.executor import Executor, OnProgress, make_executor
from backend.jobs.limits import time_limit
from backend.jobs.spec import (
    RESTARTED,
    UNFINISHED,
    JobCancelled,
    JobFailed,
    JobOutcome,
    JobSpec,
    JobState,
)
from backend.messages import JobEvent
from backend.models import Job, Revision, User, utcnow

logger = logging.getLogger(__name__)

STOPPED = "server stopped while the job ran"
# How long a cancel request waits for the writer thread before the API gives up (503).
CANCEL_WAIT_S = 30.0


def cancelled_by(name: str) -> str:
    return f"cancelled by {name}"


@dataclass(frozen=True)
class CancelAnswer:
    """What `JobService.cancel` did: "cancelled" (it was queued), "stopping" (it runs and stops at
    its next report) or "ended" (nothing to cancel); `state` is the job's state after it."""

    outcome: str
    state: str


def json_safe(value: Any) -> Any:
    """`value` with every non-finite float as None: JSON (and PostgreSQL's json) has no NaN."""
    if isinstance(value, float):
        return value if math.isfinite(value) else None
    if isinstance(value, dict):
        return {str(k): json_safe(v) for k, v in value.items()}
    if isinstance(value, list | tuple):
        return [json_safe(v) for v in value]
    return value


def snapshot(job: Job) -> dict[str, Any]:
    """What a job watcher is told each time the job changes (backend.messages.JobEvent)."""
    event = JobEvent(
        id=job.id, state=JobState(job.state), progress=job.progress, message=job.message, error=job.error
    )
    return event.model_dump(mode="json")


class JobService:
    def __init__(
        self,
        db: Database,
        executor_factory: Callable[[OnProgress], Executor] = make_executor,
        on_finished: Callable[[int], None] | None = None,
        limits: JobLimits | None = None,
    ):
        self.db = db
        self.on_finished = on_finished  # called (from the writer thread) with each finished job's id
        self.limits = limits or JobLimits()
        self.events = JobEvents()
        self._writes: queue.Queue = queue.Queue()
        self._submitted: set[int] = set()
        self._cancels: dict[int, str] = {}  # running jobs asked to stop: who asked
        self._stopping = False
        self._writer = threading.Thread(target=self._write_loop, name="dd-job-writer", daemon=True)
        self._writer.start()
        self.executor = executor_factory(self._on_progress)

    # --- lifecycle --------------------------------------------------------------------------------

    def recover(self) -> int:
        """Fail the jobs a previous server process left queued or running; how many there were."""
        with self.db.begin() as session:
            ids = list(session.scalars(select(Job.id).where(Job.state.in_(UNFINISHED))))
            if ids:
                session.execute(
                    update(Job)
                    .where(Job.id.in_(ids))
                    .values(state=JobState.FAILED, error=RESTARTED, message=RESTARTED, finished_at=utcnow())
                )
        if ids:
            logger.warning("failed %d jobs left unfinished by a previous server: %s", len(ids), ids)
        return len(ids)

    def close(self) -> None:
        """Stop the executor (running jobs are abandoned), then fail what did not finish."""
        self._stopping = True  # from here, a job that dies with its worker was stopped by us
        self.executor.shutdown()
        self._writes.put(None)
        self._writer.join(timeout=10)
        with self.db.begin() as session:
            session.execute(
                update(Job)
                .where(Job.id.in_(self._submitted), Job.state.in_(UNFINISHED))
                .values(state=JobState.FAILED, error=STOPPED, message=STOPPED, finished_at=utcnow())
            )

    # --- creating ---------------------------------------------------------------------------------

    def create(
        self,
        session: Session,
        *,
        model_id: int,
        revision: Revision,
        kind: str,
        params: dict[str, Any],
        user: User | None,
        other: Revision | None = None,
        monitor: Callable[[int], dict[str, str]] | None = None,
    ) -> Job:
        """Insert the job row (committed), then hand the job to the executor.

        `monitor(job_id)` gives where a simulation streams its run (see JobSpec.monitor)."""
        job = Job(
            model_id=model_id,
            revision_id=revision.id,
            kind=kind,
            params=params,
            state=JobState.QUEUED,
            progress=0.0,
            message="queued",
            created_by=user.id if user else None,
        )
        session.add(job)
        session.commit()
        limit, limit_source = time_limit(kind, params, self.limits)
        spec = JobSpec(
            job_id=job.id,
            kind=kind,
            params=params,
            document=revision.document,
            revision_hash=revision.content_hash,
            other_document=other.document if other else None,
            other_revision_hash=other.content_hash if other else None,
            monitor=monitor(job.id) if monitor else None,
            time_limit=limit,
            time_limit_source=limit_source,
        )
        self._submitted.add(job.id)
        try:
            future = self.executor.submit(spec)
        except Exception as exc:  # the executor is down (say, the Dask scheduler went away)
            logger.exception("could not submit job %s", job.id)
            future = Future()
            future.set_exception(JobFailed(f"could not start the job: {exc}"))
        job_id = job.id
        future.add_done_callback(lambda done: self._writes.put(("done", job_id, done)))
        return job

    # --- cancelling -------------------------------------------------------------------------------

    def cancel(self, job_id: int, by: str) -> CancelAnswer:
        """Cancel job `job_id` on behalf of user `by` (see CancelAnswer); TimeoutError if the writer
        thread does not get to it within CANCEL_WAIT_S."""
        answer: Future[CancelAnswer] = Future()
        self._writes.put(("cancel", job_id, by, answer))
        return answer.result(timeout=CANCEL_WAIT_S)

    def _write_cancel(self, job_id: int, by: str, answer: Future) -> None:
        try:
            answer.set_result(self._cancel(job_id, by))
        except BaseException as exc:
            answer.set_exception(exc)
            raise

    def _cancel(self, job_id: int, by: str) -> CancelAnswer:
        with self.db.begin() as session:
            job = session.get(Job, job_id)
            if job is None or job.state not in UNFINISHED:
                return CancelAnswer("ended", job.state if job is not None else "gone")
            if job_id in self._cancels:
                return CancelAnswer("stopping", job.state)
            # Also for a queued job, whose row is final now: executor.forget once its future is done.
            self._cancels[job_id] = by
            finished = job.state == JobState.QUEUED
            if finished:  # whatever its worker still does with it is ignored
                reason = cancelled_by(by)
                job.state, job.error, job.message, job.finished_at = (
                    JobState.CANCELLED,
                    reason,
                    reason,
                    utcnow(),
                )
            else:
                job.message = f"cancelling (requested by {by})"
            event, state = snapshot(job), job.state
        try:
            self.executor.cancel(job_id)  # after the commit: Dask asks its scheduler
        except Exception:  # the row says what the user asked for all the same
            logger.exception("could not signal the cancel of job %s to its executor", job_id)
        self.events.publish(job_id, event)
        if finished:
            self._submitted.discard(job_id)
            if self.on_finished is not None:
                self.on_finished(job_id)
            return CancelAnswer("cancelled", state)
        return CancelAnswer("stopping", state)

    # --- the writer thread ------------------------------------------------------------------------

    def _on_progress(self, job_id: int, fraction: float, message: str) -> None:
        self._writes.put(("progress", job_id, fraction, message))

    def _write_loop(self) -> None:
        while True:
            item = self._writes.get()
            if item is None:
                return
            try:
                if item[0] == "progress":
                    self._write_progress(*item[1:])
                elif item[0] == "cancel":
                    self._write_cancel(*item[1:])
                else:
                    self._write_outcome(*item[1:])
            except Exception:
                logger.exception("could not record %s of job %s", item[0], item[1])

    def _write_progress(self, job_id: int, fraction: float, message: str) -> None:
        with self.db.begin() as session:
            job = session.get(Job, job_id)
            if job is None or job.state not in UNFINISHED:
                return
            if job.state == JobState.QUEUED:
                job.state, job.started_at = JobState.RUNNING, utcnow()
            job.progress = fraction
            if job_id not in self._cancels:  # else the message keeps saying that it is cancelling
                job.message = message[:2000]
            event = snapshot(job)
        self.events.publish(job_id, event)

    def _write_outcome(self, job_id: int, future: Future) -> None:
        outcome: JobOutcome | None = None
        error: str | None = None
        partial: dict[str, Any] | None = None
        cancelled_by_user = self._cancels.pop(job_id, None)
        if cancelled_by_user is not None:
            try:
                self.executor.forget(job_id)
            except Exception:
                logger.exception("could not forget the cancel of job %s", job_id)
        state = JobState.FAILED
        try:
            outcome = future.result()
        except JobCancelled:
            # Stopped by its worker at our request: nothing it made is kept, not even a partial result.
            state, error = JobState.CANCELLED, cancelled_by(cancelled_by_user or "the server")
        except JobFailed as exc:
            error, partial = exc.reason, exc.result
        except CancelledError:
            error = STOPPED
        except BrokenProcessPool:
            error = STOPPED if self._stopping else "the worker process running the job died"
        except Exception as exc:
            if self._stopping:
                error = STOPPED
            else:
                logger.exception("job %s raised", job_id)
                error = f"the job raised {type(exc).__name__}: {exc}"
        with self.db.begin() as session:
            job = session.get(Job, job_id)
            if job is None or job.state not in UNFINISHED:
                return
            if job.started_at is None:
                job.started_at = utcnow()
            if outcome is not None:
                for file in outcome.files:
                    store_blob(session, file.data, name=file.name, media_type=file.media_type, job_id=job_id)
                job.state, job.progress, job.result = JobState.SUCCEEDED, 1.0, json_safe(outcome.result)
                job.message = f"{job.kind} succeeded, {len(outcome.files)} files"
            else:
                job.state, job.error, job.message = state, error, error
                job.result = json_safe(partial) if partial is not None else None
            job.finished_at = utcnow()
            event = snapshot(job)
        self._submitted.discard(job_id)
        self.events.publish(job_id, event)
        if self.on_finished is not None:
            self.on_finished(job_id)
