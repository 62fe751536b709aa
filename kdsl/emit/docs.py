"""Emitter stage, docs target: a model reference (Markdown) and a class diagram (Mermaid).

Mapping: the ontology header becomes the title; each class a section with its parent and an
attribute table (type, cardinality, reference or contained, documentation); each simple type a
row; each predicate, function and relation its signature, documentation and definition in the
DSL's own notation; each action its parameters, preconditions, effects and failure modes
(the robot command tables are the crcl target's ``docs/commands.md``); each scenario its
objects by class and its init and goal sizes; each use case its steps. ``docs/classes.mmd`` is a
Mermaid ``classDiagram``: inheritance arrows, composition for contained attributes,
association for references.
"""

from __future__ import annotations

from collections import Counter

from kdsl import ir
from kdsl.emit.base import Emitter, register
from kdsl.syntax import printer


def _tidy_markdown(text: str) -> str:
    """One blank line between blocks: headings, paragraphs, lists and tables."""
    out: list[str] = []
    for line in text.split("\n"):
        if line == "" and (not out or out[-1] == ""):
            continue
        if out and out[-1].startswith("#") and line != "":
            out.append("")
        out.append(line)
    return "\n".join(out)


def _cell(text: str | None) -> str:
    """Text safe inside a Markdown table cell."""
    return (text or "").replace("|", "\\|").replace("\n", " ")


def _anchor(kind: str, name: str) -> str:
    return f"{kind}-{name}".lower()


def _type_link(t: str, classes: set[str], types: set[str]) -> str:
    if t in classes:
        return f"[{t}](#{_anchor('class', t)})"
    if t in types:
        return f"[{t}](#{_anchor('type', t)})"
    return f"`{t}`"


def _view(model: ir.Model) -> dict:
    classes = {c.name for c in model.classes}
    types = {t.name for t in model.types}
    children: dict[str, list[str]] = {}
    for c in model.classes:
        if c.parent:
            children.setdefault(c.parent, []).append(c.name)
    class_views = []
    for c in model.classes:
        class_views.append(
            {
                "name": c.name,
                "anchor": _anchor("class", c.name),
                "abstract": c.abstract,
                "doc": c.doc or "",
                "parent": _type_link(c.parent, classes, types) if c.parent else None,
                "children": ", ".join(_type_link(n, classes, types) for n in children.get(c.name, [])),
                "attributes": [
                    {
                        "name": a.name,
                        "type": _type_link(a.type, classes, types),
                        "card": printer.cardinality(a) or "1",
                        "kind": "reference" if a.ref else ("contained" if a.type in classes else "value"),
                        "doc": _cell(a.doc),
                    }
                    for a in c.attributes
                ],
            }
        )
    type_views = [
        {
            "name": t.name,
            "anchor": _anchor("type", t.name),
            "definition": ("one of " + ", ".join(f"`{v}`" for v in t.values))
            if t.is_enum
            else f"`{t.base}` " + " ".join(f"{b.op} {printer.number(b.value)}" for b in t.bounds),
            "doc": _cell(t.doc),
        }
        for t in model.types
    ]
    predicate_views = [
        {
            "name": p.name,
            "signature": f"{p.name}({printer.params(p.params)})",
            "doc": p.doc or "",
            "definition": printer.formula(p.definition) if p.definition is not None else None,
        }
        for p in model.predicates
    ]
    function_views = [
        {"name": f.name, "signature": f"{f.name}({printer.params(f.params)})", "doc": f.doc or ""}
        for f in model.functions
    ]
    relation_views = [
        {
            "name": r.name,
            "signature": f"{r.name}({', '.join(r.params)})",
            "formula": printer.formula(r.formula),
            "doc": r.doc or "",
        }
        for r in model.relations
    ]
    action_views = [
        {
            "name": a.name,
            "anchor": _anchor("action", a.name),
            "signature": f"{a.name}({printer.params(a.params)})",
            "doc": a.doc or "",
            "preconditions": [printer.condition(c) for c in a.preconditions],
            "effects": [printer.effect(e) for e in a.effects],
            "n_commands": len(a.commands),
            "failures": [
                {
                    "description": _cell(f.description),
                    "occurrence": f"{printer.number(f.occurrence)}%" if f.occurrence is not None else "",
                    "causes": _cell("; ".join(f.causes)),
                    "effects": _cell("; ".join(f"{e.description} ({e.severity})" for e in f.effects)),
                    "detected": _cell(", ".join(printer.detector(d) for d in f.detected_by)),
                    "contingency": f.contingency or "",
                }
                for f in a.failures
            ],
        }
        for a in model.actions
    ]
    scenario_views = []
    for s in model.scenarios:
        by_class = Counter(o.type for o in s.objects)
        scenario_views.append(
            {
                "name": s.name,
                "anchor": _anchor("scenario", s.name),
                "doc": s.doc or "",
                "objects": ", ".join(f"{n} {cls}" for cls, n in by_class.items()),
                "n_init": len(s.init),
                "n_goal": len(s.goal),
                "n_world": len(s.world),
                "goal": [printer.condition(g) for g in s.goal],
            }
        )
    usecase_views = [
        {
            "name": u.name,
            "title": u.title or u.name,
            "doc": u.doc or "",
            "actors": ", ".join(u.actors),
            "scenarios": ", ".join(f"[{n}](#{_anchor('scenario', n)})" for n in u.scenarios),
            "steps": list(u.steps),
        }
        for u in model.usecases
    ]
    onto = model.ontology
    return {
        "title": onto.name if onto else "Model",
        "doc": (onto.doc if onto else "") or "",
        "units": ", ".join(f"{u.quantity} in {u.unit}" for u in onto.units) if onto else "",
        "classes": class_views,
        "types": type_views,
        "predicates": predicate_views,
        "functions": function_views,
        "relations": relation_views,
        "actions": action_views,
        "scenarios": scenario_views,
        "usecases": usecase_views,
    }


def _mermaid_name(name: str) -> str:
    return name.replace("-", "_")


def _diagram(model: ir.Model) -> dict:
    classes = {c.name for c in model.classes}
    nodes, edges = [], []
    for c in model.classes:
        members = [
            f"{a.name} {a.type}{'[*]' if a.many else ''}"
            for a in c.attributes
            if a.type not in classes
        ]
        nodes.append({"name": _mermaid_name(c.name), "abstract": c.abstract, "members": members})
        if c.parent:
            edges.append(f"{_mermaid_name(c.parent)} <|-- {_mermaid_name(c.name)}")
        for a in c.attributes:
            if a.type not in classes:
                continue
            card = printer.cardinality(a) or "1"
            card = card.strip("[]") or "1"
            arrow = "-->" if a.ref else "*--"
            edges.append(f'{_mermaid_name(c.name)} {arrow} "{card}" {_mermaid_name(a.type)} : {a.name}')
    return {"nodes": nodes, "edges": edges}


@register
class DocsEmitter(Emitter):
    """Model reference for people: ``docs/model.md`` and ``docs/classes.mmd``."""

    name = "docs"
    description = "model reference (Markdown) and class diagram (Mermaid)"

    def emit(self, model: ir.Model) -> dict[str, str]:
        return {
            "docs/model.md": _tidy_markdown(self.render("model.md.j2", **_view(model))),
            "docs/classes.mmd": self.render("classes.mmd.j2", **_diagram(model)),
        }
