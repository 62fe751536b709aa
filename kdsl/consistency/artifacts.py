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

import importlib
import time
from pathlib import Path
from typing import Callable

from kdsl import ir
from kdsl.build import BuildResult
from kdsl.consistency.compare import compare
from kdsl.consistency.expect import Expectations
from kdsl.consistency.inventory import Inventory
from kdsl.consistency.jobs import Job, run_jobs
from kdsl.diagnostics import Diagnostics
from kdsl.frontend.files import display_path

Reader = Callable[[dict[str, str]], Inventory]
Expecter = Callable[[ir.Model], Expectations]
OWL_PDDL, UP = "owl-pddl", "pddl-unified-planning"
# The order the pool takes the jobs in (a free worker takes the next). CPU seconds of each on the
# kitting model, cold, two side by side: unified-planning 0.76, OWL 0.50, OWL → PDDL 0.39 (0.49
# in a process that has not yet imported owlready2's SPARQL engine), xsd 0.44, pddl 0.08, sql 0.09.
# The longest starts first; the OWL pair follow each other into one worker, which then takes
# the short ones, while the other takes xsd after unified-planning: 1.20 s and 1.06 s, where
# longest-first gave 0.86 s and 1.33 s.
ORDER = (UP, "owl", OWL_PDDL, "xsd", "pddl", "sql", "crcl")


# Each checked target: its reader and its expectations (module:function), imported only for
# the targets a build produced, so a checkout without a target needs none of its modules.
TARGETS = {
    "pddl": ("kdsl.consistency.read_pddl:read_pddl", "kdsl.consistency.expect_pddl:expect_pddl"),
    "owl": ("kdsl.consistency.read_owl:read_owl", "kdsl.consistency.expect_owl:expect_owl"),
    "xsd": ("kdsl.consistency.read_xsd:read_xsd", "kdsl.consistency.expect_xsd:expect_xsd"),
    "sql": ("kdsl.consistency.read_sql:read_sql", "kdsl.consistency.expect_sql:expect_sql"),
    "crcl": ("kdsl.consistency.read_crcl:read_crcl", "kdsl.consistency.expect_crcl:expect_crcl"),
}


def _load(spec: str) -> Callable:
    module, _, name = spec.partition(":")
    return getattr(importlib.import_module(module), name)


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
    # a target not built owes nothing (PDDL's reader runs as two parts side by side: _parts)
    checked = {t: (_load(read), _load(expect)) for t, (read, expect) in TARGETS.items() if t in by_target}
    jobs: dict[str, Job] = {}
    for t, (read, _) in checked.items():
        for name, part in _parts(t, read, reason).items():
            jobs[name] = (part, by_target[t])
    if "owl" in checked:  # the OWL target's own OWL → PDDL comparison, side by side with the readers
        from kdsl.consistency import cross

        jobs[OWL_PDDL] = (cross.owl_pddl, (model, files, result.model_files))
    expected: dict[str, Expectations] = {}

    def expect_all() -> None:  # the model's side, made while the workers read
        for target, (_, expect) in checked.items():
            t0 = time.perf_counter()
            expected[target] = expect(model)
            result.timings[f"check {target}"] = time.perf_counter() - t0

    t0 = time.perf_counter()
    ordered = dict(sorted(jobs.items(), key=lambda job: ORDER.index(job[0]) if job[0] in ORDER else len(ORDER)))
    done = run_jobs(ordered, meanwhile=expect_all)
    result.timings["check read"] = time.perf_counter() - t0
    owl_pddl = done.pop(OWL_PDDL, [])
    inventories = {t: _joined(t, done) for t in checked}
    for target in checked:
        t0 = time.perf_counter()
        compare(expected[target], inventories[target], files, shown, diags)
        result.timings[f"check {target}"] += time.perf_counter() - t0
    _cross(result, model, inventories, owl_pddl, diags)
    return inventories


def _parts(target: str, read: Reader, reason: bool) -> dict[str, Reader]:
    """The jobs that read one target: most are one; PDDL's two readers are two."""
    if target == "pddl":
        from kdsl.consistency.read_pddl import read_with_pddl
        from kdsl.consistency.read_up import read_with_unified_planning

        return {"pddl": read_with_pddl, UP: read_with_unified_planning}
    if target == "owl" and reason:
        return {"owl": _read_owl_reasoning}
    return {target: read}


def _joined(target: str, done: dict[str, Inventory]) -> Inventory:
    if target == "pddl":
        from kdsl.consistency.read_pddl import combine

        return combine(done["pddl"], done[UP])
    return done[target]


def _read_owl_reasoning(files: dict[str, str]) -> Inventory:
    from kdsl.consistency.read_owl import read_owl

    return read_owl(files, reason=True)


def _cross(result: BuildResult, model: ir.Model, inventories: dict[str, Inventory], owl_pddl: list, diags: Diagnostics) -> None:
    from kdsl.consistency import cross

    t0 = time.perf_counter()
    if "crcl" in inventories and "sql" in inventories:
        cross.commands_agree(model, inventories["crcl"], inventories["sql"], diags)
    owl = inventories.get("owl")
    if owl is not None and not any(f.severity == "error" for f in owl.failures):  # else its KD303 says it
        diags.extend(owl_pddl)
    result.timings["check cross"] = time.perf_counter() - t0
