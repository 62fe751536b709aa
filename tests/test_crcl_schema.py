"""The CRCL vocabulary kdsl reads from its packaged copy of NIST's schemas."""

from __future__ import annotations

import json
import re
import xml.etree.ElementTree as ET
from decimal import Decimal

import pytest

from kdsl.crcl import schema
from kdsl.crcl.schema import COMPILED, SCHEMA_DIR, compiled_text, read_vocabulary, vocabulary
from kdsl.crcl.vocabulary import signatures
from tests.conftest import REFERENCE, golden

NIST_SCHEMAS = REFERENCE / "crcl" / "7f514974" / "schemas"
FILES = ("CRCLCommandInstance.xsd", "CRCLCommands.xsd", "CRCLProgramInstance.xsd", "CRCLStatus.xsd", "DataPrimitives.xsd")
XS = "{http://www.w3.org/2001/XMLSchema}"


@pytest.mark.parametrize("name", FILES)
def test_packaged_schemas_are_nists_files(name, reference):
    assert (SCHEMA_DIR / name).read_bytes() == (NIST_SCHEMAS / name).read_bytes()


def test_packaged_readme_names_the_provenance():
    text = (SCHEMA_DIR / "README.md").read_text(encoding="utf-8")
    assert "usnistgov/crcl" in text and "7f5149741deac017cb82a0bd21126730a473d28b" in text
    for name in FILES:
        assert name in text


def _nist_command_types() -> tuple[dict[str, str], set[str]]:
    """Every complexType of CRCLCommands.xsd with its extension base, and the abstract ones."""
    root = ET.parse(NIST_SCHEMAS / "CRCLCommands.xsd").getroot()
    bases, abstract = {}, set()
    for ct in root.findall(f"{XS}complexType"):
        ext = ct.find(f"{XS}complexContent/{XS}extension")
        if ext is not None:
            bases[ct.get("name")] = ext.get("base")
        if ct.get("abstract") == "true":
            abstract.add(ct.get("name"))
    return bases, abstract


def test_command_names_are_the_schemas_command_types(reference):
    bases, abstract = _nist_command_types()

    def derives(name: str, base: str) -> bool:
        while name in bases:
            name = bases[name]
            if name == base:
                return True
        return False

    concrete = [n for n in bases if n not in abstract]
    expected = {re.sub("Type$", "", n) for n in concrete if derives(n, "CRCLCommandType")}
    middle = {re.sub("Type$", "", n) for n in concrete if derives(n, "MiddleCommandType")}
    assert set(vocabulary().commands) == expected
    assert set(signatures()) == middle == expected - {"InitCanon", "EndCanon"}
    assert len(middle) == 36


def test_elements_kinds_and_ranges_come_from_the_schema():
    v = vocabulary()
    move = v.command("MoveTo")
    assert [(e.name, e.kind, e.min_occurs, e.max_occurs) for e in move.elements] == [
        ("MoveStraight", "bool", 1, 1),
        ("EndPosition", "pose", 1, 1),
    ]
    setting = v.command("SetEndEffector").element("Setting")
    assert (setting.type_name, setting.kind) == ("FractionType", "number")
    assert (setting.bounds.low, setting.bounds.high) == (Decimal(0), Decimal(1))
    waypoint = v.command("MoveThroughTo").element("Waypoint")
    assert (waypoint.min_occurs, waypoint.max_occurs) == (2, None)
    speed = v.command("SetTransSpeed").element("TransSpeed")
    assert speed.kind == "variant"
    assert {(x.xsi_type, x.leaf.name) for x in speed.variants} == {
        ("TransSpeedAbsoluteType", "Setting"),
        ("TransSpeedRelativeType", "Fraction"),
    }
    assert v.command("StopMotion").element("StopCondition").values == ("Immediate", "Fast", "Normal")
    assert v.version == "2021Apr28"


def test_the_compiled_vocabulary_is_a_fresh_reading_of_the_schema(update_golden):
    """vocabulary.json, which a build loads instead of reading the schema, is what reading it gives."""
    golden(COMPILED, compiled_text(read_vocabulary()), update_golden)
    assert vocabulary() == read_vocabulary()


def test_a_compiled_vocabulary_of_other_schema_files_is_not_used(tmp_path, monkeypatch):
    stale = json.loads(COMPILED.read_text(encoding="utf-8"))
    stale["sources"]["CRCLCommands.xsd"] = "0" * 64
    stale["commands"] = []
    path = tmp_path / "vocabulary.json"
    path.write_text(json.dumps(stale), encoding="utf-8")
    monkeypatch.setattr(schema, "COMPILED", path)
    assert schema.vocabulary.__wrapped__() == read_vocabulary()


def test_a_changed_schema_changes_the_vocabulary(tmp_path):
    """The vocabulary is read, not listed: a command added to the schema becomes usable."""
    for name in ("CRCLCommands.xsd", "DataPrimitives.xsd"):
        (tmp_path / name).write_bytes((SCHEMA_DIR / name).read_bytes())
    path = tmp_path / "CRCLCommands.xsd"
    text = path.read_text(encoding="utf-8")
    extra = """
    <xs:complexType name="WaveHandType">
        <xs:complexContent>
            <xs:extension base="MiddleCommandType">
                <xs:sequence>
                    <xs:element name="Times" type="xs:int"/>
                </xs:sequence>
            </xs:extension>
        </xs:complexContent>
    </xs:complexType>
</xs:schema>"""
    path.write_text(text.replace("</xs:schema>", extra), encoding="utf-8")
    v = read_vocabulary(path)
    assert [(e.name, e.kind) for e in v.command("WaveHand").elements] == [("Times", "integer")]
    assert v.command("WaveHand").middle


def test_kdsl_argument_names():
    s = signatures()
    assert [(a.name, a.element, a.default) for a in s["MoveTo"].args] == [
        ("straight", "MoveStraight", False),
        ("to", "EndPosition", None),
    ]
    assert [(a.name, a.repeat) for a in s["MoveThroughTo"].args] == [("straight", False), ("via", True), ("to", False)]
    assert [a.name for a in s["SetEndEffector"].args] == ["setting"]
    assert [a.name for a in s["Dwell"].args] == ["seconds"]
    assert [a.name for a in s["Message"].args] == ["text"]
    assert [(a.name, a.variant, a.leaf) for a in s["SetTransSpeed"].args] == [
        ("fraction", "TransSpeedRelativeType", "Fraction"),
        ("setting", "TransSpeedAbsoluteType", "Setting"),
    ]
    assert s["OpenToolChanger"].args == () and s["CloseToolChanger"].args == ()
    assert [e.name for e in s["SetEndPoseTolerance"].unwritable] == ["Tolerance"]


def test_docs_list_the_vocabulary_as_the_code_derives_it():
    from kdsl.crcl.describe import vocabulary_table
    from tests.conftest import ROOT

    text = (ROOT / "docs" / "crcl.md").read_text(encoding="utf-8")
    assert vocabulary_table() in text, "docs/crcl.md: paste kdsl.crcl.describe.vocabulary_table() between its markers"
