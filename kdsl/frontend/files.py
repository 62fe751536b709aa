"""Front-end stage, shared part: read model files safely and assemble definitions into a Model.

Both front ends (DSL and YAML) produce a list of top-level items per file and a list of
imports; this module walks the imports (relative to the importing file, each file once,
cycles refused), and gathers the items in import order into one ``ir.Model``.
"""

from __future__ import annotations

import errno
import os
from dataclasses import dataclass, field
from pathlib import Path
from typing import Callable, Iterable

from kdsl import ir
from kdsl.diagnostics import Diagnostics, SourceCache


@dataclass
class FileItems:
    """What one file contributes: its definitions, in order, and its imports."""

    items: list = field(default_factory=list)
    imports: list[tuple[str, ir.Span]] = field(default_factory=list)


def display_path(path: Path) -> str:
    """Paths in diagnostics: relative to the working directory when inside it."""
    try:
        return str(path.resolve().relative_to(Path.cwd().resolve()))
    except (ValueError, OSError, RuntimeError):  # RuntimeError: a symbolic-link loop (Python < 3.13)
        return str(path)


LINK_LOOP = "a symbolic link in a loop (it leads back to itself)"


def link_loop(path: Path) -> bool:
    """Whether ``path`` is a symbolic link that never reaches a file (ELOOP)."""
    try:
        os.stat(path)
    except OSError as e:
        return e.errno == errno.ELOOP
    except ValueError:
        return False
    return False


def read_source(path: Path, diags: Diagnostics, span: ir.Span | None = None) -> str | None:
    """Read a model file as UTF-8 text; binary or unreadable files become diagnostics."""
    shown = display_path(path)
    try:
        data = path.read_bytes()
    except OSError as e:
        diags.error("KD005", f"cannot read {shown}: {e.strerror or e}", span)
        return None
    if b"\x00" in data:
        diags.error("KD006", f"{shown} is a binary file, not model text", ir.Span(file=shown, line=1, column=1))
        return None
    try:
        text = data.decode("utf-8")
    except UnicodeDecodeError as e:
        line = data[: e.start].count(b"\n") + 1
        col = e.start - (data.rfind(b"\n", 0, e.start) + 1) + 1
        diags.error(
            "KD006",
            f"{shown} is not UTF-8 text (byte 0x{data[e.start]:02x})",
            ir.Span(file=shown, line=line, column=col),
            hint="save the file as UTF-8",
        )
        return None
    if text.startswith("\ufeff"):
        text = text[1:]
    return text


Reader = Callable[[Path, str, Diagnostics], FileItems]


def load_tree(entry: Path, read_one: Reader, diags: Diagnostics, sources: SourceCache) -> list:
    """Load ``entry`` and everything it imports; return all items in import order."""
    done: set[Path] = set()
    stack: list[Path] = []
    items: list = []

    def visit(path: Path, span: ir.Span | None) -> None:
        if link_loop(path):
            diags.error("KD005", f"cannot read {display_path(path)}: {LINK_LOOP}", span, hint="point the link at a model file")
            return
        try:
            real = path.resolve()
            is_file, is_dir = path.is_file(), path.is_dir()
        except (OSError, ValueError) as e:  # a name too long for the file system, a NUL byte
            diags.error("KD007" if span else "KD005", f"cannot open {display_path(path)}: {getattr(e, 'strerror', None) or e}", span)
            return
        if real in stack:
            chain = " → ".join(display_path(p) for p in stack[stack.index(real) :] + [real])
            diags.error("KD008", f"import cycle: {chain}", span, hint="move the shared definitions to a file both import")
            return
        if real in done:
            return
        if not is_file:
            if span is None:
                diags.error("KD005", f"cannot read {display_path(path)}: no such file", None)
            elif is_dir:
                diags.error("KD007", f"imported path {display_path(path)} is a folder, not a model file", span,
                            hint='an import names one file: import "objects.kdsl"')
            else:
                diags.error("KD007", f"imported file {display_path(path)} does not exist", span)
            return
        text = read_source(path, diags, span)
        done.add(real)
        if text is None:
            return
        shown = display_path(path)
        sources.add(shown, text)
        stack.append(real)
        result = read_one(path, text, diags)
        pending = list(result.imports)
        # imports take effect where they are written: interleave by line
        for item in result.items:
            span_of = getattr(item, "span", None)
            while pending and span_of is not None and pending[0][1].line < span_of.line:
                rel, ispan = pending.pop(0)
                visit(path.parent / rel, ispan)
            items.append(item)
        for rel, ispan in pending:
            visit(path.parent / rel, ispan)
        stack.pop()

    visit(entry, None)
    return items


