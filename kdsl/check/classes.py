"""Check stage: simple types, enumerations and classes.

Simple types restrict a built-in type (KD101, KD121) with bounds that fit it (KD124) and admit
some value (KD117). Classes have known parents (KD101, KD121) without cycles (KD103) and
attributes of known types (KD101) with sane cardinalities (KD111), no attribute defined twice
in a class or over an inherited one (KD102), ``ref`` only to classes (KD121), and no ``Name``
attribute (KD118: every object has a name already).
"""

from __future__ import annotations

from decimal import Decimal

from kdsl import ir
from kdsl.check.context import Context, where
from kdsl.prelude import INTEGER_TYPES, NUMERIC_TYPES, SIMPLE_TYPES

IMPLICIT_BOUNDS: dict[str, tuple[ir.Bound, ...]] = {
    "positiveInteger": (ir.Bound(op=">", value=Decimal(0)),),
    "nonNegativeInteger": (ir.Bound(op=">=", value=Decimal(0)),),
}


def check_types(ctx: Context) -> None:
    for t in ctx.model.types:
        if ctx.sym.types.get(t.name) is not t:
            continue  # a duplicate, already reported
        if t.is_enum:
            _check_enum(ctx, t)
            continue
        if t.base not in SIMPLE_TYPES:
            span = ctx.loc.name(t.span, t.base, after=t.span, line=True)
            if ctx.sym.type_kind(t.base) is not None:
                ctx.error(
                    "KD121",
                    f"type '{t.name}' restricts '{t.base}', which is not a built-in type",
                    span,
                    hint=f"restrict a built-in type: {', '.join(SIMPLE_TYPES)}",
                )
            else:
                ctx.unknown("built-in type", t.base, span, SIMPLE_TYPES, hint=f"the built-in types are {', '.join(SIMPLE_TYPES)}")
            continue
        if t.bounds and t.base not in NUMERIC_TYPES:
            ctx.error(
                "KD124",
                f"'{t.base}' is not a number type, so it cannot be restricted by bounds",
                t.bounds[0].span,
                hint="bounds restrict number types: " + ", ".join(sorted(NUMERIC_TYPES)),
            )
            continue
        if t.bounds and admits_nothing(IMPLICIT_BOUNDS.get(t.base, ()) + t.bounds, t.base in INTEGER_TYPES):
            ctx.error(
                "KD117",
                f"type '{t.name}' admits no value: {describe_bounds(t.bounds)}",
                t.span,
                hint="check the direction of the bounds",
            )


def _check_enum(ctx: Context, t: ir.SimpleType) -> None:
    if not t.values:
        ctx.error("KD117", f"enumeration '{t.name}' has no values", t.span)
        return
    seen: set[str] = set()
    spans = ctx.loc.names(t.span, list(t.values), after=t.span, line=True)
    for value, span in zip(t.values, spans):
        if value in seen:
            ctx.error("KD102", f"value '{value}' is listed twice in enumeration '{t.name}'", span)
        seen.add(value)


def describe_bounds(bounds: tuple[ir.Bound, ...]) -> str:
    return " and ".join(f"{b.op} {b.value}" for b in bounds)


def admits_nothing(bounds: tuple[ir.Bound, ...], integer: bool) -> bool:
    """True when no number (no whole number, for integer types) satisfies all the bounds."""
    lo, lo_open, hi, hi_open = None, False, None, False
    for b in bounds:
        if b.op in (">", ">="):
            if lo is None or b.value > lo or (b.value == lo and b.op == ">"):
                lo, lo_open = b.value, b.op == ">"
        else:
            if hi is None or b.value < hi or (b.value == hi and b.op == "<"):
                hi, hi_open = b.value, b.op == "<"
    if lo is None or hi is None:
        return False
    if integer:
        from math import ceil, floor

        first = floor(lo) + 1 if lo_open else ceil(lo)
        last = ceil(hi) - 1 if hi_open else floor(hi)
        return first > last
    return lo > hi or (lo == hi and (lo_open or hi_open))


def check_classes(ctx: Context) -> None:
    for c in ctx.model.classes:
        if ctx.sym.classes.get(c.name) is not c:
            continue
        _check_parent(ctx, c)
        _check_attributes(ctx, c)
    _check_cycles(ctx)


