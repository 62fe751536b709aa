"""CRCL stage: command templates — an action's robot commands as CRCL commands with open poses.

A template is one row of an action's command table: the CRCL command and, in the schema's
element order, the value of each element. Poses stay symbolic until run time, when the
interpreter binds the action's parameters to world objects (late binding, paper §3.4):

- ``pose(p)``: the pose of the object bound to parameter ``p``;
- ``above(P, h)``: pose ``P`` raised by ``h`` (model length unit) along the workstation's Z axis;
- ``slot(kit, part)``: where ``part`` goes in ``kit``: the PartRefAndPose of the kit's design
  for the part's SKU.

The text form of a template's elements (the ``arguments`` column of the tables) is
``Element=value; Element=value`` with CRCL element names, so a reader needs only the CRCL
schema to understand it: ``MoveStraight=false; EndPosition=above(pose(part), 0.1)``.
``format_fields`` writes it and ``parse_fields`` reads it back.
"""

from __future__ import annotations

import re
from dataclasses import dataclass
from decimal import Decimal
from typing import Union

from kdsl.emit.base import format_number


@dataclass(frozen=True)
class PoseOf:
    param: str


@dataclass(frozen=True)
class Above:
    base: PoseTerm
    height: Decimal


@dataclass(frozen=True)
class SlotOf:
    kit: str
    part: str


PoseTerm = Union[PoseOf, Above, SlotOf]


@dataclass(frozen=True)
class Text:
    """A string; ``{p}`` in it stands for the name of the object bound to parameter ``p``."""

    value: str


@dataclass(frozen=True)
class Token:
    """A literal token, e.g. an enumeration value (``Normal``)."""

    value: str


@dataclass(frozen=True)
class NameOf:
    """A token that is the name of the object bound to a parameter: ``name(gripper)``."""

    param: str


Scalar = Union[bool, Decimal, Text, Token, NameOf, PoseOf, Above, SlotOf]


@dataclass(frozen=True)
class Field:
    """One element of a command template; a variant element also names its concrete type."""

    element: str
    value: Scalar
    variant: str | None = None  # xsi:type, e.g. TransSpeedRelativeType
    leaf: str | None = None  # element inside the variant, e.g. Fraction


@dataclass(frozen=True)
class CommandTemplate:
    action: str
    step: int  # from 1
    command: str  # CRCL command name, e.g. MoveTo
    fields: tuple[Field, ...]
    source: str = ""  # the kdsl text of the command, for documentation

    @property
    def type_name(self) -> str:
        return self.command + "Type"

    @property
    def arguments(self) -> str:
        return format_fields(self.fields)


PLACEHOLDER = re.compile(r"\{([A-Za-z_][A-Za-z0-9_]*(?:-[A-Za-z0-9_]+)*)\}")


def placeholders(text: str) -> list[str]:
    """The parameter names written ``{name}`` in a message text."""
    return PLACEHOLDER.findall(text)


# ------------------------------------------------------------------ text form


def quote(s: str) -> str:
    escaped = s.replace("\\", "\\\\").replace('"', '\\"')
    return '"' + escaped.replace("\n", "\\n").replace("\r", "\\r").replace("\t", "\\t") + '"'


def format_value(v: Scalar) -> str:
    if isinstance(v, bool):
        return "true" if v else "false"
    if isinstance(v, Decimal):
        return format_number(v)
    if isinstance(v, Text):
        return quote(v.value)
    if isinstance(v, Token):
        return v.value
    if isinstance(v, NameOf):
        return f"name({v.param})"
    if isinstance(v, PoseOf):
        return f"pose({v.param})"
    if isinstance(v, Above):
        return f"above({format_value(v.base)}, {format_number(v.height)})"
    if isinstance(v, SlotOf):
        return f"slot({v.kit}, {v.part})"
    raise TypeError(f"not a template value: {v!r}")


def format_field(f: Field) -> str:
    value = format_value(f.value)
    if f.variant:
        value = f"{f.variant}({f.leaf}={value})"
    return f"{f.element}={value}"


def format_fields(fields: tuple[Field, ...]) -> str:
    return "; ".join(format_field(f) for f in fields)


class ParseError(ValueError):
    pass


_TOKEN = re.compile(
    r'\s*(?:(?P<string>"(?:[^"\\]|\\.)*")|(?P<number>-?[0-9]+(?:\.[0-9]+)?)|(?P<name>[A-Za-z_][A-Za-z0-9_.:-]*)|(?P<punct>[=;(),]))'
)


class _Reader:
    def __init__(self, text: str) -> None:
        self.tokens: list[tuple[str, str]] = []
        pos = 0
        text = text.rstrip()
        while pos < len(text):
            m = _TOKEN.match(text, pos)
            if not m:
                raise ParseError(f"unexpected text at {pos}: {text[pos:pos + 20]!r}")
            kind = m.lastgroup or ""
            self.tokens.append((kind, m.group(kind)))
            pos = m.end()
        self.i = 0

    def peek(self) -> tuple[str, str] | None:
        return self.tokens[self.i] if self.i < len(self.tokens) else None

    def take(self, kind: str | None = None, text: str | None = None) -> str:
        tok = self.peek()
        if tok is None or (kind and tok[0] != kind) or (text and tok[1] != text):
            raise ParseError(f"expected {text or kind}, found {tok[1] if tok else 'end of text'}")
        self.i += 1
        return tok[1]

    def value(self) -> Scalar:
        kind, text = self.peek() or ("", "")
        if kind == "string":
            self.i += 1
            return Text(_unquote(text))
        if kind == "number":
            self.i += 1
            return Decimal(text)
        if kind != "name":
            raise ParseError(f"expected a value, found {text or 'end of text'}")
        self.i += 1
        if text in ("true", "false"):
            return text == "true"
        if self.peek() != ("punct", "("):
            return Token(text)
        self.take("punct", "(")
        if text == "pose":
            result: Scalar = PoseOf(self.take("name"))
        elif text == "name":
            result = NameOf(self.take("name"))
        elif text == "slot":
            kit = self.take("name")
            self.take("punct", ",")
            result = SlotOf(kit, self.take("name"))
        elif text == "above":
            base = self.value()
            if not isinstance(base, (PoseOf, Above, SlotOf)):
                raise ParseError("above() takes a pose first")
            self.take("punct", ",")
            result = Above(base, Decimal(self.take("number")))
        else:
            raise ParseError(f"unknown function {text}")
        self.take("punct", ")")
        return result


def _unquote(s: str) -> str:
    escapes = {"n": "\n", "r": "\r", "t": "\t", '"': '"', "\\": "\\"}
    return re.sub(r"\\(.)", lambda m: escapes.get(m.group(1), m.group(1)), s[1:-1])


def parse_fields(text: str) -> tuple[Field, ...]:
    """Read the text form back: the inverse of ``format_fields``."""
    r = _Reader(text)
    fields = []
    while r.peek() is not None:
        element = r.take("name")
        r.take("punct", "=")
        kind, word = r.peek() or ("", "")
        nxt = r.tokens[r.i + 1] if r.i + 1 < len(r.tokens) else None
        if kind == "name" and word.endswith("Type") and nxt == ("punct", "("):
            r.i += 2
            leaf = r.take("name")
            r.take("punct", "=")
            value = r.value()
            r.take("punct", ")")
            fields.append(Field(element, value, variant=word, leaf=leaf))
        else:
            fields.append(Field(element, r.value()))
        if r.peek() is not None:
            r.take("punct", ";")
    return tuple(fields)
