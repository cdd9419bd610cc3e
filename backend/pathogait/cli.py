"""Command line: ``pathogait simulate`` (more sub-commands join as the project grows)."""

from __future__ import annotations

import argparse
import json
import sys

from .errors import PathogaitError
from .gaits import GaitParameters, StepLengthReading
from .report import simulation_summary
from .simulate import SimulationOptions, simulate


def _add_gait_options(parser: argparse.ArgumentParser) -> None:
    d = GaitParameters()
    parser.add_argument("--step-length", type=float, default=d.step_length_m, help="SL (m)")
    parser.add_argument("--speed", type=float, default=d.speed_m_s, help="progression speed Vp (m/s)")
    parser.add_argument("--clearance", type=float, default=d.clearance_m, help="swing-tip clearance Hm (m)")
    parser.add_argument("--knee-bias", type=float, default=d.knee_bias_rad, help="stance-knee bias σ (rad)")
    parser.add_argument("--step-length-reading", choices=[r.value for r in StepLengthReading],
                        default=d.step_length_reading.value,
                        help="foot_separation: SL is the distance between the feet at touchdown (default); "
                             "printed: c1 = -4Hm/SL^2 as printed in the paper")
    parser.add_argument("--steps", type=int, default=SimulationOptions().max_steps, help="maximum number of steps")


def _gait(args: argparse.Namespace) -> GaitParameters:
    return GaitParameters(args.step_length, args.speed, args.clearance, args.knee_bias, args.step_length_reading)


def _print_summary(summary: dict) -> None:
    print(f"status: {summary['status']} — {summary['message']}")
    g = summary["gait"]
    print(f"gait: SL {g['step_length_m']} m ({g['step_length_reading']} reading), Vp {g['speed_m_s']} m/s, "
          f"Hm {g['clearance_m']} m, σ {g['knee_bias_rad']} rad")
    if summary["step_period_s"] is not None:
        print(f"steps walked: {len(summary['steps'])}; step period {summary['step_period_s']:.4f} s, "
              f"cadence {summary['cadence_steps_per_min']:.1f} steps/min, speed {summary['speed_m_s']:.3f} m/s, "
              f"step length {summary['step_length_m']:.3f} m")


def cmd_simulate(args: argparse.Namespace) -> int:
    result = simulate(_gait(args), options=SimulationOptions(max_steps=args.steps))
    summary = simulation_summary(result)
    if args.json:
        json.dump(summary, sys.stdout, indent=1, allow_nan=False)
        print()
    else:
        _print_summary(summary)
    return 0


def main(argv: list[str] | None = None) -> int:
    parser = argparse.ArgumentParser(prog="pathogait", description=__doc__)
    sub = parser.add_subparsers(dest="command", required=True)
    sim = sub.add_parser("simulate", help="simulate walking and print a summary")
    _add_gait_options(sim)
    sim.add_argument("--json", action="store_true", help="print one JSON object")
    sim.set_defaults(func=cmd_simulate)
    args = parser.parse_args(argv)
    try:
        return args.func(args)
    except PathogaitError as exc:
        print(f"pathogait: error: {exc}", file=sys.stderr)
        return 2


if __name__ == "__main__":
    sys.exit(main())
