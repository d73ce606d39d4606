"""Jobs: generate, build, simulate, benchmark (and check) a revision in the background.

Creating or cancelling a job takes the editor or owner role on the model, reading it the viewer
role. The job runs on the executor (backend/jobs/executor.py) whether or not its client stays
connected; its progress is in `GET /api/jobs/{id}` and streamed on `/ws/jobs/{id}`.
"""

from __future__ import annotations

import asyncio
import io
import os
import zipfile
from contextlib import asynccontextmanager

from fastapi import APIRouter, FastAPI, HTTPException, Request, status
from fastapi.responses import JSONResponse, Response
from pydantic import ValidationError
from sqlalchemy import select
from sqlalchemy.orm import Session

from backend.api.deps import CurrentUser, Reader, SessionDep, SettingsDep
from backend.api.errors import field_error
from backend.api.permissions import authorize
from backend.artifacts import open_blob
from backend.crud.revisions import get_revision, head_of
from backend.jobs.service import JobService
from backend.jobs.wire import PARAMS, ArtifactPublic, JobCreate, JobEnded, JobPublic
from backend.models import Artifact, Job, User
from backend.monitoring import tcp
from backend.monitoring.hub import RunHub
from backend.schemas import Message


def get_hub(app: FastAPI) -> RunHub:
    hub = getattr(app.state, "hub", None)
    if hub is None:
        hub = app.state.hub = RunHub()
    return hub


def get_jobs(app: FastAPI) -> JobService:
    """The app's job service; made on first use when the app runs without its lifespan."""
    service = getattr(app.state, "jobs", None)
    if service is None:
        service = app.state.jobs = _service(app)
    return service


def _service(app: FastAPI) -> JobService:
    hub = get_hub(app)
    # A simulation job's run that never got its source (the job failed first) goes with the job.
    return JobService(
        app.state.db,
        on_finished=lambda job_id: hub.close_soon(job_run_name(job_id)),
        limits=app.state.settings.job_limits,
    )


@asynccontextmanager
async def lifespan(app: FastAPI):
    hub = get_hub(app)
    hub.loop = asyncio.get_running_loop()
    service = app.state.jobs = _service(app)
    # Whatever is queued or running now was left by a previous server process.
    await asyncio.to_thread(service.recover)
    app.state.tcp_ingest = await tcp.start(hub)
    try:
        yield
    finally:
        if app.state.tcp_ingest is not None:
            app.state.tcp_ingest.close()
        await asyncio.to_thread(service.close)
        app.state.jobs = None


router = APIRouter(tags=["jobs"], lifespan=lifespan)

NOT_FOUND = {404: {"model": Message, "description": "No such job or model, or you may not read it."}}


def job_run_name(job_id: int) -> str:
    return f"job-{job_id}"


def job_public(session: Session, job: Job) -> JobPublic:
    artifacts = session.scalars(select(Artifact).where(Artifact.job_id == job.id).order_by(Artifact.id))
    return JobPublic(
        id=job.id,
        model_id=job.model_id,
        revision_id=job.revision_id,
        kind=job.kind,
        params=job.params or {},
        state=job.state,
        progress=job.progress,
        message=job.message,
        error=job.error,
        result=job.result,
        created_at=job.created_at,
        started_at=job.started_at,
        finished_at=job.finished_at,
        created_by=session.get(User, job.created_by).name if job.created_by is not None else None,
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


def readable_job(session: Session, user: User | None, job_id: int, anonymous_read: bool) -> Job:
    job = session.get(Job, job_id)
    if job is None or job.model_id is None:
        raise HTTPException(status.HTTP_404_NOT_FOUND, f"no job {job_id}")
    try:
        authorize(session, user, job.model_id, "read", anonymous_read=anonymous_read)
    except HTTPException as exc:
        raise HTTPException(status.HTTP_404_NOT_FOUND, f"no job {job_id}") from exc
    return job


def _monitor_target(request: Request, hub: RunHub, model_id: int):
    """Where a simulation job streams: the service's own ingest endpoint, with a one-run key."""
    base = os.environ.get("DD_PUBLIC_URL") or str(request.base_url)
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
    body: JobCreate,
    request: Request,
    user: CurrentUser,
    session: SessionDep,
    settings: SettingsDep,
):
    """Queue a job on a revision (default: the head of the default branch) and answer at once;
    poll `GET /api/jobs/{id}` or watch `/ws/jobs/{id}`. `params` depend on `kind`."""
    model, _role = authorize(session, user, model_id, "write", anonymous_read=settings.allow_anonymous_read)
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
        monitor = _monitor_target(request, get_hub(request.app), model_id)
    job = get_jobs(request.app).create(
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
def list_jobs(model_id: int, user: Reader, session: SessionDep, settings: SettingsDep) -> list[JobPublic]:
    """The model's jobs, newest first (at most 100)."""
    authorize(session, user, model_id, "read", anonymous_read=settings.allow_anonymous_read)
    jobs = session.scalars(select(Job).where(Job.model_id == model_id).order_by(Job.id.desc()).limit(100))
    return [job_public(session, job) for job in jobs]


@router.get(
    "/jobs/{job_id}",
    summary="A job's state, progress and result",
    response_model=JobPublic,
    responses=NOT_FOUND,
)
def get_job(job_id: int, user: Reader, session: SessionDep, settings: SettingsDep) -> JobPublic:
    return job_public(session, readable_job(session, user, job_id, settings.allow_anonymous_read))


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
    session: SessionDep,
    settings: SettingsDep,
):
    """Cancel a job: a queued one is `cancelled` at once (200); a running one is asked to stop
    (202, its message says so) and becomes `cancelled` when its worker stops it at its next progress
    report, or keeps its outcome if it ends first. Watch `/ws/jobs/{id}` for the end."""
    job = readable_job(session, user, job_id, settings.allow_anonymous_read)
    authorize(session, user, job.model_id, "write", anonymous_read=settings.allow_anonymous_read)
    session.commit()  # no transaction of ours stays open while the job service writes the row
    try:
        answer = get_jobs(request.app).cancel(job_id, by=user.name)
    except TimeoutError:
        raise HTTPException(
            status.HTTP_503_SERVICE_UNAVAILABLE, "the job service is busy; try again"
        ) from None
    session.refresh(job)
    if answer.outcome == "ended":
        ended = JobEnded(detail=f"job {job_id} has ended already: {job.state}", state=job.state)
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
def get_artifact(
    job_id: int, artifact_id: int, user: Reader, session: SessionDep, settings: SettingsDep
) -> Response:
    readable_job(session, user, job_id, settings.allow_anonymous_read)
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
def get_artifacts_zip(job_id: int, user: Reader, session: SessionDep, settings: SettingsDep) -> Response:
    job = readable_job(session, user, job_id, settings.allow_anonymous_read)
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
