"""Command line: simulate, compare, references, reproduce, serve, atlas."""

from __future__ import annotations

import argparse
import json
import sys

from pathogait.clinical.presets import PRESETS
from pathogait.control.constraints import GaitParameters, StepLengthReading
from pathogait.control.sliding_mode import GAIN_UNITS, LAWS, ControllerGains
from pathogait.engine.contact import CONTACT_MODELS, DEFAULT_CONTACT
from pathogait.errors import PathogaitError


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
    parser.add_argument("--steps", type=int, default=40, help="maximum number of steps")
    parser.add_argument("--preset", choices=list(PRESETS), default="normal", help="pathology preset")
    parser.add_argument("--severity", type=float, default=100.0, help="severity in %% (0 normal, 100 the paper)")
    parser.add_argument("--side", choices=["right", "left"], default="right", help="affected / reference leg")
    parser.add_argument("--json", action="store_true", help="print one JSON object")


def _add_model_options(parser: argparse.ArgumentParser) -> None:
    """The model's assumptions (contact model and controller), shared by simulate, compare and reproduce."""
    g = ControllerGains()
    parser.add_argument("--contact", choices=CONTACT_MODELS, default=DEFAULT_CONTACT,
                        help="pinned: the stance foot holds whatever its reaction (the paper's, default); "
                             "unilateral: a negative normal reaction ends the walk")
    parser.add_argument("--law", choices=LAWS, default=g.law, help="controller law")
    parser.add_argument("--alpha", type=float, nargs="+", default=list(g.alpha), metavar="A",
                        help=f"decay rates α1..α5 ({GAIN_UNITS['alpha']}): 5 values, or one for all")
    parser.add_argument("--lam", type=float, nargs="+", default=list(g.lam), metavar="L",
                        help=f"sliding-surface slopes λ1..λ4 ({GAIN_UNITS['lam']}): 4 values, or one for all")
    parser.add_argument("--k", type=float, default=g.k, help=f"switching gain K ({GAIN_UNITS['k']})")
    parser.add_argument("--boundary", type=float, default=g.boundary,
                        help=f"boundary layer Φ ({GAIN_UNITS['boundary']})")
    parser.add_argument("--kd", type=float, default=g.kd, help=f"Slotine–Li damping kd ({GAIN_UNITS['kd']})")


def _gains(args: argparse.Namespace) -> ControllerGains:
    def spread(values: list[float], size: int) -> tuple[float, ...]:
        return tuple(values * size) if len(values) == 1 else tuple(values)

    return ControllerGains(alpha=spread(args.alpha, 5), lam=spread(args.lam, 4), k=args.k, boundary=args.boundary,
                           law=args.law, kd=args.kd)


def _request(args: argparse.Namespace, **extra):
    from pathogait.analysis.request import AnalysisRequest

    gait = GaitParameters(args.step_length, args.speed, args.clearance, args.knee_bias, args.step_length_reading)
    return AnalysisRequest(gait=gait, preset=args.preset, severity_pct=args.severity, side=args.side,
                           max_steps=args.steps, gains=_gains(args), contact=args.contact, **extra)


def _print_json(data) -> None:
    json.dump(data, sys.stdout, indent=1, allow_nan=False)
    print()


def cmd_simulate(args: argparse.Namespace) -> int:
    from pathogait.analysis.analyse import analyse

    out = analyse(_request(args))
    if args.json:
        _print_json(out)
        return 0
    print(f"{out['preset']} at {out['severity_pct']:g} %: {out['status']} — {out['message']}")
    print(contact_line(out["contact"]))
    g = out["gait"]
    print(f"gait: SL {g['step_length_m']} m ({g['step_length_reading']} reading), Vp {g['speed_m_s']} m/s, "
          f"Hm {g['clearance_m']} m, σ {g['knee_bias_rad']} rad; {len(out['steps'])} steps simulated")
    if out["spatiotemporal"]:
        st = out["spatiotemporal"]
        print(f"step time {st['step_time_s']:.4f} s, cadence {st['cadence_steps_per_min']:.1f} steps/min, "
              f"speed {st['speed_m_s']:.3f} m/s, step length {st['step_length_m']:.3f} m, "
              f"stance {st['stance_pct']:.1f} %")
        c = out["comparison"]["reference"]
        gvs = ", ".join(f"{j} {v['gvs']:.1f}°" for j, v in c["joints"].items())
        print(f"vs {c['reference']['title']}: GVS {gvs}; sagittal GPS {c['sagittal_gps']:.1f}°")
    return 0


