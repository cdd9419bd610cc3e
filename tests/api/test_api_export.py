"""The CSV export's human reference columns against the reference endpoint itself."""

from __future__ import annotations

import csv
import io

import pytest

from pathogait.clinical.cycle import ANGLES, MOMENTS

#: Four steps (other tests' three-step walk must stay a cache miss for them in the shared client).
WALKS = {"max_steps": 4}
MODEL_MASS_KG = 40.0  # paper Table 1: human moments (N m/kg) are scaled by it


@pytest.mark.parametrize("reference", ["fukuchi2018-adults", "schwartz2008-children-free"])
def test_csv_carries_the_human_mean_and_sd_of_every_curve(client, reference):
    r = client.post("/api/simulate", params={"format": "csv"}, json={**WALKS, "reference": reference})
    assert r.status_code == 200
    rows = list(csv.DictReader(io.StringIO(r.text)))
    ref = client.get(f"/api/references/{reference}").json()["curves"]
    for key in ANGLES + MOMENTS:
        quantity, joint = ("angle" if key in ANGLES else "moment"), key.split("_")[0]
        scale = MODEL_MASS_KG if quantity == "moment" else 1.0
        for stat in ("mean", "sd"):
            column = [row[f"human_{stat}_{key}"] for row in rows]
            expected = ref[quantity][joint][stat]
            assert len(column) == 101
            for cell, value in zip(column, expected):
                if value is None:
                    assert cell == ""
                else:
                    assert float(cell) == pytest.approx(value * scale, rel=1e-9, abs=1e-9)
