"""Assertions shared by the API tests: the one error body, and that a 422 names a field its request has."""

from __future__ import annotations

import json

ERROR_KEYS = {"ok", "status", "error", "message", "errors", "id"}


def assert_error(r, status: int, field: str | None = None) -> dict:
    """The pinned error body: ok false, the status repeated, a code, a message, the fields named; a 422's fields
    are in its request (:func:`assert_fields_in_request`); only a 500 has an id, which its message repeats."""
    body = r.json()
    assert r.status_code == status and set(body) == ERROR_KEYS, (r.status_code, body)
    assert body["ok"] is False and body["status"] == status and isinstance(body["error"], str) and body["message"]
    if field is not None:
        assert field in [e["field"] for e in body["errors"]] and field in body["message"], body
    if status == 422:
        assert body["errors"], body
        assert_fields_in_request(body, r.request.content, r.request.url.params)
    if status == 500:
        assert isinstance(body["id"], str) and body["id"] in body["message"], body
    else:
        assert body["id"] is None, body
    return body


def assert_fields_in_request(body: dict, content: bytes | None, params) -> None:
    """Every field of the 422 ``body`` is ``body``, one of the request's query ``params`` or a path into its JSON
    ``content`` (whose last step may be absent only for a missing required field)."""
    try:
        sent = json.loads(content) if content else None
    except ValueError:
        sent = None
    for error in body["errors"]:
        field = error["field"]
        if field == "body" or field in params:
            continue
        missing_ok = error["message"] == "Field required"
        assert _resolves(sent, field.split("."), missing_ok), f"{field!r} is not in the request {sent!r}"


def _resolves(node, parts: list[str], missing_ok: bool) -> bool:
    """Whether ``parts`` (a dotted path split at every dot; keys may contain dots) leads into ``node``."""
    if not parts:
        return True
    for k in range(1, len(parts) + 1):
        key = ".".join(parts[:k])
        if isinstance(node, dict) and key in node and _resolves(node[key], parts[k:], missing_ok):
            return True
        if isinstance(node, list) and key.isdigit() and int(key) < len(node) and _resolves(
                node[int(key)], parts[k:], missing_ok):
            return True
    return missing_ok and isinstance(node, dict) and len(parts) == 1
