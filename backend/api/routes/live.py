"""Websockets: live validation of drafts, monitoring runs, ingest of outside streams, job progress.

- `/ws/models/{id}/live`: the editor sends drafts, the server answers with the checker's verdict.
- `/ws/runs/{name}`: watch a live run (format in backend/monitoring/frames.py).
- `/ws/ingest/{name}`: a source pushes a run (a command-line simulation, a robot program).
- `/ws/jobs/{id}`: a job's progress until it finishes.

Authentication is the REST API's: the session cookie or `Authorization: Bearer TOKEN`. A refused
connection is accepted and closed with code 4000 + the HTTP status (4401, 4403, 4404, 4409) and the
reason, so that a client can tell why.
"""

from __future__ import annotations

import asyncio
import contextlib
import json
import time
from collections.abc import Awaitable, Callable
from typing import Any

from fastapi import APIRouter, HTTPException, WebSocket, WebSocketDisconnect
from fastapi.security import HTTPAuthorizationCredentials

from backend.api.deps import get_optional_user
from backend.api.permissions import authorize
from backend.api.routes.jobs import get_hub, get_jobs, readable_job
from backend.checking import CHECKER_CRASH
from backend.core.db import Database
from backend.crud.revisions import head_of
from backend.documents import DocumentError, enforce_limits
from backend.jobs.service import TERMINAL, snapshot
from backend.models import Model, User
from backend.monitoring.frames import FrameError, parse_frames, robot_widths
from backend.monitoring.hub import MAX_BATCH, RunConflict

router = APIRouter()

# A source that keeps sending malformed messages is cut off after this many.
MAX_INGEST_ERRORS = 100


class Refused(Exception):
    def __init__(self, status: int, reason: str):
        super().__init__(reason)
        self.code, self.reason = 4000 + status, reason[:120]  # a close reason is at most 123 bytes


def _user(websocket: WebSocket, session) -> User | None:
    header = websocket.headers.get("authorization", "")
    scheme, _, credentials = header.partition(" ")
    bearer = None
    if scheme.lower() == "bearer" and credentials:
        bearer = HTTPAuthorizationCredentials(scheme="Bearer", credentials=credentials.strip())
    try:
        return get_optional_user(websocket, session, bearer, None)  # type: ignore[arg-type]
    except HTTPException as exc:
        raise Refused(exc.status_code, str(exc.detail)) from None


def _reader(websocket: WebSocket, session) -> User | None:
    user = _user(websocket, session)
    if user is None and not websocket.app.state.settings.allow_anonymous_read:
        raise Refused(401, "sign in (POST /api/auth/login) or send an API token")
    return user


def _authorize(session, user: User | None, model_id: int, capability: str, anonymous: bool) -> Model:
    try:
        model, _role = authorize(session, user, model_id, capability, anonymous_read=anonymous)  # type: ignore[arg-type]
    except HTTPException as exc:
        raise Refused(exc.status_code, str(exc.detail)) from None
    return model


async def _in_db(websocket: WebSocket, work: Callable[[Any], Any]) -> Any:
    """Run `work(session)` in a worker thread (the ORM is synchronous)."""
    db: Database = websocket.app.state.db

    def run():
        with db.session() as session:
            return work(session)

    return await asyncio.to_thread(run)


async def _open(websocket: WebSocket, work: Callable[[Any], Any]) -> tuple[bool, Any]:
    """Accept, then authorize with `work(session)`; on Refused close with its code."""
    await websocket.accept()
    try:
        return True, await _in_db(websocket, work)
    except Refused as refused:
        await websocket.close(code=refused.code, reason=refused.reason)
        return False, None


async def _until_disconnect(websocket: WebSocket, send_loop: Awaitable[None]) -> None:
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


async def _close(websocket: WebSocket) -> None:
    with contextlib.suppress(Exception):
        await websocket.close()


# --- live validation ----------------------------------------------------------------------------


def _no_constants(name: str):
    raise ValueError(f"{name} is not JSON")


