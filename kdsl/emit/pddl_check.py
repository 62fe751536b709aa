"""Emitter stage, PDDL target: what the model says that PDDL cannot, reported at its source span.

Runs on a model the semantic rules accept (value-typed parameters, init facts that are not
``f(objects) = number`` and the like are theirs: KD121, KD122). What is left is PDDL's own:
errors stop the build before any output; warnings say where the PDDL files differ from the
model (a name written otherwise, a number some readers cannot read).
"""

from __future__ import annotations

from kdsl import ir
from kdsl.diagnostics import Diagnostics
from kdsl.emit.base import format_number
from kdsl.lower.pddl_names import Renaming

_WHAT = {
    "type": "class",
    "symbol": "predicate or function",
    "action": "action",
    "variable": "parameter",
    "object": "object",
    "domain": "domain",
    "problem": "scenario",
}


def check_pddl(model: ir.Model, renamings: list[Renaming], diags: Diagnostics) -> None:
    for a in model.actions:
        _numeric_effects(a, diags)
    for s in model.scenarios:
        _initial_values(s, diags)
    for r in renamings:
        _renaming(r, diags)


def _numeric_effects(a: ir.Action, diags: Diagnostics) -> None:
    """An ``assign`` and another change of the same value in one action: PDDL 2.1 (Fox & Long
    2003, §5.3) admits several effects on one fluent only when they commute, and
    unified-planning's reader rejects the action."""
    seen: dict[tuple[str, tuple[str, ...]], ir.NumericEffect] = {}
    for e in a.effects:
        if not isinstance(e, ir.NumericEffect):
            continue
        key = (e.target.function, e.target.args)
        first = seen.setdefault(key, e)
        if first is not e and "assign" in (first.op, e.op):
            diags.error(
                "KD201",
                f"action '{a.name}' changes {e.target.function}({', '.join(e.target.args)}) twice, once by "
                "'assign'; PDDL leaves the result undefined",
                e.span,
                "keep one effect on the value: an 'assign' of the final expression",
            )


def _initial_values(s: ir.Scenario, diags: Diagnostics) -> None:
    for c in s.init:
        if isinstance(c, ir.Comparison) and isinstance(c.right, ir.Number) and c.right.value < 0:
            diags.warning(
                "KD201",
                f"the negative initial value in scenario '{s.name}' is written '{format_number(c.right.value)}', "
                "which planners read but strict PDDL readers do not",
                c.span,
                "PDDL 3.1's grammar has unsigned numbers only; shift the function's range if the "
                "problem must be read by strict tools (such as the pddl package)",
            )


def _renaming(r: Renaming, diags: Diagnostics) -> None:
    what = _WHAT.get(r.namespace, r.namespace)
    if r.reason == "collision":
        diags.warning(
            "KD304",
            f"{what} '{r.name}' is written '{r.pddl}' in PDDL, which ignores case: the name is taken",
            r.span,
            "rename one of the two so that they differ in more than case",
        )
    elif r.reason == "reserved":
        diags.warning("KD304", f"{what} '{r.name}' is a PDDL keyword; it is written '{r.pddl}'", r.span)
    else:
        diags.warning(
            "KD201",
            f"{what} '{r.name}' is not a legal PDDL name; it is written '{r.pddl}'",
            r.span,
            "PDDL names start with a letter and hold letters, digits, '-' and '_'",
        )
