"""The paper's qualitative claims (§4.1–4.4) as checks on analysis results, each with the number behind it.

Each claim reads one or more :func:`pathogait.analysis.analyse` results (``cases`` by name: "normal",
"myelodysplasia", "poliomyelitis", "poliomyelitis_hyperextension") and returns a verdict:
``reproduced``, ``not reproduced`` or ``not assessable`` (a case that did not walk a full cycle).
Phases are the model's own (placed from its events, :func:`pathogait.clinical.phases.model_phases`).
"""

from __future__ import annotations

from dataclasses import dataclass
from typing import Callable

import numpy as np

from pathogait.engine.results import WALKING_STATUSES

REPRODUCED, NOT_REPRODUCED, NOT_ASSESSABLE = "reproduced", "not reproduced", "not assessable"


@dataclass(frozen=True)
class Claim:
    key: str
    section: str
    text: str  # the paper's words
    needs: tuple[str, ...]
    check: Callable[[dict], tuple[bool, str]]  # cases → (holds, the numbers behind the verdict)
    cause_if_not: str = ""  # the likely cause when the model does not reproduce it
    needs_walking: bool = True  # not assessable unless every case it needs walks


def _walks(case: dict) -> bool:
    return case["status"] in WALKING_STATUSES and case["cycle"] is not None


def _leg(case: dict, normal: bool = False) -> dict:
    cycle = case["cycle"]
    side = cycle["side"]
    return (cycle["normal"] if normal else cycle["legs"])[side]


def _phase_mean(case: dict, curve: str, phases: tuple[str, ...], normal: bool = False) -> float:
    values = np.asarray(_leg(case, normal)[curve])
    pct = np.asarray(case["cycle"]["percent"])
    bounds = {p["name"]: (p["start_pct"], p["end_pct"]) for p in case["phases"]["model"]}
    mask = np.zeros(len(pct), bool)
    for name in phases:
        a, b = bounds[name]
        mask |= (pct >= a) & (pct <= b)
    return float(values[mask].mean())


def _deviation(case: dict, curve: str, phases: tuple[str, ...]) -> float:
    """Mean of (case − the model's normal gait) over the phases (deg)."""
    return _phase_mean(case, curve, phases) - _phase_mean(case, curve, phases, normal=True)


def _gvs(case: dict) -> dict[str, float]:
    return {j: v["gvs"] for j, v in case["comparison"]["reference"]["joints"].items()}


def _hip_best(cases):
    g = _gvs(cases["normal"])
    return min(g, key=g.get) == "hip", "GVS vs adults: " + ", ".join(f"{j} {v:.1f}°" for j, v in g.items())


def _no_late_stance_knee_flexion(cases):
    c = cases["normal"]
    mst = _phase_mean(c, "knee_flexion_deg", ("MSt",))
    late = np.asarray(_leg(c)["knee_flexion_deg"])[40:51].max()
    return late - mst < 5.0, f"knee flexion in TSt/PSw at most {late - mst:+.1f}° above its MSt mean ({mst:.1f}°)"


def _knee_swing_delayed(cases):
    shift = cases["normal"]["comparison"]["reference"]["joints"]["knee"]["timing_shift_percent"]
    return shift > 0, f"knee timing shift vs adults {shift:+.0f} % of the cycle (positive: the model lags)"


def _ankle_differs(cases):
    g = _gvs(cases["normal"])
    return g["ankle"] == max(g.values()), f"ankle GVS {g['ankle']:.1f}° (hip {g['hip']:.1f}°, knee {g['knee']:.1f}°)"


def _flexed_early(case_name):
    def check(cases):
        c = cases[case_name]
        knee, hip = (_deviation(c, f"{j}_flexion_deg", ("IC", "LR")) for j in ("knee", "hip"))
        return knee > 0 and hip > 0, f"IC+LR mean deviation from normal: knee {knee:+.2f}°, hip {hip:+.2f}°"
    return check


def _myelo_mid_stance(cases):
    c = cases["myelodysplasia"]
    knee, hip = (_deviation(c, f"{j}_flexion_deg", ("MSt", "TSt")) for j in ("knee", "hip"))
    return knee > 0 and hip < 0, f"MSt+TSt mean deviation from normal: knee {knee:+.2f}°, hip {hip:+.2f}°"


def _polio_no_hyperextension(cases):
    knee = np.asarray(_leg(cases["poliomyelitis"])["knee_flexion_deg"])[:50]
    return knee.min() > 0, f"smallest stance knee flexion of the affected leg {knee.min():.1f}°"


def _polio_swing_flexion(cases):
    c = cases["poliomyelitis"]
    knee, hip = (_deviation(c, f"{j}_flexion_deg", ("ISw", "MSw", "TSw")) for j in ("knee", "hip"))
    return knee > 0 and hip > 0, f"swing mean deviation from normal: knee {knee:+.2f}°, hip {hip:+.2f}°"


def _polio_incomplete_extension(cases):
    dev = _deviation(cases["poliomyelitis"], "knee_flexion_deg", ("TSw",))
    return dev > 0, f"TSw knee flexion {dev:+.2f}° vs normal"


def _impulse(case: dict, joint: str, window: str = "cycle") -> float:
    return case["effort"][case["cycle"]["side"]][joint][window]["abs_impulse_nms"]


def _polio_pair(cases) -> str:
    hyper, polio = cases["poliomyelitis_hyperextension"], cases["poliomyelitis"]
    sigma = hyper["pathology"]["knee_bias_rad"].get(hyper["input"]["side"])
    return (f"hyperextension at {hyper['severity_pct']:.1f} % (σ = {sigma:+.3f}) vs polio at "
            f"{polio['severity_pct']:.1f} %")


