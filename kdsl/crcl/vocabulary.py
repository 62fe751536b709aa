"""CRCL stage: how a kdsl robot command's arguments map onto the elements of a CRCL command.

The command set, the elements of each command, their kinds, occurrences and ranges come from
the XSD (``kdsl.crcl.schema``). This module only adds what the schema cannot say, as data:

- ``ELEMENT_ALIASES``: short kdsl names for some elements (``MoveTo(to: ..., straight: ...)``
  instead of ``EndPosition``/``MoveStraight``); every other element is written in snake case
  (``StopMotion(stop_condition: Normal)``).
- ``DEFAULTS``: values of required elements that may be omitted (``MoveStraight`` is false).
- ``DERIVED``: elements computed from others (``NumPositions`` counts the ``Waypoint`` s).
- ``SPLIT``: the repeated ``Waypoint`` of ``MoveThroughTo`` is written ``via: P`` (repeatable,
  the poses passed through) and ``to: P`` (the last waypoint, where the motion ends).
- ``REFINEMENTS``: ranges tighter than the schema's, where the CRCL documentation states them
  in prose only (a dwell time is "an amount of time", so not negative).

An abstract element type with concrete subtypes (``TransSpeed``: ``TransSpeedRelativeType``
holding a ``Fraction``, ``TransSpeedAbsoluteType`` holding a ``Setting``) offers one kdsl
argument per subtype, named after the subtype's element: ``SetTransSpeed(fraction: 0.5)``.
Elements of other complex types (tolerances, joint lists, parameter settings) cannot be written
in a command table; a command that requires one is reported where it is used.
"""

from __future__ import annotations

import re
from dataclasses import dataclass
from decimal import Decimal
from functools import lru_cache

from kdsl.crcl.schema import Bounds, CommandSpec, ElementSpec, Vocabulary, vocabulary

ELEMENT_ALIASES: dict[str, str] = {
    "EndPosition": "to",
    "MoveStraight": "straight",
    "DwellTime": "seconds",
    "Message": "text",
    "UnitName": "unit",
}

DEFAULTS: dict[str, object] = {
    "MoveStraight": False,
}

# element → (how, source element): the value is computed when the template is built
DERIVED: dict[str, tuple[str, str]] = {
    "NumPositions": ("count", "Waypoint"),
}

# a repeated element written as two kdsl arguments: (name, repeatable), in waypoint order
SPLIT: dict[str, tuple[tuple[str, bool], ...]] = {
    "Waypoint": (("via", True), ("to", False)),
}

# (element, variant type or "") → bounds that replace the schema's
REFINEMENTS: dict[tuple[str, str], Bounds] = {
    ("DwellTime", ""): Bounds(low=Decimal(0)),
    ("TransSpeed", "TransSpeedAbsoluteType"): Bounds(low=Decimal(0), low_inclusive=False),
    ("RotSpeed", "RotSpeedAbsoluteType"): Bounds(low=Decimal(0), low_inclusive=False),
    ("TransAccel", "TransAccelAbsoluteType"): Bounds(low=Decimal(0), low_inclusive=False),
    ("RotAccel", "RotAccelAbsoluteType"): Bounds(low=Decimal(0), low_inclusive=False),
}

# Kinds of element a command table can hold (see schema._BUILTIN_KINDS).
WRITABLE_KINDS = ("bool", "number", "integer", "string", "token", "pose", "variant")


@dataclass(frozen=True)
class ArgSpec:
    """One kdsl argument of a command and the CRCL element it fills."""

    name: str  # kdsl name: to, straight, fraction
    element: str  # CRCL element: EndPosition
    kind: str  # kind of the value written (the variant's leaf kind for a variant)
    bounds: Bounds = Bounds()
    values: tuple[str, ...] = ()  # enumeration of a token
    variant: str | None = None  # xsi:type of the element for a variant argument
    leaf: str | None = None  # the element inside the variant that holds the value
    repeat: bool = False  # may be given more than once
    last: bool = False  # of a split element: the final occurrence
    default: object = None  # value when omitted (None: required)
    type_name: str = ""  # the XSD type of the value (NMTOKEN, FractionType, ...)

    def describe(self) -> str:
        """The expected value, for messages: 'a number >= 0 and <= 1'."""
        text = {
            "bool": "true or false",
            "number": "a number",
            "integer": "a whole number",
            "string": 'a string ("...")',
            "token": "a name",
            "pose": "a pose expression (pose(p), above(P, h) or slot(kit, part))",
        }[self.kind]
        if self.values:
            text = "one of " + ", ".join(self.values)
        if self.kind in ("number", "integer") and self.bounds.text():
            text += " " + self.bounds.text()
        return text


