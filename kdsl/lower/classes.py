"""Lowering, shared part: the class model by name — hierarchy, inherited attributes, simple types.

Every stage that walks the class model (the OWL, XML and SQL lowerings, the PDDL types, the
semantic rules, the CRCL translation) asks this index, so that they agree on what a parent, an
ancestor, a subclass and an inherited attribute are. It is safe on the models the semantic
rules reject: the first definition of a name wins, a chain of parents (or of simple-type bases)
stops at an unknown name or where it comes back on itself, and an unknown name has no
ancestors, no subclasses and no attributes.
"""

from __future__ import annotations

from functools import cached_property
from typing import Iterable, Mapping, TypeVar

from kdsl import ir

N = TypeVar("N", ir.Class, ir.SimpleType)


def by_name(nodes: Iterable[N]) -> dict[str, N]:
    """The nodes by name, in declaration order; the first definition of a name wins."""
    out: dict[str, N] = {}
    for n in nodes:
        out.setdefault(n.name, n)
    return out


class ClassIndex:
    """The classes and simple types of a model by name.

    ``classes`` and ``types`` default to the model's, first definition first; a caller that
    has its own tables (the semantic rules, which leave out reserved and clashing names) passes
    them. The index reads the tables when asked, so they may be filled after it is made, but
    not changed once it has answered.
    """

    def __init__(
        self,
        model: ir.Model,
        classes: Mapping[str, ir.Class] | None = None,
        types: Mapping[str, ir.SimpleType] | None = None,
    ) -> None:
        self.model = model
        self.classes: Mapping[str, ir.Class] = by_name(model.classes) if classes is None else classes
        self.types: Mapping[str, ir.SimpleType] = by_name(model.types) if types is None else types
        self._ancestors: dict[str, tuple[str, ...]] = {}
        self._declarations: dict[tuple[str, str], tuple[str, ir.Attribute] | None] = {}

    # ------------------------------------------------------------ kinds of names
    def is_class(self, name: str) -> bool:
        return name in self.classes

    def is_simple_type(self, name: str) -> bool:
        """A simple type or enumeration of the model (not a built-in)."""
        return name in self.types

    def is_enum(self, name: str) -> bool:
        t = self.types.get(name)
        return t is not None and t.is_enum

    # ------------------------------------------------------------ hierarchy
    def ancestors(self, name: str) -> list[str]:
        """``name`` and its superclasses, nearest first; stops at an unknown name or a cycle."""
        if name not in self._ancestors:
            chain: list[str] = []
            seen: set[str] = set()  # not ``in chain``: a deep hierarchy stays linear
            current: str | None = name
            while current is not None and current in self.classes and current not in seen:
                chain.append(current)
                seen.add(current)
                current = self.classes[current].parent
            self._ancestors[name] = tuple(chain)
        return list(self._ancestors[name])

    def parent(self, name: str) -> str | None:
        """The parent class, when it is a class of the model other than ``name`` itself."""
        chain = self.ancestors(name)
        return chain[1] if len(chain) > 1 else None

    @cached_property
    def children(self) -> dict[str, list[str]]:
        """The direct subclasses of each class that has some, in declaration order."""
        out: dict[str, list[str]] = {}
        for c in self.classes.values():
            if c.parent in self.classes and c.parent != c.name:
                out.setdefault(c.parent, []).append(c.name)
        return out

    def hierarchy_roots(self) -> list[str]:
        """The classes whose parent is no class of the model (none, or an unknown name)."""
        return [c.name for c in self.classes.values() if c.parent not in self.classes]

    def subclasses(self, name: str) -> list[str]:
        """``name`` and every class below it, in declaration order."""
        return [c for c in self.classes if name in self.ancestors(c)]

    def concrete_below(self, name: str) -> list[str]:
        """The classes that are not abstract among ``name`` and the classes below it."""
        return [c for c in self.subclasses(name) if not self.classes[c].abstract]

    def conforms(self, sub: str, sup: str) -> bool:
        """A ``sub`` is accepted where a ``sup`` is expected: the same class or a subclass."""
        return sub == sup or sup in self.ancestors(sub)

    # ------------------------------------------------------------ attributes
    def attributes(self, name: str) -> list[tuple[str, ir.Attribute]]:
        """(declaring class, attribute) of every attribute of a class: the root class's first,
        each class's in declaration order (the order of XSD extension and of the docs)."""
        return [(owner, a) for owner in reversed(self.ancestors(name)) for a in self.classes[owner].attributes]

    def declaration(self, name: str, attribute: str) -> tuple[str, ir.Attribute] | None:
        """(declaring class, attribute) of ``attribute`` of class ``name``: the nearest class
        that declares it, ``name`` first; None when neither it nor an ancestor does."""
        key = (name, attribute)
        if key not in self._declarations:
            self._declarations[key] = next(
                ((owner, a) for owner in self.ancestors(name) for a in self.classes[owner].attributes if a.name == attribute),
                None,
            )
        return self._declarations[key]

    # ------------------------------------------------------------ simple types
    def type_chain(self, name: str) -> list[ir.SimpleType]:
        """The simple type ``name`` and the simple types it rests on, nearest first; stops at a
        name that is no simple type of the model (a built-in, or unknown) or at a cycle."""
        chain: list[ir.SimpleType] = []
        seen: set[str] = set()
        while name in self.types and name not in seen:
            seen.add(name)
            chain.append(self.types[name])
            name = self.types[name].base
        return chain

    def rests_on(self, name: str) -> str:
        """The name the chain of bases of ``name`` ends at: a built-in type when the model is
        sound; ``name`` itself when it is no simple type of the model."""
        chain = self.type_chain(name)
        return chain[-1].base if chain else name
