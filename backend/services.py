"""The service's long-lived parts and their life: the settings, the database, the sign-in throttle,
the run hub, the job service and the TCP ingest, kept on `app.state`.

`install` puts them there when the app is built; `running` is the app's lifespan (it starts the job
service and the TCP ingest, and stops them). Routes reach them through the dependencies of
backend/api/deps.py (`SettingsDep`, `HubDep`, `JobsDep`, ...), never through another route module.
"""

from __future__ import annotations

import asyncio
import threading
from collections.abc import AsyncIterator
from contextlib import asynccontextmanager
from functools import partial

from fastapi import FastAPI

from backend.core.config import Settings
from backend.core.db import Database
from backend.core.throttle import LoginThrottle
from backend.jobs.executor import make_executor
from backend.jobs.service import JobService
from backend.monitoring import tcp
from backend.monitoring.hub import RunHub

_jobs_lock = threading.Lock()


def job_run_name(job_id: int) -> str:
    """The live run a streaming simulation job pushes: job_run_name(7) == "job-7"."""
    return f"job-{job_id}"


def install(app: FastAPI, settings: Settings, db: Database) -> None:
    """Give a new app its parts; the job service and the TCP ingest wait for `running`."""
    app.state.settings = settings
    app.state.db = db
    app.state.login_throttle = LoginThrottle(settings.login)
    app.state.hub = RunHub()
    app.state.jobs = None
    app.state.tcp_ingest = None


def _job_service(app: FastAPI) -> JobService:
    settings: Settings = app.state.settings
    hub: RunHub = app.state.hub
    executor = partial(make_executor, workers=settings.job_workers, dask_scheduler=settings.dask_scheduler)
    # A simulation job's run that never got its source (the job failed first) goes with the job.
    return JobService(
        app.state.db,
        executor_factory=executor,
        on_finished=lambda job_id: hub.close_soon(job_run_name(job_id)),
        limits=settings.job_limits,
    )


def job_service(app: FastAPI) -> JobService:
    """The app's job service. `running` makes it; an app served without its lifespan (a TestClient
    outside `with`, uvicorn with lifespan="off") gets one on first use, never closed."""
    with _jobs_lock:
        if app.state.jobs is None:
            app.state.jobs = _job_service(app)
        return app.state.jobs


@asynccontextmanager
async def running(app: FastAPI) -> AsyncIterator[None]:
    """Start the job service and the TCP ingest on the server's event loop; stop them at the end."""
    settings: Settings = app.state.settings
    hub: RunHub = app.state.hub
    hub.loop = asyncio.get_running_loop()
    service = app.state.jobs = _job_service(app)
    # Whatever is queued or running now was left by a previous server process.
    await asyncio.to_thread(service.recover)
    app.state.tcp_ingest = await tcp.start(hub, settings.ingest_host, settings.ingest_port)
    try:
        yield
    finally:
        if app.state.tcp_ingest is not None:
            app.state.tcp_ingest.close()
        await asyncio.to_thread(service.close)
        app.state.jobs = None
