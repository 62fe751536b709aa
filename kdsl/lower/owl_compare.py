"""Consistency check, OWL against PDDL: the PDDL rebuilt from the ontologies must equal the PDDL target's.

``check_owl_pddl(result_files, model)`` loads the ``owl/*.owl`` texts of a build with owlready2,
rebuilds the planning model from them alone (kdsl.lower.owl2pddl), and reports every
difference as KD301 at the model source of the differing predicate, function, action or
scenario; when ``pddl/*.pddl`` files are in the build, it also emits PDDL from the rebuilt
model and compares the text file by file. A file that does not load is KD303.
``kdsl check`` calls it through kdsl.consistency (issue 6); it writes nothing.
"""

from __future__ import annotations

import difflib
from typing import Callable, Iterable, Sequence

from kdsl import ir
from kdsl.diagnostics import Diagnostic
from kdsl.lower import features
from kdsl.lower.classes import by_name
from kdsl.lower.owl2pddl import OwlReadError, read_model
from kdsl.lower.owl_read import OwlLoadError, load_texts

DOMAIN_FILE = "pddl/domain.pddl"
STALE = "the OWL files no longer say what the model says: rebuild them; after a fresh build this is a kdsl bug"


def problem_file(scenario: str) -> str:
    return f"pddl/problem-{scenario}.pddl"


def check_owl_pddl(result_files: dict[str, str], model: ir.Model) -> list[Diagnostic]:
    """KD301 for each way the OWL files and the PDDL files (or the model) disagree; KD303 if OWL does not load."""
    owl = {p: t for p, t in result_files.items() if p.startswith("owl/") and p.endswith(".owl")}
    if not owl:
        return []
    where = model.ontology.span if model.ontology else None
    try:
        rebuilt = read_model(load_texts(owl))
    except OwlLoadError as e:
        return [Diagnostic("KD303", f"{e.path} does not load in owlready2: {e.message}", where,
                           hint="rebuild with 'kdsl build'; if it persists, this is a kdsl bug")]  # fmt: skip
    except OwlReadError as e:
        return [Diagnostic("KD303", f"the OWL files do not hold a planning model: {e}", where, hint=STALE)]
    except Exception as e:  # an edited file owlready2 loads but kdsl's reader cannot make sense of
        return [Diagnostic("KD303", f"the OWL files do not hold a planning model ({type(e).__name__}: {e})", where, hint=STALE)]
    found = compare(model, rebuilt)
    diags = [d for _, d in found]
    explained = {path for path, _ in found}
    pddl = {p: t for p, t in result_files.items() if p.startswith("pddl/") and p.endswith(".pddl")}
    if pddl:
        from kdsl.emit.pddl import PddlEmitter

        again = PddlEmitter().emit(rebuilt)
        for path in sorted(set(pddl) | set(again)):
            if pddl.get(path) != again.get(path) and path not in explained:
                diags.append(Diagnostic("KD301", _text_difference(path, pddl.get(path), again.get(path)), where, hint=STALE))
    return diags


def _text_difference(path: str, direct: str | None, rebuilt: str | None) -> str:
    if direct is None:
        return f"the OWL files give {path}, which the PDDL target does not write"
    if rebuilt is None:
        return f"{path} has no counterpart in the OWL files"
    for line in difflib.unified_diff(direct.splitlines(), rebuilt.splitlines(), lineterm="", n=0):
        if line.startswith(("-", "+")) and not line.startswith(("---", "+++")):
            side = "the PDDL target has" if line.startswith("-") else "the OWL files give"
            return f"{path} differs from the PDDL rebuilt from the OWL files: {side} '{line[1:].strip()}'"
    return f"{path} differs from the PDDL rebuilt from the OWL files"


# ------------------------------------------------------------------ item by item


Found = list[tuple[str, Diagnostic]]  # (the PDDL file the difference shows in, the diagnostic)


def compare(model: ir.Model, rebuilt: ir.Model) -> Found:
    """The differences in what PDDL needs: names, parameters, docs, conditions, objects, order."""
    out: Found = []
    where = model.ontology.span if model.ontology else None

    def add(path: str, message: str, span: ir.Span | None) -> None:
        out.append((path, Diagnostic("KD301", message, span or where, hint=STALE)))

    mine, theirs = model.ontology, rebuilt.ontology
    if (mine.name if mine else None) != (theirs.name if theirs else None) or (mine.doc if mine else None) != (
        theirs.doc if theirs else None
    ):
        add(DOMAIN_FILE, "the ontology's name or documentation differs between the model and soap.owl", where)
    _compare_classes(model, rebuilt, add)
    for kind, group, again in (
        ("predicate", model.predicates, rebuilt.predicates),
        ("function", model.functions, rebuilt.functions),
        ("action", model.actions, rebuilt.actions),
    ):
        _compare_named(kind, group, again, DOMAIN_FILE, _compare_declaration, add, where)
    for s in model.scenarios:
        other = next((r for r in rebuilt.scenarios if r.name == s.name), None)
        if other is None:
            add(problem_file(s.name), f"scenario '{s.name}' has no PDDL_Problem in its OWL files", s.span)
        else:
            for message, span in _scenario_differences(s, other):
                add(problem_file(s.name), message, span)
    for r in rebuilt.scenarios:
        if all(s.name != r.name for s in model.scenarios):
            add(problem_file(r.name), f"the OWL files have a scenario '{r.name}' the model does not", where)
    return out


