"""Emitter stage, XML Schema target: ``xsd/<ontology>.xsd`` and ``xml/<scenario>-world.xml``.

Mapping (the conventions of NIST's ``xml2owl/schema/kitting.xsd``, paper §4.1):

* each class ``C`` becomes the complex type ``CType`` (``abstract="true"`` when abstract);
  a class with a parent ``P`` is an ``xs:extension`` of ``PType``; a class without a parent
  starts its sequence with the ``Name`` element of type ``xs:ID``;
* each attribute becomes an element, in declaration order, typed by its class or simple
  type (``<T>Type``) or by the built-in ``xs:<t>``; ``minOccurs``/``maxOccurs`` come from the
  cardinality and are written only when they differ from 1, as NIST does;
* a ``ref`` attribute is an ``xs:IDREF`` with the referenced type in ``xs:appinfo``;
* a restricted type is an ``xs:simpleType`` restriction (``> 0`` → ``minExclusive``), an
  enumeration a restriction of ``xs:NMTOKEN``;
* documentation becomes ``xs:annotation/xs:documentation``, wrapped as NIST wraps it;
* the root element is named after the ``xml_root`` class (kitting: ``KittingWorkstation``);
* all types are sorted by name, case-insensitively, which is NIST's order.

Each scenario with world instances gets a world document: one root element holding every
world instance (kdsl/emit/xml_world.py), ``xsi:type`` wherever an instance's class is a
subclass of the declared one, references as names.
"""

from __future__ import annotations

from dataclasses import dataclass, field

from markupsafe import Markup

from kdsl import ir
from kdsl.diagnostics import Diagnostics
from kdsl.emit.base import Emitter, format_number, register
from kdsl.emit.xml_check import check_xml
from kdsl.emit.xml_text import comment_text, doc_lines
from kdsl.emit.xml_world import lines, place_world, world_element
from kdsl.lower.xml_model import NAME_ELEMENT, XmlModel, type_name

_FACETS = {">": "minExclusive", ">=": "minInclusive", "<": "maxExclusive", "<=": "maxInclusive"}


@dataclass
class ElementView:
    name: str
    type: str
    min_occurs: str | None = None
    max_occurs: str | None = None
    appinfo: str | None = None
    doc: list[Markup] = field(default_factory=list)

    @property
    def attributes(self) -> list[tuple[str, str]]:
        """The attributes of the ``xs:element`` tag, one per line as NIST writes them."""
        out = [("name", self.name), ("type", self.type)]
        if self.min_occurs is not None:
            out.append(("minOccurs", self.min_occurs))
        if self.max_occurs is not None:
            out.append(("maxOccurs", self.max_occurs))
        return out


@dataclass
class TypeView:
    name: str
    kind: str  # "complex" or "simple"
    doc: list[Markup] = field(default_factory=list)
    abstract: bool = False
    base: str | None = None  # the extended type, or the restricted built-in
    elements: list[ElementView] = field(default_factory=list)
    facets: list[tuple[str, str]] = field(default_factory=list)
    enumeration: list[str] = field(default_factory=list)


def schema_path(model: ir.Model) -> str:
    name = model.ontology.name.lower() if model.ontology else "model"
    return f"xsd/{name}.xsd"


def world_path(scenario: ir.Scenario) -> str:
    return f"xml/{scenario.name}-world.xml"


@register
class XsdEmitter(Emitter):
    """The class model as an XML Schema, and each scenario's world as an XML document."""

    name = "xsd"
    description = "XML Schema of the class model (NIST kitting.xsd conventions) and XML world documents"
    xml = True

    def check(self, model: ir.Model, diags: Diagnostics) -> None:
        if diags.has_errors:  # the rules have already refused the model; these checks assume it is sound
            return
        check_xml(model, diags)

    def emit(self, model: ir.Model) -> dict[str, str]:
        xm = XmlModel(model)
        out = {schema_path(model): self.schema_text(xm)}
        schema_rel = "../" + schema_path(model)
        for scenario in model.scenarios:
            placement = place_world(xm, scenario.world)
            if placement.root is None or placement.unplaced:
                continue
            comment = comment_text(f"World of scenario {scenario.name}" + (f": {scenario.doc}" if scenario.doc else ""))
            out[world_path(scenario)] = self.world_text(xm, placement.root, comment, schema_rel)
        return out

    def world_text(self, xm: XmlModel, root: ir.Instance, comment: str, schema: str) -> str:
        """The XML document of a placed world (``root`` holds every other instance)."""
        element = world_element(xm, root)
        return self.render(
            "world.xml.j2",
            comment=comment,
            schema=schema,
            root=element,
            lines=[line for child in element.children for line in lines(child, "  ")],
        )

    # ------------------------------------------------------------ the schema
    def schema_text(self, xm: XmlModel) -> str:
        model = xm.model
        views = [self._complex(xm, c) for c in xm.classes.values()] + [self._simple(xm, t) for t in xm.types.values()]
        views.sort(key=lambda v: (v.name.lower(), v.name))
        return self.render(
            "schema.xsd.j2",
            version=model.ontology.version if model.ontology else None,
            doc=doc_lines(model.ontology.doc if model.ontology else None),
            roots=[(r, type_name(r)) for r in xm.roots],
            types=views,
        )

    def _complex(self, xm: XmlModel, c: ir.Class) -> TypeView:
        elements = [] if c.parent else [ElementView(NAME_ELEMENT, "xs:ID")]
        for a in c.attributes:
            elements.append(
                ElementView(
                    name=a.name,
                    type="xs:IDREF" if a.ref else xm.xsd_type(a.type),
                    min_occurs=None if a.min == 1 else str(a.min),
                    max_occurs=None if a.max == 1 else ("unbounded" if a.max is None else str(a.max)),
                    appinfo=xm.xsd_type(a.type) if a.ref else None,
                    doc=doc_lines(a.doc, width=56),
                )
            )
        return TypeView(
            name=type_name(c.name),
            kind="complex",
            doc=doc_lines(c.doc),
            abstract=c.abstract,
            base=type_name(c.parent) if c.parent else None,
            elements=elements,
        )

    def _simple(self, xm: XmlModel, t: ir.SimpleType) -> TypeView:
        return TypeView(
            name=type_name(t.name),
            kind="simple",
            doc=doc_lines(t.doc),
            base=xm.xsd_type(t.base),
            facets=[(_FACETS[b.op], format_number(b.value)) for b in t.bounds],
            enumeration=list(t.values),
        )
