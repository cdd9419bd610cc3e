"""Norms data: the build reproduces data/reference/, the loader's shapes, units, ids and checks."""

import subprocess
import sys
from pathlib import Path

import numpy as np
import pandas as pd
import pytest

from pathogait.clinical.norms import PERCENT, list_norms, load_norms, loaded, read_curves
from pathogait.errors import PathogaitError

ROOT = Path(__file__).resolve().parents[1]
REFERENCE = ROOT / "data" / "reference"
SOURCE = ROOT.parent / "shared" / "normative"
ADULTS = "fukuchi2018-adults"
CHILD_IDS = [f"schwartz2008-children-{c}" for c in ("very_slow", "slow", "free", "fast", "very_fast")] + [
    f"pinzone2014-children-centre_{c}" for c in ("one", "two")]
JOINTS = ("hip", "knee", "ankle")


@pytest.fixture(scope="module")
def rebuilt(tmp_path_factory):
    """data/reference/ built afresh from ../shared/normative into a temporary folder."""
    if not SOURCE.is_dir():
        pytest.skip(f"shared normative data not found at {SOURCE} (expected beside the repository)")
    out = tmp_path_factory.mktemp("data") / "reference"
    run = subprocess.run([sys.executable, str(ROOT / "scripts" / "build_reference.py"), "--source", str(SOURCE),
                          "--out", str(out)], capture_output=True, text=True)
    assert run.returncode == 0, run.stderr
    return out, run.stdout


@pytest.fixture(scope="module")
def subjects():
    return pd.read_csv(REFERENCE / "fukuchi2018_adults_subjects.csv")


def test_build_reproduces_committed_files(rebuilt):
    out, _ = rebuilt
    assert sorted(p.name for p in out.iterdir()) == sorted(p.name for p in REFERENCE.iterdir())
    for path in REFERENCE.iterdir():
        committed, fresh = pd.read_csv(path), pd.read_csv(out / path.name)
        assert list(committed.columns) == list(fresh.columns), path.name
        for column in committed.columns:
            a, b = committed[column], fresh[column]
            if pd.api.types.is_float_dtype(a):  # derived floats: equal up to the last bits
                np.testing.assert_allclose(a, b, rtol=1e-12, atol=1e-12, err_msg=f"{path.name}:{column}")
            else:
                assert a.equals(b), f"{path.name}:{column}"


def test_build_prints_pelvis_sign_check(rebuilt):
    assert "PelvisAngleZ + = anterior: thigh at contact" in rebuilt[1]


def test_copied_values_equal_source():
    if not SOURCE.is_dir():
        pytest.skip(f"shared normative data not found at {SOURCE}")
    angles = pd.read_csv(SOURCE / "fukuchi2018_overground_comfortable_angles.csv")
    moments = pd.read_csv(SOURCE / "fukuchi2018_overground_comfortable_moments.csv")
    ours = pd.read_csv(REFERENCE / "fukuchi2018_adults_subjects.csv")
    keys = ["subject", "side", "percent_cycle"]
    merged = angles.merge(moments, on=keys).merge(ours.rename(columns={"percent": "percent_cycle"}), on=keys)
    assert len(merged) == 42 * 2 * 101
    for theirs, mine, sign in [("PelvisAngleZ", "pelvis_angle", 1), ("HipAngleZ", "hip_angle", 1),
                               ("KneeAngleZ", "knee_angle", 1), ("AnkleAngleZ", "ankle_angle", 1),
                               ("HipMomentZ", "hip_moment", -1), ("KneeMomentZ", "knee_moment", 1),
                               ("AnkleMomentZ", "ankle_moment", 1)]:
        np.testing.assert_array_equal(sign * merged[theirs].to_numpy(), merged[mine].to_numpy(), err_msg=mine)
    children = pd.read_csv(SOURCE / "normative_children_schwartz2008_pinzone2014.csv")
    ours51 = pd.read_csv(REFERENCE / "children_51.csv")
    np.testing.assert_array_equal(children[["mean", "sd"]].to_numpy(), ours51[["mean", "sd"]].to_numpy())


