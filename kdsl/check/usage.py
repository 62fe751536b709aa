"""Check stage: definitions nothing uses (KD110, warnings).

A simple type or enumeration is used when an attribute has it. A class is used when some
definition names it (as an attribute type, a parent, a parameter or object type, or the class
of a world instance) — or when one of its ancestors is an attribute, parameter or object type,
because an instance of the class can then stand where the ancestor is expected (the leaf
classes of an ontology are used this way). A predicate is used when an action (condition,
effect, detector), a scenario (init, goal) or another predicate's definition applies it; a
function when an action or scenario does; a relation when a predicate or another relation does.
"""

from __future__ import annotations

from kdsl import ir
from kdsl.check.conditions import fterms
from kdsl.check.context import Context
from kdsl.check.signatures import atoms
from kdsl.check.worlds import all_instances


def check_unused(ctx: Context) -> None:
    model, sym = ctx.model, ctx.sym
    as_type: set[str] = set()  # names used where an instance of them (or of a subclass) goes
    named: set[str] = set()  # any other mention of a class or type
    called: set[str] = set()  # predicates, functions and relations applied somewhere

    for c in model.classes:
        if c.parent:
            named.add(c.parent)
        as_type.update(a.type for a in c.attributes)
    for sig in list(model.predicates) + list(model.functions) + list(model.actions):
        as_type.update(p.type for p in sig.params)
    for p in model.predicates:
        if p.definition is not None:
            called.update(a.name for a in atoms(p.definition) if a.name != p.name)
    for r in model.relations:
        called.update(a.name for a in atoms(r.formula) if a.name != r.name)
    for a in model.actions:
        _conditions(a.preconditions, called)
        for e in a.effects:
            if isinstance(e, ir.Literal):
                called.add(e.predicate)
            else:
                called.add(e.target.function)
                called.update(t.function for t in fterms(e.value))
        for fm in a.failures:
            called.update(d.predicate for d in fm.detected_by)
    for sc in model.scenarios:
        as_type.update(o.type for o in sc.objects)
        named.update(i.cls for i in all_instances(sc.world))
        _conditions(sc.init, called)
        _conditions(sc.goal, called)

    for t in model.types:
        if sym.types.get(t.name) is t and t.name not in as_type:
            ctx.warning("KD110", f"{'enumeration' if t.is_enum else 'type'} '{t.name}' is never used", t.span,
                        hint="no attribute has this type; remove it or use it")
    for c in model.classes:
        if sym.classes.get(c.name) is not c or c.name in as_type or c.name in named:
            continue
        if any(anc in as_type for anc in sym.ancestors(c.name)):
            continue
        ctx.warning("KD110", f"class '{c.name}' is never used", c.span,
                    hint="no attribute, parameter, object or world instance has this class or a superclass of it")
    for what, defs in (("predicate", model.predicates), ("function", model.functions), ("relation", model.relations)):
        for d in defs:
            if getattr(sym, what + "s").get(d.name) is d and d.name not in called:
                ctx.warning("KD110", f"{what} '{d.name}' is never used", d.span, hint=_UNUSED_HINT[what])


_UNUSED_HINT = {
    "predicate": "no action, scenario or predicate definition applies it",
    "function": "no action or scenario uses its value",
    "relation": "no predicate definition or other relation applies it",
}


def _conditions(conds: tuple[ir.Condition, ...], called: set[str]) -> None:
    for c in conds:
        if isinstance(c, ir.Literal):
            called.add(c.predicate)
        else:
            called.update(t.function for t in fterms(c.left))
            called.update(t.function for t in fterms(c.right))
