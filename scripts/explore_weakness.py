#!/usr/bin/env python3
"""Which reading of the paper's "weakness factor" walks, under which controller law (evidence for README).

    python scripts/explore_weakness.py [--steps 16] [--contact pinned|unilateral] [--lam L]

Myelodysplasia (paper §4.3) gives a "75 % weakness factor" for the hip extensors and "10 %" for the ankle
extensors. Read as strength kept: 0.75 / 0.10; read as fraction removed: 0.25 / 0.90. Each reading, and
each muscle group alone, is simulated under both controller laws (the other assumptions the defaults, or
``--contact`` and ``--lam``, one slope for all four constraints); the table prints status and cause, and
"ground pulls" where a pinned walk needed a negative normal reaction.
"""

from __future__ import annotations

import argparse

from pathogait.clinical.pathology import SIDES, MuscleModifier, Pathology
from pathogait.control.sliding_mode import LAWS, ControllerGains
from pathogait.engine.contact import CONTACT_MODELS, DEFAULT_CONTACT, contact_block
from pathogait.engine.options import SimulationOptions
from pathogait.engine.walk import simulate

CASES = {
    "kept (hip 0.75, ankle 0.10)": (0.75, 0.10),
    "removed (hip 0.25, ankle 0.90)": (0.25, 0.90),
    "hip kept 0.75 only": (0.75, 1.0),
    "hip kept 0.25 only": (0.25, 1.0),
    "ankle kept 0.10 only": (1.0, 0.10),
    "ankle kept 0.90 only": (1.0, 0.90),
}


def myelodysplasia(hip: float, ankle: float) -> Pathology:
    return Pathology(tuple(MuscleModifier(joint, "extensor", side, strength=kept)
                           for joint, kept in (("hip", hip), ("ankle", ankle)) for side in SIDES))


def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    parser.add_argument("--steps", type=int, default=16)
    parser.add_argument("--contact", choices=CONTACT_MODELS, default=DEFAULT_CONTACT)
    parser.add_argument("--lam", type=float, default=ControllerGains().lam[0])
    args = parser.parse_args()
    options = SimulationOptions(max_steps=args.steps, contact=args.contact)
    print(f"command: python scripts/explore_weakness.py --steps {args.steps} --contact {args.contact} "
          f"--lam {args.lam:g}")
    print("| case | " + " | ".join(LAWS) + " |")
    print("|---|" + "---|" * len(LAWS))
    for name, (hip, ankle) in CASES.items():
        cells = []
        for law in LAWS:
            gains = ControllerGains(law=law, lam=(args.lam,) * 4)
            r = simulate(modifier=myelodysplasia(hip, ankle), gains=gains, options=options)
            pulls = ", ground pulls" if r.walking and contact_block(r, args.contact)["violated"] else ""
            step = f", step {r.steps[-1].duration_s:.3f} s{pulls}" if r.walking else ""
            cells.append(f"{r.status.value}{step}" + ("" if r.walking else f" ({r.failure.cause}, step "
                                                                          f"{r.failure.step})"))
        print(f"| {name} | " + " | ".join(cells) + " |", flush=True)


if __name__ == "__main__":
    main()