def _check_parent(ctx: Context, c: ir.Class) -> None:
    if c.parent is None:
        return
    span = ctx.loc.name(c.span, c.parent, after=c.span, line=True)
    kind = ctx.sym.type_kind(c.parent)
    if kind == "class":
        return
    if kind is not None:
        ctx.error(
            "KD121",
            f"class '{c.name}' cannot extend '{c.parent}': it is a {'built-in' if kind == 'builtin' else 'simple'} type, not a class",
            span,
            hint="a class extends another class; give a simple type as the type of an attribute instead",
        )
    else:
        ctx.unknown("class", c.parent, span, ctx.sym.classes, hint="define the parent class, or remove 'is ...'")


def _check_cycles(ctx: Context) -> None:
    classes = ctx.sym.classes
    reported: set[str] = set()
    for c in classes.values():
        if c.name in reported:
            continue
        chain = ctx.sym.index.ancestors(c.name)
        cur = classes[chain[-1]]
        if cur.parent is None or cur.parent not in chain:
            continue
        cycle = chain[chain.index(cur.parent):]
        if reported.intersection(cycle):
            continue
        reported.update(cycle)
        # report at the class declared last in the cycle: its 'is ...' closes the loop
        last = max((classes[n] for n in cycle), key=lambda k: ctx.model.classes.index(k))
        loop = cycle[cycle.index(last.name):] + cycle[: cycle.index(last.name)]
        text = " → ".join(loop + [loop[0]])
        ctx.error(
            "KD103",
            f"inheritance cycle: {text}",
            ctx.loc.name(last.span, last.parent, after=last.span, line=True),
            hint="a class cannot be its own ancestor; remove one of the 'is ...' links",
        )


def _check_attributes(ctx: Context, c: ir.Class) -> None:
    parent = ctx.sym.index.parent(c.name)
    inherited = ctx.sym.attributes(parent) if parent is not None else {}
    own: dict[str, ir.Attribute] = {}
    for a in c.attributes:
        if a.name == "Name":
            ctx.error(
                "KD118",
                "'Name' is the built-in name of every object; it cannot be declared as an attribute",
                a.span,
                hint="every instance already has a name: the one it is declared with",
            )
            continue
        if a.name in own:
            ctx.error(
                "KD102",
                f"attribute '{a.name}' is defined twice in class '{c.name}'",
                a.span,
                hint=f"the first definition is{where(own[a.name].span)}",
            )
            continue
        if a.name in inherited:
            first, owner = inherited[a.name]
            ctx.error(
                "KD102",
                f"class '{c.name}' redefines attribute '{a.name}', which it inherits from '{owner}'",
                a.span,
                hint=f"the inherited definition is{where(first.span)}; rename one of them",
            )
            continue
        own[a.name] = a
        _check_attribute(ctx, c, a)


def _check_attribute(ctx: Context, c: ir.Class, a: ir.Attribute) -> None:
    type_span = ctx.loc.name(a.span, a.type, after=a.span, line=True)
    kind = ctx.sym.type_kind(a.type)
    if kind is None:
        ctx.unknown("type", a.type, type_span, ctx.sym.type_names, hint="define it as a class, a type or an enum")
    elif a.ref and kind != "class":
        ctx.error(
            "KD121",
            f"'ref' needs a class, but '{a.type}' is a {'built-in' if kind == 'builtin' else kind} type",
            type_span,
            hint="a reference names another object; remove 'ref' for a plain value",
        )
    if a.max is not None and (a.min > a.max or a.max == 0):
        open_ = ctx.loc.name(a.span, "[", after=type_span, line=True)
        close = ctx.loc.name(a.span, "]", after=open_, line=True)
        span = open_
        if open_ is not None and close is not None and open_ is not a.span and close is not a.span:
            span = open_.model_copy(update={"end_line": close.end_line, "end_column": close.end_column})
        if a.min > a.max:
            message = f"cardinality [{a.min}..{a.max}] of '{a.name}': the minimum is greater than the maximum"
        else:
            message = f"cardinality [{a.min}..{a.max}] of '{a.name}' allows no value at all"
        ctx.error("KD111", message, span, hint="write [min..max] with min <= max, and max >= 1 or *")
