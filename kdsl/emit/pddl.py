"""Emitter stage, PDDL target: ``pddl/domain.pddl`` and one ``pddl/problem-<scenario>.pddl`` each.

Mapping (docs/pddl.md gives the rules in full, and the deviations from NIST's files):

- ontology ``Kitting`` → ``(domain kitting-domain)``; scenario ``s`` → ``(problem s)``
- ``:requirements`` → exactly the ones the model uses (``kdsl.lower.features``)
- each class used as a parameter or object type, and its ancestors → a type; ``is P`` → ``- P``
- predicate ``p(a: A) "doc"`` → ``; doc`` then ``(p ?a - A)``; a spatial definition (``holds
  when``) is for the run-time monitor and is not written
- function ``f(a: A)`` → ``(f ?a - A)`` under ``:functions``
- action → ``(:action n :parameters (...) :precondition (and ...) :effect (and ...))``; its robot
  commands and failure modes belong to the CRCL and OWL targets
- ``not p(x)`` → ``(not (p ?x))``; ``l < r`` → ``(< l r)``; ``l != r`` → ``(not (= l r))``;
  ``increase f(x) by v`` → ``(increase (f ?x) v)``
- scenario objects → ``:objects``, one line per type in order of the type's first object; init
  facts, ``f(a) = n`` → ``(= (f a) n)``; goal → ``(:goal (and ...))``; world instances are for
  the XML and SQL targets
"""

from __future__ import annotations

import textwrap
from dataclasses import dataclass, field
from typing import Callable

from kdsl import ir
from kdsl.diagnostics import Diagnostics
from kdsl.emit.base import Emitter, format_number, register
from kdsl.lower import features
from kdsl.lower.classes import by_name
from kdsl.lower.pddl_names import ACTION, DOMAIN, OBJECT, PROBLEM, SYMBOL, TYPE, VARIABLE, Namer, Renaming

COMMENT_WIDTH = 96  # documentation comments are wrapped at this width
INLINE_PARAMETERS = 72  # longer parameter lists get one parameter per line, as in NIST's domain

Term = Callable[[str], str]  # model name of a parameter or object → its PDDL text


@dataclass(frozen=True)
class Declaration:
    text: str
    comment: tuple[str, ...] = ()


@dataclass(frozen=True)
class ActionView:
    name: str
    comment: tuple[str, ...]
    parameters: tuple[str, ...]  # "?robot - Robot", ...
    parameters_inline: bool  # short enough for one line
    preconditions: tuple[str, ...]
    effects: tuple[str, ...]


@dataclass(frozen=True)
class DomainView:
    name: str
    comment: tuple[str, ...]
    requirements: str
    types: tuple[str, ...]
    predicates: tuple[Declaration, ...]
    functions: tuple[Declaration, ...]
    actions: tuple[ActionView, ...]


@dataclass(frozen=True)
class ProblemView:
    name: str
    domain: str
    comment: tuple[str, ...]
    objects: tuple[str, ...]
    init: tuple[str, ...]
    goal: tuple[str, ...]


@dataclass
class Lowered:
    """The PDDL view of a model: the domain, the problems by file name, the renamed names."""

    domain: DomainView
    problems: dict[str, ProblemView] = field(default_factory=dict)
    renamings: list[Renaming] = field(default_factory=list)


# ------------------------------------------------------------------ terms, conditions, effects


def comment(doc: str | None) -> tuple[str, ...]:
    if not doc:
        return ()
    return tuple(line for para in doc.splitlines() for line in textwrap.wrap(para, COMMENT_WIDTH) or [""])


def atom(name: str, args: list[str]) -> str:
    return f"({' '.join([name, *args])})"


def expr(e: ir.Expr, term: Term, symbol: Term) -> str:
    if isinstance(e, ir.Number):
        return number(e)
    if isinstance(e, ir.FTerm):
        return atom(symbol(e.function), [term(a) for a in e.args])
    if isinstance(e, ir.BinOp):
        return f"({e.op} {expr(e.left, term, symbol)} {expr(e.right, term, symbol)})"
    return f"(- {expr(e.arg, term, symbol)})"


def number(n: ir.Number) -> str:
    """PDDL numbers are unsigned (PDDL 3.1 BNF); a negative one is written ``(- n)``."""
    text = format_number(abs(n.value))
    return f"(- {text})" if n.value < 0 else text


def condition(c: ir.Condition, term: Term, symbol: Term) -> str:
    if isinstance(c, ir.Literal):
        text = atom(symbol(c.predicate), [term(a) for a in c.args])
        return f"(not {text})" if c.negated else text
    left, right = expr(c.left, term, symbol), expr(c.right, term, symbol)
    if c.op == "!=":
        return f"(not (= {left} {right}))"
    return f"({c.op} {left} {right})"


def effect(e: ir.Effect, term: Term, symbol: Term) -> str:
    if isinstance(e, ir.Literal):
        return condition(e, term, symbol)
    return f"({e.op} {expr(e.target, term, symbol)} {expr(e.value, term, symbol)})"


def init_value(c: ir.Comparison) -> tuple[ir.FTerm, ir.Number] | None:
    """``f(a) = n`` (either way round) as (term, number); None for any other comparison."""
    if c.op != "=":
        return None
    if isinstance(c.left, ir.FTerm) and isinstance(c.right, ir.Number):
        return c.left, c.right
    if isinstance(c.right, ir.FTerm) and isinstance(c.left, ir.Number):
        return c.right, c.left
    return None


# ------------------------------------------------------------------ the view model


