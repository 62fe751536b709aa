"""Consistency stage, XML expectations: the model through the XML namer (``kdsl.lower.xml_model``).

Each class ``C`` is the complex type ``CType`` (abstract when ``C`` is, extending its parent's
type), whose content holds an element for every attribute of ``C`` and of its ancestors, and
``Name`` when its hierarchy has one; each simple type is the simple type ``TType``; the root
class is the global element. Each scenario whose world makes one document has
``xml/<s>-world.xml``, in which every world instance is an element with its ``Name``. Type
names are one namespace, and the elements of each type one namespace, ``Name`` included.
"""

from __future__ import annotations

from kdsl import ir
from kdsl.consistency.expect import Element, Expectations
from kdsl.consistency.read_xsd import COMPLEX, CONTENT, ELEMENT, SIMPLE, SLOT, WORLD, WORLD_NAME
from kdsl.consistency.worlds import instances
from kdsl.lower.xml_model import NAME_ELEMENT, XmlModel, type_name

TYPES = "type names"


def expect_xsd(model: ir.Model) -> Expectations:
    from kdsl.emit.xml_world import place_world
    from kdsl.emit.xsd import schema_path, world_path

    xm = XmlModel(model)
    schema = schema_path(model)
    ex = Expectations("xsd")
    top = Element("model", model.ontology.name if model.ontology else "model", model.ontology.span if model.ontology else None)
    ex.default_element = ex.file_elements[schema] = top
    for c in xm.classes.values():
        element = Element("class", c.name, c.span)
        name = type_name(c.name)
        detail = {"abstract": c.abstract, "base": type_name(c.parent) if c.parent in xm.classes else None}
        ex.expect(element, COMPLEX, name, f"a complex type of {schema}", file=schema, detail=detail, detail_what="abstract and base type", namespace=TYPES)
        space = f"elements of {name}"
        if xm.has_name(c.name):
            ex.expect(element, CONTENT, f"{name}/{NAME_ELEMENT}", f"an element of {name} in {schema}", file=schema, namespace=space)
        for f in xm.fields(c.name):
            owner = Element("attribute", f"{f.owner}.{f.name}", f.attribute.span)
            ex.expect(owner, CONTENT, f"{name}/{f.name}", f"an element of {name} in {schema}", file=schema, namespace=space)
    for t in xm.types.values():
        ex.expect(Element("type", t.name, t.span), SIMPLE, type_name(t.name), f"a simple type of {schema}", file=schema, namespace=TYPES)
    for root in xm.roots:
        ex.expect(Element("class", root, xm.classes[root].span), ELEMENT, root, f"the root element of {schema}", file=schema)
    for s in model.scenarios:
        placement = place_world(xm, s.world)
        if placement.root is None or placement.unplaced:
            continue
        path = world_path(s)
        scenario = Element("scenario", s.name, s.span)
        ex.file_elements[path] = scenario
        ex.expect(scenario, WORLD, path, f"an XML world document ({path})", file=path)
        for inst in instances(s):
            if xm.has_name(inst.cls):
                ex.expect(
                    Element("instance", f"{s.name}/{inst.name}", inst.span), WORLD_NAME, f"{path}/{inst.name}",
                    f"an element of {path}", file=path, namespace=f"world of scenario {s.name}",
                )  # fmt: skip
            for slot in inst.slots:
                ex.anchors[(SLOT, f"{path}/{inst.name}/{slot.attribute}")] = Element("instance", f"{s.name}/{inst.name}", slot.span or inst.span)
    ex.claim(COMPLEX, "complex type")
    ex.claim(SIMPLE, "simple type")
    ex.claim(CONTENT, "element", show=_content_label)
    ex.claim(ELEMENT, "global element")
    ex.claim(WORLD, "world document")
    ex.claim(WORLD_NAME, "named element", show=_content_label)
    return ex


def _content_label(key: str) -> str:
    owner, _, name = key.rpartition("/")
    return f"'{name}' in {owner}"
