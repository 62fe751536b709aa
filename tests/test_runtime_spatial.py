"""The geometric world and spatial reasoning on NIST's kitting data (kdsl/runtime/world.py,
geometry.py, spatial.py).

Poses are checked against the numpy composition the SQL tests use (tests/sql_support.py);
predicate definitions against the scenario's init facts and, along NIST's own a2b1c1 plan,
against the states the plan expects — with the definitions NIST's geometry contradicts named
and explained.
"""

from __future__ import annotations

from pathlib import Path

import numpy as np
import pytest

from kdsl import ir
from kdsl.frontend.loader import load_model
from kdsl.runtime.geometry import Shape, box, pose_matrix
from kdsl.runtime.interpreter import Interpreter
from kdsl.runtime.planner import read_plan
from kdsl.runtime.spatial import Evaluator, groundings, kleene_and, kleene_or, observe
from kdsl.runtime.state import State, binding_of
from kdsl.runtime.world import World
from tests.conftest import KITTING, NIST_2013, ROOT
from tests.sql_support import composed_poses

MONITORED = ROOT / "tests" / "data" / "runtime" / "kitting-monitored"
NIST_PLAN = NIST_2013 / "PDDLplans" / "a2b1c1" / "plan_a2b1c1.txt"


def _load(path: Path) -> ir.Model:
    loaded = load_model(path)
    assert loaded.model is not None and not loaded.diagnostics.has_errors
    return loaded.model


@pytest.fixture(scope="module")
def kitting() -> ir.Model:
    return _load(KITTING)


@pytest.fixture(scope="module")
def monitored() -> ir.Model:
    return _load(MONITORED)


def a2b1c1(model: ir.Model) -> ir.Scenario:
    return next(s for s in model.scenarios if s.name == "a2b1c1")


# ------------------------------------------------------------------ geometry


def test_boxy_shape_origin_is_the_middle_of_the_bottom():
    shape = Shape.boxy(0.5, 0.3, 0.15)
    lo, hi = box(pose_matrix((4, 1, 0.5)), shape)
    np.testing.assert_allclose(lo, [3.75, 0.85, 0.5])
    np.testing.assert_allclose(hi, [4.25, 1.15, 0.65])


def test_boxes_turn_with_the_pose():
    shape = Shape.boxy(0.5, 0.3, 0.15)
    lo, hi = box(pose_matrix((0, 0, 0), x_axis=(0, 1, 0)), shape)  # length along y
    np.testing.assert_allclose(hi - lo, [0.3, 0.5, 0.15], atol=1e-12)
    lo, hi = box(pose_matrix((0, 0, 2), z_axis=(0, 0, -1)), shape)  # upside down: the box hangs below
    np.testing.assert_allclose([lo[2], hi[2]], [1.85, 2.0])


def test_world_poses_equal_the_numpy_composition(kitting):
    scenario = a2b1c1(kitting)
    world = World.from_scenario(kitting, scenario)
    expected = composed_poses(scenario)
    located = [n for n, t in world.things.items() if t.located]
    assert set(expected) == {n for n in located if world.pose(n) is not None}
    for name, m in expected.items():
        np.testing.assert_allclose(world.pose(name), m, atol=1e-12, err_msg=name)


def test_shapes_come_from_the_object_or_its_sku(kitting):
    world = World.from_scenario(kitting, a2b1c1(kitting))
    part = world.things["part_a_1"].shape
    assert part is not None and part.name == "shape_part_a"  # SkuName → Shape
    assert np.allclose(np.subtract(part.hi, part.lo), [0.1, 0.08, 0.15])
    table = world.things["work_table_1"].shape
    assert table is not None and table.name == "shape_work_table" and table.has_top  # InternalShape
    tray = world.things["part_a_tray"].shape
    assert tray is not None and not tray.has_top
    assert world.things["robot_1"].shape is None and world.things["part_gripper"].shape is None
    assert world.tolerance == 0.005


