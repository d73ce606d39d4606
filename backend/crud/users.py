"""Users, login sessions and personal API tokens."""

from __future__ import annotations

from datetime import UTC, datetime, timedelta
from typing import Any, cast

from sqlalchemy import CursorResult, delete, select
from sqlalchemy.orm import Session

from backend.core.security import (
    API_TOKEN_PREFIX,
    hash_password,
    new_token,
    token_hash,
    verify_dummy,
    verify_password,
)
from backend.models import ApiToken, LoginSession, User


def get_by_name(session: Session, name: str) -> User | None:
    return session.scalar(select(User).where(User.name == name))


def create_user(session: Session, name: str, password: str, *, is_admin: bool = False) -> User:
    user = User(name=name, password_hash=hash_password(password), is_admin=is_admin)
    session.add(user)
    session.commit()
    return user


def has_users(session: Session) -> bool:
    return session.scalar(select(User.id).limit(1)) is not None


def authenticate(session: Session, name: str, password: str) -> User | None:
    """The user if `password` is theirs. Ends the session's transaction before the (deliberately slow)
    hash check, so that a writer's transaction does not hold SQLite's write lock meanwhile."""
    user = get_by_name(session, name)
    session.commit()
    if user is None:
        verify_dummy(password)
        return None
    return user if verify_password(user.password_hash, password) else None


def set_password(session: Session, user: User, password: str) -> None:
    user.password_hash = hash_password(password)
    session.commit()


def start_session(session: Session, user: User, days: int) -> str:
    """A new login session for `user`; returns the cookie value (only its hash is stored)."""
    token = new_token()
    now = datetime.now(UTC)
    session.add(
        LoginSession(
            token_hash=token_hash(token),
            user_id=user.id,
            created_at=now,
            expires_at=now + timedelta(days=days),
        )
    )
    # Expired sessions are pruned here rather than by a timer: logins are rare enough.
    session.execute(delete(LoginSession).where(LoginSession.expires_at < now))
    session.commit()
    return token


def end_session(session: Session, token: str) -> None:
    session.execute(delete(LoginSession).where(LoginSession.token_hash == token_hash(token)))
    session.commit()


def create_token(session: Session, user: User, name: str) -> tuple[ApiToken, str]:
    secret = new_token(API_TOKEN_PREFIX)
    token = ApiToken(user_id=user.id, name=name, token_hash=token_hash(secret))
    session.add(token)
    session.commit()
    return token, secret


def list_tokens(session: Session, user: User) -> list[ApiToken]:
    return list(session.scalars(select(ApiToken).where(ApiToken.user_id == user.id).order_by(ApiToken.id)))


def delete_token(session: Session, user: User, token_id: int) -> bool:
    result = session.execute(delete(ApiToken).where(ApiToken.id == token_id, ApiToken.user_id == user.id))
    session.commit()
    # Session.execute is typed as returning Result; a DELETE gives a CursorResult, which counts rows.
    return cast(CursorResult[Any], result).rowcount == 1


def list_users(session: Session) -> list[User]:
    return list(session.scalars(select(User).order_by(User.id)))
