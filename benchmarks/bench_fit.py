"""Wall time of POST /api/fit (the closest simulated pathology) on a fresh server: cold, then again (cached).

    python benchmarks/bench_fit.py [--workers 2] [--subject WBDS01] [--polio 60]

Starts `pathogait serve` on a free loopback port, fits one stored adult's curves (the example file of
"Add measured gait") and, with --polio P, the model's own poliomyelitis P % cycle; each is posted twice, the
second time every analysis is a cache hit. Prints the command, then per case: seconds cold and cached,
analyses simulated, the closest preset and its severity; then each case's whole ranking. Bounded: one request per phase, each at most 600 s.
"""

from __future__ import annotations

import argparse
import csv
import io
import os
import shlex
import signal
import sys
import time

import httpx

from bench_api import start_server

ANGLES = ("percent", "hip_flexion_deg", "knee_flexion_deg", "ankle_dorsiflexion_deg")


def timed_fit(url: str, curves: dict) -> tuple[float, dict]:
    start = time.perf_counter()
    response = httpx.post(url + "/api/fit", json={"curves": curves}, timeout=600)
    response.raise_for_status()
    return time.perf_counter() - start, response.json()


def main(argv: list[str] | None = None) -> int:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--workers", type=int, default=os.cpu_count() or 1, help="server's worker processes")
    parser.add_argument("--subject", default="WBDS01", help="stored adult of fukuchi2018-adults")
    parser.add_argument("--polio", type=float, default=None, help="also fit the model's polio cycle at this %%")
    args = parser.parse_args(argv)
    print("command:", shlex.join([sys.executable, *sys.argv]))
    process, url = start_server(args.workers)
    try:
        rows = list(csv.DictReader(io.StringIO(httpx.get(
            f"{url}/api/references/fukuchi2018-adults/subjects/{args.subject}.csv", timeout=60).text)))
        cases = {f"adult {args.subject}": {k: [float(r[k]) for r in rows] for k in ANGLES}}
        if args.polio is not None:
            out = httpx.post(url + "/api/simulate", json={"pathology": {"preset": "poliomyelitis",
                                                                        "severity": args.polio}}, timeout=600).json()
            leg = out["cycle"]["legs"][out["cycle"]["side"]]
            cases[f"model polio {args.polio:g} %"] = {"percent": out["cycle"]["percent"],
                                                      **{k: leg[k] for k in ANGLES[1:]}}
        results = []
        for name, curves in cases.items():
            cold, answer = timed_fit(url, curves)
            warm, _ = timed_fit(url, curves)
            results.append((name, cold, warm, answer))
    finally:
        process.send_signal(signal.SIGINT)
        process.wait(timeout=30)
    print(f"server {url}, {args.workers} workers")
    print(f"{'case':22s} {'cold s':>7s} {'cached s':>8s} {'analyses':>8s}  closest")
    for name, cold, warm, answer in results:
        first = answer["ranking"][0]
        analyses = sum(r["evaluated"] for r in answer["ranking"])
        print(f"{name:22s} {cold:7.2f} {warm:8.2f} {analyses:8d}  {first['preset']} {first['severity_pct']} % "
              f"({first['distance_deg']:.3f}°), ties: {', '.join(answer['ties']) or 'none'}")
    for name, _, _, answer in results:
        print(f"{name} ranking (tie_deg {answer['tie_deg']:.2f}°): " + "; ".join(_row(r) for r in answer["ranking"]))
    return 0


def _row(row: dict) -> str:
    """A ranking row: preset, its closest severity and its distance (or why it has none)."""
    if row["distance_deg"] is None:
        return f"{row['preset']} does not walk"
    severity = "" if row["severity_pct"] is None else f" {row['severity_pct']:.2f} %"
    return f"{row['preset']}{severity} {row['distance_deg']:.3f}°"


if __name__ == "__main__":
    sys.exit(main())
