"""Websockets: live validation of drafts, monitoring runs, ingest of outside streams, job progress.

- `/ws/models/{id}/live`: the editor sends drafts, the server answers with the checker's verdict.
- `/ws/runs/{name}`: watch a live run (format in backend/monitoring/frames.py).
- `/ws/ingest/{name}`: a source pushes a run (a command-line simulation, a robot program).
- `/ws/jobs/{id}`: a job's progress until it finishes.

Who may connect, and how a refusal looks: backend/api/connections.py.
"""

from __future__ import annotations

import asyncio
import time
from typing import Any

from fastapi import APIRouter, WebSocket, WebSocketDisconnect
from pydantic import ValidationError

from backend.api.connections import (
    Refused,
    authorize_model,
    close_quietly,
    in_db,
    open_connection,
    readable_job,
    reader_of,
    strict_json,
    until_disconnect,
    user_of,
)
from backend.api.deps import HubDep, JobsDep, SettingsDep
from backend.crud.revisions import head_of
from backend.drafts import Draft
from backend.jobs.service import snapshot
from backend.jobs.spec import TERMINAL
from backend.messages import IngestError, LiveCheck, LiveError, RunDescription
from backend.monitoring.frames import FrameError, parse_frames, robot_widths
from backend.monitoring.hub import MAX_BATCH, RunConflict, RunRefused

router = APIRouter()

# A source that keeps sending malformed messages is cut off after this many.
MAX_INGEST_ERRORS = 100


# --- live validation ----------------------------------------------------------------------------


@router.websocket("/ws/models/{model_id}/live")
async def live_validation(websocket: WebSocket, model_id: int, settings: SettingsDep) -> None:
    """Send `{"document": MODEL}` (the whole draft) or `{"processor": NAME, "code": TEXT}` (one
    processor's code against the last draft; the draft starts as the head revision), optionally
    with `"seq"`; each answer is `{"type": "check", "seq", "ok", "diagnostics", "schedule",
    "elapsed_ms"}` or `{"type": "error", "seq", "error", "loc"}`. Needs read access to the model."""

    def head(session):
        user = reader_of(websocket, session)
        model = authorize_model(websocket, session, user, model_id, "read")
        revision = head_of(session, model)
        return revision.document if revision is not None else None

    ok, document = await open_connection(websocket, head)
    if not ok:
        return
    draft = Draft(document, settings.limits)
    try:
        while True:
            message = await websocket.receive()
            if message["type"] == "websocket.disconnect":
                return
            start = time.perf_counter()
            seq, error = _apply_text(draft, message.get("text"), settings.limits.max_body_bytes)
            if error is not None:
                await websocket.send_json(LiveError(seq=seq, **error).model_dump(mode="json"))
                continue
            draft.seq += 1
            answer = await asyncio.to_thread(draft.check)
            elapsed = (time.perf_counter() - start) * 1000
            check = LiveCheck(
                seq=seq if seq is not None else draft.seq, **answer, elapsed_ms=round(elapsed, 3)
            )
            await websocket.send_json(check.model_dump(mode="json"))
    except WebSocketDisconnect:
        return


def _apply_text(draft: Draft, text: str | None, max_bytes: int) -> tuple[Any, dict[str, Any] | None]:
    """Apply one websocket message to the draft: (seq, None) when there is a draft to check, else
    (seq, the fields of a LiveError)."""
    if text is None or len(text) > max_bytes:
        return None, {"error": f"send JSON text messages of at most {max_bytes} bytes", "loc": []}
    try:
        seq, error = draft.apply(strict_json(text))
    except (ValueError, RecursionError) as exc:
        return None, {"error": f"not a JSON message: {exc}", "loc": []}
    if error is None and draft.document is None:
        error = {"error": "no draft yet: send {document: MODEL} first", "loc": []}
    return seq, error


# --- monitoring: watch a run --------------------------------------------------------------------


