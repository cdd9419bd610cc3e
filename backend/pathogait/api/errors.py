"""One JSON error body for every error, and the handlers that map exceptions to it.

Shape (pinned by a test, declared as :class:`~pathogait.api.schemas.error.ErrorOut`)::

    {"ok": false, "status": 422, "error": "invalid_input", "message": "gait.speed: ...",
     "errors": [{"field": "gait.speed", "message": "..."}], "id": null}

The taxonomy: only request validation fails a request with 422 (pydantic's, and :class:`InputError`), naming
fields the request has (dotted paths into the body, ``body`` itself, or the query/path parameter's name);
an overloaded pool or a dead worker is a 503 with Retry-After; anything else is a bug: a 500 whose ``id`` is
also in the server log with the traceback. ``errors`` is empty for errors that concern no field.
"""

from __future__ import annotations

import logging
import uuid
from http import HTTPStatus

from fastapi import FastAPI, Request
from fastapi.exceptions import RequestValidationError
from fastapi.responses import JSONResponse
from starlette.exceptions import HTTPException

from pathogait.api.services.pool import PoolFull, WorkerDied, WorkerError
from pathogait.errors import InputError

log = logging.getLogger("pathogait.api")


class FieldHTTPException(HTTPException):
    """An HTTP error about one field (raised in the web layer only)."""

    def __init__(self, status_code: int, field: str, message: str):
        super().__init__(status_code, message)
        self.field = field


def error_response(status: int, message: str, errors: list[dict] = (), headers: dict | None = None,
                   code: str | None = None, error_id: str | None = None) -> JSONResponse:
    code = code or HTTPStatus(status).phrase.lower().replace(" ", "_").replace("-", "_")
    body = {"ok": False, "status": status, "error": code, "message": message, "errors": list(errors),
            "id": error_id}
    return JSONResponse(body, status_code=status, headers=headers)


def field_errors(errors: list[dict], status: int = 422) -> JSONResponse:
    """The error response naming each ``{"field", "message"}`` of ``errors``."""
    message = "; ".join(f"{e['field']}: {e['message']}" for e in errors[:5])
    return error_response(status, message, errors, code="invalid_input" if status == 422 else None)


def _location(loc: tuple) -> str:
    """``("body", "gait", "speed")`` → ``gait.speed``; a query or path parameter keeps its name."""
    parts = [str(p) for p in loc[1:]] if loc and loc[0] in ("body", "query", "path", "header") else list(map(str, loc))
    return ".".join(parts) or (str(loc[0]) if loc else "body")


def _validation(request: Request, exc: RequestValidationError) -> JSONResponse:
    errors = []
    for e in exc.errors():
        message = e["msg"].removeprefix("Value error, ")
        if e["type"] == "json_invalid":
            errors.append({"field": "body", "message": f"invalid JSON: {e.get('ctx', {}).get('error', message)}"})
        else:
            errors.append({"field": _location(tuple(e["loc"])), "message": message})
    return field_errors(errors)


def _input(request: Request, exc: InputError) -> JSONResponse:
    return field_errors([{"field": exc.field, "message": exc.detail}])


def _http(request: Request, exc: HTTPException) -> JSONResponse:
    if isinstance(exc, FieldHTTPException):
        return field_errors([{"field": exc.field, "message": exc.detail}], exc.status_code)
    return error_response(exc.status_code, str(exc.detail), headers=getattr(exc, "headers", None))


def _unavailable(request: Request, exc: Exception) -> JSONResponse:
    retry = str(request.app.state.settings.retry_after_s)
    code = "overloaded" if isinstance(exc, PoolFull) else "worker_died"
    text = ("every simulation worker is busy and the queue is full; retry later" if isinstance(exc, PoolFull)
            else f"the simulation worker died ({exc}); it was replaced, retry")
    return error_response(503, text, headers={"Retry-After": retry}, code=code)


def _internal(request: Request, exc: Exception) -> JSONResponse:
    """A bug: logged with an id (and the worker's traceback, if it came from a worker) that the body repeats."""
    error_id = uuid.uuid4().hex[:12]
    where = f"\n{exc.args[0]}" if isinstance(exc, WorkerError) and exc.args else ""
    log.error("internal error %s on %s %s: %r%s", error_id, request.method, request.url.path, exc, where,
              exc_info=exc)
    return error_response(500, f"internal server error (id {error_id}, logged)", code="internal_error",
                          error_id=error_id)


def install(app: FastAPI) -> None:
    """Register the handlers on ``app``."""
    app.add_exception_handler(RequestValidationError, _validation)
    app.add_exception_handler(InputError, _input)
    app.add_exception_handler(HTTPException, _http)
    app.add_exception_handler(PoolFull, _unavailable)
    app.add_exception_handler(WorkerDied, _unavailable)
    app.add_exception_handler(Exception, _internal)
