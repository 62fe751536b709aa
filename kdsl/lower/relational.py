"""Lowering for SQL: the class model as relational tables, one lowering for every dialect.

The scheme is NIST's (``PDDLplans/kittingInstances.owlCreateTable.sql``), made portable and
strict (docs/sql.md lists where kdsl follows NIST and where it deviates):

* each class ``C`` — abstract or not — becomes a table ``C`` keyed by ``_NAME`` (class-table
  inheritance): an object has one row in the table of its class and one in each ancestor's,
  all with the same ``_NAME``; a subclass table's ``_NAME`` is a foreign key to its parent's,
  and the root table of a hierarchy records the object's concrete class in ``_CLASS``;
* a single-valued attribute ``a`` declared by ``C`` becomes the column ``hasC_a`` (NIST's OWL
  property name): a value column for a simple type, a foreign key to the target class's
  ``_NAME`` for a class type (a ``ref`` or a contained object, which has rows of its own);
* a many-valued attribute becomes the link table ``hasC_a(_OWNER, _POSITION, _VALUE)``;
* a required single-valued attribute is ``NOT NULL``; restrictions (``decimal > 0``) and the
  bounds of built-ins (``positiveInteger``) are ``CHECK`` constraints, enumerations are
  ``CHECK (... IN (...))``.

Column types here are logical (``name``, ``token``, ``text``, ``real``, ``integer``,
``bigint``, ``boolean``); each dialect maps them (kdsl/emit/sql/dialects.py).

Other stages add tables of their own through :func:`table_provider` (for example a CRCL
command-template table): a provider maps the model to extra :class:`Table` values, with
static rows, which the SQL emitter lays out after the class tables.
"""

from __future__ import annotations

import hashlib
from dataclasses import dataclass
from decimal import Decimal
from functools import cached_property
from typing import Callable, Literal, Sequence

from kdsl import ir
from kdsl.lower.classes import ClassIndex
from kdsl.lower.owl_names import property_name

KEY = "_NAME"
CLASS_COLUMN = "_CLASS"
OWNER, POSITION, VALUE = "_OWNER", "_POSITION", "_VALUE"
MAX_IDENTIFIER = 63  # PostgreSQL's NAMEDATALEN - 1; MySQL allows 64, SQLite any length

# kdsl's own bookkeeping tables (the schema version marker, the objects it created, the
# scenario loaded); model names may not start with this prefix (kdsl/lower/sql_names.py).
META_PREFIX = "_kdsl"
SCHEMA_TABLE, OBJECT_TABLE, WORLD_TABLE = "_kdsl_schema", "_kdsl_object", "_kdsl_world"

LogicalType = Literal["name", "token", "text", "real", "integer", "bigint", "boolean"]

# XSD built-ins a model attribute may use (XML Schema Part 2, §3.2-3.3): the logical column type
# and the bounds the type itself implies (so positiveInteger gets CHECK (x >= 1)).
_INT32 = ((">=", -(2**31)), ("<=", 2**31 - 1))
BUILTINS: dict[str, tuple[LogicalType, tuple[tuple[str, int], ...]]] = {
    "decimal": ("real", ()),
    "double": ("real", ()),
    "float": ("real", ()),
    "integer": ("bigint", ()),
    "long": ("bigint", ()),
    "int": ("integer", _INT32),
    "short": ("integer", ((">=", -32768), ("<=", 32767))),
    "byte": ("integer", ((">=", -128), ("<=", 127))),
    "nonNegativeInteger": ("bigint", ((">=", 0),)),
    "positiveInteger": ("bigint", ((">=", 1),)),
    "nonPositiveInteger": ("bigint", (("<=", 0),)),
    "negativeInteger": ("bigint", (("<=", -1),)),
    "unsignedLong": ("bigint", ((">=", 0),)),
    "unsignedInt": ("bigint", ((">=", 0), ("<=", 2**32 - 1))),
    "unsignedShort": ("integer", ((">=", 0), ("<=", 65535))),
    "unsignedByte": ("integer", ((">=", 0), ("<=", 255))),
    "boolean": ("boolean", ()),
    "string": ("text", ()),
    "normalizedString": ("text", ()),
    "token": ("text", ()),
    "hexBinary": ("text", ()),
    "base64Binary": ("text", ()),
    **{
        n: ("token", ())
        for n in (
            "NMTOKEN", "NMTOKENS", "Name", "NCName", "ID", "IDREF", "language", "anyURI", "QName",
            "dateTime", "date", "time", "duration", "gYear", "gYearMonth", "gMonth", "gMonthDay", "gDay",
        )
    },
}  # fmt: skip


@dataclass(frozen=True)
class Check:
    """A CHECK on one column: bounds ``(op, value)`` joined by AND, or a set of allowed values."""

    column: str
    bounds: tuple[tuple[str, Decimal], ...] = ()
    values: tuple[str, ...] = ()


