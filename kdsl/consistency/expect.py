"""Consistency stage: what each target should hold, derived from the model through the target's namer.

An :class:`Expect` says: this model element (with its source span) must appear in this
target's inventory under this kind and name — the name the target's own namer gives it
(``kdsl.lower.pddl_names``, ``kdsl.lower.owl_names``, ``kdsl.lower.xml_model``,
``kdsl.lower.relational``) — optionally with this detail (an arity, a parent, a class).
The ``expect_<target>`` modules build these lists; ``compare.py`` checks them against the
inventories and checks that each namespace maps model names one to one.
"""

from __future__ import annotations

from dataclasses import dataclass, field
from typing import Any, Callable

from kdsl.consistency.inventory import Failure
from kdsl.ir import Span

_WORDS = {
    "class": "class",
    "attribute": "attribute",
    "type": "type",
    "action": "action",
    "predicate": "predicate",
    "function": "function",
    "relation": "relation",
    "scenario": "scenario",
    "object": "object",
    "instance": "world instance",
    "model": "model",
}


@dataclass(frozen=True)
class Element:
    """A model element: its kind, its model name (``Kit``, ``Kit.DesignName``, ``a2b1c1/robot_1``) and span."""

    kind: str
    name: str
    span: Span | None = field(default=None, compare=False, hash=False)

    @property
    def what(self) -> str:
        word = _WORDS.get(self.kind, self.kind)
        if self.kind in ("object", "instance") and "/" in self.name:
            scenario, name = self.name.split("/", 1)
            return f"{word} '{name}' of scenario '{scenario}'"
        return f"{word} '{self.name}'"


@dataclass(frozen=True)
class Expect:
    """``element`` must be in ``target``'s inventory as ``(kind, name)``, described as ``where``."""

    element: Element
    target: str
    kind: str
    name: str
    where: str  # "an action of pddl/domain.pddl"
    file: str | None = None  # the generated file it belongs in (skipped when that file did not reload)
    detail: Any = None  # the expected detail; None: not compared
    detail_what: str = ""  # "parameters", "parent type", ...
    contains: bool = False  # the found detail is a list that must contain ``detail``
    project: Callable[[Any], Any] | None = field(default=None, compare=False, hash=False)
    namespace: str | None = None  # names here must be one to one (KD304); None: the kind
    fold: bool = False  # the target compares names without case

    @property
    def key_space(self) -> str:
        return self.namespace or self.kind

    def folded(self, name: str) -> str:
        return name.lower() if self.fold else name


@dataclass(frozen=True)
class Reserved:
    """A target name that no model element may get (a vocabulary term, a fixed element)."""

    target: str
    namespace: str
    name: str
    what: str  # "the SOAP vocabulary class 'Predicate'"
    fold: bool = False


@dataclass(frozen=True)
class Claim:
    """Every name of ``kind`` in the target's inventory (that ``accepts``) must come from the model."""

    target: str
    kind: str
    what: str  # "PDDL action"
    accepts: Callable[[str], bool] = field(default=lambda name: True, compare=False, hash=False)
    fold: bool = False
    show: Callable[[str], str] = field(default=lambda name: f"'{name}'", compare=False, hash=False)


@dataclass
class Expectations:
    """All that one target should hold: expectations, reserved names and claims."""

    target: str
    expects: list[Expect] = field(default_factory=list)
    reserved: list[Reserved] = field(default_factory=list)
    claims: list[Claim] = field(default_factory=list)
    # a generated file → the model element it comes from (reload failures without an anchor)
    file_elements: dict[str, Element] = field(default_factory=dict)
    default_element: Element | None = None
    # extra places a reload failure's anchor can name: (kind, key) → element (a slot of an instance)
    anchors: dict[tuple[str, str], Element] = field(default_factory=dict)
    # how the target judges a reload failure (a warning the target's check gave already, ...)
    adjust: Callable[[Failure], Failure] | None = None

    def expect(self, element: Element, kind: str, name: str, where: str, **more: Any) -> None:
        self.expects.append(Expect(element, self.target, kind, name, where, **more))

    def reserve(self, namespace: str, name: str, what: str, fold: bool = False) -> None:
        self.reserved.append(Reserved(self.target, namespace, name, what, fold))

    def claim(self, kind: str, what: str, **more: Any) -> None:
        self.claims.append(Claim(self.target, kind, what, **more))
