"""The xsd target's checks: what would make the schema or a world document invalid is refused
at its source line, before anything is written.

The checks are called directly on the loaded model (not through the semantic rules, which
may report some of the same faults under their own codes first); one case goes through the
whole build to show the check stops it. Each refused world is also shown to be invalid to
xmlschema when written anyway, so the check guards something real.
"""

from __future__ import annotations

import re
import textwrap
from pathlib import Path

import pytest
import xmlschema

from kdsl.build import compile_model
from kdsl.diagnostics import Diagnostics
from kdsl.emit.xml_world import place_world
from kdsl.emit.xsd import XsdEmitter
from kdsl.frontend.loader import load_model
from kdsl.lower.xml_model import XmlModel

CLASSES = """\
ontology Shop "A small shop floor."
enum Colour { red, blue }
type Positive = decimal > 0
class Solid abstract
    Location: Place
    Tag: NMTOKEN [0..1]
class Place
    X: decimal
class Marker is Place abstract
class Part is Solid
    Colour: Colour
    Weight: Positive
    Next: ref Part [0..1]
class Floor is Solid
    Part: Part [0..2]
"""


def load(tmp_path: Path, text: str):
    path = tmp_path / "model.kdsl"
    path.write_text(textwrap.dedent(text), encoding="utf-8")
    loaded = load_model(path)
    assert loaded.model is not None and not loaded.diagnostics.has_errors, [d.message for d in loaded.diagnostics]
    return loaded.model


def xsd_check(tmp_path: Path, text: str) -> list[tuple[str, str, int]]:
    model = load(tmp_path, text)
    diags = Diagnostics()
    XsdEmitter().check(model, diags)
    return [(d.severity.value, d.code, d.span.line if d.span else 0) for d in diags.sorted()]


def world(body: str, root_setting: bool = True) -> str:
    settings = "settings\n    xml_root: Floor\n" if root_setting else ""
    return CLASSES + settings + "scenario s\n    world\n" + textwrap.indent(textwrap.dedent(body), "        ")


def line_of(text: str, needle: str) -> int:
    """The line holding ``needle`` as a whole (``Weight: 0`` is not in ``Weight: 0.5``)."""
    pattern = re.compile(re.escape(needle) + r"(?![\w.])")
    return next(i for i, line in enumerate(textwrap.dedent(text).splitlines(), start=1) if pattern.search(line))


GOOD = """\
floor_1: Floor
    Location: Place floor_place(X: 0)
    Part: Part part_1
        Location: Place p1_place(X: 1)
        Colour: red
        Weight: 0.5
        Next: part_2
part_2: Part
    Location: Place p2_place(X: 2)
    Colour: blue
    Weight: 2
"""


def test_a_sound_world_passes_and_validates(tmp_path: Path) -> None:
    text = world(GOOD)
    assert xsd_check(tmp_path, text) == []
    files = XsdEmitter().emit(load(tmp_path, text))
    xmlschema.XMLSchema(files["xsd/shop.xsd"]).validate(files["xml/s-world.xml"])


@pytest.mark.parametrize(
    "case, body, code, needle",
    [
        ("no root instance", "part_1: Part\n    Location: Place p(X: 1)\n    Colour: red\n    Weight: 1\n", "KD201", "scenario s"),
        ("unplaceable: Floor.Part holds two", GOOD + "part_3: Part\n    Location: Place p3(X: 3)\n    Colour: red\n    Weight: 1\n"
         "part_4: Part\n    Location: Place p4(X: 4)\n    Colour: red\n    Weight: 1\n", "KD201", "part_4: Part"),
        ("dangling reference", GOOD.replace("Next: part_2", "Next: part_9"), "KD201", "Next: part_9"),
        ("reference to the wrong class", GOOD.replace("Next: part_2", "Next: floor_1"), "KD114", "Next: floor_1"),
        ("duplicate name", GOOD.replace("p2_place", "p1_place"), "KD304", "p1_place(X: 2)"),
        ("missing required", GOOD.replace("    Weight: 2\n", ""), "KD115", "part_2: Part"),
        ("unknown attribute", GOOD.replace("Weight: 2", "Weight: 2\n    Size: 3"), "KD113", "Size: 3"),
        ("enumeration value", GOOD.replace("Colour: blue", "Colour: green"), "KD116", "Colour: green"),
        ("restriction", GOOD.replace("Weight: 2", "Weight: 0"), "KD116", "Weight: 0"),
        ("NMTOKEN with a space", GOOD.replace("Weight: 2", 'Weight: 2\n    Tag: "a b"'), "KD116", 'Tag: "a b"'),
        ("text for a number", GOOD.replace("Weight: 2", 'Weight: "2"'), "KD114", 'Weight: "2"'),
        ("abstract class", GOOD.replace("Place p2_place", "Marker p2_place"), "KD112", "Marker p2_place"),
        ("wrong nested class", GOOD.replace("Part: Part part_1", "Part: Floor part_1"), "KD114", "Part: Floor part_1"),
    ],
)
def test_refused_at_its_line(tmp_path: Path, case: str, body: str, code: str, needle: str) -> None:
    text = world(body)
    found = xsd_check(tmp_path, text)
    assert ("error", code, line_of(text, needle)) in found, found


