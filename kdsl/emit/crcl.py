"""Emitter stage, CRCL target: the command tables of the actions (paper §3.4).

Mapping (docs/crcl.md gives the rules in full):

- each robot command of an action → one row: the action, the step (from 1), the CRCL command
  (a MiddleCommand type of NIST's CRCLCommands.xsd, without ``Type``) and its arguments, written
  ``Element=value; ...`` with CRCL element names in the schema's order; defaults
  (``MoveStraight=false``) and derived elements (``NumPositions``) are filled in, poses stay
  symbolic (``above(pose(part), 0.25)``) until the interpreter binds them
- ``crcl/commands.csv``: every row, actions in declaration order, steps in order
- the same rows as the table ``CommandTemplate`` of every SQL dialect: kdsl/crcl/sql.py hands
  it to the relational lowering, and the SQL target lays it out beside the world tables
- ``docs/commands.md``: a table per action with the kdsl command, the CRCL row and a
  plain-English description of each step

Validity (command names, argument kinds and ranges, poses) is the semantic rule's job
(kdsl/check/crcl.py); both use kdsl/crcl/translate.py.
"""

from __future__ import annotations

import csv
import io
from dataclasses import dataclass

from kdsl import ir
from kdsl.crcl.describe import describe
from kdsl.crcl.schema import vocabulary
from kdsl.crcl.template import CommandTemplate
from kdsl.crcl.translate import translate_model
from kdsl.diagnostics import Diagnostics
from kdsl.emit.base import Emitter, finish, register

try:  # registers the CommandTemplate table with the SQL lowering
    import kdsl.crcl.sql  # noqa: F401
except ModuleNotFoundError as e:  # a checkout without the SQL target
    if e.name != "kdsl.lower.relational":
        raise

CSV_COLUMNS = ("action", "step", "command", "arguments")
UNIT_SYMBOLS = {"meter": "m", "millimeter": "mm", "inch": "in"}


@dataclass(frozen=True)
class RowView:
    step: int
    source: str  # kdsl text
    command: str
    arguments: str
    meaning: str


@dataclass(frozen=True)
class ActionView:
    name: str
    signature: str  # put-part(robot: Robot, part: Part, ...)
    doc: str
    rows: tuple[RowView, ...]


def command_templates(model: ir.Model) -> list[CommandTemplate]:
    """Every action's command templates (the rows of the command tables)."""
    diags = Diagnostics()  # already reported by the target's check; invalid commands are left out
    return translate_model(model, diags) if any(a.commands for a in model.actions) else []


def length_unit(model: ir.Model) -> str:
    units = model.ontology.units if model.ontology else ()
    unit = next((u.unit for u in units if u.quantity == "length"), "meter")
    return UNIT_SYMBOLS.get(unit, unit)


def csv_text(templates: list[CommandTemplate]) -> str:
    out = io.StringIO()
    w = csv.writer(out, lineterminator="\n")
    w.writerow(CSV_COLUMNS)
    for t in templates:
        w.writerow((t.action, t.step, t.command, t.arguments))
    return out.getvalue()


def md_cell(text: str) -> str:
    return text.replace("|", "\\|").replace("\n", " ")


def action_views(model: ir.Model, templates: list[CommandTemplate]) -> list[ActionView]:
    unit = length_unit(model)
    by_action: dict[str, list[CommandTemplate]] = {}
    for t in templates:
        by_action.setdefault(t.action, []).append(t)
    views = []
    for a in model.actions:
        params = ", ".join(f"{p.name}: {p.type}" for p in a.params)
        rows = tuple(
            RowView(t.step, md_cell(t.source), t.command, md_cell(t.arguments), md_cell(describe(t, unit)))
            for t in by_action.get(a.name, [])
        )
        views.append(ActionView(a.name, f"{a.name}({params})", " ".join((a.doc or "").split()), rows))
    return views


@register
class CrclEmitter(Emitter):
    name = "crcl"
    description = "CRCL command tables: each action's robot commands as rows of CRCL command templates"
    checks_refused_models = True  # robot commands are checked with the rules' errors, in the same run

    def check(self, model: ir.Model, diags: Diagnostics) -> None:
        # A robot command that is no valid CRCL cannot be a row. The only run of this check in
        # a build: a parameter of an unknown class gives no finding here (the rules report the
        # class), a name that is no parameter is KD403 whatever the rules found.
        from kdsl.check.crcl import check_robot_commands

        check_robot_commands(model, diags)

    def emit(self, model: ir.Model) -> dict[str, str]:
        templates = command_templates(model)
        files = {
            "crcl/commands.csv": finish(csv_text(templates)),
            "docs/commands.md": self.render(
                "commands.md.j2",
                model_name=model.ontology.name if model.ontology else "model",
                crcl_version=vocabulary().version if templates else "",
                actions=action_views(model, templates),
            ),
        }
        return files
