"""Emitter stage, OWL target: what the OWL output cannot express, reported at its source span.

- KD201: a name that cannot be an IRI fragment and XML name; a namespace that is not a plain
  IRI; a predicate or function with more than two parameters (a SOAP predicate has only a
  reference and a target parameter, Ontology/Kitting/soap.owl); a relation that is not binary
  or whose formula cannot be a class expression; a value type outside the OWL 2 datatype map
  (a warning: its values are written as plain strings)
- KD304: two model elements that would get the same IRI or file name
"""

from __future__ import annotations

import re
from typing import Iterator

from kdsl import ir
from kdsl.diagnostics import Diagnostics
from kdsl.emit.owl_soap_vocab import VOCABULARY_NAMES
from kdsl.lower.owl_names import (
    BUILTIN_RELATIONS,
    SOAP_FILE,
    ClassIndex,
    datatype_name,
    iris,
    model_stem,
    namespace_ok,
    predicate_class,
)

# Model names become IRI fragments and XML names; '.' is kept for the names kdsl derives.
NAME = re.compile(r"[A-Za-z_][A-Za-z0-9_-]*\Z")
MAX_ARGS = 2


def check_owl(model: ir.Model, diags: Diagnostics) -> None:
    _check_namespace(model, diags)
    for what, name, span in _named(model):
        if not NAME.match(name):
            diags.error(
                "KD201",
                f"the {what} name '{name}' cannot be written in OWL",
                span,
                hint="OWL names here are letters, digits, '_' and '-', starting with a letter or '_'",
            )
    _check_arity(model, diags)
    _check_relations(model, diags)
    _check_datatypes(model, diags)
    _check_collisions(model, diags)


def _check_namespace(model: ir.Model, diags: Diagnostics) -> None:
    onto = model.ontology
    if onto and onto.namespace and not namespace_ok(onto.namespace):
        diags.error(
            "KD201",
            f"the namespace '{onto.namespace}' is not an IRI kdsl can write in OWL",
            onto.span,
            hint="use an absolute IRI without spaces, quotes, '&', '%' or angle brackets, e.g. http://example.org/cell.owl",
        )


def _named(model: ir.Model) -> Iterator[tuple[str, str, ir.Span | None]]:
    if model.ontology:
        yield "ontology", model.ontology.name, model.ontology.span
    for t in model.types:
        yield "type", t.name, t.span
    for c in model.classes:
        yield "class", c.name, c.span
        for a in c.attributes:
            yield "attribute", a.name, a.span
    for group, what in ((model.predicates, "predicate"), (model.functions, "function"), (model.actions, "action")):
        for owner in group:
            yield what, owner.name, owner.span
            for p in owner.params:
                yield "parameter", p.name, p.span
    for r in model.relations:
        yield "relation", r.name, r.span
    for s in model.scenarios:
        yield "scenario", s.name, s.span
        for o in s.objects:
            yield "object", o.name, o.span
        for inst in s.world:
            yield from _instances(inst)


def _instances(inst: ir.Instance) -> Iterator[tuple[str, str, ir.Span | None]]:
    yield "instance", inst.name, inst.span
    for slot in inst.slots:
        values = slot.value.items if isinstance(slot.value, ir.ListValue) else (slot.value,)
        for v in values:
            if isinstance(v, ir.Instance):
                yield from _instances(v)


def _check_arity(model: ir.Model, diags: Diagnostics) -> None:
    for group, what in ((model.predicates, "predicate"), (model.functions, "function")):
        for owner in group:
            if len(owner.params) > MAX_ARGS:
                diags.error(
                    "KD201",
                    f"the {what} '{owner.name}' has {len(owner.params)} parameters; in the SOAP ontology a "
                    f"{what} has at most two, a reference and a target parameter",
                    owner.params[MAX_ARGS].span or owner.span,
                    hint=f"split it into {what}s of two parameters, or add a class whose objects group the others",
                )


def _check_relations(model: ir.Model, diags: Diagnostics) -> None:
    names = {r.name for r in model.relations}
    for r in model.relations:
        if len(r.params) != 2:
            diags.error(
                "KD201",
                f"the relation '{r.name}' has {_count(len(r.params))}; an OWL state relation relates two objects",
                r.span,
            )
            continue
        for atom in _atoms(r.formula):
            args = tuple(p.base for p in atom.args)
            steps = any(p.steps for p in atom.args)
            swapped = args == (r.params[1], r.params[0])
            if steps or (args != r.params and not (swapped and atom.name in BUILTIN_RELATIONS)):
                shown = ", ".join(".".join((p.base, *p.steps)) for p in atom.args)
                diags.error(
                    "KD201",
                    f"'{atom.name}({shown})' in relation '{r.name}' cannot be part of an OWL class: a relation "
                    f"class can only use other relations on ({', '.join(r.params)})",
                    atom.span or r.span,
                    hint=f"define the converse of '{atom.name}' and use it on ({', '.join(r.params)})"
                    if swapped and atom.name in names
                    else None,
                )