@pytest.mark.parametrize(
    "body",
    [
        GOOD.replace("Next: part_2", "Next: part_9"),
        GOOD.replace("p2_place", "p1_place"),
        GOOD.replace("    Weight: 2\n", ""),
        GOOD.replace("Colour: blue", "Colour: green"),
        GOOD.replace("Weight: 2", "Weight: 0"),
        GOOD.replace("Place p2_place", "Marker p2_place"),
    ],
)
def test_what_is_refused_would_not_validate(tmp_path: Path, body: str) -> None:
    """Written regardless of the check, each refused world is invalid to xmlschema."""
    model = load(tmp_path, world(body))
    xm = XmlModel(model)
    placement = place_world(xm, model.scenarios[0].world)
    document = XsdEmitter().world_text(xm, placement.root, comment="", schema="")
    schema = xmlschema.XMLSchema(XsdEmitter().schema_text(xm))
    assert not schema.is_valid(document)


def test_xml_root_setting_must_name_a_concrete_class(tmp_path: Path) -> None:
    text = CLASSES + "settings\n    xml_root: Flor\n"
    assert xsd_check(tmp_path, text) == [("error", "KD120", line_of(text, "xml_root"))]
    text = CLASSES + "settings\n    xml_root: Solid\n"
    assert xsd_check(tmp_path, text) == [("error", "KD120", line_of(text, "xml_root"))]


def test_types_without_an_xsd_counterpart(tmp_path: Path) -> None:
    text = CLASSES + "type Money = currency > 0\nclass Bin is Solid\n    Size: decimel\n    Owner: ref Persn\n"
    found = xsd_check(tmp_path, text)
    assert found == [("error", "KD101", line_of(text, "type Money")), ("error", "KD101", line_of(text, "Size: decimel")),
                     ("error", "KD101", line_of(text, "Owner: ref Persn"))]


def test_an_attribute_called_name_collides_with_the_name_element(tmp_path: Path) -> None:
    text = CLASSES + "class Bin is Solid\n    Name: string\n"
    assert ("error", "KD304", line_of(text, "Name: string")) in xsd_check(tmp_path, text)


def test_root_derived_when_one_class_cannot_be_contained(tmp_path: Path) -> None:
    """Without xml_root, the one concrete class no attribute can hold is the root."""
    model = load(tmp_path, CLASSES + "class Shop\n    Floor: Floor\n")
    assert XmlModel(model).roots == ["Shop"]
    files = XsdEmitter().emit(model)
    assert list(xmlschema.XMLSchema(files["xsd/shop.xsd"]).elements) == ["Shop"]


def test_several_root_classes(tmp_path: Path) -> None:
    """Without xml_root and with two classes nothing can hold, both get a global element; a world
    with one instance of either is written, a world with one of each is not (a warning)."""
    classes = CLASSES + "class Bin\n    X: decimal\n"
    text = classes + "scenario s\n    world\n" + textwrap.indent(GOOD, "        ")
    model = load(tmp_path, text)
    assert XmlModel(model).roots == ["Floor", "Bin"]
    assert xsd_check(tmp_path, text) == []
    files = XsdEmitter().emit(model)
    schema = xmlschema.XMLSchema(files["xsd/shop.xsd"])
    assert sorted(schema.elements) == ["Bin", "Floor"]
    schema.validate(files["xml/s-world.xml"])
    text = classes + "scenario s\n    world\n" + textwrap.indent(GOOD + "bin_1: Bin\n    X: 1\n", "        ")
    assert xsd_check(tmp_path, text) == [("warning", "KD201", line_of(text, "scenario s"))]
    assert sorted(XsdEmitter().emit(load(tmp_path, text))) == ["xsd/shop.xsd"]


def test_the_build_stops_before_writing(tmp_path: Path) -> None:
    text = world("part_1: Part\n    Location: Place p(X: 1)\n    Colour: red\n    Weight: 1\n")
    (tmp_path / "model.kdsl").write_text(text, encoding="utf-8")
    result = compile_model(tmp_path, ["xsd"])
    assert not result.ok and not result.files
    assert [d.code for d in result.diagnostics.errors] == ["KD201"]