def contact_line(c: dict) -> str:
    """The contact block in words."""
    if c["min_normal_force_n"] is None:
        return f"contact ({c['model']}): nothing simulated"
    text = f"contact ({c['model']}): smallest normal reaction {c['min_normal_force_n']:.1f} N"
    if c["violated"]:
        first = c["first_violation"]
        text += (f"; unilateral contact violated from step {first['step']} (t = {first['time_s']:.3f} s), "
                 f"{c['negative_normal_share_pct']:.1f} % of stance with a pulling ground")
    return text + (f"; friction ratio up to {c['max_friction_ratio']:.2f} "
                   f"({c['friction_above_1_share_pct']:.1f} % of stance above 1)")


def cmd_compare(args: argparse.Namespace) -> int:
    from pathogait.analysis.analyse import analyse

    out = analyse(_request(args, reference=args.reference, hip=args.hip))
    data = {"status": out["status"], "message": out["message"], "input": out["input"],
            "comparison": out["comparison"], "cycle_note": out["cycle_note"]}
    if args.json:
        _print_json(data)
        return 0
    if out["comparison"] is None:
        print(f"{out['status']}: {out['message']} — no gait cycle to compare")
        return 0
    c = out["comparison"]["reference"]
    print(f"{c['reference']['title']} ({out['status']})")
    for joint, v in c["joints"].items():
        print(f"  {joint:6s} GVS {v['gvs']:6.2f}°  r {v['correlation']:+.2f}  shift {v['timing_shift_percent']:+.0f} %")
    print(f"  sagittal GPS {c['sagittal_gps']:.2f}°")
    return 0


def cmd_references(args: argparse.Namespace) -> int:
    from pathogait.clinical.norms import list_norms

    refs = list_norms()
    if args.json:
        _print_json(refs)
    else:
        for r in refs:
            print(f"{r['id']:34s} n={r['n']:<3} {r['title']}")
    return 0


def cmd_reproduce(args: argparse.Namespace) -> int:
    from pathlib import Path

    from pathogait.paper.reproduce import run_cases, write_outputs

    cases = run_cases(side=args.side, max_steps=args.steps, gains=_gains(args), contact=args.contact)
    verdicts = write_outputs(cases, Path(args.out))
    print(f"assumptions: {verdicts[0]['assumptions']}" if verdicts else "no claim evaluated")
    for v in verdicts:
        print(f"{v['section']:14s} {v['verdict']:15s} {v['claim']}")
    print(f"wrote {args.out}/REPORT.md")
    return 0


def cmd_serve(args: argparse.Namespace) -> int:
    from pathogait.api.server import run

    return run(host=args.host, port=args.port, workers=args.workers)


def _axis(text: str):
    """An atlas axis from ``name:lo:hi:n``."""
    from pathogait.analysis.atlas import Axis

    try:
        name, lo, hi, n = text.split(":")
        return Axis(name, float(lo), float(hi), int(n))
    except ValueError:
        raise argparse.ArgumentTypeError(f"expected name:lo:hi:n, got {text!r}") from None
    except PathogaitError as exc:
        raise argparse.ArgumentTypeError(str(exc)) from None


