"""``kdsl plan``: the kitting model's PDDL solved by ENHSP through unified-planning, printed in
NIST's plan format, and read back by unified-planning's own PDDL reader and validated against
the PDDL the build writes. The engine and Java checks run without Java.
"""

from __future__ import annotations

import json
import re
from pathlib import Path

import pytest
from typer.testing import CliRunner

from kdsl import ir
from kdsl.cli import app
from kdsl.runtime import planner as planner_module
from kdsl.runtime.planner import PlanningError, read_plan, solve
from tests.conftest import KITTING, NIST_2013
from tests.pddl_oracle import kitting_pddl, up_problem  # noqa: F401  (a fixture)

LINE = re.compile(r"^\([a-z][a-z0-9_-]*( [a-z][a-z0-9_-]*)+\)$")


def kdsl(*args: str):
    result = CliRunner().invoke(app, [str(a) for a in args])
    if result.exception is not None and not isinstance(result.exception, SystemExit):
        raise AssertionError(f"kdsl raised {result.exception!r}") from result.exception
    return result


def _validate(domain: Path, problem: Path, plan_file: Path) -> bool:
    from unified_planning.engines import ValidationResultStatus
    from unified_planning.io import PDDLReader
    from unified_planning.shortcuts import PlanValidator

    reader = PDDLReader()
    p = reader.parse_problem(str(domain), str(problem))
    plan = reader.parse_plan(p, str(plan_file))
    with PlanValidator(problem_kind=p.kind, plan_kind=plan.kind) as v:
        return v.validate(p, plan).status is ValidationResultStatus.VALID


@pytest.mark.java
def test_kdsl_plan_a2b1c1(java, kitting_pddl: Path, tmp_path: Path, reference):  # noqa: F811
    result = kdsl("plan", KITTING, "--scenario", "a2b1c1")
    assert result.exit_code == 0, result.output
    lines = result.stdout.splitlines()
    assert all(LINE.match(line) for line in lines), lines
    nist = [ln for ln in (NIST_2013 / "PDDLplans" / "a2b1c1" / "plan_a2b1c1.txt").read_text().splitlines() if ln.strip()]
    assert len(lines) == len(nist) == 22  # as long as NIST's plan (paper, Fig. 4)
    assert lines[0].startswith("(attach-endeffector robot_1 tray_gripper") and lines[-1] == "(put-kit robot_1 kit_a2b1c1 finished_kit_receiver)"
    plan_file = tmp_path / "plan.txt"
    plan_file.write_text(result.stdout, encoding="utf-8")
    # an independent reading: unified-planning's reader on the files kdsl build writes
    assert _validate(kitting_pddl / "domain.pddl", kitting_pddl / "problem-a2b1c1.pddl", plan_file)
    assert "22 steps (enhsp), validated" in result.stderr


@pytest.mark.java
def test_kdsl_plan_out_and_json(java, tmp_path: Path):
    out = tmp_path / "a2b1c1.plan"
    result = kdsl("plan", KITTING, "-s", "a2b1c1", "--out", out, "--format", "json")
    assert result.exit_code == 0, result.output
    doc = json.loads(result.stdout)
    assert len(doc["plan"]) == 22 and all(d["severity"] == "warning" for d in doc["diagnostics"])
    assert out.read_text(encoding="utf-8") == "".join(line + "\n" for line in doc["plan"])
    assert [s.text() for s in read_plan(out.read_text(encoding="utf-8"))] == doc["plan"]


@pytest.mark.java
def test_no_plan_is_kd501(java):
    from kdsl.frontend.loader import load_model

    model = load_model(KITTING).model
    s = next(s for s in model.scenarios if s.name == "a2b1c1")
    init = tuple(c for c in s.init if not (isinstance(c, ir.Literal) and c.predicate == "part-location-partstray" and c.args[1] == "part_c_tray"))
    with pytest.raises(PlanningError) as e:
        solve(model, s.model_copy(update={"init": init}), timeout=30)
    d = e.value.diagnostic()
    assert d.code == "KD501" and "has no plan" in d.message and not e.value.environment


def test_unknown_scenario_is_a_usage_error():
    result = kdsl("plan", KITTING, "-s", "a9")
    assert result.exit_code == 2 and "no scenario 'a9'" in result.output and "a2b1c1" in result.output


def test_unknown_engine_is_kd501():
    result = kdsl("plan", KITTING, "-s", "a2b1c1", "--planner", "fast-forward")
    assert result.exit_code == 2
    assert "error[KD501]: there is no planning engine 'fast-forward'" in result.output and "enhsp" in result.output


def test_missing_java_is_kd501(monkeypatch):
    monkeypatch.setattr(planner_module.shutil, "which", lambda name: None)
    result = kdsl("plan", KITTING, "-s", "a2b1c1")
    assert result.exit_code == 2
    assert "error[KD501]: the planner enhsp is a Java program, and there is no 'java' on PATH" in result.output


def test_read_plan_accepts_nist_files_and_planner_output(reference):
    nist = read_plan((NIST_2013 / "PDDLplans" / "a2b1c1" / "plan_a2b1c1.txt").read_text(encoding="utf-8"))
    assert len(nist) == 22 and nist[3].text() == "(create-kit kit_a2b1c1 kit_tray_1 work_table_1)"
    timed = read_plan("; a comment\n0.000: (take-kit robot_1 kit_1 table_1 gripper_1) [1.000]\n\n")
    assert [s.text() for s in timed] == ["(take-kit robot_1 kit_1 table_1 gripper_1)"]
    with pytest.raises(ValueError, match="line 2"):
        read_plan("(a b)\ntake-kit robot_1\n")
