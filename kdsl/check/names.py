"""Check stage: symbol tables (one per namespace), duplicate and reserved names (KD102, KD118).

Namespaces: types (the built-in simple types, the model's simple types and enumerations, and
classes, together: an attribute's type may be any of them); signatures (predicates,
functions, relations and actions, together: a name in a condition or formula must mean one
thing, and the targets put them in one namespace); scenarios; use cases; settings. The first
definition of a name wins; each later one is a KD102 pointing back at the first.
"""

from __future__ import annotations

from functools import cached_property
from typing import Iterable

from kdsl import ir
from kdsl.check.context import Context, where
from kdsl.lower.classes import ClassIndex
from kdsl.prelude import BUILTIN_RELATIONS, SIMPLE_TYPES

_KIND = {
    ir.SimpleType: "type",
    ir.Class: "class",
    ir.Predicate: "predicate",
    ir.Function: "function",
    ir.Relation: "relation",
    ir.Action: "action",
    ir.Scenario: "scenario",
    ir.UseCase: "use case",
    ir.Setting: "setting",
}


def kind_of(node: ir.Node) -> str:
    if isinstance(node, ir.SimpleType):
        return "enumeration" if node.is_enum else "type"
    return _KIND.get(type(node), type(node).__name__.lower())


def _source_order(model: ir.Model) -> dict[str, int]:
    """Files in the order the model meets them (import order), for 'first definition'."""
    order: dict[str, int] = {}
    for section in (model.types, model.classes, model.predicates, model.relations, model.functions,
                    model.actions, model.scenarios, model.usecases, model.settings):
        for node in section:
            if node.span is not None:
                order.setdefault(node.span.file, len(order))
    return order


class Symbols:
    """The model's definitions by name (first definition of each name)."""

    def __init__(self, model: ir.Model) -> None:
        self.model = model
        self.types: dict[str, ir.SimpleType] = {}
        self.classes: dict[str, ir.Class] = {}
        self.predicates: dict[str, ir.Predicate] = {}
        self.functions: dict[str, ir.Function] = {}
        self.relations: dict[str, ir.Relation] = {}
        self.actions: dict[str, ir.Action] = {}
        self.scenarios: dict[str, ir.Scenario] = {}
        self.usecases: dict[str, ir.UseCase] = {}
        # the class model over these tables, which build_symbols fills before any rule asks
        self.index = ClassIndex(model, self.classes, self.types)
        self._attrs: dict[str, dict[str, tuple[ir.Attribute, str]]] = {}

    # ------------------------------------------------------------ types
    def type_kind(self, name: str) -> str | None:
        """'builtin', 'simple', 'enum' or 'class'; None when the name is no type."""
        if name in SIMPLE_TYPES:
            return "builtin"
        if name in self.types:
            return "enum" if self.types[name].is_enum else "simple"
        if name in self.classes:
            return "class"
        return None

    def base_of(self, name: str) -> str | None:
        """The built-in type under a simple type (itself for a built-in)."""
        if name in SIMPLE_TYPES:
            return name
        t = self.types.get(name)
        if t is not None and t.base in SIMPLE_TYPES:
            return t.base
        return None

    @cached_property
    def type_names(self) -> list[str]:
        return list(SIMPLE_TYPES) + list(self.types) + list(self.classes)

    def ancestors(self, name: str) -> list[str]:
        """The parent chain of a class, nearest first; stops at a cycle, or after the first
        parent that is no class of the model (kept: the class still fits where that name is
        expected, so one unknown parent is reported once, as unknown)."""
        chain = self.index.ancestors(name)[1:]
        last = self.classes.get(chain[-1] if chain else name)
        if last is not None and last.parent is not None and last.parent not in self.classes:
            chain.append(last.parent)
        return chain

    def conforms(self, sub: str, sup: str) -> bool:
        """A ``sub`` is accepted where a ``sup`` is expected: the same class or a subclass."""
        return sub == sup or sup in self.ancestors(sub)

    def attributes(self, cls: str) -> dict[str, tuple[ir.Attribute, str]]:
        """All attributes of a class, inherited ones first: name → (attribute, owning class)."""
        cached = self._attrs.get(cls)
        if cached is not None:
            return cached
        out: dict[str, tuple[ir.Attribute, str]] = {}
        for owner, a in self.index.attributes(cls):
            out.setdefault(a.name, (a, owner))
        self._attrs[cls] = out
        return out

    def attribute(self, cls: str, name: str) -> ir.Attribute | None:
        found = self.attributes(cls).get(name)
        return found[0] if found else None

    # ------------------------------------------------------------ signatures
    def signature_kind(self, name: str) -> str | None:
        if name in self.predicates:
            return "predicate"
        if name in self.functions:
            return "function"
        if name in self.relations:
            return "relation"
        if name in BUILTIN_RELATIONS:
            return "built-in relation"
        if name in self.actions:
            return "action"
        return None


def build_symbols(ctx: Context) -> Symbols:
    """Fill the symbol tables, reporting duplicate and reserved names on the way."""
    model = ctx.model
    sym = Symbols(model)
    order = _source_order(model)

    def key(node: ir.Node) -> tuple:
        s = node.span
        return (order.get(s.file, 10**6), s.line, s.column) if s else (10**6, 0, 0)

    def fill(nodes: Iterable[ir.Node], tables: dict[type, dict], reserved: Iterable[str], reserved_what: str) -> None:
        reserved = set(reserved)
        seen: dict[str, ir.Node] = {}
        for node in sorted(nodes, key=key):
            name = node.name  # type: ignore[attr-defined]
            if name in reserved:
                ctx.error(
                    "KD118",
                    f"'{name}' is a built-in {reserved_what}; a {kind_of(node)} cannot be called so",
                    node.span,
                    hint=f"choose another name for the {kind_of(node)}",
                )
                continue
            first = seen.get(name)
            if first is not None:
                same = kind_of(first) == kind_of(node)
                what = f"{kind_of(node)} '{name}' is defined twice" if same else (
                    f"{kind_of(node)} '{name}' has the name of the {kind_of(first)} '{name}'"
                )
                ctx.error("KD102", what, node.span, hint=f"the first definition is{where(first.span)}")
                continue
            seen[name] = node
            tables[type(node)][name] = node

    fill(
        list(model.types) + list(model.classes),
        {ir.SimpleType: sym.types, ir.Class: sym.classes},
        SIMPLE_TYPES,
        "type",
    )
    fill(
        list(model.predicates) + list(model.functions) + list(model.relations) + list(model.actions),
        {ir.Predicate: sym.predicates, ir.Function: sym.functions, ir.Relation: sym.relations, ir.Action: sym.actions},
        BUILTIN_RELATIONS,
        "relation",
    )
    fill(model.scenarios, {ir.Scenario: sym.scenarios}, (), "")
    fill(model.usecases, {ir.UseCase: sym.usecases}, (), "")
    return sym
