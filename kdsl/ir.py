"""Model IR: the immutable pydantic model that both front ends build and every later stage reads.

Every node carries a source ``span`` that is kept out of equality and hashing, so the DSL and
the YAML spelling of one model compare equal (DESIGN.md, "One IR, two front ends").
Collections are tuples in declaration order; nothing here depends on set order.
"""

from __future__ import annotations

from decimal import Decimal
from typing import Any, Literal as Lit, Union

from pydantic import BaseModel, ConfigDict


class Span(BaseModel):
    """A region of one source file; lines and columns count from 1."""

    model_config = ConfigDict(frozen=True)

    file: str
    line: int
    column: int
    end_line: int | None = None
    end_column: int | None = None

    def __str__(self) -> str:
        return f"{self.file}:{self.line}:{self.column}"


class Node(BaseModel):
    """Base of every IR node: frozen, no extra fields, span excluded from equality."""

    model_config = ConfigDict(frozen=True, extra="forbid")

    span: Span | None = None

    def _key(self) -> tuple[Any, ...]:
        return tuple(getattr(self, f) for f in type(self).model_fields if f != "span")

    def __eq__(self, other: object) -> bool:
        if type(self) is not type(other):
            return NotImplemented
        return self._key() == other._key()  # type: ignore[attr-defined]

    def __hash__(self) -> int:
        return hash((type(self).__name__, self._key()))


# ------------------------------------------------------------------ header, types, classes


class Unit(Node):
    quantity: str  # length, angle, weight
    unit: str  # meter, degree, kilogram


class Ontology(Node):
    name: str
    doc: str | None = None
    units: tuple[Unit, ...] = ()
    namespace: str | None = None
    version: str | None = None


class Bound(Node):
    op: Lit[">", ">=", "<", "<="]
    value: Decimal


class SimpleType(Node):
    """A restricted built-in type (``type T = decimal > 0``) or an enumeration."""

    name: str
    base: str  # a built-in type name; "NMTOKEN" for enumerations
    bounds: tuple[Bound, ...] = ()
    values: tuple[str, ...] = ()  # enumeration values; empty for a restriction
    doc: str | None = None

    @property
    def is_enum(self) -> bool:
        return bool(self.values)


class Attribute(Node):
    name: str
    type: str
    ref: bool = False  # a name reference (IDREF / foreign key), not a contained value
    min: int = 1
    max: int | None = 1  # None: unbounded
    doc: str | None = None

    @property
    def many(self) -> bool:
        return self.max is None or self.max > 1

    @property
    def required(self) -> bool:
        return self.min >= 1


class Class(Node):
    name: str
    parent: str | None = None
    abstract: bool = False
    attributes: tuple[Attribute, ...] = ()
    doc: str | None = None


# ------------------------------------------------------------------ formulas (spatial definitions)


class Path(Node):
    """A parameter, optionally followed by attribute steps: ``robot.EndEffector``."""

    base: str
    steps: tuple[str, ...] = ()


class Atom(Node):
    """An application of a relation or predicate in a formula."""

    name: str
    args: tuple[Path, ...] = ()


class Not(Node):
    arg: Formula


class And(Node):
    args: tuple[Formula, ...]


class Or(Node):
    args: tuple[Formula, ...]


Formula = Union[Atom, Not, And, Or]


# ------------------------------------------------------------------ predicates, relations, functions


class Param(Node):
    name: str
    type: str


class Predicate(Node):
    name: str
    params: tuple[Param, ...] = ()
    doc: str | None = None
    definition: Formula | None = None


class Relation(Node):
    name: str
    params: tuple[str, ...]
    formula: Formula
    doc: str | None = None


class Function(Node):
    name: str
    params: tuple[Param, ...] = ()
    doc: str | None = None


# ------------------------------------------------------------------ conditions and effects


class Literal(Node):
    """``[not] name(arg, ...)``: args are parameter names (actions) or object names (scenarios)."""

    predicate: str
    args: tuple[str, ...] = ()
    negated: bool = False


class Number(Node):
    value: Decimal


