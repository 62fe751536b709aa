"""Consistency stage, PDDL expectations: the model through the PDDL namer (``kdsl.lower.pddl_names``).

Each class used as a parameter or object type (and its ancestors) is a type with its parent's
type; each predicate and function a symbol with its arity; each action an action with its
arity; each scenario a problem of the domain in ``pddl/problem-<name>.pddl``, with each of
its objects of the object's type. PDDL ignores case, so each namespace must be one to one
without case. The names are those the PDDL emitter's own lowering gave (kdsl.emit.pddl).
"""

from __future__ import annotations

from dataclasses import replace
from typing import Callable

from kdsl import ir
from kdsl.consistency.expect import Element, Expectations
from kdsl.consistency.inventory import ACTION, FUNCTION, OBJECT, PREDICATE, SCENARIO, TYPE, Failure
from kdsl.consistency.read_pddl import DOMAIN, DOMAIN_FILE
from kdsl.lower import features
from kdsl.lower.pddl_names import OBJECT as OBJECT_NS
from kdsl.lower.pddl_names import RESERVED, TYPE as TYPE_NS
from kdsl.lower.pddl_names import Namer


def _declared(text: str) -> str:
    """The name in a declaration ``(name ?a - A ...)``."""
    return text[1:].split()[0].rstrip(")")


def expect_pddl(model: ir.Model) -> Expectations:
    from kdsl.emit.pddl import lower

    lowered = lower(model)
    domain = lowered.domain
    ex = Expectations("pddl")
    ex.file_elements[DOMAIN_FILE] = Element("model", model.ontology.name if model.ontology else "model", model.ontology.span if model.ontology else None)
    ex.default_element = ex.file_elements[DOMAIN_FILE]
    ex.expect(ex.default_element, DOMAIN, domain.name, "the PDDL domain name", file=DOMAIN_FILE)

    classes = {c.name: c for c in reversed(model.classes)}
    used = features.used_classes(model)
    types = Namer()
    for c in used:
        types.name(TYPE_NS, c)
    for c in used:
        parent = classes[c].parent
        ex.expect(
            Element("class", c, classes[c].span), TYPE, types.name(TYPE_NS, c), f"a type of {DOMAIN_FILE}",
            file=DOMAIN_FILE, detail=types.name(TYPE_NS, parent) if parent in used else None,
            detail_what="parent type", fold=True,
        )  # fmt: skip
    for group, views, kind in ((model.predicates, domain.predicates, PREDICATE), (model.functions, domain.functions, FUNCTION)):
        for d, view in zip(group, views):
            ex.expect(
                Element(kind, d.name, d.span), kind, _declared(view.text), f"a {kind} of {DOMAIN_FILE}",
                file=DOMAIN_FILE, detail=len(d.params), detail_what="number of parameters", namespace="symbol", fold=True,
            )  # fmt: skip
    for a, view in zip(model.actions, domain.actions):
        ex.expect(
            Element("action", a.name, a.span), ACTION, view.name, f"an action of {DOMAIN_FILE}",
            file=DOMAIN_FILE, detail=len(a.params), detail_what="number of parameters", fold=True,
        )  # fmt: skip
    for s, (path, problem) in zip(model.scenarios, lowered.problems.items()):
        scenario = Element("scenario", s.name, s.span)
        ex.file_elements[path] = scenario
        ex.expect(
            scenario, SCENARIO, problem.name, f"a PDDL problem ({path})", file=path,
            detail={"file": path, "domain": domain.name}, detail_what="file and domain", fold=True,
        )  # fmt: skip
        objects = Namer()
        for o in s.objects:
            objects.name(OBJECT_NS, o.name)
        for o in s.objects:
            ex.expect(
                Element("object", f"{s.name}/{o.name}", o.span), OBJECT, f"{problem.name}/{objects.name(OBJECT_NS, o.name)}",
                f"an object of {path}", file=path, detail=types.name(TYPE_NS, o.type) if o.type in classes else None,
                detail_what="type", namespace=f"object:{s.name}", fold=True,
            )  # fmt: skip
    for word in sorted(RESERVED):
        for space in (TYPE, "symbol", ACTION):
            ex.reserve(space, word, f"the PDDL keyword '{word}'", fold=True)
    for kind, what in ((TYPE, "type"), (PREDICATE, "predicate"), (FUNCTION, "function"), (ACTION, "action"), (SCENARIO, "problem")):
        ex.claim(kind, f"PDDL {what}", fold=True, accepts=(lambda n: n != "object") if kind == TYPE else (lambda n: True))
    ex.claim(OBJECT, "PDDL object", fold=True, show=_object_label)
    ex.adjust = _negative_values(model, lowered.problems)
    return ex


def _negative_values(model: ir.Model, problems: dict) -> Callable[[Failure], Failure]:
    """The pddl package refuses a negative initial value ('-3'), which kdsl writes and warns of
    (kdsl.emit.pddl_check); in such a problem file, its refusal is a warning."""
    negative = {
        path
        for s, path in zip(model.scenarios, problems)
        if any(isinstance(c, ir.Comparison) and any(isinstance(x, ir.Number) and x.value < 0 for x in (c.left, c.right)) for c in s.init)
    }

    def adjust(f: Failure) -> Failure:
        if f.tool == "pddl" and f.file in negative and f.severity == "error":
            return replace(f, severity="warning", message=f.message + " (a negative initial value, see the warning at the scenario)")
        return f

    return adjust


def _object_label(key: str) -> str:
    problem, _, name = key.partition("/")
    return f"'{name}' of problem '{problem}'"
