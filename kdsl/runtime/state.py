"""Run-time stage, the symbolic state: the facts and numeric fluents a plan is made of.

A state is what the planner believes — the PDDL initial state after the plan's actions so
far: a set of true ground atoms (closed world) and the values of the numeric functions. It is
built from a scenario's ``init``, advanced by actions with PDDL's semantics (delete effects,
then add effects; numeric effects on the values before the action), and written back as the
``init`` of a scenario so that the PDDL target can write a problem from it (replanning).
"""

from __future__ import annotations

from dataclasses import dataclass, field, replace
from decimal import Decimal
from typing import Mapping

from kdsl import ir

Atom = tuple[str, tuple[str, ...]]  # predicate or function, arguments


class StateError(ValueError):
    """An action cannot be applied: a precondition does not hold, or a value is undefined."""


@dataclass(frozen=True)
class State:
    facts: frozenset[Atom] = frozenset()
    values: Mapping[Atom, Decimal] = field(default_factory=dict)

    @classmethod
    def from_scenario(cls, scenario: ir.Scenario) -> State:
        facts: set[Atom] = set()
        values: dict[Atom, Decimal] = {}
        for c in scenario.init:
            if isinstance(c, ir.Literal) and not c.negated:
                facts.add((c.predicate, c.args))
            elif isinstance(c, ir.Comparison) and c.op == "=" and isinstance(c.left, ir.FTerm):
                v = _constant(c.right)
                if v is not None:
                    values[(c.left.function, c.left.args)] = v
        return cls(frozenset(facts), dict(values))

    # ------------------------------------------------------------------ evaluation

    def holds(self, c: ir.Condition, binding: Mapping[str, str]) -> bool:
        if isinstance(c, ir.Literal):
            atom = (c.predicate, tuple(binding.get(a, a) for a in c.args))
            return (atom in self.facts) != c.negated
        left, right = self.value(c.left, binding), self.value(c.right, binding)
        return {
            "<": left < right, "<=": left <= right, "=": left == right,
            "!=": left != right, ">=": left >= right, ">": left > right,
        }[c.op]  # fmt: skip

    def value(self, e: ir.Expr, binding: Mapping[str, str]) -> Decimal:
        if isinstance(e, ir.Number):
            return e.value
        if isinstance(e, ir.FTerm):
            key = (e.function, tuple(binding.get(a, a) for a in e.args))
            if key not in self.values:
                raise StateError(f"{e.function}({', '.join(key[1])}) has no value")
            return self.values[key]
        if isinstance(e, ir.Neg):
            return -self.value(e.arg, binding)
        left, right = self.value(e.left, binding), self.value(e.right, binding)
        return {"+": left + right, "-": left - right, "*": left * right, "/": left / right}[e.op]

    def unmet(self, action: ir.Action, binding: Mapping[str, str]) -> list[ir.Condition]:
        return [c for c in action.preconditions if not self.holds(c, binding)]

    def satisfies(self, conditions: tuple[ir.Condition, ...]) -> bool:
        return all(self.holds(c, {}) for c in conditions)

    # ------------------------------------------------------------------ change

    def apply(self, action: ir.Action, binding: Mapping[str, str], numeric: bool = True) -> State:
        """The state after ``action`` (PDDL semantics); ``numeric=False`` leaves the values."""
        deleted, added = set(), set()
        values = dict(self.values)
        for e in action.effects:
            if isinstance(e, ir.Literal):
                atom = (e.predicate, tuple(binding.get(a, a) for a in e.args))
                (deleted if e.negated else added).add(atom)
            elif numeric:
                key = (e.target.function, tuple(binding.get(a, a) for a in e.target.args))
                v = self.value(e.value, binding)
                old = self.values.get(key)
                if e.op == "assign":
                    values[key] = v
                elif old is None:
                    raise StateError(f"{key[0]}({', '.join(key[1])}) has no value to {e.op}")
                else:
                    values[key] = old + v if e.op == "increase" else old - v
        return State(frozenset((self.facts - deleted) | added), values)

    def with_facts(self, true: set[Atom], false: set[Atom]) -> State:
        return replace(self, facts=frozenset((self.facts - false) | true))

    # ------------------------------------------------------------------ back to the model

    def as_init(self) -> tuple[ir.Condition, ...]:
        """The state as a scenario's ``init``: facts sorted, then values sorted."""
        facts = tuple(ir.Literal(predicate=p, args=args) for p, args in sorted(self.facts))
        values = tuple(
            ir.Comparison(op="=", left=ir.FTerm(function=f, args=args), right=ir.Number(value=v))
            for (f, args), v in sorted(self.values.items())
        )
        return facts + values


def _constant(e: ir.Expr) -> Decimal | None:
    if isinstance(e, ir.Number):
        return e.value
    if isinstance(e, ir.Neg):
        v = _constant(e.arg)
        return None if v is None else -v
    return None


def binding_of(action: ir.Action, args: tuple[str, ...]) -> dict[str, str]:
    return {p.name: a for p, a in zip(action.params, args)}
