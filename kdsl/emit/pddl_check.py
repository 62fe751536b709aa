"""Emitter stage, PDDL target: what the model says that PDDL cannot, reported at its source span.

Errors stop the build before any output; warnings say what the PDDL files do differently
from the model (a name written otherwise, a fact left out).
"""

from __future__ import annotations

from kdsl import ir
from kdsl.diagnostics import Diagnostics
from kdsl.emit.base import format_number
from kdsl.lower import features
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


def check_pddl(model: ir.Model, lowered, diags: Diagnostics) -> None:
    """Report value-typed parameters and objects, init facts PDDL cannot state, renamed names."""
    _value_types(model, diags)
    for s in model.scenarios:
        _initial_state(s, diags)
    for r in lowered.renamings:
        _renaming(r, diags)


def _value_types(model: ir.Model, diags: Diagnostics) -> None:
    values = features.value_types(model)
    hint = "PDDL parameters and objects range over objects: give it a class; numbers belong in functions"
    for group, what in ((model.predicates, "predicate"), (model.functions, "function"), (model.actions, "action")):
        for owner in group:
            for p in owner.params:
                if p.type in values:
                    diags.error(
                        "KD201",
                        f"parameter '{p.name}' of {what} '{owner.name}' has the value type '{p.type}', "
                        "which PDDL cannot express",
                        p.span,
                        hint,
                    )
    for s in model.scenarios:
        for o in s.objects:
            if o.type in values:
                diags.error(
                    "KD201",
                    f"object '{o.name}' of scenario '{s.name}' has the value type '{o.type}', which PDDL cannot express",
                    o.span,
                    hint,
                )


def _initial_state(s: ir.Scenario, diags: Diagnostics) -> None:
    from kdsl.emit.pddl import init_value

    for c in s.init:
        if isinstance(c, ir.Literal) and c.negated:
            diags.warning(
                "KD201",
                f"'not {c.predicate}(...)' in the init of scenario '{s.name}' is left out of the PDDL problem",
                c.span,
                "PDDL's initial state is closed-world: every fact it does not list is false",
            )
        elif isinstance(c, ir.Comparison) and (value := init_value(c)) is not None and value[1].value < 0:
            diags.warning(
                "KD201",
                f"a negative initial value in scenario '{s.name}' is written '{format_number(value[1].value)}', which "
                "planners read but strict PDDL readers do not",
                c.span,
                "PDDL 3.1's grammar has unsigned numbers only; shift the function's range if the "
                "problem must be read by strict tools (such as the pddl package)",
            )
        elif isinstance(c, ir.Comparison) and init_value(c) is None:
            diags.error(
                "KD201",
                f"the init of scenario '{s.name}' compares with '{c.op}'; a PDDL initial state can only give "
                "a function a number",
                c.span,
                "write it as 'function(objects) = number'; conditions on numbers belong in the goal",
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
