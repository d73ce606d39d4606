"""FastAPI dependencies and their aliases, so route signatures stay short; the only way a route
module reaches the app's parts (backend/services.py builds them).

- `SettingsDep`, `HubDep`, `JobsDep`, `ThrottleDep`: the app's Settings, run hub, job service and
  sign-in throttle.
- `SessionDep`: a database session for this request (a writer for POST/PUT/PATCH/DELETE).
- `CurrentUser`: the signed-in user (session cookie or `Authorization: Bearer` token), else 401.
- `Reader`: the signed-in user, or None when anonymous reading is allowed, else 401.
- `AdminUser`: a signed-in administrator, else 403.
- `ReadableModel`, `CommentableModel`, `ReviewableModel`, `WritableModel`, `ManagedModel`: the
  model of the path's `model_id` if the caller may do that to it (`ModelAccess`), else 401/403/404.
- `ReadableJob`: the job of the path's `job_id` if the caller may read its model, else 404.

`authorize_for` is the model rule under the app's settings, for the routes and websockets that
check a model which is not the path's.
"""

from __future__ import annotations

from collections.abc import Iterator
from datetime import UTC, datetime
from typing import Annotated

from fastapi import Depends, HTTPException, Request, status
from fastapi.security import APIKeyCookie, HTTPAuthorizationCredentials, HTTPBearer
from sqlalchemy import select
from sqlalchemy.orm import Session
from starlette.requests import HTTPConnection

from backend import services
from backend.api.permissions import Capability, authorize
from backend.core.config import Settings
from backend.core.db import Database
from backend.core.security import token_hash
from backend.core.throttle import LoginThrottle
from backend.jobs.service import JobService
from backend.models import ApiToken, Job, LoginSession, Model, Role, User
from backend.monitoring.hub import RunHub

READ_METHODS = {"GET", "HEAD", "OPTIONS"}

# Declared as security schemes so that /docs shows them; auto_error=False: we answer 401 ourselves.
bearer_scheme = HTTPBearer(auto_error=False, description="A personal API token (POST /api/users/me/tokens).")
cookie_scheme = APIKeyCookie(name="dd_session", auto_error=False, description="Set by POST /api/auth/login.")


# The app's parts take an HTTPConnection, so that the websocket routes use them too.


def get_settings(connection: HTTPConnection) -> Settings:
    return connection.app.state.settings


def get_db(connection: HTTPConnection) -> Database:
    return connection.app.state.db


def get_hub(connection: HTTPConnection) -> RunHub:
    return connection.app.state.hub


def get_jobs(connection: HTTPConnection) -> JobService:
    return services.job_service(connection.app)


def get_throttle(connection: HTTPConnection) -> LoginThrottle:
    return connection.app.state.login_throttle


def get_session(request: Request) -> Iterator[Session]:
    with get_db(request).session(write=request.method not in READ_METHODS) as session:
        yield session


SettingsDep = Annotated[Settings, Depends(get_settings)]
HubDep = Annotated[RunHub, Depends(get_hub)]
JobsDep = Annotated[JobService, Depends(get_jobs)]
ThrottleDep = Annotated[LoginThrottle, Depends(get_throttle)]
SessionDep = Annotated[Session, Depends(get_session)]


def _unauthorized(detail: str) -> HTTPException:
    return HTTPException(status.HTTP_401_UNAUTHORIZED, detail, headers={"WWW-Authenticate": "Bearer"})


def get_optional_user(
    request: HTTPConnection,
    session: SessionDep,
    bearer: Annotated[HTTPAuthorizationCredentials | None, Depends(bearer_scheme)],
    _cookie: Annotated[str | None, Depends(cookie_scheme)],  # declared for the OpenAPI security scheme
) -> User | None:
    """The user the request authenticates as, None without credentials; 401 for bad credentials."""
    try:
        return _authenticate(request, session, bearer)
    finally:
        # End the lookup's transaction. On SQLite a writer's transaction holds the write lock from its
        # first statement; the handler may run the checker before it writes (save) or never write
        # (validate), and must not keep other writers waiting meanwhile.
        session.commit()


