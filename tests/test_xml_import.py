"""``kdsl import xml``: NIST's instance documents into scenario worlds and back, and refusals.

Round trip: each of NIST's four documents is imported (DSL and YAML), built with the xsd
target, and the written world document compared with NIST's as parsed trees — the same
elements in the same order with the same xsi:type and the same values (numbers compared as
numbers, so ``8.500000`` equals ``8.5``). Refusals: mutants of kittingInstancesInit1.xml,
each with one fault, give the expected code at the line of the fault.
"""

from __future__ import annotations

import subprocess
import sys
import xml.etree.ElementTree as ET
from decimal import Decimal, InvalidOperation
from pathlib import Path

import pytest
from typer.testing import CliRunner

from kdsl.build import compile_model
from kdsl.cli import app
from kdsl.diagnostics import Diagnostics
from kdsl.frontend.loader import load_model
from kdsl.importer.xml_import import XmlImporter
from tests.conftest import KITTING, NIST_2013, ROOT, golden

NIST_DATA = NIST_2013 / "xml2owl" / "data"
INSTANCE_FILES = ("kittingInstancesInit1.xml", "kittingInstancesGoal1.xml", "kittingInstancesInit2.xml", "kittingInstancesGoal2.xml")
DATA = ROOT / "tests" / "data" / "xml_import"
CELL = ROOT / "tests" / "data" / "xsd" / "cell"
XSI_TYPE = "{http://www.w3.org/2001/XMLSchema-instance}type"


@pytest.fixture(scope="module")
def kitting_model():
    loaded = load_model(KITTING)
    assert loaded.model is not None and not loaded.diagnostics.has_errors
    return loaded.model


def invoke(*args: str):
    return CliRunner().invoke(app, list(args), catch_exceptions=False)


# ------------------------------------------------------------------ round trip


def canonical(el: ET.Element) -> tuple:
    """An element as the comparison sees it: leaves by value, numbers as numbers."""
    if len(el):
        return (el.tag, el.get(XSI_TYPE), None, [canonical(c) for c in el])
    text = el.text or ""
    try:
        value: object = Decimal(text.strip()).normalize() if text.strip() else text
    except InvalidOperation:
        value = text
    return (el.tag, el.get(XSI_TYPE), value, [])


def round_trip_model(tmp_path: Path, world_file: str) -> Path:
    model = tmp_path / "model"
    model.mkdir(exist_ok=True)
    (model / "model.kdsl").write_text(
        'ontology Kitting "NIST\'s classes and one imported world"\n'
        f'import "{(KITTING / "objects.kdsl").as_posix()}"\n'
        f'import "{world_file}"\n'
        "settings\n    xml_root: KittingWorkstation\n",
        encoding="utf-8",
    )
    return model


@pytest.mark.parametrize("fmt", ["dsl", "yaml"])
@pytest.mark.parametrize("file", INSTANCE_FILES)
def test_round_trip(tmp_path: Path, reference: Path, file: str, fmt: str) -> None:
    model = round_trip_model(tmp_path, f"world.{'kdsl' if fmt == 'dsl' else 'yaml'}")
    out = model / f"world.{'kdsl' if fmt == 'dsl' else 'yaml'}"
    run = invoke("import", "xml", str(NIST_DATA / file), "--model", str(KITTING), "--format", fmt, "--out", str(out))
    assert run.exit_code == 0, run.output
    result = compile_model(model, ["xsd"])
    assert result.ok, [f"{d.code} {d.message} {d.span}" for d in result.diagnostics]
    stem = Path(file).stem
    ours = ET.fromstring(result.files[f"xml/{stem}-world.xml"])
    nist = ET.parse(NIST_DATA / file).getroot()
    assert canonical(ours) == canonical(nist)
    assert sum(1 for _ in ours.iter("Name")) == sum(1 for _ in nist.iter("Name")) > 100  # the same individuals


def test_import_keeps_texts_exactly(kitting_model, reference: Path) -> None:
    diags = Diagnostics()
    root = XmlImporter(kitting_model, NIST_DATA / "kittingInstancesInit1.xml", diags).run()
    assert root is not None and not diags.items
    location = next(s.value for s in root.slots if s.attribute == "PrimaryLocation")
    description = next(s.value for s in location.slots if s.attribute == "Description")
    assert description.value == "The  KittingWorkstation is in kitting_workstation_1"  # NIST's two spaces kept
    assert location.cls == "RelativeLocationIn" and location.name == "relative_location_in_1"


