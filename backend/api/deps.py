"""FastAPI dependencies and their aliases, so route signatures stay short.

- `SessionDep`: a database session for this request (a writer for POST/PUT/PATCH/DELETE).
- `SettingsDep`: the app's Settings.
- `CurrentUser`: the signed-in user (session cookie or `Authorization: Bearer` token), else 401.
- `Reader`: the signed-in user, or None when anonymous reading is allowed, else 401.
- `AdminUser`: a signed-in administrator, else 403.
"""

from __future__ import annotations

from collections.abc import Iterator
from datetime import UTC, datetime
from typing import Annotated

from fastapi import Depends, HTTPException, Request, status
from fastapi.security import APIKeyCookie, HTTPAuthorizationCredentials, HTTPBearer
from sqlalchemy import select
from sqlalchemy.orm import Session

from backend.core.config import Settings
from backend.core.db import Database
from backend.core.security import token_hash
from backend.models import ApiToken, LoginSession, User

READ_METHODS = {"GET", "HEAD", "OPTIONS"}

# Declared as security schemes so that /docs shows them; auto_error=False: we answer 401 ourselves.
bearer_scheme = HTTPBearer(auto_error=False, description="A personal API token (POST /api/users/me/tokens).")
cookie_scheme = APIKeyCookie(name="dd_session", auto_error=False, description="Set by POST /api/auth/login.")


def get_settings(request: Request) -> Settings:
    return request.app.state.settings


def get_db(request: Request) -> Database:
    return request.app.state.db


def get_session(request: Request) -> Iterator[Session]:
    db: Database = request.app.state.db
    with db.session(write=request.method not in READ_METHODS) as session:
        yield session


SettingsDep = Annotated[Settings, Depends(get_settings)]
SessionDep = Annotated[Session, Depends(get_session)]


def _unauthorized(detail: str) -> HTTPException:
    return HTTPException(status.HTTP_401_UNAUTHORIZED, detail, headers={"WWW-Authenticate": "Bearer"})


def get_optional_user(
    request: Request,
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
    request: Request, session: Session, bearer: HTTPAuthorizationCredentials | None
) -> User | None:
    if bearer is not None:
        token = session.scalar(select(ApiToken).where(ApiToken.token_hash == token_hash(bearer.credentials)))
        if token is None:
            raise _unauthorized("invalid API token")
        return token.user
    settings: Settings = request.app.state.settings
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
