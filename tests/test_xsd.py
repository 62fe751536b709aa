"""The xsd target: golden output of a small model, validity checked by xmlschema, determinism.

xmlschema is the oracle: it must load every schema kdsl writes, and every world document
kdsl writes must validate against it. The layout is pinned by golden files of a small model
(tests/data/xsd/cell) that uses each mapping rule once.
"""

from __future__ import annotations

import os
import subprocess
import sys
import xml.etree.ElementTree as ET
from pathlib import Path

import pytest
import xmlschema

from tests.conftest import KITTING, ROOT, golden
from kdsl.build import compile_model

DATA = ROOT / "tests" / "data" / "xsd"
CELL = DATA / "cell"
XSI_TYPE = "{http://www.w3.org/2001/XMLSchema-instance}type"


def build_xsd(model_dir: Path):
    result = compile_model(model_dir, ["xsd"])
    assert result.ok, [f"{d.code} {d.message} at {d.span}" for d in result.diagnostics]
    return result


@pytest.fixture(scope="module")
def cell():
    return build_xsd(CELL)


@pytest.fixture(scope="module")
def kitting():
    return build_xsd(KITTING)


def test_cell_schema_golden(cell, update_golden) -> None:
    assert sorted(cell.files) == ["xml/demo-world.xml", "xsd/cell.xsd"]
    golden(DATA / "cell.xsd", cell.files["xsd/cell.xsd"], update_golden)
    golden(DATA / "demo-world.xml", cell.files["xml/demo-world.xml"], update_golden)


def test_cell_schema_components(cell) -> None:
    """What the mapping promises, read back through xmlschema's component model."""
    schema = xmlschema.XMLSchema(cell.files["xsd/cell.xsd"])
    assert list(schema.elements) == ["Cell"]
    assert schema.elements["Cell"].type.local_name == "CellType"
    solid, part, pose = schema.types["SolidType"], schema.types["PartType"], schema.types["PoseType"]
    assert solid.abstract and not part.abstract
    assert part.base_type is solid and part.derivation == "extension"
    assert [(e.local_name, e.type.local_name, e.min_occurs, e.max_occurs) for e in part.content.iter_elements()] == [
        ("Name", "ID", 1, 1),  # from the root class Solid
        ("At", "LocationType", 1, 1),
        ("Label", "string", 0, 1),
        ("Colour", "ColourType", 1, 1),
        ("Weight", "PositiveDecimalType", 1, 1),
        ("Serial", "NMTOKEN", 1, 1),
    ]
    assert [e.local_name for e in pose.content.iter_elements()] == ["Name", "RefObject", "X", "Y", "Stamp"]
    tags = schema.types["CellType"].content.iter_elements()
    assert [(e.type.local_name, e.max_occurs) for e in tags if e.local_name == "Tags"] == [("IDREF", None)]
    assert schema.types["ColourType"].enumeration == ["red", "green", "blue"]
    assert schema.types["PositiveDecimalType"].is_valid("0.1") and not schema.types["PositiveDecimalType"].is_valid("0")
    assert schema.types["PercentType"].is_valid("100") and not schema.types["PercentType"].is_valid("100.5")


def test_cell_world_validates_and_places_flat_instances(cell) -> None:
    schema = xmlschema.XMLSchema(cell.files["xsd/cell.xsd"])
    text = cell.files["xml/demo-world.xml"]
    schema.validate(text)
    root = ET.fromstring(text)
    loose = root.find("Object")
    assert loose is not None and loose.get(XSI_TYPE) == "PartType" and loose.findtext("Name") == "part_2"
    # text survives escaping and the line break stays a character reference
    assert loose.findtext("Label") == 'Loose & <unsorted> "part"\nsecond line'
    assert [t.text for t in root.findall("Tags")] == ["part_1", "part_2"]
    assert [c.tag for c in root] == ["Name", "At", "Tray", "Object", "Count", "Tags", "Tags", "Ok"]


def test_kitting_schema_and_every_world_validate(kitting) -> None:
    schema = xmlschema.XMLSchema(kitting.files["xsd/kitting.xsd"])
    worlds = sorted(p for p in kitting.files if p.startswith("xml/"))
    assert worlds == [f"xml/{s.name}-world.xml" for s in sorted(kitting.model.scenarios, key=lambda s: s.name) if s.world]
    assert worlds, "the kitting scenarios have worlds"
    for path in worlds:
        errors = list(schema.iter_errors(kitting.files[path]))
        assert not errors, f"{path}: {errors[0]}"


def test_output_is_byte_deterministic(tmp_path: Path) -> None:
    """Two builds in fresh interpreters with different hash seeds write the same bytes."""
    script = (
        "import sys, json; from pathlib import Path; from kdsl.build import compile_model; "
        "r = compile_model(Path(sys.argv[1]), ['xsd']); print(json.dumps(r.files, sort_keys=True))"
    )
    outputs = []
    for seed in ("1", "4242"):
        env = {**os.environ, "PYTHONHASHSEED": seed}
        run = subprocess.run([sys.executable, "-c", script, str(KITTING)], capture_output=True, text=True, env=env, cwd=ROOT)
        assert run.returncode == 0, run.stderr
        outputs.append(run.stdout)
    assert outputs[0] == outputs[1]
    assert '"xsd/kitting.xsd"' in outputs[0]
