"""Importer stage, validation: xmlschema against the schema kdsl generates, errors sorted by kind.

xmlschema reports each problem at an element (``error.elem``), which is one of our own
ElementTree elements, so the reader's positions give its line. Its findings on ``xsi:type``
and name references are left out: the importer's own walk reports those more precisely.
"""

from __future__ import annotations

import re
import xml.etree.ElementTree as ET
from dataclasses import dataclass
from functools import lru_cache
from typing import Iterable

import xmlschema

from kdsl.importer.xml_read import XSI, PositionedTree
from kdsl.lower.xml_model import NAME_ELEMENT, XmlModel

XSI_TYPE = f"{{{XSI}}}type"


@dataclass(frozen=True)
class SchemaError:
    code: str  # KD602 unknown element, KD604 missing element, KD606 value, KD607 other, KD608 duplicate name
    element: ET.Element  # where the problem is
    parent: ET.Element | None  # the element whose content is wrong (KD602, KD604)
    detail: str  # the missing element's name (KD604), else the message


@lru_cache(maxsize=4)
def compiled_schema(text: str) -> xmlschema.XMLSchema:
    return xmlschema.XMLSchema(text)


def schema_text(xm: XmlModel) -> str:
    from kdsl.emit.xsd import XsdEmitter

    return XsdEmitter().schema_text(xm)


def _skipped(reason: str) -> bool:
    return ("IDREF" in reason and "not found" in reason) or "cannot substitute" in reason or reason.endswith("is abstract")


def schema_errors(xm: XmlModel, tree: PositionedTree, bad: set[ET.Element], classes: dict[ET.Element, str],
                  unknown: set[ET.Element] = frozenset()) -> list[SchemaError]:  # type: ignore[assignment]
    """Every schema violation of the document, without repeats and without those below ``bad``.

    An ``xsi:type`` naming no type stops xmlschema altogether, so those attributes (already
    reported) are taken off for the validation and put back after it.
    """
    schema = compiled_schema(schema_text(xm))
    removed = {el: el.attrib.pop(XSI_TYPE) for el in unknown if XSI_TYPE in el.attrib}
    try:
        return _errors(schema, xm, tree, bad, classes)
    finally:
        for el, value in removed.items():
            el.set(XSI_TYPE, value)


def _errors(schema: xmlschema.XMLSchema, xm: XmlModel, tree: PositionedTree, bad: set[ET.Element],
            classes: dict[ET.Element, str]) -> list[SchemaError]:
    parents = {child: parent for parent in tree.root.iter() for child in parent}

    def under_bad(el: ET.Element | None) -> bool:
        while el is not None:
            if el in bad:
                return True
            el = parents.get(el)
        return False

    out: list[SchemaError] = []
    try:
        for e in schema.iter_errors(tree.root, namespaces=tree.namespaces):
            reason = e.reason or str(e)
            el = e.elem if isinstance(e.elem, ET.Element) else tree.root
            if _skipped(reason) or under_bad(el):
                continue
            err = _classify(xm, e, el, reason, classes, parents.get)
            if err is not None and not under_bad(err.element) and err not in out:
                out.append(err)
    except (xmlschema.XMLSchemaException, KeyError, ValueError) as e:  # the validator gave up on this document
        out.append(SchemaError("KD607", tree.root, None, f"the document cannot be validated: {e}"))
    return out


_DECIMAL_REPR = re.compile(r"Decimal\('([^']*)'\)")


def _classify(xm: XmlModel, e: Exception, el: ET.Element, reason: str, classes: dict[ET.Element, str],
              parent_of) -> SchemaError | None:
    if isinstance(e, xmlschema.XMLSchemaChildrenValidationError):
        child = e.invalid_child if isinstance(e.invalid_child, ET.Element) else None
        expected = _names(e.expected)
        cls = classes.get(el)
        fields = {f.name: f for f in xm.fields(cls)} if cls else {}
        present = {c.tag for c in el}
        missing = [n for n in expected if n not in present and (n == NAME_ELEMENT or (n in fields and fields[n].attribute.min > 0))]
        if child is None:
            required = missing or expected
            if not required:
                return SchemaError("KD607", el, None, f"<{el.tag}>: {reason}")
            return SchemaError("KD604", el, el, required[0])
        if cls and child.tag != NAME_ELEMENT and child.tag not in fields:
            return SchemaError("KD602", child, el, child.tag)
        if missing:
            return SchemaError("KD604", child, el, missing[0])
        return SchemaError("KD607", child, el, _out_of_place(child, el, list(fields), expected, reason))
    if "duplicated xs:ID" in reason:
        return SchemaError("KD608", el, None, f"the Name {(el.text or '').strip()} is given to two elements; names must be unique")
    obj = getattr(e, "obj", None)
    if not isinstance(obj, ET.Element):
        return SchemaError("KD606", el, parent_of(el), _DECIMAL_REPR.sub(r"\1", reason))
    return SchemaError("KD607", el, None, f"<{el.tag}>: {reason}")


def _out_of_place(child: ET.Element, parent: ET.Element, order: list[str], expected: list[str], reason: str) -> str:
    """Say which element should have come first, when one that comes earlier is further down."""
    if child.tag in order:
        earlier = [c for c in parent if c.tag in expected and c.tag in order and order.index(c.tag) < order.index(child.tag)]
        if earlier:
            return f"<{child.tag}> is out of order: <{earlier[0].tag}>, further down, comes before it"
        if sum(1 for c in parent if c.tag == child.tag) > 1:
            return f"<{child.tag}> appears more often than its type allows here"
    return f"<{child.tag}> is out of place in <{parent.tag}>: {reason}"


def _names(expected: Iterable | None) -> list[str]:
    out: list[str] = []
    for x in expected or ():
        name = getattr(x, "name", None) or getattr(x, "local_name", None)
        if isinstance(name, str) and name not in out:
            out.append(name)
    return out
