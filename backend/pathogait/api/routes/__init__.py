"""The API's routes, one module per resource, gathered under ``/api``."""

from fastapi import APIRouter

from pathogait.api.routes import atlas, fit, meta, score, simulate, sweep
from pathogait.api.schemas.error import ErrorOut

#: Any route can meet a bug: a 500 whose id is in the server log.
api_router = APIRouter(prefix="/api", responses={500: {"model": ErrorOut, "description": "a bug (id logged)"}})
for module in (meta, simulate, sweep, atlas, score, fit):
    api_router.include_router(module.router)