_SECTIONS = {
    ir.SimpleType: "types",
    ir.Class: "classes",
    ir.Predicate: "predicates",
    ir.Relation: "relations",
    ir.Function: "functions",
    ir.Action: "actions",
    ir.Scenario: "scenarios",
    ir.UseCase: "usecases",
    ir.Setting: "settings",
}


def assemble(items: Iterable, diags: Diagnostics) -> ir.Model:
    """Gather top-level items into one Model, naming nested world instances on the way."""
    fields: dict[str, list] = {name: [] for name in _SECTIONS.values()}
    ontology: ir.Ontology | None = None
    for item in items:
        if isinstance(item, ir.Ontology):
            if ontology is not None:
                diags.error(
                    "KD102",
                    f"a second ontology header '{item.name}'; the model already has '{ontology.name}'",
                    item.span,
                    hint=f"the first is at {ontology.span}" if ontology.span else None,
                )
                continue
            ontology = item
        elif isinstance(item, ir.Scenario):
            fields["scenarios"].append(name_nested_instances(item))
        else:
            section = _SECTIONS.get(type(item))
            if section is not None:
                fields[section].append(item)
    return ir.Model(ontology=ontology, **{k: tuple(v) for k, v in fields.items()})


def merge_repeated(slots: tuple[ir.Slot, ...]) -> tuple[ir.Slot, ...]:
    """One slot per attribute: ``A: x`` written twice is the list ``A: [x, y]``.

    A many-valued attribute may be spelled as repeated lines or as a list (in the DSL, a list
    in YAML); the IR keeps one canonical form so both spellings compare equal.
    """
    order: list[str] = []
    groups: dict[str, list[ir.Slot]] = {}
    for s in slots:
        if s.attribute not in groups:
            order.append(s.attribute)
            groups[s.attribute] = []
        groups[s.attribute].append(s)
    out = []
    for attr in order:
        group = groups[attr]
        if len(group) == 1:
            out.append(group[0])
            continue
        items: list[ir.Value] = []
        for s in group:
            items.extend(s.value.items if isinstance(s.value, ir.ListValue) else (s.value,))
        out.append(ir.Slot(attribute=attr, value=ir.ListValue(items=tuple(items), span=group[0].value.span), span=group[0].span))
    return tuple(out)


def name_nested_instances(scenario: ir.Scenario) -> ir.Scenario:
    """Give every unnamed nested instance the name ``<parent>_<Attribute>[_<n>]``,
    after merging repeated attribute lines into one list value (``merge_repeated``).

    Names are needed by every target (XML ``Name``, SQL ``_NAME`` keys, OWL individuals);
    deriving them from the path keeps them stable and the same for both front ends.
    """

    # Nodes are copied only where something changes: most of a world is leaf values.
    def fix_value(v: ir.Value, base: str) -> ir.Value:
        if isinstance(v, ir.Instance):
            return fix_instance(v, base)
        if isinstance(v, ir.ListValue):
            items = tuple(fix_value(x, f"{base}_{i}") for i, x in enumerate(v.items, start=1))
            same = all(a is b for a, b in zip(items, v.items))
            return v if same else v.model_copy(update={"items": items})
        return v

    def fix_slot(s: ir.Slot, owner: str) -> ir.Slot:
        value = fix_value(s.value, f"{owner}_{s.attribute}")
        return s if value is s.value else s.model_copy(update={"value": value})

    def fix_instance(inst: ir.Instance, default: str) -> ir.Instance:
        name = inst.name or default
        merged = merge_repeated(inst.slots)
        slots = tuple(fix_slot(s, name) for s in merged)
        if name == inst.name and len(slots) == len(inst.slots) and all(a is b for a, b in zip(slots, inst.slots)):
            return inst
        return inst.model_copy(update={"name": name, "slots": slots})

    world = tuple(fix_instance(i, i.name) for i in scenario.world)
    return scenario.model_copy(update={"world": world})
