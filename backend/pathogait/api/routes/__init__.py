"""The API's routes, one module per resource, gathered under ``/api``."""

from fastapi import APIRouter

from pathogait.api.routes import atlas, fit, meta, score, simulate, sweep

api_router = APIRouter(prefix="/api")
for module in (meta, simulate, sweep, atlas, score, fit):
    api_router.include_router(module.router)
