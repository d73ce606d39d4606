"""Signing in and out with a session cookie (HttpOnly, SameSite=Lax)."""

from __future__ import annotations

from fastapi import APIRouter, HTTPException, Request, Response, status

from backend.api.deps import SessionDep, SettingsDep
from backend.crud import users
from backend.schemas import LoginRequest, Message, UserPublic

router = APIRouter(prefix="/auth", tags=["auth"])


@router.post(
    "/login",
    summary="Sign in",
    response_model=UserPublic,
    responses={401: {"model": Message, "description": "Wrong user name or password."}},
)
def login(body: LoginRequest, response: Response, session: SessionDep, settings: SettingsDep) -> UserPublic:
    """Check the password and set the session cookie; the answer is the signed-in user."""
    user = users.authenticate(session, body.username, body.password)
    if user is None:
        raise HTTPException(status.HTTP_401_UNAUTHORIZED, "wrong user name or password")
    token = users.start_session(session, user, settings.session_days)
    response.set_cookie(
        settings.session_cookie,
        token,
        max_age=settings.session_days * 86400,
        httponly=True,
        samesite="lax",
        secure=settings.cookie_secure,
        path="/",
    )
    return UserPublic.model_validate(user)


@router.post("/logout", summary="Sign out", response_model=Message)
def logout(request: Request, response: Response, session: SessionDep, settings: SettingsDep) -> Message:
    """End the session of the cookie (if any) and clear the cookie."""
    token = request.cookies.get(settings.session_cookie)
    if token:
        users.end_session(session, token)
    response.delete_cookie(settings.session_cookie, path="/", httponly=True, samesite="lax")
    return Message(detail="signed out")
