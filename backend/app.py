"""The service: `create_app(settings)` builds the FastAPI application.

Routers live in backend/api/routes/, one module per concept, each exposing `router`; ROUTERS lists
them. To extend the app, add a module there and its name to ROUTERS, or call `app.include_router(...)`
on the result of create_app. The app's parts (database, run hub, job service, TCP ingest) are built
and stopped by backend/services.py; routes reach them through backend/api/deps.py (`SessionDep`,
`HubDep`, `JobsDep`, ...).
"""

from __future__ import annotations

import importlib
from contextlib import asynccontextmanager

from fastapi import FastAPI
from fastapi.responses import RedirectResponse
from fastapi.staticfiles import StaticFiles

from backend import openapi, services
from backend.api import errors
from backend.api.body_limit import BodyLimitMiddleware
from backend.core.config import Settings
from backend.core.db import Database

# Modules of backend.api.routes whose `router` is mounted under /api, in the order /docs lists them.
ROUTERS = [
    "auth",
    "users",
    "models",
    "members",
    "revisions",
    "review",
    "platforms",
    "validate",
    "jobs",
    "runs",
]

DESCRIPTION = """
The DD-Designer service: stored Dual Dynamics behavior models with immutable revisions,
live validation, team review, users and roles.

**Authentication**: `POST /api/auth/login` sets an HttpOnly session cookie; scripts send a personal
API token (`POST /api/users/me/tokens`) as `Authorization: Bearer ...`.

**Saving**: `POST /api/models/{id}/revisions` with the `base` revision the draft started from.
If the branch head moved meanwhile, the answer is 409 with the current head and nothing is stored;
resubmit against the new head, or keep the draft by saving it on a new branch (`"branch": "NAME"`).
Every save runs the checker and stores its answer with the revision: a document with errors is
saved too (with `ok: false` and its diagnostics), so that nobody loses work.
"""


def create_app(settings: Settings | None = None, *, database: Database | None = None) -> FastAPI:
    """Build the app for `settings` (default: from the environment). The schema must already be at
    head: `dd-designer serve` and `dd-designer db upgrade` migrate, the app itself does not."""
    settings = settings or Settings.from_env()
    db = database or Database(settings)

    @asynccontextmanager
    async def lifespan(app: FastAPI):
        async with services.running(app):
            yield
        if database is None:  # a database passed in belongs to the caller
            db.dispose()

    app = FastAPI(
        title="DD-Designer",
        version="0.1.0",
        description=DESCRIPTION,
        lifespan=lifespan,
        openapi_tags=[
            {"name": "auth", "description": "Sign in and out."},
            {"name": "users", "description": "Users and personal API tokens."},
            {"name": "models", "description": "Behavior models, import and export, members."},
            {"name": "revisions", "description": "Immutable revisions, branches and saving."},
            {"name": "review", "description": "Structural diff, comments and review verdicts."},
            {"name": "platforms", "description": "Robot platforms (sensors, actuators, functions)."},
            {"name": "validate", "description": "The checker on unsaved documents."},
        ],
    )
    services.install(app, settings, db)
    errors.install(app)
    app.add_middleware(BodyLimitMiddleware, max_bytes=settings.limits.max_body_bytes)
    for name in ROUTERS:
        module = importlib.import_module(f"backend.api.routes.{name}")
        app.include_router(module.router, prefix="/api")
    app.include_router(importlib.import_module("backend.api.routes.live").router)  # websockets, under /ws
    openapi.install(app)

    if (settings.frontend_dir / "index.html").is_file():
        # The browser IDE: its page at /, its assets below (after every API route, so none is hidden).
        app.mount("/", StaticFiles(directory=settings.frontend_dir, html=True), name="frontend")
    else:

        @app.get("/", include_in_schema=False)
        def root() -> RedirectResponse:
            # Not built (`make run` builds it): the API documentation instead.
            return RedirectResponse("/docs")

    return app
