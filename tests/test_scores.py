"""Comparison measures on real reference curves: GVS, sagittal GPS, shape, timing, band, phases, percentiles."""

import json

import numpy as np
import pytest

from pathogait.clinical.norms import load_norms
from pathogait.clinical.scores import (
    JOINTS,
    RANCHO_PHASES,
    compare_curves,
    compare_cycle,
    gait_variable_score,
    gps_percentile,
    normal_gps_distribution,
    phase_deviations,
    sagittal_gait_profile_score,
    scale_moments,
    shape_correlation,
    timing_shift,
    within_band,
)
from pathogait.errors import PathogaitError


@pytest.fixture(scope="module")
def adults():
    return load_norms("fukuchi2018-adults")


@pytest.fixture(scope="module")
def children():
    return load_norms("schwartz2008-children-free")


def means(ref, quantity="angle"):
    return {joint: ref.curve(joint, quantity).mean for joint in JOINTS}


def circular_shift(curve, percent):
    """Shift a 101-sample cycle later by ``percent`` % (samples 0..99 rolled, 100 % = new 0 %)."""
    rolled = np.roll(curve[:-1], percent)
    return np.append(rolled, rolled[0])


@pytest.mark.parametrize("joint", JOINTS)
def test_gvs_zero_against_itself_and_offset(adults, joint):
    curve = adults.curve(joint, "angle").mean
    assert gait_variable_score(curve, curve) == 0.0
    for c in (3.5, -2.0):
        assert gait_variable_score(curve + c, curve) == pytest.approx(abs(c), rel=1e-12)


def test_gvs_on_51_samples_uses_every_second(children):
    model = children.curve("knee", "angle").mean
    ref = model + np.linspace(0, 10, 101)
    expected = np.sqrt(np.mean(np.linspace(0, 10, 101)[::2] ** 2))
    assert gait_variable_score(model[::2], ref) == pytest.approx(expected, rel=1e-12)


@pytest.mark.parametrize("length", [100, 50, 0])
def test_wrong_length_rejected(length):
    with pytest.raises(PathogaitError) as err:
        gait_variable_score(np.zeros(length), np.zeros(101))
    assert err.value.field == "model"


def test_sagittal_gps_is_rms_of_gvs():
    assert sagittal_gait_profile_score({"hip": 3.0, "knee": 4.0, "ankle": 0.0}) == pytest.approx(np.sqrt(25 / 3))


@pytest.mark.parametrize("joint", JOINTS)
def test_correlation_of_a_shape_is_one(adults, joint):
    curve = adults.curve(joint, "angle").mean
    assert shape_correlation(curve, curve) == pytest.approx(1.0)
    assert shape_correlation(2 * curve + 5, curve) == pytest.approx(1.0)
    assert shape_correlation(-curve, curve) == pytest.approx(-1.0)
    assert np.isnan(shape_correlation(np.ones(101), curve))


