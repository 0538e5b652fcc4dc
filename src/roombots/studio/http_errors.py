"""HTTP side of errors: every 4xx is ``{"error": "ONE LINE"}``, and a body size limit.

Status codes: 400 malformed JSON or a bad request, 404 unknown piece / robot / job / route,
409 a job file not written yet, 413 a body over the limit, 422 a document that fails
validation or that the planner refuses (its one-line reason).
"""

from __future__ import annotations

from typing import Any

from fastapi import FastAPI, Request
from fastapi.exceptions import RequestValidationError
from fastapi.responses import JSONResponse
from starlette.exceptions import HTTPException
from starlette.types import ASGIApp, Message, Receive, Scope, Send

from roombots.errors import RoombotsError
from roombots.fileformat import entry_path
from roombots.studio.errors import StudioError


def error_response(status: int, message: str) -> JSONResponse:
    """The JSON error document."""
    return JSONResponse({"error": message}, status_code=status)


def validation_line(exc: RequestValidationError) -> tuple[int, str]:
    """Status and one line for a request that fails validation (the first problem)."""
    first: dict[str, Any] = exc.errors()[0]
    loc = [p for p in first.get("loc", ()) if p != "body" and not str(p).startswith("function-")]
    if first.get("type") == "json_invalid":
        return 400, f"request body: not valid JSON ({first.get('ctx', {}).get('error', 'syntax error')})"
    message = {"extra_forbidden": "unknown key", "missing": "missing"}.get(first.get("type", ""),
                                                                           _plain(str(first.get("msg"))))
    return 422, f"request: {entry_path(loc)}: {message}"


def install(app: FastAPI) -> None:
    """Register the error handlers on ``app``."""

    @app.exception_handler(StudioError)
    async def _studio(_: Request, exc: StudioError) -> JSONResponse:
        return error_response(exc.status, str(exc))

    @app.exception_handler(RoombotsError)
    async def _roombots(_: Request, exc: RoombotsError) -> JSONResponse:
        return error_response(422, str(exc))

    @app.exception_handler(RequestValidationError)
    async def _invalid(_: Request, exc: RequestValidationError) -> JSONResponse:
        return error_response(*validation_line(exc))

    @app.exception_handler(HTTPException)
    async def _http(_: Request, exc: HTTPException) -> JSONResponse:
        return error_response(exc.status_code, str(exc.detail))


class BodyLimit:
    """ASGI middleware: a request body over ``limit`` bytes gets HTTP 413 without being read
    whole (refused by its Content-Length, or as soon as the streamed bytes pass the limit);
    a body within the limit is read first (at most ``limit`` bytes) and handed on."""

    def __init__(self, app: ASGIApp, limit: int) -> None:
        self.app = app
        self.limit = limit

    async def __call__(self, scope: Scope, receive: Receive, send: Send) -> None:
        if scope["type"] != "http":
            await self.app(scope, receive, send)
            return
        headers = dict(scope.get("headers") or [])
        length = headers.get(b"content-length")
        if length is not None and (not length.isdigit() or int(length) > self.limit):
            await self._refuse(scope, send)
            return
        messages: list[Message] = []
        seen = 0
        while True:
            message = await receive()
            messages.append(message)
            if message["type"] != "http.request":
                break
            seen += len(message.get("body", b""))
            if seen > self.limit:
                await self._refuse(scope, send)
                return
            if not message.get("more_body", False):
                break

        async def replay() -> Message:
            return messages.pop(0) if messages else await receive()

        await self.app(scope, replay, send)

    async def _refuse(self, scope: Scope, send: Send) -> None:
        response = error_response(413, f"request body: larger than {self.limit} bytes")
        await response(scope, _no_body, send)


async def _no_body() -> Message:
    return {"type": "http.request", "body": b"", "more_body": False}


def _plain(message: str) -> str:
    """A pydantic message without its ``Value error, `` prefix."""
    return message.removeprefix("Value error, ")
