"""What every response part shares: the strict base model and the statuses of a simulation."""

from __future__ import annotations

from pydantic import BaseModel, ConfigDict

from pathogait.engine.results import Status

#: Statuses of a simulation: the simulator's, and the server's wall-clock limit.
TIMEOUT = "timeout"
STATUSES = tuple(s.value for s in Status) + (TIMEOUT,)


class StrictOut(BaseModel):
    """A response part: every key declared (an undeclared one fails validation)."""

    model_config = ConfigDict(extra="forbid")
