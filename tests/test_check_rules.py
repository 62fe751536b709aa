"""Semantic rules: what they must accept (the catalogue in tests/data/bad/ shows what they refuse)."""

from __future__ import annotations

from pathlib import Path

import pytest

from kdsl.check import check_model
from kdsl.frontend.loader import load_model
from kdsl.prelude import BUILTIN_RELATIONS, CARDINAL_RELATIONS, RCC8_RELATIONS, SIMPLE_TYPES


def findings(tmp_path: Path, text: str) -> list[tuple[str, int]]:
    path = tmp_path / "model.kdsl"
    path.write_text(text, encoding="utf-8")
    loaded = load_model(path)
    assert not loaded.diagnostics.has_errors, [d.message for d in loaded.diagnostics]
    check_model(loaded.model, loaded.diagnostics, loaded.sources)
    return [(d.code, d.span.line if d.span else 0) for d in loaded.diagnostics.sorted()]


BASE = """\
class SolidObject abstract
    Support: ref SolidObject [0..1]
class EndEffector is SolidObject abstract
class GripperEffector is EndEffector
class VacuumEffector is EndEffector
class Robot is SolidObject
    EndEffector: EndEffector [0..1]
class Part is SolidObject
    Serial: NMTOKEN [0..1]
    Key: ID [0..1]
    Checked: dateTime [0..1]
    Pins: positiveInteger [0..3]
relation In-Contact-With(a, b) = x-EC(a, b) or y-EC(a, b) or z-EC(a, b)
predicate holds(robot: Robot, object: SolidObject)
    holds when In-Contact-With(object, robot.EndEffector)
predicate equipped(robot: Robot, effector: EndEffector)
action take(robot: Robot, part: Part, effector: GripperEffector)
    requires
        equipped(robot, effector)
    effects
        holds(robot, part)
    failure "slip" occurrence 0%
        effect "drop" severity 10
        detected by not holds
        contingency replan
"""


def test_subclasses_fit_and_leaf_classes_count_as_used(tmp_path: Path) -> None:
    scenario = """
scenario s
    objects
        robot_1: Robot
        gripper_1: EndEffector
        part_1: Part
    init
        equipped(robot_1, gripper_1)
    goal
        holds(robot_1, part_1)
    world
        robot_1: Robot
            EndEffector: GripperEffector gripper_1
        part_1: Part
            Support: robot_1
            Serial: 17
            Key: part_key_1
            Checked: "2013-07-01T12:00:00Z"
            Pins: 1
            Pins: 2
"""
    # gripper_1 is declared with the abstract EndEffector (as NIST's problems do) and is a
    # GripperEffector in the world; VacuumEffector is used through its ancestor.
    assert findings(tmp_path, BASE + scenario) == []


@pytest.mark.parametrize(
    "value, code",
    [("Key: 17", "KD114"), ('Checked: "2013-07-01"', "KD116"), ("Pins: [1, 2, 3, 4]", "KD114"), ("Pins: 0", "KD116")],
)
def test_world_values_refused(tmp_path: Path, value: str, code: str) -> None:
    scenario = f"""
scenario s
    objects
        part_1: Part
    init
        holds(robot_1, part_1)
    goal
        holds(robot_1, part_1)
    world
        part_1: Part
            {value}
"""
    text = BASE + scenario.replace("holds(robot_1, part_1)", "equipped(r, g)")
    text = text.replace("        part_1: Part\n    init", "        part_1: Part\n        r: Robot\n        g: EndEffector\n    init")
    assert (code, text.splitlines().index(f"            {value}") + 1) in findings(tmp_path, text)


@pytest.mark.parametrize(
    "bounds, empty",
    [("decimal >= 1 <= 1", False), ("decimal > 1 <= 1", True), ("integer > 1 < 3", False), ("integer > 1.5 < 2", True),
     ("positiveInteger < 1", True), ("nonNegativeInteger <= 0", False), ("decimal > 0", False)],
)
def test_empty_restrictions(tmp_path: Path, bounds: str, empty: bool) -> None:
    text = f"type T = {bounds}\nclass A\n    X: T\npredicate p(a: A)\naction go(a: A)\n    effects\n        p(a)\n"
    assert (("KD117", 1) in findings(tmp_path, text)) is empty


def test_prelude_lists() -> None:
    assert len(RCC8_RELATIONS) == 24 and len(CARDINAL_RELATIONS) == 6
    assert RCC8_RELATIONS[:2] == ("x-DC", "x-EC") and RCC8_RELATIONS[-1] == "z-NTPPi"
    assert set(CARDINAL_RELATIONS) == {f"{d}-{a}" for d in ("greater", "smaller") for a in "xyz"}
    assert len(set(BUILTIN_RELATIONS)) == 30
    assert len(SIMPLE_TYPES) == 11 and "dateTime" in SIMPLE_TYPES and "NMTOKEN" in SIMPLE_TYPES


def test_rules_point_inside_yaml_and_dsl_alike() -> None:
    """The kitting model's two spellings give the same findings (codes and messages)."""
    from tests.conftest import MODELS

    if not (MODELS / "kitting-yaml" / "model.yaml").is_file():
        pytest.skip("no YAML twin of the kitting model")

    def run(folder: str) -> list[tuple[str, str]]:
        loaded = load_model(MODELS / folder)
        check_model(loaded.model, loaded.diagnostics, loaded.sources)
        return sorted((d.code, d.message) for d in loaded.diagnostics)

    assert run("kitting") == run("kitting-yaml")
