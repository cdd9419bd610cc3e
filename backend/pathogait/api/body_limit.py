"""ASGI middleware rejecting request bodies larger than a limit with the 422 error body (field ``body``)."""

from __future__ import annotations

from pathogait.api.errors import FieldHTTPException, field_errors


class BodyLimit:
    """Refuse a declared Content-Length above ``max_bytes`` at once, a longer streamed body when it is read."""

    def __init__(self, app, max_bytes: int):
        self.app, self.max_bytes = app, max_bytes

    def _message(self) -> str:
        return f"the request body exceeds {self.max_bytes} bytes"

    async def __call__(self, scope, receive, send):
        if scope["type"] != "http":
            return await self.app(scope, receive, send)
        declared = dict(scope["headers"]).get(b"content-length")
        if declared is not None and (not declared.isdigit() or int(declared) > self.max_bytes):
            return await field_errors([{"field": "body", "message": self._message()}])(scope, receive, send)
        received = 0

        async def limited():
            nonlocal received
            message = await receive()
            received += len(message.get("body", b""))
            if received > self.max_bytes:
                raise FieldHTTPException(422, "body", self._message())
            return message

        await self.app(scope, limited, send)
