"""Run-time stage, FMEA: which failure mode of an action explains what the monitor observed.

A failed step leaves *disagreements*: predicates whose definitions, evaluated on the world,
differ from the state the plan expects. Each failure mode of the step's action names the
literals it is ``detected by``, with their polarity (``not robot-empty``); a detector takes its
arguments from the action's own precondition or effect on that predicate, and is *confirmed*
(observed with that polarity), *contradicted* (observed with the other) or *unobserved* (no
usable definition, or an unknown value). The modes no observation contradicts are the
candidates, ranked by confirmed detectors, then occurrence, then severity (paper §4.2,
Table 2); the first is the diagnosis.

The *observed state* after a diagnosed failure, from which the planner starts again: the
action's literal effects applied to the state before it — not its numeric effects, which count
what the action achieved (a part added to the kit) — then every observation, then the
diagnosis's detectors with their polarity (what the FMEA says holds when this failure happens).
"""

from __future__ import annotations

from dataclasses import dataclass
from decimal import Decimal
from typing import Mapping

from kdsl import ir
from kdsl.emit.base import format_number
from kdsl.runtime.spatial import Evaluator, Fact, Truth
from kdsl.runtime.state import State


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


def fact_text(f: Fact) -> str:
    return f"{f[0]}({', '.join(f[1])})"


def _tf(v: bool) -> str:
    return "true" if v else "false"


def diagnose(
    action: ir.Action,
    binding: Mapping[str, str],
    found: list[Disagreement],
    ev: Evaluator,
    unreliable: set[str],
    step: int,
    step_text: str,
) -> Failure:
    """The failure modes of ``action`` consistent with the world, best first."""
    candidates = []
    for mode in action.failures:
        detectors = tuple(_detector(ev, action, binding, d, unreliable) for d in mode.detected_by)
        if not any(d.status == "contradicted" for d in detectors):
            candidates.append(Candidate(mode, detectors))
    candidates.sort(key=lambda c: (-c.confirmed, -(c.mode.occurrence or Decimal(0)), -_severity(c.mode)))
    return Failure(step, step_text, found, candidates, candidates[0] if candidates else None)


def _detector(ev: Evaluator, action: ir.Action, binding: Mapping[str, str], d: ir.Detector, unreliable: set[str]) -> Detector:
    literal = next(
        (c for c in (*action.preconditions, *action.effects) if isinstance(c, ir.Literal) and c.predicate == d.predicate),
        None,
    )
    args = tuple(binding.get(a, a) for a in literal.args) if literal is not None else ()
    fact = (d.predicate, args)
    if literal is None:
        return Detector(fact, d.negated, "unobserved", bound=False)
    value = None if d.predicate in unreliable else ev.predicate(d.predicate, args)
    if value is None:
        return Detector(fact, d.negated, "unobserved")
    return Detector(fact, d.negated, "confirmed" if value != d.negated else "contradicted")


def observed_state(after_literals: State, observations: Mapping[Fact, Truth], diagnosis: Candidate) -> State:
    """The state after the failed action's literal effects, corrected by what was observed
    and by what the diagnosed failure mode says."""
    true = {f for f, v in observations.items() if v is True}
    false = {f for f, v in observations.items() if v is False}
    for det in diagnosis.detectors:
        if det.bound:
            (false if det.negated else true).add(det.fact)
            (true if det.negated else false).discard(det.fact)
    return after_literals.with_facts(true, false)


def _severity(mode: ir.FailureMode) -> int:
    return max((e.severity for e in mode.effects), default=0)


def condition_text(c: ir.Condition, binding: dict[str, str]) -> str:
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