# ------------------------------------------------------------------ relations and logic


def test_kleene_logic():
    assert kleene_and([True, None]) is None and kleene_and([False, None]) is False and kleene_and([]) is True
    assert kleene_or([False, None]) is None and kleene_or([True, None]) is True and kleene_or([]) is False


def test_model_relations_on_the_initial_world(kitting):
    ev = Evaluator(kitting, World.from_scenario(kitting, a2b1c1(kitting)))
    assert ev.apply("Contained-In", ("part_a_1", "part_a_tray")) is True  # x, y NTPP; z TPP (0.1 mm above the floor)
    assert ev.apply("Contained-In", ("part_a_tray", "part_a_1")) is False
    # NIST's holders touch the changing station's base at its edge (x EC) and its top (z EC)
    assert ev.apply("In-Contact-With", ("part_gripper_holder", "changing_station_base")) is True
    assert ev.apply("OnTopWithContact", ("part_gripper_holder", "changing_station_base")) is False
    assert ev.apply("In-Contact-With", ("part_a_1", "part_a_2")) is False  # 0.12 m apart along y
    assert ev.apply("Not-Contained-In", ("work_table_1", "part_a_1")) is True
    assert ev.apply("x-NTPP", ("part_a_1", "part_a_tray")) is True
    assert ev.apply("greater-x", ("part_b_1", "part_a_1")) is True and ev.apply("smaller-x", ("part_b_1", "part_a_1")) is False
    # no shape (the robot, the vacuum cups), or not in the world (the kit): unknown, never false
    assert ev.apply("OnTopWithContact", ("part_gripper", "robot_1")) is None
    assert ev.apply("In-Contact-With", ("kit_a2b1c1", "work_table_1")) is None


def test_paths_follow_links_and_many_values_are_existential(kitting):
    world = World.from_scenario(kitting, a2b1c1(kitting))
    ev = Evaluator(kitting, world)
    atom = ir.Atom(name="OnTopWithContact", args=(ir.Path(base="x"), ir.Path(base="t", steps=("SolidObject",))))
    assert ev.path(atom.args[1], {"t": ["work_table_1"]}) == []
    assert ev.atom(atom, {"x": ["part_a_1"], "t": ["work_table_1"]}) is False  # nothing listed: false
    world.set_links("work_table_1", "SolidObject", ["part_a_1", "part_b_1"])
    ev = Evaluator(kitting, world)
    assert ev.path(ir.Path(base="t", steps=("SolidObject",)), {"t": ["work_table_1"]}) == ["part_a_1", "part_b_1"]
    assert ev.path(ir.Path(base="k", steps=("KitTray",)), {"k": ["kit_a2b1c1"]}) is None  # no kit yet


def test_groundings_test_one_parameter_predicates_against_every_object(kitting):
    facts = groundings(kitting, World.from_scenario(kitting, a2b1c1(kitting)))
    assert ("worktable-empty", ("work_table_1",)) in facts
    assert ("robot-empty", ("robot_1",)) in facts
    parts = [f for f in facts if f[0] == "part-location-kit"]
    assert len(parts) == 12 and all(f[1][1] == "kit_a2b1c1" for f in parts)


# ------------------------------------------------------------------ definitions against the plan


def test_definitions_agree_with_the_initial_facts(kitting):
    scenario = a2b1c1(kitting)
    world = World.from_scenario(kitting, scenario)
    state = State.from_scenario(scenario)
    observed = observe(kitting, world)
    known = {f: v for f, v in observed.items() if v is not None}
    for fact, value in known.items():
        assert value == (fact in state.facts), fact
    assert known == {("worktable-empty", ("work_table_1",)): True, ("robot-empty", ("robot_1",)): False}
    # the kit is not in NIST's initial world: it exists from create-kit on
    assert all(v is None for f, v in observed.items() if "kit_a2b1c1" in f[1])


