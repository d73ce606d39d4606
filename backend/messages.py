"""The websocket messages, as pydantic models: one source for the service and the browser.

The service builds what it sends from these models (or, for the hot frame batches, checks in its
tests that what it builds fits them), and `backend/openapi.py` adds them to the OpenAPI components,
from which the browser's types are generated (frontend/src/client/schema.gen.ts). The unions
(`LiveAnswer`, `RunMessage`, `IngestMessage`) are discriminated by `type`; the formats and their
limits are described in backend/monitoring/frames.py and docs/jobs-and-monitoring.md.
"""

from __future__ import annotations

from typing import Annotated, Any, Literal

from pydantic import BaseModel, ConfigDict, Field, RootModel

from backend.jobs.spec import JobState
from backend.schemas import Diagnostic, ScheduleEntry

# --- /ws/models/{id}/live: live validation -------------------------------------------------------


class DraftMessage(BaseModel):
    """Editor to service: the whole draft, checked as it is."""

    document: dict[str, Any]
    seq: int | None = Field(default=None, description="echoed in the answer")


class CodeEditMessage(BaseModel):
    """Editor to service: one processor's code, against the last draft sent."""

    processor: str
    code: str
    seq: int | None = Field(default=None, description="echoed in the answer")


class LiveCheck(BaseModel):
    """The checker's verdict on the draft: what `dd-designer check --json` prints, and its time."""

    type: Literal["check"] = "check"
    seq: int
    ok: bool
    diagnostics: list[Diagnostic]
    schedule: list[ScheduleEntry]
    elapsed_ms: float


class LiveError(BaseModel):
    """A message the service could not use (not JSON, no draft yet, an unknown processor)."""

    type: Literal["error"] = "error"
    seq: int | None
    error: str
    loc: list[str | int] = Field(
        description="where in the message the problem is, e.g. ['document', 'states']"
    )


class LiveAnswer(RootModel[Annotated[LiveCheck | LiveError, Field(discriminator="type")]]):
    """Service to editor, one answer per message."""


# --- /ws/ingest/{name} and /ws/runs/{name}: monitoring -------------------------------------------


class MonitorEntry(BaseModel):
    """One entry of the code generator's monitor table: a state, or the elements of an array."""

    model_config = ConfigDict(extra="allow")

    name: str
    class_: str | None = Field(default=None, alias="class")
    offset: int | None = Field(default=None, description="its first column; default: after the previous")
    size: int | None = Field(default=None, description="columns it takes; default 1")
    range: list[float] | None = None


class MonitorTable(BaseModel):
    model_config = ConfigDict(extra="allow")

    states: list[MonitorEntry] = Field(default_factory=list)


class RobotDescription(BaseModel):
    model_config = ConfigDict(extra="allow")

    name: str | None = None
    team: str | int | None = None
    monitor: MonitorTable | None = None
    width: int | None = Field(
        default=None, description="values per cycle; default: the monitor table's length"
    )


class RunDescription(BaseModel):
    """The first message of a source: who is on the field and what each robot traces."""

    model_config = ConfigDict(extra="allow")

    cycle: float | None = Field(default=None, description="seconds per cycle")
    robots: list[RobotDescription]


class IngestFrame(BaseModel):
    """One cycle of a run, as a source sends it."""

    cycle: int
    time: float
    states: list[list[float] | None] = Field(
        description="per robot its values, or null when not on the field"
    )
    sent: float | None = Field(default=None, description="the source's wall clock (Unix seconds)")


class IngestBatch(BaseModel):
    frames: list[IngestFrame]


class IngestError(BaseModel):
    """Service to source: a message that was skipped, and why; the stream goes on."""

    type: Literal["error"] = "error"
    error: str


class IngestMessage(RootModel[RunDescription | IngestFrame | IngestBatch]):
    """Source to service: the description first, then frames one by one or in batches."""


class Frame(IngestFrame):
    """One cycle of a run, as a watcher gets it."""

    seq: int = Field(description="counts the run's frames from 0 with no gaps")
    hub: float = Field(description="the service's wall clock when the frame arrived")


class RunDescribe(BaseModel):
    type: Literal["describe"] = "describe"
    run: str
    description: RunDescription


class RunFrames(BaseModel):
    type: Literal["frames"] = "frames"
    run: str
    dropped: int = Field(description="frames dropped for this watcher since its previous batch")
    dropped_total: int = Field(description="frames dropped for this watcher since it joined")
    frames: list[Frame]


class RunEnd(BaseModel):
    type: Literal["end"] = "end"
    run: str
    frames: int = Field(description="frames of the run in all")


class RunMessage(RootModel[Annotated[RunDescribe | RunFrames | RunEnd, Field(discriminator="type")]]):
    """Service to watcher: the description, batches of frames, the end."""


# --- /ws/jobs/{id}: job progress -----------------------------------------------------------------


class JobEvent(BaseModel):
    """A job's state now, sent on connecting and at each change until it has ended."""

    id: int
    state: JobState
    progress: float
    message: str | None
    error: str | None


# What backend/openapi.py adds to the OpenAPI components.
MESSAGES: tuple[type[BaseModel], ...] = (
    DraftMessage,
    CodeEditMessage,
    LiveAnswer,
    IngestMessage,
    IngestError,
    RunMessage,
    JobEvent,
)
