"""CRCL stage, SQL part: the command tables as one extra table of the relational lowering.

The SQL emitter lays out every table a provider registers with
``kdsl.lower.relational.table_provider``, in each dialect, beside the class tables; this
module contributes ``CommandTemplate``, holding the same rows as ``crcl/commands.csv``.
Nothing here knows a dialect.
"""

from __future__ import annotations

from decimal import Decimal

from kdsl import ir
from kdsl.crcl.vocabulary import signatures
from kdsl.lower.relational import Check, Column, Table, table_provider

TABLE = "CommandTemplate"
COLUMNS = (
    Column("action", "name", nullable=False, doc="The action (PDDL action name)."),
    Column("step", "integer", nullable=False, doc="The step of the action's command sequence, from 1."),
    Column("command", "token", nullable=False, doc="The CRCL command (a MiddleCommand type of CRCLCommands.xsd, without 'Type')."),
    Column("arguments", "text", nullable=False, doc="The command's CRCL elements: 'Element=value; ...', poses symbolic."),
)


@table_provider
def command_table(model: ir.Model) -> list[Table]:
    """The ``CommandTemplate`` table with one row per robot command, or none if there are none."""
    from kdsl.emit.crcl import command_templates

    templates = command_templates(model)
    if not templates:
        return []
    return [
        Table(
            name=TABLE,
            kind="extra",
            columns=COLUMNS,
            primary_key=("action", "step"),
            checks=(
                Check("step", bounds=((">=", Decimal(1)),)),
                Check("command", values=tuple(sorted(signatures()))),
            ),
            doc="CRCL command templates: each action's robot commands (kdsl crcl target, docs/crcl.md).",
            rows=tuple((t.action, t.step, t.command, t.arguments) for t in templates),
        )
    ]
