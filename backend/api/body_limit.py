"""ASGI middleware that refuses request bodies above a size limit with 413, before the app reads them.

A declared Content-Length is checked up front; a chunked body is counted as it arrives.
"""

from __future__ import annotations

import json
from typing import Any

from fastapi import HTTPException


class BodyTooLarge(HTTPException):
    """Raised from `receive`; an HTTPException, so that FastAPI's body parsing passes it through
    (FastAPI's subclass of Starlette's, whose `detail` may be a list as in a validation error)."""

    def __init__(self, max_bytes: int):
        super().__init__(413, [_detail(max_bytes)])


def _detail(max_bytes: int) -> dict[str, Any]:
    return {
        "loc": ["body"],
        "msg": f"request body larger than the limit of {max_bytes} bytes",
        "type": "too_large",
    }


class BodyLimitMiddleware:
    def __init__(self, app, max_bytes: int):
        self.app = app
        self.max_bytes = max_bytes

    async def __call__(self, scope, receive, send):
        if scope["type"] != "http":
            await self.app(scope, receive, send)
            return
        for key, value in scope.get("headers", []):
            if key == b"content-length":
                try:
                    declared = int(value)
                except ValueError:
                    declared = 0
                if declared > self.max_bytes:
                    await self._refuse(send)
                    return
        received = 0
        started = False

        async def counting_receive():
            nonlocal received
            message = await receive()
            if message["type"] == "http.request":
                received += len(message.get("body", b""))
                if received > self.max_bytes:
                    raise BodyTooLarge(self.max_bytes)
            return message

        async def tracking_send(message):
            nonlocal started
            if message["type"] == "http.response.start":
                started = True
            await send(message)

        try:
            await self.app(scope, counting_receive, tracking_send)
        except BodyTooLarge:
            if not started:
                await self._refuse(send)

    async def _refuse(self, send):
        body = json.dumps({"detail": [_detail(self.max_bytes)]}).encode()
        await send(
            {
                "type": "http.response.start",
                "status": 413,
                "headers": [
                    (b"content-type", b"application/json"),
                    (b"content-length", str(len(body)).encode()),
                ],
            }
        )
        await send({"type": "http.response.body", "body": body})
