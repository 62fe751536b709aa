"""Check stage: the semantic rules over the Model IR, all collected into one Diagnostics.

``check_model`` builds the symbol tables (reporting duplicate and reserved names), then runs
every rule of kdsl/check/rules.py. Rules never raise for a bad model; docs/diagnostics.md
lists what each code means.
"""

from __future__ import annotations

from kdsl import ir
from kdsl.diagnostics import Diagnostics, SourceCache


def check_model(model: ir.Model, diags: Diagnostics, sources: SourceCache | None = None) -> None:
    """Run every semantic rule; problems are added to ``diags``, nothing is raised.

    ``sources`` (the loader's source cache) lets findings point at the exact name inside a
    definition; without it the files are read again from disk.
    """
    from kdsl.check.context import Context
    from kdsl.check.names import build_symbols
    from kdsl.check.rules import RULES
    from kdsl.check.spans import Locator

    ctx = Context(model, diags, Locator(sources))
    ctx.sym = build_symbols(ctx)
    for rule in RULES:
        try:
            rule(ctx)
        except RecursionError:  # only a model built in code (or deep YAML) gets here
            diags.error("KD009", f"the model is nested too deeply for the rule {rule.__name__}")
