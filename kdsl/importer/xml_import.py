"""Importer stage: a NIST-style XML instance document → the world instances of a scenario.

The document is checked in three passes, each problem a diagnostic at its line and column:

1. well-formedness (expat, kdsl/importer/xml_read.py) — KD601;
2. the classes of elements (kdsl's own walk over the model): the root element, and every
   ``xsi:type`` — known, concrete, and a subclass of the declared class — KD603;
3. validity against the XML Schema kdsl generates from the model, by xmlschema; its errors
   are sorted into unknown elements (KD602), missing required elements (KD604), invalid
   values (KD606), duplicate names (KD608) and any other misfit (KD607). Name references
   are resolved by kdsl itself (KD605), so that the line of the dangling reference is named,
   not the line of the root.

Only a document without errors is converted to IR: element ``Name`` → instance name,
``xsi:type`` or the declared type → class, each other child → a slot in document order.
"""

from __future__ import annotations

import xml.etree.ElementTree as ET
from dataclasses import dataclass, field
from decimal import Decimal, InvalidOperation
from pathlib import Path

from kdsl import ir
from kdsl.diagnostics import Diagnostics, did_you_mean
from kdsl.frontend.files import display_path
from kdsl.importer.xml_read import XSI, PositionedTree, XmlSyntaxError, parse_xml
from kdsl.lower.xml_model import NAME_ELEMENT, PRESERVE_SPACE, XmlModel, type_name

XSI_TYPE = f"{{{XSI}}}type"


@dataclass
class _Walk:
    """What pass 2 learns: the class of every element that is an instance."""

    classes: dict[ET.Element, str] = field(default_factory=dict)
    bad: set[ET.Element] = field(default_factory=set)  # elements whose type is wrong
    unknown: set[ET.Element] = field(default_factory=set)  # ... because their xsi:type names no type


