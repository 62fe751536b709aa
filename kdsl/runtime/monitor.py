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

*Diagnosis (FMEA).* When an observed predicate differs from the expected state, the step's
action failed. Each of the action's failure modes names the literals it is ``detected by``,
with their polarity (``not robot-empty``); a detector is bound to the arguments of the
action's own precondition or effect on that predicate, and is *confirmed* (observed with that
polarity), *contradicted* (observed with the other) or *unobserved*. The failure modes that no
observation contradicts are the candidates, ranked by confirmed detectors, then occurrence,
then severity; the first is the diagnosis.

*Contingency.* ``replan``: the observed state is the state before the step with the action's
literal effects applied — not its numeric effects, which count what the action achieved —
then corrected by every observation and by the diagnosed failure mode's detectors; the PDDL
target writes a problem from it, the planner solves it, and execution continues with the new
plan. A failure that no failure mode explains, a contingency kdsl cannot carry out, or a
replanning that fails stops the run (KD505).
"""

from __future__ import annotations

import re
from dataclasses import dataclass, field
from decimal import Decimal
from typing import Callable

from kdsl import ir
from kdsl.diagnostics import Diagnostic, Severity
from kdsl.emit.base import format_number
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


@dataclass(frozen=True)
class Disagreement:
    fact: Fact
    expected: bool
    observed: bool
    why: str
    step: int = 0  # the step after which it was seen; 0: the initial world
    step_text: str = ""

    def short(self) -> str:
        return f"{fact_text(self.fact)} expected {_tf(self.expected)}, observed {_tf(self.observed)}"

    def text(self) -> str:
        where = "in the initial world" if self.step == 0 else f"after step {self.step} {self.step_text}"
        return (
            f"{fact_text(self.fact)} is {_tf(self.expected)} in the plan's state {where}, "
            f"but its definition is {_tf(self.observed)}: {self.why}"
        )


@dataclass(frozen=True)
class Detector:
    fact: Fact
    negated: bool
    status: str  # confirmed | contradicted | unobserved
    bound: bool = True  # False: the action has no literal of the predicate to take arguments from

    def text(self) -> str:
        return ("not " if self.negated else "") + fact_text(self.fact)


@dataclass(frozen=True)
class Candidate:
    mode: ir.FailureMode
    detectors: tuple[Detector, ...]

    @property
    def confirmed(self) -> int:
        return sum(d.status == "confirmed" for d in self.detectors)


@dataclass
class Failure:
    step: int
    step_text: str
    discrepancies: list[Disagreement]
    candidates: list[Candidate]
    diagnosis: Candidate | None
    recovery: str = ""  # what was done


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


def fact_text(f: Fact) -> str:
    return f"{f[0]}({', '.join(f[1])})"


def _tf(v: bool) -> str:
    return "true" if v else "false"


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
                    f"step {i} {step.text()}: its precondition {_condition_text(unmet[0], binding)} does not hold",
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

    # ------------------------------------------------------------------ FMEA

    def _diagnose(self, done: StepProgram, action: ir.Action, binding: dict[str, str], found: list[Disagreement]) -> Failure:
        ev = Evaluator(self.model, self.world)
        candidates = []
        for mode in action.failures:
            detectors = tuple(self._detector(ev, action, binding, d) for d in mode.detected_by)
            if not any(d.status == "contradicted" for d in detectors):
                candidates.append(Candidate(mode, detectors))
        candidates.sort(key=lambda c: (-c.confirmed, -(c.mode.occurrence or Decimal(0)), -_severity(c.mode)))
        return Failure(done.number, done.step.text(), found, candidates, candidates[0] if candidates else None)

    def _detector(self, ev: Evaluator, action: ir.Action, binding, d: ir.Detector) -> Detector:  # type: ignore[no-untyped-def]
        literal = next(
            (c for c in (*action.preconditions, *action.effects) if isinstance(c, ir.Literal) and c.predicate == d.predicate),
            None,
        )
        args = tuple(binding.get(a, a) for a in literal.args) if literal is not None else ()
        fact = (d.predicate, args)
        if literal is None:
            return Detector(fact, d.negated, "unobserved", bound=False)
        if d.predicate in self.unreliable:
            return Detector(fact, d.negated, "unobserved")
        value = ev.predicate(d.predicate, args)
        if value is None:
            return Detector(fact, d.negated, "unobserved")
        return Detector(fact, d.negated, "confirmed" if value != d.negated else "contradicted")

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
        state = before.apply(action, binding, numeric=False)
        _, obs = self._observe(self.world, self.facts, self.unreliable)
        true = {f for f, v in obs.items() if v is True}
        false = {f for f, v in obs.items() if v is False}
        assert failure.diagnosis is not None
        for det in failure.diagnosis.detectors:
            if det.bound:
                (false if det.negated else true).add(det.fact)
                (true if det.negated else false).discard(det.fact)
        return state.with_facts(true, false)

    def _replan(self, n: int, failure: Failure) -> Plan | Diagnostic:
        scenario = replan_scenario(self.scenario, self.state, n)
        try:
            return self.planner(self.model, scenario)
        except PlanningError as e:
            failure.recovery = "stopped: replanning failed"
            return Diagnostic("KD505", f"step {failure.step} failed and replanning from the observed state failed: {e.message}", hint=e.hint)


def _severity(mode: ir.FailureMode) -> int:
    return max((e.severity for e in mode.effects), default=0)


def _condition_text(c: ir.Condition, binding: dict[str, str]) -> str:
    if isinstance(c, ir.Literal):
        return ("not " if c.negated else "") + fact_text((c.predicate, tuple(binding.get(a, a) for a in c.args)))
    return f"{_expr_text(c.left, binding)} {c.op} {_expr_text(c.right, binding)}"


def _expr_text(e: ir.Expr, binding: dict[str, str]) -> str:
    if isinstance(e, ir.Number):
        return format_number(e.value)
    if isinstance(e, ir.FTerm):
        return fact_text((e.function, tuple(binding.get(a, a) for a in e.args)))
    if isinstance(e, ir.Neg):
        return f"-{_expr_text(e.arg, binding)}"
    return f"({_expr_text(e.left, binding)} {e.op} {_expr_text(e.right, binding)})"


def replan_scenario(scenario: ir.Scenario, state: State, n: int) -> ir.Scenario:
    """The scenario to replan: the same objects and goal, the observed state as its init."""
    return ir.Scenario(
        name=f"{scenario.name}-replan-{n}",
        doc=f"Replanning {n} of scenario {scenario.name}, from the state the system monitor observed.",
        objects=scenario.objects,
        init=state.as_init(),
        goal=scenario.goal,
    )
