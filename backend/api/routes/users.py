"""Users (administrators create them) and personal API tokens."""

from __future__ import annotations

from fastapi import APIRouter, HTTPException, status
from sqlalchemy import select

from backend.api.deps import AdminUser, CurrentUser, SessionDep
from backend.crud import users
from backend.models import User
from backend.schemas import (
    Message,
    PasswordChange,
    TokenCreate,
    TokenCreated,
    TokenPublic,
    UserCreate,
    UserPublic,
)

router = APIRouter(prefix="/users", tags=["users"])


@router.get("/me", summary="The signed-in user", response_model=UserPublic)
def read_me(user: CurrentUser) -> UserPublic:
    return UserPublic.model_validate(user)


@router.put(
    "/me/password",
    summary="Change your password",
    response_model=Message,
    responses={403: {"model": Message, "description": "The current password is wrong."}},
)
def change_password(body: PasswordChange, user: CurrentUser, session: SessionDep) -> Message:
    if users.authenticate(session, user.name, body.current) is None:
        raise HTTPException(status.HTTP_403_FORBIDDEN, "the current password is wrong")
    users.set_password(session, session.get_one(User, user.id), body.new)
    return Message(detail="password changed")


@router.get("", summary="List users (administrators)", response_model=list[UserPublic])
def list_users(_admin: AdminUser, session: SessionDep) -> list[UserPublic]:
    return [UserPublic.model_validate(u) for u in session.scalars(select(User).order_by(User.id))]


@router.post(
    "",
    summary="Create a user (administrators)",
    response_model=UserPublic,
    status_code=status.HTTP_201_CREATED,
    responses={409: {"model": Message, "description": "The name is taken."}},
)
def create_user(body: UserCreate, _admin: AdminUser, session: SessionDep) -> UserPublic:
    if users.get_by_name(session, body.name) is not None:
        raise HTTPException(status.HTTP_409_CONFLICT, f"user {body.name!r} exists")
    return UserPublic.model_validate(
        users.create_user(session, body.name, body.password, is_admin=body.is_admin)
    )


@router.get("/me/tokens", summary="List your API tokens", response_model=list[TokenPublic])
def list_tokens(user: CurrentUser, session: SessionDep) -> list[TokenPublic]:
    return [TokenPublic.model_validate(t) for t in users.list_tokens(session, user)]


@router.post(
    "/me/tokens",
    summary="Create an API token",
    response_model=TokenCreated,
    status_code=status.HTTP_201_CREATED,
)
def create_token(body: TokenCreate, user: CurrentUser, session: SessionDep) -> TokenCreated:
    """A new personal token; its secret is in this answer only (the service keeps a hash)."""
    token, secret = users.create_token(session, user, body.name)
    return TokenCreated(id=token.id, name=token.name, created_at=token.created_at, token=secret)


@router.delete(
    "/me/tokens/{token_id}",
    summary="Revoke an API token",
    response_model=Message,
    responses={404: {"model": Message}},
)
def delete_token(token_id: int, user: CurrentUser, session: SessionDep) -> Message:
    if not users.delete_token(session, user, token_id):
        raise HTTPException(status.HTTP_404_NOT_FOUND, f"no token {token_id}")
    return Message(detail="revoked")