class XmlImporter:
    """Reads one document against one model; diagnostics go to ``diags``."""

    def __init__(self, model: ir.Model, path: Path, diags: Diagnostics) -> None:
        self.xm = XmlModel(model)
        self.path = path
        self.file = display_path(path)
        self.diags = diags
        self.by_type = {type_name(c): c for c in self.xm.classes}

    # ------------------------------------------------------------ entry
    def run(self) -> ir.Instance | None:
        """The root instance of the document, or None when the document has errors."""
        try:
            data = self.path.read_bytes()
        except OSError as e:
            self.diags.error("KD005", f"cannot read {self.file}: {e.strerror or e}")
            return None
        try:
            tree = parse_xml(data)
        except XmlSyntaxError as e:
            message = f"the XML document is not well-formed: {e.message}" if e.code == "KD601" else e.message
            self.diags.error(e.code, message, self._at(e.line, e.column))
            return None
        self.tree = tree
        if not self.xm.roots:
            self.diags.error("KD603", "the model has no root class for XML documents", self._span(tree.root),
                             hint="name it in the model's settings: 'xml_root: ClassName'")
            return None
        walk = self._classify(tree)
        if tree.root not in walk.classes:
            return None
        self._validate(tree, walk)
        names = self._names(tree.root)
        self._check_references(walk, names)
        if self.diags.has_errors:
            return None
        return self._instance(tree.root, walk.classes[tree.root], walk)

    # ------------------------------------------------------------ positions
    def _at(self, line: int, column: int) -> ir.Span:
        return ir.Span(file=self.file, line=line, column=column)

    def _span(self, el: ET.Element | None) -> ir.Span:
        """The start tag's ``<name``, so that the caret underlines the element's name."""
        if el is None:
            return self._at(1, 1)
        line, column = self.tree.where(el)
        tag = el.tag.rpartition("}")[2]
        return ir.Span(file=self.file, line=line, column=column, end_line=line, end_column=column + 1 + len(tag))

    # ------------------------------------------------------------ pass 2: classes
    def _classify(self, tree: PositionedTree) -> _Walk:
        walk = _Walk()
        root = tree.root
        roots = self.xm.roots
        if root.tag not in roots:
            self.diags.error("KD603", f"the document's root element is <{root.tag}>; documents of this model have <{roots[0]}>"
                             + (f" (or {', '.join(roots[1:])})" if len(roots) > 1 else ""),
                             self._span(root), hint=did_you_mean(root.tag, roots))
            return walk
        self._visit(root, root.tag, walk)
        return walk

    def _visit(self, el: ET.Element, declared: str, walk: _Walk) -> None:
        cls = self._xsi_class(el, declared, walk)
        if cls is None:
            return
        walk.classes[el] = cls
        for child in el:
            f = self.xm.field(cls, child.tag)
            if f is not None and not f.attribute.ref and f.attribute.type in self.xm.classes:
                self._visit(child, f.attribute.type, walk)

    def _xsi_class(self, el: ET.Element, declared: str, walk: _Walk) -> str | None:
        value = el.get(XSI_TYPE)
        if value is None:
            cls = declared
            if self.xm.classes[cls].abstract:
                self.diags.error("KD603", f"<{el.tag}> is declared as the abstract {type_name(cls)}; an xsi:type must name a concrete one",
                                 self._span(el), hint=self._concrete_hint(cls))
                walk.bad.add(el)
                return None
            return cls
        prefix, _, local = value.strip().rpartition(":")
        if prefix and self.tree.namespaces.get(prefix, "") != "" or local not in self.by_type:
            self.diags.error("KD603", f"<{el.tag}> has xsi:type=\"{value}\", which is not a type of the model's schema",
                             self._span(el), hint=did_you_mean(local, self.by_type))
            walk.bad.add(el)
            walk.unknown.add(el)
            return None
        cls = self.by_type[local]
        if not self.xm.is_subclass(cls, declared):
            self.diags.error("KD603", f"<{el.tag}> holds a {type_name(declared)}, and {local} is not one",
                             self._span(el), hint=self._concrete_hint(declared))
            walk.bad.add(el)
            return None
        if self.xm.classes[cls].abstract:
            self.diags.error("KD603", f"<{el.tag}> has xsi:type=\"{local}\", which is abstract", self._span(el),
                             hint=self._concrete_hint(cls))
            walk.bad.add(el)
            return None
        return cls

    def _concrete_hint(self, cls: str) -> str | None:
        concrete = [type_name(c) for c in self.xm.concrete_below(cls)]
        return f"the concrete types here are {', '.join(concrete)}" if concrete else None

    # ------------------------------------------------------------ pass 3: the schema
    def _validate(self, tree: PositionedTree, walk: _Walk) -> None:
        from kdsl.importer.xml_schema import schema_errors

        self.walk_classes = walk.classes
        for err in schema_errors(self.xm, tree, walk.bad, walk.classes, walk.unknown):
            el = err.element
            if err.code == "KD602":
                cls = walk.classes.get(err.parent)
                fields = [f.name for f in self.xm.fields(cls)] if cls else []
                where = f" of {type_name(cls)}" if cls else ""
                self.diags.error("KD602", f"<{el.tag}> is not an element{where}", self._span(el),
                                 hint=did_you_mean(el.tag, fields) or (f"its elements are {', '.join([NAME_ELEMENT] + fields)}" if cls else None))
            elif err.code == "KD604":
                cls = walk.classes.get(err.parent)
                owner = f"<{err.parent.tag}>" + (f" ({type_name(cls)})" if cls else "")
                at = f" before <{el.tag}>" if el is not err.parent else ""
                self.diags.error("KD604", f"{owner} lacks its required element <{err.detail}>{at}", self._span(el))
            elif err.code == "KD606":
                self.diags.error("KD606", f"<{el.tag}> holds {(el.text or '').strip()!r}{self._type_of(err.parent, el)}: {err.detail}",
                                 self._span(el))
            else:
                self.diags.error(err.code, err.detail, self._span(el))

    def _type_of(self, parent: ET.Element | None, el: ET.Element) -> str:
        """``, which is not a PositiveDecimalType`` for a value element, when its field is known."""
        cls = self.walk_classes.get(parent) if parent is not None else None
        f = self.xm.field(cls, el.tag) if cls else None
        return f", which is not a {self.xm.xsd_type(f.attribute.type)}" if f is not None else ""

    # ------------------------------------------------------------ conversion
    def _names(self, root: ET.Element) -> dict[str, ET.Element]:
        """Every ``Name`` in the document → the element it names (xs:ID values)."""
        out: dict[str, ET.Element] = {}
        for el in root.iter():
            name = el.find(NAME_ELEMENT)
            if name is not None and name.text:
                out.setdefault(name.text.strip(), el)
        return out

    def _check_references(self, walk: _Walk, names: dict[str, ET.Element]) -> None:
        """Every ``ref`` element names an element of the document, of the referenced class."""
        for el, cls in walk.classes.items():
            for child in el:
                f = self.xm.field(cls, child.tag)
                if f is None or not f.attribute.ref:
                    continue
                a, text = f.attribute, " ".join((child.text or "").split())
                target = names.get(text)
                if target is None:
                    self.diags.error("KD605", f"<{child.tag}> names {text}, but no element of the document has that Name",
                                     self._span(child), hint=did_you_mean(text, names))
                elif a.type in self.xm.classes and target in walk.classes and not self.xm.is_subclass(walk.classes[target], a.type):
                    self.diags.error("KD603", f"<{child.tag}> refers to a {a.type}, but {text} is a {walk.classes[target]}",
                                     self._span(child), hint=f"{text} is defined at line {self.tree.where(target)[0]}")

    def _instance(self, el: ET.Element, cls: str, walk: _Walk) -> ir.Instance:
        name_el = el.find(NAME_ELEMENT)
        name = (name_el.text or "").strip() if name_el is not None else ""
        values: dict[str, list[ir.Value]] = {}
        spans: dict[str, ir.Span] = {}
        for child in el:
            if child is name_el:
                continue
            f = self.xm.field(cls, child.tag)
            assert f is not None  # the schema has accepted the document
            value = self._value(child, f.attribute, walk)
            if value is not None:
                values.setdefault(child.tag, []).append(value)
                spans.setdefault(child.tag, self._span(child))
        slots = []
        for attr, vs in values.items():  # canonical shape: a list for a many-valued attribute
            many = self.xm.field(cls, attr).attribute.many  # type: ignore[union-attr]
            value = ir.ListValue(items=tuple(vs), span=spans[attr]) if many else vs[0]
            slots.append(ir.Slot(attribute=attr, value=value, span=spans[attr]))
        return ir.Instance(name=name, cls=cls, slots=tuple(slots), span=self._span(el))

    def _value(self, el: ET.Element, a: ir.Attribute, walk: _Walk) -> ir.Value | None:
        kind = self.xm.kind(a)
        span = self._span(el)
        raw = el.text or ""
        if kind == "class":
            return self._instance(el, walk.classes[el], walk)
        text = " ".join(raw.split())
        if kind == "ref":
            return ir.Ref(name=text, span=span)
        if kind == "enum":
            return ir.Ref(name=text, span=span)
        if kind == "number":
            try:
                number = Decimal(text)
            except InvalidOperation:
                number = Decimal("NaN")
            if not number.is_finite():
                self.diags.error("KD606", f"<{el.tag}> holds {text}, which a kdsl model cannot write as a number", span)
                return None
            return ir.Number(value=number, span=span)
        if kind == "bool":
            return ir.Bool(value=text in ("true", "1"), span=span)
        keep = (self.xm.builtin_of(a.type) or "string") in PRESERVE_SPACE
        return ir.String(value=raw if keep else text, span=span)