def test_default_scenario_name_and_stdout(reference: Path) -> None:
    run = invoke("import", "xml", str(NIST_DATA / "kittingInstancesGoal1.xml"), "--model", str(KITTING))
    assert run.exit_code == 0
    assert "scenario kittingInstancesGoal1 " in run.stdout
    run = invoke("import", "xml", str(NIST_DATA / "kittingInstancesGoal1.xml"), "--model", str(KITTING), "--scenario", "goal_1")
    assert run.stdout.splitlines()[1].startswith("scenario goal_1 ")


# ------------------------------------------------------------------ refusals of NIST mutants


def mutate(tmp_path: Path, *edits: tuple[int, str, str]) -> Path:
    """kittingInstancesInit1.xml with each ``(line, old, new)`` edit made (lines from 1)."""
    lines = (NIST_DATA / "kittingInstancesInit1.xml").read_text(encoding="utf-8").split("\n")
    for line, old, new in edits:
        assert old in lines[line - 1], f"line {line} is {lines[line - 1]!r}"
        lines[line - 1] = lines[line - 1].replace(old, new, 1)
    path = tmp_path / "mutant.xml"
    path.write_text("\n".join(lines), encoding="utf-8")
    return path


# (case, edits, code, line of the diagnostic)
MUTANTS = [
    ("wrong xsi:type", [(54, "RelativeLocationInType", "PointType")], "KD603", 54),
    ("abstract type (xsi:type missing)", [(54, ' xsi:type="RelativeLocationInType"', "")], "KD603", 54),
    ("unknown xsi:type", [(54, "RelativeLocationInType", "RelativeLocatonInType")], "KD603", 54),
    ("missing required element", [(56, "<RefObjectName>kitting_workstation_1</RefObjectName>", "")], "KD604", 57),
    ("missing last required element", [(114, "<HasTop>true</HasTop>", "")], "KD604", 108),
    ("dangling name reference", [(56, "kitting_workstation_1", "kitting_workstation_9")], "KD605", 56),
    ("reference to the wrong class", [(56, "kitting_workstation_1", "changing_station_point")], "KD603", 56),
    ("unknown element", [(57, "</Description>", "</Description><Colour>red</Colour>")], "KD602", 57),
    ("elements out of order", [(59, "<AngleUnit>degree</AngleUnit>", ""), (306, "<LengthUnit>", "<AngleUnit>degree</AngleUnit><LengthUnit>")], "KD607", 60),
    ("element twice", [(59, "<AngleUnit>degree</AngleUnit>", "<AngleUnit>degree</AngleUnit><AngleUnit>degree</AngleUnit>")], "KD607", 59),
    ("invalid value", [(792, "7.000000", "-7")], "KD606", 792),
    ("invalid enumeration value", [(59, "degree", "gradian")], "KD606", 59),
    ("duplicate name", [(85, "changing_station_base", "changing_station_1")], "KD608", 85),
    ("not well-formed", [(63, "</Name>", "</Nam>")], "KD601", 63),
]


@pytest.mark.parametrize("case, edits, code, at", MUTANTS, ids=[m[0] for m in MUTANTS])
def test_mutant_is_refused_at_its_line(kitting_model, tmp_path: Path, reference: Path, case, edits, code, at) -> None:
    diags = Diagnostics()
    assert XmlImporter(kitting_model, mutate(tmp_path, *edits), diags).run() is None
    found = [(d.code, d.span.line) for d in diags.errors]
    assert found == [(code, at)], [f"{d.code}:{d.span.line} {d.message}" for d in diags]


def test_wrong_root_element(kitting_model, tmp_path: Path, reference: Path) -> None:
    text = (NIST_DATA / "kittingInstancesInit1.xml").read_text(encoding="utf-8")
    path = tmp_path / "robot.xml"
    path.write_text(text.replace("<KittingWorkstation", "<Workstation").replace("</KittingWorkstation>", "</Workstation>"), encoding="utf-8")
    diags = Diagnostics()
    assert XmlImporter(kitting_model, path, diags).run() is None
    assert [(d.code, d.span.line) for d in diags] == [("KD603", 50)]
    assert "<KittingWorkstation>" in diags.items[0].message


