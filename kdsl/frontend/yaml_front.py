"""YAML front end: one ``.yaml`` model file → its top-level IR items and imports (like read_dsl).

The YAML spelling (docs/yaml.md) is a mapping of sections — ``imports``, ``ontology``,
``types``, ``enums``, ``classes``, ``relations``, ``predicates``, ``functions``, ``actions``,
``scenarios``, ``usecases``, ``settings`` — whose entries are keyed by name, in declaration
order. Formulas, conditions, effects, robot commands and attribute types are strings in the
DSL's own notation, parsed by the DSL grammar's sub-rules and turned into IR by the same
transformer as the DSL, so both spellings give equal IR; world instances and settings are YAML
mappings, lists and scalars. Every node gets a span in the YAML file.
"""

from __future__ import annotations

from pathlib import Path
from typing import Callable

from yaml.nodes import MappingNode, Node, ScalarNode, SequenceNode

from kdsl import ir
from kdsl.diagnostics import Diagnostics, did_you_mean
from kdsl.frontend.files import FileItems, display_path
from kdsl.frontend.yaml_nodes import Field, YamlDoc, is_empty
from kdsl.frontend.yaml_world import WorldReader
from kdsl.syntax.parser import parse_fragment
from kdsl.syntax.transformer import ToIR

SECTIONS = (
    "imports",
    "ontology",
    "types",
    "enums",
    "classes",
    "relations",
    "predicates",
    "functions",
    "actions",
    "scenarios",
    "usecases",
    "settings",
)


def read_yaml(path: Path, text: str, diags: Diagnostics) -> FileItems:
    """Read one YAML model file; problems go to ``diags`` and reading goes on where it can."""
    doc = YamlDoc(display_path(path), text, diags)
    root = doc.compose()
    out = FileItems()
    if root is None:
        return out
    reader = _Reader(doc, out)
    listed = ", ".join(SECTIONS)
    sections = doc.mapping(root, "a model file", hint=f"a model file is a mapping of sections: {listed}")
    seen: set[str] = set()
    for f in sections or ():
        if f.name not in SECTIONS:
            doc.error(f.key, f"unknown section '{f.name}'", did_you_mean(f.name, SECTIONS) or f"the sections are: {listed}")
            continue
        if f.name in seen:
            doc.error(f.key, f"section '{f.name}' appears twice in this file", "merge the two into one")
            continue
        seen.add(f.name)
        reader._section_key = f.key
        getattr(reader, "section_" + f.name)(f.value)
    return out


_HINTS = {
    "param": "write a parameter as 'name: Type'",
    "params": "write parameters as {robot: Robot, part: Part}",
    "units": "write units as {length: meter, angle: degree}",
    "type": "write 'Name: decimal > 0', 'Name: [a, b]' or a mapping with 'is' or 'enum'",
    "enum": "write 'Name: [a, b, c]'",
    "failure effect": "write '- {effect: Downtime, severity: 9}'",
}