@dataclass(frozen=True)
class Column:
    name: str
    type: LogicalType
    nullable: bool = True
    references: str | None = None  # the table whose key (``_NAME``) this column holds
    doc: str | None = None
    target_column: str = KEY


@dataclass(frozen=True)
class Table:
    """A table in creation order; ``rows`` are static data (extra tables), not world data."""

    name: str
    kind: Literal["class", "link", "extra", "meta"]
    columns: tuple[Column, ...]
    primary_key: tuple[str, ...]
    checks: tuple[Check, ...] = ()
    doc: str | None = None
    cls: str | None = None  # the class (class table) or the owner class (link table)
    attribute: str | None = None  # link tables: the attribute
    span: ir.Span | None = None
    rows: tuple[tuple[object, ...], ...] = ()  # values in column order: None, str, bool, int, Decimal

    def column(self, name: str) -> Column | None:
        for c in self.columns:
            if c.name == name:
                return c
        return None


@dataclass(frozen=True)
class ForeignKey:
    table: str
    column: str
    target: str  # the referenced table
    target_column: str = KEY

    @property
    def name(self) -> str:
        return constraint_name("fk", self.table, self.column)


@dataclass(frozen=True)
class Slot:
    """Where a class's attribute lives: a column of a class table, or a link table."""

    attribute: ir.Attribute
    owner: str  # the declaring class
    table: str
    column: str | None  # None for a link table
    target: str | None  # the class whose _NAME the value is, for class-typed attributes

    @property
    def many(self) -> bool:
        return self.column is None


# ------------------------------------------------------------------ names


def column_name(cls: str, attribute: ir.Attribute) -> str:
    """The OWL property name (``has<Class>_<Attribute>``, a ``ref`` without its ``Name``
    suffix): the column, or the link table. NIST generated its tables from the ontology, so
    its columns are the property names too (``hasPhysicalLocation_RefObject``)."""
    return property_name(cls, attribute)


def constraint_name(kind: str, table: str, column: str) -> str:
    """``fk_T_c`` / ``ck_T_c``, shortened with a hash to fit every dialect's identifier limit.

    MySQL wants foreign-key and check names unique in the database, which ``(table, column)``
    gives; the hash keeps two long names that share a prefix apart.
    """
    name = f"{kind}_{table}_{column}"
    if len(name) <= MAX_IDENTIFIER:
        return name
    digest = hashlib.sha1(name.encode("utf-8")).hexdigest()[:8]
    return f"{name[: MAX_IDENTIFIER - 9]}_{digest}"


# ------------------------------------------------------------------ the lowering


TableProvider = Callable[[ir.Model], Sequence[Table]]
_PROVIDERS: list[TableProvider] = []


def table_provider(fn: TableProvider) -> TableProvider:
    """Register a function that contributes extra tables (with static rows) to the SQL output."""
    if fn not in _PROVIDERS:
        _PROVIDERS.append(fn)
    return fn