@pytest.mark.parametrize("joint", JOINTS)
@pytest.mark.parametrize("shift", [7, -7, 23])
def test_timing_shift_recovers_circular_shift(adults, joint, shift):
    curve = adults.curve(joint, "angle").mean
    assert timing_shift(circular_shift(curve, shift), curve) == shift  # + = model lags
    assert timing_shift(curve, circular_shift(curve, shift)) == -shift
    assert timing_shift(curve[::2], circular_shift(curve, 2 * (shift // 2))[::2]) == -2 * (shift // 2)


def test_within_band(adults):
    curve = adults.curve("knee", "angle")
    assert within_band(curve.mean, curve.mean, curve.sd) == 100.0
    assert within_band(curve.mean + 2 * curve.sd, curve.mean, curve.sd) == 0.0
    step = np.where(np.arange(101) < 30, 0.5, 3.0) * curve.sd
    assert within_band(curve.mean + step, curve.mean, curve.sd) == pytest.approx(100 * 30 / 101)
    assert np.isnan(within_band(np.where(np.arange(101) == 5, np.nan, curve.mean), curve.mean, curve.sd))


def test_phase_deviations_of_offset(adults):
    curve = adults.curve("hip", "angle")
    out = phase_deviations(curve.mean + 4.0, curve.mean, curve.sd)
    assert list(out) == ["IC", "LR", "MSt", "TSt", "PSw", "ISw", "MSw", "TSw"]
    percent = np.arange(101)
    for name, (start, end) in RANCHO_PHASES.items():
        assert out[name]["mean_deviation"] == pytest.approx(4.0)
        last = 100 if end == 100 else end - 1
        in_phase = (percent >= start) & (percent <= last)
        assert out[name]["mean_deviation_sd"] == pytest.approx(np.mean(4.0 / curve.sd[in_phase]))
    assert phase_deviations(curve.mean, curve.mean)["LR"]["mean_deviation_sd"] is None


def test_phase_boundaries_as_argument(adults):
    curve = adults.curve("knee", "angle").mean
    ramp = np.arange(101, dtype=float)
    out = phase_deviations(curve + ramp, curve, phases={"stance": (0, 50), "swing": (50, 100)})
    assert out["stance"]["mean_deviation"] == pytest.approx(24.5)  # mean of 0..49
    assert out["swing"]["mean_deviation"] == pytest.approx(75.0)  # mean of 50..100
    with pytest.raises(PathogaitError) as err:
        phase_deviations(curve, curve, phases={"bad": (60, 40)})
    assert err.value.field == "phases"


def test_compare_cycle_of_mean_is_perfect_and_json_ready(adults):
    result = compare_cycle(means(adults), adults)
    json.dumps(result, allow_nan=False)
    assert result["sagittal_gps"] == 0.0 and result["notes"] == []
    for joint in JOINTS:
        m = result["joints"][joint]
        assert m["gvs"] == 0.0 and m["correlation"] == pytest.approx(1.0) and m["timing_shift_percent"] == 0
        assert m["within_1sd_percent"] == 100.0 and m["samples"] == 101
    assert result["units"] == {"hip": "deg", "knee": "deg", "ankle": "deg"}


def test_compare_cycle_real_subject_and_51_samples(adults):
    i = adults.subject_ids.index("WBDS07")
    subject = {j: adults.curve(j, "angle").subjects[i] for j in JOINTS}
    full = compare_cycle(subject, adults)
    gvs = {j: gait_variable_score(subject[j], adults.curve(j, "angle").mean) for j in JOINTS}
    assert full["sagittal_gps"] == pytest.approx(sagittal_gait_profile_score(gvs))
    half = compare_cycle({j: c[::2] for j, c in subject.items()}, adults)
    assert half["joints"]["knee"]["samples"] == 51
    assert half["sagittal_gps"] == pytest.approx(full["sagittal_gps"], rel=0.1)


def test_missing_samples_are_null_with_note(adults):
    model = means(adults)
    model["ankle"] = model["ankle"].copy()
    model["ankle"][40:45] = np.nan
    result = compare_cycle(model, adults)
    json.dumps(result, allow_nan=False)
    assert result["joints"]["ankle"]["gvs"] is None and result["sagittal_gps"] is None
    assert result["joints"]["ankle"]["phases"]["IC"]["mean_deviation"] == 0.0
    assert result["joints"]["ankle"]["phases"]["TSt"]["mean_deviation"] is None
    assert any("5 of 101" in note for note in result["notes"])
    assert any("joints.ankle.gvs" in note for note in result["notes"])
    assert result["joints"]["hip"]["gvs"] == 0.0


def test_compare_cycle_missing_joint_names_field(adults):
    with pytest.raises(PathogaitError) as err:
        compare_cycle({"hip": means(adults)["hip"]}, adults)
    assert err.value.field == "model_curves"


def test_compare_curves_model_versus_model(adults):
    a = means(adults)
    b = {j: circular_shift(c, 5) - 2.0 for j, c in a.items()}
    result = compare_curves(a, b)
    json.dumps(result, allow_nan=False)
    for joint in JOINTS:
        assert result["joints"][joint]["timing_shift_percent"] == -5
        assert result["joints"][joint]["within_1sd_percent"] is None
        assert result["joints"][joint]["phases"]["MSt"]["mean_deviation_sd"] is None
    same = compare_curves(a, a)
    assert same["sagittal_gps"] == 0.0 and any("without SD" in note for note in same["notes"])


def test_leave_one_out_distribution_and_percentiles(adults):
    scores = normal_gps_distribution(adults)
    assert scores.shape == (42,) and np.all(np.isfinite(scores)) and np.all(scores > 0)
    real = gps_percentile(scores[adults.subject_ids.index("WBDS11")], adults)
    assert 0 < real["percentile"] < 100 and real["n_normal"] == 42
    mean_curve = gps_percentile(compare_cycle(means(adults), adults)["sagittal_gps"], adults)
    assert mean_curve["percentile"] < 5 and mean_curve["z"] < -1
    far = {j: adults.curve(j, "angle").mean + 2 * adults.curve(j, "angle").sd for j in JOINTS}
    high = gps_percentile(compare_cycle(far, adults)["sagittal_gps"], adults)
    assert high["percentile"] > 95 and high["z"] > 1


def test_leave_one_out_is_not_against_own_mean(adults):
    """A subject's own score against the all-subject mean is lower than its leave-one-out score."""
    i = adults.subject_ids.index("WBDS20")
    subject = {j: adults.curve(j, "angle").subjects[i] for j in JOINTS}
    assert compare_cycle(subject, adults)["sagittal_gps"] < normal_gps_distribution(adults)[i]


def test_percentile_excludes_subjects_with_missing_samples():
    right = load_norms("fukuchi2018-adults", side="right")
    result = gps_percentile(0.1, right, quantity="moment")
    assert result["n_normal"] == 39 and result["n_excluded"] == 3


def test_percentile_needs_subject_curves(children):
    with pytest.raises(PathogaitError) as err:
        gps_percentile(3.0, children)
    assert err.value.field == "reference"


def test_scale_moments_to_newton_metres(children):
    scaled = scale_moments(children, 40.0)
    for joint in JOINTS:
        np.testing.assert_allclose(scaled.curve(joint, "moment").mean, 40.0 * children.curve(joint, "moment").mean)
        np.testing.assert_allclose(scaled.curve(joint, "moment").sd, 40.0 * children.curve(joint, "moment").sd)
        assert scaled.curve(joint, "moment").unit == "N.m"
        assert scaled.curve(joint, "angle") is children.curve(joint, "angle")
    assert "children" in scaled.title and "40 kg" in scaled.title and children.curve("hip", "moment").unit == "N.m/kg"
    with pytest.raises(PathogaitError) as err:
        scale_moments(children, -1.0)
    assert err.value.field == "body_mass_kg"


def test_scaled_adult_subjects_follow(adults):
    scaled = scale_moments(adults, 40.0)
    np.testing.assert_allclose(scaled.curve("knee", "moment").subjects, 40.0 * adults.curve("knee", "moment").subjects)
    assert "adults" in scaled.title
