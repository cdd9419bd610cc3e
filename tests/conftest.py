"""Shared fixtures: a TestClient on the API (one worker pool for the session) and a factory for others."""

from __future__ import annotations

import contextlib
import functools
import warnings

import pytest

from pathogait.api.app import create_app
from pathogait.api.settings import Settings

with warnings.catch_warnings():  # starlette warns that its TestClient will move to another httpx package
    warnings.simplefilter("ignore")
    from fastapi.testclient import TestClient

@contextlib.contextmanager
def api_client(tmp_path, **settings):
    """A TestClient whose app has ``settings`` (no dashboard folder unless given; one worker by default)."""
    settings = {"workers": 1, "frontend_dir": tmp_path / "no-frontend", **settings}
    with TestClient(create_app(Settings(**settings)), raise_server_exceptions=False) as client:
        yield client


@pytest.fixture(scope="session")
def make_client(tmp_path_factory):
    """``make_client(**settings)``: a context manager giving a TestClient on an app with those settings."""
    return functools.partial(api_client, tmp_path_factory.mktemp("apps"))


@pytest.fixture(scope="session")
def client(tmp_path_factory):
    """The API with two workers, shared by the tests that only send requests."""
    with api_client(tmp_path_factory.mktemp("api"), workers=2, cache_size=32) as c:
        yield c
