"""Importer stage, reading: an XML file → an ElementTree with the line and column of every element.

ElementTree itself keeps no positions (only lxml does, and kdsl does not depend on it), so
the tree is built here from expat's events, recording where each start tag begins. External
entities and DTDs are not loaded.
"""

from __future__ import annotations

import xml.etree.ElementTree as ET
from dataclasses import dataclass, field
from pyexpat import ExpatError, ParserCreate, errors

XSI = "http://www.w3.org/2001/XMLSchema-instance"


@dataclass
class PositionedTree:
    root: ET.Element
    positions: dict[ET.Element, tuple[int, int]] = field(default_factory=dict)  # line, column (from 1)
    namespaces: dict[str, str] = field(default_factory=dict)  # prefix → URI, as declared

    def where(self, element: ET.Element | None) -> tuple[int, int]:
        if element is None:
            return self.positions.get(self.root, (1, 1))
        return self.positions.get(element, (1, 1))


MAX_DEPTH = 200  # elements inside elements; NIST's documents go 9 deep


class XmlSyntaxError(Exception):
    def __init__(self, message: str, line: int, column: int, code: str = "KD601") -> None:
        super().__init__(message)
        self.message, self.line, self.column, self.code = message, line, column, code


def _clark(name: str) -> str:
    """expat's ``uri|local`` → ElementTree's ``{uri}local``."""
    if "|" in name:
        uri, local = name.split("|", 1)
        return f"{{{uri}}}{local}"
    return name


def parse_xml(data: bytes) -> PositionedTree:
    """Parse a whole document; raises XmlSyntaxError with expat's position when not well-formed."""
    parser = ParserCreate(namespace_separator="|")
    builder = ET.TreeBuilder()
    positions: dict[ET.Element, tuple[int, int]] = {}
    namespaces: dict[str, str] = {}

    depth = [0]

    def start(tag: str, attrs: dict[str, str]) -> None:
        depth[0] += 1
        if depth[0] > MAX_DEPTH:  # later stages walk the tree recursively
            raise XmlSyntaxError(f"elements are nested deeper than {MAX_DEPTH} levels", parser.CurrentLineNumber,
                                 parser.CurrentColumnNumber + 1, code="KD009")
        el = builder.start(_clark(tag), {_clark(k): v for k, v in attrs.items()})
        positions[el] = (parser.CurrentLineNumber, parser.CurrentColumnNumber + 1)

    def end(tag: str) -> None:
        depth[0] -= 1
        builder.end(_clark(tag))

    def start_ns(prefix: str | None, uri: str) -> None:
        namespaces.setdefault(prefix or "", uri)

    def refuse_dtd(*_args: object) -> None:
        raise XmlSyntaxError("a document type declaration (DTD) is not accepted", parser.CurrentLineNumber,
                             parser.CurrentColumnNumber + 1)

    parser.StartElementHandler = start
    parser.EndElementHandler = end
    parser.CharacterDataHandler = builder.data
    parser.StartNamespaceDeclHandler = start_ns
    parser.StartDoctypeDeclHandler = refuse_dtd
    parser.buffer_text = True
    try:
        parser.Parse(data, True)
    except ExpatError as e:
        raise XmlSyntaxError(errors.messages[e.code], e.lineno, e.offset + 1) from None
    root = builder.close()
    return PositionedTree(root, positions, namespaces)
