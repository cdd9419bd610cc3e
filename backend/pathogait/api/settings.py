"""Server settings: one pydantic-settings object read from ``PATHOGAIT_*`` environment variables.

Every field is documented in README, "REST API" (a test checks it). ``None`` means "derived": workers =
the machine's cores, data and frontend folders = those shipped with the package
(:func:`pathogait.resources.shipped_folder`).
"""

from __future__ import annotations

import os
from pathlib import Path
from typing import Annotated

from pydantic import Field, field_validator
from pydantic_settings import BaseSettings, NoDecode, SettingsConfigDict

from pathogait.resources import shipped_folder

ENV_PREFIX = "PATHOGAIT_"


class Settings(BaseSettings):
    """Host, port, pool, limits, cache, CORS and folders of one server."""

    model_config = SettingsConfigDict(env_prefix=ENV_PREFIX, extra="ignore")

    host: str = Field("127.0.0.1", description="bind address")
    port: int = Field(8000, ge=0, le=65535, description="TCP port (0 = any free port)")
    workers: int | None = Field(None, ge=1, le=256, description="simulation worker processes (default: cores)")
    queue_size: int = Field(16, ge=0, le=10_000,
                            description="requests allowed to wait for a worker beyond those running; more → 503")
    sim_timeout_s: float = Field(120.0, gt=0, le=86_400, description="wall-clock limit of one simulation (s)")
    retry_after_s: int = Field(5, ge=1, le=3600, description="Retry-After of a 503 (s)")
    cache_size: int = Field(256, ge=0, le=100_000, description="results kept in the LRU cache (0 = off)")
    max_body_bytes: int = Field(65_536, ge=1024, le=16 * 2**20, description="largest accepted request body")
    cors_origins: Annotated[list[str], NoDecode] = Field(
        default_factory=list, description="origins allowed cross-origin (comma-separated; default none)")
    data_dir: Path | None = Field(None, description="folder holding reference/ (default: shipped with the package)")
    frontend_dir: Path | None = Field(None,
                                      description="the dashboard's static files (default: shipped with the package)")

    @field_validator("cors_origins", mode="before")
    @classmethod
    def _split_origins(cls, value):
        if isinstance(value, str):
            return [origin.strip() for origin in value.split(",") if origin.strip()]
        return value

    @property
    def worker_count(self) -> int:
        return self.workers or os.cpu_count() or 1

    @property
    def frontend_path(self) -> Path:
        return Path(self.frontend_dir).resolve() if self.frontend_dir else shipped_folder("frontend")
