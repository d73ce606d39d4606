"""Jobs: generate, build, simulate, benchmark (and check) a revision in the background.

Creating or cancelling a job takes the editor or owner role on the model, reading it the viewer
role. The job runs on the executor (backend/jobs/executor.py) whether or not its client stays
connected; its progress is in `GET /api/jobs/{id}` and streamed on `/ws/jobs/{id}`.
"""

from __future__ import annotations

import io
import zipfile
from typing import Any

from fastapi import APIRouter, HTTPException, Request, status
from fastapi.responses import JSONResponse, Response
from pydantic import ValidationError
from sqlalchemy import select
from sqlalchemy.orm import Session

from backend.api.deps import (
    CurrentUser,
    HubDep,
    JobsDep,
    ReadableJob,
    ReadableModel,
    SessionDep,
    SettingsDep,
    WritableModel,
    authorize_for,
)
from backend.api.errors import field_error
from backend.artifacts import open_blob
from backend.crud.revisions import get_revision, head_of
from backend.jobs.spec import JobKind, JobState
from backend.jobs.wire import PARAMS, ArtifactPublic, JobCreate, JobEnded, JobPublic
from backend.models import Artifact, Job, User
from backend.monitoring.hub import RunHub
from backend.schemas import Message
from backend.services import job_run_name

router = APIRouter(tags=["jobs"])

NOT_FOUND: dict[int | str, dict[str, Any]] = {
    404: {"model": Message, "description": "No such job or model, or you may not read it."}
}


def job_public(session: Session, job: Job) -> JobPublic:
    artifacts = session.scalars(select(Artifact).where(Artifact.job_id == job.id).order_by(Artifact.id))
    return JobPublic(
        id=job.id,
        model_id=job.model_id,
        revision_id=job.revision_id,
        kind=JobKind(job.kind),
        params=job.params or {},
        state=JobState(job.state),
        progress=job.progress,
        message=job.message,
        error=job.error,
        result=job.result,
        created_at=job.created_at,
        started_at=job.started_at,
        finished_at=job.finished_at,
        created_by=session.get_one(User, job.created_by).name if job.created_by is not None else None,
        artifacts=[
            ArtifactPublic(
                id=a.id,
                name=a.name,
                size=a.size,
                media_type=a.media_type,
                sha256=a.sha256,
                url=f"/api/jobs/{job.id}/artifacts/{a.id}",
            )
            for a in artifacts
        ],
        run=job_run_name(job.id) if job.kind == "simulate" and (job.params or {}).get("stream") else None,
    )


def _monitor_target(base: str, hub: RunHub, model_id: int):
    """Where a simulation job streams: the service's own ingest endpoint at `base` (the settings'
    public_url, else the address the request came in on), with a one-run key."""
    base = base.rstrip("/").replace("https://", "wss://").replace("http://", "ws://")

    def target(job_id: int) -> dict[str, str]:
        run = hub.open(job_run_name(job_id), source="job", model_id=model_id, with_key=True)
        return {"url": f"{base}/ws/ingest/{run.name}", "key": run.key or ""}

    return target


@router.post(
    "/models/{model_id}/jobs",
    summary="Start a job",
    response_model=JobPublic,
    status_code=status.HTTP_202_ACCEPTED,
    responses={**NOT_FOUND, 403: {"model": Message, "description": "Needs the editor or owner role."}},
)
def create_job(
    model_id: int,
    model: WritableModel,
    body: JobCreate,
    request: Request,
    user: CurrentUser,
    session: SessionDep,
    settings: SettingsDep,
    hub: HubDep,
    jobs: JobsDep,
):
    """Queue a job on a revision (default: the head of the default branch) and answer at once;
    poll `GET /api/jobs/{id}` or watch `/ws/jobs/{id}`. `params` depend on `kind`."""
    try:
        params = PARAMS[body.kind].model_validate(body.params).model_dump(mode="json")
    except ValidationError as exc:
        first = exc.errors()[0]
        return field_error(["body", "params", *first["loc"]], first["msg"], first["type"])
    if body.revision is None:
        revision = head_of(session, model)
    else:
        revision = get_revision(session, model_id, body.revision)
    if revision is None:
        return field_error(
            ["body", "revision"], f"no revision {body.revision} of model {model_id}", status_code=404
        )
    other = None
    if body.kind == "benchmark":
        other = get_revision(session, model_id, params["against"])
        if other is None:
            return field_error(
                ["body", "params", "against"],
                f"no revision {params['against']} of model {model_id}",
                status_code=404,
            )
    monitor = None
    if body.kind == "simulate" and params.get("stream"):
        monitor = _monitor_target(settings.public_url or str(request.base_url), hub, model_id)
    job = jobs.create(
        session,
        model_id=model.id,
        revision=revision,
        kind=body.kind,
        params=params,
        user=user,
        other=other,
        monitor=monitor,
    )
    return job_public(session, job)


