"""Check stage: actions — parameters, preconditions, effects and failure modes.

Preconditions and effects use the action's parameters only (KD108); a numeric effect changes
a function (KD107 for a predicate). Failure modes (paper §4.2, Table 2) give severities from
1 to 10 and an occurrence from 0 to 100 percent (KD119), and are detected by predicates
(KD101, KD106, KD121) the system monitor can evaluate with the action's own arguments
(KD119). Robot commands are checked by kdsl/check/crcl.py.
"""

from __future__ import annotations

from decimal import Decimal

from kdsl import ir
from kdsl.check.conditions import check_condition, check_expr, check_fterm, check_literal, resolve_predicate
from kdsl.check.context import Context, where
from kdsl.check.signatures import Env, check_params
from kdsl.diagnostics import did_you_mean

SEVERITY = (1, 10)
OCCURRENCE = (Decimal(0), Decimal(100))


def check_actions(ctx: Context) -> None:
    for action in ctx.model.actions:
        if ctx.sym.actions.get(action.name) is not action:
            continue
        env = check_params(ctx, f"action '{action.name}'", action.params)
        unknown = _unknown_param(ctx, action, env)
        for cond in action.preconditions:
            check_condition(ctx, cond, env, unknown)
        for eff in action.effects:
            if isinstance(eff, ir.Literal):
                check_literal(ctx, eff, env, unknown)
            else:
                check_fterm(ctx, eff.target, env, unknown)
                check_expr(ctx, eff.value, env, unknown)
        _check_failures(ctx, action, env)


def _unknown_param(ctx: Context, action: ir.Action, env: Env):
    def report(name: str, span: ir.Span | None) -> None:
        ctx.error(
            "KD108",
            f"'{name}' is not a parameter of action '{action.name}'",
            span,
            hint=did_you_mean(name, env)
            or f"conditions and effects use the action's parameters: {', '.join(env) or 'it has none'}",
        )

    return report


def _check_failures(ctx: Context, action: ir.Action, env: Env) -> None:
    seen: dict[str, ir.FailureMode] = {}
    for fm in action.failures:
        if fm.description in seen:
            ctx.error(
                "KD102",
                f"action '{action.name}' has two failure modes \"{fm.description}\"",
                fm.span,
                hint=f"the first is{where(seen[fm.description].span)}",
            )
        seen.setdefault(fm.description, fm)
        if fm.occurrence is not None and not OCCURRENCE[0] <= fm.occurrence <= OCCURRENCE[1]:
            ctx.error(
                "KD119",
                f"occurrence {fm.occurrence}% is not a percentage between 0 and 100",
                ctx.loc.after_keyword(fm.span, "occurrence"),
                hint="the occurrence is how often the failure happens, in percent of executions",
            )
        for eff in fm.effects:
            if not SEVERITY[0] <= eff.severity <= SEVERITY[1]:
                ctx.error(
                    "KD119",
                    f"severity {eff.severity} is outside the FMEA scale 1 to 10",
                    ctx.loc.after_keyword(eff.span, "severity"),
                    hint="FMEA severities run from 1 (no effect) to 10 (hazardous)",
                )
        for det in fm.detected_by:
            _check_detector(ctx, action, env, det)


def _check_detector(ctx: Context, action: ir.Action, env: Env, det: ir.Detector) -> None:
    span = ctx.loc.name(det.span, det.predicate)
    pred = resolve_predicate(ctx, det.predicate, span)
    if pred is None:
        return
    for p in pred.params:
        if ctx.sym.type_kind(p.type) != "class":
            continue
        if not any(t is not None and ctx.sym.conforms(t, p.type) for t in env.values()):
            ctx.error(
                "KD119",
                f"detector '{pred.name}' needs a {p.type}, and action '{action.name}' has no {p.type} parameter",
                span,
                hint="the system monitor evaluates a detecting predicate with the action's own arguments",
            )
            return