class FTerm(Node):
    """A numeric function applied to names: ``quantity-kit(kit, partstray)``."""

    function: str
    args: tuple[str, ...] = ()


class BinOp(Node):
    op: Lit["+", "-", "*", "/"]
    left: Expr
    right: Expr


class Neg(Node):
    arg: Expr


Expr = Union[Number, FTerm, BinOp, Neg]


class Comparison(Node):
    op: Lit["<", "<=", "=", "!=", ">=", ">"]
    left: Expr
    right: Expr


class NumericEffect(Node):
    op: Lit["increase", "decrease", "assign"]
    target: FTerm
    value: Expr


Condition = Union[Literal, Comparison]
Effect = Union[Literal, NumericEffect]


# ------------------------------------------------------------------ values (commands, world, settings)


class String(Node):
    value: str


class Bool(Node):
    value: bool


class Ref(Node):
    """A bare name: an object, a parameter or an enumeration value, resolved by the rules."""

    name: str


class Arg(Node):
    name: str | None = None  # None: positional
    value: Value


class Call(Node):
    """``name(args)`` in a command argument: a pose expression such as ``above(pose(kit), 0.1)``."""

    name: str
    args: tuple[Arg, ...] = ()


class ListValue(Node):
    items: tuple[Value, ...] = ()


class Slot(Node):
    attribute: str
    value: Value


class Instance(Node):
    """A world object: a named instance of a class with attribute values."""

    name: str
    cls: str
    slots: tuple[Slot, ...] = ()


Value = Union[Number, String, Bool, Ref, Call, ListValue, Instance]


# ------------------------------------------------------------------ actions


class RobotCommand(Node):
    """One row of an action's CRCL command table."""

    name: str
    args: tuple[Arg, ...] = ()


class Detector(Node):
    predicate: str
    negated: bool = False


class FailureEffect(Node):
    description: str
    severity: int


class FailureMode(Node):
    """An FMEA row (paper §4.2, Table 2)."""

    description: str
    occurrence: Decimal | None = None  # percent
    causes: tuple[str, ...] = ()
    effects: tuple[FailureEffect, ...] = ()
    detected_by: tuple[Detector, ...] = ()
    contingency: str | None = None
    doc: str | None = None


class Action(Node):
    name: str
    params: tuple[Param, ...] = ()
    doc: str | None = None
    preconditions: tuple[Condition, ...] = ()
    effects: tuple[Effect, ...] = ()
    commands: tuple[RobotCommand, ...] = ()
    failures: tuple[FailureMode, ...] = ()


# ------------------------------------------------------------------ scenarios and use cases


class ObjectDecl(Node):
    name: str
    type: str


class Scenario(Node):
    name: str
    doc: str | None = None
    objects: tuple[ObjectDecl, ...] = ()
    init: tuple[Condition, ...] = ()
    goal: tuple[Condition, ...] = ()
    world: tuple[Instance, ...] = ()


class UseCase(Node):
    name: str
    title: str | None = None
    doc: str | None = None
    actors: tuple[str, ...] = ()
    scenarios: tuple[str, ...] = ()
    steps: tuple[str, ...] = ()


class Setting(Node):
    name: str
    value: Value


class Model(Node):
    """A whole work-cell model, its definitions in import order, then declaration order."""

    ontology: Ontology | None = None
    types: tuple[SimpleType, ...] = ()
    classes: tuple[Class, ...] = ()
    predicates: tuple[Predicate, ...] = ()
    relations: tuple[Relation, ...] = ()
    functions: tuple[Function, ...] = ()
    actions: tuple[Action, ...] = ()
    scenarios: tuple[Scenario, ...] = ()
    usecases: tuple[UseCase, ...] = ()
    settings: tuple[Setting, ...] = ()

    def setting(self, name: str, default: Any = None) -> Any:
        for s in self.settings:
            if s.name == name:
                return s.value
        return default


for _cls in list(globals().values()):
    if isinstance(_cls, type) and issubclass(_cls, Node) and _cls is not Node:
        _cls.model_rebuild()