@router.get(
    "/models/{model_id}/jobs",
    summary="List a model's jobs",
    response_model=list[JobPublic],
    responses=NOT_FOUND,
)
def list_jobs(model_id: int, _model: ReadableModel, session: SessionDep) -> list[JobPublic]:
    """The model's jobs, newest first (at most 100)."""
    jobs = session.scalars(select(Job).where(Job.model_id == model_id).order_by(Job.id.desc()).limit(100))
    return [job_public(session, job) for job in jobs]


@router.get(
    "/jobs/{job_id}",
    summary="A job's state, progress and result",
    response_model=JobPublic,
    responses=NOT_FOUND,
)
def get_job(job_id: int, job: ReadableJob, session: SessionDep) -> JobPublic:
    return job_public(session, job)


@router.post(
    "/jobs/{job_id}/cancel",
    summary="Cancel a job",
    response_model=JobPublic,
    responses={
        **NOT_FOUND,
        202: {"model": JobPublic, "description": "It runs; it stops at its next progress report."},
        403: {"model": Message, "description": "Needs the editor or owner role."},
        409: {"model": JobEnded, "description": "The job has ended already; `state` says how."},
        503: {"model": Message, "description": "The job service did not get to it in time."},
    },
)
def cancel_job(
    job_id: int,
    request: Request,
    response: Response,
    user: CurrentUser,
    job: ReadableJob,
    session: SessionDep,
    jobs: JobsDep,
):
    """Cancel a job: a queued one is `cancelled` at once (200); a running one is asked to stop
    (202, its message says so) and becomes `cancelled` when its worker stops it at its next progress
    report, or keeps its outcome if it ends first. Watch `/ws/jobs/{id}` for the end."""
    assert job.model_id is not None  # ReadableJob answers 404 for a job without a model
    authorize_for(request, session, user, job.model_id, "write")
    session.commit()  # no transaction of ours stays open while the job service writes the row
    try:
        answer = jobs.cancel(job_id, by=user.name)
    except TimeoutError:
        raise HTTPException(
            status.HTTP_503_SERVICE_UNAVAILABLE, "the job service is busy; try again"
        ) from None
    session.refresh(job)
    if answer.outcome == "ended":
        ended = JobEnded(detail=f"job {job_id} has ended already: {job.state}", state=JobState(job.state))
        return JSONResponse(ended.model_dump(), status_code=status.HTTP_409_CONFLICT)
    if answer.outcome == "stopping":
        response.status_code = status.HTTP_202_ACCEPTED
    return job_public(session, job)


def _artifact_bytes(artifact: Artifact, session: Session) -> bytes:
    try:
        with open_blob(artifact, session) as blob:
            return blob.read()
    except FileNotFoundError:
        raise HTTPException(status.HTTP_410_GONE, f"the file of artifact {artifact.id} is gone") from None


@router.get(
    "/jobs/{job_id}/artifacts/{artifact_id}",
    summary="Download one file of a job",
    response_class=Response,
    responses={**NOT_FOUND, 200: {"content": {"application/octet-stream": {}}, "description": "The file."}},
)
def get_artifact(job_id: int, artifact_id: int, _job: ReadableJob, session: SessionDep) -> Response:
    artifact = session.get(Artifact, artifact_id)
    if artifact is None or artifact.job_id != job_id:
        raise HTTPException(status.HTTP_404_NOT_FOUND, f"no artifact {artifact_id} in job {job_id}")
    filename = artifact.name.rsplit("/", 1)[-1].replace('"', "")
    return Response(
        _artifact_bytes(artifact, session),
        media_type=artifact.media_type,
        headers={"Content-Disposition": f'attachment; filename="{filename}"', "ETag": f'"{artifact.sha256}"'},
    )


@router.get(
    "/jobs/{job_id}/artifacts.zip",
    summary="Download all files of a job as a zip",
    response_class=Response,
    responses={
        **NOT_FOUND,
        200: {"content": {"application/zip": {}}, "description": "A zip of the job's files."},
    },
)
def get_artifacts_zip(job_id: int, job: ReadableJob, session: SessionDep) -> Response:
    buffer = io.BytesIO()
    with zipfile.ZipFile(buffer, "w", compression=zipfile.ZIP_DEFLATED) as archive:
        for artifact in session.scalars(
            select(Artifact).where(Artifact.job_id == job.id).order_by(Artifact.id)
        ):
            archive.writestr(artifact.name, _artifact_bytes(artifact, session))
    return Response(
        buffer.getvalue(),
        media_type="application/zip",
        headers={"Content-Disposition": f'attachment; filename="job-{job.id}.zip"'},
    )