@dataclass(frozen=True)
class Signature:
    """A CRCL command as kdsl writes it: its arguments, the derived and the unwritable elements."""

    command: CommandSpec
    args: tuple[ArgSpec, ...]
    unwritable: tuple[ElementSpec, ...]  # required elements a command table cannot express

    @property
    def name(self) -> str:
        return self.command.name

    def arg(self, name: str) -> ArgSpec | None:
        return next((a for a in self.args if a.name == name), None)

    def required_groups(self) -> list[tuple[str, tuple[ArgSpec, ...]]]:
        """Per required element without default: the arguments that can fill it."""
        groups: dict[str, list[ArgSpec]] = {}
        for a in self.args:
            if a.default is None:
                groups.setdefault(a.element, []).append(a)
        out = []
        for element, members in groups.items():
            spec = self.command.element(element)
            if spec is not None and spec.required:
                out.append((element, tuple(members)))
        return out

    def positional(self) -> ArgSpec | None:
        """The argument a lone positional value fills: the only required one, if there is one."""
        groups = self.required_groups()
        if len(groups) == 1 and len(groups[0][1]) == 1 and not groups[0][1][0].repeat:
            return groups[0][1][0]
        return None


def snake(name: str) -> str:
    """CRCL element name → kdsl argument name: StopCondition → stop_condition."""
    return re.sub(r"(?<=[a-z0-9])(?=[A-Z])", "_", name).lower()


def _simple_arg(name: str, e: ElementSpec, variant: str = "") -> ArgSpec:
    return ArgSpec(
        name=name,
        element=e.name,
        kind=e.kind,
        bounds=REFINEMENTS.get((e.name, variant), e.bounds),
        values=e.values,
        default=DEFAULTS.get(e.name),
        type_name=e.type_name,
    )


def _args_of(e: ElementSpec) -> list[ArgSpec]:
    if e.name in DERIVED or e.kind not in WRITABLE_KINDS:
        return []
    if e.kind == "variant":
        out = []
        for v in sorted(e.variants, key=lambda v: v.leaf.name):  # fraction before setting
            leaf = _simple_arg(snake(v.leaf.name), v.leaf, v.xsi_type)
            bounds = REFINEMENTS.get((e.name, v.xsi_type), leaf.bounds)
            out.append(
                ArgSpec(
                    leaf.name, e.name, leaf.kind, bounds, leaf.values,
                    variant=v.xsi_type, leaf=v.leaf.name, type_name=v.leaf.type_name,
                )
            )
        return out
    if e.name in SPLIT:
        return [
            ArgSpec(name, e.name, e.kind, e.bounds, e.values, repeat=repeat, last=not repeat, type_name=e.type_name)
            for name, repeat in SPLIT[e.name]
        ]
    return [_simple_arg(ELEMENT_ALIASES.get(e.name, snake(e.name)), e)]


def signature_of(command: CommandSpec) -> Signature:
    args: list[ArgSpec] = []
    unwritable = []
    for e in command.elements:
        produced = _args_of(e)
        args.extend(produced)
        if not produced and e.required and e.name not in DERIVED:
            unwritable.append(e)
    return Signature(command, tuple(args), tuple(unwritable))


@lru_cache(maxsize=1)
def signatures() -> dict[str, Signature]:
    """Every middle command of the packaged schema, as kdsl writes it."""
    return signatures_of(vocabulary())


def signatures_of(vocab: Vocabulary) -> dict[str, Signature]:
    # InitCanon and EndCanon open and close a whole program; a command table only holds
    # middle commands (CRCLProgramInstance.xsd: MiddleCommand is of MiddleCommandType).
    return {name: signature_of(c) for name, c in vocab.commands.items() if c.middle}
