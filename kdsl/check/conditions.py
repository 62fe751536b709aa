"""Check stage: literals, function terms and numeric expressions (actions and scenarios alike).

A literal names a predicate (KD101; a function is KD106, a relation or action KD121) and a
function term names a function (KD101; a predicate is KD107), each with the right number of
arguments (KD104) of fitting classes (KD105; a subclass fits where its superclass is
expected). What an argument may be depends on the caller: an action's parameter (KD108
otherwise) or a scenario's object (KD109 otherwise).
"""

from __future__ import annotations

from typing import Callable

from kdsl import ir
from kdsl.check.context import Context
from kdsl.check.signatures import Env, check_arity, signature_text

#: Reports an argument that is not in the environment: (name, span).
UnknownArg = Callable[[str, "ir.Span | None"], None]


def check_literal(ctx: Context, lit: ir.Literal, env: Env, unknown_arg: UnknownArg) -> None:
    name_span = ctx.loc.name(lit.span, lit.predicate)
    arg_spans = ctx.loc.names(lit.span, list(lit.args), after=name_span)
    _check_args_known(lit.args, arg_spans, env, unknown_arg)
    pred = resolve_predicate(ctx, lit.predicate, name_span)
    if pred is None:
        return
    if check_arity(ctx, "predicate", pred.name, pred.params, lit.args, lit.span, arg_spans):
        _check_arg_types(ctx, "predicate", pred.name, pred.params, lit.args, arg_spans, env)


def resolve_predicate(ctx: Context, name: str, span: ir.Span | None) -> ir.Predicate | None:
    """The predicate called ``name``; a finding (KD101, KD106, KD121) and None if there is none."""
    sym = ctx.sym
    kind = sym.signature_kind(name)
    if kind == "predicate":
        return sym.predicates[name]
    if kind is None:
        ctx.unknown("predicate", name, span, sym.predicates, hint="define it with 'predicate name(param: Class, ...)'")
    elif kind == "function":
        ctx.error(
            "KD106",
            f"'{name}' is a function, not a predicate",
            span,
            hint=f"a function has a value: compare it, as in '{name}(...) = 1'",
        )
    elif kind in ("relation", "built-in relation"):
        ctx.error(
            "KD121",
            f"'{name}' is a {kind}, not a predicate",
            span,
            hint=f"relations hold in the geometric world; define a predicate with 'holds when {name}(...)' and use that",
        )
    else:
        ctx.error("KD121", f"'{name}' is an {kind}, not a predicate", span)
    return None


def check_fterm(ctx: Context, term: ir.FTerm, env: Env, unknown_arg: UnknownArg) -> None:
    sym = ctx.sym
    name_span = ctx.loc.name(term.span, term.function)
    arg_spans = ctx.loc.names(term.span, list(term.args), after=name_span)
    _check_args_known(term.args, arg_spans, env, unknown_arg)
    kind = sym.signature_kind(term.function)
    if kind is None:
        ctx.unknown("function", term.function, name_span, sym.functions,
                    hint="define it with 'function name(param: Class, ...)'")
        return
    if kind != "function":
        if kind == "predicate":
            ctx.error(
                "KD107",
                f"'{term.function}' is a predicate, not a function: it is true or false and has no number value",
                name_span,
                hint=f"write '{term.function}(...)' on a line of its own (or 'not {term.function}(...)')",
            )
        else:
            ctx.error("KD121", f"'{term.function}' is {'an' if kind[0] in 'ae' else 'a'} {kind}, not a function", name_span)
        return
    fn = sym.functions[term.function]
    if check_arity(ctx, "function", fn.name, fn.params, term.args, term.span, arg_spans):
        _check_arg_types(ctx, "function", fn.name, fn.params, term.args, arg_spans, env)


def fterms(expr: ir.Expr) -> list[ir.FTerm]:
    out: list[ir.FTerm] = []
    stack: list[ir.Expr] = [expr]
    while stack:
        e = stack.pop()
        if isinstance(e, ir.FTerm):
            out.append(e)
        elif isinstance(e, ir.BinOp):
            stack.extend((e.right, e.left))
        elif isinstance(e, ir.Neg):
            stack.append(e.arg)
    return out


def check_expr(ctx: Context, expr: ir.Expr, env: Env, unknown_arg: UnknownArg) -> None:
    for term in fterms(expr):
        check_fterm(ctx, term, env, unknown_arg)


def check_condition(ctx: Context, cond: ir.Condition, env: Env, unknown_arg: UnknownArg) -> None:
    if isinstance(cond, ir.Literal):
        check_literal(ctx, cond, env, unknown_arg)
    else:
        check_expr(ctx, cond.left, env, unknown_arg)
        check_expr(ctx, cond.right, env, unknown_arg)


def _check_args_known(args: tuple[str, ...], spans: list, env: Env, unknown_arg: UnknownArg) -> None:
    for arg, span in zip(args, spans):
        if arg not in env:
            unknown_arg(arg, span)


def _check_arg_types(ctx: Context, kind: str, name: str, params: tuple[ir.Param, ...], args: tuple[str, ...],
                     spans: list, env: Env) -> None:
    sym = ctx.sym
    for i, (param, arg, span) in enumerate(zip(params, args, spans), start=1):
        have = env.get(arg)
        if have is None or sym.type_kind(param.type) != "class":
            continue  # unknown argument or parameter type: reported elsewhere
        if not sym.conforms(have, param.type):
            ctx.error(
                "KD105",
                f"'{arg}' is a {have}, but argument {i} of '{name}' must be a {param.type}",
                span,
                hint=f"{kind} {name}({signature_text(params)})",
            )