class _Reader:
    """Reads the sections of one file into ``out``, one method per section or construct."""

    def __init__(self, doc: YamlDoc, out: FileItems) -> None:
        self.doc = doc
        self.out = out
        self.ir = ToIR(doc.file, doc.diags)
        self.world = WorldReader(doc, self.ir)
        self._section_key: Node | None = None

    # ------------------------------------------------------------ helpers
    def fragment(self, node: Node, rule: str, what: str, prefix: str = ""):
        """A string in DSL notation → its IR, through the grammar rule ``rule``."""
        text = self.doc.text_of(node, what)
        if text is None:
            return None
        tree, error = parse_fragment(prefix + text, rule, self.doc.file, locate=self.doc.locate(node, len(prefix)))
        if error is not None:
            self.doc.diags.add(error)
            return None
        return self.ir.transform(tree)

    def fragments(self, node: Node, rule: str, what: str) -> tuple:
        items = self.doc.items(node, what) or ()
        return tuple(x for x in (self.fragment(i, rule, what) for i in items) if x is not None)

    def entries(self, node: Node, what: str, noun: str) -> list[tuple[str, Field]]:
        """The named entries of a section: ``Name: definition`` with valid names."""
        out = []
        for f in self.doc.mapping(node, what) or ():
            name = self.doc.name_of(f.key, noun)
            if name is not None:
                out.append((name, f))
        return out

    def texts(self, node: Node, what: str) -> tuple[str, ...]:
        items = self.doc.items(node, what) or ()
        return tuple(t for t in (self.doc.text_of(i, what) for i in items) if t is not None)

    def names(self, node: Node, what: str) -> tuple[str, ...]:
        items = self.doc.items(node, what) or ()
        return tuple(n for n in (self.doc.name_of(i, what) for i in items) if n is not None)

    def doc_of(self, fields: dict[str, Field], what: str) -> str | None:
        f = fields.get("doc")
        return self.doc.text_of(f.value, f"the doc of {what}") if f is not None else None

    def opt(self, fields: dict[str, Field], key: str, read: Callable[[Node, str], object], what: str, default=None):
        """``read`` the value of an optional key, or ``default`` when it is absent."""
        f = fields.get(key)
        return read(f.value, what) if f is not None else default

    def rows(self, fields: dict[str, Field], key: str, rule: str, what: str) -> tuple:
        """The DSL strings listed under ``key`` (conditions, effects, commands), as IR."""
        f = fields.get(key)
        return self.fragments(f.value, rule, what) if f is not None else ()

    def params(self, node: Node, what: str) -> tuple[ir.Param, ...]:
        """``{robot: Robot, part: Part}``, or a list of one-entry mappings ``[{robot: Robot}, ...]``."""
        if isinstance(node, SequenceNode):
            pairs: list[Field] = []
            for item in self.doc.sequence(node, what) or ():
                entries = self.doc.mapping(item, f"a parameter of {what}", hint=_HINTS["param"])
                if entries is not None and len(entries) != 1:
                    self.doc.error(item, f"a parameter of {what} is one 'name: Type' entry")
                    continue
                pairs.extend(entries or ())
        else:
            pairs = self.doc.mapping(node, f"the parameters of {what}", hint=_HINTS["params"]) or []
        out = []
        for f in pairs:
            name = self.doc.name_of(f.key, f"a parameter of {what}")
            type_ = self.doc.name_of(f.value, f"the type of parameter '{f.name}'")
            if name is not None and type_ is not None:
                out.append(ir.Param(name=name, type=type_, span=self.doc.entry_span(f)))
        return tuple(out)

    # ------------------------------------------------------------ imports and header
    def section_imports(self, node: Node) -> None:
        for item in self.doc.items(node, "imports") or ():
            path = self.doc.text_of(item, "an import")
            if path is not None:
                self.out.imports.append((path, self.doc.span(item)))

    def section_ontology(self, node: Node) -> None:
        keys = ("name", "doc", "units", "namespace", "version")
        fields = self.doc.fields(node, "the ontology header", keys, ("name",), owner=self._section_key)
        if not fields or "name" not in fields:
            return
        name_node = fields["name"].value
        name = self.doc.name_of(name_node, "the ontology")
        units = []
        if "units" in fields:
            for f in self.doc.mapping(fields["units"].value, "the units", hint=_HINTS["units"]) or ():
                quantity = self.doc.name_of(f.key, "a quantity")
                unit = self.doc.name_of(f.value, f"the unit of {f.name}")
                if quantity is not None and unit is not None:
                    units.append(ir.Unit(quantity=quantity, unit=unit, span=self.doc.entry_span(f)))
        if name is None:
            return
        self.out.items.append(
            ir.Ontology(
                name=name,
                doc=self.doc_of(fields, "the ontology"),
                units=tuple(units),
                namespace=self.opt(fields, "namespace", self.doc.text_of, "the namespace"),
                version=self.opt(fields, "version", self.doc.text_of, "the version"),
                span=self.doc.span(name_node),
            )
        )

    # ------------------------------------------------------------ simple types
    def section_types(self, node: Node) -> None:
        for name, f in self.entries(node, "types", "a type"):
            span = self.doc.span(f.key)
            value = f.value
            if isinstance(value, SequenceNode):
                self._enum(name, value, None, span)
                continue
            if isinstance(value, ScalarNode) and not is_empty(value):
                self._restriction(name, value, None, span)
                continue
            fields = self.doc.fields(value, f"type '{name}'", ("is", "enum", "doc"), hint=_HINTS["type"])
            if fields is None:
                continue
            doc = self.doc_of(fields, f"type '{name}'")
            if ("is" in fields) == ("enum" in fields):
                message = f"type '{name}' needs either 'is' (a restriction) or 'enum' (its values)"
                self.doc.error(f.key, message, "for example 'is: decimal > 0' or 'enum: [meter, inch]'")
            elif "is" in fields:
                self._restriction(name, fields["is"].value, doc, span)
            else:
                self._enum(name, fields["enum"].value, doc, span)

    def section_enums(self, node: Node) -> None:
        for name, f in self.entries(node, "enums", "an enumeration"):
            span = self.doc.span(f.key)
            if isinstance(f.value, SequenceNode):
                self._enum(name, f.value, None, span)
                continue
            what = f"enumeration '{name}'"
            fields = self.doc.fields(f.value, what, ("values", "doc"), ("values",), hint=_HINTS["enum"], owner=f.key)
            if fields and "values" in fields:
                self._enum(name, fields["values"].value, self.doc_of(fields, what), span)

    def _restriction(self, name: str, node: Node, doc: str | None, span: ir.Span) -> None:
        parsed = self.fragment(node, "type_def", f"the restriction of type '{name}'", prefix="type T = ")
        if isinstance(parsed, ir.SimpleType):
            doc = doc or parsed.doc
            self.out.items.append(ir.SimpleType(name=name, base=parsed.base, bounds=parsed.bounds, doc=doc, span=span))

    def _enum(self, name: str, node: Node, doc: str | None, span: ir.Span) -> None:
        values = self.names(node, f"a value of enumeration '{name}'")
        self.out.items.append(ir.SimpleType(name=name, base="NMTOKEN", values=values, doc=doc, span=span))

    # ------------------------------------------------------------ classes
    def section_classes(self, node: Node) -> None:
        for name, f in self.entries(node, "classes", "a class"):
            what = f"class '{name}'"
            fields = self.doc.fields(f.value, what, ("is", "abstract", "doc", "attributes"))
            if fields is None:
                continue
            attrs = []
            if "attributes" in fields:
                listed = self.entries(fields["attributes"].value, f"the attributes of {what}", "an attribute")
                for aname, af in listed:
                    attr = self._attribute(aname, af)
                    if attr is not None:
                        attrs.append(attr)
            self.out.items.append(
                ir.Class(
                    name=name,
                    parent=self.opt(fields, "is", self.doc.name_of, f"the parent class of {what}"),
                    abstract=bool(self.opt(fields, "abstract", self.doc.bool_of, f"'abstract' of {what}", False)),
                    attributes=tuple(attrs),
                    doc=self.doc_of(fields, what),
                    span=self.doc.span(f.key),
                )
            )

    def _attribute(self, name: str, f: Field) -> ir.Attribute | None:
        what = f"attribute '{name}'"
        spec, doc = f.value, None
        if isinstance(spec, MappingNode) or is_empty(spec):
            fields = self.doc.fields(spec, what, ("type", "doc"), ("type",), owner=f.key)
            if not fields or "type" not in fields:
                return None
            spec, doc = fields["type"].value, self.doc_of(fields, what)
        parsed = self.fragment(spec, "attribute", f"the type of {what}", prefix="A: ")
        if not isinstance(parsed, ir.Attribute):
            return None
        return parsed.model_copy(update={"name": name, "doc": doc or parsed.doc, "span": self.doc.span(f.key)})

    # ------------------------------------------------------------ predicates, relations, functions
    def section_predicates(self, node: Node) -> None:
        for name, f in self.entries(node, "predicates", "a predicate"):
            what = f"predicate '{name}'"
            fields = self.doc.fields(f.value, what, ("params", "doc", "holds when"))
            if fields is None:
                continue
            holds = fields.get("holds when")
            definition = self.fragment(holds.value, "formula", f"the definition of {what}") if holds else None
            self.out.items.append(
                ir.Predicate(
                    name=name,
                    params=self.opt(fields, "params", self.params, what, ()),
                    doc=self.doc_of(fields, what),
                    definition=definition,
                    span=self.doc.span(f.key),
                )
            )

    def section_relations(self, node: Node) -> None:
        for name, f in self.entries(node, "relations", "a relation"):
            what = f"relation '{name}'"
            fields = self.doc.fields(f.value, what, ("params", "formula", "doc"), ("formula",), owner=f.key)
            if not fields or "formula" not in fields:
                continue
            formula = self.fragment(fields["formula"].value, "formula", f"the formula of {what}")
            if formula is None:
                continue
            self.out.items.append(
                ir.Relation(
                    name=name,
                    params=self.opt(fields, "params", self.names, f"a parameter of {what}", ()),
                    formula=formula,
                    doc=self.doc_of(fields, what),
                    span=self.doc.span(f.key),
                )
            )

    def section_functions(self, node: Node) -> None:
        for name, f in self.entries(node, "functions", "a function"):
            what = f"function '{name}'"
            fields = self.doc.fields(f.value, what, ("params", "doc"))
            if fields is None:
                continue
            self.out.items.append(
                ir.Function(
                    name=name,
                    params=self.opt(fields, "params", self.params, what, ()),
                    doc=self.doc_of(fields, what),
                    span=self.doc.span(f.key),
                )
            )

    # ------------------------------------------------------------ actions
    def section_actions(self, node: Node) -> None:
        keys = ("params", "doc", "requires", "effects", "robot commands", "failures")
        for name, f in self.entries(node, "actions", "an action"):
            what = f"action '{name}'"
            fields = self.doc.fields(f.value, what, keys)
            if fields is None:
                continue
            failures = []
            for item in self.opt(fields, "failures", self.doc.sequence, f"the failure modes of {what}") or ():
                mode = self._failure(item, what)
                if mode is not None:
                    failures.append(mode)
            self.out.items.append(
                ir.Action(
                    name=name,
                    params=self.opt(fields, "params", self.params, what, ()),
                    doc=self.doc_of(fields, what),
                    preconditions=self.rows(fields, "requires", "condition", f"a precondition of {what}"),
                    effects=self.rows(fields, "effects", "effect", f"an effect of {what}"),
                    commands=self.rows(fields, "robot commands", "command_line", f"a robot command of {what}"),
                    failures=tuple(failures),
                    span=self.doc.span(f.key),
                )
            )

    def _failure(self, node: Node, action: str) -> ir.FailureMode | None:
        what = f"a failure mode of {action}"
        keys = ("failure", "occurrence", "doc", "causes", "effects", "detected by", "contingency")
        fields = self.doc.fields(node, what, keys, ("failure",))
        if not fields or "failure" not in fields:
            return None
        description = self.doc.text_of(fields["failure"].value, f"the description of {what}")
        effects = []
        for item in self.opt(fields, "effects", self.doc.sequence, f"the effects of {what}") or ():
            keys = ("effect", "severity")
            ef = self.doc.fields(item, f"an effect of {what}", keys, keys, hint=_HINTS["failure effect"])
            if ef and "effect" in ef and "severity" in ef:
                text = self.doc.text_of(ef["effect"].value, "a failure effect")
                severity = self.doc.int_of(ef["severity"].value, "a severity")
                if text is not None and severity is not None:
                    effects.append(ir.FailureEffect(description=text, severity=severity, span=self.doc.span(item)))
        if description is None:
            return None
        return ir.FailureMode(
            description=description,
            occurrence=self.opt(fields, "occurrence", self.doc.percent_of, "the occurrence"),
            causes=self.opt(fields, "causes", self.texts, "a cause", ()),
            effects=tuple(effects),
            detected_by=self.rows(fields, "detected by", "detector", "a detecting predicate"),
            contingency=self.opt(fields, "contingency", self.doc.name_of, "the contingency"),
            doc=self.doc_of(fields, what),
            span=self.doc.span(node),
        )

    # ------------------------------------------------------------ scenarios
    def section_scenarios(self, node: Node) -> None:
        for name, f in self.entries(node, "scenarios", "a scenario"):
            what = f"scenario '{name}'"
            fields = self.doc.fields(f.value, what, ("doc", "objects", "init", "goal", "world"))
            if fields is None:
                continue
            world = []
            if "world" in fields:
                for iname, inf in self.entries(fields["world"].value, f"the world of {what}", "a world instance"):
                    inst = self.world.instance(inf.value, iname, inf.key)
                    if inst is not None:
                        world.append(inst)
            self.out.items.append(
                ir.Scenario(
                    name=name,
                    doc=self.doc_of(fields, what),
                    objects=self.opt(fields, "objects", self.world.objects, what, ()),
                    init=self.rows(fields, "init", "condition", f"an init fact of {what}"),
                    goal=self.rows(fields, "goal", "condition", f"a goal of {what}"),
                    world=tuple(world),
                    span=self.doc.span(f.key),
                )
            )

    # ------------------------------------------------------------ use cases and settings
    def section_usecases(self, node: Node) -> None:
        for name, f in self.entries(node, "usecases", "a use case"):
            what = f"use case '{name}'"
            fields = self.doc.fields(f.value, what, ("title", "doc", "actors", "scenarios", "steps"))
            if fields is None:
                continue
            self.out.items.append(
                ir.UseCase(
                    name=name,
                    title=self.opt(fields, "title", self.doc.text_of, f"the title of {what}"),
                    doc=self.doc_of(fields, what),
                    actors=self.opt(fields, "actors", self.texts, "an actor", ()),
                    scenarios=self.opt(fields, "scenarios", self.names, "a scenario", ()),
                    steps=self.opt(fields, "steps", self.texts, "a step", ()),
                    span=self.doc.span(f.key),
                )
            )

    def section_settings(self, node: Node) -> None:
        for name, f in self.entries(node, "settings", "a setting"):
            value = self.world.value(f.value, 0, f"the value of setting '{name}'")
            if value is not None:
                self.out.items.append(ir.Setting(name=name, value=value, span=self.doc.span(f.key)))
