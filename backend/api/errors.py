"""Exception handlers: bad input answers 4xx with the field named, never 500.

Validation errors keep FastAPI's shape (`{"detail": [{"loc", "msg", "type"}]}`) so that a client
handles every refusal of a field the same way, whether pydantic or a service limit found it.
"""

from __future__ import annotations

import logging
from collections.abc import Awaitable, Callable
from typing import TypeVar, cast

from fastapi import FastAPI, Request
from fastapi.exception_handlers import http_exception_handler
from fastapi.responses import JSONResponse
from sqlalchemy.exc import DataError, IntegrityError
from starlette.exceptions import HTTPException
from starlette.responses import Response

from backend.documents import DocumentError

logger = logging.getLogger(__name__)

E = TypeVar("E", bound=Exception)


def field_error(
    loc: list[str | int], message: str, kind: str = "value_error", status_code: int = 422
) -> JSONResponse:
    return JSONResponse({"detail": [{"loc": loc, "msg": message, "type": kind}]}, status_code=status_code)


async def _document_error(_request: Request, exc: DocumentError) -> JSONResponse:
    kind = "too_large" if exc.status == 413 else "value_error"
    return field_error(exc.loc, exc.message, kind, exc.status)


async def _integrity_error(_request: Request, exc: IntegrityError) -> JSONResponse:
    logger.info("integrity error: %s", exc.orig)
    return JSONResponse({"detail": "conflicts with stored data (a name already taken?)"}, status_code=409)


async def _data_error(_request: Request, exc: DataError) -> JSONResponse:
    logger.info("data error: %s", exc.orig)
    return JSONResponse({"detail": "a value cannot be stored (out of range or invalid)"}, status_code=422)


async def _overflow_error(_request: Request, _exc: OverflowError) -> JSONResponse:
    # SQLite integers are 64-bit; a larger id in a path or body cannot name anything.
    return JSONResponse({"detail": "a number is out of range"}, status_code=422)


async def _recursion_error(_request: Request, _exc: RecursionError) -> JSONResponse:
    return field_error(["body"], "nested too deeply")


async def _http_exception(request: Request, exc: HTTPException) -> Response:
    # FastAPI answers 400 "error parsing the body" for any parser failure; JSON nested deeper than
    # Python's recursion limit deserves the same answer as a document over the depth limit.
    if exc.status_code == 400 and isinstance(exc.__cause__, RecursionError):
        return field_error(["body"], "nested too deeply")
    return await http_exception_handler(request, exc)


def _handle(app: FastAPI, kind: type[E], handler: Callable[[Request, E], Awaitable[Response]]) -> None:
    """Register `handler` for exceptions of `kind`, typed so that the two must agree."""
    # Starlette types every handler as taking any Exception, though it only calls one with the class
    # it was registered for; the cast says no more than that.
    app.add_exception_handler(kind, cast(Callable[[Request, Exception], Awaitable[Response]], handler))


def install(app: FastAPI) -> None:
    _handle(app, DocumentError, _document_error)
    _handle(app, IntegrityError, _integrity_error)
    _handle(app, DataError, _data_error)
    _handle(app, RecursionError, _recursion_error)
    _handle(app, OverflowError, _overflow_error)
    _handle(app, HTTPException, _http_exception)
