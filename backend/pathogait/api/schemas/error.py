"""The body of every error response."""

from __future__ import annotations

from typing import Literal

from pydantic import BaseModel, Field


class FieldError(BaseModel):
    field: str = Field(description="dotted path into the body, or the query/path parameter's name")
    message: str


class ErrorOut(BaseModel):
    """The body of every error response."""

    ok: Literal[False] = False
    status: int = Field(description="the HTTP status code")
    error: str = Field(description="machine-readable code: invalid_input, overloaded, worker_died, not_found, ...")
    message: str
    errors: list[FieldError] = Field(description="the offending fields (empty if none)")
    id: str | None = Field(description="of a 500: the id under which the server logged the error")