def _count(n: int) -> str:
    return "one parameter" if n == 1 else f"{n} parameters"


def _atoms(f: ir.Formula) -> Iterator[ir.Atom]:
    if isinstance(f, ir.Atom):
        yield f
    elif isinstance(f, ir.Not):
        yield from _atoms(f.arg)
    else:
        for a in f.args:
            yield from _atoms(a)


def _check_datatypes(model: ir.Model, diags: Diagnostics) -> None:
    index = ClassIndex(model)
    for t in model.types:
        if index.base_datatype(t.base) is None and t.base not in index.types:
            diags.warning(
                "KD201",
                f"OWL 2 has no datatype for '{t.base}'; the values of '{t.name}' are written as plain strings",
                t.span,
            )
    for c in model.classes:
        for a in c.attributes:
            if a.type not in index.classes and a.type not in index.types and index.base_datatype(a.type) is None:
                diags.warning(
                    "KD201",
                    f"OWL 2 has no datatype for '{a.type}'; the values of '{c.name}.{a.name}' are written as plain strings",
                    a.span,
                )


class _Claims:
    """IRIs (or file names) taken so far, and by what; a second taker is a KD304."""

    def __init__(self, diags: Diagnostics, case_blind: bool = False) -> None:
        self.diags = diags
        self.case_blind = case_blind
        self.taken: dict[str, tuple[str, ir.Span | None]] = {}
        self.reported: set[ir.Span | None] = set()  # one collision per model element is enough

    def claim(self, iri: str, what: str, span: ir.Span | None) -> None:
        key = iri.lower() if self.case_blind else iri
        if key not in self.taken:
            self.taken[key] = (what, span)
            return
        other, other_span = self.taken[key]
        if other == what or (span is not None and span in self.reported):
            return  # a second definition of the same thing (the semantic rules report it), or said already
        self.reported.add(span)
        shown = iri.rsplit("#", 1)[-1]
        self.diags.error(
            "KD304",
            f"the {what} and the {other} would both be '{shown}' in the OWL output",
            span,
            hint=f"rename one of them; the {other} is at {other_span}"
            if other_span
            else f"the {other} is part of every OWL output of kdsl; rename the {what.split(' ')[0]}",
        )


def _check_collisions(model: ir.Model, diags: Diagnostics) -> None:
    index = ClassIndex(model)
    names = iris(model)
    terms = _Claims(diags)
    ns, soap = names.model_ns, names.soap_ns
    for c in index.classes.values():
        terms.claim(ns + c.name, f"class '{c.name}'", c.span)
        for prop in index.properties(c):
            what = f"attribute '{c.name}.{prop.attribute.name}'"
            terms.claim(ns + prop.name, what, prop.attribute.span)
            if prop.inverse:
                terms.claim(ns + prop.inverse, what + " (its inverse)", prop.attribute.span)
    for t in index.types.values():
        terms.claim(ns + datatype_name(t.name), f"type '{t.name}'", t.span)
    for n in sorted(VOCABULARY_NAMES):
        terms.claim(soap + n, f"SOAP term '{n}'", None)
    for owl_name in BUILTIN_RELATIONS.values():
        terms.claim(soap + owl_name, f"built-in relation '{owl_name}'", None)
    for r in model.relations:
        terms.claim(soap + r.name, f"relation '{r.name}'", r.span)
    for p in model.predicates:
        terms.claim(soap + predicate_class(p.name), f"class of predicate '{p.name}'", p.span)
        terms.claim(soap + p.name, f"predicate '{p.name}'", p.span)
    for f in model.functions:
        terms.claim(soap + f.name, f"function '{f.name}'", f.span)
    for a in model.actions:
        terms.claim(soap + a.name, f"action '{a.name}'", a.span)
    files = _Claims(diags, case_blind=True)  # file systems that ignore case would merge them
    stem = model_stem(model)
    onto = model.ontology
    files.claim(f"{SOAP_FILE}.owl", "SOAP ontology (file soap.owl)", None)
    files.claim(f"{stem}.owl", f"ontology '{onto.name if onto else stem}' (file {stem}.owl)", onto.span if onto else None)
    for s in model.scenarios:
        for part in ("init", "goal"):
            files.claim(f"{s.name}-{part}.owl", f"scenario '{s.name}' (file {s.name}-{part}.owl)", s.span)
