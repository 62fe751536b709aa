"""The interpreter: NIST's a2b1c1 plan + the world → one CRCL program (kdsl/runtime/interpreter.py).

Oracles: NIST's CRCL program schema (the packaged copy and the reference one, with xmlschema),
the model's own command tables (every step writes its action's commands, in order), poses
computed here from the scenario's numbers, and the world database (SQLite, loaded by kdsl's
loader): poses read from its ComposedPose view give the same program, and a pose changed in
the database changes the program (late binding). No planner runs here: the plan is NIST's.
"""

from __future__ import annotations

import xml.etree.ElementTree as ET
from pathlib import Path

import numpy as np
import pytest
import sqlalchemy as sa
import xmlschema

from kdsl import ir
from kdsl.build import compile_model
from kdsl.crcl.schema import PROGRAM_XSD, program_schema
from kdsl.db.connect import DbError
from kdsl.db.load import load_world
from kdsl.lower.relational import lower
from kdsl.runtime.database import read_poses
from kdsl.runtime.interpreter import InterpretError, Interpreter, interpret
from kdsl.runtime.planner import Step, read_plan
from kdsl.runtime.world import World
from tests.conftest import KITTING, NIST_2013, REFERENCE, ROOT, golden
from tests.sql_support import composed_poses

NIST_PLAN = NIST_2013 / "PDDLplans" / "a2b1c1" / "plan_a2b1c1.txt"
GOLDEN = ROOT / "tests" / "data" / "runtime" / "a2b1c1.program.xml"
XSI_TYPE = "{http://www.w3.org/2001/XMLSchema-instance}type"


@pytest.fixture(scope="module")
def build():
    result = compile_model(KITTING, ["pddl", "crcl", "sql"])
    assert result.ok, [d.message for d in result.diagnostics if d.is_error]
    return result


@pytest.fixture(scope="module")
def model(build) -> ir.Model:
    return build.model


@pytest.fixture(scope="module")
def scenario(model) -> ir.Scenario:
    return next(s for s in model.scenarios if s.name == "a2b1c1")


@pytest.fixture(scope="module")
def plan(reference) -> list[Step]:
    return read_plan(NIST_PLAN.read_text(encoding="utf-8"))


@pytest.fixture(scope="module")
def run(model, scenario, plan) -> tuple[str, Interpreter]:
    return interpret(model, World.from_scenario(model, scenario), plan, name="a2b1c1")


def _point(cmd: ET.Element, tag: str = "EndPosition") -> list[float]:
    return [float(cmd.findtext(f"{tag}/Point/{c}")) for c in "XYZ"]


def _moves(step) -> list[list[float]]:
    return [_point(c) for c in step.commands if c.get(XSI_TYPE) == "MoveToType"]


# ------------------------------------------------------------------ the program


def test_program_validates_against_nists_program_schema(run):
    text, _ = run
    program_schema().validate(text)
    nist = REFERENCE / "crcl" / "7f514974" / "schemas" / PROGRAM_XSD.name
    if nist.is_file():
        xmlschema.XMLSchema(str(nist)).validate(text)


def test_every_step_writes_its_actions_commands_in_order(run, model):
    text, it = run
    assert len(it.done) == 22
    for done in it.done:
        action = it.actions[done.step.action]
        assert [c.get(XSI_TYPE) for c in done.commands] == [t.type_name for t in it.templates(action)], done.step
    root = ET.fromstring(text)
    assert root[0].tag == "InitCanon" and root[-1].tag == "EndCanon"
    assert len(root.findall("MiddleCommand")) == sum(len(d.commands) for d in it.done)
    assert [int(c.findtext("CommandID")) for c in root] == list(range(1, len(root) + 1))


def test_every_one_of_the_ten_actions_gives_a_command_sequence(run, model):
    _, it = run
    assert {d.step.action for d in it.done} == {a.name for a in model.actions} and len(model.actions) == 10
    messages = [d.commands[0].findtext("Message") for d in it.done]
    assert messages[:4] == ["attach end effector", "take kit tray", "put kit tray", "create kit"]
    assert all(len(d.commands) >= 1 for d in it.done)


def test_program_is_golden_and_deterministic(run, model, scenario, plan, update_golden):
    text, _ = run
    again, _ = interpret(model, World.from_scenario(model, scenario), plan, name="a2b1c1")
    assert again == text
    golden(GOLDEN, text, update_golden)


# ------------------------------------------------------------------ late binding


def test_take_part_goes_to_the_parts_pose(run, scenario):
    _, it = run
    poses = composed_poses(scenario)  # independent: numpy products of the scenario's numbers
    take = next(d for d in it.done if d.step.text() == "(take-part robot_1 part_c_1 part_c_tray part_gripper work_table_1 kit_a2b1c1)")
    p = poses["part_c_1"][:3, 3]
    moves = _moves(take)
    np.testing.assert_allclose(moves[0], p + [0, 0, 0.25])  # above(pose(part), 0.25)
    np.testing.assert_allclose(moves[1], p)  # pose(part)
    np.testing.assert_allclose(moves[2], p + [0, 0, 0.25])


