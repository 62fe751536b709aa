"""The shared class index (kdsl/lower/classes.py) on sound and broken class models, and the
views built on it agreeing with it on the kitting model."""

from __future__ import annotations

from decimal import Decimal

import pytest

from kdsl import ir
from kdsl.frontend.loader import load_model
from kdsl.lower.classes import ClassIndex
from kdsl.lower.owl_names import ClassIndex as OwlIndex
from kdsl.lower.relational import Relational
from kdsl.lower.xml_model import XmlModel
from tests.conftest import KITTING


def _attr(name: str, type_: str = "decimal") -> ir.Attribute:
    return ir.Attribute(name=name, type=type_)


def _model() -> ir.Model:
    return ir.Model(
        types=(
            ir.SimpleType(name="Length", base="decimal", bounds=(ir.Bound(op=">", value=Decimal(0)),)),
            ir.SimpleType(name="Short", base="Length", bounds=(ir.Bound(op="<", value=Decimal(1)),)),
            ir.SimpleType(name="Colour", base="NMTOKEN", values=("red", "green")),
            ir.SimpleType(name="Loop1", base="Loop2"),
            ir.SimpleType(name="Loop2", base="Loop1"),
            ir.SimpleType(name="Length", base="string"),  # a second definition: ignored
        ),
        classes=(
            ir.Class(name="Thing", abstract=True, attributes=(_attr("X"), _attr("Y"))),
            ir.Class(name="Part", parent="Thing", attributes=(_attr("Z"), _attr("X", "Length"))),
            ir.Class(name="Gear", parent="Part"),
            ir.Class(name="Tray", parent="Thing", abstract=True),
            ir.Class(name="Orphan", parent="Nowhere", attributes=(_attr("W"),)),
            ir.Class(name="Ping", parent="Pong"),
            ir.Class(name="Pong", parent="Ping"),
            ir.Class(name="Self", parent="Self"),
            ir.Class(name="Part", parent="Orphan"),  # a second definition: ignored
        ),
    )


@pytest.fixture
def index() -> ClassIndex:
    return ClassIndex(_model())


def test_the_first_definition_of_a_name_wins(index):
    assert list(index.classes) == ["Thing", "Part", "Gear", "Tray", "Orphan", "Ping", "Pong", "Self"]
    assert index.classes["Part"].parent == "Thing"
    assert index.types["Length"].base == "decimal"


def test_kinds_of_names(index):
    assert index.is_class("Gear") and not index.is_class("Length") and not index.is_class("Nowhere")
    assert index.is_simple_type("Length") and index.is_simple_type("Colour") and not index.is_simple_type("decimal")
    assert index.is_enum("Colour") and not index.is_enum("Length") and not index.is_enum("Gear")


def test_ancestors_stop_at_unknown_names_and_cycles(index):
    assert index.ancestors("Gear") == ["Gear", "Part", "Thing"]
    assert index.ancestors("Orphan") == ["Orphan"]
    assert index.ancestors("Ping") == ["Ping", "Pong"]
    assert index.ancestors("Self") == ["Self"]
    assert index.ancestors("Nowhere") == []
    index.ancestors("Gear").append("spoilt")  # a copy: the index keeps its own
    assert index.ancestors("Gear") == ["Gear", "Part", "Thing"]


def test_parents_children_and_roots(index):
    assert [index.parent(n) for n in ("Gear", "Thing", "Orphan", "Ping", "Self", "Nowhere")] == [
        "Part", None, None, "Pong", None, None,
    ]
    assert index.children == {"Thing": ["Part", "Tray"], "Part": ["Gear"], "Pong": ["Ping"], "Ping": ["Pong"]}
    assert index.hierarchy_roots() == ["Thing", "Orphan"]


def test_subclasses_and_conformance(index):
    assert index.subclasses("Thing") == ["Thing", "Part", "Gear", "Tray"]
    assert index.concrete_below("Thing") == ["Part", "Gear"]
    assert index.subclasses("Nowhere") == [] and index.subclasses("Ping") == ["Ping", "Pong"]
    assert index.conforms("Gear", "Thing") and index.conforms("Gear", "Gear")
    assert not index.conforms("Thing", "Gear") and not index.conforms("Orphan", "Nowhere")


def test_attributes_root_first_and_declarations_nearest_first(index):
    assert [(o, a.name) for o, a in index.attributes("Gear")] == [("Thing", "X"), ("Thing", "Y"), ("Part", "Z"), ("Part", "X")]
    owner, attr = index.declaration("Gear", "X")
    assert (owner, attr.type) == ("Part", "Length")  # the nearest declaration
    assert index.declaration("Gear", "Y")[0] == "Thing"
    assert index.declaration("Gear", "W") is None and index.declaration("Nowhere", "X") is None
    assert index.attributes("Nowhere") == []


def test_simple_type_chains(index):
    assert [t.name for t in index.type_chain("Short")] == ["Short", "Length"]
    assert index.rests_on("Short") == "decimal" and index.rests_on("decimal") == "decimal"
    assert [t.name for t in index.type_chain("Loop1")] == ["Loop1", "Loop2"]
    assert index.rests_on("Loop1") == "Loop1"  # a cycle ends where it closes


def test_tables_of_the_caller_are_read_when_asked():
    classes: dict[str, ir.Class] = {}
    index = ClassIndex(ir.Model(), classes, {})
    classes["A"] = ir.Class(name="A")
    classes["B"] = ir.Class(name="B", parent="A")
    assert index.ancestors("B") == ["B", "A"] and index.children == {"A": ["B"]}


def test_the_lowerings_agree_with_the_index_on_the_kitting_model():
    model = load_model(KITTING).model
    index = ClassIndex(model)
    owl, rel, xm = OwlIndex(model), Relational(model), XmlModel(model)
    assert len(index.classes) > 20
    for name, cls in index.classes.items():
        chain = index.ancestors(name)
        assert owl.ancestors(name) == rel.ancestors(name) == xm.ancestors(name) == chain
        assert rel.chain(name) == list(reversed(chain))
        assert [(f.owner, f.attribute) for f in xm.fields(name)] == index.attributes(name)
        for a in cls.attributes:
            prop, slot = owl.find_attribute(name, a.name), rel.find_slot(name, a.name)
            assert prop is not None and slot is not None
            assert (prop.owner, prop.attribute) == (slot.owner, slot.attribute) == index.declaration(name, a.name)
    # every class in the relational order comes after its parent
    order = rel.class_order
    assert sorted(order) == sorted(index.classes)
    assert all(order.index(index.parent(c)) < order.index(c) for c in order if index.parent(c))
