"""Settings: the PATHOGAIT_ environment prefix, and every setting documented in README."""

from __future__ import annotations

import re
from pathlib import Path

from pathogait.api.settings import ENV_PREFIX, Settings

README = Path(__file__).resolve().parents[2] / "README.md"


def _rest_api_section() -> str:
    text = README.read_text(encoding="utf-8")
    return text.split("\n## REST API\n", 1)[1].split("\n## ", 1)[0]


def test_every_setting_is_documented_in_the_readme_table():
    documented = set(re.findall(r"^\| `(PATHOGAIT_[A-Z_]+)` \|", _rest_api_section(), flags=re.M))
    assert documented == {ENV_PREFIX + name.upper() for name in Settings.model_fields}


def test_settings_come_from_the_environment(monkeypatch, tmp_path):
    monkeypatch.setenv("PATHOGAIT_WORKERS", "3")
    monkeypatch.setenv("PATHOGAIT_SIM_TIMEOUT_S", "2.5")
    monkeypatch.setenv("PATHOGAIT_CORS_ORIGINS", "http://a.example, http://b.example")
    monkeypatch.setenv("PATHOGAIT_FRONTEND_DIR", str(tmp_path))
    s = Settings()
    assert (s.workers, s.worker_count, s.sim_timeout_s) == (3, 3, 2.5)
    assert s.cors_origins == ["http://a.example", "http://b.example"] and s.frontend_path == tmp_path.resolve()
    assert Settings(workers=1).workers == 1  # explicit values win


def test_defaults_bind_loopback_with_no_cors(monkeypatch):
    for name in Settings.model_fields:
        monkeypatch.delenv(ENV_PREFIX + name.upper(), raising=False)
    s = Settings()
    assert (s.host, s.port, s.cors_origins, s.workers) == ("127.0.0.1", 8000, [], None)
    assert s.worker_count >= 1 and s.frontend_path.name == "frontend"
