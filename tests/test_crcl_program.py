"""Command templates instantiated for concrete poses: CRCL XML that NIST's program schema accepts."""

from __future__ import annotations

import xml.etree.ElementTree as ET
from decimal import Decimal as D

import pytest

from kdsl.crcl.program import BindingError, Pose, instantiate, program, static_poses
from kdsl.crcl.schema import PROGRAM_XSD, program_schema
from kdsl.diagnostics import Diagnostics
from kdsl.crcl.translate import translate_action
from kdsl.frontend.loader import load_model
from tests.conftest import ROOT, golden

DATA = ROOT / "tests" / "data" / "crcl"
DOWN = (D(0), D(0), D(-1))
POSES = {
    "part_1": Pose((D("0.5"), D("0.25"), D("0.1")), z_axis=DOWN),
    "kit_1": Pose((D("-0.3"), D("0.4"), D("0.12")), z_axis=DOWN),
}
SLOTS = {("kit_1", "part_1"): Pose((D("-0.35"), D("0.45"), D("0.13")), x_axis=(D(0), D(1), D(0)), z_axis=DOWN)}
BINDINGS = {"robot": "robot_1", "gripper": "gripper_1", "part": "part_1", "kit": "kit_1"}


@pytest.fixture(scope="module")
def model():
    loaded = load_model(DATA / "good")
    assert loaded.model is not None and not loaded.diagnostics.has_errors
    return loaded.model


def _templates(model, action: str):
    diags = Diagnostics()
    out = translate_action(next(a for a in model.actions if a.name == action), model, diags)
    assert not diags.items
    return out


def _program(model) -> str:
    resolver = static_poses(POSES, SLOTS)
    commands = instantiate(_templates(model, "pick"), BINDINGS, resolver)
    commands += instantiate(_templates(model, "place"), BINDINGS, resolver, first_id=len(commands) + 1)
    return program(commands, name="pick-and-place")


def test_program_validates_against_the_packaged_program_schema(model):
    assert PROGRAM_XSD.parent.name == "schemas" and PROGRAM_XSD.is_file()
    text = _program(model)
    program_schema().validate(text)  # raises on any violation
    assert program_schema().is_valid(text)


def test_program_is_golden(model, update_golden):
    golden(DATA / "good.program.xml", _program(model), update_golden)


def test_values_are_bound(model):
    root = ET.fromstring(_program(model))
    xsi = "{http://www.w3.org/2001/XMLSchema-instance}type"
    middle = root.findall("MiddleCommand")
    assert [int(c.findtext("CommandID")) for c in root] == list(range(1, len(middle) + 3))
    assert middle[0].findtext("Message") == "pick part_1 with gripper_1"
    assert middle[2].findtext("GripperName") == "gripper_1"
    above = middle[4].find("EndPosition/Point")
    assert [above.findtext(t) for t in "XYZ"] == ["0.5", "0.25", "0.3"]  # 0.2 above part_1
    speed = middle[5].find("TransSpeed")
    assert speed.get(xsi) == "TransSpeedRelativeType" and speed.findtext("Fraction") == "0.25"
    through = next(c for c in middle if c.get(xsi) == "MoveThroughToType")
    waypoints = through.findall("Waypoint")
    assert through.findtext("NumPositions") == "3" == str(len(waypoints))
    assert [w.findtext("Point/Z") for w in waypoints] == ["0.42", "0.23", "0.13"]
    assert waypoints[2].findtext("XAxis/J") == "1"
    last = middle[-1].find("EndPosition/Point/Z")
    assert last.text == "0.43"  # above(above(slot, 0.1), 0.2)


def test_an_invalid_value_is_caught_by_the_schema(model):
    """The oracle can fail: a Setting of 1.5 smuggled into the XML is rejected."""
    text = _program(model).replace("<Setting>1</Setting>", "<Setting>1.5</Setting>", 1)
    assert not program_schema().is_valid(text)


def test_unbound_parameter_and_unknown_pose_are_errors(model):
    resolver = static_poses(POSES, SLOTS)
    with pytest.raises(BindingError, match="part"):
        instantiate(_templates(model, "pick"), {"robot": "robot_1", "gripper": "g"}, resolver)
    with pytest.raises(BindingError, match="no pose for object part_9"):
        instantiate(_templates(model, "pick"), dict(BINDINGS, part="part_9"), resolver)