def test_parts_go_to_the_free_slots_of_the_kit_design(run):
    """slot(kit, part): the design's place for the part's SKU in the kit tray's frame, where
    put-kittray left the tray: the table at (4, 1, 0), 0.5 m high."""
    _, it = run
    tray = np.array([4.0, 1.0, 0.5])
    expected = {  # NIST's plan puts C, B, A, A; the second A part takes the second A place
        "part_c_1": [0.14, 0.07, 0.0],
        "part_b_1": [0.14, -0.07, 0.0],
        "part_a_2": [-0.14, 0.07, 0.0],
        "part_a_1": [-0.14, -0.07, 0.0001],
    }
    puts = [d for d in it.done if d.step.action == "put-part"]
    assert [d.step.args[1] for d in puts] == list(expected)
    for d in puts:
        slot = tray + expected[d.step.args[1]]
        moves = _moves(d)
        np.testing.assert_allclose(moves[1], slot, atol=1e-9)
        np.testing.assert_allclose(moves[0], slot + [0, 0, 0.25], atol=1e-9)


def test_the_kit_is_taken_where_the_tray_was_put(run, scenario):
    _, it = run
    initial = composed_poses(scenario)["kit_tray_1"][:3, 3]
    take_tray = next(d for d in it.done if d.step.action == "take-kittray")
    np.testing.assert_allclose(_moves(take_tray)[1], initial)  # from the box of empty kit trays
    take_kit = next(d for d in it.done if d.step.action == "take-kit")
    np.testing.assert_allclose(_moves(take_kit)[1], [4.0, 1.0, 0.5])  # from the table, later
    put_kit = next(d for d in it.done if d.step.action == "put-kit")
    np.testing.assert_allclose(_moves(put_kit)[1], [2.5, 1.0, 0.0])  # the finished kit receiver


def test_the_simulated_world_follows_the_plan(run):
    _, it = run
    w = it.world
    assert w.links("kit_a2b1c1", "KitTray") == ["kit_tray_1"] and w.links("kit_a2b1c1", "DesignName") == ["kit_design_a2b1c1"]
    assert sorted(w.links("kit_a2b1c1", "Part")) == ["part_a_1", "part_a_2", "part_b_1", "part_c_1"]
    assert w.links("finished_kit_receiver", "Kit") == ["kit_a2b1c1"]
    assert w.links("robot_1", "EndEffector") == ["tray_gripper"]
    assert w.links("part_gripper_holder", "EndEffector") == ["part_gripper"]
    # the parts went with the kit: inside the finished kit box, at their places in the tray
    np.testing.assert_allclose(w.pose("part_c_1")[:3, 3], [2.5 + 0.14, 1.07, 0.0], atol=1e-9)


# ------------------------------------------------------------------ errors


def test_a_pose_the_world_lacks_is_kd503(model, scenario, plan):
    world = World.from_scenario(model, scenario)
    world.things["kit_tray_1"].local = None
    it = Interpreter(model, world)
    it.step(plan[0])
    with pytest.raises(InterpretError) as e:
        it.step(plan[1])
    d = e.value.diagnostic()
    assert d.code == "KD503" and "pose(kittray)" in d.message and "kit_tray_1" in d.message


def test_an_unknown_action_or_object_is_kd503(model, scenario):
    it = Interpreter(model, World.from_scenario(model, scenario))
    with pytest.raises(InterpretError, match="no action 'fly'"):
        it.step(Step("fly", ("robot_1",)))
    with pytest.raises(InterpretError, match="takes 3 objects, not 1"):
        it.step(Step("put-kittray", ("robot_1",)))
    with pytest.raises(InterpretError, match="kit_9 is not an object"):
        it.step(Step("create-kit", ("kit_9", "kit_tray_1", "work_table_1")))


# ------------------------------------------------------------------ the world database


@pytest.fixture
def database(build, tmp_path: Path) -> str:
    url = f"sqlite:///{(tmp_path / 'world.sqlite').as_posix()}"
    load_world(lower(build.model), build.files, "a2b1c1", url)
    return url


def test_poses_from_the_database_equal_poses_from_the_model(model, scenario, database):
    from_db = read_poses(database, "a2b1c1")
    world = World.from_scenario(model, scenario)
    located = {n for n, t in world.things.items() if world.pose(n) is not None}
    assert set(from_db) == located
    for name, m in from_db.items():
        np.testing.assert_allclose(m, world.pose(name), atol=1e-12, err_msg=name)


def test_a_world_bound_from_the_database_gives_the_same_program(run, model, scenario, plan, database):
    text, _ = run
    world = World.from_scenario(model, scenario, poses=read_poses(database, "a2b1c1"))
    assert interpret(model, world, plan, name="a2b1c1")[0] == text


def test_a_pose_changed_in_the_database_changes_the_program(model, scenario, plan, database):
    """Late binding: move part C 1 by 2 cm in the database, and the robot goes there."""
    engine = sa.create_engine(database)
    with engine.begin() as conn:
        conn.exec_driver_sql('UPDATE "Point" SET "hasPoint_X" = "hasPoint_X" + 0.02 WHERE "_NAME" = \'part_c_1_point\'')
    engine.dispose()
    world = World.from_scenario(model, scenario, poses=read_poses(database, "a2b1c1"))
    _, it = interpret(model, world, plan)
    take = next(d for d in it.done if d.step.action == "take-part" and d.step.args[1] == "part_c_1")
    expected = composed_poses(scenario)["part_c_1"][:3, 3] + [0.02, 0, 0]
    np.testing.assert_allclose(_moves(take)[1], expected, atol=1e-9)


def test_the_database_must_hold_the_scenario(database):
    with pytest.raises(DbError, match="holds scenario 'a2b1c1', not scenario 'a2b2c1'") as e:
        read_poses(database, "a2b2c1")
    assert e.value.diagnostic().code == "KD502"


def test_a_database_without_a_world(tmp_path: Path):
    with pytest.raises(DbError, match="has no kdsl world"):
        read_poses(f"sqlite:///{(tmp_path / 'empty.sqlite').as_posix()}", "a2b1c1")
