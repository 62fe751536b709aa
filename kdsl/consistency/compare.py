"""Consistency stage: an inventory against the model's expectations, as diagnostics.

* KD301 — a model element the target lacks, or holds with another detail (at the element's
  span); a name the target holds that no model element gives it (at the generated file).
* KD303 — a generated file its reader refused, with the reader's message, at the model
  element the failing text came from (the failure's anchor, else the file's element).
* KD304 — two model elements that the target's namer maps to one name, or a model element
  mapped to a name the target reserves (a keyword, a vocabulary term).

Expectations for a file that did not reload are skipped: its KD303 says it all.
"""

from __future__ import annotations

import re
from typing import Any, Callable

from kdsl.consistency.expect import Element, Expect, Expectations
from kdsl.consistency.inventory import Failure, Inventory
from kdsl.diagnostics import Diagnostic, Diagnostics, Severity
from kdsl.ir import Span

Shown = Callable[[str], str]  # relative path under generated/ → the path to show

# kdsl check reads a fresh build, so each of these is a fault of kdsl's, not of the model.
HINT_MISSING = "the {target} target left it out of a fresh build: this is a kdsl bug; please report it with the model"
HINT_EXTRA = "the {target} target wrote it from nothing in the model: this is a kdsl bug; please report it with the model"
HINT_RELOAD = "kdsl wrote a file that {tool} refuses: this is a kdsl bug (or a construct the target should have refused); please report it with the model"


def compare(ex: Expectations, inv: Inventory, files: dict[str, str], shown: Shown, diags: Diagnostics) -> None:
    failed = {f.file for f in inv.failures if f.severity == "error"}
    _failures(ex, inv, files, shown, diags)
    _expectations(ex, inv, failed, diags)
    _claims(ex, inv, failed, files, shown, diags)
    _collisions(ex, diags)


# ------------------------------------------------------------------ what the model says must be there


def _lookup(inv: Inventory, e: Expect) -> tuple[bool, Any]:
    names = inv.of(e.kind)
    if e.name in names:
        return True, names[e.name]
    if e.fold:
        wanted = e.name.lower()
        for name, detail in names.items():
            if name.lower() == wanted:
                return True, detail
    return False, None


def _show(value: Any) -> str:
    if isinstance(value, dict):
        return ", ".join(f"{k} {_show(v)}" for k, v in value.items())
    if isinstance(value, list):
        return "[" + ", ".join(_show(v) for v in value) + "]"
    if value is None:
        return "none"
    return str(value)


def _expectations(ex: Expectations, inv: Inventory, failed: set[str], diags: Diagnostics) -> None:
    for e in ex.expects:
        if e.file in failed:
            continue
        found, detail = _lookup(inv, e)
        if not found:
            diags.error("KD301", f"{e.element.what} is not {e.where}", e.element.span, hint=HINT_MISSING.format(target=e.target))
            continue
        if e.detail is None:
            continue
        actual = e.project(detail) if e.project is not None and detail is not None else detail
        if e.contains:
            ok = isinstance(actual, list) and e.detail in actual
        elif e.fold and isinstance(actual, str) and isinstance(e.detail, str):
            ok = actual.lower() == e.detail.lower()
        else:
            ok = actual == e.detail
        if not ok:
            wanted = f"includes {_show(e.detail)}" if e.contains else f"is {_show(e.detail)}"
            diags.error(
                "KD301",
                f"the {e.detail_what} of {e.element.what} {wanted} in the model but {_show(actual)} in {e.file or e.target}",
                e.element.span,
                hint=HINT_MISSING.format(target=e.target),
            )


# ------------------------------------------------------------------ what the target holds beyond the model


def _claims(ex: Expectations, inv: Inventory, failed: set[str], files: dict[str, str], shown: Shown, diags: Diagnostics) -> None:
    for claim in ex.claims:
        expected = {e.name.lower() if claim.fold else e.name for e in ex.expects if e.kind == claim.kind}
        for name in inv.of(claim.kind):
            key = name.lower() if claim.fold else name
            file = inv.file_of(claim.kind, name)
            if key in expected or not claim.accepts(name) or (file is not None and file in failed):
                continue
            where = file or ex.target
            diags.error(
                "KD301",
                f"{where} has the {claim.what} {claim.show(name)}, which comes from nothing in the model",
                _locate(file, name, files, shown),
                hint=HINT_EXTRA.format(target=ex.target),
            )


