"""Check stage: signatures (parameters) and formulas of predicates, functions and relations.

Parameters are objects, so their types are classes (KD101, KD121), and a name is a parameter
once per signature (KD102). A formula — a relation's body or a predicate's spatial definition
``holds when`` — applies relations and predicates (KD101; a function is KD106) to the right
number (KD104) of parameters (KD108); in a predicate's definition a path ``robot.EndEffector``
follows class attributes (KD113) and its class must fit the parameter (KD105). A definition
may not depend on itself (KD123), or it could never be evaluated.
"""

from __future__ import annotations

from kdsl import ir
from kdsl.check.context import Context, plural
from kdsl.diagnostics import did_you_mean
from kdsl.prelude import BUILTIN_RELATION_ARITY, BUILTIN_RELATIONS

Env = dict[str, "str | None"]  # parameter or object name → its class (None: unknown or not a class)


def check_params(ctx: Context, owner: str, params: tuple[ir.Param, ...]) -> Env:
    """Check a typed parameter list; return the environment of its names."""
    env: Env = {}
    for p in params:
        name_span = ctx.loc.name(p.span, p.name)
        if p.name in env:
            ctx.error("KD102", f"parameter '{p.name}' appears twice in {owner}", name_span, hint="rename one of them")
            continue
        env[p.name] = check_object_type(ctx, p.type, ctx.loc.name(p.span, p.type, after=name_span), "parameter")
    return env


def check_object_type(ctx: Context, type_name: str, span: ir.Span | None, what: str) -> str | None:
    """The type of a parameter or scenario object must be a class; return it when it is."""
    kind = ctx.sym.type_kind(type_name)
    if kind == "class":
        return type_name
    if kind is None:
        ctx.unknown("class", type_name, span, ctx.sym.classes, hint="define the class, or use one of the model's classes")
    else:
        ctx.error(
            "KD121",
            f"the type of a {what} must be a class; '{type_name}' is a {'built-in' if kind == 'builtin' else kind} type",
            span,
            hint=f"a {what} stands for an object, so its type is a class; numbers and strings are attributes of classes",
        )
    return None


def signature_text(params: tuple[ir.Param, ...] | tuple[str, ...]) -> str:
    return ", ".join(p if isinstance(p, str) else f"{p.name}: {p.type}" for p in params)


def check_signatures(ctx: Context) -> None:
    sym = ctx.sym
    for p in ctx.model.predicates:
        if sym.predicates.get(p.name) is p:
            env = check_params(ctx, f"predicate '{p.name}'", p.params)
            if p.definition is not None:
                check_formula(ctx, p.definition, env, f"predicate '{p.name}'", typed=True)
    for f in ctx.model.functions:
        if sym.functions.get(f.name) is f:
            check_params(ctx, f"function '{f.name}'", f.params)
    for r in ctx.model.relations:
        if sym.relations.get(r.name) is r:
            env: Env = {}
            spans = ctx.loc.names(r.span, list(r.params), after=r.span, line=True)
            for name, span in zip(r.params, spans):
                if name in env:
                    ctx.error("KD102", f"parameter '{name}' appears twice in relation '{r.name}'", span, hint="rename one of them")
                env[name] = None
            check_formula(ctx, r.formula, env, f"relation '{r.name}'", typed=False)
    check_recursion(ctx)


def atoms(formula: ir.Formula) -> list[ir.Atom]:
    """The atoms of a formula in source order (iterative: formulas can be deep)."""
    out: list[ir.Atom] = []
    stack: list[ir.Formula] = [formula]
    while stack:
        f = stack.pop()
        if isinstance(f, ir.Atom):
            out.append(f)
        elif isinstance(f, ir.Not):
            stack.append(f.arg)
        else:
            stack.extend(reversed(f.args))
    return out


def check_formula(ctx: Context, formula: ir.Formula, env: Env, owner: str, typed: bool) -> None:
    for atom in atoms(formula):
        _check_atom(ctx, atom, env, owner, typed)


def _check_atom(ctx: Context, atom: ir.Atom, env: Env, owner: str, typed: bool) -> None:
    sym = ctx.sym
    name_span = ctx.loc.name(atom.span, atom.name)
    kind = sym.signature_kind(atom.name)
    arg_types = [_path_type(ctx, path, env, owner, typed) for path in atom.args]
    if kind is None:
        candidates = list(sym.relations) + list(sym.predicates) + list(BUILTIN_RELATIONS)
        ctx.unknown("relation or predicate", atom.name, name_span, candidates,
                    hint="a formula uses the built-in relations (x-DC ... z-NTPPi, greater-x ... smaller-z), the model's relations and predicates")
        return
    if kind == "function":
        ctx.error(
            "KD106",
            f"'{atom.name}' is a function; a formula needs a relation or a predicate",
            name_span,
            hint="compare a function's value in an action's 'requires' block instead",
        )
        return
    if kind == "action":
        ctx.error("KD121", f"'{atom.name}' is an action; a formula needs a relation or a predicate", name_span)
        return
    if kind == "predicate":
        params: tuple = sym.predicates[atom.name].params
    elif kind == "relation":
        params = sym.relations[atom.name].params
    else:
        params = ("a", "b")[:BUILTIN_RELATION_ARITY]
    if not check_arity(ctx, kind, atom.name, params, atom.args, atom.span, [a.span for a in atom.args]):
        return
    for i, (path, have) in enumerate(zip(atom.args, arg_types), start=1):
        if have is None:
            continue
        shown = ".".join((path.base,) + path.steps)
        if have[0] != "class":
            ctx.error(
                "KD105",
                f"'{shown}' is a {have[1]} value, but {kind} '{atom.name}' relates objects",
                path.span,
                hint="a path in a formula must end at an attribute whose type is a class",
            )
            continue
        if kind == "predicate":
            want = params[i - 1].type
            if sym.type_kind(want) == "class" and not sym.conforms(have[1], want):
                ctx.error(
                    "KD105",
                    f"'{shown}' is a {have[1]}, but argument {i} of '{atom.name}' must be a {want}",
                    path.span,
                    hint=f"predicate {atom.name}({signature_text(params)})",
                )


