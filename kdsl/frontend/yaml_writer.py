"""YAML writer: IR → the YAML spelling of a model (docs/yaml.md), which read_yaml reads back to equal IR.

``file_to_yaml`` writes the items of one model file (as a front end read them, with their
imports) in the order of the source, so a model exported file by file loads in the same order;
``model_to_yaml`` writes a whole model as one file. Leaves (conditions, formulas, commands,
attribute types) are written in DSL notation by kdsl.syntax.printer; the layout is
kdsl.frontend.yaml_layout.
"""

from __future__ import annotations

from dataclasses import dataclass
from typing import Iterable

from kdsl import ir
from kdsl.frontend.files import merge_repeated
from kdsl.frontend.yaml_layout import Entry, Mapping, Scalar, Seq, Writer, YNode
from kdsl.frontend.yaml_world import INSTANCE_KEYS
from kdsl.syntax import printer as p

_SECTION_OF = {
    ir.Ontology: "ontology",
    ir.SimpleType: "types",
    ir.Class: "classes",
    ir.Relation: "relations",
    ir.Predicate: "predicates",
    ir.Function: "functions",
    ir.Action: "actions",
    ir.Scenario: "scenarios",
    ir.UseCase: "usecases",
    ir.Setting: "settings",
}
MAX_KEY = 200  # YAML limits an implicit key to 1024 characters; long object lists are split


def text(s: str | None) -> Scalar | None:
    return Scalar(s, "text") if s is not None else None


def dsl(s: str) -> Scalar:
    return Scalar(s, "dsl")


def name(s: str) -> Scalar:
    return Scalar(s, "name")


def names(items: Iterable[str]) -> Seq:
    return Seq([name(x) for x in items])


def params(ps: Iterable[ir.Param]) -> Mapping | None:
    ps = list(ps)
    return Mapping([Entry(x.name, name(x.type)) for x in ps]) if ps else None


# ------------------------------------------------------------------ values


def value(v: ir.Value) -> YNode:
    if isinstance(v, ir.Number):
        return Scalar(p.number(v.value), "plain")
    if isinstance(v, ir.Bool):
        return Scalar("true" if v.value else "false", "plain")
    if isinstance(v, ir.Ref):
        return Scalar(v.name, "ref")
    if isinstance(v, ir.String):
        return Scalar(v.value, "string")
    if isinstance(v, ir.ListValue):
        instances = any(isinstance(i, ir.Instance) for i in v.items)  # one per line, in block style
        return Seq([value(i) for i in v.items], flow=not instances, nodes=list(v.items))
    if isinstance(v, ir.Instance):
        return instance(v, nested=True)
    raise TypeError(f"{type(v).__name__} has no YAML spelling outside robot commands")


def instance(inst: ir.Instance, nested: bool) -> YNode:
    """``{class: C, name: n, Attr: value, ...}``; a top-level instance without slots is just ``C``.

    Repeated attribute lines (of a DSL file) are one list, as the IR has them after loading.
    """
    if not nested and not inst.slots:
        return name(inst.cls)
    m = Mapping()
    m.add("class", name(inst.cls))
    if nested and inst.name:
        m.add("name", name(inst.name))
    slots = merge_repeated(inst.slots)
    entries = [Entry(s.attribute, value(s.value), s) for s in slots]
    if any(s.attribute in INSTANCE_KEYS for s in slots):  # these names are taken: the slots go under 'slots'
        m.add("slots", Mapping(entries, flow=False))
    else:
        m.entries.extend(entries)
    m.flow = len(slots) <= 4 and all(not isinstance(s.value, (ir.Instance, ir.ListValue)) for s in slots)
    return m


# ------------------------------------------------------------------ definitions


def ontology(o: ir.Ontology) -> Mapping:
    m = Mapping(flow=False)
    m.add("name", name(o.name))
    m.add("doc", text(o.doc))
    if o.units:
        m.add("units", Mapping([Entry(u.quantity, name(u.unit)) for u in o.units]))
    m.add("namespace", text(o.namespace))
    m.add("version", text(o.version))
    return m