def _locate(file: str | None, name: str, files: dict[str, str], shown: Shown) -> Span | None:
    """The first line of the generated file that mentions the name (its last segment)."""
    if file is None:
        return None
    text = files.get(file, "")
    needle = re.split(r"[#/.]", name)[-1] or name
    at = text.find(needle)
    if at < 0:
        return Span(file=shown(file), line=1, column=1)
    line = text.count("\n", 0, at) + 1
    column = at - (text.rfind("\n", 0, at) + 1) + 1
    return Span(file=shown(file), line=line, column=column, end_line=line, end_column=column + len(needle))


# ------------------------------------------------------------------ one to one


def _collisions(ex: Expectations, diags: Diagnostics) -> None:
    taken: dict[tuple[str, str], tuple[Element, str]] = {}
    reserved = {(r.namespace, r.name.lower() if r.fold else r.name): r for r in ex.reserved}
    reserved_folded = {(r.namespace, r.name.lower()): r for r in ex.reserved if r.fold}
    for e in ex.expects:
        space, name = e.key_space, e.folded(e.name)
        r = reserved.get((space, name)) or reserved_folded.get((space, e.name.lower()))
        if r is not None:
            diags.error(
                "KD304",
                f"{e.element.what} would be '{_last(e.name)}' in the {ex.target} output, which is {r.what}",
                e.element.span,
                hint="rename it",
            )
            continue
        first = taken.setdefault((space, name), (e.element, e.name))
        if first[0] != e.element:
            other = first[0]
            diags.error(
                "KD304",
                f"{e.element.what} and {other.what} are both '{_last(e.name)}' in the {ex.target} output"
                + (" (which ignores case)" if e.fold and first[1] != e.name else ""),
                e.element.span,
                hint=f"rename one of them{f'; the other is at {other.span}' if other.span else ''}",
            )


def _last(name: str) -> str:
    return name.rsplit("#", 1)[-1]


# ------------------------------------------------------------------ files that do not reload


def _anchored(ex: Expectations, index: dict[tuple[str, str], Element], f: Failure) -> Element | None:
    """The model element a failure's anchor names: the anchor is an inventory key (kind, name)."""
    if f.anchor is None:
        return None
    kind, name = f.anchor
    found = ex.anchors.get((kind, name)) or index.get((kind, name)) or index.get((kind, name.lower()))
    if found is None and kind == "slot":  # an attribute the model has not: its instance
        return _anchored(ex, index, Failure(f.file, f.message, f.tool, anchor=("world-name", name.rsplit("/", 1)[0])))
    return found


def _failures(ex: Expectations, inv: Inventory, files: dict[str, str], shown: Shown, diags: Diagnostics) -> None:
    index: dict[tuple[str, str], Element] = {}
    for e in ex.expects:
        index.setdefault((e.kind, e.name.lower() if e.fold else e.name), e.element)
    for f in inv.failures:
        element = _anchored(ex, index, f) or ex.file_elements.get(f.file) or ex.default_element
        f = ex.adjust(f) if ex.adjust is not None else f
        position = f"{f.file}:{f.line}" + (f":{f.column}" if f.column else "") if f.line else f.file
        span = element.span if element is not None and element.span is not None else _file_span(f, shown)
        what = f" (from {element.what})" if element is not None and element.kind != "model" else ""
        diags.add(
            Diagnostic(
                "KD303",
                f"{position}{what} does not reload in {f.tool}: {f.message}",
                span,
                Severity.ERROR if f.severity == "error" else Severity.WARNING,
                HINT_RELOAD.format(tool=f.tool) if f.severity == "error" else None,
            )
        )


def _file_span(f: Failure, shown: Shown) -> Span:
    return Span(file=shown(f.file), line=f.line or 1, column=f.column or 1)