def import_xml(path: Path, model: ir.Model, diags: Diagnostics) -> ir.Instance | None:
    """The world of the XML instance document at ``path``, as its root instance."""
    return XmlImporter(model, path, diags).run()


def canonical(inst: ir.Instance, xm: XmlModel) -> ir.Instance:
    """One slot per attribute, lists for many-valued ones: the shape the importer builds, so that
    a world read back from the DSL (repeated slots) or YAML (lists) compares equal to it."""
    values: dict[str, list[ir.Value]] = {}
    for slot in inst.slots:
        items = slot.value.items if isinstance(slot.value, ir.ListValue) else (slot.value,)
        values.setdefault(slot.attribute, []).extend(
            canonical(v, xm) if isinstance(v, ir.Instance) else v for v in items
        )
    slots = []
    for attr, vs in values.items():
        f = xm.field(inst.cls, attr)
        many = f.attribute.many if f is not None else len(vs) > 1
        slots.append(ir.Slot(attribute=attr, value=ir.ListValue(items=tuple(vs)) if many else vs[0]))
    return ir.Instance(name=inst.name, cls=inst.cls, slots=tuple(slots))


def written(root: ir.Instance, scenario: str, path: Path, fmt: str, xm: XmlModel, diags: Diagnostics) -> str | None:
    """The scenario source text holding ``root``, read back to prove it says the same."""
    from kdsl.importer.writer import scenario_dsl, scenario_yaml

    doc = f"World of {path.name}"
    header = f"Scenario world imported by kdsl from {path.name} (kdsl import xml)."
    write = scenario_yaml if fmt == "yaml" else scenario_dsl
    text = write(scenario, doc, (root,), header)
    readback = _read_back(text, fmt)
    if readback is None or len(readback) != 1 or canonical(readback[0], xm) != canonical(root, xm):
        diags.error("KD606", f"kdsl cannot write this world in its {fmt.upper()} spelling faithfully", None)
        return None
    return text


def _read_back(text: str, fmt: str) -> tuple[ir.Instance, ...] | None:
    """The world of the single scenario in ``text``, or None if it does not read back cleanly."""
    from kdsl.frontend.dsl import read_dsl

    d = Diagnostics()
    name = Path("imported.yaml" if fmt == "yaml" else "imported.kdsl")
    if fmt == "yaml":
        from kdsl.frontend.yaml_front import read_yaml

        items = read_yaml(name, text, d).items
    else:
        items = read_dsl(name, text, d).items
    scenarios = [i for i in items if isinstance(i, ir.Scenario)]
    if d.has_errors or len(scenarios) != 1:
        return None
    return scenarios[0].world
