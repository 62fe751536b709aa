"""Values of the IR in words, for diagnostics that say what was given: "not the number 3"."""

from __future__ import annotations

from decimal import Decimal
from typing import Callable

from kdsl import ir


def describe(v: ir.Value, number: Callable[[Decimal], str] = str) -> str:
    """What kind of value ``v`` is, for a message that says what was expected instead.

    A number shows itself (spelt by ``number``: its own digits by default), a name shows
    itself, a string does not (it may be long or hold line breaks).
    """
    if isinstance(v, ir.Number):
        return f"the number {number(v.value)}"
    if isinstance(v, ir.String):
        return "a string"
    if isinstance(v, ir.Bool):
        return "true" if v.value else "false"
    if isinstance(v, ir.Ref):
        return f"the name '{v.name}'"
    if isinstance(v, ir.Instance):
        return f"a nested {v.cls}"
    if isinstance(v, ir.Call):
        return f"{v.name}(...)"
    if isinstance(v, ir.ListValue):
        return "a list"
    return "a value"
