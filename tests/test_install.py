"""A real install: the wheel built from the checkout, installed into a fresh virtual environment and run from
another folder, finds its reference data and dashboard inside the package; an editable install reads the
checkout's folders; /docs needs nothing from outside.

The two ``install`` tests build and install the package (about a minute) and the first simulation of the
fresh install builds the compiled kernels (about 25 s of CPU): they are the suite's slowest
(``-m "not install"`` leaves them out). The virtual environments see this interpreter's site-packages, as
with ``--system-site-packages``, so that numpy, scipy and numba are not downloaded again; pathogait itself
comes from the wheel or the copy (``--ignore-installed``), and each test checks that the package imported is
the installed one.
"""

from __future__ import annotations

import json
import os
import re
import shutil
import site
import socket
import subprocess
import sys
import time
import urllib.request
from pathlib import Path

import pytest

from pathogait.api.docs import SWAGGER_UI
from pathogait.resources import CHECKOUT, FOLDERS, shipped_folder

REPO = Path(__file__).resolve().parents[1]
#: What a build reads from the checkout.
SOURCES = ("pyproject.toml", "setup.py", "README.md", "backend", "data", "frontend")
#: Longest wait for one command (s): a build, an install, or the first simulation compiling the kernels.
COMMAND_TIMEOUT_S = 900


def _run(args, cwd, env=None, timeout=COMMAND_TIMEOUT_S) -> str:
    done = subprocess.run([str(a) for a in args], cwd=cwd, env=env, capture_output=True, text=True, timeout=timeout)
    assert done.returncode == 0, f"{args}: exit {done.returncode}\n{done.stdout[-3000:]}\n{done.stderr[-3000:]}"
    return done.stdout


def _clean_env(**extra) -> dict:
    """The environment of a user's shell: no PYTHONPATH, no pathogait or numba settings."""
    env = {k: v for k, v in os.environ.items()
           if k != "PYTHONPATH" and not k.startswith(("PATHOGAIT_", "NUMBA_"))}
    return {**env, **extra}


def _copy_sources(dest: Path) -> Path:
    ignore = shutil.ignore_patterns("__pycache__", "*.pyc", "*.nbi", "*.nbc", "*.egg-info", "build")
    dest.mkdir(parents=True)
    for name in SOURCES:
        src = REPO / name
        if src.is_dir():
            shutil.copytree(src, dest / name, ignore=ignore)
        else:
            shutil.copy2(src, dest / name)
    return dest


def _install(tmp_path: Path, *what) -> tuple[Path, Path]:
    """A fresh venv with pathogait installed by ``pip install <what>``: its bin folder, and an empty folder
    elsewhere to run it from; checks that the venv imports that pathogait, not the one of the system.

    The venv sees this interpreter's site-packages (numpy, scipy, numba, ...) through a path file, like
    ``--system-site-packages`` but without running that folder's own path files: a contributor's editable
    install of pathogait there would come first on sys.path and hide the one under test.
    """
    venv = tmp_path / "venv"
    _run([sys.executable, "-m", "venv", venv], cwd=tmp_path)
    python = venv / "bin" / "python"
    (site_dir,) = (venv / "lib").glob("python3*/site-packages")
    (site_dir / "system-site-packages.pth").write_text("\n".join(site.getsitepackages()) + "\n")
    _run([python, "-m", "pip", "install", "-q", "--no-deps", "--ignore-installed", *what], cwd=tmp_path)
    elsewhere = tmp_path / "elsewhere"
    elsewhere.mkdir()
    where = _run([python, "-c", "import pathogait; print(pathogait.__file__)"], elsewhere, _clean_env())
    assert Path(where.strip()).is_relative_to(tmp_path), where
    return venv / "bin", elsewhere


def _free_port() -> int:
    with socket.socket() as s:
        s.bind(("127.0.0.1", 0))
        return s.getsockname()[1]


def _get(url: str, timeout: float = 5) -> tuple[int, bytes]:
    with urllib.request.urlopen(url, timeout=timeout) as r:
        return r.status, r.read()


def _post(url: str, body: dict, timeout: float) -> dict:
    request = urllib.request.Request(url, json.dumps(body).encode(), {"Content-Type": "application/json"})
    with urllib.request.urlopen(request, timeout=timeout) as r:
        return json.load(r)


