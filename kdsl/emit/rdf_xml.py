"""Emitter stage, OWL target, shared part: a small RDF/XML element tree and its writer.

The OWL emitters build their output as trees of ``El`` (tag, attributes in the order given,
children or text) with final names and order; ``Document`` gathers them into sections, and
the template ``templates/owl/ontology.owl.j2`` lays out the file. Elements are written here,
not by owlready2, whose output order is not deterministic. IRIs in attributes are written
with the document's XML entities (``&kitting;Kit``), as the OWL API writes RDF/XML.
"""

from __future__ import annotations

import re
from dataclasses import dataclass, field
from decimal import Decimal

from markupsafe import Markup

from kdsl.emit.base import format_number
from kdsl.lower.owl_names import KDSL, OWL, RDF, RDFS, XSD

INDENT = "    "


@dataclass(frozen=True)
class El:
    """An RDF/XML element: ``attrs`` are (name, final attribute text) pairs."""

    tag: str
    attrs: tuple[tuple[str, str], ...] = ()
    children: tuple["El", ...] = ()
    text: str | None = None


@dataclass(frozen=True)
class Prefix:
    name: str
    iri: str


STANDARD = (Prefix("owl", OWL), Prefix("rdf", RDF), Prefix("rdfs", RDFS), Prefix("xsd", XSD), Prefix("kdsl", KDSL))


class Vocabulary:
    """Writes IRIs with a document's prefixes: ``&kitting;Kit`` in attributes, ``kitting:hasKit_Part`` as tags."""

    def __init__(self, prefixes: tuple[Prefix, ...]) -> None:
        self.prefixes = prefixes
        # longest namespace first, so nested namespaces pick the most specific prefix
        self._by_length = sorted(prefixes, key=lambda p: -len(p.iri))
        self._refs: dict[str, str] = {}  # memo: the same IRIs are written thousands of times
        self._qnames: dict[str, str] = {}

    def _split(self, iri: str) -> tuple[Prefix, str] | None:
        for p in self._by_length:
            if iri.startswith(p.iri) and iri != p.iri:
                return p, iri[len(p.iri) :]
        return None

    def ref(self, iri: str) -> str:
        """Attribute text of an IRI: escaped, its namespace written as an entity."""
        text = self._refs.get(iri)
        if text is None:
            split = self._split(iri)
            text = escape_attr(iri) if split is None else f"&{split[0].name};{escape_attr(split[1])}"
            self._refs[iri] = text
        return text

    def qname(self, iri: str) -> str:
        text = self._qnames.get(iri)
        if text is None:
            split = self._split(iri)
            if split is None:
                raise ValueError(f"no prefix for property {iri}")
            text = self._qnames[iri] = f"{split[0].name}:{split[1]}"
        return text

    # ---------------------------------------------------------------- element builders

    def node(self, tag: str, about: str | None, *children: El) -> El:
        attrs = (("rdf:about", self.ref(about)),) if about is not None else ()
        return El(tag, attrs, tuple(children))

    def res(self, prop: str, iri: str) -> El:
        """``<prop rdf:resource="iri"/>``; ``prop`` is an IRI or a written QName (``rdfs:subClassOf``)."""
        return El(self._tag(prop), (("rdf:resource", self.ref(iri)),))

    def lit(self, prop: str, value: str | int | Decimal | bool, datatype: str | None = None) -> El:
        """A literal-valued property; ``datatype`` None writes a plain literal."""
        attrs = (("rdf:datatype", self.ref(datatype)),) if datatype else ()
        return El(self._tag(prop), attrs, text=literal_text(value))

    def sub(self, prop: str, *children: El) -> El:
        """A property whose value is the nested node(s) ``children``."""
        return El(self._tag(prop), (), tuple(children))

    def collection(self, prop: str, iris: list[str]) -> El:
        """``<prop rdf:parseType="Collection">`` of named resources."""
        return El(
            self._tag(prop),
            (("rdf:parseType", "Collection"),),
            tuple(El("rdf:Description", (("rdf:about", self.ref(i)),)) for i in iris),
        )

    def node_collection(self, prop: str, nodes: list[El]) -> El:
        return El(self._tag(prop), (("rdf:parseType", "Collection"),), tuple(nodes))

    def literal_list(self, prop: str, values: list[str], datatype: str | None) -> El:
        """An rdf:List of literals (``owl:oneOf`` of a data range), written as rdf:first/rdf:rest."""
        tail: El = self.res("rdf:rest", RDF + "nil")
        for value in reversed(values):
            cell = El("rdf:Description", (), (self.lit("rdf:first", value, datatype), tail))
            tail = El("rdf:rest", (), (cell,))
        return El(self._tag(prop), (), tail.children)

    def _tag(self, prop: str) -> str:
        return self.qname(prop) if "://" in prop else prop


# Characters XML 1.0 does not allow in a document (§2.2); they are replaced, not dropped.
_NOT_XML = re.compile("[\x00-\x08\x0b\x0c\x0e-\x1f\ufffe\uffff]")


def escape_text(text: str) -> str:
    text = _NOT_XML.sub("\ufffd", text)
    return text.replace("&", "&amp;").replace("<", "&lt;").replace(">", "&gt;")


def escape_attr(text: str) -> str:
    return escape_text(text).replace('"', "&quot;")


def literal_text(value: str | int | Decimal | bool) -> str:
    if isinstance(value, bool):
        return "true" if value else "false"
    if isinstance(value, Decimal):
        return format_number(value)
    return str(value)


def write(el: El, depth: int = 1) -> str:
    """The element as indented RDF/XML text (no trailing newline). A loop, not recursion: an
    rdf:List of literals (an enumeration's values) nests two elements deep per value."""
    lines: list[str] = []
    todo: list[tuple[El, int, bool]] = [(el, depth, False)]  # element, depth, its end tag
    while todo:
        node, d, end = todo.pop()
        pad = INDENT * d
        if end:
            lines.append(f"{pad}</{node.tag}>")
            continue
        attrs = "".join(f' {k}="{v}"' for k, v in node.attrs)
        if node.children:
            lines.append(f"{pad}<{node.tag}{attrs}>")
            todo.append((node, d, True))
            todo.extend((c, d + 1, False) for c in reversed(node.children))
        elif node.text is not None:
            lines.append(f"{pad}<{node.tag}{attrs}>{escape_text(node.text)}</{node.tag}>")
        else:
            lines.append(f"{pad}<{node.tag}{attrs}/>")
    return "\n".join(lines)


@dataclass
class Section:
    title: str
    blocks: list[El] = field(default_factory=list)


@dataclass
class Document:
    """One ontology file: its IRI, prefixes, header annotations and sections of top-level nodes."""

    iri: str
    prefixes: tuple[Prefix, ...]
    title: str
    header: list[El] = field(default_factory=list)
    sections: list[Section] = field(default_factory=list)

    def section(self, title: str) -> Section:
        s = Section(title)
        self.sections.append(s)
        return s

    def view(self) -> dict:
        """What the template needs: written blocks, marked safe (they are escaped here)."""
        return {
            "iri": self.iri,
            "title": self.title.replace("--", "- -"),  # '--' may not occur in an XML comment
            "prefixes": self.prefixes,
            "header": [Markup(write(e, 2)) for e in self.header],
            "sections": [
                {"title": s.title, "blocks": [Markup(write(b)) for b in s.blocks]} for s in self.sections if s.blocks
            ],
        }
