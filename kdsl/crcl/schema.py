"""CRCL stage: the command vocabulary, read from NIST's CRCLCommands.xsd (packaged copy).

A CRCL command is a complex type deriving from ``CRCLCommandType``; those deriving from
``MiddleCommandType`` may appear in a program between ``InitCanon`` and ``EndCanon``
(CRCLProgramInstance.xsd). The command is named after its type without the ``Type`` suffix
(``MoveToType`` → ``MoveTo``). Its elements are the ones it adds to ``CRCLCommandType``
(``Name``, ``CommandID`` and ``Guard`` are common to all commands), each with the kind of
value it holds, its occurrences and the range of its simple type, all taken from the schema.
Nothing here is a hand-kept list of command names.
"""

from __future__ import annotations

import hashlib
import json
from dataclasses import dataclass
from decimal import Decimal
from functools import lru_cache
from pathlib import Path
from typing import TYPE_CHECKING, Any

if TYPE_CHECKING:
    import xmlschema

SCHEMA_DIR = Path(__file__).resolve().parent / "schemas"
COMMANDS_XSD = SCHEMA_DIR / "CRCLCommands.xsd"
PROGRAM_XSD = SCHEMA_DIR / "CRCLProgramInstance.xsd"
# read_vocabulary() of the packaged CRCLCommands.xsd, kept as JSON (see vocabulary() below),
# with the hashes of the schema files it was read from.
COMPILED = Path(__file__).resolve().parent / "vocabulary.json"
COMPILED_FROM = (COMMANDS_XSD, SCHEMA_DIR / "DataPrimitives.xsd")  # the commands and their include
COMMAND_BASE = "CRCLCommandType"
MIDDLE_BASE = "MiddleCommandType"
POSE_TYPE = "PoseType"
POINT_TYPE = "PointType"
COMMON_ELEMENTS = ("Name", "CommandID", "Guard")  # of CRCLCommandType; never a kdsl argument

# Kinds of element value. Simple kinds come from the XSD built-in type the element's type
# derives from; "pose" is PoseType or a type derived from it; "variant" is an abstract complex
# type whose concrete subtypes each hold one simple value (TransSpeedType → TransSpeedRelativeType
# with a Fraction, TransSpeedAbsoluteType with a Setting); anything else is "complex".
_BUILTIN_KINDS = {
    "boolean": "bool",
    "double": "number",
    "float": "number",
    "decimal": "number",
    "integer": "integer",
    "string": "string",
    "token": "token",
    "NMTOKEN": "token",
}


@dataclass(frozen=True)
class Bounds:
    """A numeric range from XSD facets; ``None`` for an open end."""

    low: Decimal | None = None
    low_inclusive: bool = True
    high: Decimal | None = None
    high_inclusive: bool = True

    def contains(self, value: Decimal) -> bool:
        if self.low is not None and (value < self.low or (value == self.low and not self.low_inclusive)):
            return False
        if self.high is not None and (value > self.high or (value == self.high and not self.high_inclusive)):
            return False
        return True

    def text(self) -> str:
        from kdsl.emit.base import format_number

        parts = []
        if self.low is not None:
            parts.append(f"{'>=' if self.low_inclusive else '>'} {format_number(self.low)}")
        if self.high is not None:
            parts.append(f"{'<=' if self.high_inclusive else '<'} {format_number(self.high)}")
        return " and ".join(parts)


@dataclass(frozen=True)
class Variant:
    """A concrete subtype of an abstract element type and the one element that holds its value."""

    xsi_type: str  # TransSpeedRelativeType
    leaf: ElementSpec  # Fraction


@dataclass(frozen=True)
class ElementSpec:
    """One element of a CRCL command (or of a variant), as the XSD declares it."""

    name: str
    type_name: str
    kind: str  # bool | number | integer | string | token | pose | point | variant | complex
    min_occurs: int = 1
    max_occurs: int | None = 1  # None: unbounded
    bounds: Bounds = Bounds()
    values: tuple[str, ...] = ()  # enumeration of a token type
    variants: tuple[Variant, ...] = ()

    @property
    def required(self) -> bool:
        return self.min_occurs >= 1

    @property
    def repeated(self) -> bool:
        return self.max_occurs is None or self.max_occurs > 1


