"""Lowering for the XML targets: the class model as XML Schema sees it, shared by the XSD
emitter and the XML importer.

Names follow NIST's kitting.xsd: class and simple type ``C`` become the type ``CType``; every
class without a parent carries the ``Name`` element (``xs:ID``); attributes are elements in
declaration order, inherited ones first; ``ref`` attributes are ``xs:IDREF``. The root
element of every world document is the class named by the ``xml_root`` setting, or, when
the model has none, the one concrete class that no attribute can contain.
"""

from __future__ import annotations

from dataclasses import dataclass
from functools import cached_property

from kdsl import ir
from kdsl.lower.classes import ClassIndex

NAME_ELEMENT = "Name"
ROOT_SETTING = "xml_root"

# XSD 1.0 built-in simple types a model attribute may use by their XSD name
# (XML Schema Part 2, §3.2-3.3), and the kind of value each holds.
_NUMERIC = {
    "decimal", "integer", "int", "long", "short", "byte", "float", "double",
    "nonNegativeInteger", "positiveInteger", "negativeInteger", "nonPositiveInteger",
    "unsignedLong", "unsignedInt", "unsignedShort", "unsignedByte",
}  # fmt: skip
_TEXT = {
    "string", "normalizedString", "token", "NMTOKEN", "NMTOKENS", "Name", "NCName", "ID", "IDREF",
    "language", "anyURI", "QName", "dateTime", "date", "time", "duration", "gYear", "gYearMonth",
    "gMonth", "gMonthDay", "gDay", "hexBinary", "base64Binary",
}  # fmt: skip
BUILTINS: dict[str, str] = {**{n: "number" for n in _NUMERIC}, **{n: "text" for n in _TEXT}, "boolean": "bool"}
# Types whose lexical space is whitespace-collapsed (every built-in but string).
PRESERVE_SPACE = {"string"}


def type_name(name: str) -> str:
    """The XSD type of a model class or simple type: NIST's ``<Name>Type``."""
    return f"{name}Type"


@dataclass(frozen=True)
class Field:
    """One element of a complex type: an attribute of the class or of one of its ancestors."""

    attribute: ir.Attribute
    owner: str  # the class that declares it

    @property
    def name(self) -> str:
        return self.attribute.name


class XmlModel(ClassIndex):
    """Index of the class model for the XML targets; safe on models with cycles or unknown names."""

    # ------------------------------------------------------------ hierarchy
    def is_subclass(self, name: str, of: str) -> bool:
        return of in self.ancestors(name)

    def fields(self, name: str) -> list[Field]:
        """Every element of the class's content, root class first (XSD extension order)."""
        return [Field(a, owner) for owner, a in self.attributes(name)]

    def field(self, cls: str, attribute: str) -> Field | None:
        for f in self.fields(cls):
            if f.name == attribute:
                return f
        return None

    def has_name(self, name: str) -> bool:
        """Whether the class's hierarchy root (and so the class) has the ``Name`` element."""
        return bool(self.ancestors(name))

    # ------------------------------------------------------------ attribute types
    def kind(self, attribute: ir.Attribute) -> str:
        """``ref``, ``class``, ``enum``, ``number``, ``bool``, ``text`` or ``unknown``."""
        if attribute.ref:
            return "ref"
        if attribute.type in self.classes:
            return "class"
        return self.simple_kind(attribute.type)

    def simple_kind(self, name: str) -> str:
        if any(t.is_enum for t in self.type_chain(name)):
            return "enum"
        return BUILTINS.get(self.rests_on(name), "unknown")

    def builtin_of(self, name: str) -> str | None:
        """The XSD built-in a simple type (or built-in name) finally rests on."""
        name = self.rests_on(name)
        return name if name in BUILTINS else None

    def xsd_type(self, name: str) -> str:
        """The ``type=`` of an element or the ``base=`` of a restriction."""
        if name in self.classes or name in self.types:
            return type_name(name)
        return f"xs:{name}"

    # ------------------------------------------------------------ the root element
    @cached_property
    def root_setting(self) -> ir.Setting | None:
        for s in self.model.settings:
            if s.name == ROOT_SETTING:
                return s
        return None

    @cached_property
    def contained(self) -> set[str]:
        """Classes that some attribute can hold as a nested element (with their subclasses)."""
        out: set[str] = set()
        for c in self.classes.values():
            for a in c.attributes:
                if not a.ref and a.type in self.classes:
                    out.update(self.subclasses(a.type))
        return out

    @cached_property
    def roots(self) -> list[str]:
        """The classes given a global element: the ``xml_root`` class, else the candidates."""
        s = self.root_setting
        if s is not None and isinstance(s.value, ir.Ref) and s.value.name in self.classes:
            return [s.value.name]
        if s is not None:
            return []
        return [n for n, c in self.classes.items() if not c.abstract and n not in self.contained]

    def root_for(self, cls: str) -> str | None:
        """The global element an instance of ``cls`` can be the root of (its nearest root class)."""
        for a in self.ancestors(cls):
            if a in self.roots:
                return a
        return None
