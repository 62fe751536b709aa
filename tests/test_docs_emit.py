"""The docs target: a model reference and a Mermaid class diagram that cover the whole model."""

from __future__ import annotations

import re

import pytest

from kdsl.emit.docs import DocsEmitter
from kdsl.frontend.loader import load_model
from tests.conftest import KITTING


@pytest.fixture(scope="module")
def kitting():
    loaded = load_model(KITTING)
    assert not loaded.diagnostics.has_errors
    return loaded.model


@pytest.fixture(scope="module")
def files(kitting):
    return DocsEmitter().emit(kitting)


def test_reference_has_a_section_per_class_action_and_scenario(kitting, files):
    text = files["docs/model.md"]
    anchors = set(re.findall(r'<a id="([^"]+)"></a>', text))
    for c in kitting.classes:
        assert f"class-{c.name.lower()}" in anchors
    for a in kitting.actions:
        assert f"action-{a.name.lower()}" in anchors
    for s in kitting.scenarios:
        assert f"scenario-{s.name.lower()}" in anchors
    for link in set(re.findall(r"\]\(#([^)]+)\)", text)) - {"classes", "simple-types", "relations", "predicates",
                                                          "functions", "actions", "scenarios", "use-cases"}:
        assert link in anchors, f"dangling link #{link}"


def test_reference_lists_every_precondition_effect_and_failure(kitting, files):
    text = files["docs/model.md"]
    put_part = text[text.index('<a id="action-put-part"></a>') :]
    put_part = put_part[: put_part.index("### ", 5)]
    assert "quantity-kit(kit, partstray) < capacity-kit(kit, partstray)" in put_part
    assert "increase quantity-kit(kit, partstray) by 1" in put_part
    action = next(a for a in kitting.actions if a.name == "put-part")
    for f in action.failures:
        assert f"| {f.description} | {f.occurrence}% |" in put_part
        for e in f.effects:
            assert f"{e.description} ({e.severity})" in put_part


def test_class_diagram_has_every_class_and_inheritance_edge(kitting, files):
    text = files["docs/classes.mmd"]
    assert text.startswith("classDiagram\n")
    declared = set(re.findall(r"^    class (\S+)", text, re.M))
    assert declared == {c.name for c in kitting.classes}
    edges = set(re.findall(r"^    (\S+) <\|-- (\S+)$", text, re.M))
    assert edges == {(c.parent, c.name) for c in kitting.classes if c.parent}
    refs = re.findall(r"^    (\S+) --> \"[^\"]+\" (\S+) : (\S+)$", text, re.M)
    expected = {(c.name, a.type, a.name) for c in kitting.classes for a in c.attributes if a.ref}
    assert set(refs) == expected


def test_markdown_layout_is_tidy_and_deterministic(kitting, files):
    text = files["docs/model.md"]
    assert "\n\n\n" not in text and text.endswith("\n") and not text.endswith("\n\n")
    assert DocsEmitter().emit(kitting) == files
