"""Importer stage, writing: world instances → the source text of a scenario, in the DSL or YAML.

The DSL spelling is the block form of docs/language.md: ``name: Class`` for a world
instance, ``Attribute: value`` per value, ``Attribute: Class name`` and an indented block
for a nested instance, one line per value of a many-valued attribute. Names and enumeration
values are bare words, texts are quoted strings, numbers are written without trailing zeros.
"""

from __future__ import annotations

import re

from kdsl import ir
from kdsl.emit.base import format_number

DSL_NAME = re.compile(r"^[A-Za-z_][A-Za-z0-9_]*(-[A-Za-z0-9_]+)*$")
INDENT = "    "
INLINE_MAX = 3  # numbers of an instance written on one line, as the kitting model writes points and vectors


class NotWritable(Exception):
    """A value the target spelling cannot hold (a name that is not a DSL name)."""

    def __init__(self, message: str, span: ir.Span | None) -> None:
        super().__init__(message)
        self.message, self.span = message, span


def dsl_string(text: str) -> str:
    body = text.replace("\\", "\\\\").replace('"', '\\"').replace("\n", "\\n").replace("\t", "\\t")
    return f'"{body}"'


def _name(name: str, span: ir.Span | None) -> str:
    if not DSL_NAME.match(name):
        raise NotWritable(f"'{name}' cannot be written as a kdsl name", span)
    return name


def _scalar(v: ir.Value) -> str:
    if isinstance(v, ir.Number):
        return format_number(v.value)
    if isinstance(v, ir.Bool):
        return "true" if v.value else "false"
    if isinstance(v, ir.String):
        return dsl_string(v.value)
    if isinstance(v, ir.Ref):
        return _name(v.name, v.span)
    raise NotWritable(f"a {type(v).__name__} value has no place in a world", v.span)


def _is_small(v: ir.Instance) -> bool:
    return 0 < len(v.slots) <= INLINE_MAX and all(isinstance(s.value, ir.Number) for s in v.slots)


def _inline(v: ir.Instance) -> str | None:
    """``Class name(A: 1, B: 2)`` for a small instance of scalars (points, vectors), else None."""
    if not _is_small(v):
        return None
    args = ", ".join(f"{_name(s.attribute, s.span)}: {_scalar(s.value)}" for s in v.slots)
    return f"{_name(v.cls, v.span)} {_name(v.name, v.span)}({args})"


def _slots(inst: ir.Instance, depth: int, out: list[str]) -> None:
    pad = INDENT * depth
    for slot in inst.slots:
        attr = _name(slot.attribute, slot.span)
        values = slot.value.items if isinstance(slot.value, ir.ListValue) else (slot.value,)
        if isinstance(slot.value, ir.ListValue) and not any(isinstance(v, ir.Instance) for v in values):
            out.append(f"{pad}{attr}: [{', '.join(_scalar(v) for v in values)}]")
            continue
        for v in values:  # nested instances: one line (and block) per value
            if not isinstance(v, ir.Instance):
                out.append(f"{pad}{attr}: {_scalar(v)}")
            elif (inline := _inline(v)) is not None:
                out.append(f"{pad}{attr}: {inline}")
            else:
                out.append(f"{pad}{attr}: {_name(v.cls, v.span)} {_name(v.name, v.span)}")
                _slots(v, depth + 1, out)


def scenario_dsl(name: str, doc: str | None, world: tuple[ir.Instance, ...], header: str | None = None) -> str:
    """The DSL text of a scenario holding only ``world``."""
    out: list[str] = []
    if header:
        out.extend(f"# {line}".rstrip() for line in header.splitlines())
    out.append(f"scenario {_name(name, None)}" + (f" {dsl_string(doc)}" if doc else ""))
    out.append(f"{INDENT}world")
    for inst in world:
        out.append(f"{INDENT * 2}{_name(inst.name, inst.span)}: {_name(inst.cls, inst.span)}")
        _slots(inst, 3, out)
    return "\n".join(out) + "\n"


# ------------------------------------------------------------------ YAML (docs/yaml.md)

_INSTANCE_KEYS = ("class", "name", "slots")


def yaml_string(text: str) -> str:
    """A double-quoted YAML scalar (JSON's escapes are YAML's)."""
    import json

    return json.dumps(text, ensure_ascii=False)


def _yaml_scalar(v: ir.Value) -> str:
    return yaml_string(v.value) if isinstance(v, ir.String) else _scalar(v)


def _yaml_instance_body(inst: ir.Instance, depth: int, out: list[str], name: bool) -> None:
    pad = "  " * depth
    out.append(f"{pad}class: {_name(inst.cls, inst.span)}")
    if name:
        out.append(f"{pad}name: {_name(inst.name, inst.span)}")
    under_slots = any(s.attribute in _INSTANCE_KEYS for s in inst.slots)
    if under_slots and inst.slots:
        out.append(f"{pad}slots:")
        depth += 1
        pad = "  " * depth
    for slot in inst.slots:
        attr = _name(slot.attribute, slot.span)
        v = slot.value
        if isinstance(v, ir.ListValue):
            if not any(isinstance(i, ir.Instance) for i in v.items):
                out.append(f"{pad}{attr}: [{', '.join(_yaml_scalar(i) for i in v.items)}]")
                continue
            out.append(f"{pad}{attr}:")
            for item in v.items:
                if isinstance(item, ir.Instance):
                    first = len(out)
                    _yaml_instance_body(item, depth + 2, out, True)
                    out[first] = f"{pad}  - {out[first].lstrip()}"
                else:
                    out.append(f"{pad}  - {_yaml_scalar(item)}")
        elif isinstance(v, ir.Instance) and _is_small(v):
            numbers = ", ".join(f"{_name(s.attribute, s.span)}: {_scalar(s.value)}" for s in v.slots)
            out.append(f"{pad}{attr}: {{class: {_name(v.cls, v.span)}, name: {_name(v.name, v.span)}, {numbers}}}")
        elif isinstance(v, ir.Instance):
            out.append(f"{pad}{attr}:")
            _yaml_instance_body(v, depth + 1, out, True)
        else:
            out.append(f"{pad}{attr}: {_yaml_scalar(v)}")


def scenario_yaml(name: str, doc: str | None, world: tuple[ir.Instance, ...], header: str | None = None) -> str:
    """The YAML text of a scenario holding only ``world``."""
    out: list[str] = []
    if header:
        out.extend(f"# {line}".rstrip() for line in header.splitlines())
    out.append("scenarios:")
    out.append(f"  {_name(name, None)}:")
    if doc:
        out.append(f"    doc: {yaml_string(doc)}")
    out.append("    world:")
    for inst in world:
        out.append(f"      {_name(inst.name, inst.span)}:")
        _yaml_instance_body(inst, 4, out, False)
    return "\n".join(out) + "\n"
