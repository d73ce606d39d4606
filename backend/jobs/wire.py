"""Pydantic models of the jobs API (`/api/models/{id}/jobs`, `/api/jobs/{id}`, `/api/runs`)."""

from __future__ import annotations

from datetime import datetime
from enum import StrEnum
from typing import Any

from pydantic import BaseModel, ConfigDict, Field

from backend.jobs.spec import JobKind, JobState


class Target(StrEnum):
    """What a generate job writes (codegen/targets/); `all` stands for every one."""

    PYTHON = "python"
    CPP = "cpp"
    PROTOCOL = "protocol"
    DOCS = "docs"
    MONITOR = "monitor"
    ALL = "all"


class Controller(StrEnum):
    """How a simulated robot runs its model: the generated Python or the compiled C++."""

    PYTHON = "python"
    CPP = "cpp"


# Shipped scenario names only (sim/scenarios/NAME.yaml): a job never opens a path a client chose.
ScenarioName = Field(default="penalty", pattern=r"^[a-z0-9][a-z0-9_-]{0,63}$")


class Strict(BaseModel):
    model_config = ConfigDict(extra="forbid")


class CheckParams(Strict):
    pass


class GenerateParams(Strict):
    targets: list[Target] = Field(default=[Target.ALL], min_length=1, max_length=6)


class BuildParams(Strict):
    pass


class SimulateParams(Strict):
    scenario: str = ScenarioName
    seconds: float | None = Field(default=None, gt=0, le=3600)
    seed: int | None = Field(default=None, ge=0, le=2**31 - 1)
    controller: Controller = Controller.PYTHON
    team: int = Field(default=0, ge=0, le=1, description="the scenario team that runs this model")
    stream: bool = Field(default=True, description="stream the run to /ws/runs/job-{id} while it runs")
    speed: float = Field(default=0.0, ge=0, le=1000, description="times real time; 0: as fast as it goes")


class BenchmarkParams(Strict):
    against: int = Field(description="the revision (of the same model) to compare with")
    scenario: str = ScenarioName
    seconds: float | None = Field(default=None, gt=0, le=3600)
    seeds: int = Field(default=5, ge=1, le=100)
    controller: Controller = Controller.PYTHON
    team: int = Field(default=0, ge=0, le=1, description="the scenario team that runs the revisions")


PARAMS: dict[JobKind, type[Strict]] = {
    JobKind.CHECK: CheckParams,
    JobKind.GENERATE: GenerateParams,
    JobKind.BUILD: BuildParams,
    JobKind.SIMULATE: SimulateParams,
    JobKind.BENCHMARK: BenchmarkParams,
}


class JobCreate(BaseModel):
    kind: JobKind
    revision: int | None = Field(default=None, description="a revision of this model; default: the head")
    params: dict[str, Any] = Field(default_factory=dict, description="per kind, see the *Params schemas")


class ArtifactPublic(BaseModel):
    id: int
    name: str
    size: int
    media_type: str
    sha256: str
    url: str


class JobPublic(BaseModel):
    id: int
    model_id: int | None
    revision_id: int | None
    kind: JobKind
    params: dict[str, Any]
    state: JobState
    progress: float
    message: str | None
    error: str | None
    result: dict[str, Any] | None
    created_at: datetime
    started_at: datetime | None
    finished_at: datetime | None
    created_by: str | None = Field(default=None, description="the name of who started it (null: deleted)")
    artifacts: list[ArtifactPublic]
    run: str | None = Field(default=None, description="the live run of a simulate job: /ws/runs/{run}")


class JobEnded(BaseModel):
    """The answer to cancelling a job that has ended already (409)."""

    detail: str
    state: JobState


class RunPublic(BaseModel):
    name: str
    source: str
    model_id: int | None
    robots: int
    frames: int
    clients: int
    started_at: datetime
    live: bool
