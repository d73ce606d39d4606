"""What a job is given and what it gives back. Everything here pickles, so that the same job
function runs in a local worker process and on a Dask worker that has no database access."""

from __future__ import annotations

from collections.abc import Callable
from dataclasses import dataclass, field
from enum import StrEnum
from typing import Any

# progress(fraction 0..1, message): how a job function reports where it is.
Progress = Callable[[float, str], None]


class JobKind(StrEnum):
    """What a job does; the one list of kinds (the OpenAPI schema carries it to the browser)."""

    CHECK = "check"
    GENERATE = "generate"
    BUILD = "build"
    SIMULATE = "simulate"
    BENCHMARK = "benchmark"


class JobState(StrEnum):
    """Where a job is: queued, then running, then one of the three ends."""

    QUEUED = "queued"
    RUNNING = "running"
    SUCCEEDED = "succeeded"
    FAILED = "failed"
    CANCELLED = "cancelled"


KINDS = tuple(JobKind)
UNFINISHED = (JobState.QUEUED, JobState.RUNNING)
TERMINAL = (JobState.SUCCEEDED, JobState.FAILED, JobState.CANCELLED)

# The reasons a job fails without having run; the service and the tests rely on the wording.
NOT_AVAILABLE = "not available in this build"
RESTARTED = "server restarted while the job ran"


@dataclass(frozen=True)
class JobSpec:
    """One job as a worker sees it: the model document(s) travel with it, not a database id."""

    job_id: int
    kind: str
    params: dict[str, Any]
    document: dict[str, Any]
    revision_hash: str
    # benchmark: the revision it is compared with
    other_document: dict[str, Any] | None = None
    other_revision_hash: str | None = None
    # simulate: where to push the monitoring stream ({"url": ws://.../ws/ingest/NAME, "key": ...})
    monitor: dict[str, str] | None = None
    # wall-clock seconds from the start in the worker, and what they are made of (backend/jobs/limits.py)
    time_limit: float | None = None
    time_limit_source: str = ""


@dataclass(frozen=True)
class JobFile:
    """A file a job produced; the service stores it as a content-addressed artifact."""

    name: str
    data: bytes
    media_type: str = "application/octet-stream"


@dataclass
class JobOutcome:
    result: dict[str, Any]
    files: list[JobFile] = field(default_factory=list)


class JobFailed(Exception):
    """A job that cannot complete, with the reason the user sees (and an optional partial result)."""

    def __init__(self, reason: str, result: dict[str, Any] | None = None):
        super().__init__(reason)
        self.reason = reason
        self.result = result

    def __reduce__(self):
        # Keep the reason and the result across the process boundary.
        return (JobFailed, (self.reason, self.result))


class JobCancelled(JobFailed):
    """Raised inside the job by its progress() call once the job was cancelled; the service
    records who cancelled it."""

    def __init__(self, reason: str = "cancelled"):
        super().__init__(reason)

    def __reduce__(self):
        return (JobCancelled, (self.reason,))