def _less_knee_torque(cases):
    ratio = _impulse(cases["poliomyelitis_hyperextension"], "knee") / _impulse(cases["poliomyelitis"], "knee")
    return ratio < 0.8, f"affected-knee ∫|τ|dt, {_polio_pair(cases)}: ratio {ratio:.2f}"


def _less_hip_torque_mid_cycle(cases):
    a = sum(_impulse(cases["poliomyelitis_hyperextension"], "hip", w) for w in ("MSt", "TSt", "PSw", "ISw"))
    b = sum(_impulse(cases["poliomyelitis"], "hip", w) for w in ("MSt", "TSt", "PSw", "ISw"))
    return a < b, f"affected-hip ∫|τ|dt over MSt–ISw, {_polio_pair(cases)}: {a:.1f} vs {b:.1f} N m s (ratio {a / b:.2f})"


def _less_effort(cases):
    joints = ("hip", "knee", "ankle")
    a = sum(_impulse(cases["poliomyelitis_hyperextension"], j) for j in joints)
    b = sum(_impulse(cases["poliomyelitis"], j) for j in joints)
    return a < 0.9 * b, f"affected-leg total ∫|τ|dt, {_polio_pair(cases)}: {a:.1f} vs {b:.1f} N m s (ratio {a / b:.2f})"


def _hyper_walks(cases):
    c = cases["poliomyelitis_hyperextension"]
    return _walks(c), f"status {c['status']}: {c['message']}"


CLAIMS = (
    Claim("hip_best", "§4.1", "the best agreement among the profiles was observed at the hip joint",
          ("normal",), _hip_best),
    Claim("no_late_stance_knee_flexion", "§4.1", "the model does not flex the knee during the late phases of "
          "the stance", ("normal",), _no_late_stance_knee_flexion),
    Claim("knee_swing_delayed", "§4.1", "the knee flexion process during the swing is also delayed",
          ("normal",), _knee_swing_delayed, "the model flexes the knee as soon as the swing starts"),
    Claim("ankle_differs", "§4.1", "the ankle profiles of the two systems differed significantly", ("normal",),
          _ankle_differs),
    Claim("myelo_flexed_ic_lr", "§4.3", "during the IC and the LR phases both the knee and the hip joints are "
          "in excessive flexion compared to the normal case", ("normal", "myelodysplasia"),
          _flexed_early("myelodysplasia"), "the σ constraint holds the stance knee at 0.2 rad"),
    Claim("myelo_mst_tst", "§4.3", "in mid stance and terminal stance the model exhibits excessive knee flexion "
          "and a reduced hip flexion", ("normal", "myelodysplasia"), _myelo_mid_stance,
          "the σ constraint holds the stance knee at 0.2 rad"),
    Claim("polio_no_hyperextension", "§4.4", "we did not observe knee hyperextension during stance in the model "
          "response (σ keeps the knee flexed)", ("poliomyelitis",), _polio_no_hyperextension),
    Claim("polio_swing_flexion", "§4.4", "during the swing phase the model exhibits excessive knee and hip "
          "flexion", ("normal", "poliomyelitis"), _polio_swing_flexion,
          "the swing leg's path is set by the tip parabola and x_T = 2 x3 for every swing, so the capped knee cannot "
          "add flexion there; the weakness shows as longer, alternating steps and in the torques instead"),
    Claim("polio_incomplete_extension", "§4.4", "the knee extension is incomplete during the terminal swing",
          ("normal", "poliomyelitis"), _polio_incomplete_extension),
    Claim("hyper_less_knee_torque", "§4.4, Fig. 5b", "a substantial control torque reduction at the knee joint "
          "for negative sigma", ("poliomyelitis", "poliomyelitis_hyperextension"), _less_knee_torque,
          "the knee torque falls, but by less than 20 %: the cap also binds in swing, where σ does not act"),
    Claim("hyper_less_hip_torque", "§4.4, Fig. 5a", "reduction of the torque at the hip joint as well in the "
          "middle of the gait cycle", ("poliomyelitis", "poliomyelitis_hyperextension"),
          _less_hip_torque_mid_cycle,
          "the hyperextended leg's tibia passes vertical before the feet are adjacent, so its initial swing runs to "
          "feet adjacent (~80 %, mid swing empty) and the hip's late-swing torque enters the window; at standard "
          "swing proportions (initial swing to ~70 %) the ratio is 0.82"),
    Claim("hyper_walks", "§4.4", "the five-link model was capable of stable walking for negative values of σ",
          ("poliomyelitis_hyperextension",), _hyper_walks, "see the failure cause", needs_walking=False),
    Claim("hyper_less_effort", "§4.4", "the model requires significantly less control effort when the stance "
          "knee is hyperextended", ("poliomyelitis", "poliomyelitis_hyperextension"), _less_effort,
          "over a straight stance knee the ankle and hip work more than the knee saves (see the effort columns of "
          "'How much the controller hides')"),
)


def evaluate(cases: dict[str, dict], claims=CLAIMS) -> list[dict]:
    """Verdict and evidence of each claim whose cases were run."""
    out = []
    for claim in claims:
        if not all(name in cases for name in claim.needs):
            continue
        missing = [n for n in claim.needs if claim.needs_walking and not _walks(cases[n])]
        if missing:
            verdict, evidence = NOT_ASSESSABLE, "; ".join(f"{n}: {cases[n]['message']}" for n in missing)
        else:
            holds, evidence = claim.check(cases)
            verdict = REPRODUCED if holds else NOT_REPRODUCED
        out.append({"key": claim.key, "section": claim.section, "claim": claim.text, "verdict": verdict,
                    "evidence": evidence, "likely_cause": "" if verdict == REPRODUCED else claim.cause_if_not})
    return out
