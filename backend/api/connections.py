"""Websocket connections: who is connecting, and refusing them with a reason.

Authentication and the access rules are the REST API's (backend/api/deps.py): the session cookie
or `Authorization: Bearer TOKEN`, and the same answers, as Refused. A refused connection is accepted and then closed with code
4000 + the HTTP status (4401, 4403, 4404, 4409) and the reason, so that a client can tell why
(a refusal before the handshake would reach it as a bare HTTP 403).
"""

from __future__ import annotations

import asyncio
import contextlib
import json
from collections.abc import Awaitable, Callable, Iterator
from typing import Any

from fastapi import HTTPException, WebSocket, WebSocketDisconnect
from fastapi.security import HTTPAuthorizationCredentials

from backend.api import deps
from backend.api.permissions import Capability
from backend.models import Job, Model, User


class Refused(Exception):
    def __init__(self, status: int, reason: str):
        super().__init__(reason)
        self.code, self.reason = 4000 + status, reason[:120]  # a close reason is at most 123 bytes


@contextlib.contextmanager
def refusing() -> Iterator[None]:
    """The REST API's answer (an HTTPException) raised inside, as a Refused connection."""
    try:
        yield
    except HTTPException as exc:
        raise Refused(exc.status_code, str(exc.detail)) from None


def user_of(websocket: WebSocket, session) -> User | None:
    header = websocket.headers.get("authorization", "")
    scheme, _, credentials = header.partition(" ")
    bearer = None
    if scheme.lower() == "bearer" and credentials:
        bearer = HTTPAuthorizationCredentials(scheme="Bearer", credentials=credentials.strip())
    with refusing():
        return deps.get_optional_user(websocket, session, bearer, None)


def reader_of(websocket: WebSocket, session) -> User | None:
    """The user, or None where the settings let anyone read; else Refused (4401)."""
    user = user_of(websocket, session)
    with refusing():
        return deps.get_reader(user, deps.get_settings(websocket))


def authorize_model(
    websocket: WebSocket, session, user: User | None, model_id: int, capability: Capability
) -> Model:
    with refusing():
        model, _role = deps.authorize_for(websocket, session, user, model_id, capability)
    return model


def readable_job(websocket: WebSocket, session, user: User | None, job_id: int) -> Job:
    with refusing():
        return deps.readable_job(websocket, session, user, job_id)


async def in_db(websocket: WebSocket, work: Callable[[Any], Any]) -> Any:
    """Run `work(session)` in a worker thread (the ORM is synchronous)."""
    db = deps.get_db(websocket)

    def run():
        with db.session() as session:
            return work(session)

    return await asyncio.to_thread(run)


async def open_connection(websocket: WebSocket, work: Callable[[Any], Any]) -> tuple[bool, Any]:
    """Accept, then authorize with `work(session)`; on Refused close with its code."""
    await websocket.accept()
    try:
        return True, await in_db(websocket, work)
    except Refused as refused:
        await websocket.close(code=refused.code, reason=refused.reason)
        return False, None


async def until_disconnect(websocket: WebSocket, send_loop: Awaitable[None]) -> None:
    """Run `send_loop` until it ends or the client goes away (whatever it sends is ignored)."""

    async def receive():
        while (await websocket.receive())["type"] != "websocket.disconnect":
            pass

    tasks = [asyncio.ensure_future(send_loop), asyncio.ensure_future(receive())]
    try:
        done, _pending = await asyncio.wait(tasks, return_when=asyncio.FIRST_COMPLETED)
        for task in done:
            if task.exception() is not None and not isinstance(
                task.exception(), WebSocketDisconnect | RuntimeError
            ):
                raise task.exception()  # type: ignore[misc]
    finally:
        for task in tasks:
            task.cancel()
        for task in tasks:
            with contextlib.suppress(BaseException):
                await task


async def close_quietly(websocket: WebSocket) -> None:
    with contextlib.suppress(Exception):
        await websocket.close()


def _no_constants(name: str):
    raise ValueError(f"{name} is not JSON")


def strict_json(text: str | bytes) -> Any:
    """json.loads without NaN and Infinity, which no JSON client could read back."""
    return json.loads(text, parse_constant=_no_constants)
