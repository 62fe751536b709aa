"""Emitter stage, XML part: a scenario's world instances as one XML world document.

A world document is one element of the root class (NIST: ``KittingWorkstation``) holding
everything else. A world may be written nested, as NIST's files are, or flat: each
top-level instance that is not the root instance goes into the root's attribute whose
declared class fits it most closely and still has room (a ``Robot`` into ``Robot``, a
``Part`` into ``Object``), after the values written in the root itself.
"""

from __future__ import annotations

from dataclasses import dataclass, field
from typing import Iterator

from markupsafe import Markup

from kdsl import ir
from kdsl.emit.xml_text import scalar_text, xml_text
from kdsl.lower.xml_model import NAME_ELEMENT, XmlModel, type_name


@dataclass
class Element:
    """View of one XML element: tag, optional ``xsi:type``, then text or child elements."""

    tag: str
    xsi_type: str | None = None
    text: Markup | None = None
    children: list["Element"] = field(default_factory=list)


@dataclass(frozen=True)
class Line:
    """View of one line of a world document: an element with its text on one line, or the
    start or end tag of an element whose children follow on lines of their own."""

    kind: str  # "text" (<tag>text</tag>), "start" or "end"
    indent: str
    tag: str
    xsi_type: str | None = None
    text: Markup | None = None


def lines(element: Element, indent: str) -> Iterator[Line]:
    """The lines of ``element`` and everything in it, children indented two spaces deeper.

    The template loops over these instead of calling a macro per element: a world holds
    thousands of elements, and a Jinja macro call costs more than laying out its line.
    """
    if element.text is not None:
        yield Line("text", indent, element.tag, element.xsi_type, element.text)
        return
    yield Line("start", indent, element.tag, element.xsi_type)
    for child in element.children:
        yield from lines(child, indent + "  ")
    yield Line("end", indent, element.tag)


@dataclass
class Placement:
    """How a world becomes one document: the root instance, and what could not be placed."""

    root: ir.Instance | None
    roots_found: list[ir.Instance]  # top-level instances of a root class
    unplaced: list[ir.Instance]  # top-level instances no attribute of the root can hold


def values_of(inst: ir.Instance, attribute: str) -> list[ir.Value]:
    """The values of one attribute, in order: repeated slots and list items flattened."""
    out: list[ir.Value] = []
    for slot in inst.slots:
        if slot.attribute == attribute:
            out.extend(slot.value.items if isinstance(slot.value, ir.ListValue) else (slot.value,))
    return out


def place_world(xm: XmlModel, world: tuple[ir.Instance, ...]) -> Placement:
    """Find the root instance of a world and nest the other top-level instances in it."""
    found = [i for i in world if xm.root_for(i.cls) is not None]
    if len(found) != 1:
        return Placement(None, found, [])
    root = found[0]
    counts: dict[str, int] = {}
    for f in xm.fields(root.cls):
        counts[f.name] = len(values_of(root, f.name))
    extra: list[ir.Slot] = []
    unplaced: list[ir.Instance] = []
    for inst in world:
        if inst is root:
            continue
        best = None
        for f in xm.fields(root.cls):
            a = f.attribute
            if a.ref or a.type not in xm.classes or not xm.is_subclass(inst.cls, a.type):
                continue
            if a.max is not None and counts[f.name] >= a.max:
                continue
            depth = len(xm.ancestors(a.type))
            if best is None or depth > best[0]:
                best = (depth, f)
        if best is None:
            unplaced.append(inst)
            continue
        counts[best[1].name] += 1
        extra.append(ir.Slot(attribute=best[1].name, value=inst, span=inst.span))
    merged = root.model_copy(update={"slots": root.slots + tuple(extra)})
    return Placement(merged, found, unplaced)


def instance_element(xm: XmlModel, tag: str, declared: str, inst: ir.Instance) -> Element:
    """The element of an instance held where ``declared`` is expected (``xsi:type`` if it differs)."""
    el = Element(tag, type_name(inst.cls) if inst.cls != declared else None)
    if xm.has_name(inst.cls):
        el.children.append(Element(NAME_ELEMENT, text=xml_text(inst.name)))
    for f in xm.fields(inst.cls):
        for value in values_of(inst, f.name):
            if isinstance(value, ir.Instance):
                el.children.append(instance_element(xm, f.name, f.attribute.type, value))
            else:
                text = scalar_text(value)
                if text is not None:
                    el.children.append(Element(f.name, text=xml_text(text)))
    return el


def world_element(xm: XmlModel, root: ir.Instance) -> Element:
    element_class = xm.root_for(root.cls)
    assert element_class is not None
    return instance_element(xm, element_class, element_class, root)
