"""docs/design.md is the design the code cites: every ``docs/design.md §N`` in the repository
and in the generated libraries names a section that exists, nothing cites a design file
outside the repository, and the paper is cited by its title, never as "the seed"."""

from __future__ import annotations

import re
from pathlib import Path

ROOT = Path(__file__).resolve().parents[2]
DESIGN = ROOT / "docs" / "design.md"
#: where citations live: the package, templates, tests, the bench harness, the standard
#: libraries and the top-level documents
SOURCES = ("pgagen", "templates", "tests", "bench", "generated", "docs")
SUFFIXES = {".py", ".j2", ".md", ".toml", ".h", ".hpp", ".rs", ".glsl", ".comp", ".json"}
CITATION = re.compile(r"docs/design\.md (?:section |§)(\d+)(?:-(\d+))?((?:, §\d+)*)")
#: "seed" for the paper: "the seed", "seed's", "seed eq. / § / Table / Figure / section"
SEED_PAPER = re.compile(r"\bthe seed\b(?![ -]?(?:value|of the|for|=))|\bseed's\b|"
                        r"\bseed (?:§|eq\.|Table|Figure|section|= Dorst|⋆)", re.IGNORECASE)


def _files():
    yield ROOT / "README.md"
    for top in SOURCES:
        for path in sorted((ROOT / top).rglob("*")):
            if path.is_file() and path.suffix in SUFFIXES and ".venv" not in path.parts:
                yield path


def _sections() -> set[int]:
    return {int(m) for m in re.findall(r"^## (\d+)\. ", DESIGN.read_text(), re.MULTILINE)}


def test_design_sections_are_numbered_in_order():
    numbers = [int(m) for m in re.findall(r"^## (\d+)\. ", DESIGN.read_text(), re.MULTILINE)]
    assert numbers == list(range(1, len(numbers) + 1)) and len(numbers) >= 15


def test_every_design_citation_names_a_section():
    sections, bad, seen = _sections(), [], 0
    for path in _files():
        for m in CITATION.finditer(path.read_text(errors="replace")):
            seen += 1
            cited = {int(m.group(1))} | ({int(m.group(2))} if m.group(2) else set())
            cited |= {int(n) for n in re.findall(r"\d+", m.group(3))}
            if not cited <= sections:
                bad.append(f"{path.relative_to(ROOT)}: {m.group(0)}")
    assert seen > 50 and not bad, bad


def test_no_outside_design_file_and_no_seed_for_the_paper():
    bad = []
    for path in _files():
        if path == Path(__file__).resolve():
            continue
        for n, line in enumerate(path.read_text(errors="replace").splitlines(), 1):
            if "DESIGN.md" in line or SEED_PAPER.search(line):
                bad.append(f"{path.relative_to(ROOT)}:{n}: {line.strip()[:80]}")
    assert not bad, bad
