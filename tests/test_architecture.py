"""The layout is the architecture: each subpackage imports only the layers below it (README, "Architecture")."""

from __future__ import annotations

import ast
from pathlib import Path

import pytest

PACKAGE = Path(__file__).resolve().parents[1] / "backend" / "pathogait"

#: Each layer and what it may import from pathogait (besides itself). The shared words (vocabulary, errors) and
#: the shipped folders (resources) are open to every layer; the entry points (cli, __main__, the package's public
#: API) may import anything.
ALLOWED = {
    "physics": {"errors", "vocabulary", "resources"},
    "control": {"physics", "errors", "vocabulary", "resources"},
    "engine": {"control", "physics", "errors", "vocabulary", "resources"},
    "clinical": {"engine", "control", "physics", "errors", "vocabulary", "resources"},
    "analysis": {"clinical", "engine", "control", "physics", "errors", "vocabulary", "resources"},
    "paper": {"analysis", "clinical", "engine", "control", "physics", "errors", "vocabulary", "resources"},
    "api": {"analysis", "clinical", "engine", "control", "physics", "errors", "vocabulary", "resources", "__init__"},
    "errors": set(),
    "vocabulary": set(),
    "resources": set(),
}
ENTRY_POINTS = {"cli", "__main__", "__init__"}


def _layer(path: Path) -> str:
    rel = path.relative_to(PACKAGE)
    return rel.parts[0] if len(rel.parts) > 1 else rel.stem


def _imported_layers(path: Path) -> set[str]:
    tree = ast.parse(path.read_text(), str(path))
    names: set[str] = set()
    for node in ast.walk(tree):
        if isinstance(node, ast.ImportFrom):
            assert node.level == 0, f"{path.name}: relative import (write pathogait.<layer>...)"
            module = node.module or ""
            if module == "pathogait":
                names.update("__init__" if a.name == "__version__" else a.name for a in node.names)
            elif module.startswith("pathogait."):
                names.add(module.split(".")[1])
        elif isinstance(node, ast.Import):
            names.update(a.name.split(".")[1] for a in node.names if a.name.startswith("pathogait."))
    return names


MODULES = sorted(p for p in PACKAGE.rglob("*.py") if _layer(p) not in ENTRY_POINTS)


def test_every_module_belongs_to_a_known_layer():
    unknown = {str(p.relative_to(PACKAGE)) for p in MODULES if _layer(p) not in ALLOWED}
    assert not unknown, f"modules outside the documented layers: {sorted(unknown)}"


@pytest.mark.parametrize("path", MODULES, ids=lambda p: str(p.relative_to(PACKAGE)))
def test_imports_point_down_the_layers(path):
    layer = _layer(path)
    wrong = _imported_layers(path) - ALLOWED.get(layer, set()) - {layer}
    assert not wrong, f"{path.relative_to(PACKAGE)} ({layer}) imports {sorted(wrong)}"


def test_no_layer_imports_the_web_stack_but_the_api():
    for path in MODULES:
        if _layer(path) == "api":
            continue
        tree = ast.parse(path.read_text())
        roots = {a.name.split(".")[0] for n in ast.walk(tree) if isinstance(n, ast.Import) for a in n.names}
        roots |= {(n.module or "").split(".")[0] for n in ast.walk(tree) if isinstance(n, ast.ImportFrom)}
        assert not roots & {"fastapi", "starlette", "pydantic", "uvicorn"}, path.name


def test_no_citation_points_outside_the_repository():
    repo = PACKAGE.parents[1]
    for path in list(PACKAGE.rglob("*.py")) + list((repo / "scripts").glob("*.py")) + list((repo / "frontend" / "js").glob("*.js")):
        assert "DESIGN.md" not in path.read_text(), f"{path.relative_to(repo)} cites DESIGN.md (use docs/design.md)"


def _readme_tree() -> dict[str, set[str]]:
    """README's tree of backend/pathogait: folder ('' for the package itself) → the module files it names. A
    line indented under a folder continues it; a deeper ``name/`` is its subfolder."""
    text = (PACKAGE.parents[1] / "README.md").read_text()
    block = text[text.index("```\nbackend/pathogait/\n") + 4:]
    block = block[:block.index("```")]
    tree: dict[str, set[str]] = {}
    top = ""
    for line in block.splitlines()[1:]:
        if not line.startswith("  "):
            break  # the package's tree ends where the top-level folders begin
        words, deep = line.split(), line.startswith("   ")
        if words[0].endswith("/"):
            name = words.pop(0).rstrip("/")
            folder = f"{top}/{name}" if deep else name
            top = top if deep else name
        else:
            folder = top if deep else ""
        tree.setdefault(folder, set()).update(w for w in words if w.endswith(".py"))
    return tree


def test_the_readme_tree_matches_the_folders():
    listed = {f"{folder}/{name}".lstrip("/") for folder, names in _readme_tree().items() for name in names}
    actual = {str(p.relative_to(PACKAGE)) for p in PACKAGE.rglob("*.py") if p.name != "__init__.py"}
    assert listed == actual, f"not in README: {sorted(actual - listed)}; not on disk: {sorted(listed - actual)}"
