"""Check stage: the semantic rules over the Model IR, all collected into one Diagnostics."""

from __future__ import annotations

from kdsl import ir
from kdsl.diagnostics import Diagnostics


def check_model(model: ir.Model, diags: Diagnostics) -> None:
    """Run every semantic rule; problems are added to ``diags``, nothing is raised."""
    from kdsl.check.rules import RULES

    for rule in RULES:
        rule(model, diags)