def test_children_resampling_keeps_even_and_interpolates_odd():
    t51 = pd.read_csv(REFERENCE / "children_51.csv")
    t101 = pd.read_csv(REFERENCE / "children_101.csv")
    for (_key, a), (_, b) in zip(t51.groupby(["dataset", "joint", "quantity"]),
                                 t101.groupby(["dataset", "joint", "quantity"])):
        for column in ("mean", "sd"):
            coarse, fine = a[column].to_numpy(), b[column].to_numpy()
            np.testing.assert_array_equal(fine[::2], coarse)
            np.testing.assert_allclose(fine[1::2], (coarse[:-1] + coarse[1:]) / 2, rtol=0, atol=1e-12)


def test_list_references_ids_and_quantities():
    refs = {r["id"]: r for r in list_norms()}
    assert set(refs) == {ADULTS, *CHILD_IDS}
    assert refs[ADULTS]["quantities"] == ["angle", "moment"] and refs[ADULTS]["n"] == 42
    assert "thigh_inclination" in refs[ADULTS]["hip"]
    for ref_id in CHILD_IDS:
        assert refs[ref_id]["group"] == "children" and "power" in refs[ref_id]["quantities"]
        assert refs[ref_id]["hip"] == ["flexion"]


@pytest.mark.parametrize("ref_id", [ADULTS, *CHILD_IDS])
def test_loaded_shapes_and_units(ref_id):
    ref = load_norms(ref_id)
    np.testing.assert_array_equal(ref.percent, np.linspace(0, 100, 101))
    units = {"angle": "deg", "moment": "N.m/kg", "power": "W/kg"}
    for joint in JOINTS:
        for quantity in ("angle", "moment") + (("power",) if ref.group == "children" else ()):
            curve = ref.curve(joint, quantity)
            assert curve.mean.shape == curve.sd.shape == curve.n.shape == (101,)
            assert curve.unit == units[quantity]
            assert np.all(np.isfinite(curve.mean)) and np.all(curve.sd > 0)
    assert ref.curve("knee", "angle").convention == "+ = flexion"
    assert ref.curve("ankle", "moment").convention == "internal; + = plantarflexor"


def test_adult_bands_match_subject_curves():
    for side in ("both", "right", "left"):
        ref = load_norms(ADULTS, side=side)
        assert len(ref.subject_ids) == 42
        for key, curve in ref.curves.items():
            assert curve.subjects.shape == (42, 101), key
            with np.errstate(invalid="ignore"):
                np.testing.assert_allclose(np.nanmean(curve.subjects, axis=0), curve.mean, rtol=1e-12)
            np.testing.assert_array_equal(np.sum(~np.isnan(curve.subjects), axis=0), curve.n)


def test_source_nans_kept_per_side_and_handled_in_both():
    right = load_norms(ADULTS, side="right").curve("hip", "moment")
    assert np.isnan(right.subjects[:, 0]).sum() == 3 and right.n[0] == 39 and np.isfinite(right.mean[0])
    assert np.isnan(load_norms(ADULTS, side="left").curve("knee", "moment").subjects[:, 0]).sum() == 1
    assert not np.isnan(load_norms(ADULTS).curve("ankle", "moment").subjects).any()


def test_hip_moment_sign_agrees_with_children():
    """Internal extensor moment in loading response (~10 %), same shape as the children's hip moment."""
    adults = load_norms(ADULTS).curve("hip", "moment").mean
    children = load_norms("schwartz2008-children-free").curve("hip", "moment").mean
    assert adults[10] > 0.3 and children[10] > 0.3
    assert np.corrcoef(adults, children)[0, 1] > 0.8


def test_thigh_inclination_is_plausible(subjects):
    """hip − pelvis: forward ~20–25° at contact, ~40° of swing, behind the vertical in late stance."""
    ref = load_norms(ADULTS, hip="thigh_inclination")
    thigh = ref.curve("hip", "angle")
    assert "inclination" in thigh.convention and thigh is ref.curve("thigh", "angle")
    np.testing.assert_allclose(subjects["thigh_angle"], subjects["hip_angle"] - subjects["pelvis_angle"])
    assert 15 < thigh.mean[0] < 30
    assert 30 < np.ptp(thigh.mean) < 50
    assert thigh.mean.min() < -10 and 45 <= np.argmin(thigh.mean) <= 62
    # the opposite pelvis sign would keep the thigh in front of the vertical all cycle long
    hip, pelvis = load_norms(ADULTS).curve("hip", "angle"), ref.curve("pelvis", "angle")
    assert (hip.mean + pelvis.mean).min() > 0
    assert 5 < pelvis.mean.mean() < 15  # anterior tilt, as is usual in adults