def _compare_classes(model: ir.Model, rebuilt: ir.Model, add: Callable) -> None:
    mine = by_name(model.classes)
    theirs = by_name(rebuilt.classes)
    for name in features.used_classes(model):
        other = theirs.get(name)
        if other is None:
            add(DOMAIN_FILE, f"class '{name}' is missing from the class model ontology", mine[name].span)
        elif other.parent != mine[name].parent:
            add(
                DOMAIN_FILE,
                f"class '{name}' is a subclass of '{mine[name].parent}' in the model but of '{other.parent}' in the ontology",
                mine[name].span,
            )
    if [c for c in features.used_classes(model)] != [c for c in features.used_classes(rebuilt)]:
        add(DOMAIN_FILE, "the planning types are not the same, or not in the same order, in the ontology", None)


def _compare_named(kind: str, mine: Sequence, theirs: Sequence, path: str, compare_one: Callable, add: Callable, where) -> None:
    by_name = {x.name: x for x in theirs}
    for item in mine:
        other = by_name.get(item.name)
        if other is None:
            add(path, f"{kind} '{item.name}' is missing from soap.owl", item.span)
            continue
        for message, span in compare_one(kind, item, other):
            add(path, message, span or item.span)
    names = {x.name for x in mine}
    for other in theirs:
        if other.name not in names:
            add(path, f"soap.owl has a {kind} '{other.name}' the model does not", where)
    if [x.name for x in mine if x.name in by_name] != [x.name for x in theirs if x.name in names]:
        add(path, f"the {kind}s are not in the model's order in soap.owl", mine[0].span if mine else where)


def _compare_declaration(kind: str, item, other) -> Iterable[tuple[str, ir.Span | None]]:
    if _params(item.params) != _params(other.params):
        yield (
            f"{kind} '{item.name}' has parameters ({_params(item.params)}) in the model but "
            f"({_params(other.params)}) in soap.owl",
            item.span,
        )
    if item.doc != other.doc:
        yield f"the documentation of {kind} '{item.name}' differs in soap.owl", item.span
    if isinstance(item, ir.Action):
        yield from _sequence(f"action '{item.name}'", "precondition", item.preconditions, other.preconditions, item.span)
        yield from _sequence(f"action '{item.name}'", "effect", item.effects, other.effects, item.span)


def _scenario_differences(s: ir.Scenario, other: ir.Scenario) -> Iterable[tuple[str, ir.Span | None]]:
    mine = [(o.name, o.type) for o in s.objects]
    theirs = [(o.name, o.type) for o in other.objects]
    if mine != theirs:
        types = dict(theirs)
        missing = [o for o in s.objects if (o.name, o.type) not in theirs]
        extra = [n for n, t in theirs if n not in dict(mine)]
        for o in missing:
            if o.name in types:
                yield (f"object '{o.name}' of scenario '{s.name}' is a {o.type} in the model but a "
                       f"{types[o.name]} in its OWL files", o.span)  # fmt: skip
            else:
                yield f"object '{o.name}' of scenario '{s.name}' is missing from its OWL files", o.span
        for n in extra:
            yield f"the OWL files of scenario '{s.name}' have an object '{n}' the model does not", s.span
        if not missing and not extra:
            yield f"the objects of scenario '{s.name}' are in another order in its OWL files", s.span
    if s.doc != other.doc:
        yield f"the documentation of scenario '{s.name}' differs in its OWL files", s.span
    yield from _sequence(f"scenario '{s.name}'", "init fact", s.init, other.init, s.span)
    yield from _sequence(f"scenario '{s.name}'", "goal", s.goal, other.goal, s.span)


def _sequence(owner: str, what: str, mine: Sequence, theirs: Sequence, span) -> Iterable[tuple[str, ir.Span | None]]:
    """How two condition (or effect) lists differ: changed, missing or extra elements, or their order."""
    missing = [a for a in mine if a not in theirs]
    extra = [b for b in theirs if b not in mine]
    for a, b in zip(missing, extra):
        i = list(mine).index(a) + 1
        yield f"{owner}: {what} {i} is '{show(a)}' in the model but '{show(b)}' in the OWL files", a.span or span
    for a in missing[len(extra) :]:
        yield f"{owner}: {what} '{show(a)}' is missing from the OWL files", a.span or span
    for b in extra[len(missing) :]:
        yield f"{owner}: the OWL files have an extra {what} '{show(b)}'", span
    if not missing and not extra and list(mine) != list(theirs):
        yield f"{owner}: the {what}s are in another order in the OWL files", span


def _params(params: Sequence[ir.Param]) -> str:
    return ", ".join(f"{p.name}: {p.type}" for p in params)


def show(x) -> str:
    """A condition, effect or expression in the language's syntax."""
    if isinstance(x, ir.Literal):
        return f"{'not ' if x.negated else ''}{x.predicate}({', '.join(x.args)})"
    if isinstance(x, ir.Comparison):
        return f"{show(x.left)} {x.op} {show(x.right)}"
    if isinstance(x, ir.NumericEffect):
        return f"{x.op} {show(x.target)} {'to' if x.op == 'assign' else 'by'} {show(x.value)}"
    if isinstance(x, ir.Number):
        from kdsl.emit.base import format_number

        return format_number(x.value)
    if isinstance(x, ir.FTerm):
        return f"{x.function}({', '.join(x.args)})"
    if isinstance(x, ir.BinOp):
        return f"({show(x.left)} {x.op} {show(x.right)})"
    if isinstance(x, ir.Neg):
        return f"-{show(x.arg)}"
    return str(x)
