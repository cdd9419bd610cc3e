"""The public API (lazy: ``import pathogait`` compiles nothing) and the example notebook, executed as a reader would."""

from __future__ import annotations

import subprocess
import sys
from pathlib import Path

import pytest

import pathogait

NOTEBOOK = Path(__file__).resolve().parents[1] / "examples" / "pathogait-research.ipynb"


def test_import_pathogait_is_light():
    code = "import sys, pathogait; print(sorted(m for m in ('numba', 'pandas', 'scipy', 'fastapi') if m in sys.modules))"
    out = subprocess.run([sys.executable, "-c", code], capture_output=True, text=True, check=True).stdout
    assert out.strip() == "[]"


def test_every_public_name_resolves_to_its_defining_object():
    from pathogait.analysis import atlas, sweep
    from pathogait.clinical import norms
    from pathogait.engine import walk

    assert {"simulate", "analyse", "sweep", "atlas", "PRESETS", "list_references", "load_reference"} <= set(pathogait.__all__)
    for name in pathogait.__all__:
        assert getattr(pathogait, name) is not None
    assert pathogait.simulate is walk.simulate and pathogait.sweep is sweep.sweep and pathogait.atlas is atlas.atlas
    assert pathogait.load_reference is norms.load_norms
    with pytest.raises(AttributeError):
        pathogait.nothing_here  # noqa: B018


def test_the_example_notebook_runs():
    nbformat = pytest.importorskip("nbformat")
    nbclient = pytest.importorskip("nbclient")
    pytest.importorskip("distributed")
    notebook = nbformat.read(NOTEBOOK, as_version=4)
    nbclient.NotebookClient(notebook, timeout=600, kernel_name="python3").execute()
    outputs = "\n".join(o.get("text", "") + str(o.get("data", {}).get("text/plain", ""))
                        for c in notebook.cells if c.cell_type == "code" for o in c.outputs)
    assert "walking-converged - step time" in outputs and "sagittal GPS" in outputs
    assert "edges; e.g." in outputs and "polio-atlas.parquet" in outputs
    assert not any(o.get("output_type") == "error" for c in notebook.cells if c.cell_type == "code" for o in c.outputs)