def _along_nist_plan(model: ir.Model):
    """Run NIST's a2b1c1 plan on the simulated world; per predicate, what its definition says
    against the expected state after each step: (agreed, disagreed [(step, fact, why)], unknown)."""
    scenario = a2b1c1(model)
    world = World.from_scenario(model, scenario)
    it = Interpreter(model, world)
    state = State.from_scenario(scenario)
    actions = {a.name: a for a in model.actions}
    table: dict[str, tuple[int, list, int]] = {}
    for n, step in enumerate(read_plan(NIST_PLAN.read_text(encoding="utf-8")), start=1):
        it.step(step)
        action = actions[step.action]
        state = state.apply(action, binding_of(action, step.args))
        ev = Evaluator(model, world)
        for fact in groundings(model, world):
            agreed, disagreed, unknown = table.get(fact[0], (0, [], 0))
            value = ev.predicate(*fact)
            if value is None:
                unknown += 1
            elif value == (fact in state.facts):
                agreed += 1
            else:
                disagreed = [*disagreed, (n, fact, ev.explain(*fact))]
            table[fact[0]] = (agreed, disagreed, unknown)
    return table


def test_nist_definitions_along_nists_plan(kitting, reference):
    """Which of NIST's definitions hold in NIST's geometry, and why the others do not."""
    table = _along_nist_plan(kitting)
    for name in ("worktable-empty", "on-worktable-kit", "kit-location-worktable"):
        agreed, disagreed, _ = table[name]
        assert agreed > 0 and not disagreed, (name, disagreed[:1])
    # part-location-kit = PartiallyIn(part, kit.KitTray) wants the part's centre above the
    # tray's; NIST's parts are as tall as its kit tray (0.15 m): a part in its slot is z-EQ
    _, disagreed, _ = table["part-location-kit"]
    first = disagreed[0]
    assert first[0] == 9 and first[1] == ("part-location-kit", ("part_c_1", "kit_a2b1c1"))  # after the first put-part
    assert "z EQ" in first[2]
    # kit-location-lbwk = PartiallyIn(kit.KitTray, box): the tray lies on the floor of a 0.8 m box
    _, disagreed, _ = table["kit-location-lbwk"]
    assert [d[0] for d in disagreed] == [22] and "z TPP" in disagreed[0][2] and "no axis" in disagreed[0][2]
    # robot-empty needs the robot and its end effector to have shapes (NIST's have none): unknown
    # while an effector is mounted; without one it is false, but NIST's domain keeps robot-empty
    # true after remove-endeffector
    agreed, disagreed, unknown = table["robot-empty"]
    assert unknown > 0 and {d[0] for d in disagreed} == {5, 19}


def test_monitored_definitions_along_nists_plan(monitored, reference):
    """The test model's definitions (Sits-In, the held object) hold wherever they are known."""
    table = _along_nist_plan(monitored)
    for name, (agreed, disagreed, _) in table.items():
        if name == "robot-empty":  # NIST's definition, kept
            continue
        assert agreed > 0 and not disagreed, (name, disagreed[:1])
    assert {"part-location-kit", "part-location-partstray", "part-location-robot", "robot-holds-part"} <= set(table)


def test_the_monitored_model_differs_from_kitting_only_in_five_definitions(kitting, monitored):
    """tests/data/runtime/kitting-monitored copies models/kitting/predicates.kdsl: when the
    kitting model's predicates change, this copy must follow."""
    ours = {p.name: p for p in monitored.predicates}
    theirs = {p.name: p for p in kitting.predicates}
    assert list(ours) == list(theirs)
    for name, p in theirs.items():
        assert (ours[name].params, ours[name].doc) == (p.params, p.doc), name
    changed = sorted(n for n, p in theirs.items() if ours[n].definition != p.definition)
    assert changed == ["kit-location-lbwk", "part-location-kit", "part-location-partstray", "part-location-robot", "robot-holds-part"]
    assert monitored.functions == kitting.functions and monitored.actions == kitting.actions