def simple_type(t: ir.SimpleType, in_enums: bool = False) -> YNode:
    if t.is_enum:
        values = names(t.values)
        if t.doc is None:
            return values
        return Mapping([Entry("values" if in_enums else "enum", values), Entry("doc", text(t.doc))], flow=False)
    if t.doc is None:
        return dsl(p.restriction(t))
    return Mapping([Entry("is", dsl(p.restriction(t))), Entry("doc", text(t.doc))], flow=False)


def klass(c: ir.Class) -> Mapping:
    m = Mapping()
    m.add("is", name(c.parent) if c.parent else None)
    m.add("abstract", Scalar("true", "plain") if c.abstract else None)
    m.add("doc", text(c.doc))
    if c.attributes:
        attrs = Mapping(flow=False)
        for a in c.attributes:
            spec = dsl(p.attribute_type(a))
            if a.doc is not None:
                spec = Mapping([Entry("type", spec), Entry("doc", text(a.doc))], flow=False)
            attrs.add(a.name, spec, a)
        m.add("attributes", attrs)
    m.flow = c.doc is None and not c.attributes
    return m


def predicate(x: ir.Predicate) -> Mapping:
    m = Mapping(flow=False)
    m.add("params", params(x.params))
    m.add("doc", text(x.doc))
    if x.definition is not None:
        m.add("holds when", dsl(p.formula(x.definition)), x.definition)
    m.flow = x.doc is None and x.definition is None
    return m


def relation(r: ir.Relation) -> Mapping:
    m = Mapping(flow=False)
    m.add("params", names(r.params))
    m.add("formula", dsl(p.formula(r.formula)))
    m.add("doc", text(r.doc))
    return m


def function(f: ir.Function) -> Mapping:
    m = Mapping()
    m.add("params", params(f.params))
    m.add("doc", text(f.doc))
    m.flow = f.doc is None
    return m


def rows(items: Iterable, show) -> Seq | None:
    items = list(items)
    return Seq([dsl(show(i)) for i in items], flow=False, nodes=items) if items else None


def action(a: ir.Action) -> Mapping:
    m = Mapping(flow=False)
    m.add("params", params(a.params))
    m.add("doc", text(a.doc))
    m.add("requires", rows(a.preconditions, p.condition))
    m.add("effects", rows(a.effects, p.effect))
    m.add("robot commands", rows(a.commands, p.command))
    if a.failures:
        m.add("failures", Seq([failure(f) for f in a.failures], flow=False, nodes=list(a.failures)))
    return m


def failure(f: ir.FailureMode) -> Mapping:
    m = Mapping(flow=False)
    m.add("failure", text(f.description))
    m.add("occurrence", Scalar(p.percent(f.occurrence), "plain") if f.occurrence is not None else None)
    m.add("doc", text(f.doc))
    if f.causes:
        m.add("causes", Seq([text(c) for c in f.causes], flow=False))
    if f.effects:
        effects = [
            Mapping([Entry("effect", text(e.description)), Entry("severity", Scalar(str(e.severity), "plain"))])
            for e in f.effects
        ]
        m.add("effects", Seq(effects, flow=False, nodes=list(f.effects)))
    if f.detected_by:
        m.add("detected by", Seq([dsl(p.detector(d)) for d in f.detected_by]), f.detected_by[0])
    m.add("contingency", name(f.contingency) if f.contingency is not None else None)
    return m


def scenario(s: ir.Scenario) -> Mapping:
    m = Mapping(flow=False)
    m.add("doc", text(s.doc))
    if s.objects:
        objects = Mapping(flow=False)
        for group, type_ in p.object_groups(s.objects):
            for chunk in _chunks(group):
                objects.add(", ".join(o.name for o in chunk), name(type_), chunk[0])
        m.add("objects", objects)
    m.add("init", rows(s.init, p.condition))
    m.add("goal", rows(s.goal, p.condition))
    if s.world:
        m.add("world", Mapping([Entry(i.name, instance(i, nested=False), i) for i in s.world], flow=False))
    return m


