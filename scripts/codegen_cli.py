"""Shared command line of the code generators: write the generated module, or ``--check`` that it is current."""

from __future__ import annotations

import argparse
import sys
from pathlib import Path
from typing import Callable


def run(generate: Callable[[], str], default_out: Path, doc: str, script: str) -> int:
    """Parse ``--check`` / ``--out``; write ``generate()`` to the module or compare it with the committed one."""
    parser = argparse.ArgumentParser(description=doc, formatter_class=argparse.RawDescriptionHelpFormatter)
    parser.add_argument("--check", action="store_true", help="only check that the committed module is current")
    parser.add_argument("--out", type=Path, default=default_out, help="where to write the module")
    args = parser.parse_args()
    code = generate()
    if args.check:
        current = args.out.read_text() if args.out.exists() else ""
        if current != code:
            print(f"{args.out} is out of date: run {script}", file=sys.stderr)
            return 1
        print(f"{args.out} is current")
        return 0
    args.out.write_text(code)
    print(f"wrote {args.out}")
    return 0
