"""``python -m pathogait``: the same command line as ``pathogait``."""

import sys

from pathogait.cli import main

if __name__ == "__main__":
    sys.exit(main())