def check_arity(ctx: Context, kind: str, name: str, params: tuple, args: tuple, span: ir.Span | None,
                arg_spans: list[ir.Span | None]) -> bool:
    """KD104 when the number of arguments is wrong; return whether it was right."""
    if len(args) == len(params):
        return True
    where = arg_spans[len(params)] if len(args) > len(params) else span
    sig = f" ({signature_text(params)})" if params else ""
    ctx.error(
        "KD104",
        f"{kind} '{name}' takes {plural(len(params), 'argument')}{sig}, but is given {len(args)}",
        where,
        hint=f"{kind} {name}({signature_text(params)})" if params and not isinstance(params[0], str) else None,
    )
    return False


def _path_type(ctx: Context, path: ir.Path, env: Env, owner: str, typed: bool) -> tuple[str, str] | None:
    """(kind, type) at the end of a path, ('class', C) for objects; None when unknown."""
    spans = ctx.loc.names(path.span, [path.base, *path.steps])
    if path.base not in env:
        ctx.unknown("parameter", path.base, spans[0], env, code="KD108",
                    hint=f"the parameters of {owner} are: {', '.join(env) or 'none'}")
        return None
    if not path.steps:
        t = env[path.base]
        return ("class", t) if t is not None else None
    if not typed:
        ctx.error(
            "KD121",
            f"'{path.base}.{'.'.join(path.steps)}' follows attributes, but the parameters of {owner} have no type",
            spans[1],
            hint="use the path in a predicate's 'holds when' definition, whose parameters have classes",
        )
        return None
    cls = env[path.base]
    if cls is None:
        return None
    current: tuple[str, str] = ("class", cls)
    for step, span in zip(path.steps, spans[1:]):
        if current[0] != "class":
            ctx.error("KD113", f"'{step}' follows '{current[1]}', which is a {current[1]} value with no attributes", span)
            return None
        attr = ctx.sym.attribute(current[1], step)
        if attr is None:
            attrs = ctx.sym.attributes(current[1])
            ctx.error("KD113", f"class '{current[1]}' has no attribute '{step}'", span,
                      hint=did_you_mean(step, attrs) or f"the attributes of {current[1]} are: {', '.join(attrs) or 'none'}")
            return None
        kind = ctx.sym.type_kind(attr.type)
        if kind is None:
            return None  # an unknown attribute type, reported with the class
        current = ("class", attr.type) if kind == "class" else (kind, attr.type)
    return current


def check_recursion(ctx: Context) -> None:
    """KD123: a relation or predicate definition that depends on itself."""
    sym = ctx.sym
    defs: dict[str, tuple[str, ir.Formula, ir.Node]] = {}
    for r in sym.relations.values():
        defs[r.name] = ("relation", r.formula, r)
    for p in sym.predicates.values():
        if p.definition is not None:
            defs[p.name] = ("predicate", p.definition, p)
    uses = {name: [a for a in atoms(f) if a.name in defs] for name, (_, f, _) in defs.items()}
    reported: set[str] = set()
    for name in defs:
        if name in reported:
            continue
        path = _path_back(name, uses)
        if path is None:
            continue
        reported.update(path)
        kind = defs[name][0]
        first = next(a for a in uses[name] if a.name == (path[1] if len(path) > 1 else name))
        chain = " → ".join(path + [name])
        ctx.error(
            "KD123",
            f"{kind} '{name}' is defined in terms of itself: {chain}",
            ctx.loc.name(first.span, first.name),
            hint="a definition must bottom out in the built-in relations",
        )


def _path_back(start: str, uses: dict[str, list[ir.Atom]]) -> list[str] | None:
    """A shortest chain start → ... → (back to start), or None."""
    from collections import deque

    prev: dict[str, str] = {}
    queue = deque([start])
    seen = {start}
    while queue:
        cur = queue.popleft()
        for atom in uses[cur]:
            nxt = atom.name
            if nxt == start:
                chain = [cur]
                while chain[-1] != start:
                    chain.append(prev[chain[-1]])
                return list(reversed(chain))
            if nxt not in seen:
                seen.add(nxt)
                prev[nxt] = cur
                queue.append(nxt)
    return None
