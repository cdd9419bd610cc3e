"""Torque classification, weakness and saturation, presets."""


import numpy as np
import pytest

from pathogait.clinical.pathology import MuscleModifier, Pathology, classify
from pathogait.clinical.presets import PRESETS, build_pathology
from pathogait.control.actuation import TorqueLimits, apply_limits
from pathogait.errors import PathogaitError

# (torque index, sign) → (joint, action, whose leg) written out by anatomy, independently of TORQUE_ROLES
EXPECTED = {
    (0, +1): ("ankle", "extensor", "stance"), (0, -1): ("ankle", "flexor", "stance"),
    (1, +1): ("knee", "flexor", "stance"), (1, -1): ("knee", "extensor", "stance"),
    (2, +1): ("hip", "extensor", "stance"), (2, -1): ("hip", "flexor", "stance"),
    (3, +1): ("hip", "flexor", "swing"), (3, -1): ("hip", "extensor", "swing"),
    (4, +1): ("knee", "flexor", "swing"), (4, -1): ("knee", "extensor", "swing"),
}


@pytest.mark.parametrize("index,sign,stance", [(i, s, st) for (i, s) in EXPECTED for st in ("right", "left")])
def test_classifier_every_sign_phase_and_joint(index, sign, stance):
    joint, action, role = EXPECTED[(index, sign)]
    swing = "left" if stance == "right" else "right"
    assert classify(index, 3.0 * sign, stance) == (joint, action, stance if role == "stance" else swing)


def test_weakness_scales_only_its_group():
    path = Pathology((MuscleModifier("hip", "extensor", "right", strength=0.25),))
    torque = np.array([10.0, -10.0, 40.0, -40.0, 5.0])
    # right leg in stance: T3 > 0 is its hip extensor; the swing (left) hip extensor T4 < 0 is untouched
    np.testing.assert_allclose(apply_limits(torque, path.torque_limits("right")), [10, -10, 10, -40, 5])
    # left leg in stance: the right leg swings, its hip extensor is T4 < 0
    np.testing.assert_allclose(apply_limits(torque, path.torque_limits("left")), [10, -10, 40, -10, 5])
    # a flexor torque of the weak group's joint is untouched
    np.testing.assert_allclose(apply_limits(-torque, path.torque_limits("right")), [-10, 10, -40, 40, -5])


def test_saturation_caps_magnitude_after_weakness():
    path = Pathology((MuscleModifier("knee", "extensor", "left", strength=0.5, max_torque_nm=25.0),))
    limits = path.torque_limits("left")  # left knee in stance: extensor T2 < 0
    np.testing.assert_allclose(apply_limits(np.array([0, -80.0, 0, 0, 0]), limits), [0, -25, 0, 0, 0])
    np.testing.assert_allclose(apply_limits(np.array([0, -30.0, 0, 0, 0]), limits), [0, -15, 0, 0, 0])
    np.testing.assert_allclose(apply_limits(np.array([0, 80.0, 0, 0, 0]), limits), [0, 80, 0, 0, 0])
    swing = path.torque_limits("right")  # left knee swinging: extensor T5 < 0
    np.testing.assert_allclose(apply_limits(np.array([0, -80.0, 0, 0, -80.0]), swing), [0, -80, 0, 0, -25])


def test_unlimited_is_identity():
    torque = np.array([1.0, -2.0, 3.0, -4.0, 5.0])
    assert TorqueLimits.unlimited().is_unlimited
    np.testing.assert_array_equal(apply_limits(torque, Pathology().torque_limits("right")), torque)


def test_modifiers_of_one_group_combine():
    path = Pathology((MuscleModifier("ankle", "extensor", "right", strength=0.5),
                      MuscleModifier("ankle", "extensor", "right", strength=0.5, max_torque_nm=30),
                      MuscleModifier("ankle", "extensor", "right", max_torque_nm=20)))
    assert path.group_limits("ankle", "extensor", "right") == (0.25, 20)


@pytest.mark.parametrize("field,kwargs", [("joint", {"joint": "elbow"}), ("action", {"action": "pull"}),
                                          ("side", {"side": "middle"}), ("strength", {"strength": 1.5}),
                                          ("strength", {"strength": float("nan")}),
                                          ("max_torque_nm", {"max_torque_nm": -1.0})])
def test_bad_modifier_names_the_field(field, kwargs):
    base = {"joint": "knee", "action": "extensor", "side": "right"}
    with pytest.raises(PathogaitError) as err:
        MuscleModifier(**{**base, **kwargs})
    assert err.value.field == field and field in str(err.value)


def test_presets_scale_from_normal_to_paper_case():
    assert build_pathology("myelodysplasia", 0).is_normal
    paper = build_pathology("myelodysplasia", 100)
    for side in ("right", "left"):
        assert paper.group_limits("hip", "extensor", side) == (pytest.approx(0.25), np.inf)
        assert paper.group_limits("ankle", "extensor", side) == (pytest.approx(0.90), np.inf)
    half = build_pathology("myelodysplasia", 50)
    assert half.group_limits("hip", "extensor", "left")[0] == pytest.approx(0.625)
    polio = build_pathology("poliomyelitis", 100, "left", knee_extension_peak=150.0)
    assert polio.group_limits("knee", "extensor", "left") == (1.0, pytest.approx(24.0))
    assert polio.group_limits("knee", "extensor", "right") == (1.0, np.inf)
    hyper = build_pathology("poliomyelitis_hyperextension", 100, "right", knee_extension_peak=150.0)
    assert hyper.knee_bias("right", 0.2) == pytest.approx(-0.15) and hyper.knee_bias("left", 0.2) == 0.2
    total = build_pathology("poliomyelitis", PRESETS["poliomyelitis"].max_severity_pct, knee_extension_peak=150.0)
    assert total.group_limits("knee", "extensor", "right")[1] == pytest.approx(0.0, abs=1e-12)


@pytest.mark.parametrize("name,severity,field", [("nope", 50, "preset"), ("myelodysplasia", -1, "severity"),
                                                 ("myelodysplasia", 500, "severity")])
def test_bad_preset_input_names_the_field(name, severity, field):
    with pytest.raises(PathogaitError) as err:
        build_pathology(name, severity)
    assert err.value.field == field


def test_every_preset_is_described():
    for p in PRESETS.values():
        assert p.description and p.paper_section.startswith("§") and p.title
