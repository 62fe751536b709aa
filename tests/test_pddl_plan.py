"""Planning with the kitting model's PDDL: ENHSP (through unified-planning) solves each kit,
unified-planning's plan validator accepts the plan, and the plan is as long as NIST's.

NIST's own plans (``PDDLplans/<kit>/plan_<kit>.txt``, 22–40 actions) are also validated
against kdsl's problems: a plan for NIST's problem must be a plan for kdsl's.
ENHSP is a Java program: these tests take the ``java`` fixture (skip on a machine without
Java, fail in CI). Each kit takes well under a second to solve.
"""

from __future__ import annotations

from pathlib import Path

import pytest

from tests.conftest import KITS, NIST_2013
from tests.pddl_oracle import kitting_pddl, up_problem  # noqa: F401  (a fixture)

pytestmark = pytest.mark.java

NIST_PDDL = NIST_2013 / "PDDLplans"


def nist_plan(kit: str) -> Path:
    return NIST_PDDL / kit / f"plan_{kit}.txt"


def nist_plan_length(kit: str) -> int:
    return sum(1 for line in nist_plan(kit).read_text(encoding="utf-8").splitlines() if line.strip())


@pytest.fixture(scope="module")
def up_env():
    from unified_planning.shortcuts import get_environment

    env = get_environment()
    env.credits_stream = None  # no engine banners in the test output
    return env


def validate(problem, plan):
    from unified_planning.engines import ValidationResultStatus
    from unified_planning.shortcuts import PlanValidator

    with PlanValidator(problem_kind=problem.kind, plan_kind=plan.kind) as validator:
        result = validator.validate(problem, plan)
    return result.status is ValidationResultStatus.VALID, result


@pytest.mark.parametrize("kit", KITS)
def test_enhsp_solves_and_the_plan_is_valid(
    kit: str, kitting_pddl: Path, java: str, up_env, reference  # noqa: F811
) -> None:
    from unified_planning.engines import PlanGenerationResultStatus
    from unified_planning.shortcuts import OneshotPlanner

    problem = up_problem(kitting_pddl / "domain.pddl", kitting_pddl / f"problem-{kit}.pddl")
    with OneshotPlanner(name="enhsp") as planner:
        result = planner.solve(problem, timeout=60)
    assert result.status in (
        PlanGenerationResultStatus.SOLVED_SATISFICING,
        PlanGenerationResultStatus.SOLVED_OPTIMALLY,
    ), f"{kit}: {result.status.name} {result.log_messages}"
    ok, validation = validate(problem, result.plan)
    assert ok, f"{kit}: {validation.reason} {validation.log_messages}"
    # NIST's plans come from the same domain; ENHSP finds plans exactly as long.
    assert len(result.plan.actions) == nist_plan_length(kit)


# NIST's a2b3c3d1e1 plan was made for another version of its problem: it takes the kit tray
# 'kit_tray_1_ir', while the problem file (and so kdsl's scenario) has 'kit_tray_5_ir'.
PLAN_FIXES = {"a2b3c3d1e1": ("kit_tray_1_ir", "kit_tray_5_ir")}


@pytest.mark.parametrize("kit", KITS)
def test_nists_plan_is_valid_for_kdsls_problem(
    kit: str, kitting_pddl: Path, up_env, reference, tmp_path: Path  # noqa: F811
) -> None:
    from unified_planning.io import PDDLReader

    reader = PDDLReader()
    problem = reader.parse_problem(str(kitting_pddl / "domain.pddl"), str(kitting_pddl / f"problem-{kit}.pddl"))
    plan_file = nist_plan(kit)
    if kit in PLAN_FIXES:
        wrong, right = PLAN_FIXES[kit]
        text = plan_file.read_text(encoding="utf-8")
        assert wrong in text and not problem.has_object(wrong) and problem.has_object(right)
        plan_file = tmp_path / plan_file.name
        plan_file.write_text(text.replace(wrong, right), encoding="utf-8")
    plan = reader.parse_plan(problem, str(plan_file))
    assert 22 <= len(plan.actions) == nist_plan_length(kit) <= 40
    ok, validation = validate(problem, plan)
    assert ok, f"{kit}: {validation.reason} {validation.log_messages}"


def test_a_wrong_plan_is_rejected(kitting_pddl: Path, up_env, reference) -> None:  # noqa: F811
    """The validator is a real oracle: NIST's a2b2c1 plan without its first action fails."""
    from unified_planning.io import PDDLReader
    from unified_planning.plans import SequentialPlan

    reader = PDDLReader()
    problem = reader.parse_problem(str(kitting_pddl / "domain.pddl"), str(kitting_pddl / "problem-a2b2c1.pddl"))
    plan = reader.parse_plan(problem, str(nist_plan("a2b2c1")))
    ok, _ = validate(problem, SequentialPlan(plan.actions[1:]))
    assert not ok