@dataclass(frozen=True)
class CommandSpec:
    name: str  # MoveTo
    type_name: str  # MoveToType
    middle: bool  # derives from MiddleCommandType: may be a program's MiddleCommand
    elements: tuple[ElementSpec, ...]

    def element(self, name: str) -> ElementSpec | None:
        return next((e for e in self.elements if e.name == name), None)


@dataclass(frozen=True)
class Vocabulary:
    version: str  # the schema's version attribute, e.g. 2021Apr28
    commands: dict[str, CommandSpec]  # by command name, sorted

    def command(self, name: str) -> CommandSpec | None:
        return self.commands.get(name)


def _decimal(value: object) -> Decimal:
    return Decimal(str(value))


def _bounds(xsd_type) -> Bounds:
    from xmlschema.names import XSD_MAX_EXCLUSIVE, XSD_MAX_INCLUSIVE, XSD_MIN_EXCLUSIVE, XSD_MIN_INCLUSIVE

    facets = getattr(xsd_type, "facets", None) or {}
    low = high = None
    low_inc = high_inc = True
    t = xsd_type
    while t is not None and t.is_simple():  # facets of the whole restriction chain, nearest first
        f = getattr(t, "facets", None) or {}
        if low is None and XSD_MIN_INCLUSIVE in f:
            low, low_inc = _decimal(f[XSD_MIN_INCLUSIVE].value), True
        if low is None and XSD_MIN_EXCLUSIVE in f:
            low, low_inc = _decimal(f[XSD_MIN_EXCLUSIVE].value), False
        if high is None and XSD_MAX_INCLUSIVE in f:
            high, high_inc = _decimal(f[XSD_MAX_INCLUSIVE].value), True
        if high is None and XSD_MAX_EXCLUSIVE in f:
            high, high_inc = _decimal(f[XSD_MAX_EXCLUSIVE].value), False
        t = getattr(t, "base_type", None)
    del facets
    return Bounds(low, low_inc, high, high_inc)


def _simple_kind(xsd_type) -> str:
    t = xsd_type
    while t is not None:
        kind = _BUILTIN_KINDS.get(t.local_name or "")
        if kind is not None:
            return kind
        t = getattr(t, "base_type", None)
    return "complex"


def _element(elem, schema: xmlschema.XMLSchema) -> ElementSpec:
    t = elem.type
    common = dict(
        name=elem.local_name,
        type_name=t.local_name or "",
        min_occurs=elem.min_occurs,
        max_occurs=elem.max_occurs,
    )
    if t.is_simple():
        return ElementSpec(
            kind=_simple_kind(t),
            bounds=_bounds(t),
            values=tuple(str(v) for v in (getattr(t, "enumeration", None) or ())),
            **common,
        )
    if t.is_derived(schema.types[POSE_TYPE]):
        return ElementSpec(kind="pose", **common)
    if t.is_derived(schema.types[POINT_TYPE]):
        return ElementSpec(kind="point", **common)
    if t.abstract:
        variants = []
        for name, sub in sorted(schema.types.items()):
            if sub is t or sub.abstract or not sub.is_complex() or not sub.is_derived(t):
                continue
            own = [e for e in sub.content.iter_elements() if e.local_name != "Name"]
            if len(own) == 1 and own[0].type.is_simple():
                variants.append(Variant(name, _element(own[0], schema)))
        if variants:
            return ElementSpec(kind="variant", variants=tuple(variants), **common)
    return ElementSpec(kind="complex", **common)


def command_name(type_name: str) -> str:
    return type_name[: -len("Type")] if type_name.endswith("Type") else type_name


