"""Run-time stage, the system monitor (paper, Fig. 6): execute, observe, diagnose, recover.

Each plan step is bound and carried out by the interpreter on the simulated world; after it,
every predicate that has a spatial definition is evaluated on the world (``spatial.observe``:
3D RCC8 over the objects' boxes) and compared with the symbolic state the plan expects. Since
nothing moves between steps, the observation after one step is the one before the next.

*Calibration.* A definition the model's own geometry contradicts would raise an alarm at every
run, so before a plan runs it is tried on a copy of the world, without faults: a predicate
whose definition disagrees with the expected state anywhere in that trial is reported (KD504,
at the predicate, with the relations that decide it) and not used for monitoring. A
predicate that the trial never observes (its things have no shape, say) is reported too.

*Diagnosis and contingency.* When an observed predicate differs from the expected state, the
step's action failed; the action's failure modes (FMEA) are matched against the observations
(``kdsl.runtime.fmea``). ``replan``: the PDDL target writes a problem whose init is the
observed state, the planner solves it, and execution continues with the new plan (which is
checked and calibrated like the first). A failure that no failure mode explains, a
contingency kdsl cannot carry out, too many replans, or a replanning that fails stops the run
(KD505); the program then holds the steps that ran.
"""

from __future__ import annotations

import re
from dataclasses import dataclass, field
from typing import Callable

from kdsl import ir
from kdsl.diagnostics import Diagnostic, Severity
from kdsl.runtime.fmea import Disagreement, Failure, condition_text, diagnose, observed_state
from kdsl.runtime.interpreter import InterpretError, Interpreter, StepProgram
from kdsl.runtime.planner import Plan, PlanningError, Step, solve
from kdsl.runtime.simulator import FAULTS
from kdsl.runtime.spatial import Evaluator, Fact, groundings
from kdsl.runtime.state import State, binding_of
from kdsl.runtime.world import World

MAX_REPLANS = 5

Planner = Callable[[ir.Model, ir.Scenario], Plan]


# ------------------------------------------------------------------ faults


@dataclass(frozen=True)
class Fault:
    """A physical fault for the simulator: ``kind`` on the ``occurrence``-th run of ``action``."""

    action: str
    occurrence: int
    kind: str

    _SPEC = re.compile(r"^\s*([A-Za-z][\w-]*)\s*(?:@\s*(\d+))?\s*:\s*(\w+)\s*$")

    @classmethod
    def parse(cls, text: str) -> Fault:
        """``put-part@2:drop``: the second put-part drops what it holds (``@1`` when omitted)."""
        m = cls._SPEC.match(text)
        if m is None:
            raise ValueError(f"'{text}' is not a fault: write ACTION[@N]:FAULT, e.g. put-part@2:drop")
        kind = m.group(3).lower()
        if kind not in FAULTS:
            raise ValueError(f"unknown fault '{m.group(3)}' in '{text}': the faults are {', '.join(FAULTS)}")
        n = int(m.group(2) or 1)
        if n < 1:
            raise ValueError(f"'{text}': the occurrence counts from 1")
        return cls(m.group(1), n, kind)

    def text(self) -> str:
        return f"{self.action}@{self.occurrence}:{self.kind}"


# ------------------------------------------------------------------ results


@dataclass
class Execution:
    scenario: str
    plans: list[Plan] = field(default_factory=list)
    steps: list[StepProgram] = field(default_factory=list)
    failures: list[Failure] = field(default_factory=list)
    unreliable: dict[str, Disagreement] = field(default_factory=dict)
    unobservable: dict[str, str] = field(default_factory=dict)
    state: State | None = None
    world: World | None = None  # the simulated world at the end
    goal_reached: bool = False
    stopped: Diagnostic | None = None
    program: str = ""
    unused_faults: list[str] = field(default_factory=list)  # faults whose action did not run that often

    def warnings(self, model: ir.Model) -> list[Diagnostic]:
        spans = {p.name: p.span for p in reversed(model.predicates)}
        out = []
        for name, d in sorted(self.unreliable.items()):
            out.append(Diagnostic(
                "KD504",
                f"the definition of '{name}' disagrees with the plan: {d.text()}",
                spans.get(name), Severity.WARNING,
                hint="the monitor does not use this predicate; check the definition against the scenario's geometry",
            ))  # fmt: skip
        return out


