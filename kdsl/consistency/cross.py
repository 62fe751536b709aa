"""Consistency stage: checks between two targets' inventories, beyond what each owes the model.

* the CRCL command table and the SQL table ``CommandTemplate`` hold the same rows;
* the PDDL rebuilt from the OWL files alone equals the PDDL target's (``check_owl_pddl``, by
  the OWL target, kdsl.lower.owl_compare), when that module is present.
"""

from __future__ import annotations

import importlib
import os
from pathlib import Path

from kdsl import ir
from kdsl.consistency.cache import cached_value
from kdsl.consistency.inventory import COMMANDS, Inventory
from kdsl.diagnostics import Diagnostic, Diagnostics, Severity
from kdsl.ir import Span

SQLITE_SCHEMA = "sql/sqlite/schema.sql"


def commands_agree(model: ir.Model, crcl: Inventory, sql: Inventory, diags: Diagnostics) -> None:
    from kdsl.consistency.read_crcl import COMMANDS_FILE

    if crcl.failed(COMMANDS_FILE) or sql.failed(SQLITE_SCHEMA):
        return
    spans = {a.name: a.span for a in model.actions}
    table, rows = crcl.of(COMMANDS), sql.of(COMMANDS)
    for action in sorted(set(table) | set(rows)):
        mine, theirs = table.get(action, []), rows.get(action, [])
        if mine == theirs:
            continue
        first = next((i for i, (a, b) in enumerate(zip(mine, theirs)) if a != b), min(len(mine), len(theirs)))
        diags.error(
            "KD301",
            f"the robot commands of action '{action}' differ between {COMMANDS_FILE} ({len(mine)} rows) and the "
            f"CommandTemplate table of {SQLITE_SCHEMA} ({len(theirs)} rows), from step {first + 1}",
            spans.get(action),
            hint="both come from the action's robot commands in one fresh build: this is a kdsl bug; please report it with the model",
        )


def owl_pddl(job: tuple[ir.Model, dict[str, str], list[Path]]) -> list[Diagnostic]:
    """The OWL target's own comparison of its ontologies with the PDDL output, cached."""
    model, files, model_files = job
    check = _owl_pddl_check()
    if check is None:
        return []
    relevant = {p: t for p, t in files.items() if p.startswith(("owl/", "pddl/"))}
    if not any(p.startswith("owl/") for p in relevant):
        return []
    # The diagnostics carry model spans, so the key holds the model's files (and the folder
    # their names are shown from) besides the generated texts.
    texts = [os.getcwd()]
    for p in sorted(set(model_files)):
        texts += [str(p), p.read_text(encoding="utf-8", errors="replace")]
    for p in sorted(relevant):
        texts += [p, relevant[p]]
    return cached_value("kdsl:owl-pddl", "1", texts, lambda: check(relevant, model), _encode, _decode)


def _owl_pddl_check():
    try:
        module = importlib.import_module("kdsl.lower.owl_compare")
    except ModuleNotFoundError as e:
        if e.name in ("kdsl.lower.owl_compare", "owlready2"):
            return None
        raise
    return getattr(module, "check_owl_pddl", None)


def _encode(ds: list[Diagnostic]) -> list[dict]:
    return [
        {
            "code": d.code,
            "message": d.message,
            "severity": d.severity.value,
            "hint": d.hint,
            "span": d.span.model_dump() if d.span is not None else None,
        }
        for d in ds
    ]


def _decode(data: list[dict]) -> list[Diagnostic]:
    return [
        Diagnostic(
            d["code"], d["message"], Span(**d["span"]) if d["span"] else None, Severity(d["severity"]), d["hint"]
        )
        for d in data
    ]