def read_vocabulary(path: Path = COMMANDS_XSD) -> Vocabulary:
    """Every concrete command type of the schema at ``path``, with its own elements."""
    import xmlschema

    schema = xmlschema.XMLSchema(str(path))
    base = schema.types[COMMAND_BASE]
    middle = schema.types[MIDDLE_BASE]
    commands: dict[str, CommandSpec] = {}
    for type_name, t in sorted(schema.types.items()):
        if not t.is_complex() or t.abstract or not t.is_derived(base):
            continue
        elements = tuple(
            _element(e, schema) for e in t.content.iter_elements() if e.local_name not in COMMON_ELEMENTS
        )
        name = command_name(type_name)
        commands[name] = CommandSpec(name, type_name, t.is_derived(middle), elements)
    version = schema.version or ""
    return Vocabulary(version, commands)


@lru_cache(maxsize=1)
def vocabulary() -> Vocabulary:
    """The vocabulary of the packaged CRCLCommands.xsd, once per process.

    Every kdsl build needs it, and reading the schema with xmlschema costs 0.4 s (the import
    and the schema build), for a result that changes only when the packaged schema does. So
    the reading is kept in ``vocabulary.json`` beside this module, with the hashes of the
    files it was read from; when they are not the packaged files' (the schema was updated and
    the JSON not yet rewritten), the schema is read. tests/test_crcl_schema.py checks that the
    JSON is a fresh reading (``pytest --update-golden`` rewrites it).
    """
    try:
        data = json.loads(COMPILED.read_text(encoding="utf-8"))
        if data.get("sources") == source_hashes():
            return vocabulary_from_json(data)
    except (OSError, ValueError, KeyError, TypeError):
        pass
    return read_vocabulary()


def source_hashes() -> dict[str, str]:
    return {p.name: hashlib.sha256(p.read_bytes()).hexdigest() for p in COMPILED_FROM}


def compiled_text(v: Vocabulary) -> str:
    """``vocabulary.json``: the vocabulary ``v`` of the packaged schema, and what it was read from."""
    data = {"sources": source_hashes(), "version": v.version, "commands": [_command_json(c) for c in v.commands.values()]}
    return json.dumps(data, indent=1) + "\n"


def _command_json(c: CommandSpec) -> dict[str, Any]:
    return {"name": c.name, "type_name": c.type_name, "middle": c.middle, "elements": [_element_json(e) for e in c.elements]}


def _element_json(e: ElementSpec) -> dict[str, Any]:
    b = e.bounds
    return {
        "name": e.name,
        "type_name": e.type_name,
        "kind": e.kind,
        "min_occurs": e.min_occurs,
        "max_occurs": e.max_occurs,
        "bounds": [_text(b.low), b.low_inclusive, _text(b.high), b.high_inclusive],
        "values": list(e.values),
        "variants": [{"xsi_type": v.xsi_type, "leaf": _element_json(v.leaf)} for v in e.variants],
    }


def _text(value: Decimal | None) -> str | None:
    return None if value is None else str(value)  # str() of a Decimal reads back as the same Decimal


def vocabulary_from_json(data: dict[str, Any]) -> Vocabulary:
    commands = {}
    for c in data["commands"]:
        commands[c["name"]] = CommandSpec(c["name"], c["type_name"], c["middle"], tuple(_element_of(e) for e in c["elements"]))
    return Vocabulary(data["version"], commands)


def _element_of(e: dict[str, Any]) -> ElementSpec:
    low, low_inclusive, high, high_inclusive = e["bounds"]
    return ElementSpec(
        name=e["name"],
        type_name=e["type_name"],
        kind=e["kind"],
        min_occurs=e["min_occurs"],
        max_occurs=e["max_occurs"],
        bounds=Bounds(_decimal_or_none(low), low_inclusive, _decimal_or_none(high), high_inclusive),
        values=tuple(e["values"]),
        variants=tuple(Variant(v["xsi_type"], _element_of(v["leaf"])) for v in e["variants"]),
    )


def _decimal_or_none(text: str | None) -> Decimal | None:
    return None if text is None else Decimal(text)


@lru_cache(maxsize=1)
def program_schema() -> xmlschema.XMLSchema:
    """NIST's CRCLProgramInstance.xsd (packaged copy), for validating generated programs."""
    import xmlschema

    return xmlschema.XMLSchema(str(PROGRAM_XSD))
