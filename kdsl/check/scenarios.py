"""Check stage: scenarios (objects, init, goal), use cases and settings.

A scenario's objects are declared once (KD102) with a class (KD101, KD121); its facts are
about declared objects only (KD109) of fitting classes (KD105). The initial state is facts
and function values ``f(objects) = number``, nothing else (KD122), each value given once
(KD102). Use cases name existing scenarios (KD101); settings are known ones (KD120) with a
value of the right kind, given once (KD102). World instances are kdsl/check/worlds.py.
"""

from __future__ import annotations

from decimal import Decimal

from kdsl import ir
from kdsl.check.conditions import check_condition, check_fterm, check_literal
from kdsl.check.context import Context, where
from kdsl.check.signatures import Env, check_object_type
from kdsl.diagnostics import did_you_mean
from kdsl.prelude import SETTINGS


def check_scenarios(ctx: Context) -> None:
    for sc in ctx.model.scenarios:
        if ctx.sym.scenarios.get(sc.name) is not sc:
            continue
        env = scenario_objects(ctx, sc)
        unknown = _unknown_object(ctx, sc, env)
        _check_init(ctx, sc, env, unknown)
        for cond in sc.goal:
            check_condition(ctx, cond, env, unknown)


def scenario_objects(ctx: Context, sc: ir.Scenario, report: bool = True) -> Env:
    env: Env = {}
    first: dict[str, ir.ObjectDecl] = {}
    for obj in sc.objects:
        if obj.name in first:
            if report:
                ctx.error(
                    "KD102",
                    f"object '{obj.name}' is declared twice in scenario '{sc.name}'",
                    obj.span,
                    hint=f"the first declaration is{where(first[obj.name].span)}",
                )
            continue
        first[obj.name] = obj
        if report:
            span = ctx.loc.name(obj.span, obj.type, after=obj.span, line=True)
            env[obj.name] = check_object_type(ctx, obj.type, span, "scenario object")
        else:
            env[obj.name] = obj.type if ctx.sym.type_kind(obj.type) == "class" else None
    return env


def _unknown_object(ctx: Context, sc: ir.Scenario, env: Env):
    def report(name: str, span: ir.Span | None) -> None:
        ctx.error(
            "KD109",
            f"'{name}' is not an object of scenario '{sc.name}'",
            span,
            hint=did_you_mean(name, env) or f"declare it under 'objects' as '{name}: Class'",
        )

    return report


def _check_init(ctx: Context, sc: ir.Scenario, env: Env, unknown) -> None:
    assigned: dict[tuple, ir.Comparison] = {}
    for fact in sc.init:
        if isinstance(fact, ir.Literal):
            if fact.negated:
                ctx.error(
                    "KD122",
                    f"an initial state lists what is true; 'not {fact.predicate}(...)' cannot be a fact",
                    fact.span,
                    hint="leave it out: whatever init does not list is false",
                )
                continue
            check_literal(ctx, fact, env, unknown)
            continue
        if not (fact.op == "=" and isinstance(fact.left, ir.FTerm) and isinstance(fact.right, ir.Number)):
            ctx.error(
                "KD122",
                "an initial state gives functions their values: write 'function(objects) = number'",
                fact.span,
                hint="comparisons and arithmetic belong in a goal or an action's 'requires'",
            )
            for side in (fact.left, fact.right):
                if isinstance(side, ir.FTerm):
                    check_fterm(ctx, side, env, unknown)
            continue
        check_fterm(ctx, fact.left, env, unknown)
        key = (fact.left.function, fact.left.args)
        if key in assigned:
            ctx.error(
                "KD102",
                f"{fact.left.function}({', '.join(fact.left.args)}) is given a value twice",
                fact.span,
                hint=f"the first value is{where(assigned[key].span)}",
            )
        assigned.setdefault(key, fact)


def check_usecases(ctx: Context) -> None:
    for uc in ctx.model.usecases:
        if ctx.sym.usecases.get(uc.name) is not uc:
            continue
        for name in uc.scenarios:
            if name not in ctx.sym.scenarios:
                ctx.unknown("scenario", name, ctx.loc.in_block(uc.span, "scenario", name), ctx.sym.scenarios,
                            hint="a use case names scenarios defined with 'scenario name'")


def check_settings(ctx: Context) -> None:
    first: dict[str, ir.Setting] = {}
    for s in ctx.model.settings:
        if s.name in first:
            ctx.error("KD102", f"setting '{s.name}' is given twice", s.span, hint=f"the first is{where(first[s.name].span)}")
            continue
        first[s.name] = s
        spec = SETTINGS.get(s.name)
        if spec is None:
            ctx.error(
                "KD120",
                f"unknown setting '{s.name}'",
                s.span,
                hint=did_you_mean(s.name, SETTINGS) or f"the settings are: {', '.join(sorted(SETTINGS))}",
            )
            continue
        problem = _setting_problem(ctx, spec.kind, s.value)
        if problem:
            ctx.error("KD120", f"setting '{s.name}' {problem}", s.value.span or s.span, hint=spec.doc)


def _setting_problem(ctx: Context, kind: str, value: ir.Value) -> str | None:
    if kind in ("positive number", "number"):
        if not isinstance(value, ir.Number):
            return f"takes a {kind}"
        if kind == "positive number" and value.value <= Decimal(0):
            return f"must be a positive number, not {value.value}"
    elif kind == "string" and not isinstance(value, ir.String):
        return "takes a string in double quotes"
    elif kind == "boolean" and not isinstance(value, ir.Bool):
        return "takes true or false"
    elif kind == "name" and not isinstance(value, ir.Ref):
        return "takes a name"
    elif kind == "class":
        if not isinstance(value, ir.Ref):
            return "takes the name of a class"
        if value.name not in ctx.sym.classes:
            hint = did_you_mean(value.name, ctx.sym.classes)
            return f"names '{value.name}', which is not a class" + (f" ({hint})" if hint else "")
    return None
