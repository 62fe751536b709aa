"""Consistency stage: cross-artifact checks — every model element in every target, read back independently.

For each target the build produced, its files are read back by a tool that is not kdsl
(kdsl/consistency/read_*.py: the ``pddl`` package and unified-planning, owlready2, xmlschema,
SQLite, the csv module) into an inventory of what they hold; the model, through each target's
namer (kdsl/consistency/expect_*.py), says what they must hold; compare.py reports the
differences (KD301), the files that do not reload (KD303) and the names that are not one to
one (KD304). Then the targets are compared with each other where they share content
(cross.py): the CRCL command table with SQL's ``CommandTemplate``, the OWL files with PDDL.

What is read is the fresh build (``result.files``): the in-sync check then shows that the
committed files are the same bytes. A target that was not built is skipped. Readings are
cached by the content of the files (cache.py), so an unchanged file is not read again.
"""

from __future__ import annotations

import time
from pathlib import Path
from typing import Callable

from kdsl import ir
from kdsl.build import BuildResult
from kdsl.consistency.compare import compare
from kdsl.consistency.expect import Expectations
from kdsl.consistency.inventory import Inventory
from kdsl.diagnostics import Diagnostics
from kdsl.frontend.files import display_path

Reader = Callable[[dict[str, str]], Inventory]
Expecter = Callable[[ir.Model], Expectations]


def _targets() -> dict[str, tuple[Reader, Expecter]]:
    """Each checked target's reader and expectations, imported only when used."""
    from kdsl.consistency.expect_crcl import expect_crcl
    from kdsl.consistency.expect_owl import expect_owl
    from kdsl.consistency.expect_pddl import expect_pddl
    from kdsl.consistency.expect_sql import expect_sql
    from kdsl.consistency.expect_xsd import expect_xsd
    from kdsl.consistency.read_crcl import read_crcl
    from kdsl.consistency.read_owl import read_owl
    from kdsl.consistency.read_pddl import read_pddl
    from kdsl.consistency.read_sql import read_sql
    from kdsl.consistency.read_xsd import read_xsd

    return {
        "pddl": (read_pddl, expect_pddl),
        "owl": (read_owl, expect_owl),
        "xsd": (read_xsd, expect_xsd),
        "sql": (read_sql, expect_sql),
        "crcl": (read_crcl, expect_crcl),
    }


def check_artifacts(
    result: BuildResult,
    diags: Diagnostics,
    reason: bool = False,
    out: Path | None = None,
    files: dict[str, str] | None = None,
) -> dict[str, Inventory]:
    """Read back every built target's files and report how they and the model disagree.

    ``files`` (default: the build's) lets a caller check other texts under the same owners;
    ``out`` is where the files are shown to live (default: ``generated/``). Returns the
    inventories by target.
    """
    model = result.model
    if model is None:
        return {}
    files = result.files if files is None else files
    out = out or Path("generated")

    def shown(rel: str) -> str:
        return display_path(out / rel)

    by_target: dict[str, dict[str, str]] = {}
    for rel, owner in result.owners.items():
        if rel in files:
            by_target.setdefault(owner, {})[rel] = files[rel]
    inventories: dict[str, Inventory] = {}
    for target, (read, expect) in _targets().items():
        if target not in by_target:
            continue  # not built: nothing to read, nothing to owe
        t0 = time.perf_counter()
        own = by_target[target]
        if target == "owl":
            from kdsl.consistency.read_owl import read_owl

            inv = read_owl(own, reason=reason)
        else:
            inv = read(own)
        compare(expect(model), inv, files, shown, diags)
        inventories[target] = inv
        result.timings[f"check {target}"] = time.perf_counter() - t0
    _cross(result, model, files, inventories, diags)
    return inventories


def _cross(result: BuildResult, model: ir.Model, files: dict[str, str], inventories: dict[str, Inventory], diags: Diagnostics) -> None:
    from kdsl.consistency import cross

    t0 = time.perf_counter()
    if "crcl" in inventories and "sql" in inventories:
        cross.commands_agree(model, inventories["crcl"], inventories["sql"], diags)
    owl = inventories.get("owl")
    if owl is not None and not any(f.severity == "error" for f in owl.failures):
        cross.owl_pddl(model, files, result.model_files, diags)
    result.timings["check cross"] = time.perf_counter() - t0
