"""Built-in names every model sees: simple types, spatial relations and known settings.

The semantic rules (kdsl/check/) resolve names against these before the model's own
definitions, and the emitters import them to map built-ins to their targets, so the lists
live here, once.
"""

from __future__ import annotations

from dataclasses import dataclass

# ------------------------------------------------------------------ simple types (XML Schema names)

SIMPLE_TYPES: tuple[str, ...] = (
    "decimal",
    "integer",
    "string",
    "boolean",
    "dateTime",
    "positiveInteger",
    "nonNegativeInteger",
    "NMTOKEN",
    "ID",
    "double",
    "float",
)

NUMERIC_TYPES: frozenset[str] = frozenset(
    {"decimal", "integer", "positiveInteger", "nonNegativeInteger", "double", "float"}
)
INTEGER_TYPES: frozenset[str] = frozenset({"integer", "positiveInteger", "nonNegativeInteger"})
STRING_TYPES: frozenset[str] = frozenset({"string", "NMTOKEN", "ID", "dateTime"})
BOOLEAN_TYPES: frozenset[str] = frozenset({"boolean"})

# ------------------------------------------------------------------ spatial relations (paper §4.2.2)

AXES: tuple[str, ...] = ("x", "y", "z")
RCC8: tuple[str, ...] = ("DC", "EC", "PO", "EQ", "TPP", "NTPP", "TPPi", "NTPPi")

#: The 24 per-axis RCC8 relations: x-DC ... x-NTPPi, y-DC ..., z-DC ... z-NTPPi.
RCC8_RELATIONS: tuple[str, ...] = tuple(f"{axis}-{rel}" for axis in AXES for rel in RCC8)

#: The cardinal directions between the centres of two boxes: greater-x ... smaller-z.
CARDINAL_RELATIONS: tuple[str, ...] = tuple(f"{d}-{axis}" for d in ("greater", "smaller") for axis in AXES)

#: Every built-in relation; all of them are binary.
BUILTIN_RELATIONS: tuple[str, ...] = RCC8_RELATIONS + CARDINAL_RELATIONS
BUILTIN_RELATION_ARITY = 2

# ------------------------------------------------------------------ settings


@dataclass(frozen=True)
class SettingSpec:
    """A model setting kdsl knows: the kind of value it takes and what it means."""

    kind: str  # "positive number" | "number" | "string" | "boolean" | "name" | "class"
    doc: str


#: Settings a model may give in its ``settings`` block. A stage that reads a new setting
#: adds it here, so that ``kdsl check`` knows it (KD120 reports unknown names).
SETTINGS: dict[str, SettingSpec] = {
    "contact_tolerance": SettingSpec(
        "positive number",
        "How close two boxes may be, in length units, and still count as externally connected (EC).",
    ),
    "xml_root": SettingSpec(
        "class",
        "The class whose instance is the root element of each world document (XML, kdsl/lower/xml_model.py).",
    ),
}
