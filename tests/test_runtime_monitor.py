"""The system monitor (paper, Fig. 6) on the simulated kitting cell (kdsl/runtime/monitor.py).

Faults are physical (the held part drops, sticks to the cup, is missed), injected into the
simulator; the monitor sees only the predicates' spatial definitions evaluated on the world,
and must find the failure mode of the model's FMEA that explains them, replan from what it
observed, and reach the goal. The geometric oracle at the end counts, from the boxes alone,
the parts that sit in the kit's tray. Runs start from NIST's own plan; replanning needs ENHSP
(the ``java`` fixture).
"""

from __future__ import annotations

import json
import xml.etree.ElementTree as ET
from pathlib import Path

import pddl
import pytest
from typer.testing import CliRunner

from kdsl import ir
from kdsl.build import compile_model
from kdsl.cli import app
from kdsl.crcl.schema import program_schema
from kdsl.runtime.monitor import Execution, Fault, Monitor
from kdsl.runtime.planner import Plan, read_plan
from kdsl.runtime.world import World
from tests.conftest import KITTING, NIST_2013, ROOT

MONITORED = ROOT / "tests" / "data" / "runtime" / "kitting-monitored"
NIST_PLAN = NIST_2013 / "PDDLplans" / "a2b1c1" / "plan_a2b1c1.txt"
CAPACITY = {"stock_keeping_unit_part_a": 2, "stock_keeping_unit_part_b": 1, "stock_keeping_unit_part_c": 1}


def _model(path: Path) -> ir.Model:
    result = compile_model(path, ["pddl", "crcl"])
    assert result.ok, [d.message for d in result.diagnostics if d.is_error]
    return result.model


@pytest.fixture(scope="module")
def kitting() -> ir.Model:
    return _model(KITTING)


@pytest.fixture(scope="module")
def monitored() -> ir.Model:
    return _model(MONITORED)


@pytest.fixture(scope="module")
def nist_plan(reference) -> Plan:
    return Plan("a2b1c1", tuple(read_plan(NIST_PLAN.read_text(encoding="utf-8"))), "NIST", "", "")


def execute(model: ir.Model, plan: Plan, *faults: str) -> tuple[Execution, Monitor]:
    scenario = next(s for s in model.scenarios if s.name == "a2b1c1")
    monitor = Monitor(model, scenario, World.from_scenario(model, scenario))
    return monitor.run(plan, tuple(Fault.parse(f) for f in faults)), monitor


def parts_in_the_kit(world: World) -> dict[str, int]:
    """Parts per SKU whose box lies within the kit tray's footprint, resting on its floor."""
    tray_lo, tray_hi = world.box("kit_tray_1")
    count: dict[str, int] = {}
    for name, t in world.things.items():
        if t.cls != "Part" or world.box(name) is None:
            continue
        lo, hi = world.box(name)
        inside = all(tray_lo[i] <= lo[i] and hi[i] <= tray_hi[i] for i in (0, 1)) and abs(lo[2] - tray_lo[2]) < 1e-3  # on the floor, within a millimetre
        if inside:
            sku = t.links["SkuName"][0]
            count[sku] = count.get(sku, 0) + 1
    return count


# ------------------------------------------------------------------ the kitting model as it is


def test_nominal_run_reaches_the_goal_and_names_the_definitions_it_cannot_use(kitting, nist_plan):
    ex, _ = execute(kitting, nist_plan)
    assert ex.goal_reached and not ex.failures and ex.stopped is None and len(ex.steps) == 22
    warnings = ex.warnings(kitting)
    assert {d.code for d in warnings} == {"KD504"}
    assert sorted(ex.unreliable) == ["kit-location-lbwk", "part-location-kit", "robot-empty"]
    spans = {d.message.split("'")[1]: d.span for d in warnings}
    assert all(s is not None and s.file.endswith("models/kitting/predicates.kdsl") for s in spans.values())
    assert "z EQ" in ex.unreliable["part-location-kit"].why
    assert parts_in_the_kit(ex.world) == CAPACITY
    program_schema().validate(ex.program)


def test_with_nists_definitions_a_dropped_part_goes_unseen(kitting, nist_plan):
    """What the kitting model's definitions can observe cannot see the part fall: the run
    believes it reached the goal, and the kit lacks a part (docs/runtime.md says why)."""
    ex, _ = execute(kitting, nist_plan, "put-part@1:drop")
    assert ex.goal_reached and not ex.failures
    assert parts_in_the_kit(ex.world) == {"stock_keeping_unit_part_a": 2, "stock_keeping_unit_part_b": 1}


# ------------------------------------------------------------------ definitions the monitor can use