def lower(model: ir.Model) -> Lowered:
    """Final names, order and text of every PDDL element; robust to a model with errors."""
    names = Namer()
    classes = by_name(model.classes)

    def symbol(name: str) -> str:
        return names.name(SYMBOL, name)

    used = features.used_classes(model)
    for cls in used:
        names.name(TYPE, cls, classes[cls].span)

    def type_name(t: str) -> str:
        return names.name(TYPE, t)

    renamings: list[Renaming] = []

    def typed_params(params: tuple[ir.Param, ...]) -> tuple[tuple[str, ...], Term]:
        local = Namer()
        for p in params:
            local.name(VARIABLE, p.name, p.span)
        renamings.extend(local.renamings)
        typed = tuple(f"?{local.name(VARIABLE, p.name)} - {type_name(p.type)}" for p in params)
        return typed, lambda n: "?" + local.name(VARIABLE, n)

    def declaration(d: ir.Predicate | ir.Function) -> Declaration:
        symbol_name = names.name(SYMBOL, d.name, d.span)
        typed, _ = typed_params(d.params)
        return Declaration(atom(symbol_name, list(typed)), comment(d.doc))

    predicates = [declaration(p) for p in model.predicates]
    functions = [declaration(f) for f in model.functions]
    actions = []
    for a in model.actions:
        action_name = names.name(ACTION, a.name, a.span)
        typed, term = typed_params(a.params)
        actions.append(
            ActionView(
                name=action_name,
                comment=comment(a.doc),
                parameters=typed,
                parameters_inline=len(" ".join(typed)) <= INLINE_PARAMETERS,
                preconditions=tuple(condition(c, term, symbol) for c in a.preconditions),
                effects=tuple(effect(e, term, symbol) for e in a.effects),
            )
        )
    problems = {}
    domain_name = names.name(DOMAIN, f"{model.ontology.name.lower() if model.ontology else 'kdsl'}-domain")
    for s in model.scenarios:
        view = _problem(s, names.name(PROBLEM, s.name, s.span), domain_name, type_name, symbol, renamings)
        problems[f"pddl/problem-{view.name}.pddl"] = view
    type_lines = _type_lines(model, used, classes, type_name)
    domain = DomainView(
        name=domain_name,
        comment=_header(model),
        requirements=" ".join(features.planning_features(model).pddl_requirements()),
        types=type_lines,
        predicates=tuple(predicates),
        functions=tuple(functions),
        actions=tuple(actions),
    )
    return Lowered(domain, problems, [*names.renamings, *renamings])


def _header(model: ir.Model) -> tuple[str, ...]:
    onto = model.ontology
    lines = [f"The planning domain of the {onto.name} model." if onto else "The planning domain of the model."]
    if onto and onto.doc:
        lines.extend(comment(onto.doc))
    lines.append("Generated by kdsl: edit the model, not this file.")
    return tuple(lines)


def _type_lines(
    model: ir.Model, used: tuple[str, ...], classes: dict[str, ir.Class], type_name: Term
) -> tuple[str, ...]:
    """``T - P`` per type with a supertype, in declaration order; then the roots, which must
    come last in a PDDL typed list.

    Types named by parameters or objects that are not classes (the semantic rules report
    them) are declared as roots, so the output stays well-formed PDDL.
    """
    lines, roots = [], []
    for cls in used:
        parent = classes[cls].parent
        if parent in used:
            lines.append(f"{type_name(cls)} - {type_name(parent)}")
        else:
            roots.append(cls)
    for t, _ in features.parameter_types(model):
        if t not in classes and t not in roots:
            roots.append(t)
    return (*lines, *(type_name(r) for r in roots))


def _problem(
    s: ir.Scenario, name: str, domain: str, type_name: Term, symbol: Term, renamings: list[Renaming]
) -> ProblemView:
    objects = Namer()
    for o in s.objects:
        objects.name(OBJECT, o.name, o.span)
    renamings.extend(objects.renamings)

    def term(n: str) -> str:
        return objects.name(OBJECT, n)

    by_type: dict[str, list[str]] = {}
    for o in s.objects:
        by_type.setdefault(o.type, []).append(term(o.name))
    init = []
    for c in s.init:
        if isinstance(c, ir.Literal):
            if not c.negated:  # the initial state is closed-world: a 'not' fact says nothing
                init.append(condition(c, term, symbol))
        elif (value := init_value(c)) is not None:
            # A signed literal, not '(- n)': the BNF allows only a number here, and it has no sign;
            # planners (ENHSP, unified-planning) read '-3'. kdsl warns (pddl_check).
            init.append(f"(= {expr(value[0], term, symbol)} {format_number(value[1].value)})")
    return ProblemView(
        name=name,
        domain=domain,
        comment=comment(s.doc),
        objects=tuple(f"{' '.join(objs)} - {type_name(t)}" for t, objs in by_type.items()),
        init=tuple(init),
        goal=tuple(condition(c, term, symbol) for c in s.goal),
    )


# ------------------------------------------------------------------ the target


@register
class PddlEmitter(Emitter):
    """PDDL 3.1 with numeric fluents: one domain for the model, one problem per scenario."""

    name = "pddl"
    description = "PDDL domain and one problem per scenario (planning)"

    def emit(self, model: ir.Model) -> dict[str, str]:
        lowered = lower(model)
        files = {"pddl/domain.pddl": self.render("domain.pddl.j2", domain=lowered.domain)}
        for path, problem in lowered.problems.items():
            files[path] = self.render("problem.pddl.j2", problem=problem)
        return files

    def check(self, model: ir.Model, diags: Diagnostics) -> None:
        from kdsl.emit.pddl_check import check_pddl

        check_pddl(model, lower(model).renamings, diags)
