"""Run-time stage, planning: the model's PDDL solved by a unified-planning engine (ENHSP default).

The domain and problem are the PDDL target's own text, made in memory, read by
unified-planning's PDDL reader and solved by ``OneshotPlanner``; the plan is then checked by
unified-planning's plan validator before anyone sees it, and its names are mapped back to the
model's (the PDDL namer's reverse map). A plan prints as NIST's plan files do (paper, Fig. 4):
one ``(action arg ...)`` per line.

Every failure is a ``PlanningError`` (diagnostic KD501) in the user's terms: the engine is not
installed, ENHSP needs Java and there is none, the planner found no plan (or ran out of time),
or its plan does not validate. ``environment`` tells the CLI whether to exit 2 (the machine)
or 1 (the model).
"""

from __future__ import annotations

import re
import shutil
from dataclasses import dataclass

from kdsl import ir
from kdsl.diagnostics import Diagnostic
from kdsl.emit.pddl import PddlEmitter, lower
from kdsl.lower.pddl_names import ACTION, OBJECT

DEFAULT_PLANNER = "enhsp"
DEFAULT_TIMEOUT = 60.0  # seconds
JAVA_ENGINES = ("enhsp",)  # engine name prefixes that run on the Java VM


class PlanningError(Exception):
    def __init__(self, message: str, hint: str | None = None, environment: bool = False) -> None:
        super().__init__(message)
        self.message, self.hint, self.environment = message, hint, environment

    def diagnostic(self) -> Diagnostic:
        return Diagnostic("KD501", self.message, hint=self.hint)


@dataclass(frozen=True)
class Step:
    """One plan step: an action of the model applied to objects of the scenario."""

    action: str
    args: tuple[str, ...]

    def text(self) -> str:
        return "(" + " ".join((self.action, *self.args)) + ")"


@dataclass(frozen=True)
class Plan:
    scenario: str
    steps: tuple[Step, ...]
    planner: str
    domain: str  # the PDDL text solved
    problem: str

    def text(self) -> str:
        return format_plan(self.steps)


def format_plan(steps: tuple[Step, ...] | list[Step]) -> str:
    """NIST's plan format: one ``(action arg ...)`` per line."""
    return "".join(s.text() + "\n" for s in steps)


_STEP = re.compile(r"^\s*(?:\d+(?:\.\d+)?\s*:\s*)?\(\s*([^()\s]+)((?:\s+[^()\s]+)*)\s*\)\s*(?:\[[^\]]*\])?\s*$")


def read_plan(text: str) -> list[Step]:
    """Steps of a plan file: ``(action arg ...)`` per line, with ``;`` comments and blank lines
    (NIST's files), and optionally ``0.001: (...) [1.0]`` times and durations (planners' output)."""
    steps = []
    for n, line in enumerate(text.splitlines(), start=1):
        line = line.split(";", 1)[0]
        if not line.strip():
            continue
        m = _STEP.match(line)
        if m is None:
            raise ValueError(f"line {n} is not a plan step '(action arg ...)': {line.strip()}")
        steps.append(Step(m.group(1), tuple(m.group(2).split())))
    return steps


# ------------------------------------------------------------------ PDDL of one scenario


@dataclass(frozen=True)
class Pddl:
    domain: str
    problem: str
    actions: dict[str, str]  # PDDL name (lower case) → model name
    objects: dict[str, str]


def pddl_for(model: ir.Model, scenario: ir.Scenario) -> Pddl:
    """The PDDL target's domain and problem for one scenario (given or made at run time)."""
    single = model.model_copy(update={"scenarios": (scenario,)})
    files = PddlEmitter().emit(single)
    problem = next(text for path, text in files.items() if path.startswith("pddl/problem-"))
    renamed = {(r.namespace, r.pddl.lower()): r.name for r in lower(single).renamings}
    actions = {a.name.lower(): a.name for a in model.actions}
    objects = {o.name.lower(): o.name for o in scenario.objects}
    for (ns, pddl), name in renamed.items():
        if ns == ACTION:
            actions[pddl] = name
        elif ns == OBJECT:
            objects[pddl] = name
    return Pddl(files["pddl/domain.pddl"], problem, actions, objects)


# ------------------------------------------------------------------ solving


def _environment():
    from unified_planning.shortcuts import get_environment

    env = get_environment()
    env.credits_stream = None  # no engine banners in kdsl's output
    return env


def planners() -> list[str]:
    """The one-shot planning engines unified-planning has on this machine."""
    env = _environment()
    return [n for n in env.factory.engines if env.factory.engine(n).is_oneshot_planner()]