@pytest.mark.java
def test_a_dropped_part_is_detected_diagnosed_and_replanned(monitored, nist_plan, java):
    ex, _ = execute(monitored, nist_plan, "put-part@1:drop")
    assert len(ex.failures) == 1
    f = ex.failures[0]
    assert f.step == 9 and f.step_text == "(put-part robot_1 part_c_1 kit_a2b1c1 work_table_1 part_c_tray)"
    observed = {(d.fact, d.expected, d.observed) for d in f.discrepancies}
    assert (("part-location-kit", ("part_c_1", "kit_a2b1c1")), True, False) in observed
    assert (("part-location-partstray", ("part_c_1", "part_c_tray")), False, True) in observed  # it fell back in its tray
    assert f.diagnosis is not None and f.diagnosis.mode.description.startswith("The part falls off")
    assert [(d.text(), d.status) for d in f.diagnosis.detectors] == [
        ("not part-location-robot(part_c_1, robot_1)", "confirmed"),
        ("not robot-holds-part(robot_1, part_c_1)", "confirmed"),
    ]
    assert len(f.candidates) == 1  # "stays in the end effector" is contradicted by the observations
    assert f.recovery.startswith("replanned") and len(ex.plans) == 2
    assert ex.goal_reached and ex.stopped is None
    assert parts_in_the_kit(ex.world) == CAPACITY
    program_schema().validate(ex.program)
    # the replanned problem is a PDDL problem an independent parser reads; its init is the observed state
    problem = pddl.parse_problem(_write(ex.plans[1].problem))
    init = {str(a) for a in problem.init}
    assert "(part-location-partstray part_c_1 part_c_tray)" in init and "(robot-empty robot_1)" in init
    assert not any("part-location-kit part_c_1" in a for a in init)
    assert "(= (quantity-kit kit_a2b1c1 part_c_tray) 0)" in init  # the failed put-part counted nothing


def _write(text: str) -> str:
    import tempfile

    with tempfile.NamedTemporaryFile("w", suffix=".pddl", delete=False, encoding="utf-8") as fh:
        fh.write(text)
    return fh.name


@pytest.mark.java
def test_a_part_stuck_to_the_cup_is_put_again(monitored, nist_plan, java):
    ex, _ = execute(monitored, nist_plan, "put-part@2:stick")
    f = ex.failures[0]
    assert f.step == 12 and f.diagnosis is not None and f.diagnosis.mode.description.startswith("The part stays")
    assert {d.status for d in f.diagnosis.detectors} == {"confirmed", "unobserved"}  # robot-empty: not observable
    assert ex.steps[12].step.text() == "(put-part robot_1 part_b_1 kit_a2b1c1 work_table_1 part_b_tray)"
    assert ex.goal_reached and parts_in_the_kit(ex.world) == CAPACITY


def test_a_failure_no_failure_mode_explains_stops_the_run(monitored, nist_plan):
    ex, _ = execute(monitored, nist_plan, "take-part@1:miss")
    assert not ex.goal_reached and len(ex.steps) == 8
    assert ex.stopped is not None and ex.stopped.code == "KD505" and "take-part has no failure modes" in (ex.stopped.hint or "")
    assert ex.failures[0].diagnosis is None
    root = ET.fromstring(ex.program)
    assert root[-1].tag == "EndCanon"
    program_schema().validate(ex.program)


def test_fault_specifications():
    assert Fault.parse("put-part@2:drop") == Fault("put-part", 2, "drop")
    assert Fault.parse("take-part:miss") == Fault("take-part", 1, "miss")
    for bad, message in [("put-part", "is not a fault"), ("put-part@1:explode", "unknown fault"), ("put-part@0:drop", "from 1")]:
        with pytest.raises(ValueError, match=message):
            Fault.parse(bad)


# ------------------------------------------------------------------ kdsl run


def kdsl(*args):  # type: ignore[no-untyped-def]
    result = CliRunner().invoke(app, [str(a) for a in args])
    if result.exception is not None and not isinstance(result.exception, SystemExit):
        raise AssertionError(f"kdsl raised {result.exception!r}") from result.exception
    return result


@pytest.mark.java
def test_kdsl_run_with_a_fault(java, tmp_path: Path, reference):
    out = tmp_path / "program.xml"
    result = kdsl("run", MONITORED, "-s", "a2b1c1", "--plan", NIST_PLAN, "--inject", "put-part@1:drop", "--out", out, "--format", "json")
    assert result.exit_code == 0, result.output
    doc = json.loads(result.stdout)
    assert doc["goal_reached"] and len(doc["plans"]) == 2 and doc["failures"][0]["step"] == 9
    assert doc["failures"][0]["candidates"][0]["diagnosis"]
    assert [d["code"] for d in doc["diagnostics"] if d["code"].startswith("KD5")] == ["KD504"]  # robot-empty
    program_schema().validate(out.read_text(encoding="utf-8"))
    assert doc["commands"] == out.read_text(encoding="utf-8").count("<MiddleCommand")


def test_kdsl_run_stops_with_kd505(reference):
    result = kdsl("run", MONITORED, "-s", "a2b1c1", "--plan", NIST_PLAN, "--inject", "take-part:miss")
    assert result.exit_code == 1
    assert "error[KD505]" in result.stderr and "goal NOT reached after 8 steps" in result.stderr
    assert result.stdout.startswith("<?xml") and result.stdout.rstrip().endswith("</CRCLProgram>")


def test_kdsl_run_refuses_a_plan_that_cannot_run(tmp_path: Path, reference):
    plan = tmp_path / "plan.txt"
    plan.write_text("".join(NIST_PLAN.read_text(encoding="utf-8").splitlines(keepends=True)[1:]), encoding="utf-8")
    result = kdsl("run", KITTING, "-s", "a2b1c1", "--plan", plan)
    assert result.exit_code == 1 and result.stdout == ""
    assert "error[KD503]: step 1 (take-kittray robot_1 kit_tray_1 empty_kit_tray_supply tray_gripper work_table_1): " \
           "its precondition robot-empty(robot_1) does not hold" in result.stderr


def test_kdsl_run_usage_errors(reference):
    assert kdsl("run", KITTING, "-s", "a2b1c1", "--inject", "put-part@1:explode").exit_code == 2
    r = kdsl("run", KITTING, "-s", "a2b1c1", "--inject", "fly@1:drop", "--plan", NIST_PLAN)
    assert r.exit_code == 2 and "names no action of the model: fly" in r.output