class Draft:
    """The draft of one editor connection and its own Checker, which remembers the last draft so
    that a one-processor edit re-checks only that processor (Checker.edit_code)."""

    def __init__(self, document: dict[str, Any] | None, limits):
        from codegen.check import Checker

        self.document, self.limits, self.checker, self.seq = document, limits, Checker(), 0
        self.edit: tuple[str, str] | None = None  # the processor edit to check next, if any

    def apply(self, text: str) -> tuple[Any, dict[str, Any] | None]:
        """(seq, None) with the draft updated, or (seq, an error frame's fields)."""
        self.edit = None
        try:
            message = json.loads(text, parse_constant=_no_constants)
        except ValueError as exc:
            return None, {"error": f"not a JSON message: {exc}", "loc": []}
        if not isinstance(message, dict):
            return None, {"error": "a message is a JSON object: {document} or {processor, code}", "loc": []}
        seq = message.get("seq")
        if "document" in message:
            document = message["document"]
            try:
                enforce_limits(document, self.limits, ["document"])
            except DocumentError as exc:
                return seq, {"error": exc.message, "loc": exc.loc}
            self.document = document
            return seq, None
        if "processor" in message or "code" in message:
            name, code = message.get("processor"), message.get("code")
            if not isinstance(name, str):
                return seq, {"error": "processor must be a processor's name (a string)", "loc": ["processor"]}
            if not isinstance(code, str):
                return seq, {"error": "code must be the processor's new code (a string)", "loc": ["code"]}
            if len(code) > self.limits.max_code_chars:
                return seq, {
                    "error": f"code longer than {self.limits.max_code_chars} characters",
                    "loc": ["code"],
                }
            processors = (self.document or {}).get("processors")
            target = next(
                (p for p in processors or [] if isinstance(p, dict) and p.get("name") == name),
                None,
            )
            if target is None:
                return seq, {"error": f"no processor {name!r} in the draft", "loc": ["processor"]}
            target["code"] = code
            self.edit = (name, code)
            return seq, None
        return seq, {"error": "expected {document: MODEL} or {processor: NAME, code: TEXT}", "loc": []}

    def check(self) -> dict[str, Any]:
        try:
            result = self.checker.edit_code(*self.edit) if self.edit else None
            if result is None:  # a whole draft, or an edit the checker cannot apply to its last one
                result = self.checker.check(self.document)
            return result.to_json()
        except Exception as exc:  # a checker bug must not close the editor's connection
            return {
                "ok": False,
                "diagnostics": [
                    {
                        "severity": "error",
                        "code": CHECKER_CRASH,
                        "message": f"the checker failed: {type(exc).__name__}: {exc}",
                        "processor": None,
                        "state": None,
                        "line": None,
                        "column": None,
                    }
                ],
                "schedule": [],
            }


@router.websocket("/ws/models/{model_id}/live")
async def live_validation(websocket: WebSocket, model_id: int) -> None:
    """Send `{"document": MODEL}` (the whole draft) or `{"processor": NAME, "code": TEXT}` (one
    processor's code against the last draft; the draft starts as the head revision), optionally
    with `"seq"`; each answer is `{"type": "check", "seq", "ok", "diagnostics", "schedule",
    "elapsed_ms"}` or `{"type": "error", "seq", "error", "loc"}`. Needs read access to the model."""
    settings = websocket.app.state.settings

    def head(session):
        user = _reader(websocket, session)
        model = _authorize(session, user, model_id, "read", settings.allow_anonymous_read)
        revision = head_of(session, model)
        return revision.document if revision is not None else None

    ok, document = await _open(websocket, head)
    if not ok:
        return
    draft = Draft(document, settings.limits)
    try:
        while True:
            message = await websocket.receive()
            if message["type"] == "websocket.disconnect":
                return
            start = time.perf_counter()
            text = message.get("text")
            if text is None or len(text) > settings.limits.max_body_bytes:
                seq, error = (
                    None,
                    {
                        "error": f"send JSON text messages of at most {settings.limits.max_body_bytes} bytes",
                        "loc": [],
                    },
                )
            else:
                seq, error = draft.apply(text)
            if error is None and draft.document is None:
                error = {"error": "no draft yet: send {document: MODEL} first", "loc": []}
            if error is not None:
                await websocket.send_json({"type": "error", "seq": seq, **error})
                continue
            draft.seq += 1
            answer = await asyncio.to_thread(draft.check)
            elapsed = (time.perf_counter() - start) * 1000
            await websocket.send_json(
                {
                    "type": "check",
                    "seq": seq if seq is not None else draft.seq,
                    **answer,
                    "elapsed_ms": round(elapsed, 3),
                }
            )
    except WebSocketDisconnect:
        return


# --- monitoring: watch a run --------------------------------------------------------------------


