"""The OWL target's checks: what it cannot write is an error at the model source, before any output."""

from __future__ import annotations

import pytest

from kdsl.build import compile_model
from kdsl.diagnostics import render
from tests.conftest import ROOT, golden

BAD = ROOT / "tests" / "data" / "owl" / "bad"

# case folder → (code, line, column) of the OWL target's diagnostic
EXPECTED = {
    "predicate-with-three-parameters": ("KD201", 6, 34),
    "function-with-three-parameters": ("KD201", 6, 33),
    "relation-on-swapped-arguments": ("KD201", 7, 25),
    "unary-relation": ("KD201", 6, 10),
    "predicate-class-is-a-relation": ("KD304", 7, 11),
    "predicate-classes-differ-in-case": ("KD304", 7, 11),
    "ontology-named-soap": ("KD304", 2, 10),
    "namespace-with-a-space": ("KD201", 2, 10),
    "predicate-named-like-a-soap-term": ("KD304", 6, 11),
}


def test_every_case_has_an_expectation():
    assert sorted(p.name for p in BAD.iterdir()) == sorted(EXPECTED)


@pytest.mark.parametrize("case", sorted(EXPECTED))
def test_the_owl_target_reports_it_at_its_source(case, monkeypatch, update_golden):
    monkeypatch.chdir(ROOT)  # diagnostics show paths relative to the working folder
    result = compile_model(BAD.relative_to(ROOT) / case, ["owl"])
    assert not result.files
    owl = [d for d in result.diagnostics.sorted() if d.code in ("KD201", "KD304")]
    assert [(d.code, d.span.line, d.span.column) for d in owl] == [EXPECTED[case]]
    assert not [d for d in result.diagnostics.errors if d not in owl]  # the semantic rules accept the model
    golden(BAD / case / "expected.txt", "\n".join(render(d, result.sources) for d in owl) + "\n", update_golden)