def solve(model: ir.Model, scenario: ir.Scenario, planner: str = DEFAULT_PLANNER, timeout: float = DEFAULT_TIMEOUT) -> Plan:
    """Plan for ``scenario``: solve its PDDL, validate the plan, return it in model names."""
    pddl = pddl_for(model, scenario)
    return solve_pddl(pddl, scenario.name, planner, timeout)


def solve_pddl(pddl: Pddl, scenario: str, planner: str = DEFAULT_PLANNER, timeout: float = DEFAULT_TIMEOUT) -> Plan:
    try:
        from unified_planning.engines import PlanGenerationResultStatus as Status
        from unified_planning.exceptions import UPException
        from unified_planning.io import PDDLReader
        from unified_planning.shortcuts import OneshotPlanner
    except ImportError as e:  # pragma: no cover - a broken installation
        raise PlanningError(f"unified-planning is not installed: {e}", hint="pip install unified-planning up-enhsp", environment=True) from None
    env = _environment()
    if planner not in env.factory.engines:
        raise PlanningError(
            f"there is no planning engine '{planner}'",
            hint=f"the engines installed are: {', '.join(planners()) or 'none'} (pip install up-enhsp for ENHSP)",
            environment=True,
        )
    if planner.startswith(JAVA_ENGINES) and shutil.which("java") is None:
        raise PlanningError(
            f"the planner {planner} is a Java program, and there is no 'java' on PATH",
            hint="install a Java runtime (17 or newer) and put 'java' on PATH",
            environment=True,
        )
    try:
        problem = PDDLReader(environment=env).parse_problem_string(pddl.domain, pddl.problem)
    except Exception as e:  # the reader's own message; kdsl's PDDL should always read back
        raise PlanningError(f"unified-planning cannot read the PDDL of scenario {scenario}: {e}") from None
    try:
        with OneshotPlanner(name=planner, problem_kind=problem.kind) as engine:
            result = engine.solve(problem, timeout=timeout)
    except UPException as e:
        raise PlanningError(f"the planner {planner} cannot solve this problem: {e or type(e).__name__}", environment=True) from None
    except OSError as e:
        raise PlanningError(f"the planner {planner} could not be run: {e}", environment=True) from None
    except Exception as e:  # an engine's own failure (its output unreadable, say): said plainly
        raise PlanningError(f"the planner {planner} failed: {type(e).__name__}: {e}", environment=True) from None
    if result.status not in (Status.SOLVED_SATISFICING, Status.SOLVED_OPTIMALLY) or result.plan is None:
        raise PlanningError(_no_plan_message(result.status.name, planner, scenario, timeout), hint=_no_plan_hint(result))
    _validate(env, problem, result.plan, planner, scenario)
    steps = tuple(_step(ai, pddl) for ai in result.plan.actions)
    return Plan(scenario, steps, planner, pddl.domain, pddl.problem)


def _no_plan_message(status: str, planner: str, scenario: str, timeout: float) -> str:
    if status == "TIMEOUT":
        return f"the planner {planner} found no plan for scenario {scenario} within {timeout:g} s"
    if status in ("UNSOLVABLE_PROVEN", "UNSOLVABLE_INCOMPLETELY"):
        return f"scenario {scenario} has no plan: the planner {planner} proved its goal unreachable from its init"
    return f"the planner {planner} found no plan for scenario {scenario} ({status.lower().replace('_', ' ')})"


def _no_plan_hint(result) -> str:  # type: ignore[no-untyped-def]
    logs = [m.message.strip() for m in (result.log_messages or []) if m.message.strip()]
    tail = logs[-1].splitlines()[-1] if logs else ""
    base = "check the scenario's init and goal, and the actions' preconditions"
    return f"{base}; the planner said: {tail}" if tail else base


def _validate(env, problem, plan, planner: str, scenario: str) -> None:  # type: ignore[no-untyped-def]
    from unified_planning.engines import ValidationResultStatus
    from unified_planning.shortcuts import PlanValidator

    with PlanValidator(problem_kind=problem.kind, plan_kind=plan.kind) as validator:
        result = validator.validate(problem, plan)
    if result.status is not ValidationResultStatus.VALID:
        raise PlanningError(
            f"the plan {planner} found for scenario {scenario} does not validate: {result.reason or 'invalid'}",
            hint="a bug in the planner or in kdsl's PDDL: report it with the model",
        )


def _step(ai, pddl: Pddl) -> Step:  # type: ignore[no-untyped-def]
    name = ai.action.name
    action = pddl.actions.get(name.lower(), name)
    args = []
    for p in ai.actual_parameters:
        o = p.object().name if p.is_object_exp() else str(p)
        args.append(pddl.objects.get(o.lower(), o))
    return Step(action, tuple(args))