def _int_param(websocket: WebSocket, name: str, default: int, low: int, high: int) -> int:
    try:
        return max(low, min(high, int(websocket.query_params.get(name, default))))
    except ValueError:
        return default


@router.websocket("/ws/runs/{name}")
async def watch_run(websocket: WebSocket, name: str) -> None:
    """The monitor description, then batches of frames (backend/monitoring/frames.py), then the end.
    `?max_batch=N` (1..50) caps the frames per message for a client that wants them in small bites."""
    hub = get_hub(websocket.app)
    settings = websocket.app.state.settings

    def allowed(session):
        user = _reader(websocket, session)
        run = hub.get(name)
        if run is None or run.ended:
            raise Refused(404, f"no live run {name}")
        if run.model_id is not None:
            _authorize(session, user, run.model_id, "read", settings.allow_anonymous_read)
        return run

    ok, run = await _open(websocket, allowed)
    if not ok:
        return
    max_batch = _int_param(websocket, "max_batch", MAX_BATCH, 1, MAX_BATCH)
    subscriber = run.subscribe(hub.queue_frames)

    async def send_loop():
        while (message := await subscriber.next_message(max_batch)) is not None:
            await websocket.send_text(message)

    try:
        await _until_disconnect(websocket, send_loop())
    finally:
        run.unsubscribe(subscriber)
        await _close(websocket)


# --- monitoring: ingest -------------------------------------------------------------------------


@router.websocket("/ws/ingest/{name}")
async def ingest(websocket: WebSocket, name: str) -> None:
    """A source pushes a run: the monitor description first, then frames (backend/monitoring/frames.py).
    A signed-in user may push any new run; a simulation job pushes its own run with its key (`?key=`)."""
    hub = get_hub(websocket.app)
    key = websocket.query_params.get("key")

    def attach(session):
        run = hub.get(name)
        if run is not None and run.key is not None:
            if key != run.key:
                raise Refused(403, f"run {name} belongs to a job; its key is wrong")
        else:
            if _user(websocket, session) is None:
                raise Refused(401, "sign in or send an API token to push a run")
        if run is not None and run.key is not None and not run.attached and not run.ended:
            run.attached = True
            return run
        try:
            run = hub.open(name, source="ingest")
        except RunConflict:
            raise Refused(409, f"run {name} already has a source") from None
        run.attached = True
        return run

    ok, run = await _open(websocket, attach)
    if not ok:
        return
    errors = 0
    try:
        while True:
            message = await websocket.receive()
            if message["type"] == "websocket.disconnect":
                return
            try:
                text = message.get("text")
                if text is None:
                    raise FrameError("send JSON text messages")
                try:
                    data = json.loads(text, parse_constant=_no_constants)
                except ValueError as exc:
                    raise FrameError(f"not a JSON message: {exc}") from None
                if run.description is None:
                    robot_widths(data)
                    run.describe(data)
                    continue
                for frame in parse_frames(data, run.widths, text):
                    run.publish(frame)
            except FrameError as exc:
                errors += 1
                if errors > MAX_INGEST_ERRORS:
                    await websocket.close(code=1008, reason="too many malformed messages")
                    return
                await websocket.send_json({"type": "error", "error": str(exc)})
    except WebSocketDisconnect:
        return
    finally:
        hub.close(run)


# --- job progress -------------------------------------------------------------------------------


@router.websocket("/ws/jobs/{job_id}")
async def watch_job(websocket: WebSocket, job_id: int) -> None:
    """The job's state now, then each change (`{id, state, progress, message, error}`) until it
    has succeeded or failed; then the server closes."""
    settings = websocket.app.state.settings
    events = get_jobs(websocket.app).events
    watch = None

    def current(session):
        user = _reader(websocket, session)
        try:
            job = readable_job(session, user, job_id, settings.allow_anonymous_read)
        except HTTPException as exc:
            raise Refused(exc.status_code, str(exc.detail)) from None
        return snapshot(job)

    await websocket.accept()
    watch = events.watch(job_id)  # before reading the row, so that no change falls in between
    try:
        try:
            state = await _in_db(websocket, current)
        except Refused as refused:
            await websocket.close(code=refused.code, reason=refused.reason)
            return

        async def send_loop():
            event = state
            await websocket.send_json(event)
            while event["state"] not in TERMINAL:
                event = await watch.next()
                await websocket.send_json(event)

        await _until_disconnect(websocket, send_loop())
    finally:
        watch.close()
        await _close(websocket)