def _chunks(group: list[ir.ObjectDecl]) -> list[list[ir.ObjectDecl]]:
    out: list[list[ir.ObjectDecl]] = [[]]
    for o in group:
        if out[-1] and len(", ".join(x.name for x in out[-1] + [o])) > MAX_KEY:
            out.append([])
        out[-1].append(o)
    return out


def usecase(u: ir.UseCase) -> Mapping:
    m = Mapping(flow=False)
    m.add("title", text(u.title))
    m.add("doc", text(u.doc))
    if u.actors:
        m.add("actors", Seq([text(a) for a in u.actors]))
    if u.scenarios:
        m.add("scenarios", names(u.scenarios))
    if u.steps:
        m.add("steps", Seq([text(s) for s in u.steps], flow=False))
    m.flow = not (u.title or u.doc or u.actors or u.scenarios or u.steps)
    return m


_DEFINITION = {
    "classes": klass,
    "relations": relation,
    "predicates": predicate,
    "functions": function,
    "actions": action,
    "scenarios": scenario,
    "usecases": usecase,
}


# ------------------------------------------------------------------ files


def sections(items: Iterable, imports: Iterable[tuple[str, ir.Span | None]] = ()) -> Mapping:
    """The top-level mapping of a file: sections in the order they first appear in the source."""
    items = list(items)
    placed: list[tuple[tuple[int, int], str, object]] = []
    for i, item in enumerate(items):
        placed.append((_position(item, i), _SECTION_OF[type(item)], item))
    for j, (path, span) in enumerate(imports):
        placed.append(((span.line if span else 0, -1000 + j), "imports", (path, _At(span))))
    placed.sort(key=lambda x: x[0])
    types = [it for _, sec, it in placed if sec == "types"]
    split_enums = _kinds_switch(types) <= 1 and any(t.is_enum for t in types) and not all(t.is_enum for t in types)
    top = Mapping(flow=False)
    by_name: dict[str, Entry] = {}
    for _, sec, item in placed:
        if sec == "types" and split_enums and item.is_enum:
            sec = "enums"
        entry = by_name.get(sec)
        if entry is None:
            body: YNode = Seq([], flow=False, nodes=[]) if sec == "imports" else Mapping(flow=False, spaced=True)
            entry = by_name[sec] = Entry(sec, body)
            top.entries.append(entry)
        if sec == "imports":
            entry.value.items.append(text(item[0]))
            entry.value.nodes.append(item[1])
        elif sec == "ontology":
            entry.value = ontology(item)
            entry.node = item
        elif sec in ("types", "enums"):
            entry.value.add(item.name, simple_type(item, in_enums=sec == "enums"), item)
        elif sec == "settings":
            entry.value.add(item.name, value(item.value), item)
        else:
            entry.value.add(item.name, _DEFINITION[sec](item), item)
    return top


@dataclass(frozen=True)
class _At:
    """Where an import was written (imports are not IR nodes), for its comments."""

    span: ir.Span | None


def _position(item, index: int) -> tuple[int, int]:
    span = getattr(item, "span", None)
    return (span.line if span is not None else 0, index)


def _kinds_switch(types: list[ir.SimpleType]) -> int:
    return sum(1 for a, b in zip(types, types[1:]) if a.is_enum != b.is_enum)


def file_to_yaml(items: Iterable, imports: Iterable[tuple[str, ir.Span | None]] = (), comments=None) -> str:
    """The YAML text of one model file, with its comments when ``comments`` is given."""
    top = sections(items, imports)
    writer = Writer(comments)
    header = comments.header() if comments is not None else []
    return writer.document(top, header)


def model_to_yaml(model: ir.Model) -> str:
    """The whole model as one YAML file (declaration order; spans are not used)."""
    items = p.model_items(model)
    ordered = [it.model_copy(update={"span": ir.Span(file="", line=i + 1, column=1)}) for i, it in enumerate(items)]
    return file_to_yaml(ordered)
