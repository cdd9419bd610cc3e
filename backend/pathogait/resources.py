"""The folders pathogait reads at run time: the human reference data and the dashboard's static files.

An installed wheel carries them inside the package, as ``pathogait/data`` and ``pathogait/frontend`` (the build
maps the repository's ``data/`` and ``frontend/`` there, see pyproject.toml); a source checkout (editable install
or ``PYTHONPATH=backend``) reads them where they live in the repository. An environment variable overrides both.
"""

from __future__ import annotations

import os
from importlib.resources import files
from pathlib import Path

#: The repository root when the package runs from a source checkout (backend/pathogait/..).
CHECKOUT = Path(__file__).resolve().parents[2]
#: Each shipped folder: the environment variable that overrides it.
FOLDERS = {"data": "PATHOGAIT_DATA_DIR", "frontend": "PATHOGAIT_FRONTEND_DIR"}


def shipped_folder(name: str) -> Path:
    """The absolute path of folder ``name`` ("data" or "frontend"): its environment variable if set, else the
    copy inside the installed package, else the source checkout's (which may be missing; callers say so)."""
    if override := os.environ.get(FOLDERS[name]):
        return Path(override).resolve()
    packaged = files("pathogait").joinpath(name)
    if packaged.is_dir():
        return Path(str(packaged)).resolve()
    return CHECKOUT / name
