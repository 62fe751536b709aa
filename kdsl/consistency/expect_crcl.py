"""Consistency stage, CRCL expectations: each action with robot commands has its rows in ``crcl/commands.csv``.

One row per robot command, steps numbered from 1 in the model's order (kdsl.emit.crcl); an
action without commands has no rows, and every action in the table is a model action.
"""

from __future__ import annotations

from kdsl import ir
from kdsl.consistency.expect import Element, Expectations
from kdsl.consistency.inventory import COMMANDS
from kdsl.consistency.read_crcl import COMMANDS_FILE


def expect_crcl(model: ir.Model) -> Expectations:
    ex = Expectations("crcl")
    top = Element("model", model.ontology.name if model.ontology else "model", model.ontology.span if model.ontology else None)
    ex.default_element = ex.file_elements[COMMANDS_FILE] = top
    for a in model.actions:
        if a.commands:
            ex.expect(
                Element("action", a.name, a.span), COMMANDS, a.name, f"an action of the command table {COMMANDS_FILE}",
                file=COMMANDS_FILE, detail=list(range(1, len(a.commands) + 1)), detail_what="steps",
                project=lambda rows: [row[0] for row in rows],
            )  # fmt: skip
    ex.claim(COMMANDS, "action")
    return ex