def _int_param(websocket: WebSocket, name: str, default: int, low: int, high: int) -> int:
    try:
        return max(low, min(high, int(websocket.query_params.get(name, default))))
    except ValueError:
        return default


@router.websocket("/ws/runs/{name}")
async def watch_run(websocket: WebSocket, name: str, hub: HubDep) -> None:
    """The monitor description, then batches of frames (backend/monitoring/frames.py), then the end.
    `?max_batch=N` (1..50) caps the frames per message for a client that wants them in small bites."""

    def allowed(session):
        user = reader_of(websocket, session)
        run = hub.get(name)
        if run is None or run.ended:
            raise Refused(404, f"no live run {name}")
        if run.model_id is not None:
            authorize_model(websocket, session, user, run.model_id, "read")
        return run

    ok, run = await open_connection(websocket, allowed)
    if not ok:
        return
    max_batch = _int_param(websocket, "max_batch", MAX_BATCH, 1, MAX_BATCH)
    subscriber = run.subscribe(hub.queue_frames)

    async def send_loop():
        while (message := await subscriber.next_message(max_batch)) is not None:
            await websocket.send_text(message)

    try:
        await until_disconnect(websocket, send_loop())
    finally:
        run.unsubscribe(subscriber)
        await close_quietly(websocket)


# --- monitoring: ingest -------------------------------------------------------------------------


@router.websocket("/ws/ingest/{name}")
async def ingest(websocket: WebSocket, name: str, hub: HubDep) -> None:
    """A source pushes a run: the monitor description first, then frames (backend/monitoring/frames.py).
    A signed-in user may push any new run; a simulation job pushes its own run with its key (`?key=`)."""
    key = websocket.query_params.get("key")

    def attach(session):
        signed_in = user_of(websocket, session) is not None
        try:
            return hub.attach(name, key=key, signed_in=signed_in)
        except RunConflict:
            raise Refused(409, f"run {name} already has a source") from None
        except RunRefused as exc:
            raise Refused(exc.status, exc.reason) from None

    ok, run = await open_connection(websocket, attach)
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
                    data = strict_json(text)
                except (ValueError, RecursionError) as exc:
                    raise FrameError(f"not a JSON message: {exc}") from None
                if run.description is None:
                    robot_widths(data)
                    try:
                        RunDescription.model_validate(data)
                    except ValidationError as exc:
                        first = exc.errors()[0]
                        where = ".".join(str(part) for part in first["loc"])
                        raise FrameError(f"description.{where}: {first['msg']}") from None
                    run.describe(data)
                    continue
                for frame in parse_frames(data, run.widths, text):
                    run.publish(frame)
            except FrameError as exc:
                errors += 1
                if errors > MAX_INGEST_ERRORS:
                    await websocket.close(code=1008, reason="too many malformed messages")
                    return
                await websocket.send_json(IngestError(error=str(exc)).model_dump(mode="json"))
    except WebSocketDisconnect:
        return
    finally:
        hub.close(run)


# --- job progress -------------------------------------------------------------------------------


@router.websocket("/ws/jobs/{job_id}")
async def watch_job(websocket: WebSocket, job_id: int, jobs: JobsDep) -> None:
    """The job's state now, then each change (`{id, state, progress, message, error}`) until it
    has succeeded, failed or been cancelled; then the server closes."""
    events = jobs.events
    watch = None

    def current(session):
        return snapshot(readable_job(websocket, session, reader_of(websocket, session), job_id))

    await websocket.accept()
    watch = events.watch(job_id)  # before reading the row, so that no change falls in between
    try:
        try:
            state = await in_db(websocket, current)
        except Refused as refused:
            await websocket.close(code=refused.code, reason=refused.reason)
            return

        async def send_loop():
            event = state
            await websocket.send_json(event)
            while event["state"] not in TERMINAL:
                event = await watch.next()
                await websocket.send_json(event)

        await until_disconnect(websocket, send_loop())
    finally:
        watch.close()
        await close_quietly(websocket)