class Relational(ClassIndex):
    """The relational view of a model; safe on models with unknown names or cycles."""

    def __init__(self, model: ir.Model) -> None:
        super().__init__(model)
        self._slots: dict[tuple[str, str], Slot | None] = {}
        self._chains: dict[str, list[str]] = {}

    # ------------------------------------------------------------ hierarchy
    def chain(self, name: str) -> list[str]:
        """The tables an object of class ``name`` has rows in, root first."""
        if name not in self._chains:
            self._chains[name] = list(reversed(self.ancestors(name)))
        return self._chains[name]

    @cached_property
    def class_order(self) -> list[str]:
        """Classes in hierarchy pre-order: each root in declaration order, then its subclasses."""
        out: list[str] = []
        seen: set[str] = set()  # a set, not ``in out``: linear in the number of classes
        stack = list(reversed([c for c in self.classes if self.parent(c) is None]))
        while stack:
            c = stack.pop()
            if c in seen:
                continue
            seen.add(c)
            out.append(c)
            stack.extend(reversed(self.children.get(c, [])))
        # classes in an inheritance cycle have no root; keep them, in declaration order
        return out + [c for c in self.classes if c not in seen]

    # ------------------------------------------------------------ attribute types
    def target(self, attribute: ir.Attribute) -> str | None:
        return attribute.type if attribute.type in self.classes else None

    def simple(self, type_name: str) -> tuple[LogicalType, tuple[tuple[str, Decimal], ...], tuple[str, ...]]:
        """Logical type, bounds and enumeration values of a simple type or built-in."""
        bounds: list[tuple[str, Decimal]] = []
        for t in self.type_chain(type_name):
            if t.is_enum:
                return "token", (), t.values
            bounds.extend((b.op, b.value) for b in t.bounds)
        logical, implied = BUILTINS.get(self.rests_on(type_name), ("text", ()))
        return logical, tuple(bounds) + tuple((op, Decimal(v)) for op, v in implied), ()

    # ------------------------------------------------------------ where attributes live
    def slot(self, owner: str, attribute: ir.Attribute) -> Slot:
        name = column_name(owner, attribute)
        target = self.target(attribute)
        if attribute.many:
            return Slot(attribute, owner, name, None, target)
        return Slot(attribute, owner, owner, name, target)

    def find_slot(self, cls: str, attribute: str) -> Slot | None:
        """The slot of attribute ``attribute`` of an object of class ``cls`` (nearest class first)."""
        key = (cls, attribute)
        if key not in self._slots:
            found = self.declaration(cls, attribute)
            self._slots[key] = self.slot(*found) if found else None
        return self._slots[key]

    # ------------------------------------------------------------ tables
    @cached_property
    def tables(self) -> list[Table]:
        """Every table in creation order: class tables (each followed by its link tables), extras."""
        out: list[Table] = []
        for c in self.class_order:
            out.append(self._class_table(c))
            out.extend(self._link_table(c, a) for a in self.classes[c].attributes if a.many)
        out.extend(self.extra_tables)
        return out

    @cached_property
    def extra_tables(self) -> list[Table]:
        extra = [t for provider in _PROVIDERS for t in provider(self.model)]
        return sorted(extra, key=lambda t: t.name)

    @cached_property
    def all_tables(self) -> list[Table]:
        """kdsl's bookkeeping tables first (so an interrupted creation is recognisable), then the rest."""
        return meta_tables() + self.tables

    @cached_property
    def table_map(self) -> dict[str, Table]:
        out: dict[str, Table] = {}
        for t in self.all_tables:
            out.setdefault(t.name, t)
        return out

    def _value_column(self, name: str, attribute: ir.Attribute, nullable: bool) -> tuple[Column, Check | None]:
        target = self.target(attribute)
        if target is not None:
            return Column(name, "name", nullable, references=target, doc=attribute.doc), None
        logical, bounds, values = self.simple(attribute.type)
        check = Check(name, bounds, values) if bounds or values else None
        return Column(name, logical, nullable, doc=attribute.doc), check

    def _class_table(self, cls: str) -> Table:
        c = self.classes[cls]
        parent = self.parent(cls)
        columns = [Column(KEY, "name", False, references=parent)]
        checks: list[Check] = []
        if parent is None:
            columns.append(Column(CLASS_COLUMN, "name", False))
            concrete = tuple(self.concrete_below(cls))
            if concrete:
                checks.append(Check(CLASS_COLUMN, values=concrete))
        for a in c.attributes:
            if a.many:
                continue
            col, check = self._value_column(column_name(cls, a), a, nullable=not a.required)
            columns.append(col)
            if check is not None:
                checks.append(check)
        return Table(cls, "class", tuple(columns), (KEY,), tuple(checks), c.doc, cls, None, c.span)

    def _link_table(self, cls: str, a: ir.Attribute) -> Table:
        value, check = self._value_column(VALUE, a, nullable=False)
        position_bounds: list[tuple[str, Decimal]] = [(">=", Decimal(1))]
        if a.max is not None:
            position_bounds.append(("<=", Decimal(a.max)))
        checks = [Check(POSITION, tuple(position_bounds))] + ([check] if check else [])
        columns = (Column(OWNER, "name", False, references=cls), Column(POSITION, "integer", False), value)
        return Table(column_name(cls, a), "link", columns, (OWNER, POSITION), tuple(checks), a.doc, cls, a.name, a.span)

    @cached_property
    def foreign_keys(self) -> list[ForeignKey]:
        return [
            ForeignKey(t.name, c.name, c.references, c.target_column)
            for t in self.all_tables
            for c in t.columns
            if c.references is not None and c.references in self.table_map
        ]


def meta_tables() -> list[Table]:
    """The schema version marker, the list of objects kdsl created, and the loaded scenario.

    A world script inserts its schema hash into ``_kdsl_world``, a foreign key to
    ``_kdsl_schema``: run against a schema of another model version, it fails at once.
    """
    return [
        Table(
            SCHEMA_TABLE,
            "meta",
            (Column("schema_hash", "name", False), Column("model", "text", False)),
            ("schema_hash",),
            doc="The version of this schema: the SHA-256 of its text without comments, and the model it was made from.",
        ),
        Table(
            OBJECT_TABLE,
            "meta",
            (Column("position", "integer", False), Column("name", "name", False), Column("kind", "token", False)),
            ("position",),
            (Check("kind", values=("table", "view")),),
            doc="The tables and views kdsl created, in creation order (kdsl db load --replace drops them).",
        ),
        Table(
            WORLD_TABLE,
            "meta",
            (
                Column("scenario", "name", False),
                Column("schema_hash", "name", False, references=SCHEMA_TABLE, target_column="schema_hash"),
            ),
            ("scenario",),
            doc="The scenario whose world the tables hold.",
        ),
    ]


def lower(model: ir.Model) -> Relational:
    return Relational(model)
