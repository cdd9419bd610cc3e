"""The committed generated modules are what their generators produce now."""

import subprocess
import sys
from pathlib import Path

import pytest

ROOT = Path(__file__).resolve().parents[1]


@pytest.mark.parametrize("script", ["generate_dynamics.py", "generate_fast.py"])
def test_generated_module_is_current(script):
    pytest.importorskip("sympy")
    out = subprocess.run([sys.executable, str(ROOT / "scripts" / script), "--check"], capture_output=True, text=True)
    assert out.returncode == 0, out.stderr
