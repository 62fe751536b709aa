"""Lowering: feature analysis of the planning part of a model (what PDDL needs to declare).

The PDDL emitter declares exactly the ``:requirements`` the model uses (DESIGN.md, "Features
are derived"); NIST's domain declares ``:derived-predicates`` and ``:action-costs`` without
using them, and unified-planning's reader rejects it for that. The analysis also says which
classes the planning part uses, so the domain's type hierarchy holds only those and their
ancestors.
"""

from __future__ import annotations

from dataclasses import dataclass
from typing import Iterator

from kdsl import ir
from kdsl.lower.classes import ClassIndex

@dataclass(frozen=True)
class PlanningFeatures:
    """What the actions, predicates, functions and scenarios of a model use."""

    typed: bool  # some parameter or object has a type
    negative_conditions: bool  # a negated literal (or a '!=') in a precondition or a goal
    numeric_fluents: bool  # functions are declared, or a comparison or numeric effect is used
    numeric_effects: bool  # increase / decrease / assign
    numeric_comparisons: bool  # a comparison in a precondition or a goal

    def pddl_requirements(self) -> tuple[str, ...]:
        """The PDDL 3.1 requirement keys, in the order of the PDDL 3.1 BNF."""
        keys = [":strips"]
        if self.typed:
            keys.append(":typing")
        if self.negative_conditions:
            keys.append(":negative-preconditions")
        if self.numeric_fluents:
            # ':numeric-fluents', not NIST's ':fluents': that one also implies ':object-fluents',
            # which kdsl never uses.
            keys.append(":numeric-fluents")
        return tuple(keys)


def planning_features(model: ir.Model) -> PlanningFeatures:
    conditions = [*(c for a in model.actions for c in a.preconditions), *(c for s in model.scenarios for c in s.goal)]
    comparisons = [c for c in conditions if isinstance(c, ir.Comparison)]
    numeric_effects = [e for a in model.actions for e in a.effects if isinstance(e, ir.NumericEffect)]
    numeric_init = [c for s in model.scenarios for c in s.init if isinstance(c, ir.Comparison)]
    return PlanningFeatures(
        typed=any(True for _ in parameter_types(model)),
        negative_conditions=any(
            (isinstance(c, ir.Literal) and c.negated) or (isinstance(c, ir.Comparison) and c.op == "!=")
            for c in conditions
        ),
        numeric_fluents=bool(model.functions or comparisons or numeric_effects or numeric_init),
        numeric_effects=bool(numeric_effects),
        numeric_comparisons=bool(comparisons),
    )


def parameter_types(model: ir.Model) -> Iterator[tuple[str, ir.Node]]:
    """Every type named by a predicate, function or action parameter or a scenario object."""
    for group in (model.predicates, model.functions, model.actions):
        for owner in group:
            for p in owner.params:
                yield p.type, p
    for s in model.scenarios:
        for o in s.objects:
            yield o.type, o


def used_classes(model: ir.Model) -> tuple[str, ...]:
    """The classes used as parameter or object types and all their ancestors, in declaration order.

    A type name that is not a class (unknown, or a value type) is left out; the semantic rules
    and the PDDL target's check report those.
    """
    index = ClassIndex(model)
    used: set[str] = set()
    for name, _ in parameter_types(model):
        used.update(index.ancestors(name))
    return tuple(c.name for c in model.classes if c.name in used and index.classes[c.name] is c)
