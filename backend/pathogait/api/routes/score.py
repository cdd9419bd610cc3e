"""A measured gait: POST /api/score (scored like a simulation) and the stored adults' cycles in its CSV format."""

from __future__ import annotations

from fastapi import APIRouter, Response
from starlette.concurrency import run_in_threadpool

from pathogait.api.deps import SettingsDep
from pathogait.api.errors import FieldHTTPException
from pathogait.api.export import columns_csv
from pathogait.api.routes.simulate import ERRORS
from pathogait.api.schemas.error import ErrorOut
from pathogait.api.schemas.measured import ScoreOut
from pathogait.api.schemas.requests import ScoreIn
from pathogait.api.services.dispatch import requested_norms
from pathogait.clinical.measured import score_measured, subject_columns
from pathogait.clinical.norms import load_norms
from pathogait.errors import PathogaitError

router = APIRouter(tags=["measured gait"])


@router.post("/score", response_model=ScoreOut, responses=ERRORS)
async def score(body: ScoreIn, settings: SettingsDep) -> dict:
    """GVS, sagittal GPS, percentile among the adults and phase deviations of a measured cycle; nothing stored."""
    measured = body.curves.to_core()
    reference = await requested_norms(body.reference, settings.data_dir, body.hip)
    return await run_in_threadpool(score_measured, measured, reference)


@router.get("/references/{ref_id}/subjects/{subject}.csv", responses={
    404: {"model": ErrorOut}, 200: {"content": {"text/csv": {}}, "description": "the subject's cycle in the measured-gait format"}})
async def subject_csv(ref_id: str, subject: str, settings: SettingsDep) -> Response:
    """One stored adult's averaged cycle (both sides) as a measured-gait CSV: an example file for "Add measured gait"."""
    try:
        reference = await run_in_threadpool(load_norms, ref_id, settings.data_dir)
        columns = subject_columns(reference, subject)
    except PathogaitError as exc:  # an unknown reference or subject in the path: not found
        raise FieldHTTPException(404, "ref_id" if exc.field == "reference" else exc.field, exc.detail) from None
    return Response(columns_csv(columns), media_type="text/csv",
                    headers={"Content-Disposition": f'attachment; filename="{ref_id}_{subject}.csv"'})
