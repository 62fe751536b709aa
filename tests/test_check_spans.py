"""The locator of names inside definitions (kdsl/check/spans.py): exact carets, in linear work."""

from __future__ import annotations

from pathlib import Path

import pytest

import kdsl.check.spans as spans
from kdsl.check import check_model
from kdsl.frontend.loader import load_model
from kdsl.ir import Span


@pytest.fixture
def locators(monkeypatch: pytest.MonkeyPatch) -> list[spans.Locator]:
    """Every Locator the rules make, to read how many tokens their searches looked at."""
    made: list[spans.Locator] = []

    class Counted(spans.Locator):
        def __init__(self, *args, **kwargs) -> None:
            super().__init__(*args, **kwargs)
            made.append(self)

    monkeypatch.setattr(spans, "Locator", Counted)
    return made


def _long_relation(tmp_path: Path, terms: int) -> Path:
    """One relation, an `and` chain of ``terms`` terms on one line; the last names no relation."""
    chain = " and ".join(["x-EC(a, b)"] * (terms - 1) + ["x-ECC(a, b)"])
    path = tmp_path / "model.kdsl"
    path.write_text(f"class Thing\nrelation Long(a, b) = {chain}\n", encoding="utf-8")
    return path


def _check(path: Path) -> list[tuple[str, int, int]]:
    loaded = load_model(path)
    assert not loaded.diagnostics.has_errors, [d.message for d in loaded.diagnostics]
    check_model(loaded.model, loaded.diagnostics, loaded.sources)
    return [(d.code, d.span.line, d.span.column) for d in loaded.diagnostics.sorted() if d.is_error]


def test_locating_every_term_of_a_long_line_is_linear(tmp_path: Path, locators: list[spans.Locator]) -> None:
    """Each term's names are searched from the term on, not from the start of the line: the
    searches together look at no more tokens than the line has (7 a term)."""
    terms = 2000
    found = _check(_long_relation(tmp_path, terms))
    assert found == [("KD101", 2, len("relation Long(a, b) = ") + (terms - 1) * len("x-EC(a, b) and ") + 1)]
    (locator,) = locators
    assert 0 < locator.looked_at <= 7 * terms


def test_the_class_of_many_objects_on_one_line_is_found_once_each(tmp_path: Path, locators: list[spans.Locator]) -> None:
    """Each of the objects of ``t0, t1, ...: Nope`` looks for its class after its own name:
    a lookup each, not a scan to the end of the line each."""
    objects = 4000
    path = tmp_path / "model.kdsl"
    names = ", ".join(f"t{i}" for i in range(objects))
    path.write_text(f"class Thing\nscenario s\n    objects\n        {names}: Nope\n", encoding="utf-8")
    found = _check(path)
    assert found == [("KD101", 4, 9 + len(names) + len(": "))]
    (locator,) = locators
    assert 0 < locator.looked_at <= 2 * objects


def test_a_relation_of_20000_terms_is_checked(tmp_path: Path) -> None:
    """The size that took minutes when each search rescanned the line (now about a second)."""
    terms = 20_000
    found = _check(_long_relation(tmp_path, terms))
    assert found == [("KD101", 2, len("relation Long(a, b) = ") + (terms - 1) * len("x-EC(a, b) and ") + 1)]


def test_searches_start_at_the_span_and_find_repeated_names_in_order(tmp_path: Path) -> None:
    path = tmp_path / "m.kdsl"
    path.write_text('f(a, a) g(b, "a", a) # a\n  h(a,\n    a)\n', encoding="utf-8")
    loc = spans.Locator()
    g = Span(file=str(path), line=1, column=9, end_line=1, end_column=21)
    assert [(s.line, s.column) for s in loc.names(g, ["b", "a"])] == [(1, 11), (1, 19)]  # not the string
    h = Span(file=str(path), line=2, column=3, end_line=3, end_column=7)
    assert [(s.line, s.column) for s in loc.names(h, ["a", "a"])] == [(2, 5), (3, 5)]
    assert loc.name(g, "f") == g  # before the span: not found, the span itself
