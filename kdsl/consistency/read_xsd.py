"""Consistency stage, XML reader: ``xsd/*.xsd`` read by xmlschema, every ``xml/*.xml`` world validated by it.

The schema's inventory: its global complex types (abstract or not, the type they extend, every
element of their content, inherited ones too), its simple types and its global elements. A
world document must validate against the schema; its inventory is the ``Name`` of every
element that has one. A validation error is reported with xmlschema's reason, the element's
path and line, and anchored at the world instance it is in (the nearest element with a
``Name``), so the diagnostic points at that instance in the scenario file.
"""

from __future__ import annotations

from functools import lru_cache
from typing import Any
from xml.parsers import expat

from kdsl.consistency.cache import cached
from kdsl.consistency.inventory import Failure, Inventory

COMPLEX, SIMPLE, ELEMENT, WORLD = "complexType", "simpleType", "element", "world"
CONTENT = "xsd-content"  # "<type>/<element>": an element of a complex type's content
WORLD_NAME = "world-name"  # "<world file>/<name>": the Name of an element of a world document
SLOT = "slot"  # anchor kind: "<world file>/<instance>/<attribute>", an attribute value of a world instance
NAME_ELEMENT = "Name"


def read_xsd(files: dict[str, str]) -> Inventory:
    inv = Inventory("xsd")
    schemas = sorted(p for p in files if p.startswith("xsd/") and p.endswith(".xsd"))
    worlds = sorted(p for p in files if p.startswith("xml/") and p.endswith(".xml"))
    for rel in schemas:
        text = files[rel]
        inv.merge(cached("xmlschema:schema", _version(), [rel, text], lambda: _schema(rel, text)))
    if len(schemas) != 1 or inv.failed(schemas[0]):
        return inv  # a world is validated against the one schema of the model
    schema_text = files[schemas[0]]
    for rel in worlds:
        text = files[rel]
        inv.merge(cached("xmlschema:world", _version(), [schema_text, rel, text], lambda: _world(schema_text, rel, text)))
    return inv


@lru_cache(maxsize=1)
def _version() -> str:
    from importlib.metadata import version

    return version("xmlschema")


@lru_cache(maxsize=2)
def _load(text: str) -> Any:
    import xmlschema

    return xmlschema.XMLSchema(text)


def _schema(rel: str, text: str) -> Inventory:
    inv = Inventory("xsd")
    try:
        schema = _load(text)
    except Exception as e:  # xmlschema's parse errors and XML syntax errors alike
        inv.fail(Failure(rel, _reason(e), "xmlschema", getattr(e, "sourceline", None) or _expat_line(e)))
        return inv
    for name, t in schema.types.items():
        if t.is_complex():
            base = getattr(getattr(t, "base_type", None), "name", None)
            if base is not None and (base.startswith("{") or not t.is_derived(t.base_type, "extension")):
                base = None  # xs:anyType, the base of every type that extends nothing
            inv.add(COMPLEX, name, {"abstract": bool(t.abstract), "base": base}, rel)
            if hasattr(t.content, "iter_elements"):
                for e in t.content.iter_elements():
                    inv.add(CONTENT, f"{name}/{e.name}", None, rel)
        else:
            inv.add(SIMPLE, name, None, rel)
    for name in schema.elements:
        inv.add(ELEMENT, name, None, rel)
    return inv


def _reason(e: Exception) -> str:
    reason = getattr(e, "reason", None) or getattr(e, "message", None) or str(e).splitlines()[0]
    return " ".join(str(reason).split())


def _expat_line(e: Exception) -> int | None:
    position = getattr(e, "position", None)
    return position[0] if isinstance(position, tuple) and position else None


def _world(schema_text: str, rel: str, text: str) -> Inventory:
    inv = Inventory("xsd")
    try:
        root, lines = parse_with_lines(text)
    except expat.ExpatError as e:
        inv.fail(Failure(rel, f"not well-formed XML: {expat.ErrorString(e.code)}", "expat", e.lineno, e.offset + 1))
        return inv
    inv.add(WORLD, rel, root.tag, rel)
    for el in root.iter():
        name = _name(el)
        if name is not None:
            inv.add(WORLD_NAME, f"{rel}/{name}", None, rel)
    parents = {child: parent for parent in root.iter() for child in parent}
    for error in _load(schema_text).iter_errors(root):
        elem = getattr(error, "elem", None)
        line = lines.get(id(elem)) if elem is not None else None
        owner, slot = _owner(elem, parents)
        path = getattr(error, "path", None)
        message = _reason(error) + (f" (at {path})" if path else "")
        anchor = (SLOT, f"{rel}/{owner}/{slot}") if owner and slot else (WORLD_NAME, f"{rel}/{owner}") if owner else None
        inv.fail(Failure(rel, message, "xmlschema", line, None, anchor))
        if len(inv.failures) >= 5:  # the first few say enough; a broken emitter gives thousands
            break
    return inv


def _name(el: Any) -> str | None:
    for child in el:
        if child.tag == NAME_ELEMENT:
            return (child.text or "").strip()
    return None


def _owner(elem: Any, parents: dict[Any, Any]) -> tuple[str | None, str | None]:
    """The ``Name`` of the nearest element at or above ``elem`` that has one, and the tag of
    the child of that element that holds ``elem`` (its attribute), if any."""
    child = None
    while elem is not None:
        if elem.tag == NAME_ELEMENT and elem in parents:
            child, elem = None, parents[elem]
        name = _name(elem)
        if name:
            return name, child.tag if child is not None else None
        child, elem = elem, parents.get(elem)
    return None, None


def parse_with_lines(text: str) -> tuple[Any, dict[int, int]]:
    """An ElementTree of ``text`` and the line of each element (by ``id``), read with expat.

    The C ElementTree parser does not keep positions; expat gives them while the standard
    TreeBuilder builds the same tree, which xmlschema validates as it would its own.
    """
    import xml.etree.ElementTree as ET

    builder = ET.TreeBuilder()
    parser = expat.ParserCreate(namespace_separator="}")
    lines: dict[int, int] = {}

    def qname(name: str) -> str:
        return "{" + name if "}" in name else name

    def start(tag: str, attrs: dict[str, str]) -> None:
        el = builder.start(qname(tag), {qname(k): v for k, v in attrs.items()})
        lines[id(el)] = parser.CurrentLineNumber

    parser.StartElementHandler = start
    parser.EndElementHandler = lambda tag: builder.end(qname(tag))
    parser.CharacterDataHandler = builder.data
    parser.Parse(text.encode("utf-8"), True)
    return builder.close(), lines