@pytest.fixture(scope="module")
def wheel(tmp_path_factory) -> Path:
    """The wheel built from a copy of the checkout (the build writes nothing into the checkout)."""
    root = tmp_path_factory.mktemp("build")
    src = _copy_sources(root / "src")
    _run([sys.executable, "-m", "pip", "wheel", "--no-deps", "-q", "-w", root / "dist", src], cwd=root)
    (found,) = (root / "dist").glob("pathogait-*.whl")
    return found


@pytest.mark.install
def test_the_wheel_installed_elsewhere_serves_the_dashboard_and_simulates(wheel, tmp_path):
    bin_dir, elsewhere = _install(tmp_path, "--no-index", wheel)
    env = _clean_env()

    listed = _run([bin_dir / "pathogait", "references"], elsewhere, env)
    assert "fukuchi2018-adults" in listed and "schwartz2008-children" in listed
    as_module = _run([bin_dir / "python", "-m", "pathogait", "references", "--json"], elsewhere, env)
    assert [r["id"] for r in json.loads(as_module)] == re.findall(r"^(\S+)\s", listed, re.M)

    port = _free_port()
    url = f"http://127.0.0.1:{port}"
    log = (tmp_path / "serve.log").open("w")
    server = subprocess.Popen([bin_dir / "pathogait", "serve", "--port", str(port), "--workers", "1"],
                              cwd=elsewhere, env=env, stdout=log, stderr=subprocess.STDOUT)
    try:
        deadline = time.monotonic() + 120
        while True:
            assert server.poll() is None and time.monotonic() < deadline, (tmp_path / "serve.log").read_text()
            try:
                status, body = _get(url + "/api/health")
                break
            except OSError:
                time.sleep(0.3)
        assert json.loads(body)["status"] in ("warming", "ok")
        assert _get(url + "/") == (200, (REPO / "frontend" / "index.html").read_bytes())
        for asset in ("js/main.js", "css/base.css", "vendor/plotly-4.1.2.min.js"):
            assert _get(f"{url}/{asset}")[1] == (REPO / "frontend" / asset).read_bytes(), asset
        assert f"/vendor/{SWAGGER_UI}-bundle.js".encode() in _get(url + "/docs")[1]
        out = _post(url + "/api/simulate?detail=full", {"max_steps": 3}, timeout=COMMAND_TIMEOUT_S)
        assert out["status"] == "walking-not-converged" and len(out["cycle"]["percent"]) == 101
        assert out["reference_curves"]["id"] == "fukuchi2018-adults"
        assert json.loads(_get(url + "/api/health")[1])["status"] == "ok"
    finally:
        server.terminate()
        server.wait(30)
        log.close()


@pytest.mark.install
def test_an_editable_install_reads_the_checkout_folders(tmp_path):
    src = _copy_sources(tmp_path / "src")
    bin_dir, elsewhere = _install(tmp_path, "-e", src)
    env = _clean_env()
    code = "import pathogait.resources as r; print(r.shipped_folder('data')); print(r.shipped_folder('frontend'))"
    data, frontend = _run([bin_dir / "python", "-c", code], elsewhere, env).split()
    assert (Path(data), Path(frontend)) == (src / "data", src / "frontend")
    assert "fukuchi2018-adults" in _run([bin_dir / "pathogait", "references"], elsewhere, env)


def test_the_checkout_reads_its_own_folders_and_the_variables_override(monkeypatch, tmp_path):
    for name, variable in FOLDERS.items():
        monkeypatch.delenv(variable, raising=False)
        assert shipped_folder(name) == CHECKOUT / name == REPO / name
        monkeypatch.setenv(variable, str(tmp_path))
        assert shipped_folder(name) == tmp_path.resolve()


def test_docs_load_only_vendored_assets(client):
    page = client.get("/docs").text
    sources = re.findall(r'(?:src|href)=["\']([^"\']+)', page)
    assert sources and all(s.startswith("/") and not s.startswith("//") for s in sources), sources
    assert "https://" not in page and "http://" not in page
    vendor = REPO / "frontend" / "vendor"
    for suffix in ("-bundle.js", ".css", "-favicon-32x32.png", ".LICENSE.txt"):
        assert (vendor / f"{SWAGGER_UI}{suffix}").is_file(), suffix
    assert client.get("/redoc").status_code == 404
