"""Signing in and out with a session cookie (HttpOnly, SameSite=Lax). Repeated failed sign-ins
for one user name or from one address are answered 429 for a while (backend/core/throttle.py)."""

from __future__ import annotations

import math

from fastapi import APIRouter, HTTPException, Request, Response, status

from backend.api.deps import SessionDep, SettingsDep, ThrottleDep
from backend.crud import users
from backend.schemas import LoginRequest, Message, UserPublic

router = APIRouter(prefix="/auth", tags=["auth"])


def duration(seconds: int) -> str:
    """252 -> "4 min 12 s", 45 -> "45 s", 120 -> "2 min"."""
    minutes, rest = divmod(seconds, 60)
    if not minutes:
        return f"{rest} s"
    return f"{minutes} min {rest} s" if rest else f"{minutes} min"


@router.post(
    "/login",
    summary="Sign in",
    response_model=UserPublic,
    responses={
        401: {"model": Message, "description": "Wrong user name or password."},
        429: {"model": Message, "description": "Too many failed sign-ins; wait `Retry-After` seconds."},
    },
)
def login(
    body: LoginRequest,
    request: Request,
    response: Response,
    session: SessionDep,
    settings: SettingsDep,
    throttle: ThrottleDep,
) -> UserPublic:
    """Check the password and set the session cookie; the answer is the signed-in user. After too
    many failures for the user name (or from the address) the password is not even checked: 429."""
    address = request.client.host if request.client else None
    blocked = throttle.wait(body.username, address)
    if blocked is not None:
        seconds, what = blocked
        wait = max(1, math.ceil(seconds))
        whose = "for this user name" if what == "name" else "from this address"
        raise HTTPException(
            status.HTTP_429_TOO_MANY_REQUESTS,
            f"too many failed sign-ins {whose}; try again in {duration(wait)}",
            headers={"Retry-After": str(wait)},
        )
    user = users.authenticate(session, body.username, body.password)
    if user is None:
        throttle.failed(body.username, address)
        raise HTTPException(status.HTTP_401_UNAUTHORIZED, "wrong user name or password")
    throttle.succeeded(body.username)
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