# ------------------------------------------------------------------ the monitor


class Monitor:
    def __init__(
        self,
        model: ir.Model,
        scenario: ir.Scenario,
        world: World,
        planner: Planner | None = None,
        max_replans: int = MAX_REPLANS,
    ) -> None:
        self.model = model
        self.scenario = scenario
        self.interpreter = Interpreter(model, world)
        self.world = world
        self.state = State.from_scenario(scenario)
        self.planner = planner or (lambda m, s: solve(m, s))
        self.max_replans = max_replans
        self.facts = groundings(model, world)
        self.unreliable: set[str] = set()  # predicates whose definitions the calibration dropped

    # ------------------------------------------------------------------ running

    def run(self, plan: Plan, faults: tuple[Fault, ...] = ()) -> Execution:
        out = Execution(self.scenario.name, plans=[plan])
        counts: dict[str, int] = {}
        pending = list(faults)
        steps = list(plan.steps)
        self.check(steps, len(out.steps))
        self._calibrate(steps, out)
        replans = 0
        while steps:
            step = steps.pop(0)
            action = self.interpreter.action(step, len(out.steps) + 1)
            binding = binding_of(action, step.args)
            counts[step.action] = counts.get(step.action, 0) + 1
            fault = next((f for f in pending if f.action == step.action and f.occurrence == counts[step.action]), None)
            if fault is not None:
                pending.remove(fault)
            before = self.state
            done = self.interpreter.step(step, fault.kind if fault else None)
            out.steps.append(done)
            expected = before.apply(action, binding)
            discrepancies = self._compare(expected, out, done)
            if not discrepancies:
                self.state = expected
                continue
            failure = self._diagnose(done, action, binding, discrepancies)
            out.failures.append(failure)
            stop = self._recover(failure, before, action, binding, replans)
            if stop is not None:
                out.stopped = stop
                break
            replans += 1
            new_plan = self._replan(replans, failure)
            if isinstance(new_plan, Diagnostic):
                out.stopped = new_plan
                break
            failure.recovery = f"replanned: {len(new_plan.steps)} steps from the observed state"
            out.plans.append(new_plan)
            steps = list(new_plan.steps)
            self._calibrate(steps, out)
        out.state = self.state
        out.world = self.world
        out.unused_faults = [f.text() for f in pending]
        out.goal_reached = out.stopped is None and self.state.satisfies(self.scenario.goal)
        out.program = self.interpreter.program(self.scenario.name)
        return out

    def check(self, steps: list[Step], done: int = 0) -> None:
        """Every step names an action and objects of the scenario, and its preconditions hold
        in the state the steps before it lead to (InterpretError, KD503): nothing runs of a
        plan that cannot run to its end."""
        state = self.state
        for i, step in enumerate(steps, start=done + 1):
            action = self.interpreter.action(step, i)
            binding = binding_of(action, step.args)
            unmet = state.unmet(action, binding)
            if unmet:
                raise InterpretError(
                    f"step {i} {step.text()}: its precondition {condition_text(unmet[0], binding)} does not hold",
                    hint="the plan does not fit the scenario: plan it with kdsl plan, or check the plan file",
                    span=unmet[0].span,
                )
            state = state.apply(action, binding)

    # ------------------------------------------------------------------ observing

    def _observe(self, world: World, facts: list[Fact], skip: set[str]) -> tuple[Evaluator, dict[Fact, bool | None]]:
        ev = Evaluator(self.model, world)
        return ev, {f: ev.predicate(*f) for f in facts if f[0] not in skip}

    def _calibrate(self, steps: list[Step], out: Execution) -> None:
        """Try the steps without faults on a copy of the world; drop the predicates whose
        definitions disagree with the expected state, note those never observed."""
        trial = self.interpreter.fork()
        state = self.state
        seen: set[str] = set()
        examples: dict[str, str] = {}

        def check(number: int, text: str) -> None:
            ev, obs = self._observe(trial.world, self.facts, set(out.unreliable))
            for fact, value in obs.items():
                if value is None:
                    examples.setdefault(fact[0], ev.explain(*fact))
                    continue
                seen.add(fact[0])
                expected = fact in state.facts
                if value != expected and fact[0] not in out.unreliable:
                    out.unreliable[fact[0]] = Disagreement(fact, expected, value, ev.explain(*fact), number, text)

        check(0, "")
        for step in steps:
            try:
                action = trial.action(step, len(trial.done) + 1)
                trial.step(step)
            except InterpretError:
                break  # the real run reports it
            state = state.apply(action, binding_of(action, step.args))
            check(len(out.steps) + len(trial.done), step.text())
        for name in sorted({f[0] for f in self.facts} - seen - set(out.unreliable)):
            out.unobservable.setdefault(name, examples.get(name, "no object of its parameters' classes"))
        for name in seen:
            out.unobservable.pop(name, None)
        self.unreliable = set(out.unreliable)

    def _compare(self, expected: State, out: Execution, done: StepProgram) -> list[Disagreement]:
        ev, obs = self._observe(self.world, self.facts, set(out.unreliable))
        return [
            Disagreement(fact, fact in expected.facts, value, ev.explain(*fact), done.number, done.step.text())
            for fact, value in obs.items()
            if value is not None and value != (fact in expected.facts)
        ]

    # ------------------------------------------------------------------ FMEA and contingencies

    def _diagnose(self, done: StepProgram, action: ir.Action, binding: dict[str, str], found: list[Disagreement]) -> Failure:
        ev = Evaluator(self.model, self.world)
        return diagnose(action, binding, found, ev, self.unreliable, done.number, done.step.text())

    def _recover(self, failure: Failure, before: State, action: ir.Action, binding, replans: int) -> Diagnostic | None:  # type: ignore[no-untyped-def]
        where = f"step {failure.step} {failure.step_text}"
        seen = "; ".join(d.short() for d in failure.discrepancies)
        if failure.diagnosis is None:
            modes = ", ".join(f'"{m.description}"' for m in action.failures)
            failure.recovery = "stopped: no failure mode explains it"
            return Diagnostic(
                "KD505", f"{where} failed and no failure mode of {action.name} explains it: {seen}",
                action.span,
                hint=(f"its failure modes ({modes}) are contradicted by what was observed" if modes
                      else f"{action.name} has no failure modes: add one with 'failure ... detected by ... contingency replan'"),
            )  # fmt: skip
        mode = failure.diagnosis.mode
        if mode.contingency != "replan":
            failure.recovery = f"stopped: contingency {mode.contingency or '(none)'}"
            return Diagnostic(
                "KD505", f'{where} failed ("{mode.description}"), and its contingency is {mode.contingency or "not given"}',
                mode.span, hint="kdsl carries out the contingency 'replan'; other contingencies stop the run",
            )  # fmt: skip
        if replans >= self.max_replans:
            failure.recovery = "stopped: too many replans"
            return Diagnostic("KD505", f"{where} failed again after {replans} replans; the run stops", mode.span)
        self.state = self._observed_state(before, action, binding, failure)
        return None

    def _observed_state(self, before: State, action: ir.Action, binding, failure: Failure) -> State:  # type: ignore[no-untyped-def]
        _, obs = self._observe(self.world, self.facts, self.unreliable)
        assert failure.diagnosis is not None
        return observed_state(before.apply(action, binding, numeric=False), obs, failure.diagnosis)

    def _replan(self, n: int, failure: Failure) -> Plan | Diagnostic:
        scenario = replan_scenario(self.scenario, self.state, n)
        try:
            return self.planner(self.model, scenario)
        except PlanningError as e:
            failure.recovery = "stopped: replanning failed"
            return Diagnostic("KD505", f"step {failure.step} failed and replanning from the observed state failed: {e.message}", hint=e.hint)


def replan_scenario(scenario: ir.Scenario, state: State, n: int) -> ir.Scenario:
    """The scenario to replan: the same objects and goal, the observed state as its init."""
    return ir.Scenario(
        name=f"{scenario.name}-replan-{n}",
        doc=f"Replanning {n} of scenario {scenario.name}, from the state the system monitor observed.",
        objects=scenario.objects,
        init=state.as_init(),
        goal=scenario.goal,
    )