def cmd_atlas(args: argparse.Namespace) -> int:
    from pathogait.analysis.atlas_dask import run_atlas

    def progress(done: int, total: int) -> None:
        print(f"\r{done}/{total} cells", end="", file=sys.stderr, flush=True)

    run = run_atlas(_request(args), args.x, args.y, args.out, scheduler=args.scheduler, workers=args.workers,
                    batch=args.batch, progress=None if args.json else progress)
    summary = {"out": args.out, "cells": len(run.frame), "walking": int(run.frame["walking"].sum()),
               "batches": run.batches, "computed_cells": run.computed, "seconds": run.seconds,
               "cells_per_s": run.computed / run.seconds if run.computed else None}
    if args.json:
        _print_json(summary)
    else:
        print(f"\n{summary['cells']} cells ({summary['walking']} walking) in {run.seconds:.1f} s, "
              f"{run.computed} computed now (the rest resumed from disk); wrote {args.out}")
    return 0


def build_parser() -> argparse.ArgumentParser:
    """The command-line parser of every subcommand."""
    parser = argparse.ArgumentParser(prog="pathogait", description=__doc__)
    sub = parser.add_subparsers(dest="command", required=True)
    sim = sub.add_parser("simulate", help="simulate a gait (normal by default) and summarise it")
    _add_gait_options(sim)
    _add_model_options(sim)
    sim.set_defaults(func=cmd_simulate)
    cmp_ = sub.add_parser("compare", help="compare a simulated gait cycle with a human reference")
    _add_gait_options(cmp_)
    _add_model_options(cmp_)
    cmp_.add_argument("--reference", default="fukuchi2018-adults", help="reference dataset id (see references)")
    cmp_.add_argument("--hip", choices=["flexion", "thigh_inclination"], default="flexion",
                      help="compare the hip as flexion or as thigh inclination (adults only)")
    cmp_.set_defaults(func=cmd_compare)
    refs = sub.add_parser("references", help="list the human reference datasets")
    refs.add_argument("--json", action="store_true")
    refs.set_defaults(func=cmd_references)
    rep = sub.add_parser("reproduce", help="run the paper's experiments: Figures 2-5 and REPORT.md")
    rep.add_argument("--out", required=True, help="output directory")
    rep.add_argument("--side", choices=["right", "left"], default="right", help="affected leg of the polio cases")
    rep.add_argument("--steps", type=int, default=40, help="maximum number of steps per case")
    _add_model_options(rep)
    rep.set_defaults(func=cmd_reproduce)
    srv = sub.add_parser("serve", help="serve the dashboard and the REST API")
    srv.add_argument("--host", default=None, help="bind address (default from settings: 127.0.0.1)")
    srv.add_argument("--port", type=int, default=None, help="port (default from settings: 8000)")
    srv.add_argument("--workers", type=int, default=None, help="simulation worker processes (default: cores)")
    srv.set_defaults(func=cmd_serve)
    atl = sub.add_parser("atlas", help="a preset over a grid of two parameters, on a Dask cluster (docs/atlas.md)")
    _add_gait_options(atl)
    _add_model_options(atl)
    atl.add_argument("--x", type=_axis, required=True, help="first axis, name:lo:hi:n (severity, step_length, "
                                                             "speed, clearance, knee_bias, lam, k)")
    atl.add_argument("--y", type=_axis, required=True, help="second axis, name:lo:hi:n")
    atl.add_argument("--out", required=True, help="output file, .parquet or .csv (resumes from <out>.parts/)")
    atl.add_argument("--scheduler", default=None, help="tcp://host:port of a running Dask scheduler "
                                                       "(default: a LocalCluster on this machine)")
    atl.add_argument("--workers", type=int, default=2, help="LocalCluster worker processes (default 2)")
    atl.add_argument("--batch", type=int, default=None, help="cells per Dask task (default: DEFAULT_BATCH of "
                                                             "pathogait.analysis.atlas_dask)")
    atl.set_defaults(func=cmd_atlas)
    return parser


def main(argv: list[str] | None = None) -> int:
    args = build_parser().parse_args(argv)
    try:
        return args.func(args)
    except PathogaitError as exc:
        print(f"pathogait: error: {exc}", file=sys.stderr)
        return 2


if __name__ == "__main__":
    sys.exit(main())