def test_mutant_through_the_cli(tmp_path: Path, reference: Path) -> None:
    path = mutate(tmp_path, (56, "kitting_workstation_1", "kitting_workstation_9"))
    run = invoke("import", "xml", str(path), "--model", str(KITTING), "--out", str(tmp_path / "w.kdsl"))
    assert run.exit_code == 1
    assert ":56:5: error[KD605]: <RefObjectName> names kitting_workstation_9" in run.output
    assert "did you mean 'kitting_workstation_1'?" in run.output
    assert not (tmp_path / "w.kdsl").exists()
    run = invoke("import", "xml", str(path), "--model", str(KITTING), "--diagnostics", "json")
    assert run.exit_code == 1 and '"line": 56' in run.stdout and '"code": "KD605"' in run.stdout


# ------------------------------------------------------------------ small documents, golden messages


@pytest.mark.parametrize("name", ["cell-errors", "cell-types", "cell-syntax"])
def test_rendered_diagnostics_golden(name: str, update_golden: bool) -> None:
    """Several faults in one run, each with its line, the source line and a caret."""
    run = subprocess.run(
        [sys.executable, "-m", "kdsl", "import", "xml", f"tests/data/xml_import/{name}.xml", "--model", "tests/data/xsd/cell"],
        capture_output=True, text=True, cwd=ROOT,
    )
    assert run.returncode == 1 and "Traceback" not in run.stderr
    golden(DATA / f"{name}.txt", run.stderr, update_golden)


def test_small_document_imports_to_the_model_world() -> None:
    """The cell model's own world document reads back to the same instances as its source."""
    built = compile_model(CELL, ["xsd"])
    path = DATA / "cell-good.xml"
    assert path.read_text(encoding="utf-8") == built.files["xml/demo-world.xml"], "regenerate cell-good.xml from the cell model"
    from kdsl.importer.xml_import import canonical as canonical_ir
    from kdsl.lower.xml_model import XmlModel

    diags = Diagnostics()
    importer = XmlImporter(built.model, path, diags)
    root = importer.run()
    assert root is not None and not diags.items
    world = built.model.scenarios[0].world
    # the document nests the flat part_2 into Object; the rest is the world as written
    assert root.name == "cell_1" and [s.attribute for s in root.slots] == ["At", "Tray", "Object", "Count", "Tags", "Ok"]
    nested_part = canonical_ir(next(s.value for s in root.slots if s.attribute == "Object").items[0], importer.xm)
    assert nested_part == canonical_ir(world[1], XmlModel(built.model))


def test_document_type_declarations_are_refused(kitting_model, tmp_path: Path) -> None:
    """No DTD, so no entity expansion (the 'billion laughs') and no external entity."""
    path = tmp_path / "dtd.xml"
    path.write_text('<?xml version="1.0"?>\n<!DOCTYPE KittingWorkstation [<!ENTITY a "aaaa">]>\n<KittingWorkstation/>\n', encoding="utf-8")
    diags = Diagnostics()
    assert XmlImporter(kitting_model, path, diags).run() is None
    assert [(d.code, d.span.line) for d in diags] == [("KD601", 2)]


def test_deep_nesting_is_refused_not_a_crash(kitting_model, tmp_path: Path) -> None:
    path = tmp_path / "deep.xml"
    path.write_text("<KittingWorkstation>" + "<Object>" * 5000 + "</Object>" * 5000 + "</KittingWorkstation>\n", encoding="utf-8")
    diags = Diagnostics()
    assert XmlImporter(kitting_model, path, diags).run() is None
    assert [d.code for d in diags] == ["KD009"]


def test_name_of_an_existing_scenario_is_a_warning(reference: Path) -> None:
    run = invoke("import", "xml", str(NIST_DATA / "kittingInstancesInit1.xml"), "--model", str(KITTING), "--scenario", "a2b1c1")
    assert run.exit_code == 0
    assert "warning[KD102]: the model already has a scenario a2b1c1" in run.stderr
    assert "scenario a2b1c1 " in run.stdout


def test_usage_errors(tmp_path: Path) -> None:
    assert invoke("import", "xml", str(tmp_path / "none.xml"), "--model", str(CELL)).exit_code == 2
    good = DATA / "cell-good.xml"
    assert invoke("import", "xml", str(good), "--model", str(CELL), "--scenario", "no good").exit_code == 2
    assert invoke("import", "xml", str(good), "--model", str(tmp_path / "missing")).exit_code == 2
    broken = tmp_path / "broken"
    broken.mkdir()
    (broken / "model.kdsl").write_text("class (\n", encoding="utf-8")
    assert invoke("import", "xml", str(good), "--model", str(broken)).exit_code == 1
