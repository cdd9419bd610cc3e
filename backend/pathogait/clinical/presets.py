"""Pathology presets of the paper (§4.3–4.4), scaled continuously by a severity in percent.

Severity 0 % is the normal gait and 100 % the paper's case; strengths and caps move linearly in between and
continue past 100 % up to total loss (strength 0 or cap 0), where ``max_severity_pct`` stops them.

Reading of the paper's "weakness factor" (docs/design.md §4): myelodysplasia uses **fraction removed**, the
paper's own definition ("a weakness factor that scales down the torques by a certain percentage"): hip
extensors keep 25 % and ankle extensors 90 % of the commanded torque. The other reading (75 % and 10 % kept)
walks only if the ground may pull: under unilateral contact it loses ground contact in the first step, with
10 % of the plantarflexor torque the point-foot model cannot hold its forward rotation about the stance
foot (README, "Pathology presets", gives the evidence).
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np

from pathogait.clinical.pathology import MuscleModifier, Pathology
from pathogait.engine.results import SimulationResult
from pathogait.errors import PathogaitError
from pathogait.vocabulary import SIDES

#: The severity (%) of the paper's case; 0 % is the normal gait.
PAPER_SEVERITY_PCT = 100.0
#: Paper §4.4: the knee-extension cap of 25 N m was "approximately 16 % of the maximum knee extension torque
#: for the normal cycle"; the cap is kept as that fraction so that it scales with the model.
POLIO_CAP_FRACTION = 0.16
#: Paper §4.3 weakness factors 75 % (hip extensors) and 10 % (ankle extensors), read as the fraction removed.
MYELO_HIP_EXTENSOR_KEPT = 0.25
MYELO_ANKLE_EXTENSOR_KEPT = 0.90
#: Paper §4.4, Fig. 5: stance-knee bias of the hyperextending polio leg (rad).
POLIO_HYPEREXTENSION_SIGMA = -0.15


@dataclass(frozen=True)
class Preset:
    name: str
    title: str
    description: str
    paper_section: str
    one_sided: bool
    max_severity_pct: float
    parameters: str  # what 100 % sets, in words


PRESETS = {
    p.name: p
    for p in (
        Preset("normal", "Normal gait", "The model's normal gait (σ = 0.2 rad, SL = 0.8 m, Hm = 0.05 m, "
               "Vp = 1.4 m/s): the controller's torques are delivered unchanged.", "§4.1", False, PAPER_SEVERITY_PCT,
               "no torque modification"),
        Preset("myelodysplasia", "Myelodysplasia (soleus and hip-extensor weakness)",
               "Weak hip extensors and soleus (an ankle extensor) on both legs, as in myelodysplasia "
               "(Perry 1992). The paper's weakness factors (75 % hip, 10 % ankle) scale the torques down: the hip "
               "extensors keep 25 % and the ankle extensors 90 % of the torque the controller asks for; the "
               "gait constraints are unchanged. Clinically: excessive knee and hip "
               "flexion at initial contact and loading response, then excessive knee flexion with reduced hip "
               "flexion in mid and terminal stance.", "§4.3", False,
               PAPER_SEVERITY_PCT / (1 - MYELO_HIP_EXTENSOR_KEPT),
               "hip extensors keep 25 %, ankle extensors keep 90 % of the commanded torque, both legs"),
        Preset("poliomyelitis", "Poliomyelitis (quadriceps insufficiency)",
               "Partial paralysis of the quadriceps of one leg: its knee-extension torque saturates at 16 % of "
               "the normal gait's maximum (the paper's 25 N m). Clinically: excessive knee and hip flexion "
               "in swing, incomplete knee extension in terminal swing.", "§4.4", True,
               PAPER_SEVERITY_PCT / (1 - POLIO_CAP_FRACTION),
               "knee-extension torque of the affected leg capped at 16 % of the normal maximum"),
        Preset("poliomyelitis_hyperextension", "Poliomyelitis with stance-knee hyperextension",
               "The polio quadriceps cap with the affected knee hyperextended in stance (σ = −0.15 rad), the "
               "compensation polio patients use: the model then needs markedly less knee and hip torque. "
               "Severity scales the quadriceps weakness; the knee is hyperextended at every severity above 0, "
               "so each severity compares the compensation with poliomyelitis at the same weakness.",
               "§4.4, Fig. 5", True, PAPER_SEVERITY_PCT / (1 - POLIO_CAP_FRACTION),
               "as poliomyelitis, and stance-knee bias −0.15 rad on the affected leg at every severity > 0"),
    )
}


def knee_extension_peak_nm(normal: SimulationResult) -> float:
    """Largest knee-extension torque (N m, T2 < 0 in stance or T5 < 0 in swing) of the last two normal steps."""
    tr = normal.trajectory
    last = tr.step >= tr.step.max() - 1
    return float(np.max(-tr.torque_applied[last][:, [1, 4]]))


def _lerp(normal_value: float, paper_value: float, severity: float) -> float:
    return max(0.0, normal_value + severity * (paper_value - normal_value))


def build_pathology(name: str, severity_pct: float, side: str = "right", *,
                    knee_extension_peak: float | None = None) -> Pathology:
    """The preset's :class:`Pathology` at ``severity_pct`` (0 = normal, 100 = paper) on ``side``.

    ``knee_extension_peak`` (N m) is the normal gait's maximum knee-extension torque, needed by the polio
    presets (see :func:`knee_extension_peak_nm`). The hyperextension preset sets σ = −0.15 rad on the affected
    leg at every severity above 0 (the compensation is a posture, not a degree of weakness): moved linearly
    with the cap instead, σ would pass through a straight stance knee at 50–70 %, where the model cannot
    walk (docs/assumptions.md, "The hyperextension preset's severity axis").
    """
    preset = PRESETS.get(name)
    if preset is None:
        raise PathogaitError("preset", f"unknown preset {name!r}; available: {', '.join(PRESETS)}")
    if side not in SIDES:
        raise PathogaitError("side", f"must be right or left, got {side!r}")
    if not (isinstance(severity_pct, (int, float)) and 0 <= severity_pct <= preset.max_severity_pct):
        raise PathogaitError("severity", f"must be in [0, {preset.max_severity_pct:.0f}] % for {name}, "
                                         f"got {severity_pct!r}")
    s = severity_pct / PAPER_SEVERITY_PCT
    if name == "normal" or s == 0:
        return Pathology()
    if name == "myelodysplasia":
        return Pathology(tuple(
            MuscleModifier(joint, "extensor", leg, strength=_lerp(1.0, kept, s))
            for joint, kept in (("hip", MYELO_HIP_EXTENSOR_KEPT), ("ankle", MYELO_ANKLE_EXTENSOR_KEPT))
            for leg in SIDES
        ))
    if knee_extension_peak is None:
        raise PathogaitError("knee_extension_peak", "the polio presets need the normal gait's knee-extension peak")
    cap = MuscleModifier("knee", "extensor", side,
                         max_torque_nm=_lerp(knee_extension_peak, POLIO_CAP_FRACTION * knee_extension_peak, s))
    if name == "poliomyelitis":
        return Pathology((cap,))
    return Pathology((cap,), ((side, POLIO_HYPEREXTENSION_SIGMA),))
