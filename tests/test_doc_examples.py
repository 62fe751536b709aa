"""Every model example in the documentation is valid kdsl: the language reference cannot drift."""

from __future__ import annotations

import re

import pytest

from kdsl.diagnostics import render
from kdsl.syntax.parser import parse_text
from tests.conftest import ROOT

DOCS = [ROOT / "README.md", *sorted((ROOT / "docs").glob("*.md"))]
FENCE = re.compile(r"^```kdsl\n(.*?)^```", re.M | re.S)


def examples() -> list[tuple[str, int, str]]:
    out = []
    for doc in DOCS:
        text = doc.read_text(encoding="utf-8")
        for m in FENCE.finditer(text):
            line = text[: m.start()].count("\n") + 2
            out.append((doc.relative_to(ROOT).as_posix(), line, m.group(1)))
    return out


def test_the_language_reference_has_examples() -> None:
    assert len([e for e in examples() if e[0] == "docs/language.md"]) >= 10


@pytest.mark.parametrize("doc,line,text", examples(), ids=lambda v: str(v) if isinstance(v, (int, str)) and len(str(v)) < 40 else "")
def test_example_parses(doc: str, line: int, text: str) -> None:
    tree, error = parse_text(text, f"{doc}:{line}")
    assert error is None, f"{doc}, example at line {line}:\n{render(error)}"
