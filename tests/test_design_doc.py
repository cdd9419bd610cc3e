"""The design document exists and every citation of it in the code lands on one of its sections."""

from __future__ import annotations

import re
from pathlib import Path

REPO = Path(__file__).resolve().parents[1]
DESIGN = REPO / "docs" / "design.md"
CITATION = re.compile(r"docs/design\.md §(\d+)")


def _sources():
    for folder, pattern in (("backend", "*.py"), ("scripts", "*.py"), ("frontend/js", "*.js"), ("tests", "*.py")):
        yield from (REPO / folder).rglob(pattern)
    yield REPO / "README.md"


def test_every_citation_names_a_section_of_the_design_document():
    sections = [int(n) for n in re.findall(r"^## §(\d+) ", DESIGN.read_text(), flags=re.MULTILINE)]
    assert sections == list(range(1, len(sections) + 1)) and len(sections) >= 7  # §1..§n in order, none missing
    cited = {}
    for path in _sources():
        for number in CITATION.findall(path.read_text()):
            cited.setdefault(int(number), []).append(path.relative_to(REPO).as_posix())
    assert cited, "no code cites docs/design.md"
    unknown = {n: paths for n, paths in cited.items() if n not in sections}
    assert not unknown, f"citations of sections the design document does not have: {unknown}"