def test_unknown_reference_names_field():
    with pytest.raises(PathogaitError, match="unknown reference 'nope'; available: .*fukuchi2018-adults") as err:
        load_norms("nope")
    assert err.value.field == "reference"


@pytest.mark.parametrize("options, field", [({"hip": "pelvis"}, "hip"), ({"side": "X"}, "side")])
def test_bad_options_name_field(options, field):
    with pytest.raises(PathogaitError) as err:
        load_norms(ADULTS, **options)
    assert err.value.field == field


def test_children_have_no_thigh_inclination():
    with pytest.raises(PathogaitError) as err:
        load_norms("schwartz2008-children-free", hip="thigh_inclination")
    assert err.value.field == "hip"


def test_missing_curve_names_field():
    with pytest.raises(PathogaitError) as err:
        load_norms(ADULTS).curve("hip", "power")
    assert err.value.field == "quantity"


def test_reader_rejects_wrong_length(tmp_path):
    table = pd.read_csv(REFERENCE / "children_101.csv")
    table = table[table["dataset"] == "schwartz2008-children-free"]
    path = tmp_path / "short.csv"
    table[table["percent"] != 37].to_csv(path, index=False)
    with pytest.raises(PathogaitError, match="100 samples"):
        read_curves(path, "schwartz2008-children-free")
    table.to_csv(path, index=False)
    assert len(read_curves(path, "schwartz2008-children-free")) == 9


def test_data_dir_from_environment(monkeypatch, tmp_path):
    monkeypatch.setenv("PATHOGAIT_DATA_DIR", str(tmp_path))
    with pytest.raises(PathogaitError) as err:
        list_norms()
    assert err.value.field == "data_dir" and str(tmp_path) in str(err.value)
    monkeypatch.setenv("PATHOGAIT_DATA_DIR", str(ROOT / "data"))
    assert load_norms(ADULTS).n == 42


def test_loaded_says_what_load_norms_has_cached(tmp_path):
    """A data folder of its own (a copy), so that no other test has loaded from it."""
    data = tmp_path / "data"
    (data / "reference").mkdir(parents=True)
    for name in ("catalogue.csv", "children_101.csv"):
        (data / "reference" / name).write_bytes((REFERENCE / name).read_bytes())
    child = "schwartz2008-children-free"
    assert not loaded(child, data)
    norms = load_norms(child, data)
    assert loaded(child, data) and loaded(child, str(data)) and load_norms(child, data) is norms
    assert not loaded(child, data, hip="thigh_inclination") and not loaded("schwartz2008-children-slow", data)
    with pytest.raises(PathogaitError):
        load_norms("nope", data)
    assert not loaded("nope", data)


def test_every_dataset_in_provenance():
    provenance = (ROOT / "data" / "PROVENANCE.md").read_text()
    for path in REFERENCE.iterdir():
        assert f"`reference/{path.name}`" in provenance, path.name
    for ref in list_norms():
        assert f"`{ref['id']}`" in provenance, ref["id"]
    for licence in ("CC BY 4.0", "CC BY-SA 4.0", "hare-alike"):
        assert licence in provenance


def test_core_modules_import_no_web_layer():
    code = ("import sys, pathogait.clinical.norms, pathogait.clinical.scores; print(sorted(m for m in sys.modules "
            "if m.split('.')[0] in {'fastapi', 'pydantic', 'uvicorn', 'starlette'}))")
    out = subprocess.run([sys.executable, "-c", code], capture_output=True, text=True)
    assert out.returncode == 0, out.stderr
    assert out.stdout.strip() == "[]"


def test_percent_grid_read_only():
    with pytest.raises(ValueError):
        PERCENT[0] = 1.0
    with pytest.raises(ValueError):
        load_norms(ADULTS).curve("hip", "angle").mean[0] = 0.0