def _authenticate(
    request: HTTPConnection, session: Session, bearer: HTTPAuthorizationCredentials | None
) -> User | None:
    if bearer is not None:
        token = session.scalar(select(ApiToken).where(ApiToken.token_hash == token_hash(bearer.credentials)))
        if token is None:
            raise _unauthorized("invalid API token")
        return token.user
    settings = get_settings(request)
    value = request.cookies.get(settings.session_cookie)
    if value:
        login = session.scalar(select(LoginSession).where(LoginSession.token_hash == token_hash(value)))
        if login is None or login.expires_at <= datetime.now(UTC):
            if settings.allow_anonymous_read:
                return None  # a stale cookie must not lock a browser out of what anyone may read
            raise _unauthorized("session expired, sign in again")
        return login.user
    return None


OptionalUser = Annotated[User | None, Depends(get_optional_user)]


def get_current_user(user: OptionalUser) -> User:
    if user is None:
        raise _unauthorized("sign in (POST /api/auth/login) or send an API token")
    return user


CurrentUser = Annotated[User, Depends(get_current_user)]


def get_reader(user: OptionalUser, settings: SettingsDep) -> User | None:
    if user is None and not settings.allow_anonymous_read:
        raise _unauthorized("sign in (POST /api/auth/login) or send an API token")
    return user


Reader = Annotated[User | None, Depends(get_reader)]


def get_admin(user: CurrentUser) -> User:
    if not user.is_admin:
        raise HTTPException(status.HTTP_403_FORBIDDEN, "administrators only")
    return user


AdminUser = Annotated[User, Depends(get_admin)]


# --- access to a model and its jobs -------------------------------------------------------------


def authorize_for(
    connection: HTTPConnection, session: Session, user: User | None, model_id: int, capability: Capability
) -> tuple[Model, Role | None]:
    """permissions.authorize under the app's anonymous-read setting: the model and the user's role
    on it, else 404, 403 or 401."""
    anonymous_read = get_settings(connection).allow_anonymous_read
    return authorize(session, user, model_id, capability, anonymous_read=anonymous_read)


class ModelAccess:
    """Dependency: the model of the path's `model_id`, if the caller has `capability` on it.

    `model: Annotated[Model, Depends(ModelAccess("write"))]` answers 401 without a user (reading
    may be anonymous where the settings allow it), then 404 for a model the caller may not read,
    then 403 for a missing role; as a dependency it does so before the body is validated."""

    def __init__(self, capability: Capability):
        self.capability = capability

    def __call__(self, model_id: int, request: Request, session: SessionDep, user: OptionalUser) -> Model:
        # The same 401s, in the same order, as the Reader and CurrentUser the routes declare.
        if self.capability == "read":
            get_reader(user, get_settings(request))
        else:
            get_current_user(user)
        model, _role = authorize_for(request, session, user, model_id, self.capability)
        # End the lookup's transaction (get_optional_user says why): a writer's route may parse an
        # upload or run the checker before it writes.
        session.commit()
        return model


ReadableModel = Annotated[Model, Depends(ModelAccess("read"))]
CommentableModel = Annotated[Model, Depends(ModelAccess("comment"))]
ReviewableModel = Annotated[Model, Depends(ModelAccess("review"))]
WritableModel = Annotated[Model, Depends(ModelAccess("write"))]
ManagedModel = Annotated[Model, Depends(ModelAccess("manage"))]


def readable_job(connection: HTTPConnection, session: Session, user: User | None, job_id: int) -> Job:
    """Job `job_id` if the user may read its model; else 404 (which also hides the model)."""
    job = session.get(Job, job_id)
    if job is None or job.model_id is None:
        raise HTTPException(status.HTTP_404_NOT_FOUND, f"no job {job_id}")
    try:
        authorize_for(connection, session, user, job.model_id, "read")
    except HTTPException as exc:
        raise HTTPException(status.HTTP_404_NOT_FOUND, f"no job {job_id}") from exc
    return job


def get_readable_job(job_id: int, request: Request, session: SessionDep, user: Reader) -> Job:
    return readable_job(request, session, user, job_id)


ReadableJob = Annotated[Job, Depends(get_readable_job)]
